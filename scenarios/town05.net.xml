<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:41:33.777772+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town05.nod.xml"/>
        <edge-files value="town05.edg.xml"/>
        <connection-files value="town05.con.xml"/>
        <type-files value="town05.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town05.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <offset.disable-normalization value="true"/>
        <roundabouts.guess value="true"/>
        <lefthand value="false"/>
    </processing>

    <building_defaults>
        <default.lanewidth value="3.2"/>
        <default.sidewalk-width value="2.0"/>
        <default.crossing-width value="4.0"/>
        <default.junctions.radius value="7"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="false"/>
        <tls.cycle.time value="80"/>
        <tls.yellow.time value="3"/>
        <tls.allred.time value="1"/>
        <tls.minor-left.max-speed value="19.44"/>
        <tls.left-green.time value="8"/>
        <tls.crossing-min.time value="4"/>
        <tls.crossing-clearance.time value="5"/>
        <tls.default-type value="static"/>
        <tls.layout value="opposites"/>
    </tls_building>

    <ramp_guessing>
        <ramps.guess value="false"/>
    </ramp_guessing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="false"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="false"/>
        <crossings.guess value="true"/>
        <crossings.guess.speed-threshold value="13.9"/>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,680.00,590.00" origBoundary="0.00,0.00,680.00,590.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.20"/>
    <type id="boulevard" priority="5" numLanes="3" speed="13.89" width="3.20"/>
    <type id="elevated" priority="3" numLanes="2" speed="18.06" disallow="pedestrian bicycle" width="3.20"/>
    <type id="ramp" priority="3" numLanes="2" speed="13.89" disallow="pedestrian bicycle" width="3.20"/>
    <type id="side" priority="2" numLanes="1" speed="8.33" width="3.20"/>

    <edge id=":EL_north_T_0" function="internal">
        <lane id=":EL_north_T_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.25" width="3.20" shape="295.90,594.80 275.65,594.80"/>
        <lane id=":EL_north_T_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.25" width="3.20" shape="295.90,591.60 275.65,591.60"/>
    </edge>
    <edge id=":EL_north_T_2" function="internal">
        <lane id=":EL_north_T_2_0" index="0" disallow="pedestrian bicycle" speed="9.89" length="4.22" width="3.20" shape="295.90,591.60 291.74,590.89"/>
    </edge>
    <edge id=":EL_north_T_8" function="internal">
        <lane id=":EL_north_T_8_0" index="0" disallow="pedestrian bicycle" speed="9.89" length="17.99" width="3.20" shape="291.74,590.89 290.43,590.66 286.52,587.85 284.18,583.16 283.40,576.60"/>
    </edge>
    <edge id=":EL_north_T_3" function="internal">
        <lane id=":EL_north_T_3_0" index="0" disallow="pedestrian bicycle" speed="7.38" length="11.92" width="3.20" shape="289.80,576.60 290.18,580.36 291.33,583.05 293.23,584.66 295.90,585.20"/>
    </edge>
    <edge id=":EL_north_T_4" function="internal">
        <lane id=":EL_north_T_4_0" index="0" disallow="pedestrian bicycle" speed="9.63" length="21.03" width="3.20" shape="286.60,576.60 285.92,583.16 283.86,587.85 280.44,590.66 275.65,591.60"/>
    </edge>
    <edge id=":EL_north_T_5" function="internal">
        <lane id=":EL_north_T_5_0" index="0" disallow="pedestrian bicycle" speed="7.38" length="7.89" width="3.20" shape="274.10,585.20 276.77,584.66 278.68,583.05 279.72,580.59"/>
    </edge>
    <edge id=":EL_north_T_6" function="internal">
        <lane id=":EL_north_T_6_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="274.10,585.20 295.90,585.20"/>
        <lane id=":EL_north_T_6_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="274.10,588.40 295.90,588.40"/>
    </edge>
    <edge id=":EL_north_T_9" function="internal">
        <lane id=":EL_north_T_9_0" index="0" disallow="pedestrian bicycle" speed="7.38" length="4.03" width="3.20" shape="279.72,580.59 279.82,580.36 280.20,576.60"/>
    </edge>
    <edge id=":EL_north_T_c0" function="crossing" crossingEdges="EL_north_T_J3_5 J3_5_EL_north_T">
        <lane id=":EL_north_T_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="293.90,583.60 293.90,596.40" outlineShape="295.90,583.60 295.90,596.40 291.90,596.40 291.90,580.49 292.53,581.85 293.40,582.82 294.53,583.41"/>
    </edge>
    <edge id=":EL_north_T_c1" function="crossing" crossingEdges="EL_north_T_EL_north_top EL_north_top_EL_north_T">
        <lane id=":EL_north_T_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="278.60,578.59,-0.14 291.40,578.59,-0.14" outlineShape="278.60,576.59,-0.14 291.40,576.59,-0.14 291.53,578.74 291.90,580.49 291.95,580.59 291.95,580.59,-0.14 278.05,580.59,-0.14 278.05,580.60 278.10,580.49 278.47,578.74"/>
    </edge>
    <edge id=":EL_north_T_c2" function="crossing" crossingEdges="EL_north_T_J2_5 J2_5_EL_north_T">
        <lane id=":EL_north_T_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.89" width="4.00" shape="277.65,596.40 276.10,583.60" outlineShape="275.66,596.64 274.11,583.84 274.11,583.74 274.11,583.84 275.47,583.41 276.60,582.82 277.47,581.85 277.81,581.11 279.64,596.16 275.65,596.52 275.65,598.90 295.90,598.90 295.90,596.40 291.90,596.40 279.64,596.16"/>
    </edge>
    <edge id=":EL_north_T_w0" function="walkingarea">
        <lane id=":EL_north_T_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.97" width="4.00" shape="279.64,596.16 275.66,596.64 275.65,596.40 275.65,598.90 295.90,598.90 295.90,596.40 291.90,596.40"/>
    </edge>
    <edge id=":EL_north_T_w1" function="walkingarea">
        <lane id=":EL_north_T_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.60" width="4.00" shape="295.90,583.60 295.90,581.10 291.40,576.59,-0.14 291.53,578.74 291.90,580.49 292.53,581.85 293.40,582.82 294.53,583.41"/>
    </edge>
    <edge id=":EL_north_T_w2" function="walkingarea">
        <lane id=":EL_north_T_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.60" width="4.00" shape="278.60,576.59,-0.14 274.10,581.10 274.10,583.60 274.11,583.84 275.47,583.41 276.60,582.82 277.47,581.85 278.10,580.49 278.47,578.74"/>
    </edge>
    <edge id=":EL_north_T_J2_5_bay_0" function="internal">
        <lane id=":EL_north_T_J2_5_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.81" width="3.20" shape="275.45,594.80 271.70,595.30 269.23,596.40 266.75,597.50 263.00,598.00"/>
        <lane id=":EL_north_T_J2_5_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="12.81" width="3.20" shape="275.45,591.60 271.70,592.10 269.23,593.20 266.75,594.30 263.00,594.80"/>
        <lane id=":EL_north_T_J2_5_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="12.81" width="3.20" shape="275.45,591.60 263.00,591.60"/>
    </edge>
    <edge id=":EL_north_T_J2_5_bay_w0" function="walkingarea">
        <lane id=":EL_north_T_J2_5_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.85" width="2.50" shape="263.00,599.60 263.00,602.10 275.45,598.90 275.45,596.40 272.74,596.64 270.79,597.23 269.23,598.00 267.66,598.77 265.71,599.36"/>
    </edge>
    <edge id=":EL_north_top_0" function="internal">
        <lane id=":EL_north_top_0_0" index="0" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="280.20,480.00,7.00 280.20,480.00,7.00"/>
        <lane id=":EL_north_top_0_1" index="1" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="283.40,480.00,7.00 283.40,480.00,7.00"/>
    </edge>
    <edge id=":EL_north_top_2" function="internal">
        <lane id=":EL_north_top_2_0" index="0" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="289.80,480.00,7.00 289.80,480.00,7.00"/>
        <lane id=":EL_north_top_2_1" index="1" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="286.60,480.00,7.00 286.60,480.00,7.00"/>
    </edge>
    <edge id=":EL_south_T_0" function="internal">
        <lane id=":EL_south_T_0_0" index="0" disallow="pedestrian bicycle" speed="7.38" length="11.92" width="3.20" shape="280.20,13.40 279.82,9.64 278.67,6.95 276.77,5.34 274.10,4.80"/>
    </edge>
    <edge id=":EL_south_T_1" function="internal">
        <lane id=":EL_south_T_1_0" index="0" disallow="pedestrian bicycle" speed="9.63" length="21.03" width="3.20" shape="283.40,13.40 284.08,6.84 286.14,2.15 289.56,-0.66 294.35,-1.60"/>
    </edge>
    <edge id=":EL_south_T_2" function="internal">
        <lane id=":EL_south_T_2_0" index="0" disallow="pedestrian bicycle" speed="7.38" length="7.89" width="3.20" shape="295.90,4.80 293.23,5.34 291.32,6.95 290.28,9.41"/>
    </edge>
    <edge id=":EL_south_T_3" function="internal">
        <lane id=":EL_south_T_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="295.90,4.80 274.10,4.80"/>
        <lane id=":EL_south_T_3_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" width="3.20" shape="295.90,1.60 274.10,1.60"/>
    </edge>
    <edge id=":EL_south_T_8" function="internal">
        <lane id=":EL_south_T_8_0" index="0" disallow="pedestrian bicycle" speed="7.38" length="4.03" width="3.20" shape="290.28,9.41 290.18,9.64 289.80,13.40"/>
    </edge>
    <edge id=":EL_south_T_5" function="internal">
        <lane id=":EL_south_T_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.25" width="3.20" shape="274.10,-4.80 294.35,-4.80"/>
        <lane id=":EL_south_T_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.25" width="3.20" shape="274.10,-1.60 294.35,-1.60"/>
    </edge>
    <edge id=":EL_south_T_7" function="internal">
        <lane id=":EL_south_T_7_0" index="0" disallow="pedestrian bicycle" speed="9.89" length="4.22" width="3.20" shape="274.10,-1.60 278.26,-0.89"/>
    </edge>
    <edge id=":EL_south_T_9" function="internal">
        <lane id=":EL_south_T_9_0" index="0" disallow="pedestrian bicycle" speed="9.89" length="17.99" width="3.20" shape="278.26,-0.89 279.57,-0.66 283.48,2.15 285.82,6.84 286.60,13.40"/>
    </edge>
    <edge id=":EL_south_T_c0" function="crossing" crossingEdges="EL_south_T_EL_south_top EL_south_top_EL_south_T">
        <lane id=":EL_south_T_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="291.40,11.41,-0.14 278.60,11.41,-0.14" outlineShape="291.40,13.41,-0.14 278.60,13.41,-0.14 278.47,11.26 278.10,9.51 278.05,9.41 278.05,9.41,-0.14 291.95,9.41,-0.14 291.95,9.40 291.90,9.51 291.53,11.26"/>
    </edge>
    <edge id=":EL_south_T_c1" function="crossing" crossingEdges="EL_south_T_J3_0 J3_0_EL_south_T">
        <lane id=":EL_south_T_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.89" width="4.00" shape="292.35,-6.40 293.90,6.40" outlineShape="294.34,-6.64 295.89,6.16 295.89,6.26 295.89,6.16 294.53,6.59 293.40,7.18 292.53,8.15 292.19,8.89 290.36,-6.16 294.35,-6.52 294.35,-8.90 274.10,-8.90 274.10,-6.40 278.10,-6.40 290.36,-6.16"/>
    </edge>
    <edge id=":EL_south_T_c2" function="crossing" crossingEdges="EL_south_T_J2_0 J2_0_EL_south_T">
        <lane id=":EL_south_T_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="276.10,6.40 276.10,-6.40" outlineShape="274.10,6.50 274.10,-6.50 278.10,-6.40 278.10,9.51 277.47,8.15 276.60,7.18 275.47,6.59"/>
    </edge>
    <edge id=":EL_south_T_w0" function="walkingarea">
        <lane id=":EL_south_T_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.60" width="4.00" shape="291.40,13.41,-0.14 295.90,8.90 295.90,6.40 295.89,6.16 294.53,6.59 293.40,7.18 292.53,8.15 291.90,9.51 291.53,11.26"/>
    </edge>
    <edge id=":EL_south_T_w1" function="walkingarea">
        <lane id=":EL_south_T_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.97" width="4.00" shape="290.36,-6.16 294.34,-6.64 294.35,-6.40 294.35,-8.90 274.10,-8.90 274.10,-6.40 278.10,-6.40"/>
    </edge>
    <edge id=":EL_south_T_w2" function="walkingarea">
        <lane id=":EL_south_T_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.60" width="4.00" shape="274.10,6.40 274.10,8.90 278.60,13.41,-0.14 278.47,11.26 278.10,9.51 277.47,8.15 276.60,7.18 275.47,6.59"/>
    </edge>
    <edge id=":EL_south_T_J3_0_bay_0" function="internal">
        <lane id=":EL_south_T_J3_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.81" width="3.20" shape="294.55,-4.80 298.30,-5.30 300.77,-6.40 303.25,-7.50 307.00,-8.00"/>
        <lane id=":EL_south_T_J3_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="12.81" width="3.20" shape="294.55,-1.60 298.30,-2.10 300.77,-3.20 303.25,-4.30 307.00,-4.80"/>
        <lane id=":EL_south_T_J3_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="12.81" width="3.20" shape="294.55,-1.60 307.00,-1.60"/>
    </edge>
    <edge id=":EL_south_T_J3_0_bay_w0" function="walkingarea">
        <lane id=":EL_south_T_J3_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.85" width="2.50" shape="307.00,-9.60 307.00,-12.10 294.55,-8.90 294.55,-6.40 297.26,-6.64 299.21,-7.23 300.77,-8.00 302.34,-8.77 304.29,-9.36"/>
    </edge>
    <edge id=":EL_south_top_0" function="internal">
        <lane id=":EL_south_top_0_0" index="0" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="280.20,110.00,7.00 280.20,110.00,7.00"/>
        <lane id=":EL_south_top_0_1" index="1" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="283.40,110.00,7.00 283.40,110.00,7.00"/>
    </edge>
    <edge id=":EL_south_top_2" function="internal">
        <lane id=":EL_south_top_2_0" index="0" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="289.80,110.00,7.00 289.80,110.00,7.00"/>
        <lane id=":EL_south_top_2_1" index="1" disallow="pedestrian bicycle" speed="15.97" length="0.10" width="3.20" shape="286.60,110.00,7.00 286.60,110.00,7.00"/>
    </edge>
    <edge id=":J0_0_0" function="internal">
        <lane id=":J0_0_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="-4.80,8.90 -3.94,2.91 -1.37,-1.37 2.91,-3.94 8.90,-4.80"/>
        <lane id=":J0_0_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="-1.60,8.90 -0.94,4.31 1.03,1.03 4.31,-0.94 8.90,-1.60"/>
    </edge>
    <edge id=":J0_0_2" function="internal">
        <lane id=":J0_0_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="8.90,4.80 8.20,4.90"/>
        <lane id=":J0_0_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="8.90,1.60 5.71,2.06 3.42,3.43 2.54,4.90"/>
    </edge>
    <edge id=":J0_0_4" function="internal">
        <lane id=":J0_0_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="8.20,4.90 7.11,5.06 5.82,5.83 5.06,7.11 4.80,8.90"/>
        <lane id=":J0_0_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="2.54,4.90 2.06,5.71 1.60,8.90"/>
    </edge>
    <edge id=":J0_0_c0" function="crossing" crossingEdges="J0_0_J0_1 J0_1_J0_0">
        <lane id=":J0_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,6.90 -6.40,6.90" outlineShape="6.50,8.90 -6.50,8.90 -6.60,8.90 -6.40,8.90 -6.04,4.90 -6.40,4.90 6.40,4.90 8.54,6.43 8.14,6.47 7.51,6.68 7.03,7.03 6.68,7.51 6.47,8.14"/>
    </edge>
    <edge id=":J0_0_w0" function="walkingarea">
        <lane id=":J0_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="8.90,-6.40 8.90,-8.90 3.46,-8.41 -0.99,-6.92 -4.45,-4.45 -6.92,-0.99 -8.41,3.46 -8.90,8.90 -6.40,8.90 -5.98,4.23 -4.70,0.40 -2.57,-2.58 0.40,-4.70 4.23,-5.98"/>
    </edge>
    <edge id=":J0_0_w1" function="walkingarea">
        <lane id=":J0_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="6.40,8.90 8.90,8.90 8.90,6.40 8.14,6.47 7.51,6.68 7.03,7.03 6.68,7.51 6.47,8.14"/>
    </edge>
    <edge id=":J0_1_0" function="internal">
        <lane id=":J0_1_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="-4.80,139.70 -4.80,120.30"/>
        <lane id=":J0_1_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="-1.60,139.70 -1.60,120.30"/>
    </edge>
    <edge id=":J0_1_2" function="internal">
        <lane id=":J0_1_2_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="-1.60,139.70 -0.88,135.93"/>
    </edge>
    <edge id=":J0_1_8" function="internal">
        <lane id=":J0_1_8_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="-0.88,135.93 -0.66,134.76 2.15,131.22 6.84,129.11 13.40,128.40"/>
    </edge>
    <edge id=":J0_1_3" function="internal">
        <lane id=":J0_1_3_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="13.40,131.60 9.64,132.11 6.95,133.62 5.34,136.16 4.80,139.70"/>
    </edge>
    <edge id=":J0_1_4" function="internal">
        <lane id=":J0_1_4_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="13.40,131.60 6.84,130.89 2.15,128.77 -0.66,125.24 -1.60,120.30"/>
    </edge>
    <edge id=":J0_1_5" function="internal">
        <lane id=":J0_1_5_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="4.80,120.30 5.34,123.84 6.95,126.38 9.40,127.76"/>
    </edge>
    <edge id=":J0_1_6" function="internal">
        <lane id=":J0_1_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="4.80,120.30 4.80,139.70"/>
        <lane id=":J0_1_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="1.60,120.30 1.60,139.70"/>
    </edge>
    <edge id=":J0_1_9" function="internal">
        <lane id=":J0_1_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="9.40,127.76 9.64,127.89 13.40,128.40"/>
    </edge>
    <edge id=":J0_1_c0" function="crossing" crossingEdges="J0_1_J0_2 J0_2_J0_1">
        <lane id=":J0_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,137.70 -6.40,137.70" outlineShape="6.50,139.70 -6.50,139.70 -6.40,135.70 7.48,135.70 7.18,136.09 6.59,137.71"/>
    </edge>
    <edge id=":J0_1_c1" function="crossing" crossingEdges="J0_1_J1_1 J1_1_J0_1">
        <lane id=":J0_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.40,126.80 11.40,133.20" outlineShape="13.40,126.70 13.40,133.30 11.26,133.38 9.51,133.92 9.40,134.00 9.40,126.00 9.51,126.08 11.26,126.62"/>
    </edge>
    <edge id=":J0_1_c2" function="crossing" crossingEdges="J0_1_J0_0 J0_0_J0_1">
        <lane id=":J0_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,122.30 6.40,122.30" outlineShape="-6.50,120.30 6.50,120.30 6.59,122.29 7.18,123.91 7.48,124.30 -6.40,124.30"/>
    </edge>
    <edge id=":J0_1_w0" function="walkingarea">
        <lane id=":J0_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="-6.40,124.30 -6.40,120.30 -8.90,120.30 -8.90,139.70 -6.40,139.70 -6.40,135.70"/>
    </edge>
    <edge id=":J0_1_w1" function="walkingarea">
        <lane id=":J0_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="6.40,139.70 8.90,139.70 13.40,135.20 13.40,133.20 11.26,133.38 9.51,133.92 8.15,134.82 7.18,136.09 6.59,137.71"/>
    </edge>
    <edge id=":J0_1_w2" function="walkingarea">
        <lane id=":J0_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="13.40,126.80 13.40,124.80 8.90,120.30 6.40,120.30 6.59,122.29 7.18,123.91 8.15,125.18 9.51,126.08 11.26,126.62"/>
    </edge>
    <edge id=":J0_2_0" function="internal">
        <lane id=":J0_2_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="-8.00,256.60 -7.50,247.66 -6.40,241.57 -5.30,235.49 -4.80,226.60"/>
        <lane id=":J0_2_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="-4.80,256.60 -4.30,247.66 -3.20,241.57 -2.10,235.49 -1.60,226.60"/>
    </edge>
    <edge id=":J0_2_2" function="internal">
        <lane id=":J0_2_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="-1.60,256.60 -0.89,250.60"/>
    </edge>
    <edge id=":J0_2_8" function="internal">
        <lane id=":J0_2_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="-0.89,250.60 -0.66,248.64 2.15,242.95 6.84,239.54 13.40,238.40"/>
    </edge>
    <edge id=":J0_2_3" function="internal">
        <lane id=":J0_2_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="13.40,248.00 9.64,248.54 6.95,250.15 5.48,252.60"/>
    </edge>
    <edge id=":J0_2_4" function="internal">
        <lane id=":J0_2_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="13.40,241.60 6.84,240.66 2.15,237.85 -0.66,233.16 -1.03,230.60"/>
    </edge>
    <edge id=":J0_2_9" function="internal">
        <lane id=":J0_2_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="5.48,252.60 5.34,252.84 4.80,256.60"/>
    </edge>
    <edge id=":J0_2_10" function="internal">
        <lane id=":J0_2_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="-1.03,230.60 -1.60,226.60"/>
    </edge>
    <edge id=":J0_2_5" function="internal">
        <lane id=":J0_2_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="4.80,226.60 5.34,230.36 6.95,233.05 9.40,234.52"/>
    </edge>
    <edge id=":J0_2_6" function="internal">
        <lane id=":J0_2_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="4.80,226.60 4.80,256.60"/>
        <lane id=":J0_2_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="1.60,226.60 1.60,256.60"/>
    </edge>
    <edge id=":J0_2_11" function="internal">
        <lane id=":J0_2_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="9.40,234.52 9.64,234.66 13.40,235.20"/>
    </edge>
    <edge id=":J0_2_c0" function="crossing" crossingEdges="J0_2_J0_3 J0_3_J0_2.L">
        <lane id=":J0_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="6.40,254.60 -9.60,254.60" outlineShape="6.50,256.60 -9.70,256.60 -9.45,252.60 7.26,252.60 7.18,252.71 6.59,254.46"/>
    </edge>
    <edge id=":J0_2_c1" function="crossing" crossingEdges="J0_2_J1_2 J1_2_J0_2.L">
        <lane id=":J0_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="11.40,233.60 11.40,249.60" outlineShape="13.40,233.50 13.40,249.70 11.26,249.79 9.51,250.38 9.40,250.46 9.40,232.74 9.51,232.82 11.26,233.41"/>
    </edge>
    <edge id=":J0_2_c2" function="crossing" crossingEdges="J0_2_J0_1 J0_1_J0_2">
        <lane id=":J0_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,228.60 6.40,228.60" outlineShape="-6.50,226.60 6.50,226.60 6.59,228.74 7.18,230.49 7.26,230.60 -6.55,230.60"/>
    </edge>
    <edge id=":J0_2_w0" function="walkingarea">
        <lane id=":J0_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="-6.40,226.60 -8.90,226.60 -12.10,256.60 -9.60,256.60 -9.36,250.19 -8.77,245.47 -8.00,241.60 -7.23,237.73 -6.64,233.01"/>
    </edge>
    <edge id=":J0_2_w1" function="walkingarea">
        <lane id=":J0_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="6.40,256.60 8.90,256.60 13.40,252.10 13.40,249.60 11.26,249.79 9.51,250.38 8.15,251.35 7.18,252.71 6.59,254.46"/>
    </edge>
    <edge id=":J0_2_w2" function="walkingarea">
        <lane id=":J0_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="13.40,233.60 13.40,231.10 8.90,226.60 6.40,226.60 6.59,228.74 7.18,230.49 8.15,231.85 9.51,232.82 11.26,233.41"/>
    </edge>
    <edge id=":J0_2_J1_2_bay_0" function="internal">
        <lane id=":J0_2_J1_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="53.00,235.20 57.21,234.70 60.00,233.60 62.79,232.50 67.00,232.00"/>
        <lane id=":J0_2_J1_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="53.00,238.40 57.21,237.90 60.00,236.80 62.79,235.70 67.00,235.20"/>
        <lane id=":J0_2_J1_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="53.00,238.40 67.00,238.40"/>
    </edge>
    <edge id=":J0_2_J1_2_bay_w0" function="walkingarea">
        <lane id=":J0_2_J1_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="67.00,230.40 67.00,227.90 53.00,231.10 53.00,233.60 56.03,233.36 58.23,232.77 60.00,232.00 61.77,231.23 63.97,230.64"/>
    </edge>
    <edge id=":J0_3_0" function="internal">
        <lane id=":J0_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="-4.80,359.70 -4.80,340.30"/>
        <lane id=":J0_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="-1.60,359.70 -1.60,340.30"/>
    </edge>
    <edge id=":J0_3_2" function="internal">
        <lane id=":J0_3_2_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="-1.60,359.70 -0.88,355.93"/>
    </edge>
    <edge id=":J0_3_8" function="internal">
        <lane id=":J0_3_8_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="-0.88,355.93 -0.66,354.76 2.15,351.23 6.84,349.11 13.40,348.40"/>
    </edge>
    <edge id=":J0_3_3" function="internal">
        <lane id=":J0_3_3_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="13.40,351.60 9.64,352.11 6.95,353.63 5.34,356.16 4.80,359.70"/>
    </edge>
    <edge id=":J0_3_4" function="internal">
        <lane id=":J0_3_4_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="13.40,351.60 6.84,350.89 2.15,348.78 -0.66,345.24 -1.60,340.30"/>
    </edge>
    <edge id=":J0_3_5" function="internal">
        <lane id=":J0_3_5_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="4.80,340.30 5.34,343.84 6.95,346.38 9.40,347.76"/>
    </edge>
    <edge id=":J0_3_6" function="internal">
        <lane id=":J0_3_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="4.80,340.30 4.80,359.70"/>
        <lane id=":J0_3_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="1.60,340.30 1.60,359.70"/>
    </edge>
    <edge id=":J0_3_9" function="internal">
        <lane id=":J0_3_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="9.40,347.76 9.64,347.89 13.40,348.40"/>
    </edge>
    <edge id=":J0_3_c0" function="crossing" crossingEdges="J0_3_J0_4 J0_4_J0_3">
        <lane id=":J0_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,357.70 -6.40,357.70" outlineShape="6.50,359.70 -6.50,359.70 -6.40,355.70 7.48,355.70 7.18,356.09 6.59,357.71"/>
    </edge>
    <edge id=":J0_3_c1" function="crossing" crossingEdges="J0_3_J1_3 J1_3_J0_3">
        <lane id=":J0_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.40,346.80 11.40,353.20" outlineShape="13.40,346.80 13.40,353.20 11.26,353.38 9.51,353.92 9.40,354.00 9.40,346.00 9.51,346.08 11.26,346.62"/>
    </edge>
    <edge id=":J0_3_c2" function="crossing" crossingEdges="J0_3_J0_2 J0_2_J0_3">
        <lane id=":J0_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,342.30 6.40,342.30" outlineShape="-6.50,340.30 6.50,340.30 6.59,342.29 7.18,343.91 7.48,344.30 -6.40,344.30"/>
    </edge>
    <edge id=":J0_3_w0" function="walkingarea">
        <lane id=":J0_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="-6.40,344.30 -6.40,340.30 -8.90,340.30 -8.90,359.70 -6.40,359.70 -6.40,355.70"/>
    </edge>
    <edge id=":J0_3_w1" function="walkingarea">
        <lane id=":J0_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="6.40,359.70 8.90,359.70 13.40,355.20 13.40,353.20 11.26,353.38 9.51,353.92 8.15,354.83 7.18,356.09 6.59,357.71"/>
    </edge>
    <edge id=":J0_3_w2" function="walkingarea">
        <lane id=":J0_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="13.40,346.80 13.40,344.80 8.90,340.30 6.40,340.30 6.59,342.29 7.18,343.91 8.15,345.17 9.51,346.08 11.26,346.62"/>
    </edge>
    <edge id=":J0_3_J0_2_bay_0" function="internal">
        <lane id=":J0_3_J0_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-4.80,297.00 -5.30,292.79 -6.40,290.00 -7.50,287.21 -8.00,283.00"/>
        <lane id=":J0_3_J0_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,297.00 -2.10,292.79 -3.20,290.00 -4.30,287.21 -4.80,283.00"/>
        <lane id=":J0_3_J0_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,297.00 -1.60,283.00"/>
    </edge>
    <edge id=":J0_3_J0_2_bay_w0" function="walkingarea">
        <lane id=":J0_3_J0_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="-9.60,283.00 -12.10,283.00 -8.90,297.00 -6.40,297.00 -6.64,293.97 -7.23,291.77 -8.00,290.00 -8.77,288.23 -9.36,286.03"/>
    </edge>
    <edge id=":J0_4_0" function="internal">
        <lane id=":J0_4_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="-8.00,476.60 -7.50,467.66 -6.40,461.57 -5.30,455.49 -4.80,446.60"/>
        <lane id=":J0_4_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="-4.80,476.60 -4.30,467.66 -3.20,461.57 -2.10,455.49 -1.60,446.60"/>
    </edge>
    <edge id=":J0_4_2" function="internal">
        <lane id=":J0_4_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="-1.60,476.60 -0.89,470.60"/>
    </edge>
    <edge id=":J0_4_8" function="internal">
        <lane id=":J0_4_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="-0.89,470.60 -0.66,468.64 2.15,462.95 6.84,459.54 13.40,458.40"/>
    </edge>
    <edge id=":J0_4_3" function="internal">
        <lane id=":J0_4_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="13.40,468.00 9.64,468.54 6.95,470.15 5.48,472.60"/>
    </edge>
    <edge id=":J0_4_4" function="internal">
        <lane id=":J0_4_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="13.40,461.60 6.84,460.66 2.15,457.85 -0.66,453.16 -1.03,450.60"/>
    </edge>
    <edge id=":J0_4_9" function="internal">
        <lane id=":J0_4_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="5.48,472.60 5.34,472.84 4.80,476.60"/>
    </edge>
    <edge id=":J0_4_10" function="internal">
        <lane id=":J0_4_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="-1.03,450.60 -1.60,446.60"/>
    </edge>
    <edge id=":J0_4_5" function="internal">
        <lane id=":J0_4_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="4.80,446.60 5.34,450.36 6.95,453.05 9.40,454.52"/>
    </edge>
    <edge id=":J0_4_6" function="internal">
        <lane id=":J0_4_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="4.80,446.60 4.80,476.60"/>
        <lane id=":J0_4_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="1.60,446.60 1.60,476.60"/>
    </edge>
    <edge id=":J0_4_11" function="internal">
        <lane id=":J0_4_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="9.40,454.52 9.64,454.66 13.40,455.20"/>
    </edge>
    <edge id=":J0_4_c0" function="crossing" crossingEdges="J0_4_J0_5 J0_5_J0_4.L">
        <lane id=":J0_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="6.40,474.60 -9.60,474.60" outlineShape="6.50,476.60 -9.70,476.60 -9.45,472.60 7.26,472.60 7.18,472.71 6.59,474.46"/>
    </edge>
    <edge id=":J0_4_c1" function="crossing" crossingEdges="J0_4_J1_4 J1_4_J0_4.L">
        <lane id=":J0_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="11.40,453.60 11.40,469.60" outlineShape="13.40,453.60 13.40,469.60 11.26,469.79 9.51,470.38 9.40,470.46 9.40,452.74 9.51,452.82 11.26,453.41"/>
    </edge>
    <edge id=":J0_4_c2" function="crossing" crossingEdges="J0_4_J0_3 J0_3_J0_4">
        <lane id=":J0_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,448.60 6.40,448.60" outlineShape="-6.50,446.60 6.50,446.60 6.59,448.74 7.18,450.49 7.26,450.60 -6.55,450.60"/>
    </edge>
    <edge id=":J0_4_w0" function="walkingarea">
        <lane id=":J0_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="-6.40,446.60 -8.90,446.60 -12.10,476.60 -9.60,476.60 -9.36,470.19 -8.77,465.47 -8.00,461.60 -7.23,457.73 -6.64,453.01"/>
    </edge>
    <edge id=":J0_4_w1" function="walkingarea">
        <lane id=":J0_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="6.40,476.60 8.90,476.60 13.40,472.10 13.40,469.60 11.26,469.79 9.51,470.38 8.15,471.35 7.18,472.71 6.59,474.46"/>
    </edge>
    <edge id=":J0_4_w2" function="walkingarea">
        <lane id=":J0_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="13.40,453.60 13.40,451.10 8.90,446.60 6.40,446.60 6.59,448.74 7.18,450.49 8.15,451.85 9.51,452.82 11.26,453.41"/>
    </edge>
    <edge id=":J0_4_J1_4_bay_0" function="internal">
        <lane id=":J0_4_J1_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="53.00,455.20 57.21,454.70 60.00,453.60 62.79,452.50 67.00,452.00"/>
        <lane id=":J0_4_J1_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="53.00,458.40 57.21,457.90 60.00,456.80 62.79,455.70 67.00,455.20"/>
        <lane id=":J0_4_J1_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="53.00,458.40 67.00,458.40"/>
    </edge>
    <edge id=":J0_4_J1_4_bay_w0" function="walkingarea">
        <lane id=":J0_4_J1_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="67.00,450.40 67.00,447.90 63.97,448.14 61.77,448.73 60.00,449.50 58.23,450.27 56.03,450.86 53.00,451.10 53.00,453.60 56.03,453.36 58.23,452.77 60.00,452.00 61.77,451.23 63.97,450.64"/>
    </edge>
    <edge id=":J0_5_0" function="internal">
        <lane id=":J0_5_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="8.90,594.80 2.91,593.94 -1.37,591.38 -3.94,587.09 -4.80,581.10"/>
        <lane id=":J0_5_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="8.90,591.60 4.31,590.94 1.03,588.98 -0.94,585.69 -1.60,581.10"/>
    </edge>
    <edge id=":J0_5_2" function="internal">
        <lane id=":J0_5_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="4.80,581.10 4.90,581.80"/>
        <lane id=":J0_5_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="1.60,581.10 2.06,584.29 3.43,586.58 4.90,587.46"/>
    </edge>
    <edge id=":J0_5_4" function="internal">
        <lane id=":J0_5_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="4.90,581.80 5.06,582.89 5.83,584.17 7.11,584.94 8.90,585.20"/>
        <lane id=":J0_5_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="4.90,587.46 5.71,587.94 8.90,588.40"/>
    </edge>
    <edge id=":J0_5_c0" function="crossing" crossingEdges="J0_5_J1_5 J1_5_J0_5">
        <lane id=":J0_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.90,583.60 6.90,596.40" outlineShape="8.90,583.60 8.90,596.40 4.90,596.04 4.90,596.40 4.90,583.60 6.43,581.46 6.47,581.86 6.68,582.49 7.03,582.98 7.51,583.32 8.14,583.53"/>
    </edge>
    <edge id=":J0_5_w0" function="walkingarea">
        <lane id=":J0_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="-6.40,581.10 -8.90,581.10 -8.41,586.54 -6.92,590.99 -4.45,594.45 -0.99,596.92 3.46,598.41 8.90,598.90 8.90,596.40 4.23,595.98 0.40,594.70 -2.58,592.57 -4.70,589.60 -5.98,585.78"/>
    </edge>
    <edge id=":J0_5_w1" function="walkingarea">
        <lane id=":J0_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="8.90,583.60 8.90,581.10 6.40,581.10 6.47,581.86 6.68,582.49 7.03,582.98 7.51,583.32 8.14,583.53"/>
    </edge>
    <edge id=":J0_5_J0_4_bay_0" function="internal">
        <lane id=":J0_5_J0_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-4.80,517.00 -5.30,512.79 -6.40,510.00 -7.50,507.21 -8.00,503.00"/>
        <lane id=":J0_5_J0_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,517.00 -2.10,512.79 -3.20,510.00 -4.30,507.21 -4.80,503.00"/>
        <lane id=":J0_5_J0_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,517.00 -1.60,503.00"/>
    </edge>
    <edge id=":J0_5_J0_4_bay_w0" function="walkingarea">
        <lane id=":J0_5_J0_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="-9.60,503.00 -12.10,503.00 -8.90,517.00 -6.40,517.00 -6.64,513.97 -7.23,511.77 -8.00,510.00 -8.77,508.23 -9.36,506.03"/>
    </edge>
    <edge id=":J1_0_0" function="internal">
        <lane id=":J1_0_0_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="108.40,13.40 107.89,9.64 106.38,6.95 103.84,5.34 100.30,4.80"/>
    </edge>
    <edge id=":J1_0_1" function="internal">
        <lane id=":J1_0_1_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="108.40,13.40 109.11,6.84 111.23,2.15 114.76,-0.66 119.70,-1.60"/>
    </edge>
    <edge id=":J1_0_2" function="internal">
        <lane id=":J1_0_2_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="119.70,4.80 116.16,5.34 113.62,6.95 112.24,9.40"/>
    </edge>
    <edge id=":J1_0_3" function="internal">
        <lane id=":J1_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="119.70,4.80 100.30,4.80"/>
        <lane id=":J1_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="119.70,1.60 100.30,1.60"/>
    </edge>
    <edge id=":J1_0_8" function="internal">
        <lane id=":J1_0_8_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="112.24,9.40 112.11,9.64 111.60,13.40"/>
    </edge>
    <edge id=":J1_0_5" function="internal">
        <lane id=":J1_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="100.30,-4.80 119.70,-4.80"/>
        <lane id=":J1_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="100.30,-1.60 119.70,-1.60"/>
    </edge>
    <edge id=":J1_0_7" function="internal">
        <lane id=":J1_0_7_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="100.30,-1.60 104.07,-0.88"/>
    </edge>
    <edge id=":J1_0_9" function="internal">
        <lane id=":J1_0_9_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="104.07,-0.88 105.24,-0.66 108.78,2.15 110.89,6.84 111.60,13.40"/>
    </edge>
    <edge id=":J1_0_c0" function="crossing" crossingEdges="J1_0_J1_1 J1_1_J1_0">
        <lane id=":J1_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.20,11.40 106.80,11.40" outlineShape="113.30,13.40 106.70,13.40 106.62,11.26 106.08,9.51 106.00,9.40 114.00,9.40 113.92,9.51 113.38,11.26"/>
    </edge>
    <edge id=":J1_0_c1" function="crossing" crossingEdges="J1_0_J2_0 J2_0_J1_0">
        <lane id=":J1_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="117.70,-6.40 117.70,6.40" outlineShape="119.70,-6.50 119.70,6.50 117.71,6.59 116.09,7.18 115.70,7.48 115.70,-6.40"/>
    </edge>
    <edge id=":J1_0_c2" function="crossing" crossingEdges="J1_0_J0_0 J0_0_J1_0">
        <lane id=":J1_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="102.30,6.40 102.30,-6.40" outlineShape="100.30,6.50 100.30,-6.50 104.30,-6.40 104.30,7.48 103.91,7.18 102.29,6.59"/>
    </edge>
    <edge id=":J1_0_w0" function="walkingarea">
        <lane id=":J1_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="100.30,6.40 100.30,8.90 104.80,13.40 106.80,13.40 106.62,11.26 106.08,9.51 105.18,8.15 103.91,7.18 102.29,6.59"/>
    </edge>
    <edge id=":J1_0_w1" function="walkingarea">
        <lane id=":J1_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="113.20,13.40 115.20,13.40 119.70,8.90 119.70,6.40 117.71,6.59 116.09,7.18 114.83,8.15 113.92,9.51 113.38,11.26"/>
    </edge>
    <edge id=":J1_0_w2" function="walkingarea">
        <lane id=":J1_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="115.70,-6.40 119.70,-6.40 119.70,-8.90 100.30,-8.90 100.30,-6.40 104.30,-6.40"/>
    </edge>
    <edge id=":J1_0_J2_0_bay_0" function="internal">
        <lane id=":J1_0_J2_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,-4.80 167.21,-5.30 170.00,-6.40 172.79,-7.50 177.00,-8.00"/>
        <lane id=":J1_0_J2_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,-1.60 167.21,-2.10 170.00,-3.20 172.79,-4.30 177.00,-4.80"/>
        <lane id=":J1_0_J2_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,-1.60 177.00,-1.60"/>
    </edge>
    <edge id=":J1_0_J2_0_bay_w0" function="walkingarea">
        <lane id=":J1_0_J2_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="177.00,-9.60 177.00,-12.10 163.00,-8.90 163.00,-6.40 166.03,-6.64 168.23,-7.23 170.00,-8.00 171.77,-8.77 173.97,-9.36"/>
    </edge>
    <edge id=":J1_1_0" function="internal">
        <lane id=":J1_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="108.40,140.20 107.86,136.44 106.25,133.75 103.56,132.14 99.80,131.60"/>
    </edge>
    <edge id=":J1_1_1" function="internal">
        <lane id=":J1_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="108.40,140.20 108.40,119.80"/>
    </edge>
    <edge id=":J1_1_2" function="internal">
        <lane id=":J1_1_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="108.40,140.20 109.14,135.04 111.35,131.35 115.04,129.14 120.20,128.40"/>
    </edge>
    <edge id=":J1_1_3" function="internal">
        <lane id=":J1_1_3_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="120.20,131.60 116.44,132.14 113.75,133.75 112.14,136.44 111.60,140.20"/>
    </edge>
    <edge id=":J1_1_4" function="internal">
        <lane id=":J1_1_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="120.20,131.60 99.80,131.60"/>
    </edge>
    <edge id=":J1_1_5" function="internal">
        <lane id=":J1_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="120.20,131.60 115.04,130.86 111.35,128.65 109.14,124.96 108.40,119.80"/>
    </edge>
    <edge id=":J1_1_6" function="internal">
        <lane id=":J1_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="111.60,119.80 112.14,123.56 113.75,126.25 116.44,127.86 120.20,128.40"/>
    </edge>
    <edge id=":J1_1_7" function="internal">
        <lane id=":J1_1_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="111.60,119.80 111.60,140.20"/>
    </edge>
    <edge id=":J1_1_8" function="internal">
        <lane id=":J1_1_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="111.60,119.80 110.86,124.96 108.65,128.65 104.96,130.86 99.80,131.60"/>
    </edge>
    <edge id=":J1_1_9" function="internal">
        <lane id=":J1_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="99.80,128.40 103.56,127.86 106.25,126.25 107.86,123.56 108.40,119.80"/>
    </edge>
    <edge id=":J1_1_10" function="internal">
        <lane id=":J1_1_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="99.80,128.40 120.20,128.40"/>
    </edge>
    <edge id=":J1_1_11" function="internal">
        <lane id=":J1_1_11_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="99.80,128.40 104.96,129.14 108.65,131.35 110.86,135.04 111.60,140.20"/>
    </edge>
    <edge id=":J1_1_c0" function="crossing" crossingEdges="J1_1_J1_2 J1_2_J1_1">
        <lane id=":J1_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.20,138.20 106.80,138.20" outlineShape="113.30,140.20 106.70,140.20 106.61,138.06 106.02,136.31 105.94,136.20 114.06,136.20 113.98,136.31 113.39,138.06"/>
    </edge>
    <edge id=":J1_1_c1" function="crossing" crossingEdges="J1_1_J2_1 J2_1_J1_1">
        <lane id=":J1_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="118.20,126.80 118.20,133.20" outlineShape="120.20,126.70 120.20,133.30 118.06,133.39 116.31,133.98 116.20,134.06 116.20,125.94 116.31,126.02 118.06,126.61"/>
    </edge>
    <edge id=":J1_1_c2" function="crossing" crossingEdges="J1_1_J1_0 J1_0_J1_1">
        <lane id=":J1_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.80,121.80 113.20,121.80" outlineShape="106.70,119.80 113.30,119.80 113.39,121.94 113.98,123.69 114.06,123.80 105.94,123.80 106.02,123.69 106.61,121.94"/>
    </edge>
    <edge id=":J1_1_c3" function="crossing" crossingEdges="J1_1_J0_1 J0_1_J1_1">
        <lane id=":J1_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="101.80,133.20 101.80,126.80" outlineShape="99.80,133.30 99.80,126.70 101.94,126.61 103.69,126.02 103.80,125.94 103.80,134.06 103.69,133.98 101.94,133.39"/>
    </edge>
    <edge id=":J1_1_w0" function="walkingarea">
        <lane id=":J1_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="99.80,133.20 99.80,135.20 104.80,140.20 106.80,140.20 106.61,138.06 106.02,136.31 105.05,134.95 103.69,133.98 101.94,133.39"/>
    </edge>
    <edge id=":J1_1_w1" function="walkingarea">
        <lane id=":J1_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="113.20,140.20 115.20,140.20 120.20,135.20 120.20,133.20 118.06,133.39 116.31,133.98 114.95,134.95 113.98,136.31 113.39,138.06"/>
    </edge>
    <edge id=":J1_1_w2" function="walkingarea">
        <lane id=":J1_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="120.20,126.80 120.20,124.80 115.20,119.80 113.20,119.80 113.39,121.94 113.98,123.69 114.95,125.05 116.31,126.02 118.06,126.61"/>
    </edge>
    <edge id=":J1_1_w3" function="walkingarea">
        <lane id=":J1_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="106.80,119.80 104.80,119.80 99.80,124.80 99.80,126.80 101.94,126.61 103.69,126.02 105.05,125.05 106.02,123.69 106.61,121.94"/>
    </edge>
    <edge id=":J1_2_0" function="internal">
        <lane id=":J1_2_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="108.40,256.60 107.89,251.44 106.38,247.75 104.30,245.94"/>
    </edge>
    <edge id=":J1_2_1" function="internal">
        <lane id=":J1_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="108.40,256.60 108.40,223.40"/>
    </edge>
    <edge id=":J1_2_2" function="internal">
        <lane id=":J1_2_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="108.40,256.60 109.11,248.64"/>
    </edge>
    <edge id=":J1_2_14" function="internal">
        <lane id=":J1_2_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="104.30,245.94 103.84,245.54 100.30,244.80"/>
    </edge>
    <edge id=":J1_2_15" function="internal">
        <lane id=":J1_2_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="109.11,248.64 111.23,242.95 114.76,239.54 119.70,238.40"/>
    </edge>
    <edge id=":J1_2_3" function="internal">
        <lane id=":J1_2_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="119.70,248.00 116.16,248.54 113.62,250.15 112.24,252.60"/>
    </edge>
    <edge id=":J1_2_4" function="internal">
        <lane id=":J1_2_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="119.70,248.00 113.90,247.50 110.00,246.40 106.10,245.30 100.30,244.80"/>
        <lane id=":J1_2_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="119.70,244.80 113.90,244.30 110.00,243.20 106.10,242.10 100.30,241.60"/>
    </edge>
    <edge id=":J1_2_6" function="internal">
        <lane id=":J1_2_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="119.70,241.60 114.96,240.51"/>
    </edge>
    <edge id=":J1_2_16" function="internal">
        <lane id=":J1_2_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="112.24,252.60 112.11,252.84 111.60,256.60"/>
    </edge>
    <edge id=":J1_2_17" function="internal">
        <lane id=":J1_2_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="114.96,240.51 114.76,240.46 111.22,237.05 109.11,231.36 108.40,223.40"/>
    </edge>
    <edge id=":J1_2_7" function="internal">
        <lane id=":J1_2_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="111.60,223.40 112.11,228.56 113.62,232.25 115.70,234.06"/>
    </edge>
    <edge id=":J1_2_8" function="internal">
        <lane id=":J1_2_8_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="111.60,223.40 111.60,256.60"/>
    </edge>
    <edge id=":J1_2_9" function="internal">
        <lane id=":J1_2_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="111.60,223.40 110.89,231.36"/>
    </edge>
    <edge id=":J1_2_18" function="internal">
        <lane id=":J1_2_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="115.70,234.06 116.16,234.46 119.70,235.20"/>
    </edge>
    <edge id=":J1_2_19" function="internal">
        <lane id=":J1_2_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="110.89,231.36 108.77,237.05 105.24,240.46 100.30,241.60"/>
    </edge>
    <edge id=":J1_2_10" function="internal">
        <lane id=":J1_2_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="100.30,232.00 103.84,231.46 106.38,229.85 107.76,227.40"/>
    </edge>
    <edge id=":J1_2_11" function="internal">
        <lane id=":J1_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="100.30,232.00 106.10,232.50 110.00,233.60 113.90,234.70 119.70,235.20"/>
        <lane id=":J1_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="100.30,235.20 106.10,235.70 110.00,236.80 113.90,237.90 119.70,238.40"/>
    </edge>
    <edge id=":J1_2_13" function="internal">
        <lane id=":J1_2_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="100.30,238.40 105.04,239.49"/>
    </edge>
    <edge id=":J1_2_20" function="internal">
        <lane id=":J1_2_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="107.76,227.40 107.89,227.16 108.40,223.40"/>
    </edge>
    <edge id=":J1_2_21" function="internal">
        <lane id=":J1_2_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="105.04,239.49 105.24,239.54 108.78,242.95 110.89,248.64 111.60,256.60"/>
    </edge>
    <edge id=":J1_2_c0" function="crossing" crossingEdges="J1_2_J1_3 J1_3_J1_2">
        <lane id=":J1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.20,254.60 106.80,254.60" outlineShape="113.30,256.60 106.70,256.60 106.62,253.48 106.43,252.60 114.00,252.60 113.92,252.71 113.38,254.46"/>
    </edge>
    <edge id=":J1_2_c1" function="crossing" crossingEdges="J1_2_J2_2 J2_2_J1_2.L">
        <lane id=":J1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="117.70,233.60 117.70,249.60" outlineShape="119.70,233.50 119.70,249.70 117.71,249.79 116.09,250.38 115.70,250.68 115.70,232.03 116.09,232.47 117.71,233.32"/>
    </edge>
    <edge id=":J1_2_c2" function="crossing" crossingEdges="J1_2_J1_1 J1_1_J1_2">
        <lane id=":J1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.80,225.40 113.20,225.40" outlineShape="106.70,223.40 113.30,223.40 113.38,226.52 113.57,227.40 106.00,227.40 106.08,227.29 106.62,225.54"/>
    </edge>
    <edge id=":J1_2_c3" function="crossing" crossingEdges="J1_2_J0_2 J0_2_J1_2.L">
        <lane id=":J1_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="102.30,246.40 102.30,230.40" outlineShape="100.30,246.50 100.30,230.30 102.29,230.21 103.91,229.62 104.30,229.32 104.30,247.97 103.91,247.53 102.29,246.68"/>
    </edge>
    <edge id=":J1_2_w0" function="walkingarea">
        <lane id=":J1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="100.30,246.40 100.30,248.90 104.80,256.60 106.80,256.60 106.62,253.48 106.08,250.93 105.18,248.95 103.91,247.53 102.29,246.68"/>
    </edge>
    <edge id=":J1_2_w1" function="walkingarea">
        <lane id=":J1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="113.20,256.60 115.20,256.60 119.70,252.10 119.70,249.60 117.71,249.79 116.09,250.38 114.82,251.35 113.92,252.71 113.38,254.46"/>
    </edge>
    <edge id=":J1_2_w2" function="walkingarea">
        <lane id=":J1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="119.70,233.60 119.70,231.10 115.20,223.40 113.20,223.40 113.38,226.52 113.92,229.07 114.82,231.05 116.09,232.47 117.71,233.32"/>
    </edge>
    <edge id=":J1_2_w3" function="walkingarea">
        <lane id=":J1_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="106.80,223.40 104.80,223.40 100.30,227.90 100.30,230.40 102.29,230.21 103.91,229.62 105.18,228.65 106.08,227.29 106.62,225.54"/>
    </edge>
    <edge id=":J1_2_J0_2_bay_0" function="internal">
        <lane id=":J1_2_J0_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="57.00,244.80 52.79,245.30 50.00,246.40 47.21,247.50 43.00,248.00"/>
        <lane id=":J1_2_J0_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="57.00,241.60 52.79,242.10 50.00,243.20 47.21,244.30 43.00,244.80"/>
        <lane id=":J1_2_J0_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="57.00,241.60 43.00,241.60"/>
    </edge>
    <edge id=":J1_2_J0_2_bay_w0" function="walkingarea">
        <lane id=":J1_2_J0_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="43.00,249.60 43.00,252.10 57.00,248.90 57.00,246.40 53.97,246.64 51.77,247.23 50.00,248.00 48.23,248.77 46.03,249.36"/>
    </edge>
    <edge id=":J1_2_J2_2_bay_0" function="internal">
        <lane id=":J1_2_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,235.20 167.21,234.70 170.00,233.60 172.79,232.50 177.00,232.00"/>
        <lane id=":J1_2_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,238.40 167.21,237.90 170.00,236.80 172.79,235.70 177.00,235.20"/>
        <lane id=":J1_2_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,238.40 177.00,238.40"/>
    </edge>
    <edge id=":J1_2_J2_2_bay_w0" function="walkingarea">
        <lane id=":J1_2_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="177.00,230.40 177.00,227.90 163.00,231.10 163.00,233.60 166.03,233.36 168.23,232.77 170.00,232.00 171.77,231.23 173.97,230.64"/>
    </edge>
    <edge id=":J1_3_0" function="internal">
        <lane id=":J1_3_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="108.40,360.20 107.86,356.44 106.25,353.75 103.56,352.14 99.80,351.60"/>
    </edge>
    <edge id=":J1_3_1" function="internal">
        <lane id=":J1_3_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="108.40,360.20 108.40,339.80"/>
    </edge>
    <edge id=":J1_3_2" function="internal">
        <lane id=":J1_3_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="108.40,360.20 109.14,355.04 111.35,351.35 115.04,349.14 120.20,348.40"/>
    </edge>
    <edge id=":J1_3_3" function="internal">
        <lane id=":J1_3_3_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="120.20,351.60 116.44,352.14 113.75,353.75 112.14,356.44 111.60,360.20"/>
    </edge>
    <edge id=":J1_3_4" function="internal">
        <lane id=":J1_3_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="120.20,351.60 99.80,351.60"/>
    </edge>
    <edge id=":J1_3_5" function="internal">
        <lane id=":J1_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="120.20,351.60 115.04,350.86 111.35,348.65 109.14,344.96 108.40,339.80"/>
    </edge>
    <edge id=":J1_3_6" function="internal">
        <lane id=":J1_3_6_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="111.60,339.80 112.14,343.56 113.75,346.25 116.44,347.86 120.20,348.40"/>
    </edge>
    <edge id=":J1_3_7" function="internal">
        <lane id=":J1_3_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="111.60,339.80 111.60,360.20"/>
    </edge>
    <edge id=":J1_3_8" function="internal">
        <lane id=":J1_3_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="111.60,339.80 110.86,344.96 108.65,348.65 104.96,350.86 99.80,351.60"/>
    </edge>
    <edge id=":J1_3_9" function="internal">
        <lane id=":J1_3_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="99.80,348.40 103.56,347.86 106.25,346.25 107.86,343.56 108.40,339.80"/>
    </edge>
    <edge id=":J1_3_10" function="internal">
        <lane id=":J1_3_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="99.80,348.40 120.20,348.40"/>
    </edge>
    <edge id=":J1_3_11" function="internal">
        <lane id=":J1_3_11_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="99.80,348.40 104.96,349.14 108.65,351.35 110.86,355.04 111.60,360.20"/>
    </edge>
    <edge id=":J1_3_c0" function="crossing" crossingEdges="J1_3_J1_4 J1_4_J1_3">
        <lane id=":J1_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.20,358.20 106.80,358.20" outlineShape="113.30,360.20 106.70,360.20 106.61,358.06 106.02,356.31 105.94,356.20 114.06,356.20 113.98,356.31 113.39,358.06"/>
    </edge>
    <edge id=":J1_3_c1" function="crossing" crossingEdges="J1_3_J2_3 J2_3_J1_3">
        <lane id=":J1_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="118.20,346.80 118.20,353.20" outlineShape="120.20,346.80 120.20,353.20 118.06,353.39 116.31,353.98 116.20,354.06 116.20,345.94 116.31,346.02 118.06,346.61"/>
    </edge>
    <edge id=":J1_3_c2" function="crossing" crossingEdges="J1_3_J1_2 J1_2_J1_3">
        <lane id=":J1_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.80,341.80 113.20,341.80" outlineShape="106.70,339.80 113.30,339.80 113.39,341.94 113.98,343.69 114.06,343.80 105.94,343.80 106.02,343.69 106.61,341.94"/>
    </edge>
    <edge id=":J1_3_c3" function="crossing" crossingEdges="J1_3_J0_3 J0_3_J1_3">
        <lane id=":J1_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="101.80,353.20 101.80,346.80" outlineShape="99.80,353.20 99.80,346.80 101.94,346.61 103.69,346.02 103.80,345.94 103.80,354.06 103.69,353.98 101.94,353.39"/>
    </edge>
    <edge id=":J1_3_w0" function="walkingarea">
        <lane id=":J1_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="99.80,353.20 99.80,355.20 104.80,360.20 106.80,360.20 106.61,358.06 106.02,356.31 105.05,354.95 103.69,353.98 101.94,353.39"/>
    </edge>
    <edge id=":J1_3_w1" function="walkingarea">
        <lane id=":J1_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="113.20,360.20 115.20,360.20 120.20,355.20 120.20,353.20 118.06,353.39 116.31,353.98 114.95,354.95 113.98,356.31 113.39,358.06"/>
    </edge>
    <edge id=":J1_3_w2" function="walkingarea">
        <lane id=":J1_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="120.20,346.80 120.20,344.80 115.20,339.80 113.20,339.80 113.39,341.94 113.98,343.69 114.95,345.05 116.31,346.02 118.06,346.61"/>
    </edge>
    <edge id=":J1_3_w3" function="walkingarea">
        <lane id=":J1_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="106.80,339.80 104.80,339.80 99.80,344.80 99.80,346.80 101.94,346.61 103.69,346.02 105.05,345.05 106.02,343.69 106.61,341.94"/>
    </edge>
    <edge id=":J1_4_0" function="internal">
        <lane id=":J1_4_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="108.40,476.60 107.89,471.44 106.38,467.75 104.30,465.94"/>
    </edge>
    <edge id=":J1_4_1" function="internal">
        <lane id=":J1_4_1_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="108.40,476.60 108.40,443.40"/>
    </edge>
    <edge id=":J1_4_2" function="internal">
        <lane id=":J1_4_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="108.40,476.60 109.11,468.64"/>
    </edge>
    <edge id=":J1_4_14" function="internal">
        <lane id=":J1_4_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="104.30,465.94 103.84,465.54 100.30,464.80"/>
    </edge>
    <edge id=":J1_4_15" function="internal">
        <lane id=":J1_4_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="109.11,468.64 111.23,462.95 114.76,459.54 119.70,458.40"/>
    </edge>
    <edge id=":J1_4_3" function="internal">
        <lane id=":J1_4_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="119.70,468.00 116.16,468.54 113.62,470.15 112.24,472.60"/>
    </edge>
    <edge id=":J1_4_4" function="internal">
        <lane id=":J1_4_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="119.70,468.00 113.90,467.50 110.00,466.40 106.10,465.30 100.30,464.80"/>
        <lane id=":J1_4_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="119.70,464.80 113.90,464.30 110.00,463.20 106.10,462.10 100.30,461.60"/>
    </edge>
    <edge id=":J1_4_6" function="internal">
        <lane id=":J1_4_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="119.70,461.60 114.96,460.51"/>
    </edge>
    <edge id=":J1_4_16" function="internal">
        <lane id=":J1_4_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="112.24,472.60 112.11,472.84 111.60,476.60"/>
    </edge>
    <edge id=":J1_4_17" function="internal">
        <lane id=":J1_4_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="114.96,460.51 114.76,460.46 111.22,457.05 109.11,451.36 108.40,443.40"/>
    </edge>
    <edge id=":J1_4_7" function="internal">
        <lane id=":J1_4_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="111.60,443.40 112.11,448.56 113.62,452.25 115.70,454.06"/>
    </edge>
    <edge id=":J1_4_8" function="internal">
        <lane id=":J1_4_8_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="111.60,443.40 111.60,476.60"/>
    </edge>
    <edge id=":J1_4_9" function="internal">
        <lane id=":J1_4_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="111.60,443.40 110.89,451.36"/>
    </edge>
    <edge id=":J1_4_18" function="internal">
        <lane id=":J1_4_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="115.70,454.06 116.16,454.46 119.70,455.20"/>
    </edge>
    <edge id=":J1_4_19" function="internal">
        <lane id=":J1_4_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="110.89,451.36 108.77,457.05 105.24,460.46 100.30,461.60"/>
    </edge>
    <edge id=":J1_4_10" function="internal">
        <lane id=":J1_4_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="100.30,452.00 103.84,451.46 106.38,449.85 107.76,447.40"/>
    </edge>
    <edge id=":J1_4_11" function="internal">
        <lane id=":J1_4_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="100.30,452.00 106.10,452.50 110.00,453.60 113.90,454.70 119.70,455.20"/>
        <lane id=":J1_4_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="100.30,455.20 106.10,455.70 110.00,456.80 113.90,457.90 119.70,458.40"/>
    </edge>
    <edge id=":J1_4_13" function="internal">
        <lane id=":J1_4_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="100.30,458.40 105.04,459.49"/>
    </edge>
    <edge id=":J1_4_20" function="internal">
        <lane id=":J1_4_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="107.76,447.40 107.89,447.16 108.40,443.40"/>
    </edge>
    <edge id=":J1_4_21" function="internal">
        <lane id=":J1_4_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="105.04,459.49 105.24,459.54 108.78,462.95 110.89,468.64 111.60,476.60"/>
    </edge>
    <edge id=":J1_4_c0" function="crossing" crossingEdges="J1_4_J1_5 J1_5_J1_4">
        <lane id=":J1_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.20,474.60 106.80,474.60" outlineShape="113.30,476.60 106.70,476.60 106.62,473.48 106.43,472.60 114.00,472.60 113.92,472.71 113.38,474.46"/>
    </edge>
    <edge id=":J1_4_c1" function="crossing" crossingEdges="J1_4_J2_4 J2_4_J1_4.L">
        <lane id=":J1_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="117.70,453.60 117.70,469.60" outlineShape="119.70,453.60 119.70,469.60 117.71,469.79 116.09,470.38 115.70,470.68 115.70,452.03 116.09,452.47 117.71,453.32"/>
    </edge>
    <edge id=":J1_4_c2" function="crossing" crossingEdges="J1_4_J1_3 J1_3_J1_4">
        <lane id=":J1_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.80,445.40 113.20,445.40" outlineShape="106.70,443.40 113.30,443.40 113.38,446.52 113.57,447.40 106.00,447.40 106.08,447.29 106.62,445.54"/>
    </edge>
    <edge id=":J1_4_c3" function="crossing" crossingEdges="J1_4_J0_4 J0_4_J1_4.L">
        <lane id=":J1_4_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="102.30,466.40 102.30,450.40" outlineShape="100.30,466.40 100.30,450.40 102.29,450.21 103.91,449.62 104.30,449.32 104.30,467.97 103.91,467.53 102.29,466.68"/>
    </edge>
    <edge id=":J1_4_w0" function="walkingarea">
        <lane id=":J1_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="100.30,466.40 100.30,468.90 104.80,476.60 106.80,476.60 106.62,473.48 106.08,470.93 105.18,468.95 103.91,467.53 102.29,466.68"/>
    </edge>
    <edge id=":J1_4_w1" function="walkingarea">
        <lane id=":J1_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="113.20,476.60 115.20,476.60 119.70,472.10 119.70,469.60 117.71,469.79 116.09,470.38 114.82,471.35 113.92,472.71 113.38,474.46"/>
    </edge>
    <edge id=":J1_4_w2" function="walkingarea">
        <lane id=":J1_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="119.70,453.60 119.70,451.10 115.20,443.40 113.20,443.40 113.38,446.52 113.92,449.07 114.82,451.05 116.09,452.47 117.71,453.32"/>
    </edge>
    <edge id=":J1_4_w3" function="walkingarea">
        <lane id=":J1_4_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="106.80,443.40 104.80,443.40 100.30,447.90 100.30,450.40 102.29,450.21 103.91,449.62 105.18,448.65 106.08,447.29 106.62,445.54"/>
    </edge>
    <edge id=":J1_4_J0_4_bay_0" function="internal">
        <lane id=":J1_4_J0_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="57.00,464.80 52.79,465.30 50.00,466.40 47.21,467.50 43.00,468.00"/>
        <lane id=":J1_4_J0_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="57.00,461.60 52.79,462.10 50.00,463.20 47.21,464.30 43.00,464.80"/>
        <lane id=":J1_4_J0_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="57.00,461.60 43.00,461.60"/>
    </edge>
    <edge id=":J1_4_J0_4_bay_w0" function="walkingarea">
        <lane id=":J1_4_J0_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="43.00,469.60 43.00,472.10 46.03,471.86 48.23,471.27 50.00,470.50 51.77,469.73 53.97,469.14 57.00,468.90 57.00,466.40 53.97,466.64 51.77,467.23 50.00,468.00 48.23,468.77 46.03,469.36"/>
    </edge>
    <edge id=":J1_4_J2_4_bay_0" function="internal">
        <lane id=":J1_4_J2_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,455.20 167.21,454.70 170.00,453.60 172.79,452.50 177.00,452.00"/>
        <lane id=":J1_4_J2_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,458.40 167.21,457.90 170.00,456.80 172.79,455.70 177.00,455.20"/>
        <lane id=":J1_4_J2_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="163.00,458.40 177.00,458.40"/>
    </edge>
    <edge id=":J1_4_J2_4_bay_w0" function="walkingarea">
        <lane id=":J1_4_J2_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="177.00,450.40 177.00,447.90 173.97,448.14 171.77,448.73 170.00,449.50 168.23,450.27 166.03,450.86 163.00,451.10 163.00,453.60 166.03,453.36 168.23,452.77 170.00,452.00 171.77,451.23 173.97,450.64"/>
    </edge>
    <edge id=":J1_5_0" function="internal">
        <lane id=":J1_5_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="119.70,594.80 100.30,594.80"/>
        <lane id=":J1_5_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="119.70,591.60 100.30,591.60"/>
    </edge>
    <edge id=":J1_5_2" function="internal">
        <lane id=":J1_5_2_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="119.70,591.60 115.93,590.88"/>
    </edge>
    <edge id=":J1_5_8" function="internal">
        <lane id=":J1_5_8_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="115.93,590.88 114.76,590.66 111.22,587.85 109.11,583.16 108.40,576.60"/>
    </edge>
    <edge id=":J1_5_3" function="internal">
        <lane id=":J1_5_3_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="111.60,576.60 112.11,580.36 113.62,583.05 116.16,584.66 119.70,585.20"/>
    </edge>
    <edge id=":J1_5_4" function="internal">
        <lane id=":J1_5_4_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="111.60,576.60 110.89,583.16 108.77,587.85 105.24,590.66 100.30,591.60"/>
    </edge>
    <edge id=":J1_5_5" function="internal">
        <lane id=":J1_5_5_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="100.30,585.20 103.84,584.66 106.38,583.05 107.76,580.60"/>
    </edge>
    <edge id=":J1_5_6" function="internal">
        <lane id=":J1_5_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="100.30,585.20 119.70,585.20"/>
        <lane id=":J1_5_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="100.30,588.40 119.70,588.40"/>
    </edge>
    <edge id=":J1_5_9" function="internal">
        <lane id=":J1_5_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="107.76,580.60 107.89,580.36 108.40,576.60"/>
    </edge>
    <edge id=":J1_5_c0" function="crossing" crossingEdges="J1_5_J2_5 J2_5_J1_5">
        <lane id=":J1_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="117.70,583.60 117.70,596.40" outlineShape="119.70,583.60 119.70,596.40 115.70,596.40 115.70,582.52 116.09,582.82 117.71,583.41"/>
    </edge>
    <edge id=":J1_5_c1" function="crossing" crossingEdges="J1_5_J1_4 J1_4_J1_5">
        <lane id=":J1_5_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.80,578.60 113.20,578.60" outlineShape="106.70,576.60 113.30,576.60 113.38,578.74 113.92,580.49 114.00,580.60 106.00,580.60 106.08,580.49 106.62,578.74"/>
    </edge>
    <edge id=":J1_5_c2" function="crossing" crossingEdges="J1_5_J0_5 J0_5_J1_5">
        <lane id=":J1_5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="102.30,596.40 102.30,583.60" outlineShape="100.30,596.40 100.30,583.60 102.29,583.41 103.91,582.82 104.30,582.52 104.30,596.40"/>
    </edge>
    <edge id=":J1_5_w0" function="walkingarea">
        <lane id=":J1_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="104.30,596.40 100.30,596.40 100.30,598.90 119.70,598.90 119.70,596.40 115.70,596.40"/>
    </edge>
    <edge id=":J1_5_w1" function="walkingarea">
        <lane id=":J1_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="119.70,583.60 119.70,581.10 115.20,576.60 113.20,576.60 113.38,578.74 113.92,580.49 114.82,581.85 116.09,582.82 117.71,583.41"/>
    </edge>
    <edge id=":J1_5_w2" function="walkingarea">
        <lane id=":J1_5_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="106.80,576.60 104.80,576.60 100.30,581.10 100.30,583.60 102.29,583.41 103.91,582.82 105.18,581.85 106.08,580.49 106.62,578.74"/>
    </edge>
    <edge id=":J2_0_0" function="internal">
        <lane id=":J2_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="212.00,13.40 211.46,9.64 209.85,6.95 207.40,5.48"/>
    </edge>
    <edge id=":J2_0_1" function="internal">
        <lane id=":J2_0_1_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="218.40,13.40 219.34,6.84 222.15,2.15 226.84,-0.66 229.40,-1.03"/>
    </edge>
    <edge id=":J2_0_8" function="internal">
        <lane id=":J2_0_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="207.40,5.48 207.16,5.34 203.40,4.80"/>
    </edge>
    <edge id=":J2_0_9" function="internal">
        <lane id=":J2_0_9_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="229.40,-1.03 233.40,-1.60"/>
    </edge>
    <edge id=":J2_0_2" function="internal">
        <lane id=":J2_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="233.40,4.80 229.64,5.34 226.95,6.95 225.48,9.40"/>
    </edge>
    <edge id=":J2_0_3" function="internal">
        <lane id=":J2_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="233.40,4.80 203.40,4.80"/>
        <lane id=":J2_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="233.40,1.60 203.40,1.60"/>
    </edge>
    <edge id=":J2_0_10" function="internal">
        <lane id=":J2_0_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="225.48,9.40 225.34,9.64 224.80,13.40"/>
    </edge>
    <edge id=":J2_0_5" function="internal">
        <lane id=":J2_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="203.40,-8.00 212.34,-7.50 218.43,-6.40 224.51,-5.30 233.40,-4.80"/>
        <lane id=":J2_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="203.40,-4.80 212.34,-4.30 218.43,-3.20 224.51,-2.10 233.40,-1.60"/>
    </edge>
    <edge id=":J2_0_7" function="internal">
        <lane id=":J2_0_7_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="203.40,-1.60 209.40,-0.89"/>
    </edge>
    <edge id=":J2_0_11" function="internal">
        <lane id=":J2_0_11_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="209.40,-0.89 211.36,-0.66 217.05,2.15 220.46,6.84 221.60,13.40"/>
    </edge>
    <edge id=":J2_0_c0" function="crossing" crossingEdges="J2_0_J2_1 J2_1_J2_0.L">
        <lane id=":J2_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="226.40,11.40 210.40,11.40" outlineShape="226.50,13.40 210.30,13.40 210.21,11.26 209.62,9.51 209.54,9.40 227.26,9.40 227.18,9.51 226.59,11.26"/>
    </edge>
    <edge id=":J2_0_c1" function="crossing" crossingEdges="J2_0_EL_south_T EL_south_T_J2_0">
        <lane id=":J2_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="231.40,-6.40 231.40,6.40" outlineShape="233.40,-6.50 233.40,6.50 231.26,6.59 229.51,7.18 229.40,7.26 229.40,-6.55"/>
    </edge>
    <edge id=":J2_0_c2" function="crossing" crossingEdges="J2_0_J1_0 J1_0_J2_0.L">
        <lane id=":J2_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="205.40,6.40 205.40,-9.60" outlineShape="203.40,6.50 203.40,-9.70 207.40,-9.45 207.40,7.26 207.29,7.18 205.54,6.59"/>
    </edge>
    <edge id=":J2_0_w0" function="walkingarea">
        <lane id=":J2_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="203.40,6.40 203.40,8.90 207.90,13.40 210.40,13.40 210.21,11.26 209.62,9.51 208.65,8.15 207.29,7.18 205.54,6.59"/>
    </edge>
    <edge id=":J2_0_w1" function="walkingarea">
        <lane id=":J2_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="226.40,13.40 228.90,13.40 233.40,8.90 233.40,6.40 231.26,6.59 229.51,7.18 228.15,8.15 227.18,9.51 226.59,11.26"/>
    </edge>
    <edge id=":J2_0_w2" function="walkingarea">
        <lane id=":J2_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="233.40,-6.40 233.40,-8.90 203.40,-12.10 203.40,-9.60 209.81,-9.36 214.53,-8.77 218.40,-8.00 222.27,-7.23 226.99,-6.64"/>
    </edge>
    <edge id=":J2_0_J2_1_bay_0" function="internal">
        <lane id=":J2_0_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="224.80,73.00 225.30,77.21 226.40,80.00 227.50,82.79 228.00,87.00"/>
        <lane id=":J2_0_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,73.00 222.10,77.21 223.20,80.00 224.30,82.79 224.80,87.00"/>
        <lane id=":J2_0_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,73.00 221.60,87.00"/>
    </edge>
    <edge id=":J2_0_J2_1_bay_w0" function="walkingarea">
        <lane id=":J2_0_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="229.60,87.00 232.10,87.00 228.90,73.00 226.40,73.00 226.64,76.03 227.23,78.23 228.00,80.00 228.77,81.77 229.36,83.97"/>
    </edge>
    <edge id=":J2_1_0" function="internal">
        <lane id=":J2_1_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="212.00,139.70 211.46,136.16 209.85,133.62 207.40,132.24"/>
    </edge>
    <edge id=":J2_1_1" function="internal">
        <lane id=":J2_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="212.00,139.70 212.50,133.90 213.60,130.00 214.70,126.10 215.20,120.30"/>
        <lane id=":J2_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="215.20,139.70 215.70,133.90 216.80,130.00 217.90,126.10 218.40,120.30"/>
    </edge>
    <edge id=":J2_1_3" function="internal">
        <lane id=":J2_1_3_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="218.40,139.70 219.49,134.96"/>
    </edge>
    <edge id=":J2_1_14" function="internal">
        <lane id=":J2_1_14_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="207.40,132.24 207.16,132.11 203.40,131.60"/>
    </edge>
    <edge id=":J2_1_15" function="internal">
        <lane id=":J2_1_15_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="219.49,134.96 219.54,134.76 222.95,131.22 228.64,129.11 236.60,128.40"/>
    </edge>
    <edge id=":J2_1_4" function="internal">
        <lane id=":J2_1_4_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="236.60,131.60 231.44,132.11 227.75,133.62 225.94,135.70"/>
    </edge>
    <edge id=":J2_1_5" function="internal">
        <lane id=":J2_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="236.60,131.60 203.40,131.60"/>
    </edge>
    <edge id=":J2_1_6" function="internal">
        <lane id=":J2_1_6_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="236.60,131.60 228.64,130.89"/>
    </edge>
    <edge id=":J2_1_16" function="internal">
        <lane id=":J2_1_16_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="225.94,135.70 225.54,136.16 224.80,139.70"/>
    </edge>
    <edge id=":J2_1_17" function="internal">
        <lane id=":J2_1_17_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="228.64,130.89 222.95,128.77 219.54,125.24 218.40,120.30"/>
    </edge>
    <edge id=":J2_1_7" function="internal">
        <lane id=":J2_1_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="228.00,120.30 228.54,123.84 230.15,126.38 232.60,127.76"/>
    </edge>
    <edge id=":J2_1_8" function="internal">
        <lane id=":J2_1_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="228.00,120.30 227.50,126.10 226.40,130.00 225.30,133.90 224.80,139.70"/>
        <lane id=":J2_1_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="224.80,120.30 224.30,126.10 223.20,130.00 222.10,133.90 221.60,139.70"/>
    </edge>
    <edge id=":J2_1_10" function="internal">
        <lane id=":J2_1_10_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="221.60,120.30 220.51,125.04"/>
    </edge>
    <edge id=":J2_1_18" function="internal">
        <lane id=":J2_1_18_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="232.60,127.76 232.84,127.89 236.60,128.40"/>
    </edge>
    <edge id=":J2_1_19" function="internal">
        <lane id=":J2_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="220.51,125.04 220.46,125.24 217.05,128.78 211.36,130.89 203.40,131.60"/>
    </edge>
    <edge id=":J2_1_11" function="internal">
        <lane id=":J2_1_11_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="203.40,128.40 208.56,127.89 212.25,126.38 214.06,124.30"/>
    </edge>
    <edge id=":J2_1_12" function="internal">
        <lane id=":J2_1_12_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="203.40,128.40 236.60,128.40"/>
    </edge>
    <edge id=":J2_1_13" function="internal">
        <lane id=":J2_1_13_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="203.40,128.40 211.36,129.11"/>
    </edge>
    <edge id=":J2_1_20" function="internal">
        <lane id=":J2_1_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="214.06,124.30 214.46,123.84 215.20,120.30"/>
    </edge>
    <edge id=":J2_1_21" function="internal">
        <lane id=":J2_1_21_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="211.36,129.11 217.05,131.23 220.46,134.76 221.60,139.70"/>
    </edge>
    <edge id=":J2_1_c0" function="crossing" crossingEdges="J2_1_J2_2 J2_2_J2_1.L">
        <lane id=":J2_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="226.40,137.70 210.40,137.70" outlineShape="226.50,139.70 210.30,139.70 210.21,137.71 209.62,136.09 209.32,135.70 227.97,135.70 227.53,136.09 226.68,137.71"/>
    </edge>
    <edge id=":J2_1_c1" function="crossing" crossingEdges="J2_1_J3_1 J3_1_J2_1">
        <lane id=":J2_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.60,126.80 234.60,133.20" outlineShape="236.60,126.70 236.60,133.30 233.48,133.38 232.60,133.57 232.60,126.00 232.71,126.08 234.46,126.62"/>
    </edge>
    <edge id=":J2_1_c2" function="crossing" crossingEdges="J2_1_J2_0 J2_0_J2_1.L">
        <lane id=":J2_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="213.60,122.30 229.60,122.30" outlineShape="213.50,120.30 229.70,120.30 229.79,122.29 230.38,123.91 230.68,124.30 212.03,124.30 212.47,123.91 213.32,122.29"/>
    </edge>
    <edge id=":J2_1_c3" function="crossing" crossingEdges="J2_1_J1_1 J1_1_J2_1">
        <lane id=":J2_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="205.40,133.20 205.40,126.80" outlineShape="203.40,133.30 203.40,126.70 206.52,126.62 207.40,126.43 207.40,134.00 207.29,133.92 205.54,133.38"/>
    </edge>
    <edge id=":J2_1_w0" function="walkingarea">
        <lane id=":J2_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="203.40,133.20 203.40,135.20 207.90,139.70 210.40,139.70 210.21,137.71 209.62,136.09 208.65,134.82 207.29,133.92 205.54,133.38"/>
    </edge>
    <edge id=":J2_1_w1" function="walkingarea">
        <lane id=":J2_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="226.40,139.70 228.90,139.70 236.60,135.20 236.60,133.20 233.48,133.38 230.93,133.92 228.95,134.82 227.53,136.09 226.68,137.71"/>
    </edge>
    <edge id=":J2_1_w2" function="walkingarea">
        <lane id=":J2_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="236.60,126.80 236.60,124.80 232.10,120.30 229.60,120.30 229.79,122.29 230.38,123.91 231.35,125.18 232.71,126.08 234.46,126.62"/>
    </edge>
    <edge id=":J2_1_w3" function="walkingarea">
        <lane id=":J2_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="213.60,120.30 211.10,120.30 203.40,124.80 203.40,126.80 206.52,126.62 209.07,126.08 211.05,125.18 212.47,123.91 213.32,122.29"/>
    </edge>
    <edge id=":J2_1_J2_0_bay_0" function="internal">
        <lane id=":J2_1_J2_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="215.20,57.00 214.70,52.79 213.60,50.00 212.50,47.21 212.00,43.00"/>
        <lane id=":J2_1_J2_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,57.00 217.90,52.79 216.80,50.00 215.70,47.21 215.20,43.00"/>
        <lane id=":J2_1_J2_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,57.00 218.40,43.00"/>
    </edge>
    <edge id=":J2_1_J2_0_bay_w0" function="walkingarea">
        <lane id=":J2_1_J2_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="210.40,43.00 207.90,43.00 211.10,57.00 213.60,57.00 213.36,53.97 212.77,51.77 212.00,50.00 211.23,48.23 210.64,46.03"/>
    </edge>
    <edge id=":J2_1_J2_2_bay_0" function="internal">
        <lane id=":J2_1_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="224.80,183.00 225.30,187.21 226.40,190.00 227.50,192.79 228.00,197.00"/>
        <lane id=":J2_1_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,183.00 222.10,187.21 223.20,190.00 224.30,192.79 224.80,197.00"/>
        <lane id=":J2_1_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,183.00 221.60,197.00"/>
    </edge>
    <edge id=":J2_1_J2_2_bay_w0" function="walkingarea">
        <lane id=":J2_1_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="229.60,197.00 232.10,197.00 228.90,183.00 226.40,183.00 226.64,186.03 227.23,188.23 228.00,190.00 228.77,191.77 229.36,193.97"/>
    </edge>
    <edge id=":J2_2_0" function="internal">
        <lane id=":J2_2_0_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="212.00,256.60 211.46,251.44 209.85,247.75 207.40,245.73"/>
    </edge>
    <edge id=":J2_2_1" function="internal">
        <lane id=":J2_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="212.00,256.60 212.50,246.49 213.60,239.37 214.70,232.57 215.20,223.40"/>
        <lane id=":J2_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="215.20,256.60 215.70,246.49 216.80,239.37 217.90,232.57 218.40,223.40"/>
    </edge>
    <edge id=":J2_2_3" function="internal">
        <lane id=":J2_2_3_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="218.40,256.60 219.52,248.79"/>
    </edge>
    <edge id=":J2_2_16" function="internal">
        <lane id=":J2_2_16_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="207.40,245.73 207.16,245.54 203.40,244.80"/>
    </edge>
    <edge id=":J2_2_17" function="internal">
        <lane id=":J2_2_17_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="219.52,248.79 219.54,248.64 222.95,242.95 228.64,239.54 236.60,238.40"/>
    </edge>
    <edge id=":J2_2_4" function="internal">
        <lane id=":J2_2_4_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="236.60,248.00 231.44,248.54 227.75,250.15 225.73,252.60"/>
    </edge>
    <edge id=":J2_2_5" function="internal">
        <lane id=":J2_2_5_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="236.60,248.00 226.49,247.50 219.37,246.40 212.57,245.30 203.40,244.80"/>
        <lane id=":J2_2_5_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="236.60,244.80 226.49,244.30 219.37,243.20 212.57,242.10 203.40,241.60"/>
    </edge>
    <edge id=":J2_2_7" function="internal">
        <lane id=":J2_2_7_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="236.60,241.60 228.79,240.48"/>
    </edge>
    <edge id=":J2_2_18" function="internal">
        <lane id=":J2_2_18_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="225.73,252.60 225.54,252.84 224.80,256.60"/>
    </edge>
    <edge id=":J2_2_19" function="internal">
        <lane id=":J2_2_19_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="228.79,240.48 228.64,240.46 222.95,237.05 219.54,231.36 218.40,223.40"/>
    </edge>
    <edge id=":J2_2_8" function="internal">
        <lane id=":J2_2_8_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="228.00,223.40 228.54,228.56 230.15,232.25 232.60,234.27"/>
    </edge>
    <edge id=":J2_2_9" function="internal">
        <lane id=":J2_2_9_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="228.00,223.40 227.50,233.51 226.40,240.63 225.30,247.43 224.80,256.60"/>
        <lane id=":J2_2_9_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="224.80,223.40 224.30,233.51 223.20,240.63 222.10,247.43 221.60,256.60"/>
    </edge>
    <edge id=":J2_2_11" function="internal">
        <lane id=":J2_2_11_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="221.60,223.40 220.48,231.21"/>
    </edge>
    <edge id=":J2_2_20" function="internal">
        <lane id=":J2_2_20_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="232.60,234.27 232.84,234.46 236.60,235.20"/>
    </edge>
    <edge id=":J2_2_21" function="internal">
        <lane id=":J2_2_21_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="220.48,231.21 220.46,231.36 217.05,237.05 211.36,240.46 203.40,241.60"/>
    </edge>
    <edge id=":J2_2_12" function="internal">
        <lane id=":J2_2_12_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="203.40,232.00 208.56,231.46 212.25,229.85 214.27,227.40"/>
    </edge>
    <edge id=":J2_2_13" function="internal">
        <lane id=":J2_2_13_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="203.40,232.00 213.51,232.50 220.63,233.60 227.43,234.70 236.60,235.20"/>
        <lane id=":J2_2_13_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="203.40,235.20 213.51,235.70 220.63,236.80 227.43,237.90 236.60,238.40"/>
    </edge>
    <edge id=":J2_2_15" function="internal">
        <lane id=":J2_2_15_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="203.40,238.40 211.21,239.52"/>
    </edge>
    <edge id=":J2_2_22" function="internal">
        <lane id=":J2_2_22_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="214.27,227.40 214.46,227.16 215.20,223.40"/>
    </edge>
    <edge id=":J2_2_23" function="internal">
        <lane id=":J2_2_23_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="211.21,239.52 211.36,239.54 217.05,242.95 220.46,248.64 221.60,256.60"/>
    </edge>
    <edge id=":J2_2_c0" function="crossing" crossingEdges="J2_2_J2_3 J2_3_J2_2.L">
        <lane id=":J2_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="226.40,254.60 210.40,254.60" outlineShape="226.50,256.60 210.30,256.60 210.21,253.48 210.00,252.60 227.65,252.60 227.53,252.71 226.68,254.46"/>
    </edge>
    <edge id=":J2_2_c1" function="crossing" crossingEdges="J2_2_J3_2 J3_2_J2_2.L">
        <lane id=":J2_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="234.60,233.60 234.60,249.60" outlineShape="236.60,233.50 236.60,249.70 233.48,249.79 232.60,250.00 232.60,232.35 232.71,232.47 234.46,233.32"/>
    </edge>
    <edge id=":J2_2_c2" function="crossing" crossingEdges="J2_2_J2_1 J2_1_J2_2.L">
        <lane id=":J2_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="213.60,225.40 229.60,225.40" outlineShape="213.50,223.40 229.70,223.40 229.79,226.52 230.00,227.40 212.35,227.40 212.47,227.29 213.32,225.54"/>
    </edge>
    <edge id=":J2_2_c3" function="crossing" crossingEdges="J2_2_J1_2 J1_2_J2_2.L">
        <lane id=":J2_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="205.40,246.40 205.40,230.40" outlineShape="203.40,246.50 203.40,230.30 206.52,230.21 207.40,230.00 207.40,247.65 207.29,247.53 205.54,246.68"/>
    </edge>
    <edge id=":J2_2_w0" function="walkingarea">
        <lane id=":J2_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="203.40,246.40 203.40,248.90 207.90,256.60 210.40,256.60 210.21,253.48 209.62,250.93 208.65,248.95 207.29,247.53 205.54,246.68"/>
    </edge>
    <edge id=":J2_2_w1" function="walkingarea">
        <lane id=":J2_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="226.40,256.60 228.90,256.60 236.60,252.10 236.60,249.60 233.48,249.79 230.93,250.38 228.95,251.35 227.53,252.71 226.68,254.46"/>
    </edge>
    <edge id=":J2_2_w2" function="walkingarea">
        <lane id=":J2_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="236.60,233.60 236.60,231.10 232.10,223.40 229.60,223.40 229.79,226.52 230.38,229.07 231.35,231.05 232.71,232.47 234.46,233.32"/>
    </edge>
    <edge id=":J2_2_w3" function="walkingarea">
        <lane id=":J2_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="213.60,223.40 211.10,223.40 203.40,227.90 203.40,230.40 206.52,230.21 209.07,229.62 211.05,228.65 212.47,227.29 213.32,225.54"/>
    </edge>
    <edge id=":J2_2_J1_2_bay_0" function="internal">
        <lane id=":J2_2_J1_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="167.00,244.80 162.79,245.30 160.00,246.40 157.21,247.50 153.00,248.00"/>
        <lane id=":J2_2_J1_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="167.00,241.60 162.79,242.10 160.00,243.20 157.21,244.30 153.00,244.80"/>
        <lane id=":J2_2_J1_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="167.00,241.60 153.00,241.60"/>
    </edge>
    <edge id=":J2_2_J1_2_bay_w0" function="walkingarea">
        <lane id=":J2_2_J1_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="153.00,249.60 153.00,252.10 167.00,248.90 167.00,246.40 163.97,246.64 161.77,247.23 160.00,248.00 158.23,248.77 156.03,249.36"/>
    </edge>
    <edge id=":J2_2_J2_1_bay_0" function="internal">
        <lane id=":J2_2_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="215.20,187.00 214.70,182.79 213.60,180.00 212.50,177.21 212.00,173.00"/>
        <lane id=":J2_2_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,187.00 217.90,182.79 216.80,180.00 215.70,177.21 215.20,173.00"/>
        <lane id=":J2_2_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,187.00 218.40,173.00"/>
    </edge>
    <edge id=":J2_2_J2_1_bay_w0" function="walkingarea">
        <lane id=":J2_2_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="210.40,173.00 207.90,173.00 211.10,187.00 213.60,187.00 213.36,183.97 212.77,181.77 212.00,180.00 211.23,178.23 210.64,176.03"/>
    </edge>
    <edge id=":J2_2_J2_3_bay_0" function="internal">
        <lane id=":J2_2_J2_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="224.80,293.00 225.30,297.21 226.40,300.00 227.50,302.79 228.00,307.00"/>
        <lane id=":J2_2_J2_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,293.00 222.10,297.21 223.20,300.00 224.30,302.79 224.80,307.00"/>
        <lane id=":J2_2_J2_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,293.00 221.60,307.00"/>
    </edge>
    <edge id=":J2_2_J2_3_bay_w0" function="walkingarea">
        <lane id=":J2_2_J2_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="229.60,307.00 232.10,307.00 228.90,293.00 226.40,293.00 226.64,296.03 227.23,298.23 228.00,300.00 228.77,301.77 229.36,303.97"/>
    </edge>
    <edge id=":J2_2_J3_2_bay_0" function="internal">
        <lane id=":J2_2_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="293.00,235.20 297.21,234.70 300.00,233.60 302.79,232.50 307.00,232.00"/>
        <lane id=":J2_2_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="293.00,238.40 297.21,237.90 300.00,236.80 302.79,235.70 307.00,235.20"/>
        <lane id=":J2_2_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="293.00,238.40 307.00,238.40"/>
    </edge>
    <edge id=":J2_2_J3_2_bay_w0" function="walkingarea">
        <lane id=":J2_2_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="307.00,230.40 307.00,227.90 293.00,231.10 293.00,233.60 296.03,233.36 298.23,232.77 300.00,232.00 301.77,231.23 303.97,230.64"/>
    </edge>
    <edge id=":J2_3_0" function="internal">
        <lane id=":J2_3_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="212.00,359.70 211.46,356.16 209.85,353.62 207.40,352.24"/>
    </edge>
    <edge id=":J2_3_1" function="internal">
        <lane id=":J2_3_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="212.00,359.70 212.50,353.90 213.60,350.00 214.70,346.10 215.20,340.30"/>
        <lane id=":J2_3_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="215.20,359.70 215.70,353.90 216.80,350.00 217.90,346.10 218.40,340.30"/>
    </edge>
    <edge id=":J2_3_3" function="internal">
        <lane id=":J2_3_3_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="218.40,359.70 219.49,354.96"/>
    </edge>
    <edge id=":J2_3_14" function="internal">
        <lane id=":J2_3_14_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="207.40,352.24 207.16,352.11 203.40,351.60"/>
    </edge>
    <edge id=":J2_3_15" function="internal">
        <lane id=":J2_3_15_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="219.49,354.96 219.54,354.76 222.95,351.23 228.64,349.11 236.60,348.40"/>
    </edge>
    <edge id=":J2_3_4" function="internal">
        <lane id=":J2_3_4_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="236.60,351.60 231.44,352.11 227.75,353.63 225.94,355.70"/>
    </edge>
    <edge id=":J2_3_5" function="internal">
        <lane id=":J2_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="236.60,351.60 203.40,351.60"/>
    </edge>
    <edge id=":J2_3_6" function="internal">
        <lane id=":J2_3_6_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="236.60,351.60 228.64,350.89"/>
    </edge>
    <edge id=":J2_3_16" function="internal">
        <lane id=":J2_3_16_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="225.94,355.70 225.54,356.16 224.80,359.70"/>
    </edge>
    <edge id=":J2_3_17" function="internal">
        <lane id=":J2_3_17_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="228.64,350.89 222.95,348.78 219.54,345.24 218.40,340.30"/>
    </edge>
    <edge id=":J2_3_7" function="internal">
        <lane id=":J2_3_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="228.00,340.30 228.54,343.84 230.15,346.38 232.60,347.76"/>
    </edge>
    <edge id=":J2_3_8" function="internal">
        <lane id=":J2_3_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="228.00,340.30 227.50,346.10 226.40,350.00 225.30,353.90 224.80,359.70"/>
        <lane id=":J2_3_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="224.80,340.30 224.30,346.10 223.20,350.00 222.10,353.90 221.60,359.70"/>
    </edge>
    <edge id=":J2_3_10" function="internal">
        <lane id=":J2_3_10_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="221.60,340.30 220.51,345.04"/>
    </edge>
    <edge id=":J2_3_18" function="internal">
        <lane id=":J2_3_18_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="232.60,347.76 232.84,347.89 236.60,348.40"/>
    </edge>
    <edge id=":J2_3_19" function="internal">
        <lane id=":J2_3_19_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="220.51,345.04 220.46,345.24 217.05,348.77 211.36,350.89 203.40,351.60"/>
    </edge>
    <edge id=":J2_3_11" function="internal">
        <lane id=":J2_3_11_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="203.40,348.40 208.56,347.89 212.25,346.37 214.06,344.30"/>
    </edge>
    <edge id=":J2_3_12" function="internal">
        <lane id=":J2_3_12_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="203.40,348.40 236.60,348.40"/>
    </edge>
    <edge id=":J2_3_13" function="internal">
        <lane id=":J2_3_13_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="203.40,348.40 211.36,349.11"/>
    </edge>
    <edge id=":J2_3_20" function="internal">
        <lane id=":J2_3_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="214.06,344.30 214.46,343.84 215.20,340.30"/>
    </edge>
    <edge id=":J2_3_21" function="internal">
        <lane id=":J2_3_21_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="211.36,349.11 217.05,351.22 220.46,354.76 221.60,359.70"/>
    </edge>
    <edge id=":J2_3_c0" function="crossing" crossingEdges="J2_3_J2_4 J2_4_J2_3.L">
        <lane id=":J2_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="226.40,357.70 210.40,357.70" outlineShape="226.50,359.70 210.30,359.70 210.21,357.71 209.62,356.09 209.32,355.70 227.97,355.70 227.53,356.09 226.68,357.71"/>
    </edge>
    <edge id=":J2_3_c1" function="crossing" crossingEdges="J2_3_J3_3 J3_3_J2_3">
        <lane id=":J2_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.60,346.80 234.60,353.20" outlineShape="236.60,346.80 236.60,353.20 233.48,353.38 232.60,353.57 232.60,346.00 232.71,346.08 234.46,346.62"/>
    </edge>
    <edge id=":J2_3_c2" function="crossing" crossingEdges="J2_3_J2_2 J2_2_J2_3.L">
        <lane id=":J2_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="213.60,342.30 229.60,342.30" outlineShape="213.50,340.30 229.70,340.30 229.79,342.29 230.38,343.91 230.68,344.30 212.03,344.30 212.47,343.91 213.32,342.29"/>
    </edge>
    <edge id=":J2_3_c3" function="crossing" crossingEdges="J2_3_J1_3 J1_3_J2_3">
        <lane id=":J2_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="205.40,353.20 205.40,346.80" outlineShape="203.40,353.20 203.40,346.80 206.52,346.62 207.40,346.43 207.40,354.00 207.29,353.92 205.54,353.38"/>
    </edge>
    <edge id=":J2_3_w0" function="walkingarea">
        <lane id=":J2_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="203.40,353.20 203.40,355.20 207.90,359.70 210.40,359.70 210.21,357.71 209.62,356.09 208.65,354.83 207.29,353.92 205.54,353.38"/>
    </edge>
    <edge id=":J2_3_w1" function="walkingarea">
        <lane id=":J2_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="226.40,359.70 228.90,359.70 236.60,355.20 236.60,353.20 233.48,353.38 230.93,353.92 228.95,354.83 227.53,356.09 226.68,357.71"/>
    </edge>
    <edge id=":J2_3_w2" function="walkingarea">
        <lane id=":J2_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="236.60,346.80 236.60,344.80 232.10,340.30 229.60,340.30 229.79,342.29 230.38,343.91 231.35,345.17 232.71,346.08 234.46,346.62"/>
    </edge>
    <edge id=":J2_3_w3" function="walkingarea">
        <lane id=":J2_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="213.60,340.30 211.10,340.30 203.40,344.80 203.40,346.80 206.52,346.62 209.07,346.08 211.05,345.17 212.47,343.91 213.32,342.29"/>
    </edge>
    <edge id=":J2_3_J2_2_bay_0" function="internal">
        <lane id=":J2_3_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="215.20,297.00 214.70,292.79 213.60,290.00 212.50,287.21 212.00,283.00"/>
        <lane id=":J2_3_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,297.00 217.90,292.79 216.80,290.00 215.70,287.21 215.20,283.00"/>
        <lane id=":J2_3_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,297.00 218.40,283.00"/>
    </edge>
    <edge id=":J2_3_J2_2_bay_w0" function="walkingarea">
        <lane id=":J2_3_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="210.40,283.00 207.90,283.00 211.10,297.00 213.60,297.00 213.36,293.97 212.77,291.77 212.00,290.00 211.23,288.23 210.64,286.03"/>
    </edge>
    <edge id=":J2_3_J2_4_bay_0" function="internal">
        <lane id=":J2_3_J2_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="224.80,403.00 225.30,407.21 226.40,410.00 227.50,412.79 228.00,417.00"/>
        <lane id=":J2_3_J2_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,403.00 222.10,407.21 223.20,410.00 224.30,412.79 224.80,417.00"/>
        <lane id=":J2_3_J2_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,403.00 221.60,417.00"/>
    </edge>
    <edge id=":J2_3_J2_4_bay_w0" function="walkingarea">
        <lane id=":J2_3_J2_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="229.60,417.00 232.10,417.00 228.90,403.00 226.40,403.00 226.64,406.03 227.23,408.23 228.00,410.00 228.77,411.77 229.36,413.97"/>
    </edge>
    <edge id=":J2_4_0" function="internal">
        <lane id=":J2_4_0_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="212.00,476.60 211.46,471.44 209.85,467.75 207.40,465.73"/>
    </edge>
    <edge id=":J2_4_1" function="internal">
        <lane id=":J2_4_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="212.00,476.60 212.50,466.49 213.60,459.37 214.70,452.57 215.20,443.40"/>
        <lane id=":J2_4_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="215.20,476.60 215.70,466.49 216.80,459.37 217.90,452.57 218.40,443.40"/>
    </edge>
    <edge id=":J2_4_3" function="internal">
        <lane id=":J2_4_3_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="218.40,476.60 219.52,468.79"/>
    </edge>
    <edge id=":J2_4_16" function="internal">
        <lane id=":J2_4_16_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="207.40,465.73 207.16,465.54 203.40,464.80"/>
    </edge>
    <edge id=":J2_4_17" function="internal">
        <lane id=":J2_4_17_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="219.52,468.79 219.54,468.64 222.95,462.95 228.64,459.54 236.60,458.40"/>
    </edge>
    <edge id=":J2_4_4" function="internal">
        <lane id=":J2_4_4_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="236.60,468.00 231.44,468.54 227.75,470.15 225.73,472.60"/>
    </edge>
    <edge id=":J2_4_5" function="internal">
        <lane id=":J2_4_5_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="236.60,468.00 226.49,467.50 219.37,466.40 212.57,465.30 203.40,464.80"/>
        <lane id=":J2_4_5_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="236.60,464.80 226.49,464.30 219.37,463.20 212.57,462.10 203.40,461.60"/>
    </edge>
    <edge id=":J2_4_7" function="internal">
        <lane id=":J2_4_7_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="236.60,461.60 228.79,460.48"/>
    </edge>
    <edge id=":J2_4_18" function="internal">
        <lane id=":J2_4_18_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="225.73,472.60 225.54,472.84 224.80,476.60"/>
    </edge>
    <edge id=":J2_4_19" function="internal">
        <lane id=":J2_4_19_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="228.79,460.48 228.64,460.46 222.95,457.05 219.54,451.36 218.40,443.40"/>
    </edge>
    <edge id=":J2_4_8" function="internal">
        <lane id=":J2_4_8_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="228.00,443.40 228.54,448.56 230.15,452.25 232.60,454.27"/>
    </edge>
    <edge id=":J2_4_9" function="internal">
        <lane id=":J2_4_9_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="228.00,443.40 227.50,453.51 226.40,460.63 225.30,467.43 224.80,476.60"/>
        <lane id=":J2_4_9_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="224.80,443.40 224.30,453.51 223.20,460.63 222.10,467.43 221.60,476.60"/>
    </edge>
    <edge id=":J2_4_11" function="internal">
        <lane id=":J2_4_11_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="221.60,443.40 220.48,451.21"/>
    </edge>
    <edge id=":J2_4_20" function="internal">
        <lane id=":J2_4_20_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="232.60,454.27 232.84,454.46 236.60,455.20"/>
    </edge>
    <edge id=":J2_4_21" function="internal">
        <lane id=":J2_4_21_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="220.48,451.21 220.46,451.36 217.05,457.05 211.36,460.46 203.40,461.60"/>
    </edge>
    <edge id=":J2_4_12" function="internal">
        <lane id=":J2_4_12_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="203.40,452.00 208.56,451.46 212.25,449.85 214.27,447.40"/>
    </edge>
    <edge id=":J2_4_13" function="internal">
        <lane id=":J2_4_13_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="203.40,452.00 213.51,452.50 220.63,453.60 227.43,454.70 236.60,455.20"/>
        <lane id=":J2_4_13_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="203.40,455.20 213.51,455.70 220.63,456.80 227.43,457.90 236.60,458.40"/>
    </edge>
    <edge id=":J2_4_15" function="internal">
        <lane id=":J2_4_15_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="203.40,458.40 211.21,459.52"/>
    </edge>
    <edge id=":J2_4_22" function="internal">
        <lane id=":J2_4_22_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="214.27,447.40 214.46,447.16 215.20,443.40"/>
    </edge>
    <edge id=":J2_4_23" function="internal">
        <lane id=":J2_4_23_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="211.21,459.52 211.36,459.54 217.05,462.95 220.46,468.64 221.60,476.60"/>
    </edge>
    <edge id=":J2_4_c0" function="crossing" crossingEdges="J2_4_J2_5 J2_5_J2_4.L">
        <lane id=":J2_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="226.40,474.60 210.40,474.60" outlineShape="226.50,476.60 210.30,476.60 210.21,473.48 210.00,472.60 227.65,472.60 227.53,472.71 226.68,474.46"/>
    </edge>
    <edge id=":J2_4_c1" function="crossing" crossingEdges="J2_4_J3_4 J3_4_J2_4.L">
        <lane id=":J2_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="234.60,453.60 234.60,469.60" outlineShape="236.60,453.60 236.60,469.60 233.48,469.79 232.60,470.00 232.60,452.35 232.71,452.47 234.46,453.32"/>
    </edge>
    <edge id=":J2_4_c2" function="crossing" crossingEdges="J2_4_J2_3 J2_3_J2_4.L">
        <lane id=":J2_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="213.60,445.40 229.60,445.40" outlineShape="213.50,443.40 229.70,443.40 229.79,446.52 230.00,447.40 212.35,447.40 212.47,447.29 213.32,445.54"/>
    </edge>
    <edge id=":J2_4_c3" function="crossing" crossingEdges="J2_4_J1_4 J1_4_J2_4.L">
        <lane id=":J2_4_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="205.40,466.40 205.40,450.40" outlineShape="203.40,466.40 203.40,450.40 206.52,450.21 207.40,450.00 207.40,467.65 207.29,467.53 205.54,466.68"/>
    </edge>
    <edge id=":J2_4_w0" function="walkingarea">
        <lane id=":J2_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="203.40,466.40 203.40,468.90 207.90,476.60 210.40,476.60 210.21,473.48 209.62,470.93 208.65,468.95 207.29,467.53 205.54,466.68"/>
    </edge>
    <edge id=":J2_4_w1" function="walkingarea">
        <lane id=":J2_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="226.40,476.60 228.90,476.60 236.60,472.10 236.60,469.60 233.48,469.79 230.93,470.38 228.95,471.35 227.53,472.71 226.68,474.46"/>
    </edge>
    <edge id=":J2_4_w2" function="walkingarea">
        <lane id=":J2_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="236.60,453.60 236.60,451.10 232.10,443.40 229.60,443.40 229.79,446.52 230.38,449.07 231.35,451.05 232.71,452.47 234.46,453.32"/>
    </edge>
    <edge id=":J2_4_w3" function="walkingarea">
        <lane id=":J2_4_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="213.60,443.40 211.10,443.40 203.40,447.90 203.40,450.40 206.52,450.21 209.07,449.62 211.05,448.65 212.47,447.29 213.32,445.54"/>
    </edge>
    <edge id=":J2_4_J1_4_bay_0" function="internal">
        <lane id=":J2_4_J1_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="167.00,464.80 162.79,465.30 160.00,466.40 157.21,467.50 153.00,468.00"/>
        <lane id=":J2_4_J1_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="167.00,461.60 162.79,462.10 160.00,463.20 157.21,464.30 153.00,464.80"/>
        <lane id=":J2_4_J1_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="167.00,461.60 153.00,461.60"/>
    </edge>
    <edge id=":J2_4_J1_4_bay_w0" function="walkingarea">
        <lane id=":J2_4_J1_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="153.00,469.60 153.00,472.10 156.03,471.86 158.23,471.27 160.00,470.50 161.77,469.73 163.97,469.14 167.00,468.90 167.00,466.40 163.97,466.64 161.77,467.23 160.00,468.00 158.23,468.77 156.03,469.36"/>
    </edge>
    <edge id=":J2_4_J2_3_bay_0" function="internal">
        <lane id=":J2_4_J2_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="215.20,407.00 214.70,402.79 213.60,400.00 212.50,397.21 212.00,393.00"/>
        <lane id=":J2_4_J2_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,407.00 217.90,402.79 216.80,400.00 215.70,397.21 215.20,393.00"/>
        <lane id=":J2_4_J2_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,407.00 218.40,393.00"/>
    </edge>
    <edge id=":J2_4_J2_3_bay_w0" function="walkingarea">
        <lane id=":J2_4_J2_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="210.40,393.00 207.90,393.00 211.10,407.00 213.60,407.00 213.36,403.97 212.77,401.77 212.00,400.00 211.23,398.23 210.64,396.03"/>
    </edge>
    <edge id=":J2_4_J2_5_bay_0" function="internal">
        <lane id=":J2_4_J2_5_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="224.80,533.00 225.30,537.21 226.40,540.00 227.50,542.79 228.00,547.00"/>
        <lane id=":J2_4_J2_5_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,533.00 222.10,537.21 223.20,540.00 224.30,542.79 224.80,547.00"/>
        <lane id=":J2_4_J2_5_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="221.60,533.00 221.60,547.00"/>
    </edge>
    <edge id=":J2_4_J2_5_bay_w0" function="walkingarea">
        <lane id=":J2_4_J2_5_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="229.60,547.00 232.10,547.00 228.90,533.00 226.40,533.00 226.64,536.03 227.23,538.23 228.00,540.00 228.77,541.77 229.36,543.97"/>
    </edge>
    <edge id=":J2_4_J3_4_bay_0" function="internal">
        <lane id=":J2_4_J3_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="293.00,455.20 297.21,454.70 300.00,453.60 302.79,452.50 307.00,452.00"/>
        <lane id=":J2_4_J3_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="293.00,458.40 297.21,457.90 300.00,456.80 302.79,455.70 307.00,455.20"/>
        <lane id=":J2_4_J3_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="293.00,458.40 307.00,458.40"/>
    </edge>
    <edge id=":J2_4_J3_4_bay_w0" function="walkingarea">
        <lane id=":J2_4_J3_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="307.00,450.40 307.00,447.90 303.97,448.14 301.77,448.73 300.00,449.50 298.23,450.27 296.03,450.86 293.00,451.10 293.00,453.60 296.03,453.36 298.23,452.77 300.00,452.00 301.77,451.23 303.97,450.64"/>
    </edge>
    <edge id=":J2_5_0" function="internal">
        <lane id=":J2_5_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="236.60,598.00 227.66,597.50 221.57,596.40 215.49,595.30 206.60,594.80"/>
        <lane id=":J2_5_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="236.60,594.80 227.66,594.30 221.57,593.20 215.49,592.10 206.60,591.60"/>
    </edge>
    <edge id=":J2_5_2" function="internal">
        <lane id=":J2_5_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="236.60,591.60 230.60,590.89"/>
    </edge>
    <edge id=":J2_5_8" function="internal">
        <lane id=":J2_5_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="230.60,590.89 228.64,590.66 222.95,587.85 219.54,583.16 218.40,576.60"/>
    </edge>
    <edge id=":J2_5_3" function="internal">
        <lane id=":J2_5_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="228.00,576.60 228.54,580.36 230.15,583.05 232.60,584.52"/>
    </edge>
    <edge id=":J2_5_4" function="internal">
        <lane id=":J2_5_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="221.60,576.60 220.66,583.16 217.85,587.85 213.16,590.66 210.60,591.03"/>
    </edge>
    <edge id=":J2_5_9" function="internal">
        <lane id=":J2_5_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="232.60,584.52 232.84,584.66 236.60,585.20"/>
    </edge>
    <edge id=":J2_5_10" function="internal">
        <lane id=":J2_5_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="210.60,591.03 206.60,591.60"/>
    </edge>
    <edge id=":J2_5_5" function="internal">
        <lane id=":J2_5_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="206.60,585.20 210.36,584.66 213.05,583.05 214.52,580.60"/>
    </edge>
    <edge id=":J2_5_6" function="internal">
        <lane id=":J2_5_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="206.60,585.20 236.60,585.20"/>
        <lane id=":J2_5_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="206.60,588.40 236.60,588.40"/>
    </edge>
    <edge id=":J2_5_11" function="internal">
        <lane id=":J2_5_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="214.52,580.60 214.66,580.36 215.20,576.60"/>
    </edge>
    <edge id=":J2_5_c0" function="crossing" crossingEdges="J2_5_EL_north_T EL_north_T_J2_5.L">
        <lane id=":J2_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="234.60,583.60 234.60,599.60" outlineShape="236.60,583.60 236.60,599.60 232.60,599.45 232.60,582.74 232.71,582.82 234.46,583.41"/>
    </edge>
    <edge id=":J2_5_c1" function="crossing" crossingEdges="J2_5_J2_4 J2_4_J2_5.L">
        <lane id=":J2_5_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="213.60,578.60 229.60,578.60" outlineShape="213.50,576.60 229.70,576.60 229.79,578.74 230.38,580.49 230.46,580.60 212.74,580.60 212.82,580.49 213.41,578.74"/>
    </edge>
    <edge id=":J2_5_c2" function="crossing" crossingEdges="J2_5_J1_5 J1_5_J2_5">
        <lane id=":J2_5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="208.60,596.40 208.60,583.60" outlineShape="206.60,596.40 206.60,583.60 208.74,583.41 210.49,582.82 210.60,582.74 210.60,596.55"/>
    </edge>
    <edge id=":J2_5_w0" function="walkingarea">
        <lane id=":J2_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="206.60,596.40 206.60,598.90 236.60,602.10 236.60,599.60 230.19,599.36 225.47,598.77 221.60,598.00 217.73,597.23 213.01,596.64"/>
    </edge>
    <edge id=":J2_5_w1" function="walkingarea">
        <lane id=":J2_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="236.60,583.60 236.60,581.10 232.10,576.60 229.60,576.60 229.79,578.74 230.38,580.49 231.35,581.85 232.71,582.82 234.46,583.41"/>
    </edge>
    <edge id=":J2_5_w2" function="walkingarea">
        <lane id=":J2_5_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="213.60,576.60 211.10,576.60 206.60,581.10 206.60,583.60 208.74,583.41 210.49,582.82 211.85,581.85 212.82,580.49 213.41,578.74"/>
    </edge>
    <edge id=":J2_5_J2_4_bay_0" function="internal">
        <lane id=":J2_5_J2_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="215.20,517.00 214.70,512.79 213.60,510.00 212.50,507.21 212.00,503.00"/>
        <lane id=":J2_5_J2_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,517.00 217.90,512.79 216.80,510.00 215.70,507.21 215.20,503.00"/>
        <lane id=":J2_5_J2_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="218.40,517.00 218.40,503.00"/>
    </edge>
    <edge id=":J2_5_J2_4_bay_w0" function="walkingarea">
        <lane id=":J2_5_J2_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="210.40,503.00 207.90,503.00 211.10,517.00 213.60,517.00 213.36,513.97 212.77,511.77 212.00,510.00 211.23,508.23 210.64,506.03"/>
    </edge>
    <edge id=":J3_0_0" function="internal">
        <lane id=":J3_0_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="338.80,12.90 338.26,9.36 336.65,6.82 334.20,5.44"/>
    </edge>
    <edge id=":J3_0_1" function="internal">
        <lane id=":J3_0_1_0" index="0" disallow="pedestrian" speed="10.75" length="22.41" width="3.20" shape="348.40,12.90 349.54,6.56 352.95,2.03 358.64,-0.69 362.60,-1.14"/>
    </edge>
    <edge id=":J3_0_9" function="internal">
        <lane id=":J3_0_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="334.20,5.44 333.96,5.31 330.20,4.80"/>
    </edge>
    <edge id=":J3_0_10" function="internal">
        <lane id=":J3_0_10_0" index="0" disallow="pedestrian" speed="10.75" length="4.03" width="3.20" shape="362.60,-1.14 366.60,-1.60"/>
    </edge>
    <edge id=":J3_0_2" function="internal">
        <lane id=":J3_0_2_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="366.60,4.80 362.84,5.31 360.15,6.83 358.83,8.90"/>
    </edge>
    <edge id=":J3_0_3" function="internal">
        <lane id=":J3_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="366.60,4.80 330.20,4.80"/>
        <lane id=":J3_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="366.60,1.60 330.20,1.60"/>
    </edge>
    <edge id=":J3_0_11" function="internal">
        <lane id=":J3_0_11_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="358.83,8.90 358.54,9.36 358.00,12.90"/>
    </edge>
    <edge id=":J3_0_5" function="internal">
        <lane id=":J3_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="330.20,-8.00 341.49,-7.50 349.63,-6.40 357.15,-5.30 366.60,-4.80"/>
        <lane id=":J3_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="330.20,-4.80 341.49,-4.30 349.63,-3.20 357.15,-2.10 366.60,-1.60"/>
    </edge>
    <edge id=":J3_0_7" function="internal">
        <lane id=":J3_0_7_0" index="0" disallow="pedestrian" speed="11.77" length="8.38" width="3.20" shape="330.20,-1.60 338.55,-0.90"/>
        <lane id=":J3_0_7_1" index="1" disallow="pedestrian" speed="11.27" length="7.31" width="3.20" shape="330.20,-1.60 337.47,-0.90"/>
    </edge>
    <edge id=":J3_0_12" function="internal">
        <lane id=":J3_0_12_0" index="0" disallow="pedestrian" speed="11.77" length="23.57" width="3.20" shape="338.55,-0.90 340.96,-0.69 348.65,2.02 353.26,6.56 354.80,12.90"/>
        <lane id=":J3_0_12_1" index="1" disallow="pedestrian" speed="11.27" length="21.85" width="3.20" shape="337.47,-0.90 339.56,-0.69 346.25,2.02 350.26,6.56 351.60,12.90"/>
    </edge>
    <edge id=":J3_0_c0" function="crossing" crossingEdges="J3_0_J3_1 J3_1_J3_0.L">
        <lane id=":J3_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="359.60,10.90 337.20,10.90" outlineShape="359.60,12.90 337.20,12.90 337.01,10.91 336.42,9.29 336.12,8.90 360.68,8.90 360.38,9.29 359.79,10.91"/>
    </edge>
    <edge id=":J3_0_c1" function="crossing" crossingEdges="J3_0_J4_0 J4_0_J3_0">
        <lane id=":J3_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="364.60,-6.40 364.60,6.40" outlineShape="366.60,-6.50 366.60,6.50 364.46,6.58 362.71,7.12 362.60,7.20 362.60,-6.52"/>
    </edge>
    <edge id=":J3_0_c2" function="crossing" crossingEdges="J3_0_EL_south_T EL_south_T_J3_0.L">
        <lane id=":J3_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="332.20,6.40 332.20,-9.60" outlineShape="330.20,6.50 330.20,-9.70 334.20,-9.48 334.20,7.20 334.09,7.12 332.34,6.58"/>
    </edge>
    <edge id=":J3_0_w0" function="walkingarea">
        <lane id=":J3_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="330.20,6.40 330.20,8.90 334.20,12.90 337.20,12.90 337.01,10.91 336.42,9.29 335.45,8.03 334.09,7.12 332.34,6.58"/>
    </edge>
    <edge id=":J3_0_w1" function="walkingarea">
        <lane id=":J3_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="359.60,12.90 362.60,12.90 366.60,8.90 366.60,6.40 364.46,6.58 362.71,7.12 361.35,8.03 360.38,9.29 359.79,10.91"/>
    </edge>
    <edge id=":J3_0_w2" function="walkingarea">
        <lane id=":J3_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="23.83" width="4.00" shape="366.60,-6.40 366.60,-8.90 330.20,-12.10 330.20,-9.60 337.97,-9.36 343.70,-8.77 348.40,-8.00 353.10,-7.23 358.83,-6.64"/>
    </edge>
    <edge id=":J3_0_J3_1_bay_0" function="internal">
        <lane id=":J3_0_J3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="358.00,73.00 358.50,77.21 359.60,80.00 360.70,82.79 361.20,87.00"/>
        <lane id=":J3_0_J3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="354.80,73.00 355.30,77.21 356.40,80.00 357.50,82.79 358.00,87.00"/>
        <lane id=":J3_0_J3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,73.00 352.10,77.21 353.20,80.00 354.30,82.79 354.80,87.00"/>
        <lane id=":J3_0_J3_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,73.00 351.60,87.00"/>
    </edge>
    <edge id=":J3_0_J3_1_bay_w0" function="walkingarea">
        <lane id=":J3_0_J3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="362.80,87.00 365.80,87.00 362.60,73.00 359.60,73.00 359.84,76.03 360.43,78.23 361.20,80.00 361.97,81.77 362.56,83.97"/>
    </edge>
    <edge id=":J3_0_J4_0_bay_0" function="internal">
        <lane id=":J3_0_J4_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,-4.80 407.21,-5.30 410.00,-6.40 412.79,-7.50 417.00,-8.00"/>
        <lane id=":J3_0_J4_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,-1.60 407.21,-2.10 410.00,-3.20 412.79,-4.30 417.00,-4.80"/>
        <lane id=":J3_0_J4_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,-1.60 417.00,-1.60"/>
    </edge>
    <edge id=":J3_0_J4_0_bay_w0" function="walkingarea">
        <lane id=":J3_0_J4_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="417.00,-9.60 417.00,-12.10 403.00,-8.90 403.00,-6.40 406.03,-6.64 408.23,-7.23 410.00,-8.00 411.77,-8.77 413.97,-9.36"/>
    </edge>
    <edge id=":J3_1_0" function="internal">
        <lane id=":J3_1_0_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="338.80,139.20 338.26,135.88 336.65,133.50 334.20,132.20"/>
    </edge>
    <edge id=":J3_1_1" function="internal">
        <lane id=":J3_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="338.80,139.20 339.30,133.70 340.40,130.00 341.50,126.30 342.00,120.80"/>
        <lane id=":J3_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="342.00,139.20 342.50,133.70 343.60,130.00 344.70,126.30 345.20,120.80"/>
        <lane id=":J3_1_1_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="345.20,139.20 345.70,133.70 346.80,130.00 347.90,126.30 348.40,120.80"/>
    </edge>
    <edge id=":J3_1_4" function="internal">
        <lane id=":J3_1_4_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="348.40,139.20 349.44,135.53"/>
    </edge>
    <edge id=":J3_1_16" function="internal">
        <lane id=":J3_1_16_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="334.20,132.20 333.96,132.07 330.20,131.60"/>
    </edge>
    <edge id=":J3_1_17" function="internal">
        <lane id=":J3_1_17_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="349.44,135.53 349.74,134.48 353.75,131.10 360.44,129.08 369.80,128.40"/>
    </edge>
    <edge id=":J3_1_5" function="internal">
        <lane id=":J3_1_5_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="369.80,131.60 364.64,132.07 360.95,133.50 359.37,135.20"/>
    </edge>
    <edge id=":J3_1_6" function="internal">
        <lane id=":J3_1_6_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="369.80,131.60 330.20,131.60"/>
    </edge>
    <edge id=":J3_1_7" function="internal">
        <lane id=":J3_1_7_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="369.80,131.60 360.44,130.92"/>
    </edge>
    <edge id=":J3_1_18" function="internal">
        <lane id=":J3_1_18_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="359.37,135.20 358.74,135.88 358.00,139.20"/>
    </edge>
    <edge id=":J3_1_19" function="internal">
        <lane id=":J3_1_19_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="360.44,130.92 353.75,128.90 349.74,125.53 348.40,120.80"/>
    </edge>
    <edge id=":J3_1_8" function="internal">
        <lane id=":J3_1_8_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="361.20,120.80 361.74,124.13 363.35,126.50 365.80,127.80"/>
    </edge>
    <edge id=":J3_1_9" function="internal">
        <lane id=":J3_1_9_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="361.20,120.80 360.70,126.30 359.60,130.00 358.50,133.70 358.00,139.20"/>
        <lane id=":J3_1_9_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="358.00,120.80 357.50,126.30 356.40,130.00 355.30,133.70 354.80,139.20"/>
        <lane id=":J3_1_9_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="354.80,120.80 354.30,126.30 353.20,130.00 352.10,133.70 351.60,139.20"/>
    </edge>
    <edge id=":J3_1_12" function="internal">
        <lane id=":J3_1_12_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="351.60,120.80 350.56,124.47"/>
    </edge>
    <edge id=":J3_1_20" function="internal">
        <lane id=":J3_1_20_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="365.80,127.80 366.04,127.93 369.80,128.40"/>
    </edge>
    <edge id=":J3_1_21" function="internal">
        <lane id=":J3_1_21_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="350.56,124.47 350.26,125.52 346.25,128.90 339.56,130.92 330.20,131.60"/>
    </edge>
    <edge id=":J3_1_13" function="internal">
        <lane id=":J3_1_13_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="330.20,128.40 335.36,127.93 339.05,126.50 340.63,124.80"/>
    </edge>
    <edge id=":J3_1_14" function="internal">
        <lane id=":J3_1_14_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="330.20,128.40 369.80,128.40"/>
    </edge>
    <edge id=":J3_1_15" function="internal">
        <lane id=":J3_1_15_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="330.20,128.40 339.56,129.08"/>
    </edge>
    <edge id=":J3_1_22" function="internal">
        <lane id=":J3_1_22_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="340.63,124.80 341.26,124.12 342.00,120.80"/>
    </edge>
    <edge id=":J3_1_23" function="internal">
        <lane id=":J3_1_23_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="339.56,129.08 346.25,131.10 350.26,134.47 351.60,139.20"/>
    </edge>
    <edge id=":J3_1_c0" function="crossing" crossingEdges="J3_1_J3_2 J3_2_J3_1.L">
        <lane id=":J3_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="359.60,137.20 337.20,137.20" outlineShape="359.60,139.20 337.20,139.20 337.01,137.37 336.42,135.87 335.87,135.20 361.54,135.20 360.73,135.87 359.88,137.37"/>
    </edge>
    <edge id=":J3_1_c1" function="crossing" crossingEdges="J3_1_J4_1 J4_1_J3_1">
        <lane id=":J3_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="367.80,126.80 367.80,133.20" outlineShape="369.80,126.70 369.80,133.30 366.68,133.37 365.80,133.54 365.80,126.07 365.91,126.13 367.66,126.63"/>
    </edge>
    <edge id=":J3_1_c2" function="crossing" crossingEdges="J3_1_J3_0 J3_0_J3_1.L">
        <lane id=":J3_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="340.40,122.80 362.80,122.80" outlineShape="340.40,120.80 362.80,120.80 362.99,122.63 363.58,124.13 364.13,124.80 338.46,124.80 339.27,124.13 340.12,122.63"/>
    </edge>
    <edge id=":J3_1_c3" function="crossing" crossingEdges="J3_1_J2_1 J2_1_J3_1">
        <lane id=":J3_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="332.20,133.20 332.20,126.80" outlineShape="330.20,133.30 330.20,126.70 333.32,126.63 334.20,126.46 334.20,133.93 334.09,133.87 332.34,133.37"/>
    </edge>
    <edge id=":J3_1_w0" function="walkingarea">
        <lane id=":J3_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="330.20,133.20 330.20,135.20 334.20,139.20 337.20,139.20 337.01,137.37 336.42,135.87 335.45,134.70 334.09,133.87 332.34,133.37"/>
    </edge>
    <edge id=":J3_1_w1" function="walkingarea">
        <lane id=":J3_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="359.60,139.20 362.60,139.20 369.80,135.20 369.80,133.20 366.68,133.37 364.13,133.87 362.15,134.70 360.73,135.87 359.88,137.37"/>
    </edge>
    <edge id=":J3_1_w2" function="walkingarea">
        <lane id=":J3_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="369.80,126.80 369.80,124.80 365.80,120.80 362.80,120.80 362.99,122.63 363.58,124.13 364.55,125.30 365.91,126.13 367.66,126.63"/>
    </edge>
    <edge id=":J3_1_w3" function="walkingarea">
        <lane id=":J3_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="340.40,120.80 337.40,120.80 330.20,124.80 330.20,126.80 333.32,126.63 335.87,126.13 337.85,125.30 339.27,124.13 340.12,122.63"/>
    </edge>
    <edge id=":J3_1_J3_0_bay_0" function="internal">
        <lane id=":J3_1_J3_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="342.00,57.00 341.50,52.79 340.40,50.00 339.30,47.21 338.80,43.00"/>
        <lane id=":J3_1_J3_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="345.20,57.00 344.70,52.79 343.60,50.00 342.50,47.21 342.00,43.00"/>
        <lane id=":J3_1_J3_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,57.00 347.90,52.79 346.80,50.00 345.70,47.21 345.20,43.00"/>
        <lane id=":J3_1_J3_0_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,57.00 348.40,43.00"/>
    </edge>
    <edge id=":J3_1_J3_0_bay_w0" function="walkingarea">
        <lane id=":J3_1_J3_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="337.20,43.00 334.20,43.00 337.40,57.00 340.40,57.00 340.16,53.97 339.57,51.77 338.80,50.00 338.03,48.23 337.44,46.03"/>
    </edge>
    <edge id=":J3_1_J3_2_bay_0" function="internal">
        <lane id=":J3_1_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="358.00,183.00 358.50,187.21 359.60,190.00 360.70,192.79 361.20,197.00"/>
        <lane id=":J3_1_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="354.80,183.00 355.30,187.21 356.40,190.00 357.50,192.79 358.00,197.00"/>
        <lane id=":J3_1_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,183.00 352.10,187.21 353.20,190.00 354.30,192.79 354.80,197.00"/>
        <lane id=":J3_1_J3_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,183.00 351.60,197.00"/>
    </edge>
    <edge id=":J3_1_J3_2_bay_w0" function="walkingarea">
        <lane id=":J3_1_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="362.80,197.00 365.80,197.00 362.60,183.00 359.60,183.00 359.84,186.03 360.43,188.23 361.20,190.00 361.97,191.77 362.56,193.97"/>
    </edge>
    <edge id=":J3_2_0" function="internal">
        <lane id=":J3_2_0_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="338.80,256.10 338.26,251.16 336.65,247.62 334.20,245.69"/>
    </edge>
    <edge id=":J3_2_1" function="internal">
        <lane id=":J3_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="338.80,256.10 339.30,246.52 340.40,240.00 341.50,233.48 342.00,223.90"/>
        <lane id=":J3_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="342.00,256.10 342.50,246.52 343.60,240.00 344.70,233.48 345.20,223.90"/>
        <lane id=":J3_2_1_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="345.20,256.10 345.70,246.52 346.80,240.00 347.90,233.48 348.40,223.90"/>
    </edge>
    <edge id=":J3_2_4" function="internal">
        <lane id=":J3_2_4_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="348.40,256.10 349.41,250.27"/>
    </edge>
    <edge id=":J3_2_20" function="internal">
        <lane id=":J3_2_20_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="334.20,245.69 333.96,245.51 330.20,244.80"/>
    </edge>
    <edge id=":J3_2_21" function="internal">
        <lane id=":J3_2_21_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="349.41,250.27 349.74,248.36 353.75,242.83 360.44,239.51 369.80,238.40"/>
    </edge>
    <edge id=":J3_2_5" function="internal">
        <lane id=":J3_2_5_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="369.80,248.00 364.64,248.51 360.95,250.03 359.14,252.10"/>
    </edge>
    <edge id=":J3_2_6" function="internal">
        <lane id=":J3_2_6_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="369.80,248.00 330.20,244.80"/>
        <lane id=":J3_2_6_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="369.80,244.80 330.20,241.60"/>
    </edge>
    <edge id=":J3_2_8" function="internal">
        <lane id=":J3_2_8_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="369.80,241.60 359.04,240.49 357.86,239.98"/>
        <lane id=":J3_2_8_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="369.80,241.60 360.44,240.49 359.74,240.15"/>
    </edge>
    <edge id=":J3_2_22" function="internal">
        <lane id=":J3_2_22_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="359.14,252.10 358.74,252.56 358.00,256.10"/>
    </edge>
    <edge id=":J3_2_23" function="internal">
        <lane id=":J3_2_23_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="357.86,239.98 351.35,237.17 346.74,231.64 345.20,223.90"/>
        <lane id=":J3_2_23_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="359.74,240.15 353.75,237.17 349.74,231.64 348.40,223.90"/>
    </edge>
    <edge id=":J3_2_10" function="internal">
        <lane id=":J3_2_10_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="361.20,223.90 361.74,228.84 363.35,232.38 365.80,234.31"/>
    </edge>
    <edge id=":J3_2_11" function="internal">
        <lane id=":J3_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="361.20,223.90 360.70,233.48 359.60,240.00 358.50,246.52 358.00,256.10"/>
        <lane id=":J3_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="358.00,223.90 357.50,233.48 356.40,240.00 355.30,246.52 354.80,256.10"/>
        <lane id=":J3_2_11_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="354.80,223.90 354.30,233.48 353.20,240.00 352.10,246.52 351.60,256.10"/>
    </edge>
    <edge id=":J3_2_14" function="internal">
        <lane id=":J3_2_14_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="351.60,223.90 350.59,229.73"/>
    </edge>
    <edge id=":J3_2_24" function="internal">
        <lane id=":J3_2_24_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="365.80,234.31 366.04,234.49 369.80,235.20"/>
    </edge>
    <edge id=":J3_2_25" function="internal">
        <lane id=":J3_2_25_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="350.59,229.73 350.26,231.64 346.25,237.17 339.56,240.49 330.20,241.60"/>
    </edge>
    <edge id=":J3_2_15" function="internal">
        <lane id=":J3_2_15_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="330.20,232.00 335.36,231.49 339.05,229.97 340.86,227.90"/>
    </edge>
    <edge id=":J3_2_16" function="internal">
        <lane id=":J3_2_16_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="330.20,232.00 369.80,235.20"/>
        <lane id=":J3_2_16_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="330.20,235.20 369.80,238.40"/>
    </edge>
    <edge id=":J3_2_18" function="internal">
        <lane id=":J3_2_18_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="330.20,238.40 340.96,239.51 342.14,240.02"/>
        <lane id=":J3_2_18_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="330.20,238.40 339.56,239.51 340.26,239.85"/>
    </edge>
    <edge id=":J3_2_26" function="internal">
        <lane id=":J3_2_26_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="340.86,227.90 341.26,227.44 342.00,223.90"/>
    </edge>
    <edge id=":J3_2_27" function="internal">
        <lane id=":J3_2_27_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="342.14,240.02 348.65,242.83 353.26,248.36 354.80,256.10"/>
        <lane id=":J3_2_27_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="340.26,239.85 346.25,242.83 350.26,248.36 351.60,256.10"/>
    </edge>
    <edge id=":J3_2_c0" function="crossing" crossingEdges="J3_2_J3_3 J3_3_J3_2.L">
        <lane id=":J3_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="359.60,254.10 337.20,254.10" outlineShape="359.60,256.10 337.20,256.10 337.01,253.14 336.76,252.10 361.17,252.10 360.73,252.49 359.88,254.11"/>
    </edge>
    <edge id=":J3_2_c1" function="crossing" crossingEdges="J3_2_J4_2 J4_2_J3_2.L">
        <lane id=":J3_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="367.80,233.60 367.80,249.60" outlineShape="369.80,233.50 369.80,249.70 366.68,249.78 365.80,249.97 365.80,232.41 365.91,232.52 367.66,233.33"/>
    </edge>
    <edge id=":J3_2_c2" function="crossing" crossingEdges="J3_2_J3_1 J3_1_J3_2.L">
        <lane id=":J3_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="340.40,225.90 362.80,225.90" outlineShape="340.40,223.90 362.80,223.90 362.99,226.86 363.24,227.90 338.83,227.90 339.27,227.51 340.12,225.89"/>
    </edge>
    <edge id=":J3_2_c3" function="crossing" crossingEdges="J3_2_J2_2 J2_2_J3_2.L">
        <lane id=":J3_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="332.20,246.40 332.20,230.40" outlineShape="330.20,246.50 330.20,230.30 333.32,230.22 334.20,230.03 334.20,247.59 334.09,247.48 332.34,246.67"/>
    </edge>
    <edge id=":J3_2_w0" function="walkingarea">
        <lane id=":J3_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="330.20,246.40 330.20,248.90 334.20,256.10 337.20,256.10 337.01,253.14 336.42,250.71 335.45,248.82 334.09,247.48 332.34,246.67"/>
    </edge>
    <edge id=":J3_2_w1" function="walkingarea">
        <lane id=":J3_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="359.60,256.10 362.60,256.10 369.80,252.10 369.80,249.60 366.68,249.78 364.13,250.32 362.15,251.22 360.73,252.49 359.88,254.11"/>
    </edge>
    <edge id=":J3_2_w2" function="walkingarea">
        <lane id=":J3_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="369.80,233.60 369.80,231.10 365.80,223.90 362.80,223.90 362.99,226.86 363.58,229.29 364.55,231.18 365.91,232.52 367.66,233.33"/>
    </edge>
    <edge id=":J3_2_w3" function="walkingarea">
        <lane id=":J3_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="340.40,223.90 337.40,223.90 330.20,227.90 330.20,230.40 333.32,230.22 335.87,229.68 337.85,228.78 339.27,227.51 340.12,225.89"/>
    </edge>
    <edge id=":J3_2_J2_2_bay_0" function="internal">
        <lane id=":J3_2_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="277.00,244.80 272.79,245.30 270.00,246.40 267.21,247.50 263.00,248.00"/>
        <lane id=":J3_2_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="277.00,241.60 272.79,242.10 270.00,243.20 267.21,244.30 263.00,244.80"/>
        <lane id=":J3_2_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="277.00,241.60 263.00,241.60"/>
    </edge>
    <edge id=":J3_2_J2_2_bay_w0" function="walkingarea">
        <lane id=":J3_2_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="263.00,249.60 263.00,252.10 277.00,248.90 277.00,246.40 273.97,246.64 271.77,247.23 270.00,248.00 268.23,248.77 266.03,249.36"/>
    </edge>
    <edge id=":J3_2_J3_1_bay_0" function="internal">
        <lane id=":J3_2_J3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="342.00,187.00 341.50,182.79 340.40,180.00 339.30,177.21 338.80,173.00"/>
        <lane id=":J3_2_J3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="345.20,187.00 344.70,182.79 343.60,180.00 342.50,177.21 342.00,173.00"/>
        <lane id=":J3_2_J3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,187.00 347.90,182.79 346.80,180.00 345.70,177.21 345.20,173.00"/>
        <lane id=":J3_2_J3_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,187.00 348.40,173.00"/>
    </edge>
    <edge id=":J3_2_J3_1_bay_w0" function="walkingarea">
        <lane id=":J3_2_J3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="337.20,173.00 334.20,173.00 337.40,187.00 340.40,187.00 340.16,183.97 339.57,181.77 338.80,180.00 338.03,178.23 337.44,176.03"/>
    </edge>
    <edge id=":J3_2_J3_3_bay_0" function="internal">
        <lane id=":J3_2_J3_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="358.00,293.00 358.50,297.21 359.60,300.00 360.70,302.79 361.20,307.00"/>
        <lane id=":J3_2_J3_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="354.80,293.00 355.30,297.21 356.40,300.00 357.50,302.79 358.00,307.00"/>
        <lane id=":J3_2_J3_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,293.00 352.10,297.21 353.20,300.00 354.30,302.79 354.80,307.00"/>
        <lane id=":J3_2_J3_3_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,293.00 351.60,307.00"/>
    </edge>
    <edge id=":J3_2_J3_3_bay_w0" function="walkingarea">
        <lane id=":J3_2_J3_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="362.80,307.00 365.80,307.00 362.60,293.00 359.60,293.00 359.84,296.03 360.43,298.23 361.20,300.00 361.97,301.77 362.56,303.97"/>
    </edge>
    <edge id=":J3_2_J4_2_bay_0" function="internal">
        <lane id=":J3_2_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,235.20 407.21,234.70 410.00,233.60 412.79,232.50 417.00,232.00"/>
        <lane id=":J3_2_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,238.40 407.21,237.90 410.00,236.80 412.79,235.70 417.00,235.20"/>
        <lane id=":J3_2_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,238.40 417.00,238.40"/>
    </edge>
    <edge id=":J3_2_J4_2_bay_w0" function="walkingarea">
        <lane id=":J3_2_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="417.00,230.40 417.00,227.90 403.00,231.10 403.00,233.60 406.03,233.36 408.23,232.77 410.00,232.00 411.77,231.23 413.97,230.64"/>
    </edge>
    <edge id=":J3_3_0" function="internal">
        <lane id=":J3_3_0_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="338.80,359.20 338.26,355.88 336.65,353.50 334.20,352.20"/>
    </edge>
    <edge id=":J3_3_1" function="internal">
        <lane id=":J3_3_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="338.80,359.20 339.30,353.70 340.40,350.00 341.50,346.30 342.00,340.80"/>
        <lane id=":J3_3_1_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="342.00,359.20 342.50,353.70 343.60,350.00 344.70,346.30 345.20,340.80"/>
        <lane id=":J3_3_1_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="345.20,359.20 345.70,353.70 346.80,350.00 347.90,346.30 348.40,340.80"/>
    </edge>
    <edge id=":J3_3_4" function="internal">
        <lane id=":J3_3_4_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="348.40,359.20 349.44,355.53"/>
    </edge>
    <edge id=":J3_3_16" function="internal">
        <lane id=":J3_3_16_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="334.20,352.20 333.96,352.08 330.20,351.60"/>
    </edge>
    <edge id=":J3_3_17" function="internal">
        <lane id=":J3_3_17_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="349.44,355.53 349.74,354.47 353.75,351.10 360.44,349.07 369.80,348.40"/>
    </edge>
    <edge id=":J3_3_5" function="internal">
        <lane id=":J3_3_5_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="369.80,351.60 364.64,352.07 360.95,353.50 359.37,355.20"/>
    </edge>
    <edge id=":J3_3_6" function="internal">
        <lane id=":J3_3_6_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="369.80,351.60 330.20,351.60"/>
    </edge>
    <edge id=":J3_3_7" function="internal">
        <lane id=":J3_3_7_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="369.80,351.60 360.44,350.93"/>
    </edge>
    <edge id=":J3_3_18" function="internal">
        <lane id=":J3_3_18_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="359.37,355.20 358.74,355.88 358.00,359.20"/>
    </edge>
    <edge id=":J3_3_19" function="internal">
        <lane id=":J3_3_19_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="360.44,350.93 353.75,348.90 349.74,345.53 348.40,340.80"/>
    </edge>
    <edge id=":J3_3_8" function="internal">
        <lane id=":J3_3_8_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="361.20,340.80 361.74,344.12 363.35,346.50 365.80,347.80"/>
    </edge>
    <edge id=":J3_3_9" function="internal">
        <lane id=":J3_3_9_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="361.20,340.80 360.70,346.30 359.60,350.00 358.50,353.70 358.00,359.20"/>
        <lane id=":J3_3_9_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="358.00,340.80 357.50,346.30 356.40,350.00 355.30,353.70 354.80,359.20"/>
        <lane id=":J3_3_9_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="354.80,340.80 354.30,346.30 353.20,350.00 352.10,353.70 351.60,359.20"/>
    </edge>
    <edge id=":J3_3_12" function="internal">
        <lane id=":J3_3_12_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="351.60,340.80 350.56,344.47"/>
    </edge>
    <edge id=":J3_3_20" function="internal">
        <lane id=":J3_3_20_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="365.80,347.80 366.04,347.92 369.80,348.40"/>
    </edge>
    <edge id=":J3_3_21" function="internal">
        <lane id=":J3_3_21_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="350.56,344.47 350.26,345.53 346.25,348.90 339.56,350.93 330.20,351.60"/>
    </edge>
    <edge id=":J3_3_13" function="internal">
        <lane id=":J3_3_13_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="330.20,348.40 335.36,347.93 339.05,346.50 340.63,344.80"/>
    </edge>
    <edge id=":J3_3_14" function="internal">
        <lane id=":J3_3_14_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="330.20,348.40 369.80,348.40"/>
    </edge>
    <edge id=":J3_3_15" function="internal">
        <lane id=":J3_3_15_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="330.20,348.40 339.56,349.07"/>
    </edge>
    <edge id=":J3_3_22" function="internal">
        <lane id=":J3_3_22_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="340.63,344.80 341.26,344.12 342.00,340.80"/>
    </edge>
    <edge id=":J3_3_23" function="internal">
        <lane id=":J3_3_23_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="339.56,349.07 346.25,351.10 350.26,354.47 351.60,359.20"/>
    </edge>
    <edge id=":J3_3_c0" function="crossing" crossingEdges="J3_3_J3_4 J3_4_J3_3.L">
        <lane id=":J3_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="359.60,357.20 337.20,357.20" outlineShape="359.60,359.20 337.20,359.20 337.01,357.37 336.42,355.87 335.87,355.20 361.54,355.20 360.73,355.87 359.88,357.37"/>
    </edge>
    <edge id=":J3_3_c1" function="crossing" crossingEdges="J3_3_J4_3 J4_3_J3_3">
        <lane id=":J3_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="367.80,346.80 367.80,353.20" outlineShape="369.80,346.80 369.80,353.20 366.68,353.37 365.80,353.54 365.80,346.07 365.91,346.13 367.66,346.63"/>
    </edge>
    <edge id=":J3_3_c2" function="crossing" crossingEdges="J3_3_J3_2 J3_2_J3_3.L">
        <lane id=":J3_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="340.40,342.80 362.80,342.80" outlineShape="340.40,340.80 362.80,340.80 362.99,342.63 363.58,344.13 364.13,344.80 338.46,344.80 339.27,344.13 340.12,342.63"/>
    </edge>
    <edge id=":J3_3_c3" function="crossing" crossingEdges="J3_3_J2_3 J2_3_J3_3">
        <lane id=":J3_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="332.20,353.20 332.20,346.80" outlineShape="330.20,353.20 330.20,346.80 333.32,346.63 334.20,346.46 334.20,353.93 334.09,353.87 332.34,353.37"/>
    </edge>
    <edge id=":J3_3_w0" function="walkingarea">
        <lane id=":J3_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="330.20,353.20 330.20,355.20 334.20,359.20 337.20,359.20 337.01,357.37 336.42,355.87 335.45,354.70 334.09,353.87 332.34,353.37"/>
    </edge>
    <edge id=":J3_3_w1" function="walkingarea">
        <lane id=":J3_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="359.60,359.20 362.60,359.20 369.80,355.20 369.80,353.20 366.68,353.37 364.13,353.87 362.15,354.70 360.73,355.87 359.88,357.37"/>
    </edge>
    <edge id=":J3_3_w2" function="walkingarea">
        <lane id=":J3_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="369.80,346.80 369.80,344.80 365.80,340.80 362.80,340.80 362.99,342.63 363.58,344.13 364.55,345.30 365.91,346.13 367.66,346.63"/>
    </edge>
    <edge id=":J3_3_w3" function="walkingarea">
        <lane id=":J3_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="340.40,340.80 337.40,340.80 330.20,344.80 330.20,346.80 333.32,346.63 335.87,346.13 337.85,345.30 339.27,344.13 340.12,342.63"/>
    </edge>
    <edge id=":J3_3_J3_2_bay_0" function="internal">
        <lane id=":J3_3_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="342.00,297.00 341.50,292.79 340.40,290.00 339.30,287.21 338.80,283.00"/>
        <lane id=":J3_3_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="345.20,297.00 344.70,292.79 343.60,290.00 342.50,287.21 342.00,283.00"/>
        <lane id=":J3_3_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,297.00 347.90,292.79 346.80,290.00 345.70,287.21 345.20,283.00"/>
        <lane id=":J3_3_J3_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,297.00 348.40,283.00"/>
    </edge>
    <edge id=":J3_3_J3_2_bay_w0" function="walkingarea">
        <lane id=":J3_3_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="337.20,283.00 334.20,283.00 337.40,297.00 340.40,297.00 340.16,293.97 339.57,291.77 338.80,290.00 338.03,288.23 337.44,286.03"/>
    </edge>
    <edge id=":J3_3_J3_4_bay_0" function="internal">
        <lane id=":J3_3_J3_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="358.00,403.00 358.50,407.21 359.60,410.00 360.70,412.79 361.20,417.00"/>
        <lane id=":J3_3_J3_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="354.80,403.00 355.30,407.21 356.40,410.00 357.50,412.79 358.00,417.00"/>
        <lane id=":J3_3_J3_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,403.00 352.10,407.21 353.20,410.00 354.30,412.79 354.80,417.00"/>
        <lane id=":J3_3_J3_4_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,403.00 351.60,417.00"/>
    </edge>
    <edge id=":J3_3_J3_4_bay_w0" function="walkingarea">
        <lane id=":J3_3_J3_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="362.80,417.00 365.80,417.00 362.60,403.00 359.60,403.00 359.84,406.03 360.43,408.23 361.20,410.00 361.97,411.77 362.56,413.97"/>
    </edge>
    <edge id=":J3_4_0" function="internal">
        <lane id=":J3_4_0_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="338.80,476.10 338.26,471.16 336.65,467.62 334.20,465.69"/>
    </edge>
    <edge id=":J3_4_1" function="internal">
        <lane id=":J3_4_1_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="338.80,476.10 339.30,466.52 340.40,460.00 341.50,453.48 342.00,443.90"/>
        <lane id=":J3_4_1_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="342.00,476.10 342.50,466.52 343.60,460.00 344.70,453.48 345.20,443.90"/>
        <lane id=":J3_4_1_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="345.20,476.10 345.70,466.52 346.80,460.00 347.90,453.48 348.40,443.90"/>
    </edge>
    <edge id=":J3_4_4" function="internal">
        <lane id=":J3_4_4_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="348.40,476.10 349.41,470.27"/>
    </edge>
    <edge id=":J3_4_20" function="internal">
        <lane id=":J3_4_20_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="334.20,465.69 333.96,465.51 330.20,464.80"/>
    </edge>
    <edge id=":J3_4_21" function="internal">
        <lane id=":J3_4_21_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="349.41,470.27 349.74,468.36 353.75,462.83 360.44,459.51 369.80,458.40"/>
    </edge>
    <edge id=":J3_4_5" function="internal">
        <lane id=":J3_4_5_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="369.80,468.00 364.64,468.51 360.95,470.02 359.14,472.10"/>
    </edge>
    <edge id=":J3_4_6" function="internal">
        <lane id=":J3_4_6_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="369.80,468.00 330.20,464.80"/>
        <lane id=":J3_4_6_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="369.80,464.80 330.20,461.60"/>
    </edge>
    <edge id=":J3_4_8" function="internal">
        <lane id=":J3_4_8_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="369.80,461.60 359.04,460.49 357.86,459.98"/>
        <lane id=":J3_4_8_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="369.80,461.60 360.44,460.49 359.74,460.15"/>
    </edge>
    <edge id=":J3_4_22" function="internal">
        <lane id=":J3_4_22_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="359.14,472.10 358.74,472.56 358.00,476.10"/>
    </edge>
    <edge id=":J3_4_23" function="internal">
        <lane id=":J3_4_23_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="357.86,459.98 351.35,457.18 346.74,451.64 345.20,443.90"/>
        <lane id=":J3_4_23_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="359.74,460.15 353.75,457.18 349.74,451.64 348.40,443.90"/>
    </edge>
    <edge id=":J3_4_10" function="internal">
        <lane id=":J3_4_10_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="361.20,443.90 361.74,448.84 363.35,452.38 365.80,454.31"/>
    </edge>
    <edge id=":J3_4_11" function="internal">
        <lane id=":J3_4_11_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="361.20,443.90 360.70,453.48 359.60,460.00 358.50,466.52 358.00,476.10"/>
        <lane id=":J3_4_11_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="358.00,443.90 357.50,453.48 356.40,460.00 355.30,466.52 354.80,476.10"/>
        <lane id=":J3_4_11_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="354.80,443.90 354.30,453.48 353.20,460.00 352.10,466.52 351.60,476.10"/>
    </edge>
    <edge id=":J3_4_14" function="internal">
        <lane id=":J3_4_14_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="351.60,443.90 350.59,449.73"/>
    </edge>
    <edge id=":J3_4_24" function="internal">
        <lane id=":J3_4_24_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="365.80,454.31 366.04,454.49 369.80,455.20"/>
    </edge>
    <edge id=":J3_4_25" function="internal">
        <lane id=":J3_4_25_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="350.59,449.73 350.26,451.64 346.25,457.17 339.56,460.49 330.20,461.60"/>
    </edge>
    <edge id=":J3_4_15" function="internal">
        <lane id=":J3_4_15_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="330.20,452.00 335.36,451.49 339.05,449.98 340.86,447.90"/>
    </edge>
    <edge id=":J3_4_16" function="internal">
        <lane id=":J3_4_16_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="330.20,452.00 369.80,455.20"/>
        <lane id=":J3_4_16_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="330.20,455.20 369.80,458.40"/>
    </edge>
    <edge id=":J3_4_18" function="internal">
        <lane id=":J3_4_18_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="330.20,458.40 340.96,459.51 342.14,460.02"/>
        <lane id=":J3_4_18_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="330.20,458.40 339.56,459.51 340.26,459.85"/>
    </edge>
    <edge id=":J3_4_26" function="internal">
        <lane id=":J3_4_26_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="340.86,447.90 341.26,447.44 342.00,443.90"/>
    </edge>
    <edge id=":J3_4_27" function="internal">
        <lane id=":J3_4_27_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="342.14,460.02 348.65,462.82 353.26,468.36 354.80,476.10"/>
        <lane id=":J3_4_27_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="340.26,459.85 346.25,462.82 350.26,468.36 351.60,476.10"/>
    </edge>
    <edge id=":J3_4_c0" function="crossing" crossingEdges="J3_4_J3_5 J3_5_J3_4.L">
        <lane id=":J3_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="359.60,474.10 337.20,474.10" outlineShape="359.60,476.10 337.20,476.10 337.01,473.14 336.76,472.10 361.17,472.10 360.73,472.49 359.88,474.11"/>
    </edge>
    <edge id=":J3_4_c1" function="crossing" crossingEdges="J3_4_J4_4 J4_4_J3_4.L">
        <lane id=":J3_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="367.80,453.60 367.80,469.60" outlineShape="369.80,453.60 369.80,469.60 366.68,469.78 365.80,469.97 365.80,452.41 365.91,452.52 367.66,453.33"/>
    </edge>
    <edge id=":J3_4_c2" function="crossing" crossingEdges="J3_4_J3_3 J3_3_J3_4.L">
        <lane id=":J3_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="340.40,445.90 362.80,445.90" outlineShape="340.40,443.90 362.80,443.90 362.99,446.86 363.24,447.90 338.83,447.90 339.27,447.51 340.12,445.89"/>
    </edge>
    <edge id=":J3_4_c3" function="crossing" crossingEdges="J3_4_J2_4 J2_4_J3_4.L">
        <lane id=":J3_4_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="332.20,466.40 332.20,450.40" outlineShape="330.20,466.40 330.20,450.40 333.32,450.22 334.20,450.03 334.20,467.59 334.09,467.48 332.34,466.67"/>
    </edge>
    <edge id=":J3_4_w0" function="walkingarea">
        <lane id=":J3_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="330.20,466.40 330.20,468.90 334.20,476.10 337.20,476.10 337.01,473.14 336.42,470.71 335.45,468.83 334.09,467.48 332.34,466.67"/>
    </edge>
    <edge id=":J3_4_w1" function="walkingarea">
        <lane id=":J3_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="359.60,476.10 362.60,476.10 369.80,472.10 369.80,469.60 366.68,469.78 364.13,470.32 362.15,471.23 360.73,472.49 359.88,474.11"/>
    </edge>
    <edge id=":J3_4_w2" function="walkingarea">
        <lane id=":J3_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="369.80,453.60 369.80,451.10 365.80,443.90 362.80,443.90 362.99,446.86 363.58,449.29 364.55,451.17 365.91,452.52 367.66,453.33"/>
    </edge>
    <edge id=":J3_4_w3" function="walkingarea">
        <lane id=":J3_4_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="340.40,443.90 337.40,443.90 330.20,447.90 330.20,450.40 333.32,450.22 335.87,449.68 337.85,448.77 339.27,447.51 340.12,445.89"/>
    </edge>
    <edge id=":J3_4_J2_4_bay_0" function="internal">
        <lane id=":J3_4_J2_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="277.00,464.80 272.79,465.30 270.00,466.40 267.21,467.50 263.00,468.00"/>
        <lane id=":J3_4_J2_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="277.00,461.60 272.79,462.10 270.00,463.20 267.21,464.30 263.00,464.80"/>
        <lane id=":J3_4_J2_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="277.00,461.60 263.00,461.60"/>
    </edge>
    <edge id=":J3_4_J2_4_bay_w0" function="walkingarea">
        <lane id=":J3_4_J2_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="263.00,469.60 263.00,472.10 266.03,471.86 268.23,471.27 270.00,470.50 271.77,469.73 273.97,469.14 277.00,468.90 277.00,466.40 273.97,466.64 271.77,467.23 270.00,468.00 268.23,468.77 266.03,469.36"/>
    </edge>
    <edge id=":J3_4_J3_3_bay_0" function="internal">
        <lane id=":J3_4_J3_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="342.00,407.00 341.50,402.79 340.40,400.00 339.30,397.21 338.80,393.00"/>
        <lane id=":J3_4_J3_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="345.20,407.00 344.70,402.79 343.60,400.00 342.50,397.21 342.00,393.00"/>
        <lane id=":J3_4_J3_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,407.00 347.90,402.79 346.80,400.00 345.70,397.21 345.20,393.00"/>
        <lane id=":J3_4_J3_3_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,407.00 348.40,393.00"/>
    </edge>
    <edge id=":J3_4_J3_3_bay_w0" function="walkingarea">
        <lane id=":J3_4_J3_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="337.20,393.00 334.20,393.00 337.40,407.00 340.40,407.00 340.16,403.97 339.57,401.77 338.80,400.00 338.03,398.23 337.44,396.03"/>
    </edge>
    <edge id=":J3_4_J3_5_bay_0" function="internal">
        <lane id=":J3_4_J3_5_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="358.00,533.00 358.50,537.21 359.60,540.00 360.70,542.79 361.20,547.00"/>
        <lane id=":J3_4_J3_5_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="354.80,533.00 355.30,537.21 356.40,540.00 357.50,542.79 358.00,547.00"/>
        <lane id=":J3_4_J3_5_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,533.00 352.10,537.21 353.20,540.00 354.30,542.79 354.80,547.00"/>
        <lane id=":J3_4_J3_5_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="351.60,533.00 351.60,547.00"/>
    </edge>
    <edge id=":J3_4_J3_5_bay_w0" function="walkingarea">
        <lane id=":J3_4_J3_5_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="362.80,547.00 365.80,547.00 362.60,533.00 359.60,533.00 359.84,536.03 360.43,538.23 361.20,540.00 361.97,541.77 362.56,543.97"/>
    </edge>
    <edge id=":J3_4_J4_4_bay_0" function="internal">
        <lane id=":J3_4_J4_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,455.20 407.21,454.70 410.00,453.60 412.79,452.50 417.00,452.00"/>
        <lane id=":J3_4_J4_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,458.40 407.21,457.90 410.00,456.80 412.79,455.70 417.00,455.20"/>
        <lane id=":J3_4_J4_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,458.40 417.00,458.40"/>
    </edge>
    <edge id=":J3_4_J4_4_bay_w0" function="walkingarea">
        <lane id=":J3_4_J4_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="417.00,450.40 417.00,447.90 413.97,448.14 411.77,448.73 410.00,449.50 408.23,450.27 406.03,450.86 403.00,451.10 403.00,453.60 406.03,453.36 408.23,452.77 410.00,452.00 411.77,451.23 413.97,450.64"/>
    </edge>
    <edge id=":J3_5_0" function="internal">
        <lane id=":J3_5_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="369.80,598.00 358.51,597.50 350.37,596.40 342.85,595.30 333.40,594.80"/>
        <lane id=":J3_5_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="369.80,594.80 358.51,594.30 350.37,593.20 342.85,592.10 333.40,591.60"/>
    </edge>
    <edge id=":J3_5_2" function="internal">
        <lane id=":J3_5_2_0" index="0" disallow="pedestrian" speed="11.77" length="8.38" width="3.20" shape="369.80,591.60 361.45,590.90"/>
        <lane id=":J3_5_2_1" index="1" disallow="pedestrian" speed="11.27" length="7.31" width="3.20" shape="369.80,591.60 362.53,590.90"/>
    </edge>
    <edge id=":J3_5_9" function="internal">
        <lane id=":J3_5_9_0" index="0" disallow="pedestrian" speed="11.77" length="23.57" width="3.20" shape="361.45,590.90 359.04,590.69 351.35,587.98 346.74,583.44 345.20,577.10"/>
        <lane id=":J3_5_9_1" index="1" disallow="pedestrian" speed="11.27" length="21.85" width="3.20" shape="362.53,590.90 360.44,590.69 353.75,587.98 349.74,583.44 348.40,577.10"/>
    </edge>
    <edge id=":J3_5_4" function="internal">
        <lane id=":J3_5_4_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="361.20,577.10 361.74,580.64 363.35,583.17 365.80,584.56"/>
    </edge>
    <edge id=":J3_5_5" function="internal">
        <lane id=":J3_5_5_0" index="0" disallow="pedestrian" speed="10.75" length="22.41" width="3.20" shape="351.60,577.10 350.46,583.44 347.05,587.98 341.36,590.69 337.40,591.14"/>
    </edge>
    <edge id=":J3_5_10" function="internal">
        <lane id=":J3_5_10_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="365.80,584.56 366.04,584.69 369.80,585.20"/>
    </edge>
    <edge id=":J3_5_11" function="internal">
        <lane id=":J3_5_11_0" index="0" disallow="pedestrian" speed="10.75" length="4.03" width="3.20" shape="337.40,591.14 333.40,591.60"/>
    </edge>
    <edge id=":J3_5_6" function="internal">
        <lane id=":J3_5_6_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="333.40,585.20 337.16,584.69 339.85,583.18 341.17,581.10"/>
    </edge>
    <edge id=":J3_5_7" function="internal">
        <lane id=":J3_5_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="333.40,585.20 369.80,585.20"/>
        <lane id=":J3_5_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="333.40,588.40 369.80,588.40"/>
    </edge>
    <edge id=":J3_5_12" function="internal">
        <lane id=":J3_5_12_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="341.17,581.10 341.46,580.64 342.00,577.10"/>
    </edge>
    <edge id=":J3_5_c0" function="crossing" crossingEdges="J3_5_J4_5 J4_5_J3_5.L">
        <lane id=":J3_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="367.80,583.60 367.80,599.60" outlineShape="369.80,583.60 369.80,599.60 365.80,599.48 365.80,582.80 365.91,582.88 367.66,583.42"/>
    </edge>
    <edge id=":J3_5_c1" function="crossing" crossingEdges="J3_5_J3_4 J3_4_J3_5.L">
        <lane id=":J3_5_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="340.40,579.10 362.80,579.10" outlineShape="340.40,577.10 362.80,577.10 362.99,579.09 363.58,580.71 363.88,581.10 339.32,581.10 339.62,580.71 340.21,579.09"/>
    </edge>
    <edge id=":J3_5_c2" function="crossing" crossingEdges="J3_5_EL_north_T EL_north_T_J3_5">
        <lane id=":J3_5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="335.40,596.40 335.40,583.60" outlineShape="333.40,596.40 333.40,583.60 335.54,583.42 337.29,582.88 337.40,582.80 337.40,596.52"/>
    </edge>
    <edge id=":J3_5_w0" function="walkingarea">
        <lane id=":J3_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.83" width="4.00" shape="333.40,596.40 333.40,598.90 369.80,602.10 369.80,599.60 362.03,599.36 356.30,598.77 351.60,598.00 346.90,597.23 341.17,596.64"/>
    </edge>
    <edge id=":J3_5_w1" function="walkingarea">
        <lane id=":J3_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="369.80,583.60 369.80,581.10 365.80,577.10 362.80,577.10 362.99,579.09 363.58,580.71 364.55,581.98 365.91,582.88 367.66,583.42"/>
    </edge>
    <edge id=":J3_5_w2" function="walkingarea">
        <lane id=":J3_5_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="340.40,577.10 337.40,577.10 333.40,581.10 333.40,583.60 335.54,583.42 337.29,582.88 338.65,581.98 339.62,580.71 340.21,579.09"/>
    </edge>
    <edge id=":J3_5_J3_4_bay_0" function="internal">
        <lane id=":J3_5_J3_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="342.00,517.00 341.50,512.79 340.40,510.00 339.30,507.21 338.80,503.00"/>
        <lane id=":J3_5_J3_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="345.20,517.00 344.70,512.79 343.60,510.00 342.50,507.21 342.00,503.00"/>
        <lane id=":J3_5_J3_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,517.00 347.90,512.79 346.80,510.00 345.70,507.21 345.20,503.00"/>
        <lane id=":J3_5_J3_4_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="348.40,517.00 348.40,503.00"/>
    </edge>
    <edge id=":J3_5_J3_4_bay_w0" function="walkingarea">
        <lane id=":J3_5_J3_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="337.20,503.00 334.20,503.00 337.40,517.00 340.40,517.00 340.16,513.97 339.57,511.77 338.80,510.00 338.03,508.23 337.44,506.03"/>
    </edge>
    <edge id=":J4_0_0" function="internal">
        <lane id=":J4_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="452.00,13.40 451.46,9.64 449.85,6.95 447.40,5.48"/>
    </edge>
    <edge id=":J4_0_1" function="internal">
        <lane id=":J4_0_1_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="458.40,13.40 459.34,6.84 462.15,2.15 466.84,-0.66 469.40,-1.03"/>
    </edge>
    <edge id=":J4_0_8" function="internal">
        <lane id=":J4_0_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="447.40,5.48 447.16,5.34 443.40,4.80"/>
    </edge>
    <edge id=":J4_0_9" function="internal">
        <lane id=":J4_0_9_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="469.40,-1.03 473.40,-1.60"/>
    </edge>
    <edge id=":J4_0_2" function="internal">
        <lane id=":J4_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="473.40,4.80 469.64,5.34 466.95,6.95 465.48,9.40"/>
    </edge>
    <edge id=":J4_0_3" function="internal">
        <lane id=":J4_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="473.40,4.80 443.40,4.80"/>
        <lane id=":J4_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="473.40,1.60 443.40,1.60"/>
    </edge>
    <edge id=":J4_0_10" function="internal">
        <lane id=":J4_0_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="465.48,9.40 465.34,9.64 464.80,13.40"/>
    </edge>
    <edge id=":J4_0_5" function="internal">
        <lane id=":J4_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="443.40,-8.00 452.34,-7.50 458.43,-6.40 464.51,-5.30 473.40,-4.80"/>
        <lane id=":J4_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="443.40,-4.80 452.34,-4.30 458.43,-3.20 464.51,-2.10 473.40,-1.60"/>
    </edge>
    <edge id=":J4_0_7" function="internal">
        <lane id=":J4_0_7_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="443.40,-1.60 449.40,-0.89"/>
    </edge>
    <edge id=":J4_0_11" function="internal">
        <lane id=":J4_0_11_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="449.40,-0.89 451.36,-0.66 457.05,2.15 460.46,6.84 461.60,13.40"/>
    </edge>
    <edge id=":J4_0_c0" function="crossing" crossingEdges="J4_0_J4_1 J4_1_J4_0.L">
        <lane id=":J4_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="466.40,11.40 450.40,11.40" outlineShape="466.40,13.40 450.40,13.40 450.21,11.26 449.62,9.51 449.54,9.40 467.26,9.40 467.18,9.51 466.59,11.26"/>
    </edge>
    <edge id=":J4_0_c1" function="crossing" crossingEdges="J4_0_J5_0 J5_0_J4_0">
        <lane id=":J4_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="471.40,-6.40 471.40,6.40" outlineShape="473.40,-6.50 473.40,6.50 471.26,6.59 469.51,7.18 469.40,7.26 469.40,-6.55"/>
    </edge>
    <edge id=":J4_0_c2" function="crossing" crossingEdges="J4_0_J3_0 J3_0_J4_0.L">
        <lane id=":J4_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="445.40,6.40 445.40,-9.60" outlineShape="443.40,6.50 443.40,-9.70 447.40,-9.45 447.40,7.26 447.29,7.18 445.54,6.59"/>
    </edge>
    <edge id=":J4_0_w0" function="walkingarea">
        <lane id=":J4_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="443.40,6.40 443.40,8.90 447.90,13.40 450.40,13.40 450.21,11.26 449.62,9.51 448.65,8.15 447.29,7.18 445.54,6.59"/>
    </edge>
    <edge id=":J4_0_w1" function="walkingarea">
        <lane id=":J4_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="466.40,13.40 468.90,13.40 473.40,8.90 473.40,6.40 471.26,6.59 469.51,7.18 468.15,8.15 467.18,9.51 466.59,11.26"/>
    </edge>
    <edge id=":J4_0_w2" function="walkingarea">
        <lane id=":J4_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="473.40,-6.40 473.40,-8.90 443.40,-12.10 443.40,-9.60 449.81,-9.36 454.53,-8.77 458.40,-8.00 462.27,-7.23 466.99,-6.64"/>
    </edge>
    <edge id=":J4_0_J4_1_bay_0" function="internal">
        <lane id=":J4_0_J4_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="464.80,73.00 465.30,77.21 466.40,80.00 467.50,82.79 468.00,87.00"/>
        <lane id=":J4_0_J4_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,73.00 462.10,77.21 463.20,80.00 464.30,82.79 464.80,87.00"/>
        <lane id=":J4_0_J4_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,73.00 461.60,87.00"/>
    </edge>
    <edge id=":J4_0_J4_1_bay_w0" function="walkingarea">
        <lane id=":J4_0_J4_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="469.60,87.00 472.10,87.00 471.86,83.97 471.27,81.77 470.50,80.00 469.73,78.23 469.14,76.03 468.90,73.00 466.40,73.00 466.64,76.03 467.23,78.23 468.00,80.00 468.77,81.77 469.36,83.97"/>
    </edge>
    <edge id=":J4_1_0" function="internal">
        <lane id=":J4_1_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="452.00,139.70 451.46,136.16 449.85,133.62 447.40,132.24"/>
    </edge>
    <edge id=":J4_1_1" function="internal">
        <lane id=":J4_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="452.00,139.70 452.50,133.90 453.60,130.00 454.70,126.10 455.20,120.30"/>
        <lane id=":J4_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="455.20,139.70 455.70,133.90 456.80,130.00 457.90,126.10 458.40,120.30"/>
    </edge>
    <edge id=":J4_1_3" function="internal">
        <lane id=":J4_1_3_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="458.40,139.70 459.49,134.96"/>
    </edge>
    <edge id=":J4_1_14" function="internal">
        <lane id=":J4_1_14_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="447.40,132.24 447.16,132.11 443.40,131.60"/>
    </edge>
    <edge id=":J4_1_15" function="internal">
        <lane id=":J4_1_15_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="459.49,134.96 459.54,134.76 462.95,131.22 468.64,129.11 476.60,128.40"/>
    </edge>
    <edge id=":J4_1_4" function="internal">
        <lane id=":J4_1_4_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="476.60,131.60 471.44,132.11 467.75,133.62 465.94,135.70"/>
    </edge>
    <edge id=":J4_1_5" function="internal">
        <lane id=":J4_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="476.60,131.60 443.40,131.60"/>
    </edge>
    <edge id=":J4_1_6" function="internal">
        <lane id=":J4_1_6_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="476.60,131.60 468.64,130.89"/>
    </edge>
    <edge id=":J4_1_16" function="internal">
        <lane id=":J4_1_16_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="465.94,135.70 465.54,136.16 464.80,139.70"/>
    </edge>
    <edge id=":J4_1_17" function="internal">
        <lane id=":J4_1_17_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="468.64,130.89 462.95,128.77 459.54,125.24 458.40,120.30"/>
    </edge>
    <edge id=":J4_1_7" function="internal">
        <lane id=":J4_1_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="468.00,120.30 468.54,123.84 470.15,126.38 472.60,127.76"/>
    </edge>
    <edge id=":J4_1_8" function="internal">
        <lane id=":J4_1_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="468.00,120.30 467.50,126.10 466.40,130.00 465.30,133.90 464.80,139.70"/>
        <lane id=":J4_1_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="464.80,120.30 464.30,126.10 463.20,130.00 462.10,133.90 461.60,139.70"/>
    </edge>
    <edge id=":J4_1_10" function="internal">
        <lane id=":J4_1_10_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="461.60,120.30 460.51,125.04"/>
    </edge>
    <edge id=":J4_1_18" function="internal">
        <lane id=":J4_1_18_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="472.60,127.76 472.84,127.89 476.60,128.40"/>
    </edge>
    <edge id=":J4_1_19" function="internal">
        <lane id=":J4_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="460.51,125.04 460.46,125.24 457.05,128.78 451.36,130.89 443.40,131.60"/>
    </edge>
    <edge id=":J4_1_11" function="internal">
        <lane id=":J4_1_11_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="443.40,128.40 448.56,127.89 452.25,126.38 454.06,124.30"/>
    </edge>
    <edge id=":J4_1_12" function="internal">
        <lane id=":J4_1_12_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="443.40,128.40 476.60,128.40"/>
    </edge>
    <edge id=":J4_1_13" function="internal">
        <lane id=":J4_1_13_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="443.40,128.40 451.36,129.11"/>
    </edge>
    <edge id=":J4_1_20" function="internal">
        <lane id=":J4_1_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="454.06,124.30 454.46,123.84 455.20,120.30"/>
    </edge>
    <edge id=":J4_1_21" function="internal">
        <lane id=":J4_1_21_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="451.36,129.11 457.05,131.23 460.46,134.76 461.60,139.70"/>
    </edge>
    <edge id=":J4_1_c0" function="crossing" crossingEdges="J4_1_J4_2 J4_2_J4_1.L">
        <lane id=":J4_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="466.40,137.70 450.40,137.70" outlineShape="466.40,139.70 450.40,139.70 450.21,137.71 449.62,136.09 449.32,135.70 467.97,135.70 467.53,136.09 466.68,137.71"/>
    </edge>
    <edge id=":J4_1_c1" function="crossing" crossingEdges="J4_1_J5_1 J5_1_J4_1">
        <lane id=":J4_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="474.60,126.80 474.60,133.20" outlineShape="476.60,126.70 476.60,133.30 473.48,133.38 472.60,133.57 472.60,126.00 472.71,126.08 474.46,126.62"/>
    </edge>
    <edge id=":J4_1_c2" function="crossing" crossingEdges="J4_1_J4_0 J4_0_J4_1.L">
        <lane id=":J4_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="453.60,122.30 469.60,122.30" outlineShape="453.60,120.30 469.60,120.30 469.79,122.29 470.38,123.91 470.68,124.30 452.03,124.30 452.47,123.91 453.32,122.29"/>
    </edge>
    <edge id=":J4_1_c3" function="crossing" crossingEdges="J4_1_J3_1 J3_1_J4_1">
        <lane id=":J4_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="445.40,133.20 445.40,126.80" outlineShape="443.40,133.30 443.40,126.70 446.52,126.62 447.40,126.43 447.40,134.00 447.29,133.92 445.54,133.38"/>
    </edge>
    <edge id=":J4_1_w0" function="walkingarea">
        <lane id=":J4_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="443.40,133.20 443.40,135.20 447.90,139.70 450.40,139.70 450.21,137.71 449.62,136.09 448.65,134.82 447.29,133.92 445.54,133.38"/>
    </edge>
    <edge id=":J4_1_w1" function="walkingarea">
        <lane id=":J4_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="466.40,139.70 468.90,139.70 476.60,135.20 476.60,133.20 473.48,133.38 470.93,133.92 468.95,134.82 467.53,136.09 466.68,137.71"/>
    </edge>
    <edge id=":J4_1_w2" function="walkingarea">
        <lane id=":J4_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="476.60,126.80 476.60,124.80 472.10,120.30 469.60,120.30 469.79,122.29 470.38,123.91 471.35,125.18 472.71,126.08 474.46,126.62"/>
    </edge>
    <edge id=":J4_1_w3" function="walkingarea">
        <lane id=":J4_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="453.60,120.30 451.10,120.30 443.40,124.80 443.40,126.80 446.52,126.62 449.07,126.08 451.05,125.18 452.47,123.91 453.32,122.29"/>
    </edge>
    <edge id=":J4_1_J4_0_bay_0" function="internal">
        <lane id=":J4_1_J4_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="455.20,57.00 454.70,52.79 453.60,50.00 452.50,47.21 452.00,43.00"/>
        <lane id=":J4_1_J4_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,57.00 457.90,52.79 456.80,50.00 455.70,47.21 455.20,43.00"/>
        <lane id=":J4_1_J4_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,57.00 458.40,43.00"/>
    </edge>
    <edge id=":J4_1_J4_0_bay_w0" function="walkingarea">
        <lane id=":J4_1_J4_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="450.40,43.00 447.90,43.00 448.14,46.03 448.73,48.23 449.50,50.00 450.27,51.77 450.86,53.97 451.10,57.00 453.60,57.00 453.36,53.97 452.77,51.77 452.00,50.00 451.23,48.23 450.64,46.03"/>
    </edge>
    <edge id=":J4_1_J4_2_bay_0" function="internal">
        <lane id=":J4_1_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="464.80,183.00 465.30,187.21 466.40,190.00 467.50,192.79 468.00,197.00"/>
        <lane id=":J4_1_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,183.00 462.10,187.21 463.20,190.00 464.30,192.79 464.80,197.00"/>
        <lane id=":J4_1_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,183.00 461.60,197.00"/>
    </edge>
    <edge id=":J4_1_J4_2_bay_w0" function="walkingarea">
        <lane id=":J4_1_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="469.60,197.00 472.10,197.00 471.86,193.97 471.27,191.77 470.50,190.00 469.73,188.23 469.14,186.03 468.90,183.00 466.40,183.00 466.64,186.03 467.23,188.23 468.00,190.00 468.77,191.77 469.36,193.97"/>
    </edge>
    <edge id=":J4_2_0" function="internal">
        <lane id=":J4_2_0_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="452.00,256.60 451.46,251.44 449.85,247.75 447.40,245.73"/>
    </edge>
    <edge id=":J4_2_1" function="internal">
        <lane id=":J4_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="452.00,256.60 452.50,246.49 453.60,239.37 454.70,232.57 455.20,223.40"/>
        <lane id=":J4_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="455.20,256.60 455.70,246.49 456.80,239.37 457.90,232.57 458.40,223.40"/>
    </edge>
    <edge id=":J4_2_3" function="internal">
        <lane id=":J4_2_3_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="458.40,256.60 459.52,248.79"/>
    </edge>
    <edge id=":J4_2_16" function="internal">
        <lane id=":J4_2_16_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="447.40,245.73 447.16,245.54 443.40,244.80"/>
    </edge>
    <edge id=":J4_2_17" function="internal">
        <lane id=":J4_2_17_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="459.52,248.79 459.54,248.64 462.95,242.95 468.64,239.54 476.60,238.40"/>
    </edge>
    <edge id=":J4_2_4" function="internal">
        <lane id=":J4_2_4_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="476.60,248.00 471.44,248.54 467.75,250.15 465.73,252.60"/>
    </edge>
    <edge id=":J4_2_5" function="internal">
        <lane id=":J4_2_5_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="476.60,248.00 466.49,247.50 459.37,246.40 452.57,245.30 443.40,244.80"/>
        <lane id=":J4_2_5_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="476.60,244.80 466.49,244.30 459.37,243.20 452.57,242.10 443.40,241.60"/>
    </edge>
    <edge id=":J4_2_7" function="internal">
        <lane id=":J4_2_7_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="476.60,241.60 468.79,240.48"/>
    </edge>
    <edge id=":J4_2_18" function="internal">
        <lane id=":J4_2_18_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="465.73,252.60 465.54,252.84 464.80,256.60"/>
    </edge>
    <edge id=":J4_2_19" function="internal">
        <lane id=":J4_2_19_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="468.79,240.48 468.64,240.46 462.95,237.05 459.54,231.36 458.40,223.40"/>
    </edge>
    <edge id=":J4_2_8" function="internal">
        <lane id=":J4_2_8_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="468.00,223.40 468.54,228.56 470.15,232.25 472.60,234.27"/>
    </edge>
    <edge id=":J4_2_9" function="internal">
        <lane id=":J4_2_9_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="468.00,223.40 467.50,233.51 466.40,240.63 465.30,247.43 464.80,256.60"/>
        <lane id=":J4_2_9_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="464.80,223.40 464.30,233.51 463.20,240.63 462.10,247.43 461.60,256.60"/>
    </edge>
    <edge id=":J4_2_11" function="internal">
        <lane id=":J4_2_11_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="461.60,223.40 460.48,231.21"/>
    </edge>
    <edge id=":J4_2_20" function="internal">
        <lane id=":J4_2_20_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="472.60,234.27 472.84,234.46 476.60,235.20"/>
    </edge>
    <edge id=":J4_2_21" function="internal">
        <lane id=":J4_2_21_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="460.48,231.21 460.46,231.36 457.05,237.05 451.36,240.46 443.40,241.60"/>
    </edge>
    <edge id=":J4_2_12" function="internal">
        <lane id=":J4_2_12_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="443.40,232.00 448.56,231.46 452.25,229.85 454.27,227.40"/>
    </edge>
    <edge id=":J4_2_13" function="internal">
        <lane id=":J4_2_13_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="443.40,232.00 453.51,232.50 460.63,233.60 467.43,234.70 476.60,235.20"/>
        <lane id=":J4_2_13_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="443.40,235.20 453.51,235.70 460.63,236.80 467.43,237.90 476.60,238.40"/>
    </edge>
    <edge id=":J4_2_15" function="internal">
        <lane id=":J4_2_15_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="443.40,238.40 451.21,239.52"/>
    </edge>
    <edge id=":J4_2_22" function="internal">
        <lane id=":J4_2_22_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="454.27,227.40 454.46,227.16 455.20,223.40"/>
    </edge>
    <edge id=":J4_2_23" function="internal">
        <lane id=":J4_2_23_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="451.21,239.52 451.36,239.54 457.05,242.95 460.46,248.64 461.60,256.60"/>
    </edge>
    <edge id=":J4_2_c0" function="crossing" crossingEdges="J4_2_J4_3 J4_3_J4_2.L">
        <lane id=":J4_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="466.40,254.60 450.40,254.60" outlineShape="466.40,256.60 450.40,256.60 450.21,253.48 450.00,252.60 467.65,252.60 467.53,252.71 466.68,254.46"/>
    </edge>
    <edge id=":J4_2_c1" function="crossing" crossingEdges="J4_2_J5_2 J5_2_J4_2.L">
        <lane id=":J4_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="474.60,233.60 474.60,249.60" outlineShape="476.60,233.50 476.60,249.70 473.48,249.79 472.60,250.00 472.60,232.35 472.71,232.47 474.46,233.32"/>
    </edge>
    <edge id=":J4_2_c2" function="crossing" crossingEdges="J4_2_J4_1 J4_1_J4_2.L">
        <lane id=":J4_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="453.60,225.40 469.60,225.40" outlineShape="453.60,223.40 469.60,223.40 469.79,226.52 470.00,227.40 452.35,227.40 452.47,227.29 453.32,225.54"/>
    </edge>
    <edge id=":J4_2_c3" function="crossing" crossingEdges="J4_2_J3_2 J3_2_J4_2.L">
        <lane id=":J4_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="445.40,246.40 445.40,230.40" outlineShape="443.40,246.50 443.40,230.30 446.52,230.21 447.40,230.00 447.40,247.65 447.29,247.53 445.54,246.68"/>
    </edge>
    <edge id=":J4_2_w0" function="walkingarea">
        <lane id=":J4_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="443.40,246.40 443.40,248.90 447.90,256.60 450.40,256.60 450.21,253.48 449.62,250.93 448.65,248.95 447.29,247.53 445.54,246.68"/>
    </edge>
    <edge id=":J4_2_w1" function="walkingarea">
        <lane id=":J4_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="466.40,256.60 468.90,256.60 476.60,252.10 476.60,249.60 473.48,249.79 470.93,250.38 468.95,251.35 467.53,252.71 466.68,254.46"/>
    </edge>
    <edge id=":J4_2_w2" function="walkingarea">
        <lane id=":J4_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="476.60,233.60 476.60,231.10 472.10,223.40 469.60,223.40 469.79,226.52 470.38,229.07 471.35,231.05 472.71,232.47 474.46,233.32"/>
    </edge>
    <edge id=":J4_2_w3" function="walkingarea">
        <lane id=":J4_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="453.60,223.40 451.10,223.40 443.40,227.90 443.40,230.40 446.52,230.21 449.07,229.62 451.05,228.65 452.47,227.29 453.32,225.54"/>
    </edge>
    <edge id=":J4_2_J3_2_bay_0" function="internal">
        <lane id=":J4_2_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,244.80 402.79,245.30 400.00,246.40 397.21,247.50 393.00,248.00"/>
        <lane id=":J4_2_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,241.60 402.79,242.10 400.00,243.20 397.21,244.30 393.00,244.80"/>
        <lane id=":J4_2_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,241.60 393.00,241.60"/>
    </edge>
    <edge id=":J4_2_J3_2_bay_w0" function="walkingarea">
        <lane id=":J4_2_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="393.00,249.60 393.00,252.10 407.00,248.90 407.00,246.40 403.97,246.64 401.77,247.23 400.00,248.00 398.23,248.77 396.03,249.36"/>
    </edge>
    <edge id=":J4_2_J4_1_bay_0" function="internal">
        <lane id=":J4_2_J4_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="455.20,187.00 454.70,182.79 453.60,180.00 452.50,177.21 452.00,173.00"/>
        <lane id=":J4_2_J4_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,187.00 457.90,182.79 456.80,180.00 455.70,177.21 455.20,173.00"/>
        <lane id=":J4_2_J4_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,187.00 458.40,173.00"/>
    </edge>
    <edge id=":J4_2_J4_1_bay_w0" function="walkingarea">
        <lane id=":J4_2_J4_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="450.40,173.00 447.90,173.00 448.14,176.03 448.73,178.23 449.50,180.00 450.27,181.77 450.86,183.97 451.10,187.00 453.60,187.00 453.36,183.97 452.77,181.77 452.00,180.00 451.23,178.23 450.64,176.03"/>
    </edge>
    <edge id=":J4_2_J4_3_bay_0" function="internal">
        <lane id=":J4_2_J4_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="464.80,293.00 465.30,297.21 466.40,300.00 467.50,302.79 468.00,307.00"/>
        <lane id=":J4_2_J4_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,293.00 462.10,297.21 463.20,300.00 464.30,302.79 464.80,307.00"/>
        <lane id=":J4_2_J4_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,293.00 461.60,307.00"/>
    </edge>
    <edge id=":J4_2_J4_3_bay_w0" function="walkingarea">
        <lane id=":J4_2_J4_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="469.60,307.00 472.10,307.00 471.86,303.97 471.27,301.77 470.50,300.00 469.73,298.23 469.14,296.03 468.90,293.00 466.40,293.00 466.64,296.03 467.23,298.23 468.00,300.00 468.77,301.77 469.36,303.97"/>
    </edge>
    <edge id=":J4_2_J5_2_bay_0" function="internal">
        <lane id=":J4_2_J5_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="513.00,235.20 517.21,234.70 520.00,233.60 522.79,232.50 527.00,232.00"/>
        <lane id=":J4_2_J5_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="513.00,238.40 517.21,237.90 520.00,236.80 522.79,235.70 527.00,235.20"/>
        <lane id=":J4_2_J5_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="513.00,238.40 527.00,238.40"/>
    </edge>
    <edge id=":J4_2_J5_2_bay_w0" function="walkingarea">
        <lane id=":J4_2_J5_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="527.00,230.40 527.00,227.90 513.00,231.10 513.00,233.60 516.03,233.36 518.23,232.77 520.00,232.00 521.77,231.23 523.97,230.64"/>
    </edge>
    <edge id=":J4_3_0" function="internal">
        <lane id=":J4_3_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="452.00,359.70 451.46,356.16 449.85,353.62 447.40,352.24"/>
    </edge>
    <edge id=":J4_3_1" function="internal">
        <lane id=":J4_3_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="452.00,359.70 452.50,353.90 453.60,350.00 454.70,346.10 455.20,340.30"/>
        <lane id=":J4_3_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="455.20,359.70 455.70,353.90 456.80,350.00 457.90,346.10 458.40,340.30"/>
    </edge>
    <edge id=":J4_3_3" function="internal">
        <lane id=":J4_3_3_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="458.40,359.70 459.49,354.96"/>
    </edge>
    <edge id=":J4_3_14" function="internal">
        <lane id=":J4_3_14_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="447.40,352.24 447.16,352.11 443.40,351.60"/>
    </edge>
    <edge id=":J4_3_15" function="internal">
        <lane id=":J4_3_15_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="459.49,354.96 459.54,354.76 462.95,351.23 468.64,349.11 476.60,348.40"/>
    </edge>
    <edge id=":J4_3_4" function="internal">
        <lane id=":J4_3_4_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="476.60,351.60 471.44,352.11 467.75,353.63 465.94,355.70"/>
    </edge>
    <edge id=":J4_3_5" function="internal">
        <lane id=":J4_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="476.60,351.60 443.40,351.60"/>
    </edge>
    <edge id=":J4_3_6" function="internal">
        <lane id=":J4_3_6_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="476.60,351.60 468.64,350.89"/>
    </edge>
    <edge id=":J4_3_16" function="internal">
        <lane id=":J4_3_16_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="465.94,355.70 465.54,356.16 464.80,359.70"/>
    </edge>
    <edge id=":J4_3_17" function="internal">
        <lane id=":J4_3_17_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="468.64,350.89 462.95,348.78 459.54,345.24 458.40,340.30"/>
    </edge>
    <edge id=":J4_3_7" function="internal">
        <lane id=":J4_3_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="468.00,340.30 468.54,343.84 470.15,346.38 472.60,347.76"/>
    </edge>
    <edge id=":J4_3_8" function="internal">
        <lane id=":J4_3_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="468.00,340.30 467.50,346.10 466.40,350.00 465.30,353.90 464.80,359.70"/>
        <lane id=":J4_3_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="464.80,340.30 464.30,346.10 463.20,350.00 462.10,353.90 461.60,359.70"/>
    </edge>
    <edge id=":J4_3_10" function="internal">
        <lane id=":J4_3_10_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="461.60,340.30 460.51,345.04"/>
    </edge>
    <edge id=":J4_3_18" function="internal">
        <lane id=":J4_3_18_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="472.60,347.76 472.84,347.89 476.60,348.40"/>
    </edge>
    <edge id=":J4_3_19" function="internal">
        <lane id=":J4_3_19_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="460.51,345.04 460.46,345.24 457.05,348.77 451.36,350.89 443.40,351.60"/>
    </edge>
    <edge id=":J4_3_11" function="internal">
        <lane id=":J4_3_11_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="443.40,348.40 448.56,347.89 452.25,346.37 454.06,344.30"/>
    </edge>
    <edge id=":J4_3_12" function="internal">
        <lane id=":J4_3_12_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="443.40,348.40 476.60,348.40"/>
    </edge>
    <edge id=":J4_3_13" function="internal">
        <lane id=":J4_3_13_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="443.40,348.40 451.36,349.11"/>
    </edge>
    <edge id=":J4_3_20" function="internal">
        <lane id=":J4_3_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="454.06,344.30 454.46,343.84 455.20,340.30"/>
    </edge>
    <edge id=":J4_3_21" function="internal">
        <lane id=":J4_3_21_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="451.36,349.11 457.05,351.22 460.46,354.76 461.60,359.70"/>
    </edge>
    <edge id=":J4_3_c0" function="crossing" crossingEdges="J4_3_J4_4 J4_4_J4_3.L">
        <lane id=":J4_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="466.40,357.70 450.40,357.70" outlineShape="466.40,359.70 450.40,359.70 450.21,357.71 449.62,356.09 449.32,355.70 467.97,355.70 467.53,356.09 466.68,357.71"/>
    </edge>
    <edge id=":J4_3_c1" function="crossing" crossingEdges="J4_3_J5_3 J5_3_J4_3">
        <lane id=":J4_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="474.60,346.80 474.60,353.20" outlineShape="476.60,346.80 476.60,353.20 473.48,353.38 472.60,353.57 472.60,346.00 472.71,346.08 474.46,346.62"/>
    </edge>
    <edge id=":J4_3_c2" function="crossing" crossingEdges="J4_3_J4_2 J4_2_J4_3.L">
        <lane id=":J4_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="453.60,342.30 469.60,342.30" outlineShape="453.60,340.30 469.60,340.30 469.79,342.29 470.38,343.91 470.68,344.30 452.03,344.30 452.47,343.91 453.32,342.29"/>
    </edge>
    <edge id=":J4_3_c3" function="crossing" crossingEdges="J4_3_J3_3 J3_3_J4_3">
        <lane id=":J4_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="445.40,353.20 445.40,346.80" outlineShape="443.40,353.20 443.40,346.80 446.52,346.62 447.40,346.43 447.40,354.00 447.29,353.92 445.54,353.38"/>
    </edge>
    <edge id=":J4_3_w0" function="walkingarea">
        <lane id=":J4_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="443.40,353.20 443.40,355.20 447.90,359.70 450.40,359.70 450.21,357.71 449.62,356.09 448.65,354.83 447.29,353.92 445.54,353.38"/>
    </edge>
    <edge id=":J4_3_w1" function="walkingarea">
        <lane id=":J4_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="466.40,359.70 468.90,359.70 476.60,355.20 476.60,353.20 473.48,353.38 470.93,353.92 468.95,354.83 467.53,356.09 466.68,357.71"/>
    </edge>
    <edge id=":J4_3_w2" function="walkingarea">
        <lane id=":J4_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="476.60,346.80 476.60,344.80 472.10,340.30 469.60,340.30 469.79,342.29 470.38,343.91 471.35,345.17 472.71,346.08 474.46,346.62"/>
    </edge>
    <edge id=":J4_3_w3" function="walkingarea">
        <lane id=":J4_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="453.60,340.30 451.10,340.30 443.40,344.80 443.40,346.80 446.52,346.62 449.07,346.08 451.05,345.17 452.47,343.91 453.32,342.29"/>
    </edge>
    <edge id=":J4_3_J4_2_bay_0" function="internal">
        <lane id=":J4_3_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="455.20,297.00 454.70,292.79 453.60,290.00 452.50,287.21 452.00,283.00"/>
        <lane id=":J4_3_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,297.00 457.90,292.79 456.80,290.00 455.70,287.21 455.20,283.00"/>
        <lane id=":J4_3_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,297.00 458.40,283.00"/>
    </edge>
    <edge id=":J4_3_J4_2_bay_w0" function="walkingarea">
        <lane id=":J4_3_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="450.40,283.00 447.90,283.00 448.14,286.03 448.73,288.23 449.50,290.00 450.27,291.77 450.86,293.97 451.10,297.00 453.60,297.00 453.36,293.97 452.77,291.77 452.00,290.00 451.23,288.23 450.64,286.03"/>
    </edge>
    <edge id=":J4_3_J4_4_bay_0" function="internal">
        <lane id=":J4_3_J4_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="464.80,403.00 465.30,407.21 466.40,410.00 467.50,412.79 468.00,417.00"/>
        <lane id=":J4_3_J4_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,403.00 462.10,407.21 463.20,410.00 464.30,412.79 464.80,417.00"/>
        <lane id=":J4_3_J4_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,403.00 461.60,417.00"/>
    </edge>
    <edge id=":J4_3_J4_4_bay_w0" function="walkingarea">
        <lane id=":J4_3_J4_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="469.60,417.00 472.10,417.00 471.86,413.97 471.27,411.77 470.50,410.00 469.73,408.23 469.14,406.03 468.90,403.00 466.40,403.00 466.64,406.03 467.23,408.23 468.00,410.00 468.77,411.77 469.36,413.97"/>
    </edge>
    <edge id=":J4_4_0" function="internal">
        <lane id=":J4_4_0_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="452.00,476.60 451.46,471.44 449.85,467.75 447.40,465.73"/>
    </edge>
    <edge id=":J4_4_1" function="internal">
        <lane id=":J4_4_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="452.00,476.60 452.50,466.49 453.60,459.37 454.70,452.57 455.20,443.40"/>
        <lane id=":J4_4_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="455.20,476.60 455.70,466.49 456.80,459.37 457.90,452.57 458.40,443.40"/>
    </edge>
    <edge id=":J4_4_3" function="internal">
        <lane id=":J4_4_3_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="458.40,476.60 459.52,468.79"/>
    </edge>
    <edge id=":J4_4_16" function="internal">
        <lane id=":J4_4_16_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="447.40,465.73 447.16,465.54 443.40,464.80"/>
    </edge>
    <edge id=":J4_4_17" function="internal">
        <lane id=":J4_4_17_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="459.52,468.79 459.54,468.64 462.95,462.95 468.64,459.54 476.60,458.40"/>
    </edge>
    <edge id=":J4_4_4" function="internal">
        <lane id=":J4_4_4_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="476.60,468.00 471.44,468.54 467.75,470.15 465.73,472.60"/>
    </edge>
    <edge id=":J4_4_5" function="internal">
        <lane id=":J4_4_5_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="476.60,468.00 466.49,467.50 459.37,466.40 452.57,465.30 443.40,464.80"/>
        <lane id=":J4_4_5_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="476.60,464.80 466.49,464.30 459.37,463.20 452.57,462.10 443.40,461.60"/>
    </edge>
    <edge id=":J4_4_7" function="internal">
        <lane id=":J4_4_7_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="476.60,461.60 468.79,460.48"/>
    </edge>
    <edge id=":J4_4_18" function="internal">
        <lane id=":J4_4_18_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="465.73,472.60 465.54,472.84 464.80,476.60"/>
    </edge>
    <edge id=":J4_4_19" function="internal">
        <lane id=":J4_4_19_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="468.79,460.48 468.64,460.46 462.95,457.05 459.54,451.36 458.40,443.40"/>
    </edge>
    <edge id=":J4_4_8" function="internal">
        <lane id=":J4_4_8_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="468.00,443.40 468.54,448.56 470.15,452.25 472.60,454.27"/>
    </edge>
    <edge id=":J4_4_9" function="internal">
        <lane id=":J4_4_9_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="468.00,443.40 467.50,453.51 466.40,460.63 465.30,467.43 464.80,476.60"/>
        <lane id=":J4_4_9_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="464.80,443.40 464.30,453.51 463.20,460.63 462.10,467.43 461.60,476.60"/>
    </edge>
    <edge id=":J4_4_11" function="internal">
        <lane id=":J4_4_11_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="461.60,443.40 460.48,451.21"/>
    </edge>
    <edge id=":J4_4_20" function="internal">
        <lane id=":J4_4_20_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="472.60,454.27 472.84,454.46 476.60,455.20"/>
    </edge>
    <edge id=":J4_4_21" function="internal">
        <lane id=":J4_4_21_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="460.48,451.21 460.46,451.36 457.05,457.05 451.36,460.46 443.40,461.60"/>
    </edge>
    <edge id=":J4_4_12" function="internal">
        <lane id=":J4_4_12_0" index="0" disallow="pedestrian" speed="8.59" length="12.39" width="3.20" shape="443.40,452.00 448.56,451.46 452.25,449.85 454.27,447.40"/>
    </edge>
    <edge id=":J4_4_13" function="internal">
        <lane id=":J4_4_13_0" index="0" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="443.40,452.00 453.51,452.50 460.63,453.60 467.43,454.70 476.60,455.20"/>
        <lane id=":J4_4_13_1" index="1" disallow="pedestrian" speed="13.89" length="33.40" width="3.20" shape="443.40,455.20 453.51,455.70 460.63,456.80 467.43,457.90 476.60,458.40"/>
    </edge>
    <edge id=":J4_4_15" function="internal">
        <lane id=":J4_4_15_0" index="0" disallow="pedestrian" speed="11.30" length="7.89" width="3.20" shape="443.40,458.40 451.21,459.52"/>
    </edge>
    <edge id=":J4_4_22" function="internal">
        <lane id=":J4_4_22_0" index="0" disallow="pedestrian" speed="8.59" length="4.14" width="3.20" shape="454.27,447.40 454.46,447.16 455.20,443.40"/>
    </edge>
    <edge id=":J4_4_23" function="internal">
        <lane id=":J4_4_23_0" index="0" disallow="pedestrian" speed="11.30" length="21.46" width="3.20" shape="451.21,459.52 451.36,459.54 457.05,462.95 460.46,468.64 461.60,476.60"/>
    </edge>
    <edge id=":J4_4_c0" function="crossing" crossingEdges="J4_4_J4_5 J4_5_J4_4.L">
        <lane id=":J4_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="466.40,474.60 450.40,474.60" outlineShape="466.40,476.60 450.40,476.60 450.21,473.48 450.00,472.60 467.65,472.60 467.53,472.71 466.68,474.46"/>
    </edge>
    <edge id=":J4_4_c1" function="crossing" crossingEdges="J4_4_J5_4 J5_4_J4_4.L">
        <lane id=":J4_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="474.60,453.60 474.60,469.60" outlineShape="476.60,453.60 476.60,469.60 473.48,469.79 472.60,470.00 472.60,452.35 472.71,452.47 474.46,453.32"/>
    </edge>
    <edge id=":J4_4_c2" function="crossing" crossingEdges="J4_4_J4_3 J4_3_J4_4.L">
        <lane id=":J4_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="453.60,445.40 469.60,445.40" outlineShape="453.60,443.40 469.60,443.40 469.79,446.52 470.00,447.40 452.35,447.40 452.47,447.29 453.32,445.54"/>
    </edge>
    <edge id=":J4_4_c3" function="crossing" crossingEdges="J4_4_J3_4 J3_4_J4_4.L">
        <lane id=":J4_4_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="445.40,466.40 445.40,450.40" outlineShape="443.40,466.40 443.40,450.40 446.52,450.21 447.40,450.00 447.40,467.65 447.29,467.53 445.54,466.68"/>
    </edge>
    <edge id=":J4_4_w0" function="walkingarea">
        <lane id=":J4_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="443.40,466.40 443.40,468.90 447.90,476.60 450.40,476.60 450.21,473.48 449.62,470.93 448.65,468.95 447.29,467.53 445.54,466.68"/>
    </edge>
    <edge id=":J4_4_w1" function="walkingarea">
        <lane id=":J4_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="466.40,476.60 468.90,476.60 476.60,472.10 476.60,469.60 473.48,469.79 470.93,470.38 468.95,471.35 467.53,472.71 466.68,474.46"/>
    </edge>
    <edge id=":J4_4_w2" function="walkingarea">
        <lane id=":J4_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="476.60,453.60 476.60,451.10 472.10,443.40 469.60,443.40 469.79,446.52 470.38,449.07 471.35,451.05 472.71,452.47 474.46,453.32"/>
    </edge>
    <edge id=":J4_4_w3" function="walkingarea">
        <lane id=":J4_4_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.62" width="4.00" shape="453.60,443.40 451.10,443.40 443.40,447.90 443.40,450.40 446.52,450.21 449.07,449.62 451.05,448.65 452.47,447.29 453.32,445.54"/>
    </edge>
    <edge id=":J4_4_J3_4_bay_0" function="internal">
        <lane id=":J4_4_J3_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,464.80 402.79,465.30 400.00,466.40 397.21,467.50 393.00,468.00"/>
        <lane id=":J4_4_J3_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,461.60 402.79,462.10 400.00,463.20 397.21,464.30 393.00,464.80"/>
        <lane id=":J4_4_J3_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,461.60 393.00,461.60"/>
    </edge>
    <edge id=":J4_4_J3_4_bay_w0" function="walkingarea">
        <lane id=":J4_4_J3_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="393.00,469.60 393.00,472.10 396.03,471.86 398.23,471.27 400.00,470.50 401.77,469.73 403.97,469.14 407.00,468.90 407.00,466.40 403.97,466.64 401.77,467.23 400.00,468.00 398.23,468.77 396.03,469.36"/>
    </edge>
    <edge id=":J4_4_J4_3_bay_0" function="internal">
        <lane id=":J4_4_J4_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="455.20,407.00 454.70,402.79 453.60,400.00 452.50,397.21 452.00,393.00"/>
        <lane id=":J4_4_J4_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,407.00 457.90,402.79 456.80,400.00 455.70,397.21 455.20,393.00"/>
        <lane id=":J4_4_J4_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,407.00 458.40,393.00"/>
    </edge>
    <edge id=":J4_4_J4_3_bay_w0" function="walkingarea">
        <lane id=":J4_4_J4_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="450.40,393.00 447.90,393.00 448.14,396.03 448.73,398.23 449.50,400.00 450.27,401.77 450.86,403.97 451.10,407.00 453.60,407.00 453.36,403.97 452.77,401.77 452.00,400.00 451.23,398.23 450.64,396.03"/>
    </edge>
    <edge id=":J4_4_J4_5_bay_0" function="internal">
        <lane id=":J4_4_J4_5_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="464.80,533.00 465.30,537.21 466.40,540.00 467.50,542.79 468.00,547.00"/>
        <lane id=":J4_4_J4_5_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,533.00 462.10,537.21 463.20,540.00 464.30,542.79 464.80,547.00"/>
        <lane id=":J4_4_J4_5_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="461.60,533.00 461.60,547.00"/>
    </edge>
    <edge id=":J4_4_J4_5_bay_w0" function="walkingarea">
        <lane id=":J4_4_J4_5_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="469.60,547.00 472.10,547.00 471.86,543.97 471.27,541.77 470.50,540.00 469.73,538.23 469.14,536.03 468.90,533.00 466.40,533.00 466.64,536.03 467.23,538.23 468.00,540.00 468.77,541.77 469.36,543.97"/>
    </edge>
    <edge id=":J4_4_J5_4_bay_0" function="internal">
        <lane id=":J4_4_J5_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="513.00,455.20 517.21,454.70 520.00,453.60 522.79,452.50 527.00,452.00"/>
        <lane id=":J4_4_J5_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="513.00,458.40 517.21,457.90 520.00,456.80 522.79,455.70 527.00,455.20"/>
        <lane id=":J4_4_J5_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="513.00,458.40 527.00,458.40"/>
    </edge>
    <edge id=":J4_4_J5_4_bay_w0" function="walkingarea">
        <lane id=":J4_4_J5_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="527.00,450.40 527.00,447.90 523.97,448.14 521.77,448.73 520.00,449.50 518.23,450.27 516.03,450.86 513.00,451.10 513.00,453.60 516.03,453.36 518.23,452.77 520.00,452.00 521.77,451.23 523.97,450.64"/>
    </edge>
    <edge id=":J4_5_0" function="internal">
        <lane id=":J4_5_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="476.60,598.00 467.66,597.50 461.57,596.40 455.49,595.30 446.60,594.80"/>
        <lane id=":J4_5_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="476.60,594.80 467.66,594.30 461.57,593.20 455.49,592.10 446.60,591.60"/>
    </edge>
    <edge id=":J4_5_2" function="internal">
        <lane id=":J4_5_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="476.60,591.60 470.60,590.89"/>
    </edge>
    <edge id=":J4_5_8" function="internal">
        <lane id=":J4_5_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="470.60,590.89 468.64,590.66 462.95,587.85 459.54,583.16 458.40,576.60"/>
    </edge>
    <edge id=":J4_5_3" function="internal">
        <lane id=":J4_5_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="468.00,576.60 468.54,580.36 470.15,583.05 472.60,584.52"/>
    </edge>
    <edge id=":J4_5_4" function="internal">
        <lane id=":J4_5_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="461.60,576.60 460.66,583.16 457.85,587.85 453.16,590.66 450.60,591.03"/>
    </edge>
    <edge id=":J4_5_9" function="internal">
        <lane id=":J4_5_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="472.60,584.52 472.84,584.66 476.60,585.20"/>
    </edge>
    <edge id=":J4_5_10" function="internal">
        <lane id=":J4_5_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="450.60,591.03 446.60,591.60"/>
    </edge>
    <edge id=":J4_5_5" function="internal">
        <lane id=":J4_5_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="446.60,585.20 450.36,584.66 453.05,583.05 454.52,580.60"/>
    </edge>
    <edge id=":J4_5_6" function="internal">
        <lane id=":J4_5_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="446.60,585.20 476.60,585.20"/>
        <lane id=":J4_5_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="446.60,588.40 476.60,588.40"/>
    </edge>
    <edge id=":J4_5_11" function="internal">
        <lane id=":J4_5_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="454.52,580.60 454.66,580.36 455.20,576.60"/>
    </edge>
    <edge id=":J4_5_c0" function="crossing" crossingEdges="J4_5_J5_5 J5_5_J4_5.L">
        <lane id=":J4_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="474.60,583.60 474.60,599.60" outlineShape="476.60,583.60 476.60,599.60 472.60,599.45 472.60,582.74 472.71,582.82 474.46,583.41"/>
    </edge>
    <edge id=":J4_5_c1" function="crossing" crossingEdges="J4_5_J4_4 J4_4_J4_5.L">
        <lane id=":J4_5_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="453.60,578.60 469.60,578.60" outlineShape="453.60,576.60 469.60,576.60 469.79,578.74 470.38,580.49 470.46,580.60 452.74,580.60 452.82,580.49 453.41,578.74"/>
    </edge>
    <edge id=":J4_5_c2" function="crossing" crossingEdges="J4_5_J3_5 J3_5_J4_5">
        <lane id=":J4_5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="448.60,596.40 448.60,583.60" outlineShape="446.60,596.40 446.60,583.60 448.74,583.41 450.49,582.82 450.60,582.74 450.60,596.55"/>
    </edge>
    <edge id=":J4_5_w0" function="walkingarea">
        <lane id=":J4_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="446.60,596.40 446.60,598.90 476.60,602.10 476.60,599.60 470.19,599.36 465.47,598.77 461.60,598.00 457.73,597.23 453.01,596.64"/>
    </edge>
    <edge id=":J4_5_w1" function="walkingarea">
        <lane id=":J4_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="476.60,583.60 476.60,581.10 472.10,576.60 469.60,576.60 469.79,578.74 470.38,580.49 471.35,581.85 472.71,582.82 474.46,583.41"/>
    </edge>
    <edge id=":J4_5_w2" function="walkingarea">
        <lane id=":J4_5_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="453.60,576.60 451.10,576.60 446.60,581.10 446.60,583.60 448.74,583.41 450.49,582.82 451.85,581.85 452.82,580.49 453.41,578.74"/>
    </edge>
    <edge id=":J4_5_J3_5_bay_0" function="internal">
        <lane id=":J4_5_J3_5_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,594.80 402.79,595.30 400.00,596.40 397.21,597.50 393.00,598.00"/>
        <lane id=":J4_5_J3_5_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,591.60 402.79,592.10 400.00,593.20 397.21,594.30 393.00,594.80"/>
        <lane id=":J4_5_J3_5_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="407.00,591.60 393.00,591.60"/>
    </edge>
    <edge id=":J4_5_J3_5_bay_w0" function="walkingarea">
        <lane id=":J4_5_J3_5_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="393.00,599.60 393.00,602.10 407.00,598.90 407.00,596.40 403.97,596.64 401.77,597.23 400.00,598.00 398.23,598.77 396.03,599.36"/>
    </edge>
    <edge id=":J4_5_J4_4_bay_0" function="internal">
        <lane id=":J4_5_J4_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="455.20,517.00 454.70,512.79 453.60,510.00 452.50,507.21 452.00,503.00"/>
        <lane id=":J4_5_J4_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,517.00 457.90,512.79 456.80,510.00 455.70,507.21 455.20,503.00"/>
        <lane id=":J4_5_J4_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="458.40,517.00 458.40,503.00"/>
    </edge>
    <edge id=":J4_5_J4_4_bay_w0" function="walkingarea">
        <lane id=":J4_5_J4_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="450.40,503.00 447.90,503.00 448.14,506.03 448.73,508.23 449.50,510.00 450.27,511.77 450.86,513.97 451.10,517.00 453.60,517.00 453.36,513.97 452.77,511.77 452.00,510.00 451.23,508.23 450.64,506.03"/>
    </edge>
    <edge id=":J5_0_0" function="internal">
        <lane id=":J5_0_0_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="568.40,13.40 567.89,9.64 566.38,6.95 563.84,5.34 560.30,4.80"/>
    </edge>
    <edge id=":J5_0_1" function="internal">
        <lane id=":J5_0_1_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="568.40,13.40 569.11,6.84 571.22,2.15 574.76,-0.66 579.70,-1.60"/>
    </edge>
    <edge id=":J5_0_2" function="internal">
        <lane id=":J5_0_2_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="579.70,4.80 576.16,5.34 573.62,6.95 572.24,9.40"/>
    </edge>
    <edge id=":J5_0_3" function="internal">
        <lane id=":J5_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="579.70,4.80 560.30,4.80"/>
        <lane id=":J5_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="579.70,1.60 560.30,1.60"/>
    </edge>
    <edge id=":J5_0_8" function="internal">
        <lane id=":J5_0_8_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="572.24,9.40 572.11,9.64 571.60,13.40"/>
    </edge>
    <edge id=":J5_0_5" function="internal">
        <lane id=":J5_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="560.30,-4.80 579.70,-4.80"/>
        <lane id=":J5_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="560.30,-1.60 579.70,-1.60"/>
    </edge>
    <edge id=":J5_0_7" function="internal">
        <lane id=":J5_0_7_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="560.30,-1.60 564.07,-0.88"/>
    </edge>
    <edge id=":J5_0_9" function="internal">
        <lane id=":J5_0_9_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="564.07,-0.88 565.24,-0.66 568.77,2.15 570.89,6.84 571.60,13.40"/>
    </edge>
    <edge id=":J5_0_c0" function="crossing" crossingEdges="J5_0_J5_1 J5_1_J5_0">
        <lane id=":J5_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="573.20,11.40 566.80,11.40" outlineShape="573.20,13.40 566.80,13.40 566.62,11.26 566.08,9.51 566.00,9.40 574.00,9.40 573.92,9.51 573.38,11.26"/>
    </edge>
    <edge id=":J5_0_c1" function="crossing" crossingEdges="J5_0_J6_0 J6_0_J5_0">
        <lane id=":J5_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="577.70,-6.40 577.70,6.40" outlineShape="579.70,-6.50 579.70,6.50 577.71,6.59 576.09,7.18 575.70,7.48 575.70,-6.40"/>
    </edge>
    <edge id=":J5_0_c2" function="crossing" crossingEdges="J5_0_J4_0 J4_0_J5_0">
        <lane id=":J5_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="562.30,6.40 562.30,-6.40" outlineShape="560.30,6.50 560.30,-6.50 564.30,-6.40 564.30,7.48 563.91,7.18 562.29,6.59"/>
    </edge>
    <edge id=":J5_0_w0" function="walkingarea">
        <lane id=":J5_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="560.30,6.40 560.30,8.90 564.80,13.40 566.80,13.40 566.62,11.26 566.08,9.51 565.17,8.15 563.91,7.18 562.29,6.59"/>
    </edge>
    <edge id=":J5_0_w1" function="walkingarea">
        <lane id=":J5_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="573.20,13.40 575.20,13.40 579.70,8.90 579.70,6.40 577.71,6.59 576.09,7.18 574.83,8.15 573.92,9.51 573.38,11.26"/>
    </edge>
    <edge id=":J5_0_w2" function="walkingarea">
        <lane id=":J5_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="575.70,-6.40 579.70,-6.40 579.70,-8.90 560.30,-8.90 560.30,-6.40 564.30,-6.40"/>
    </edge>
    <edge id=":J5_1_0" function="internal">
        <lane id=":J5_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="568.40,140.20 567.86,136.44 566.25,133.75 563.56,132.14 559.80,131.60"/>
    </edge>
    <edge id=":J5_1_1" function="internal">
        <lane id=":J5_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="568.40,140.20 568.40,119.80"/>
    </edge>
    <edge id=":J5_1_2" function="internal">
        <lane id=":J5_1_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="568.40,140.20 569.14,135.04 571.35,131.35 575.04,129.14 580.20,128.40"/>
    </edge>
    <edge id=":J5_1_3" function="internal">
        <lane id=":J5_1_3_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="580.20,131.60 576.44,132.14 573.75,133.75 572.14,136.44 571.60,140.20"/>
    </edge>
    <edge id=":J5_1_4" function="internal">
        <lane id=":J5_1_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="580.20,131.60 559.80,131.60"/>
    </edge>
    <edge id=":J5_1_5" function="internal">
        <lane id=":J5_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="580.20,131.60 575.04,130.86 571.35,128.65 569.14,124.96 568.40,119.80"/>
    </edge>
    <edge id=":J5_1_6" function="internal">
        <lane id=":J5_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="571.60,119.80 572.14,123.56 573.75,126.25 576.44,127.86 580.20,128.40"/>
    </edge>
    <edge id=":J5_1_7" function="internal">
        <lane id=":J5_1_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="571.60,119.80 571.60,140.20"/>
    </edge>
    <edge id=":J5_1_8" function="internal">
        <lane id=":J5_1_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="571.60,119.80 570.86,124.96 568.65,128.65 564.96,130.86 559.80,131.60"/>
    </edge>
    <edge id=":J5_1_9" function="internal">
        <lane id=":J5_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="559.80,128.40 563.56,127.86 566.25,126.25 567.86,123.56 568.40,119.80"/>
    </edge>
    <edge id=":J5_1_10" function="internal">
        <lane id=":J5_1_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="559.80,128.40 580.20,128.40"/>
    </edge>
    <edge id=":J5_1_11" function="internal">
        <lane id=":J5_1_11_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="559.80,128.40 564.96,129.14 568.65,131.35 570.86,135.04 571.60,140.20"/>
    </edge>
    <edge id=":J5_1_c0" function="crossing" crossingEdges="J5_1_J5_2 J5_2_J5_1">
        <lane id=":J5_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="573.20,138.20 566.80,138.20" outlineShape="573.20,140.20 566.80,140.20 566.61,138.06 566.02,136.31 565.94,136.20 574.06,136.20 573.98,136.31 573.39,138.06"/>
    </edge>
    <edge id=":J5_1_c1" function="crossing" crossingEdges="J5_1_J6_1 J6_1_J5_1">
        <lane id=":J5_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="578.20,126.80 578.20,133.20" outlineShape="580.20,126.70 580.20,133.30 578.06,133.39 576.31,133.98 576.20,134.06 576.20,125.94 576.31,126.02 578.06,126.61"/>
    </edge>
    <edge id=":J5_1_c2" function="crossing" crossingEdges="J5_1_J5_0 J5_0_J5_1">
        <lane id=":J5_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,121.80 573.20,121.80" outlineShape="566.80,119.80 573.20,119.80 573.39,121.94 573.98,123.69 574.06,123.80 565.94,123.80 566.02,123.69 566.61,121.94"/>
    </edge>
    <edge id=":J5_1_c3" function="crossing" crossingEdges="J5_1_J4_1 J4_1_J5_1">
        <lane id=":J5_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="561.80,133.20 561.80,126.80" outlineShape="559.80,133.30 559.80,126.70 561.94,126.61 563.69,126.02 563.80,125.94 563.80,134.06 563.69,133.98 561.94,133.39"/>
    </edge>
    <edge id=":J5_1_w0" function="walkingarea">
        <lane id=":J5_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="559.80,133.20 559.80,135.20 564.80,140.20 566.80,140.20 566.61,138.06 566.02,136.31 565.05,134.95 563.69,133.98 561.94,133.39"/>
    </edge>
    <edge id=":J5_1_w1" function="walkingarea">
        <lane id=":J5_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="573.20,140.20 575.20,140.20 580.20,135.20 580.20,133.20 578.06,133.39 576.31,133.98 574.95,134.95 573.98,136.31 573.39,138.06"/>
    </edge>
    <edge id=":J5_1_w2" function="walkingarea">
        <lane id=":J5_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="580.20,126.80 580.20,124.80 575.20,119.80 573.20,119.80 573.39,121.94 573.98,123.69 574.95,125.05 576.31,126.02 578.06,126.61"/>
    </edge>
    <edge id=":J5_1_w3" function="walkingarea">
        <lane id=":J5_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="566.80,119.80 564.80,119.80 559.80,124.80 559.80,126.80 561.94,126.61 563.69,126.02 565.05,125.05 566.02,123.69 566.61,121.94"/>
    </edge>
    <edge id=":J5_2_0" function="internal">
        <lane id=":J5_2_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="568.40,256.60 567.89,251.44 566.38,247.75 564.30,245.94"/>
    </edge>
    <edge id=":J5_2_1" function="internal">
        <lane id=":J5_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="568.40,256.60 568.40,223.40"/>
    </edge>
    <edge id=":J5_2_2" function="internal">
        <lane id=":J5_2_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="568.40,256.60 569.11,248.64"/>
    </edge>
    <edge id=":J5_2_14" function="internal">
        <lane id=":J5_2_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="564.30,245.94 563.84,245.54 560.30,244.80"/>
    </edge>
    <edge id=":J5_2_15" function="internal">
        <lane id=":J5_2_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="569.11,248.64 571.22,242.95 574.76,239.54 579.70,238.40"/>
    </edge>
    <edge id=":J5_2_3" function="internal">
        <lane id=":J5_2_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="579.70,248.00 576.16,248.54 573.62,250.15 572.24,252.60"/>
    </edge>
    <edge id=":J5_2_4" function="internal">
        <lane id=":J5_2_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="579.70,248.00 573.90,247.50 570.00,246.40 566.10,245.30 560.30,244.80"/>
        <lane id=":J5_2_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="579.70,244.80 573.90,244.30 570.00,243.20 566.10,242.10 560.30,241.60"/>
    </edge>
    <edge id=":J5_2_6" function="internal">
        <lane id=":J5_2_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="579.70,241.60 574.96,240.51"/>
    </edge>
    <edge id=":J5_2_16" function="internal">
        <lane id=":J5_2_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="572.24,252.60 572.11,252.84 571.60,256.60"/>
    </edge>
    <edge id=":J5_2_17" function="internal">
        <lane id=":J5_2_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="574.96,240.51 574.76,240.46 571.23,237.05 569.11,231.36 568.40,223.40"/>
    </edge>
    <edge id=":J5_2_7" function="internal">
        <lane id=":J5_2_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="571.60,223.40 572.11,228.56 573.62,232.25 575.70,234.06"/>
    </edge>
    <edge id=":J5_2_8" function="internal">
        <lane id=":J5_2_8_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="571.60,223.40 571.60,256.60"/>
    </edge>
    <edge id=":J5_2_9" function="internal">
        <lane id=":J5_2_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="571.60,223.40 570.89,231.36"/>
    </edge>
    <edge id=":J5_2_18" function="internal">
        <lane id=":J5_2_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="575.70,234.06 576.16,234.46 579.70,235.20"/>
    </edge>
    <edge id=":J5_2_19" function="internal">
        <lane id=":J5_2_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="570.89,231.36 568.78,237.05 565.24,240.46 560.30,241.60"/>
    </edge>
    <edge id=":J5_2_10" function="internal">
        <lane id=":J5_2_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="560.30,232.00 563.84,231.46 566.38,229.85 567.76,227.40"/>
    </edge>
    <edge id=":J5_2_11" function="internal">
        <lane id=":J5_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="560.30,232.00 566.10,232.50 570.00,233.60 573.90,234.70 579.70,235.20"/>
        <lane id=":J5_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="560.30,235.20 566.10,235.70 570.00,236.80 573.90,237.90 579.70,238.40"/>
    </edge>
    <edge id=":J5_2_13" function="internal">
        <lane id=":J5_2_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="560.30,238.40 565.04,239.49"/>
    </edge>
    <edge id=":J5_2_20" function="internal">
        <lane id=":J5_2_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="567.76,227.40 567.89,227.16 568.40,223.40"/>
    </edge>
    <edge id=":J5_2_21" function="internal">
        <lane id=":J5_2_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="565.04,239.49 565.24,239.54 568.77,242.95 570.89,248.64 571.60,256.60"/>
    </edge>
    <edge id=":J5_2_c0" function="crossing" crossingEdges="J5_2_J5_3 J5_3_J5_2">
        <lane id=":J5_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="573.20,254.60 566.80,254.60" outlineShape="573.20,256.60 566.80,256.60 566.62,253.48 566.43,252.60 574.00,252.60 573.92,252.71 573.38,254.46"/>
    </edge>
    <edge id=":J5_2_c1" function="crossing" crossingEdges="J5_2_J6_2 J6_2_J5_2.L">
        <lane id=":J5_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="577.70,233.60 577.70,249.60" outlineShape="579.70,233.50 579.70,249.70 577.71,249.79 576.09,250.38 575.70,250.68 575.70,232.03 576.09,232.47 577.71,233.32"/>
    </edge>
    <edge id=":J5_2_c2" function="crossing" crossingEdges="J5_2_J5_1 J5_1_J5_2">
        <lane id=":J5_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,225.40 573.20,225.40" outlineShape="566.80,223.40 573.20,223.40 573.38,226.52 573.57,227.40 566.00,227.40 566.08,227.29 566.62,225.54"/>
    </edge>
    <edge id=":J5_2_c3" function="crossing" crossingEdges="J5_2_J4_2 J4_2_J5_2.L">
        <lane id=":J5_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="562.30,246.40 562.30,230.40" outlineShape="560.30,246.50 560.30,230.30 562.29,230.21 563.91,229.62 564.30,229.32 564.30,247.97 563.91,247.53 562.29,246.68"/>
    </edge>
    <edge id=":J5_2_w0" function="walkingarea">
        <lane id=":J5_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="560.30,246.40 560.30,248.90 564.80,256.60 566.80,256.60 566.62,253.48 566.08,250.93 565.17,248.95 563.91,247.53 562.29,246.68"/>
    </edge>
    <edge id=":J5_2_w1" function="walkingarea">
        <lane id=":J5_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="573.20,256.60 575.20,256.60 579.70,252.10 579.70,249.60 577.71,249.79 576.09,250.38 574.83,251.35 573.92,252.71 573.38,254.46"/>
    </edge>
    <edge id=":J5_2_w2" function="walkingarea">
        <lane id=":J5_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="579.70,233.60 579.70,231.10 575.20,223.40 573.20,223.40 573.38,226.52 573.92,229.07 574.83,231.05 576.09,232.47 577.71,233.32"/>
    </edge>
    <edge id=":J5_2_w3" function="walkingarea">
        <lane id=":J5_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="566.80,223.40 564.80,223.40 560.30,227.90 560.30,230.40 562.29,230.21 563.91,229.62 565.17,228.65 566.08,227.29 566.62,225.54"/>
    </edge>
    <edge id=":J5_2_J4_2_bay_0" function="internal">
        <lane id=":J5_2_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,244.80 512.79,245.30 510.00,246.40 507.21,247.50 503.00,248.00"/>
        <lane id=":J5_2_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,241.60 512.79,242.10 510.00,243.20 507.21,244.30 503.00,244.80"/>
        <lane id=":J5_2_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,241.60 503.00,241.60"/>
    </edge>
    <edge id=":J5_2_J4_2_bay_w0" function="walkingarea">
        <lane id=":J5_2_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="503.00,249.60 503.00,252.10 517.00,248.90 517.00,246.40 513.97,246.64 511.77,247.23 510.00,248.00 508.23,248.77 506.03,249.36"/>
    </edge>
    <edge id=":J5_2_J6_2_bay_0" function="internal">
        <lane id=":J5_2_J6_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="623.00,235.20 627.21,234.70 630.00,233.60 632.79,232.50 637.00,232.00"/>
        <lane id=":J5_2_J6_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="623.00,238.40 627.21,237.90 630.00,236.80 632.79,235.70 637.00,235.20"/>
        <lane id=":J5_2_J6_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="623.00,238.40 637.00,238.40"/>
    </edge>
    <edge id=":J5_2_J6_2_bay_w0" function="walkingarea">
        <lane id=":J5_2_J6_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="637.00,230.40 637.00,227.90 623.00,231.10 623.00,233.60 626.03,233.36 628.23,232.77 630.00,232.00 631.77,231.23 633.97,230.64"/>
    </edge>
    <edge id=":J5_3_0" function="internal">
        <lane id=":J5_3_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="568.40,360.20 567.86,356.44 566.25,353.75 563.80,352.28"/>
    </edge>
    <edge id=":J5_3_1" function="internal">
        <lane id=":J5_3_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="568.40,360.20 568.40,339.80"/>
    </edge>
    <edge id=":J5_3_2" function="internal">
        <lane id=":J5_3_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="568.40,360.20 569.11,355.24"/>
    </edge>
    <edge id=":J5_3_12" function="internal">
        <lane id=":J5_3_12_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="563.80,352.28 563.56,352.14 559.80,351.60"/>
    </edge>
    <edge id=":J5_3_13" function="internal">
        <lane id=":J5_3_13_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="569.11,355.24 569.14,355.04 571.35,351.35 575.04,349.14 580.20,348.40"/>
    </edge>
    <edge id=":J5_3_3" function="internal">
        <lane id=":J5_3_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="580.20,351.60 576.44,352.14 573.75,353.75 572.28,356.20"/>
    </edge>
    <edge id=":J5_3_4" function="internal">
        <lane id=":J5_3_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="580.20,351.60 559.80,351.60"/>
    </edge>
    <edge id=":J5_3_5" function="internal">
        <lane id=":J5_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="580.20,351.60 575.24,350.89"/>
    </edge>
    <edge id=":J5_3_14" function="internal">
        <lane id=":J5_3_14_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="572.28,356.20 572.14,356.44 571.60,360.20"/>
    </edge>
    <edge id=":J5_3_15" function="internal">
        <lane id=":J5_3_15_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="575.24,350.89 575.04,350.86 571.35,348.65 569.14,344.96 568.40,339.80"/>
    </edge>
    <edge id=":J5_3_6" function="internal">
        <lane id=":J5_3_6_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="571.60,339.80 572.14,343.56 573.75,346.25 576.20,347.72"/>
    </edge>
    <edge id=":J5_3_7" function="internal">
        <lane id=":J5_3_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="571.60,339.80 571.60,360.20"/>
    </edge>
    <edge id=":J5_3_8" function="internal">
        <lane id=":J5_3_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="571.60,339.80 570.89,344.76"/>
    </edge>
    <edge id=":J5_3_16" function="internal">
        <lane id=":J5_3_16_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="576.20,347.72 576.44,347.86 580.20,348.40"/>
    </edge>
    <edge id=":J5_3_17" function="internal">
        <lane id=":J5_3_17_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="570.89,344.76 570.86,344.96 568.65,348.65 564.96,350.86 559.80,351.60"/>
    </edge>
    <edge id=":J5_3_9" function="internal">
        <lane id=":J5_3_9_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="559.80,348.40 563.56,347.86 566.25,346.25 567.72,343.80"/>
    </edge>
    <edge id=":J5_3_10" function="internal">
        <lane id=":J5_3_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="559.80,348.40 580.20,348.40"/>
    </edge>
    <edge id=":J5_3_11" function="internal">
        <lane id=":J5_3_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="559.80,348.40 564.76,349.11"/>
    </edge>
    <edge id=":J5_3_18" function="internal">
        <lane id=":J5_3_18_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="567.72,343.80 567.86,343.56 568.40,339.80"/>
    </edge>
    <edge id=":J5_3_19" function="internal">
        <lane id=":J5_3_19_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="564.76,349.11 564.96,349.14 568.65,351.35 570.86,355.04 571.60,360.20"/>
    </edge>
    <edge id=":J5_3_c0" function="crossing" crossingEdges="J5_3_J5_4 J5_4_J5_3">
        <lane id=":J5_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="573.20,358.20 566.80,358.20" outlineShape="573.20,360.20 566.80,360.20 566.61,358.06 566.02,356.31 565.94,356.20 574.06,356.20 573.98,356.31 573.39,358.06"/>
    </edge>
    <edge id=":J5_3_c1" function="crossing" crossingEdges="J5_3_J6_3 J6_3_J5_3">
        <lane id=":J5_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="578.20,346.80 578.20,353.20" outlineShape="580.20,346.80 580.20,353.20 578.06,353.39 576.31,353.98 576.20,354.06 576.20,345.94 576.31,346.02 578.06,346.61"/>
    </edge>
    <edge id=":J5_3_c2" function="crossing" crossingEdges="J5_3_J5_2 J5_2_J5_3">
        <lane id=":J5_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,341.80 573.20,341.80" outlineShape="566.80,339.80 573.20,339.80 573.39,341.94 573.98,343.69 574.06,343.80 565.94,343.80 566.02,343.69 566.61,341.94"/>
    </edge>
    <edge id=":J5_3_c3" function="crossing" crossingEdges="J5_3_J4_3 J4_3_J5_3">
        <lane id=":J5_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="561.80,353.20 561.80,346.80" outlineShape="559.80,353.20 559.80,346.80 561.94,346.61 563.69,346.02 563.80,345.94 563.80,354.06 563.69,353.98 561.94,353.39"/>
    </edge>
    <edge id=":J5_3_w0" function="walkingarea">
        <lane id=":J5_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="559.80,353.20 559.80,355.20 564.80,360.20 566.80,360.20 566.61,358.06 566.02,356.31 565.05,354.95 563.69,353.98 561.94,353.39"/>
    </edge>
    <edge id=":J5_3_w1" function="walkingarea">
        <lane id=":J5_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="573.20,360.20 575.20,360.20 580.20,355.20 580.20,353.20 578.06,353.39 576.31,353.98 574.95,354.95 573.98,356.31 573.39,358.06"/>
    </edge>
    <edge id=":J5_3_w2" function="walkingarea">
        <lane id=":J5_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="580.20,346.80 580.20,344.80 575.20,339.80 573.20,339.80 573.39,341.94 573.98,343.69 574.95,345.05 576.31,346.02 578.06,346.61"/>
    </edge>
    <edge id=":J5_3_w3" function="walkingarea">
        <lane id=":J5_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="566.80,339.80 564.80,339.80 559.80,344.80 559.80,346.80 561.94,346.61 563.69,346.02 565.05,345.05 566.02,343.69 566.61,341.94"/>
    </edge>
    <edge id=":J5_4_0" function="internal">
        <lane id=":J5_4_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="568.40,476.60 567.89,471.44 566.38,467.75 564.30,465.94"/>
    </edge>
    <edge id=":J5_4_1" function="internal">
        <lane id=":J5_4_1_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="568.40,476.60 568.40,443.40"/>
    </edge>
    <edge id=":J5_4_2" function="internal">
        <lane id=":J5_4_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="568.40,476.60 569.11,468.64"/>
    </edge>
    <edge id=":J5_4_14" function="internal">
        <lane id=":J5_4_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="564.30,465.94 563.84,465.54 560.30,464.80"/>
    </edge>
    <edge id=":J5_4_15" function="internal">
        <lane id=":J5_4_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="569.11,468.64 571.22,462.95 574.76,459.54 579.70,458.40"/>
    </edge>
    <edge id=":J5_4_3" function="internal">
        <lane id=":J5_4_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="579.70,468.00 576.16,468.54 573.62,470.15 572.24,472.60"/>
    </edge>
    <edge id=":J5_4_4" function="internal">
        <lane id=":J5_4_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="579.70,468.00 573.90,467.50 570.00,466.40 566.10,465.30 560.30,464.80"/>
        <lane id=":J5_4_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="579.70,464.80 573.90,464.30 570.00,463.20 566.10,462.10 560.30,461.60"/>
    </edge>
    <edge id=":J5_4_6" function="internal">
        <lane id=":J5_4_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="579.70,461.60 574.96,460.51"/>
    </edge>
    <edge id=":J5_4_16" function="internal">
        <lane id=":J5_4_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="572.24,472.60 572.11,472.84 571.60,476.60"/>
    </edge>
    <edge id=":J5_4_17" function="internal">
        <lane id=":J5_4_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="574.96,460.51 574.76,460.46 571.23,457.05 569.11,451.36 568.40,443.40"/>
    </edge>
    <edge id=":J5_4_7" function="internal">
        <lane id=":J5_4_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="571.60,443.40 572.11,448.56 573.62,452.25 575.70,454.06"/>
    </edge>
    <edge id=":J5_4_8" function="internal">
        <lane id=":J5_4_8_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="571.60,443.40 571.60,476.60"/>
    </edge>
    <edge id=":J5_4_9" function="internal">
        <lane id=":J5_4_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="571.60,443.40 570.89,451.36"/>
    </edge>
    <edge id=":J5_4_18" function="internal">
        <lane id=":J5_4_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="575.70,454.06 576.16,454.46 579.70,455.20"/>
    </edge>
    <edge id=":J5_4_19" function="internal">
        <lane id=":J5_4_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="570.89,451.36 568.78,457.05 565.24,460.46 560.30,461.60"/>
    </edge>
    <edge id=":J5_4_10" function="internal">
        <lane id=":J5_4_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="560.30,452.00 563.84,451.46 566.38,449.85 567.76,447.40"/>
    </edge>
    <edge id=":J5_4_11" function="internal">
        <lane id=":J5_4_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="560.30,452.00 566.10,452.50 570.00,453.60 573.90,454.70 579.70,455.20"/>
        <lane id=":J5_4_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="560.30,455.20 566.10,455.70 570.00,456.80 573.90,457.90 579.70,458.40"/>
    </edge>
    <edge id=":J5_4_13" function="internal">
        <lane id=":J5_4_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="560.30,458.40 565.04,459.49"/>
    </edge>
    <edge id=":J5_4_20" function="internal">
        <lane id=":J5_4_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="567.76,447.40 567.89,447.16 568.40,443.40"/>
    </edge>
    <edge id=":J5_4_21" function="internal">
        <lane id=":J5_4_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="565.04,459.49 565.24,459.54 568.77,462.95 570.89,468.64 571.60,476.60"/>
    </edge>
    <edge id=":J5_4_c0" function="crossing" crossingEdges="J5_4_J5_5 J5_5_J5_4">
        <lane id=":J5_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="573.20,474.60 566.80,474.60" outlineShape="573.20,476.60 566.80,476.60 566.62,473.48 566.43,472.60 574.00,472.60 573.92,472.71 573.38,474.46"/>
    </edge>
    <edge id=":J5_4_c1" function="crossing" crossingEdges="J5_4_J6_4 J6_4_J5_4.L">
        <lane id=":J5_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="577.70,453.60 577.70,469.60" outlineShape="579.70,453.60 579.70,469.60 577.71,469.79 576.09,470.38 575.70,470.68 575.70,452.03 576.09,452.47 577.71,453.32"/>
    </edge>
    <edge id=":J5_4_c2" function="crossing" crossingEdges="J5_4_J5_3 J5_3_J5_4">
        <lane id=":J5_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,445.40 573.20,445.40" outlineShape="566.80,443.40 573.20,443.40 573.38,446.52 573.57,447.40 566.00,447.40 566.08,447.29 566.62,445.54"/>
    </edge>
    <edge id=":J5_4_c3" function="crossing" crossingEdges="J5_4_J4_4 J4_4_J5_4.L">
        <lane id=":J5_4_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="562.30,466.40 562.30,450.40" outlineShape="560.30,466.40 560.30,450.40 562.29,450.21 563.91,449.62 564.30,449.32 564.30,467.97 563.91,467.53 562.29,466.68"/>
    </edge>
    <edge id=":J5_4_w0" function="walkingarea">
        <lane id=":J5_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="560.30,466.40 560.30,468.90 564.80,476.60 566.80,476.60 566.62,473.48 566.08,470.93 565.17,468.95 563.91,467.53 562.29,466.68"/>
    </edge>
    <edge id=":J5_4_w1" function="walkingarea">
        <lane id=":J5_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="573.20,476.60 575.20,476.60 579.70,472.10 579.70,469.60 577.71,469.79 576.09,470.38 574.83,471.35 573.92,472.71 573.38,474.46"/>
    </edge>
    <edge id=":J5_4_w2" function="walkingarea">
        <lane id=":J5_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="579.70,453.60 579.70,451.10 575.20,443.40 573.20,443.40 573.38,446.52 573.92,449.07 574.83,451.05 576.09,452.47 577.71,453.32"/>
    </edge>
    <edge id=":J5_4_w3" function="walkingarea">
        <lane id=":J5_4_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="566.80,443.40 564.80,443.40 560.30,447.90 560.30,450.40 562.29,450.21 563.91,449.62 565.17,448.65 566.08,447.29 566.62,445.54"/>
    </edge>
    <edge id=":J5_4_J4_4_bay_0" function="internal">
        <lane id=":J5_4_J4_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,464.80 512.79,465.30 510.00,466.40 507.21,467.50 503.00,468.00"/>
        <lane id=":J5_4_J4_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,461.60 512.79,462.10 510.00,463.20 507.21,464.30 503.00,464.80"/>
        <lane id=":J5_4_J4_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,461.60 503.00,461.60"/>
    </edge>
    <edge id=":J5_4_J4_4_bay_w0" function="walkingarea">
        <lane id=":J5_4_J4_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="503.00,469.60 503.00,472.10 506.03,471.86 508.23,471.27 510.00,470.50 511.77,469.73 513.97,469.14 517.00,468.90 517.00,466.40 513.97,466.64 511.77,467.23 510.00,468.00 508.23,468.77 506.03,469.36"/>
    </edge>
    <edge id=":J5_4_J6_4_bay_0" function="internal">
        <lane id=":J5_4_J6_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="623.00,455.20 627.21,454.70 630.00,453.60 632.79,452.50 637.00,452.00"/>
        <lane id=":J5_4_J6_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="623.00,458.40 627.21,457.90 630.00,456.80 632.79,455.70 637.00,455.20"/>
        <lane id=":J5_4_J6_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="623.00,458.40 637.00,458.40"/>
    </edge>
    <edge id=":J5_4_J6_4_bay_w0" function="walkingarea">
        <lane id=":J5_4_J6_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="637.00,450.40 637.00,447.90 633.97,448.14 631.77,448.73 630.00,449.50 628.23,450.27 626.03,450.86 623.00,451.10 623.00,453.60 626.03,453.36 628.23,452.77 630.00,452.00 631.77,451.23 633.97,450.64"/>
    </edge>
    <edge id=":J5_5_0" function="internal">
        <lane id=":J5_5_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="579.70,594.80 560.30,594.80"/>
        <lane id=":J5_5_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="579.70,591.60 560.30,591.60"/>
    </edge>
    <edge id=":J5_5_2" function="internal">
        <lane id=":J5_5_2_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="579.70,591.60 575.93,590.88"/>
    </edge>
    <edge id=":J5_5_8" function="internal">
        <lane id=":J5_5_8_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="575.93,590.88 574.76,590.66 571.23,587.85 569.11,583.16 568.40,576.60"/>
    </edge>
    <edge id=":J5_5_3" function="internal">
        <lane id=":J5_5_3_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="571.60,576.60 572.11,580.36 573.62,583.05 576.16,584.66 579.70,585.20"/>
    </edge>
    <edge id=":J5_5_4" function="internal">
        <lane id=":J5_5_4_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="571.60,576.60 570.89,583.16 568.78,587.85 565.24,590.66 560.30,591.60"/>
    </edge>
    <edge id=":J5_5_5" function="internal">
        <lane id=":J5_5_5_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="560.30,585.20 563.84,584.66 566.38,583.05 567.76,580.60"/>
    </edge>
    <edge id=":J5_5_6" function="internal">
        <lane id=":J5_5_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="560.30,585.20 579.70,585.20"/>
        <lane id=":J5_5_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="560.30,588.40 579.70,588.40"/>
    </edge>
    <edge id=":J5_5_9" function="internal">
        <lane id=":J5_5_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="567.76,580.60 567.89,580.36 568.40,576.60"/>
    </edge>
    <edge id=":J5_5_c0" function="crossing" crossingEdges="J5_5_J6_5 J6_5_J5_5">
        <lane id=":J5_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="577.70,583.60 577.70,596.40" outlineShape="579.70,583.60 579.70,596.40 575.70,596.40 575.70,582.52 576.09,582.82 577.71,583.41"/>
    </edge>
    <edge id=":J5_5_c1" function="crossing" crossingEdges="J5_5_J5_4 J5_4_J5_5">
        <lane id=":J5_5_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,578.60 573.20,578.60" outlineShape="566.80,576.60 573.20,576.60 573.38,578.74 573.92,580.49 574.00,580.60 566.00,580.60 566.08,580.49 566.62,578.74"/>
    </edge>
    <edge id=":J5_5_c2" function="crossing" crossingEdges="J5_5_J4_5 J4_5_J5_5">
        <lane id=":J5_5_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="562.30,596.40 562.30,583.60" outlineShape="560.30,596.40 560.30,583.60 562.29,583.41 563.91,582.82 564.30,582.52 564.30,596.40"/>
    </edge>
    <edge id=":J5_5_w0" function="walkingarea">
        <lane id=":J5_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="564.30,596.40 560.30,596.40 560.30,598.90 579.70,598.90 579.70,596.40 575.70,596.40"/>
    </edge>
    <edge id=":J5_5_w1" function="walkingarea">
        <lane id=":J5_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="579.70,583.60 579.70,581.10 575.20,576.60 573.20,576.60 573.38,578.74 573.92,580.49 574.83,581.85 576.09,582.82 577.71,583.41"/>
    </edge>
    <edge id=":J5_5_w2" function="walkingarea">
        <lane id=":J5_5_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="566.80,576.60 564.80,576.60 560.30,581.10 560.30,583.60 562.29,583.41 563.91,582.82 565.17,581.85 566.08,580.49 566.62,578.74"/>
    </edge>
    <edge id=":J5_5_J4_5_bay_0" function="internal">
        <lane id=":J5_5_J4_5_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,594.80 512.79,595.30 510.00,596.40 507.21,597.50 503.00,598.00"/>
        <lane id=":J5_5_J4_5_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,591.60 512.79,592.10 510.00,593.20 507.21,594.30 503.00,594.80"/>
        <lane id=":J5_5_J4_5_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="517.00,591.60 503.00,591.60"/>
    </edge>
    <edge id=":J5_5_J4_5_bay_w0" function="walkingarea">
        <lane id=":J5_5_J4_5_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="503.00,599.60 503.00,602.10 517.00,598.90 517.00,596.40 513.97,596.64 511.77,597.23 510.00,598.00 508.23,598.77 506.03,599.36"/>
    </edge>
    <edge id=":J6_0_0" function="internal">
        <lane id=":J6_0_0_0" index="0" disallow="pedestrian" speed="5.67" length="6.61" width="3.20" shape="675.20,8.90 674.94,7.11 674.18,5.83 672.89,5.06 671.10,4.80"/>
        <lane id=":J6_0_0_1" index="1" disallow="pedestrian" speed="7.34" length="11.77" width="3.20" shape="678.40,8.90 677.94,5.71 676.57,3.42 674.29,2.06 671.10,1.60"/>
    </edge>
    <edge id=":J6_0_2" function="internal">
        <lane id=":J6_0_2_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="671.10,-4.80 677.09,-3.94 681.38,-1.37 683.94,2.91 684.80,8.90"/>
        <lane id=":J6_0_2_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="671.10,-1.60 675.69,-0.94 678.98,1.03 680.94,4.31 681.60,8.90"/>
    </edge>
    <edge id=":J6_0_c0" function="crossing" crossingEdges="J6_0_J6_1 J6_1_J6_0">
        <lane id=":J6_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,6.90 673.60,6.90" outlineShape="686.40,8.90 673.60,8.90 673.53,8.14 673.32,7.51 672.98,7.02 672.49,6.68 671.86,6.47 671.46,6.43 673.60,4.90 686.40,4.90 686.04,4.90"/>
    </edge>
    <edge id=":J6_0_w0" function="walkingarea">
        <lane id=":J6_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="671.10,6.40 671.10,8.90 673.60,8.90 673.53,8.14 673.32,7.51 672.98,7.02 672.49,6.68 671.86,6.47"/>
    </edge>
    <edge id=":J6_0_w1" function="walkingarea">
        <lane id=":J6_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="686.40,8.90 688.90,8.90 688.41,3.46 686.92,-0.99 684.45,-4.45 680.99,-6.92 676.54,-8.41 671.10,-8.90 671.10,-6.40 675.78,-5.98 679.60,-4.70 682.58,-2.57 684.70,0.40 685.98,4.23"/>
    </edge>
    <edge id=":J6_1_0" function="internal">
        <lane id=":J6_1_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="675.20,139.70 674.66,136.16 673.05,133.62 670.60,132.24"/>
    </edge>
    <edge id=":J6_1_1" function="internal">
        <lane id=":J6_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="675.20,139.70 675.20,120.30"/>
        <lane id=":J6_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="678.40,139.70 678.40,120.30"/>
    </edge>
    <edge id=":J6_1_8" function="internal">
        <lane id=":J6_1_8_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="670.60,132.24 670.36,132.11 666.60,131.60"/>
    </edge>
    <edge id=":J6_1_3" function="internal">
        <lane id=":J6_1_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="684.80,120.30 684.80,139.70"/>
        <lane id=":J6_1_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="681.60,120.30 681.60,139.70"/>
    </edge>
    <edge id=":J6_1_5" function="internal">
        <lane id=":J6_1_5_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="681.60,120.30 680.88,124.07"/>
    </edge>
    <edge id=":J6_1_9" function="internal">
        <lane id=":J6_1_9_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="680.88,124.07 680.66,125.24 677.85,128.78 673.16,130.89 666.60,131.60"/>
    </edge>
    <edge id=":J6_1_6" function="internal">
        <lane id=":J6_1_6_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="666.60,128.40 670.36,127.89 673.05,126.38 674.66,123.84 675.20,120.30"/>
    </edge>
    <edge id=":J6_1_7" function="internal">
        <lane id=":J6_1_7_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="666.60,128.40 673.16,129.11 677.85,131.23 680.66,134.76 681.60,139.70"/>
    </edge>
    <edge id=":J6_1_c0" function="crossing" crossingEdges="J6_1_J6_2 J6_2_J6_1">
        <lane id=":J6_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,137.70 673.60,137.70" outlineShape="686.40,139.70 673.60,139.70 673.41,137.71 672.82,136.09 672.52,135.70 686.40,135.70"/>
    </edge>
    <edge id=":J6_1_c1" function="crossing" crossingEdges="J6_1_J6_0 J6_0_J6_1">
        <lane id=":J6_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,122.30 686.40,122.30" outlineShape="673.60,120.30 686.40,120.30 686.40,124.30 672.52,124.30 672.82,123.91 673.41,122.29"/>
    </edge>
    <edge id=":J6_1_c2" function="crossing" crossingEdges="J6_1_J5_1 J5_1_J6_1">
        <lane id=":J6_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="668.60,133.20 668.60,126.80" outlineShape="666.60,133.30 666.60,126.70 668.74,126.62 670.49,126.08 670.60,126.00 670.60,134.00 670.49,133.92 668.74,133.38"/>
    </edge>
    <edge id=":J6_1_w0" function="walkingarea">
        <lane id=":J6_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="666.60,133.20 666.60,135.20 671.10,139.70 673.60,139.70 673.41,137.71 672.82,136.09 671.85,134.82 670.49,133.92 668.74,133.38"/>
    </edge>
    <edge id=":J6_1_w1" function="walkingarea">
        <lane id=":J6_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="686.40,135.70 686.40,139.70 688.90,139.70 688.90,120.30 686.40,120.30 686.40,124.30"/>
    </edge>
    <edge id=":J6_1_w2" function="walkingarea">
        <lane id=":J6_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="673.60,120.30 671.10,120.30 666.60,124.80 666.60,126.80 668.74,126.62 670.49,126.08 671.85,125.18 672.82,123.91 673.41,122.29"/>
    </edge>
    <edge id=":J6_1_J6_2_bay_0" function="internal">
        <lane id=":J6_1_J6_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="684.80,183.00 685.30,187.21 686.40,190.00 687.50,192.79 688.00,197.00"/>
        <lane id=":J6_1_J6_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="681.60,183.00 682.10,187.21 683.20,190.00 684.30,192.79 684.80,197.00"/>
        <lane id=":J6_1_J6_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="681.60,183.00 681.60,197.00"/>
    </edge>
    <edge id=":J6_1_J6_2_bay_w0" function="walkingarea">
        <lane id=":J6_1_J6_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="689.60,197.00 692.10,197.00 688.90,183.00 686.40,183.00 686.64,186.03 687.23,188.23 688.00,190.00 688.77,191.77 689.36,193.97"/>
    </edge>
    <edge id=":J6_2_0" function="internal">
        <lane id=":J6_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="675.20,253.40 674.66,249.64 673.05,246.95 670.60,245.48"/>
    </edge>
    <edge id=":J6_2_1" function="internal">
        <lane id=":J6_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="675.20,253.40 675.20,223.40"/>
        <lane id=":J6_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="678.40,253.40 678.40,223.40"/>
    </edge>
    <edge id=":J6_2_8" function="internal">
        <lane id=":J6_2_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="670.60,245.48 670.36,245.34 666.60,244.80"/>
    </edge>
    <edge id=":J6_2_3" function="internal">
        <lane id=":J6_2_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="688.00,223.40 687.50,232.34 686.40,238.43 685.30,244.51 684.80,253.40"/>
        <lane id=":J6_2_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="684.80,223.40 684.30,232.34 683.20,238.43 682.10,244.51 681.60,253.40"/>
    </edge>
    <edge id=":J6_2_5" function="internal">
        <lane id=":J6_2_5_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="681.60,223.40 680.89,229.40"/>
    </edge>
    <edge id=":J6_2_9" function="internal">
        <lane id=":J6_2_9_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="680.89,229.40 680.66,231.36 677.85,237.05 673.16,240.46 666.60,241.60"/>
    </edge>
    <edge id=":J6_2_6" function="internal">
        <lane id=":J6_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="666.60,232.00 670.36,231.46 673.05,229.85 674.52,227.40"/>
    </edge>
    <edge id=":J6_2_7" function="internal">
        <lane id=":J6_2_7_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="666.60,238.40 673.16,239.34 677.85,242.15 680.66,246.84 681.03,249.40"/>
    </edge>
    <edge id=":J6_2_10" function="internal">
        <lane id=":J6_2_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="674.52,227.40 674.66,227.16 675.20,223.40"/>
    </edge>
    <edge id=":J6_2_11" function="internal">
        <lane id=":J6_2_11_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="681.03,249.40 681.60,253.40"/>
    </edge>
    <edge id=":J6_2_c0" function="crossing" crossingEdges="J6_2_J6_3 J6_3_J6_2">
        <lane id=":J6_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,251.40 673.60,251.40" outlineShape="686.40,253.40 673.60,253.40 673.41,251.26 672.82,249.51 672.74,249.40 686.55,249.40"/>
    </edge>
    <edge id=":J6_2_c1" function="crossing" crossingEdges="J6_2_J6_1 J6_1_J6_2.L">
        <lane id=":J6_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="673.60,225.40 689.60,225.40" outlineShape="673.60,223.40 689.60,223.40 689.45,227.40 672.74,227.40 672.82,227.29 673.41,225.54"/>
    </edge>
    <edge id=":J6_2_c2" function="crossing" crossingEdges="J6_2_J5_2 J5_2_J6_2.L">
        <lane id=":J6_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="668.60,246.40 668.60,230.40" outlineShape="666.60,246.50 666.60,230.30 668.74,230.21 670.49,229.62 670.60,229.54 670.60,247.26 670.49,247.18 668.74,246.59"/>
    </edge>
    <edge id=":J6_2_w0" function="walkingarea">
        <lane id=":J6_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="666.60,246.40 666.60,248.90 671.10,253.40 673.60,253.40 673.41,251.26 672.82,249.51 671.85,248.15 670.49,247.18 668.74,246.59"/>
    </edge>
    <edge id=":J6_2_w1" function="walkingarea">
        <lane id=":J6_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="686.40,253.40 688.90,253.40 692.10,223.40 689.60,223.40 689.36,229.81 688.77,234.53 688.00,238.40 687.23,242.27 686.64,246.99"/>
    </edge>
    <edge id=":J6_2_w2" function="walkingarea">
        <lane id=":J6_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="673.60,223.40 671.10,223.40 666.60,227.90 666.60,230.40 668.74,230.21 670.49,229.62 671.85,228.65 672.82,227.29 673.41,225.54"/>
    </edge>
    <edge id=":J6_2_J5_2_bay_0" function="internal">
        <lane id=":J6_2_J5_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="627.00,244.80 622.79,245.30 620.00,246.40 617.21,247.50 613.00,248.00"/>
        <lane id=":J6_2_J5_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="627.00,241.60 622.79,242.10 620.00,243.20 617.21,244.30 613.00,244.80"/>
        <lane id=":J6_2_J5_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="627.00,241.60 613.00,241.60"/>
    </edge>
    <edge id=":J6_2_J5_2_bay_w0" function="walkingarea">
        <lane id=":J6_2_J5_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="613.00,249.60 613.00,252.10 627.00,248.90 627.00,246.40 623.97,246.64 621.77,247.23 620.00,248.00 618.23,248.77 616.03,249.36"/>
    </edge>
    <edge id=":J6_3_0" function="internal">
        <lane id=":J6_3_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="675.20,359.70 674.66,356.16 673.05,353.62 670.60,352.24"/>
    </edge>
    <edge id=":J6_3_1" function="internal">
        <lane id=":J6_3_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="675.20,359.70 675.20,340.30"/>
        <lane id=":J6_3_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="678.40,359.70 678.40,340.30"/>
    </edge>
    <edge id=":J6_3_8" function="internal">
        <lane id=":J6_3_8_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="670.60,352.24 670.36,352.11 666.60,351.60"/>
    </edge>
    <edge id=":J6_3_3" function="internal">
        <lane id=":J6_3_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="684.80,340.30 684.80,359.70"/>
        <lane id=":J6_3_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="681.60,340.30 681.60,359.70"/>
    </edge>
    <edge id=":J6_3_5" function="internal">
        <lane id=":J6_3_5_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="681.60,340.30 680.88,344.07"/>
    </edge>
    <edge id=":J6_3_9" function="internal">
        <lane id=":J6_3_9_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="680.88,344.07 680.66,345.24 677.85,348.77 673.16,350.89 666.60,351.60"/>
    </edge>
    <edge id=":J6_3_6" function="internal">
        <lane id=":J6_3_6_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="666.60,348.40 670.36,347.89 673.05,346.37 674.66,343.84 675.20,340.30"/>
    </edge>
    <edge id=":J6_3_7" function="internal">
        <lane id=":J6_3_7_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="666.60,348.40 673.16,349.11 677.85,351.22 680.66,354.76 681.60,359.70"/>
    </edge>
    <edge id=":J6_3_c0" function="crossing" crossingEdges="J6_3_J6_4 J6_4_J6_3">
        <lane id=":J6_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,357.70 673.60,357.70" outlineShape="686.40,359.70 673.60,359.70 673.41,357.71 672.82,356.09 672.52,355.70 686.40,355.70"/>
    </edge>
    <edge id=":J6_3_c1" function="crossing" crossingEdges="J6_3_J6_2 J6_2_J6_3">
        <lane id=":J6_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,342.30 686.40,342.30" outlineShape="673.60,340.30 686.40,340.30 686.40,344.30 672.52,344.30 672.82,343.91 673.41,342.29"/>
    </edge>
    <edge id=":J6_3_c2" function="crossing" crossingEdges="J6_3_J5_3 J5_3_J6_3">
        <lane id=":J6_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="668.60,353.20 668.60,346.80" outlineShape="666.60,353.20 666.60,346.80 668.74,346.62 670.49,346.08 670.60,346.00 670.60,354.00 670.49,353.92 668.74,353.38"/>
    </edge>
    <edge id=":J6_3_w0" function="walkingarea">
        <lane id=":J6_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="666.60,353.20 666.60,355.20 671.10,359.70 673.60,359.70 673.41,357.71 672.82,356.09 671.85,354.83 670.49,353.92 668.74,353.38"/>
    </edge>
    <edge id=":J6_3_w1" function="walkingarea">
        <lane id=":J6_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="686.40,355.70 686.40,359.70 688.90,359.70 688.90,340.30 686.40,340.30 686.40,344.30"/>
    </edge>
    <edge id=":J6_3_w2" function="walkingarea">
        <lane id=":J6_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="673.60,340.30 671.10,340.30 666.60,344.80 666.60,346.80 668.74,346.62 670.49,346.08 671.85,345.17 672.82,343.91 673.41,342.29"/>
    </edge>
    <edge id=":J6_3_J6_4_bay_0" function="internal">
        <lane id=":J6_3_J6_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="684.80,403.00 685.30,407.21 686.40,410.00 687.50,412.79 688.00,417.00"/>
        <lane id=":J6_3_J6_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="681.60,403.00 682.10,407.21 683.20,410.00 684.30,412.79 684.80,417.00"/>
        <lane id=":J6_3_J6_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="681.60,403.00 681.60,417.00"/>
    </edge>
    <edge id=":J6_3_J6_4_bay_w0" function="walkingarea">
        <lane id=":J6_3_J6_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="689.60,417.00 692.10,417.00 688.90,403.00 686.40,403.00 686.64,406.03 687.23,408.23 688.00,410.00 688.77,411.77 689.36,413.97"/>
    </edge>
    <edge id=":J6_4_0" function="internal">
        <lane id=":J6_4_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="675.20,473.40 674.66,469.64 673.05,466.95 670.60,465.48"/>
    </edge>
    <edge id=":J6_4_1" function="internal">
        <lane id=":J6_4_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="675.20,473.40 675.20,443.40"/>
        <lane id=":J6_4_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="678.40,473.40 678.40,443.40"/>
    </edge>
    <edge id=":J6_4_8" function="internal">
        <lane id=":J6_4_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="670.60,465.48 670.36,465.34 666.60,464.80"/>
    </edge>
    <edge id=":J6_4_3" function="internal">
        <lane id=":J6_4_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="688.00,443.40 687.50,452.34 686.40,458.43 685.30,464.51 684.80,473.40"/>
        <lane id=":J6_4_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="684.80,443.40 684.30,452.34 683.20,458.43 682.10,464.51 681.60,473.40"/>
    </edge>
    <edge id=":J6_4_5" function="internal">
        <lane id=":J6_4_5_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="681.60,443.40 680.89,449.40"/>
    </edge>
    <edge id=":J6_4_9" function="internal">
        <lane id=":J6_4_9_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="680.89,449.40 680.66,451.36 677.85,457.05 673.16,460.46 666.60,461.60"/>
    </edge>
    <edge id=":J6_4_6" function="internal">
        <lane id=":J6_4_6_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="666.60,452.00 670.36,451.46 673.05,449.85 674.52,447.40"/>
    </edge>
    <edge id=":J6_4_7" function="internal">
        <lane id=":J6_4_7_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="666.60,458.40 673.16,459.34 677.85,462.15 680.66,466.84 681.03,469.40"/>
    </edge>
    <edge id=":J6_4_10" function="internal">
        <lane id=":J6_4_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="674.52,447.40 674.66,447.16 675.20,443.40"/>
    </edge>
    <edge id=":J6_4_11" function="internal">
        <lane id=":J6_4_11_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="681.03,469.40 681.60,473.40"/>
    </edge>
    <edge id=":J6_4_c0" function="crossing" crossingEdges="J6_4_J6_5 J6_5_J6_4">
        <lane id=":J6_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,471.40 673.60,471.40" outlineShape="686.40,473.40 673.60,473.40 673.41,471.26 672.82,469.51 672.74,469.40 686.55,469.40"/>
    </edge>
    <edge id=":J6_4_c1" function="crossing" crossingEdges="J6_4_J6_3 J6_3_J6_4.L">
        <lane id=":J6_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="673.60,445.40 689.60,445.40" outlineShape="673.60,443.40 689.60,443.40 689.45,447.40 672.74,447.40 672.82,447.29 673.41,445.54"/>
    </edge>
    <edge id=":J6_4_c2" function="crossing" crossingEdges="J6_4_J5_4 J5_4_J6_4.L">
        <lane id=":J6_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="668.60,466.40 668.60,450.40" outlineShape="666.60,466.40 666.60,450.40 668.74,450.21 670.49,449.62 670.60,449.54 670.60,467.26 670.49,467.18 668.74,466.59"/>
    </edge>
    <edge id=":J6_4_w0" function="walkingarea">
        <lane id=":J6_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="666.60,466.40 666.60,468.90 671.10,473.40 673.60,473.40 673.41,471.26 672.82,469.51 671.85,468.15 670.49,467.18 668.74,466.59"/>
    </edge>
    <edge id=":J6_4_w1" function="walkingarea">
        <lane id=":J6_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="686.40,473.40 688.90,473.40 692.10,443.40 689.60,443.40 689.36,449.81 688.77,454.53 688.00,458.40 687.23,462.27 686.64,466.99"/>
    </edge>
    <edge id=":J6_4_w2" function="walkingarea">
        <lane id=":J6_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="673.60,443.40 671.10,443.40 666.60,447.90 666.60,450.40 668.74,450.21 670.49,449.62 671.85,448.65 672.82,447.29 673.41,445.54"/>
    </edge>
    <edge id=":J6_4_J5_4_bay_0" function="internal">
        <lane id=":J6_4_J5_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="627.00,464.80 622.79,465.30 620.00,466.40 617.21,467.50 613.00,468.00"/>
        <lane id=":J6_4_J5_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="627.00,461.60 622.79,462.10 620.00,463.20 617.21,464.30 613.00,464.80"/>
        <lane id=":J6_4_J5_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="627.00,461.60 613.00,461.60"/>
    </edge>
    <edge id=":J6_4_J5_4_bay_w0" function="walkingarea">
        <lane id=":J6_4_J5_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="613.00,469.60 613.00,472.10 616.03,471.86 618.23,471.27 620.00,470.50 621.77,469.73 623.97,469.14 627.00,468.90 627.00,466.40 623.97,466.64 621.77,467.23 620.00,468.00 618.23,468.77 616.03,469.36"/>
    </edge>
    <edge id=":J6_5_0" function="internal">
        <lane id=":J6_5_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="684.80,581.10 683.94,587.09 681.37,591.38 677.09,593.94 671.10,594.80"/>
        <lane id=":J6_5_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="681.60,581.10 680.94,585.69 678.98,588.98 675.69,590.94 671.10,591.60"/>
    </edge>
    <edge id=":J6_5_2" function="internal">
        <lane id=":J6_5_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="671.10,585.20 671.80,585.10"/>
        <lane id=":J6_5_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="671.10,588.40 674.29,587.94 676.58,586.57 677.46,585.10"/>
    </edge>
    <edge id=":J6_5_4" function="internal">
        <lane id=":J6_5_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="671.80,585.10 672.89,584.94 674.17,584.18 674.94,582.89 675.20,581.10"/>
        <lane id=":J6_5_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="677.46,585.10 677.94,584.29 678.40,581.10"/>
    </edge>
    <edge id=":J6_5_c0" function="crossing" crossingEdges="J6_5_J6_4 J6_4_J6_5">
        <lane id=":J6_5_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,583.10 686.40,583.10" outlineShape="673.60,581.10 686.40,581.10 686.04,585.10 686.40,585.10 673.60,585.10 671.46,583.57 671.86,583.53 672.49,583.32 672.98,582.98 673.32,582.49 673.53,581.86"/>
    </edge>
    <edge id=":J6_5_w0" function="walkingarea">
        <lane id=":J6_5_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="671.10,596.40 671.10,598.90 676.54,598.41 680.99,596.92 684.45,594.45 686.92,590.99 688.41,586.54 688.90,581.10 686.40,581.10 685.98,585.78 684.70,589.60 682.57,592.58 679.60,594.70 675.77,595.98"/>
    </edge>
    <edge id=":J6_5_w1" function="walkingarea">
        <lane id=":J6_5_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="673.60,581.10 671.10,581.10 671.10,583.60 671.86,583.53 672.49,583.32 672.98,582.98 673.32,582.49 673.53,581.86"/>
    </edge>

    <edge id="EL_north_T_EL_north_top" from="EL_north_T" to="EL_north_top" name="Skyway ramp" priority="3" type="ramp">
        <lane id="EL_north_T_EL_north_top_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="280.20,576.60 280.20,480.00,7.00"/>
        <lane id="EL_north_T_EL_north_top_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="283.40,576.60 283.40,480.00,7.00"/>
    </edge>
    <edge id="EL_north_T_J2_5" from="EL_north_T" to="EL_north_T_J2_5_bay" name="Ring" priority="4" type="arterial">
        <lane id="EL_north_T_J2_5_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.50" shape="275.65,597.65 275.45,597.65"/>
        <lane id="EL_north_T_J2_5_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" width="3.20" shape="275.65,594.80 275.45,594.80"/>
        <lane id="EL_north_T_J2_5_2" index="2" disallow="pedestrian" speed="13.89" length="0.20" width="3.20" shape="275.65,591.60 275.45,591.60"/>
    </edge>
    <edge id="EL_north_T_J2_5.L" from="EL_north_T_J2_5_bay" to="J2_5" name="Ring" priority="4" type="arterial">
        <lane id="EL_north_T_J2_5.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="263.00,600.85 236.60,600.85"/>
        <lane id="EL_north_T_J2_5.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,598.00 236.60,598.00"/>
        <lane id="EL_north_T_J2_5.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,594.80 236.60,594.80"/>
        <lane id="EL_north_T_J2_5.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,591.60 236.60,591.60"/>
    </edge>
    <edge id="EL_north_T_J3_5" from="EL_north_T" to="J3_5" name="Ring" priority="4" type="arterial">
        <lane id="EL_north_T_J3_5_0" index="0" allow="pedestrian" speed="13.89" length="37.50" width="2.50" shape="295.90,582.35 333.40,582.35"/>
        <lane id="EL_north_T_J3_5_1" index="1" disallow="pedestrian" speed="13.89" length="37.50" width="3.20" shape="295.90,585.20 333.40,585.20"/>
        <lane id="EL_north_T_J3_5_2" index="2" disallow="pedestrian" speed="13.89" length="37.50" width="3.20" shape="295.90,588.40 333.40,588.40"/>
    </edge>
    <edge id="EL_north_top_EL_north_T" from="EL_north_top" to="EL_north_T" name="Skyway ramp" priority="3" type="ramp">
        <lane id="EL_north_top_EL_north_T_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="289.80,480.00,7.00 289.80,576.60"/>
        <lane id="EL_north_top_EL_north_T_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="286.60,480.00,7.00 286.60,576.60"/>
    </edge>
    <edge id="EL_north_top_EL_south_top" from="EL_north_top" to="EL_south_top" name="Skyway" priority="3" type="elevated">
        <lane id="EL_north_top_EL_south_top_0" index="0" disallow="pedestrian bicycle" speed="18.06" length="370.00" width="3.20" shape="280.20,480.00,7.00 280.20,110.00,7.00"/>
        <lane id="EL_north_top_EL_south_top_1" index="1" disallow="pedestrian bicycle" speed="18.06" length="370.00" width="3.20" shape="283.40,480.00,7.00 283.40,110.00,7.00"/>
    </edge>
    <edge id="EL_south_T_EL_south_top" from="EL_south_T" to="EL_south_top" name="Skyway ramp" priority="3" type="ramp">
        <lane id="EL_south_T_EL_south_top_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="289.80,13.40 289.80,110.00,7.00"/>
        <lane id="EL_south_T_EL_south_top_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="286.60,13.40 286.60,110.00,7.00"/>
    </edge>
    <edge id="EL_south_T_J2_0" from="EL_south_T" to="J2_0" name="Ring" priority="4" type="arterial">
        <lane id="EL_south_T_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="40.70" width="2.50" shape="274.10,7.65 233.40,7.65"/>
        <lane id="EL_south_T_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="40.70" width="3.20" shape="274.10,4.80 233.40,4.80"/>
        <lane id="EL_south_T_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="40.70" width="3.20" shape="274.10,1.60 233.40,1.60"/>
    </edge>
    <edge id="EL_south_T_J3_0" from="EL_south_T" to="EL_south_T_J3_0_bay" name="Ring" priority="4" type="arterial">
        <lane id="EL_south_T_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.50" shape="294.35,-7.65 294.55,-7.65"/>
        <lane id="EL_south_T_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" width="3.20" shape="294.35,-4.80 294.55,-4.80"/>
        <lane id="EL_south_T_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="0.20" width="3.20" shape="294.35,-1.60 294.55,-1.60"/>
    </edge>
    <edge id="EL_south_T_J3_0.L" from="EL_south_T_J3_0_bay" to="J3_0" name="Ring" priority="4" type="arterial">
        <lane id="EL_south_T_J3_0.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="307.00,-10.85 330.20,-10.85"/>
        <lane id="EL_south_T_J3_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,-8.00 330.20,-8.00"/>
        <lane id="EL_south_T_J3_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,-4.80 330.20,-4.80"/>
        <lane id="EL_south_T_J3_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,-1.60 330.20,-1.60"/>
    </edge>
    <edge id="EL_south_top_EL_north_top" from="EL_south_top" to="EL_north_top" name="Skyway" priority="3" type="elevated">
        <lane id="EL_south_top_EL_north_top_0" index="0" disallow="pedestrian bicycle" speed="18.06" length="370.00" width="3.20" shape="289.80,110.00,7.00 289.80,480.00,7.00"/>
        <lane id="EL_south_top_EL_north_top_1" index="1" disallow="pedestrian bicycle" speed="18.06" length="370.00" width="3.20" shape="286.60,110.00,7.00 286.60,480.00,7.00"/>
    </edge>
    <edge id="EL_south_top_EL_south_T" from="EL_south_top" to="EL_south_T" name="Skyway ramp" priority="3" type="ramp">
        <lane id="EL_south_top_EL_south_T_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="280.20,110.00,7.00 280.20,13.40"/>
        <lane id="EL_south_top_EL_south_T_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="96.85" width="3.20" shape="283.40,110.00,7.00 283.40,13.40"/>
    </edge>
    <edge id="J0_0_J0_1" from="J0_0" to="J0_1" priority="4" type="arterial">
        <lane id="J0_0_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="111.40" width="2.50" shape="7.65,8.90 7.65,120.30"/>
        <lane id="J0_0_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="4.80,8.90 4.80,120.30"/>
        <lane id="J0_0_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="1.60,8.90 1.60,120.30"/>
    </edge>
    <edge id="J0_0_J1_0" from="J0_0" to="J1_0" priority="4" type="arterial">
        <lane id="J0_0_J1_0_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="8.90,-7.65 100.30,-7.65"/>
        <lane id="J0_0_J1_0_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="8.90,-4.80 100.30,-4.80"/>
        <lane id="J0_0_J1_0_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="8.90,-1.60 100.30,-1.60"/>
    </edge>
    <edge id="J0_1_J0_0" from="J0_1" to="J0_0" priority="4" type="arterial">
        <lane id="J0_1_J0_0_0" index="0" allow="pedestrian" speed="13.89" length="111.40" width="2.50" shape="-7.65,120.30 -7.65,8.90"/>
        <lane id="J0_1_J0_0_1" index="1" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="-4.80,120.30 -4.80,8.90"/>
        <lane id="J0_1_J0_0_2" index="2" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="-1.60,120.30 -1.60,8.90"/>
    </edge>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" priority="4" type="arterial">
        <lane id="J0_1_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="7.65,139.70 7.65,226.60"/>
        <lane id="J0_1_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="4.80,139.70 4.80,226.60"/>
        <lane id="J0_1_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="1.60,139.70 1.60,226.60"/>
    </edge>
    <edge id="J0_1_J1_1" from="J0_1" to="J1_1" priority="2" type="side">
        <lane id="J0_1_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="13.40,125.80 99.80,125.80"/>
        <lane id="J0_1_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="13.40,128.40 99.80,128.40"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_1" priority="4" type="arterial">
        <lane id="J0_2_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="-7.65,226.60 -7.65,139.70"/>
        <lane id="J0_2_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="-4.80,226.60 -4.80,139.70"/>
        <lane id="J0_2_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="-1.60,226.60 -1.60,139.70"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" priority="4" type="arterial">
        <lane id="J0_2_J0_3_0" index="0" allow="pedestrian" speed="13.89" length="83.70" width="2.50" shape="7.65,256.60 7.65,340.30"/>
        <lane id="J0_2_J0_3_1" index="1" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="4.80,256.60 4.80,340.30"/>
        <lane id="J0_2_J0_3_2" index="2" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="1.60,256.60 1.60,340.30"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J0_2_J1_2_bay" priority="4" type="arterial">
        <lane id="J0_2_J1_2_0" index="0" allow="pedestrian" speed="13.89" length="39.60" width="2.50" shape="13.40,232.35 53.00,232.35"/>
        <lane id="J0_2_J1_2_1" index="1" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="13.40,235.20 53.00,235.20"/>
        <lane id="J0_2_J1_2_2" index="2" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="13.40,238.40 53.00,238.40"/>
    </edge>
    <edge id="J0_2_J1_2.L" from="J0_2_J1_2_bay" to="J1_2" priority="4" type="arterial">
        <lane id="J0_2_J1_2.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="67.00,229.15 100.30,229.15"/>
        <lane id="J0_2_J1_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="67.00,232.00 100.30,232.00"/>
        <lane id="J0_2_J1_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="67.00,235.20 100.30,235.20"/>
        <lane id="J0_2_J1_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="67.00,238.40 100.30,238.40"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_3_J0_2_bay" priority="4" type="arterial">
        <lane id="J0_3_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="-7.65,340.30 -7.65,297.00"/>
        <lane id="J0_3_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="-4.80,340.30 -4.80,297.00"/>
        <lane id="J0_3_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="-1.60,340.30 -1.60,297.00"/>
    </edge>
    <edge id="J0_3_J0_2.L" from="J0_3_J0_2_bay" to="J0_2" priority="4" type="arterial">
        <lane id="J0_3_J0_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="-10.85,283.00 -10.85,256.60"/>
        <lane id="J0_3_J0_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="-8.00,283.00 -8.00,256.60"/>
        <lane id="J0_3_J0_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="-4.80,283.00 -4.80,256.60"/>
        <lane id="J0_3_J0_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="-1.60,283.00 -1.60,256.60"/>
    </edge>
    <edge id="J0_3_J0_4" from="J0_3" to="J0_4" priority="4" type="arterial">
        <lane id="J0_3_J0_4_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="7.65,359.70 7.65,446.60"/>
        <lane id="J0_3_J0_4_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="4.80,359.70 4.80,446.60"/>
        <lane id="J0_3_J0_4_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="1.60,359.70 1.60,446.60"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" priority="2" type="side">
        <lane id="J0_3_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="13.40,345.80 99.80,345.80"/>
        <lane id="J0_3_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="13.40,348.40 99.80,348.40"/>
    </edge>
    <edge id="J0_4_J0_3" from="J0_4" to="J0_3" priority="4" type="arterial">
        <lane id="J0_4_J0_3_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="-7.65,446.60 -7.65,359.70"/>
        <lane id="J0_4_J0_3_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="-4.80,446.60 -4.80,359.70"/>
        <lane id="J0_4_J0_3_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="-1.60,446.60 -1.60,359.70"/>
    </edge>
    <edge id="J0_4_J0_5" from="J0_4" to="J0_5" priority="4" type="arterial">
        <lane id="J0_4_J0_5_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.50" shape="7.65,476.60 7.65,581.10"/>
        <lane id="J0_4_J0_5_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="4.80,476.60 4.80,581.10"/>
        <lane id="J0_4_J0_5_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="1.60,476.60 1.60,581.10"/>
    </edge>
    <edge id="J0_4_J1_4" from="J0_4" to="J0_4_J1_4_bay" priority="4" type="arterial">
        <lane id="J0_4_J1_4_0" index="0" allow="pedestrian" speed="13.89" length="39.60" width="2.50" shape="13.40,452.35 53.00,452.35"/>
        <lane id="J0_4_J1_4_1" index="1" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="13.40,455.20 53.00,455.20"/>
        <lane id="J0_4_J1_4_2" index="2" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="13.40,458.40 53.00,458.40"/>
    </edge>
    <edge id="J0_4_J1_4.L" from="J0_4_J1_4_bay" to="J1_4" priority="4" type="arterial">
        <lane id="J0_4_J1_4.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="67.00,449.15 100.30,449.15"/>
        <lane id="J0_4_J1_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="67.00,452.00 100.30,452.00"/>
        <lane id="J0_4_J1_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="67.00,455.20 100.30,455.20"/>
        <lane id="J0_4_J1_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="67.00,458.40 100.30,458.40"/>
    </edge>
    <edge id="J0_5_J0_4" from="J0_5" to="J0_5_J0_4_bay" priority="4" type="arterial">
        <lane id="J0_5_J0_4_0" index="0" allow="pedestrian" speed="13.89" length="64.10" width="2.50" shape="-7.65,581.10 -7.65,517.00"/>
        <lane id="J0_5_J0_4_1" index="1" disallow="pedestrian" speed="13.89" length="64.10" width="3.20" shape="-4.80,581.10 -4.80,517.00"/>
        <lane id="J0_5_J0_4_2" index="2" disallow="pedestrian" speed="13.89" length="64.10" width="3.20" shape="-1.60,581.10 -1.60,517.00"/>
    </edge>
    <edge id="J0_5_J0_4.L" from="J0_5_J0_4_bay" to="J0_4" priority="4" type="arterial">
        <lane id="J0_5_J0_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="-10.85,503.00 -10.85,476.60"/>
        <lane id="J0_5_J0_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="-8.00,503.00 -8.00,476.60"/>
        <lane id="J0_5_J0_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="-4.80,503.00 -4.80,476.60"/>
        <lane id="J0_5_J0_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="-1.60,503.00 -1.60,476.60"/>
    </edge>
    <edge id="J0_5_J1_5" from="J0_5" to="J1_5" priority="4" type="arterial">
        <lane id="J0_5_J1_5_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="8.90,582.35 100.30,582.35"/>
        <lane id="J0_5_J1_5_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="8.90,585.20 100.30,585.20"/>
        <lane id="J0_5_J1_5_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="8.90,588.40 100.30,588.40"/>
    </edge>
    <edge id="J1_0_J0_0" from="J1_0" to="J0_0" priority="4" type="arterial">
        <lane id="J1_0_J0_0_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="100.30,7.65 8.90,7.65"/>
        <lane id="J1_0_J0_0_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="100.30,4.80 8.90,4.80"/>
        <lane id="J1_0_J0_0_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="100.30,1.60 8.90,1.60"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" priority="2" type="side">
        <lane id="J1_0_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="106.40" width="2.00" shape="114.20,13.40 114.20,119.80"/>
        <lane id="J1_0_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="106.40" width="3.20" shape="111.60,13.40 111.60,119.80"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J1_0_J2_0_bay" priority="4" type="arterial">
        <lane id="J1_0_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="119.70,-7.65 163.00,-7.65"/>
        <lane id="J1_0_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="119.70,-4.80 163.00,-4.80"/>
        <lane id="J1_0_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="119.70,-1.60 163.00,-1.60"/>
    </edge>
    <edge id="J1_0_J2_0.L" from="J1_0_J2_0_bay" to="J2_0" priority="4" type="arterial">
        <lane id="J1_0_J2_0.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="177.00,-10.85 203.40,-10.85"/>
        <lane id="J1_0_J2_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,-8.00 203.40,-8.00"/>
        <lane id="J1_0_J2_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,-4.80 203.40,-4.80"/>
        <lane id="J1_0_J2_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,-1.60 203.40,-1.60"/>
    </edge>
    <edge id="J1_1_J0_1" from="J1_1" to="J0_1" priority="2" type="side">
        <lane id="J1_1_J0_1_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="99.80,134.20 13.40,134.20"/>
        <lane id="J1_1_J0_1_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="99.80,131.60 13.40,131.60"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" priority="2" type="side">
        <lane id="J1_1_J1_0_0" index="0" allow="pedestrian" speed="8.33" length="106.40" width="2.00" shape="105.80,119.80 105.80,13.40"/>
        <lane id="J1_1_J1_0_1" index="1" disallow="pedestrian" speed="8.33" length="106.40" width="3.20" shape="108.40,119.80 108.40,13.40"/>
    </edge>
    <edge id="J1_1_J1_2" from="J1_1" to="J1_2" priority="2" type="side">
        <lane id="J1_1_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="114.20,140.20 114.20,223.40"/>
        <lane id="J1_1_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="111.60,140.20 111.60,223.40"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J2_1" priority="2" type="side">
        <lane id="J1_1_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="120.20,125.80 203.40,125.80"/>
        <lane id="J1_1_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="120.20,128.40 203.40,128.40"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J1_2_J0_2_bay" priority="4" type="arterial">
        <lane id="J1_2_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="100.30,247.65 57.00,247.65"/>
        <lane id="J1_2_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="100.30,244.80 57.00,244.80"/>
        <lane id="J1_2_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="100.30,241.60 57.00,241.60"/>
    </edge>
    <edge id="J1_2_J0_2.L" from="J1_2_J0_2_bay" to="J0_2" priority="4" type="arterial">
        <lane id="J1_2_J0_2.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="43.00,250.85 13.40,250.85"/>
        <lane id="J1_2_J0_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="43.00,248.00 13.40,248.00"/>
        <lane id="J1_2_J0_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="43.00,244.80 13.40,244.80"/>
        <lane id="J1_2_J0_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="43.00,241.60 13.40,241.60"/>
    </edge>
    <edge id="J1_2_J1_1" from="J1_2" to="J1_1" priority="2" type="side">
        <lane id="J1_2_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="105.80,223.40 105.80,140.20"/>
        <lane id="J1_2_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="108.40,223.40 108.40,140.20"/>
    </edge>
    <edge id="J1_2_J1_3" from="J1_2" to="J1_3" priority="2" type="side">
        <lane id="J1_2_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="114.20,256.60 114.20,339.80"/>
        <lane id="J1_2_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="111.60,256.60 111.60,339.80"/>
    </edge>
    <edge id="J1_2_J2_2" from="J1_2" to="J1_2_J2_2_bay" priority="4" type="arterial">
        <lane id="J1_2_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="119.70,232.35 163.00,232.35"/>
        <lane id="J1_2_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="119.70,235.20 163.00,235.20"/>
        <lane id="J1_2_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="119.70,238.40 163.00,238.40"/>
    </edge>
    <edge id="J1_2_J2_2.L" from="J1_2_J2_2_bay" to="J2_2" priority="4" type="arterial">
        <lane id="J1_2_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="177.00,229.15 203.40,229.15"/>
        <lane id="J1_2_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,232.00 203.40,232.00"/>
        <lane id="J1_2_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,235.20 203.40,235.20"/>
        <lane id="J1_2_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,238.40 203.40,238.40"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" priority="2" type="side">
        <lane id="J1_3_J0_3_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="99.80,354.20 13.40,354.20"/>
        <lane id="J1_3_J0_3_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="99.80,351.60 13.40,351.60"/>
    </edge>
    <edge id="J1_3_J1_2" from="J1_3" to="J1_2" priority="2" type="side">
        <lane id="J1_3_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="105.80,339.80 105.80,256.60"/>
        <lane id="J1_3_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="108.40,339.80 108.40,256.60"/>
    </edge>
    <edge id="J1_3_J1_4" from="J1_3" to="J1_4" priority="2" type="side">
        <lane id="J1_3_J1_4_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="114.20,360.20 114.20,443.40"/>
        <lane id="J1_3_J1_4_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="111.60,360.20 111.60,443.40"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" priority="2" type="side">
        <lane id="J1_3_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="120.20,345.80 203.40,345.80"/>
        <lane id="J1_3_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="120.20,348.40 203.40,348.40"/>
    </edge>
    <edge id="J1_4_J0_4" from="J1_4" to="J1_4_J0_4_bay" priority="4" type="arterial">
        <lane id="J1_4_J0_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="100.30,467.65 57.00,467.65"/>
        <lane id="J1_4_J0_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="100.30,464.80 57.00,464.80"/>
        <lane id="J1_4_J0_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="100.30,461.60 57.00,461.60"/>
    </edge>
    <edge id="J1_4_J0_4.L" from="J1_4_J0_4_bay" to="J0_4" priority="4" type="arterial">
        <lane id="J1_4_J0_4.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="43.00,470.85 13.40,470.85"/>
        <lane id="J1_4_J0_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="43.00,468.00 13.40,468.00"/>
        <lane id="J1_4_J0_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="43.00,464.80 13.40,464.80"/>
        <lane id="J1_4_J0_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="43.00,461.60 13.40,461.60"/>
    </edge>
    <edge id="J1_4_J1_3" from="J1_4" to="J1_3" priority="2" type="side">
        <lane id="J1_4_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="105.80,443.40 105.80,360.20"/>
        <lane id="J1_4_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="108.40,443.40 108.40,360.20"/>
    </edge>
    <edge id="J1_4_J1_5" from="J1_4" to="J1_5" priority="2" type="side">
        <lane id="J1_4_J1_5_0" index="0" allow="pedestrian" speed="8.33" length="100.00" width="2.00" shape="114.20,476.60 114.20,576.60"/>
        <lane id="J1_4_J1_5_1" index="1" disallow="pedestrian" speed="8.33" length="100.00" width="3.20" shape="111.60,476.60 111.60,576.60"/>
    </edge>
    <edge id="J1_4_J2_4" from="J1_4" to="J1_4_J2_4_bay" priority="4" type="arterial">
        <lane id="J1_4_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="119.70,452.35 163.00,452.35"/>
        <lane id="J1_4_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="119.70,455.20 163.00,455.20"/>
        <lane id="J1_4_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="119.70,458.40 163.00,458.40"/>
    </edge>
    <edge id="J1_4_J2_4.L" from="J1_4_J2_4_bay" to="J2_4" priority="4" type="arterial">
        <lane id="J1_4_J2_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="177.00,449.15 203.40,449.15"/>
        <lane id="J1_4_J2_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,452.00 203.40,452.00"/>
        <lane id="J1_4_J2_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,455.20 203.40,455.20"/>
        <lane id="J1_4_J2_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="177.00,458.40 203.40,458.40"/>
    </edge>
    <edge id="J1_5_J0_5" from="J1_5" to="J0_5" priority="4" type="arterial">
        <lane id="J1_5_J0_5_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="100.30,597.65 8.90,597.65"/>
        <lane id="J1_5_J0_5_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="100.30,594.80 8.90,594.80"/>
        <lane id="J1_5_J0_5_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="100.30,591.60 8.90,591.60"/>
    </edge>
    <edge id="J1_5_J1_4" from="J1_5" to="J1_4" priority="2" type="side">
        <lane id="J1_5_J1_4_0" index="0" allow="pedestrian" speed="8.33" length="100.00" width="2.00" shape="105.80,576.60 105.80,476.60"/>
        <lane id="J1_5_J1_4_1" index="1" disallow="pedestrian" speed="8.33" length="100.00" width="3.20" shape="108.40,576.60 108.40,476.60"/>
    </edge>
    <edge id="J1_5_J2_5" from="J1_5" to="J2_5" priority="4" type="arterial">
        <lane id="J1_5_J2_5_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="119.70,582.35 206.60,582.35"/>
        <lane id="J1_5_J2_5_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="119.70,585.20 206.60,585.20"/>
        <lane id="J1_5_J2_5_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="119.70,588.40 206.60,588.40"/>
    </edge>
    <edge id="J2_0_EL_south_T" from="J2_0" to="EL_south_T" name="Ring" priority="4" type="arterial">
        <lane id="J2_0_EL_south_T_0" index="0" allow="pedestrian" speed="13.89" length="40.70" width="2.50" shape="233.40,-7.65 274.10,-7.65"/>
        <lane id="J2_0_EL_south_T_1" index="1" disallow="pedestrian" speed="13.89" length="40.70" width="3.20" shape="233.40,-4.80 274.10,-4.80"/>
        <lane id="J2_0_EL_south_T_2" index="2" disallow="pedestrian" speed="13.89" length="40.70" width="3.20" shape="233.40,-1.60 274.10,-1.60"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" priority="4" type="arterial">
        <lane id="J2_0_J1_0_0" index="0" allow="pedestrian" speed="13.89" length="83.70" width="2.50" shape="203.40,7.65 119.70,7.65"/>
        <lane id="J2_0_J1_0_1" index="1" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="203.40,4.80 119.70,4.80"/>
        <lane id="J2_0_J1_0_2" index="2" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="203.40,1.60 119.70,1.60"/>
    </edge>
    <edge id="J2_0_J2_1" from="J2_0" to="J2_0_J2_1_bay" priority="4" type="arterial">
        <lane id="J2_0_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="227.65,13.40 227.65,73.00"/>
        <lane id="J2_0_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="224.80,13.40 224.80,73.00"/>
        <lane id="J2_0_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="221.60,13.40 221.60,73.00"/>
    </edge>
    <edge id="J2_0_J2_1.L" from="J2_0_J2_1_bay" to="J2_1" priority="4" type="arterial">
        <lane id="J2_0_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="230.85,87.00 230.85,120.30"/>
        <lane id="J2_0_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="228.00,87.00 228.00,120.30"/>
        <lane id="J2_0_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="224.80,87.00 224.80,120.30"/>
        <lane id="J2_0_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="221.60,87.00 221.60,120.30"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J1_1" priority="2" type="side">
        <lane id="J2_1_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="203.40,134.20 120.20,134.20"/>
        <lane id="J2_1_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="203.40,131.60 120.20,131.60"/>
    </edge>
    <edge id="J2_1_J2_0" from="J2_1" to="J2_1_J2_0_bay" priority="4" type="arterial">
        <lane id="J2_1_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="63.30" width="2.50" shape="212.35,120.30 212.35,57.00"/>
        <lane id="J2_1_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="63.30" width="3.20" shape="215.20,120.30 215.20,57.00"/>
        <lane id="J2_1_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="63.30" width="3.20" shape="218.40,120.30 218.40,57.00"/>
    </edge>
    <edge id="J2_1_J2_0.L" from="J2_1_J2_0_bay" to="J2_0" priority="4" type="arterial">
        <lane id="J2_1_J2_0.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="209.15,43.00 209.15,13.40"/>
        <lane id="J2_1_J2_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="212.00,43.00 212.00,13.40"/>
        <lane id="J2_1_J2_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="215.20,43.00 215.20,13.40"/>
        <lane id="J2_1_J2_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="218.40,43.00 218.40,13.40"/>
    </edge>
    <edge id="J2_1_J2_2" from="J2_1" to="J2_1_J2_2_bay" priority="4" type="arterial">
        <lane id="J2_1_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="227.65,139.70 227.65,183.00"/>
        <lane id="J2_1_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="224.80,139.70 224.80,183.00"/>
        <lane id="J2_1_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="221.60,139.70 221.60,183.00"/>
    </edge>
    <edge id="J2_1_J2_2.L" from="J2_1_J2_2_bay" to="J2_2" priority="4" type="arterial">
        <lane id="J2_1_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="230.85,197.00 230.85,223.40"/>
        <lane id="J2_1_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="228.00,197.00 228.00,223.40"/>
        <lane id="J2_1_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="224.80,197.00 224.80,223.40"/>
        <lane id="J2_1_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="221.60,197.00 221.60,223.40"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" priority="2" type="side">
        <lane id="J2_1_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="236.60,125.80 330.20,125.80"/>
        <lane id="J2_1_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="236.60,128.40 330.20,128.40"/>
    </edge>
    <edge id="J2_2_J1_2" from="J2_2" to="J2_2_J1_2_bay" priority="4" type="arterial">
        <lane id="J2_2_J1_2_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="203.40,247.65 167.00,247.65"/>
        <lane id="J2_2_J1_2_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="203.40,244.80 167.00,244.80"/>
        <lane id="J2_2_J1_2_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="203.40,241.60 167.00,241.60"/>
    </edge>
    <edge id="J2_2_J1_2.L" from="J2_2_J1_2_bay" to="J1_2" priority="4" type="arterial">
        <lane id="J2_2_J1_2.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="153.00,250.85 119.70,250.85"/>
        <lane id="J2_2_J1_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="153.00,248.00 119.70,248.00"/>
        <lane id="J2_2_J1_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="153.00,244.80 119.70,244.80"/>
        <lane id="J2_2_J1_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="153.00,241.60 119.70,241.60"/>
    </edge>
    <edge id="J2_2_J2_1" from="J2_2" to="J2_2_J2_1_bay" priority="4" type="arterial">
        <lane id="J2_2_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="212.35,223.40 212.35,187.00"/>
        <lane id="J2_2_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="215.20,223.40 215.20,187.00"/>
        <lane id="J2_2_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="218.40,223.40 218.40,187.00"/>
    </edge>
    <edge id="J2_2_J2_1.L" from="J2_2_J2_1_bay" to="J2_1" priority="4" type="arterial">
        <lane id="J2_2_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="209.15,173.00 209.15,139.70"/>
        <lane id="J2_2_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="212.00,173.00 212.00,139.70"/>
        <lane id="J2_2_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="215.20,173.00 215.20,139.70"/>
        <lane id="J2_2_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="218.40,173.00 218.40,139.70"/>
    </edge>
    <edge id="J2_2_J2_3" from="J2_2" to="J2_2_J2_3_bay" priority="4" type="arterial">
        <lane id="J2_2_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="227.65,256.60 227.65,293.00"/>
        <lane id="J2_2_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="224.80,256.60 224.80,293.00"/>
        <lane id="J2_2_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="221.60,256.60 221.60,293.00"/>
    </edge>
    <edge id="J2_2_J2_3.L" from="J2_2_J2_3_bay" to="J2_3" priority="4" type="arterial">
        <lane id="J2_2_J2_3.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="230.85,307.00 230.85,340.30"/>
        <lane id="J2_2_J2_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="228.00,307.00 228.00,340.30"/>
        <lane id="J2_2_J2_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="224.80,307.00 224.80,340.30"/>
        <lane id="J2_2_J2_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="221.60,307.00 221.60,340.30"/>
    </edge>
    <edge id="J2_2_J3_2" from="J2_2" to="J2_2_J3_2_bay" priority="4" type="arterial">
        <lane id="J2_2_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="2.50" shape="236.60,232.35 293.00,232.35"/>
        <lane id="J2_2_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="236.60,235.20 293.00,235.20"/>
        <lane id="J2_2_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="236.60,238.40 293.00,238.40"/>
    </edge>
    <edge id="J2_2_J3_2.L" from="J2_2_J3_2_bay" to="J3_2" priority="4" type="arterial">
        <lane id="J2_2_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="307.00,229.15 330.20,229.15"/>
        <lane id="J2_2_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,232.00 330.20,232.00"/>
        <lane id="J2_2_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,235.20 330.20,235.20"/>
        <lane id="J2_2_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,238.40 330.20,238.40"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" priority="2" type="side">
        <lane id="J2_3_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="203.40,354.20 120.20,354.20"/>
        <lane id="J2_3_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="203.40,351.60 120.20,351.60"/>
    </edge>
    <edge id="J2_3_J2_2" from="J2_3" to="J2_3_J2_2_bay" priority="4" type="arterial">
        <lane id="J2_3_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="212.35,340.30 212.35,297.00"/>
        <lane id="J2_3_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="215.20,340.30 215.20,297.00"/>
        <lane id="J2_3_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="218.40,340.30 218.40,297.00"/>
    </edge>
    <edge id="J2_3_J2_2.L" from="J2_3_J2_2_bay" to="J2_2" priority="4" type="arterial">
        <lane id="J2_3_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="209.15,283.00 209.15,256.60"/>
        <lane id="J2_3_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="212.00,283.00 212.00,256.60"/>
        <lane id="J2_3_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="215.20,283.00 215.20,256.60"/>
        <lane id="J2_3_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="218.40,283.00 218.40,256.60"/>
    </edge>
    <edge id="J2_3_J2_4" from="J2_3" to="J2_3_J2_4_bay" priority="4" type="arterial">
        <lane id="J2_3_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="227.65,359.70 227.65,403.00"/>
        <lane id="J2_3_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="224.80,359.70 224.80,403.00"/>
        <lane id="J2_3_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="221.60,359.70 221.60,403.00"/>
    </edge>
    <edge id="J2_3_J2_4.L" from="J2_3_J2_4_bay" to="J2_4" priority="4" type="arterial">
        <lane id="J2_3_J2_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="230.85,417.00 230.85,443.40"/>
        <lane id="J2_3_J2_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="228.00,417.00 228.00,443.40"/>
        <lane id="J2_3_J2_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="224.80,417.00 224.80,443.40"/>
        <lane id="J2_3_J2_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="221.60,417.00 221.60,443.40"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" priority="2" type="side">
        <lane id="J2_3_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="236.60,345.80 330.20,345.80"/>
        <lane id="J2_3_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="236.60,348.40 330.20,348.40"/>
    </edge>
    <edge id="J2_4_J1_4" from="J2_4" to="J2_4_J1_4_bay" priority="4" type="arterial">
        <lane id="J2_4_J1_4_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="203.40,467.65 167.00,467.65"/>
        <lane id="J2_4_J1_4_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="203.40,464.80 167.00,464.80"/>
        <lane id="J2_4_J1_4_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="203.40,461.60 167.00,461.60"/>
    </edge>
    <edge id="J2_4_J1_4.L" from="J2_4_J1_4_bay" to="J1_4" priority="4" type="arterial">
        <lane id="J2_4_J1_4.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="153.00,470.85 119.70,470.85"/>
        <lane id="J2_4_J1_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="153.00,468.00 119.70,468.00"/>
        <lane id="J2_4_J1_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="153.00,464.80 119.70,464.80"/>
        <lane id="J2_4_J1_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="153.00,461.60 119.70,461.60"/>
    </edge>
    <edge id="J2_4_J2_3" from="J2_4" to="J2_4_J2_3_bay" priority="4" type="arterial">
        <lane id="J2_4_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="212.35,443.40 212.35,407.00"/>
        <lane id="J2_4_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="215.20,443.40 215.20,407.00"/>
        <lane id="J2_4_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="218.40,443.40 218.40,407.00"/>
    </edge>
    <edge id="J2_4_J2_3.L" from="J2_4_J2_3_bay" to="J2_3" priority="4" type="arterial">
        <lane id="J2_4_J2_3.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="209.15,393.00 209.15,359.70"/>
        <lane id="J2_4_J2_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="212.00,393.00 212.00,359.70"/>
        <lane id="J2_4_J2_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="215.20,393.00 215.20,359.70"/>
        <lane id="J2_4_J2_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="218.40,393.00 218.40,359.70"/>
    </edge>
    <edge id="J2_4_J2_5" from="J2_4" to="J2_4_J2_5_bay" priority="4" type="arterial">
        <lane id="J2_4_J2_5_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="2.50" shape="227.65,476.60 227.65,533.00"/>
        <lane id="J2_4_J2_5_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="224.80,476.60 224.80,533.00"/>
        <lane id="J2_4_J2_5_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="221.60,476.60 221.60,533.00"/>
    </edge>
    <edge id="J2_4_J2_5.L" from="J2_4_J2_5_bay" to="J2_5" priority="4" type="arterial">
        <lane id="J2_4_J2_5.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="230.85,547.00 230.85,576.60"/>
        <lane id="J2_4_J2_5.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="228.00,547.00 228.00,576.60"/>
        <lane id="J2_4_J2_5.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="224.80,547.00 224.80,576.60"/>
        <lane id="J2_4_J2_5.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="221.60,547.00 221.60,576.60"/>
    </edge>
    <edge id="J2_4_J3_4" from="J2_4" to="J2_4_J3_4_bay" priority="4" type="arterial">
        <lane id="J2_4_J3_4_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="2.50" shape="236.60,452.35 293.00,452.35"/>
        <lane id="J2_4_J3_4_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="236.60,455.20 293.00,455.20"/>
        <lane id="J2_4_J3_4_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="236.60,458.40 293.00,458.40"/>
    </edge>
    <edge id="J2_4_J3_4.L" from="J2_4_J3_4_bay" to="J3_4" priority="4" type="arterial">
        <lane id="J2_4_J3_4.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="307.00,449.15 330.20,449.15"/>
        <lane id="J2_4_J3_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,452.00 330.20,452.00"/>
        <lane id="J2_4_J3_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,455.20 330.20,455.20"/>
        <lane id="J2_4_J3_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="307.00,458.40 330.20,458.40"/>
    </edge>
    <edge id="J2_5_EL_north_T" from="J2_5" to="EL_north_T" name="Ring" priority="4" type="arterial">
        <lane id="J2_5_EL_north_T_0" index="0" allow="pedestrian" speed="13.89" length="37.50" width="2.50" shape="236.60,582.35 274.10,582.35"/>
        <lane id="J2_5_EL_north_T_1" index="1" disallow="pedestrian" speed="13.89" length="37.50" width="3.20" shape="236.60,585.20 274.10,585.20"/>
        <lane id="J2_5_EL_north_T_2" index="2" disallow="pedestrian" speed="13.89" length="37.50" width="3.20" shape="236.60,588.40 274.10,588.40"/>
    </edge>
    <edge id="J2_5_J1_5" from="J2_5" to="J1_5" priority="4" type="arterial">
        <lane id="J2_5_J1_5_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="206.60,597.65 119.70,597.65"/>
        <lane id="J2_5_J1_5_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="206.60,594.80 119.70,594.80"/>
        <lane id="J2_5_J1_5_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="206.60,591.60 119.70,591.60"/>
    </edge>
    <edge id="J2_5_J2_4" from="J2_5" to="J2_5_J2_4_bay" priority="4" type="arterial">
        <lane id="J2_5_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="212.35,576.60 212.35,517.00"/>
        <lane id="J2_5_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="215.20,576.60 215.20,517.00"/>
        <lane id="J2_5_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="218.40,576.60 218.40,517.00"/>
    </edge>
    <edge id="J2_5_J2_4.L" from="J2_5_J2_4_bay" to="J2_4" priority="4" type="arterial">
        <lane id="J2_5_J2_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="209.15,503.00 209.15,476.60"/>
        <lane id="J2_5_J2_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="212.00,503.00 212.00,476.60"/>
        <lane id="J2_5_J2_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="215.20,503.00 215.20,476.60"/>
        <lane id="J2_5_J2_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="218.40,503.00 218.40,476.60"/>
    </edge>
    <edge id="J3_0_EL_south_T" from="J3_0" to="EL_south_T" name="Ring" priority="4" type="arterial">
        <lane id="J3_0_EL_south_T_0" index="0" allow="pedestrian" speed="13.89" length="34.30" width="2.50" shape="330.20,7.65 295.90,7.65"/>
        <lane id="J3_0_EL_south_T_1" index="1" disallow="pedestrian" speed="13.89" length="34.30" width="3.20" shape="330.20,4.80 295.90,4.80"/>
        <lane id="J3_0_EL_south_T_2" index="2" disallow="pedestrian" speed="13.89" length="34.30" width="3.20" shape="330.20,1.60 295.90,1.60"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_0_J3_1_bay" priority="5" type="boulevard">
        <lane id="J3_0_J3_1_0" index="0" allow="pedestrian" speed="13.89" length="60.10" width="3.00" shape="361.10,12.90 361.10,73.00"/>
        <lane id="J3_0_J3_1_1" index="1" disallow="pedestrian" speed="13.89" length="60.10" width="3.20" shape="358.00,12.90 358.00,73.00"/>
        <lane id="J3_0_J3_1_2" index="2" disallow="pedestrian" speed="13.89" length="60.10" width="3.20" shape="354.80,12.90 354.80,73.00"/>
        <lane id="J3_0_J3_1_3" index="3" disallow="pedestrian" speed="13.89" length="60.10" width="3.20" shape="351.60,12.90 351.60,73.00"/>
    </edge>
    <edge id="J3_0_J3_1.L" from="J3_0_J3_1_bay" to="J3_1" priority="5" type="boulevard">
        <lane id="J3_0_J3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="364.30,87.00 364.30,120.80"/>
        <lane id="J3_0_J3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="361.20,87.00 361.20,120.80"/>
        <lane id="J3_0_J3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="358.00,87.00 358.00,120.80"/>
        <lane id="J3_0_J3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="354.80,87.00 354.80,120.80"/>
        <lane id="J3_0_J3_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="351.60,87.00 351.60,120.80"/>
    </edge>
    <edge id="J3_0_J4_0" from="J3_0" to="J3_0_J4_0_bay" priority="4" type="arterial">
        <lane id="J3_0_J4_0_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="366.60,-7.65 403.00,-7.65"/>
        <lane id="J3_0_J4_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="366.60,-4.80 403.00,-4.80"/>
        <lane id="J3_0_J4_0_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="366.60,-1.60 403.00,-1.60"/>
    </edge>
    <edge id="J3_0_J4_0.L" from="J3_0_J4_0_bay" to="J4_0" priority="4" type="arterial">
        <lane id="J3_0_J4_0.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="417.00,-10.85 443.40,-10.85"/>
        <lane id="J3_0_J4_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,-8.00 443.40,-8.00"/>
        <lane id="J3_0_J4_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,-4.80 443.40,-4.80"/>
        <lane id="J3_0_J4_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,-1.60 443.40,-1.60"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" priority="2" type="side">
        <lane id="J3_1_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="330.20,134.20 236.60,134.20"/>
        <lane id="J3_1_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="330.20,131.60 236.60,131.60"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_1_J3_0_bay" priority="5" type="boulevard">
        <lane id="J3_1_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="63.80" width="3.00" shape="338.90,120.80 338.90,57.00"/>
        <lane id="J3_1_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="63.80" width="3.20" shape="342.00,120.80 342.00,57.00"/>
        <lane id="J3_1_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="63.80" width="3.20" shape="345.20,120.80 345.20,57.00"/>
        <lane id="J3_1_J3_0_3" index="3" disallow="pedestrian" speed="13.89" length="63.80" width="3.20" shape="348.40,120.80 348.40,57.00"/>
    </edge>
    <edge id="J3_1_J3_0.L" from="J3_1_J3_0_bay" to="J3_0" priority="5" type="boulevard">
        <lane id="J3_1_J3_0.L_0" index="0" allow="pedestrian" speed="13.89" length="30.10" width="3.00" shape="335.70,43.00 335.70,12.90"/>
        <lane id="J3_1_J3_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="338.80,43.00 338.80,12.90"/>
        <lane id="J3_1_J3_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="342.00,43.00 342.00,12.90"/>
        <lane id="J3_1_J3_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="345.20,43.00 345.20,12.90"/>
        <lane id="J3_1_J3_0.L_4" index="4" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="348.40,43.00 348.40,12.90"/>
    </edge>
    <edge id="J3_1_J3_2" from="J3_1" to="J3_1_J3_2_bay" priority="5" type="boulevard">
        <lane id="J3_1_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="43.80" width="3.00" shape="361.10,139.20 361.10,183.00"/>
        <lane id="J3_1_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="358.00,139.20 358.00,183.00"/>
        <lane id="J3_1_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="354.80,139.20 354.80,183.00"/>
        <lane id="J3_1_J3_2_3" index="3" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="351.60,139.20 351.60,183.00"/>
    </edge>
    <edge id="J3_1_J3_2.L" from="J3_1_J3_2_bay" to="J3_2" priority="5" type="boulevard">
        <lane id="J3_1_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="364.30,197.00 364.30,223.90"/>
        <lane id="J3_1_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="361.20,197.00 361.20,223.90"/>
        <lane id="J3_1_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="358.00,197.00 358.00,223.90"/>
        <lane id="J3_1_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="354.80,197.00 354.80,223.90"/>
        <lane id="J3_1_J3_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="351.60,197.00 351.60,223.90"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" priority="2" type="side">
        <lane id="J3_1_J4_1_0" index="0" allow="pedestrian" speed="8.33" length="73.60" width="2.00" shape="369.80,125.80 443.40,125.80"/>
        <lane id="J3_1_J4_1_1" index="1" disallow="pedestrian" speed="8.33" length="73.60" width="3.20" shape="369.80,128.40 443.40,128.40"/>
    </edge>
    <edge id="J3_2_J2_2" from="J3_2" to="J3_2_J2_2_bay" priority="4" type="arterial">
        <lane id="J3_2_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="330.20,247.65 277.00,247.65"/>
        <lane id="J3_2_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="330.20,244.80 277.00,244.80"/>
        <lane id="J3_2_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="330.20,241.60 277.00,241.60"/>
    </edge>
    <edge id="J3_2_J2_2.L" from="J3_2_J2_2_bay" to="J2_2" priority="4" type="arterial">
        <lane id="J3_2_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="263.00,250.85 236.60,250.85"/>
        <lane id="J3_2_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,248.00 236.60,248.00"/>
        <lane id="J3_2_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,244.80 236.60,244.80"/>
        <lane id="J3_2_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,241.60 236.60,241.60"/>
    </edge>
    <edge id="J3_2_J3_1" from="J3_2" to="J3_2_J3_1_bay" priority="5" type="boulevard">
        <lane id="J3_2_J3_1_0" index="0" allow="pedestrian" speed="13.89" length="36.90" width="3.00" shape="338.90,223.90 338.90,187.00"/>
        <lane id="J3_2_J3_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="342.00,223.90 342.00,187.00"/>
        <lane id="J3_2_J3_1_2" index="2" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="345.20,223.90 345.20,187.00"/>
        <lane id="J3_2_J3_1_3" index="3" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="348.40,223.90 348.40,187.00"/>
    </edge>
    <edge id="J3_2_J3_1.L" from="J3_2_J3_1_bay" to="J3_1" priority="5" type="boulevard">
        <lane id="J3_2_J3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="335.70,173.00 335.70,139.20"/>
        <lane id="J3_2_J3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="338.80,173.00 338.80,139.20"/>
        <lane id="J3_2_J3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="342.00,173.00 342.00,139.20"/>
        <lane id="J3_2_J3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="345.20,173.00 345.20,139.20"/>
        <lane id="J3_2_J3_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="348.40,173.00 348.40,139.20"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_2_J3_3_bay" priority="5" type="boulevard">
        <lane id="J3_2_J3_3_0" index="0" allow="pedestrian" speed="13.89" length="36.90" width="3.00" shape="361.10,256.10 361.10,293.00"/>
        <lane id="J3_2_J3_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="358.00,256.10 358.00,293.00"/>
        <lane id="J3_2_J3_3_2" index="2" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="354.80,256.10 354.80,293.00"/>
        <lane id="J3_2_J3_3_3" index="3" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="351.60,256.10 351.60,293.00"/>
    </edge>
    <edge id="J3_2_J3_3.L" from="J3_2_J3_3_bay" to="J3_3" priority="5" type="boulevard">
        <lane id="J3_2_J3_3.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="364.30,307.00 364.30,340.80"/>
        <lane id="J3_2_J3_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="361.20,307.00 361.20,340.80"/>
        <lane id="J3_2_J3_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="358.00,307.00 358.00,340.80"/>
        <lane id="J3_2_J3_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="354.80,307.00 354.80,340.80"/>
        <lane id="J3_2_J3_3.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="351.60,307.00 351.60,340.80"/>
    </edge>
    <edge id="J3_2_J4_2" from="J3_2" to="J3_2_J4_2_bay" priority="4" type="arterial">
        <lane id="J3_2_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="33.20" width="2.50" shape="369.80,232.35 403.00,232.35"/>
        <lane id="J3_2_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="33.20" width="3.20" shape="369.80,235.20 403.00,235.20"/>
        <lane id="J3_2_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="33.20" width="3.20" shape="369.80,238.40 403.00,238.40"/>
    </edge>
    <edge id="J3_2_J4_2.L" from="J3_2_J4_2_bay" to="J4_2" priority="4" type="arterial">
        <lane id="J3_2_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="417.00,229.15 443.40,229.15"/>
        <lane id="J3_2_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,232.00 443.40,232.00"/>
        <lane id="J3_2_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,235.20 443.40,235.20"/>
        <lane id="J3_2_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,238.40 443.40,238.40"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" priority="2" type="side">
        <lane id="J3_3_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="330.20,354.20 236.60,354.20"/>
        <lane id="J3_3_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="330.20,351.60 236.60,351.60"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_3_J3_2_bay" priority="5" type="boulevard">
        <lane id="J3_3_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="43.80" width="3.00" shape="338.90,340.80 338.90,297.00"/>
        <lane id="J3_3_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="342.00,340.80 342.00,297.00"/>
        <lane id="J3_3_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="345.20,340.80 345.20,297.00"/>
        <lane id="J3_3_J3_2_3" index="3" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="348.40,340.80 348.40,297.00"/>
    </edge>
    <edge id="J3_3_J3_2.L" from="J3_3_J3_2_bay" to="J3_2" priority="5" type="boulevard">
        <lane id="J3_3_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="335.70,283.00 335.70,256.10"/>
        <lane id="J3_3_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="338.80,283.00 338.80,256.10"/>
        <lane id="J3_3_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="342.00,283.00 342.00,256.10"/>
        <lane id="J3_3_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="345.20,283.00 345.20,256.10"/>
        <lane id="J3_3_J3_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="348.40,283.00 348.40,256.10"/>
    </edge>
    <edge id="J3_3_J3_4" from="J3_3" to="J3_3_J3_4_bay" priority="5" type="boulevard">
        <lane id="J3_3_J3_4_0" index="0" allow="pedestrian" speed="13.89" length="43.80" width="3.00" shape="361.10,359.20 361.10,403.00"/>
        <lane id="J3_3_J3_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="358.00,359.20 358.00,403.00"/>
        <lane id="J3_3_J3_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="354.80,359.20 354.80,403.00"/>
        <lane id="J3_3_J3_4_3" index="3" disallow="pedestrian" speed="13.89" length="43.80" width="3.20" shape="351.60,359.20 351.60,403.00"/>
    </edge>
    <edge id="J3_3_J3_4.L" from="J3_3_J3_4_bay" to="J3_4" priority="5" type="boulevard">
        <lane id="J3_3_J3_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="364.30,417.00 364.30,443.90"/>
        <lane id="J3_3_J3_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="361.20,417.00 361.20,443.90"/>
        <lane id="J3_3_J3_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="358.00,417.00 358.00,443.90"/>
        <lane id="J3_3_J3_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="354.80,417.00 354.80,443.90"/>
        <lane id="J3_3_J3_4.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="351.60,417.00 351.60,443.90"/>
    </edge>
    <edge id="J3_3_J4_3" from="J3_3" to="J4_3" priority="2" type="side">
        <lane id="J3_3_J4_3_0" index="0" allow="pedestrian" speed="8.33" length="73.60" width="2.00" shape="369.80,345.80 443.40,345.80"/>
        <lane id="J3_3_J4_3_1" index="1" disallow="pedestrian" speed="8.33" length="73.60" width="3.20" shape="369.80,348.40 443.40,348.40"/>
    </edge>
    <edge id="J3_4_J2_4" from="J3_4" to="J3_4_J2_4_bay" priority="4" type="arterial">
        <lane id="J3_4_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="330.20,467.65 277.00,467.65"/>
        <lane id="J3_4_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="330.20,464.80 277.00,464.80"/>
        <lane id="J3_4_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="330.20,461.60 277.00,461.60"/>
    </edge>
    <edge id="J3_4_J2_4.L" from="J3_4_J2_4_bay" to="J2_4" priority="4" type="arterial">
        <lane id="J3_4_J2_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="263.00,470.85 236.60,470.85"/>
        <lane id="J3_4_J2_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,468.00 236.60,468.00"/>
        <lane id="J3_4_J2_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,464.80 236.60,464.80"/>
        <lane id="J3_4_J2_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="263.00,461.60 236.60,461.60"/>
    </edge>
    <edge id="J3_4_J3_3" from="J3_4" to="J3_4_J3_3_bay" priority="5" type="boulevard">
        <lane id="J3_4_J3_3_0" index="0" allow="pedestrian" speed="13.89" length="36.90" width="3.00" shape="338.90,443.90 338.90,407.00"/>
        <lane id="J3_4_J3_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="342.00,443.90 342.00,407.00"/>
        <lane id="J3_4_J3_3_2" index="2" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="345.20,443.90 345.20,407.00"/>
        <lane id="J3_4_J3_3_3" index="3" disallow="pedestrian" speed="13.89" length="36.90" width="3.20" shape="348.40,443.90 348.40,407.00"/>
    </edge>
    <edge id="J3_4_J3_3.L" from="J3_4_J3_3_bay" to="J3_3" priority="5" type="boulevard">
        <lane id="J3_4_J3_3.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="335.70,393.00 335.70,359.20"/>
        <lane id="J3_4_J3_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="338.80,393.00 338.80,359.20"/>
        <lane id="J3_4_J3_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="342.00,393.00 342.00,359.20"/>
        <lane id="J3_4_J3_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="345.20,393.00 345.20,359.20"/>
        <lane id="J3_4_J3_3.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="348.40,393.00 348.40,359.20"/>
    </edge>
    <edge id="J3_4_J3_5" from="J3_4" to="J3_4_J3_5_bay" priority="5" type="boulevard">
        <lane id="J3_4_J3_5_0" index="0" allow="pedestrian" speed="13.89" length="56.90" width="3.00" shape="361.10,476.10 361.10,533.00"/>
        <lane id="J3_4_J3_5_1" index="1" disallow="pedestrian" speed="13.89" length="56.90" width="3.20" shape="358.00,476.10 358.00,533.00"/>
        <lane id="J3_4_J3_5_2" index="2" disallow="pedestrian" speed="13.89" length="56.90" width="3.20" shape="354.80,476.10 354.80,533.00"/>
        <lane id="J3_4_J3_5_3" index="3" disallow="pedestrian" speed="13.89" length="56.90" width="3.20" shape="351.60,476.10 351.60,533.00"/>
    </edge>
    <edge id="J3_4_J3_5.L" from="J3_4_J3_5_bay" to="J3_5" priority="5" type="boulevard">
        <lane id="J3_4_J3_5.L_0" index="0" allow="pedestrian" speed="13.89" length="30.10" width="3.00" shape="364.30,547.00 364.30,577.10"/>
        <lane id="J3_4_J3_5.L_1" index="1" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="361.20,547.00 361.20,577.10"/>
        <lane id="J3_4_J3_5.L_2" index="2" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="358.00,547.00 358.00,577.10"/>
        <lane id="J3_4_J3_5.L_3" index="3" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="354.80,547.00 354.80,577.10"/>
        <lane id="J3_4_J3_5.L_4" index="4" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="351.60,547.00 351.60,577.10"/>
    </edge>
    <edge id="J3_4_J4_4" from="J3_4" to="J3_4_J4_4_bay" priority="4" type="arterial">
        <lane id="J3_4_J4_4_0" index="0" allow="pedestrian" speed="13.89" length="33.20" width="2.50" shape="369.80,452.35 403.00,452.35"/>
        <lane id="J3_4_J4_4_1" index="1" disallow="pedestrian" speed="13.89" length="33.20" width="3.20" shape="369.80,455.20 403.00,455.20"/>
        <lane id="J3_4_J4_4_2" index="2" disallow="pedestrian" speed="13.89" length="33.20" width="3.20" shape="369.80,458.40 403.00,458.40"/>
    </edge>
    <edge id="J3_4_J4_4.L" from="J3_4_J4_4_bay" to="J4_4" priority="4" type="arterial">
        <lane id="J3_4_J4_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="417.00,449.15 443.40,449.15"/>
        <lane id="J3_4_J4_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,452.00 443.40,452.00"/>
        <lane id="J3_4_J4_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,455.20 443.40,455.20"/>
        <lane id="J3_4_J4_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="417.00,458.40 443.40,458.40"/>
    </edge>
    <edge id="J3_5_EL_north_T" from="J3_5" to="EL_north_T" name="Ring" priority="4" type="arterial">
        <lane id="J3_5_EL_north_T_0" index="0" allow="pedestrian" speed="13.89" length="37.50" width="2.50" shape="333.40,597.65 295.90,597.65"/>
        <lane id="J3_5_EL_north_T_1" index="1" disallow="pedestrian" speed="13.89" length="37.50" width="3.20" shape="333.40,594.80 295.90,594.80"/>
        <lane id="J3_5_EL_north_T_2" index="2" disallow="pedestrian" speed="13.89" length="37.50" width="3.20" shape="333.40,591.60 295.90,591.60"/>
    </edge>
    <edge id="J3_5_J3_4" from="J3_5" to="J3_5_J3_4_bay" priority="5" type="boulevard">
        <lane id="J3_5_J3_4_0" index="0" allow="pedestrian" speed="13.89" length="60.10" width="3.00" shape="338.90,577.10 338.90,517.00"/>
        <lane id="J3_5_J3_4_1" index="1" disallow="pedestrian" speed="13.89" length="60.10" width="3.20" shape="342.00,577.10 342.00,517.00"/>
        <lane id="J3_5_J3_4_2" index="2" disallow="pedestrian" speed="13.89" length="60.10" width="3.20" shape="345.20,577.10 345.20,517.00"/>
        <lane id="J3_5_J3_4_3" index="3" disallow="pedestrian" speed="13.89" length="60.10" width="3.20" shape="348.40,577.10 348.40,517.00"/>
    </edge>
    <edge id="J3_5_J3_4.L" from="J3_5_J3_4_bay" to="J3_4" priority="5" type="boulevard">
        <lane id="J3_5_J3_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="335.70,503.00 335.70,476.10"/>
        <lane id="J3_5_J3_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="338.80,503.00 338.80,476.10"/>
        <lane id="J3_5_J3_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="342.00,503.00 342.00,476.10"/>
        <lane id="J3_5_J3_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="345.20,503.00 345.20,476.10"/>
        <lane id="J3_5_J3_4.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="348.40,503.00 348.40,476.10"/>
    </edge>
    <edge id="J3_5_J4_5" from="J3_5" to="J4_5" priority="4" type="arterial">
        <lane id="J3_5_J4_5_0" index="0" allow="pedestrian" speed="13.89" length="76.80" width="2.50" shape="369.80,582.35 446.60,582.35"/>
        <lane id="J3_5_J4_5_1" index="1" disallow="pedestrian" speed="13.89" length="76.80" width="3.20" shape="369.80,585.20 446.60,585.20"/>
        <lane id="J3_5_J4_5_2" index="2" disallow="pedestrian" speed="13.89" length="76.80" width="3.20" shape="369.80,588.40 446.60,588.40"/>
    </edge>
    <edge id="J4_0_J3_0" from="J4_0" to="J3_0" priority="4" type="arterial">
        <lane id="J4_0_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="76.80" width="2.50" shape="443.40,7.65 366.60,7.65"/>
        <lane id="J4_0_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="76.80" width="3.20" shape="443.40,4.80 366.60,4.80"/>
        <lane id="J4_0_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="76.80" width="3.20" shape="443.40,1.60 366.60,1.60"/>
    </edge>
    <edge id="J4_0_J4_1" from="J4_0" to="J4_0_J4_1_bay" priority="4" type="arterial">
        <lane id="J4_0_J4_1_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="467.65,13.40 467.65,73.00"/>
        <lane id="J4_0_J4_1_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="464.80,13.40 464.80,73.00"/>
        <lane id="J4_0_J4_1_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="461.60,13.40 461.60,73.00"/>
    </edge>
    <edge id="J4_0_J4_1.L" from="J4_0_J4_1_bay" to="J4_1" priority="4" type="arterial">
        <lane id="J4_0_J4_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="470.85,87.00 470.85,120.30"/>
        <lane id="J4_0_J4_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="468.00,87.00 468.00,120.30"/>
        <lane id="J4_0_J4_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="464.80,87.00 464.80,120.30"/>
        <lane id="J4_0_J4_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="461.60,87.00 461.60,120.30"/>
    </edge>
    <edge id="J4_0_J5_0" from="J4_0" to="J5_0" priority="4" type="arterial">
        <lane id="J4_0_J5_0_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="473.40,-7.65 560.30,-7.65"/>
        <lane id="J4_0_J5_0_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="473.40,-4.80 560.30,-4.80"/>
        <lane id="J4_0_J5_0_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="473.40,-1.60 560.30,-1.60"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J3_1" priority="2" type="side">
        <lane id="J4_1_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="73.60" width="2.00" shape="443.40,134.20 369.80,134.20"/>
        <lane id="J4_1_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="73.60" width="3.20" shape="443.40,131.60 369.80,131.60"/>
    </edge>
    <edge id="J4_1_J4_0" from="J4_1" to="J4_1_J4_0_bay" priority="4" type="arterial">
        <lane id="J4_1_J4_0_0" index="0" allow="pedestrian" speed="13.89" length="63.30" width="2.50" shape="452.35,120.30 452.35,57.00"/>
        <lane id="J4_1_J4_0_1" index="1" disallow="pedestrian" speed="13.89" length="63.30" width="3.20" shape="455.20,120.30 455.20,57.00"/>
        <lane id="J4_1_J4_0_2" index="2" disallow="pedestrian" speed="13.89" length="63.30" width="3.20" shape="458.40,120.30 458.40,57.00"/>
    </edge>
    <edge id="J4_1_J4_0.L" from="J4_1_J4_0_bay" to="J4_0" priority="4" type="arterial">
        <lane id="J4_1_J4_0.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="449.15,43.00 449.15,13.40"/>
        <lane id="J4_1_J4_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="452.00,43.00 452.00,13.40"/>
        <lane id="J4_1_J4_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="455.20,43.00 455.20,13.40"/>
        <lane id="J4_1_J4_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="458.40,43.00 458.40,13.40"/>
    </edge>
    <edge id="J4_1_J4_2" from="J4_1" to="J4_1_J4_2_bay" priority="4" type="arterial">
        <lane id="J4_1_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="467.65,139.70 467.65,183.00"/>
        <lane id="J4_1_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="464.80,139.70 464.80,183.00"/>
        <lane id="J4_1_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="461.60,139.70 461.60,183.00"/>
    </edge>
    <edge id="J4_1_J4_2.L" from="J4_1_J4_2_bay" to="J4_2" priority="4" type="arterial">
        <lane id="J4_1_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="470.85,197.00 470.85,223.40"/>
        <lane id="J4_1_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="468.00,197.00 468.00,223.40"/>
        <lane id="J4_1_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="464.80,197.00 464.80,223.40"/>
        <lane id="J4_1_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="461.60,197.00 461.60,223.40"/>
    </edge>
    <edge id="J4_1_J5_1" from="J4_1" to="J5_1" priority="2" type="side">
        <lane id="J4_1_J5_1_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="476.60,125.80 559.80,125.80"/>
        <lane id="J4_1_J5_1_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="476.60,128.40 559.80,128.40"/>
    </edge>
    <edge id="J4_2_J3_2" from="J4_2" to="J4_2_J3_2_bay" priority="4" type="arterial">
        <lane id="J4_2_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="443.40,247.65 407.00,247.65"/>
        <lane id="J4_2_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="443.40,244.80 407.00,244.80"/>
        <lane id="J4_2_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="443.40,241.60 407.00,241.60"/>
    </edge>
    <edge id="J4_2_J3_2.L" from="J4_2_J3_2_bay" to="J3_2" priority="4" type="arterial">
        <lane id="J4_2_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="393.00,250.85 369.80,250.85"/>
        <lane id="J4_2_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,248.00 369.80,248.00"/>
        <lane id="J4_2_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,244.80 369.80,244.80"/>
        <lane id="J4_2_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,241.60 369.80,241.60"/>
    </edge>
    <edge id="J4_2_J4_1" from="J4_2" to="J4_2_J4_1_bay" priority="4" type="arterial">
        <lane id="J4_2_J4_1_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="452.35,223.40 452.35,187.00"/>
        <lane id="J4_2_J4_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="455.20,223.40 455.20,187.00"/>
        <lane id="J4_2_J4_1_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="458.40,223.40 458.40,187.00"/>
    </edge>
    <edge id="J4_2_J4_1.L" from="J4_2_J4_1_bay" to="J4_1" priority="4" type="arterial">
        <lane id="J4_2_J4_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="449.15,173.00 449.15,139.70"/>
        <lane id="J4_2_J4_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="452.00,173.00 452.00,139.70"/>
        <lane id="J4_2_J4_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="455.20,173.00 455.20,139.70"/>
        <lane id="J4_2_J4_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="458.40,173.00 458.40,139.70"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_2_J4_3_bay" priority="4" type="arterial">
        <lane id="J4_2_J4_3_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="467.65,256.60 467.65,293.00"/>
        <lane id="J4_2_J4_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="464.80,256.60 464.80,293.00"/>
        <lane id="J4_2_J4_3_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="461.60,256.60 461.60,293.00"/>
    </edge>
    <edge id="J4_2_J4_3.L" from="J4_2_J4_3_bay" to="J4_3" priority="4" type="arterial">
        <lane id="J4_2_J4_3.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="470.85,307.00 470.85,340.30"/>
        <lane id="J4_2_J4_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="468.00,307.00 468.00,340.30"/>
        <lane id="J4_2_J4_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="464.80,307.00 464.80,340.30"/>
        <lane id="J4_2_J4_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="461.60,307.00 461.60,340.30"/>
    </edge>
    <edge id="J4_2_J5_2" from="J4_2" to="J4_2_J5_2_bay" priority="4" type="arterial">
        <lane id="J4_2_J5_2_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="476.60,232.35 513.00,232.35"/>
        <lane id="J4_2_J5_2_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="476.60,235.20 513.00,235.20"/>
        <lane id="J4_2_J5_2_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="476.60,238.40 513.00,238.40"/>
    </edge>
    <edge id="J4_2_J5_2.L" from="J4_2_J5_2_bay" to="J5_2" priority="4" type="arterial">
        <lane id="J4_2_J5_2.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="527.00,229.15 560.30,229.15"/>
        <lane id="J4_2_J5_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="527.00,232.00 560.30,232.00"/>
        <lane id="J4_2_J5_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="527.00,235.20 560.30,235.20"/>
        <lane id="J4_2_J5_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="527.00,238.40 560.30,238.40"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J3_3" priority="2" type="side">
        <lane id="J4_3_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="73.60" width="2.00" shape="443.40,354.20 369.80,354.20"/>
        <lane id="J4_3_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="73.60" width="3.20" shape="443.40,351.60 369.80,351.60"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_3_J4_2_bay" priority="4" type="arterial">
        <lane id="J4_3_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="452.35,340.30 452.35,297.00"/>
        <lane id="J4_3_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="455.20,340.30 455.20,297.00"/>
        <lane id="J4_3_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="458.40,340.30 458.40,297.00"/>
    </edge>
    <edge id="J4_3_J4_2.L" from="J4_3_J4_2_bay" to="J4_2" priority="4" type="arterial">
        <lane id="J4_3_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="449.15,283.00 449.15,256.60"/>
        <lane id="J4_3_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="452.00,283.00 452.00,256.60"/>
        <lane id="J4_3_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="455.20,283.00 455.20,256.60"/>
        <lane id="J4_3_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="458.40,283.00 458.40,256.60"/>
    </edge>
    <edge id="J4_3_J4_4" from="J4_3" to="J4_3_J4_4_bay" priority="4" type="arterial">
        <lane id="J4_3_J4_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="467.65,359.70 467.65,403.00"/>
        <lane id="J4_3_J4_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="464.80,359.70 464.80,403.00"/>
        <lane id="J4_3_J4_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="461.60,359.70 461.60,403.00"/>
    </edge>
    <edge id="J4_3_J4_4.L" from="J4_3_J4_4_bay" to="J4_4" priority="4" type="arterial">
        <lane id="J4_3_J4_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="470.85,417.00 470.85,443.40"/>
        <lane id="J4_3_J4_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="468.00,417.00 468.00,443.40"/>
        <lane id="J4_3_J4_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="464.80,417.00 464.80,443.40"/>
        <lane id="J4_3_J4_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="461.60,417.00 461.60,443.40"/>
    </edge>
    <edge id="J4_3_J5_3" from="J4_3" to="J5_3" priority="2" type="side">
        <lane id="J4_3_J5_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="476.60,345.80 559.80,345.80"/>
        <lane id="J4_3_J5_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="476.60,348.40 559.80,348.40"/>
    </edge>
    <edge id="J4_4_J3_4" from="J4_4" to="J4_4_J3_4_bay" priority="4" type="arterial">
        <lane id="J4_4_J3_4_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="443.40,467.65 407.00,467.65"/>
        <lane id="J4_4_J3_4_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="443.40,464.80 407.00,464.80"/>
        <lane id="J4_4_J3_4_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="443.40,461.60 407.00,461.60"/>
    </edge>
    <edge id="J4_4_J3_4.L" from="J4_4_J3_4_bay" to="J3_4" priority="4" type="arterial">
        <lane id="J4_4_J3_4.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="393.00,470.85 369.80,470.85"/>
        <lane id="J4_4_J3_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,468.00 369.80,468.00"/>
        <lane id="J4_4_J3_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,464.80 369.80,464.80"/>
        <lane id="J4_4_J3_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,461.60 369.80,461.60"/>
    </edge>
    <edge id="J4_4_J4_3" from="J4_4" to="J4_4_J4_3_bay" priority="4" type="arterial">
        <lane id="J4_4_J4_3_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="452.35,443.40 452.35,407.00"/>
        <lane id="J4_4_J4_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="455.20,443.40 455.20,407.00"/>
        <lane id="J4_4_J4_3_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="458.40,443.40 458.40,407.00"/>
    </edge>
    <edge id="J4_4_J4_3.L" from="J4_4_J4_3_bay" to="J4_3" priority="4" type="arterial">
        <lane id="J4_4_J4_3.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="449.15,393.00 449.15,359.70"/>
        <lane id="J4_4_J4_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="452.00,393.00 452.00,359.70"/>
        <lane id="J4_4_J4_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="455.20,393.00 455.20,359.70"/>
        <lane id="J4_4_J4_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="458.40,393.00 458.40,359.70"/>
    </edge>
    <edge id="J4_4_J4_5" from="J4_4" to="J4_4_J4_5_bay" priority="4" type="arterial">
        <lane id="J4_4_J4_5_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="2.50" shape="467.65,476.60 467.65,533.00"/>
        <lane id="J4_4_J4_5_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="464.80,476.60 464.80,533.00"/>
        <lane id="J4_4_J4_5_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="461.60,476.60 461.60,533.00"/>
    </edge>
    <edge id="J4_4_J4_5.L" from="J4_4_J4_5_bay" to="J4_5" priority="4" type="arterial">
        <lane id="J4_4_J4_5.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="470.85,547.00 470.85,576.60"/>
        <lane id="J4_4_J4_5.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="468.00,547.00 468.00,576.60"/>
        <lane id="J4_4_J4_5.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="464.80,547.00 464.80,576.60"/>
        <lane id="J4_4_J4_5.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="461.60,547.00 461.60,576.60"/>
    </edge>
    <edge id="J4_4_J5_4" from="J4_4" to="J4_4_J5_4_bay" priority="4" type="arterial">
        <lane id="J4_4_J5_4_0" index="0" allow="pedestrian" speed="13.89" length="36.40" width="2.50" shape="476.60,452.35 513.00,452.35"/>
        <lane id="J4_4_J5_4_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="476.60,455.20 513.00,455.20"/>
        <lane id="J4_4_J5_4_2" index="2" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="476.60,458.40 513.00,458.40"/>
    </edge>
    <edge id="J4_4_J5_4.L" from="J4_4_J5_4_bay" to="J5_4" priority="4" type="arterial">
        <lane id="J4_4_J5_4.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="527.00,449.15 560.30,449.15"/>
        <lane id="J4_4_J5_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="527.00,452.00 560.30,452.00"/>
        <lane id="J4_4_J5_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="527.00,455.20 560.30,455.20"/>
        <lane id="J4_4_J5_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="527.00,458.40 560.30,458.40"/>
    </edge>
    <edge id="J4_5_J3_5" from="J4_5" to="J4_5_J3_5_bay" priority="4" type="arterial">
        <lane id="J4_5_J3_5_0" index="0" allow="pedestrian" speed="13.89" length="39.60" width="2.50" shape="446.60,597.65 407.00,597.65"/>
        <lane id="J4_5_J3_5_1" index="1" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="446.60,594.80 407.00,594.80"/>
        <lane id="J4_5_J3_5_2" index="2" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="446.60,591.60 407.00,591.60"/>
    </edge>
    <edge id="J4_5_J3_5.L" from="J4_5_J3_5_bay" to="J3_5" priority="4" type="arterial">
        <lane id="J4_5_J3_5.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="393.00,600.85 369.80,600.85"/>
        <lane id="J4_5_J3_5.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,598.00 369.80,598.00"/>
        <lane id="J4_5_J3_5.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,594.80 369.80,594.80"/>
        <lane id="J4_5_J3_5.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="393.00,591.60 369.80,591.60"/>
    </edge>
    <edge id="J4_5_J4_4" from="J4_5" to="J4_5_J4_4_bay" priority="4" type="arterial">
        <lane id="J4_5_J4_4_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="452.35,576.60 452.35,517.00"/>
        <lane id="J4_5_J4_4_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="455.20,576.60 455.20,517.00"/>
        <lane id="J4_5_J4_4_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="458.40,576.60 458.40,517.00"/>
    </edge>
    <edge id="J4_5_J4_4.L" from="J4_5_J4_4_bay" to="J4_4" priority="4" type="arterial">
        <lane id="J4_5_J4_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="449.15,503.00 449.15,476.60"/>
        <lane id="J4_5_J4_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="452.00,503.00 452.00,476.60"/>
        <lane id="J4_5_J4_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="455.20,503.00 455.20,476.60"/>
        <lane id="J4_5_J4_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="458.40,503.00 458.40,476.60"/>
    </edge>
    <edge id="J4_5_J5_5" from="J4_5" to="J5_5" priority="4" type="arterial">
        <lane id="J4_5_J5_5_0" index="0" allow="pedestrian" speed="13.89" length="83.70" width="2.50" shape="476.60,582.35 560.30,582.35"/>
        <lane id="J4_5_J5_5_1" index="1" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="476.60,585.20 560.30,585.20"/>
        <lane id="J4_5_J5_5_2" index="2" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="476.60,588.40 560.30,588.40"/>
    </edge>
    <edge id="J5_0_J4_0" from="J5_0" to="J4_0" priority="4" type="arterial">
        <lane id="J5_0_J4_0_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="560.30,7.65 473.40,7.65"/>
        <lane id="J5_0_J4_0_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="560.30,4.80 473.40,4.80"/>
        <lane id="J5_0_J4_0_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="560.30,1.60 473.40,1.60"/>
    </edge>
    <edge id="J5_0_J5_1" from="J5_0" to="J5_1" priority="2" type="side">
        <lane id="J5_0_J5_1_0" index="0" allow="pedestrian" speed="8.33" length="106.40" width="2.00" shape="574.20,13.40 574.20,119.80"/>
        <lane id="J5_0_J5_1_1" index="1" disallow="pedestrian" speed="8.33" length="106.40" width="3.20" shape="571.60,13.40 571.60,119.80"/>
    </edge>
    <edge id="J5_0_J6_0" from="J5_0" to="J6_0" priority="4" type="arterial">
        <lane id="J5_0_J6_0_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="579.70,-7.65 671.10,-7.65"/>
        <lane id="J5_0_J6_0_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="579.70,-4.80 671.10,-4.80"/>
        <lane id="J5_0_J6_0_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="579.70,-1.60 671.10,-1.60"/>
    </edge>
    <edge id="J5_1_J4_1" from="J5_1" to="J4_1" priority="2" type="side">
        <lane id="J5_1_J4_1_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="559.80,134.20 476.60,134.20"/>
        <lane id="J5_1_J4_1_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="559.80,131.60 476.60,131.60"/>
    </edge>
    <edge id="J5_1_J5_0" from="J5_1" to="J5_0" priority="2" type="side">
        <lane id="J5_1_J5_0_0" index="0" allow="pedestrian" speed="8.33" length="106.40" width="2.00" shape="565.80,119.80 565.80,13.40"/>
        <lane id="J5_1_J5_0_1" index="1" disallow="pedestrian" speed="8.33" length="106.40" width="3.20" shape="568.40,119.80 568.40,13.40"/>
    </edge>
    <edge id="J5_1_J5_2" from="J5_1" to="J5_2" priority="2" type="side">
        <lane id="J5_1_J5_2_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="574.20,140.20 574.20,223.40"/>
        <lane id="J5_1_J5_2_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="571.60,140.20 571.60,223.40"/>
    </edge>
    <edge id="J5_1_J6_1" from="J5_1" to="J6_1" priority="2" type="side">
        <lane id="J5_1_J6_1_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="580.20,125.80 666.60,125.80"/>
        <lane id="J5_1_J6_1_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="580.20,128.40 666.60,128.40"/>
    </edge>
    <edge id="J5_2_J4_2" from="J5_2" to="J5_2_J4_2_bay" priority="4" type="arterial">
        <lane id="J5_2_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="560.30,247.65 517.00,247.65"/>
        <lane id="J5_2_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="560.30,244.80 517.00,244.80"/>
        <lane id="J5_2_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="560.30,241.60 517.00,241.60"/>
    </edge>
    <edge id="J5_2_J4_2.L" from="J5_2_J4_2_bay" to="J4_2" priority="4" type="arterial">
        <lane id="J5_2_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="503.00,250.85 476.60,250.85"/>
        <lane id="J5_2_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,248.00 476.60,248.00"/>
        <lane id="J5_2_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,244.80 476.60,244.80"/>
        <lane id="J5_2_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,241.60 476.60,241.60"/>
    </edge>
    <edge id="J5_2_J5_1" from="J5_2" to="J5_1" priority="2" type="side">
        <lane id="J5_2_J5_1_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="565.80,223.40 565.80,140.20"/>
        <lane id="J5_2_J5_1_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="568.40,223.40 568.40,140.20"/>
    </edge>
    <edge id="J5_2_J5_3" from="J5_2" to="J5_3" priority="2" type="side">
        <lane id="J5_2_J5_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="574.20,256.60 574.20,339.80"/>
        <lane id="J5_2_J5_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="571.60,256.60 571.60,339.80"/>
    </edge>
    <edge id="J5_2_J6_2" from="J5_2" to="J5_2_J6_2_bay" priority="4" type="arterial">
        <lane id="J5_2_J6_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="579.70,232.35 623.00,232.35"/>
        <lane id="J5_2_J6_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="579.70,235.20 623.00,235.20"/>
        <lane id="J5_2_J6_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="579.70,238.40 623.00,238.40"/>
    </edge>
    <edge id="J5_2_J6_2.L" from="J5_2_J6_2_bay" to="J6_2" priority="4" type="arterial">
        <lane id="J5_2_J6_2.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="637.00,229.15 666.60,229.15"/>
        <lane id="J5_2_J6_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="637.00,232.00 666.60,232.00"/>
        <lane id="J5_2_J6_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="637.00,235.20 666.60,235.20"/>
        <lane id="J5_2_J6_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="637.00,238.40 666.60,238.40"/>
    </edge>
    <edge id="J5_3_J4_3" from="J5_3" to="J4_3" priority="2" type="side">
        <lane id="J5_3_J4_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="559.80,354.20 476.60,354.20"/>
        <lane id="J5_3_J4_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="559.80,351.60 476.60,351.60"/>
    </edge>
    <edge id="J5_3_J5_2" from="J5_3" to="J5_2" priority="2" type="side">
        <lane id="J5_3_J5_2_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="565.80,339.80 565.80,256.60"/>
        <lane id="J5_3_J5_2_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="568.40,339.80 568.40,256.60"/>
    </edge>
    <edge id="J5_3_J5_4" from="J5_3" to="J5_4" priority="2" type="side">
        <lane id="J5_3_J5_4_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="574.20,360.20 574.20,443.40"/>
        <lane id="J5_3_J5_4_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="571.60,360.20 571.60,443.40"/>
    </edge>
    <edge id="J5_3_J6_3" from="J5_3" to="J6_3" priority="2" type="side">
        <lane id="J5_3_J6_3_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="580.20,345.80 666.60,345.80"/>
        <lane id="J5_3_J6_3_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="580.20,348.40 666.60,348.40"/>
    </edge>
    <edge id="J5_4_J4_4" from="J5_4" to="J5_4_J4_4_bay" priority="4" type="arterial">
        <lane id="J5_4_J4_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="560.30,467.65 517.00,467.65"/>
        <lane id="J5_4_J4_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="560.30,464.80 517.00,464.80"/>
        <lane id="J5_4_J4_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="560.30,461.60 517.00,461.60"/>
    </edge>
    <edge id="J5_4_J4_4.L" from="J5_4_J4_4_bay" to="J4_4" priority="4" type="arterial">
        <lane id="J5_4_J4_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="503.00,470.85 476.60,470.85"/>
        <lane id="J5_4_J4_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,468.00 476.60,468.00"/>
        <lane id="J5_4_J4_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,464.80 476.60,464.80"/>
        <lane id="J5_4_J4_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,461.60 476.60,461.60"/>
    </edge>
    <edge id="J5_4_J5_3" from="J5_4" to="J5_3" priority="2" type="side">
        <lane id="J5_4_J5_3_0" index="0" allow="pedestrian" speed="8.33" length="83.20" width="2.00" shape="565.80,443.40 565.80,360.20"/>
        <lane id="J5_4_J5_3_1" index="1" disallow="pedestrian" speed="8.33" length="83.20" width="3.20" shape="568.40,443.40 568.40,360.20"/>
    </edge>
    <edge id="J5_4_J5_5" from="J5_4" to="J5_5" priority="2" type="side">
        <lane id="J5_4_J5_5_0" index="0" allow="pedestrian" speed="8.33" length="100.00" width="2.00" shape="574.20,476.60 574.20,576.60"/>
        <lane id="J5_4_J5_5_1" index="1" disallow="pedestrian" speed="8.33" length="100.00" width="3.20" shape="571.60,476.60 571.60,576.60"/>
    </edge>
    <edge id="J5_4_J6_4" from="J5_4" to="J5_4_J6_4_bay" priority="4" type="arterial">
        <lane id="J5_4_J6_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="579.70,452.35 623.00,452.35"/>
        <lane id="J5_4_J6_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="579.70,455.20 623.00,455.20"/>
        <lane id="J5_4_J6_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="579.70,458.40 623.00,458.40"/>
    </edge>
    <edge id="J5_4_J6_4.L" from="J5_4_J6_4_bay" to="J6_4" priority="4" type="arterial">
        <lane id="J5_4_J6_4.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="637.00,449.15 666.60,449.15"/>
        <lane id="J5_4_J6_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="637.00,452.00 666.60,452.00"/>
        <lane id="J5_4_J6_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="637.00,455.20 666.60,455.20"/>
        <lane id="J5_4_J6_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="637.00,458.40 666.60,458.40"/>
    </edge>
    <edge id="J5_5_J4_5" from="J5_5" to="J5_5_J4_5_bay" priority="4" type="arterial">
        <lane id="J5_5_J4_5_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="560.30,597.65 517.00,597.65"/>
        <lane id="J5_5_J4_5_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="560.30,594.80 517.00,594.80"/>
        <lane id="J5_5_J4_5_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="560.30,591.60 517.00,591.60"/>
    </edge>
    <edge id="J5_5_J4_5.L" from="J5_5_J4_5_bay" to="J4_5" priority="4" type="arterial">
        <lane id="J5_5_J4_5.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="503.00,600.85 476.60,600.85"/>
        <lane id="J5_5_J4_5.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,598.00 476.60,598.00"/>
        <lane id="J5_5_J4_5.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,594.80 476.60,594.80"/>
        <lane id="J5_5_J4_5.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="503.00,591.60 476.60,591.60"/>
    </edge>
    <edge id="J5_5_J5_4" from="J5_5" to="J5_4" priority="2" type="side">
        <lane id="J5_5_J5_4_0" index="0" allow="pedestrian" speed="8.33" length="100.00" width="2.00" shape="565.80,576.60 565.80,476.60"/>
        <lane id="J5_5_J5_4_1" index="1" disallow="pedestrian" speed="8.33" length="100.00" width="3.20" shape="568.40,576.60 568.40,476.60"/>
    </edge>
    <edge id="J5_5_J6_5" from="J5_5" to="J6_5" priority="4" type="arterial">
        <lane id="J5_5_J6_5_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="579.70,582.35 671.10,582.35"/>
        <lane id="J5_5_J6_5_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="579.70,585.20 671.10,585.20"/>
        <lane id="J5_5_J6_5_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="579.70,588.40 671.10,588.40"/>
    </edge>
    <edge id="J6_0_J5_0" from="J6_0" to="J5_0" priority="4" type="arterial">
        <lane id="J6_0_J5_0_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="671.10,7.65 579.70,7.65"/>
        <lane id="J6_0_J5_0_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="671.10,4.80 579.70,4.80"/>
        <lane id="J6_0_J5_0_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="671.10,1.60 579.70,1.60"/>
    </edge>
    <edge id="J6_0_J6_1" from="J6_0" to="J6_1" priority="4" type="arterial">
        <lane id="J6_0_J6_1_0" index="0" allow="pedestrian" speed="13.89" length="111.40" width="2.50" shape="687.65,8.90 687.65,120.30"/>
        <lane id="J6_0_J6_1_1" index="1" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="684.80,8.90 684.80,120.30"/>
        <lane id="J6_0_J6_1_2" index="2" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="681.60,8.90 681.60,120.30"/>
    </edge>
    <edge id="J6_1_J5_1" from="J6_1" to="J5_1" priority="2" type="side">
        <lane id="J6_1_J5_1_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="666.60,134.20 580.20,134.20"/>
        <lane id="J6_1_J5_1_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="666.60,131.60 580.20,131.60"/>
    </edge>
    <edge id="J6_1_J6_0" from="J6_1" to="J6_0" priority="4" type="arterial">
        <lane id="J6_1_J6_0_0" index="0" allow="pedestrian" speed="13.89" length="111.40" width="2.50" shape="672.35,120.30 672.35,8.90"/>
        <lane id="J6_1_J6_0_1" index="1" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="675.20,120.30 675.20,8.90"/>
        <lane id="J6_1_J6_0_2" index="2" disallow="pedestrian" speed="13.89" length="111.40" width="3.20" shape="678.40,120.30 678.40,8.90"/>
    </edge>
    <edge id="J6_1_J6_2" from="J6_1" to="J6_1_J6_2_bay" priority="4" type="arterial">
        <lane id="J6_1_J6_2_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="687.65,139.70 687.65,183.00"/>
        <lane id="J6_1_J6_2_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="684.80,139.70 684.80,183.00"/>
        <lane id="J6_1_J6_2_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="681.60,139.70 681.60,183.00"/>
    </edge>
    <edge id="J6_1_J6_2.L" from="J6_1_J6_2_bay" to="J6_2" priority="4" type="arterial">
        <lane id="J6_1_J6_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="690.85,197.00 690.85,223.40"/>
        <lane id="J6_1_J6_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="688.00,197.00 688.00,223.40"/>
        <lane id="J6_1_J6_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="684.80,197.00 684.80,223.40"/>
        <lane id="J6_1_J6_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="681.60,197.00 681.60,223.40"/>
    </edge>
    <edge id="J6_2_J5_2" from="J6_2" to="J6_2_J5_2_bay" priority="4" type="arterial">
        <lane id="J6_2_J5_2_0" index="0" allow="pedestrian" speed="13.89" length="39.60" width="2.50" shape="666.60,247.65 627.00,247.65"/>
        <lane id="J6_2_J5_2_1" index="1" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="666.60,244.80 627.00,244.80"/>
        <lane id="J6_2_J5_2_2" index="2" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="666.60,241.60 627.00,241.60"/>
    </edge>
    <edge id="J6_2_J5_2.L" from="J6_2_J5_2_bay" to="J5_2" priority="4" type="arterial">
        <lane id="J6_2_J5_2.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="613.00,250.85 579.70,250.85"/>
        <lane id="J6_2_J5_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="613.00,248.00 579.70,248.00"/>
        <lane id="J6_2_J5_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="613.00,244.80 579.70,244.80"/>
        <lane id="J6_2_J5_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="613.00,241.60 579.70,241.60"/>
    </edge>
    <edge id="J6_2_J6_1" from="J6_2" to="J6_1" priority="4" type="arterial">
        <lane id="J6_2_J6_1_0" index="0" allow="pedestrian" speed="13.89" length="83.70" width="2.50" shape="672.35,223.40 672.35,139.70"/>
        <lane id="J6_2_J6_1_1" index="1" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="675.20,223.40 675.20,139.70"/>
        <lane id="J6_2_J6_1_2" index="2" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="678.40,223.40 678.40,139.70"/>
    </edge>
    <edge id="J6_2_J6_3" from="J6_2" to="J6_3" priority="4" type="arterial">
        <lane id="J6_2_J6_3_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="687.65,253.40 687.65,340.30"/>
        <lane id="J6_2_J6_3_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="684.80,253.40 684.80,340.30"/>
        <lane id="J6_2_J6_3_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="681.60,253.40 681.60,340.30"/>
    </edge>
    <edge id="J6_3_J5_3" from="J6_3" to="J5_3" priority="2" type="side">
        <lane id="J6_3_J5_3_0" index="0" allow="pedestrian" speed="8.33" length="86.40" width="2.00" shape="666.60,354.20 580.20,354.20"/>
        <lane id="J6_3_J5_3_1" index="1" disallow="pedestrian" speed="8.33" length="86.40" width="3.20" shape="666.60,351.60 580.20,351.60"/>
    </edge>
    <edge id="J6_3_J6_2" from="J6_3" to="J6_2" priority="4" type="arterial">
        <lane id="J6_3_J6_2_0" index="0" allow="pedestrian" speed="13.89" length="86.90" width="2.50" shape="672.35,340.30 672.35,253.40"/>
        <lane id="J6_3_J6_2_1" index="1" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="675.20,340.30 675.20,253.40"/>
        <lane id="J6_3_J6_2_2" index="2" disallow="pedestrian" speed="13.89" length="86.90" width="3.20" shape="678.40,340.30 678.40,253.40"/>
    </edge>
    <edge id="J6_3_J6_4" from="J6_3" to="J6_3_J6_4_bay" priority="4" type="arterial">
        <lane id="J6_3_J6_4_0" index="0" allow="pedestrian" speed="13.89" length="43.30" width="2.50" shape="687.65,359.70 687.65,403.00"/>
        <lane id="J6_3_J6_4_1" index="1" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="684.80,359.70 684.80,403.00"/>
        <lane id="J6_3_J6_4_2" index="2" disallow="pedestrian" speed="13.89" length="43.30" width="3.20" shape="681.60,359.70 681.60,403.00"/>
    </edge>
    <edge id="J6_3_J6_4.L" from="J6_3_J6_4_bay" to="J6_4" priority="4" type="arterial">
        <lane id="J6_3_J6_4.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="690.85,417.00 690.85,443.40"/>
        <lane id="J6_3_J6_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="688.00,417.00 688.00,443.40"/>
        <lane id="J6_3_J6_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="684.80,417.00 684.80,443.40"/>
        <lane id="J6_3_J6_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="681.60,417.00 681.60,443.40"/>
    </edge>
    <edge id="J6_4_J5_4" from="J6_4" to="J6_4_J5_4_bay" priority="4" type="arterial">
        <lane id="J6_4_J5_4_0" index="0" allow="pedestrian" speed="13.89" length="39.60" width="2.50" shape="666.60,467.65 627.00,467.65"/>
        <lane id="J6_4_J5_4_1" index="1" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="666.60,464.80 627.00,464.80"/>
        <lane id="J6_4_J5_4_2" index="2" disallow="pedestrian" speed="13.89" length="39.60" width="3.20" shape="666.60,461.60 627.00,461.60"/>
    </edge>
    <edge id="J6_4_J5_4.L" from="J6_4_J5_4_bay" to="J5_4" priority="4" type="arterial">
        <lane id="J6_4_J5_4.L_0" index="0" allow="pedestrian" speed="13.89" length="33.30" width="2.50" shape="613.00,470.85 579.70,470.85"/>
        <lane id="J6_4_J5_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="613.00,468.00 579.70,468.00"/>
        <lane id="J6_4_J5_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="613.00,464.80 579.70,464.80"/>
        <lane id="J6_4_J5_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.30" width="3.20" shape="613.00,461.60 579.70,461.60"/>
    </edge>
    <edge id="J6_4_J6_3" from="J6_4" to="J6_3" priority="4" type="arterial">
        <lane id="J6_4_J6_3_0" index="0" allow="pedestrian" speed="13.89" length="83.70" width="2.50" shape="672.35,443.40 672.35,359.70"/>
        <lane id="J6_4_J6_3_1" index="1" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="675.20,443.40 675.20,359.70"/>
        <lane id="J6_4_J6_3_2" index="2" disallow="pedestrian" speed="13.89" length="83.70" width="3.20" shape="678.40,443.40 678.40,359.70"/>
    </edge>
    <edge id="J6_4_J6_5" from="J6_4" to="J6_5" priority="4" type="arterial">
        <lane id="J6_4_J6_5_0" index="0" allow="pedestrian" speed="13.89" length="107.70" width="2.50" shape="687.65,473.40 687.65,581.10"/>
        <lane id="J6_4_J6_5_1" index="1" disallow="pedestrian" speed="13.89" length="107.70" width="3.20" shape="684.80,473.40 684.80,581.10"/>
        <lane id="J6_4_J6_5_2" index="2" disallow="pedestrian" speed="13.89" length="107.70" width="3.20" shape="681.60,473.40 681.60,581.10"/>
    </edge>
    <edge id="J6_5_J5_5" from="J6_5" to="J5_5" priority="4" type="arterial">
        <lane id="J6_5_J5_5_0" index="0" allow="pedestrian" speed="13.89" length="91.40" width="2.50" shape="671.10,597.65 579.70,597.65"/>
        <lane id="J6_5_J5_5_1" index="1" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="671.10,594.80 579.70,594.80"/>
        <lane id="J6_5_J5_5_2" index="2" disallow="pedestrian" speed="13.89" length="91.40" width="3.20" shape="671.10,591.60 579.70,591.60"/>
    </edge>
    <edge id="J6_5_J6_4" from="J6_5" to="J6_4" priority="4" type="arterial">
        <lane id="J6_5_J6_4_0" index="0" allow="pedestrian" speed="13.89" length="107.70" width="2.50" shape="672.35,581.10 672.35,473.40"/>
        <lane id="J6_5_J6_4_1" index="1" disallow="pedestrian" speed="13.89" length="107.70" width="3.20" shape="675.20,581.10 675.20,473.40"/>
        <lane id="J6_5_J6_4_2" index="2" disallow="pedestrian" speed="13.89" length="107.70" width="3.20" shape="678.40,581.10 678.40,473.40"/>
    </edge>

    <tlLogic id="J0_2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="GGgrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J0_4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="GGgrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J1_2" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J1_4" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_0" type="static" programID="0" offset="0">
        <phase duration="25" state="rrgGGGGgGrr"/>
        <phase duration="5"  state="rrgGGGGgrrr"/>
        <phase duration="3"  state="rryyyGGgrrr"/>
        <phase duration="8"  state="rrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="ggrrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_1" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryyygrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_3" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryyygrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_4" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_5" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="GGgrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_0" type="static" programID="0" offset="0">
        <phase duration="25" state="rrgGGGGggGrr"/>
        <phase duration="5"  state="rrgGGGGggrrr"/>
        <phase duration="3"  state="rryyyGGggrrr"/>
        <phase duration="8"  state="rrrrrGGGGrrr"/>
        <phase duration="3"  state="rrrrryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="26" state="ggrrrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_1" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGGgrrrgGGGgrrrrGrG"/>
        <phase duration="5"  state="gGGGgrrrgGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyygrrryyyygrrrrrrr"/>
        <phase duration="8"  state="rrrrGrrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrrgGgrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrryyyrrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGGgrrrrrgGGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGGgrrrrrgGGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrrryyyygrrrrrrrrr"/>
        <phase duration="8"  state="rrrrGrrrrrrrrrGrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrrryrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrrgGGggrrrrrgGGggGrGr"/>
        <phase duration="5"  state="rrrrrgGGggrrrrrgGGggrrrr"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyyggrrrr"/>
        <phase duration="8"  state="rrrrrrrrGGrrrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_3" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGGgrrrgGGGgrrrrGrG"/>
        <phase duration="5"  state="gGGGgrrrgGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyygrrryyyygrrrrrrr"/>
        <phase duration="8"  state="rrrrGrrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrrgGgrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrryyyrrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_4" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGGgrrrrrgGGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGGgrrrrrgGGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrrryyyygrrrrrrrrr"/>
        <phase duration="8"  state="rrrrGrrrrrrrrrGrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrrryrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrrgGGggrrrrrgGGggGrGr"/>
        <phase duration="5"  state="rrrrrgGGggrrrrrgGGggrrrr"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyyggrrrr"/>
        <phase duration="8"  state="rrrrrrrrGGrrrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_5" type="static" programID="0" offset="0">
        <phase duration="25" state="GGggrrgGGrGr"/>
        <phase duration="5"  state="GGggrrgGGrrr"/>
        <phase duration="3"  state="GGggrryyyrrr"/>
        <phase duration="8"  state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrggrrrGrG"/>
        <phase duration="5"  state="rrrrggrrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_0" type="static" programID="0" offset="0">
        <phase duration="25" state="rrgGGGGgGrr"/>
        <phase duration="5"  state="rrgGGGGgrrr"/>
        <phase duration="3"  state="rryyyGGgrrr"/>
        <phase duration="8"  state="rrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="ggrrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_1" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryyygrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_3" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryyygrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_4" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_5" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="GGgrryyyrrr"/>
        <phase duration="8"  state="GGGrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J5_2" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J5_3" type="static" programID="0" offset="0">
        <phase duration="31" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J5_4" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J6_2" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGGGgrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrr"/>
        <phase duration="3"  state="yyyGGgrrrrr"/>
        <phase duration="8"  state="rrrGGGrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="rrrrrrggGGr"/>
        <phase duration="5"  state="rrrrrrggrrr"/>
        <phase duration="3"  state="rrrrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J6_4" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGGGgrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrr"/>
        <phase duration="3"  state="yyyGGgrrrrr"/>
        <phase duration="8"  state="rrrGGGrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
        <phase duration="26" state="rrrrrrggGGr"/>
        <phase duration="5"  state="rrrrrrggrrr"/>
        <phase duration="3"  state="rrrrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrr"/>
    </tlLogic>

    <junction id="EL_north_T" type="priority_stop" x="285.00" y="590.00" incLanes="J3_5_EL_north_T_0 J3_5_EL_north_T_1 J3_5_EL_north_T_2 EL_north_top_EL_north_T_0 EL_north_top_EL_north_T_1 J2_5_EL_north_T_0 J2_5_EL_north_T_1 J2_5_EL_north_T_2 :EL_north_T_w1_0 :EL_north_T_w2_0 :EL_north_T_w0_0" intLanes=":EL_north_T_0_0 :EL_north_T_0_1 :EL_north_T_8_0 :EL_north_T_3_0 :EL_north_T_4_0 :EL_north_T_9_0 :EL_north_T_6_0 :EL_north_T_6_1 :EL_north_T_c0_0 :EL_north_T_c1_0 :EL_north_T_c2_0" shape="295.90,598.90 295.90,581.10 293.40,580.60 292.53,579.98 291.90,579.10 291.53,577.98 291.40,576.60 278.60,576.60 278.10,579.10 277.47,579.98 276.60,580.60 275.47,580.98 274.10,581.10 274.10,598.90" radius="4.50">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="EL_north_T_J2_5_bay" type="priority" x="270.00" y="590.00" incLanes="EL_north_T_J2_5_0 EL_north_T_J2_5_1 EL_north_T_J2_5_2" intLanes=":EL_north_T_J2_5_bay_0_0 :EL_north_T_J2_5_bay_0_1 :EL_north_T_J2_5_bay_0_2" shape="277.00,598.90 277.00,590.00 263.00,590.00 263.00,602.10 266.03,601.86 268.23,601.27 271.77,599.73 273.97,599.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="EL_north_top" type="priority" x="285.00" y="480.00" z="7.00" incLanes="EL_north_T_EL_north_top_0 EL_north_T_EL_north_top_1 EL_south_top_EL_north_top_0 EL_south_top_EL_north_top_1" intLanes=":EL_north_top_0_0 :EL_north_top_0_1 :EL_north_top_2_0 :EL_north_top_2_1" shape="278.60,480.00,7.00 291.40,480.00,7.00 278.60,480.00,7.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="EL_south_T" type="priority_stop" x="285.00" y="0.00" incLanes="EL_south_top_EL_south_T_0 EL_south_top_EL_south_T_1 J3_0_EL_south_T_0 J3_0_EL_south_T_1 J3_0_EL_south_T_2 J2_0_EL_south_T_0 J2_0_EL_south_T_1 J2_0_EL_south_T_2 :EL_south_T_w0_0 :EL_south_T_w1_0 :EL_south_T_w2_0" intLanes=":EL_south_T_0_0 :EL_south_T_1_0 :EL_south_T_8_0 :EL_south_T_3_0 :EL_south_T_3_1 :EL_south_T_5_0 :EL_south_T_5_1 :EL_south_T_9_0 :EL_south_T_c0_0 :EL_south_T_c1_0 :EL_south_T_c2_0" shape="278.60,13.40 291.40,13.40 291.90,10.90 292.53,10.03 293.40,9.40 294.53,9.03 295.90,8.90 295.90,-8.90 274.10,-8.90 274.10,8.90 276.60,9.40 277.47,10.03 278.10,10.90 278.47,12.02" radius="4.50">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011000" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="EL_south_T_J3_0_bay" type="priority" x="300.00" y="0.00" incLanes="EL_south_T_J3_0_0 EL_south_T_J3_0_1 EL_south_T_J3_0_2" intLanes=":EL_south_T_J3_0_bay_0_0 :EL_south_T_J3_0_bay_0_1 :EL_south_T_J3_0_bay_0_2" shape="307.00,0.00 307.00,-12.10 303.97,-11.86 301.77,-11.27 298.23,-9.73 296.03,-9.14 293.00,-8.90 293.00,0.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="EL_south_top" type="priority" x="285.00" y="110.00" z="7.00" incLanes="EL_north_top_EL_south_top_0 EL_north_top_EL_south_top_1 EL_south_T_EL_south_top_0 EL_south_T_EL_south_top_1" intLanes=":EL_south_top_0_0 :EL_south_top_0_1 :EL_south_top_2_0 :EL_south_top_2_1" shape="278.60,110.00,7.00 291.40,110.00,7.00 278.60,110.00,7.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J0_0" type="priority" x="0.00" y="0.00" incLanes="J0_1_J0_0_0 J0_1_J0_0_1 J0_1_J0_0_2 J1_0_J0_0_0 J1_0_J0_0_1 J1_0_J0_0_2 :J0_0_w1_0" intLanes=":J0_0_0_0 :J0_0_0_1 :J0_0_4_0 :J0_0_4_1 :J0_0_c0_0" shape="-8.90,8.90 8.90,8.90 8.90,-8.90 3.46,-8.41 -0.99,-6.92 -4.45,-4.45 -6.92,-0.99 -8.41,3.46" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="J0_1" type="priority_stop" x="0.00" y="130.00" incLanes="J0_2_J0_1_0 J0_2_J0_1_1 J0_2_J0_1_2 J1_1_J0_1_0 J1_1_J0_1_1 J0_0_J0_1_0 J0_0_J0_1_1 J0_0_J0_1_2 :J0_1_w1_0 :J0_1_w2_0 :J0_1_w0_0" intLanes=":J0_1_0_0 :J0_1_0_1 :J0_1_8_0 :J0_1_3_0 :J0_1_4_0 :J0_1_9_0 :J0_1_6_0 :J0_1_6_1 :J0_1_c0_0 :J0_1_c1_0 :J0_1_c2_0" shape="-8.90,139.70 8.90,139.70 9.40,137.20 10.02,136.32 10.90,135.70 12.02,135.32 13.40,135.20 13.40,124.80 10.90,124.30 10.03,123.67 9.40,122.80 9.03,121.68 8.90,120.30 -8.90,120.30" radius="4.50">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J0_2" type="traffic_light" x="0.00" y="240.00" incLanes="J0_3_J0_2.L_0 J0_3_J0_2.L_1 J0_3_J0_2.L_2 J0_3_J0_2.L_3 J1_2_J0_2.L_0 J1_2_J0_2.L_1 J1_2_J0_2.L_2 J1_2_J0_2.L_3 J0_1_J0_2_0 J0_1_J0_2_1 J0_1_J0_2_2 :J0_2_w1_0 :J0_2_w2_0 :J0_2_w0_0" intLanes=":J0_2_0_0 :J0_2_0_1 :J0_2_8_0 :J0_2_9_0 :J0_2_10_0 :J0_2_11_0 :J0_2_6_0 :J0_2_6_1 :J0_2_c0_0 :J0_2_c1_0 :J0_2_c2_0" shape="-12.10,256.60 8.90,256.60 9.40,254.10 10.02,253.22 10.90,252.60 12.02,252.22 13.40,252.10 13.40,231.10 10.90,230.60 10.03,229.97 9.40,229.10 9.03,227.98 8.90,226.60 -8.90,226.60 -9.14,233.01 -9.73,237.73 -11.27,245.47 -11.86,250.19" radius="4.50">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111010000" foes="01111010000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J0_2_J1_2_bay" type="priority" x="60.00" y="240.00" incLanes="J0_2_J1_2_0 J0_2_J1_2_1 J0_2_J1_2_2" intLanes=":J0_2_J1_2_bay_0_0 :J0_2_J1_2_bay_0_1 :J0_2_J1_2_bay_0_2" shape="67.00,240.00 67.00,227.90 63.97,228.14 61.77,228.73 58.23,230.27 56.03,230.86 53.00,231.10 53.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J0_3" type="priority_stop" x="0.00" y="350.00" incLanes="J0_4_J0_3_0 J0_4_J0_3_1 J0_4_J0_3_2 J1_3_J0_3_0 J1_3_J0_3_1 J0_2_J0_3_0 J0_2_J0_3_1 J0_2_J0_3_2 :J0_3_w1_0 :J0_3_w2_0 :J0_3_w0_0" intLanes=":J0_3_0_0 :J0_3_0_1 :J0_3_8_0 :J0_3_3_0 :J0_3_4_0 :J0_3_9_0 :J0_3_6_0 :J0_3_6_1 :J0_3_c0_0 :J0_3_c1_0 :J0_3_c2_0" shape="-8.90,359.70 8.90,359.70 9.40,357.20 10.02,356.32 10.90,355.70 12.02,355.32 13.40,355.20 13.40,344.80 10.90,344.30 10.03,343.68 9.40,342.80 9.03,341.68 8.90,340.30 -8.90,340.30" radius="4.50">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J0_3_J0_2_bay" type="priority" x="0.00" y="290.00" incLanes="J0_3_J0_2_0 J0_3_J0_2_1 J0_3_J0_2_2" intLanes=":J0_3_J0_2_bay_0_0 :J0_3_J0_2_bay_0_1 :J0_3_J0_2_bay_0_2" shape="-8.90,297.00 0.00,297.00 0.00,283.00 -12.10,283.00 -11.86,286.03 -11.27,288.23 -9.73,291.77 -9.14,293.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J0_4" type="traffic_light" x="0.00" y="460.00" incLanes="J0_5_J0_4.L_0 J0_5_J0_4.L_1 J0_5_J0_4.L_2 J0_5_J0_4.L_3 J1_4_J0_4.L_0 J1_4_J0_4.L_1 J1_4_J0_4.L_2 J1_4_J0_4.L_3 J0_3_J0_4_0 J0_3_J0_4_1 J0_3_J0_4_2 :J0_4_w1_0 :J0_4_w2_0 :J0_4_w0_0" intLanes=":J0_4_0_0 :J0_4_0_1 :J0_4_8_0 :J0_4_9_0 :J0_4_10_0 :J0_4_11_0 :J0_4_6_0 :J0_4_6_1 :J0_4_c0_0 :J0_4_c1_0 :J0_4_c2_0" shape="-12.10,476.60 8.90,476.60 9.40,474.10 10.02,473.23 10.90,472.60 12.02,472.23 13.40,472.10 13.40,451.10 10.90,450.60 10.03,449.98 9.40,449.10 9.03,447.98 8.90,446.60 -8.90,446.60 -9.14,453.01 -9.73,457.73 -11.27,465.47 -11.86,470.19" radius="4.50">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111010000" foes="01111010000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J0_4_J1_4_bay" type="priority" x="60.00" y="460.00" incLanes="J0_4_J1_4_0 J0_4_J1_4_1 J0_4_J1_4_2" intLanes=":J0_4_J1_4_bay_0_0 :J0_4_J1_4_bay_0_1 :J0_4_J1_4_bay_0_2" shape="67.00,460.00 67.00,447.90 63.97,448.14 61.77,448.73 58.23,450.27 56.03,450.86 53.00,451.10 53.00,460.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J0_5" type="priority" x="0.00" y="590.00" incLanes="J1_5_J0_5_0 J1_5_J0_5_1 J1_5_J0_5_2 J0_4_J0_5_0 J0_4_J0_5_1 J0_4_J0_5_2 :J0_5_w1_0" intLanes=":J0_5_0_0 :J0_5_0_1 :J0_5_4_0 :J0_5_4_1 :J0_5_c0_0" shape="8.90,598.90 8.90,581.10 -8.90,581.10 -8.41,586.54 -6.92,590.99 -4.45,594.45 -0.99,596.92 3.46,598.41" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="J0_5_J0_4_bay" type="priority" x="0.00" y="510.00" incLanes="J0_5_J0_4_0 J0_5_J0_4_1 J0_5_J0_4_2" intLanes=":J0_5_J0_4_bay_0_0 :J0_5_J0_4_bay_0_1 :J0_5_J0_4_bay_0_2" shape="-8.90,517.00 0.00,517.00 0.00,503.00 -12.10,503.00 -11.86,506.03 -11.27,508.23 -9.73,511.77 -9.14,513.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_0" type="priority_stop" x="110.00" y="0.00" incLanes="J1_1_J1_0_0 J1_1_J1_0_1 J2_0_J1_0_0 J2_0_J1_0_1 J2_0_J1_0_2 J0_0_J1_0_0 J0_0_J1_0_1 J0_0_J1_0_2 :J1_0_w1_0 :J1_0_w2_0 :J1_0_w0_0" intLanes=":J1_0_0_0 :J1_0_1_0 :J1_0_8_0 :J1_0_3_0 :J1_0_3_1 :J1_0_5_0 :J1_0_5_1 :J1_0_9_0 :J1_0_c0_0 :J1_0_c1_0 :J1_0_c2_0" shape="104.80,13.40 115.20,13.40 115.70,10.90 116.33,10.03 117.20,9.40 118.32,9.03 119.70,8.90 119.70,-8.90 100.30,-8.90 100.30,8.90 102.80,9.40 103.67,10.02 104.30,10.90 104.67,12.02" radius="4.50">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011100" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="J1_0_J2_0_bay" type="priority" x="170.00" y="0.00" incLanes="J1_0_J2_0_0 J1_0_J2_0_1 J1_0_J2_0_2" intLanes=":J1_0_J2_0_bay_0_0 :J1_0_J2_0_bay_0_1 :J1_0_J2_0_bay_0_2" shape="177.00,0.00 177.00,-12.10 173.97,-11.86 171.77,-11.27 168.23,-9.73 166.03,-9.14 163.00,-8.90 163.00,0.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_1" type="allway_stop" x="110.00" y="130.00" incLanes="J1_2_J1_1_0 J1_2_J1_1_1 J2_1_J1_1_0 J2_1_J1_1_1 J1_0_J1_1_0 J1_0_J1_1_1 J0_1_J1_1_0 J0_1_J1_1_1 :J1_1_w1_0 :J1_1_w2_0 :J1_1_w3_0 :J1_1_w0_0" intLanes=":J1_1_0_0 :J1_1_1_0 :J1_1_2_0 :J1_1_3_0 :J1_1_4_0 :J1_1_5_0 :J1_1_6_0 :J1_1_7_0 :J1_1_8_0 :J1_1_9_0 :J1_1_10_0 :J1_1_11_0 :J1_1_c0_0 :J1_1_c1_0 :J1_1_c2_0 :J1_1_c3_0" shape="104.80,140.20 115.20,140.20 115.76,137.42 116.45,136.45 117.42,135.76 118.67,135.34 120.20,135.20 120.20,124.80 117.42,124.24 116.45,123.55 115.76,122.58 115.34,121.33 115.20,119.80 104.80,119.80 104.24,122.58 103.55,123.55 102.58,124.24 101.33,124.66 99.80,124.80 99.80,135.20 102.58,135.76 103.55,136.45 104.24,137.42 104.66,138.67" radius="5.00">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J1_2" type="traffic_light" x="110.00" y="240.00" incLanes="J1_3_J1_2_0 J1_3_J1_2_1 J2_2_J1_2.L_0 J2_2_J1_2.L_1 J2_2_J1_2.L_2 J2_2_J1_2.L_3 J1_1_J1_2_0 J1_1_J1_2_1 J0_2_J1_2.L_0 J0_2_J1_2.L_1 J0_2_J1_2.L_2 J0_2_J1_2.L_3 :J1_2_w1_0 :J1_2_w2_0 :J1_2_w3_0 :J1_2_w0_0" intLanes=":J1_2_14_0 :J1_2_1_0 :J1_2_15_0 :J1_2_16_0 :J1_2_4_0 :J1_2_4_1 :J1_2_17_0 :J1_2_18_0 :J1_2_8_0 :J1_2_19_0 :J1_2_20_0 :J1_2_11_0 :J1_2_11_1 :J1_2_21_0 :J1_2_c0_0 :J1_2_c1_0 :J1_2_c2_0 :J1_2_c3_0" shape="104.80,256.60 115.20,256.60 115.70,254.10 116.33,253.23 117.20,252.60 118.32,252.22 119.70,252.10 119.70,231.10 117.20,230.24 116.33,229.17 115.70,227.68 115.33,225.75 115.20,223.40 104.80,223.40 104.30,225.90 103.67,226.77 102.80,227.40 101.68,227.77 100.30,227.90 100.30,248.90 102.80,249.76 103.67,250.83 104.30,252.32 104.67,254.25" radius="4.50">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J1_2_J0_2_bay" type="priority" x="50.00" y="240.00" incLanes="J1_2_J0_2_0 J1_2_J0_2_1 J1_2_J0_2_2" intLanes=":J1_2_J0_2_bay_0_0 :J1_2_J0_2_bay_0_1 :J1_2_J0_2_bay_0_2" shape="57.00,248.90 57.00,240.00 43.00,240.00 43.00,252.10 46.03,251.86 48.23,251.27 51.77,249.73 53.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_2_J2_2_bay" type="priority" x="170.00" y="240.00" incLanes="J1_2_J2_2_0 J1_2_J2_2_1 J1_2_J2_2_2" intLanes=":J1_2_J2_2_bay_0_0 :J1_2_J2_2_bay_0_1 :J1_2_J2_2_bay_0_2" shape="177.00,240.00 177.00,227.90 173.97,228.14 171.77,228.73 168.23,230.27 166.03,230.86 163.00,231.10 163.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_3" type="allway_stop" x="110.00" y="350.00" incLanes="J1_4_J1_3_0 J1_4_J1_3_1 J2_3_J1_3_0 J2_3_J1_3_1 J1_2_J1_3_0 J1_2_J1_3_1 J0_3_J1_3_0 J0_3_J1_3_1 :J1_3_w1_0 :J1_3_w2_0 :J1_3_w3_0 :J1_3_w0_0" intLanes=":J1_3_0_0 :J1_3_1_0 :J1_3_2_0 :J1_3_3_0 :J1_3_4_0 :J1_3_5_0 :J1_3_6_0 :J1_3_7_0 :J1_3_8_0 :J1_3_9_0 :J1_3_10_0 :J1_3_11_0 :J1_3_c0_0 :J1_3_c1_0 :J1_3_c2_0 :J1_3_c3_0" shape="104.80,360.20 115.20,360.20 115.76,357.42 116.45,356.45 117.42,355.76 118.67,355.34 120.20,355.20 120.20,344.80 117.42,344.24 116.45,343.55 115.76,342.58 115.34,341.33 115.20,339.80 104.80,339.80 104.24,342.58 103.55,343.55 102.58,344.24 101.33,344.66 99.80,344.80 99.80,355.20 102.58,355.76 103.55,356.45 104.24,357.42 104.66,358.67" radius="5.00">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J1_4" type="traffic_light" x="110.00" y="460.00" incLanes="J1_5_J1_4_0 J1_5_J1_4_1 J2_4_J1_4.L_0 J2_4_J1_4.L_1 J2_4_J1_4.L_2 J2_4_J1_4.L_3 J1_3_J1_4_0 J1_3_J1_4_1 J0_4_J1_4.L_0 J0_4_J1_4.L_1 J0_4_J1_4.L_2 J0_4_J1_4.L_3 :J1_4_w1_0 :J1_4_w2_0 :J1_4_w3_0 :J1_4_w0_0" intLanes=":J1_4_14_0 :J1_4_1_0 :J1_4_15_0 :J1_4_16_0 :J1_4_4_0 :J1_4_4_1 :J1_4_17_0 :J1_4_18_0 :J1_4_8_0 :J1_4_19_0 :J1_4_20_0 :J1_4_11_0 :J1_4_11_1 :J1_4_21_0 :J1_4_c0_0 :J1_4_c1_0 :J1_4_c2_0 :J1_4_c3_0" shape="104.80,476.60 115.20,476.60 115.70,474.10 116.33,473.23 117.20,472.60 118.32,472.23 119.70,472.10 119.70,451.10 117.20,450.24 116.33,449.18 115.70,447.68 115.33,445.75 115.20,443.40 104.80,443.40 104.30,445.90 103.67,446.77 102.80,447.40 101.68,447.77 100.30,447.90 100.30,468.90 102.80,469.76 103.67,470.82 104.30,472.32 104.67,474.25" radius="4.50">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J1_4_J0_4_bay" type="priority" x="50.00" y="460.00" incLanes="J1_4_J0_4_0 J1_4_J0_4_1 J1_4_J0_4_2" intLanes=":J1_4_J0_4_bay_0_0 :J1_4_J0_4_bay_0_1 :J1_4_J0_4_bay_0_2" shape="57.00,468.90 57.00,460.00 43.00,460.00 43.00,472.10 46.03,471.86 48.23,471.27 51.77,469.73 53.97,469.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_4_J2_4_bay" type="priority" x="170.00" y="460.00" incLanes="J1_4_J2_4_0 J1_4_J2_4_1 J1_4_J2_4_2" intLanes=":J1_4_J2_4_bay_0_0 :J1_4_J2_4_bay_0_1 :J1_4_J2_4_bay_0_2" shape="177.00,460.00 177.00,447.90 173.97,448.14 171.77,448.73 168.23,450.27 166.03,450.86 163.00,451.10 163.00,460.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_5" type="priority_stop" x="110.00" y="590.00" incLanes="J2_5_J1_5_0 J2_5_J1_5_1 J2_5_J1_5_2 J1_4_J1_5_0 J1_4_J1_5_1 J0_5_J1_5_0 J0_5_J1_5_1 J0_5_J1_5_2 :J1_5_w1_0 :J1_5_w2_0 :J1_5_w0_0" intLanes=":J1_5_0_0 :J1_5_0_1 :J1_5_8_0 :J1_5_3_0 :J1_5_4_0 :J1_5_9_0 :J1_5_6_0 :J1_5_6_1 :J1_5_c0_0 :J1_5_c1_0 :J1_5_c2_0" shape="119.70,598.90 119.70,581.10 117.20,580.60 116.33,579.98 115.70,579.10 115.33,577.98 115.20,576.60 104.80,576.60 104.30,579.10 103.67,579.98 102.80,580.60 101.68,580.98 100.30,581.10 100.30,598.90" radius="4.50">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J2_0" type="traffic_light" x="220.00" y="0.00" incLanes="J2_1_J2_0.L_0 J2_1_J2_0.L_1 J2_1_J2_0.L_2 J2_1_J2_0.L_3 EL_south_T_J2_0_0 EL_south_T_J2_0_1 EL_south_T_J2_0_2 J1_0_J2_0.L_0 J1_0_J2_0.L_1 J1_0_J2_0.L_2 J1_0_J2_0.L_3 :J2_0_w1_0 :J2_0_w2_0 :J2_0_w0_0" intLanes=":J2_0_8_0 :J2_0_9_0 :J2_0_10_0 :J2_0_3_0 :J2_0_3_1 :J2_0_5_0 :J2_0_5_1 :J2_0_11_0 :J2_0_c0_0 :J2_0_c1_0 :J2_0_c2_0" shape="207.90,13.40 228.90,13.40 229.40,10.90 230.03,10.03 230.90,9.40 232.03,9.03 233.40,8.90 233.40,-8.90 226.99,-9.14 222.27,-9.73 214.53,-11.27 209.81,-11.86 203.40,-12.10 203.40,8.90 205.90,9.40 206.78,10.02 207.40,10.90 207.78,12.02" radius="4.50">
        <request index="0"  response="10100011000" foes="10100011000" cont="1"/>
        <request index="1"  response="01111111000" foes="01111111000" cont="1"/>
        <request index="2"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="11000000011" foes="11010000011" cont="0"/>
        <request index="4"  response="11000000010" foes="11010000011" cont="0"/>
        <request index="5"  response="11000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="11000000010" foes="11000000010" cont="0"/>
        <request index="7"  response="10100011010" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000000" foes="00010000111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="J2_0_J2_1_bay" type="priority" x="220.00" y="80.00" incLanes="J2_0_J2_1_0 J2_0_J2_1_1 J2_0_J2_1_2" intLanes=":J2_0_J2_1_bay_0_0 :J2_0_J2_1_bay_0_1 :J2_0_J2_1_bay_0_2" shape="220.00,87.00 232.10,87.00 231.86,83.97 231.27,81.77 229.73,78.23 229.14,76.03 228.90,73.00 220.00,73.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_1" type="traffic_light" x="220.00" y="130.00" incLanes="J2_2_J2_1.L_0 J2_2_J2_1.L_1 J2_2_J2_1.L_2 J2_2_J2_1.L_3 J3_1_J2_1_0 J3_1_J2_1_1 J2_0_J2_1.L_0 J2_0_J2_1.L_1 J2_0_J2_1.L_2 J2_0_J2_1.L_3 J1_1_J2_1_0 J1_1_J2_1_1 :J2_1_w1_0 :J2_1_w2_0 :J2_1_w3_0 :J2_1_w0_0" intLanes=":J2_1_14_0 :J2_1_1_0 :J2_1_1_1 :J2_1_15_0 :J2_1_16_0 :J2_1_5_0 :J2_1_17_0 :J2_1_18_0 :J2_1_8_0 :J2_1_8_1 :J2_1_19_0 :J2_1_20_0 :J2_1_12_0 :J2_1_21_0 :J2_1_c0_0 :J2_1_c1_0 :J2_1_c2_0 :J2_1_c3_0" shape="207.90,139.70 228.90,139.70 229.76,137.20 230.83,136.32 232.32,135.70 234.25,135.32 236.60,135.20 236.60,124.80 234.10,124.30 233.22,123.67 232.60,122.80 232.22,121.68 232.10,120.30 211.10,120.30 210.24,122.80 209.17,123.67 207.68,124.30 205.75,124.67 203.40,124.80 203.40,135.20 205.90,135.70 206.77,136.32 207.40,137.20 207.78,138.32" radius="4.50">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J2_1_J2_0_bay" type="priority" x="220.00" y="50.00" incLanes="J2_1_J2_0_0 J2_1_J2_0_1 J2_1_J2_0_2" intLanes=":J2_1_J2_0_bay_0_0 :J2_1_J2_0_bay_0_1 :J2_1_J2_0_bay_0_2" shape="211.10,57.00 220.00,57.00 220.00,43.00 207.90,43.00 208.14,46.03 208.73,48.23 210.27,51.77 210.86,53.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_1_J2_2_bay" type="priority" x="220.00" y="190.00" incLanes="J2_1_J2_2_0 J2_1_J2_2_1 J2_1_J2_2_2" intLanes=":J2_1_J2_2_bay_0_0 :J2_1_J2_2_bay_0_1 :J2_1_J2_2_bay_0_2" shape="220.00,197.00 232.10,197.00 231.86,193.97 231.27,191.77 229.73,188.23 229.14,186.03 228.90,183.00 220.00,183.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_2" type="traffic_light" x="220.00" y="240.00" incLanes="J2_3_J2_2.L_0 J2_3_J2_2.L_1 J2_3_J2_2.L_2 J2_3_J2_2.L_3 J3_2_J2_2.L_0 J3_2_J2_2.L_1 J3_2_J2_2.L_2 J3_2_J2_2.L_3 J2_1_J2_2.L_0 J2_1_J2_2.L_1 J2_1_J2_2.L_2 J2_1_J2_2.L_3 J1_2_J2_2.L_0 J1_2_J2_2.L_1 J1_2_J2_2.L_2 J1_2_J2_2.L_3 :J2_2_w1_0 :J2_2_w2_0 :J2_2_w3_0 :J2_2_w0_0" intLanes=":J2_2_16_0 :J2_2_1_0 :J2_2_1_1 :J2_2_17_0 :J2_2_18_0 :J2_2_5_0 :J2_2_5_1 :J2_2_19_0 :J2_2_20_0 :J2_2_9_0 :J2_2_9_1 :J2_2_21_0 :J2_2_22_0 :J2_2_13_0 :J2_2_13_1 :J2_2_23_0 :J2_2_c0_0 :J2_2_c1_0 :J2_2_c2_0 :J2_2_c3_0" shape="207.90,256.60 228.90,256.60 229.76,254.10 230.83,253.23 232.32,252.60 234.25,252.22 236.60,252.10 236.60,231.10 234.10,230.24 233.22,229.17 232.60,227.68 232.22,225.75 232.10,223.40 211.10,223.40 210.24,225.90 209.17,226.78 207.68,227.40 205.75,227.78 203.40,227.90 203.40,248.90 205.90,249.76 206.78,250.83 207.40,252.32 207.78,254.25" radius="4.50">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J2_2_J1_2_bay" type="priority" x="160.00" y="240.00" incLanes="J2_2_J1_2_0 J2_2_J1_2_1 J2_2_J1_2_2" intLanes=":J2_2_J1_2_bay_0_0 :J2_2_J1_2_bay_0_1 :J2_2_J1_2_bay_0_2" shape="167.00,248.90 167.00,240.00 153.00,240.00 153.00,252.10 156.03,251.86 158.23,251.27 161.77,249.73 163.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_2_J2_1_bay" type="priority" x="220.00" y="180.00" incLanes="J2_2_J2_1_0 J2_2_J2_1_1 J2_2_J2_1_2" intLanes=":J2_2_J2_1_bay_0_0 :J2_2_J2_1_bay_0_1 :J2_2_J2_1_bay_0_2" shape="211.10,187.00 220.00,187.00 220.00,173.00 207.90,173.00 208.14,176.03 208.73,178.23 210.27,181.77 210.86,183.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_2_J2_3_bay" type="priority" x="220.00" y="300.00" incLanes="J2_2_J2_3_0 J2_2_J2_3_1 J2_2_J2_3_2" intLanes=":J2_2_J2_3_bay_0_0 :J2_2_J2_3_bay_0_1 :J2_2_J2_3_bay_0_2" shape="220.00,307.00 232.10,307.00 231.86,303.97 231.27,301.77 229.73,298.23 229.14,296.03 228.90,293.00 220.00,293.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_2_J3_2_bay" type="priority" x="300.00" y="240.00" incLanes="J2_2_J3_2_0 J2_2_J3_2_1 J2_2_J3_2_2" intLanes=":J2_2_J3_2_bay_0_0 :J2_2_J3_2_bay_0_1 :J2_2_J3_2_bay_0_2" shape="307.00,240.00 307.00,227.90 303.97,228.14 301.77,228.73 298.23,230.27 296.03,230.86 293.00,231.10 293.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_3" type="traffic_light" x="220.00" y="350.00" incLanes="J2_4_J2_3.L_0 J2_4_J2_3.L_1 J2_4_J2_3.L_2 J2_4_J2_3.L_3 J3_3_J2_3_0 J3_3_J2_3_1 J2_2_J2_3.L_0 J2_2_J2_3.L_1 J2_2_J2_3.L_2 J2_2_J2_3.L_3 J1_3_J2_3_0 J1_3_J2_3_1 :J2_3_w1_0 :J2_3_w2_0 :J2_3_w3_0 :J2_3_w0_0" intLanes=":J2_3_14_0 :J2_3_1_0 :J2_3_1_1 :J2_3_15_0 :J2_3_16_0 :J2_3_5_0 :J2_3_17_0 :J2_3_18_0 :J2_3_8_0 :J2_3_8_1 :J2_3_19_0 :J2_3_20_0 :J2_3_12_0 :J2_3_21_0 :J2_3_c0_0 :J2_3_c1_0 :J2_3_c2_0 :J2_3_c3_0" shape="207.90,359.70 228.90,359.70 229.76,357.20 230.83,356.32 232.32,355.70 234.25,355.32 236.60,355.20 236.60,344.80 234.10,344.30 233.22,343.68 232.60,342.80 232.22,341.68 232.10,340.30 211.10,340.30 210.24,342.80 209.17,343.68 207.68,344.30 205.75,344.68 203.40,344.80 203.40,355.20 205.90,355.70 206.77,356.32 207.40,357.20 207.78,358.32" radius="4.50">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J2_3_J2_2_bay" type="priority" x="220.00" y="290.00" incLanes="J2_3_J2_2_0 J2_3_J2_2_1 J2_3_J2_2_2" intLanes=":J2_3_J2_2_bay_0_0 :J2_3_J2_2_bay_0_1 :J2_3_J2_2_bay_0_2" shape="211.10,297.00 220.00,297.00 220.00,283.00 207.90,283.00 208.14,286.03 208.73,288.23 210.27,291.77 210.86,293.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_3_J2_4_bay" type="priority" x="220.00" y="410.00" incLanes="J2_3_J2_4_0 J2_3_J2_4_1 J2_3_J2_4_2" intLanes=":J2_3_J2_4_bay_0_0 :J2_3_J2_4_bay_0_1 :J2_3_J2_4_bay_0_2" shape="220.00,417.00 232.10,417.00 231.86,413.97 231.27,411.77 229.73,408.23 229.14,406.03 228.90,403.00 220.00,403.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_4" type="traffic_light" x="220.00" y="460.00" incLanes="J2_5_J2_4.L_0 J2_5_J2_4.L_1 J2_5_J2_4.L_2 J2_5_J2_4.L_3 J3_4_J2_4.L_0 J3_4_J2_4.L_1 J3_4_J2_4.L_2 J3_4_J2_4.L_3 J2_3_J2_4.L_0 J2_3_J2_4.L_1 J2_3_J2_4.L_2 J2_3_J2_4.L_3 J1_4_J2_4.L_0 J1_4_J2_4.L_1 J1_4_J2_4.L_2 J1_4_J2_4.L_3 :J2_4_w1_0 :J2_4_w2_0 :J2_4_w3_0 :J2_4_w0_0" intLanes=":J2_4_16_0 :J2_4_1_0 :J2_4_1_1 :J2_4_17_0 :J2_4_18_0 :J2_4_5_0 :J2_4_5_1 :J2_4_19_0 :J2_4_20_0 :J2_4_9_0 :J2_4_9_1 :J2_4_21_0 :J2_4_22_0 :J2_4_13_0 :J2_4_13_1 :J2_4_23_0 :J2_4_c0_0 :J2_4_c1_0 :J2_4_c2_0 :J2_4_c3_0" shape="207.90,476.60 228.90,476.60 229.76,474.10 230.83,473.23 232.32,472.60 234.25,472.23 236.60,472.10 236.60,451.10 234.10,450.24 233.22,449.18 232.60,447.68 232.22,445.75 232.10,443.40 211.10,443.40 210.24,445.90 209.17,446.77 207.68,447.40 205.75,447.77 203.40,447.90 203.40,468.90 205.90,469.76 206.78,470.82 207.40,472.32 207.78,474.25" radius="4.50">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J2_4_J1_4_bay" type="priority" x="160.00" y="460.00" incLanes="J2_4_J1_4_0 J2_4_J1_4_1 J2_4_J1_4_2" intLanes=":J2_4_J1_4_bay_0_0 :J2_4_J1_4_bay_0_1 :J2_4_J1_4_bay_0_2" shape="167.00,468.90 167.00,460.00 153.00,460.00 153.00,472.10 156.03,471.86 158.23,471.27 161.77,469.73 163.97,469.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_4_J2_3_bay" type="priority" x="220.00" y="400.00" incLanes="J2_4_J2_3_0 J2_4_J2_3_1 J2_4_J2_3_2" intLanes=":J2_4_J2_3_bay_0_0 :J2_4_J2_3_bay_0_1 :J2_4_J2_3_bay_0_2" shape="211.10,407.00 220.00,407.00 220.00,393.00 207.90,393.00 208.14,396.03 208.73,398.23 210.27,401.77 210.86,403.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_4_J2_5_bay" type="priority" x="220.00" y="540.00" incLanes="J2_4_J2_5_0 J2_4_J2_5_1 J2_4_J2_5_2" intLanes=":J2_4_J2_5_bay_0_0 :J2_4_J2_5_bay_0_1 :J2_4_J2_5_bay_0_2" shape="220.00,547.00 232.10,547.00 231.86,543.97 231.27,541.77 229.73,538.23 229.14,536.03 228.90,533.00 220.00,533.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_4_J3_4_bay" type="priority" x="300.00" y="460.00" incLanes="J2_4_J3_4_0 J2_4_J3_4_1 J2_4_J3_4_2" intLanes=":J2_4_J3_4_bay_0_0 :J2_4_J3_4_bay_0_1 :J2_4_J3_4_bay_0_2" shape="307.00,460.00 307.00,447.90 303.97,448.14 301.77,448.73 298.23,450.27 296.03,450.86 293.00,451.10 293.00,460.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_5" type="traffic_light" x="220.00" y="590.00" incLanes="EL_north_T_J2_5.L_0 EL_north_T_J2_5.L_1 EL_north_T_J2_5.L_2 EL_north_T_J2_5.L_3 J2_4_J2_5.L_0 J2_4_J2_5.L_1 J2_4_J2_5.L_2 J2_4_J2_5.L_3 J1_5_J2_5_0 J1_5_J2_5_1 J1_5_J2_5_2 :J2_5_w1_0 :J2_5_w2_0 :J2_5_w0_0" intLanes=":J2_5_0_0 :J2_5_0_1 :J2_5_8_0 :J2_5_9_0 :J2_5_10_0 :J2_5_11_0 :J2_5_6_0 :J2_5_6_1 :J2_5_c0_0 :J2_5_c1_0 :J2_5_c2_0" shape="236.60,602.10 236.60,581.10 234.10,580.60 233.23,579.98 232.60,579.10 232.22,577.98 232.10,576.60 211.10,576.60 210.60,579.10 209.97,579.98 209.10,580.60 207.98,580.98 206.60,581.10 206.60,598.90 213.01,599.14 217.73,599.73 225.47,601.27 230.19,601.86" radius="4.50">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111010000" foes="01111010000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J2_5_J2_4_bay" type="priority" x="220.00" y="510.00" incLanes="J2_5_J2_4_0 J2_5_J2_4_1 J2_5_J2_4_2" intLanes=":J2_5_J2_4_bay_0_0 :J2_5_J2_4_bay_0_1 :J2_5_J2_4_bay_0_2" shape="211.10,517.00 220.00,517.00 220.00,503.00 207.90,503.00 208.14,506.03 208.73,508.23 210.27,511.77 210.86,513.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_0" type="traffic_light" x="350.00" y="0.00" incLanes="J3_1_J3_0.L_0 J3_1_J3_0.L_1 J3_1_J3_0.L_2 J3_1_J3_0.L_3 J3_1_J3_0.L_4 J4_0_J3_0_0 J4_0_J3_0_1 J4_0_J3_0_2 EL_south_T_J3_0.L_0 EL_south_T_J3_0.L_1 EL_south_T_J3_0.L_2 EL_south_T_J3_0.L_3 :J3_0_w1_0 :J3_0_w2_0 :J3_0_w0_0" intLanes=":J3_0_9_0 :J3_0_10_0 :J3_0_11_0 :J3_0_3_0 :J3_0_3_1 :J3_0_5_0 :J3_0_5_1 :J3_0_12_0 :J3_0_12_1 :J3_0_c0_0 :J3_0_c1_0 :J3_0_c2_0" shape="334.20,12.90 362.60,12.90 363.04,10.68 363.60,9.90 364.38,9.34 365.38,9.01 366.60,8.90 366.60,-8.90 358.83,-9.14 353.10,-9.73 343.70,-11.27 337.97,-11.86 330.20,-12.10 330.20,8.90 332.42,9.34 333.20,9.90 333.76,10.68 334.09,11.68" radius="4.00">
        <request index="0"  response="101000011000" foes="101000011000" cont="1"/>
        <request index="1"  response="011111111000" foes="011111111000" cont="1"/>
        <request index="2"  response="011000000000" foes="011000000000" cont="1"/>
        <request index="3"  response="110000000011" foes="110110000011" cont="0"/>
        <request index="4"  response="110000000010" foes="110110000011" cont="0"/>
        <request index="5"  response="110000000000" foes="110000000010" cont="0"/>
        <request index="6"  response="110000000010" foes="110000000010" cont="0"/>
        <request index="7"  response="101000011010" foes="101000011010" cont="1"/>
        <request index="8"  response="101000011010" foes="101000011010" cont="1"/>
        <request index="9"  response="000000000000" foes="000110000111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111111001" cont="0"/>
    </junction>
    <junction id="J3_0_J3_1_bay" type="priority" x="350.00" y="80.00" incLanes="J3_0_J3_1_0 J3_0_J3_1_1 J3_0_J3_1_2 J3_0_J3_1_3" intLanes=":J3_0_J3_1_bay_0_0 :J3_0_J3_1_bay_0_1 :J3_0_J3_1_bay_0_2 :J3_0_J3_1_bay_0_3" shape="350.00,87.00 365.80,87.00 365.56,83.97 364.97,81.77 363.43,78.23 362.84,76.03 362.60,73.00 350.00,73.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_0_J4_0_bay" type="priority" x="410.00" y="0.00" incLanes="J3_0_J4_0_0 J3_0_J4_0_1 J3_0_J4_0_2" intLanes=":J3_0_J4_0_bay_0_0 :J3_0_J4_0_bay_0_1 :J3_0_J4_0_bay_0_2" shape="417.00,0.00 417.00,-12.10 413.97,-11.86 411.77,-11.27 408.23,-9.73 406.03,-9.14 403.00,-8.90 403.00,0.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_1" type="traffic_light" x="350.00" y="130.00" incLanes="J3_2_J3_1.L_0 J3_2_J3_1.L_1 J3_2_J3_1.L_2 J3_2_J3_1.L_3 J3_2_J3_1.L_4 J4_1_J3_1_0 J4_1_J3_1_1 J3_0_J3_1.L_0 J3_0_J3_1.L_1 J3_0_J3_1.L_2 J3_0_J3_1.L_3 J3_0_J3_1.L_4 J2_1_J3_1_0 J2_1_J3_1_1 :J3_1_w1_0 :J3_1_w2_0 :J3_1_w3_0 :J3_1_w0_0" intLanes=":J3_1_16_0 :J3_1_1_0 :J3_1_1_1 :J3_1_1_2 :J3_1_17_0 :J3_1_18_0 :J3_1_6_0 :J3_1_19_0 :J3_1_20_0 :J3_1_9_0 :J3_1_9_1 :J3_1_9_2 :J3_1_21_0 :J3_1_22_0 :J3_1_14_0 :J3_1_23_0 :J3_1_c0_0 :J3_1_c1_0 :J3_1_c2_0 :J3_1_c3_0" shape="334.20,139.20 362.60,139.20 363.40,136.98 364.40,136.20 365.80,135.64 367.60,135.31 369.80,135.20 369.80,124.80 367.58,124.36 366.80,123.80 366.24,123.02 365.91,122.02 365.80,120.80 337.40,120.80 336.60,123.02 335.60,123.80 334.20,124.36 332.40,124.69 330.20,124.80 330.20,135.20 332.42,135.64 333.20,136.20 333.76,136.98 334.09,137.98" radius="4.00">
        <request index="0"  response="10010000000000000000" foes="10010001000001000000" cont="1"/>
        <request index="1"  response="01011010000000000000" foes="01011111000011000000" cont="0"/>
        <request index="2"  response="01011000000000000000" foes="01011111000011000000" cont="0"/>
        <request index="3"  response="01011000000010000000" foes="01011111000011000000" cont="0"/>
        <request index="4"  response="00111000111110000000" foes="00111100111111000000" cont="1"/>
        <request index="5"  response="00110000111000000000" foes="00110000111000000000" cont="1"/>
        <request index="6"  response="10100001111000011111" foes="10101001111000011111" cont="0"/>
        <request index="7"  response="01100101111000011110" foes="01100101111000011110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100100000000010000" cont="1"/>
        <request index="9"  response="01010000000010100000" foes="01011100000011110000" cont="0"/>
        <request index="10" response="01010000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="11" response="01011000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="12" response="11001000000010001111" foes="11001100000011001111" cont="1"/>
        <request index="13" response="11000000000000001110" foes="11000000000000001110" cont="1"/>
        <request index="14" response="10100001111100011110" foes="10100001111110011110" cont="0"/>
        <request index="15" response="10010001111001011110" foes="10010001111001011110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000111000111111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000100000111110000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000011111110001110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111000001000001" cont="0"/>
    </junction>
    <junction id="J3_1_J3_0_bay" type="priority" x="350.00" y="50.00" incLanes="J3_1_J3_0_0 J3_1_J3_0_1 J3_1_J3_0_2 J3_1_J3_0_3" intLanes=":J3_1_J3_0_bay_0_0 :J3_1_J3_0_bay_0_1 :J3_1_J3_0_bay_0_2 :J3_1_J3_0_bay_0_3" shape="337.40,57.00 350.00,57.00 350.00,43.00 334.20,43.00 334.44,46.03 335.03,48.23 336.57,51.77 337.16,53.97" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_1_J3_2_bay" type="priority" x="350.00" y="190.00" incLanes="J3_1_J3_2_0 J3_1_J3_2_1 J3_1_J3_2_2 J3_1_J3_2_3" intLanes=":J3_1_J3_2_bay_0_0 :J3_1_J3_2_bay_0_1 :J3_1_J3_2_bay_0_2 :J3_1_J3_2_bay_0_3" shape="350.00,197.00 365.80,197.00 365.56,193.97 364.97,191.77 363.43,188.23 362.84,186.03 362.60,183.00 350.00,183.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_2" type="traffic_light" x="350.00" y="240.00" incLanes="J3_3_J3_2.L_0 J3_3_J3_2.L_1 J3_3_J3_2.L_2 J3_3_J3_2.L_3 J3_3_J3_2.L_4 J4_2_J3_2.L_0 J4_2_J3_2.L_1 J4_2_J3_2.L_2 J4_2_J3_2.L_3 J3_1_J3_2.L_0 J3_1_J3_2.L_1 J3_1_J3_2.L_2 J3_1_J3_2.L_3 J3_1_J3_2.L_4 J2_2_J3_2.L_0 J2_2_J3_2.L_1 J2_2_J3_2.L_2 J2_2_J3_2.L_3 :J3_2_w1_0 :J3_2_w2_0 :J3_2_w3_0 :J3_2_w0_0" intLanes=":J3_2_20_0 :J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_21_0 :J3_2_22_0 :J3_2_6_0 :J3_2_6_1 :J3_2_23_0 :J3_2_23_1 :J3_2_24_0 :J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_25_0 :J3_2_26_0 :J3_2_16_0 :J3_2_16_1 :J3_2_27_0 :J3_2_27_1 :J3_2_c0_0 :J3_2_c1_0 :J3_2_c2_0 :J3_2_c3_0" shape="334.20,256.10 362.60,256.10 363.40,253.88 364.40,253.10 365.80,252.54 367.60,252.21 369.80,252.10 369.80,231.10 367.58,230.30 366.80,229.30 366.24,227.90 365.91,226.10 365.80,223.90 337.40,223.90 336.60,226.12 335.60,226.90 334.20,227.46 332.40,227.79 330.20,227.90 330.20,248.90 332.42,249.70 333.20,250.70 333.76,252.10 334.09,253.90" radius="4.00">
        <request index="0"  response="100100000000000000000000" foes="100100000000000011000000" cont="1"/>
        <request index="1"  response="010111001000000000000000" foes="010111111100001111000000" cont="0"/>
        <request index="2"  response="010111000000000100000000" foes="010111111100001111000000" cont="0"/>
        <request index="3"  response="010111000000001100000000" foes="010111111100001111000000" cont="0"/>
        <request index="4"  response="001111000011101100000000" foes="001111110011101111000000" cont="1"/>
        <request index="5"  response="001100000011100000000000" foes="001100000011100000000000" cont="1"/>
        <request index="6"  response="101000000111100000011111" foes="101011000111100000011111" cont="0"/>
        <request index="7"  response="101000000111100000011111" foes="101011000111100000011111" cont="0"/>
        <request index="8"  response="011000110111100000011110" foes="011000110111100000011110" cont="1"/>
        <request index="9"  response="011000110111100000011110" foes="011000110111100000011110" cont="1"/>
        <request index="10" response="011000000000000000000000" foes="011000110000000000000000" cont="1"/>
        <request index="11" response="010100000000001100100000" foes="010111110000001111110000" cont="0"/>
        <request index="12" response="010101000000001100000000" foes="010111110000001111110000" cont="0"/>
        <request index="13" response="010111000000001100000000" foes="010111110000001111110000" cont="0"/>
        <request index="14" response="110011000000001100001110" foes="110011110000001111001110" cont="1"/>
        <request index="15" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="16" response="101000000111110000011110" foes="101000000111111100011110" cont="0"/>
        <request index="17" response="101000000111110000011110" foes="101000000111111100011110" cont="0"/>
        <request index="18" response="100100000111100011011110" foes="100100000111100011011110" cont="1"/>
        <request index="19" response="100100000111100011011110" foes="100100000111100011011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000011000011100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000110000011111110000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111100001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111100000011000001" cont="0"/>
    </junction>
    <junction id="J3_2_J2_2_bay" type="priority" x="270.00" y="240.00" incLanes="J3_2_J2_2_0 J3_2_J2_2_1 J3_2_J2_2_2" intLanes=":J3_2_J2_2_bay_0_0 :J3_2_J2_2_bay_0_1 :J3_2_J2_2_bay_0_2" shape="277.00,248.90 277.00,240.00 263.00,240.00 263.00,252.10 266.03,251.86 268.23,251.27 271.77,249.73 273.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_2_J3_1_bay" type="priority" x="350.00" y="180.00" incLanes="J3_2_J3_1_0 J3_2_J3_1_1 J3_2_J3_1_2 J3_2_J3_1_3" intLanes=":J3_2_J3_1_bay_0_0 :J3_2_J3_1_bay_0_1 :J3_2_J3_1_bay_0_2 :J3_2_J3_1_bay_0_3" shape="337.40,187.00 350.00,187.00 350.00,173.00 334.20,173.00 334.44,176.03 335.03,178.23 336.57,181.77 337.16,183.97" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_2_J3_3_bay" type="priority" x="350.00" y="300.00" incLanes="J3_2_J3_3_0 J3_2_J3_3_1 J3_2_J3_3_2 J3_2_J3_3_3" intLanes=":J3_2_J3_3_bay_0_0 :J3_2_J3_3_bay_0_1 :J3_2_J3_3_bay_0_2 :J3_2_J3_3_bay_0_3" shape="350.00,307.00 365.80,307.00 365.56,303.97 364.97,301.77 363.43,298.23 362.84,296.03 362.60,293.00 350.00,293.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_2_J4_2_bay" type="priority" x="410.00" y="240.00" incLanes="J3_2_J4_2_0 J3_2_J4_2_1 J3_2_J4_2_2" intLanes=":J3_2_J4_2_bay_0_0 :J3_2_J4_2_bay_0_1 :J3_2_J4_2_bay_0_2" shape="417.00,240.00 417.00,227.90 413.97,228.14 411.77,228.73 408.23,230.27 406.03,230.86 403.00,231.10 403.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_3" type="traffic_light" x="350.00" y="350.00" incLanes="J3_4_J3_3.L_0 J3_4_J3_3.L_1 J3_4_J3_3.L_2 J3_4_J3_3.L_3 J3_4_J3_3.L_4 J4_3_J3_3_0 J4_3_J3_3_1 J3_2_J3_3.L_0 J3_2_J3_3.L_1 J3_2_J3_3.L_2 J3_2_J3_3.L_3 J3_2_J3_3.L_4 J2_3_J3_3_0 J2_3_J3_3_1 :J3_3_w1_0 :J3_3_w2_0 :J3_3_w3_0 :J3_3_w0_0" intLanes=":J3_3_16_0 :J3_3_1_0 :J3_3_1_1 :J3_3_1_2 :J3_3_17_0 :J3_3_18_0 :J3_3_6_0 :J3_3_19_0 :J3_3_20_0 :J3_3_9_0 :J3_3_9_1 :J3_3_9_2 :J3_3_21_0 :J3_3_22_0 :J3_3_14_0 :J3_3_23_0 :J3_3_c0_0 :J3_3_c1_0 :J3_3_c2_0 :J3_3_c3_0" shape="334.20,359.20 362.60,359.20 363.40,356.98 364.40,356.20 365.80,355.64 367.60,355.31 369.80,355.20 369.80,344.80 367.58,344.36 366.80,343.80 366.24,343.02 365.91,342.02 365.80,340.80 337.40,340.80 336.60,343.02 335.60,343.80 334.20,344.36 332.40,344.69 330.20,344.80 330.20,355.20 332.42,355.64 333.20,356.20 333.76,356.98 334.09,357.98" radius="4.00">
        <request index="0"  response="10010000000000000000" foes="10010001000001000000" cont="1"/>
        <request index="1"  response="01011010000000000000" foes="01011111000011000000" cont="0"/>
        <request index="2"  response="01011000000000000000" foes="01011111000011000000" cont="0"/>
        <request index="3"  response="01011000000010000000" foes="01011111000011000000" cont="0"/>
        <request index="4"  response="00111000111110000000" foes="00111100111111000000" cont="1"/>
        <request index="5"  response="00110000111000000000" foes="00110000111000000000" cont="1"/>
        <request index="6"  response="10100001111000011111" foes="10101001111000011111" cont="0"/>
        <request index="7"  response="01100101111000011110" foes="01100101111000011110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100100000000010000" cont="1"/>
        <request index="9"  response="01010000000010100000" foes="01011100000011110000" cont="0"/>
        <request index="10" response="01010000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="11" response="01011000000010000000" foes="01011100000011110000" cont="0"/>
        <request index="12" response="11001000000010001111" foes="11001100000011001111" cont="1"/>
        <request index="13" response="11000000000000001110" foes="11000000000000001110" cont="1"/>
        <request index="14" response="10100001111100011110" foes="10100001111110011110" cont="0"/>
        <request index="15" response="10010001111001011110" foes="10010001111001011110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000111000111111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000100000111110000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000011111110001110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111000001000001" cont="0"/>
    </junction>
    <junction id="J3_3_J3_2_bay" type="priority" x="350.00" y="290.00" incLanes="J3_3_J3_2_0 J3_3_J3_2_1 J3_3_J3_2_2 J3_3_J3_2_3" intLanes=":J3_3_J3_2_bay_0_0 :J3_3_J3_2_bay_0_1 :J3_3_J3_2_bay_0_2 :J3_3_J3_2_bay_0_3" shape="337.40,297.00 350.00,297.00 350.00,283.00 334.20,283.00 334.44,286.03 335.03,288.23 336.57,291.77 337.16,293.97" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_3_J3_4_bay" type="priority" x="350.00" y="410.00" incLanes="J3_3_J3_4_0 J3_3_J3_4_1 J3_3_J3_4_2 J3_3_J3_4_3" intLanes=":J3_3_J3_4_bay_0_0 :J3_3_J3_4_bay_0_1 :J3_3_J3_4_bay_0_2 :J3_3_J3_4_bay_0_3" shape="350.00,417.00 365.80,417.00 365.56,413.97 364.97,411.77 363.43,408.23 362.84,406.03 362.60,403.00 350.00,403.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_4" type="traffic_light" x="350.00" y="460.00" incLanes="J3_5_J3_4.L_0 J3_5_J3_4.L_1 J3_5_J3_4.L_2 J3_5_J3_4.L_3 J3_5_J3_4.L_4 J4_4_J3_4.L_0 J4_4_J3_4.L_1 J4_4_J3_4.L_2 J4_4_J3_4.L_3 J3_3_J3_4.L_0 J3_3_J3_4.L_1 J3_3_J3_4.L_2 J3_3_J3_4.L_3 J3_3_J3_4.L_4 J2_4_J3_4.L_0 J2_4_J3_4.L_1 J2_4_J3_4.L_2 J2_4_J3_4.L_3 :J3_4_w1_0 :J3_4_w2_0 :J3_4_w3_0 :J3_4_w0_0" intLanes=":J3_4_20_0 :J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_21_0 :J3_4_22_0 :J3_4_6_0 :J3_4_6_1 :J3_4_23_0 :J3_4_23_1 :J3_4_24_0 :J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_25_0 :J3_4_26_0 :J3_4_16_0 :J3_4_16_1 :J3_4_27_0 :J3_4_27_1 :J3_4_c0_0 :J3_4_c1_0 :J3_4_c2_0 :J3_4_c3_0" shape="334.20,476.10 362.60,476.10 363.40,473.88 364.40,473.10 365.80,472.54 367.60,472.21 369.80,472.10 369.80,451.10 367.58,450.30 366.80,449.30 366.24,447.90 365.91,446.10 365.80,443.90 337.40,443.90 336.60,446.12 335.60,446.90 334.20,447.46 332.40,447.79 330.20,447.90 330.20,468.90 332.42,469.70 333.20,470.70 333.76,472.10 334.09,473.90" radius="4.00">
        <request index="0"  response="100100000000000000000000" foes="100100000000000011000000" cont="1"/>
        <request index="1"  response="010111001000000000000000" foes="010111111100001111000000" cont="0"/>
        <request index="2"  response="010111000000000100000000" foes="010111111100001111000000" cont="0"/>
        <request index="3"  response="010111000000001100000000" foes="010111111100001111000000" cont="0"/>
        <request index="4"  response="001111000011101100000000" foes="001111110011101111000000" cont="1"/>
        <request index="5"  response="001100000011100000000000" foes="001100000011100000000000" cont="1"/>
        <request index="6"  response="101000000111100000011111" foes="101011000111100000011111" cont="0"/>
        <request index="7"  response="101000000111100000011111" foes="101011000111100000011111" cont="0"/>
        <request index="8"  response="011000110111100000011110" foes="011000110111100000011110" cont="1"/>
        <request index="9"  response="011000110111100000011110" foes="011000110111100000011110" cont="1"/>
        <request index="10" response="011000000000000000000000" foes="011000110000000000000000" cont="1"/>
        <request index="11" response="010100000000001100100000" foes="010111110000001111110000" cont="0"/>
        <request index="12" response="010101000000001100000000" foes="010111110000001111110000" cont="0"/>
        <request index="13" response="010111000000001100000000" foes="010111110000001111110000" cont="0"/>
        <request index="14" response="110011000000001100001110" foes="110011110000001111001110" cont="1"/>
        <request index="15" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="16" response="101000000111110000011110" foes="101000000111111100011110" cont="0"/>
        <request index="17" response="101000000111110000011110" foes="101000000111111100011110" cont="0"/>
        <request index="18" response="100100000111100011011110" foes="100100000111100011011110" cont="1"/>
        <request index="19" response="100100000111100011011110" foes="100100000111100011011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000011000011100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000110000011111110000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111100001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111100000011000001" cont="0"/>
    </junction>
    <junction id="J3_4_J2_4_bay" type="priority" x="270.00" y="460.00" incLanes="J3_4_J2_4_0 J3_4_J2_4_1 J3_4_J2_4_2" intLanes=":J3_4_J2_4_bay_0_0 :J3_4_J2_4_bay_0_1 :J3_4_J2_4_bay_0_2" shape="277.00,468.90 277.00,460.00 263.00,460.00 263.00,472.10 266.03,471.86 268.23,471.27 271.77,469.73 273.97,469.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_4_J3_3_bay" type="priority" x="350.00" y="400.00" incLanes="J3_4_J3_3_0 J3_4_J3_3_1 J3_4_J3_3_2 J3_4_J3_3_3" intLanes=":J3_4_J3_3_bay_0_0 :J3_4_J3_3_bay_0_1 :J3_4_J3_3_bay_0_2 :J3_4_J3_3_bay_0_3" shape="337.40,407.00 350.00,407.00 350.00,393.00 334.20,393.00 334.44,396.03 335.03,398.23 336.57,401.77 337.16,403.97" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_4_J3_5_bay" type="priority" x="350.00" y="540.00" incLanes="J3_4_J3_5_0 J3_4_J3_5_1 J3_4_J3_5_2 J3_4_J3_5_3" intLanes=":J3_4_J3_5_bay_0_0 :J3_4_J3_5_bay_0_1 :J3_4_J3_5_bay_0_2 :J3_4_J3_5_bay_0_3" shape="350.00,547.00 365.80,547.00 365.56,543.97 364.97,541.77 363.43,538.23 362.84,536.03 362.60,533.00 350.00,533.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_4_J4_4_bay" type="priority" x="410.00" y="460.00" incLanes="J3_4_J4_4_0 J3_4_J4_4_1 J3_4_J4_4_2" intLanes=":J3_4_J4_4_bay_0_0 :J3_4_J4_4_bay_0_1 :J3_4_J4_4_bay_0_2" shape="417.00,460.00 417.00,447.90 413.97,448.14 411.77,448.73 408.23,450.27 406.03,450.86 403.00,451.10 403.00,460.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_5" type="traffic_light" x="350.00" y="590.00" incLanes="J4_5_J3_5.L_0 J4_5_J3_5.L_1 J4_5_J3_5.L_2 J4_5_J3_5.L_3 J3_4_J3_5.L_0 J3_4_J3_5.L_1 J3_4_J3_5.L_2 J3_4_J3_5.L_3 J3_4_J3_5.L_4 EL_north_T_J3_5_0 EL_north_T_J3_5_1 EL_north_T_J3_5_2 :J3_5_w1_0 :J3_5_w2_0 :J3_5_w0_0" intLanes=":J3_5_0_0 :J3_5_0_1 :J3_5_9_0 :J3_5_9_1 :J3_5_10_0 :J3_5_11_0 :J3_5_12_0 :J3_5_7_0 :J3_5_7_1 :J3_5_c0_0 :J3_5_c1_0 :J3_5_c2_0" shape="369.80,602.10 369.80,581.10 367.58,580.66 366.80,580.10 366.24,579.32 365.91,578.32 365.80,577.10 337.40,577.10 336.96,579.32 336.40,580.10 335.62,580.66 334.62,580.99 333.40,581.10 333.40,598.90 341.17,599.14 346.90,599.73 356.30,601.27 362.03,601.86" radius="4.00">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110001111" foes="110110001111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000100000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="J3_5_J3_4_bay" type="priority" x="350.00" y="510.00" incLanes="J3_5_J3_4_0 J3_5_J3_4_1 J3_5_J3_4_2 J3_5_J3_4_3" intLanes=":J3_5_J3_4_bay_0_0 :J3_5_J3_4_bay_0_1 :J3_5_J3_4_bay_0_2 :J3_5_J3_4_bay_0_3" shape="337.40,517.00 350.00,517.00 350.00,503.00 334.20,503.00 334.44,506.03 335.03,508.23 336.57,511.77 337.16,513.97" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J4_0" type="traffic_light" x="460.00" y="0.00" incLanes="J4_1_J4_0.L_0 J4_1_J4_0.L_1 J4_1_J4_0.L_2 J4_1_J4_0.L_3 J5_0_J4_0_0 J5_0_J4_0_1 J5_0_J4_0_2 J3_0_J4_0.L_0 J3_0_J4_0.L_1 J3_0_J4_0.L_2 J3_0_J4_0.L_3 :J4_0_w1_0 :J4_0_w2_0 :J4_0_w0_0" intLanes=":J4_0_8_0 :J4_0_9_0 :J4_0_10_0 :J4_0_3_0 :J4_0_3_1 :J4_0_5_0 :J4_0_5_1 :J4_0_11_0 :J4_0_c0_0 :J4_0_c1_0 :J4_0_c2_0" shape="447.90,13.40 468.90,13.40 469.40,10.90 470.02,10.03 470.90,9.40 472.02,9.03 473.40,8.90 473.40,-8.90 466.99,-9.14 462.27,-9.73 454.53,-11.27 449.81,-11.86 443.40,-12.10 443.40,8.90 445.90,9.40 446.77,10.02 447.40,10.90 447.77,12.02" radius="4.50">
        <request index="0"  response="10100011000" foes="10100011000" cont="1"/>
        <request index="1"  response="01111111000" foes="01111111000" cont="1"/>
        <request index="2"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="11000000011" foes="11010000011" cont="0"/>
        <request index="4"  response="11000000010" foes="11010000011" cont="0"/>
        <request index="5"  response="11000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="11000000010" foes="11000000010" cont="0"/>
        <request index="7"  response="10100011010" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000000" foes="00010000111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="J4_0_J4_1_bay" type="priority" x="460.00" y="80.00" incLanes="J4_0_J4_1_0 J4_0_J4_1_1 J4_0_J4_1_2" intLanes=":J4_0_J4_1_bay_0_0 :J4_0_J4_1_bay_0_1 :J4_0_J4_1_bay_0_2" shape="460.00,87.00 472.10,87.00 471.86,83.97 471.27,81.77 469.73,78.23 469.14,76.03 468.90,73.00 460.00,73.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_1" type="traffic_light" x="460.00" y="130.00" incLanes="J4_2_J4_1.L_0 J4_2_J4_1.L_1 J4_2_J4_1.L_2 J4_2_J4_1.L_3 J5_1_J4_1_0 J5_1_J4_1_1 J4_0_J4_1.L_0 J4_0_J4_1.L_1 J4_0_J4_1.L_2 J4_0_J4_1.L_3 J3_1_J4_1_0 J3_1_J4_1_1 :J4_1_w1_0 :J4_1_w2_0 :J4_1_w3_0 :J4_1_w0_0" intLanes=":J4_1_14_0 :J4_1_1_0 :J4_1_1_1 :J4_1_15_0 :J4_1_16_0 :J4_1_5_0 :J4_1_17_0 :J4_1_18_0 :J4_1_8_0 :J4_1_8_1 :J4_1_19_0 :J4_1_20_0 :J4_1_12_0 :J4_1_21_0 :J4_1_c0_0 :J4_1_c1_0 :J4_1_c2_0 :J4_1_c3_0" shape="447.90,139.70 468.90,139.70 469.76,137.20 470.82,136.32 472.32,135.70 474.25,135.32 476.60,135.20 476.60,124.80 474.10,124.30 473.23,123.67 472.60,122.80 472.23,121.68 472.10,120.30 451.10,120.30 450.24,122.80 449.18,123.67 447.68,124.30 445.75,124.67 443.40,124.80 443.40,135.20 445.90,135.70 446.77,136.32 447.40,137.20 447.77,138.32" radius="4.50">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J4_1_J4_0_bay" type="priority" x="460.00" y="50.00" incLanes="J4_1_J4_0_0 J4_1_J4_0_1 J4_1_J4_0_2" intLanes=":J4_1_J4_0_bay_0_0 :J4_1_J4_0_bay_0_1 :J4_1_J4_0_bay_0_2" shape="451.10,57.00 460.00,57.00 460.00,43.00 447.90,43.00 448.14,46.03 448.73,48.23 450.27,51.77 450.86,53.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_1_J4_2_bay" type="priority" x="460.00" y="190.00" incLanes="J4_1_J4_2_0 J4_1_J4_2_1 J4_1_J4_2_2" intLanes=":J4_1_J4_2_bay_0_0 :J4_1_J4_2_bay_0_1 :J4_1_J4_2_bay_0_2" shape="460.00,197.00 472.10,197.00 471.86,193.97 471.27,191.77 469.73,188.23 469.14,186.03 468.90,183.00 460.00,183.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_2" type="traffic_light" x="460.00" y="240.00" incLanes="J4_3_J4_2.L_0 J4_3_J4_2.L_1 J4_3_J4_2.L_2 J4_3_J4_2.L_3 J5_2_J4_2.L_0 J5_2_J4_2.L_1 J5_2_J4_2.L_2 J5_2_J4_2.L_3 J4_1_J4_2.L_0 J4_1_J4_2.L_1 J4_1_J4_2.L_2 J4_1_J4_2.L_3 J3_2_J4_2.L_0 J3_2_J4_2.L_1 J3_2_J4_2.L_2 J3_2_J4_2.L_3 :J4_2_w1_0 :J4_2_w2_0 :J4_2_w3_0 :J4_2_w0_0" intLanes=":J4_2_16_0 :J4_2_1_0 :J4_2_1_1 :J4_2_17_0 :J4_2_18_0 :J4_2_5_0 :J4_2_5_1 :J4_2_19_0 :J4_2_20_0 :J4_2_9_0 :J4_2_9_1 :J4_2_21_0 :J4_2_22_0 :J4_2_13_0 :J4_2_13_1 :J4_2_23_0 :J4_2_c0_0 :J4_2_c1_0 :J4_2_c2_0 :J4_2_c3_0" shape="447.90,256.60 468.90,256.60 469.76,254.10 470.82,253.22 472.32,252.60 474.25,252.22 476.60,252.10 476.60,231.10 474.10,230.24 473.23,229.17 472.60,227.68 472.23,225.75 472.10,223.40 451.10,223.40 450.24,225.90 449.18,226.78 447.68,227.40 445.75,227.78 443.40,227.90 443.40,248.90 445.90,249.76 446.77,250.83 447.40,252.32 447.77,254.25" radius="4.50">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J4_2_J3_2_bay" type="priority" x="400.00" y="240.00" incLanes="J4_2_J3_2_0 J4_2_J3_2_1 J4_2_J3_2_2" intLanes=":J4_2_J3_2_bay_0_0 :J4_2_J3_2_bay_0_1 :J4_2_J3_2_bay_0_2" shape="407.00,248.90 407.00,240.00 393.00,240.00 393.00,252.10 396.03,251.86 398.23,251.27 401.77,249.73 403.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_2_J4_1_bay" type="priority" x="460.00" y="180.00" incLanes="J4_2_J4_1_0 J4_2_J4_1_1 J4_2_J4_1_2" intLanes=":J4_2_J4_1_bay_0_0 :J4_2_J4_1_bay_0_1 :J4_2_J4_1_bay_0_2" shape="451.10,187.00 460.00,187.00 460.00,173.00 447.90,173.00 448.14,176.03 448.73,178.23 450.27,181.77 450.86,183.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_2_J4_3_bay" type="priority" x="460.00" y="300.00" incLanes="J4_2_J4_3_0 J4_2_J4_3_1 J4_2_J4_3_2" intLanes=":J4_2_J4_3_bay_0_0 :J4_2_J4_3_bay_0_1 :J4_2_J4_3_bay_0_2" shape="460.00,307.00 472.10,307.00 471.86,303.97 471.27,301.77 469.73,298.23 469.14,296.03 468.90,293.00 460.00,293.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_2_J5_2_bay" type="priority" x="520.00" y="240.00" incLanes="J4_2_J5_2_0 J4_2_J5_2_1 J4_2_J5_2_2" intLanes=":J4_2_J5_2_bay_0_0 :J4_2_J5_2_bay_0_1 :J4_2_J5_2_bay_0_2" shape="527.00,240.00 527.00,227.90 523.97,228.14 521.77,228.73 518.23,230.27 516.03,230.86 513.00,231.10 513.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_3" type="traffic_light" x="460.00" y="350.00" incLanes="J4_4_J4_3.L_0 J4_4_J4_3.L_1 J4_4_J4_3.L_2 J4_4_J4_3.L_3 J5_3_J4_3_0 J5_3_J4_3_1 J4_2_J4_3.L_0 J4_2_J4_3.L_1 J4_2_J4_3.L_2 J4_2_J4_3.L_3 J3_3_J4_3_0 J3_3_J4_3_1 :J4_3_w1_0 :J4_3_w2_0 :J4_3_w3_0 :J4_3_w0_0" intLanes=":J4_3_14_0 :J4_3_1_0 :J4_3_1_1 :J4_3_15_0 :J4_3_16_0 :J4_3_5_0 :J4_3_17_0 :J4_3_18_0 :J4_3_8_0 :J4_3_8_1 :J4_3_19_0 :J4_3_20_0 :J4_3_12_0 :J4_3_21_0 :J4_3_c0_0 :J4_3_c1_0 :J4_3_c2_0 :J4_3_c3_0" shape="447.90,359.70 468.90,359.70 469.76,357.20 470.82,356.32 472.32,355.70 474.25,355.32 476.60,355.20 476.60,344.80 474.10,344.30 473.23,343.68 472.60,342.80 472.23,341.68 472.10,340.30 451.10,340.30 450.24,342.80 449.18,343.68 447.68,344.30 445.75,344.68 443.40,344.80 443.40,355.20 445.90,355.70 446.77,356.32 447.40,357.20 447.77,358.32" radius="4.50">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J4_3_J4_2_bay" type="priority" x="460.00" y="290.00" incLanes="J4_3_J4_2_0 J4_3_J4_2_1 J4_3_J4_2_2" intLanes=":J4_3_J4_2_bay_0_0 :J4_3_J4_2_bay_0_1 :J4_3_J4_2_bay_0_2" shape="451.10,297.00 460.00,297.00 460.00,283.00 447.90,283.00 448.14,286.03 448.73,288.23 450.27,291.77 450.86,293.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_3_J4_4_bay" type="priority" x="460.00" y="410.00" incLanes="J4_3_J4_4_0 J4_3_J4_4_1 J4_3_J4_4_2" intLanes=":J4_3_J4_4_bay_0_0 :J4_3_J4_4_bay_0_1 :J4_3_J4_4_bay_0_2" shape="460.00,417.00 472.10,417.00 471.86,413.97 471.27,411.77 469.73,408.23 469.14,406.03 468.90,403.00 460.00,403.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_4" type="traffic_light" x="460.00" y="460.00" incLanes="J4_5_J4_4.L_0 J4_5_J4_4.L_1 J4_5_J4_4.L_2 J4_5_J4_4.L_3 J5_4_J4_4.L_0 J5_4_J4_4.L_1 J5_4_J4_4.L_2 J5_4_J4_4.L_3 J4_3_J4_4.L_0 J4_3_J4_4.L_1 J4_3_J4_4.L_2 J4_3_J4_4.L_3 J3_4_J4_4.L_0 J3_4_J4_4.L_1 J3_4_J4_4.L_2 J3_4_J4_4.L_3 :J4_4_w1_0 :J4_4_w2_0 :J4_4_w3_0 :J4_4_w0_0" intLanes=":J4_4_16_0 :J4_4_1_0 :J4_4_1_1 :J4_4_17_0 :J4_4_18_0 :J4_4_5_0 :J4_4_5_1 :J4_4_19_0 :J4_4_20_0 :J4_4_9_0 :J4_4_9_1 :J4_4_21_0 :J4_4_22_0 :J4_4_13_0 :J4_4_13_1 :J4_4_23_0 :J4_4_c0_0 :J4_4_c1_0 :J4_4_c2_0 :J4_4_c3_0" shape="447.90,476.60 468.90,476.60 469.76,474.10 470.82,473.23 472.32,472.60 474.25,472.23 476.60,472.10 476.60,451.10 474.10,450.24 473.23,449.18 472.60,447.68 472.23,445.75 472.10,443.40 451.10,443.40 450.24,445.90 449.18,446.77 447.68,447.40 445.75,447.77 443.40,447.90 443.40,468.90 445.90,469.76 446.77,470.82 447.40,472.32 447.77,474.25" radius="4.50">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J4_4_J3_4_bay" type="priority" x="400.00" y="460.00" incLanes="J4_4_J3_4_0 J4_4_J3_4_1 J4_4_J3_4_2" intLanes=":J4_4_J3_4_bay_0_0 :J4_4_J3_4_bay_0_1 :J4_4_J3_4_bay_0_2" shape="407.00,468.90 407.00,460.00 393.00,460.00 393.00,472.10 396.03,471.86 398.23,471.27 401.77,469.73 403.97,469.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_4_J4_3_bay" type="priority" x="460.00" y="400.00" incLanes="J4_4_J4_3_0 J4_4_J4_3_1 J4_4_J4_3_2" intLanes=":J4_4_J4_3_bay_0_0 :J4_4_J4_3_bay_0_1 :J4_4_J4_3_bay_0_2" shape="451.10,407.00 460.00,407.00 460.00,393.00 447.90,393.00 448.14,396.03 448.73,398.23 450.27,401.77 450.86,403.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_4_J4_5_bay" type="priority" x="460.00" y="540.00" incLanes="J4_4_J4_5_0 J4_4_J4_5_1 J4_4_J4_5_2" intLanes=":J4_4_J4_5_bay_0_0 :J4_4_J4_5_bay_0_1 :J4_4_J4_5_bay_0_2" shape="460.00,547.00 472.10,547.00 471.86,543.97 471.27,541.77 469.73,538.23 469.14,536.03 468.90,533.00 460.00,533.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_4_J5_4_bay" type="priority" x="520.00" y="460.00" incLanes="J4_4_J5_4_0 J4_4_J5_4_1 J4_4_J5_4_2" intLanes=":J4_4_J5_4_bay_0_0 :J4_4_J5_4_bay_0_1 :J4_4_J5_4_bay_0_2" shape="527.00,460.00 527.00,447.90 523.97,448.14 521.77,448.73 518.23,450.27 516.03,450.86 513.00,451.10 513.00,460.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_5" type="traffic_light" x="460.00" y="590.00" incLanes="J5_5_J4_5.L_0 J5_5_J4_5.L_1 J5_5_J4_5.L_2 J5_5_J4_5.L_3 J4_4_J4_5.L_0 J4_4_J4_5.L_1 J4_4_J4_5.L_2 J4_4_J4_5.L_3 J3_5_J4_5_0 J3_5_J4_5_1 J3_5_J4_5_2 :J4_5_w1_0 :J4_5_w2_0 :J4_5_w0_0" intLanes=":J4_5_0_0 :J4_5_0_1 :J4_5_8_0 :J4_5_9_0 :J4_5_10_0 :J4_5_11_0 :J4_5_6_0 :J4_5_6_1 :J4_5_c0_0 :J4_5_c1_0 :J4_5_c2_0" shape="476.60,602.10 476.60,581.10 474.10,580.60 473.23,579.98 472.60,579.10 472.23,577.98 472.10,576.60 451.10,576.60 450.60,579.10 449.98,579.98 449.10,580.60 447.98,580.98 446.60,581.10 446.60,598.90 453.01,599.14 457.73,599.73 465.47,601.27 470.19,601.86" radius="4.50">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111010000" foes="01111010000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J4_5_J3_5_bay" type="priority" x="400.00" y="590.00" incLanes="J4_5_J3_5_0 J4_5_J3_5_1 J4_5_J3_5_2" intLanes=":J4_5_J3_5_bay_0_0 :J4_5_J3_5_bay_0_1 :J4_5_J3_5_bay_0_2" shape="407.00,598.90 407.00,590.00 393.00,590.00 393.00,602.10 396.03,601.86 398.23,601.27 401.77,599.73 403.97,599.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_5_J4_4_bay" type="priority" x="460.00" y="510.00" incLanes="J4_5_J4_4_0 J4_5_J4_4_1 J4_5_J4_4_2" intLanes=":J4_5_J4_4_bay_0_0 :J4_5_J4_4_bay_0_1 :J4_5_J4_4_bay_0_2" shape="451.10,517.00 460.00,517.00 460.00,503.00 447.90,503.00 448.14,506.03 448.73,508.23 450.27,511.77 450.86,513.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_0" type="priority_stop" x="570.00" y="0.00" incLanes="J5_1_J5_0_0 J5_1_J5_0_1 J6_0_J5_0_0 J6_0_J5_0_1 J6_0_J5_0_2 J4_0_J5_0_0 J4_0_J5_0_1 J4_0_J5_0_2 :J5_0_w1_0 :J5_0_w2_0 :J5_0_w0_0" intLanes=":J5_0_0_0 :J5_0_1_0 :J5_0_8_0 :J5_0_3_0 :J5_0_3_1 :J5_0_5_0 :J5_0_5_1 :J5_0_9_0 :J5_0_c0_0 :J5_0_c1_0 :J5_0_c2_0" shape="564.80,13.40 575.20,13.40 575.70,10.90 576.33,10.03 577.20,9.40 578.33,9.03 579.70,8.90 579.70,-8.90 560.30,-8.90 560.30,8.90 562.80,9.40 563.67,10.02 564.30,10.90 564.67,12.02" radius="4.50">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011100" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="J5_1" type="allway_stop" x="570.00" y="130.00" incLanes="J5_2_J5_1_0 J5_2_J5_1_1 J6_1_J5_1_0 J6_1_J5_1_1 J5_0_J5_1_0 J5_0_J5_1_1 J4_1_J5_1_0 J4_1_J5_1_1 :J5_1_w1_0 :J5_1_w2_0 :J5_1_w3_0 :J5_1_w0_0" intLanes=":J5_1_0_0 :J5_1_1_0 :J5_1_2_0 :J5_1_3_0 :J5_1_4_0 :J5_1_5_0 :J5_1_6_0 :J5_1_7_0 :J5_1_8_0 :J5_1_9_0 :J5_1_10_0 :J5_1_11_0 :J5_1_c0_0 :J5_1_c1_0 :J5_1_c2_0 :J5_1_c3_0" shape="564.80,140.20 575.20,140.20 575.76,137.42 576.45,136.45 577.42,135.76 578.67,135.34 580.20,135.20 580.20,124.80 577.42,124.24 576.45,123.55 575.76,122.58 575.34,121.33 575.20,119.80 564.80,119.80 564.24,122.58 563.55,123.55 562.58,124.24 561.33,124.66 559.80,124.80 559.80,135.20 562.58,135.76 563.55,136.45 564.24,137.42 564.66,138.67" radius="5.00">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J5_2" type="traffic_light" x="570.00" y="240.00" incLanes="J5_3_J5_2_0 J5_3_J5_2_1 J6_2_J5_2.L_0 J6_2_J5_2.L_1 J6_2_J5_2.L_2 J6_2_J5_2.L_3 J5_1_J5_2_0 J5_1_J5_2_1 J4_2_J5_2.L_0 J4_2_J5_2.L_1 J4_2_J5_2.L_2 J4_2_J5_2.L_3 :J5_2_w1_0 :J5_2_w2_0 :J5_2_w3_0 :J5_2_w0_0" intLanes=":J5_2_14_0 :J5_2_1_0 :J5_2_15_0 :J5_2_16_0 :J5_2_4_0 :J5_2_4_1 :J5_2_17_0 :J5_2_18_0 :J5_2_8_0 :J5_2_19_0 :J5_2_20_0 :J5_2_11_0 :J5_2_11_1 :J5_2_21_0 :J5_2_c0_0 :J5_2_c1_0 :J5_2_c2_0 :J5_2_c3_0" shape="564.80,256.60 575.20,256.60 575.70,254.10 576.33,253.23 577.20,252.60 578.33,252.22 579.70,252.10 579.70,231.10 577.20,230.24 576.33,229.17 575.70,227.68 575.33,225.75 575.20,223.40 564.80,223.40 564.30,225.90 563.67,226.77 562.80,227.40 561.67,227.77 560.30,227.90 560.30,248.90 562.80,249.76 563.67,250.83 564.30,252.32 564.67,254.25" radius="4.50">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J5_2_J4_2_bay" type="priority" x="510.00" y="240.00" incLanes="J5_2_J4_2_0 J5_2_J4_2_1 J5_2_J4_2_2" intLanes=":J5_2_J4_2_bay_0_0 :J5_2_J4_2_bay_0_1 :J5_2_J4_2_bay_0_2" shape="517.00,248.90 517.00,240.00 503.00,240.00 503.00,252.10 506.03,251.86 508.23,251.27 511.77,249.73 513.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_2_J6_2_bay" type="priority" x="630.00" y="240.00" incLanes="J5_2_J6_2_0 J5_2_J6_2_1 J5_2_J6_2_2" intLanes=":J5_2_J6_2_bay_0_0 :J5_2_J6_2_bay_0_1 :J5_2_J6_2_bay_0_2" shape="637.00,240.00 637.00,227.90 633.97,228.14 631.77,228.73 628.23,230.27 626.03,230.86 623.00,231.10 623.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_3" type="traffic_light" x="570.00" y="350.00" incLanes="J5_4_J5_3_0 J5_4_J5_3_1 J6_3_J5_3_0 J6_3_J5_3_1 J5_2_J5_3_0 J5_2_J5_3_1 J4_3_J5_3_0 J4_3_J5_3_1 :J5_3_w1_0 :J5_3_w2_0 :J5_3_w3_0 :J5_3_w0_0" intLanes=":J5_3_12_0 :J5_3_1_0 :J5_3_13_0 :J5_3_14_0 :J5_3_4_0 :J5_3_15_0 :J5_3_16_0 :J5_3_7_0 :J5_3_17_0 :J5_3_18_0 :J5_3_10_0 :J5_3_19_0 :J5_3_c0_0 :J5_3_c1_0 :J5_3_c2_0 :J5_3_c3_0" shape="564.80,360.20 575.20,360.20 575.76,357.42 576.45,356.45 577.42,355.76 578.67,355.34 580.20,355.20 580.20,344.80 577.42,344.24 576.45,343.55 575.76,342.58 575.34,341.33 575.20,339.80 564.80,339.80 564.24,342.58 563.55,343.55 562.58,344.24 561.33,344.66 559.80,344.80 559.80,355.20 562.58,355.76 563.55,356.45 564.24,357.42 564.66,358.67" radius="5.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J5_4" type="traffic_light" x="570.00" y="460.00" incLanes="J5_5_J5_4_0 J5_5_J5_4_1 J6_4_J5_4.L_0 J6_4_J5_4.L_1 J6_4_J5_4.L_2 J6_4_J5_4.L_3 J5_3_J5_4_0 J5_3_J5_4_1 J4_4_J5_4.L_0 J4_4_J5_4.L_1 J4_4_J5_4.L_2 J4_4_J5_4.L_3 :J5_4_w1_0 :J5_4_w2_0 :J5_4_w3_0 :J5_4_w0_0" intLanes=":J5_4_14_0 :J5_4_1_0 :J5_4_15_0 :J5_4_16_0 :J5_4_4_0 :J5_4_4_1 :J5_4_17_0 :J5_4_18_0 :J5_4_8_0 :J5_4_19_0 :J5_4_20_0 :J5_4_11_0 :J5_4_11_1 :J5_4_21_0 :J5_4_c0_0 :J5_4_c1_0 :J5_4_c2_0 :J5_4_c3_0" shape="564.80,476.60 575.20,476.60 575.70,474.10 576.33,473.23 577.20,472.60 578.33,472.23 579.70,472.10 579.70,451.10 577.20,450.24 576.33,449.18 575.70,447.68 575.33,445.75 575.20,443.40 564.80,443.40 564.30,445.90 563.67,446.77 562.80,447.40 561.67,447.77 560.30,447.90 560.30,468.90 562.80,469.76 563.67,470.82 564.30,472.32 564.67,474.25" radius="4.50">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J5_4_J4_4_bay" type="priority" x="510.00" y="460.00" incLanes="J5_4_J4_4_0 J5_4_J4_4_1 J5_4_J4_4_2" intLanes=":J5_4_J4_4_bay_0_0 :J5_4_J4_4_bay_0_1 :J5_4_J4_4_bay_0_2" shape="517.00,468.90 517.00,460.00 503.00,460.00 503.00,472.10 506.03,471.86 508.23,471.27 511.77,469.73 513.97,469.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_4_J6_4_bay" type="priority" x="630.00" y="460.00" incLanes="J5_4_J6_4_0 J5_4_J6_4_1 J5_4_J6_4_2" intLanes=":J5_4_J6_4_bay_0_0 :J5_4_J6_4_bay_0_1 :J5_4_J6_4_bay_0_2" shape="637.00,460.00 637.00,447.90 633.97,448.14 631.77,448.73 628.23,450.27 626.03,450.86 623.00,451.10 623.00,460.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_5" type="priority_stop" x="570.00" y="590.00" incLanes="J6_5_J5_5_0 J6_5_J5_5_1 J6_5_J5_5_2 J5_4_J5_5_0 J5_4_J5_5_1 J4_5_J5_5_0 J4_5_J5_5_1 J4_5_J5_5_2 :J5_5_w1_0 :J5_5_w2_0 :J5_5_w0_0" intLanes=":J5_5_0_0 :J5_5_0_1 :J5_5_8_0 :J5_5_3_0 :J5_5_4_0 :J5_5_9_0 :J5_5_6_0 :J5_5_6_1 :J5_5_c0_0 :J5_5_c1_0 :J5_5_c2_0" shape="579.70,598.90 579.70,581.10 577.20,580.60 576.33,579.98 575.70,579.10 575.33,577.98 575.20,576.60 564.80,576.60 564.30,579.10 563.67,579.98 562.80,580.60 561.67,580.98 560.30,581.10 560.30,598.90" radius="4.50">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="J5_5_J4_5_bay" type="priority" x="510.00" y="590.00" incLanes="J5_5_J4_5_0 J5_5_J4_5_1 J5_5_J4_5_2" intLanes=":J5_5_J4_5_bay_0_0 :J5_5_J4_5_bay_0_1 :J5_5_J4_5_bay_0_2" shape="517.00,598.90 517.00,590.00 503.00,590.00 503.00,602.10 506.03,601.86 508.23,601.27 511.77,599.73 513.97,599.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6_0" type="priority" x="680.00" y="0.00" incLanes="J6_1_J6_0_0 J6_1_J6_0_1 J6_1_J6_0_2 J5_0_J6_0_0 J5_0_J6_0_1 J5_0_J6_0_2 :J6_0_w1_0" intLanes=":J6_0_0_0 :J6_0_0_1 :J6_0_2_0 :J6_0_2_1 :J6_0_c0_0" shape="671.10,8.90 688.90,8.90 688.41,3.46 686.92,-0.99 684.45,-4.45 680.99,-6.92 676.54,-8.41 671.10,-8.90" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="J6_1" type="priority_stop" x="680.00" y="130.00" incLanes="J6_2_J6_1_0 J6_2_J6_1_1 J6_2_J6_1_2 J6_0_J6_1_0 J6_0_J6_1_1 J6_0_J6_1_2 J5_1_J6_1_0 J5_1_J6_1_1 :J6_1_w1_0 :J6_1_w2_0 :J6_1_w0_0" intLanes=":J6_1_8_0 :J6_1_1_0 :J6_1_1_1 :J6_1_3_0 :J6_1_3_1 :J6_1_9_0 :J6_1_6_0 :J6_1_7_0 :J6_1_c0_0 :J6_1_c1_0 :J6_1_c2_0" shape="671.10,139.70 688.90,139.70 688.90,120.30 671.10,120.30 670.60,122.80 669.98,123.67 669.10,124.30 667.98,124.67 666.60,124.80 666.60,135.20 669.10,135.70 669.98,136.32 670.60,137.20 670.98,138.32" radius="4.50">
        <request index="0"  response="10000000000" foes="10100100000" cont="1"/>
        <request index="1"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="3"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="5"  response="10000000111" foes="11010000111" cont="1"/>
        <request index="6"  response="01000000110" foes="11000000110" cont="0"/>
        <request index="7"  response="00100111110" foes="10100111110" cont="0"/>
        <request index="8"  response="00000011111" foes="00010011111" cont="0"/>
        <request index="9"  response="00000111110" foes="00001111110" cont="0"/>
        <request index="10" response="00011000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="J6_1_J6_2_bay" type="priority" x="680.00" y="190.00" incLanes="J6_1_J6_2_0 J6_1_J6_2_1 J6_1_J6_2_2" intLanes=":J6_1_J6_2_bay_0_0 :J6_1_J6_2_bay_0_1 :J6_1_J6_2_bay_0_2" shape="680.00,197.00 692.10,197.00 691.86,193.97 691.27,191.77 689.73,188.23 689.14,186.03 688.90,183.00 680.00,183.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6_2" type="traffic_light" x="680.00" y="240.00" incLanes="J6_3_J6_2_0 J6_3_J6_2_1 J6_3_J6_2_2 J6_1_J6_2.L_0 J6_1_J6_2.L_1 J6_1_J6_2.L_2 J6_1_J6_2.L_3 J5_2_J6_2.L_0 J5_2_J6_2.L_1 J5_2_J6_2.L_2 J5_2_J6_2.L_3 :J6_2_w1_0 :J6_2_w2_0 :J6_2_w0_0" intLanes=":J6_2_8_0 :J6_2_1_0 :J6_2_1_1 :J6_2_3_0 :J6_2_3_1 :J6_2_9_0 :J6_2_10_0 :J6_2_11_0 :J6_2_c0_0 :J6_2_c1_0 :J6_2_c2_0" shape="671.10,253.40 688.90,253.40 689.14,246.99 689.73,242.27 691.27,234.53 691.86,229.81 692.10,223.40 671.10,223.40 670.60,225.90 669.98,226.78 669.10,227.40 667.98,227.78 666.60,227.90 666.60,248.90 669.10,249.40 669.98,250.03 670.60,250.90 670.98,252.03" radius="4.50">
        <request index="0"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="1"  response="01111000000" foes="01111100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="0"/>
        <request index="3"  response="01100000000" foes="01110000000" cont="0"/>
        <request index="4"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="5"  response="11010000110" foes="11010000110" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100111110" foes="10100111110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010011111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="J6_2_J5_2_bay" type="priority" x="620.00" y="240.00" incLanes="J6_2_J5_2_0 J6_2_J5_2_1 J6_2_J5_2_2" intLanes=":J6_2_J5_2_bay_0_0 :J6_2_J5_2_bay_0_1 :J6_2_J5_2_bay_0_2" shape="627.00,248.90 627.00,240.00 613.00,240.00 613.00,252.10 616.03,251.86 618.23,251.27 621.77,249.73 623.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6_3" type="priority_stop" x="680.00" y="350.00" incLanes="J6_4_J6_3_0 J6_4_J6_3_1 J6_4_J6_3_2 J6_2_J6_3_0 J6_2_J6_3_1 J6_2_J6_3_2 J5_3_J6_3_0 J5_3_J6_3_1 :J6_3_w1_0 :J6_3_w2_0 :J6_3_w0_0" intLanes=":J6_3_8_0 :J6_3_1_0 :J6_3_1_1 :J6_3_3_0 :J6_3_3_1 :J6_3_9_0 :J6_3_6_0 :J6_3_7_0 :J6_3_c0_0 :J6_3_c1_0 :J6_3_c2_0" shape="671.10,359.70 688.90,359.70 688.90,340.30 671.10,340.30 670.60,342.80 669.98,343.68 669.10,344.30 667.98,344.68 666.60,344.80 666.60,355.20 669.10,355.70 669.98,356.32 670.60,357.20 670.98,358.32" radius="4.50">
        <request index="0"  response="10000000000" foes="10100100000" cont="1"/>
        <request index="1"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111100000" cont="0"/>
        <request index="3"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="5"  response="10000000111" foes="11010000111" cont="1"/>
        <request index="6"  response="01000000110" foes="11000000110" cont="0"/>
        <request index="7"  response="00100111110" foes="10100111110" cont="0"/>
        <request index="8"  response="00000011111" foes="00010011111" cont="0"/>
        <request index="9"  response="00000111110" foes="00001111110" cont="0"/>
        <request index="10" response="00011000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="J6_3_J6_4_bay" type="priority" x="680.00" y="410.00" incLanes="J6_3_J6_4_0 J6_3_J6_4_1 J6_3_J6_4_2" intLanes=":J6_3_J6_4_bay_0_0 :J6_3_J6_4_bay_0_1 :J6_3_J6_4_bay_0_2" shape="680.00,417.00 692.10,417.00 691.86,413.97 691.27,411.77 689.73,408.23 689.14,406.03 688.90,403.00 680.00,403.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6_4" type="traffic_light" x="680.00" y="460.00" incLanes="J6_5_J6_4_0 J6_5_J6_4_1 J6_5_J6_4_2 J6_3_J6_4.L_0 J6_3_J6_4.L_1 J6_3_J6_4.L_2 J6_3_J6_4.L_3 J5_4_J6_4.L_0 J5_4_J6_4.L_1 J5_4_J6_4.L_2 J5_4_J6_4.L_3 :J6_4_w1_0 :J6_4_w2_0 :J6_4_w0_0" intLanes=":J6_4_8_0 :J6_4_1_0 :J6_4_1_1 :J6_4_3_0 :J6_4_3_1 :J6_4_9_0 :J6_4_10_0 :J6_4_11_0 :J6_4_c0_0 :J6_4_c1_0 :J6_4_c2_0" shape="671.10,473.40 688.90,473.40 689.14,466.99 689.73,462.27 691.27,454.53 691.86,449.81 692.10,443.40 671.10,443.40 670.60,445.90 669.98,446.77 669.10,447.40 667.98,447.77 666.60,447.90 666.60,468.90 669.10,469.40 669.98,470.02 670.60,470.90 670.98,472.02" radius="4.50">
        <request index="0"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="1"  response="01111000000" foes="01111100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="0"/>
        <request index="3"  response="01100000000" foes="01110000000" cont="0"/>
        <request index="4"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="5"  response="11010000110" foes="11010000110" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100111110" foes="10100111110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010011111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011100001" cont="0"/>
    </junction>
    <junction id="J6_4_J5_4_bay" type="priority" x="620.00" y="460.00" incLanes="J6_4_J5_4_0 J6_4_J5_4_1 J6_4_J5_4_2" intLanes=":J6_4_J5_4_bay_0_0 :J6_4_J5_4_bay_0_1 :J6_4_J5_4_bay_0_2" shape="627.00,468.90 627.00,460.00 613.00,460.00 613.00,472.10 616.03,471.86 618.23,471.27 621.77,469.73 623.97,469.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6_5" type="priority" x="680.00" y="590.00" incLanes="J6_4_J6_5_0 J6_4_J6_5_1 J6_4_J6_5_2 J5_5_J6_5_0 J5_5_J6_5_1 J5_5_J6_5_2 :J6_5_w1_0" intLanes=":J6_5_0_0 :J6_5_0_1 :J6_5_4_0 :J6_5_4_1 :J6_5_c0_0" shape="688.90,581.10 671.10,581.10 671.10,598.90 676.54,598.41 680.99,596.92 684.45,594.45 686.92,590.99 688.41,586.54" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>

    <junction id=":EL_north_T_8_0" type="internal" x="291.74" y="590.89" incLanes=":EL_north_T_2_0 J2_5_EL_north_T_1 J2_5_EL_north_T_2" intLanes=":EL_north_T_4_0 :EL_north_T_6_0 :EL_north_T_6_1 :EL_north_T_c0_0 :EL_north_T_c1_0"/>
    <junction id=":EL_north_T_9_0" type="internal" x="279.72" y="580.59" incLanes=":EL_north_T_5_0" intLanes=":EL_north_T_c1_0 :EL_north_T_c2_0"/>
    <junction id=":EL_south_T_8_0" type="internal" x="290.28" y="9.41" incLanes=":EL_south_T_2_0" intLanes=":EL_south_T_c0_0 :EL_south_T_c1_0"/>
    <junction id=":EL_south_T_9_0" type="internal" x="278.26" y="-0.89" incLanes=":EL_south_T_7_0 J3_0_EL_south_T_1 J3_0_EL_south_T_2" intLanes=":EL_south_T_1_0 :EL_south_T_3_0 :EL_south_T_3_1 :EL_south_T_c0_0 :EL_south_T_c2_0"/>
    <junction id=":J0_0_4_0" type="internal" x="8.20" y="4.90" incLanes=":J0_0_2_0" intLanes=":J0_0_c0_0"/>
    <junction id=":J0_0_4_1" type="internal" x="2.54" y="4.90" incLanes=":J0_0_2_1" intLanes=":J0_0_c0_0"/>
    <junction id=":J0_1_8_0" type="internal" x="-0.88" y="135.93" incLanes=":J0_1_2_0 J0_0_J0_1_1 J0_0_J0_1_2" intLanes=":J0_1_4_0 :J0_1_5_0 :J0_1_6_0 :J0_1_6_1 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_9_0" type="internal" x="9.40" y="127.76" incLanes=":J0_1_5_0" intLanes=":J0_1_2_0 :J0_1_c1_0 :J0_1_c2_0"/>
    <junction id=":J0_2_8_0" type="internal" x="-0.89" y="250.60" incLanes=":J0_2_2_0 J0_1_J0_2_1 J0_1_J0_2_2" intLanes=":J0_2_4_0 :J0_2_6_0 :J0_2_6_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_9_0" type="internal" x="5.48" y="252.60" incLanes=":J0_2_3_0" intLanes=":J0_2_6_0 :J0_2_6_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_10_0" type="internal" x="-1.03" y="230.60" incLanes=":J0_2_4_0" intLanes=":J0_2_0_0 :J0_2_0_1 :J0_2_2_0 :J0_2_6_0 :J0_2_6_1 :J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J0_2_11_0" type="internal" x="9.40" y="234.52" incLanes=":J0_2_5_0" intLanes=":J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J0_3_8_0" type="internal" x="-0.88" y="355.93" incLanes=":J0_3_2_0 J0_2_J0_3_1 J0_2_J0_3_2" intLanes=":J0_3_4_0 :J0_3_5_0 :J0_3_6_0 :J0_3_6_1 :J0_3_c0_0 :J0_3_c1_0"/>
    <junction id=":J0_3_9_0" type="internal" x="9.40" y="347.76" incLanes=":J0_3_5_0" intLanes=":J0_3_2_0 :J0_3_c1_0 :J0_3_c2_0"/>
    <junction id=":J0_4_8_0" type="internal" x="-0.89" y="470.60" incLanes=":J0_4_2_0 J0_3_J0_4_1 J0_3_J0_4_2" intLanes=":J0_4_4_0 :J0_4_6_0 :J0_4_6_1 :J0_4_c0_0 :J0_4_c1_0"/>
    <junction id=":J0_4_9_0" type="internal" x="5.48" y="472.60" incLanes=":J0_4_3_0" intLanes=":J0_4_6_0 :J0_4_6_1 :J0_4_c0_0 :J0_4_c1_0"/>
    <junction id=":J0_4_10_0" type="internal" x="-1.03" y="450.60" incLanes=":J0_4_4_0" intLanes=":J0_4_0_0 :J0_4_0_1 :J0_4_2_0 :J0_4_6_0 :J0_4_6_1 :J0_4_c1_0 :J0_4_c2_0"/>
    <junction id=":J0_4_11_0" type="internal" x="9.40" y="454.52" incLanes=":J0_4_5_0" intLanes=":J0_4_c1_0 :J0_4_c2_0"/>
    <junction id=":J0_5_4_0" type="internal" x="4.90" y="581.80" incLanes=":J0_5_2_0" intLanes=":J0_5_c0_0"/>
    <junction id=":J0_5_4_1" type="internal" x="4.90" y="587.46" incLanes=":J0_5_2_1" intLanes=":J0_5_c0_0"/>
    <junction id=":J1_0_8_0" type="internal" x="112.24" y="9.40" incLanes=":J1_0_2_0" intLanes=":J1_0_7_0 :J1_0_c0_0 :J1_0_c1_0"/>
    <junction id=":J1_0_9_0" type="internal" x="104.07" y="-0.88" incLanes=":J1_0_7_0 J2_0_J1_0_1 J2_0_J1_0_2" intLanes=":J1_0_1_0 :J1_0_2_0 :J1_0_3_0 :J1_0_3_1 :J1_0_c0_0 :J1_0_c2_0"/>
    <junction id=":J1_2_14_0" type="internal" x="104.30" y="245.94" incLanes=":J1_2_0_0" intLanes=":J1_2_4_0 :J1_2_4_1 :J1_2_9_0 :J1_2_c0_0 :J1_2_c3_0"/>
    <junction id=":J1_2_15_0" type="internal" x="109.11" y="248.64" incLanes=":J1_2_2_0 J1_1_J1_2_1" intLanes=":J1_2_4_0 :J1_2_4_1 :J1_2_6_0 :J1_2_7_0 :J1_2_8_0 :J1_2_11_0 :J1_2_11_1 :J1_2_13_0 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_16_0" type="internal" x="112.24" y="252.60" incLanes=":J1_2_3_0" intLanes=":J1_2_8_0 :J1_2_13_0 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_17_0" type="internal" x="114.96" y="240.51" incLanes=":J1_2_6_0 J0_2_J1_2.L_1 J0_2_J1_2.L_2" intLanes=":J1_2_1_0 :J1_2_2_0 :J1_2_8_0 :J1_2_9_0 :J1_2_10_0 :J1_2_11_0 :J1_2_11_1 :J1_2_c1_0 :J1_2_c2_0"/>
    <junction id=":J1_2_18_0" type="internal" x="115.70" y="234.06" incLanes=":J1_2_7_0" intLanes=":J1_2_2_0 :J1_2_11_0 :J1_2_11_1 :J1_2_c1_0 :J1_2_c2_0"/>
    <junction id=":J1_2_19_0" type="internal" x="110.89" y="231.36" incLanes=":J1_2_9_0 J1_3_J1_2_1" intLanes=":J1_2_0_0 :J1_2_1_0 :J1_2_4_0 :J1_2_4_1 :J1_2_6_0 :J1_2_11_0 :J1_2_11_1 :J1_2_13_0 :J1_2_c2_0 :J1_2_c3_0"/>
    <junction id=":J1_2_20_0" type="internal" x="107.76" y="227.40" incLanes=":J1_2_10_0" intLanes=":J1_2_1_0 :J1_2_6_0 :J1_2_c2_0 :J1_2_c3_0"/>
    <junction id=":J1_2_21_0" type="internal" x="105.04" y="239.49" incLanes=":J1_2_13_0 J2_2_J1_2.L_1 J2_2_J1_2.L_2" intLanes=":J1_2_1_0 :J1_2_2_0 :J1_2_3_0 :J1_2_4_0 :J1_2_4_1 :J1_2_8_0 :J1_2_9_0 :J1_2_c0_0 :J1_2_c3_0"/>
    <junction id=":J1_4_14_0" type="internal" x="104.30" y="465.94" incLanes=":J1_4_0_0" intLanes=":J1_4_4_0 :J1_4_4_1 :J1_4_9_0 :J1_4_c0_0 :J1_4_c3_0"/>
    <junction id=":J1_4_15_0" type="internal" x="109.11" y="468.64" incLanes=":J1_4_2_0 J1_3_J1_4_1" intLanes=":J1_4_4_0 :J1_4_4_1 :J1_4_6_0 :J1_4_7_0 :J1_4_8_0 :J1_4_11_0 :J1_4_11_1 :J1_4_13_0 :J1_4_c0_0 :J1_4_c1_0"/>
    <junction id=":J1_4_16_0" type="internal" x="112.24" y="472.60" incLanes=":J1_4_3_0" intLanes=":J1_4_8_0 :J1_4_13_0 :J1_4_c0_0 :J1_4_c1_0"/>
    <junction id=":J1_4_17_0" type="internal" x="114.96" y="460.51" incLanes=":J1_4_6_0 J0_4_J1_4.L_1 J0_4_J1_4.L_2" intLanes=":J1_4_1_0 :J1_4_2_0 :J1_4_8_0 :J1_4_9_0 :J1_4_10_0 :J1_4_11_0 :J1_4_11_1 :J1_4_c1_0 :J1_4_c2_0"/>
    <junction id=":J1_4_18_0" type="internal" x="115.70" y="454.06" incLanes=":J1_4_7_0" intLanes=":J1_4_2_0 :J1_4_11_0 :J1_4_11_1 :J1_4_c1_0 :J1_4_c2_0"/>
    <junction id=":J1_4_19_0" type="internal" x="110.89" y="451.36" incLanes=":J1_4_9_0 J1_5_J1_4_1" intLanes=":J1_4_0_0 :J1_4_1_0 :J1_4_4_0 :J1_4_4_1 :J1_4_6_0 :J1_4_11_0 :J1_4_11_1 :J1_4_13_0 :J1_4_c2_0 :J1_4_c3_0"/>
    <junction id=":J1_4_20_0" type="internal" x="107.76" y="447.40" incLanes=":J1_4_10_0" intLanes=":J1_4_1_0 :J1_4_6_0 :J1_4_c2_0 :J1_4_c3_0"/>
    <junction id=":J1_4_21_0" type="internal" x="105.04" y="459.49" incLanes=":J1_4_13_0 J2_4_J1_4.L_1 J2_4_J1_4.L_2" intLanes=":J1_4_1_0 :J1_4_2_0 :J1_4_3_0 :J1_4_4_0 :J1_4_4_1 :J1_4_8_0 :J1_4_9_0 :J1_4_c0_0 :J1_4_c3_0"/>
    <junction id=":J1_5_8_0" type="internal" x="115.93" y="590.88" incLanes=":J1_5_2_0 J0_5_J1_5_1 J0_5_J1_5_2" intLanes=":J1_5_4_0 :J1_5_5_0 :J1_5_6_0 :J1_5_6_1 :J1_5_c0_0 :J1_5_c1_0"/>
    <junction id=":J1_5_9_0" type="internal" x="107.76" y="580.60" incLanes=":J1_5_5_0" intLanes=":J1_5_2_0 :J1_5_c1_0 :J1_5_c2_0"/>
    <junction id=":J2_0_8_0" type="internal" x="207.40" y="5.48" incLanes=":J2_0_0_0" intLanes=":J2_0_3_0 :J2_0_3_1 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_0_9_0" type="internal" x="229.40" y="-1.03" incLanes=":J2_0_1_0" intLanes=":J2_0_3_0 :J2_0_3_1 :J2_0_5_0 :J2_0_5_1 :J2_0_7_0 :J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_10_0" type="internal" x="225.48" y="9.40" incLanes=":J2_0_2_0" intLanes=":J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_11_0" type="internal" x="209.40" y="-0.89" incLanes=":J2_0_7_0 EL_south_T_J2_0_1 EL_south_T_J2_0_2" intLanes=":J2_0_1_0 :J2_0_3_0 :J2_0_3_1 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_1_14_0" type="internal" x="207.40" y="132.24" incLanes=":J2_1_0_0" intLanes=":J2_1_5_0 :J2_1_10_0 :J2_1_c0_0 :J2_1_c3_0"/>
    <junction id=":J2_1_15_0" type="internal" x="219.49" y="134.96" incLanes=":J2_1_3_0 J2_0_J2_1.L_1 J2_0_J2_1.L_2" intLanes=":J2_1_5_0 :J2_1_6_0 :J2_1_7_0 :J2_1_8_0 :J2_1_8_1 :J2_1_12_0 :J2_1_13_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_16_0" type="internal" x="225.94" y="135.70" incLanes=":J2_1_4_0" intLanes=":J2_1_8_0 :J2_1_8_1 :J2_1_13_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_17_0" type="internal" x="228.64" y="130.89" incLanes=":J2_1_6_0 J1_1_J2_1_1" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_3_0 :J2_1_8_0 :J2_1_8_1 :J2_1_10_0 :J2_1_11_0 :J2_1_12_0 :J2_1_c1_0 :J2_1_c2_0"/>
    <junction id=":J2_1_18_0" type="internal" x="232.60" y="127.76" incLanes=":J2_1_7_0" intLanes=":J2_1_3_0 :J2_1_12_0 :J2_1_c1_0 :J2_1_c2_0"/>
    <junction id=":J2_1_19_0" type="internal" x="220.51" y="125.04" incLanes=":J2_1_10_0 J2_2_J2_1.L_1 J2_2_J2_1.L_2" intLanes=":J2_1_0_0 :J2_1_1_0 :J2_1_1_1 :J2_1_5_0 :J2_1_6_0 :J2_1_12_0 :J2_1_13_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_20_0" type="internal" x="214.06" y="124.30" incLanes=":J2_1_11_0" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_6_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_21_0" type="internal" x="211.36" y="129.11" incLanes=":J2_1_13_0 J3_1_J2_1_1" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_3_0 :J2_1_4_0 :J2_1_5_0 :J2_1_8_0 :J2_1_8_1 :J2_1_10_0 :J2_1_c0_0 :J2_1_c3_0"/>
    <junction id=":J2_2_16_0" type="internal" x="207.40" y="245.73" incLanes=":J2_2_0_0" intLanes=":J2_2_5_0 :J2_2_5_1 :J2_2_11_0 :J2_2_c0_0 :J2_2_c3_0"/>
    <junction id=":J2_2_17_0" type="internal" x="219.52" y="248.79" incLanes=":J2_2_3_0 J2_1_J2_2.L_1 J2_1_J2_2.L_2" intLanes=":J2_2_5_0 :J2_2_5_1 :J2_2_7_0 :J2_2_8_0 :J2_2_9_0 :J2_2_9_1 :J2_2_13_0 :J2_2_13_1 :J2_2_15_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_18_0" type="internal" x="225.73" y="252.60" incLanes=":J2_2_4_0" intLanes=":J2_2_9_0 :J2_2_9_1 :J2_2_15_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_19_0" type="internal" x="228.79" y="240.48" incLanes=":J2_2_7_0 J1_2_J2_2.L_1 J1_2_J2_2.L_2" intLanes=":J2_2_1_0 :J2_2_1_1 :J2_2_3_0 :J2_2_9_0 :J2_2_9_1 :J2_2_11_0 :J2_2_12_0 :J2_2_13_0 :J2_2_13_1 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_2_20_0" type="internal" x="232.60" y="234.27" incLanes=":J2_2_8_0" intLanes=":J2_2_3_0 :J2_2_13_0 :J2_2_13_1 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_2_21_0" type="internal" x="220.48" y="231.21" incLanes=":J2_2_11_0 J2_3_J2_2.L_1 J2_3_J2_2.L_2" intLanes=":J2_2_0_0 :J2_2_1_0 :J2_2_1_1 :J2_2_5_0 :J2_2_5_1 :J2_2_7_0 :J2_2_13_0 :J2_2_13_1 :J2_2_15_0 :J2_2_c2_0 :J2_2_c3_0"/>
    <junction id=":J2_2_22_0" type="internal" x="214.27" y="227.40" incLanes=":J2_2_12_0" intLanes=":J2_2_1_0 :J2_2_1_1 :J2_2_7_0 :J2_2_c2_0 :J2_2_c3_0"/>
    <junction id=":J2_2_23_0" type="internal" x="211.21" y="239.52" incLanes=":J2_2_15_0 J3_2_J2_2.L_1 J3_2_J2_2.L_2" intLanes=":J2_2_1_0 :J2_2_1_1 :J2_2_3_0 :J2_2_4_0 :J2_2_5_0 :J2_2_5_1 :J2_2_9_0 :J2_2_9_1 :J2_2_11_0 :J2_2_c0_0 :J2_2_c3_0"/>
    <junction id=":J2_3_14_0" type="internal" x="207.40" y="352.24" incLanes=":J2_3_0_0" intLanes=":J2_3_5_0 :J2_3_10_0 :J2_3_c0_0 :J2_3_c3_0"/>
    <junction id=":J2_3_15_0" type="internal" x="219.49" y="354.96" incLanes=":J2_3_3_0 J2_2_J2_3.L_1 J2_2_J2_3.L_2" intLanes=":J2_3_5_0 :J2_3_6_0 :J2_3_7_0 :J2_3_8_0 :J2_3_8_1 :J2_3_12_0 :J2_3_13_0 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_16_0" type="internal" x="225.94" y="355.70" incLanes=":J2_3_4_0" intLanes=":J2_3_8_0 :J2_3_8_1 :J2_3_13_0 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_17_0" type="internal" x="228.64" y="350.89" incLanes=":J2_3_6_0 J1_3_J2_3_1" intLanes=":J2_3_1_0 :J2_3_1_1 :J2_3_3_0 :J2_3_8_0 :J2_3_8_1 :J2_3_10_0 :J2_3_11_0 :J2_3_12_0 :J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J2_3_18_0" type="internal" x="232.60" y="347.76" incLanes=":J2_3_7_0" intLanes=":J2_3_3_0 :J2_3_12_0 :J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J2_3_19_0" type="internal" x="220.51" y="345.04" incLanes=":J2_3_10_0 J2_4_J2_3.L_1 J2_4_J2_3.L_2" intLanes=":J2_3_0_0 :J2_3_1_0 :J2_3_1_1 :J2_3_5_0 :J2_3_6_0 :J2_3_12_0 :J2_3_13_0 :J2_3_c2_0 :J2_3_c3_0"/>
    <junction id=":J2_3_20_0" type="internal" x="214.06" y="344.30" incLanes=":J2_3_11_0" intLanes=":J2_3_1_0 :J2_3_1_1 :J2_3_6_0 :J2_3_c2_0 :J2_3_c3_0"/>
    <junction id=":J2_3_21_0" type="internal" x="211.36" y="349.11" incLanes=":J2_3_13_0 J3_3_J2_3_1" intLanes=":J2_3_1_0 :J2_3_1_1 :J2_3_3_0 :J2_3_4_0 :J2_3_5_0 :J2_3_8_0 :J2_3_8_1 :J2_3_10_0 :J2_3_c0_0 :J2_3_c3_0"/>
    <junction id=":J2_4_16_0" type="internal" x="207.40" y="465.73" incLanes=":J2_4_0_0" intLanes=":J2_4_5_0 :J2_4_5_1 :J2_4_11_0 :J2_4_c0_0 :J2_4_c3_0"/>
    <junction id=":J2_4_17_0" type="internal" x="219.52" y="468.79" incLanes=":J2_4_3_0 J2_3_J2_4.L_1 J2_3_J2_4.L_2" intLanes=":J2_4_5_0 :J2_4_5_1 :J2_4_7_0 :J2_4_8_0 :J2_4_9_0 :J2_4_9_1 :J2_4_13_0 :J2_4_13_1 :J2_4_15_0 :J2_4_c0_0 :J2_4_c1_0"/>
    <junction id=":J2_4_18_0" type="internal" x="225.73" y="472.60" incLanes=":J2_4_4_0" intLanes=":J2_4_9_0 :J2_4_9_1 :J2_4_15_0 :J2_4_c0_0 :J2_4_c1_0"/>
    <junction id=":J2_4_19_0" type="internal" x="228.79" y="460.48" incLanes=":J2_4_7_0 J1_4_J2_4.L_1 J1_4_J2_4.L_2" intLanes=":J2_4_1_0 :J2_4_1_1 :J2_4_3_0 :J2_4_9_0 :J2_4_9_1 :J2_4_11_0 :J2_4_12_0 :J2_4_13_0 :J2_4_13_1 :J2_4_c1_0 :J2_4_c2_0"/>
    <junction id=":J2_4_20_0" type="internal" x="232.60" y="454.27" incLanes=":J2_4_8_0" intLanes=":J2_4_3_0 :J2_4_13_0 :J2_4_13_1 :J2_4_c1_0 :J2_4_c2_0"/>
    <junction id=":J2_4_21_0" type="internal" x="220.48" y="451.21" incLanes=":J2_4_11_0 J2_5_J2_4.L_1 J2_5_J2_4.L_2" intLanes=":J2_4_0_0 :J2_4_1_0 :J2_4_1_1 :J2_4_5_0 :J2_4_5_1 :J2_4_7_0 :J2_4_13_0 :J2_4_13_1 :J2_4_15_0 :J2_4_c2_0 :J2_4_c3_0"/>
    <junction id=":J2_4_22_0" type="internal" x="214.27" y="447.40" incLanes=":J2_4_12_0" intLanes=":J2_4_1_0 :J2_4_1_1 :J2_4_7_0 :J2_4_c2_0 :J2_4_c3_0"/>
    <junction id=":J2_4_23_0" type="internal" x="211.21" y="459.52" incLanes=":J2_4_15_0 J3_4_J2_4.L_1 J3_4_J2_4.L_2" intLanes=":J2_4_1_0 :J2_4_1_1 :J2_4_3_0 :J2_4_4_0 :J2_4_5_0 :J2_4_5_1 :J2_4_9_0 :J2_4_9_1 :J2_4_11_0 :J2_4_c0_0 :J2_4_c3_0"/>
    <junction id=":J2_5_8_0" type="internal" x="230.60" y="590.89" incLanes=":J2_5_2_0 J1_5_J2_5_1 J1_5_J2_5_2" intLanes=":J2_5_4_0 :J2_5_6_0 :J2_5_6_1 :J2_5_c0_0 :J2_5_c1_0"/>
    <junction id=":J2_5_9_0" type="internal" x="232.60" y="584.52" incLanes=":J2_5_3_0" intLanes=":J2_5_6_0 :J2_5_6_1 :J2_5_c0_0 :J2_5_c1_0"/>
    <junction id=":J2_5_10_0" type="internal" x="210.60" y="591.03" incLanes=":J2_5_4_0" intLanes=":J2_5_0_0 :J2_5_0_1 :J2_5_2_0 :J2_5_6_0 :J2_5_6_1 :J2_5_c1_0 :J2_5_c2_0"/>
    <junction id=":J2_5_11_0" type="internal" x="214.52" y="580.60" incLanes=":J2_5_5_0" intLanes=":J2_5_c1_0 :J2_5_c2_0"/>
    <junction id=":J3_0_9_0" type="internal" x="334.20" y="5.44" incLanes=":J3_0_0_0" intLanes=":J3_0_3_0 :J3_0_3_1 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_0_10_0" type="internal" x="362.60" y="-1.14" incLanes=":J3_0_1_0" intLanes=":J3_0_3_0 :J3_0_3_1 :J3_0_5_0 :J3_0_5_1 :J3_0_7_0 :J3_0_7_1 :J3_0_c0_0 :J3_0_c1_0"/>
    <junction id=":J3_0_11_0" type="internal" x="358.83" y="8.90" incLanes=":J3_0_2_0" intLanes=":J3_0_c0_0 :J3_0_c1_0"/>
    <junction id=":J3_0_12_0" type="internal" x="338.55" y="-0.90" incLanes=":J3_0_7_0 J4_0_J3_0_1 J4_0_J3_0_2" intLanes=":J3_0_1_0 :J3_0_3_0 :J3_0_3_1 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_0_12_1" type="internal" x="337.47" y="-0.90" incLanes=":J3_0_7_1 J4_0_J3_0_1 J4_0_J3_0_2" intLanes=":J3_0_1_0 :J3_0_3_0 :J3_0_3_1 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_1_16_0" type="internal" x="334.20" y="132.20" incLanes=":J3_1_0_0" intLanes=":J3_1_6_0 :J3_1_12_0 :J3_1_c0_0 :J3_1_c3_0"/>
    <junction id=":J3_1_17_0" type="internal" x="349.44" y="135.53" incLanes=":J3_1_4_0 J3_0_J3_1.L_1 J3_0_J3_1.L_2 J3_0_J3_1.L_3" intLanes=":J3_1_6_0 :J3_1_7_0 :J3_1_8_0 :J3_1_9_0 :J3_1_9_1 :J3_1_9_2 :J3_1_14_0 :J3_1_15_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_18_0" type="internal" x="359.37" y="135.20" incLanes=":J3_1_5_0" intLanes=":J3_1_9_0 :J3_1_9_1 :J3_1_9_2 :J3_1_15_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_19_0" type="internal" x="360.44" y="130.92" incLanes=":J3_1_7_0 J2_1_J3_1_1" intLanes=":J3_1_1_0 :J3_1_1_1 :J3_1_1_2 :J3_1_4_0 :J3_1_9_0 :J3_1_9_1 :J3_1_9_2 :J3_1_12_0 :J3_1_13_0 :J3_1_14_0 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_1_20_0" type="internal" x="365.80" y="127.80" incLanes=":J3_1_8_0" intLanes=":J3_1_4_0 :J3_1_14_0 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_1_21_0" type="internal" x="350.56" y="124.47" incLanes=":J3_1_12_0 J3_2_J3_1.L_1 J3_2_J3_1.L_2 J3_2_J3_1.L_3" intLanes=":J3_1_0_0 :J3_1_1_0 :J3_1_1_1 :J3_1_1_2 :J3_1_6_0 :J3_1_7_0 :J3_1_14_0 :J3_1_15_0 :J3_1_c2_0 :J3_1_c3_0"/>
    <junction id=":J3_1_22_0" type="internal" x="340.63" y="124.80" incLanes=":J3_1_13_0" intLanes=":J3_1_1_0 :J3_1_1_1 :J3_1_1_2 :J3_1_7_0 :J3_1_c2_0 :J3_1_c3_0"/>
    <junction id=":J3_1_23_0" type="internal" x="339.56" y="129.08" incLanes=":J3_1_15_0 J4_1_J3_1_1" intLanes=":J3_1_1_0 :J3_1_1_1 :J3_1_1_2 :J3_1_4_0 :J3_1_5_0 :J3_1_6_0 :J3_1_9_0 :J3_1_9_1 :J3_1_9_2 :J3_1_12_0 :J3_1_c0_0 :J3_1_c3_0"/>
    <junction id=":J3_2_20_0" type="internal" x="334.20" y="245.69" incLanes=":J3_2_0_0" intLanes=":J3_2_6_0 :J3_2_6_1 :J3_2_14_0 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_2_21_0" type="internal" x="349.41" y="250.27" incLanes=":J3_2_4_0 J3_1_J3_2.L_1 J3_1_J3_2.L_2 J3_1_J3_2.L_3" intLanes=":J3_2_6_0 :J3_2_6_1 :J3_2_8_0 :J3_2_8_1 :J3_2_10_0 :J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_16_0 :J3_2_16_1 :J3_2_18_0 :J3_2_18_1 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_22_0" type="internal" x="359.14" y="252.10" incLanes=":J3_2_5_0" intLanes=":J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_18_0 :J3_2_18_1 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_23_0" type="internal" x="357.86" y="239.98" incLanes=":J3_2_8_0 J2_2_J3_2.L_1 J2_2_J3_2.L_2" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_4_0 :J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_14_0 :J3_2_15_0 :J3_2_16_0 :J3_2_16_1 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_23_1" type="internal" x="359.74" y="240.15" incLanes=":J3_2_8_1 J2_2_J3_2.L_1 J2_2_J3_2.L_2" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_4_0 :J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_14_0 :J3_2_15_0 :J3_2_16_0 :J3_2_16_1 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_24_0" type="internal" x="365.80" y="234.31" incLanes=":J3_2_10_0" intLanes=":J3_2_4_0 :J3_2_16_0 :J3_2_16_1 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_25_0" type="internal" x="350.59" y="229.73" incLanes=":J3_2_14_0 J3_3_J3_2.L_1 J3_3_J3_2.L_2 J3_3_J3_2.L_3" intLanes=":J3_2_0_0 :J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_6_0 :J3_2_6_1 :J3_2_8_0 :J3_2_8_1 :J3_2_16_0 :J3_2_16_1 :J3_2_18_0 :J3_2_18_1 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_26_0" type="internal" x="340.86" y="227.90" incLanes=":J3_2_15_0" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_8_0 :J3_2_8_1 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_27_0" type="internal" x="342.14" y="240.02" incLanes=":J3_2_18_0 J4_2_J3_2.L_1 J4_2_J3_2.L_2" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_4_0 :J3_2_5_0 :J3_2_6_0 :J3_2_6_1 :J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_14_0 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_2_27_1" type="internal" x="340.26" y="239.85" incLanes=":J3_2_18_1 J4_2_J3_2.L_1 J4_2_J3_2.L_2" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_1_2 :J3_2_4_0 :J3_2_5_0 :J3_2_6_0 :J3_2_6_1 :J3_2_11_0 :J3_2_11_1 :J3_2_11_2 :J3_2_14_0 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_3_16_0" type="internal" x="334.20" y="352.20" incLanes=":J3_3_0_0" intLanes=":J3_3_6_0 :J3_3_12_0 :J3_3_c0_0 :J3_3_c3_0"/>
    <junction id=":J3_3_17_0" type="internal" x="349.44" y="355.53" incLanes=":J3_3_4_0 J3_2_J3_3.L_1 J3_2_J3_3.L_2 J3_2_J3_3.L_3" intLanes=":J3_3_6_0 :J3_3_7_0 :J3_3_8_0 :J3_3_9_0 :J3_3_9_1 :J3_3_9_2 :J3_3_14_0 :J3_3_15_0 :J3_3_c0_0 :J3_3_c1_0"/>
    <junction id=":J3_3_18_0" type="internal" x="359.37" y="355.20" incLanes=":J3_3_5_0" intLanes=":J3_3_9_0 :J3_3_9_1 :J3_3_9_2 :J3_3_15_0 :J3_3_c0_0 :J3_3_c1_0"/>
    <junction id=":J3_3_19_0" type="internal" x="360.44" y="350.93" incLanes=":J3_3_7_0 J2_3_J3_3_1" intLanes=":J3_3_1_0 :J3_3_1_1 :J3_3_1_2 :J3_3_4_0 :J3_3_9_0 :J3_3_9_1 :J3_3_9_2 :J3_3_12_0 :J3_3_13_0 :J3_3_14_0 :J3_3_c1_0 :J3_3_c2_0"/>
    <junction id=":J3_3_20_0" type="internal" x="365.80" y="347.80" incLanes=":J3_3_8_0" intLanes=":J3_3_4_0 :J3_3_14_0 :J3_3_c1_0 :J3_3_c2_0"/>
    <junction id=":J3_3_21_0" type="internal" x="350.56" y="344.47" incLanes=":J3_3_12_0 J3_4_J3_3.L_1 J3_4_J3_3.L_2 J3_4_J3_3.L_3" intLanes=":J3_3_0_0 :J3_3_1_0 :J3_3_1_1 :J3_3_1_2 :J3_3_6_0 :J3_3_7_0 :J3_3_14_0 :J3_3_15_0 :J3_3_c2_0 :J3_3_c3_0"/>
    <junction id=":J3_3_22_0" type="internal" x="340.63" y="344.80" incLanes=":J3_3_13_0" intLanes=":J3_3_1_0 :J3_3_1_1 :J3_3_1_2 :J3_3_7_0 :J3_3_c2_0 :J3_3_c3_0"/>
    <junction id=":J3_3_23_0" type="internal" x="339.56" y="349.07" incLanes=":J3_3_15_0 J4_3_J3_3_1" intLanes=":J3_3_1_0 :J3_3_1_1 :J3_3_1_2 :J3_3_4_0 :J3_3_5_0 :J3_3_6_0 :J3_3_9_0 :J3_3_9_1 :J3_3_9_2 :J3_3_12_0 :J3_3_c0_0 :J3_3_c3_0"/>
    <junction id=":J3_4_20_0" type="internal" x="334.20" y="465.69" incLanes=":J3_4_0_0" intLanes=":J3_4_6_0 :J3_4_6_1 :J3_4_14_0 :J3_4_c0_0 :J3_4_c3_0"/>
    <junction id=":J3_4_21_0" type="internal" x="349.41" y="470.27" incLanes=":J3_4_4_0 J3_3_J3_4.L_1 J3_3_J3_4.L_2 J3_3_J3_4.L_3" intLanes=":J3_4_6_0 :J3_4_6_1 :J3_4_8_0 :J3_4_8_1 :J3_4_10_0 :J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_16_0 :J3_4_16_1 :J3_4_18_0 :J3_4_18_1 :J3_4_c0_0 :J3_4_c1_0"/>
    <junction id=":J3_4_22_0" type="internal" x="359.14" y="472.10" incLanes=":J3_4_5_0" intLanes=":J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_18_0 :J3_4_18_1 :J3_4_c0_0 :J3_4_c1_0"/>
    <junction id=":J3_4_23_0" type="internal" x="357.86" y="459.98" incLanes=":J3_4_8_0 J2_4_J3_4.L_1 J2_4_J3_4.L_2" intLanes=":J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_4_0 :J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_14_0 :J3_4_15_0 :J3_4_16_0 :J3_4_16_1 :J3_4_c1_0 :J3_4_c2_0"/>
    <junction id=":J3_4_23_1" type="internal" x="359.74" y="460.15" incLanes=":J3_4_8_1 J2_4_J3_4.L_1 J2_4_J3_4.L_2" intLanes=":J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_4_0 :J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_14_0 :J3_4_15_0 :J3_4_16_0 :J3_4_16_1 :J3_4_c1_0 :J3_4_c2_0"/>
    <junction id=":J3_4_24_0" type="internal" x="365.80" y="454.31" incLanes=":J3_4_10_0" intLanes=":J3_4_4_0 :J3_4_16_0 :J3_4_16_1 :J3_4_c1_0 :J3_4_c2_0"/>
    <junction id=":J3_4_25_0" type="internal" x="350.59" y="449.73" incLanes=":J3_4_14_0 J3_5_J3_4.L_1 J3_5_J3_4.L_2 J3_5_J3_4.L_3" intLanes=":J3_4_0_0 :J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_6_0 :J3_4_6_1 :J3_4_8_0 :J3_4_8_1 :J3_4_16_0 :J3_4_16_1 :J3_4_18_0 :J3_4_18_1 :J3_4_c2_0 :J3_4_c3_0"/>
    <junction id=":J3_4_26_0" type="internal" x="340.86" y="447.90" incLanes=":J3_4_15_0" intLanes=":J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_8_0 :J3_4_8_1 :J3_4_c2_0 :J3_4_c3_0"/>
    <junction id=":J3_4_27_0" type="internal" x="342.14" y="460.02" incLanes=":J3_4_18_0 J4_4_J3_4.L_1 J4_4_J3_4.L_2" intLanes=":J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_4_0 :J3_4_5_0 :J3_4_6_0 :J3_4_6_1 :J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_14_0 :J3_4_c0_0 :J3_4_c3_0"/>
    <junction id=":J3_4_27_1" type="internal" x="340.26" y="459.85" incLanes=":J3_4_18_1 J4_4_J3_4.L_1 J4_4_J3_4.L_2" intLanes=":J3_4_1_0 :J3_4_1_1 :J3_4_1_2 :J3_4_4_0 :J3_4_5_0 :J3_4_6_0 :J3_4_6_1 :J3_4_11_0 :J3_4_11_1 :J3_4_11_2 :J3_4_14_0 :J3_4_c0_0 :J3_4_c3_0"/>
    <junction id=":J3_5_9_0" type="internal" x="361.45" y="590.90" incLanes=":J3_5_2_0 EL_north_T_J3_5_1 EL_north_T_J3_5_2" intLanes=":J3_5_5_0 :J3_5_7_0 :J3_5_7_1 :J3_5_c0_0 :J3_5_c1_0"/>
    <junction id=":J3_5_9_1" type="internal" x="362.53" y="590.90" incLanes=":J3_5_2_1 EL_north_T_J3_5_1 EL_north_T_J3_5_2" intLanes=":J3_5_5_0 :J3_5_7_0 :J3_5_7_1 :J3_5_c0_0 :J3_5_c1_0"/>
    <junction id=":J3_5_10_0" type="internal" x="365.80" y="584.56" incLanes=":J3_5_4_0" intLanes=":J3_5_7_0 :J3_5_7_1 :J3_5_c0_0 :J3_5_c1_0"/>
    <junction id=":J3_5_11_0" type="internal" x="337.40" y="591.14" incLanes=":J3_5_5_0" intLanes=":J3_5_0_0 :J3_5_0_1 :J3_5_2_0 :J3_5_2_1 :J3_5_7_0 :J3_5_7_1 :J3_5_c1_0 :J3_5_c2_0"/>
    <junction id=":J3_5_12_0" type="internal" x="341.17" y="581.10" incLanes=":J3_5_6_0" intLanes=":J3_5_c1_0 :J3_5_c2_0"/>
    <junction id=":J4_0_8_0" type="internal" x="447.40" y="5.48" incLanes=":J4_0_0_0" intLanes=":J4_0_3_0 :J4_0_3_1 :J4_0_c0_0 :J4_0_c2_0"/>
    <junction id=":J4_0_9_0" type="internal" x="469.40" y="-1.03" incLanes=":J4_0_1_0" intLanes=":J4_0_3_0 :J4_0_3_1 :J4_0_5_0 :J4_0_5_1 :J4_0_7_0 :J4_0_c0_0 :J4_0_c1_0"/>
    <junction id=":J4_0_10_0" type="internal" x="465.48" y="9.40" incLanes=":J4_0_2_0" intLanes=":J4_0_c0_0 :J4_0_c1_0"/>
    <junction id=":J4_0_11_0" type="internal" x="449.40" y="-0.89" incLanes=":J4_0_7_0 J5_0_J4_0_1 J5_0_J4_0_2" intLanes=":J4_0_1_0 :J4_0_3_0 :J4_0_3_1 :J4_0_c0_0 :J4_0_c2_0"/>
    <junction id=":J4_1_14_0" type="internal" x="447.40" y="132.24" incLanes=":J4_1_0_0" intLanes=":J4_1_5_0 :J4_1_10_0 :J4_1_c0_0 :J4_1_c3_0"/>
    <junction id=":J4_1_15_0" type="internal" x="459.49" y="134.96" incLanes=":J4_1_3_0 J4_0_J4_1.L_1 J4_0_J4_1.L_2" intLanes=":J4_1_5_0 :J4_1_6_0 :J4_1_7_0 :J4_1_8_0 :J4_1_8_1 :J4_1_12_0 :J4_1_13_0 :J4_1_c0_0 :J4_1_c1_0"/>
    <junction id=":J4_1_16_0" type="internal" x="465.94" y="135.70" incLanes=":J4_1_4_0" intLanes=":J4_1_8_0 :J4_1_8_1 :J4_1_13_0 :J4_1_c0_0 :J4_1_c1_0"/>
    <junction id=":J4_1_17_0" type="internal" x="468.64" y="130.89" incLanes=":J4_1_6_0 J3_1_J4_1_1" intLanes=":J4_1_1_0 :J4_1_1_1 :J4_1_3_0 :J4_1_8_0 :J4_1_8_1 :J4_1_10_0 :J4_1_11_0 :J4_1_12_0 :J4_1_c1_0 :J4_1_c2_0"/>
    <junction id=":J4_1_18_0" type="internal" x="472.60" y="127.76" incLanes=":J4_1_7_0" intLanes=":J4_1_3_0 :J4_1_12_0 :J4_1_c1_0 :J4_1_c2_0"/>
    <junction id=":J4_1_19_0" type="internal" x="460.51" y="125.04" incLanes=":J4_1_10_0 J4_2_J4_1.L_1 J4_2_J4_1.L_2" intLanes=":J4_1_0_0 :J4_1_1_0 :J4_1_1_1 :J4_1_5_0 :J4_1_6_0 :J4_1_12_0 :J4_1_13_0 :J4_1_c2_0 :J4_1_c3_0"/>
    <junction id=":J4_1_20_0" type="internal" x="454.06" y="124.30" incLanes=":J4_1_11_0" intLanes=":J4_1_1_0 :J4_1_1_1 :J4_1_6_0 :J4_1_c2_0 :J4_1_c3_0"/>
    <junction id=":J4_1_21_0" type="internal" x="451.36" y="129.11" incLanes=":J4_1_13_0 J5_1_J4_1_1" intLanes=":J4_1_1_0 :J4_1_1_1 :J4_1_3_0 :J4_1_4_0 :J4_1_5_0 :J4_1_8_0 :J4_1_8_1 :J4_1_10_0 :J4_1_c0_0 :J4_1_c3_0"/>
    <junction id=":J4_2_16_0" type="internal" x="447.40" y="245.73" incLanes=":J4_2_0_0" intLanes=":J4_2_5_0 :J4_2_5_1 :J4_2_11_0 :J4_2_c0_0 :J4_2_c3_0"/>
    <junction id=":J4_2_17_0" type="internal" x="459.52" y="248.79" incLanes=":J4_2_3_0 J4_1_J4_2.L_1 J4_1_J4_2.L_2" intLanes=":J4_2_5_0 :J4_2_5_1 :J4_2_7_0 :J4_2_8_0 :J4_2_9_0 :J4_2_9_1 :J4_2_13_0 :J4_2_13_1 :J4_2_15_0 :J4_2_c0_0 :J4_2_c1_0"/>
    <junction id=":J4_2_18_0" type="internal" x="465.73" y="252.60" incLanes=":J4_2_4_0" intLanes=":J4_2_9_0 :J4_2_9_1 :J4_2_15_0 :J4_2_c0_0 :J4_2_c1_0"/>
    <junction id=":J4_2_19_0" type="internal" x="468.79" y="240.48" incLanes=":J4_2_7_0 J3_2_J4_2.L_1 J3_2_J4_2.L_2" intLanes=":J4_2_1_0 :J4_2_1_1 :J4_2_3_0 :J4_2_9_0 :J4_2_9_1 :J4_2_11_0 :J4_2_12_0 :J4_2_13_0 :J4_2_13_1 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_20_0" type="internal" x="472.60" y="234.27" incLanes=":J4_2_8_0" intLanes=":J4_2_3_0 :J4_2_13_0 :J4_2_13_1 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_21_0" type="internal" x="460.48" y="231.21" incLanes=":J4_2_11_0 J4_3_J4_2.L_1 J4_3_J4_2.L_2" intLanes=":J4_2_0_0 :J4_2_1_0 :J4_2_1_1 :J4_2_5_0 :J4_2_5_1 :J4_2_7_0 :J4_2_13_0 :J4_2_13_1 :J4_2_15_0 :J4_2_c2_0 :J4_2_c3_0"/>
    <junction id=":J4_2_22_0" type="internal" x="454.27" y="227.40" incLanes=":J4_2_12_0" intLanes=":J4_2_1_0 :J4_2_1_1 :J4_2_7_0 :J4_2_c2_0 :J4_2_c3_0"/>
    <junction id=":J4_2_23_0" type="internal" x="451.21" y="239.52" incLanes=":J4_2_15_0 J5_2_J4_2.L_1 J5_2_J4_2.L_2" intLanes=":J4_2_1_0 :J4_2_1_1 :J4_2_3_0 :J4_2_4_0 :J4_2_5_0 :J4_2_5_1 :J4_2_9_0 :J4_2_9_1 :J4_2_11_0 :J4_2_c0_0 :J4_2_c3_0"/>
    <junction id=":J4_3_14_0" type="internal" x="447.40" y="352.24" incLanes=":J4_3_0_0" intLanes=":J4_3_5_0 :J4_3_10_0 :J4_3_c0_0 :J4_3_c3_0"/>
    <junction id=":J4_3_15_0" type="internal" x="459.49" y="354.96" incLanes=":J4_3_3_0 J4_2_J4_3.L_1 J4_2_J4_3.L_2" intLanes=":J4_3_5_0 :J4_3_6_0 :J4_3_7_0 :J4_3_8_0 :J4_3_8_1 :J4_3_12_0 :J4_3_13_0 :J4_3_c0_0 :J4_3_c1_0"/>
    <junction id=":J4_3_16_0" type="internal" x="465.94" y="355.70" incLanes=":J4_3_4_0" intLanes=":J4_3_8_0 :J4_3_8_1 :J4_3_13_0 :J4_3_c0_0 :J4_3_c1_0"/>
    <junction id=":J4_3_17_0" type="internal" x="468.64" y="350.89" incLanes=":J4_3_6_0 J3_3_J4_3_1" intLanes=":J4_3_1_0 :J4_3_1_1 :J4_3_3_0 :J4_3_8_0 :J4_3_8_1 :J4_3_10_0 :J4_3_11_0 :J4_3_12_0 :J4_3_c1_0 :J4_3_c2_0"/>
    <junction id=":J4_3_18_0" type="internal" x="472.60" y="347.76" incLanes=":J4_3_7_0" intLanes=":J4_3_3_0 :J4_3_12_0 :J4_3_c1_0 :J4_3_c2_0"/>
    <junction id=":J4_3_19_0" type="internal" x="460.51" y="345.04" incLanes=":J4_3_10_0 J4_4_J4_3.L_1 J4_4_J4_3.L_2" intLanes=":J4_3_0_0 :J4_3_1_0 :J4_3_1_1 :J4_3_5_0 :J4_3_6_0 :J4_3_12_0 :J4_3_13_0 :J4_3_c2_0 :J4_3_c3_0"/>
    <junction id=":J4_3_20_0" type="internal" x="454.06" y="344.30" incLanes=":J4_3_11_0" intLanes=":J4_3_1_0 :J4_3_1_1 :J4_3_6_0 :J4_3_c2_0 :J4_3_c3_0"/>
    <junction id=":J4_3_21_0" type="internal" x="451.36" y="349.11" incLanes=":J4_3_13_0 J5_3_J4_3_1" intLanes=":J4_3_1_0 :J4_3_1_1 :J4_3_3_0 :J4_3_4_0 :J4_3_5_0 :J4_3_8_0 :J4_3_8_1 :J4_3_10_0 :J4_3_c0_0 :J4_3_c3_0"/>
    <junction id=":J4_4_16_0" type="internal" x="447.40" y="465.73" incLanes=":J4_4_0_0" intLanes=":J4_4_5_0 :J4_4_5_1 :J4_4_11_0 :J4_4_c0_0 :J4_4_c3_0"/>
    <junction id=":J4_4_17_0" type="internal" x="459.52" y="468.79" incLanes=":J4_4_3_0 J4_3_J4_4.L_1 J4_3_J4_4.L_2" intLanes=":J4_4_5_0 :J4_4_5_1 :J4_4_7_0 :J4_4_8_0 :J4_4_9_0 :J4_4_9_1 :J4_4_13_0 :J4_4_13_1 :J4_4_15_0 :J4_4_c0_0 :J4_4_c1_0"/>
    <junction id=":J4_4_18_0" type="internal" x="465.73" y="472.60" incLanes=":J4_4_4_0" intLanes=":J4_4_9_0 :J4_4_9_1 :J4_4_15_0 :J4_4_c0_0 :J4_4_c1_0"/>
    <junction id=":J4_4_19_0" type="internal" x="468.79" y="460.48" incLanes=":J4_4_7_0 J3_4_J4_4.L_1 J3_4_J4_4.L_2" intLanes=":J4_4_1_0 :J4_4_1_1 :J4_4_3_0 :J4_4_9_0 :J4_4_9_1 :J4_4_11_0 :J4_4_12_0 :J4_4_13_0 :J4_4_13_1 :J4_4_c1_0 :J4_4_c2_0"/>
    <junction id=":J4_4_20_0" type="internal" x="472.60" y="454.27" incLanes=":J4_4_8_0" intLanes=":J4_4_3_0 :J4_4_13_0 :J4_4_13_1 :J4_4_c1_0 :J4_4_c2_0"/>
    <junction id=":J4_4_21_0" type="internal" x="460.48" y="451.21" incLanes=":J4_4_11_0 J4_5_J4_4.L_1 J4_5_J4_4.L_2" intLanes=":J4_4_0_0 :J4_4_1_0 :J4_4_1_1 :J4_4_5_0 :J4_4_5_1 :J4_4_7_0 :J4_4_13_0 :J4_4_13_1 :J4_4_15_0 :J4_4_c2_0 :J4_4_c3_0"/>
    <junction id=":J4_4_22_0" type="internal" x="454.27" y="447.40" incLanes=":J4_4_12_0" intLanes=":J4_4_1_0 :J4_4_1_1 :J4_4_7_0 :J4_4_c2_0 :J4_4_c3_0"/>
    <junction id=":J4_4_23_0" type="internal" x="451.21" y="459.52" incLanes=":J4_4_15_0 J5_4_J4_4.L_1 J5_4_J4_4.L_2" intLanes=":J4_4_1_0 :J4_4_1_1 :J4_4_3_0 :J4_4_4_0 :J4_4_5_0 :J4_4_5_1 :J4_4_9_0 :J4_4_9_1 :J4_4_11_0 :J4_4_c0_0 :J4_4_c3_0"/>
    <junction id=":J4_5_8_0" type="internal" x="470.60" y="590.89" incLanes=":J4_5_2_0 J3_5_J4_5_1 J3_5_J4_5_2" intLanes=":J4_5_4_0 :J4_5_6_0 :J4_5_6_1 :J4_5_c0_0 :J4_5_c1_0"/>
    <junction id=":J4_5_9_0" type="internal" x="472.60" y="584.52" incLanes=":J4_5_3_0" intLanes=":J4_5_6_0 :J4_5_6_1 :J4_5_c0_0 :J4_5_c1_0"/>
    <junction id=":J4_5_10_0" type="internal" x="450.60" y="591.03" incLanes=":J4_5_4_0" intLanes=":J4_5_0_0 :J4_5_0_1 :J4_5_2_0 :J4_5_6_0 :J4_5_6_1 :J4_5_c1_0 :J4_5_c2_0"/>
    <junction id=":J4_5_11_0" type="internal" x="454.52" y="580.60" incLanes=":J4_5_5_0" intLanes=":J4_5_c1_0 :J4_5_c2_0"/>
    <junction id=":J5_0_8_0" type="internal" x="572.24" y="9.40" incLanes=":J5_0_2_0" intLanes=":J5_0_7_0 :J5_0_c0_0 :J5_0_c1_0"/>
    <junction id=":J5_0_9_0" type="internal" x="564.07" y="-0.88" incLanes=":J5_0_7_0 J6_0_J5_0_1 J6_0_J5_0_2" intLanes=":J5_0_1_0 :J5_0_2_0 :J5_0_3_0 :J5_0_3_1 :J5_0_c0_0 :J5_0_c2_0"/>
    <junction id=":J5_2_14_0" type="internal" x="564.30" y="245.94" incLanes=":J5_2_0_0" intLanes=":J5_2_4_0 :J5_2_4_1 :J5_2_9_0 :J5_2_c0_0 :J5_2_c3_0"/>
    <junction id=":J5_2_15_0" type="internal" x="569.11" y="248.64" incLanes=":J5_2_2_0 J5_1_J5_2_1" intLanes=":J5_2_4_0 :J5_2_4_1 :J5_2_6_0 :J5_2_7_0 :J5_2_8_0 :J5_2_11_0 :J5_2_11_1 :J5_2_13_0 :J5_2_c0_0 :J5_2_c1_0"/>
    <junction id=":J5_2_16_0" type="internal" x="572.24" y="252.60" incLanes=":J5_2_3_0" intLanes=":J5_2_8_0 :J5_2_13_0 :J5_2_c0_0 :J5_2_c1_0"/>
    <junction id=":J5_2_17_0" type="internal" x="574.96" y="240.51" incLanes=":J5_2_6_0 J4_2_J5_2.L_1 J4_2_J5_2.L_2" intLanes=":J5_2_1_0 :J5_2_2_0 :J5_2_8_0 :J5_2_9_0 :J5_2_10_0 :J5_2_11_0 :J5_2_11_1 :J5_2_c1_0 :J5_2_c2_0"/>
    <junction id=":J5_2_18_0" type="internal" x="575.70" y="234.06" incLanes=":J5_2_7_0" intLanes=":J5_2_2_0 :J5_2_11_0 :J5_2_11_1 :J5_2_c1_0 :J5_2_c2_0"/>
    <junction id=":J5_2_19_0" type="internal" x="570.89" y="231.36" incLanes=":J5_2_9_0 J5_3_J5_2_1" intLanes=":J5_2_0_0 :J5_2_1_0 :J5_2_4_0 :J5_2_4_1 :J5_2_6_0 :J5_2_11_0 :J5_2_11_1 :J5_2_13_0 :J5_2_c2_0 :J5_2_c3_0"/>
    <junction id=":J5_2_20_0" type="internal" x="567.76" y="227.40" incLanes=":J5_2_10_0" intLanes=":J5_2_1_0 :J5_2_6_0 :J5_2_c2_0 :J5_2_c3_0"/>
    <junction id=":J5_2_21_0" type="internal" x="565.04" y="239.49" incLanes=":J5_2_13_0 J6_2_J5_2.L_1 J6_2_J5_2.L_2" intLanes=":J5_2_1_0 :J5_2_2_0 :J5_2_3_0 :J5_2_4_0 :J5_2_4_1 :J5_2_8_0 :J5_2_9_0 :J5_2_c0_0 :J5_2_c3_0"/>
    <junction id=":J5_3_12_0" type="internal" x="563.80" y="352.28" incLanes=":J5_3_0_0" intLanes=":J5_3_4_0 :J5_3_8_0 :J5_3_c0_0 :J5_3_c3_0"/>
    <junction id=":J5_3_13_0" type="internal" x="569.11" y="355.24" incLanes=":J5_3_2_0 J5_2_J5_3_1" intLanes=":J5_3_4_0 :J5_3_5_0 :J5_3_6_0 :J5_3_7_0 :J5_3_10_0 :J5_3_11_0 :J5_3_c0_0 :J5_3_c1_0"/>
    <junction id=":J5_3_14_0" type="internal" x="572.28" y="356.20" incLanes=":J5_3_3_0" intLanes=":J5_3_7_0 :J5_3_11_0 :J5_3_c0_0 :J5_3_c1_0"/>
    <junction id=":J5_3_15_0" type="internal" x="575.24" y="350.89" incLanes=":J5_3_5_0 J4_3_J5_3_1" intLanes=":J5_3_1_0 :J5_3_2_0 :J5_3_7_0 :J5_3_8_0 :J5_3_9_0 :J5_3_10_0 :J5_3_c1_0 :J5_3_c2_0"/>
    <junction id=":J5_3_16_0" type="internal" x="576.20" y="347.72" incLanes=":J5_3_6_0" intLanes=":J5_3_2_0 :J5_3_10_0 :J5_3_c1_0 :J5_3_c2_0"/>
    <junction id=":J5_3_17_0" type="internal" x="570.89" y="344.76" incLanes=":J5_3_8_0 J5_4_J5_3_1" intLanes=":J5_3_0_0 :J5_3_1_0 :J5_3_4_0 :J5_3_5_0 :J5_3_10_0 :J5_3_11_0 :J5_3_c2_0 :J5_3_c3_0"/>
    <junction id=":J5_3_18_0" type="internal" x="567.72" y="343.80" incLanes=":J5_3_9_0" intLanes=":J5_3_1_0 :J5_3_5_0 :J5_3_c2_0 :J5_3_c3_0"/>
    <junction id=":J5_3_19_0" type="internal" x="564.76" y="349.11" incLanes=":J5_3_11_0 J6_3_J5_3_1" intLanes=":J5_3_1_0 :J5_3_2_0 :J5_3_3_0 :J5_3_4_0 :J5_3_7_0 :J5_3_8_0 :J5_3_c0_0 :J5_3_c3_0"/>
    <junction id=":J5_4_14_0" type="internal" x="564.30" y="465.94" incLanes=":J5_4_0_0" intLanes=":J5_4_4_0 :J5_4_4_1 :J5_4_9_0 :J5_4_c0_0 :J5_4_c3_0"/>
    <junction id=":J5_4_15_0" type="internal" x="569.11" y="468.64" incLanes=":J5_4_2_0 J5_3_J5_4_1" intLanes=":J5_4_4_0 :J5_4_4_1 :J5_4_6_0 :J5_4_7_0 :J5_4_8_0 :J5_4_11_0 :J5_4_11_1 :J5_4_13_0 :J5_4_c0_0 :J5_4_c1_0"/>
    <junction id=":J5_4_16_0" type="internal" x="572.24" y="472.60" incLanes=":J5_4_3_0" intLanes=":J5_4_8_0 :J5_4_13_0 :J5_4_c0_0 :J5_4_c1_0"/>
    <junction id=":J5_4_17_0" type="internal" x="574.96" y="460.51" incLanes=":J5_4_6_0 J4_4_J5_4.L_1 J4_4_J5_4.L_2" intLanes=":J5_4_1_0 :J5_4_2_0 :J5_4_8_0 :J5_4_9_0 :J5_4_10_0 :J5_4_11_0 :J5_4_11_1 :J5_4_c1_0 :J5_4_c2_0"/>
    <junction id=":J5_4_18_0" type="internal" x="575.70" y="454.06" incLanes=":J5_4_7_0" intLanes=":J5_4_2_0 :J5_4_11_0 :J5_4_11_1 :J5_4_c1_0 :J5_4_c2_0"/>
    <junction id=":J5_4_19_0" type="internal" x="570.89" y="451.36" incLanes=":J5_4_9_0 J5_5_J5_4_1" intLanes=":J5_4_0_0 :J5_4_1_0 :J5_4_4_0 :J5_4_4_1 :J5_4_6_0 :J5_4_11_0 :J5_4_11_1 :J5_4_13_0 :J5_4_c2_0 :J5_4_c3_0"/>
    <junction id=":J5_4_20_0" type="internal" x="567.76" y="447.40" incLanes=":J5_4_10_0" intLanes=":J5_4_1_0 :J5_4_6_0 :J5_4_c2_0 :J5_4_c3_0"/>
    <junction id=":J5_4_21_0" type="internal" x="565.04" y="459.49" incLanes=":J5_4_13_0 J6_4_J5_4.L_1 J6_4_J5_4.L_2" intLanes=":J5_4_1_0 :J5_4_2_0 :J5_4_3_0 :J5_4_4_0 :J5_4_4_1 :J5_4_8_0 :J5_4_9_0 :J5_4_c0_0 :J5_4_c3_0"/>
    <junction id=":J5_5_8_0" type="internal" x="575.93" y="590.88" incLanes=":J5_5_2_0 J4_5_J5_5_1 J4_5_J5_5_2" intLanes=":J5_5_4_0 :J5_5_5_0 :J5_5_6_0 :J5_5_6_1 :J5_5_c0_0 :J5_5_c1_0"/>
    <junction id=":J5_5_9_0" type="internal" x="567.76" y="580.60" incLanes=":J5_5_5_0" intLanes=":J5_5_2_0 :J5_5_c1_0 :J5_5_c2_0"/>
    <junction id=":J6_1_8_0" type="internal" x="670.60" y="132.24" incLanes=":J6_1_0_0" intLanes=":J6_1_5_0 :J6_1_c0_0 :J6_1_c2_0"/>
    <junction id=":J6_1_9_0" type="internal" x="680.88" y="124.07" incLanes=":J6_1_5_0 J6_2_J6_1_1 J6_2_J6_1_2" intLanes=":J6_1_0_0 :J6_1_1_0 :J6_1_1_1 :J6_1_7_0 :J6_1_c1_0 :J6_1_c2_0"/>
    <junction id=":J6_2_8_0" type="internal" x="670.60" y="245.48" incLanes=":J6_2_0_0" intLanes=":J6_2_c0_0 :J6_2_c2_0"/>
    <junction id=":J6_2_9_0" type="internal" x="680.89" y="229.40" incLanes=":J6_2_5_0 J6_3_J6_2_1 J6_3_J6_2_2" intLanes=":J6_2_1_0 :J6_2_1_1 :J6_2_7_0 :J6_2_c1_0 :J6_2_c2_0"/>
    <junction id=":J6_2_10_0" type="internal" x="674.52" y="227.40" incLanes=":J6_2_6_0" intLanes=":J6_2_1_0 :J6_2_1_1 :J6_2_c1_0 :J6_2_c2_0"/>
    <junction id=":J6_2_11_0" type="internal" x="681.03" y="249.40" incLanes=":J6_2_7_0" intLanes=":J6_2_1_0 :J6_2_1_1 :J6_2_3_0 :J6_2_3_1 :J6_2_5_0 :J6_2_c0_0 :J6_2_c2_0"/>
    <junction id=":J6_3_8_0" type="internal" x="670.60" y="352.24" incLanes=":J6_3_0_0" intLanes=":J6_3_5_0 :J6_3_c0_0 :J6_3_c2_0"/>
    <junction id=":J6_3_9_0" type="internal" x="680.88" y="344.07" incLanes=":J6_3_5_0 J6_4_J6_3_1 J6_4_J6_3_2" intLanes=":J6_3_0_0 :J6_3_1_0 :J6_3_1_1 :J6_3_7_0 :J6_3_c1_0 :J6_3_c2_0"/>
    <junction id=":J6_4_8_0" type="internal" x="670.60" y="465.48" incLanes=":J6_4_0_0" intLanes=":J6_4_c0_0 :J6_4_c2_0"/>
    <junction id=":J6_4_9_0" type="internal" x="680.89" y="449.40" incLanes=":J6_4_5_0 J6_5_J6_4_1 J6_5_J6_4_2" intLanes=":J6_4_1_0 :J6_4_1_1 :J6_4_7_0 :J6_4_c1_0 :J6_4_c2_0"/>
    <junction id=":J6_4_10_0" type="internal" x="674.52" y="447.40" incLanes=":J6_4_6_0" intLanes=":J6_4_1_0 :J6_4_1_1 :J6_4_c1_0 :J6_4_c2_0"/>
    <junction id=":J6_4_11_0" type="internal" x="681.03" y="469.40" incLanes=":J6_4_7_0" intLanes=":J6_4_1_0 :J6_4_1_1 :J6_4_3_0 :J6_4_3_1 :J6_4_5_0 :J6_4_c0_0 :J6_4_c2_0"/>
    <junction id=":J6_5_4_0" type="internal" x="671.80" y="585.10" incLanes=":J6_5_2_0" intLanes=":J6_5_c0_0"/>
    <junction id=":J6_5_4_1" type="internal" x="677.46" y="585.10" incLanes=":J6_5_2_1" intLanes=":J6_5_c0_0"/>

    <connection from="EL_north_T_EL_north_top" to="EL_north_top_EL_south_top" fromLane="0" toLane="0" via=":EL_north_top_0_0" dir="s" state="M"/>
    <connection from="EL_north_T_EL_north_top" to="EL_north_top_EL_south_top" fromLane="1" toLane="1" via=":EL_north_top_0_1" dir="s" state="M"/>
    <connection from="EL_north_T_J2_5" to="EL_north_T_J2_5.L" fromLane="1" toLane="1" via=":EL_north_T_J2_5_bay_0_0" dir="s" state="M"/>
    <connection from="EL_north_T_J2_5" to="EL_north_T_J2_5.L" fromLane="2" toLane="2" via=":EL_north_T_J2_5_bay_0_1" dir="s" state="M"/>
    <connection from="EL_north_T_J2_5" to="EL_north_T_J2_5.L" fromLane="2" toLane="3" via=":EL_north_T_J2_5_bay_0_2" dir="s" state="M"/>
    <connection from="EL_north_T_J2_5.L" to="J2_5_J1_5" fromLane="1" toLane="1" via=":J2_5_0_0" tl="J2_5" linkIndex="0" dir="s" state="o"/>
    <connection from="EL_north_T_J2_5.L" to="J2_5_J1_5" fromLane="2" toLane="2" via=":J2_5_0_1" tl="J2_5" linkIndex="1" dir="s" state="o"/>
    <connection from="EL_north_T_J2_5.L" to="J2_5_J2_4" fromLane="3" toLane="2" via=":J2_5_2_0" tl="J2_5" linkIndex="2" dir="l" state="o"/>
    <connection from="EL_north_T_J3_5" to="J3_5_J3_4" fromLane="1" toLane="1" via=":J3_5_6_0" tl="J3_5" linkIndex="6" dir="r" state="o"/>
    <connection from="EL_north_T_J3_5" to="J3_5_J4_5" fromLane="1" toLane="1" via=":J3_5_7_0" tl="J3_5" linkIndex="7" dir="s" state="o"/>
    <connection from="EL_north_T_J3_5" to="J3_5_J4_5" fromLane="2" toLane="2" via=":J3_5_7_1" tl="J3_5" linkIndex="8" dir="s" state="o"/>
    <connection from="EL_north_top_EL_north_T" to="EL_north_T_J3_5" fromLane="0" toLane="1" via=":EL_north_T_3_0" dir="r" state="s"/>
    <connection from="EL_north_top_EL_north_T" to="EL_north_T_J2_5" fromLane="1" toLane="2" via=":EL_north_T_4_0" dir="l" state="s"/>
    <connection from="EL_north_top_EL_south_top" to="EL_south_top_EL_south_T" fromLane="0" toLane="0" via=":EL_south_top_0_0" dir="s" state="M"/>
    <connection from="EL_north_top_EL_south_top" to="EL_south_top_EL_south_T" fromLane="1" toLane="1" via=":EL_south_top_0_1" dir="s" state="M"/>
    <connection from="EL_south_T_EL_south_top" to="EL_south_top_EL_north_top" fromLane="0" toLane="0" via=":EL_south_top_2_0" dir="s" state="M"/>
    <connection from="EL_south_T_EL_south_top" to="EL_south_top_EL_north_top" fromLane="1" toLane="1" via=":EL_south_top_2_1" dir="s" state="M"/>
    <connection from="EL_south_T_J2_0" to="J2_0_J2_1" fromLane="1" toLane="1" via=":J2_0_2_0" tl="J2_0" linkIndex="2" dir="r" state="o"/>
    <connection from="EL_south_T_J2_0" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_3_0" tl="J2_0" linkIndex="3" dir="s" state="o"/>
    <connection from="EL_south_T_J2_0" to="J2_0_J1_0" fromLane="2" toLane="2" via=":J2_0_3_1" tl="J2_0" linkIndex="4" dir="s" state="o"/>
    <connection from="EL_south_T_J3_0" to="EL_south_T_J3_0.L" fromLane="1" toLane="1" via=":EL_south_T_J3_0_bay_0_0" dir="s" state="M"/>
    <connection from="EL_south_T_J3_0" to="EL_south_T_J3_0.L" fromLane="2" toLane="2" via=":EL_south_T_J3_0_bay_0_1" dir="s" state="M"/>
    <connection from="EL_south_T_J3_0" to="EL_south_T_J3_0.L" fromLane="2" toLane="3" via=":EL_south_T_J3_0_bay_0_2" dir="s" state="M"/>
    <connection from="EL_south_T_J3_0.L" to="J3_0_J4_0" fromLane="1" toLane="1" via=":J3_0_5_0" tl="J3_0" linkIndex="5" dir="s" state="o"/>
    <connection from="EL_south_T_J3_0.L" to="J3_0_J4_0" fromLane="2" toLane="2" via=":J3_0_5_1" tl="J3_0" linkIndex="6" dir="s" state="o"/>
    <connection from="EL_south_T_J3_0.L" to="J3_0_J3_1" fromLane="3" toLane="2" via=":J3_0_7_0" tl="J3_0" linkIndex="7" dir="l" state="o"/>
    <connection from="EL_south_T_J3_0.L" to="J3_0_J3_1" fromLane="3" toLane="3" via=":J3_0_7_1" tl="J3_0" linkIndex="8" dir="l" state="o"/>
    <connection from="EL_south_top_EL_north_top" to="EL_north_top_EL_north_T" fromLane="0" toLane="0" via=":EL_north_top_2_0" dir="s" state="M"/>
    <connection from="EL_south_top_EL_north_top" to="EL_north_top_EL_north_T" fromLane="1" toLane="1" via=":EL_north_top_2_1" dir="s" state="M"/>
    <connection from="EL_south_top_EL_south_T" to="EL_south_T_J2_0" fromLane="0" toLane="1" via=":EL_south_T_0_0" dir="r" state="s"/>
    <connection from="EL_south_top_EL_south_T" to="EL_south_T_J3_0" fromLane="1" toLane="2" via=":EL_south_T_1_0" dir="l" state="s"/>
    <connection from="J0_0_J0_1" to="J0_1_J1_1" fromLane="1" toLane="1" via=":J0_1_5_0" dir="r" state="m"/>
    <connection from="J0_0_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_6_0" dir="s" state="M"/>
    <connection from="J0_0_J0_1" to="J0_1_J0_2" fromLane="2" toLane="2" via=":J0_1_6_1" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_5_0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J2_0" fromLane="2" toLane="2" via=":J1_0_5_1" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J1_1" fromLane="2" toLane="1" via=":J1_0_7_0" dir="l" state="m"/>
    <connection from="J0_1_J0_0" to="J0_0_J1_0" fromLane="1" toLane="1" via=":J0_0_0_0" dir="l" state="M"/>
    <connection from="J0_1_J0_0" to="J0_0_J1_0" fromLane="2" toLane="2" via=":J0_0_0_1" dir="l" state="M"/>
    <connection from="J0_1_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_5_0" tl="J0_2" linkIndex="5" dir="r" state="o"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_6_0" tl="J0_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="2" toLane="2" via=":J0_2_6_1" tl="J0_2" linkIndex="7" dir="s" state="o"/>
    <connection from="J0_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_9_0" dir="r" state="w"/>
    <connection from="J0_1_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_10_0" dir="s" state="w"/>
    <connection from="J0_1_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_11_0" dir="l" state="w"/>
    <connection from="J0_2_J0_1" to="J0_1_J0_0" fromLane="1" toLane="1" via=":J0_1_0_0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_1_J0_0" fromLane="2" toLane="2" via=":J0_1_0_1" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_1_J1_1" fromLane="2" toLane="1" via=":J0_1_2_0" dir="l" state="m"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_3" fromLane="1" toLane="1" via=":J0_3_5_0" dir="r" state="m"/>
    <connection from="J0_2_J0_3" to="J0_3_J0_4" fromLane="1" toLane="1" via=":J0_3_6_0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to="J0_3_J0_4" fromLane="2" toLane="2" via=":J0_3_6_1" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J0_2_J1_2.L" fromLane="1" toLane="1" via=":J0_2_J1_2_bay_0_0" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J0_2_J1_2.L" fromLane="2" toLane="2" via=":J0_2_J1_2_bay_0_1" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J0_2_J1_2.L" fromLane="2" toLane="3" via=":J0_2_J1_2_bay_0_2" dir="s" state="M"/>
    <connection from="J0_2_J1_2.L" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_10_0" tl="J1_2" linkIndex="10" dir="r" state="o"/>
    <connection from="J0_2_J1_2.L" to="J1_2_J2_2" fromLane="1" toLane="1" via=":J1_2_11_0" tl="J1_2" linkIndex="11" dir="s" state="o"/>
    <connection from="J0_2_J1_2.L" to="J1_2_J2_2" fromLane="2" toLane="2" via=":J1_2_11_1" tl="J1_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J0_2_J1_2.L" to="J1_2_J1_3" fromLane="3" toLane="1" via=":J1_2_13_0" tl="J1_2" linkIndex="13" dir="l" state="o"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="1" toLane="1" via=":J0_3_J0_2_bay_0_0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="2" toLane="2" via=":J0_3_J0_2_bay_0_1" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="2" toLane="3" via=":J0_3_J0_2_bay_0_2" dir="s" state="M"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_0_0" tl="J0_2" linkIndex="0" dir="s" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J0_1" fromLane="2" toLane="2" via=":J0_2_0_1" tl="J0_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J1_2" fromLane="3" toLane="2" via=":J0_2_2_0" tl="J0_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J0_3_J0_4" to="J0_4_J1_4" fromLane="1" toLane="1" via=":J0_4_5_0" tl="J0_4" linkIndex="5" dir="r" state="o"/>
    <connection from="J0_3_J0_4" to="J0_4_J0_5" fromLane="1" toLane="1" via=":J0_4_6_0" tl="J0_4" linkIndex="6" dir="s" state="o"/>
    <connection from="J0_3_J0_4" to="J0_4_J0_5" fromLane="2" toLane="2" via=":J0_4_6_1" tl="J0_4" linkIndex="7" dir="s" state="o"/>
    <connection from="J0_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_9_0" dir="r" state="w"/>
    <connection from="J0_3_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_10_0" dir="s" state="w"/>
    <connection from="J0_3_J1_3" to="J1_3_J1_4" fromLane="1" toLane="1" via=":J1_3_11_0" dir="l" state="w"/>
    <connection from="J0_4_J0_3" to="J0_3_J0_2" fromLane="1" toLane="1" via=":J0_3_0_0" dir="s" state="M"/>
    <connection from="J0_4_J0_3" to="J0_3_J0_2" fromLane="2" toLane="2" via=":J0_3_0_1" dir="s" state="M"/>
    <connection from="J0_4_J0_3" to="J0_3_J1_3" fromLane="2" toLane="1" via=":J0_3_2_0" dir="l" state="m"/>
    <connection from="J0_4_J0_5" to="J0_5_J1_5" fromLane="1" toLane="1" via=":J0_5_2_0" dir="r" state="m"/>
    <connection from="J0_4_J0_5" to="J0_5_J1_5" fromLane="2" toLane="2" via=":J0_5_2_1" dir="r" state="m"/>
    <connection from="J0_4_J1_4" to="J0_4_J1_4.L" fromLane="1" toLane="1" via=":J0_4_J1_4_bay_0_0" dir="s" state="M"/>
    <connection from="J0_4_J1_4" to="J0_4_J1_4.L" fromLane="2" toLane="2" via=":J0_4_J1_4_bay_0_1" dir="s" state="M"/>
    <connection from="J0_4_J1_4" to="J0_4_J1_4.L" fromLane="2" toLane="3" via=":J0_4_J1_4_bay_0_2" dir="s" state="M"/>
    <connection from="J0_4_J1_4.L" to="J1_4_J1_3" fromLane="1" toLane="1" via=":J1_4_10_0" tl="J1_4" linkIndex="10" dir="r" state="o"/>
    <connection from="J0_4_J1_4.L" to="J1_4_J2_4" fromLane="1" toLane="1" via=":J1_4_11_0" tl="J1_4" linkIndex="11" dir="s" state="o"/>
    <connection from="J0_4_J1_4.L" to="J1_4_J2_4" fromLane="2" toLane="2" via=":J1_4_11_1" tl="J1_4" linkIndex="12" dir="s" state="o"/>
    <connection from="J0_4_J1_4.L" to="J1_4_J1_5" fromLane="3" toLane="1" via=":J1_4_13_0" tl="J1_4" linkIndex="13" dir="l" state="o"/>
    <connection from="J0_5_J0_4" to="J0_5_J0_4.L" fromLane="1" toLane="1" via=":J0_5_J0_4_bay_0_0" dir="s" state="M"/>
    <connection from="J0_5_J0_4" to="J0_5_J0_4.L" fromLane="2" toLane="2" via=":J0_5_J0_4_bay_0_1" dir="s" state="M"/>
    <connection from="J0_5_J0_4" to="J0_5_J0_4.L" fromLane="2" toLane="3" via=":J0_5_J0_4_bay_0_2" dir="s" state="M"/>
    <connection from="J0_5_J0_4.L" to="J0_4_J0_3" fromLane="1" toLane="1" via=":J0_4_0_0" tl="J0_4" linkIndex="0" dir="s" state="o"/>
    <connection from="J0_5_J0_4.L" to="J0_4_J0_3" fromLane="2" toLane="2" via=":J0_4_0_1" tl="J0_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J0_5_J0_4.L" to="J0_4_J1_4" fromLane="3" toLane="2" via=":J0_4_2_0" tl="J0_4" linkIndex="2" dir="l" state="o"/>
    <connection from="J0_5_J1_5" to="J1_5_J1_4" fromLane="1" toLane="1" via=":J1_5_5_0" dir="r" state="m"/>
    <connection from="J0_5_J1_5" to="J1_5_J2_5" fromLane="1" toLane="1" via=":J1_5_6_0" dir="s" state="M"/>
    <connection from="J0_5_J1_5" to="J1_5_J2_5" fromLane="2" toLane="2" via=":J1_5_6_1" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to="J0_0_J0_1" fromLane="1" toLane="1" via=":J0_0_2_0" dir="r" state="m"/>
    <connection from="J1_0_J0_0" to="J0_0_J0_1" fromLane="2" toLane="2" via=":J0_0_2_1" dir="r" state="m"/>
    <connection from="J1_0_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_6_0" dir="r" state="w"/>
    <connection from="J1_0_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_7_0" dir="s" state="w"/>
    <connection from="J1_0_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_8_0" dir="l" state="w"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="1" toLane="1" via=":J1_0_J2_0_bay_0_0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="2" toLane="2" via=":J1_0_J2_0_bay_0_1" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="2" toLane="3" via=":J1_0_J2_0_bay_0_2" dir="s" state="M"/>
    <connection from="J1_0_J2_0.L" to="J2_0_EL_south_T" fromLane="1" toLane="1" via=":J2_0_5_0" tl="J2_0" linkIndex="5" dir="s" state="o"/>
    <connection from="J1_0_J2_0.L" to="J2_0_EL_south_T" fromLane="2" toLane="2" via=":J2_0_5_1" tl="J2_0" linkIndex="6" dir="s" state="o"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J2_1" fromLane="3" toLane="2" via=":J2_0_7_0" tl="J2_0" linkIndex="7" dir="l" state="o"/>
    <connection from="J1_1_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_3_0" dir="r" state="s"/>
    <connection from="J1_1_J0_1" to="J0_1_J0_0" fromLane="1" toLane="2" via=":J0_1_4_0" dir="l" state="s"/>
    <connection from="J1_1_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_0_0" dir="r" state="s"/>
    <connection from="J1_1_J1_0" to="J1_0_J2_0" fromLane="1" toLane="2" via=":J1_0_1_0" dir="l" state="s"/>
    <connection from="J1_1_J1_2" to="J1_2_J2_2" fromLane="1" toLane="1" via=":J1_2_7_0" tl="J1_2" linkIndex="7" dir="r" state="o"/>
    <connection from="J1_1_J1_2" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_8_0" tl="J1_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J1_1_J1_2" to="J1_2_J0_2" fromLane="1" toLane="2" via=":J1_2_9_0" tl="J1_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_11_0" tl="J2_1" linkIndex="11" dir="r" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_12_0" tl="J2_1" linkIndex="12" dir="s" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_J2_2" fromLane="1" toLane="2" via=":J2_1_13_0" tl="J2_1" linkIndex="13" dir="l" state="o"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="1" toLane="1" via=":J1_2_J0_2_bay_0_0" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="2" toLane="2" via=":J1_2_J0_2_bay_0_1" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="2" toLane="3" via=":J1_2_J0_2_bay_0_2" dir="s" state="M"/>
    <connection from="J1_2_J0_2.L" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_3_0" tl="J0_2" linkIndex="3" dir="r" state="o"/>
    <connection from="J1_2_J0_2.L" to="J0_2_J0_1" fromLane="3" toLane="2" via=":J0_2_4_0" tl="J0_2" linkIndex="4" dir="l" state="o"/>
    <connection from="J1_2_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_0_0" dir="r" state="w"/>
    <connection from="J1_2_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_1_0" dir="s" state="w"/>
    <connection from="J1_2_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_2_0" dir="l" state="w"/>
    <connection from="J1_2_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_6_0" dir="r" state="w"/>
    <connection from="J1_2_J1_3" to="J1_3_J1_4" fromLane="1" toLane="1" via=":J1_3_7_0" dir="s" state="w"/>
    <connection from="J1_2_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_8_0" dir="l" state="w"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="1" toLane="1" via=":J1_2_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="2" toLane="2" via=":J1_2_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="2" toLane="3" via=":J1_2_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_12_0" tl="J2_2" linkIndex="12" dir="r" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_13_0" tl="J2_2" linkIndex="13" dir="s" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J3_2" fromLane="2" toLane="2" via=":J2_2_13_1" tl="J2_2" linkIndex="14" dir="s" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J2_3" fromLane="3" toLane="2" via=":J2_2_15_0" tl="J2_2" linkIndex="15" dir="l" state="o"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_4" fromLane="1" toLane="1" via=":J0_3_3_0" dir="r" state="s"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_2" fromLane="1" toLane="2" via=":J0_3_4_0" dir="l" state="s"/>
    <connection from="J1_3_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_0_0" tl="J1_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J1_3_J1_2" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_1_0" tl="J1_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J1_3_J1_2" to="J1_2_J2_2" fromLane="1" toLane="2" via=":J1_2_2_0" tl="J1_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J1_3_J1_4" to="J1_4_J2_4" fromLane="1" toLane="1" via=":J1_4_7_0" tl="J1_4" linkIndex="7" dir="r" state="o"/>
    <connection from="J1_3_J1_4" to="J1_4_J1_5" fromLane="1" toLane="1" via=":J1_4_8_0" tl="J1_4" linkIndex="8" dir="s" state="o"/>
    <connection from="J1_3_J1_4" to="J1_4_J0_4" fromLane="1" toLane="2" via=":J1_4_9_0" tl="J1_4" linkIndex="9" dir="l" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J2_2" fromLane="1" toLane="1" via=":J2_3_11_0" tl="J2_3" linkIndex="11" dir="r" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_12_0" tl="J2_3" linkIndex="12" dir="s" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J2_4" fromLane="1" toLane="2" via=":J2_3_13_0" tl="J2_3" linkIndex="13" dir="l" state="o"/>
    <connection from="J1_4_J0_4" to="J1_4_J0_4.L" fromLane="1" toLane="1" via=":J1_4_J0_4_bay_0_0" dir="s" state="M"/>
    <connection from="J1_4_J0_4" to="J1_4_J0_4.L" fromLane="2" toLane="2" via=":J1_4_J0_4_bay_0_1" dir="s" state="M"/>
    <connection from="J1_4_J0_4" to="J1_4_J0_4.L" fromLane="2" toLane="3" via=":J1_4_J0_4_bay_0_2" dir="s" state="M"/>
    <connection from="J1_4_J0_4.L" to="J0_4_J0_5" fromLane="1" toLane="1" via=":J0_4_3_0" tl="J0_4" linkIndex="3" dir="r" state="o"/>
    <connection from="J1_4_J0_4.L" to="J0_4_J0_3" fromLane="3" toLane="2" via=":J0_4_4_0" tl="J0_4" linkIndex="4" dir="l" state="o"/>
    <connection from="J1_4_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_0_0" dir="r" state="w"/>
    <connection from="J1_4_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_1_0" dir="s" state="w"/>
    <connection from="J1_4_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_2_0" dir="l" state="w"/>
    <connection from="J1_4_J1_5" to="J1_5_J2_5" fromLane="1" toLane="1" via=":J1_5_3_0" dir="r" state="s"/>
    <connection from="J1_4_J1_5" to="J1_5_J0_5" fromLane="1" toLane="2" via=":J1_5_4_0" dir="l" state="s"/>
    <connection from="J1_4_J2_4" to="J1_4_J2_4.L" fromLane="1" toLane="1" via=":J1_4_J2_4_bay_0_0" dir="s" state="M"/>
    <connection from="J1_4_J2_4" to="J1_4_J2_4.L" fromLane="2" toLane="2" via=":J1_4_J2_4_bay_0_1" dir="s" state="M"/>
    <connection from="J1_4_J2_4" to="J1_4_J2_4.L" fromLane="2" toLane="3" via=":J1_4_J2_4_bay_0_2" dir="s" state="M"/>
    <connection from="J1_4_J2_4.L" to="J2_4_J2_3" fromLane="1" toLane="1" via=":J2_4_12_0" tl="J2_4" linkIndex="12" dir="r" state="o"/>
    <connection from="J1_4_J2_4.L" to="J2_4_J3_4" fromLane="1" toLane="1" via=":J2_4_13_0" tl="J2_4" linkIndex="13" dir="s" state="o"/>
    <connection from="J1_4_J2_4.L" to="J2_4_J3_4" fromLane="2" toLane="2" via=":J2_4_13_1" tl="J2_4" linkIndex="14" dir="s" state="o"/>
    <connection from="J1_4_J2_4.L" to="J2_4_J2_5" fromLane="3" toLane="2" via=":J2_4_15_0" tl="J2_4" linkIndex="15" dir="l" state="o"/>
    <connection from="J1_5_J0_5" to="J0_5_J0_4" fromLane="1" toLane="1" via=":J0_5_0_0" dir="l" state="M"/>
    <connection from="J1_5_J0_5" to="J0_5_J0_4" fromLane="2" toLane="2" via=":J0_5_0_1" dir="l" state="M"/>
    <connection from="J1_5_J1_4" to="J1_4_J0_4" fromLane="1" toLane="1" via=":J1_4_0_0" tl="J1_4" linkIndex="0" dir="r" state="o"/>
    <connection from="J1_5_J1_4" to="J1_4_J1_3" fromLane="1" toLane="1" via=":J1_4_1_0" tl="J1_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J1_5_J1_4" to="J1_4_J2_4" fromLane="1" toLane="2" via=":J1_4_2_0" tl="J1_4" linkIndex="2" dir="l" state="o"/>
    <connection from="J1_5_J2_5" to="J2_5_J2_4" fromLane="1" toLane="1" via=":J2_5_5_0" tl="J2_5" linkIndex="5" dir="r" state="o"/>
    <connection from="J1_5_J2_5" to="J2_5_EL_north_T" fromLane="1" toLane="1" via=":J2_5_6_0" tl="J2_5" linkIndex="6" dir="s" state="o"/>
    <connection from="J1_5_J2_5" to="J2_5_EL_north_T" fromLane="2" toLane="2" via=":J2_5_6_1" tl="J2_5" linkIndex="7" dir="s" state="o"/>
    <connection from="J2_0_EL_south_T" to="EL_south_T_J3_0" fromLane="1" toLane="1" via=":EL_south_T_5_0" dir="s" state="M"/>
    <connection from="J2_0_EL_south_T" to="EL_south_T_J3_0" fromLane="2" toLane="2" via=":EL_south_T_5_1" dir="s" state="M"/>
    <connection from="J2_0_EL_south_T" to="EL_south_T_EL_south_top" fromLane="2" toLane="1" via=":EL_south_T_7_0" dir="l" state="m"/>
    <connection from="J2_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_2_0" dir="r" state="m"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_3_0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_0" fromLane="2" toLane="2" via=":J1_0_3_1" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="1" toLane="1" via=":J2_0_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="2" toLane="2" via=":J2_0_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="2" toLane="3" via=":J2_0_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_7_0" tl="J2_1" linkIndex="7" dir="r" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_8_0" tl="J2_1" linkIndex="8" dir="s" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J2_2" fromLane="2" toLane="2" via=":J2_1_8_1" tl="J2_1" linkIndex="9" dir="s" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J1_1" fromLane="3" toLane="1" via=":J2_1_10_0" tl="J2_1" linkIndex="10" dir="l" state="o"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_3_0" dir="r" state="w"/>
    <connection from="J2_1_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_4_0" dir="s" state="w"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_5_0" dir="l" state="w"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="1" toLane="1" via=":J2_1_J2_0_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="2" toLane="2" via=":J2_1_J2_0_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="2" toLane="3" via=":J2_1_J2_0_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J2_0.L" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_0_0" tl="J2_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_1_J2_0.L" to="J2_0_EL_south_T" fromLane="3" toLane="2" via=":J2_0_1_0" tl="J2_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J2_1_J2_2" to="J2_1_J2_2.L" fromLane="1" toLane="1" via=":J2_1_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to="J2_1_J2_2.L" fromLane="2" toLane="2" via=":J2_1_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to="J2_1_J2_2.L" fromLane="2" toLane="3" via=":J2_1_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_8_0" tl="J2_2" linkIndex="8" dir="r" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J2_3" fromLane="1" toLane="1" via=":J2_2_9_0" tl="J2_2" linkIndex="9" dir="s" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J2_3" fromLane="2" toLane="2" via=":J2_2_9_1" tl="J2_2" linkIndex="10" dir="s" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J1_2" fromLane="3" toLane="2" via=":J2_2_11_0" tl="J2_2" linkIndex="11" dir="l" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_13_0" tl="J3_1" linkIndex="13" dir="r" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_14_0" tl="J3_1" linkIndex="14" dir="s" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_2" fromLane="1" toLane="3" via=":J3_1_15_0" tl="J3_1" linkIndex="15" dir="l" state="o"/>
    <connection from="J2_2_J1_2" to="J2_2_J1_2.L" fromLane="1" toLane="1" via=":J2_2_J1_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to="J2_2_J1_2.L" fromLane="2" toLane="2" via=":J2_2_J1_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to="J2_2_J1_2.L" fromLane="2" toLane="3" via=":J2_2_J1_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J1_2.L" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_3_0" tl="J1_2" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_2_J1_2.L" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_4_0" tl="J1_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J2_2_J1_2.L" to="J1_2_J0_2" fromLane="2" toLane="2" via=":J1_2_4_1" tl="J1_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J2_2_J1_2.L" to="J1_2_J1_1" fromLane="3" toLane="1" via=":J1_2_6_0" tl="J1_2" linkIndex="6" dir="l" state="o"/>
    <connection from="J2_2_J2_1" to="J2_2_J2_1.L" fromLane="1" toLane="1" via=":J2_2_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to="J2_2_J2_1.L" fromLane="2" toLane="2" via=":J2_2_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to="J2_2_J2_1.L" fromLane="2" toLane="3" via=":J2_2_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_0_0" tl="J2_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_1_0" tl="J2_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J2_0" fromLane="2" toLane="2" via=":J2_1_1_1" tl="J2_1" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J3_1" fromLane="3" toLane="1" via=":J2_1_3_0" tl="J2_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_2_J2_3" to="J2_2_J2_3.L" fromLane="1" toLane="1" via=":J2_2_J2_3_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to="J2_2_J2_3.L" fromLane="2" toLane="2" via=":J2_2_J2_3_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to="J2_2_J2_3.L" fromLane="2" toLane="3" via=":J2_2_J2_3_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J2_3.L" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_7_0" tl="J2_3" linkIndex="7" dir="r" state="o"/>
    <connection from="J2_2_J2_3.L" to="J2_3_J2_4" fromLane="1" toLane="1" via=":J2_3_8_0" tl="J2_3" linkIndex="8" dir="s" state="o"/>
    <connection from="J2_2_J2_3.L" to="J2_3_J2_4" fromLane="2" toLane="2" via=":J2_3_8_1" tl="J2_3" linkIndex="9" dir="s" state="o"/>
    <connection from="J2_2_J2_3.L" to="J2_3_J1_3" fromLane="3" toLane="1" via=":J2_3_10_0" tl="J2_3" linkIndex="10" dir="l" state="o"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="1" toLane="1" via=":J2_2_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="2" toLane="2" via=":J2_2_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="2" toLane="3" via=":J2_2_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_15_0" tl="J3_2" linkIndex="15" dir="r" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_16_0" tl="J3_2" linkIndex="16" dir="s" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J4_2" fromLane="2" toLane="2" via=":J3_2_16_1" tl="J3_2" linkIndex="17" dir="s" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J3_3" fromLane="3" toLane="2" via=":J3_2_18_0" tl="J3_2" linkIndex="18" dir="l" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J3_3" fromLane="3" toLane="3" via=":J3_2_18_1" tl="J3_2" linkIndex="19" dir="l" state="o"/>
    <connection from="J2_3_J1_3" to="J1_3_J1_4" fromLane="1" toLane="1" via=":J1_3_3_0" dir="r" state="w"/>
    <connection from="J2_3_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_4_0" dir="s" state="w"/>
    <connection from="J2_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_5_0" dir="l" state="w"/>
    <connection from="J2_3_J2_2" to="J2_3_J2_2.L" fromLane="1" toLane="1" via=":J2_3_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to="J2_3_J2_2.L" fromLane="2" toLane="2" via=":J2_3_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to="J2_3_J2_2.L" fromLane="2" toLane="3" via=":J2_3_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J1_2" fromLane="1" toLane="1" via=":J2_2_0_0" tl="J2_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_1_0" tl="J2_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J2_1" fromLane="2" toLane="2" via=":J2_2_1_1" tl="J2_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J3_2" fromLane="3" toLane="2" via=":J2_2_3_0" tl="J2_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_3_J2_4" to="J2_3_J2_4.L" fromLane="1" toLane="1" via=":J2_3_J2_4_bay_0_0" dir="s" state="M"/>
    <connection from="J2_3_J2_4" to="J2_3_J2_4.L" fromLane="2" toLane="2" via=":J2_3_J2_4_bay_0_1" dir="s" state="M"/>
    <connection from="J2_3_J2_4" to="J2_3_J2_4.L" fromLane="2" toLane="3" via=":J2_3_J2_4_bay_0_2" dir="s" state="M"/>
    <connection from="J2_3_J2_4.L" to="J2_4_J3_4" fromLane="1" toLane="1" via=":J2_4_8_0" tl="J2_4" linkIndex="8" dir="r" state="o"/>
    <connection from="J2_3_J2_4.L" to="J2_4_J2_5" fromLane="1" toLane="1" via=":J2_4_9_0" tl="J2_4" linkIndex="9" dir="s" state="o"/>
    <connection from="J2_3_J2_4.L" to="J2_4_J2_5" fromLane="2" toLane="2" via=":J2_4_9_1" tl="J2_4" linkIndex="10" dir="s" state="o"/>
    <connection from="J2_3_J2_4.L" to="J2_4_J1_4" fromLane="3" toLane="2" via=":J2_4_11_0" tl="J2_4" linkIndex="11" dir="l" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_13_0" tl="J3_3" linkIndex="13" dir="r" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_14_0" tl="J3_3" linkIndex="14" dir="s" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_4" fromLane="1" toLane="3" via=":J3_3_15_0" tl="J3_3" linkIndex="15" dir="l" state="o"/>
    <connection from="J2_4_J1_4" to="J2_4_J1_4.L" fromLane="1" toLane="1" via=":J2_4_J1_4_bay_0_0" dir="s" state="M"/>
    <connection from="J2_4_J1_4" to="J2_4_J1_4.L" fromLane="2" toLane="2" via=":J2_4_J1_4_bay_0_1" dir="s" state="M"/>
    <connection from="J2_4_J1_4" to="J2_4_J1_4.L" fromLane="2" toLane="3" via=":J2_4_J1_4_bay_0_2" dir="s" state="M"/>
    <connection from="J2_4_J1_4.L" to="J1_4_J1_5" fromLane="1" toLane="1" via=":J1_4_3_0" tl="J1_4" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_4_J1_4.L" to="J1_4_J0_4" fromLane="1" toLane="1" via=":J1_4_4_0" tl="J1_4" linkIndex="4" dir="s" state="o"/>
    <connection from="J2_4_J1_4.L" to="J1_4_J0_4" fromLane="2" toLane="2" via=":J1_4_4_1" tl="J1_4" linkIndex="5" dir="s" state="o"/>
    <connection from="J2_4_J1_4.L" to="J1_4_J1_3" fromLane="3" toLane="1" via=":J1_4_6_0" tl="J1_4" linkIndex="6" dir="l" state="o"/>
    <connection from="J2_4_J2_3" to="J2_4_J2_3.L" fromLane="1" toLane="1" via=":J2_4_J2_3_bay_0_0" dir="s" state="M"/>
    <connection from="J2_4_J2_3" to="J2_4_J2_3.L" fromLane="2" toLane="2" via=":J2_4_J2_3_bay_0_1" dir="s" state="M"/>
    <connection from="J2_4_J2_3" to="J2_4_J2_3.L" fromLane="2" toLane="3" via=":J2_4_J2_3_bay_0_2" dir="s" state="M"/>
    <connection from="J2_4_J2_3.L" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_0_0" tl="J2_3" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_4_J2_3.L" to="J2_3_J2_2" fromLane="1" toLane="1" via=":J2_3_1_0" tl="J2_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_4_J2_3.L" to="J2_3_J2_2" fromLane="2" toLane="2" via=":J2_3_1_1" tl="J2_3" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_4_J2_3.L" to="J2_3_J3_3" fromLane="3" toLane="1" via=":J2_3_3_0" tl="J2_3" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_4_J2_5" to="J2_4_J2_5.L" fromLane="1" toLane="1" via=":J2_4_J2_5_bay_0_0" dir="s" state="M"/>
    <connection from="J2_4_J2_5" to="J2_4_J2_5.L" fromLane="2" toLane="2" via=":J2_4_J2_5_bay_0_1" dir="s" state="M"/>
    <connection from="J2_4_J2_5" to="J2_4_J2_5.L" fromLane="2" toLane="3" via=":J2_4_J2_5_bay_0_2" dir="s" state="M"/>
    <connection from="J2_4_J2_5.L" to="J2_5_EL_north_T" fromLane="1" toLane="1" via=":J2_5_3_0" tl="J2_5" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_4_J2_5.L" to="J2_5_J1_5" fromLane="3" toLane="2" via=":J2_5_4_0" tl="J2_5" linkIndex="4" dir="l" state="o"/>
    <connection from="J2_4_J3_4" to="J2_4_J3_4.L" fromLane="1" toLane="1" via=":J2_4_J3_4_bay_0_0" dir="s" state="M"/>
    <connection from="J2_4_J3_4" to="J2_4_J3_4.L" fromLane="2" toLane="2" via=":J2_4_J3_4_bay_0_1" dir="s" state="M"/>
    <connection from="J2_4_J3_4" to="J2_4_J3_4.L" fromLane="2" toLane="3" via=":J2_4_J3_4_bay_0_2" dir="s" state="M"/>
    <connection from="J2_4_J3_4.L" to="J3_4_J3_3" fromLane="1" toLane="1" via=":J3_4_15_0" tl="J3_4" linkIndex="15" dir="r" state="o"/>
    <connection from="J2_4_J3_4.L" to="J3_4_J4_4" fromLane="1" toLane="1" via=":J3_4_16_0" tl="J3_4" linkIndex="16" dir="s" state="o"/>
    <connection from="J2_4_J3_4.L" to="J3_4_J4_4" fromLane="2" toLane="2" via=":J3_4_16_1" tl="J3_4" linkIndex="17" dir="s" state="o"/>
    <connection from="J2_4_J3_4.L" to="J3_4_J3_5" fromLane="3" toLane="2" via=":J3_4_18_0" tl="J3_4" linkIndex="18" dir="l" state="o"/>
    <connection from="J2_4_J3_4.L" to="J3_4_J3_5" fromLane="3" toLane="3" via=":J3_4_18_1" tl="J3_4" linkIndex="19" dir="l" state="o"/>
    <connection from="J2_5_EL_north_T" to="EL_north_T_EL_north_top" fromLane="1" toLane="0" via=":EL_north_T_5_0" dir="r" state="m"/>
    <connection from="J2_5_EL_north_T" to="EL_north_T_J3_5" fromLane="1" toLane="1" via=":EL_north_T_6_0" dir="s" state="M"/>
    <connection from="J2_5_EL_north_T" to="EL_north_T_J3_5" fromLane="2" toLane="2" via=":EL_north_T_6_1" dir="s" state="M"/>
    <connection from="J2_5_J1_5" to="J1_5_J0_5" fromLane="1" toLane="1" via=":J1_5_0_0" dir="s" state="M"/>
    <connection from="J2_5_J1_5" to="J1_5_J0_5" fromLane="2" toLane="2" via=":J1_5_0_1" dir="s" state="M"/>
    <connection from="J2_5_J1_5" to="J1_5_J1_4" fromLane="2" toLane="1" via=":J1_5_2_0" dir="l" state="m"/>
    <connection from="J2_5_J2_4" to="J2_5_J2_4.L" fromLane="1" toLane="1" via=":J2_5_J2_4_bay_0_0" dir="s" state="M"/>
    <connection from="J2_5_J2_4" to="J2_5_J2_4.L" fromLane="2" toLane="2" via=":J2_5_J2_4_bay_0_1" dir="s" state="M"/>
    <connection from="J2_5_J2_4" to="J2_5_J2_4.L" fromLane="2" toLane="3" via=":J2_5_J2_4_bay_0_2" dir="s" state="M"/>
    <connection from="J2_5_J2_4.L" to="J2_4_J1_4" fromLane="1" toLane="1" via=":J2_4_0_0" tl="J2_4" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_5_J2_4.L" to="J2_4_J2_3" fromLane="1" toLane="1" via=":J2_4_1_0" tl="J2_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_5_J2_4.L" to="J2_4_J2_3" fromLane="2" toLane="2" via=":J2_4_1_1" tl="J2_4" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_5_J2_4.L" to="J2_4_J3_4" fromLane="3" toLane="2" via=":J2_4_3_0" tl="J2_4" linkIndex="3" dir="l" state="o"/>
    <connection from="J3_0_EL_south_T" to="EL_south_T_EL_south_top" fromLane="1" toLane="0" via=":EL_south_T_2_0" dir="r" state="m"/>
    <connection from="J3_0_EL_south_T" to="EL_south_T_J2_0" fromLane="1" toLane="1" via=":EL_south_T_3_0" dir="s" state="M"/>
    <connection from="J3_0_EL_south_T" to="EL_south_T_J2_0" fromLane="2" toLane="2" via=":EL_south_T_3_1" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="1" toLane="1" via=":J3_0_J3_1_bay_0_0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="2" toLane="2" via=":J3_0_J3_1_bay_0_1" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="3" toLane="3" via=":J3_0_J3_1_bay_0_2" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="3" toLane="4" via=":J3_0_J3_1_bay_0_3" dir="s" state="M"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_8_0" tl="J3_1" linkIndex="8" dir="r" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_9_0" tl="J3_1" linkIndex="9" dir="s" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J3_2" fromLane="2" toLane="2" via=":J3_1_9_1" tl="J3_1" linkIndex="10" dir="s" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J3_2" fromLane="3" toLane="3" via=":J3_1_9_2" tl="J3_1" linkIndex="11" dir="s" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J2_1" fromLane="4" toLane="1" via=":J3_1_12_0" tl="J3_1" linkIndex="12" dir="l" state="o"/>
    <connection from="J3_0_J4_0" to="J3_0_J4_0.L" fromLane="1" toLane="1" via=":J3_0_J4_0_bay_0_0" dir="s" state="M"/>
    <connection from="J3_0_J4_0" to="J3_0_J4_0.L" fromLane="2" toLane="2" via=":J3_0_J4_0_bay_0_1" dir="s" state="M"/>
    <connection from="J3_0_J4_0" to="J3_0_J4_0.L" fromLane="2" toLane="3" via=":J3_0_J4_0_bay_0_2" dir="s" state="M"/>
    <connection from="J3_0_J4_0.L" to="J4_0_J5_0" fromLane="1" toLane="1" via=":J4_0_5_0" tl="J4_0" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_0_J4_0.L" to="J4_0_J5_0" fromLane="2" toLane="2" via=":J4_0_5_1" tl="J4_0" linkIndex="6" dir="s" state="o"/>
    <connection from="J3_0_J4_0.L" to="J4_0_J4_1" fromLane="3" toLane="2" via=":J4_0_7_0" tl="J4_0" linkIndex="7" dir="l" state="o"/>
    <connection from="J3_1_J2_1" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_4_0" tl="J2_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_1_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_5_0" tl="J2_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_1_J2_1" to="J2_1_J2_0" fromLane="1" toLane="2" via=":J2_1_6_0" tl="J2_1" linkIndex="6" dir="l" state="o"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="1" toLane="1" via=":J3_1_J3_0_bay_0_0" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="2" toLane="2" via=":J3_1_J3_0_bay_0_1" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="3" toLane="3" via=":J3_1_J3_0_bay_0_2" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="3" toLane="4" via=":J3_1_J3_0_bay_0_3" dir="s" state="M"/>
    <connection from="J3_1_J3_0.L" to="J3_0_EL_south_T" fromLane="1" toLane="1" via=":J3_0_0_0" tl="J3_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_1_J3_0.L" to="J3_0_J4_0" fromLane="4" toLane="2" via=":J3_0_1_0" tl="J3_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="1" toLane="1" via=":J3_1_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="2" toLane="2" via=":J3_1_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="3" toLane="3" via=":J3_1_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="3" toLane="4" via=":J3_1_J3_2_bay_0_3" dir="s" state="M"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_10_0" tl="J3_2" linkIndex="10" dir="r" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_11_0" tl="J3_2" linkIndex="11" dir="s" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J3_3" fromLane="2" toLane="2" via=":J3_2_11_1" tl="J3_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J3_3" fromLane="3" toLane="3" via=":J3_2_11_2" tl="J3_2" linkIndex="13" dir="s" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J2_2" fromLane="4" toLane="2" via=":J3_2_14_0" tl="J3_2" linkIndex="14" dir="l" state="o"/>
    <connection from="J3_1_J4_1" to="J4_1_J4_0" fromLane="1" toLane="1" via=":J4_1_11_0" tl="J4_1" linkIndex="11" dir="r" state="o"/>
    <connection from="J3_1_J4_1" to="J4_1_J5_1" fromLane="1" toLane="1" via=":J4_1_12_0" tl="J4_1" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_1_J4_1" to="J4_1_J4_2" fromLane="1" toLane="2" via=":J4_1_13_0" tl="J4_1" linkIndex="13" dir="l" state="o"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="1" toLane="1" via=":J3_2_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="2" toLane="2" via=":J3_2_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="2" toLane="3" via=":J3_2_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J2_3" fromLane="1" toLane="1" via=":J2_2_4_0" tl="J2_2" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J1_2" fromLane="1" toLane="1" via=":J2_2_5_0" tl="J2_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J1_2" fromLane="2" toLane="2" via=":J2_2_5_1" tl="J2_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J2_1" fromLane="3" toLane="2" via=":J2_2_7_0" tl="J2_2" linkIndex="7" dir="l" state="o"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="1" toLane="1" via=":J3_2_J3_1_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="2" toLane="2" via=":J3_2_J3_1_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="3" toLane="3" via=":J3_2_J3_1_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="3" toLane="4" via=":J3_2_J3_1_bay_0_3" dir="s" state="M"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_0_0" tl="J3_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_1_0" tl="J3_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J3_0" fromLane="2" toLane="2" via=":J3_1_1_1" tl="J3_1" linkIndex="2" dir="s" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J3_0" fromLane="3" toLane="3" via=":J3_1_1_2" tl="J3_1" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J4_1" fromLane="4" toLane="1" via=":J3_1_4_0" tl="J3_1" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="1" toLane="1" via=":J3_2_J3_3_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="2" toLane="2" via=":J3_2_J3_3_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="3" toLane="3" via=":J3_2_J3_3_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="3" toLane="4" via=":J3_2_J3_3_bay_0_3" dir="s" state="M"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_8_0" tl="J3_3" linkIndex="8" dir="r" state="o"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J3_4" fromLane="1" toLane="1" via=":J3_3_9_0" tl="J3_3" linkIndex="9" dir="s" state="o"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J3_4" fromLane="2" toLane="2" via=":J3_3_9_1" tl="J3_3" linkIndex="10" dir="s" state="o"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J3_4" fromLane="3" toLane="3" via=":J3_3_9_2" tl="J3_3" linkIndex="11" dir="s" state="o"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J2_3" fromLane="4" toLane="1" via=":J3_3_12_0" tl="J3_3" linkIndex="12" dir="l" state="o"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="1" toLane="1" via=":J3_2_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="2" toLane="2" via=":J3_2_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="2" toLane="3" via=":J3_2_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_12_0" tl="J4_2" linkIndex="12" dir="r" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J5_2" fromLane="1" toLane="1" via=":J4_2_13_0" tl="J4_2" linkIndex="13" dir="s" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J5_2" fromLane="2" toLane="2" via=":J4_2_13_1" tl="J4_2" linkIndex="14" dir="s" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J4_3" fromLane="3" toLane="2" via=":J4_2_15_0" tl="J4_2" linkIndex="15" dir="l" state="o"/>
    <connection from="J3_3_J2_3" to="J2_3_J2_4" fromLane="1" toLane="1" via=":J2_3_4_0" tl="J2_3" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_3_J2_3" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_5_0" tl="J2_3" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_3_J2_3" to="J2_3_J2_2" fromLane="1" toLane="2" via=":J2_3_6_0" tl="J2_3" linkIndex="6" dir="l" state="o"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="1" toLane="1" via=":J3_3_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="2" toLane="2" via=":J3_3_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="3" toLane="3" via=":J3_3_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="3" toLane="4" via=":J3_3_J3_2_bay_0_3" dir="s" state="M"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_0_0" tl="J3_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_1_0" tl="J3_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J3_1" fromLane="2" toLane="2" via=":J3_2_1_1" tl="J3_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J3_1" fromLane="3" toLane="3" via=":J3_2_1_2" tl="J3_2" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J4_2" fromLane="4" toLane="2" via=":J3_2_4_0" tl="J3_2" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_3_J3_4" to="J3_3_J3_4.L" fromLane="1" toLane="1" via=":J3_3_J3_4_bay_0_0" dir="s" state="M"/>
    <connection from="J3_3_J3_4" to="J3_3_J3_4.L" fromLane="2" toLane="2" via=":J3_3_J3_4_bay_0_1" dir="s" state="M"/>
    <connection from="J3_3_J3_4" to="J3_3_J3_4.L" fromLane="3" toLane="3" via=":J3_3_J3_4_bay_0_2" dir="s" state="M"/>
    <connection from="J3_3_J3_4" to="J3_3_J3_4.L" fromLane="3" toLane="4" via=":J3_3_J3_4_bay_0_3" dir="s" state="M"/>
    <connection from="J3_3_J3_4.L" to="J3_4_J4_4" fromLane="1" toLane="1" via=":J3_4_10_0" tl="J3_4" linkIndex="10" dir="r" state="o"/>
    <connection from="J3_3_J3_4.L" to="J3_4_J3_5" fromLane="1" toLane="1" via=":J3_4_11_0" tl="J3_4" linkIndex="11" dir="s" state="o"/>
    <connection from="J3_3_J3_4.L" to="J3_4_J3_5" fromLane="2" toLane="2" via=":J3_4_11_1" tl="J3_4" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_3_J3_4.L" to="J3_4_J3_5" fromLane="3" toLane="3" via=":J3_4_11_2" tl="J3_4" linkIndex="13" dir="s" state="o"/>
    <connection from="J3_3_J3_4.L" to="J3_4_J2_4" fromLane="4" toLane="2" via=":J3_4_14_0" tl="J3_4" linkIndex="14" dir="l" state="o"/>
    <connection from="J3_3_J4_3" to="J4_3_J4_2" fromLane="1" toLane="1" via=":J4_3_11_0" tl="J4_3" linkIndex="11" dir="r" state="o"/>
    <connection from="J3_3_J4_3" to="J4_3_J5_3" fromLane="1" toLane="1" via=":J4_3_12_0" tl="J4_3" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_3_J4_3" to="J4_3_J4_4" fromLane="1" toLane="2" via=":J4_3_13_0" tl="J4_3" linkIndex="13" dir="l" state="o"/>
    <connection from="J3_4_J2_4" to="J3_4_J2_4.L" fromLane="1" toLane="1" via=":J3_4_J2_4_bay_0_0" dir="s" state="M"/>
    <connection from="J3_4_J2_4" to="J3_4_J2_4.L" fromLane="2" toLane="2" via=":J3_4_J2_4_bay_0_1" dir="s" state="M"/>
    <connection from="J3_4_J2_4" to="J3_4_J2_4.L" fromLane="2" toLane="3" via=":J3_4_J2_4_bay_0_2" dir="s" state="M"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J2_5" fromLane="1" toLane="1" via=":J2_4_4_0" tl="J2_4" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J1_4" fromLane="1" toLane="1" via=":J2_4_5_0" tl="J2_4" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J1_4" fromLane="2" toLane="2" via=":J2_4_5_1" tl="J2_4" linkIndex="6" dir="s" state="o"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J2_3" fromLane="3" toLane="2" via=":J2_4_7_0" tl="J2_4" linkIndex="7" dir="l" state="o"/>
    <connection from="J3_4_J3_3" to="J3_4_J3_3.L" fromLane="1" toLane="1" via=":J3_4_J3_3_bay_0_0" dir="s" state="M"/>
    <connection from="J3_4_J3_3" to="J3_4_J3_3.L" fromLane="2" toLane="2" via=":J3_4_J3_3_bay_0_1" dir="s" state="M"/>
    <connection from="J3_4_J3_3" to="J3_4_J3_3.L" fromLane="3" toLane="3" via=":J3_4_J3_3_bay_0_2" dir="s" state="M"/>
    <connection from="J3_4_J3_3" to="J3_4_J3_3.L" fromLane="3" toLane="4" via=":J3_4_J3_3_bay_0_3" dir="s" state="M"/>
    <connection from="J3_4_J3_3.L" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_0_0" tl="J3_3" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_4_J3_3.L" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_1_0" tl="J3_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_4_J3_3.L" to="J3_3_J3_2" fromLane="2" toLane="2" via=":J3_3_1_1" tl="J3_3" linkIndex="2" dir="s" state="o"/>
    <connection from="J3_4_J3_3.L" to="J3_3_J3_2" fromLane="3" toLane="3" via=":J3_3_1_2" tl="J3_3" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_4_J3_3.L" to="J3_3_J4_3" fromLane="4" toLane="1" via=":J3_3_4_0" tl="J3_3" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_4_J3_5" to="J3_4_J3_5.L" fromLane="1" toLane="1" via=":J3_4_J3_5_bay_0_0" dir="s" state="M"/>
    <connection from="J3_4_J3_5" to="J3_4_J3_5.L" fromLane="2" toLane="2" via=":J3_4_J3_5_bay_0_1" dir="s" state="M"/>
    <connection from="J3_4_J3_5" to="J3_4_J3_5.L" fromLane="3" toLane="3" via=":J3_4_J3_5_bay_0_2" dir="s" state="M"/>
    <connection from="J3_4_J3_5" to="J3_4_J3_5.L" fromLane="3" toLane="4" via=":J3_4_J3_5_bay_0_3" dir="s" state="M"/>
    <connection from="J3_4_J3_5.L" to="J3_5_J4_5" fromLane="1" toLane="1" via=":J3_5_4_0" tl="J3_5" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_4_J3_5.L" to="J3_5_EL_north_T" fromLane="4" toLane="2" via=":J3_5_5_0" tl="J3_5" linkIndex="5" dir="l" state="o"/>
    <connection from="J3_4_J4_4" to="J3_4_J4_4.L" fromLane="1" toLane="1" via=":J3_4_J4_4_bay_0_0" dir="s" state="M"/>
    <connection from="J3_4_J4_4" to="J3_4_J4_4.L" fromLane="2" toLane="2" via=":J3_4_J4_4_bay_0_1" dir="s" state="M"/>
    <connection from="J3_4_J4_4" to="J3_4_J4_4.L" fromLane="2" toLane="3" via=":J3_4_J4_4_bay_0_2" dir="s" state="M"/>
    <connection from="J3_4_J4_4.L" to="J4_4_J4_3" fromLane="1" toLane="1" via=":J4_4_12_0" tl="J4_4" linkIndex="12" dir="r" state="o"/>
    <connection from="J3_4_J4_4.L" to="J4_4_J5_4" fromLane="1" toLane="1" via=":J4_4_13_0" tl="J4_4" linkIndex="13" dir="s" state="o"/>
    <connection from="J3_4_J4_4.L" to="J4_4_J5_4" fromLane="2" toLane="2" via=":J4_4_13_1" tl="J4_4" linkIndex="14" dir="s" state="o"/>
    <connection from="J3_4_J4_4.L" to="J4_4_J4_5" fromLane="3" toLane="2" via=":J4_4_15_0" tl="J4_4" linkIndex="15" dir="l" state="o"/>
    <connection from="J3_5_EL_north_T" to="EL_north_T_J2_5" fromLane="1" toLane="1" via=":EL_north_T_0_0" dir="s" state="M"/>
    <connection from="J3_5_EL_north_T" to="EL_north_T_J2_5" fromLane="2" toLane="2" via=":EL_north_T_0_1" dir="s" state="M"/>
    <connection from="J3_5_EL_north_T" to="EL_north_T_EL_north_top" fromLane="2" toLane="1" via=":EL_north_T_2_0" dir="l" state="m"/>
    <connection from="J3_5_J3_4" to="J3_5_J3_4.L" fromLane="1" toLane="1" via=":J3_5_J3_4_bay_0_0" dir="s" state="M"/>
    <connection from="J3_5_J3_4" to="J3_5_J3_4.L" fromLane="2" toLane="2" via=":J3_5_J3_4_bay_0_1" dir="s" state="M"/>
    <connection from="J3_5_J3_4" to="J3_5_J3_4.L" fromLane="3" toLane="3" via=":J3_5_J3_4_bay_0_2" dir="s" state="M"/>
    <connection from="J3_5_J3_4" to="J3_5_J3_4.L" fromLane="3" toLane="4" via=":J3_5_J3_4_bay_0_3" dir="s" state="M"/>
    <connection from="J3_5_J3_4.L" to="J3_4_J2_4" fromLane="1" toLane="1" via=":J3_4_0_0" tl="J3_4" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_5_J3_4.L" to="J3_4_J3_3" fromLane="1" toLane="1" via=":J3_4_1_0" tl="J3_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_5_J3_4.L" to="J3_4_J3_3" fromLane="2" toLane="2" via=":J3_4_1_1" tl="J3_4" linkIndex="2" dir="s" state="o"/>
    <connection from="J3_5_J3_4.L" to="J3_4_J3_3" fromLane="3" toLane="3" via=":J3_4_1_2" tl="J3_4" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_5_J3_4.L" to="J3_4_J4_4" fromLane="4" toLane="2" via=":J3_4_4_0" tl="J3_4" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_5_J4_5" to="J4_5_J4_4" fromLane="1" toLane="1" via=":J4_5_5_0" tl="J4_5" linkIndex="5" dir="r" state="o"/>
    <connection from="J3_5_J4_5" to="J4_5_J5_5" fromLane="1" toLane="1" via=":J4_5_6_0" tl="J4_5" linkIndex="6" dir="s" state="o"/>
    <connection from="J3_5_J4_5" to="J4_5_J5_5" fromLane="2" toLane="2" via=":J4_5_6_1" tl="J4_5" linkIndex="7" dir="s" state="o"/>
    <connection from="J4_0_J3_0" to="J3_0_J3_1" fromLane="1" toLane="1" via=":J3_0_2_0" tl="J3_0" linkIndex="2" dir="r" state="o"/>
    <connection from="J4_0_J3_0" to="J3_0_EL_south_T" fromLane="1" toLane="1" via=":J3_0_3_0" tl="J3_0" linkIndex="3" dir="s" state="o"/>
    <connection from="J4_0_J3_0" to="J3_0_EL_south_T" fromLane="2" toLane="2" via=":J3_0_3_1" tl="J3_0" linkIndex="4" dir="s" state="o"/>
    <connection from="J4_0_J4_1" to="J4_0_J4_1.L" fromLane="1" toLane="1" via=":J4_0_J4_1_bay_0_0" dir="s" state="M"/>
    <connection from="J4_0_J4_1" to="J4_0_J4_1.L" fromLane="2" toLane="2" via=":J4_0_J4_1_bay_0_1" dir="s" state="M"/>
    <connection from="J4_0_J4_1" to="J4_0_J4_1.L" fromLane="2" toLane="3" via=":J4_0_J4_1_bay_0_2" dir="s" state="M"/>
    <connection from="J4_0_J4_1.L" to="J4_1_J5_1" fromLane="1" toLane="1" via=":J4_1_7_0" tl="J4_1" linkIndex="7" dir="r" state="o"/>
    <connection from="J4_0_J4_1.L" to="J4_1_J4_2" fromLane="1" toLane="1" via=":J4_1_8_0" tl="J4_1" linkIndex="8" dir="s" state="o"/>
    <connection from="J4_0_J4_1.L" to="J4_1_J4_2" fromLane="2" toLane="2" via=":J4_1_8_1" tl="J4_1" linkIndex="9" dir="s" state="o"/>
    <connection from="J4_0_J4_1.L" to="J4_1_J3_1" fromLane="3" toLane="1" via=":J4_1_10_0" tl="J4_1" linkIndex="10" dir="l" state="o"/>
    <connection from="J4_0_J5_0" to="J5_0_J6_0" fromLane="1" toLane="1" via=":J5_0_5_0" dir="s" state="M"/>
    <connection from="J4_0_J5_0" to="J5_0_J6_0" fromLane="2" toLane="2" via=":J5_0_5_1" dir="s" state="M"/>
    <connection from="J4_0_J5_0" to="J5_0_J5_1" fromLane="2" toLane="1" via=":J5_0_7_0" dir="l" state="m"/>
    <connection from="J4_1_J3_1" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_5_0" tl="J3_1" linkIndex="5" dir="r" state="o"/>
    <connection from="J4_1_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_6_0" tl="J3_1" linkIndex="6" dir="s" state="o"/>
    <connection from="J4_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="3" via=":J3_1_7_0" tl="J3_1" linkIndex="7" dir="l" state="o"/>
    <connection from="J4_1_J4_0" to="J4_1_J4_0.L" fromLane="1" toLane="1" via=":J4_1_J4_0_bay_0_0" dir="s" state="M"/>
    <connection from="J4_1_J4_0" to="J4_1_J4_0.L" fromLane="2" toLane="2" via=":J4_1_J4_0_bay_0_1" dir="s" state="M"/>
    <connection from="J4_1_J4_0" to="J4_1_J4_0.L" fromLane="2" toLane="3" via=":J4_1_J4_0_bay_0_2" dir="s" state="M"/>
    <connection from="J4_1_J4_0.L" to="J4_0_J3_0" fromLane="1" toLane="1" via=":J4_0_0_0" tl="J4_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_1_J4_0.L" to="J4_0_J5_0" fromLane="3" toLane="2" via=":J4_0_1_0" tl="J4_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J4_1_J4_2" to="J4_1_J4_2.L" fromLane="1" toLane="1" via=":J4_1_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to="J4_1_J4_2.L" fromLane="2" toLane="2" via=":J4_1_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to="J4_1_J4_2.L" fromLane="2" toLane="3" via=":J4_1_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J5_2" fromLane="1" toLane="1" via=":J4_2_8_0" tl="J4_2" linkIndex="8" dir="r" state="o"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_9_0" tl="J4_2" linkIndex="9" dir="s" state="o"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J4_3" fromLane="2" toLane="2" via=":J4_2_9_1" tl="J4_2" linkIndex="10" dir="s" state="o"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J3_2" fromLane="3" toLane="2" via=":J4_2_11_0" tl="J4_2" linkIndex="11" dir="l" state="o"/>
    <connection from="J4_1_J5_1" to="J5_1_J5_0" fromLane="1" toLane="1" via=":J5_1_9_0" dir="r" state="w"/>
    <connection from="J4_1_J5_1" to="J5_1_J6_1" fromLane="1" toLane="1" via=":J5_1_10_0" dir="s" state="w"/>
    <connection from="J4_1_J5_1" to="J5_1_J5_2" fromLane="1" toLane="1" via=":J5_1_11_0" dir="l" state="w"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="1" toLane="1" via=":J4_2_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="2" toLane="2" via=":J4_2_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="2" toLane="3" via=":J4_2_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_5_0" tl="J3_2" linkIndex="5" dir="r" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_6_0" tl="J3_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J2_2" fromLane="2" toLane="2" via=":J3_2_6_1" tl="J3_2" linkIndex="7" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_1" fromLane="3" toLane="2" via=":J3_2_8_0" tl="J3_2" linkIndex="8" dir="l" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_1" fromLane="3" toLane="3" via=":J3_2_8_1" tl="J3_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J4_2_J4_1" to="J4_2_J4_1.L" fromLane="1" toLane="1" via=":J4_2_J4_1_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to="J4_2_J4_1.L" fromLane="2" toLane="2" via=":J4_2_J4_1_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to="J4_2_J4_1.L" fromLane="2" toLane="3" via=":J4_2_J4_1_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J4_1.L" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_0_0" tl="J4_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_2_J4_1.L" to="J4_1_J4_0" fromLane="1" toLane="1" via=":J4_1_1_0" tl="J4_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_2_J4_1.L" to="J4_1_J4_0" fromLane="2" toLane="2" via=":J4_1_1_1" tl="J4_1" linkIndex="2" dir="s" state="o"/>
    <connection from="J4_2_J4_1.L" to="J4_1_J5_1" fromLane="3" toLane="1" via=":J4_1_3_0" tl="J4_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J4_2_J4_3" to="J4_2_J4_3.L" fromLane="1" toLane="1" via=":J4_2_J4_3_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to="J4_2_J4_3.L" fromLane="2" toLane="2" via=":J4_2_J4_3_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to="J4_2_J4_3.L" fromLane="2" toLane="3" via=":J4_2_J4_3_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J4_3.L" to="J4_3_J5_3" fromLane="1" toLane="1" via=":J4_3_7_0" tl="J4_3" linkIndex="7" dir="r" state="o"/>
    <connection from="J4_2_J4_3.L" to="J4_3_J4_4" fromLane="1" toLane="1" via=":J4_3_8_0" tl="J4_3" linkIndex="8" dir="s" state="o"/>
    <connection from="J4_2_J4_3.L" to="J4_3_J4_4" fromLane="2" toLane="2" via=":J4_3_8_1" tl="J4_3" linkIndex="9" dir="s" state="o"/>
    <connection from="J4_2_J4_3.L" to="J4_3_J3_3" fromLane="3" toLane="1" via=":J4_3_10_0" tl="J4_3" linkIndex="10" dir="l" state="o"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="1" toLane="1" via=":J4_2_J5_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="2" toLane="2" via=":J4_2_J5_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="2" toLane="3" via=":J4_2_J5_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J5_2.L" to="J5_2_J5_1" fromLane="1" toLane="1" via=":J5_2_10_0" tl="J5_2" linkIndex="10" dir="r" state="o"/>
    <connection from="J4_2_J5_2.L" to="J5_2_J6_2" fromLane="1" toLane="1" via=":J5_2_11_0" tl="J5_2" linkIndex="11" dir="s" state="o"/>
    <connection from="J4_2_J5_2.L" to="J5_2_J6_2" fromLane="2" toLane="2" via=":J5_2_11_1" tl="J5_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J4_2_J5_2.L" to="J5_2_J5_3" fromLane="3" toLane="1" via=":J5_2_13_0" tl="J5_2" linkIndex="13" dir="l" state="o"/>
    <connection from="J4_3_J3_3" to="J3_3_J3_4" fromLane="1" toLane="1" via=":J3_3_5_0" tl="J3_3" linkIndex="5" dir="r" state="o"/>
    <connection from="J4_3_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_6_0" tl="J3_3" linkIndex="6" dir="s" state="o"/>
    <connection from="J4_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="3" via=":J3_3_7_0" tl="J3_3" linkIndex="7" dir="l" state="o"/>
    <connection from="J4_3_J4_2" to="J4_3_J4_2.L" fromLane="1" toLane="1" via=":J4_3_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_3_J4_2" to="J4_3_J4_2.L" fromLane="2" toLane="2" via=":J4_3_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_3_J4_2" to="J4_3_J4_2.L" fromLane="2" toLane="3" via=":J4_3_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_3_J4_2.L" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_0_0" tl="J4_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_3_J4_2.L" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_1_0" tl="J4_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_3_J4_2.L" to="J4_2_J4_1" fromLane="2" toLane="2" via=":J4_2_1_1" tl="J4_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J4_3_J4_2.L" to="J4_2_J5_2" fromLane="3" toLane="2" via=":J4_2_3_0" tl="J4_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J4_3_J4_4" to="J4_3_J4_4.L" fromLane="1" toLane="1" via=":J4_3_J4_4_bay_0_0" dir="s" state="M"/>
    <connection from="J4_3_J4_4" to="J4_3_J4_4.L" fromLane="2" toLane="2" via=":J4_3_J4_4_bay_0_1" dir="s" state="M"/>
    <connection from="J4_3_J4_4" to="J4_3_J4_4.L" fromLane="2" toLane="3" via=":J4_3_J4_4_bay_0_2" dir="s" state="M"/>
    <connection from="J4_3_J4_4.L" to="J4_4_J5_4" fromLane="1" toLane="1" via=":J4_4_8_0" tl="J4_4" linkIndex="8" dir="r" state="o"/>
    <connection from="J4_3_J4_4.L" to="J4_4_J4_5" fromLane="1" toLane="1" via=":J4_4_9_0" tl="J4_4" linkIndex="9" dir="s" state="o"/>
    <connection from="J4_3_J4_4.L" to="J4_4_J4_5" fromLane="2" toLane="2" via=":J4_4_9_1" tl="J4_4" linkIndex="10" dir="s" state="o"/>
    <connection from="J4_3_J4_4.L" to="J4_4_J3_4" fromLane="3" toLane="2" via=":J4_4_11_0" tl="J4_4" linkIndex="11" dir="l" state="o"/>
    <connection from="J4_3_J5_3" to="J5_3_J5_2" fromLane="1" toLane="1" via=":J5_3_9_0" tl="J5_3" linkIndex="9" dir="r" state="o"/>
    <connection from="J4_3_J5_3" to="J5_3_J6_3" fromLane="1" toLane="1" via=":J5_3_10_0" tl="J5_3" linkIndex="10" dir="s" state="o"/>
    <connection from="J4_3_J5_3" to="J5_3_J5_4" fromLane="1" toLane="1" via=":J5_3_11_0" tl="J5_3" linkIndex="11" dir="l" state="o"/>
    <connection from="J4_4_J3_4" to="J4_4_J3_4.L" fromLane="1" toLane="1" via=":J4_4_J3_4_bay_0_0" dir="s" state="M"/>
    <connection from="J4_4_J3_4" to="J4_4_J3_4.L" fromLane="2" toLane="2" via=":J4_4_J3_4_bay_0_1" dir="s" state="M"/>
    <connection from="J4_4_J3_4" to="J4_4_J3_4.L" fromLane="2" toLane="3" via=":J4_4_J3_4_bay_0_2" dir="s" state="M"/>
    <connection from="J4_4_J3_4.L" to="J3_4_J3_5" fromLane="1" toLane="1" via=":J3_4_5_0" tl="J3_4" linkIndex="5" dir="r" state="o"/>
    <connection from="J4_4_J3_4.L" to="J3_4_J2_4" fromLane="1" toLane="1" via=":J3_4_6_0" tl="J3_4" linkIndex="6" dir="s" state="o"/>
    <connection from="J4_4_J3_4.L" to="J3_4_J2_4" fromLane="2" toLane="2" via=":J3_4_6_1" tl="J3_4" linkIndex="7" dir="s" state="o"/>
    <connection from="J4_4_J3_4.L" to="J3_4_J3_3" fromLane="3" toLane="2" via=":J3_4_8_0" tl="J3_4" linkIndex="8" dir="l" state="o"/>
    <connection from="J4_4_J3_4.L" to="J3_4_J3_3" fromLane="3" toLane="3" via=":J3_4_8_1" tl="J3_4" linkIndex="9" dir="l" state="o"/>
    <connection from="J4_4_J4_3" to="J4_4_J4_3.L" fromLane="1" toLane="1" via=":J4_4_J4_3_bay_0_0" dir="s" state="M"/>
    <connection from="J4_4_J4_3" to="J4_4_J4_3.L" fromLane="2" toLane="2" via=":J4_4_J4_3_bay_0_1" dir="s" state="M"/>
    <connection from="J4_4_J4_3" to="J4_4_J4_3.L" fromLane="2" toLane="3" via=":J4_4_J4_3_bay_0_2" dir="s" state="M"/>
    <connection from="J4_4_J4_3.L" to="J4_3_J3_3" fromLane="1" toLane="1" via=":J4_3_0_0" tl="J4_3" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_4_J4_3.L" to="J4_3_J4_2" fromLane="1" toLane="1" via=":J4_3_1_0" tl="J4_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_4_J4_3.L" to="J4_3_J4_2" fromLane="2" toLane="2" via=":J4_3_1_1" tl="J4_3" linkIndex="2" dir="s" state="o"/>
    <connection from="J4_4_J4_3.L" to="J4_3_J5_3" fromLane="3" toLane="1" via=":J4_3_3_0" tl="J4_3" linkIndex="3" dir="l" state="o"/>
    <connection from="J4_4_J4_5" to="J4_4_J4_5.L" fromLane="1" toLane="1" via=":J4_4_J4_5_bay_0_0" dir="s" state="M"/>
    <connection from="J4_4_J4_5" to="J4_4_J4_5.L" fromLane="2" toLane="2" via=":J4_4_J4_5_bay_0_1" dir="s" state="M"/>
    <connection from="J4_4_J4_5" to="J4_4_J4_5.L" fromLane="2" toLane="3" via=":J4_4_J4_5_bay_0_2" dir="s" state="M"/>
    <connection from="J4_4_J4_5.L" to="J4_5_J5_5" fromLane="1" toLane="1" via=":J4_5_3_0" tl="J4_5" linkIndex="3" dir="r" state="o"/>
    <connection from="J4_4_J4_5.L" to="J4_5_J3_5" fromLane="3" toLane="2" via=":J4_5_4_0" tl="J4_5" linkIndex="4" dir="l" state="o"/>
    <connection from="J4_4_J5_4" to="J4_4_J5_4.L" fromLane="1" toLane="1" via=":J4_4_J5_4_bay_0_0" dir="s" state="M"/>
    <connection from="J4_4_J5_4" to="J4_4_J5_4.L" fromLane="2" toLane="2" via=":J4_4_J5_4_bay_0_1" dir="s" state="M"/>
    <connection from="J4_4_J5_4" to="J4_4_J5_4.L" fromLane="2" toLane="3" via=":J4_4_J5_4_bay_0_2" dir="s" state="M"/>
    <connection from="J4_4_J5_4.L" to="J5_4_J5_3" fromLane="1" toLane="1" via=":J5_4_10_0" tl="J5_4" linkIndex="10" dir="r" state="o"/>
    <connection from="J4_4_J5_4.L" to="J5_4_J6_4" fromLane="1" toLane="1" via=":J5_4_11_0" tl="J5_4" linkIndex="11" dir="s" state="o"/>
    <connection from="J4_4_J5_4.L" to="J5_4_J6_4" fromLane="2" toLane="2" via=":J5_4_11_1" tl="J5_4" linkIndex="12" dir="s" state="o"/>
    <connection from="J4_4_J5_4.L" to="J5_4_J5_5" fromLane="3" toLane="1" via=":J5_4_13_0" tl="J5_4" linkIndex="13" dir="l" state="o"/>
    <connection from="J4_5_J3_5" to="J4_5_J3_5.L" fromLane="1" toLane="1" via=":J4_5_J3_5_bay_0_0" dir="s" state="M"/>
    <connection from="J4_5_J3_5" to="J4_5_J3_5.L" fromLane="2" toLane="2" via=":J4_5_J3_5_bay_0_1" dir="s" state="M"/>
    <connection from="J4_5_J3_5" to="J4_5_J3_5.L" fromLane="2" toLane="3" via=":J4_5_J3_5_bay_0_2" dir="s" state="M"/>
    <connection from="J4_5_J3_5.L" to="J3_5_EL_north_T" fromLane="1" toLane="1" via=":J3_5_0_0" tl="J3_5" linkIndex="0" dir="s" state="o"/>
    <connection from="J4_5_J3_5.L" to="J3_5_EL_north_T" fromLane="2" toLane="2" via=":J3_5_0_1" tl="J3_5" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_5_J3_5.L" to="J3_5_J3_4" fromLane="3" toLane="2" via=":J3_5_2_0" tl="J3_5" linkIndex="2" dir="l" state="o"/>
    <connection from="J4_5_J3_5.L" to="J3_5_J3_4" fromLane="3" toLane="3" via=":J3_5_2_1" tl="J3_5" linkIndex="3" dir="l" state="o"/>
    <connection from="J4_5_J4_4" to="J4_5_J4_4.L" fromLane="1" toLane="1" via=":J4_5_J4_4_bay_0_0" dir="s" state="M"/>
    <connection from="J4_5_J4_4" to="J4_5_J4_4.L" fromLane="2" toLane="2" via=":J4_5_J4_4_bay_0_1" dir="s" state="M"/>
    <connection from="J4_5_J4_4" to="J4_5_J4_4.L" fromLane="2" toLane="3" via=":J4_5_J4_4_bay_0_2" dir="s" state="M"/>
    <connection from="J4_5_J4_4.L" to="J4_4_J3_4" fromLane="1" toLane="1" via=":J4_4_0_0" tl="J4_4" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_5_J4_4.L" to="J4_4_J4_3" fromLane="1" toLane="1" via=":J4_4_1_0" tl="J4_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_5_J4_4.L" to="J4_4_J4_3" fromLane="2" toLane="2" via=":J4_4_1_1" tl="J4_4" linkIndex="2" dir="s" state="o"/>
    <connection from="J4_5_J4_4.L" to="J4_4_J5_4" fromLane="3" toLane="2" via=":J4_4_3_0" tl="J4_4" linkIndex="3" dir="l" state="o"/>
    <connection from="J4_5_J5_5" to="J5_5_J5_4" fromLane="1" toLane="1" via=":J5_5_5_0" dir="r" state="m"/>
    <connection from="J4_5_J5_5" to="J5_5_J6_5" fromLane="1" toLane="1" via=":J5_5_6_0" dir="s" state="M"/>
    <connection from="J4_5_J5_5" to="J5_5_J6_5" fromLane="2" toLane="2" via=":J5_5_6_1" dir="s" state="M"/>
    <connection from="J5_0_J4_0" to="J4_0_J4_1" fromLane="1" toLane="1" via=":J4_0_2_0" tl="J4_0" linkIndex="2" dir="r" state="o"/>
    <connection from="J5_0_J4_0" to="J4_0_J3_0" fromLane="1" toLane="1" via=":J4_0_3_0" tl="J4_0" linkIndex="3" dir="s" state="o"/>
    <connection from="J5_0_J4_0" to="J4_0_J3_0" fromLane="2" toLane="2" via=":J4_0_3_1" tl="J4_0" linkIndex="4" dir="s" state="o"/>
    <connection from="J5_0_J5_1" to="J5_1_J6_1" fromLane="1" toLane="1" via=":J5_1_6_0" dir="r" state="w"/>
    <connection from="J5_0_J5_1" to="J5_1_J5_2" fromLane="1" toLane="1" via=":J5_1_7_0" dir="s" state="w"/>
    <connection from="J5_0_J5_1" to="J5_1_J4_1" fromLane="1" toLane="1" via=":J5_1_8_0" dir="l" state="w"/>
    <connection from="J5_0_J6_0" to="J6_0_J6_1" fromLane="1" toLane="1" via=":J6_0_2_0" dir="l" state="m"/>
    <connection from="J5_0_J6_0" to="J6_0_J6_1" fromLane="2" toLane="2" via=":J6_0_2_1" dir="l" state="m"/>
    <connection from="J5_1_J4_1" to="J4_1_J4_2" fromLane="1" toLane="1" via=":J4_1_4_0" tl="J4_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J5_1_J4_1" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_5_0" tl="J4_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J5_1_J4_1" to="J4_1_J4_0" fromLane="1" toLane="2" via=":J4_1_6_0" tl="J4_1" linkIndex="6" dir="l" state="o"/>
    <connection from="J5_1_J5_0" to="J5_0_J4_0" fromLane="1" toLane="1" via=":J5_0_0_0" dir="r" state="s"/>
    <connection from="J5_1_J5_0" to="J5_0_J6_0" fromLane="1" toLane="2" via=":J5_0_1_0" dir="l" state="s"/>
    <connection from="J5_1_J5_2" to="J5_2_J6_2" fromLane="1" toLane="1" via=":J5_2_7_0" tl="J5_2" linkIndex="7" dir="r" state="o"/>
    <connection from="J5_1_J5_2" to="J5_2_J5_3" fromLane="1" toLane="1" via=":J5_2_8_0" tl="J5_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J5_1_J5_2" to="J5_2_J4_2" fromLane="1" toLane="2" via=":J5_2_9_0" tl="J5_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J5_1_J6_1" to="J6_1_J6_0" fromLane="1" toLane="1" via=":J6_1_6_0" dir="r" state="s"/>
    <connection from="J5_1_J6_1" to="J6_1_J6_2" fromLane="1" toLane="2" via=":J6_1_7_0" dir="l" state="s"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="1" toLane="1" via=":J5_2_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="2" toLane="2" via=":J5_2_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="2" toLane="3" via=":J5_2_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_4_0" tl="J4_2" linkIndex="4" dir="r" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_5_0" tl="J4_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J3_2" fromLane="2" toLane="2" via=":J4_2_5_1" tl="J4_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J4_1" fromLane="3" toLane="2" via=":J4_2_7_0" tl="J4_2" linkIndex="7" dir="l" state="o"/>
    <connection from="J5_2_J5_1" to="J5_1_J4_1" fromLane="1" toLane="1" via=":J5_1_0_0" dir="r" state="w"/>
    <connection from="J5_2_J5_1" to="J5_1_J5_0" fromLane="1" toLane="1" via=":J5_1_1_0" dir="s" state="w"/>
    <connection from="J5_2_J5_1" to="J5_1_J6_1" fromLane="1" toLane="1" via=":J5_1_2_0" dir="l" state="w"/>
    <connection from="J5_2_J5_3" to="J5_3_J6_3" fromLane="1" toLane="1" via=":J5_3_6_0" tl="J5_3" linkIndex="6" dir="r" state="o"/>
    <connection from="J5_2_J5_3" to="J5_3_J5_4" fromLane="1" toLane="1" via=":J5_3_7_0" tl="J5_3" linkIndex="7" dir="s" state="o"/>
    <connection from="J5_2_J5_3" to="J5_3_J4_3" fromLane="1" toLane="1" via=":J5_3_8_0" tl="J5_3" linkIndex="8" dir="l" state="o"/>
    <connection from="J5_2_J6_2" to="J5_2_J6_2.L" fromLane="1" toLane="1" via=":J5_2_J6_2_bay_0_0" dir="s" state="M"/>
    <connection from="J5_2_J6_2" to="J5_2_J6_2.L" fromLane="2" toLane="2" via=":J5_2_J6_2_bay_0_1" dir="s" state="M"/>
    <connection from="J5_2_J6_2" to="J5_2_J6_2.L" fromLane="2" toLane="3" via=":J5_2_J6_2_bay_0_2" dir="s" state="M"/>
    <connection from="J5_2_J6_2.L" to="J6_2_J6_1" fromLane="1" toLane="1" via=":J6_2_6_0" tl="J6_2" linkIndex="6" dir="r" state="o"/>
    <connection from="J5_2_J6_2.L" to="J6_2_J6_3" fromLane="3" toLane="2" via=":J6_2_7_0" tl="J6_2" linkIndex="7" dir="l" state="o"/>
    <connection from="J5_3_J4_3" to="J4_3_J4_4" fromLane="1" toLane="1" via=":J4_3_4_0" tl="J4_3" linkIndex="4" dir="r" state="o"/>
    <connection from="J5_3_J4_3" to="J4_3_J3_3" fromLane="1" toLane="1" via=":J4_3_5_0" tl="J4_3" linkIndex="5" dir="s" state="o"/>
    <connection from="J5_3_J4_3" to="J4_3_J4_2" fromLane="1" toLane="2" via=":J4_3_6_0" tl="J4_3" linkIndex="6" dir="l" state="o"/>
    <connection from="J5_3_J5_2" to="J5_2_J4_2" fromLane="1" toLane="1" via=":J5_2_0_0" tl="J5_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J5_3_J5_2" to="J5_2_J5_1" fromLane="1" toLane="1" via=":J5_2_1_0" tl="J5_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J5_3_J5_2" to="J5_2_J6_2" fromLane="1" toLane="2" via=":J5_2_2_0" tl="J5_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J5_3_J5_4" to="J5_4_J6_4" fromLane="1" toLane="1" via=":J5_4_7_0" tl="J5_4" linkIndex="7" dir="r" state="o"/>
    <connection from="J5_3_J5_4" to="J5_4_J5_5" fromLane="1" toLane="1" via=":J5_4_8_0" tl="J5_4" linkIndex="8" dir="s" state="o"/>
    <connection from="J5_3_J5_4" to="J5_4_J4_4" fromLane="1" toLane="2" via=":J5_4_9_0" tl="J5_4" linkIndex="9" dir="l" state="o"/>
    <connection from="J5_3_J6_3" to="J6_3_J6_2" fromLane="1" toLane="1" via=":J6_3_6_0" dir="r" state="s"/>
    <connection from="J5_3_J6_3" to="J6_3_J6_4" fromLane="1" toLane="2" via=":J6_3_7_0" dir="l" state="s"/>
    <connection from="J5_4_J4_4" to="J5_4_J4_4.L" fromLane="1" toLane="1" via=":J5_4_J4_4_bay_0_0" dir="s" state="M"/>
    <connection from="J5_4_J4_4" to="J5_4_J4_4.L" fromLane="2" toLane="2" via=":J5_4_J4_4_bay_0_1" dir="s" state="M"/>
    <connection from="J5_4_J4_4" to="J5_4_J4_4.L" fromLane="2" toLane="3" via=":J5_4_J4_4_bay_0_2" dir="s" state="M"/>
    <connection from="J5_4_J4_4.L" to="J4_4_J4_5" fromLane="1" toLane="1" via=":J4_4_4_0" tl="J4_4" linkIndex="4" dir="r" state="o"/>
    <connection from="J5_4_J4_4.L" to="J4_4_J3_4" fromLane="1" toLane="1" via=":J4_4_5_0" tl="J4_4" linkIndex="5" dir="s" state="o"/>
    <connection from="J5_4_J4_4.L" to="J4_4_J3_4" fromLane="2" toLane="2" via=":J4_4_5_1" tl="J4_4" linkIndex="6" dir="s" state="o"/>
    <connection from="J5_4_J4_4.L" to="J4_4_J4_3" fromLane="3" toLane="2" via=":J4_4_7_0" tl="J4_4" linkIndex="7" dir="l" state="o"/>
    <connection from="J5_4_J5_3" to="J5_3_J4_3" fromLane="1" toLane="1" via=":J5_3_0_0" tl="J5_3" linkIndex="0" dir="r" state="o"/>
    <connection from="J5_4_J5_3" to="J5_3_J5_2" fromLane="1" toLane="1" via=":J5_3_1_0" tl="J5_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J5_4_J5_3" to="J5_3_J6_3" fromLane="1" toLane="1" via=":J5_3_2_0" tl="J5_3" linkIndex="2" dir="l" state="o"/>
    <connection from="J5_4_J5_5" to="J5_5_J6_5" fromLane="1" toLane="1" via=":J5_5_3_0" dir="r" state="s"/>
    <connection from="J5_4_J5_5" to="J5_5_J4_5" fromLane="1" toLane="2" via=":J5_5_4_0" dir="l" state="s"/>
    <connection from="J5_4_J6_4" to="J5_4_J6_4.L" fromLane="1" toLane="1" via=":J5_4_J6_4_bay_0_0" dir="s" state="M"/>
    <connection from="J5_4_J6_4" to="J5_4_J6_4.L" fromLane="2" toLane="2" via=":J5_4_J6_4_bay_0_1" dir="s" state="M"/>
    <connection from="J5_4_J6_4" to="J5_4_J6_4.L" fromLane="2" toLane="3" via=":J5_4_J6_4_bay_0_2" dir="s" state="M"/>
    <connection from="J5_4_J6_4.L" to="J6_4_J6_3" fromLane="1" toLane="1" via=":J6_4_6_0" tl="J6_4" linkIndex="6" dir="r" state="o"/>
    <connection from="J5_4_J6_4.L" to="J6_4_J6_5" fromLane="3" toLane="2" via=":J6_4_7_0" tl="J6_4" linkIndex="7" dir="l" state="o"/>
    <connection from="J5_5_J4_5" to="J5_5_J4_5.L" fromLane="1" toLane="1" via=":J5_5_J4_5_bay_0_0" dir="s" state="M"/>
    <connection from="J5_5_J4_5" to="J5_5_J4_5.L" fromLane="2" toLane="2" via=":J5_5_J4_5_bay_0_1" dir="s" state="M"/>
    <connection from="J5_5_J4_5" to="J5_5_J4_5.L" fromLane="2" toLane="3" via=":J5_5_J4_5_bay_0_2" dir="s" state="M"/>
    <connection from="J5_5_J4_5.L" to="J4_5_J3_5" fromLane="1" toLane="1" via=":J4_5_0_0" tl="J4_5" linkIndex="0" dir="s" state="o"/>
    <connection from="J5_5_J4_5.L" to="J4_5_J3_5" fromLane="2" toLane="2" via=":J4_5_0_1" tl="J4_5" linkIndex="1" dir="s" state="o"/>
    <connection from="J5_5_J4_5.L" to="J4_5_J4_4" fromLane="3" toLane="2" via=":J4_5_2_0" tl="J4_5" linkIndex="2" dir="l" state="o"/>
    <connection from="J5_5_J5_4" to="J5_4_J4_4" fromLane="1" toLane="1" via=":J5_4_0_0" tl="J5_4" linkIndex="0" dir="r" state="o"/>
    <connection from="J5_5_J5_4" to="J5_4_J5_3" fromLane="1" toLane="1" via=":J5_4_1_0" tl="J5_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J5_5_J5_4" to="J5_4_J6_4" fromLane="1" toLane="2" via=":J5_4_2_0" tl="J5_4" linkIndex="2" dir="l" state="o"/>
    <connection from="J5_5_J6_5" to="J6_5_J6_4" fromLane="1" toLane="1" via=":J6_5_2_0" dir="r" state="m"/>
    <connection from="J5_5_J6_5" to="J6_5_J6_4" fromLane="2" toLane="2" via=":J6_5_2_1" dir="r" state="m"/>
    <connection from="J6_0_J5_0" to="J5_0_J5_1" fromLane="1" toLane="1" via=":J5_0_2_0" dir="r" state="m"/>
    <connection from="J6_0_J5_0" to="J5_0_J4_0" fromLane="1" toLane="1" via=":J5_0_3_0" dir="s" state="M"/>
    <connection from="J6_0_J5_0" to="J5_0_J4_0" fromLane="2" toLane="2" via=":J5_0_3_1" dir="s" state="M"/>
    <connection from="J6_0_J6_1" to="J6_1_J6_2" fromLane="1" toLane="1" via=":J6_1_3_0" dir="s" state="M"/>
    <connection from="J6_0_J6_1" to="J6_1_J6_2" fromLane="2" toLane="2" via=":J6_1_3_1" dir="s" state="M"/>
    <connection from="J6_0_J6_1" to="J6_1_J5_1" fromLane="2" toLane="1" via=":J6_1_5_0" dir="l" state="m"/>
    <connection from="J6_1_J5_1" to="J5_1_J5_2" fromLane="1" toLane="1" via=":J5_1_3_0" dir="r" state="w"/>
    <connection from="J6_1_J5_1" to="J5_1_J4_1" fromLane="1" toLane="1" via=":J5_1_4_0" dir="s" state="w"/>
    <connection from="J6_1_J5_1" to="J5_1_J5_0" fromLane="1" toLane="1" via=":J5_1_5_0" dir="l" state="w"/>
    <connection from="J6_1_J6_0" to="J6_0_J5_0" fromLane="1" toLane="1" via=":J6_0_0_0" dir="r" state="M"/>
    <connection from="J6_1_J6_0" to="J6_0_J5_0" fromLane="2" toLane="2" via=":J6_0_0_1" dir="r" state="M"/>
    <connection from="J6_1_J6_2" to="J6_1_J6_2.L" fromLane="1" toLane="1" via=":J6_1_J6_2_bay_0_0" dir="s" state="M"/>
    <connection from="J6_1_J6_2" to="J6_1_J6_2.L" fromLane="2" toLane="2" via=":J6_1_J6_2_bay_0_1" dir="s" state="M"/>
    <connection from="J6_1_J6_2" to="J6_1_J6_2.L" fromLane="2" toLane="3" via=":J6_1_J6_2_bay_0_2" dir="s" state="M"/>
    <connection from="J6_1_J6_2.L" to="J6_2_J6_3" fromLane="1" toLane="1" via=":J6_2_3_0" tl="J6_2" linkIndex="3" dir="s" state="o"/>
    <connection from="J6_1_J6_2.L" to="J6_2_J6_3" fromLane="2" toLane="2" via=":J6_2_3_1" tl="J6_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J6_1_J6_2.L" to="J6_2_J5_2" fromLane="3" toLane="2" via=":J6_2_5_0" tl="J6_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J6_2_J5_2" to="J6_2_J5_2.L" fromLane="1" toLane="1" via=":J6_2_J5_2_bay_0_0" dir="s" state="M"/>
    <connection from="J6_2_J5_2" to="J6_2_J5_2.L" fromLane="2" toLane="2" via=":J6_2_J5_2_bay_0_1" dir="s" state="M"/>
    <connection from="J6_2_J5_2" to="J6_2_J5_2.L" fromLane="2" toLane="3" via=":J6_2_J5_2_bay_0_2" dir="s" state="M"/>
    <connection from="J6_2_J5_2.L" to="J5_2_J5_3" fromLane="1" toLane="1" via=":J5_2_3_0" tl="J5_2" linkIndex="3" dir="r" state="o"/>
    <connection from="J6_2_J5_2.L" to="J5_2_J4_2" fromLane="1" toLane="1" via=":J5_2_4_0" tl="J5_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J6_2_J5_2.L" to="J5_2_J4_2" fromLane="2" toLane="2" via=":J5_2_4_1" tl="J5_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J6_2_J5_2.L" to="J5_2_J5_1" fromLane="3" toLane="1" via=":J5_2_6_0" tl="J5_2" linkIndex="6" dir="l" state="o"/>
    <connection from="J6_2_J6_1" to="J6_1_J5_1" fromLane="1" toLane="1" via=":J6_1_0_0" dir="r" state="m"/>
    <connection from="J6_2_J6_1" to="J6_1_J6_0" fromLane="1" toLane="1" via=":J6_1_1_0" dir="s" state="M"/>
    <connection from="J6_2_J6_1" to="J6_1_J6_0" fromLane="2" toLane="2" via=":J6_1_1_1" dir="s" state="M"/>
    <connection from="J6_2_J6_3" to="J6_3_J6_4" fromLane="1" toLane="1" via=":J6_3_3_0" dir="s" state="M"/>
    <connection from="J6_2_J6_3" to="J6_3_J6_4" fromLane="2" toLane="2" via=":J6_3_3_1" dir="s" state="M"/>
    <connection from="J6_2_J6_3" to="J6_3_J5_3" fromLane="2" toLane="1" via=":J6_3_5_0" dir="l" state="m"/>
    <connection from="J6_3_J5_3" to="J5_3_J5_4" fromLane="1" toLane="1" via=":J5_3_3_0" tl="J5_3" linkIndex="3" dir="r" state="o"/>
    <connection from="J6_3_J5_3" to="J5_3_J4_3" fromLane="1" toLane="1" via=":J5_3_4_0" tl="J5_3" linkIndex="4" dir="s" state="o"/>
    <connection from="J6_3_J5_3" to="J5_3_J5_2" fromLane="1" toLane="1" via=":J5_3_5_0" tl="J5_3" linkIndex="5" dir="l" state="o"/>
    <connection from="J6_3_J6_2" to="J6_2_J5_2" fromLane="1" toLane="1" via=":J6_2_0_0" tl="J6_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J6_3_J6_2" to="J6_2_J6_1" fromLane="1" toLane="1" via=":J6_2_1_0" tl="J6_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J6_3_J6_2" to="J6_2_J6_1" fromLane="2" toLane="2" via=":J6_2_1_1" tl="J6_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J6_3_J6_4" to="J6_3_J6_4.L" fromLane="1" toLane="1" via=":J6_3_J6_4_bay_0_0" dir="s" state="M"/>
    <connection from="J6_3_J6_4" to="J6_3_J6_4.L" fromLane="2" toLane="2" via=":J6_3_J6_4_bay_0_1" dir="s" state="M"/>
    <connection from="J6_3_J6_4" to="J6_3_J6_4.L" fromLane="2" toLane="3" via=":J6_3_J6_4_bay_0_2" dir="s" state="M"/>
    <connection from="J6_3_J6_4.L" to="J6_4_J6_5" fromLane="1" toLane="1" via=":J6_4_3_0" tl="J6_4" linkIndex="3" dir="s" state="o"/>
    <connection from="J6_3_J6_4.L" to="J6_4_J6_5" fromLane="2" toLane="2" via=":J6_4_3_1" tl="J6_4" linkIndex="4" dir="s" state="o"/>
    <connection from="J6_3_J6_4.L" to="J6_4_J5_4" fromLane="3" toLane="2" via=":J6_4_5_0" tl="J6_4" linkIndex="5" dir="l" state="o"/>
    <connection from="J6_4_J5_4" to="J6_4_J5_4.L" fromLane="1" toLane="1" via=":J6_4_J5_4_bay_0_0" dir="s" state="M"/>
    <connection from="J6_4_J5_4" to="J6_4_J5_4.L" fromLane="2" toLane="2" via=":J6_4_J5_4_bay_0_1" dir="s" state="M"/>
    <connection from="J6_4_J5_4" to="J6_4_J5_4.L" fromLane="2" toLane="3" via=":J6_4_J5_4_bay_0_2" dir="s" state="M"/>
    <connection from="J6_4_J5_4.L" to="J5_4_J5_5" fromLane="1" toLane="1" via=":J5_4_3_0" tl="J5_4" linkIndex="3" dir="r" state="o"/>
    <connection from="J6_4_J5_4.L" to="J5_4_J4_4" fromLane="1" toLane="1" via=":J5_4_4_0" tl="J5_4" linkIndex="4" dir="s" state="o"/>
    <connection from="J6_4_J5_4.L" to="J5_4_J4_4" fromLane="2" toLane="2" via=":J5_4_4_1" tl="J5_4" linkIndex="5" dir="s" state="o"/>
    <connection from="J6_4_J5_4.L" to="J5_4_J5_3" fromLane="3" toLane="1" via=":J5_4_6_0" tl="J5_4" linkIndex="6" dir="l" state="o"/>
    <connection from="J6_4_J6_3" to="J6_3_J5_3" fromLane="1" toLane="1" via=":J6_3_0_0" dir="r" state="m"/>
    <connection from="J6_4_J6_3" to="J6_3_J6_2" fromLane="1" toLane="1" via=":J6_3_1_0" dir="s" state="M"/>
    <connection from="J6_4_J6_3" to="J6_3_J6_2" fromLane="2" toLane="2" via=":J6_3_1_1" dir="s" state="M"/>
    <connection from="J6_4_J6_5" to="J6_5_J5_5" fromLane="1" toLane="1" via=":J6_5_0_0" dir="l" state="M"/>
    <connection from="J6_4_J6_5" to="J6_5_J5_5" fromLane="2" toLane="2" via=":J6_5_0_1" dir="l" state="M"/>
    <connection from="J6_5_J5_5" to="J5_5_J4_5" fromLane="1" toLane="1" via=":J5_5_0_0" dir="s" state="M"/>
    <connection from="J6_5_J5_5" to="J5_5_J4_5" fromLane="2" toLane="2" via=":J5_5_0_1" dir="s" state="M"/>
    <connection from="J6_5_J5_5" to="J5_5_J5_4" fromLane="2" toLane="1" via=":J5_5_2_0" dir="l" state="m"/>
    <connection from="J6_5_J6_4" to="J6_4_J5_4" fromLane="1" toLane="1" via=":J6_4_0_0" tl="J6_4" linkIndex="0" dir="r" state="o"/>
    <connection from="J6_5_J6_4" to="J6_4_J6_3" fromLane="1" toLane="1" via=":J6_4_1_0" tl="J6_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J6_5_J6_4" to="J6_4_J6_3" fromLane="2" toLane="2" via=":J6_4_1_1" tl="J6_4" linkIndex="2" dir="s" state="o"/>

    <connection from=":EL_north_T_0" to="EL_north_T_J2_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EL_north_T_0" to="EL_north_T_J2_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EL_north_T_2" to="EL_north_T_EL_north_top" fromLane="0" toLane="1" via=":EL_north_T_8_0" dir="l" state="m"/>
    <connection from=":EL_north_T_8" to="EL_north_T_EL_north_top" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":EL_north_T_3" to="EL_north_T_J3_5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":EL_north_T_4" to="EL_north_T_J2_5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":EL_north_T_5" to="EL_north_T_EL_north_top" fromLane="0" toLane="0" via=":EL_north_T_9_0" dir="r" state="m"/>
    <connection from=":EL_north_T_9" to="EL_north_T_EL_north_top" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":EL_north_T_6" to="EL_north_T_J3_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EL_north_T_6" to="EL_north_T_J3_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EL_north_T_J2_5_bay_0" to="EL_north_T_J2_5.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EL_north_T_J2_5_bay_0" to="EL_north_T_J2_5.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EL_north_T_J2_5_bay_0" to="EL_north_T_J2_5.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":EL_north_top_0" to="EL_north_top_EL_south_top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_top_0" to="EL_north_top_EL_south_top" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EL_north_top_2" to="EL_north_top_EL_north_T" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_top_2" to="EL_north_top_EL_north_T" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EL_south_T_0" to="EL_south_T_J2_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":EL_south_T_1" to="EL_south_T_J3_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":EL_south_T_2" to="EL_south_T_EL_south_top" fromLane="0" toLane="0" via=":EL_south_T_8_0" dir="r" state="m"/>
    <connection from=":EL_south_T_8" to="EL_south_T_EL_south_top" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":EL_south_T_3" to="EL_south_T_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EL_south_T_3" to="EL_south_T_J2_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EL_south_T_5" to="EL_south_T_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EL_south_T_5" to="EL_south_T_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EL_south_T_7" to="EL_south_T_EL_south_top" fromLane="0" toLane="1" via=":EL_south_T_9_0" dir="l" state="m"/>
    <connection from=":EL_south_T_9" to="EL_south_T_EL_south_top" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":EL_south_T_J3_0_bay_0" to="EL_south_T_J3_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":EL_south_T_J3_0_bay_0" to="EL_south_T_J3_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":EL_south_T_J3_0_bay_0" to="EL_south_T_J3_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":EL_south_top_0" to="EL_south_top_EL_south_T" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_top_0" to="EL_south_top_EL_south_T" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":EL_south_top_2" to="EL_south_top_EL_north_top" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_top_2" to="EL_south_top_EL_north_top" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J0_0_0" to="J0_0_J1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_0_0" to="J0_0_J1_0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J0_0_2" to="J0_0_J0_1" fromLane="0" toLane="1" via=":J0_0_4_0" dir="r" state="m"/>
    <connection from=":J0_0_4" to="J0_0_J0_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_0_2" to="J0_0_J0_1" fromLane="1" toLane="2" via=":J0_0_4_1" dir="r" state="m"/>
    <connection from=":J0_0_4" to="J0_0_J0_1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J0_1_0" to="J0_1_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_0" to="J0_1_J0_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_1_2" to="J0_1_J1_1" fromLane="0" toLane="1" via=":J0_1_8_0" dir="l" state="m"/>
    <connection from=":J0_1_8" to="J0_1_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_1_3" to="J0_1_J0_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_1_4" to="J0_1_J0_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J0_1_5" to="J0_1_J1_1" fromLane="0" toLane="1" via=":J0_1_9_0" dir="r" state="m"/>
    <connection from=":J0_1_9" to="J0_1_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_1_6" to="J0_1_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_6" to="J0_1_J0_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_0" to="J0_2_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_0" to="J0_2_J0_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_2" to="J0_2_J1_2" fromLane="0" toLane="2" via=":J0_2_8_0" dir="l" state="m"/>
    <connection from=":J0_2_8" to="J0_2_J1_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_2_3" to="J0_2_J0_3" fromLane="0" toLane="1" via=":J0_2_9_0" dir="r" state="m"/>
    <connection from=":J0_2_9" to="J0_2_J0_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_2_4" to="J0_2_J0_1" fromLane="0" toLane="2" via=":J0_2_10_0" dir="l" state="m"/>
    <connection from=":J0_2_10" to="J0_2_J0_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_2_5" to="J0_2_J1_2" fromLane="0" toLane="1" via=":J0_2_11_0" dir="r" state="m"/>
    <connection from=":J0_2_11" to="J0_2_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_2_6" to="J0_2_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_6" to="J0_2_J0_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_J1_2_bay_0" to="J0_2_J1_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_J1_2_bay_0" to="J0_2_J1_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_J1_2_bay_0" to="J0_2_J1_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J0_3_0" to="J0_3_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_0" to="J0_3_J0_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_3_2" to="J0_3_J1_3" fromLane="0" toLane="1" via=":J0_3_8_0" dir="l" state="m"/>
    <connection from=":J0_3_8" to="J0_3_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_3_3" to="J0_3_J0_4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_3_4" to="J0_3_J0_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J0_3_5" to="J0_3_J1_3" fromLane="0" toLane="1" via=":J0_3_9_0" dir="r" state="m"/>
    <connection from=":J0_3_9" to="J0_3_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_3_6" to="J0_3_J0_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_6" to="J0_3_J0_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J0_4_0" to="J0_4_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_4_0" to="J0_4_J0_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_4_2" to="J0_4_J1_4" fromLane="0" toLane="2" via=":J0_4_8_0" dir="l" state="m"/>
    <connection from=":J0_4_8" to="J0_4_J1_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_4_3" to="J0_4_J0_5" fromLane="0" toLane="1" via=":J0_4_9_0" dir="r" state="m"/>
    <connection from=":J0_4_9" to="J0_4_J0_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_4_4" to="J0_4_J0_3" fromLane="0" toLane="2" via=":J0_4_10_0" dir="l" state="m"/>
    <connection from=":J0_4_10" to="J0_4_J0_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_4_5" to="J0_4_J1_4" fromLane="0" toLane="1" via=":J0_4_11_0" dir="r" state="m"/>
    <connection from=":J0_4_11" to="J0_4_J1_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_4_6" to="J0_4_J0_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_4_6" to="J0_4_J0_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_4_J1_4_bay_0" to="J0_4_J1_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_4_J1_4_bay_0" to="J0_4_J1_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_4_J1_4_bay_0" to="J0_4_J1_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J0_5_0" to="J0_5_J0_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_5_0" to="J0_5_J0_4" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J0_5_2" to="J0_5_J1_5" fromLane="0" toLane="1" via=":J0_5_4_0" dir="r" state="m"/>
    <connection from=":J0_5_4" to="J0_5_J1_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_5_2" to="J0_5_J1_5" fromLane="1" toLane="2" via=":J0_5_4_1" dir="r" state="m"/>
    <connection from=":J0_5_4" to="J0_5_J1_5" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J0_5_J0_4_bay_0" to="J0_5_J0_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_5_J0_4_bay_0" to="J0_5_J0_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_5_J0_4_bay_0" to="J0_5_J0_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_0_0" to="J1_0_J0_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_0_1" to="J1_0_J2_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_0_2" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_8_0" dir="r" state="m"/>
    <connection from=":J1_0_8" to="J1_0_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_0_3" to="J1_0_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_3" to="J1_0_J0_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_0_5" to="J1_0_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_5" to="J1_0_J2_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_0_7" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_9_0" dir="l" state="m"/>
    <connection from=":J1_0_9" to="J1_0_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_0_J2_0_bay_0" to="J1_0_J2_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_J2_0_bay_0" to="J1_0_J2_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_0_J2_0_bay_0" to="J1_0_J2_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_1_0" to="J1_1_J0_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_1_1" to="J1_1_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_2" to="J1_1_J2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_1_3" to="J1_1_J1_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_1_4" to="J1_1_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_5" to="J1_1_J1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_1_6" to="J1_1_J2_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_1_7" to="J1_1_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_8" to="J1_1_J0_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_1_9" to="J1_1_J1_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_1_10" to="J1_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_11" to="J1_1_J1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_2_0" to="J1_2_J0_2" fromLane="0" toLane="1" via=":J1_2_14_0" dir="r" state="m"/>
    <connection from=":J1_2_14" to="J1_2_J0_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_1" to="J1_2_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_2" to="J1_2_J2_2" fromLane="0" toLane="2" via=":J1_2_15_0" dir="l" state="m"/>
    <connection from=":J1_2_15" to="J1_2_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J1_2_3" to="J1_2_J1_3" fromLane="0" toLane="1" via=":J1_2_16_0" dir="r" state="m"/>
    <connection from=":J1_2_16" to="J1_2_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_4" to="J1_2_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_4" to="J1_2_J0_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_6" to="J1_2_J1_1" fromLane="0" toLane="1" via=":J1_2_17_0" dir="l" state="m"/>
    <connection from=":J1_2_17" to="J1_2_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_7" to="J1_2_J2_2" fromLane="0" toLane="1" via=":J1_2_18_0" dir="r" state="m"/>
    <connection from=":J1_2_18" to="J1_2_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_8" to="J1_2_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_9" to="J1_2_J0_2" fromLane="0" toLane="2" via=":J1_2_19_0" dir="l" state="m"/>
    <connection from=":J1_2_19" to="J1_2_J0_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J1_2_10" to="J1_2_J1_1" fromLane="0" toLane="1" via=":J1_2_20_0" dir="r" state="m"/>
    <connection from=":J1_2_20" to="J1_2_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_11" to="J1_2_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_11" to="J1_2_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_13" to="J1_2_J1_3" fromLane="0" toLane="1" via=":J1_2_21_0" dir="l" state="m"/>
    <connection from=":J1_2_21" to="J1_2_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_3_0" to="J1_3_J0_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_3_1" to="J1_3_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_2" to="J1_3_J2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3_3" to="J1_3_J1_4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_3_4" to="J1_3_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_5" to="J1_3_J1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3_6" to="J1_3_J2_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_3_7" to="J1_3_J1_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_8" to="J1_3_J0_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3_9" to="J1_3_J1_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_3_10" to="J1_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_11" to="J1_3_J1_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_4_0" to="J1_4_J0_4" fromLane="0" toLane="1" via=":J1_4_14_0" dir="r" state="m"/>
    <connection from=":J1_4_14" to="J1_4_J0_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_4_1" to="J1_4_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_2" to="J1_4_J2_4" fromLane="0" toLane="2" via=":J1_4_15_0" dir="l" state="m"/>
    <connection from=":J1_4_15" to="J1_4_J2_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J1_4_3" to="J1_4_J1_5" fromLane="0" toLane="1" via=":J1_4_16_0" dir="r" state="m"/>
    <connection from=":J1_4_16" to="J1_4_J1_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_4_4" to="J1_4_J0_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_4" to="J1_4_J0_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_4_6" to="J1_4_J1_3" fromLane="0" toLane="1" via=":J1_4_17_0" dir="l" state="m"/>
    <connection from=":J1_4_17" to="J1_4_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_4_7" to="J1_4_J2_4" fromLane="0" toLane="1" via=":J1_4_18_0" dir="r" state="m"/>
    <connection from=":J1_4_18" to="J1_4_J2_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_4_8" to="J1_4_J1_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_9" to="J1_4_J0_4" fromLane="0" toLane="2" via=":J1_4_19_0" dir="l" state="m"/>
    <connection from=":J1_4_19" to="J1_4_J0_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J1_4_10" to="J1_4_J1_3" fromLane="0" toLane="1" via=":J1_4_20_0" dir="r" state="m"/>
    <connection from=":J1_4_20" to="J1_4_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_4_11" to="J1_4_J2_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_11" to="J1_4_J2_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_4_13" to="J1_4_J1_5" fromLane="0" toLane="1" via=":J1_4_21_0" dir="l" state="m"/>
    <connection from=":J1_4_21" to="J1_4_J1_5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_4_J0_4_bay_0" to="J1_4_J0_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_J0_4_bay_0" to="J1_4_J0_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_4_J0_4_bay_0" to="J1_4_J0_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_4_J2_4_bay_0" to="J1_4_J2_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_J2_4_bay_0" to="J1_4_J2_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_4_J2_4_bay_0" to="J1_4_J2_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_5_0" to="J1_5_J0_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_5_0" to="J1_5_J0_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_5_2" to="J1_5_J1_4" fromLane="0" toLane="1" via=":J1_5_8_0" dir="l" state="m"/>
    <connection from=":J1_5_8" to="J1_5_J1_4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_5_3" to="J1_5_J2_5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_5_4" to="J1_5_J0_5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_5_5" to="J1_5_J1_4" fromLane="0" toLane="1" via=":J1_5_9_0" dir="r" state="m"/>
    <connection from=":J1_5_9" to="J1_5_J1_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_5_6" to="J1_5_J2_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_5_6" to="J1_5_J2_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_0" to="J2_0_J1_0" fromLane="0" toLane="1" via=":J2_0_8_0" dir="r" state="m"/>
    <connection from=":J2_0_8" to="J2_0_J1_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_0_1" to="J2_0_EL_south_T" fromLane="0" toLane="2" via=":J2_0_9_0" dir="l" state="m"/>
    <connection from=":J2_0_9" to="J2_0_EL_south_T" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_0_2" to="J2_0_J2_1" fromLane="0" toLane="1" via=":J2_0_10_0" dir="r" state="m"/>
    <connection from=":J2_0_10" to="J2_0_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_0_3" to="J2_0_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_3" to="J2_0_J1_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_5" to="J2_0_EL_south_T" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_5" to="J2_0_EL_south_T" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_7" to="J2_0_J2_1" fromLane="0" toLane="2" via=":J2_0_11_0" dir="l" state="m"/>
    <connection from=":J2_0_11" to="J2_0_J2_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_0_J2_1_bay_0" to="J2_0_J2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_J2_1_bay_0" to="J2_0_J2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_J2_1_bay_0" to="J2_0_J2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_0" to="J2_1_J1_1" fromLane="0" toLane="1" via=":J2_1_14_0" dir="r" state="m"/>
    <connection from=":J2_1_14" to="J2_1_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_1" to="J2_1_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_1" to="J2_1_J2_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_3" to="J2_1_J3_1" fromLane="0" toLane="1" via=":J2_1_15_0" dir="l" state="m"/>
    <connection from=":J2_1_15" to="J2_1_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_1_4" to="J2_1_J2_2" fromLane="0" toLane="1" via=":J2_1_16_0" dir="r" state="m"/>
    <connection from=":J2_1_16" to="J2_1_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_5" to="J2_1_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_6" to="J2_1_J2_0" fromLane="0" toLane="2" via=":J2_1_17_0" dir="l" state="m"/>
    <connection from=":J2_1_17" to="J2_1_J2_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_7" to="J2_1_J3_1" fromLane="0" toLane="1" via=":J2_1_18_0" dir="r" state="m"/>
    <connection from=":J2_1_18" to="J2_1_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_8" to="J2_1_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_8" to="J2_1_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_10" to="J2_1_J1_1" fromLane="0" toLane="1" via=":J2_1_19_0" dir="l" state="m"/>
    <connection from=":J2_1_19" to="J2_1_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_1_11" to="J2_1_J2_0" fromLane="0" toLane="1" via=":J2_1_20_0" dir="r" state="m"/>
    <connection from=":J2_1_20" to="J2_1_J2_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_12" to="J2_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_13" to="J2_1_J2_2" fromLane="0" toLane="2" via=":J2_1_21_0" dir="l" state="m"/>
    <connection from=":J2_1_21" to="J2_1_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_0" to="J2_1_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_0" to="J2_1_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_0" to="J2_1_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_0" to="J2_2_J1_2" fromLane="0" toLane="1" via=":J2_2_16_0" dir="r" state="m"/>
    <connection from=":J2_2_16" to="J2_2_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_1" to="J2_2_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_1" to="J2_2_J2_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_3" to="J2_2_J3_2" fromLane="0" toLane="2" via=":J2_2_17_0" dir="l" state="m"/>
    <connection from=":J2_2_17" to="J2_2_J3_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_4" to="J2_2_J2_3" fromLane="0" toLane="1" via=":J2_2_18_0" dir="r" state="m"/>
    <connection from=":J2_2_18" to="J2_2_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_5" to="J2_2_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_5" to="J2_2_J1_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_7" to="J2_2_J2_1" fromLane="0" toLane="2" via=":J2_2_19_0" dir="l" state="m"/>
    <connection from=":J2_2_19" to="J2_2_J2_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_8" to="J2_2_J3_2" fromLane="0" toLane="1" via=":J2_2_20_0" dir="r" state="m"/>
    <connection from=":J2_2_20" to="J2_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_9" to="J2_2_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_9" to="J2_2_J2_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_11" to="J2_2_J1_2" fromLane="0" toLane="2" via=":J2_2_21_0" dir="l" state="m"/>
    <connection from=":J2_2_21" to="J2_2_J1_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_12" to="J2_2_J2_1" fromLane="0" toLane="1" via=":J2_2_22_0" dir="r" state="m"/>
    <connection from=":J2_2_22" to="J2_2_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_13" to="J2_2_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_13" to="J2_2_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_15" to="J2_2_J2_3" fromLane="0" toLane="2" via=":J2_2_23_0" dir="l" state="m"/>
    <connection from=":J2_2_23" to="J2_2_J2_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_J1_2_bay_0" to="J2_2_J1_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J1_2_bay_0" to="J2_2_J1_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J1_2_bay_0" to="J2_2_J1_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_0" to="J2_2_J2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_0" to="J2_2_J2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_0" to="J2_2_J2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_0" to="J2_2_J2_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_0" to="J2_2_J2_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_0" to="J2_2_J2_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_3_0" to="J2_3_J1_3" fromLane="0" toLane="1" via=":J2_3_14_0" dir="r" state="m"/>
    <connection from=":J2_3_14" to="J2_3_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_1" to="J2_3_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_1" to="J2_3_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_3" to="J2_3_J3_3" fromLane="0" toLane="1" via=":J2_3_15_0" dir="l" state="m"/>
    <connection from=":J2_3_15" to="J2_3_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_3_4" to="J2_3_J2_4" fromLane="0" toLane="1" via=":J2_3_16_0" dir="r" state="m"/>
    <connection from=":J2_3_16" to="J2_3_J2_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_5" to="J2_3_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_6" to="J2_3_J2_2" fromLane="0" toLane="2" via=":J2_3_17_0" dir="l" state="m"/>
    <connection from=":J2_3_17" to="J2_3_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_3_7" to="J2_3_J3_3" fromLane="0" toLane="1" via=":J2_3_18_0" dir="r" state="m"/>
    <connection from=":J2_3_18" to="J2_3_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_8" to="J2_3_J2_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_8" to="J2_3_J2_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_10" to="J2_3_J1_3" fromLane="0" toLane="1" via=":J2_3_19_0" dir="l" state="m"/>
    <connection from=":J2_3_19" to="J2_3_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_3_11" to="J2_3_J2_2" fromLane="0" toLane="1" via=":J2_3_20_0" dir="r" state="m"/>
    <connection from=":J2_3_20" to="J2_3_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_12" to="J2_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_13" to="J2_3_J2_4" fromLane="0" toLane="2" via=":J2_3_21_0" dir="l" state="m"/>
    <connection from=":J2_3_21" to="J2_3_J2_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_3_J2_2_bay_0" to="J2_3_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_0" to="J2_3_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_0" to="J2_3_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_0" to="J2_3_J2_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_0" to="J2_3_J2_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_0" to="J2_3_J2_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_4_0" to="J2_4_J1_4" fromLane="0" toLane="1" via=":J2_4_16_0" dir="r" state="m"/>
    <connection from=":J2_4_16" to="J2_4_J1_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_4_1" to="J2_4_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_1" to="J2_4_J2_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_3" to="J2_4_J3_4" fromLane="0" toLane="2" via=":J2_4_17_0" dir="l" state="m"/>
    <connection from=":J2_4_17" to="J2_4_J3_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_4_4" to="J2_4_J2_5" fromLane="0" toLane="1" via=":J2_4_18_0" dir="r" state="m"/>
    <connection from=":J2_4_18" to="J2_4_J2_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_4_5" to="J2_4_J1_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_5" to="J2_4_J1_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_7" to="J2_4_J2_3" fromLane="0" toLane="2" via=":J2_4_19_0" dir="l" state="m"/>
    <connection from=":J2_4_19" to="J2_4_J2_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_4_8" to="J2_4_J3_4" fromLane="0" toLane="1" via=":J2_4_20_0" dir="r" state="m"/>
    <connection from=":J2_4_20" to="J2_4_J3_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_4_9" to="J2_4_J2_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_9" to="J2_4_J2_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_11" to="J2_4_J1_4" fromLane="0" toLane="2" via=":J2_4_21_0" dir="l" state="m"/>
    <connection from=":J2_4_21" to="J2_4_J1_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_4_12" to="J2_4_J2_3" fromLane="0" toLane="1" via=":J2_4_22_0" dir="r" state="m"/>
    <connection from=":J2_4_22" to="J2_4_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_4_13" to="J2_4_J3_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_13" to="J2_4_J3_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_15" to="J2_4_J2_5" fromLane="0" toLane="2" via=":J2_4_23_0" dir="l" state="m"/>
    <connection from=":J2_4_23" to="J2_4_J2_5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_4_J1_4_bay_0" to="J2_4_J1_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_J1_4_bay_0" to="J2_4_J1_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_J1_4_bay_0" to="J2_4_J1_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_0" to="J2_4_J2_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_0" to="J2_4_J2_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_0" to="J2_4_J2_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_4_J2_5_bay_0" to="J2_4_J2_5.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_J2_5_bay_0" to="J2_4_J2_5.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_J2_5_bay_0" to="J2_4_J2_5.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_4_J3_4_bay_0" to="J2_4_J3_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_J3_4_bay_0" to="J2_4_J3_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_J3_4_bay_0" to="J2_4_J3_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_5_0" to="J2_5_J1_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_5_0" to="J2_5_J1_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_5_2" to="J2_5_J2_4" fromLane="0" toLane="2" via=":J2_5_8_0" dir="l" state="m"/>
    <connection from=":J2_5_8" to="J2_5_J2_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_5_3" to="J2_5_EL_north_T" fromLane="0" toLane="1" via=":J2_5_9_0" dir="r" state="m"/>
    <connection from=":J2_5_9" to="J2_5_EL_north_T" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_5_4" to="J2_5_J1_5" fromLane="0" toLane="2" via=":J2_5_10_0" dir="l" state="m"/>
    <connection from=":J2_5_10" to="J2_5_J1_5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_5_5" to="J2_5_J2_4" fromLane="0" toLane="1" via=":J2_5_11_0" dir="r" state="m"/>
    <connection from=":J2_5_11" to="J2_5_J2_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_5_6" to="J2_5_EL_north_T" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_5_6" to="J2_5_EL_north_T" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_5_J2_4_bay_0" to="J2_5_J2_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_5_J2_4_bay_0" to="J2_5_J2_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_5_J2_4_bay_0" to="J2_5_J2_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_0_0" to="J3_0_EL_south_T" fromLane="0" toLane="1" via=":J3_0_9_0" dir="r" state="m"/>
    <connection from=":J3_0_9" to="J3_0_EL_south_T" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_0_1" to="J3_0_J4_0" fromLane="0" toLane="2" via=":J3_0_10_0" dir="l" state="m"/>
    <connection from=":J3_0_10" to="J3_0_J4_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_0_2" to="J3_0_J3_1" fromLane="0" toLane="1" via=":J3_0_11_0" dir="r" state="m"/>
    <connection from=":J3_0_11" to="J3_0_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_0_3" to="J3_0_EL_south_T" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_3" to="J3_0_EL_south_T" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J4_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_7" to="J3_0_J3_1" fromLane="0" toLane="2" via=":J3_0_12_0" dir="l" state="m"/>
    <connection from=":J3_0_12" to="J3_0_J3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_0_7" to="J3_0_J3_1" fromLane="1" toLane="3" via=":J3_0_12_1" dir="l" state="m"/>
    <connection from=":J3_0_12" to="J3_0_J3_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_0_J4_0_bay_0" to="J3_0_J4_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_J4_0_bay_0" to="J3_0_J4_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_J4_0_bay_0" to="J3_0_J4_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_0" to="J3_1_J2_1" fromLane="0" toLane="1" via=":J3_1_16_0" dir="r" state="m"/>
    <connection from=":J3_1_16" to="J3_1_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_4" to="J3_1_J4_1" fromLane="0" toLane="1" via=":J3_1_17_0" dir="l" state="m"/>
    <connection from=":J3_1_17" to="J3_1_J4_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_5" to="J3_1_J3_2" fromLane="0" toLane="1" via=":J3_1_18_0" dir="r" state="m"/>
    <connection from=":J3_1_18" to="J3_1_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_6" to="J3_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_7" to="J3_1_J3_0" fromLane="0" toLane="3" via=":J3_1_19_0" dir="l" state="m"/>
    <connection from=":J3_1_19" to="J3_1_J3_0" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J3_1_8" to="J3_1_J4_1" fromLane="0" toLane="1" via=":J3_1_20_0" dir="r" state="m"/>
    <connection from=":J3_1_20" to="J3_1_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_9" to="J3_1_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_9" to="J3_1_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_9" to="J3_1_J3_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_12" to="J3_1_J2_1" fromLane="0" toLane="1" via=":J3_1_21_0" dir="l" state="m"/>
    <connection from=":J3_1_21" to="J3_1_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_13" to="J3_1_J3_0" fromLane="0" toLane="1" via=":J3_1_22_0" dir="r" state="m"/>
    <connection from=":J3_1_22" to="J3_1_J3_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_14" to="J3_1_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_15" to="J3_1_J3_2" fromLane="0" toLane="3" via=":J3_1_23_0" dir="l" state="m"/>
    <connection from=":J3_1_23" to="J3_1_J3_2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_2_0" to="J3_2_J2_2" fromLane="0" toLane="1" via=":J3_2_20_0" dir="r" state="m"/>
    <connection from=":J3_2_20" to="J3_2_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_4" to="J3_2_J4_2" fromLane="0" toLane="2" via=":J3_2_21_0" dir="l" state="m"/>
    <connection from=":J3_2_21" to="J3_2_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_5" to="J3_2_J3_3" fromLane="0" toLane="1" via=":J3_2_22_0" dir="r" state="m"/>
    <connection from=":J3_2_22" to="J3_2_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_8" to="J3_2_J3_1" fromLane="0" toLane="2" via=":J3_2_23_0" dir="l" state="m"/>
    <connection from=":J3_2_23" to="J3_2_J3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_8" to="J3_2_J3_1" fromLane="1" toLane="3" via=":J3_2_23_1" dir="l" state="m"/>
    <connection from=":J3_2_23" to="J3_2_J3_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_2_10" to="J3_2_J4_2" fromLane="0" toLane="1" via=":J3_2_24_0" dir="r" state="m"/>
    <connection from=":J3_2_24" to="J3_2_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_11" to="J3_2_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_11" to="J3_2_J3_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_11" to="J3_2_J3_3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_14" to="J3_2_J2_2" fromLane="0" toLane="2" via=":J3_2_25_0" dir="l" state="m"/>
    <connection from=":J3_2_25" to="J3_2_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_15" to="J3_2_J3_1" fromLane="0" toLane="1" via=":J3_2_26_0" dir="r" state="m"/>
    <connection from=":J3_2_26" to="J3_2_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_16" to="J3_2_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_16" to="J3_2_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_18" to="J3_2_J3_3" fromLane="0" toLane="2" via=":J3_2_27_0" dir="l" state="m"/>
    <connection from=":J3_2_27" to="J3_2_J3_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_18" to="J3_2_J3_3" fromLane="1" toLane="3" via=":J3_2_27_1" dir="l" state="m"/>
    <connection from=":J3_2_27" to="J3_2_J3_3" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_0" to="J3_3_J2_3" fromLane="0" toLane="1" via=":J3_3_16_0" dir="r" state="m"/>
    <connection from=":J3_3_16" to="J3_3_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_1" to="J3_3_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_1" to="J3_3_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_1" to="J3_3_J3_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_4" to="J3_3_J4_3" fromLane="0" toLane="1" via=":J3_3_17_0" dir="l" state="m"/>
    <connection from=":J3_3_17" to="J3_3_J4_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_3_5" to="J3_3_J3_4" fromLane="0" toLane="1" via=":J3_3_18_0" dir="r" state="m"/>
    <connection from=":J3_3_18" to="J3_3_J3_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_6" to="J3_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_7" to="J3_3_J3_2" fromLane="0" toLane="3" via=":J3_3_19_0" dir="l" state="m"/>
    <connection from=":J3_3_19" to="J3_3_J3_2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J3_3_8" to="J3_3_J4_3" fromLane="0" toLane="1" via=":J3_3_20_0" dir="r" state="m"/>
    <connection from=":J3_3_20" to="J3_3_J4_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_9" to="J3_3_J3_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_9" to="J3_3_J3_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_9" to="J3_3_J3_4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_12" to="J3_3_J2_3" fromLane="0" toLane="1" via=":J3_3_21_0" dir="l" state="m"/>
    <connection from=":J3_3_21" to="J3_3_J2_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_3_13" to="J3_3_J3_2" fromLane="0" toLane="1" via=":J3_3_22_0" dir="r" state="m"/>
    <connection from=":J3_3_22" to="J3_3_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_14" to="J3_3_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_15" to="J3_3_J3_4" fromLane="0" toLane="3" via=":J3_3_23_0" dir="l" state="m"/>
    <connection from=":J3_3_23" to="J3_3_J3_4" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_3_J3_4_bay_0" to="J3_3_J3_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_J3_4_bay_0" to="J3_3_J3_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_J3_4_bay_0" to="J3_3_J3_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_J3_4_bay_0" to="J3_3_J3_4.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_4_0" to="J3_4_J2_4" fromLane="0" toLane="1" via=":J3_4_20_0" dir="r" state="m"/>
    <connection from=":J3_4_20" to="J3_4_J2_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_4_1" to="J3_4_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_1" to="J3_4_J3_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_1" to="J3_4_J3_3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_4_4" to="J3_4_J4_4" fromLane="0" toLane="2" via=":J3_4_21_0" dir="l" state="m"/>
    <connection from=":J3_4_21" to="J3_4_J4_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_4_5" to="J3_4_J3_5" fromLane="0" toLane="1" via=":J3_4_22_0" dir="r" state="m"/>
    <connection from=":J3_4_22" to="J3_4_J3_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_4_6" to="J3_4_J2_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_6" to="J3_4_J2_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_8" to="J3_4_J3_3" fromLane="0" toLane="2" via=":J3_4_23_0" dir="l" state="m"/>
    <connection from=":J3_4_23" to="J3_4_J3_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_4_8" to="J3_4_J3_3" fromLane="1" toLane="3" via=":J3_4_23_1" dir="l" state="m"/>
    <connection from=":J3_4_23" to="J3_4_J3_3" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_4_10" to="J3_4_J4_4" fromLane="0" toLane="1" via=":J3_4_24_0" dir="r" state="m"/>
    <connection from=":J3_4_24" to="J3_4_J4_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_4_11" to="J3_4_J3_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_11" to="J3_4_J3_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_11" to="J3_4_J3_5" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_4_14" to="J3_4_J2_4" fromLane="0" toLane="2" via=":J3_4_25_0" dir="l" state="m"/>
    <connection from=":J3_4_25" to="J3_4_J2_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_4_15" to="J3_4_J3_3" fromLane="0" toLane="1" via=":J3_4_26_0" dir="r" state="m"/>
    <connection from=":J3_4_26" to="J3_4_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_4_16" to="J3_4_J4_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_16" to="J3_4_J4_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_18" to="J3_4_J3_5" fromLane="0" toLane="2" via=":J3_4_27_0" dir="l" state="m"/>
    <connection from=":J3_4_27" to="J3_4_J3_5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_4_18" to="J3_4_J3_5" fromLane="1" toLane="3" via=":J3_4_27_1" dir="l" state="m"/>
    <connection from=":J3_4_27" to="J3_4_J3_5" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_4_J2_4_bay_0" to="J3_4_J2_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_0" to="J3_4_J2_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_0" to="J3_4_J2_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_4_J3_3_bay_0" to="J3_4_J3_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_J3_3_bay_0" to="J3_4_J3_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_J3_3_bay_0" to="J3_4_J3_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_4_J3_3_bay_0" to="J3_4_J3_3.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_4_J3_5_bay_0" to="J3_4_J3_5.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_J3_5_bay_0" to="J3_4_J3_5.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_J3_5_bay_0" to="J3_4_J3_5.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_4_J3_5_bay_0" to="J3_4_J3_5.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_4_J4_4_bay_0" to="J3_4_J4_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_J4_4_bay_0" to="J3_4_J4_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_J4_4_bay_0" to="J3_4_J4_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_5_0" to="J3_5_EL_north_T" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_5_0" to="J3_5_EL_north_T" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_5_2" to="J3_5_J3_4" fromLane="0" toLane="2" via=":J3_5_9_0" dir="l" state="m"/>
    <connection from=":J3_5_9" to="J3_5_J3_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_5_2" to="J3_5_J3_4" fromLane="1" toLane="3" via=":J3_5_9_1" dir="l" state="m"/>
    <connection from=":J3_5_9" to="J3_5_J3_4" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_5_4" to="J3_5_J4_5" fromLane="0" toLane="1" via=":J3_5_10_0" dir="r" state="m"/>
    <connection from=":J3_5_10" to="J3_5_J4_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_5_5" to="J3_5_EL_north_T" fromLane="0" toLane="2" via=":J3_5_11_0" dir="l" state="m"/>
    <connection from=":J3_5_11" to="J3_5_EL_north_T" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_5_6" to="J3_5_J3_4" fromLane="0" toLane="1" via=":J3_5_12_0" dir="r" state="m"/>
    <connection from=":J3_5_12" to="J3_5_J3_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_5_7" to="J3_5_J4_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_5_7" to="J3_5_J4_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_5_J3_4_bay_0" to="J3_5_J3_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_5_J3_4_bay_0" to="J3_5_J3_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_5_J3_4_bay_0" to="J3_5_J3_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_5_J3_4_bay_0" to="J3_5_J3_4.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J4_0_0" to="J4_0_J3_0" fromLane="0" toLane="1" via=":J4_0_8_0" dir="r" state="m"/>
    <connection from=":J4_0_8" to="J4_0_J3_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_0_1" to="J4_0_J5_0" fromLane="0" toLane="2" via=":J4_0_9_0" dir="l" state="m"/>
    <connection from=":J4_0_9" to="J4_0_J5_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_0_2" to="J4_0_J4_1" fromLane="0" toLane="1" via=":J4_0_10_0" dir="r" state="m"/>
    <connection from=":J4_0_10" to="J4_0_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_0_3" to="J4_0_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_0_3" to="J4_0_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_0_5" to="J4_0_J5_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_0_5" to="J4_0_J5_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_0_7" to="J4_0_J4_1" fromLane="0" toLane="2" via=":J4_0_11_0" dir="l" state="m"/>
    <connection from=":J4_0_11" to="J4_0_J4_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_0_J4_1_bay_0" to="J4_0_J4_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_0_J4_1_bay_0" to="J4_0_J4_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_0_J4_1_bay_0" to="J4_0_J4_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_0" to="J4_1_J3_1" fromLane="0" toLane="1" via=":J4_1_14_0" dir="r" state="m"/>
    <connection from=":J4_1_14" to="J4_1_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_1" to="J4_1_J4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_1" to="J4_1_J4_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_3" to="J4_1_J5_1" fromLane="0" toLane="1" via=":J4_1_15_0" dir="l" state="m"/>
    <connection from=":J4_1_15" to="J4_1_J5_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_1_4" to="J4_1_J4_2" fromLane="0" toLane="1" via=":J4_1_16_0" dir="r" state="m"/>
    <connection from=":J4_1_16" to="J4_1_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_5" to="J4_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_6" to="J4_1_J4_0" fromLane="0" toLane="2" via=":J4_1_17_0" dir="l" state="m"/>
    <connection from=":J4_1_17" to="J4_1_J4_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_1_7" to="J4_1_J5_1" fromLane="0" toLane="1" via=":J4_1_18_0" dir="r" state="m"/>
    <connection from=":J4_1_18" to="J4_1_J5_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_8" to="J4_1_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_8" to="J4_1_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_10" to="J4_1_J3_1" fromLane="0" toLane="1" via=":J4_1_19_0" dir="l" state="m"/>
    <connection from=":J4_1_19" to="J4_1_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_1_11" to="J4_1_J4_0" fromLane="0" toLane="1" via=":J4_1_20_0" dir="r" state="m"/>
    <connection from=":J4_1_20" to="J4_1_J4_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_12" to="J4_1_J5_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_13" to="J4_1_J4_2" fromLane="0" toLane="2" via=":J4_1_21_0" dir="l" state="m"/>
    <connection from=":J4_1_21" to="J4_1_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_1_J4_0_bay_0" to="J4_1_J4_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_J4_0_bay_0" to="J4_1_J4_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_J4_0_bay_0" to="J4_1_J4_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_0" to="J4_1_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_0" to="J4_1_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_0" to="J4_1_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_0" to="J4_2_J3_2" fromLane="0" toLane="1" via=":J4_2_16_0" dir="r" state="m"/>
    <connection from=":J4_2_16" to="J4_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_1" to="J4_2_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_1" to="J4_2_J4_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_3" to="J4_2_J5_2" fromLane="0" toLane="2" via=":J4_2_17_0" dir="l" state="m"/>
    <connection from=":J4_2_17" to="J4_2_J5_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_2_4" to="J4_2_J4_3" fromLane="0" toLane="1" via=":J4_2_18_0" dir="r" state="m"/>
    <connection from=":J4_2_18" to="J4_2_J4_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_5" to="J4_2_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_5" to="J4_2_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_7" to="J4_2_J4_1" fromLane="0" toLane="2" via=":J4_2_19_0" dir="l" state="m"/>
    <connection from=":J4_2_19" to="J4_2_J4_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_2_8" to="J4_2_J5_2" fromLane="0" toLane="1" via=":J4_2_20_0" dir="r" state="m"/>
    <connection from=":J4_2_20" to="J4_2_J5_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_9" to="J4_2_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_9" to="J4_2_J4_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_11" to="J4_2_J3_2" fromLane="0" toLane="2" via=":J4_2_21_0" dir="l" state="m"/>
    <connection from=":J4_2_21" to="J4_2_J3_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_2_12" to="J4_2_J4_1" fromLane="0" toLane="1" via=":J4_2_22_0" dir="r" state="m"/>
    <connection from=":J4_2_22" to="J4_2_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_13" to="J4_2_J5_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_13" to="J4_2_J5_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_15" to="J4_2_J4_3" fromLane="0" toLane="2" via=":J4_2_23_0" dir="l" state="m"/>
    <connection from=":J4_2_23" to="J4_2_J4_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_J4_1_bay_0" to="J4_2_J4_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J4_1_bay_0" to="J4_2_J4_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J4_1_bay_0" to="J4_2_J4_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_J4_3_bay_0" to="J4_2_J4_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J4_3_bay_0" to="J4_2_J4_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J4_3_bay_0" to="J4_2_J4_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_3_0" to="J4_3_J3_3" fromLane="0" toLane="1" via=":J4_3_14_0" dir="r" state="m"/>
    <connection from=":J4_3_14" to="J4_3_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_3_1" to="J4_3_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_1" to="J4_3_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_3" to="J4_3_J5_3" fromLane="0" toLane="1" via=":J4_3_15_0" dir="l" state="m"/>
    <connection from=":J4_3_15" to="J4_3_J5_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_3_4" to="J4_3_J4_4" fromLane="0" toLane="1" via=":J4_3_16_0" dir="r" state="m"/>
    <connection from=":J4_3_16" to="J4_3_J4_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_3_5" to="J4_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_6" to="J4_3_J4_2" fromLane="0" toLane="2" via=":J4_3_17_0" dir="l" state="m"/>
    <connection from=":J4_3_17" to="J4_3_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_3_7" to="J4_3_J5_3" fromLane="0" toLane="1" via=":J4_3_18_0" dir="r" state="m"/>
    <connection from=":J4_3_18" to="J4_3_J5_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_3_8" to="J4_3_J4_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_8" to="J4_3_J4_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_10" to="J4_3_J3_3" fromLane="0" toLane="1" via=":J4_3_19_0" dir="l" state="m"/>
    <connection from=":J4_3_19" to="J4_3_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_3_11" to="J4_3_J4_2" fromLane="0" toLane="1" via=":J4_3_20_0" dir="r" state="m"/>
    <connection from=":J4_3_20" to="J4_3_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_3_12" to="J4_3_J5_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_13" to="J4_3_J4_4" fromLane="0" toLane="2" via=":J4_3_21_0" dir="l" state="m"/>
    <connection from=":J4_3_21" to="J4_3_J4_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_3_J4_2_bay_0" to="J4_3_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_J4_2_bay_0" to="J4_3_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_J4_2_bay_0" to="J4_3_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_3_J4_4_bay_0" to="J4_3_J4_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_J4_4_bay_0" to="J4_3_J4_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_J4_4_bay_0" to="J4_3_J4_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_4_0" to="J4_4_J3_4" fromLane="0" toLane="1" via=":J4_4_16_0" dir="r" state="m"/>
    <connection from=":J4_4_16" to="J4_4_J3_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_4_1" to="J4_4_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_1" to="J4_4_J4_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_3" to="J4_4_J5_4" fromLane="0" toLane="2" via=":J4_4_17_0" dir="l" state="m"/>
    <connection from=":J4_4_17" to="J4_4_J5_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_4_4" to="J4_4_J4_5" fromLane="0" toLane="1" via=":J4_4_18_0" dir="r" state="m"/>
    <connection from=":J4_4_18" to="J4_4_J4_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_4_5" to="J4_4_J3_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_5" to="J4_4_J3_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_7" to="J4_4_J4_3" fromLane="0" toLane="2" via=":J4_4_19_0" dir="l" state="m"/>
    <connection from=":J4_4_19" to="J4_4_J4_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_4_8" to="J4_4_J5_4" fromLane="0" toLane="1" via=":J4_4_20_0" dir="r" state="m"/>
    <connection from=":J4_4_20" to="J4_4_J5_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_4_9" to="J4_4_J4_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_9" to="J4_4_J4_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_11" to="J4_4_J3_4" fromLane="0" toLane="2" via=":J4_4_21_0" dir="l" state="m"/>
    <connection from=":J4_4_21" to="J4_4_J3_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_4_12" to="J4_4_J4_3" fromLane="0" toLane="1" via=":J4_4_22_0" dir="r" state="m"/>
    <connection from=":J4_4_22" to="J4_4_J4_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_4_13" to="J4_4_J5_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_13" to="J4_4_J5_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_15" to="J4_4_J4_5" fromLane="0" toLane="2" via=":J4_4_23_0" dir="l" state="m"/>
    <connection from=":J4_4_23" to="J4_4_J4_5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_4_J3_4_bay_0" to="J4_4_J3_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_J3_4_bay_0" to="J4_4_J3_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_J3_4_bay_0" to="J4_4_J3_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_4_J4_3_bay_0" to="J4_4_J4_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_J4_3_bay_0" to="J4_4_J4_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_J4_3_bay_0" to="J4_4_J4_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_4_J4_5_bay_0" to="J4_4_J4_5.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_J4_5_bay_0" to="J4_4_J4_5.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_J4_5_bay_0" to="J4_4_J4_5.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_4_J5_4_bay_0" to="J4_4_J5_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_4_J5_4_bay_0" to="J4_4_J5_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_4_J5_4_bay_0" to="J4_4_J5_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_5_0" to="J4_5_J3_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_5_0" to="J4_5_J3_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_5_2" to="J4_5_J4_4" fromLane="0" toLane="2" via=":J4_5_8_0" dir="l" state="m"/>
    <connection from=":J4_5_8" to="J4_5_J4_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_5_3" to="J4_5_J5_5" fromLane="0" toLane="1" via=":J4_5_9_0" dir="r" state="m"/>
    <connection from=":J4_5_9" to="J4_5_J5_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_5_4" to="J4_5_J3_5" fromLane="0" toLane="2" via=":J4_5_10_0" dir="l" state="m"/>
    <connection from=":J4_5_10" to="J4_5_J3_5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_5_5" to="J4_5_J4_4" fromLane="0" toLane="1" via=":J4_5_11_0" dir="r" state="m"/>
    <connection from=":J4_5_11" to="J4_5_J4_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_5_6" to="J4_5_J5_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_5_6" to="J4_5_J5_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_5_J3_5_bay_0" to="J4_5_J3_5.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_5_J3_5_bay_0" to="J4_5_J3_5.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_5_J3_5_bay_0" to="J4_5_J3_5.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_5_J4_4_bay_0" to="J4_5_J4_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_5_J4_4_bay_0" to="J4_5_J4_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_5_J4_4_bay_0" to="J4_5_J4_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_0_0" to="J5_0_J4_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_0_1" to="J5_0_J6_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J5_0_2" to="J5_0_J5_1" fromLane="0" toLane="1" via=":J5_0_8_0" dir="r" state="m"/>
    <connection from=":J5_0_8" to="J5_0_J5_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_0_3" to="J5_0_J4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_0_3" to="J5_0_J4_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_0_5" to="J5_0_J6_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_0_5" to="J5_0_J6_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_0_7" to="J5_0_J5_1" fromLane="0" toLane="1" via=":J5_0_9_0" dir="l" state="m"/>
    <connection from=":J5_0_9" to="J5_0_J5_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_1_0" to="J5_1_J4_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_1_1" to="J5_1_J5_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_2" to="J5_1_J6_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_1_3" to="J5_1_J5_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_1_4" to="J5_1_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_5" to="J5_1_J5_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_1_6" to="J5_1_J6_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_1_7" to="J5_1_J5_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_8" to="J5_1_J4_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_1_9" to="J5_1_J5_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_1_10" to="J5_1_J6_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_11" to="J5_1_J5_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_2_0" to="J5_2_J4_2" fromLane="0" toLane="1" via=":J5_2_14_0" dir="r" state="m"/>
    <connection from=":J5_2_14" to="J5_2_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_2_1" to="J5_2_J5_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_2" to="J5_2_J6_2" fromLane="0" toLane="2" via=":J5_2_15_0" dir="l" state="m"/>
    <connection from=":J5_2_15" to="J5_2_J6_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_2_3" to="J5_2_J5_3" fromLane="0" toLane="1" via=":J5_2_16_0" dir="r" state="m"/>
    <connection from=":J5_2_16" to="J5_2_J5_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_2_4" to="J5_2_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_4" to="J5_2_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_6" to="J5_2_J5_1" fromLane="0" toLane="1" via=":J5_2_17_0" dir="l" state="m"/>
    <connection from=":J5_2_17" to="J5_2_J5_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_2_7" to="J5_2_J6_2" fromLane="0" toLane="1" via=":J5_2_18_0" dir="r" state="m"/>
    <connection from=":J5_2_18" to="J5_2_J6_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_2_8" to="J5_2_J5_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_9" to="J5_2_J4_2" fromLane="0" toLane="2" via=":J5_2_19_0" dir="l" state="m"/>
    <connection from=":J5_2_19" to="J5_2_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_2_10" to="J5_2_J5_1" fromLane="0" toLane="1" via=":J5_2_20_0" dir="r" state="m"/>
    <connection from=":J5_2_20" to="J5_2_J5_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_2_11" to="J5_2_J6_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_11" to="J5_2_J6_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_13" to="J5_2_J5_3" fromLane="0" toLane="1" via=":J5_2_21_0" dir="l" state="m"/>
    <connection from=":J5_2_21" to="J5_2_J5_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_2_J6_2_bay_0" to="J5_2_J6_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_J6_2_bay_0" to="J5_2_J6_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_J6_2_bay_0" to="J5_2_J6_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_3_0" to="J5_3_J4_3" fromLane="0" toLane="1" via=":J5_3_12_0" dir="r" state="m"/>
    <connection from=":J5_3_12" to="J5_3_J4_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_3_1" to="J5_3_J5_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_3_2" to="J5_3_J6_3" fromLane="0" toLane="1" via=":J5_3_13_0" dir="l" state="m"/>
    <connection from=":J5_3_13" to="J5_3_J6_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_3_3" to="J5_3_J5_4" fromLane="0" toLane="1" via=":J5_3_14_0" dir="r" state="m"/>
    <connection from=":J5_3_14" to="J5_3_J5_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_3_4" to="J5_3_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_3_5" to="J5_3_J5_2" fromLane="0" toLane="1" via=":J5_3_15_0" dir="l" state="m"/>
    <connection from=":J5_3_15" to="J5_3_J5_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_3_6" to="J5_3_J6_3" fromLane="0" toLane="1" via=":J5_3_16_0" dir="r" state="m"/>
    <connection from=":J5_3_16" to="J5_3_J6_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_3_7" to="J5_3_J5_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_3_8" to="J5_3_J4_3" fromLane="0" toLane="1" via=":J5_3_17_0" dir="l" state="m"/>
    <connection from=":J5_3_17" to="J5_3_J4_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_3_9" to="J5_3_J5_2" fromLane="0" toLane="1" via=":J5_3_18_0" dir="r" state="m"/>
    <connection from=":J5_3_18" to="J5_3_J5_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_3_10" to="J5_3_J6_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_3_11" to="J5_3_J5_4" fromLane="0" toLane="1" via=":J5_3_19_0" dir="l" state="m"/>
    <connection from=":J5_3_19" to="J5_3_J5_4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_4_0" to="J5_4_J4_4" fromLane="0" toLane="1" via=":J5_4_14_0" dir="r" state="m"/>
    <connection from=":J5_4_14" to="J5_4_J4_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_4_1" to="J5_4_J5_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_4_2" to="J5_4_J6_4" fromLane="0" toLane="2" via=":J5_4_15_0" dir="l" state="m"/>
    <connection from=":J5_4_15" to="J5_4_J6_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_4_3" to="J5_4_J5_5" fromLane="0" toLane="1" via=":J5_4_16_0" dir="r" state="m"/>
    <connection from=":J5_4_16" to="J5_4_J5_5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_4_4" to="J5_4_J4_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_4_4" to="J5_4_J4_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_4_6" to="J5_4_J5_3" fromLane="0" toLane="1" via=":J5_4_17_0" dir="l" state="m"/>
    <connection from=":J5_4_17" to="J5_4_J5_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_4_7" to="J5_4_J6_4" fromLane="0" toLane="1" via=":J5_4_18_0" dir="r" state="m"/>
    <connection from=":J5_4_18" to="J5_4_J6_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_4_8" to="J5_4_J5_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_4_9" to="J5_4_J4_4" fromLane="0" toLane="2" via=":J5_4_19_0" dir="l" state="m"/>
    <connection from=":J5_4_19" to="J5_4_J4_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_4_10" to="J5_4_J5_3" fromLane="0" toLane="1" via=":J5_4_20_0" dir="r" state="m"/>
    <connection from=":J5_4_20" to="J5_4_J5_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_4_11" to="J5_4_J6_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_4_11" to="J5_4_J6_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_4_13" to="J5_4_J5_5" fromLane="0" toLane="1" via=":J5_4_21_0" dir="l" state="m"/>
    <connection from=":J5_4_21" to="J5_4_J5_5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_4_J4_4_bay_0" to="J5_4_J4_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_4_J4_4_bay_0" to="J5_4_J4_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_4_J4_4_bay_0" to="J5_4_J4_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_4_J6_4_bay_0" to="J5_4_J6_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_4_J6_4_bay_0" to="J5_4_J6_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_4_J6_4_bay_0" to="J5_4_J6_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_5_0" to="J5_5_J4_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_5_0" to="J5_5_J4_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_5_2" to="J5_5_J5_4" fromLane="0" toLane="1" via=":J5_5_8_0" dir="l" state="m"/>
    <connection from=":J5_5_8" to="J5_5_J5_4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J5_5_3" to="J5_5_J6_5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_5_4" to="J5_5_J4_5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J5_5_5" to="J5_5_J5_4" fromLane="0" toLane="1" via=":J5_5_9_0" dir="r" state="m"/>
    <connection from=":J5_5_9" to="J5_5_J5_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_5_6" to="J5_5_J6_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_5_6" to="J5_5_J6_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_5_J4_5_bay_0" to="J5_5_J4_5.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_5_J4_5_bay_0" to="J5_5_J4_5.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_5_J4_5_bay_0" to="J5_5_J4_5.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J6_0_0" to="J6_0_J5_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J6_0_0" to="J6_0_J5_0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":J6_0_2" to="J6_0_J6_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J6_0_2" to="J6_0_J6_1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J6_1_0" to="J6_1_J5_1" fromLane="0" toLane="1" via=":J6_1_8_0" dir="r" state="m"/>
    <connection from=":J6_1_8" to="J6_1_J5_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_1_1" to="J6_1_J6_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_1_1" to="J6_1_J6_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_1_3" to="J6_1_J6_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_1_3" to="J6_1_J6_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_1_5" to="J6_1_J5_1" fromLane="0" toLane="1" via=":J6_1_9_0" dir="l" state="m"/>
    <connection from=":J6_1_9" to="J6_1_J5_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J6_1_6" to="J6_1_J6_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J6_1_7" to="J6_1_J6_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J6_1_J6_2_bay_0" to="J6_1_J6_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_1_J6_2_bay_0" to="J6_1_J6_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_1_J6_2_bay_0" to="J6_1_J6_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J6_2_0" to="J6_2_J5_2" fromLane="0" toLane="1" via=":J6_2_8_0" dir="r" state="m"/>
    <connection from=":J6_2_8" to="J6_2_J5_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_2_1" to="J6_2_J6_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_2_1" to="J6_2_J6_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_2_3" to="J6_2_J6_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_2_3" to="J6_2_J6_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_2_5" to="J6_2_J5_2" fromLane="0" toLane="2" via=":J6_2_9_0" dir="l" state="m"/>
    <connection from=":J6_2_9" to="J6_2_J5_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J6_2_6" to="J6_2_J6_1" fromLane="0" toLane="1" via=":J6_2_10_0" dir="r" state="m"/>
    <connection from=":J6_2_10" to="J6_2_J6_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_2_7" to="J6_2_J6_3" fromLane="0" toLane="2" via=":J6_2_11_0" dir="l" state="m"/>
    <connection from=":J6_2_11" to="J6_2_J6_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J6_2_J5_2_bay_0" to="J6_2_J5_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_2_J5_2_bay_0" to="J6_2_J5_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_2_J5_2_bay_0" to="J6_2_J5_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J6_3_0" to="J6_3_J5_3" fromLane="0" toLane="1" via=":J6_3_8_0" dir="r" state="m"/>
    <connection from=":J6_3_8" to="J6_3_J5_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_3_1" to="J6_3_J6_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_3_1" to="J6_3_J6_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_3_3" to="J6_3_J6_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_3_3" to="J6_3_J6_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_3_5" to="J6_3_J5_3" fromLane="0" toLane="1" via=":J6_3_9_0" dir="l" state="m"/>
    <connection from=":J6_3_9" to="J6_3_J5_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J6_3_6" to="J6_3_J6_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J6_3_7" to="J6_3_J6_4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J6_3_J6_4_bay_0" to="J6_3_J6_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_3_J6_4_bay_0" to="J6_3_J6_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_3_J6_4_bay_0" to="J6_3_J6_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J6_4_0" to="J6_4_J5_4" fromLane="0" toLane="1" via=":J6_4_8_0" dir="r" state="m"/>
    <connection from=":J6_4_8" to="J6_4_J5_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_4_1" to="J6_4_J6_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_4_1" to="J6_4_J6_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_4_3" to="J6_4_J6_5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_4_3" to="J6_4_J6_5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_4_5" to="J6_4_J5_4" fromLane="0" toLane="2" via=":J6_4_9_0" dir="l" state="m"/>
    <connection from=":J6_4_9" to="J6_4_J5_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J6_4_6" to="J6_4_J6_3" fromLane="0" toLane="1" via=":J6_4_10_0" dir="r" state="m"/>
    <connection from=":J6_4_10" to="J6_4_J6_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_4_7" to="J6_4_J6_5" fromLane="0" toLane="2" via=":J6_4_11_0" dir="l" state="m"/>
    <connection from=":J6_4_11" to="J6_4_J6_5" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J6_4_J5_4_bay_0" to="J6_4_J5_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J6_4_J5_4_bay_0" to="J6_4_J5_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J6_4_J5_4_bay_0" to="J6_4_J5_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J6_5_0" to="J6_5_J5_5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J6_5_0" to="J6_5_J5_5" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J6_5_2" to="J6_5_J6_4" fromLane="0" toLane="1" via=":J6_5_4_0" dir="r" state="m"/>
    <connection from=":J6_5_4" to="J6_5_J6_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J6_5_2" to="J6_5_J6_4" fromLane="1" toLane="2" via=":J6_5_4_1" dir="r" state="m"/>
    <connection from=":J6_5_4" to="J6_5_J6_4" fromLane="1" toLane="2" dir="r" state="m"/>

    <connection from=":EL_north_T_c0" to=":EL_north_T_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_T_c1" to=":EL_north_T_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_T_c2" to=":EL_north_T_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_T_w0" to=":EL_north_T_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":EL_north_T_w0" to="EL_north_T_J2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_5_EL_north_T" to=":EL_north_T_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_T_w1" to=":EL_north_T_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":EL_north_T_w1" to="EL_north_T_J3_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_T_w2" to=":EL_north_T_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="J2_5_EL_north_T" to=":EL_north_T_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_north_T_J2_5_bay_w0" to="EL_north_T_J2_5.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EL_north_T_J2_5" to=":EL_north_T_J2_5_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_c0" to=":EL_south_T_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_c1" to=":EL_south_T_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_c2" to=":EL_south_T_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_w0" to=":EL_south_T_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="J3_0_EL_south_T" to=":EL_south_T_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_w1" to=":EL_south_T_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":EL_south_T_w1" to="EL_south_T_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_EL_south_T" to=":EL_south_T_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_w2" to=":EL_south_T_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":EL_south_T_w2" to="EL_south_T_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":EL_south_T_J3_0_bay_w0" to="EL_south_T_J3_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EL_south_T_J3_0" to=":EL_south_T_J3_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_c0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w0" to="J0_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w1" to=":J0_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_0_w1" to="J0_0_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to=":J0_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c0" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c2" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w0" to=":J0_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w0" to="J0_1_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w1" to=":J0_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w1" to="J0_1_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w2" to=":J0_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w2" to="J0_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J0_1" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c0" to=":J0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c1" to=":J0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c2" to=":J0_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w0" to=":J0_2_c2" fromLane="0" toLane="0" tl="J0_2" linkIndex="10" dir="s" state="M"/>
    <connection from=":J0_2_w0" to="J0_2_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_2.L" to=":J0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w1" to=":J0_2_c0" fromLane="0" toLane="0" tl="J0_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J0_2_w1" to="J0_2_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J0_2.L" to=":J0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w2" to=":J0_2_c1" fromLane="0" toLane="0" tl="J0_2" linkIndex="9" dir="s" state="M"/>
    <connection from=":J0_2_w2" to="J0_2_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_2" to=":J0_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_J1_2_bay_w0" to="J0_2_J1_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to=":J0_2_J1_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_c0" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_c1" to=":J0_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_c2" to=":J0_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w0" to=":J0_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w0" to="J0_3_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_4_J0_3" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w1" to=":J0_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w1" to="J0_3_J0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J0_3" to=":J0_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w2" to=":J0_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w2" to="J0_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to=":J0_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_w0" to="J0_3_J0_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to=":J0_3_J0_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_c0" to=":J0_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_c1" to=":J0_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_c2" to=":J0_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_w0" to=":J0_4_c2" fromLane="0" toLane="0" tl="J0_4" linkIndex="10" dir="s" state="M"/>
    <connection from=":J0_4_w0" to="J0_4_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_5_J0_4.L" to=":J0_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_w1" to=":J0_4_c0" fromLane="0" toLane="0" tl="J0_4" linkIndex="8" dir="s" state="M"/>
    <connection from=":J0_4_w1" to="J0_4_J0_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J0_4.L" to=":J0_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_w2" to=":J0_4_c1" fromLane="0" toLane="0" tl="J0_4" linkIndex="9" dir="s" state="M"/>
    <connection from=":J0_4_w2" to="J0_4_J1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_4" to=":J0_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_4_J1_4_bay_w0" to="J0_4_J1_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_4_J1_4" to=":J0_4_J1_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5_c0" to=":J0_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5_w0" to="J0_5_J0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_5_J0_5" to=":J0_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5_w1" to=":J0_5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_5_w1" to="J0_5_J1_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_4_J0_5" to=":J0_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_5_J0_4_bay_w0" to="J0_5_J0_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_5_J0_4" to=":J0_5_J0_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c1" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c2" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w0" to=":J1_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w0" to="J1_0_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w1" to=":J1_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w1" to="J1_0_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w2" to=":J1_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w2" to="J1_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_J2_0_bay_w0" to="J1_0_J2_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to=":J1_0_J2_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c0" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c1" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c2" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c3" to=":J1_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w0" to=":J1_1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w0" to="J1_1_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J1_1" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w1" to=":J1_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w1" to="J1_1_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w2" to=":J1_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w2" to="J1_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J1_1" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w3" to=":J1_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w3" to="J1_1_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to=":J1_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c0" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c1" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c3" to=":J1_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w0" to=":J1_2_c3" fromLane="0" toLane="0" tl="J1_2" linkIndex="17" dir="s" state="M"/>
    <connection from=":J1_2_w0" to="J1_2_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J1_2" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w1" to=":J1_2_c0" fromLane="0" toLane="0" tl="J1_2" linkIndex="14" dir="s" state="M"/>
    <connection from=":J1_2_w1" to="J1_2_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J1_2.L" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w2" to=":J1_2_c1" fromLane="0" toLane="0" tl="J1_2" linkIndex="15" dir="s" state="M"/>
    <connection from=":J1_2_w2" to="J1_2_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w3" to=":J1_2_c2" fromLane="0" toLane="0" tl="J1_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J1_2_w3" to="J1_2_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J1_2.L" to=":J1_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_w0" to="J1_2_J0_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to=":J1_2_J0_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_w0" to="J1_2_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to=":J1_2_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c0" to=":J1_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c1" to=":J1_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c2" to=":J1_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c3" to=":J1_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w0" to=":J1_3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w0" to="J1_3_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J1_3" to=":J1_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w1" to=":J1_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w1" to="J1_3_J1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J1_3" to=":J1_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w2" to=":J1_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w2" to="J1_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J1_3" to=":J1_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w3" to=":J1_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w3" to="J1_3_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J1_3" to=":J1_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_c0" to=":J1_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_c1" to=":J1_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_c2" to=":J1_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_c3" to=":J1_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_w0" to=":J1_4_c3" fromLane="0" toLane="0" tl="J1_4" linkIndex="17" dir="s" state="M"/>
    <connection from=":J1_4_w0" to="J1_4_J0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_5_J1_4" to=":J1_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_w1" to=":J1_4_c0" fromLane="0" toLane="0" tl="J1_4" linkIndex="14" dir="s" state="M"/>
    <connection from=":J1_4_w1" to="J1_4_J1_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J1_4.L" to=":J1_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_w2" to=":J1_4_c1" fromLane="0" toLane="0" tl="J1_4" linkIndex="15" dir="s" state="M"/>
    <connection from=":J1_4_w2" to="J1_4_J2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J1_4" to=":J1_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_w3" to=":J1_4_c2" fromLane="0" toLane="0" tl="J1_4" linkIndex="16" dir="s" state="M"/>
    <connection from=":J1_4_w3" to="J1_4_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_4_J1_4.L" to=":J1_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_J0_4_bay_w0" to="J1_4_J0_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J0_4" to=":J1_4_J0_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_J2_4_bay_w0" to="J1_4_J2_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J2_4" to=":J1_4_J2_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5_c0" to=":J1_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5_c1" to=":J1_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5_c2" to=":J1_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5_w0" to=":J1_5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_5_w0" to="J1_5_J0_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_5_J1_5" to=":J1_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5_w1" to=":J1_5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_5_w1" to="J1_5_J2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J1_5" to=":J1_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_5_w2" to=":J1_5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_5_w2" to="J1_5_J1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_5_J1_5" to=":J1_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c0" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c1" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c2" to=":J2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w0" to=":J2_0_c2" fromLane="0" toLane="0" tl="J2_0" linkIndex="10" dir="s" state="M"/>
    <connection from=":J2_0_w0" to="J2_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_0.L" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w1" to=":J2_0_c0" fromLane="0" toLane="0" tl="J2_0" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_0_w1" to="J2_0_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EL_south_T_J2_0" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w2" to=":J2_0_c1" fromLane="0" toLane="0" tl="J2_0" linkIndex="9" dir="s" state="M"/>
    <connection from=":J2_0_w2" to="J2_0_EL_south_T" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J2_0.L" to=":J2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_J2_1_bay_w0" to="J2_0_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to=":J2_0_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c0" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c2" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c3" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w0" to=":J2_1_c3" fromLane="0" toLane="0" tl="J2_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":J2_1_w0" to="J2_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_1.L" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w1" to=":J2_1_c0" fromLane="0" toLane="0" tl="J2_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":J2_1_w1" to="J2_1_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w2" to=":J2_1_c1" fromLane="0" toLane="0" tl="J2_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":J2_1_w2" to="J2_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J2_1.L" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w3" to=":J2_1_c2" fromLane="0" toLane="0" tl="J2_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":J2_1_w3" to="J2_1_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_w0" to="J2_1_J2_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to=":J2_1_J2_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_w0" to="J2_1_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to=":J2_1_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c0" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c1" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c2" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c3" to=":J2_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w0" to=":J2_2_c3" fromLane="0" toLane="0" tl="J2_2" linkIndex="19" dir="s" state="M"/>
    <connection from=":J2_2_w0" to="J2_2_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_2.L" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w1" to=":J2_2_c0" fromLane="0" toLane="0" tl="J2_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J2_2_w1" to="J2_2_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J2_2.L" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w2" to=":J2_2_c1" fromLane="0" toLane="0" tl="J2_2" linkIndex="17" dir="s" state="M"/>
    <connection from=":J2_2_w2" to="J2_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_2.L" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w3" to=":J2_2_c2" fromLane="0" toLane="0" tl="J2_2" linkIndex="18" dir="s" state="M"/>
    <connection from=":J2_2_w3" to="J2_2_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J2_2.L" to=":J2_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J1_2_bay_w0" to="J2_2_J1_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to=":J2_2_J1_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_w0" to="J2_2_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to=":J2_2_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_w0" to="J2_2_J2_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to=":J2_2_J2_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_w0" to="J2_2_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to=":J2_2_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c0" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c1" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c2" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c3" to=":J2_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w0" to=":J2_3_c3" fromLane="0" toLane="0" tl="J2_3" linkIndex="17" dir="s" state="M"/>
    <connection from=":J2_3_w0" to="J2_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J2_3.L" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w1" to=":J2_3_c0" fromLane="0" toLane="0" tl="J2_3" linkIndex="14" dir="s" state="M"/>
    <connection from=":J2_3_w1" to="J2_3_J2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w2" to=":J2_3_c1" fromLane="0" toLane="0" tl="J2_3" linkIndex="15" dir="s" state="M"/>
    <connection from=":J2_3_w2" to="J2_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_3.L" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w3" to=":J2_3_c2" fromLane="0" toLane="0" tl="J2_3" linkIndex="16" dir="s" state="M"/>
    <connection from=":J2_3_w3" to="J2_3_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J2_3" to=":J2_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_w0" to="J2_3_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to=":J2_3_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_w0" to="J2_3_J2_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_4" to=":J2_3_J2_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c0" to=":J2_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c1" to=":J2_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c2" to=":J2_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c3" to=":J2_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w0" to=":J2_4_c3" fromLane="0" toLane="0" tl="J2_4" linkIndex="19" dir="s" state="M"/>
    <connection from=":J2_4_w0" to="J2_4_J1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_5_J2_4.L" to=":J2_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w1" to=":J2_4_c0" fromLane="0" toLane="0" tl="J2_4" linkIndex="16" dir="s" state="M"/>
    <connection from=":J2_4_w1" to="J2_4_J2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J2_4.L" to=":J2_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w2" to=":J2_4_c1" fromLane="0" toLane="0" tl="J2_4" linkIndex="17" dir="s" state="M"/>
    <connection from=":J2_4_w2" to="J2_4_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_4.L" to=":J2_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w3" to=":J2_4_c2" fromLane="0" toLane="0" tl="J2_4" linkIndex="18" dir="s" state="M"/>
    <connection from=":J2_4_w3" to="J2_4_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J2_4.L" to=":J2_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_J1_4_bay_w0" to="J2_4_J1_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J1_4" to=":J2_4_J1_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_w0" to="J2_4_J2_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J2_3" to=":J2_4_J2_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_J2_5_bay_w0" to="J2_4_J2_5.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J2_5" to=":J2_4_J2_5_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_J3_4_bay_w0" to="J2_4_J3_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J3_4" to=":J2_4_J3_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_c0" to=":J2_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_c1" to=":J2_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_c2" to=":J2_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_w0" to=":J2_5_c2" fromLane="0" toLane="0" tl="J2_5" linkIndex="10" dir="s" state="M"/>
    <connection from=":J2_5_w0" to="J2_5_J1_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EL_north_T_J2_5.L" to=":J2_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_w1" to=":J2_5_c0" fromLane="0" toLane="0" tl="J2_5" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_5_w1" to="J2_5_EL_north_T" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J2_5.L" to=":J2_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_w2" to=":J2_5_c1" fromLane="0" toLane="0" tl="J2_5" linkIndex="9" dir="s" state="M"/>
    <connection from=":J2_5_w2" to="J2_5_J2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_5_J2_5" to=":J2_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_5_J2_4_bay_w0" to="J2_5_J2_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_5_J2_4" to=":J2_5_J2_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c1" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c2" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w0" to=":J3_0_c2" fromLane="0" toLane="0" tl="J3_0" linkIndex="11" dir="s" state="M"/>
    <connection from=":J3_0_w0" to="J3_0_EL_south_T" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_0.L" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w1" to=":J3_0_c0" fromLane="0" toLane="0" tl="J3_0" linkIndex="9" dir="s" state="M"/>
    <connection from=":J3_0_w1" to="J3_0_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J3_0" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w2" to=":J3_0_c1" fromLane="0" toLane="0" tl="J3_0" linkIndex="10" dir="s" state="M"/>
    <connection from=":J3_0_w2" to="J3_0_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EL_south_T_J3_0.L" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_w0" to="J3_0_J3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to=":J3_0_J3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_J4_0_bay_w0" to="J3_0_J4_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J4_0" to=":J3_0_J4_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c0" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c2" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c3" to=":J3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w0" to=":J3_1_c3" fromLane="0" toLane="0" tl="J3_1" linkIndex="19" dir="s" state="M"/>
    <connection from=":J3_1_w0" to="J3_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_1.L" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w1" to=":J3_1_c0" fromLane="0" toLane="0" tl="J3_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":J3_1_w1" to="J3_1_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w2" to=":J3_1_c1" fromLane="0" toLane="0" tl="J3_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":J3_1_w2" to="J3_1_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1.L" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w3" to=":J3_1_c2" fromLane="0" toLane="0" tl="J3_1" linkIndex="18" dir="s" state="M"/>
    <connection from=":J3_1_w3" to="J3_1_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to=":J3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_w0" to="J3_1_J3_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to=":J3_1_J3_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_w0" to="J3_1_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to=":J3_1_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c0" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c1" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c3" to=":J3_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w0" to=":J3_2_c3" fromLane="0" toLane="0" tl="J3_2" linkIndex="23" dir="s" state="M"/>
    <connection from=":J3_2_w0" to="J3_2_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_2.L" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w1" to=":J3_2_c0" fromLane="0" toLane="0" tl="J3_2" linkIndex="20" dir="s" state="M"/>
    <connection from=":J3_2_w1" to="J3_2_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J3_2.L" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w2" to=":J3_2_c1" fromLane="0" toLane="0" tl="J3_2" linkIndex="21" dir="s" state="M"/>
    <connection from=":J3_2_w2" to="J3_2_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_2.L" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w3" to=":J3_2_c2" fromLane="0" toLane="0" tl="J3_2" linkIndex="22" dir="s" state="M"/>
    <connection from=":J3_2_w3" to="J3_2_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J3_2.L" to=":J3_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_J2_2_bay_w0" to="J3_2_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to=":J3_2_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_w0" to="J3_2_J3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to=":J3_2_J3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_w0" to="J3_2_J3_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to=":J3_2_J3_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_w0" to="J3_2_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to=":J3_2_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c0" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c1" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c2" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c3" to=":J3_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w0" to=":J3_3_c3" fromLane="0" toLane="0" tl="J3_3" linkIndex="19" dir="s" state="M"/>
    <connection from=":J3_3_w0" to="J3_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J3_3.L" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w1" to=":J3_3_c0" fromLane="0" toLane="0" tl="J3_3" linkIndex="16" dir="s" state="M"/>
    <connection from=":J3_3_w1" to="J3_3_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w2" to=":J3_3_c1" fromLane="0" toLane="0" tl="J3_3" linkIndex="17" dir="s" state="M"/>
    <connection from=":J3_3_w2" to="J3_3_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_3.L" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w3" to=":J3_3_c2" fromLane="0" toLane="0" tl="J3_3" linkIndex="18" dir="s" state="M"/>
    <connection from=":J3_3_w3" to="J3_3_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J3_3" to=":J3_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_w0" to="J3_3_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to=":J3_3_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_J3_4_bay_w0" to="J3_3_J3_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_4" to=":J3_3_J3_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c0" to=":J3_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c1" to=":J3_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c2" to=":J3_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c3" to=":J3_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w0" to=":J3_4_c3" fromLane="0" toLane="0" tl="J3_4" linkIndex="23" dir="s" state="M"/>
    <connection from=":J3_4_w0" to="J3_4_J2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_5_J3_4.L" to=":J3_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w1" to=":J3_4_c0" fromLane="0" toLane="0" tl="J3_4" linkIndex="20" dir="s" state="M"/>
    <connection from=":J3_4_w1" to="J3_4_J3_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J3_4.L" to=":J3_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w2" to=":J3_4_c1" fromLane="0" toLane="0" tl="J3_4" linkIndex="21" dir="s" state="M"/>
    <connection from=":J3_4_w2" to="J3_4_J4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_4.L" to=":J3_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w3" to=":J3_4_c2" fromLane="0" toLane="0" tl="J3_4" linkIndex="22" dir="s" state="M"/>
    <connection from=":J3_4_w3" to="J3_4_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J3_4.L" to=":J3_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_w0" to="J3_4_J2_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J2_4" to=":J3_4_J2_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_J3_3_bay_w0" to="J3_4_J3_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J3_3" to=":J3_4_J3_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_J3_5_bay_w0" to="J3_4_J3_5.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J3_5" to=":J3_4_J3_5_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_J4_4_bay_w0" to="J3_4_J4_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J4_4" to=":J3_4_J4_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_c0" to=":J3_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_c1" to=":J3_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_c2" to=":J3_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_w0" to=":J3_5_c2" fromLane="0" toLane="0" tl="J3_5" linkIndex="11" dir="s" state="M"/>
    <connection from=":J3_5_w0" to="J3_5_EL_north_T" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_5_J3_5.L" to=":J3_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_w1" to=":J3_5_c0" fromLane="0" toLane="0" tl="J3_5" linkIndex="9" dir="s" state="M"/>
    <connection from=":J3_5_w1" to="J3_5_J4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J3_5.L" to=":J3_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_w2" to=":J3_5_c1" fromLane="0" toLane="0" tl="J3_5" linkIndex="10" dir="s" state="M"/>
    <connection from=":J3_5_w2" to="J3_5_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EL_north_T_J3_5" to=":J3_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_5_J3_4_bay_w0" to="J3_5_J3_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_5_J3_4" to=":J3_5_J3_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_c0" to=":J4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_c1" to=":J4_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_c2" to=":J4_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w0" to=":J4_0_c2" fromLane="0" toLane="0" tl="J4_0" linkIndex="10" dir="s" state="M"/>
    <connection from=":J4_0_w0" to="J4_0_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_0.L" to=":J4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w1" to=":J4_0_c0" fromLane="0" toLane="0" tl="J4_0" linkIndex="8" dir="s" state="M"/>
    <connection from=":J4_0_w1" to="J4_0_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_0_J4_0" to=":J4_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w2" to=":J4_0_c1" fromLane="0" toLane="0" tl="J4_0" linkIndex="9" dir="s" state="M"/>
    <connection from=":J4_0_w2" to="J4_0_J5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J4_0.L" to=":J4_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_J4_1_bay_w0" to="J4_0_J4_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J4_1" to=":J4_0_J4_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c0" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c2" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c3" to=":J4_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w0" to=":J4_1_c3" fromLane="0" toLane="0" tl="J4_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":J4_1_w0" to="J4_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_1.L" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w1" to=":J4_1_c0" fromLane="0" toLane="0" tl="J4_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":J4_1_w1" to="J4_1_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J4_1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w2" to=":J4_1_c1" fromLane="0" toLane="0" tl="J4_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":J4_1_w2" to="J4_1_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J4_1.L" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w3" to=":J4_1_c2" fromLane="0" toLane="0" tl="J4_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":J4_1_w3" to="J4_1_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to=":J4_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_J4_0_bay_w0" to="J4_1_J4_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_0" to=":J4_1_J4_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_w0" to="J4_1_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to=":J4_1_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c0" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c1" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c2" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c3" to=":J4_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w0" to=":J4_2_c3" fromLane="0" toLane="0" tl="J4_2" linkIndex="19" dir="s" state="M"/>
    <connection from=":J4_2_w0" to="J4_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_2.L" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w1" to=":J4_2_c0" fromLane="0" toLane="0" tl="J4_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J4_2_w1" to="J4_2_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J4_2.L" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w2" to=":J4_2_c1" fromLane="0" toLane="0" tl="J4_2" linkIndex="17" dir="s" state="M"/>
    <connection from=":J4_2_w2" to="J4_2_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_2.L" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w3" to=":J4_2_c2" fromLane="0" toLane="0" tl="J4_2" linkIndex="18" dir="s" state="M"/>
    <connection from=":J4_2_w3" to="J4_2_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J4_2.L" to=":J4_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_w0" to="J4_2_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to=":J4_2_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J4_1_bay_w0" to="J4_2_J4_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to=":J4_2_J4_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J4_3_bay_w0" to="J4_2_J4_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to=":J4_2_J4_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_w0" to="J4_2_J5_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to=":J4_2_J5_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c0" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c1" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c2" to=":J4_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c3" to=":J4_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w0" to=":J4_3_c3" fromLane="0" toLane="0" tl="J4_3" linkIndex="17" dir="s" state="M"/>
    <connection from=":J4_3_w0" to="J4_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J4_3.L" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w1" to=":J4_3_c0" fromLane="0" toLane="0" tl="J4_3" linkIndex="14" dir="s" state="M"/>
    <connection from=":J4_3_w1" to="J4_3_J4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_3_J4_3" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w2" to=":J4_3_c1" fromLane="0" toLane="0" tl="J4_3" linkIndex="15" dir="s" state="M"/>
    <connection from=":J4_3_w2" to="J4_3_J5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_3.L" to=":J4_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w3" to=":J4_3_c2" fromLane="0" toLane="0" tl="J4_3" linkIndex="16" dir="s" state="M"/>
    <connection from=":J4_3_w3" to="J4_3_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J4_3" to=":J4_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_J4_2_bay_w0" to="J4_3_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_2" to=":J4_3_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_J4_4_bay_w0" to="J4_3_J4_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_4" to=":J4_3_J4_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_c0" to=":J4_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_c1" to=":J4_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_c2" to=":J4_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_c3" to=":J4_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_w0" to=":J4_4_c3" fromLane="0" toLane="0" tl="J4_4" linkIndex="19" dir="s" state="M"/>
    <connection from=":J4_4_w0" to="J4_4_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_5_J4_4.L" to=":J4_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_w1" to=":J4_4_c0" fromLane="0" toLane="0" tl="J4_4" linkIndex="16" dir="s" state="M"/>
    <connection from=":J4_4_w1" to="J4_4_J4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_4_J4_4.L" to=":J4_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_w2" to=":J4_4_c1" fromLane="0" toLane="0" tl="J4_4" linkIndex="17" dir="s" state="M"/>
    <connection from=":J4_4_w2" to="J4_4_J5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_4.L" to=":J4_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_w3" to=":J4_4_c2" fromLane="0" toLane="0" tl="J4_4" linkIndex="18" dir="s" state="M"/>
    <connection from=":J4_4_w3" to="J4_4_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J4_4.L" to=":J4_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_J3_4_bay_w0" to="J4_4_J3_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J3_4" to=":J4_4_J3_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_J4_3_bay_w0" to="J4_4_J4_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J4_3" to=":J4_4_J4_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_J4_5_bay_w0" to="J4_4_J4_5.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J4_5" to=":J4_4_J4_5_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4_J5_4_bay_w0" to="J4_4_J5_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J5_4" to=":J4_4_J5_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_c0" to=":J4_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_c1" to=":J4_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_c2" to=":J4_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_w0" to=":J4_5_c2" fromLane="0" toLane="0" tl="J4_5" linkIndex="10" dir="s" state="M"/>
    <connection from=":J4_5_w0" to="J4_5_J3_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_5_J4_5.L" to=":J4_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_w1" to=":J4_5_c0" fromLane="0" toLane="0" tl="J4_5" linkIndex="8" dir="s" state="M"/>
    <connection from=":J4_5_w1" to="J4_5_J5_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J4_5.L" to=":J4_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_w2" to=":J4_5_c1" fromLane="0" toLane="0" tl="J4_5" linkIndex="9" dir="s" state="M"/>
    <connection from=":J4_5_w2" to="J4_5_J4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_5_J4_5" to=":J4_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_J3_5_bay_w0" to="J4_5_J3_5.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_5_J3_5" to=":J4_5_J3_5_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_5_J4_4_bay_w0" to="J4_5_J4_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_5_J4_4" to=":J4_5_J4_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_c0" to=":J5_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_c1" to=":J5_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_c2" to=":J5_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_w0" to=":J5_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_0_w0" to="J5_0_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J5_0" to=":J5_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_w1" to=":J5_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_0_w1" to="J5_0_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_0_J5_0" to=":J5_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_w2" to=":J5_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_0_w2" to="J5_0_J6_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J5_0" to=":J5_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c0" to=":J5_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c1" to=":J5_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c2" to=":J5_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c3" to=":J5_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w0" to=":J5_1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_1_w0" to="J5_1_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J5_1" to=":J5_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w1" to=":J5_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_1_w1" to="J5_1_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_1_J5_1" to=":J5_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w2" to=":J5_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_1_w2" to="J5_1_J6_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_0_J5_1" to=":J5_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w3" to=":J5_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_1_w3" to="J5_1_J5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J5_1" to=":J5_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c0" to=":J5_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c1" to=":J5_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c2" to=":J5_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c3" to=":J5_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w0" to=":J5_2_c3" fromLane="0" toLane="0" tl="J5_2" linkIndex="17" dir="s" state="M"/>
    <connection from=":J5_2_w0" to="J5_2_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_3_J5_2" to=":J5_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w1" to=":J5_2_c0" fromLane="0" toLane="0" tl="J5_2" linkIndex="14" dir="s" state="M"/>
    <connection from=":J5_2_w1" to="J5_2_J5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_2_J5_2.L" to=":J5_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w2" to=":J5_2_c1" fromLane="0" toLane="0" tl="J5_2" linkIndex="15" dir="s" state="M"/>
    <connection from=":J5_2_w2" to="J5_2_J6_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J5_2" to=":J5_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w3" to=":J5_2_c2" fromLane="0" toLane="0" tl="J5_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J5_2_w3" to="J5_2_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J5_2.L" to=":J5_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_w0" to="J5_2_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to=":J5_2_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_J6_2_bay_w0" to="J5_2_J6_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J6_2" to=":J5_2_J6_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_c0" to=":J5_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_c1" to=":J5_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_c2" to=":J5_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_c3" to=":J5_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_w0" to=":J5_3_c3" fromLane="0" toLane="0" tl="J5_3" linkIndex="15" dir="s" state="M"/>
    <connection from=":J5_3_w0" to="J5_3_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_4_J5_3" to=":J5_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_w1" to=":J5_3_c0" fromLane="0" toLane="0" tl="J5_3" linkIndex="12" dir="s" state="M"/>
    <connection from=":J5_3_w1" to="J5_3_J5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_3_J5_3" to=":J5_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_w2" to=":J5_3_c1" fromLane="0" toLane="0" tl="J5_3" linkIndex="13" dir="s" state="M"/>
    <connection from=":J5_3_w2" to="J5_3_J6_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J5_3" to=":J5_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_w3" to=":J5_3_c2" fromLane="0" toLane="0" tl="J5_3" linkIndex="14" dir="s" state="M"/>
    <connection from=":J5_3_w3" to="J5_3_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J5_3" to=":J5_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_c0" to=":J5_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_c1" to=":J5_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_c2" to=":J5_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_c3" to=":J5_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_w0" to=":J5_4_c3" fromLane="0" toLane="0" tl="J5_4" linkIndex="17" dir="s" state="M"/>
    <connection from=":J5_4_w0" to="J5_4_J4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_5_J5_4" to=":J5_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_w1" to=":J5_4_c0" fromLane="0" toLane="0" tl="J5_4" linkIndex="14" dir="s" state="M"/>
    <connection from=":J5_4_w1" to="J5_4_J5_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_4_J5_4.L" to=":J5_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_w2" to=":J5_4_c1" fromLane="0" toLane="0" tl="J5_4" linkIndex="15" dir="s" state="M"/>
    <connection from=":J5_4_w2" to="J5_4_J6_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_3_J5_4" to=":J5_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_w3" to=":J5_4_c2" fromLane="0" toLane="0" tl="J5_4" linkIndex="16" dir="s" state="M"/>
    <connection from=":J5_4_w3" to="J5_4_J5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_4_J5_4.L" to=":J5_4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_J4_4_bay_w0" to="J5_4_J4_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_4_J4_4" to=":J5_4_J4_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4_J6_4_bay_w0" to="J5_4_J6_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_4_J6_4" to=":J5_4_J6_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_c0" to=":J5_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_c1" to=":J5_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_c2" to=":J5_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_w0" to=":J5_5_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_5_w0" to="J5_5_J4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_5_J5_5" to=":J5_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_w1" to=":J5_5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_5_w1" to="J5_5_J6_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_4_J5_5" to=":J5_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_w2" to=":J5_5_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_5_w2" to="J5_5_J5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_5_J5_5" to=":J5_5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_5_J4_5_bay_w0" to="J5_5_J4_5.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_5_J4_5" to=":J5_5_J4_5_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_0_c0" to=":J6_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_0_w0" to="J6_0_J5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_1_J6_0" to=":J6_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_0_w1" to=":J6_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_0_w1" to="J6_0_J6_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_0_J6_0" to=":J6_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_c0" to=":J6_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_c1" to=":J6_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_c2" to=":J6_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_w0" to=":J6_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_1_w0" to="J6_1_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_2_J6_1" to=":J6_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_w1" to=":J6_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_1_w1" to="J6_1_J6_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_0_J6_1" to=":J6_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_w2" to=":J6_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_1_w2" to="J6_1_J6_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J6_1" to=":J6_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_1_J6_2_bay_w0" to="J6_1_J6_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_1_J6_2" to=":J6_1_J6_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_c0" to=":J6_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_c1" to=":J6_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_c2" to=":J6_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_w0" to=":J6_2_c2" fromLane="0" toLane="0" tl="J6_2" linkIndex="10" dir="s" state="M"/>
    <connection from=":J6_2_w0" to="J6_2_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_3_J6_2" to=":J6_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_w1" to=":J6_2_c0" fromLane="0" toLane="0" tl="J6_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J6_2_w1" to="J6_2_J6_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_1_J6_2.L" to=":J6_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_w2" to=":J6_2_c1" fromLane="0" toLane="0" tl="J6_2" linkIndex="9" dir="s" state="M"/>
    <connection from=":J6_2_w2" to="J6_2_J6_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J6_2.L" to=":J6_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2_J5_2_bay_w0" to="J6_2_J5_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_2_J5_2" to=":J6_2_J5_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_c0" to=":J6_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_c1" to=":J6_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_c2" to=":J6_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_w0" to=":J6_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_3_w0" to="J6_3_J5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_4_J6_3" to=":J6_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_w1" to=":J6_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_3_w1" to="J6_3_J6_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_2_J6_3" to=":J6_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_w2" to=":J6_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_3_w2" to="J6_3_J6_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_3_J6_3" to=":J6_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_3_J6_4_bay_w0" to="J6_3_J6_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_3_J6_4" to=":J6_3_J6_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_c0" to=":J6_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_c1" to=":J6_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_c2" to=":J6_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_w0" to=":J6_4_c2" fromLane="0" toLane="0" tl="J6_4" linkIndex="10" dir="s" state="M"/>
    <connection from=":J6_4_w0" to="J6_4_J5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_5_J6_4" to=":J6_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_w1" to=":J6_4_c0" fromLane="0" toLane="0" tl="J6_4" linkIndex="8" dir="s" state="M"/>
    <connection from=":J6_4_w1" to="J6_4_J6_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_3_J6_4.L" to=":J6_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_w2" to=":J6_4_c1" fromLane="0" toLane="0" tl="J6_4" linkIndex="9" dir="s" state="M"/>
    <connection from=":J6_4_w2" to="J6_4_J6_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_4_J6_4.L" to=":J6_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4_J5_4_bay_w0" to="J6_4_J5_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_4_J5_4" to=":J6_4_J5_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_5_c0" to=":J6_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_5_w0" to="J6_5_J5_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J6_4_J6_5" to=":J6_5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_5_w1" to=":J6_5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J6_5_w1" to="J6_5_J6_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_5_J6_5" to=":J6_5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
