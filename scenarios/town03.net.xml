<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:41:26.286231+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town03.nod.xml"/>
        <edge-files value="town03.edg.xml"/>
        <connection-files value="town03.con.xml"/>
        <type-files value="town03.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town03.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,480.00,480.00" origBoundary="0.00,0.00,480.00,480.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.20"/>
    <type id="roundabout" priority="6" numLanes="2" speed="8.33" width="3.20"/>
    <type id="side" priority="2" numLanes="1" speed="8.33" width="3.20"/>

    <edge id=":J0_1_0" function="internal">
        <lane id=":J0_1_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="-4.80,99.70 -3.97,79.24"/>
        <lane id=":J0_1_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="-1.60,99.70 -0.78,79.49"/>
    </edge>
    <edge id=":J0_1_2" function="internal">
        <lane id=":J0_1_2_0" index="0" disallow="pedestrian" speed="9.77" length="4.67" width="3.20" shape="-1.60,99.70 -0.70,95.11"/>
    </edge>
    <edge id=":J0_1_8" function="internal">
        <lane id=":J0_1_8_0" index="0" disallow="pedestrian" speed="9.77" length="16.99" width="3.20" shape="-0.70,95.11 -0.64,94.76 2.26,91.22 7.08,89.11 13.84,88.40"/>
    </edge>
    <edge id=":J0_1_3" function="internal">
        <lane id=":J0_1_3_0" index="0" disallow="pedestrian" speed="7.91" length="13.83" width="3.20" shape="13.84,91.60 9.88,92.11 7.06,93.62 5.36,96.16 4.80,99.70"/>
    </edge>
    <edge id=":J0_1_4" function="internal">
        <lane id=":J0_1_4_0" index="0" disallow="pedestrian" speed="9.56" length="21.93" width="3.20" shape="13.84,91.60 7.09,90.84 2.40,88.57 -0.22,84.79 -0.78,79.49"/>
    </edge>
    <edge id=":J0_1_5" function="internal">
        <lane id=":J0_1_5_0" index="0" disallow="pedestrian" speed="7.65" length="9.61" width="3.20" shape="5.60,79.99 5.87,83.67 7.33,86.30 9.84,87.79"/>
    </edge>
    <edge id=":J0_1_6" function="internal">
        <lane id=":J0_1_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="5.60,79.99 4.80,99.70"/>
        <lane id=":J0_1_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="2.41,79.74 1.60,99.70"/>
    </edge>
    <edge id=":J0_1_9" function="internal">
        <lane id=":J0_1_9_0" index="0" disallow="pedestrian" speed="7.65" length="4.06" width="3.20" shape="9.84,87.79 9.99,87.87 13.84,88.40"/>
    </edge>
    <edge id=":J0_1_c0" function="crossing" crossingEdges="J0_1_J0_2 J0_2_J0_1">
        <lane id=":J0_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,97.70 -6.40,97.70" outlineShape="6.50,99.70 -6.50,99.70 -6.40,95.70 7.54,95.70 7.23,96.09 6.61,97.71"/>
    </edge>
    <edge id=":J0_1_c1" function="crossing" crossingEdges="J0_1_J1_1 J1_1_J0_1">
        <lane id=":J0_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.84,86.80 11.84,93.20" outlineShape="13.84,86.70 13.84,93.30 11.56,93.38 9.84,93.88 9.84,86.00 11.66,86.61"/>
    </edge>
    <edge id=":J0_1_c2" function="crossing" crossingEdges="J0_1_J1_0 J1_0_J0_1">
        <lane id=":J0_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-5.72,81.11 7.04,82.11" outlineShape="-5.56,79.11 7.20,80.12 7.30,80.13 7.20,80.12 7.24,82.16 7.70,83.83 7.95,84.19 -5.88,83.10"/>
    </edge>
    <edge id=":J0_1_w0" function="walkingarea">
        <lane id=":J0_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="-5.88,83.10 -5.56,79.11 -8.05,78.91 -8.90,99.70 -6.40,99.70 -6.40,95.70"/>
    </edge>
    <edge id=":J0_1_w1" function="walkingarea">
        <lane id=":J0_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="6.40,99.70 8.90,99.70 13.84,95.20 13.84,93.20 11.56,93.38 9.71,93.92 8.26,94.82 7.23,96.09 6.61,97.71"/>
    </edge>
    <edge id=":J0_1_w2" function="walkingarea">
        <lane id=":J0_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="13.84,86.80 13.84,84.80 9.69,80.31 7.20,80.12 7.24,82.16 7.70,83.83 8.60,85.13 9.92,86.06 11.66,86.61"/>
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
        <lane id=":J0_2_J1_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="38.00,235.20 42.21,234.70 45.00,233.60 47.79,232.50 52.00,232.00"/>
        <lane id=":J0_2_J1_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="38.00,238.40 42.21,237.90 45.00,236.80 47.79,235.70 52.00,235.20"/>
        <lane id=":J0_2_J1_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="38.00,238.40 52.00,238.40"/>
    </edge>
    <edge id=":J0_2_J1_2_bay_w0" function="walkingarea">
        <lane id=":J0_2_J1_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="52.00,230.40 52.00,227.90 38.00,231.10 38.00,233.60 41.03,233.36 43.23,232.77 45.00,232.00 46.77,231.23 48.97,230.64"/>
    </edge>
    <edge id=":J0_3_0" function="internal">
        <lane id=":J0_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="-3.97,400.76 -4.80,380.30"/>
        <lane id=":J0_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="-0.78,400.51 -1.60,380.30"/>
    </edge>
    <edge id=":J0_3_2" function="internal">
        <lane id=":J0_3_2_0" index="0" disallow="pedestrian" speed="9.56" length="4.89" width="3.20" shape="-0.78,400.51 -0.27,395.65"/>
    </edge>
    <edge id=":J0_3_8" function="internal">
        <lane id=":J0_3_8_0" index="0" disallow="pedestrian" speed="9.56" length="17.04" width="3.20" shape="-0.27,395.65 -0.22,395.21 2.40,391.43 7.09,389.16 13.84,388.40"/>
    </edge>
    <edge id=":J0_3_3" function="internal">
        <lane id=":J0_3_3_0" index="0" disallow="pedestrian" speed="7.65" length="13.67" width="3.20" shape="13.84,391.60 9.99,392.13 7.33,393.70 5.87,396.33 5.60,400.01"/>
    </edge>
    <edge id=":J0_3_4" function="internal">
        <lane id=":J0_3_4_0" index="0" disallow="pedestrian" speed="9.77" length="21.66" width="3.20" shape="13.84,391.60 7.08,390.89 2.26,388.78 -0.64,385.24 -1.60,380.30"/>
    </edge>
    <edge id=":J0_3_5" function="internal">
        <lane id=":J0_3_5_0" index="0" disallow="pedestrian" speed="7.91" length="9.84" width="3.20" shape="4.80,380.30 5.36,383.84 7.06,386.38 9.88,387.89"/>
    </edge>
    <edge id=":J0_3_6" function="internal">
        <lane id=":J0_3_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="4.80,380.30 5.60,400.01"/>
        <lane id=":J0_3_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="1.60,380.30 2.41,400.26"/>
    </edge>
    <edge id=":J0_3_9" function="internal">
        <lane id=":J0_3_9_0" index="0" disallow="pedestrian" speed="7.91" length="3.99" width="3.20" shape="9.88,387.89 13.84,388.40"/>
    </edge>
    <edge id=":J0_3_c0" function="crossing" crossingEdges="J0_3_J1_4 J1_4_J0_3">
        <lane id=":J0_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="7.04,397.89 -5.72,398.89" outlineShape="7.20,399.88 -5.56,400.89 -5.88,396.90 7.95,395.81 7.70,396.17 7.24,397.84"/>
    </edge>
    <edge id=":J0_3_c1" function="crossing" crossingEdges="J0_3_J1_3 J1_3_J0_3">
        <lane id=":J0_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.84,386.80 11.84,393.20" outlineShape="13.84,386.80 13.84,393.20 11.66,393.39 9.92,393.94 9.84,386.12 11.56,386.62"/>
    </edge>
    <edge id=":J0_3_c2" function="crossing" crossingEdges="J0_3_J0_2 J0_2_J0_3">
        <lane id=":J0_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,382.30 6.40,382.30" outlineShape="-6.50,380.30 6.50,380.30 6.61,382.29 7.23,383.91 7.54,384.30 -6.40,384.30"/>
    </edge>
    <edge id=":J0_3_w0" function="walkingarea">
        <lane id=":J0_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="-6.40,384.30 -6.40,380.30 -8.90,380.30 -8.05,401.09 -5.56,400.89 -5.88,396.90"/>
    </edge>
    <edge id=":J0_3_w1" function="walkingarea">
        <lane id=":J0_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="7.20,399.88 9.69,399.69 13.84,395.20 13.84,393.20 11.66,393.39 9.92,393.94 8.60,394.87 7.70,396.17 7.24,397.84"/>
    </edge>
    <edge id=":J0_3_w2" function="walkingarea">
        <lane id=":J0_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="13.84,386.80 13.84,384.80 8.90,380.30 6.40,380.30 6.61,382.29 7.23,383.91 8.26,385.17 9.71,386.08 11.56,386.62"/>
    </edge>
    <edge id=":J0_3_J0_2_bay_0" function="internal">
        <lane id=":J0_3_J0_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-4.80,292.00 -5.30,287.79 -6.40,285.00 -7.50,282.21 -8.00,278.00"/>
        <lane id=":J0_3_J0_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,292.00 -2.10,287.79 -3.20,285.00 -4.30,282.21 -4.80,278.00"/>
        <lane id=":J0_3_J0_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,292.00 -1.60,278.00"/>
    </edge>
    <edge id=":J0_3_J0_2_bay_w0" function="walkingarea">
        <lane id=":J0_3_J0_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="-9.60,278.00 -12.10,278.00 -8.90,292.00 -6.40,292.00 -6.64,288.97 -7.23,286.77 -8.00,285.00 -8.77,283.23 -9.36,281.03"/>
    </edge>
    <edge id=":J1_0_0" function="internal">
        <lane id=":J1_0_0_0" index="0" disallow="pedestrian" speed="7.65" length="13.67" width="3.20" shape="88.40,13.84 87.87,9.99 86.30,7.33 83.67,5.87 79.99,5.60"/>
    </edge>
    <edge id=":J1_0_1" function="internal">
        <lane id=":J1_0_1_0" index="0" disallow="pedestrian" speed="9.77" length="21.66" width="3.20" shape="88.40,13.84 89.11,7.08 91.23,2.26 94.76,-0.64 99.70,-1.60"/>
    </edge>
    <edge id=":J1_0_2" function="internal">
        <lane id=":J1_0_2_0" index="0" disallow="pedestrian" speed="7.91" length="9.84" width="3.20" shape="99.70,4.80 96.16,5.36 93.62,7.06 92.11,9.88"/>
    </edge>
    <edge id=":J1_0_3" function="internal">
        <lane id=":J1_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="99.70,4.80 79.99,5.60"/>
        <lane id=":J1_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="99.70,1.60 79.74,2.41"/>
    </edge>
    <edge id=":J1_0_8" function="internal">
        <lane id=":J1_0_8_0" index="0" disallow="pedestrian" speed="7.91" length="3.99" width="3.20" shape="92.11,9.88 91.60,13.84"/>
    </edge>
    <edge id=":J1_0_5" function="internal">
        <lane id=":J1_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="79.24,-3.97 99.70,-4.80"/>
        <lane id=":J1_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="79.49,-0.78 99.70,-1.60"/>
    </edge>
    <edge id=":J1_0_7" function="internal">
        <lane id=":J1_0_7_0" index="0" disallow="pedestrian" speed="9.56" length="4.89" width="3.20" shape="79.49,-0.78 84.35,-0.27"/>
    </edge>
    <edge id=":J1_0_9" function="internal">
        <lane id=":J1_0_9_0" index="0" disallow="pedestrian" speed="9.56" length="17.04" width="3.20" shape="84.35,-0.27 84.79,-0.22 88.57,2.40 90.84,7.09 91.60,13.84"/>
    </edge>
    <edge id=":J1_0_c0" function="crossing" crossingEdges="J1_0_J1_1 J1_1_J1_0">
        <lane id=":J1_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,11.84 86.80,11.84" outlineShape="93.30,13.84 86.70,13.84 86.61,11.66 86.06,9.92 93.88,9.84 93.38,11.56"/>
    </edge>
    <edge id=":J1_0_c1" function="crossing" crossingEdges="J1_0_J2_0 J2_0_J1_0">
        <lane id=":J1_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="97.70,-6.40 97.70,6.40" outlineShape="99.70,-6.50 99.70,6.50 97.71,6.61 96.09,7.23 95.70,7.54 95.70,-6.40"/>
    </edge>
    <edge id=":J1_0_c2" function="crossing" crossingEdges="J1_0_J0_1 J0_1_J1_0">
        <lane id=":J1_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="82.11,7.04 81.11,-5.72" outlineShape="80.12,7.20 79.44,-1.34 79.11,-5.56 83.10,-5.88 84.19,7.95 83.83,7.70 82.16,7.24"/>
    </edge>
    <edge id=":J1_0_w0" function="walkingarea">
        <lane id=":J1_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="80.12,7.20 80.31,9.69 84.80,13.84 86.80,13.84 86.61,11.66 86.06,9.92 85.13,8.60 83.83,7.70 82.16,7.24"/>
    </edge>
    <edge id=":J1_0_w1" function="walkingarea">
        <lane id=":J1_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="93.20,13.84 95.20,13.84 99.70,8.90 99.70,6.40 97.71,6.61 96.09,7.23 94.83,8.26 93.92,9.71 93.38,11.56"/>
    </edge>
    <edge id=":J1_0_w2" function="walkingarea">
        <lane id=":J1_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="95.70,-6.40 99.70,-6.40 99.70,-8.90 78.91,-8.05 79.11,-5.56 83.10,-5.88"/>
    </edge>
    <edge id=":J1_0_J2_0_bay_0" function="internal">
        <lane id=":J1_0_J2_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="188.00,-4.80 192.21,-5.30 195.00,-6.40 197.79,-7.50 202.00,-8.00"/>
        <lane id=":J1_0_J2_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="188.00,-1.60 192.21,-2.10 195.00,-3.20 197.79,-4.30 202.00,-4.80"/>
        <lane id=":J1_0_J2_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="188.00,-1.60 202.00,-1.60"/>
    </edge>
    <edge id=":J1_0_J2_0_bay_w0" function="walkingarea">
        <lane id=":J1_0_J2_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="202.00,-9.60 202.00,-12.10 188.00,-8.90 188.00,-6.40 191.03,-6.64 193.23,-7.23 195.00,-8.00 196.77,-8.77 198.97,-9.36"/>
    </edge>
    <edge id=":J1_1_0" function="internal">
        <lane id=":J1_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="88.40,100.20 87.86,96.44 86.25,93.75 83.56,92.14 79.80,91.60"/>
    </edge>
    <edge id=":J1_1_1" function="internal">
        <lane id=":J1_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="88.40,100.20 88.40,79.80"/>
    </edge>
    <edge id=":J1_1_2" function="internal">
        <lane id=":J1_1_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="88.40,100.20 89.14,95.04 91.35,91.35 95.04,89.14 100.20,88.40"/>
    </edge>
    <edge id=":J1_1_3" function="internal">
        <lane id=":J1_1_3_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="100.20,91.60 96.44,92.14 93.75,93.75 92.14,96.44 91.60,100.20"/>
    </edge>
    <edge id=":J1_1_4" function="internal">
        <lane id=":J1_1_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="100.20,91.60 79.80,91.60"/>
    </edge>
    <edge id=":J1_1_5" function="internal">
        <lane id=":J1_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="100.20,91.60 95.04,90.86 91.35,88.65 89.14,84.96 88.40,79.80"/>
    </edge>
    <edge id=":J1_1_6" function="internal">
        <lane id=":J1_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="91.60,79.80 92.14,83.56 93.75,86.25 96.44,87.86 100.20,88.40"/>
    </edge>
    <edge id=":J1_1_7" function="internal">
        <lane id=":J1_1_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="91.60,79.80 91.60,100.20"/>
    </edge>
    <edge id=":J1_1_8" function="internal">
        <lane id=":J1_1_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="91.60,79.80 90.86,84.96 88.65,88.65 84.96,90.86 79.80,91.60"/>
    </edge>
    <edge id=":J1_1_9" function="internal">
        <lane id=":J1_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="79.80,88.40 83.56,87.86 86.25,86.25 87.86,83.56 88.40,79.80"/>
    </edge>
    <edge id=":J1_1_10" function="internal">
        <lane id=":J1_1_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="79.80,88.40 100.20,88.40"/>
    </edge>
    <edge id=":J1_1_11" function="internal">
        <lane id=":J1_1_11_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="79.80,88.40 84.96,89.14 88.65,91.35 90.86,95.04 91.60,100.20"/>
    </edge>
    <edge id=":J1_1_c0" function="crossing" crossingEdges="J1_1_J1_2 J1_2_J1_1">
        <lane id=":J1_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,98.20 86.80,98.20" outlineShape="93.30,100.20 86.70,100.20 86.61,98.06 86.02,96.31 85.94,96.20 94.06,96.20 93.98,96.31 93.39,98.06"/>
    </edge>
    <edge id=":J1_1_c1" function="crossing" crossingEdges="J1_1_J2_1 J2_1_J1_1">
        <lane id=":J1_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="98.20,86.80 98.20,93.20" outlineShape="100.20,86.70 100.20,93.30 98.06,93.39 96.31,93.98 96.20,94.06 96.20,85.94 96.31,86.02 98.06,86.61"/>
    </edge>
    <edge id=":J1_1_c2" function="crossing" crossingEdges="J1_1_J1_0 J1_0_J1_1">
        <lane id=":J1_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,81.80 93.20,81.80" outlineShape="86.70,79.80 93.30,79.80 93.39,81.94 93.98,83.69 94.06,83.80 85.94,83.80 86.02,83.69 86.61,81.94"/>
    </edge>
    <edge id=":J1_1_c3" function="crossing" crossingEdges="J1_1_J0_1 J0_1_J1_1">
        <lane id=":J1_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="81.80,93.20 81.80,86.80" outlineShape="79.80,93.30 79.80,86.70 81.94,86.61 83.69,86.02 83.80,85.94 83.80,94.06 83.69,93.98 81.94,93.39"/>
    </edge>
    <edge id=":J1_1_w0" function="walkingarea">
        <lane id=":J1_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="79.80,93.20 79.80,95.20 84.80,100.20 86.80,100.20 86.61,98.06 86.02,96.31 85.05,94.95 83.69,93.98 81.94,93.39"/>
    </edge>
    <edge id=":J1_1_w1" function="walkingarea">
        <lane id=":J1_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="93.20,100.20 95.20,100.20 100.20,95.20 100.20,93.20 98.06,93.39 96.31,93.98 94.95,94.95 93.98,96.31 93.39,98.06"/>
    </edge>
    <edge id=":J1_1_w2" function="walkingarea">
        <lane id=":J1_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="100.20,86.80 100.20,84.80 95.20,79.80 93.20,79.80 93.39,81.94 93.98,83.69 94.95,85.05 96.31,86.02 98.06,86.61"/>
    </edge>
    <edge id=":J1_1_w3" function="walkingarea">
        <lane id=":J1_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="86.80,79.80 84.80,79.80 79.80,84.80 79.80,86.80 81.94,86.61 83.69,86.02 85.05,85.05 86.02,83.69 86.61,81.94"/>
    </edge>
    <edge id=":J1_2_0" function="internal">
        <lane id=":J1_2_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="88.40,256.60 87.89,251.44 86.38,247.75 84.30,245.94"/>
    </edge>
    <edge id=":J1_2_1" function="internal">
        <lane id=":J1_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="88.40,256.60 88.40,223.40"/>
    </edge>
    <edge id=":J1_2_2" function="internal">
        <lane id=":J1_2_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="88.40,256.60 89.11,248.64"/>
    </edge>
    <edge id=":J1_2_14" function="internal">
        <lane id=":J1_2_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="84.30,245.94 83.84,245.54 80.30,244.80"/>
    </edge>
    <edge id=":J1_2_15" function="internal">
        <lane id=":J1_2_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="89.11,248.64 91.23,242.95 94.76,239.54 99.70,238.40"/>
    </edge>
    <edge id=":J1_2_3" function="internal">
        <lane id=":J1_2_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="99.70,248.00 96.16,248.54 93.62,250.15 92.24,252.60"/>
    </edge>
    <edge id=":J1_2_4" function="internal">
        <lane id=":J1_2_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="99.70,248.00 93.90,247.50 90.00,246.40 86.10,245.30 80.30,244.80"/>
        <lane id=":J1_2_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="99.70,244.80 93.90,244.30 90.00,243.20 86.10,242.10 80.30,241.60"/>
    </edge>
    <edge id=":J1_2_6" function="internal">
        <lane id=":J1_2_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="99.70,241.60 94.96,240.51"/>
    </edge>
    <edge id=":J1_2_16" function="internal">
        <lane id=":J1_2_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="92.24,252.60 92.11,252.84 91.60,256.60"/>
    </edge>
    <edge id=":J1_2_17" function="internal">
        <lane id=":J1_2_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="94.96,240.51 94.76,240.46 91.22,237.05 89.11,231.36 88.40,223.40"/>
    </edge>
    <edge id=":J1_2_7" function="internal">
        <lane id=":J1_2_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="91.60,223.40 92.11,228.56 93.62,232.25 95.70,234.06"/>
    </edge>
    <edge id=":J1_2_8" function="internal">
        <lane id=":J1_2_8_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="91.60,223.40 91.60,256.60"/>
    </edge>
    <edge id=":J1_2_9" function="internal">
        <lane id=":J1_2_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="91.60,223.40 90.89,231.36"/>
    </edge>
    <edge id=":J1_2_18" function="internal">
        <lane id=":J1_2_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="95.70,234.06 96.16,234.46 99.70,235.20"/>
    </edge>
    <edge id=":J1_2_19" function="internal">
        <lane id=":J1_2_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="90.89,231.36 88.77,237.05 85.24,240.46 80.30,241.60"/>
    </edge>
    <edge id=":J1_2_10" function="internal">
        <lane id=":J1_2_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="80.30,232.00 83.84,231.46 86.38,229.85 87.76,227.40"/>
    </edge>
    <edge id=":J1_2_11" function="internal">
        <lane id=":J1_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="80.30,232.00 86.10,232.50 90.00,233.60 93.90,234.70 99.70,235.20"/>
        <lane id=":J1_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="80.30,235.20 86.10,235.70 90.00,236.80 93.90,237.90 99.70,238.40"/>
    </edge>
    <edge id=":J1_2_13" function="internal">
        <lane id=":J1_2_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="80.30,238.40 85.04,239.49"/>
    </edge>
    <edge id=":J1_2_20" function="internal">
        <lane id=":J1_2_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="87.76,227.40 87.89,227.16 88.40,223.40"/>
    </edge>
    <edge id=":J1_2_21" function="internal">
        <lane id=":J1_2_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="85.04,239.49 85.24,239.54 88.78,242.95 90.89,248.64 91.60,256.60"/>
    </edge>
    <edge id=":J1_2_c0" function="crossing" crossingEdges="J1_2_J1_3 J1_3_J1_2">
        <lane id=":J1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,254.60 86.80,254.60" outlineShape="93.30,256.60 86.70,256.60 86.62,253.48 86.43,252.60 94.00,252.60 93.92,252.71 93.38,254.46"/>
    </edge>
    <edge id=":J1_2_c1" function="crossing" crossingEdges="J1_2_RB_W RB_W_J1_2.L">
        <lane id=":J1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="97.70,233.60 97.70,249.60" outlineShape="99.70,233.50 99.70,249.70 97.71,249.79 96.09,250.38 95.70,250.68 95.70,232.03 96.09,232.47 97.71,233.32"/>
    </edge>
    <edge id=":J1_2_c2" function="crossing" crossingEdges="J1_2_J1_1 J1_1_J1_2">
        <lane id=":J1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,225.40 93.20,225.40" outlineShape="86.70,223.40 93.30,223.40 93.38,226.52 93.57,227.40 86.00,227.40 86.08,227.29 86.62,225.54"/>
    </edge>
    <edge id=":J1_2_c3" function="crossing" crossingEdges="J1_2_J0_2 J0_2_J1_2.L">
        <lane id=":J1_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="82.30,246.40 82.30,230.40" outlineShape="80.30,246.50 80.30,230.30 82.29,230.21 83.91,229.62 84.30,229.32 84.30,247.97 83.91,247.53 82.29,246.68"/>
    </edge>
    <edge id=":J1_2_w0" function="walkingarea">
        <lane id=":J1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="80.30,246.40 80.30,248.90 84.80,256.60 86.80,256.60 86.62,253.48 86.08,250.93 85.18,248.95 83.91,247.53 82.29,246.68"/>
    </edge>
    <edge id=":J1_2_w1" function="walkingarea">
        <lane id=":J1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="93.20,256.60 95.20,256.60 99.70,252.10 99.70,249.60 97.71,249.79 96.09,250.38 94.82,251.35 93.92,252.71 93.38,254.46"/>
    </edge>
    <edge id=":J1_2_w2" function="walkingarea">
        <lane id=":J1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="99.70,233.60 99.70,231.10 95.20,223.40 93.20,223.40 93.38,226.52 93.92,229.07 94.82,231.05 96.09,232.47 97.71,233.32"/>
    </edge>
    <edge id=":J1_2_w3" function="walkingarea">
        <lane id=":J1_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="86.80,223.40 84.80,223.40 80.30,227.90 80.30,230.40 82.29,230.21 83.91,229.62 85.18,228.65 86.08,227.29 86.62,225.54"/>
    </edge>
    <edge id=":J1_2_J0_2_bay_0" function="internal">
        <lane id=":J1_2_J0_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="52.00,244.80 47.79,245.30 45.00,246.40 42.21,247.50 38.00,248.00"/>
        <lane id=":J1_2_J0_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="52.00,241.60 47.79,242.10 45.00,243.20 42.21,244.30 38.00,244.80"/>
        <lane id=":J1_2_J0_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="52.00,241.60 38.00,241.60"/>
    </edge>
    <edge id=":J1_2_J0_2_bay_w0" function="walkingarea">
        <lane id=":J1_2_J0_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="38.00,249.60 38.00,252.10 52.00,248.90 52.00,246.40 48.97,246.64 46.77,247.23 45.00,248.00 43.23,248.77 41.03,249.36"/>
    </edge>
    <edge id=":J1_3_0" function="internal">
        <lane id=":J1_3_0_0" index="0" disallow="pedestrian" speed="8.33" length="18.04" width="3.20" shape="88.40,405.15 87.86,399.22 86.25,394.99 83.56,392.45 79.80,391.60"/>
    </edge>
    <edge id=":J1_3_1" function="internal">
        <lane id=":J1_3_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.35" width="3.20" shape="88.40,405.15 88.40,379.80"/>
    </edge>
    <edge id=":J1_3_2" function="internal">
        <lane id=":J1_3_2_0" index="0" disallow="pedestrian" speed="8.33" length="24.04" width="3.20" shape="88.40,405.15 89.33,397.82 92.11,394.11 96.74,394.02 103.23,397.55"/>
    </edge>
    <edge id=":J1_3_3" function="internal">
        <lane id=":J1_3_3_0" index="0" disallow="pedestrian" speed="7.03" length="15.82" width="3.20" shape="101.36,400.15 97.09,397.83 94.04,397.89 92.21,400.33 91.60,405.15"/>
    </edge>
    <edge id=":J1_3_4" function="internal">
        <lane id=":J1_3_4_0" index="0" disallow="pedestrian" speed="8.33" length="23.73" width="3.20" shape="101.36,400.15 95.97,396.35 91.29,393.68 86.25,392.11 79.80,391.60"/>
    </edge>
    <edge id=":J1_3_5" function="internal">
        <lane id=":J1_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.03" width="3.20" shape="101.36,400.15 95.69,395.38 91.64,390.40 89.21,385.20 88.40,379.80"/>
    </edge>
    <edge id=":J1_3_6" function="internal">
        <lane id=":J1_3_6_0" index="0" disallow="pedestrian" speed="8.33" length="22.00" width="3.20" shape="91.60,379.80 92.33,384.43 94.51,388.93 98.14,393.30 103.23,397.55"/>
    </edge>
    <edge id=":J1_3_7" function="internal">
        <lane id=":J1_3_7_0" index="0" disallow="pedestrian" speed="8.33" length="25.35" width="3.20" shape="91.60,379.80 91.60,405.15"/>
    </edge>
    <edge id=":J1_3_8" function="internal">
        <lane id=":J1_3_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="91.60,379.80 90.86,384.96 88.65,388.65 84.96,390.86 79.80,391.60"/>
    </edge>
    <edge id=":J1_3_9" function="internal">
        <lane id=":J1_3_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="79.80,388.40 83.56,387.86 86.25,386.25 87.86,383.56 88.40,379.80"/>
    </edge>
    <edge id=":J1_3_10" function="internal">
        <lane id=":J1_3_10_0" index="0" disallow="pedestrian" speed="8.33" length="25.66" width="3.20" shape="79.80,388.40 86.54,389.01 92.22,390.79 97.55,393.66 103.23,397.55"/>
    </edge>
    <edge id=":J1_3_11" function="internal">
        <lane id=":J1_3_11_0" index="0" disallow="pedestrian" speed="8.33" length="23.16" width="3.20" shape="79.80,388.40 84.96,389.45 88.65,392.59 90.86,397.82 91.60,405.15"/>
    </edge>
    <edge id=":J1_3_c0" function="crossing" crossingEdges="J1_3_J1_4 J1_4_J1_3">
        <lane id=":J1_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,403.15 86.80,403.15" outlineShape="93.30,405.15 86.70,405.15 86.61,401.50 86.54,401.15 93.88,401.15 93.40,402.58"/>
    </edge>
    <edge id=":J1_3_c1" function="crossing" crossingEdges="J1_3_J2_3 J2_3_J1_3">
        <lane id=":J1_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.45" width="4.00" shape="102.54,395.09 98.77,400.32" outlineShape="104.17,396.26 100.40,401.49 100.34,401.57 100.43,401.45 98.22,400.11 96.78,399.66 101.02,393.77 104.17,396.26 104.29,396.32 105.22,394.56 95.20,379.80 93.20,379.80 93.50,382.64 94.42,385.43 95.94,388.19 98.07,390.92 100.81,393.61 101.02,393.77"/>
    </edge>
    <edge id=":J1_3_c2" function="crossing" crossingEdges="J1_3_J1_2 J1_2_J1_3">
        <lane id=":J1_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,381.80 93.20,381.80" outlineShape="86.70,379.80 93.30,379.80 93.50,382.64 93.88,383.80 85.94,383.80 86.02,383.69 86.61,381.94"/>
    </edge>
    <edge id=":J1_3_c3" function="crossing" crossingEdges="J1_3_J0_3 J0_3_J1_3">
        <lane id=":J1_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="81.80,393.20 81.80,386.80" outlineShape="79.80,393.20 79.80,386.80 81.94,386.61 83.69,386.02 83.80,385.94 83.80,394.66 83.69,394.53 81.94,393.53"/>
    </edge>
    <edge id=":J1_3_w0" function="walkingarea">
        <lane id=":J1_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.68" width="4.00" shape="79.80,393.20 79.80,395.20 84.80,405.15 86.80,405.15 86.61,401.50 86.02,398.51 85.05,396.19 83.69,394.53 81.94,393.53"/>
    </edge>
    <edge id=":J1_3_w1" function="walkingarea">
        <lane id=":J1_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.07" width="4.00" shape="93.20,405.15 95.20,405.15 99.26,403.07 100.43,401.45 98.22,400.11 96.41,399.55 95.01,399.77 94.00,400.78 93.40,402.58"/>
    </edge>
    <edge id=":J1_3_w2" function="walkingarea">
        <lane id=":J1_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.48" width="4.00" shape="104.17,396.26 104.29,396.32 105.22,394.56 95.20,379.80 93.20,379.80 93.50,382.64 94.42,385.43 95.94,388.19 98.07,390.92 100.81,393.61"/>
    </edge>
    <edge id=":J1_3_w3" function="walkingarea">
        <lane id=":J1_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="86.80,379.80 84.80,379.80 79.80,384.80 79.80,386.80 81.94,386.61 83.69,386.02 85.05,385.05 86.02,383.69 86.61,381.94"/>
    </edge>
    <edge id=":J1_4_0" function="internal">
        <lane id=":J1_4_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="99.70,484.80 79.24,483.97"/>
        <lane id=":J1_4_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="99.70,481.60 79.49,480.78"/>
    </edge>
    <edge id=":J1_4_2" function="internal">
        <lane id=":J1_4_2_0" index="0" disallow="pedestrian" speed="9.77" length="4.67" width="3.20" shape="99.70,481.60 95.11,480.70"/>
    </edge>
    <edge id=":J1_4_8" function="internal">
        <lane id=":J1_4_8_0" index="0" disallow="pedestrian" speed="9.77" length="16.99" width="3.20" shape="95.11,480.70 94.76,480.64 91.22,477.74 89.11,472.92 88.40,466.16"/>
    </edge>
    <edge id=":J1_4_3" function="internal">
        <lane id=":J1_4_3_0" index="0" disallow="pedestrian" speed="7.91" length="13.83" width="3.20" shape="91.60,466.16 92.11,470.12 93.62,472.94 96.16,474.64 99.70,475.20"/>
    </edge>
    <edge id=":J1_4_4" function="internal">
        <lane id=":J1_4_4_0" index="0" disallow="pedestrian" speed="9.56" length="21.93" width="3.20" shape="91.60,466.16 90.84,472.91 88.57,477.60 84.79,480.22 79.49,480.78"/>
    </edge>
    <edge id=":J1_4_5" function="internal">
        <lane id=":J1_4_5_0" index="0" disallow="pedestrian" speed="7.65" length="9.61" width="3.20" shape="79.99,474.40 83.67,474.13 86.30,472.67 87.79,470.16"/>
    </edge>
    <edge id=":J1_4_6" function="internal">
        <lane id=":J1_4_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="79.99,474.40 99.70,475.20"/>
        <lane id=":J1_4_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="79.74,477.59 99.70,478.40"/>
    </edge>
    <edge id=":J1_4_9" function="internal">
        <lane id=":J1_4_9_0" index="0" disallow="pedestrian" speed="7.65" length="4.06" width="3.20" shape="87.79,470.16 87.87,470.01 88.40,466.16"/>
    </edge>
    <edge id=":J1_4_c0" function="crossing" crossingEdges="J1_4_J2_4 J2_4_J1_4">
        <lane id=":J1_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="97.70,473.60 97.70,486.40" outlineShape="99.70,473.60 99.70,486.40 95.70,486.40 95.70,472.46 96.09,472.77 97.71,473.39"/>
    </edge>
    <edge id=":J1_4_c1" function="crossing" crossingEdges="J1_4_J1_3 J1_3_J1_4">
        <lane id=":J1_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,468.16 93.20,468.16" outlineShape="86.70,466.16 93.30,466.16 93.38,468.44 93.88,470.16 86.00,470.16 86.61,468.34"/>
    </edge>
    <edge id=":J1_4_c2" function="crossing" crossingEdges="J1_4_J0_3 J0_3_J1_4">
        <lane id=":J1_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="81.11,485.72 82.11,472.96" outlineShape="79.11,485.56 80.13,472.70 82.16,472.76 83.83,472.30 84.19,472.05 83.10,485.88"/>
    </edge>
    <edge id=":J1_4_w0" function="walkingarea">
        <lane id=":J1_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="83.10,485.88 79.11,485.56 78.91,488.05 99.70,488.90 99.70,486.40 95.70,486.40"/>
    </edge>
    <edge id=":J1_4_w1" function="walkingarea">
        <lane id=":J1_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="99.70,473.60 99.70,471.10 95.20,466.16 93.20,466.16 93.38,468.44 93.92,470.29 94.82,471.74 96.09,472.77 97.71,473.39"/>
    </edge>
    <edge id=":J1_4_w2" function="walkingarea">
        <lane id=":J1_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="86.80,466.16 84.80,466.16 80.31,470.31 80.12,472.80 82.16,472.76 83.83,472.30 85.13,471.40 86.06,470.08 86.61,468.34"/>
    </edge>
    <edge id=":J2_0_0" function="internal">
        <lane id=":J2_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="232.00,13.40 231.46,9.64 229.85,6.95 227.40,5.48"/>
    </edge>
    <edge id=":J2_0_1" function="internal">
        <lane id=":J2_0_1_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="238.40,13.40 239.34,6.84 242.15,2.15 246.84,-0.66 249.40,-1.03"/>
    </edge>
    <edge id=":J2_0_8" function="internal">
        <lane id=":J2_0_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="227.40,5.48 227.16,5.34 223.40,4.80"/>
    </edge>
    <edge id=":J2_0_9" function="internal">
        <lane id=":J2_0_9_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="249.40,-1.03 253.40,-1.60"/>
    </edge>
    <edge id=":J2_0_2" function="internal">
        <lane id=":J2_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="253.40,4.80 249.64,5.34 246.95,6.95 245.48,9.40"/>
    </edge>
    <edge id=":J2_0_3" function="internal">
        <lane id=":J2_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="253.40,4.80 223.40,4.80"/>
        <lane id=":J2_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="253.40,1.60 223.40,1.60"/>
    </edge>
    <edge id=":J2_0_10" function="internal">
        <lane id=":J2_0_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="245.48,9.40 245.34,9.64 244.80,13.40"/>
    </edge>
    <edge id=":J2_0_5" function="internal">
        <lane id=":J2_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="223.40,-8.00 232.34,-7.50 238.43,-6.40 244.51,-5.30 253.40,-4.80"/>
        <lane id=":J2_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="223.40,-4.80 232.34,-4.30 238.43,-3.20 244.51,-2.10 253.40,-1.60"/>
    </edge>
    <edge id=":J2_0_7" function="internal">
        <lane id=":J2_0_7_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="223.40,-1.60 229.40,-0.89"/>
    </edge>
    <edge id=":J2_0_11" function="internal">
        <lane id=":J2_0_11_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="229.40,-0.89 231.36,-0.66 237.05,2.15 240.46,6.84 241.60,13.40"/>
    </edge>
    <edge id=":J2_0_c0" function="crossing" crossingEdges="J2_0_J2_1 J2_1_J2_0.L">
        <lane id=":J2_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="246.40,11.40 230.40,11.40" outlineShape="246.50,13.40 230.30,13.40 230.21,11.26 229.62,9.51 229.54,9.40 247.26,9.40 247.18,9.51 246.59,11.26"/>
    </edge>
    <edge id=":J2_0_c1" function="crossing" crossingEdges="J2_0_J3_0 J3_0_J2_0">
        <lane id=":J2_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.40,-6.40 251.40,6.40" outlineShape="253.40,-6.50 253.40,6.50 251.26,6.59 249.51,7.18 249.40,7.26 249.40,-6.55"/>
    </edge>
    <edge id=":J2_0_c2" function="crossing" crossingEdges="J2_0_J1_0 J1_0_J2_0.L">
        <lane id=":J2_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="225.40,6.40 225.40,-9.60" outlineShape="223.40,6.50 223.40,-9.70 227.40,-9.45 227.40,7.26 227.29,7.18 225.54,6.59"/>
    </edge>
    <edge id=":J2_0_w0" function="walkingarea">
        <lane id=":J2_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="223.40,6.40 223.40,8.90 227.90,13.40 230.40,13.40 230.21,11.26 229.62,9.51 228.65,8.15 227.29,7.18 225.54,6.59"/>
    </edge>
    <edge id=":J2_0_w1" function="walkingarea">
        <lane id=":J2_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="246.40,13.40 248.90,13.40 253.40,8.90 253.40,6.40 251.26,6.59 249.51,7.18 248.15,8.15 247.18,9.51 246.59,11.26"/>
    </edge>
    <edge id=":J2_0_w2" function="walkingarea">
        <lane id=":J2_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="253.40,-6.40 253.40,-8.90 223.40,-12.10 223.40,-9.60 229.81,-9.36 234.53,-8.77 238.40,-8.00 242.27,-7.23 246.99,-6.64"/>
    </edge>
    <edge id=":J2_0_J2_1_bay_0" function="internal">
        <lane id=":J2_0_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="244.80,38.00 245.30,42.21 246.40,45.00 247.50,47.79 248.00,52.00"/>
        <lane id=":J2_0_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="241.60,38.00 242.10,42.21 243.20,45.00 244.30,47.79 244.80,52.00"/>
        <lane id=":J2_0_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="241.60,38.00 241.60,52.00"/>
    </edge>
    <edge id=":J2_0_J2_1_bay_w0" function="walkingarea">
        <lane id=":J2_0_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="249.60,52.00 252.10,52.00 248.90,38.00 246.40,38.00 246.64,41.03 247.23,43.23 248.00,45.00 248.77,46.77 249.36,48.97"/>
    </edge>
    <edge id=":J2_1_0" function="internal">
        <lane id=":J2_1_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="232.00,99.70 231.46,96.16 229.85,93.62 227.40,92.24"/>
    </edge>
    <edge id=":J2_1_1" function="internal">
        <lane id=":J2_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="232.00,99.70 232.50,93.90 233.60,90.00 234.70,86.10 235.20,80.30"/>
        <lane id=":J2_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="235.20,99.70 235.70,93.90 236.80,90.00 237.90,86.10 238.40,80.30"/>
    </edge>
    <edge id=":J2_1_3" function="internal">
        <lane id=":J2_1_3_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="238.40,99.70 239.49,94.96"/>
    </edge>
    <edge id=":J2_1_14" function="internal">
        <lane id=":J2_1_14_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="227.40,92.24 227.16,92.11 223.40,91.60"/>
    </edge>
    <edge id=":J2_1_15" function="internal">
        <lane id=":J2_1_15_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="239.49,94.96 239.54,94.76 242.95,91.22 248.64,89.11 256.60,88.40"/>
    </edge>
    <edge id=":J2_1_4" function="internal">
        <lane id=":J2_1_4_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="256.60,91.60 251.44,92.11 247.75,93.62 245.94,95.70"/>
    </edge>
    <edge id=":J2_1_5" function="internal">
        <lane id=":J2_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="256.60,91.60 223.40,91.60"/>
    </edge>
    <edge id=":J2_1_6" function="internal">
        <lane id=":J2_1_6_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="256.60,91.60 248.64,90.89"/>
    </edge>
    <edge id=":J2_1_16" function="internal">
        <lane id=":J2_1_16_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="245.94,95.70 245.54,96.16 244.80,99.70"/>
    </edge>
    <edge id=":J2_1_17" function="internal">
        <lane id=":J2_1_17_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="248.64,90.89 242.95,88.77 239.54,85.24 238.40,80.30"/>
    </edge>
    <edge id=":J2_1_7" function="internal">
        <lane id=":J2_1_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="248.00,80.30 248.54,83.84 250.15,86.38 252.60,87.76"/>
    </edge>
    <edge id=":J2_1_8" function="internal">
        <lane id=":J2_1_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="248.00,80.30 247.50,86.10 246.40,90.00 245.30,93.90 244.80,99.70"/>
        <lane id=":J2_1_8_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="244.80,80.30 244.30,86.10 243.20,90.00 242.10,93.90 241.60,99.70"/>
    </edge>
    <edge id=":J2_1_10" function="internal">
        <lane id=":J2_1_10_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="241.60,80.30 240.51,85.04"/>
    </edge>
    <edge id=":J2_1_18" function="internal">
        <lane id=":J2_1_18_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="252.60,87.76 252.84,87.89 256.60,88.40"/>
    </edge>
    <edge id=":J2_1_19" function="internal">
        <lane id=":J2_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="240.51,85.04 240.46,85.24 237.05,88.78 231.36,90.89 223.40,91.60"/>
    </edge>
    <edge id=":J2_1_11" function="internal">
        <lane id=":J2_1_11_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="223.40,88.40 228.56,87.89 232.25,86.38 234.06,84.30"/>
    </edge>
    <edge id=":J2_1_12" function="internal">
        <lane id=":J2_1_12_0" index="0" disallow="pedestrian" speed="8.33" length="33.20" width="3.20" shape="223.40,88.40 256.60,88.40"/>
    </edge>
    <edge id=":J2_1_13" function="internal">
        <lane id=":J2_1_13_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="223.40,88.40 231.36,89.11"/>
    </edge>
    <edge id=":J2_1_20" function="internal">
        <lane id=":J2_1_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="234.06,84.30 234.46,83.84 235.20,80.30"/>
    </edge>
    <edge id=":J2_1_21" function="internal">
        <lane id=":J2_1_21_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="231.36,89.11 237.05,91.23 240.46,94.76 241.60,99.70"/>
    </edge>
    <edge id=":J2_1_c0" function="crossing" crossingEdges="J2_1_RB_S RB_S_J2_1.L">
        <lane id=":J2_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="246.40,97.70 230.40,97.70" outlineShape="246.50,99.70 230.30,99.70 230.21,97.71 229.62,96.09 229.32,95.70 247.97,95.70 247.53,96.09 246.68,97.71"/>
    </edge>
    <edge id=":J2_1_c1" function="crossing" crossingEdges="J2_1_J3_1 J3_1_J2_1">
        <lane id=":J2_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="254.60,86.80 254.60,93.20" outlineShape="256.60,86.70 256.60,93.30 253.48,93.38 252.60,93.57 252.60,86.00 252.71,86.08 254.46,86.62"/>
    </edge>
    <edge id=":J2_1_c2" function="crossing" crossingEdges="J2_1_J2_0 J2_0_J2_1.L">
        <lane id=":J2_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="233.60,82.30 249.60,82.30" outlineShape="233.50,80.30 249.70,80.30 249.79,82.29 250.38,83.91 250.68,84.30 232.03,84.30 232.47,83.91 233.32,82.29"/>
    </edge>
    <edge id=":J2_1_c3" function="crossing" crossingEdges="J2_1_J1_1 J1_1_J2_1">
        <lane id=":J2_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="225.40,93.20 225.40,86.80" outlineShape="223.40,93.30 223.40,86.70 226.52,86.62 227.40,86.43 227.40,94.00 227.29,93.92 225.54,93.38"/>
    </edge>
    <edge id=":J2_1_w0" function="walkingarea">
        <lane id=":J2_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="223.40,93.20 223.40,95.20 227.90,99.70 230.40,99.70 230.21,97.71 229.62,96.09 228.65,94.82 227.29,93.92 225.54,93.38"/>
    </edge>
    <edge id=":J2_1_w1" function="walkingarea">
        <lane id=":J2_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="246.40,99.70 248.90,99.70 256.60,95.20 256.60,93.20 253.48,93.38 250.93,93.92 248.95,94.82 247.53,96.09 246.68,97.71"/>
    </edge>
    <edge id=":J2_1_w2" function="walkingarea">
        <lane id=":J2_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="256.60,86.80 256.60,84.80 252.10,80.30 249.60,80.30 249.79,82.29 250.38,83.91 251.35,85.18 252.71,86.08 254.46,86.62"/>
    </edge>
    <edge id=":J2_1_w3" function="walkingarea">
        <lane id=":J2_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="233.60,80.30 231.10,80.30 223.40,84.80 223.40,86.80 226.52,86.62 229.07,86.08 231.05,85.18 232.47,83.91 233.32,82.29"/>
    </edge>
    <edge id=":J2_1_J2_0_bay_0" function="internal">
        <lane id=":J2_1_J2_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="235.20,52.00 234.70,47.79 233.60,45.00 232.50,42.21 232.00,38.00"/>
        <lane id=":J2_1_J2_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="238.40,52.00 237.90,47.79 236.80,45.00 235.70,42.21 235.20,38.00"/>
        <lane id=":J2_1_J2_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="238.40,52.00 238.40,38.00"/>
    </edge>
    <edge id=":J2_1_J2_0_bay_w0" function="walkingarea">
        <lane id=":J2_1_J2_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="230.40,38.00 227.90,38.00 231.10,52.00 233.60,52.00 233.36,48.97 232.77,46.77 232.00,45.00 231.23,43.23 230.64,41.03"/>
    </edge>
    <edge id=":J2_3_0" function="internal">
        <lane id=":J2_3_0_0" index="0" disallow="pedestrian" speed="11.11" length="18.04" width="3.20" shape="232.00,399.70 231.45,393.06 229.80,387.65 227.04,383.48 226.47,383.04"/>
    </edge>
    <edge id=":J2_3_1" function="internal">
        <lane id=":J2_3_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.27" width="3.20" shape="232.00,399.70 232.50,391.65 233.60,386.19 234.70,380.73 235.20,372.68"/>
        <lane id=":J2_3_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.27" width="3.20" shape="235.20,399.70 235.70,391.65 236.80,386.19 237.90,380.73 238.40,372.68"/>
    </edge>
    <edge id=":J2_3_3" function="internal">
        <lane id=":J2_3_3_0" index="0" disallow="pedestrian" speed="10.27" length="4.32" width="3.20" shape="238.40,399.70 239.37,395.49"/>
    </edge>
    <edge id=":J2_3_14" function="internal">
        <lane id=":J2_3_14_0" index="0" disallow="pedestrian" speed="11.11" length="4.13" width="3.20" shape="226.47,383.04 223.19,380.54"/>
    </edge>
    <edge id=":J2_3_15" function="internal">
        <lane id=":J2_3_15_0" index="0" disallow="pedestrian" speed="10.27" length="19.73" width="3.20" shape="239.37,395.49 239.54,394.76 242.95,391.23 248.64,389.11 256.60,388.40"/>
    </edge>
    <edge id=":J2_3_4" function="internal">
        <lane id=":J2_3_4_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="256.60,391.60 251.44,392.11 247.75,393.63 245.94,395.70"/>
    </edge>
    <edge id=":J2_3_5" function="internal">
        <lane id=":J2_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="35.45" width="3.20" shape="256.60,391.60 248.40,390.53 239.46,387.82 230.73,384.23 223.19,380.54"/>
    </edge>
    <edge id=":J2_3_6" function="internal">
        <lane id=":J2_3_6_0" index="0" disallow="pedestrian" speed="11.11" length="9.29" width="3.20" shape="256.60,391.60 248.64,390.42 247.58,389.76"/>
    </edge>
    <edge id=":J2_3_16" function="internal">
        <lane id=":J2_3_16_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="245.94,395.70 245.54,396.16 244.80,399.70"/>
    </edge>
    <edge id=":J2_3_17" function="internal">
        <lane id=":J2_3_17_0" index="0" disallow="pedestrian" speed="11.11" length="20.64" width="3.20" shape="247.58,389.76 242.95,386.87 239.54,380.96 238.40,372.68"/>
    </edge>
    <edge id=":J2_3_7" function="internal">
        <lane id=":J2_3_7_0" index="0" disallow="pedestrian" speed="9.39" length="15.70" width="3.20" shape="248.00,372.68 248.54,379.56 250.15,384.47 252.60,387.16"/>
    </edge>
    <edge id=":J2_3_8" function="internal">
        <lane id=":J2_3_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.27" width="3.20" shape="248.00,372.68 247.50,380.73 246.40,386.19 245.30,391.65 244.80,399.70"/>
        <lane id=":J2_3_8_1" index="1" disallow="pedestrian" speed="13.89" length="27.27" width="3.20" shape="244.80,372.68 244.30,380.73 243.20,386.19 242.10,391.65 241.60,399.70"/>
    </edge>
    <edge id=":J2_3_10" function="internal">
        <lane id=":J2_3_10_0" index="0" disallow="pedestrian" speed="9.07" length="4.46" width="3.20" shape="241.60,372.68 240.62,377.03"/>
    </edge>
    <edge id=":J2_3_18" function="internal">
        <lane id=":J2_3_18_0" index="0" disallow="pedestrian" speed="9.39" length="4.24" width="3.20" shape="252.60,387.16 252.84,387.42 256.60,388.40"/>
    </edge>
    <edge id=":J2_3_19" function="internal">
        <lane id=":J2_3_19_0" index="0" disallow="pedestrian" speed="9.07" length="20.97" width="3.20" shape="240.62,377.03 240.11,379.33 236.08,382.72 230.22,383.06 223.19,380.54"/>
    </edge>
    <edge id=":J2_3_11" function="internal">
        <lane id=":J2_3_11_0" index="0" disallow="pedestrian" speed="7.15" length="11.19" width="3.20" shape="225.07,377.91 229.50,379.59 232.67,379.27 234.57,376.97 234.61,376.68"/>
    </edge>
    <edge id=":J2_3_12" function="internal">
        <lane id=":J2_3_12_0" index="0" disallow="pedestrian" speed="8.33" length="33.49" width="3.20" shape="225.07,377.91 232.33,381.52 240.40,384.91 248.70,387.42 256.60,388.40"/>
    </edge>
    <edge id=":J2_3_13" function="internal">
        <lane id=":J2_3_13_0" index="0" disallow="pedestrian" speed="11.11" length="6.08" width="3.20" shape="225.07,377.91 230.19,381.19"/>
    </edge>
    <edge id=":J2_3_20" function="internal">
        <lane id=":J2_3_20_0" index="0" disallow="pedestrian" speed="7.15" length="4.04" width="3.20" shape="234.61,376.68 235.20,372.68"/>
    </edge>
    <edge id=":J2_3_21" function="internal">
        <lane id=":J2_3_21_0" index="0" disallow="pedestrian" speed="11.11" length="22.67" width="3.20" shape="230.19,381.19 232.30,382.54 237.47,387.72 240.57,393.44 241.60,399.70"/>
    </edge>
    <edge id=":J2_3_c0" function="crossing" crossingEdges="J2_3_J2_4 J2_4_J2_3.L">
        <lane id=":J2_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="246.40,397.70 230.40,397.70" outlineShape="246.50,399.70 230.30,399.70 230.19,395.70 247.97,395.70 247.53,396.09 246.68,397.71"/>
    </edge>
    <edge id=":J2_3_c1" function="crossing" crossingEdges="J2_3_J3_3 J3_3_J2_3">
        <lane id=":J2_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="254.60,386.80 254.60,393.20" outlineShape="256.60,386.80 256.60,393.20 253.48,393.38 252.60,393.57 252.60,385.07 252.71,385.23 254.46,386.41"/>
    </edge>
    <edge id=":J2_3_c2" function="crossing" crossingEdges="J2_3_RB_N RB_N_J2_3.L">
        <lane id=":J2_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="233.60,374.68 249.60,374.68" outlineShape="233.50,372.68 249.70,372.68 249.78,376.68 232.67,376.68 233.38,374.99"/>
    </edge>
    <edge id=":J2_3_c3" function="crossing" crossingEdges="J2_3_J1_3 J1_3_J2_3">
        <lane id=":J2_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="224.21,382.88 227.59,377.43" outlineShape="222.51,381.83 225.89,376.38 228.20,377.53 229.70,377.81 225.61,384.42 224.87,383.61"/>
    </edge>
    <edge id=":J2_3_w0" function="walkingarea">
        <lane id=":J2_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="222.51,381.83 222.12,381.78 221.19,383.55 227.90,399.70 230.40,399.70 230.18,395.44 229.52,391.70 228.41,388.49 226.86,385.79 224.87,383.61"/>
    </edge>
    <edge id=":J2_3_w1" function="walkingarea">
        <lane id=":J2_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="246.40,399.70 248.90,399.70 256.60,395.20 256.60,393.20 253.48,393.38 250.93,393.92 248.95,394.83 247.53,396.09 246.68,397.71"/>
    </edge>
    <edge id=":J2_3_w2" function="walkingarea">
        <lane id=":J2_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.96" width="4.00" shape="256.60,386.80 256.60,384.80 252.10,372.68 249.60,372.68 249.79,377.00 250.38,380.53 251.35,383.27 252.71,385.23 254.46,386.41"/>
    </edge>
    <edge id=":J2_3_w3" function="walkingarea">
        <lane id=":J2_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="233.60,372.68 231.10,372.68 227.07,374.90 226.14,376.67 225.89,376.38 228.20,377.53 230.14,377.90 231.66,377.59 232.74,376.63 233.38,374.99"/>
    </edge>
    <edge id=":J2_3_J2_4_bay_0" function="internal">
        <lane id=":J2_3_J2_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="244.80,428.00 245.30,432.21 246.40,435.00 247.50,437.79 248.00,442.00"/>
        <lane id=":J2_3_J2_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="241.60,428.00 242.10,432.21 243.20,435.00 244.30,437.79 244.80,442.00"/>
        <lane id=":J2_3_J2_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="241.60,428.00 241.60,442.00"/>
    </edge>
    <edge id=":J2_3_J2_4_bay_w0" function="walkingarea">
        <lane id=":J2_3_J2_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="249.60,442.00 252.10,442.00 248.90,428.00 246.40,428.00 246.64,431.03 247.23,433.23 248.00,435.00 248.77,436.77 249.36,438.97"/>
    </edge>
    <edge id=":J2_4_0" function="internal">
        <lane id=":J2_4_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="256.60,488.00 247.66,487.50 241.57,486.40 235.49,485.30 226.60,484.80"/>
        <lane id=":J2_4_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="256.60,484.80 247.66,484.30 241.57,483.20 235.49,482.10 226.60,481.60"/>
    </edge>
    <edge id=":J2_4_2" function="internal">
        <lane id=":J2_4_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="256.60,481.60 250.60,480.89"/>
    </edge>
    <edge id=":J2_4_8" function="internal">
        <lane id=":J2_4_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="250.60,480.89 248.64,480.66 242.95,477.85 239.54,473.16 238.40,466.60"/>
    </edge>
    <edge id=":J2_4_3" function="internal">
        <lane id=":J2_4_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="248.00,466.60 248.54,470.36 250.15,473.05 252.60,474.52"/>
    </edge>
    <edge id=":J2_4_4" function="internal">
        <lane id=":J2_4_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="241.60,466.60 240.66,473.16 237.85,477.85 233.16,480.66 230.60,481.03"/>
    </edge>
    <edge id=":J2_4_9" function="internal">
        <lane id=":J2_4_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="252.60,474.52 252.84,474.66 256.60,475.20"/>
    </edge>
    <edge id=":J2_4_10" function="internal">
        <lane id=":J2_4_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="230.60,481.03 226.60,481.60"/>
    </edge>
    <edge id=":J2_4_5" function="internal">
        <lane id=":J2_4_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="226.60,475.20 230.36,474.66 233.05,473.05 234.52,470.60"/>
    </edge>
    <edge id=":J2_4_6" function="internal">
        <lane id=":J2_4_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="226.60,475.20 256.60,475.20"/>
        <lane id=":J2_4_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="226.60,478.40 256.60,478.40"/>
    </edge>
    <edge id=":J2_4_11" function="internal">
        <lane id=":J2_4_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="234.52,470.60 234.66,470.36 235.20,466.60"/>
    </edge>
    <edge id=":J2_4_c0" function="crossing" crossingEdges="J2_4_J3_4 J3_4_J2_4.L">
        <lane id=":J2_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="254.60,473.60 254.60,489.60" outlineShape="256.60,473.60 256.60,489.60 252.60,489.45 252.60,472.74 252.71,472.82 254.46,473.41"/>
    </edge>
    <edge id=":J2_4_c1" function="crossing" crossingEdges="J2_4_J2_3 J2_3_J2_4.L">
        <lane id=":J2_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="233.60,468.60 249.60,468.60" outlineShape="233.50,466.60 249.70,466.60 249.79,468.74 250.38,470.49 250.46,470.60 232.74,470.60 232.82,470.49 233.41,468.74"/>
    </edge>
    <edge id=":J2_4_c2" function="crossing" crossingEdges="J2_4_J1_4 J1_4_J2_4">
        <lane id=":J2_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="228.60,486.40 228.60,473.60" outlineShape="226.60,486.40 226.60,473.60 228.74,473.41 230.49,472.82 230.60,472.74 230.60,486.55"/>
    </edge>
    <edge id=":J2_4_w0" function="walkingarea">
        <lane id=":J2_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="226.60,486.40 226.60,488.90 231.60,489.14 236.60,489.73 241.60,490.50 246.60,491.27 251.60,491.86 256.60,492.10 256.60,489.60 250.19,489.36 245.47,488.77 241.60,488.00 237.73,487.23 233.01,486.64"/>
    </edge>
    <edge id=":J2_4_w1" function="walkingarea">
        <lane id=":J2_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="256.60,473.60 256.60,471.10 252.10,466.60 249.60,466.60 249.79,468.74 250.38,470.49 251.35,471.85 252.71,472.82 254.46,473.41"/>
    </edge>
    <edge id=":J2_4_w2" function="walkingarea">
        <lane id=":J2_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="233.60,466.60 231.10,466.60 226.60,471.10 226.60,473.60 228.74,473.41 230.49,472.82 231.85,471.85 232.82,470.49 233.41,468.74"/>
    </edge>
    <edge id=":J2_4_J2_3_bay_0" function="internal">
        <lane id=":J2_4_J2_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="235.20,442.00 234.70,437.79 233.60,435.00 232.50,432.21 232.00,428.00"/>
        <lane id=":J2_4_J2_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="238.40,442.00 237.90,437.79 236.80,435.00 235.70,432.21 235.20,428.00"/>
        <lane id=":J2_4_J2_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="238.40,442.00 238.40,428.00"/>
    </edge>
    <edge id=":J2_4_J2_3_bay_w0" function="walkingarea">
        <lane id=":J2_4_J2_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="230.40,428.00 227.90,428.00 231.10,442.00 233.60,442.00 233.36,438.97 232.77,436.77 232.00,435.00 231.23,433.23 230.64,431.03"/>
    </edge>
    <edge id=":J3_0_0" function="internal">
        <lane id=":J3_0_0_0" index="0" disallow="pedestrian" speed="7.91" length="13.83" width="3.20" shape="388.40,13.84 387.89,9.88 386.37,7.06 383.84,5.36 380.30,4.80"/>
    </edge>
    <edge id=":J3_0_1" function="internal">
        <lane id=":J3_0_1_0" index="0" disallow="pedestrian" speed="9.56" length="21.93" width="3.20" shape="388.40,13.84 389.16,7.09 391.43,2.40 395.21,-0.22 400.51,-0.78"/>
    </edge>
    <edge id=":J3_0_2" function="internal">
        <lane id=":J3_0_2_0" index="0" disallow="pedestrian" speed="7.65" length="9.61" width="3.20" shape="400.01,5.60 396.33,5.87 393.70,7.33 392.21,9.84"/>
    </edge>
    <edge id=":J3_0_3" function="internal">
        <lane id=":J3_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="400.01,5.60 380.30,4.80"/>
        <lane id=":J3_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="400.26,2.41 380.30,1.60"/>
    </edge>
    <edge id=":J3_0_8" function="internal">
        <lane id=":J3_0_8_0" index="0" disallow="pedestrian" speed="7.65" length="4.06" width="3.20" shape="392.21,9.84 392.13,9.99 391.60,13.84"/>
    </edge>
    <edge id=":J3_0_5" function="internal">
        <lane id=":J3_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="380.30,-4.80 400.76,-3.97"/>
        <lane id=":J3_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="380.30,-1.60 400.51,-0.78"/>
    </edge>
    <edge id=":J3_0_7" function="internal">
        <lane id=":J3_0_7_0" index="0" disallow="pedestrian" speed="9.77" length="4.67" width="3.20" shape="380.30,-1.60 384.89,-0.70"/>
    </edge>
    <edge id=":J3_0_9" function="internal">
        <lane id=":J3_0_9_0" index="0" disallow="pedestrian" speed="9.77" length="16.99" width="3.20" shape="384.89,-0.70 385.24,-0.64 388.77,2.26 390.89,7.08 391.60,13.84"/>
    </edge>
    <edge id=":J3_0_c0" function="crossing" crossingEdges="J3_0_J3_1 J3_1_J3_0">
        <lane id=":J3_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="393.20,11.84 386.80,11.84" outlineShape="393.20,13.84 386.80,13.84 386.62,11.56 386.12,9.84 394.00,9.84 393.39,11.66"/>
    </edge>
    <edge id=":J3_0_c1" function="crossing" crossingEdges="J3_0_J4_1 J4_1_J3_0">
        <lane id=":J3_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="398.89,-5.72 397.89,7.04" outlineShape="400.89,-5.56 399.88,7.20 397.84,7.24 396.17,7.70 395.81,7.95 396.90,-5.88"/>
    </edge>
    <edge id=":J3_0_c2" function="crossing" crossingEdges="J3_0_J2_0 J2_0_J3_0">
        <lane id=":J3_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="382.30,6.40 382.30,-6.40" outlineShape="380.30,6.50 380.30,-6.50 384.30,-6.40 384.30,7.54 383.91,7.23 382.29,6.61"/>
    </edge>
    <edge id=":J3_0_w0" function="walkingarea">
        <lane id=":J3_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="380.30,6.40 380.30,8.90 384.80,13.84 386.80,13.84 386.62,11.56 386.08,9.71 385.17,8.26 383.91,7.23 382.29,6.61"/>
    </edge>
    <edge id=":J3_0_w1" function="walkingarea">
        <lane id=":J3_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="393.20,13.84 395.20,13.84 399.69,9.69 399.88,7.20 397.84,7.24 396.17,7.70 394.87,8.60 393.94,9.92 393.39,11.66"/>
    </edge>
    <edge id=":J3_0_w2" function="walkingarea">
        <lane id=":J3_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="396.90,-5.88 400.89,-5.56 401.09,-8.05 380.30,-8.90 380.30,-6.40 384.30,-6.40"/>
    </edge>
    <edge id=":J3_1_0" function="internal">
        <lane id=":J3_1_0_0" index="0" disallow="pedestrian" speed="8.33" length="22.00" width="3.20" shape="397.55,103.23 393.30,98.14 388.93,94.51 384.43,92.33 379.80,91.60"/>
    </edge>
    <edge id=":J3_1_1" function="internal">
        <lane id=":J3_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.66" width="3.20" shape="397.55,103.23 393.66,97.55 390.79,92.22 389.01,86.54 388.40,79.80"/>
    </edge>
    <edge id=":J3_1_2" function="internal">
        <lane id=":J3_1_2_0" index="0" disallow="pedestrian" speed="8.33" length="24.04" width="3.20" shape="397.55,103.23 394.02,96.74 394.11,92.11 397.82,89.33 405.15,88.40"/>
    </edge>
    <edge id=":J3_1_3" function="internal">
        <lane id=":J3_1_3_0" index="0" disallow="pedestrian" speed="7.03" length="15.82" width="3.20" shape="405.15,91.60 400.33,92.21 397.89,94.04 397.83,97.09 400.15,101.36"/>
    </edge>
    <edge id=":J3_1_4" function="internal">
        <lane id=":J3_1_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.35" width="3.20" shape="405.15,91.60 379.80,91.60"/>
    </edge>
    <edge id=":J3_1_5" function="internal">
        <lane id=":J3_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="23.16" width="3.20" shape="405.15,91.60 397.82,90.86 392.59,88.65 389.45,84.96 388.40,79.80"/>
    </edge>
    <edge id=":J3_1_6" function="internal">
        <lane id=":J3_1_6_0" index="0" disallow="pedestrian" speed="8.33" length="18.04" width="3.20" shape="391.60,79.80 392.45,83.56 394.99,86.25 399.22,87.86 405.15,88.40"/>
    </edge>
    <edge id=":J3_1_7" function="internal">
        <lane id=":J3_1_7_0" index="0" disallow="pedestrian" speed="8.33" length="23.73" width="3.20" shape="391.60,79.80 392.11,86.25 393.68,91.29 396.35,95.97 400.15,101.36"/>
    </edge>
    <edge id=":J3_1_8" function="internal">
        <lane id=":J3_1_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="391.60,79.80 390.86,84.96 388.65,88.65 384.96,90.86 379.80,91.60"/>
    </edge>
    <edge id=":J3_1_9" function="internal">
        <lane id=":J3_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="379.80,88.40 383.56,87.86 386.25,86.25 387.86,83.56 388.40,79.80"/>
    </edge>
    <edge id=":J3_1_10" function="internal">
        <lane id=":J3_1_10_0" index="0" disallow="pedestrian" speed="8.33" length="25.35" width="3.20" shape="379.80,88.40 405.15,88.40"/>
    </edge>
    <edge id=":J3_1_11" function="internal">
        <lane id=":J3_1_11_0" index="0" disallow="pedestrian" speed="8.33" length="25.03" width="3.20" shape="379.80,88.40 385.20,89.21 390.40,91.64 395.38,95.69 400.15,101.36"/>
    </edge>
    <edge id=":J3_1_c0" function="crossing" crossingEdges="J3_1_J3_2 J3_2_J3_1">
        <lane id=":J3_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.85" width="4.00" shape="400.28,98.80 397.10,105.98" outlineShape="402.11,99.61 398.93,106.79 396.00,103.51 399.77,95.02 399.55,96.41 400.11,98.22"/>
    </edge>
    <edge id=":J3_1_c1" function="crossing" crossingEdges="J3_1_J4_1 J4_1_J3_1">
        <lane id=":J3_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.15,86.80 403.15,93.20" outlineShape="405.15,86.70 405.15,93.30 402.58,93.40 401.15,93.88 401.15,86.54 401.50,86.61"/>
    </edge>
    <edge id=":J3_1_c2" function="crossing" crossingEdges="J3_1_J3_0 J3_0_J3_1">
        <lane id=":J3_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="386.80,81.80 393.20,81.80" outlineShape="386.80,79.80 393.20,79.80 393.53,81.94 394.53,83.69 394.66,83.80 385.94,83.80 386.02,83.69 386.61,81.94"/>
    </edge>
    <edge id=":J3_1_c3" function="crossing" crossingEdges="J3_1_J2_1 J2_1_J3_1">
        <lane id=":J3_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="381.80,93.20 381.80,86.80" outlineShape="379.80,93.30 379.80,86.70 381.94,86.61 383.69,86.02 383.80,85.94 383.80,93.88 382.64,93.50"/>
    </edge>
    <edge id=":J3_1_w0" function="walkingarea">
        <lane id=":J3_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.65" width="4.00" shape="379.80,93.20 379.80,95.20 394.56,105.22 396.32,104.29 398.93,106.79 393.61,100.81 390.92,98.07 388.19,95.94 385.43,94.42 382.64,93.50"/>
    </edge>
    <edge id=":J3_1_w1" function="walkingarea">
        <lane id=":J3_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.08" width="4.00" shape="402.11,99.61 401.45,100.43 403.07,99.26 405.15,95.20 405.15,93.20 402.58,93.40 400.78,94.00 399.77,95.01 399.55,96.41 400.11,98.22"/>
    </edge>
    <edge id=":J3_1_w2" function="walkingarea">
        <lane id=":J3_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.68" width="4.00" shape="405.15,86.80 405.15,84.80 395.20,79.80 393.20,79.80 393.53,81.94 394.53,83.69 396.19,85.05 398.51,86.02 401.50,86.61"/>
    </edge>
    <edge id=":J3_1_w3" function="walkingarea">
        <lane id=":J3_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="386.80,79.80 384.80,79.80 379.80,84.80 379.80,86.80 381.94,86.61 383.69,86.02 385.05,85.05 386.02,83.69 386.61,81.94"/>
    </edge>
    <edge id=":J3_2_0" function="internal">
        <lane id=":J3_2_0_0" index="0" disallow="pedestrian" speed="10.23" length="19.84" width="3.20" shape="388.40,256.60 387.30,251.44 384.01,247.75 378.52,245.54 374.83,245.18"/>
    </edge>
    <edge id=":J3_2_1" function="internal">
        <lane id=":J3_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="37.13" width="3.20" shape="388.40,256.60 387.15,248.19 384.04,238.77 380.06,229.56 376.18,221.80"/>
    </edge>
    <edge id=":J3_2_2" function="internal">
        <lane id=":J3_2_2_0" index="0" disallow="pedestrian" speed="10.27" length="2.88" width="3.20" shape="388.40,256.60 388.65,253.73"/>
    </edge>
    <edge id=":J3_2_14" function="internal">
        <lane id=":J3_2_14_0" index="0" disallow="pedestrian" speed="10.23" length="4.02" width="3.20" shape="374.83,245.18 370.83,244.80"/>
    </edge>
    <edge id=":J3_2_15" function="internal">
        <lane id=":J3_2_15_0" index="0" disallow="pedestrian" speed="10.27" length="21.17" width="3.20" shape="388.65,253.73 389.11,248.64 391.22,242.95 394.76,239.54 399.70,238.40"/>
    </edge>
    <edge id=":J3_2_3" function="internal">
        <lane id=":J3_2_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="399.70,248.00 396.16,248.54 393.62,250.15 392.24,252.60"/>
    </edge>
    <edge id=":J3_2_4" function="internal">
        <lane id=":J3_2_4_0" index="0" disallow="pedestrian" speed="13.89" length="29.10" width="3.20" shape="399.70,248.00 391.11,247.50 385.27,246.40 379.43,245.30 370.83,244.80"/>
        <lane id=":J3_2_4_1" index="1" disallow="pedestrian" speed="13.89" length="29.10" width="3.20" shape="399.70,244.80 391.11,244.30 385.27,243.20 379.43,242.10 370.83,241.60"/>
    </edge>
    <edge id=":J3_2_6" function="internal">
        <lane id=":J3_2_6_0" index="0" disallow="pedestrian" speed="11.11" length="5.27" width="3.20" shape="399.70,241.60 394.53,240.60"/>
    </edge>
    <edge id=":J3_2_16" function="internal">
        <lane id=":J3_2_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="392.24,252.60 392.11,252.84 391.60,256.60"/>
    </edge>
    <edge id=":J3_2_17" function="internal">
        <lane id=":J3_2_17_0" index="0" disallow="pedestrian" speed="11.11" length="26.94" width="3.20" shape="394.53,240.60 393.33,240.36 387.28,236.65 381.57,230.46 376.18,221.80"/>
    </edge>
    <edge id=":J3_2_7" function="internal">
        <lane id=":J3_2_7_0" index="0" disallow="pedestrian" speed="11.11" length="23.19" width="3.20" shape="378.81,219.91 383.14,226.60 388.06,231.38 393.58,234.24 395.70,234.58"/>
    </edge>
    <edge id=":J3_2_8" function="internal">
        <lane id=":J3_2_8_0" index="0" disallow="pedestrian" speed="8.33" length="39.09" width="3.20" shape="378.81,219.91 382.77,227.97 386.95,237.82 390.26,247.89 391.60,256.60"/>
    </edge>
    <edge id=":J3_2_9" function="internal">
        <lane id=":J3_2_9_0" index="0" disallow="pedestrian" speed="9.71" length="6.79" width="3.20" shape="378.81,219.91 381.20,226.26"/>
    </edge>
    <edge id=":J3_2_18" function="internal">
        <lane id=":J3_2_18_0" index="0" disallow="pedestrian" speed="11.11" length="4.05" width="3.20" shape="395.70,234.58 399.70,235.20"/>
    </edge>
    <edge id=":J3_2_19" function="internal">
        <lane id=":J3_2_19_0" index="0" disallow="pedestrian" speed="9.71" length="22.55" width="3.20" shape="381.20,226.26 381.89,228.09 381.88,235.01 378.34,239.81 370.83,241.60"/>
    </edge>
    <edge id=":J3_2_10" function="internal">
        <lane id=":J3_2_10_0" index="0" disallow="pedestrian" speed="7.19" length="11.45" width="3.20" shape="370.83,232.00 375.19,231.36 377.54,229.45 377.87,226.26 377.58,225.50"/>
    </edge>
    <edge id=":J3_2_11" function="internal">
        <lane id=":J3_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="29.10" width="3.20" shape="370.83,232.00 379.43,232.50 385.27,233.60 391.11,234.70 399.70,235.20"/>
        <lane id=":J3_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="29.10" width="3.20" shape="370.83,235.20 379.43,235.70 385.27,236.80 391.11,237.90 399.70,238.40"/>
    </edge>
    <edge id=":J3_2_13" function="internal">
        <lane id=":J3_2_13_0" index="0" disallow="pedestrian" speed="11.11" length="9.34" width="3.20" shape="370.83,238.40 379.92,239.54 380.08,239.62"/>
    </edge>
    <edge id=":J3_2_20" function="internal">
        <lane id=":J3_2_20_0" index="0" disallow="pedestrian" speed="7.19" length="3.96" width="3.20" shape="377.58,225.50 376.18,221.80"/>
    </edge>
    <edge id=":J3_2_21" function="internal">
        <lane id=":J3_2_21_0" index="0" disallow="pedestrian" speed="11.11" length="22.11" width="3.20" shape="380.08,239.62 386.41,242.95 390.30,248.64 391.60,256.60"/>
    </edge>
    <edge id=":J3_2_c0" function="crossing" crossingEdges="J3_2_J3_3 J3_3_J3_2">
        <lane id=":J3_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="393.20,254.60 386.80,254.60" outlineShape="393.20,256.60 386.80,256.60 386.36,253.48 385.90,252.60 394.00,252.60 393.92,252.71 393.38,254.46"/>
    </edge>
    <edge id=":J3_2_c1" function="crossing" crossingEdges="J3_2_J4_2 J4_2_J3_2.L">
        <lane id=":J3_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="397.70,233.60 397.70,249.60" outlineShape="399.70,233.50 399.70,249.70 397.71,249.79 396.09,250.38 395.70,250.68 395.70,233.14 395.86,233.20"/>
    </edge>
    <edge id=":J3_2_c2" function="crossing" crossingEdges="J3_2_J3_1 J3_1_J3_2">
        <lane id=":J3_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.42" width="4.00" shape="375.70,224.31 381.16,220.93" outlineShape="374.65,222.61 380.10,219.23 382.26,222.60 376.08,226.43 375.81,224.94"/>
    </edge>
    <edge id=":J3_2_c3" function="crossing" crossingEdges="J3_2_RB_E RB_E_J3_2.L">
        <lane id=":J3_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="372.83,246.40 372.83,230.40" outlineShape="370.83,246.50 370.83,230.30 373.19,230.18 374.83,229.54 374.83,246.63"/>
    </edge>
    <edge id=":J3_2_w0" function="walkingarea">
        <lane id=":J3_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.02" width="4.00" shape="370.83,246.40 370.83,248.90 384.80,256.60 386.80,256.60 386.36,253.48 385.03,250.93 382.81,248.95 379.70,247.53 375.71,246.68"/>
    </edge>
    <edge id=":J3_2_w1" function="walkingarea">
        <lane id=":J3_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="393.20,256.60 395.20,256.60 399.70,252.10 399.70,249.60 397.71,249.79 396.09,250.38 394.83,251.35 393.92,252.71 393.38,254.46"/>
    </edge>
    <edge id=":J3_2_w2" function="walkingarea">
        <lane id=":J3_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.59" width="4.00" shape="399.70,233.60 399.70,231.10 381.82,217.91 380.05,218.85 380.10,219.23 382.88,223.58 385.77,227.18 388.90,229.99 392.26,232.00 395.86,233.20"/>
    </edge>
    <edge id=":J3_2_w3" function="walkingarea">
        <lane id=":J3_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.28" width="4.00" shape="374.65,222.61 374.94,222.86 373.17,223.80 370.83,227.90 370.83,230.40 373.19,230.18 374.86,229.53 375.86,228.44 376.17,226.91 375.81,224.94"/>
    </edge>
    <edge id=":J3_2_J4_2_bay_0" function="internal">
        <lane id=":J3_2_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="428.00,235.20 432.21,234.70 435.00,233.60 437.79,232.50 442.00,232.00"/>
        <lane id=":J3_2_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="428.00,238.40 432.21,237.90 435.00,236.80 437.79,235.70 442.00,235.20"/>
        <lane id=":J3_2_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="428.00,238.40 442.00,238.40"/>
    </edge>
    <edge id=":J3_2_J4_2_bay_w0" function="walkingarea">
        <lane id=":J3_2_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="442.00,230.40 442.00,227.90 428.00,231.10 428.00,233.60 431.03,233.36 433.23,232.77 435.00,232.00 436.77,231.23 438.97,230.64"/>
    </edge>
    <edge id=":J3_3_0" function="internal">
        <lane id=":J3_3_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="388.40,400.20 387.86,396.44 386.25,393.75 383.56,392.14 379.80,391.60"/>
    </edge>
    <edge id=":J3_3_1" function="internal">
        <lane id=":J3_3_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="388.40,400.20 388.40,379.80"/>
    </edge>
    <edge id=":J3_3_2" function="internal">
        <lane id=":J3_3_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="388.40,400.20 389.14,395.04 391.35,391.35 395.04,389.14 400.20,388.40"/>
    </edge>
    <edge id=":J3_3_3" function="internal">
        <lane id=":J3_3_3_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="400.20,391.60 396.44,392.14 393.75,393.75 392.14,396.44 391.60,400.20"/>
    </edge>
    <edge id=":J3_3_4" function="internal">
        <lane id=":J3_3_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="400.20,391.60 379.80,391.60"/>
    </edge>
    <edge id=":J3_3_5" function="internal">
        <lane id=":J3_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="400.20,391.60 395.04,390.86 391.35,388.65 389.14,384.96 388.40,379.80"/>
    </edge>
    <edge id=":J3_3_6" function="internal">
        <lane id=":J3_3_6_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="391.60,379.80 392.14,383.56 393.75,386.25 396.44,387.86 400.20,388.40"/>
    </edge>
    <edge id=":J3_3_7" function="internal">
        <lane id=":J3_3_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="391.60,379.80 391.60,400.20"/>
    </edge>
    <edge id=":J3_3_8" function="internal">
        <lane id=":J3_3_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="391.60,379.80 390.86,384.96 388.65,388.65 384.96,390.86 379.80,391.60"/>
    </edge>
    <edge id=":J3_3_9" function="internal">
        <lane id=":J3_3_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="379.80,388.40 383.56,387.86 386.25,386.25 387.86,383.56 388.40,379.80"/>
    </edge>
    <edge id=":J3_3_10" function="internal">
        <lane id=":J3_3_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="379.80,388.40 400.20,388.40"/>
    </edge>
    <edge id=":J3_3_11" function="internal">
        <lane id=":J3_3_11_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="379.80,388.40 384.96,389.14 388.65,391.35 390.86,395.04 391.60,400.20"/>
    </edge>
    <edge id=":J3_3_c0" function="crossing" crossingEdges="J3_3_J3_4 J3_4_J3_3">
        <lane id=":J3_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="393.20,398.20 386.80,398.20" outlineShape="393.20,400.20 386.80,400.20 386.61,398.06 386.02,396.31 385.94,396.20 394.06,396.20 393.98,396.31 393.39,398.06"/>
    </edge>
    <edge id=":J3_3_c1" function="crossing" crossingEdges="J3_3_J4_3 J4_3_J3_3">
        <lane id=":J3_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="398.20,386.80 398.20,393.20" outlineShape="400.20,386.80 400.20,393.20 398.06,393.39 396.31,393.98 396.20,394.06 396.20,385.94 396.31,386.02 398.06,386.61"/>
    </edge>
    <edge id=":J3_3_c2" function="crossing" crossingEdges="J3_3_J3_2 J3_2_J3_3">
        <lane id=":J3_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="386.80,381.80 393.20,381.80" outlineShape="386.80,379.80 393.20,379.80 393.39,381.94 393.98,383.69 394.06,383.80 385.94,383.80 386.02,383.69 386.61,381.94"/>
    </edge>
    <edge id=":J3_3_c3" function="crossing" crossingEdges="J3_3_J2_3 J2_3_J3_3">
        <lane id=":J3_3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="381.80,393.20 381.80,386.80" outlineShape="379.80,393.20 379.80,386.80 381.94,386.61 383.69,386.02 383.80,385.94 383.80,394.06 383.69,393.98 381.94,393.39"/>
    </edge>
    <edge id=":J3_3_w0" function="walkingarea">
        <lane id=":J3_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="379.80,393.20 379.80,395.20 384.80,400.20 386.80,400.20 386.61,398.06 386.02,396.31 385.05,394.95 383.69,393.98 381.94,393.39"/>
    </edge>
    <edge id=":J3_3_w1" function="walkingarea">
        <lane id=":J3_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="393.20,400.20 395.20,400.20 400.20,395.20 400.20,393.20 398.06,393.39 396.31,393.98 394.95,394.95 393.98,396.31 393.39,398.06"/>
    </edge>
    <edge id=":J3_3_w2" function="walkingarea">
        <lane id=":J3_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="400.20,386.80 400.20,384.80 395.20,379.80 393.20,379.80 393.39,381.94 393.98,383.69 394.95,385.05 396.31,386.02 398.06,386.61"/>
    </edge>
    <edge id=":J3_3_w3" function="walkingarea">
        <lane id=":J3_3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="386.80,379.80 384.80,379.80 379.80,384.80 379.80,386.80 381.94,386.61 383.69,386.02 385.05,385.05 386.02,383.69 386.61,381.94"/>
    </edge>
    <edge id=":J3_4_0" function="internal">
        <lane id=":J3_4_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="400.76,483.97 380.30,484.80"/>
        <lane id=":J3_4_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="400.51,480.78 380.30,481.60"/>
    </edge>
    <edge id=":J3_4_2" function="internal">
        <lane id=":J3_4_2_0" index="0" disallow="pedestrian" speed="9.56" length="4.89" width="3.20" shape="400.51,480.78 395.65,480.27"/>
    </edge>
    <edge id=":J3_4_8" function="internal">
        <lane id=":J3_4_8_0" index="0" disallow="pedestrian" speed="9.56" length="17.04" width="3.20" shape="395.65,480.27 395.21,480.22 391.43,477.60 389.16,472.91 388.40,466.16"/>
    </edge>
    <edge id=":J3_4_3" function="internal">
        <lane id=":J3_4_3_0" index="0" disallow="pedestrian" speed="7.65" length="13.67" width="3.20" shape="391.60,466.16 392.13,470.01 393.70,472.67 396.33,474.13 400.01,474.40"/>
    </edge>
    <edge id=":J3_4_4" function="internal">
        <lane id=":J3_4_4_0" index="0" disallow="pedestrian" speed="9.77" length="21.66" width="3.20" shape="391.60,466.16 390.89,472.92 388.78,477.74 385.24,480.64 380.30,481.60"/>
    </edge>
    <edge id=":J3_4_5" function="internal">
        <lane id=":J3_4_5_0" index="0" disallow="pedestrian" speed="7.91" length="9.84" width="3.20" shape="380.30,475.20 383.84,474.64 386.38,472.94 387.89,470.12"/>
    </edge>
    <edge id=":J3_4_6" function="internal">
        <lane id=":J3_4_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="380.30,475.20 400.01,474.40"/>
        <lane id=":J3_4_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="380.30,478.40 400.26,477.59"/>
    </edge>
    <edge id=":J3_4_9" function="internal">
        <lane id=":J3_4_9_0" index="0" disallow="pedestrian" speed="7.91" length="3.99" width="3.20" shape="387.89,470.12 388.40,466.16"/>
    </edge>
    <edge id=":J3_4_c0" function="crossing" crossingEdges="J3_4_J4_3 J4_3_J3_4">
        <lane id=":J3_4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="397.89,472.96 398.89,485.72" outlineShape="399.88,472.80 400.89,485.56 396.90,485.88 395.81,472.05 396.17,472.30 397.84,472.76"/>
    </edge>
    <edge id=":J3_4_c1" function="crossing" crossingEdges="J3_4_J3_3 J3_3_J3_4">
        <lane id=":J3_4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="386.80,468.16 393.20,468.16" outlineShape="386.80,466.16 393.20,466.16 393.39,468.34 393.94,470.08 386.12,470.16 386.62,468.44"/>
    </edge>
    <edge id=":J3_4_c2" function="crossing" crossingEdges="J3_4_J2_4 J2_4_J3_4">
        <lane id=":J3_4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="382.30,486.40 382.30,473.60" outlineShape="380.30,486.40 380.30,473.60 382.29,473.39 383.91,472.77 384.30,472.46 384.30,486.40"/>
    </edge>
    <edge id=":J3_4_w0" function="walkingarea">
        <lane id=":J3_4_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="384.30,486.40 380.30,486.40 380.30,488.90 401.09,488.05 400.89,485.56 396.90,485.88"/>
    </edge>
    <edge id=":J3_4_w1" function="walkingarea">
        <lane id=":J3_4_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="399.88,472.80 399.69,470.31 395.20,466.16 393.20,466.16 393.39,468.34 393.94,470.08 394.87,471.40 396.17,472.30 397.84,472.76"/>
    </edge>
    <edge id=":J3_4_w2" function="walkingarea">
        <lane id=":J3_4_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="386.80,466.16 384.80,466.16 380.30,471.10 380.30,473.60 382.29,473.39 383.91,472.77 385.17,471.74 386.08,470.29 386.62,468.44"/>
    </edge>
    <edge id=":J3_4_J2_4_bay_0" function="internal">
        <lane id=":J3_4_J2_4_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="292.00,484.80 287.79,485.30 285.00,486.40 282.21,487.50 278.00,488.00"/>
        <lane id=":J3_4_J2_4_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="292.00,481.60 287.79,482.10 285.00,483.20 282.21,484.30 278.00,484.80"/>
        <lane id=":J3_4_J2_4_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="292.00,481.60 278.00,481.60"/>
    </edge>
    <edge id=":J3_4_J2_4_bay_w0" function="walkingarea">
        <lane id=":J3_4_J2_4_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="278.00,489.60 278.00,492.10 281.03,491.86 283.23,491.27 285.00,490.50 286.77,489.73 288.97,489.14 292.00,488.90 292.00,486.40 288.97,486.64 286.77,487.23 285.00,488.00 283.23,488.77 281.03,489.36"/>
    </edge>
    <edge id=":J4_1_0" function="internal">
        <lane id=":J4_1_0_0" index="0" disallow="pedestrian" speed="7.91" length="9.84" width="3.20" shape="475.20,99.70 474.64,96.16 472.94,93.62 470.12,92.11"/>
    </edge>
    <edge id=":J4_1_1" function="internal">
        <lane id=":J4_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="475.20,99.70 474.40,79.99"/>
        <lane id=":J4_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="478.40,99.70 477.59,79.74"/>
    </edge>
    <edge id=":J4_1_8" function="internal">
        <lane id=":J4_1_8_0" index="0" disallow="pedestrian" speed="7.91" length="3.99" width="3.20" shape="470.12,92.11 466.16,91.60"/>
    </edge>
    <edge id=":J4_1_3" function="internal">
        <lane id=":J4_1_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="483.97,79.24 484.80,99.70"/>
        <lane id=":J4_1_3_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="480.78,79.49 481.60,99.70"/>
    </edge>
    <edge id=":J4_1_5" function="internal">
        <lane id=":J4_1_5_0" index="0" disallow="pedestrian" speed="9.56" length="4.89" width="3.20" shape="480.78,79.49 480.27,84.35"/>
    </edge>
    <edge id=":J4_1_9" function="internal">
        <lane id=":J4_1_9_0" index="0" disallow="pedestrian" speed="9.56" length="17.04" width="3.20" shape="480.27,84.35 480.22,84.79 477.60,88.57 472.91,90.84 466.16,91.60"/>
    </edge>
    <edge id=":J4_1_6" function="internal">
        <lane id=":J4_1_6_0" index="0" disallow="pedestrian" speed="7.65" length="13.67" width="3.20" shape="466.16,88.40 470.01,87.87 472.67,86.30 474.13,83.67 474.40,79.99"/>
    </edge>
    <edge id=":J4_1_7" function="internal">
        <lane id=":J4_1_7_0" index="0" disallow="pedestrian" speed="9.77" length="21.66" width="3.20" shape="466.16,88.40 472.92,89.11 477.74,91.23 480.64,94.76 481.60,99.70"/>
    </edge>
    <edge id=":J4_1_c0" function="crossing" crossingEdges="J4_1_J4_2 J4_2_J4_1">
        <lane id=":J4_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,97.70 473.60,97.70" outlineShape="486.40,99.70 473.60,99.70 473.39,97.71 472.77,96.09 472.46,95.70 486.40,95.70"/>
    </edge>
    <edge id=":J4_1_c1" function="crossing" crossingEdges="J4_1_J3_0 J3_0_J4_1">
        <lane id=":J4_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="472.96,82.11 485.72,81.11" outlineShape="472.80,80.12 485.56,79.11 485.88,83.10 472.05,84.19 472.30,83.83 472.76,82.16"/>
    </edge>
    <edge id=":J4_1_c2" function="crossing" crossingEdges="J4_1_J3_1 J3_1_J4_1">
        <lane id=":J4_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="468.16,93.20 468.16,86.80" outlineShape="466.16,93.30 466.16,86.70 468.34,86.61 470.08,86.06 470.16,93.88 468.44,93.38"/>
    </edge>
    <edge id=":J4_1_w0" function="walkingarea">
        <lane id=":J4_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="466.16,93.20 466.16,95.20 471.10,99.70 473.60,99.70 473.39,97.71 472.77,96.09 471.74,94.82 470.29,93.92 468.44,93.38"/>
    </edge>
    <edge id=":J4_1_w1" function="walkingarea">
        <lane id=":J4_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="486.40,95.70 486.40,99.70 488.90,99.70 488.05,78.91 485.56,79.11 485.88,83.10"/>
    </edge>
    <edge id=":J4_1_w2" function="walkingarea">
        <lane id=":J4_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="472.80,80.12 470.31,80.31 466.16,84.80 466.16,86.80 468.34,86.61 470.08,86.06 471.40,85.13 472.30,83.83 472.76,82.16"/>
    </edge>
    <edge id=":J4_1_J4_2_bay_0" function="internal">
        <lane id=":J4_1_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="484.80,188.00 485.30,192.21 486.40,195.00 487.50,197.79 488.00,202.00"/>
        <lane id=":J4_1_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="481.60,188.00 482.10,192.21 483.20,195.00 484.30,197.79 484.80,202.00"/>
        <lane id=":J4_1_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="481.60,188.00 481.60,202.00"/>
    </edge>
    <edge id=":J4_1_J4_2_bay_w0" function="walkingarea">
        <lane id=":J4_1_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="489.60,202.00 492.10,202.00 491.86,198.97 491.27,196.77 490.50,195.00 489.73,193.23 489.14,191.03 488.90,188.00 486.40,188.00 486.64,191.03 487.23,193.23 488.00,195.00 488.77,196.77 489.36,198.97"/>
    </edge>
    <edge id=":J4_2_0" function="internal">
        <lane id=":J4_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="475.20,253.40 474.66,249.64 473.05,246.95 470.60,245.48"/>
    </edge>
    <edge id=":J4_2_1" function="internal">
        <lane id=":J4_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="475.20,253.40 475.20,223.40"/>
        <lane id=":J4_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="478.40,253.40 478.40,223.40"/>
    </edge>
    <edge id=":J4_2_8" function="internal">
        <lane id=":J4_2_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="470.60,245.48 470.36,245.34 466.60,244.80"/>
    </edge>
    <edge id=":J4_2_3" function="internal">
        <lane id=":J4_2_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="488.00,223.40 487.50,232.34 486.40,238.43 485.30,244.51 484.80,253.40"/>
        <lane id=":J4_2_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="484.80,223.40 484.30,232.34 483.20,238.43 482.10,244.51 481.60,253.40"/>
    </edge>
    <edge id=":J4_2_5" function="internal">
        <lane id=":J4_2_5_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="481.60,223.40 480.89,229.40"/>
    </edge>
    <edge id=":J4_2_9" function="internal">
        <lane id=":J4_2_9_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="480.89,229.40 480.66,231.36 477.85,237.05 473.16,240.46 466.60,241.60"/>
    </edge>
    <edge id=":J4_2_6" function="internal">
        <lane id=":J4_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="466.60,232.00 470.36,231.46 473.05,229.85 474.52,227.40"/>
    </edge>
    <edge id=":J4_2_7" function="internal">
        <lane id=":J4_2_7_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="466.60,238.40 473.16,239.34 477.85,242.15 480.66,246.84 481.03,249.40"/>
    </edge>
    <edge id=":J4_2_10" function="internal">
        <lane id=":J4_2_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="474.52,227.40 474.66,227.16 475.20,223.40"/>
    </edge>
    <edge id=":J4_2_11" function="internal">
        <lane id=":J4_2_11_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="481.03,249.40 481.60,253.40"/>
    </edge>
    <edge id=":J4_2_c0" function="crossing" crossingEdges="J4_2_J4_3 J4_3_J4_2">
        <lane id=":J4_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="486.40,251.40 473.60,251.40" outlineShape="486.40,253.40 473.60,253.40 473.41,251.26 472.82,249.51 472.74,249.40 486.55,249.40"/>
    </edge>
    <edge id=":J4_2_c1" function="crossing" crossingEdges="J4_2_J4_1 J4_1_J4_2.L">
        <lane id=":J4_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="473.60,225.40 489.60,225.40" outlineShape="473.60,223.40 489.60,223.40 489.45,227.40 472.74,227.40 472.82,227.29 473.41,225.54"/>
    </edge>
    <edge id=":J4_2_c2" function="crossing" crossingEdges="J4_2_J3_2 J3_2_J4_2.L">
        <lane id=":J4_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="468.60,246.40 468.60,230.40" outlineShape="466.60,246.50 466.60,230.30 468.74,230.21 470.49,229.62 470.60,229.54 470.60,247.26 470.49,247.18 468.74,246.59"/>
    </edge>
    <edge id=":J4_2_w0" function="walkingarea">
        <lane id=":J4_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="466.60,246.40 466.60,248.90 471.10,253.40 473.60,253.40 473.41,251.26 472.82,249.51 471.85,248.15 470.49,247.18 468.74,246.59"/>
    </edge>
    <edge id=":J4_2_w1" function="walkingarea">
        <lane id=":J4_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="486.40,253.40 488.90,253.40 489.14,248.40 489.73,243.40 490.50,238.40 491.27,233.40 491.86,228.40 492.10,223.40 489.60,223.40 489.36,229.81 488.77,234.53 488.00,238.40 487.23,242.27 486.64,246.99"/>
    </edge>
    <edge id=":J4_2_w2" function="walkingarea">
        <lane id=":J4_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="473.60,223.40 471.10,223.40 466.60,227.90 466.60,230.40 468.74,230.21 470.49,229.62 471.85,228.65 472.82,227.29 473.41,225.54"/>
    </edge>
    <edge id=":J4_2_J3_2_bay_0" function="internal">
        <lane id=":J4_2_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="442.00,244.80 437.79,245.30 435.00,246.40 432.21,247.50 428.00,248.00"/>
        <lane id=":J4_2_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="442.00,241.60 437.79,242.10 435.00,243.20 432.21,244.30 428.00,244.80"/>
        <lane id=":J4_2_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="442.00,241.60 428.00,241.60"/>
    </edge>
    <edge id=":J4_2_J3_2_bay_w0" function="walkingarea">
        <lane id=":J4_2_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="428.00,249.60 428.00,252.10 442.00,248.90 442.00,246.40 438.97,246.64 436.77,247.23 435.00,248.00 433.23,248.77 431.03,249.36"/>
    </edge>
    <edge id=":J4_3_0" function="internal">
        <lane id=":J4_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="484.80,380.30 483.97,400.76"/>
        <lane id=":J4_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.35" width="3.20" shape="481.60,380.30 480.78,400.51"/>
    </edge>
    <edge id=":J4_3_2" function="internal">
        <lane id=":J4_3_2_0" index="0" disallow="pedestrian" speed="9.77" length="4.67" width="3.20" shape="481.60,380.30 480.70,384.89"/>
    </edge>
    <edge id=":J4_3_8" function="internal">
        <lane id=":J4_3_8_0" index="0" disallow="pedestrian" speed="9.77" length="16.99" width="3.20" shape="480.70,384.89 480.64,385.24 477.74,388.77 472.92,390.89 466.16,391.60"/>
    </edge>
    <edge id=":J4_3_3" function="internal">
        <lane id=":J4_3_3_0" index="0" disallow="pedestrian" speed="7.91" length="13.83" width="3.20" shape="466.16,388.40 470.12,387.89 472.94,386.37 474.64,383.84 475.20,380.30"/>
    </edge>
    <edge id=":J4_3_4" function="internal">
        <lane id=":J4_3_4_0" index="0" disallow="pedestrian" speed="9.56" length="21.93" width="3.20" shape="466.16,388.40 472.91,389.16 477.60,391.43 480.22,395.21 480.78,400.51"/>
    </edge>
    <edge id=":J4_3_5" function="internal">
        <lane id=":J4_3_5_0" index="0" disallow="pedestrian" speed="7.65" length="9.61" width="3.20" shape="474.40,400.01 474.13,396.33 472.67,393.70 470.16,392.21"/>
    </edge>
    <edge id=":J4_3_6" function="internal">
        <lane id=":J4_3_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="474.40,400.01 475.20,380.30"/>
        <lane id=":J4_3_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.85" width="3.20" shape="477.59,400.26 478.40,380.30"/>
    </edge>
    <edge id=":J4_3_9" function="internal">
        <lane id=":J4_3_9_0" index="0" disallow="pedestrian" speed="7.65" length="4.06" width="3.20" shape="470.16,392.21 470.01,392.13 466.16,391.60"/>
    </edge>
    <edge id=":J4_3_c0" function="crossing" crossingEdges="J4_3_J4_2 J4_2_J4_3">
        <lane id=":J4_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.60,382.30 486.40,382.30" outlineShape="473.60,380.30 486.40,380.30 486.40,384.30 472.46,384.30 472.77,383.91 473.39,382.29"/>
    </edge>
    <edge id=":J4_3_c1" function="crossing" crossingEdges="J4_3_J3_3 J3_3_J4_3">
        <lane id=":J4_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="468.16,393.20 468.16,386.80" outlineShape="466.16,393.20 466.16,386.80 468.44,386.62 470.16,386.12 470.16,394.00 468.34,393.39"/>
    </edge>
    <edge id=":J4_3_c2" function="crossing" crossingEdges="J4_3_J3_4 J3_4_J4_3">
        <lane id=":J4_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="485.72,398.89 472.96,397.89" outlineShape="485.56,400.89 472.80,399.88 472.76,397.84 472.30,396.17 472.05,395.81 485.88,396.90 485.56,400.89 488.05,401.09 488.90,380.30 486.40,380.30 486.40,384.30 485.88,396.90"/>
    </edge>
    <edge id=":J4_3_w0" function="walkingarea">
        <lane id=":J4_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.24" width="4.00" shape="485.88,396.90 485.56,400.89 488.05,401.09 488.90,380.30 486.40,380.30 486.40,384.30"/>
    </edge>
    <edge id=":J4_3_w1" function="walkingarea">
        <lane id=":J4_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.98" width="4.00" shape="473.60,380.30 471.10,380.30 466.16,384.80 466.16,386.80 468.44,386.62 470.29,386.08 471.74,385.17 472.77,383.91 473.39,382.29"/>
    </edge>
    <edge id=":J4_3_w2" function="walkingarea">
        <lane id=":J4_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.70" width="4.00" shape="466.16,393.20 466.16,395.20 470.31,399.69 472.80,399.88 472.76,397.84 472.30,396.17 471.40,394.87 470.08,393.94 468.34,393.39"/>
    </edge>
    <edge id=":RB_E_0" function="internal">
        <lane id=":RB_E_0_0" index="0" disallow="pedestrian" speed="8.53" length="12.10" width="3.20" shape="279.02,244.80 276.18,245.25 273.79,246.61 271.85,248.86 270.36,252.02"/>
        <lane id=":RB_E_0_1" index="1" disallow="pedestrian" speed="9.95" length="16.72" width="3.20" shape="279.02,241.60 275.12,242.23 271.84,244.11 269.16,247.25 267.10,251.65"/>
    </edge>
    <edge id=":RB_E_2" function="internal">
        <lane id=":RB_E_2_0" index="0" disallow="pedestrian" speed="8.53" length="7.89" width="3.20" shape="270.36,227.98 271.85,231.14 273.79,233.39 275.02,234.09"/>
        <lane id=":RB_E_2_1" index="1" disallow="pedestrian" speed="9.23" length="9.70" width="3.20" shape="270.36,227.98 272.27,232.54 274.35,235.79 275.02,236.38"/>
    </edge>
    <edge id=":RB_E_4" function="internal">
        <lane id=":RB_E_4_0" index="0" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="270.36,227.98 272.59,234.93 273.34,240.00 272.59,245.07 270.36,252.02"/>
        <lane id=":RB_E_4_1" index="1" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="267.10,228.35 269.26,235.08 269.98,240.00 269.26,244.92 267.10,251.65"/>
    </edge>
    <edge id=":RB_E_6" function="internal">
        <lane id=":RB_E_6_0" index="0" disallow="pedestrian" speed="8.53" length="4.21" width="3.20" shape="275.02,234.09 276.18,234.75 279.02,235.20"/>
        <lane id=":RB_E_6_1" index="1" disallow="pedestrian" speed="9.23" length="4.60" width="3.20" shape="275.02,236.38 276.60,237.75 279.02,238.40"/>
    </edge>
    <edge id=":RB_E_c0" function="crossing" crossingEdges="RB_E_J3_2 J3_2_RB_E">
        <lane id=":RB_E_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="277.02,233.60 277.02,246.40" outlineShape="279.02,233.50 279.02,246.50 277.43,246.57 276.00,247.08 275.02,247.74 275.02,232.26 276.00,232.92 277.43,233.43"/>
    </edge>
    <edge id=":RB_E_w0" function="walkingarea">
        <lane id=":RB_E_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="272.06,252.00 273.95,252.66 279.02,248.90 279.02,246.40 277.43,246.57 276.00,247.08 274.73,247.94 273.62,249.13 272.67,250.67"/>
    </edge>
    <edge id=":RB_E_w1" function="walkingarea">
        <lane id=":RB_E_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="279.02,233.60 279.02,231.10 273.95,227.34 272.06,228.00 272.67,229.33 273.62,230.87 274.73,232.06 276.00,232.92 277.43,233.43"/>
    </edge>
    <edge id=":RB_E_J3_2_bay_0" function="internal">
        <lane id=":RB_E_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="338.00,235.20 342.21,234.70 345.00,233.60 347.79,232.50 352.00,232.00"/>
        <lane id=":RB_E_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="338.00,238.40 342.21,237.90 345.00,236.80 347.79,235.70 352.00,235.20"/>
        <lane id=":RB_E_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="338.00,238.40 352.00,238.40"/>
    </edge>
    <edge id=":RB_E_J3_2_bay_w0" function="walkingarea">
        <lane id=":RB_E_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="352.00,230.40 352.00,227.90 338.00,231.10 338.00,233.60 341.03,233.36 343.23,232.77 345.00,232.00 346.77,231.23 348.97,230.64"/>
    </edge>
    <edge id=":RB_N_0" function="internal">
        <lane id=":RB_N_0_0" index="0" disallow="pedestrian" speed="8.53" length="12.10" width="3.20" shape="235.20,279.02 234.75,276.18 233.39,273.79 231.14,271.85 227.98,270.36"/>
        <lane id=":RB_N_0_1" index="1" disallow="pedestrian" speed="9.95" length="16.72" width="3.20" shape="238.40,279.02 237.77,275.12 235.89,271.84 232.75,269.16 228.35,267.10"/>
    </edge>
    <edge id=":RB_N_2" function="internal">
        <lane id=":RB_N_2_0" index="0" disallow="pedestrian" speed="8.53" length="7.89" width="3.20" shape="252.02,270.36 248.86,271.85 246.61,273.79 245.91,275.02"/>
        <lane id=":RB_N_2_1" index="1" disallow="pedestrian" speed="9.23" length="9.70" width="3.20" shape="252.02,270.36 247.46,272.27 244.21,274.35 243.62,275.02"/>
    </edge>
    <edge id=":RB_N_4" function="internal">
        <lane id=":RB_N_4_0" index="0" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="252.02,270.36 245.07,272.59 240.00,273.34 234.93,272.59 227.98,270.36"/>
        <lane id=":RB_N_4_1" index="1" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="251.65,267.10 244.92,269.26 240.00,269.98 235.08,269.26 228.35,267.10"/>
    </edge>
    <edge id=":RB_N_6" function="internal">
        <lane id=":RB_N_6_0" index="0" disallow="pedestrian" speed="8.53" length="4.21" width="3.20" shape="245.91,275.02 245.25,276.18 244.80,279.02"/>
        <lane id=":RB_N_6_1" index="1" disallow="pedestrian" speed="9.23" length="4.60" width="3.20" shape="243.62,275.02 242.25,276.60 241.60,279.02"/>
    </edge>
    <edge id=":RB_N_c0" function="crossing" crossingEdges="RB_N_J2_3 J2_3_RB_N">
        <lane id=":RB_N_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="246.40,277.02 233.60,277.02" outlineShape="246.50,279.02 233.50,279.02 233.43,277.43 232.92,276.00 232.26,275.02 247.74,275.02 247.08,276.00 246.57,277.43"/>
    </edge>
    <edge id=":RB_N_w0" function="walkingarea">
        <lane id=":RB_N_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="228.00,272.06 227.34,273.95 231.10,279.02 233.60,279.02 233.43,277.43 232.92,276.00 232.06,274.73 230.87,273.62 229.33,272.67"/>
    </edge>
    <edge id=":RB_N_w1" function="walkingarea">
        <lane id=":RB_N_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="246.40,279.02 248.90,279.02 252.66,273.95 252.00,272.06 250.67,272.67 249.13,273.62 247.94,274.73 247.08,276.00 246.57,277.43"/>
    </edge>
    <edge id=":RB_N_J2_3_bay_0" function="internal">
        <lane id=":RB_N_J2_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="244.80,338.00 245.30,342.21 246.40,345.00 247.50,347.79 248.00,352.00"/>
        <lane id=":RB_N_J2_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="241.60,338.00 242.10,342.21 243.20,345.00 244.30,347.79 244.80,352.00"/>
        <lane id=":RB_N_J2_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="241.60,338.00 241.60,352.00"/>
    </edge>
    <edge id=":RB_N_J2_3_bay_w0" function="walkingarea">
        <lane id=":RB_N_J2_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="249.60,352.00 252.10,352.00 248.90,338.00 246.40,338.00 246.64,341.03 247.23,343.23 248.00,345.00 248.77,346.77 249.36,348.97"/>
    </edge>
    <edge id=":RB_S_0" function="internal">
        <lane id=":RB_S_0_0" index="0" disallow="pedestrian" speed="8.53" length="12.10" width="3.20" shape="244.80,200.98 245.25,203.82 246.61,206.21 248.86,208.15 252.02,209.64"/>
        <lane id=":RB_S_0_1" index="1" disallow="pedestrian" speed="9.95" length="16.72" width="3.20" shape="241.60,200.98 242.23,204.88 244.11,208.16 247.25,210.84 251.65,212.90"/>
    </edge>
    <edge id=":RB_S_2" function="internal">
        <lane id=":RB_S_2_0" index="0" disallow="pedestrian" speed="8.53" length="7.89" width="3.20" shape="227.98,209.64 231.14,208.15 233.39,206.21 234.09,204.98"/>
        <lane id=":RB_S_2_1" index="1" disallow="pedestrian" speed="9.23" length="9.70" width="3.20" shape="227.98,209.64 232.54,207.73 235.79,205.65 236.38,204.98"/>
    </edge>
    <edge id=":RB_S_4" function="internal">
        <lane id=":RB_S_4_0" index="0" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="227.98,209.64 234.93,207.41 240.00,206.66 245.07,207.41 252.02,209.64"/>
        <lane id=":RB_S_4_1" index="1" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="228.35,212.90 235.08,210.74 240.00,210.02 244.92,210.74 251.65,212.90"/>
    </edge>
    <edge id=":RB_S_6" function="internal">
        <lane id=":RB_S_6_0" index="0" disallow="pedestrian" speed="8.53" length="4.21" width="3.20" shape="234.09,204.98 234.75,203.82 235.20,200.98"/>
        <lane id=":RB_S_6_1" index="1" disallow="pedestrian" speed="9.23" length="4.60" width="3.20" shape="236.38,204.98 237.75,203.40 238.40,200.98"/>
    </edge>
    <edge id=":RB_S_c0" function="crossing" crossingEdges="RB_S_J2_1 J2_1_RB_S">
        <lane id=":RB_S_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="233.60,202.98 246.40,202.98" outlineShape="233.50,200.98 246.50,200.98 246.57,202.57 247.08,204.00 247.74,204.98 232.26,204.98 233.40,200.98 231.10,200.98 227.34,206.05 228.00,207.94 229.33,207.33 230.87,206.38 232.06,205.27 232.26,204.98"/>
    </edge>
    <edge id=":RB_S_w0" function="walkingarea">
        <lane id=":RB_S_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="252.00,207.94 252.66,206.05 248.90,200.98 246.40,200.98 246.57,202.57 247.08,204.00 247.94,205.27 249.13,206.38 250.67,207.33"/>
    </edge>
    <edge id=":RB_S_w1" function="walkingarea">
        <lane id=":RB_S_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="233.60,200.98 231.10,200.98 227.34,206.05 228.00,207.94 229.33,207.33 230.87,206.38 232.06,205.27 232.92,204.00 233.43,202.57"/>
    </edge>
    <edge id=":RB_S_J2_1_bay_0" function="internal">
        <lane id=":RB_S_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="235.20,142.00 234.70,137.79 233.60,135.00 232.50,132.21 232.00,128.00"/>
        <lane id=":RB_S_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="238.40,142.00 237.90,137.79 236.80,135.00 235.70,132.21 235.20,128.00"/>
        <lane id=":RB_S_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="238.40,142.00 238.40,128.00"/>
    </edge>
    <edge id=":RB_S_J2_1_bay_w0" function="walkingarea">
        <lane id=":RB_S_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="230.40,128.00 227.90,128.00 231.10,142.00 233.60,142.00 233.36,138.97 232.77,136.77 232.00,135.00 231.23,133.23 230.64,131.03"/>
    </edge>
    <edge id=":RB_W_0" function="internal">
        <lane id=":RB_W_0_0" index="0" disallow="pedestrian" speed="8.53" length="7.89" width="3.20" shape="209.64,252.02 208.15,248.86 206.21,246.61 204.98,245.91"/>
        <lane id=":RB_W_0_1" index="1" disallow="pedestrian" speed="9.23" length="9.70" width="3.20" shape="209.64,252.02 207.73,247.46 205.65,244.21 204.98,243.62"/>
    </edge>
    <edge id=":RB_W_2" function="internal">
        <lane id=":RB_W_2_0" index="0" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="209.64,252.02 207.41,245.07 206.66,240.00 207.41,234.93 209.64,227.98"/>
        <lane id=":RB_W_2_1" index="1" disallow="pedestrian" speed="8.33" length="24.47" width="3.20" shape="212.90,251.65 210.74,244.92 210.02,240.00 210.74,235.08 212.90,228.35"/>
    </edge>
    <edge id=":RB_W_6" function="internal">
        <lane id=":RB_W_6_0" index="0" disallow="pedestrian" speed="8.53" length="4.21" width="3.20" shape="204.98,245.91 203.82,245.25 200.98,244.80"/>
        <lane id=":RB_W_6_1" index="1" disallow="pedestrian" speed="9.23" length="4.60" width="3.20" shape="204.98,243.62 203.40,242.25 200.98,241.60"/>
    </edge>
    <edge id=":RB_W_4" function="internal">
        <lane id=":RB_W_4_0" index="0" disallow="pedestrian" speed="8.53" length="12.10" width="3.20" shape="200.98,235.20 203.82,234.75 206.21,233.39 208.15,231.14 209.64,227.98"/>
        <lane id=":RB_W_4_1" index="1" disallow="pedestrian" speed="9.95" length="16.72" width="3.20" shape="200.98,238.40 204.88,237.77 208.16,235.89 210.84,232.75 212.90,228.35"/>
    </edge>
    <edge id=":RB_W_c0" function="crossing" crossingEdges="RB_W_J1_2 J1_2_RB_W">
        <lane id=":RB_W_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="202.98,246.40 202.98,233.60" outlineShape="200.98,246.50 200.98,233.50 202.57,233.43 204.00,232.92 204.98,232.26 204.98,247.74 200.98,246.60 200.98,248.90 206.05,252.66 207.94,252.00 207.33,250.67 206.38,249.13 205.27,247.94 204.98,247.74"/>
    </edge>
    <edge id=":RB_W_w0" function="walkingarea">
        <lane id=":RB_W_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="200.98,246.40 200.98,248.90 206.05,252.66 207.94,252.00 207.33,250.67 206.38,249.13 205.27,247.94 204.00,247.08 202.57,246.57"/>
    </edge>
    <edge id=":RB_W_w1" function="walkingarea">
        <lane id=":RB_W_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="207.94,228.00 206.05,227.34 200.98,231.10 200.98,233.60 202.57,233.43 204.00,232.92 205.27,232.06 206.38,230.87 207.33,229.33"/>
    </edge>
    <edge id=":RB_W_J1_2_bay_0" function="internal">
        <lane id=":RB_W_J1_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="142.00,244.80 137.79,245.30 135.00,246.40 132.21,247.50 128.00,248.00"/>
        <lane id=":RB_W_J1_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="142.00,241.60 137.79,242.10 135.00,243.20 132.21,244.30 128.00,244.80"/>
        <lane id=":RB_W_J1_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="142.00,241.60 128.00,241.60"/>
    </edge>
    <edge id=":RB_W_J1_2_bay_w0" function="walkingarea">
        <lane id=":RB_W_J1_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="128.00,249.60 128.00,252.10 142.00,248.90 142.00,246.40 138.97,246.64 136.77,247.23 135.00,248.00 133.23,248.77 131.03,249.36"/>
    </edge>

    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" priority="4" type="arterial">
        <lane id="J0_1_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="7.65,99.70 7.65,226.60"/>
        <lane id="J0_1_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="4.80,99.70 4.80,226.60"/>
        <lane id="J0_1_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="1.60,99.70 1.60,226.60"/>
    </edge>
    <edge id="J0_1_J1_0" from="J0_1" to="J1_0" name="Ring" priority="4" type="arterial" shape="0.00,90.00 1.11,75.92 4.40,62.19 9.81,49.14 17.19,37.10 26.36,26.36 37.10,17.19 49.14,9.81 62.19,4.40 75.92,1.11 90.00,0.00">
        <lane id="J0_1_J1_0_0" index="0" allow="pedestrian" speed="13.89" length="127.02" width="2.50" shape="-6.81,79.01 -6.47,74.72 -2.90,59.82 2.97,45.65 10.98,32.59 20.93,20.93 32.59,10.98 45.65,2.97 59.82,-2.90 74.72,-6.47 79.01,-6.81"/>
        <lane id="J0_1_J1_0_1" index="1" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="-3.97,79.24 -3.65,75.17 -0.18,60.70 5.52,46.95 13.29,34.27 22.96,22.96 34.27,13.29 46.95,5.52 60.70,-0.18 75.17,-3.65 79.24,-3.97"/>
        <lane id="J0_1_J1_0_2" index="2" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="-0.78,79.49 -0.48,75.67 2.87,61.69 8.38,48.41 15.89,36.16 25.23,25.23 36.16,15.89 48.41,8.38 61.69,2.87 75.67,-0.48 79.49,-0.78"/>
    </edge>
    <edge id="J0_1_J1_1" from="J0_1" to="J1_1" priority="2" type="side">
        <lane id="J0_1_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="13.84,85.80 79.80,85.80"/>
        <lane id="J0_1_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="13.84,88.40 79.80,88.40"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_1" priority="4" type="arterial">
        <lane id="J0_2_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="-7.65,226.60 -7.65,99.70"/>
        <lane id="J0_2_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="-4.80,226.60 -4.80,99.70"/>
        <lane id="J0_2_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="-1.60,226.60 -1.60,99.70"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" priority="4" type="arterial">
        <lane id="J0_2_J0_3_0" index="0" allow="pedestrian" speed="13.89" length="123.70" width="2.50" shape="7.65,256.60 7.65,380.30"/>
        <lane id="J0_2_J0_3_1" index="1" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="4.80,256.60 4.80,380.30"/>
        <lane id="J0_2_J0_3_2" index="2" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="1.60,256.60 1.60,380.30"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J0_2_J1_2_bay" priority="4" type="arterial">
        <lane id="J0_2_J1_2_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="13.40,232.35 38.00,232.35"/>
        <lane id="J0_2_J1_2_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="13.40,235.20 38.00,235.20"/>
        <lane id="J0_2_J1_2_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="13.40,238.40 38.00,238.40"/>
    </edge>
    <edge id="J0_2_J1_2.L" from="J0_2_J1_2_bay" to="J1_2" priority="4" type="arterial">
        <lane id="J0_2_J1_2.L_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="52.00,229.15 80.30,229.15"/>
        <lane id="J0_2_J1_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="52.00,232.00 80.30,232.00"/>
        <lane id="J0_2_J1_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="52.00,235.20 80.30,235.20"/>
        <lane id="J0_2_J1_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="52.00,238.40 80.30,238.40"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_3_J0_2_bay" priority="4" type="arterial">
        <lane id="J0_3_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="88.30" width="2.50" shape="-7.65,380.30 -7.65,292.00"/>
        <lane id="J0_3_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="-4.80,380.30 -4.80,292.00"/>
        <lane id="J0_3_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="-1.60,380.30 -1.60,292.00"/>
    </edge>
    <edge id="J0_3_J0_2.L" from="J0_3_J0_2_bay" to="J0_2" priority="4" type="arterial">
        <lane id="J0_3_J0_2.L_0" index="0" allow="pedestrian" speed="13.89" length="21.40" width="2.50" shape="-10.85,278.00 -10.85,256.60"/>
        <lane id="J0_3_J0_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="-8.00,278.00 -8.00,256.60"/>
        <lane id="J0_3_J0_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="-4.80,278.00 -4.80,256.60"/>
        <lane id="J0_3_J0_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="-1.60,278.00 -1.60,256.60"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" priority="2" type="side">
        <lane id="J0_3_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="13.84,385.80 79.80,385.80"/>
        <lane id="J0_3_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="13.84,388.40 79.80,388.40"/>
    </edge>
    <edge id="J0_3_J1_4" from="J0_3" to="J1_4" name="Ring" priority="4" type="arterial" shape="0.00,390.00 1.11,404.08 4.40,417.81 9.81,430.86 17.19,442.90 26.36,453.64 37.10,462.81 49.14,470.19 62.19,475.60 75.92,478.89 90.00,480.00">
        <lane id="J0_3_J1_4_0" index="0" allow="pedestrian" speed="13.89" length="113.76" width="2.50" shape="8.45,399.78 8.69,402.88 11.70,415.44 16.65,427.37 23.40,438.39 31.79,448.21 41.61,456.60 52.63,463.35 64.56,468.30 77.12,471.31 80.22,471.55"/>
        <lane id="J0_3_J1_4_1" index="1" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="5.60,400.01 5.87,403.33 8.98,416.32 14.10,428.67 21.09,440.07 29.76,450.24 39.93,458.91 51.33,465.90 63.68,471.02 76.67,474.13 79.99,474.40"/>
        <lane id="J0_3_J1_4_2" index="2" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="2.41,400.26 2.70,403.83 5.93,417.31 11.24,430.13 18.49,441.96 27.49,452.51 38.04,461.51 49.87,468.76 62.69,474.07 76.17,477.30 79.74,477.59"/>
    </edge>
    <edge id="J1_0_J0_1" from="J1_0" to="J0_1" name="Ring" priority="4" type="arterial" shape="90.00,0.00 75.92,1.11 62.19,4.40 49.14,9.81 37.10,17.19 26.36,26.36 17.19,37.10 9.81,49.14 4.40,62.19 1.11,75.92 0.00,90.00">
        <lane id="J1_0_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="113.76" width="2.50" shape="80.22,8.45 77.12,8.69 64.56,11.70 52.63,16.65 41.61,23.40 31.79,31.79 23.40,41.61 16.65,52.63 11.70,64.56 8.69,77.12 8.45,80.22"/>
        <lane id="J1_0_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="79.99,5.60 76.67,5.87 63.68,8.98 51.33,14.10 39.93,21.09 29.76,29.76 21.09,39.93 14.10,51.33 8.98,63.68 5.87,76.67 5.60,79.99"/>
        <lane id="J1_0_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="79.74,2.41 76.17,2.70 62.69,5.93 49.87,11.24 38.04,18.49 27.49,27.49 18.49,38.04 11.24,49.87 5.93,62.69 2.70,76.17 2.41,79.74"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" priority="2" type="side">
        <lane id="J1_0_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="94.20,13.84 94.20,79.80"/>
        <lane id="J1_0_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="91.60,13.84 91.60,79.80"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J1_0_J2_0_bay" priority="4" type="arterial">
        <lane id="J1_0_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="88.30" width="2.50" shape="99.70,-7.65 188.00,-7.65"/>
        <lane id="J1_0_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="99.70,-4.80 188.00,-4.80"/>
        <lane id="J1_0_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="99.70,-1.60 188.00,-1.60"/>
    </edge>
    <edge id="J1_0_J2_0.L" from="J1_0_J2_0_bay" to="J2_0" priority="4" type="arterial">
        <lane id="J1_0_J2_0.L_0" index="0" allow="pedestrian" speed="13.89" length="21.40" width="2.50" shape="202.00,-10.85 223.40,-10.85"/>
        <lane id="J1_0_J2_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="202.00,-8.00 223.40,-8.00"/>
        <lane id="J1_0_J2_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="202.00,-4.80 223.40,-4.80"/>
        <lane id="J1_0_J2_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="202.00,-1.60 223.40,-1.60"/>
    </edge>
    <edge id="J1_1_J0_1" from="J1_1" to="J0_1" priority="2" type="side">
        <lane id="J1_1_J0_1_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="79.80,94.20 13.84,94.20"/>
        <lane id="J1_1_J0_1_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="79.80,91.60 13.84,91.60"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" priority="2" type="side">
        <lane id="J1_1_J1_0_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="85.80,79.80 85.80,13.84"/>
        <lane id="J1_1_J1_0_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="88.40,79.80 88.40,13.84"/>
    </edge>
    <edge id="J1_1_J1_2" from="J1_1" to="J1_2" priority="2" type="side">
        <lane id="J1_1_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="94.20,100.20 94.20,223.40"/>
        <lane id="J1_1_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="91.60,100.20 91.60,223.40"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J2_1" priority="2" type="side">
        <lane id="J1_1_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="100.20,85.80 223.40,85.80"/>
        <lane id="J1_1_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="100.20,88.40 223.40,88.40"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J1_2_J0_2_bay" priority="4" type="arterial">
        <lane id="J1_2_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="80.30,247.65 52.00,247.65"/>
        <lane id="J1_2_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="80.30,244.80 52.00,244.80"/>
        <lane id="J1_2_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="80.30,241.60 52.00,241.60"/>
    </edge>
    <edge id="J1_2_J0_2.L" from="J1_2_J0_2_bay" to="J0_2" priority="4" type="arterial">
        <lane id="J1_2_J0_2.L_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="38.00,250.85 13.40,250.85"/>
        <lane id="J1_2_J0_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="38.00,248.00 13.40,248.00"/>
        <lane id="J1_2_J0_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="38.00,244.80 13.40,244.80"/>
        <lane id="J1_2_J0_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="38.00,241.60 13.40,241.60"/>
    </edge>
    <edge id="J1_2_J1_1" from="J1_2" to="J1_1" priority="2" type="side">
        <lane id="J1_2_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="85.80,223.40 85.80,100.20"/>
        <lane id="J1_2_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="88.40,223.40 88.40,100.20"/>
    </edge>
    <edge id="J1_2_J1_3" from="J1_2" to="J1_3" priority="2" type="side">
        <lane id="J1_2_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="94.20,256.60 94.20,379.80"/>
        <lane id="J1_2_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="91.60,256.60 91.60,379.80"/>
    </edge>
    <edge id="J1_2_RB_W" from="J1_2" to="RB_W" priority="4" type="arterial">
        <lane id="J1_2_RB_W_0" index="0" allow="pedestrian" speed="13.89" length="101.28" width="2.50" shape="99.70,232.35 200.98,232.35"/>
        <lane id="J1_2_RB_W_1" index="1" disallow="pedestrian" speed="13.89" length="101.28" width="3.20" shape="99.70,235.20 200.98,235.20"/>
        <lane id="J1_2_RB_W_2" index="2" disallow="pedestrian" speed="13.89" length="101.28" width="3.20" shape="99.70,238.40 200.98,238.40"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" priority="2" type="side">
        <lane id="J1_3_J0_3_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="79.80,394.20 13.84,394.20"/>
        <lane id="J1_3_J0_3_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="79.80,391.60 13.84,391.60"/>
    </edge>
    <edge id="J1_3_J1_2" from="J1_3" to="J1_2" priority="2" type="side">
        <lane id="J1_3_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="85.80,379.80 85.80,256.60"/>
        <lane id="J1_3_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="88.40,379.80 88.40,256.60"/>
    </edge>
    <edge id="J1_3_J1_4" from="J1_3" to="J1_4" priority="2" type="side">
        <lane id="J1_3_J1_4_0" index="0" allow="pedestrian" speed="8.33" length="61.01" width="2.00" shape="94.20,405.15 94.20,466.16"/>
        <lane id="J1_3_J1_4_1" index="1" disallow="pedestrian" speed="8.33" length="61.01" width="3.20" shape="91.60,405.15 91.60,466.16"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" priority="2" type="side" shape="90.00,390.00 102.50,399.00 115.00,405.59 127.50,408.00 140.00,405.59 152.50,399.00 165.00,390.00 177.50,381.00 190.00,374.41 202.50,372.00 215.00,374.41 227.50,381.00 240.00,390.00">
        <lane id="J1_3_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="134.69" width="2.00" shape="104.75,395.44 116.41,401.58 127.50,403.72 138.59,401.58 150.28,395.42 162.55,386.59 175.28,377.42 188.59,370.40 202.50,367.72 216.41,370.40 226.61,375.78"/>
        <lane id="J1_3_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="134.69" width="3.20" shape="103.23,397.55 103.34,397.64 115.54,404.06 127.50,406.37 139.46,404.06 151.66,397.64 164.07,388.70 176.66,379.64 189.46,372.88 202.50,370.37 215.54,372.88 225.07,377.91"/>
    </edge>
    <edge id="J1_4_J0_3" from="J1_4" to="J0_3" name="Ring" priority="4" type="arterial" shape="90.00,480.00 75.92,478.89 62.19,475.60 49.14,470.19 37.10,462.81 26.36,453.64 17.19,442.90 9.81,430.86 4.40,417.81 1.11,404.08 0.00,390.00">
        <lane id="J1_4_J0_3_0" index="0" allow="pedestrian" speed="13.89" length="127.02" width="2.50" shape="79.01,486.81 74.72,486.47 59.82,482.90 45.65,477.03 32.59,469.02 20.93,459.07 10.98,447.41 2.97,434.35 -2.90,420.18 -6.47,405.28 -6.81,400.99"/>
        <lane id="J1_4_J0_3_1" index="1" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="79.24,483.97 75.17,483.65 60.70,480.18 46.95,474.48 34.27,466.71 22.96,457.04 13.29,445.73 5.52,433.05 -0.18,419.30 -3.65,404.83 -3.97,400.76"/>
        <lane id="J1_4_J0_3_2" index="2" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="79.49,480.78 75.67,480.48 61.69,477.13 48.41,471.62 36.16,464.11 25.23,454.77 15.89,443.84 8.38,431.59 2.87,418.31 -0.48,404.33 -0.78,400.51"/>
    </edge>
    <edge id="J1_4_J1_3" from="J1_4" to="J1_3" priority="2" type="side">
        <lane id="J1_4_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="61.01" width="2.00" shape="85.80,466.16 85.80,405.15"/>
        <lane id="J1_4_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="61.01" width="3.20" shape="88.40,466.16 88.40,405.15"/>
    </edge>
    <edge id="J1_4_J2_4" from="J1_4" to="J2_4" priority="4" type="arterial">
        <lane id="J1_4_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="99.70,472.35 226.60,472.35"/>
        <lane id="J1_4_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="99.70,475.20 226.60,475.20"/>
        <lane id="J1_4_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="99.70,478.40 226.60,478.40"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" priority="4" type="arterial">
        <lane id="J2_0_J1_0_0" index="0" allow="pedestrian" speed="13.89" length="123.70" width="2.50" shape="223.40,7.65 99.70,7.65"/>
        <lane id="J2_0_J1_0_1" index="1" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="223.40,4.80 99.70,4.80"/>
        <lane id="J2_0_J1_0_2" index="2" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="223.40,1.60 99.70,1.60"/>
    </edge>
    <edge id="J2_0_J2_1" from="J2_0" to="J2_0_J2_1_bay" priority="4" type="arterial">
        <lane id="J2_0_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="247.65,13.40 247.65,38.00"/>
        <lane id="J2_0_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="244.80,13.40 244.80,38.00"/>
        <lane id="J2_0_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="241.60,13.40 241.60,38.00"/>
    </edge>
    <edge id="J2_0_J2_1.L" from="J2_0_J2_1_bay" to="J2_1" priority="4" type="arterial">
        <lane id="J2_0_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="250.85,52.00 250.85,80.30"/>
        <lane id="J2_0_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="248.00,52.00 248.00,80.30"/>
        <lane id="J2_0_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="244.80,52.00 244.80,80.30"/>
        <lane id="J2_0_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="241.60,52.00 241.60,80.30"/>
    </edge>
    <edge id="J2_0_J3_0" from="J2_0" to="J3_0" priority="4" type="arterial">
        <lane id="J2_0_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="253.40,-7.65 380.30,-7.65"/>
        <lane id="J2_0_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="253.40,-4.80 380.30,-4.80"/>
        <lane id="J2_0_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="253.40,-1.60 380.30,-1.60"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J1_1" priority="2" type="side">
        <lane id="J2_1_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="223.40,94.20 100.20,94.20"/>
        <lane id="J2_1_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="223.40,91.60 100.20,91.60"/>
    </edge>
    <edge id="J2_1_J2_0" from="J2_1" to="J2_1_J2_0_bay" priority="4" type="arterial">
        <lane id="J2_1_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="232.35,80.30 232.35,52.00"/>
        <lane id="J2_1_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="235.20,80.30 235.20,52.00"/>
        <lane id="J2_1_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="238.40,80.30 238.40,52.00"/>
    </edge>
    <edge id="J2_1_J2_0.L" from="J2_1_J2_0_bay" to="J2_0" priority="4" type="arterial">
        <lane id="J2_1_J2_0.L_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="229.15,38.00 229.15,13.40"/>
        <lane id="J2_1_J2_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="232.00,38.00 232.00,13.40"/>
        <lane id="J2_1_J2_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="235.20,38.00 235.20,13.40"/>
        <lane id="J2_1_J2_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="238.40,38.00 238.40,13.40"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" priority="2" type="side">
        <lane id="J2_1_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="256.60,85.80 379.80,85.80"/>
        <lane id="J2_1_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="256.60,88.40 379.80,88.40"/>
    </edge>
    <edge id="J2_1_RB_S" from="J2_1" to="RB_S" priority="4" type="arterial">
        <lane id="J2_1_RB_S_0" index="0" allow="pedestrian" speed="13.89" length="101.28" width="2.50" shape="247.65,99.70 247.65,200.98"/>
        <lane id="J2_1_RB_S_1" index="1" disallow="pedestrian" speed="13.89" length="101.28" width="3.20" shape="244.80,99.70 244.80,200.98"/>
        <lane id="J2_1_RB_S_2" index="2" disallow="pedestrian" speed="13.89" length="101.28" width="3.20" shape="241.60,99.70 241.60,200.98"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" priority="2" type="side" shape="240.00,390.00 227.50,381.00 215.00,374.41 202.50,372.00 190.00,374.41 177.50,381.00 165.00,390.00 152.50,399.00 140.00,405.59 127.50,408.00 115.00,405.59 102.50,399.00 90.00,390.00">
        <lane id="J2_3_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="134.69" width="2.00" shape="221.66,382.67 213.59,378.42 202.50,376.28 191.41,378.42 179.72,384.58 167.45,393.41 154.72,402.58 141.41,409.60 127.50,412.28 113.59,409.60 100.28,402.58 99.84,402.26"/>
        <lane id="J2_3_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="134.69" width="3.20" shape="223.19,380.54 214.46,375.94 202.50,373.63 190.54,375.94 178.34,382.36 165.93,391.30 153.34,400.36 140.54,407.12 127.50,409.63 114.46,407.12 101.66,400.36 101.36,400.15"/>
    </edge>
    <edge id="J2_3_J2_4" from="J2_3" to="J2_3_J2_4_bay" priority="4" type="arterial">
        <lane id="J2_3_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="247.65,399.70 247.65,428.00"/>
        <lane id="J2_3_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="244.80,399.70 244.80,428.00"/>
        <lane id="J2_3_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="241.60,399.70 241.60,428.00"/>
    </edge>
    <edge id="J2_3_J2_4.L" from="J2_3_J2_4_bay" to="J2_4" priority="4" type="arterial">
        <lane id="J2_3_J2_4.L_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="250.85,442.00 250.85,466.60"/>
        <lane id="J2_3_J2_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="248.00,442.00 248.00,466.60"/>
        <lane id="J2_3_J2_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="244.80,442.00 244.80,466.60"/>
        <lane id="J2_3_J2_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="241.60,442.00 241.60,466.60"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" priority="2" type="side">
        <lane id="J2_3_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="256.60,385.80 379.80,385.80"/>
        <lane id="J2_3_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="256.60,388.40 379.80,388.40"/>
    </edge>
    <edge id="J2_3_RB_N" from="J2_3" to="RB_N" priority="4" type="arterial">
        <lane id="J2_3_RB_N_0" index="0" allow="pedestrian" speed="13.89" length="93.66" width="2.50" shape="232.35,372.68 232.35,279.02"/>
        <lane id="J2_3_RB_N_1" index="1" disallow="pedestrian" speed="13.89" length="93.66" width="3.20" shape="235.20,372.68 235.20,279.02"/>
        <lane id="J2_3_RB_N_2" index="2" disallow="pedestrian" speed="13.89" length="93.66" width="3.20" shape="238.40,372.68 238.40,279.02"/>
    </edge>
    <edge id="J2_4_J1_4" from="J2_4" to="J1_4" priority="4" type="arterial">
        <lane id="J2_4_J1_4_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="226.60,487.65 99.70,487.65"/>
        <lane id="J2_4_J1_4_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="226.60,484.80 99.70,484.80"/>
        <lane id="J2_4_J1_4_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="226.60,481.60 99.70,481.60"/>
    </edge>
    <edge id="J2_4_J2_3" from="J2_4" to="J2_4_J2_3_bay" priority="4" type="arterial">
        <lane id="J2_4_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="232.35,466.60 232.35,442.00"/>
        <lane id="J2_4_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="235.20,466.60 235.20,442.00"/>
        <lane id="J2_4_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="238.40,466.60 238.40,442.00"/>
    </edge>
    <edge id="J2_4_J2_3.L" from="J2_4_J2_3_bay" to="J2_3" priority="4" type="arterial">
        <lane id="J2_4_J2_3.L_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="229.15,428.00 229.15,399.70"/>
        <lane id="J2_4_J2_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="232.00,428.00 232.00,399.70"/>
        <lane id="J2_4_J2_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="235.20,428.00 235.20,399.70"/>
        <lane id="J2_4_J2_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="238.40,428.00 238.40,399.70"/>
    </edge>
    <edge id="J2_4_J3_4" from="J2_4" to="J3_4" priority="4" type="arterial">
        <lane id="J2_4_J3_4_0" index="0" allow="pedestrian" speed="13.89" length="123.70" width="2.50" shape="256.60,472.35 380.30,472.35"/>
        <lane id="J2_4_J3_4_1" index="1" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="256.60,475.20 380.30,475.20"/>
        <lane id="J2_4_J3_4_2" index="2" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="256.60,478.40 380.30,478.40"/>
    </edge>
    <edge id="J3_0_J2_0" from="J3_0" to="J2_0" priority="4" type="arterial">
        <lane id="J3_0_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="380.30,7.65 253.40,7.65"/>
        <lane id="J3_0_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="380.30,4.80 253.40,4.80"/>
        <lane id="J3_0_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="380.30,1.60 253.40,1.60"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_1" priority="2" type="side">
        <lane id="J3_0_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="394.20,13.84 394.20,79.80"/>
        <lane id="J3_0_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="391.60,13.84 391.60,79.80"/>
    </edge>
    <edge id="J3_0_J4_1" from="J3_0" to="J4_1" name="Ring" priority="4" type="arterial" shape="390.00,0.00 404.08,1.11 417.81,4.40 430.86,9.81 442.90,17.19 453.64,26.36 462.81,37.10 470.19,49.14 475.60,62.19 478.89,75.92 480.00,90.00">
        <lane id="J3_0_J4_1_0" index="0" allow="pedestrian" speed="13.89" length="127.02" width="2.50" shape="400.99,-6.81 405.28,-6.47 420.18,-2.90 434.35,2.97 447.41,10.98 459.07,20.93 469.02,32.59 477.03,45.65 482.90,59.82 486.47,74.72 486.81,79.01"/>
        <lane id="J3_0_J4_1_1" index="1" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="400.76,-3.97 404.83,-3.65 419.30,-0.18 433.05,5.52 445.73,13.29 457.04,22.96 466.71,34.27 474.48,46.95 480.18,60.70 483.65,75.17 483.97,79.24"/>
        <lane id="J3_0_J4_1_2" index="2" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="400.51,-0.78 404.33,-0.48 418.31,2.87 431.59,8.38 443.84,15.89 454.77,25.23 464.11,36.16 471.62,48.41 477.13,61.69 480.48,75.67 480.78,79.49"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" priority="2" type="side">
        <lane id="J3_1_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="379.80,94.20 256.60,94.20"/>
        <lane id="J3_1_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="379.80,91.60 256.60,91.60"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_0" priority="2" type="side">
        <lane id="J3_1_J3_0_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="385.80,79.80 385.80,13.84"/>
        <lane id="J3_1_J3_0_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="388.40,79.80 388.40,13.84"/>
    </edge>
    <edge id="J3_1_J3_2" from="J3_1" to="J3_2" priority="2" type="side" shape="390.00,90.00 399.00,102.50 405.59,115.00 408.00,127.50 405.59,140.00 399.00,152.50 390.00,165.00 381.00,177.50 374.41,190.00 372.00,202.50 374.41,215.00 381.00,227.50 390.00,240.00">
        <lane id="J3_1_J3_2_0" index="0" allow="pedestrian" speed="8.33" length="130.99" width="2.00" shape="402.26,99.84 402.58,100.28 409.60,113.59 412.28,127.50 409.60,141.41 402.58,154.72 393.41,167.45 384.58,179.72 378.42,191.41 376.28,202.50 378.42,213.59 380.94,218.38"/>
        <lane id="J3_1_J3_2_1" index="1" disallow="pedestrian" speed="8.33" length="130.99" width="3.20" shape="400.15,101.36 400.36,101.66 407.12,114.46 409.63,127.50 407.12,140.54 400.36,153.34 391.30,165.93 382.36,178.34 375.94,190.54 373.63,202.50 375.94,214.46 378.81,219.91"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" priority="2" type="side">
        <lane id="J3_1_J4_1_0" index="0" allow="pedestrian" speed="8.33" length="61.01" width="2.00" shape="405.15,85.80 466.16,85.80"/>
        <lane id="J3_1_J4_1_1" index="1" disallow="pedestrian" speed="8.33" length="61.01" width="3.20" shape="405.15,88.40 466.16,88.40"/>
    </edge>
    <edge id="J3_2_J3_1" from="J3_2" to="J3_1" priority="2" type="side" shape="390.00,240.00 381.00,227.50 374.41,215.00 372.00,202.50 374.41,190.00 381.00,177.50 390.00,165.00 399.00,152.50 405.59,140.00 408.00,127.50 405.59,115.00 399.00,102.50 390.00,90.00">
        <lane id="J3_2_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="130.99" width="2.00" shape="374.05,223.33 370.40,216.41 367.72,202.50 370.40,188.59 377.42,175.28 386.59,162.55 395.42,150.28 401.58,138.59 403.72,127.50 401.58,116.41 395.44,104.75"/>
        <lane id="J3_2_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="130.99" width="3.20" shape="376.18,221.80 372.88,215.54 370.37,202.50 372.88,189.46 379.64,176.66 388.70,164.07 397.64,151.66 404.06,139.46 406.37,127.50 404.06,115.54 397.64,103.34 397.55,103.23"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_3" priority="2" type="side">
        <lane id="J3_2_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="394.20,256.60 394.20,379.80"/>
        <lane id="J3_2_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="391.60,256.60 391.60,379.80"/>
    </edge>
    <edge id="J3_2_J4_2" from="J3_2" to="J3_2_J4_2_bay" priority="4" type="arterial">
        <lane id="J3_2_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="399.70,232.35 428.00,232.35"/>
        <lane id="J3_2_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="399.70,235.20 428.00,235.20"/>
        <lane id="J3_2_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="399.70,238.40 428.00,238.40"/>
    </edge>
    <edge id="J3_2_J4_2.L" from="J3_2_J4_2_bay" to="J4_2" priority="4" type="arterial">
        <lane id="J3_2_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="442.00,229.15 466.60,229.15"/>
        <lane id="J3_2_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="442.00,232.00 466.60,232.00"/>
        <lane id="J3_2_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="442.00,235.20 466.60,235.20"/>
        <lane id="J3_2_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="442.00,238.40 466.60,238.40"/>
    </edge>
    <edge id="J3_2_RB_E" from="J3_2" to="RB_E" priority="4" type="arterial">
        <lane id="J3_2_RB_E_0" index="0" allow="pedestrian" speed="13.89" length="91.81" width="2.50" shape="370.83,247.65 279.02,247.65"/>
        <lane id="J3_2_RB_E_1" index="1" disallow="pedestrian" speed="13.89" length="91.81" width="3.20" shape="370.83,244.80 279.02,244.80"/>
        <lane id="J3_2_RB_E_2" index="2" disallow="pedestrian" speed="13.89" length="91.81" width="3.20" shape="370.83,241.60 279.02,241.60"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" priority="2" type="side">
        <lane id="J3_3_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="379.80,394.20 256.60,394.20"/>
        <lane id="J3_3_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="379.80,391.60 256.60,391.60"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_2" priority="2" type="side">
        <lane id="J3_3_J3_2_0" index="0" allow="pedestrian" speed="8.33" length="123.20" width="2.00" shape="385.80,379.80 385.80,256.60"/>
        <lane id="J3_3_J3_2_1" index="1" disallow="pedestrian" speed="8.33" length="123.20" width="3.20" shape="388.40,379.80 388.40,256.60"/>
    </edge>
    <edge id="J3_3_J3_4" from="J3_3" to="J3_4" priority="2" type="side">
        <lane id="J3_3_J3_4_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="394.20,400.20 394.20,466.16"/>
        <lane id="J3_3_J3_4_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="391.60,400.20 391.60,466.16"/>
    </edge>
    <edge id="J3_3_J4_3" from="J3_3" to="J4_3" priority="2" type="side">
        <lane id="J3_3_J4_3_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="400.20,385.80 466.16,385.80"/>
        <lane id="J3_3_J4_3_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="400.20,388.40 466.16,388.40"/>
    </edge>
    <edge id="J3_4_J2_4" from="J3_4" to="J3_4_J2_4_bay" priority="4" type="arterial">
        <lane id="J3_4_J2_4_0" index="0" allow="pedestrian" speed="13.89" length="88.30" width="2.50" shape="380.30,487.65 292.00,487.65"/>
        <lane id="J3_4_J2_4_1" index="1" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="380.30,484.80 292.00,484.80"/>
        <lane id="J3_4_J2_4_2" index="2" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="380.30,481.60 292.00,481.60"/>
    </edge>
    <edge id="J3_4_J2_4.L" from="J3_4_J2_4_bay" to="J2_4" priority="4" type="arterial">
        <lane id="J3_4_J2_4.L_0" index="0" allow="pedestrian" speed="13.89" length="21.40" width="2.50" shape="278.00,490.85 256.60,490.85"/>
        <lane id="J3_4_J2_4.L_1" index="1" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="278.00,488.00 256.60,488.00"/>
        <lane id="J3_4_J2_4.L_2" index="2" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="278.00,484.80 256.60,484.80"/>
        <lane id="J3_4_J2_4.L_3" index="3" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="278.00,481.60 256.60,481.60"/>
    </edge>
    <edge id="J3_4_J3_3" from="J3_4" to="J3_3" priority="2" type="side">
        <lane id="J3_4_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="385.80,466.16 385.80,400.20"/>
        <lane id="J3_4_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="388.40,466.16 388.40,400.20"/>
    </edge>
    <edge id="J3_4_J4_3" from="J3_4" to="J4_3" name="Ring" priority="4" type="arterial" shape="390.00,480.00 404.08,478.89 417.81,475.60 430.86,470.19 442.90,462.81 453.64,453.64 462.81,442.90 470.19,430.86 475.60,417.81 478.89,404.08 480.00,390.00">
        <lane id="J3_4_J4_3_0" index="0" allow="pedestrian" speed="13.89" length="113.76" width="2.50" shape="399.78,471.55 402.88,471.31 415.44,468.30 427.37,463.35 438.39,456.60 448.21,448.21 456.60,438.39 463.35,427.37 468.30,415.44 471.31,402.88 471.55,399.78"/>
        <lane id="J3_4_J4_3_1" index="1" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="400.01,474.40 403.33,474.13 416.32,471.02 428.67,465.90 440.07,458.91 450.24,450.24 458.91,440.07 465.90,428.67 471.02,416.32 474.13,403.33 474.40,400.01"/>
        <lane id="J3_4_J4_3_2" index="2" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="400.26,477.59 403.83,477.30 417.31,474.07 430.13,468.76 441.96,461.51 452.51,452.51 461.51,441.96 468.76,430.13 474.07,417.31 477.30,403.83 477.59,400.26"/>
    </edge>
    <edge id="J4_1_J3_0" from="J4_1" to="J3_0" name="Ring" priority="4" type="arterial" shape="480.00,90.00 478.89,75.92 475.60,62.19 470.19,49.14 462.81,37.10 453.64,26.36 442.90,17.19 430.86,9.81 417.81,4.40 404.08,1.11 390.00,0.00">
        <lane id="J4_1_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="113.76" width="2.50" shape="471.55,80.22 471.31,77.12 468.30,64.56 463.35,52.63 456.60,41.61 448.21,31.79 438.39,23.40 427.37,16.65 415.44,11.70 402.88,8.69 399.78,8.45"/>
        <lane id="J4_1_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="474.40,79.99 474.13,76.67 471.02,63.68 465.90,51.33 458.91,39.93 450.24,29.76 440.07,21.09 428.67,14.10 416.32,8.98 403.33,5.87 400.01,5.60"/>
        <lane id="J4_1_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="113.76" width="3.20" shape="477.59,79.74 477.30,76.17 474.07,62.69 468.76,49.87 461.51,38.04 452.51,27.49 441.96,18.49 430.13,11.24 417.31,5.93 403.83,2.70 400.26,2.41"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J3_1" priority="2" type="side">
        <lane id="J4_1_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="61.01" width="2.00" shape="466.16,94.20 405.15,94.20"/>
        <lane id="J4_1_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="61.01" width="3.20" shape="466.16,91.60 405.15,91.60"/>
    </edge>
    <edge id="J4_1_J4_2" from="J4_1" to="J4_1_J4_2_bay" priority="4" type="arterial">
        <lane id="J4_1_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="88.30" width="2.50" shape="487.65,99.70 487.65,188.00"/>
        <lane id="J4_1_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="484.80,99.70 484.80,188.00"/>
        <lane id="J4_1_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="88.30" width="3.20" shape="481.60,99.70 481.60,188.00"/>
    </edge>
    <edge id="J4_1_J4_2.L" from="J4_1_J4_2_bay" to="J4_2" priority="4" type="arterial">
        <lane id="J4_1_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="21.40" width="2.50" shape="490.85,202.00 490.85,223.40"/>
        <lane id="J4_1_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="488.00,202.00 488.00,223.40"/>
        <lane id="J4_1_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="484.80,202.00 484.80,223.40"/>
        <lane id="J4_1_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="21.40" width="3.20" shape="481.60,202.00 481.60,223.40"/>
    </edge>
    <edge id="J4_2_J3_2" from="J4_2" to="J4_2_J3_2_bay" priority="4" type="arterial">
        <lane id="J4_2_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="24.60" width="2.50" shape="466.60,247.65 442.00,247.65"/>
        <lane id="J4_2_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="466.60,244.80 442.00,244.80"/>
        <lane id="J4_2_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="24.60" width="3.20" shape="466.60,241.60 442.00,241.60"/>
    </edge>
    <edge id="J4_2_J3_2.L" from="J4_2_J3_2_bay" to="J3_2" priority="4" type="arterial">
        <lane id="J4_2_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="428.00,250.85 399.70,250.85"/>
        <lane id="J4_2_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="428.00,248.00 399.70,248.00"/>
        <lane id="J4_2_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="428.00,244.80 399.70,244.80"/>
        <lane id="J4_2_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="428.00,241.60 399.70,241.60"/>
    </edge>
    <edge id="J4_2_J4_1" from="J4_2" to="J4_1" priority="4" type="arterial">
        <lane id="J4_2_J4_1_0" index="0" allow="pedestrian" speed="13.89" length="123.70" width="2.50" shape="472.35,223.40 472.35,99.70"/>
        <lane id="J4_2_J4_1_1" index="1" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="475.20,223.40 475.20,99.70"/>
        <lane id="J4_2_J4_1_2" index="2" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="478.40,223.40 478.40,99.70"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_3" priority="4" type="arterial">
        <lane id="J4_2_J4_3_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="487.65,253.40 487.65,380.30"/>
        <lane id="J4_2_J4_3_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="484.80,253.40 484.80,380.30"/>
        <lane id="J4_2_J4_3_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="481.60,253.40 481.60,380.30"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J3_3" priority="2" type="side">
        <lane id="J4_3_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="65.96" width="2.00" shape="466.16,394.20 400.20,394.20"/>
        <lane id="J4_3_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="65.96" width="3.20" shape="466.16,391.60 400.20,391.60"/>
    </edge>
    <edge id="J4_3_J3_4" from="J4_3" to="J3_4" name="Ring" priority="4" type="arterial" shape="480.00,390.00 478.89,404.08 475.60,417.81 470.19,430.86 462.81,442.90 453.64,453.64 442.90,462.81 430.86,470.19 417.81,475.60 404.08,478.89 390.00,480.00">
        <lane id="J4_3_J3_4_0" index="0" allow="pedestrian" speed="13.89" length="127.02" width="2.50" shape="486.81,400.99 486.47,405.28 482.90,420.18 477.03,434.35 469.02,447.41 459.07,459.07 447.41,469.02 434.35,477.03 420.18,482.90 405.28,486.47 400.99,486.81"/>
        <lane id="J4_3_J3_4_1" index="1" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="483.97,400.76 483.65,404.83 480.18,419.30 474.48,433.05 466.71,445.73 457.04,457.04 445.73,466.71 433.05,474.48 419.30,480.18 404.83,483.65 400.76,483.97"/>
        <lane id="J4_3_J3_4_2" index="2" disallow="pedestrian" speed="13.89" length="127.02" width="3.20" shape="480.78,400.51 480.48,404.33 477.13,418.31 471.62,431.59 464.11,443.84 454.77,454.77 443.84,464.11 431.59,471.62 418.31,477.13 404.33,480.48 400.51,480.78"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_2" priority="4" type="arterial">
        <lane id="J4_3_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="126.90" width="2.50" shape="472.35,380.30 472.35,253.40"/>
        <lane id="J4_3_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="475.20,380.30 475.20,253.40"/>
        <lane id="J4_3_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="126.90" width="3.20" shape="478.40,380.30 478.40,253.40"/>
    </edge>
    <edge id="RB_E_J3_2" from="RB_E" to="RB_E_J3_2_bay" priority="4" type="arterial">
        <lane id="RB_E_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="58.98" width="2.50" shape="279.02,232.35 338.00,232.35"/>
        <lane id="RB_E_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="279.02,235.20 338.00,235.20"/>
        <lane id="RB_E_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="279.02,238.40 338.00,238.40"/>
    </edge>
    <edge id="RB_E_J3_2.L" from="RB_E_J3_2_bay" to="J3_2" priority="4" type="arterial">
        <lane id="RB_E_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="18.83" width="2.50" shape="352.00,229.15 370.83,229.15"/>
        <lane id="RB_E_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="18.83" width="3.20" shape="352.00,232.00 370.83,232.00"/>
        <lane id="RB_E_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="18.83" width="3.20" shape="352.00,235.20 370.83,235.20"/>
        <lane id="RB_E_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="18.83" width="3.20" shape="352.00,238.40 370.83,238.40"/>
    </edge>
    <edge id="RB_E_RB_N" from="RB_E" to="RB_N" name="Roundabout" priority="6" type="roundabout" shape="268.00,240.00 267.30,246.23 265.23,252.15 261.89,257.46 257.46,261.89 252.15,265.23 246.23,267.30 240.00,268.00">
        <lane id="RB_E_RB_N_0" index="0" allow="pedestrian" speed="8.33" length="26.49" width="2.00" shape="273.01,252.33 271.94,255.38 267.71,262.10 262.10,267.71 255.38,271.94 252.33,273.01"/>
        <lane id="RB_E_RB_N_1" index="1" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="270.36,252.02 269.58,254.25 265.67,260.47 260.47,265.67 254.25,269.58 252.02,270.36"/>
        <lane id="RB_E_RB_N_2" index="2" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="267.10,251.65 266.68,252.85 263.15,258.46 258.46,263.15 252.85,266.68 251.65,267.10"/>
    </edge>
    <edge id="RB_N_J2_3" from="RB_N" to="RB_N_J2_3_bay" priority="4" type="arterial">
        <lane id="RB_N_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="58.98" width="2.50" shape="247.65,279.02 247.65,338.00"/>
        <lane id="RB_N_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="244.80,279.02 244.80,338.00"/>
        <lane id="RB_N_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="241.60,279.02 241.60,338.00"/>
    </edge>
    <edge id="RB_N_J2_3.L" from="RB_N_J2_3_bay" to="J2_3" priority="4" type="arterial">
        <lane id="RB_N_J2_3.L_0" index="0" allow="pedestrian" speed="13.89" length="20.68" width="2.50" shape="250.85,352.00 250.85,372.68"/>
        <lane id="RB_N_J2_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="20.68" width="3.20" shape="248.00,352.00 248.00,372.68"/>
        <lane id="RB_N_J2_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="20.68" width="3.20" shape="244.80,352.00 244.80,372.68"/>
        <lane id="RB_N_J2_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="20.68" width="3.20" shape="241.60,352.00 241.60,372.68"/>
    </edge>
    <edge id="RB_N_RB_W" from="RB_N" to="RB_W" name="Roundabout" priority="6" type="roundabout" shape="240.00,268.00 233.77,267.30 227.85,265.23 222.54,261.89 218.11,257.46 214.77,252.15 212.70,246.23 212.00,240.00">
        <lane id="RB_N_RB_W_0" index="0" allow="pedestrian" speed="8.33" length="26.49" width="2.00" shape="227.67,273.01 224.62,271.94 217.90,267.71 212.29,262.10 208.06,255.38 206.99,252.33"/>
        <lane id="RB_N_RB_W_1" index="1" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="227.98,270.36 225.75,269.58 219.53,265.67 214.33,260.47 210.42,254.25 209.64,252.02"/>
        <lane id="RB_N_RB_W_2" index="2" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="228.35,267.10 227.15,266.68 221.54,263.15 216.85,258.46 213.32,252.85 212.90,251.65"/>
    </edge>
    <edge id="RB_S_J2_1" from="RB_S" to="RB_S_J2_1_bay" priority="4" type="arterial">
        <lane id="RB_S_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="58.98" width="2.50" shape="232.35,200.98 232.35,142.00"/>
        <lane id="RB_S_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="235.20,200.98 235.20,142.00"/>
        <lane id="RB_S_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="238.40,200.98 238.40,142.00"/>
    </edge>
    <edge id="RB_S_J2_1.L" from="RB_S_J2_1_bay" to="J2_1" priority="4" type="arterial">
        <lane id="RB_S_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="229.15,128.00 229.15,99.70"/>
        <lane id="RB_S_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="232.00,128.00 232.00,99.70"/>
        <lane id="RB_S_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="235.20,128.00 235.20,99.70"/>
        <lane id="RB_S_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="238.40,128.00 238.40,99.70"/>
    </edge>
    <edge id="RB_S_RB_E" from="RB_S" to="RB_E" name="Roundabout" priority="6" type="roundabout" shape="240.00,212.00 246.23,212.70 252.15,214.77 257.46,218.11 261.89,222.54 265.23,227.85 267.30,233.77 268.00,240.00">
        <lane id="RB_S_RB_E_0" index="0" allow="pedestrian" speed="8.33" length="26.49" width="2.00" shape="252.33,206.99 255.38,208.06 262.10,212.29 267.71,217.90 271.94,224.62 273.01,227.67"/>
        <lane id="RB_S_RB_E_1" index="1" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="252.02,209.64 254.25,210.42 260.47,214.33 265.67,219.53 269.58,225.75 270.36,227.98"/>
        <lane id="RB_S_RB_E_2" index="2" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="251.65,212.90 252.85,213.32 258.46,216.85 263.15,221.54 266.68,227.15 267.10,228.35"/>
    </edge>
    <edge id="RB_W_J1_2" from="RB_W" to="RB_W_J1_2_bay" priority="4" type="arterial">
        <lane id="RB_W_J1_2_0" index="0" allow="pedestrian" speed="13.89" length="58.98" width="2.50" shape="200.98,247.65 142.00,247.65"/>
        <lane id="RB_W_J1_2_1" index="1" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="200.98,244.80 142.00,244.80"/>
        <lane id="RB_W_J1_2_2" index="2" disallow="pedestrian" speed="13.89" length="58.98" width="3.20" shape="200.98,241.60 142.00,241.60"/>
    </edge>
    <edge id="RB_W_J1_2.L" from="RB_W_J1_2_bay" to="J1_2" priority="4" type="arterial">
        <lane id="RB_W_J1_2.L_0" index="0" allow="pedestrian" speed="13.89" length="28.30" width="2.50" shape="128.00,250.85 99.70,250.85"/>
        <lane id="RB_W_J1_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="128.00,248.00 99.70,248.00"/>
        <lane id="RB_W_J1_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="128.00,244.80 99.70,244.80"/>
        <lane id="RB_W_J1_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="28.30" width="3.20" shape="128.00,241.60 99.70,241.60"/>
    </edge>
    <edge id="RB_W_RB_S" from="RB_W" to="RB_S" name="Roundabout" priority="6" type="roundabout" shape="212.00,240.00 212.70,233.77 214.77,227.85 218.11,222.54 222.54,218.11 227.85,214.77 233.77,212.70 240.00,212.00">
        <lane id="RB_W_RB_S_0" index="0" allow="pedestrian" speed="8.33" length="26.49" width="2.00" shape="206.99,227.67 208.06,224.62 212.29,217.90 217.90,212.29 224.62,208.06 227.67,206.99"/>
        <lane id="RB_W_RB_S_1" index="1" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="209.64,227.98 210.42,225.75 214.33,219.53 219.53,214.33 225.75,210.42 227.98,209.64"/>
        <lane id="RB_W_RB_S_2" index="2" disallow="pedestrian" speed="8.33" length="26.49" width="3.20" shape="212.90,228.35 213.32,227.15 216.85,221.54 221.54,216.85 227.15,213.32 228.35,212.90"/>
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
    <tlLogic id="J2_3" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryyygrrrrrrr"/>
        <phase duration="8"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_4" type="static" programID="0" offset="0">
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
    <tlLogic id="J3_2" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_2" type="static" programID="0" offset="0">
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

    <junction id="J0_1" type="priority_stop" x="0.00" y="90.00" incLanes="J0_2_J0_1_0 J0_2_J0_1_1 J0_2_J0_1_2 J1_1_J0_1_0 J1_1_J0_1_1 J1_0_J0_1_0 J1_0_J0_1_1 J1_0_J0_1_2 :J0_1_w1_0 :J0_1_w2_0 :J0_1_w0_0" intLanes=":J0_1_0_0 :J0_1_0_1 :J0_1_8_0 :J0_1_3_0 :J0_1_4_0 :J0_1_9_0 :J0_1_6_0 :J0_1_6_1 :J0_1_c0_0 :J0_1_c1_0 :J0_1_c2_0" shape="-8.90,99.70 8.90,99.70 9.45,97.20 10.13,96.32 11.09,95.70 12.33,95.33 13.84,95.20 13.84,84.80 11.38,84.30 10.55,83.68 9.99,82.81 9.71,81.68 9.69,80.31 -8.05,78.91" radius="4.50">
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
    <junction id="J0_2" type="traffic_light" x="0.00" y="240.00" incLanes="J0_3_J0_2.L_0 J0_3_J0_2.L_1 J0_3_J0_2.L_2 J0_3_J0_2.L_3 J1_2_J0_2.L_0 J1_2_J0_2.L_1 J1_2_J0_2.L_2 J1_2_J0_2.L_3 J0_1_J0_2_0 J0_1_J0_2_1 J0_1_J0_2_2 :J0_2_w1_0 :J0_2_w2_0 :J0_2_w0_0" intLanes=":J0_2_0_0 :J0_2_0_1 :J0_2_8_0 :J0_2_9_0 :J0_2_10_0 :J0_2_11_0 :J0_2_6_0 :J0_2_6_1 :J0_2_c0_0 :J0_2_c1_0 :J0_2_c2_0" shape="-12.10,256.60 8.90,256.60 9.40,254.10 10.03,253.23 10.90,252.60 12.03,252.22 13.40,252.10 13.40,231.10 10.90,230.60 10.03,229.97 9.40,229.10 9.03,227.98 8.90,226.60 -8.90,226.60 -9.14,233.01 -9.73,237.73 -11.27,245.47 -11.86,250.19" radius="4.50">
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
    <junction id="J0_2_J1_2_bay" type="priority" x="45.00" y="240.00" incLanes="J0_2_J1_2_0 J0_2_J1_2_1 J0_2_J1_2_2" intLanes=":J0_2_J1_2_bay_0_0 :J0_2_J1_2_bay_0_1 :J0_2_J1_2_bay_0_2" shape="52.00,240.00 52.00,227.90 48.97,228.14 46.77,228.73 43.23,230.27 41.03,230.86 38.00,231.10 38.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J0_3" type="priority_stop" x="0.00" y="390.00" incLanes="J1_4_J0_3_0 J1_4_J0_3_1 J1_4_J0_3_2 J1_3_J0_3_0 J1_3_J0_3_1 J0_2_J0_3_0 J0_2_J0_3_1 J0_2_J0_3_2 :J0_3_w1_0 :J0_3_w2_0 :J0_3_w0_0" intLanes=":J0_3_0_0 :J0_3_0_1 :J0_3_8_0 :J0_3_3_0 :J0_3_4_0 :J0_3_9_0 :J0_3_6_0 :J0_3_6_1 :J0_3_c0_0 :J0_3_c1_0 :J0_3_c2_0" shape="-8.05,401.09 9.69,399.69 9.99,397.19 10.55,396.32 11.38,395.70 12.47,395.32 13.84,395.20 13.84,384.80 11.09,384.30 10.13,383.68 9.45,382.80 9.04,381.68 8.90,380.30 -8.90,380.30" radius="4.50">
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
    <junction id="J0_3_J0_2_bay" type="priority" x="0.00" y="285.00" incLanes="J0_3_J0_2_0 J0_3_J0_2_1 J0_3_J0_2_2" intLanes=":J0_3_J0_2_bay_0_0 :J0_3_J0_2_bay_0_1 :J0_3_J0_2_bay_0_2" shape="-8.90,292.00 0.00,292.00 0.00,278.00 -12.10,278.00 -11.86,281.03 -11.27,283.23 -9.73,286.77 -9.14,288.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_0" type="priority_stop" x="90.00" y="0.00" incLanes="J1_1_J1_0_0 J1_1_J1_0_1 J2_0_J1_0_0 J2_0_J1_0_1 J2_0_J1_0_2 J0_1_J1_0_0 J0_1_J1_0_1 J0_1_J1_0_2 :J1_0_w1_0 :J1_0_w2_0 :J1_0_w0_0" intLanes=":J1_0_0_0 :J1_0_1_0 :J1_0_8_0 :J1_0_3_0 :J1_0_3_1 :J1_0_5_0 :J1_0_5_1 :J1_0_9_0 :J1_0_c0_0 :J1_0_c1_0 :J1_0_c2_0" shape="84.80,13.84 95.20,13.84 95.70,11.09 96.33,10.13 97.20,9.45 98.32,9.04 99.70,8.90 99.70,-8.90 78.91,-8.05 80.31,9.69 82.81,9.99 83.68,10.55 84.30,11.38 84.68,12.47" radius="4.50">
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
    <junction id="J1_0_J2_0_bay" type="priority" x="195.00" y="0.00" incLanes="J1_0_J2_0_0 J1_0_J2_0_1 J1_0_J2_0_2" intLanes=":J1_0_J2_0_bay_0_0 :J1_0_J2_0_bay_0_1 :J1_0_J2_0_bay_0_2" shape="202.00,0.00 202.00,-12.10 198.97,-11.86 196.77,-11.27 193.23,-9.73 191.03,-9.14 188.00,-8.90 188.00,0.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_1" type="allway_stop" x="90.00" y="90.00" incLanes="J1_2_J1_1_0 J1_2_J1_1_1 J2_1_J1_1_0 J2_1_J1_1_1 J1_0_J1_1_0 J1_0_J1_1_1 J0_1_J1_1_0 J0_1_J1_1_1 :J1_1_w1_0 :J1_1_w2_0 :J1_1_w3_0 :J1_1_w0_0" intLanes=":J1_1_0_0 :J1_1_1_0 :J1_1_2_0 :J1_1_3_0 :J1_1_4_0 :J1_1_5_0 :J1_1_6_0 :J1_1_7_0 :J1_1_8_0 :J1_1_9_0 :J1_1_10_0 :J1_1_11_0 :J1_1_c0_0 :J1_1_c1_0 :J1_1_c2_0 :J1_1_c3_0" shape="84.80,100.20 95.20,100.20 95.76,97.42 96.45,96.45 97.42,95.76 98.67,95.34 100.20,95.20 100.20,84.80 97.42,84.24 96.45,83.55 95.76,82.58 95.34,81.33 95.20,79.80 84.80,79.80 84.24,82.58 83.55,83.55 82.58,84.24 81.33,84.66 79.80,84.80 79.80,95.20 82.58,95.76 83.55,96.45 84.24,97.42 84.66,98.67" radius="5.00">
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
    <junction id="J1_2" type="traffic_light" x="90.00" y="240.00" incLanes="J1_3_J1_2_0 J1_3_J1_2_1 RB_W_J1_2.L_0 RB_W_J1_2.L_1 RB_W_J1_2.L_2 RB_W_J1_2.L_3 J1_1_J1_2_0 J1_1_J1_2_1 J0_2_J1_2.L_0 J0_2_J1_2.L_1 J0_2_J1_2.L_2 J0_2_J1_2.L_3 :J1_2_w1_0 :J1_2_w2_0 :J1_2_w3_0 :J1_2_w0_0" intLanes=":J1_2_14_0 :J1_2_1_0 :J1_2_15_0 :J1_2_16_0 :J1_2_4_0 :J1_2_4_1 :J1_2_17_0 :J1_2_18_0 :J1_2_8_0 :J1_2_19_0 :J1_2_20_0 :J1_2_11_0 :J1_2_11_1 :J1_2_21_0 :J1_2_c0_0 :J1_2_c1_0 :J1_2_c2_0 :J1_2_c3_0" shape="84.80,256.60 95.20,256.60 95.70,254.10 96.33,253.23 97.20,252.60 98.33,252.22 99.70,252.10 99.70,231.10 97.20,230.24 96.33,229.17 95.70,227.68 95.33,225.75 95.20,223.40 84.80,223.40 84.30,225.90 83.67,226.77 82.80,227.40 81.68,227.77 80.30,227.90 80.30,248.90 82.80,249.76 83.67,250.83 84.30,252.32 84.67,254.25" radius="4.50">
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
    <junction id="J1_2_J0_2_bay" type="priority" x="45.00" y="240.00" incLanes="J1_2_J0_2_0 J1_2_J0_2_1 J1_2_J0_2_2" intLanes=":J1_2_J0_2_bay_0_0 :J1_2_J0_2_bay_0_1 :J1_2_J0_2_bay_0_2" shape="52.00,248.90 52.00,240.00 38.00,240.00 38.00,252.10 41.03,251.86 43.23,251.27 46.77,249.73 48.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_3" type="allway_stop" x="90.00" y="390.00" incLanes="J1_4_J1_3_0 J1_4_J1_3_1 J2_3_J1_3_0 J2_3_J1_3_1 J1_2_J1_3_0 J1_2_J1_3_1 J0_3_J1_3_0 J0_3_J1_3_1 :J1_3_w1_0 :J1_3_w2_0 :J1_3_w3_0 :J1_3_w0_0" intLanes=":J1_3_0_0 :J1_3_1_0 :J1_3_2_0 :J1_3_3_0 :J1_3_4_0 :J1_3_5_0 :J1_3_6_0 :J1_3_7_0 :J1_3_8_0 :J1_3_9_0 :J1_3_10_0 :J1_3_11_0 :J1_3_c0_0 :J1_3_c1_0 :J1_3_c2_0 :J1_3_c3_0" shape="84.80,405.15 95.20,405.15 95.65,402.70 96.21,402.13 97.00,402.01 98.02,402.32 99.26,403.07 105.34,394.62 102.24,392.72 99.71,390.60 97.74,388.24 96.33,385.66 95.48,382.84 95.20,379.80 84.80,379.80 84.24,382.58 83.55,383.55 82.58,384.24 81.33,384.66 79.80,384.80 79.80,395.20 82.58,396.31 83.55,397.69 84.24,399.62 84.66,402.11" radius="5.00">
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
    <junction id="J1_4" type="priority_stop" x="90.00" y="480.00" incLanes="J2_4_J1_4_0 J2_4_J1_4_1 J2_4_J1_4_2 J1_3_J1_4_0 J1_3_J1_4_1 J0_3_J1_4_0 J0_3_J1_4_1 J0_3_J1_4_2 :J1_4_w1_0 :J1_4_w2_0 :J1_4_w0_0" intLanes=":J1_4_0_0 :J1_4_0_1 :J1_4_8_0 :J1_4_3_0 :J1_4_4_0 :J1_4_9_0 :J1_4_6_0 :J1_4_6_1 :J1_4_c0_0 :J1_4_c1_0 :J1_4_c2_0" shape="99.70,488.90 99.70,471.10 97.20,470.55 96.32,469.87 95.70,468.91 95.33,467.67 95.20,466.16 84.80,466.16 84.30,468.62 83.68,469.45 82.81,470.01 81.68,470.29 80.31,470.31 78.91,488.05" radius="4.50">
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
    <junction id="J2_0" type="traffic_light" x="240.00" y="0.00" incLanes="J2_1_J2_0.L_0 J2_1_J2_0.L_1 J2_1_J2_0.L_2 J2_1_J2_0.L_3 J3_0_J2_0_0 J3_0_J2_0_1 J3_0_J2_0_2 J1_0_J2_0.L_0 J1_0_J2_0.L_1 J1_0_J2_0.L_2 J1_0_J2_0.L_3 :J2_0_w1_0 :J2_0_w2_0 :J2_0_w0_0" intLanes=":J2_0_8_0 :J2_0_9_0 :J2_0_10_0 :J2_0_3_0 :J2_0_3_1 :J2_0_5_0 :J2_0_5_1 :J2_0_11_0 :J2_0_c0_0 :J2_0_c1_0 :J2_0_c2_0" shape="227.90,13.40 248.90,13.40 249.40,10.90 250.03,10.03 250.90,9.40 252.03,9.03 253.40,8.90 253.40,-8.90 246.99,-9.14 242.27,-9.73 234.53,-11.27 229.81,-11.86 223.40,-12.10 223.40,8.90 225.90,9.40 226.77,10.03 227.40,10.90 227.77,12.03" radius="4.50">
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
    <junction id="J2_0_J2_1_bay" type="priority" x="240.00" y="45.00" incLanes="J2_0_J2_1_0 J2_0_J2_1_1 J2_0_J2_1_2" intLanes=":J2_0_J2_1_bay_0_0 :J2_0_J2_1_bay_0_1 :J2_0_J2_1_bay_0_2" shape="240.00,52.00 252.10,52.00 251.86,48.97 251.27,46.77 249.73,43.23 249.14,41.03 248.90,38.00 240.00,38.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_1" type="traffic_light" x="240.00" y="90.00" incLanes="RB_S_J2_1.L_0 RB_S_J2_1.L_1 RB_S_J2_1.L_2 RB_S_J2_1.L_3 J3_1_J2_1_0 J3_1_J2_1_1 J2_0_J2_1.L_0 J2_0_J2_1.L_1 J2_0_J2_1.L_2 J2_0_J2_1.L_3 J1_1_J2_1_0 J1_1_J2_1_1 :J2_1_w1_0 :J2_1_w2_0 :J2_1_w3_0 :J2_1_w0_0" intLanes=":J2_1_14_0 :J2_1_1_0 :J2_1_1_1 :J2_1_15_0 :J2_1_16_0 :J2_1_5_0 :J2_1_17_0 :J2_1_18_0 :J2_1_8_0 :J2_1_8_1 :J2_1_19_0 :J2_1_20_0 :J2_1_12_0 :J2_1_21_0 :J2_1_c0_0 :J2_1_c1_0 :J2_1_c2_0 :J2_1_c3_0" shape="227.90,99.70 248.90,99.70 249.76,97.20 250.83,96.33 252.32,95.70 254.25,95.33 256.60,95.20 256.60,84.80 254.10,84.30 253.23,83.67 252.60,82.80 252.22,81.68 252.10,80.30 231.10,80.30 230.24,82.80 229.17,83.67 227.68,84.30 225.75,84.67 223.40,84.80 223.40,95.20 225.90,95.70 226.77,96.33 227.40,97.20 227.77,98.33" radius="4.50">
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
    <junction id="J2_1_J2_0_bay" type="priority" x="240.00" y="45.00" incLanes="J2_1_J2_0_0 J2_1_J2_0_1 J2_1_J2_0_2" intLanes=":J2_1_J2_0_bay_0_0 :J2_1_J2_0_bay_0_1 :J2_1_J2_0_bay_0_2" shape="231.10,52.00 240.00,52.00 240.00,38.00 227.90,38.00 228.14,41.03 228.73,43.23 230.27,46.77 230.86,48.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_3" type="traffic_light" x="240.00" y="390.00" incLanes="J2_4_J2_3.L_0 J2_4_J2_3.L_1 J2_4_J2_3.L_2 J2_4_J2_3.L_3 J3_3_J2_3_0 J3_3_J2_3_1 RB_N_J2_3.L_0 RB_N_J2_3.L_1 RB_N_J2_3.L_2 RB_N_J2_3.L_3 J1_3_J2_3_0 J1_3_J2_3_1 :J2_3_w1_0 :J2_3_w2_0 :J2_3_w3_0 :J2_3_w0_0" intLanes=":J2_3_14_0 :J2_3_1_0 :J2_3_1_1 :J2_3_15_0 :J2_3_16_0 :J2_3_5_0 :J2_3_17_0 :J2_3_18_0 :J2_3_8_0 :J2_3_8_1 :J2_3_19_0 :J2_3_20_0 :J2_3_12_0 :J2_3_21_0 :J2_3_c0_0 :J2_3_c1_0 :J2_3_c2_0 :J2_3_c3_0" shape="227.90,399.70 248.90,399.70 249.76,397.20 250.83,396.32 252.32,395.70 254.25,395.33 256.60,395.20 256.60,384.80 254.10,383.45 253.22,381.77 252.60,379.42 252.22,376.39 252.10,372.68 231.10,372.68 230.67,374.86 230.12,375.42 229.37,375.62 228.39,375.47 227.20,374.96 221.07,383.49 223.15,384.94 224.86,386.89 226.19,389.34 227.14,392.29 227.71,395.75" radius="4.50">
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
    <junction id="J2_3_J2_4_bay" type="priority" x="240.00" y="435.00" incLanes="J2_3_J2_4_0 J2_3_J2_4_1 J2_3_J2_4_2" intLanes=":J2_3_J2_4_bay_0_0 :J2_3_J2_4_bay_0_1 :J2_3_J2_4_bay_0_2" shape="240.00,442.00 252.10,442.00 251.86,438.97 251.27,436.77 249.73,433.23 249.14,431.03 248.90,428.00 240.00,428.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_4" type="traffic_light" x="240.00" y="480.00" incLanes="J3_4_J2_4.L_0 J3_4_J2_4.L_1 J3_4_J2_4.L_2 J3_4_J2_4.L_3 J2_3_J2_4.L_0 J2_3_J2_4.L_1 J2_3_J2_4.L_2 J2_3_J2_4.L_3 J1_4_J2_4_0 J1_4_J2_4_1 J1_4_J2_4_2 :J2_4_w1_0 :J2_4_w2_0 :J2_4_w0_0" intLanes=":J2_4_0_0 :J2_4_0_1 :J2_4_8_0 :J2_4_9_0 :J2_4_10_0 :J2_4_11_0 :J2_4_6_0 :J2_4_6_1 :J2_4_c0_0 :J2_4_c1_0 :J2_4_c2_0" shape="256.60,492.10 256.60,471.10 254.10,470.60 253.23,469.98 252.60,469.10 252.22,467.98 252.10,466.60 231.10,466.60 230.60,469.10 229.97,469.98 229.10,470.60 227.98,470.98 226.60,471.10 226.60,488.90 233.01,489.14 237.73,489.73 245.47,491.27 250.19,491.86" radius="4.50">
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
    <junction id="J2_4_J2_3_bay" type="priority" x="240.00" y="435.00" incLanes="J2_4_J2_3_0 J2_4_J2_3_1 J2_4_J2_3_2" intLanes=":J2_4_J2_3_bay_0_0 :J2_4_J2_3_bay_0_1 :J2_4_J2_3_bay_0_2" shape="231.10,442.00 240.00,442.00 240.00,428.00 227.90,428.00 228.14,431.03 228.73,433.23 230.27,436.77 230.86,438.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_0" type="priority_stop" x="390.00" y="0.00" incLanes="J3_1_J3_0_0 J3_1_J3_0_1 J4_1_J3_0_0 J4_1_J3_0_1 J4_1_J3_0_2 J2_0_J3_0_0 J2_0_J3_0_1 J2_0_J3_0_2 :J3_0_w1_0 :J3_0_w2_0 :J3_0_w0_0" intLanes=":J3_0_0_0 :J3_0_1_0 :J3_0_8_0 :J3_0_3_0 :J3_0_3_1 :J3_0_5_0 :J3_0_5_1 :J3_0_9_0 :J3_0_c0_0 :J3_0_c1_0 :J3_0_c2_0" shape="384.80,13.84 395.20,13.84 395.70,11.38 396.32,10.55 397.19,9.99 398.32,9.71 399.69,9.69 401.09,-8.05 380.30,-8.90 380.30,8.90 382.80,9.45 383.68,10.13 384.30,11.09 384.68,12.33" radius="4.50">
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
    <junction id="J3_1" type="allway_stop" x="390.00" y="90.00" incLanes="J3_2_J3_1_0 J3_2_J3_1_1 J4_1_J3_1_0 J4_1_J3_1_1 J3_0_J3_1_0 J3_0_J3_1_1 J2_1_J3_1_0 J2_1_J3_1_1 :J3_1_w1_0 :J3_1_w2_0 :J3_1_w3_0 :J3_1_w0_0" intLanes=":J3_1_0_0 :J3_1_1_0 :J3_1_2_0 :J3_1_3_0 :J3_1_4_0 :J3_1_5_0 :J3_1_6_0 :J3_1_7_0 :J3_1_8_0 :J3_1_9_0 :J3_1_10_0 :J3_1_11_0 :J3_1_c0_0 :J3_1_c1_0 :J3_1_c2_0 :J3_1_c3_0" shape="394.62,105.34 403.07,99.26 402.01,97.00 402.13,96.21 402.70,95.65 403.70,95.31 405.15,95.20 405.15,84.80 402.11,84.66 399.62,84.24 397.69,83.55 396.31,82.58 395.48,81.33 395.20,79.80 384.80,79.80 384.24,82.58 383.55,83.55 382.58,84.24 381.33,84.66 379.80,84.80 379.80,95.20 382.84,95.48 385.66,96.33 388.24,97.74 390.60,99.71 392.72,102.24" radius="5.00">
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
    <junction id="J3_2" type="traffic_light" x="390.00" y="240.00" incLanes="J3_3_J3_2_0 J3_3_J3_2_1 J4_2_J3_2.L_0 J4_2_J3_2.L_1 J4_2_J3_2.L_2 J4_2_J3_2.L_3 J3_1_J3_2_0 J3_1_J3_2_1 RB_E_J3_2.L_0 RB_E_J3_2.L_1 RB_E_J3_2.L_2 RB_E_J3_2.L_3 :J3_2_w1_0 :J3_2_w2_0 :J3_2_w3_0 :J3_2_w0_0" intLanes=":J3_2_14_0 :J3_2_1_0 :J3_2_15_0 :J3_2_16_0 :J3_2_4_0 :J3_2_4_1 :J3_2_17_0 :J3_2_18_0 :J3_2_8_0 :J3_2_19_0 :J3_2_20_0 :J3_2_11_0 :J3_2_11_1 :J3_2_21_0 :J3_2_c0_0 :J3_2_c1_0 :J3_2_c2_0 :J3_2_c3_0" shape="384.80,256.60 395.20,256.60 395.70,254.10 396.32,253.23 397.20,252.60 398.33,252.22 399.70,252.10 399.70,231.10 396.17,230.73 392.85,229.62 389.75,227.77 386.87,225.18 384.21,221.86 381.76,217.79 373.23,223.92 373.90,226.13 373.68,226.90 373.10,227.46 372.15,227.79 370.83,227.90 370.83,248.90 375.10,249.11 378.59,249.76 381.31,250.83 383.25,252.32 384.41,254.25" radius="4.50">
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
    <junction id="J3_2_J4_2_bay" type="priority" x="435.00" y="240.00" incLanes="J3_2_J4_2_0 J3_2_J4_2_1 J3_2_J4_2_2" intLanes=":J3_2_J4_2_bay_0_0 :J3_2_J4_2_bay_0_1 :J3_2_J4_2_bay_0_2" shape="442.00,240.00 442.00,227.90 438.97,228.14 436.77,228.73 433.23,230.27 431.03,230.86 428.00,231.10 428.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_3" type="allway_stop" x="390.00" y="390.00" incLanes="J3_4_J3_3_0 J3_4_J3_3_1 J4_3_J3_3_0 J4_3_J3_3_1 J3_2_J3_3_0 J3_2_J3_3_1 J2_3_J3_3_0 J2_3_J3_3_1 :J3_3_w1_0 :J3_3_w2_0 :J3_3_w3_0 :J3_3_w0_0" intLanes=":J3_3_0_0 :J3_3_1_0 :J3_3_2_0 :J3_3_3_0 :J3_3_4_0 :J3_3_5_0 :J3_3_6_0 :J3_3_7_0 :J3_3_8_0 :J3_3_9_0 :J3_3_10_0 :J3_3_11_0 :J3_3_c0_0 :J3_3_c1_0 :J3_3_c2_0 :J3_3_c3_0" shape="384.80,400.20 395.20,400.20 395.76,397.42 396.45,396.45 397.42,395.76 398.67,395.34 400.20,395.20 400.20,384.80 397.42,384.24 396.45,383.55 395.76,382.58 395.34,381.33 395.20,379.80 384.80,379.80 384.24,382.58 383.55,383.55 382.58,384.24 381.33,384.66 379.80,384.80 379.80,395.20 382.58,395.76 383.55,396.45 384.24,397.42 384.66,398.67" radius="5.00">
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
    <junction id="J3_4" type="priority_stop" x="390.00" y="480.00" incLanes="J4_3_J3_4_0 J4_3_J3_4_1 J4_3_J3_4_2 J3_3_J3_4_0 J3_3_J3_4_1 J2_4_J3_4_0 J2_4_J3_4_1 J2_4_J3_4_2 :J3_4_w1_0 :J3_4_w2_0 :J3_4_w0_0" intLanes=":J3_4_0_0 :J3_4_0_1 :J3_4_8_0 :J3_4_3_0 :J3_4_4_0 :J3_4_9_0 :J3_4_6_0 :J3_4_6_1 :J3_4_c0_0 :J3_4_c1_0 :J3_4_c2_0" shape="401.09,488.05 399.69,470.31 397.19,470.01 396.32,469.45 395.70,468.62 395.32,467.53 395.20,466.16 384.80,466.16 384.30,468.91 383.68,469.87 382.80,470.55 381.68,470.96 380.30,471.10 380.30,488.90" radius="4.50">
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
    <junction id="J3_4_J2_4_bay" type="priority" x="285.00" y="480.00" incLanes="J3_4_J2_4_0 J3_4_J2_4_1 J3_4_J2_4_2" intLanes=":J3_4_J2_4_bay_0_0 :J3_4_J2_4_bay_0_1 :J3_4_J2_4_bay_0_2" shape="292.00,488.90 292.00,480.00 278.00,480.00 278.00,492.10 281.03,491.86 283.23,491.27 286.77,489.73 288.97,489.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_1" type="priority_stop" x="480.00" y="90.00" incLanes="J4_2_J4_1_0 J4_2_J4_1_1 J4_2_J4_1_2 J3_0_J4_1_0 J3_0_J4_1_1 J3_0_J4_1_2 J3_1_J4_1_0 J3_1_J4_1_1 :J4_1_w1_0 :J4_1_w2_0 :J4_1_w0_0" intLanes=":J4_1_8_0 :J4_1_1_0 :J4_1_1_1 :J4_1_3_0 :J4_1_3_1 :J4_1_9_0 :J4_1_6_0 :J4_1_7_0 :J4_1_c0_0 :J4_1_c1_0 :J4_1_c2_0" shape="471.10,99.70 488.90,99.70 488.05,78.91 470.31,80.31 470.01,82.81 469.45,83.68 468.62,84.30 467.53,84.68 466.16,84.80 466.16,95.20 468.91,95.70 469.87,96.33 470.55,97.20 470.96,98.32" radius="4.50">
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
    <junction id="J4_1_J4_2_bay" type="priority" x="480.00" y="195.00" incLanes="J4_1_J4_2_0 J4_1_J4_2_1 J4_1_J4_2_2" intLanes=":J4_1_J4_2_bay_0_0 :J4_1_J4_2_bay_0_1 :J4_1_J4_2_bay_0_2" shape="480.00,202.00 492.10,202.00 491.86,198.97 491.27,196.77 489.73,193.23 489.14,191.03 488.90,188.00 480.00,188.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_2" type="traffic_light" x="480.00" y="240.00" incLanes="J4_3_J4_2_0 J4_3_J4_2_1 J4_3_J4_2_2 J4_1_J4_2.L_0 J4_1_J4_2.L_1 J4_1_J4_2.L_2 J4_1_J4_2.L_3 J3_2_J4_2.L_0 J3_2_J4_2.L_1 J3_2_J4_2.L_2 J3_2_J4_2.L_3 :J4_2_w1_0 :J4_2_w2_0 :J4_2_w0_0" intLanes=":J4_2_8_0 :J4_2_1_0 :J4_2_1_1 :J4_2_3_0 :J4_2_3_1 :J4_2_9_0 :J4_2_10_0 :J4_2_11_0 :J4_2_c0_0 :J4_2_c1_0 :J4_2_c2_0" shape="471.10,253.40 488.90,253.40 489.14,246.99 489.73,242.27 491.27,234.53 491.86,229.81 492.10,223.40 471.10,223.40 470.60,225.90 469.98,226.77 469.10,227.40 467.98,227.77 466.60,227.90 466.60,248.90 469.10,249.40 469.98,250.03 470.60,250.90 470.98,252.03" radius="4.50">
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
    <junction id="J4_2_J3_2_bay" type="priority" x="435.00" y="240.00" incLanes="J4_2_J3_2_0 J4_2_J3_2_1 J4_2_J3_2_2" intLanes=":J4_2_J3_2_bay_0_0 :J4_2_J3_2_bay_0_1 :J4_2_J3_2_bay_0_2" shape="442.00,248.90 442.00,240.00 428.00,240.00 428.00,252.10 431.03,251.86 433.23,251.27 436.77,249.73 438.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_3" type="priority_stop" x="480.00" y="390.00" incLanes="J4_2_J4_3_0 J4_2_J4_3_1 J4_2_J4_3_2 J3_3_J4_3_0 J3_3_J4_3_1 J3_4_J4_3_0 J3_4_J4_3_1 J3_4_J4_3_2 :J4_3_w1_0 :J4_3_w2_0 :J4_3_w0_0" intLanes=":J4_3_0_0 :J4_3_0_1 :J4_3_8_0 :J4_3_3_0 :J4_3_4_0 :J4_3_9_0 :J4_3_6_0 :J4_3_6_1 :J4_3_c0_0 :J4_3_c1_0 :J4_3_c2_0" shape="488.90,380.30 471.10,380.30 470.55,382.80 469.87,383.68 468.91,384.30 467.67,384.68 466.16,384.80 466.16,395.20 468.62,395.70 469.45,396.32 470.01,397.19 470.29,398.32 470.31,399.69 488.05,401.09" radius="4.50">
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
    <junction id="RB_E" type="priority" x="268.00" y="240.00" incLanes="J3_2_RB_E_0 J3_2_RB_E_1 J3_2_RB_E_2 RB_S_RB_E_0 RB_S_RB_E_1 RB_S_RB_E_2 :RB_E_w1_0" intLanes=":RB_E_0_0 :RB_E_0_1 :RB_E_6_0 :RB_E_6_1 :RB_E_4_0 :RB_E_4_1 :RB_E_c0_0" shape="279.02,248.90 279.02,231.10 276.80,230.71 275.89,230.21 275.13,229.52 274.51,228.64 274.02,227.55 265.47,228.54 267.05,233.24 267.99,236.89 268.31,240.00 267.99,243.11 267.05,246.76 265.47,251.46 274.02,252.45 275.13,250.48 275.89,249.79 276.80,249.29 277.84,249.00" radius="3.76">
        <request index="0" response="0010000" foes="1010000" cont="0"/>
        <request index="1" response="0110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000011" foes="0001111" cont="0"/>
    </junction>
    <junction id="RB_E_J3_2_bay" type="priority" x="345.00" y="240.00" incLanes="RB_E_J3_2_0 RB_E_J3_2_1 RB_E_J3_2_2" intLanes=":RB_E_J3_2_bay_0_0 :RB_E_J3_2_bay_0_1 :RB_E_J3_2_bay_0_2" shape="352.00,240.00 352.00,227.90 348.97,228.14 346.77,228.73 343.23,230.27 341.03,230.86 338.00,231.10 338.00,240.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="RB_N" type="priority" x="240.00" y="268.00" incLanes="J2_3_RB_N_0 J2_3_RB_N_1 J2_3_RB_N_2 RB_E_RB_N_0 RB_E_RB_N_1 RB_E_RB_N_2 :RB_N_w1_0" intLanes=":RB_N_0_0 :RB_N_0_1 :RB_N_6_0 :RB_N_6_1 :RB_N_4_0 :RB_N_4_1 :RB_N_c0_0" shape="231.10,279.02 248.90,279.02 249.29,276.80 249.79,275.89 250.48,275.13 251.36,274.51 252.45,274.02 251.46,265.47 246.76,267.05 243.11,267.99 240.00,268.31 236.89,267.99 233.24,267.05 228.54,265.47 227.55,274.02 229.52,275.13 230.21,275.89 230.71,276.80 231.00,277.84" radius="3.76">
        <request index="0" response="0010000" foes="1010000" cont="0"/>
        <request index="1" response="0110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000011" foes="0001111" cont="0"/>
    </junction>
    <junction id="RB_N_J2_3_bay" type="priority" x="240.00" y="345.00" incLanes="RB_N_J2_3_0 RB_N_J2_3_1 RB_N_J2_3_2" intLanes=":RB_N_J2_3_bay_0_0 :RB_N_J2_3_bay_0_1 :RB_N_J2_3_bay_0_2" shape="240.00,352.00 252.10,352.00 251.86,348.97 251.27,346.77 249.73,343.23 249.14,341.03 248.90,338.00 240.00,338.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="RB_S" type="priority" x="240.00" y="212.00" incLanes="J2_1_RB_S_0 J2_1_RB_S_1 J2_1_RB_S_2 RB_W_RB_S_0 RB_W_RB_S_1 RB_W_RB_S_2 :RB_S_w1_0" intLanes=":RB_S_0_0 :RB_S_0_1 :RB_S_6_0 :RB_S_6_1 :RB_S_4_0 :RB_S_4_1 :RB_S_c0_0" shape="251.46,214.53 252.45,205.98 250.48,204.87 249.79,204.11 249.29,203.20 249.00,202.16 248.90,200.98 231.10,200.98 230.71,203.20 230.21,204.11 229.52,204.87 228.64,205.49 227.55,205.98 228.54,214.53 233.24,212.95 236.89,212.01 240.00,211.69 243.11,212.01 246.76,212.95" radius="3.76">
        <request index="0" response="0010000" foes="1010000" cont="0"/>
        <request index="1" response="0110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000011" foes="0001111" cont="0"/>
    </junction>
    <junction id="RB_S_J2_1_bay" type="priority" x="240.00" y="135.00" incLanes="RB_S_J2_1_0 RB_S_J2_1_1 RB_S_J2_1_2" intLanes=":RB_S_J2_1_bay_0_0 :RB_S_J2_1_bay_0_1 :RB_S_J2_1_bay_0_2" shape="231.10,142.00 240.00,142.00 240.00,128.00 227.90,128.00 228.14,131.03 228.73,133.23 230.27,136.77 230.86,138.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="RB_W" type="priority" x="212.00" y="240.00" incLanes="RB_N_RB_W_0 RB_N_RB_W_1 RB_N_RB_W_2 J1_2_RB_W_0 J1_2_RB_W_1 J1_2_RB_W_2 :RB_W_w0_0" intLanes=":RB_W_6_0 :RB_W_6_1 :RB_W_2_0 :RB_W_2_1 :RB_W_4_0 :RB_W_4_1 :RB_W_c0_0" shape="205.98,252.45 214.53,251.46 212.95,246.76 212.01,243.11 211.69,240.00 212.01,236.89 212.95,233.24 214.53,228.54 205.98,227.55 204.87,229.52 204.11,230.21 203.20,230.71 202.16,231.00 200.98,231.10 200.98,248.90 203.20,249.29 204.11,249.79 204.87,250.48 205.49,251.36" radius="3.76">
        <request index="0" response="1000000" foes="1000000" cont="1"/>
        <request index="1" response="1000000" foes="1000000" cont="1"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="0000100" foes="1000100" cont="0"/>
        <request index="5" response="0001100" foes="1001100" cont="0"/>
        <request index="6" response="0110000" foes="0110011" cont="0"/>
    </junction>
    <junction id="RB_W_J1_2_bay" type="priority" x="135.00" y="240.00" incLanes="RB_W_J1_2_0 RB_W_J1_2_1 RB_W_J1_2_2" intLanes=":RB_W_J1_2_bay_0_0 :RB_W_J1_2_bay_0_1 :RB_W_J1_2_bay_0_2" shape="142.00,248.90 142.00,240.00 128.00,240.00 128.00,252.10 131.03,251.86 133.23,251.27 136.77,249.73 138.97,249.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":J0_1_8_0" type="internal" x="-0.70" y="95.11" incLanes=":J0_1_2_0 J1_0_J0_1_1 J1_0_J0_1_2" intLanes=":J0_1_4_0 :J0_1_5_0 :J0_1_6_0 :J0_1_6_1 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_9_0" type="internal" x="9.84" y="87.79" incLanes=":J0_1_5_0" intLanes=":J0_1_2_0 :J0_1_c1_0 :J0_1_c2_0"/>
    <junction id=":J0_2_8_0" type="internal" x="-0.89" y="250.60" incLanes=":J0_2_2_0 J0_1_J0_2_1 J0_1_J0_2_2" intLanes=":J0_2_4_0 :J0_2_6_0 :J0_2_6_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_9_0" type="internal" x="5.48" y="252.60" incLanes=":J0_2_3_0" intLanes=":J0_2_6_0 :J0_2_6_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_10_0" type="internal" x="-1.03" y="230.60" incLanes=":J0_2_4_0" intLanes=":J0_2_0_0 :J0_2_0_1 :J0_2_2_0 :J0_2_6_0 :J0_2_6_1 :J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J0_2_11_0" type="internal" x="9.40" y="234.52" incLanes=":J0_2_5_0" intLanes=":J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J0_3_8_0" type="internal" x="-0.27" y="395.65" incLanes=":J0_3_2_0 J0_2_J0_3_1 J0_2_J0_3_2" intLanes=":J0_3_4_0 :J0_3_5_0 :J0_3_6_0 :J0_3_6_1 :J0_3_c0_0 :J0_3_c1_0"/>
    <junction id=":J0_3_9_0" type="internal" x="9.88" y="387.89" incLanes=":J0_3_5_0" intLanes=":J0_3_2_0 :J0_3_c1_0 :J0_3_c2_0"/>
    <junction id=":J1_0_8_0" type="internal" x="92.11" y="9.88" incLanes=":J1_0_2_0" intLanes=":J1_0_7_0 :J1_0_c0_0 :J1_0_c1_0"/>
    <junction id=":J1_0_9_0" type="internal" x="84.35" y="-0.27" incLanes=":J1_0_7_0 J2_0_J1_0_1 J2_0_J1_0_2" intLanes=":J1_0_1_0 :J1_0_2_0 :J1_0_3_0 :J1_0_3_1 :J1_0_c0_0 :J1_0_c2_0"/>
    <junction id=":J1_2_14_0" type="internal" x="84.30" y="245.94" incLanes=":J1_2_0_0" intLanes=":J1_2_4_0 :J1_2_4_1 :J1_2_9_0 :J1_2_c0_0 :J1_2_c3_0"/>
    <junction id=":J1_2_15_0" type="internal" x="89.11" y="248.64" incLanes=":J1_2_2_0 J1_1_J1_2_1" intLanes=":J1_2_4_0 :J1_2_4_1 :J1_2_6_0 :J1_2_7_0 :J1_2_8_0 :J1_2_11_0 :J1_2_11_1 :J1_2_13_0 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_16_0" type="internal" x="92.24" y="252.60" incLanes=":J1_2_3_0" intLanes=":J1_2_8_0 :J1_2_13_0 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_17_0" type="internal" x="94.96" y="240.51" incLanes=":J1_2_6_0 J0_2_J1_2.L_1 J0_2_J1_2.L_2" intLanes=":J1_2_1_0 :J1_2_2_0 :J1_2_8_0 :J1_2_9_0 :J1_2_10_0 :J1_2_11_0 :J1_2_11_1 :J1_2_c1_0 :J1_2_c2_0"/>
    <junction id=":J1_2_18_0" type="internal" x="95.70" y="234.06" incLanes=":J1_2_7_0" intLanes=":J1_2_2_0 :J1_2_11_0 :J1_2_11_1 :J1_2_c1_0 :J1_2_c2_0"/>
    <junction id=":J1_2_19_0" type="internal" x="90.89" y="231.36" incLanes=":J1_2_9_0 J1_3_J1_2_1" intLanes=":J1_2_0_0 :J1_2_1_0 :J1_2_4_0 :J1_2_4_1 :J1_2_6_0 :J1_2_11_0 :J1_2_11_1 :J1_2_13_0 :J1_2_c2_0 :J1_2_c3_0"/>
    <junction id=":J1_2_20_0" type="internal" x="87.76" y="227.40" incLanes=":J1_2_10_0" intLanes=":J1_2_1_0 :J1_2_6_0 :J1_2_c2_0 :J1_2_c3_0"/>
    <junction id=":J1_2_21_0" type="internal" x="85.04" y="239.49" incLanes=":J1_2_13_0 RB_W_J1_2.L_1 RB_W_J1_2.L_2" intLanes=":J1_2_1_0 :J1_2_2_0 :J1_2_3_0 :J1_2_4_0 :J1_2_4_1 :J1_2_8_0 :J1_2_9_0 :J1_2_c0_0 :J1_2_c3_0"/>
    <junction id=":J1_4_8_0" type="internal" x="95.11" y="480.70" incLanes=":J1_4_2_0 J0_3_J1_4_1 J0_3_J1_4_2" intLanes=":J1_4_4_0 :J1_4_5_0 :J1_4_6_0 :J1_4_6_1 :J1_4_c0_0 :J1_4_c1_0"/>
    <junction id=":J1_4_9_0" type="internal" x="87.79" y="470.16" incLanes=":J1_4_5_0" intLanes=":J1_4_2_0 :J1_4_c1_0 :J1_4_c2_0"/>
    <junction id=":J2_0_8_0" type="internal" x="227.40" y="5.48" incLanes=":J2_0_0_0" intLanes=":J2_0_3_0 :J2_0_3_1 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_0_9_0" type="internal" x="249.40" y="-1.03" incLanes=":J2_0_1_0" intLanes=":J2_0_3_0 :J2_0_3_1 :J2_0_5_0 :J2_0_5_1 :J2_0_7_0 :J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_10_0" type="internal" x="245.48" y="9.40" incLanes=":J2_0_2_0" intLanes=":J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_11_0" type="internal" x="229.40" y="-0.89" incLanes=":J2_0_7_0 J3_0_J2_0_1 J3_0_J2_0_2" intLanes=":J2_0_1_0 :J2_0_3_0 :J2_0_3_1 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_1_14_0" type="internal" x="227.40" y="92.24" incLanes=":J2_1_0_0" intLanes=":J2_1_5_0 :J2_1_10_0 :J2_1_c0_0 :J2_1_c3_0"/>
    <junction id=":J2_1_15_0" type="internal" x="239.49" y="94.96" incLanes=":J2_1_3_0 J2_0_J2_1.L_1 J2_0_J2_1.L_2" intLanes=":J2_1_5_0 :J2_1_6_0 :J2_1_7_0 :J2_1_8_0 :J2_1_8_1 :J2_1_12_0 :J2_1_13_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_16_0" type="internal" x="245.94" y="95.70" incLanes=":J2_1_4_0" intLanes=":J2_1_8_0 :J2_1_8_1 :J2_1_13_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_17_0" type="internal" x="248.64" y="90.89" incLanes=":J2_1_6_0 J1_1_J2_1_1" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_3_0 :J2_1_8_0 :J2_1_8_1 :J2_1_10_0 :J2_1_11_0 :J2_1_12_0 :J2_1_c1_0 :J2_1_c2_0"/>
    <junction id=":J2_1_18_0" type="internal" x="252.60" y="87.76" incLanes=":J2_1_7_0" intLanes=":J2_1_3_0 :J2_1_12_0 :J2_1_c1_0 :J2_1_c2_0"/>
    <junction id=":J2_1_19_0" type="internal" x="240.51" y="85.04" incLanes=":J2_1_10_0 RB_S_J2_1.L_1 RB_S_J2_1.L_2" intLanes=":J2_1_0_0 :J2_1_1_0 :J2_1_1_1 :J2_1_5_0 :J2_1_6_0 :J2_1_12_0 :J2_1_13_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_20_0" type="internal" x="234.06" y="84.30" incLanes=":J2_1_11_0" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_6_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_21_0" type="internal" x="231.36" y="89.11" incLanes=":J2_1_13_0 J3_1_J2_1_1" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_3_0 :J2_1_4_0 :J2_1_5_0 :J2_1_8_0 :J2_1_8_1 :J2_1_10_0 :J2_1_c0_0 :J2_1_c3_0"/>
    <junction id=":J2_3_14_0" type="internal" x="226.47" y="383.04" incLanes=":J2_3_0_0" intLanes=":J2_3_5_0 :J2_3_10_0 :J2_3_c0_0 :J2_3_c3_0"/>
    <junction id=":J2_3_15_0" type="internal" x="239.37" y="395.49" incLanes=":J2_3_3_0 RB_N_J2_3.L_1 RB_N_J2_3.L_2" intLanes=":J2_3_5_0 :J2_3_6_0 :J2_3_7_0 :J2_3_8_0 :J2_3_8_1 :J2_3_12_0 :J2_3_13_0 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_16_0" type="internal" x="245.94" y="395.70" incLanes=":J2_3_4_0" intLanes=":J2_3_8_0 :J2_3_8_1 :J2_3_13_0 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_17_0" type="internal" x="247.58" y="389.76" incLanes=":J2_3_6_0 J1_3_J2_3_1" intLanes=":J2_3_1_0 :J2_3_1_1 :J2_3_3_0 :J2_3_8_0 :J2_3_8_1 :J2_3_10_0 :J2_3_11_0 :J2_3_12_0 :J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J2_3_18_0" type="internal" x="252.60" y="387.16" incLanes=":J2_3_7_0" intLanes=":J2_3_3_0 :J2_3_12_0 :J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J2_3_19_0" type="internal" x="240.62" y="377.03" incLanes=":J2_3_10_0 J2_4_J2_3.L_1 J2_4_J2_3.L_2" intLanes=":J2_3_0_0 :J2_3_1_0 :J2_3_1_1 :J2_3_5_0 :J2_3_6_0 :J2_3_12_0 :J2_3_13_0 :J2_3_c2_0 :J2_3_c3_0"/>
    <junction id=":J2_3_20_0" type="internal" x="234.61" y="376.68" incLanes=":J2_3_11_0" intLanes=":J2_3_1_0 :J2_3_1_1 :J2_3_6_0 :J2_3_c2_0 :J2_3_c3_0"/>
    <junction id=":J2_3_21_0" type="internal" x="230.19" y="381.19" incLanes=":J2_3_13_0 J3_3_J2_3_1" intLanes=":J2_3_1_0 :J2_3_1_1 :J2_3_3_0 :J2_3_4_0 :J2_3_5_0 :J2_3_8_0 :J2_3_8_1 :J2_3_10_0 :J2_3_c0_0 :J2_3_c3_0"/>
    <junction id=":J2_4_8_0" type="internal" x="250.60" y="480.89" incLanes=":J2_4_2_0 J1_4_J2_4_1 J1_4_J2_4_2" intLanes=":J2_4_4_0 :J2_4_6_0 :J2_4_6_1 :J2_4_c0_0 :J2_4_c1_0"/>
    <junction id=":J2_4_9_0" type="internal" x="252.60" y="474.52" incLanes=":J2_4_3_0" intLanes=":J2_4_6_0 :J2_4_6_1 :J2_4_c0_0 :J2_4_c1_0"/>
    <junction id=":J2_4_10_0" type="internal" x="230.60" y="481.03" incLanes=":J2_4_4_0" intLanes=":J2_4_0_0 :J2_4_0_1 :J2_4_2_0 :J2_4_6_0 :J2_4_6_1 :J2_4_c1_0 :J2_4_c2_0"/>
    <junction id=":J2_4_11_0" type="internal" x="234.52" y="470.60" incLanes=":J2_4_5_0" intLanes=":J2_4_c1_0 :J2_4_c2_0"/>
    <junction id=":J3_0_8_0" type="internal" x="392.21" y="9.84" incLanes=":J3_0_2_0" intLanes=":J3_0_7_0 :J3_0_c0_0 :J3_0_c1_0"/>
    <junction id=":J3_0_9_0" type="internal" x="384.89" y="-0.70" incLanes=":J3_0_7_0 J4_1_J3_0_1 J4_1_J3_0_2" intLanes=":J3_0_1_0 :J3_0_2_0 :J3_0_3_0 :J3_0_3_1 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_2_14_0" type="internal" x="374.83" y="245.18" incLanes=":J3_2_0_0" intLanes=":J3_2_4_0 :J3_2_4_1 :J3_2_9_0 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_2_15_0" type="internal" x="388.65" y="253.73" incLanes=":J3_2_2_0 J3_1_J3_2_1" intLanes=":J3_2_4_0 :J3_2_4_1 :J3_2_6_0 :J3_2_7_0 :J3_2_8_0 :J3_2_11_0 :J3_2_11_1 :J3_2_13_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_16_0" type="internal" x="392.24" y="252.60" incLanes=":J3_2_3_0" intLanes=":J3_2_8_0 :J3_2_13_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_17_0" type="internal" x="394.53" y="240.60" incLanes=":J3_2_6_0 RB_E_J3_2.L_1 RB_E_J3_2.L_2" intLanes=":J3_2_1_0 :J3_2_2_0 :J3_2_8_0 :J3_2_9_0 :J3_2_10_0 :J3_2_11_0 :J3_2_11_1 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_18_0" type="internal" x="395.70" y="234.58" incLanes=":J3_2_7_0" intLanes=":J3_2_2_0 :J3_2_11_0 :J3_2_11_1 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_19_0" type="internal" x="381.20" y="226.26" incLanes=":J3_2_9_0 J3_3_J3_2_1" intLanes=":J3_2_0_0 :J3_2_1_0 :J3_2_4_0 :J3_2_4_1 :J3_2_6_0 :J3_2_11_0 :J3_2_11_1 :J3_2_13_0 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_20_0" type="internal" x="377.58" y="225.50" incLanes=":J3_2_10_0" intLanes=":J3_2_1_0 :J3_2_6_0 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_21_0" type="internal" x="380.08" y="239.62" incLanes=":J3_2_13_0 J4_2_J3_2.L_1 J4_2_J3_2.L_2" intLanes=":J3_2_1_0 :J3_2_2_0 :J3_2_3_0 :J3_2_4_0 :J3_2_4_1 :J3_2_8_0 :J3_2_9_0 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_4_8_0" type="internal" x="395.65" y="480.27" incLanes=":J3_4_2_0 J2_4_J3_4_1 J2_4_J3_4_2" intLanes=":J3_4_4_0 :J3_4_5_0 :J3_4_6_0 :J3_4_6_1 :J3_4_c0_0 :J3_4_c1_0"/>
    <junction id=":J3_4_9_0" type="internal" x="387.89" y="470.12" incLanes=":J3_4_5_0" intLanes=":J3_4_2_0 :J3_4_c1_0 :J3_4_c2_0"/>
    <junction id=":J4_1_8_0" type="internal" x="470.12" y="92.11" incLanes=":J4_1_0_0" intLanes=":J4_1_5_0 :J4_1_c0_0 :J4_1_c2_0"/>
    <junction id=":J4_1_9_0" type="internal" x="480.27" y="84.35" incLanes=":J4_1_5_0 J4_2_J4_1_1 J4_2_J4_1_2" intLanes=":J4_1_0_0 :J4_1_1_0 :J4_1_1_1 :J4_1_7_0 :J4_1_c1_0 :J4_1_c2_0"/>
    <junction id=":J4_2_8_0" type="internal" x="470.60" y="245.48" incLanes=":J4_2_0_0" intLanes=":J4_2_c0_0 :J4_2_c2_0"/>
    <junction id=":J4_2_9_0" type="internal" x="480.89" y="229.40" incLanes=":J4_2_5_0 J4_3_J4_2_1 J4_3_J4_2_2" intLanes=":J4_2_1_0 :J4_2_1_1 :J4_2_7_0 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_10_0" type="internal" x="474.52" y="227.40" incLanes=":J4_2_6_0" intLanes=":J4_2_1_0 :J4_2_1_1 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_11_0" type="internal" x="481.03" y="249.40" incLanes=":J4_2_7_0" intLanes=":J4_2_1_0 :J4_2_1_1 :J4_2_3_0 :J4_2_3_1 :J4_2_5_0 :J4_2_c0_0 :J4_2_c2_0"/>
    <junction id=":J4_3_8_0" type="internal" x="480.70" y="384.89" incLanes=":J4_3_2_0 J3_4_J4_3_1 J3_4_J4_3_2" intLanes=":J4_3_4_0 :J4_3_5_0 :J4_3_6_0 :J4_3_6_1 :J4_3_c0_0 :J4_3_c1_0"/>
    <junction id=":J4_3_9_0" type="internal" x="470.16" y="392.21" incLanes=":J4_3_5_0" intLanes=":J4_3_2_0 :J4_3_c1_0 :J4_3_c2_0"/>
    <junction id=":RB_E_6_0" type="internal" x="275.02" y="234.09" incLanes=":RB_E_2_0" intLanes=":RB_E_c0_0"/>
    <junction id=":RB_E_6_1" type="internal" x="275.02" y="236.38" incLanes=":RB_E_2_1" intLanes=":RB_E_c0_0"/>
    <junction id=":RB_N_6_0" type="internal" x="245.91" y="275.02" incLanes=":RB_N_2_0" intLanes=":RB_N_c0_0"/>
    <junction id=":RB_N_6_1" type="internal" x="243.62" y="275.02" incLanes=":RB_N_2_1" intLanes=":RB_N_c0_0"/>
    <junction id=":RB_S_6_0" type="internal" x="234.09" y="204.98" incLanes=":RB_S_2_0" intLanes=":RB_S_c0_0"/>
    <junction id=":RB_S_6_1" type="internal" x="236.38" y="204.98" incLanes=":RB_S_2_1" intLanes=":RB_S_c0_0"/>
    <junction id=":RB_W_6_0" type="internal" x="204.98" y="245.91" incLanes=":RB_W_0_0" intLanes=":RB_W_c0_0"/>
    <junction id=":RB_W_6_1" type="internal" x="204.98" y="243.62" incLanes=":RB_W_0_1" intLanes=":RB_W_c0_0"/>

    <connection from="J0_1_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_5_0" tl="J0_2" linkIndex="5" dir="r" state="o"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_6_0" tl="J0_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="2" toLane="2" via=":J0_2_6_1" tl="J0_2" linkIndex="7" dir="s" state="o"/>
    <connection from="J0_1_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_5_0" dir="s" state="M"/>
    <connection from="J0_1_J1_0" to="J1_0_J2_0" fromLane="2" toLane="2" via=":J1_0_5_1" dir="s" state="M"/>
    <connection from="J0_1_J1_0" to="J1_0_J1_1" fromLane="2" toLane="1" via=":J1_0_7_0" dir="l" state="m"/>
    <connection from="J0_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_9_0" dir="r" state="w"/>
    <connection from="J0_1_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_10_0" dir="s" state="w"/>
    <connection from="J0_1_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_11_0" dir="l" state="w"/>
    <connection from="J0_2_J0_1" to="J0_1_J1_0" fromLane="1" toLane="1" via=":J0_1_0_0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_1_J1_0" fromLane="2" toLane="2" via=":J0_1_0_1" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_1_J1_1" fromLane="2" toLane="1" via=":J0_1_2_0" dir="l" state="m"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_3" fromLane="1" toLane="1" via=":J0_3_5_0" dir="r" state="m"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_4" fromLane="1" toLane="1" via=":J0_3_6_0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_4" fromLane="2" toLane="2" via=":J0_3_6_1" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J0_2_J1_2.L" fromLane="1" toLane="1" via=":J0_2_J1_2_bay_0_0" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J0_2_J1_2.L" fromLane="2" toLane="2" via=":J0_2_J1_2_bay_0_1" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J0_2_J1_2.L" fromLane="2" toLane="3" via=":J0_2_J1_2_bay_0_2" dir="s" state="M"/>
    <connection from="J0_2_J1_2.L" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_10_0" tl="J1_2" linkIndex="10" dir="r" state="o"/>
    <connection from="J0_2_J1_2.L" to="J1_2_RB_W" fromLane="1" toLane="1" via=":J1_2_11_0" tl="J1_2" linkIndex="11" dir="s" state="o"/>
    <connection from="J0_2_J1_2.L" to="J1_2_RB_W" fromLane="2" toLane="2" via=":J1_2_11_1" tl="J1_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J0_2_J1_2.L" to="J1_2_J1_3" fromLane="3" toLane="1" via=":J1_2_13_0" tl="J1_2" linkIndex="13" dir="l" state="o"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="1" toLane="1" via=":J0_3_J0_2_bay_0_0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="2" toLane="2" via=":J0_3_J0_2_bay_0_1" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="2" toLane="3" via=":J0_3_J0_2_bay_0_2" dir="s" state="M"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_0_0" tl="J0_2" linkIndex="0" dir="s" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J0_1" fromLane="2" toLane="2" via=":J0_2_0_1" tl="J0_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J1_2" fromLane="3" toLane="2" via=":J0_2_2_0" tl="J0_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J0_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_9_0" dir="r" state="w"/>
    <connection from="J0_3_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_10_0" dir="s" state="w"/>
    <connection from="J0_3_J1_3" to="J1_3_J1_4" fromLane="1" toLane="1" via=":J1_3_11_0" dir="l" state="w"/>
    <connection from="J0_3_J1_4" to="J1_4_J1_3" fromLane="1" toLane="1" via=":J1_4_5_0" dir="r" state="m"/>
    <connection from="J0_3_J1_4" to="J1_4_J2_4" fromLane="1" toLane="1" via=":J1_4_6_0" dir="s" state="M"/>
    <connection from="J0_3_J1_4" to="J1_4_J2_4" fromLane="2" toLane="2" via=":J1_4_6_1" dir="s" state="M"/>
    <connection from="J1_0_J0_1" to="J0_1_J1_1" fromLane="1" toLane="1" via=":J0_1_5_0" dir="r" state="m"/>
    <connection from="J1_0_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_6_0" dir="s" state="M"/>
    <connection from="J1_0_J0_1" to="J0_1_J0_2" fromLane="2" toLane="2" via=":J0_1_6_1" dir="s" state="M"/>
    <connection from="J1_0_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_6_0" dir="r" state="w"/>
    <connection from="J1_0_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_7_0" dir="s" state="w"/>
    <connection from="J1_0_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_8_0" dir="l" state="w"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="1" toLane="1" via=":J1_0_J2_0_bay_0_0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="2" toLane="2" via=":J1_0_J2_0_bay_0_1" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="2" toLane="3" via=":J1_0_J2_0_bay_0_2" dir="s" state="M"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J3_0" fromLane="1" toLane="1" via=":J2_0_5_0" tl="J2_0" linkIndex="5" dir="s" state="o"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J3_0" fromLane="2" toLane="2" via=":J2_0_5_1" tl="J2_0" linkIndex="6" dir="s" state="o"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J2_1" fromLane="3" toLane="2" via=":J2_0_7_0" tl="J2_0" linkIndex="7" dir="l" state="o"/>
    <connection from="J1_1_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_3_0" dir="r" state="s"/>
    <connection from="J1_1_J0_1" to="J0_1_J1_0" fromLane="1" toLane="2" via=":J0_1_4_0" dir="l" state="s"/>
    <connection from="J1_1_J1_0" to="J1_0_J0_1" fromLane="1" toLane="1" via=":J1_0_0_0" dir="r" state="s"/>
    <connection from="J1_1_J1_0" to="J1_0_J2_0" fromLane="1" toLane="2" via=":J1_0_1_0" dir="l" state="s"/>
    <connection from="J1_1_J1_2" to="J1_2_RB_W" fromLane="1" toLane="1" via=":J1_2_7_0" tl="J1_2" linkIndex="7" dir="r" state="o"/>
    <connection from="J1_1_J1_2" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_8_0" tl="J1_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J1_1_J1_2" to="J1_2_J0_2" fromLane="1" toLane="2" via=":J1_2_9_0" tl="J1_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_11_0" tl="J2_1" linkIndex="11" dir="r" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_12_0" tl="J2_1" linkIndex="12" dir="s" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_RB_S" fromLane="1" toLane="2" via=":J2_1_13_0" tl="J2_1" linkIndex="13" dir="l" state="o"/>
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
    <connection from="J1_2_RB_W" to="RB_W_RB_S" fromLane="1" toLane="1" via=":RB_W_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="J1_2_RB_W" to="RB_W_RB_S" fromLane="2" toLane="2" via=":RB_W_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="J1_3_J0_3" to="J0_3_J1_4" fromLane="1" toLane="1" via=":J0_3_3_0" dir="r" state="s"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_2" fromLane="1" toLane="2" via=":J0_3_4_0" dir="l" state="s"/>
    <connection from="J1_3_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_0_0" tl="J1_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J1_3_J1_2" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_1_0" tl="J1_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J1_3_J1_2" to="J1_2_RB_W" fromLane="1" toLane="2" via=":J1_2_2_0" tl="J1_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J1_3_J1_4" to="J1_4_J2_4" fromLane="1" toLane="1" via=":J1_4_3_0" dir="r" state="s"/>
    <connection from="J1_3_J1_4" to="J1_4_J0_3" fromLane="1" toLane="2" via=":J1_4_4_0" dir="l" state="s"/>
    <connection from="J1_3_J2_3" to="J2_3_RB_N" fromLane="1" toLane="1" via=":J2_3_11_0" tl="J2_3" linkIndex="11" dir="r" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_12_0" tl="J2_3" linkIndex="12" dir="s" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J2_4" fromLane="1" toLane="2" via=":J2_3_13_0" tl="J2_3" linkIndex="13" dir="l" state="o"/>
    <connection from="J1_4_J0_3" to="J0_3_J0_2" fromLane="1" toLane="1" via=":J0_3_0_0" dir="s" state="M"/>
    <connection from="J1_4_J0_3" to="J0_3_J0_2" fromLane="2" toLane="2" via=":J0_3_0_1" dir="s" state="M"/>
    <connection from="J1_4_J0_3" to="J0_3_J1_3" fromLane="2" toLane="1" via=":J0_3_2_0" dir="l" state="m"/>
    <connection from="J1_4_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_0_0" dir="r" state="w"/>
    <connection from="J1_4_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_1_0" dir="s" state="w"/>
    <connection from="J1_4_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_2_0" dir="l" state="w"/>
    <connection from="J1_4_J2_4" to="J2_4_J2_3" fromLane="1" toLane="1" via=":J2_4_5_0" tl="J2_4" linkIndex="5" dir="r" state="o"/>
    <connection from="J1_4_J2_4" to="J2_4_J3_4" fromLane="1" toLane="1" via=":J2_4_6_0" tl="J2_4" linkIndex="6" dir="s" state="o"/>
    <connection from="J1_4_J2_4" to="J2_4_J3_4" fromLane="2" toLane="2" via=":J2_4_6_1" tl="J2_4" linkIndex="7" dir="s" state="o"/>
    <connection from="J2_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_2_0" dir="r" state="m"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_1" fromLane="1" toLane="1" via=":J1_0_3_0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_1" fromLane="2" toLane="2" via=":J1_0_3_1" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="1" toLane="1" via=":J2_0_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="2" toLane="2" via=":J2_0_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="2" toLane="3" via=":J2_0_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_7_0" tl="J2_1" linkIndex="7" dir="r" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_RB_S" fromLane="1" toLane="1" via=":J2_1_8_0" tl="J2_1" linkIndex="8" dir="s" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_RB_S" fromLane="2" toLane="2" via=":J2_1_8_1" tl="J2_1" linkIndex="9" dir="s" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J1_1" fromLane="3" toLane="1" via=":J2_1_10_0" tl="J2_1" linkIndex="10" dir="l" state="o"/>
    <connection from="J2_0_J3_0" to="J3_0_J4_1" fromLane="1" toLane="1" via=":J3_0_5_0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to="J3_0_J4_1" fromLane="2" toLane="2" via=":J3_0_5_1" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to="J3_0_J3_1" fromLane="2" toLane="1" via=":J3_0_7_0" dir="l" state="m"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_3_0" dir="r" state="w"/>
    <connection from="J2_1_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_4_0" dir="s" state="w"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_5_0" dir="l" state="w"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="1" toLane="1" via=":J2_1_J2_0_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="2" toLane="2" via=":J2_1_J2_0_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="2" toLane="3" via=":J2_1_J2_0_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J2_0.L" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_0_0" tl="J2_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_1_J2_0.L" to="J2_0_J3_0" fromLane="3" toLane="2" via=":J2_0_1_0" tl="J2_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_9_0" dir="r" state="w"/>
    <connection from="J2_1_J3_1" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_10_0" dir="s" state="w"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_11_0" dir="l" state="w"/>
    <connection from="J2_1_RB_S" to="RB_S_RB_E" fromLane="1" toLane="1" via=":RB_S_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="J2_1_RB_S" to="RB_S_RB_E" fromLane="2" toLane="2" via=":RB_S_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="J2_3_J1_3" to="J1_3_J1_4" fromLane="1" toLane="1" via=":J1_3_3_0" dir="r" state="w"/>
    <connection from="J2_3_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_4_0" dir="s" state="w"/>
    <connection from="J2_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_5_0" dir="l" state="w"/>
    <connection from="J2_3_J2_4" to="J2_3_J2_4.L" fromLane="1" toLane="1" via=":J2_3_J2_4_bay_0_0" dir="s" state="M"/>
    <connection from="J2_3_J2_4" to="J2_3_J2_4.L" fromLane="2" toLane="2" via=":J2_3_J2_4_bay_0_1" dir="s" state="M"/>
    <connection from="J2_3_J2_4" to="J2_3_J2_4.L" fromLane="2" toLane="3" via=":J2_3_J2_4_bay_0_2" dir="s" state="M"/>
    <connection from="J2_3_J2_4.L" to="J2_4_J3_4" fromLane="1" toLane="1" via=":J2_4_3_0" tl="J2_4" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_3_J2_4.L" to="J2_4_J1_4" fromLane="3" toLane="2" via=":J2_4_4_0" tl="J2_4" linkIndex="4" dir="l" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_9_0" dir="r" state="w"/>
    <connection from="J2_3_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_10_0" dir="s" state="w"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_4" fromLane="1" toLane="1" via=":J3_3_11_0" dir="l" state="w"/>
    <connection from="J2_3_RB_N" to="RB_N_RB_W" fromLane="1" toLane="1" via=":RB_N_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="J2_3_RB_N" to="RB_N_RB_W" fromLane="2" toLane="2" via=":RB_N_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="J2_4_J1_4" to="J1_4_J0_3" fromLane="1" toLane="1" via=":J1_4_0_0" dir="s" state="M"/>
    <connection from="J2_4_J1_4" to="J1_4_J0_3" fromLane="2" toLane="2" via=":J1_4_0_1" dir="s" state="M"/>
    <connection from="J2_4_J1_4" to="J1_4_J1_3" fromLane="2" toLane="1" via=":J1_4_2_0" dir="l" state="m"/>
    <connection from="J2_4_J2_3" to="J2_4_J2_3.L" fromLane="1" toLane="1" via=":J2_4_J2_3_bay_0_0" dir="s" state="M"/>
    <connection from="J2_4_J2_3" to="J2_4_J2_3.L" fromLane="2" toLane="2" via=":J2_4_J2_3_bay_0_1" dir="s" state="M"/>
    <connection from="J2_4_J2_3" to="J2_4_J2_3.L" fromLane="2" toLane="3" via=":J2_4_J2_3_bay_0_2" dir="s" state="M"/>
    <connection from="J2_4_J2_3.L" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_0_0" tl="J2_3" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_4_J2_3.L" to="J2_3_RB_N" fromLane="1" toLane="1" via=":J2_3_1_0" tl="J2_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_4_J2_3.L" to="J2_3_RB_N" fromLane="2" toLane="2" via=":J2_3_1_1" tl="J2_3" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_4_J2_3.L" to="J2_3_J3_3" fromLane="3" toLane="1" via=":J2_3_3_0" tl="J2_3" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_4_J3_4" to="J3_4_J3_3" fromLane="1" toLane="1" via=":J3_4_5_0" dir="r" state="m"/>
    <connection from="J2_4_J3_4" to="J3_4_J4_3" fromLane="1" toLane="1" via=":J3_4_6_0" dir="s" state="M"/>
    <connection from="J2_4_J3_4" to="J3_4_J4_3" fromLane="2" toLane="2" via=":J3_4_6_1" dir="s" state="M"/>
    <connection from="J3_0_J2_0" to="J2_0_J2_1" fromLane="1" toLane="1" via=":J2_0_2_0" tl="J2_0" linkIndex="2" dir="r" state="o"/>
    <connection from="J3_0_J2_0" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_3_0" tl="J2_0" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_0_J2_0" to="J2_0_J1_0" fromLane="2" toLane="2" via=":J2_0_3_1" tl="J2_0" linkIndex="4" dir="s" state="o"/>
    <connection from="J3_0_J3_1" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_6_0" dir="r" state="w"/>
    <connection from="J3_0_J3_1" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_7_0" dir="s" state="w"/>
    <connection from="J3_0_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_8_0" dir="l" state="w"/>
    <connection from="J3_0_J4_1" to="J4_1_J4_2" fromLane="1" toLane="1" via=":J4_1_3_0" dir="s" state="M"/>
    <connection from="J3_0_J4_1" to="J4_1_J4_2" fromLane="2" toLane="2" via=":J4_1_3_1" dir="s" state="M"/>
    <connection from="J3_0_J4_1" to="J4_1_J3_1" fromLane="2" toLane="1" via=":J4_1_5_0" dir="l" state="m"/>
    <connection from="J3_1_J2_1" to="J2_1_RB_S" fromLane="1" toLane="1" via=":J2_1_4_0" tl="J2_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_1_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_5_0" tl="J2_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_1_J2_1" to="J2_1_J2_0" fromLane="1" toLane="2" via=":J2_1_6_0" tl="J2_1" linkIndex="6" dir="l" state="o"/>
    <connection from="J3_1_J3_0" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_0_0" dir="r" state="s"/>
    <connection from="J3_1_J3_0" to="J3_0_J4_1" fromLane="1" toLane="2" via=":J3_0_1_0" dir="l" state="s"/>
    <connection from="J3_1_J3_2" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_7_0" tl="J3_2" linkIndex="7" dir="r" state="o"/>
    <connection from="J3_1_J3_2" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_8_0" tl="J3_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J3_1_J3_2" to="J3_2_RB_E" fromLane="1" toLane="2" via=":J3_2_9_0" tl="J3_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J3_1_J4_1" to="J4_1_J3_0" fromLane="1" toLane="1" via=":J4_1_6_0" dir="r" state="s"/>
    <connection from="J3_1_J4_1" to="J4_1_J4_2" fromLane="1" toLane="2" via=":J4_1_7_0" dir="l" state="s"/>
    <connection from="J3_2_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_0_0" dir="r" state="w"/>
    <connection from="J3_2_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_1_0" dir="s" state="w"/>
    <connection from="J3_2_J3_1" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_2_0" dir="l" state="w"/>
    <connection from="J3_2_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_6_0" dir="r" state="w"/>
    <connection from="J3_2_J3_3" to="J3_3_J3_4" fromLane="1" toLane="1" via=":J3_3_7_0" dir="s" state="w"/>
    <connection from="J3_2_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_8_0" dir="l" state="w"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="1" toLane="1" via=":J3_2_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="2" toLane="2" via=":J3_2_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="2" toLane="3" via=":J3_2_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_6_0" tl="J4_2" linkIndex="6" dir="r" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J4_3" fromLane="3" toLane="2" via=":J4_2_7_0" tl="J4_2" linkIndex="7" dir="l" state="o"/>
    <connection from="J3_2_RB_E" to="RB_E_RB_N" fromLane="1" toLane="1" via=":RB_E_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="J3_2_RB_E" to="RB_E_RB_N" fromLane="2" toLane="2" via=":RB_E_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="J3_3_J2_3" to="J2_3_J2_4" fromLane="1" toLane="1" via=":J2_3_4_0" tl="J2_3" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_3_J2_3" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_5_0" tl="J2_3" linkIndex="5" dir="s" state="o"/>
    <connection from="J3_3_J2_3" to="J2_3_RB_N" fromLane="1" toLane="2" via=":J2_3_6_0" tl="J2_3" linkIndex="6" dir="l" state="o"/>
    <connection from="J3_3_J3_2" to="J3_2_RB_E" fromLane="1" toLane="1" via=":J3_2_0_0" tl="J3_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_3_J3_2" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_1_0" tl="J3_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_3_J3_2" to="J3_2_J4_2" fromLane="1" toLane="2" via=":J3_2_2_0" tl="J3_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J3_3_J3_4" to="J3_4_J4_3" fromLane="1" toLane="1" via=":J3_4_3_0" dir="r" state="s"/>
    <connection from="J3_3_J3_4" to="J3_4_J2_4" fromLane="1" toLane="2" via=":J3_4_4_0" dir="l" state="s"/>
    <connection from="J3_3_J4_3" to="J4_3_J4_2" fromLane="1" toLane="1" via=":J4_3_3_0" dir="r" state="s"/>
    <connection from="J3_3_J4_3" to="J4_3_J3_4" fromLane="1" toLane="2" via=":J4_3_4_0" dir="l" state="s"/>
    <connection from="J3_4_J2_4" to="J3_4_J2_4.L" fromLane="1" toLane="1" via=":J3_4_J2_4_bay_0_0" dir="s" state="M"/>
    <connection from="J3_4_J2_4" to="J3_4_J2_4.L" fromLane="2" toLane="2" via=":J3_4_J2_4_bay_0_1" dir="s" state="M"/>
    <connection from="J3_4_J2_4" to="J3_4_J2_4.L" fromLane="2" toLane="3" via=":J3_4_J2_4_bay_0_2" dir="s" state="M"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J1_4" fromLane="1" toLane="1" via=":J2_4_0_0" tl="J2_4" linkIndex="0" dir="s" state="o"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J1_4" fromLane="2" toLane="2" via=":J2_4_0_1" tl="J2_4" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_4_J2_4.L" to="J2_4_J2_3" fromLane="3" toLane="2" via=":J2_4_2_0" tl="J2_4" linkIndex="2" dir="l" state="o"/>
    <connection from="J3_4_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_0_0" dir="r" state="w"/>
    <connection from="J3_4_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_1_0" dir="s" state="w"/>
    <connection from="J3_4_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_2_0" dir="l" state="w"/>
    <connection from="J3_4_J4_3" to="J4_3_J3_3" fromLane="1" toLane="1" via=":J4_3_5_0" dir="r" state="m"/>
    <connection from="J3_4_J4_3" to="J4_3_J4_2" fromLane="1" toLane="1" via=":J4_3_6_0" dir="s" state="M"/>
    <connection from="J3_4_J4_3" to="J4_3_J4_2" fromLane="2" toLane="2" via=":J4_3_6_1" dir="s" state="M"/>
    <connection from="J4_1_J3_0" to="J3_0_J3_1" fromLane="1" toLane="1" via=":J3_0_2_0" dir="r" state="m"/>
    <connection from="J4_1_J3_0" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_3_0" dir="s" state="M"/>
    <connection from="J4_1_J3_0" to="J3_0_J2_0" fromLane="2" toLane="2" via=":J3_0_3_1" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_3_0" dir="r" state="w"/>
    <connection from="J4_1_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_4_0" dir="s" state="w"/>
    <connection from="J4_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_5_0" dir="l" state="w"/>
    <connection from="J4_1_J4_2" to="J4_1_J4_2.L" fromLane="1" toLane="1" via=":J4_1_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to="J4_1_J4_2.L" fromLane="2" toLane="2" via=":J4_1_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to="J4_1_J4_2.L" fromLane="2" toLane="3" via=":J4_1_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_3_0" tl="J4_2" linkIndex="3" dir="s" state="o"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J4_3" fromLane="2" toLane="2" via=":J4_2_3_1" tl="J4_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J4_1_J4_2.L" to="J4_2_J3_2" fromLane="3" toLane="2" via=":J4_2_5_0" tl="J4_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="1" toLane="1" via=":J4_2_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="2" toLane="2" via=":J4_2_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="2" toLane="3" via=":J4_2_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_3_0" tl="J3_2" linkIndex="3" dir="r" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_RB_E" fromLane="1" toLane="1" via=":J3_2_4_0" tl="J3_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_RB_E" fromLane="2" toLane="2" via=":J3_2_4_1" tl="J3_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_1" fromLane="3" toLane="1" via=":J3_2_6_0" tl="J3_2" linkIndex="6" dir="l" state="o"/>
    <connection from="J4_2_J4_1" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_0_0" dir="r" state="m"/>
    <connection from="J4_2_J4_1" to="J4_1_J3_0" fromLane="1" toLane="1" via=":J4_1_1_0" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to="J4_1_J3_0" fromLane="2" toLane="2" via=":J4_1_1_1" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to="J4_3_J3_4" fromLane="1" toLane="1" via=":J4_3_0_0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to="J4_3_J3_4" fromLane="2" toLane="2" via=":J4_3_0_1" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to="J4_3_J3_3" fromLane="2" toLane="1" via=":J4_3_2_0" dir="l" state="m"/>
    <connection from="J4_3_J3_3" to="J3_3_J3_4" fromLane="1" toLane="1" via=":J3_3_3_0" dir="r" state="w"/>
    <connection from="J4_3_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_4_0" dir="s" state="w"/>
    <connection from="J4_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_5_0" dir="l" state="w"/>
    <connection from="J4_3_J3_4" to="J3_4_J2_4" fromLane="1" toLane="1" via=":J3_4_0_0" dir="s" state="M"/>
    <connection from="J4_3_J3_4" to="J3_4_J2_4" fromLane="2" toLane="2" via=":J3_4_0_1" dir="s" state="M"/>
    <connection from="J4_3_J3_4" to="J3_4_J3_3" fromLane="2" toLane="1" via=":J3_4_2_0" dir="l" state="m"/>
    <connection from="J4_3_J4_2" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_0_0" tl="J4_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_3_J4_2" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_1_0" tl="J4_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_3_J4_2" to="J4_2_J4_1" fromLane="2" toLane="2" via=":J4_2_1_1" tl="J4_2" linkIndex="2" dir="s" state="o"/>
    <connection from="RB_E_J3_2" to="RB_E_J3_2.L" fromLane="1" toLane="1" via=":RB_E_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="RB_E_J3_2" to="RB_E_J3_2.L" fromLane="2" toLane="2" via=":RB_E_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="RB_E_J3_2" to="RB_E_J3_2.L" fromLane="2" toLane="3" via=":RB_E_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="RB_E_J3_2.L" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_10_0" tl="J3_2" linkIndex="10" dir="r" state="o"/>
    <connection from="RB_E_J3_2.L" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_11_0" tl="J3_2" linkIndex="11" dir="s" state="o"/>
    <connection from="RB_E_J3_2.L" to="J3_2_J4_2" fromLane="2" toLane="2" via=":J3_2_11_1" tl="J3_2" linkIndex="12" dir="s" state="o"/>
    <connection from="RB_E_J3_2.L" to="J3_2_J3_3" fromLane="3" toLane="1" via=":J3_2_13_0" tl="J3_2" linkIndex="13" dir="l" state="o"/>
    <connection from="RB_E_RB_N" to="RB_N_J2_3" fromLane="1" toLane="1" via=":RB_N_2_0" dir="r" state="m"/>
    <connection from="RB_E_RB_N" to="RB_N_J2_3" fromLane="1" toLane="2" via=":RB_N_2_1" dir="r" state="m"/>
    <connection from="RB_E_RB_N" to="RB_N_RB_W" fromLane="1" toLane="1" via=":RB_N_4_0" dir="s" state="M"/>
    <connection from="RB_E_RB_N" to="RB_N_RB_W" fromLane="2" toLane="2" via=":RB_N_4_1" dir="s" state="M"/>
    <connection from="RB_N_J2_3" to="RB_N_J2_3.L" fromLane="1" toLane="1" via=":RB_N_J2_3_bay_0_0" dir="s" state="M"/>
    <connection from="RB_N_J2_3" to="RB_N_J2_3.L" fromLane="2" toLane="2" via=":RB_N_J2_3_bay_0_1" dir="s" state="M"/>
    <connection from="RB_N_J2_3" to="RB_N_J2_3.L" fromLane="2" toLane="3" via=":RB_N_J2_3_bay_0_2" dir="s" state="M"/>
    <connection from="RB_N_J2_3.L" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_7_0" tl="J2_3" linkIndex="7" dir="r" state="o"/>
    <connection from="RB_N_J2_3.L" to="J2_3_J2_4" fromLane="1" toLane="1" via=":J2_3_8_0" tl="J2_3" linkIndex="8" dir="s" state="o"/>
    <connection from="RB_N_J2_3.L" to="J2_3_J2_4" fromLane="2" toLane="2" via=":J2_3_8_1" tl="J2_3" linkIndex="9" dir="s" state="o"/>
    <connection from="RB_N_J2_3.L" to="J2_3_J1_3" fromLane="3" toLane="1" via=":J2_3_10_0" tl="J2_3" linkIndex="10" dir="l" state="o"/>
    <connection from="RB_N_RB_W" to="RB_W_J1_2" fromLane="1" toLane="1" via=":RB_W_0_0" dir="r" state="m"/>
    <connection from="RB_N_RB_W" to="RB_W_J1_2" fromLane="1" toLane="2" via=":RB_W_0_1" dir="r" state="m"/>
    <connection from="RB_N_RB_W" to="RB_W_RB_S" fromLane="1" toLane="1" via=":RB_W_2_0" dir="s" state="M"/>
    <connection from="RB_N_RB_W" to="RB_W_RB_S" fromLane="2" toLane="2" via=":RB_W_2_1" dir="s" state="M"/>
    <connection from="RB_S_J2_1" to="RB_S_J2_1.L" fromLane="1" toLane="1" via=":RB_S_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="RB_S_J2_1" to="RB_S_J2_1.L" fromLane="2" toLane="2" via=":RB_S_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="RB_S_J2_1" to="RB_S_J2_1.L" fromLane="2" toLane="3" via=":RB_S_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="RB_S_J2_1.L" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_0_0" tl="J2_1" linkIndex="0" dir="r" state="o"/>
    <connection from="RB_S_J2_1.L" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_1_0" tl="J2_1" linkIndex="1" dir="s" state="o"/>
    <connection from="RB_S_J2_1.L" to="J2_1_J2_0" fromLane="2" toLane="2" via=":J2_1_1_1" tl="J2_1" linkIndex="2" dir="s" state="o"/>
    <connection from="RB_S_J2_1.L" to="J2_1_J3_1" fromLane="3" toLane="1" via=":J2_1_3_0" tl="J2_1" linkIndex="3" dir="l" state="o"/>
    <connection from="RB_S_RB_E" to="RB_E_J3_2" fromLane="1" toLane="1" via=":RB_E_2_0" dir="r" state="m"/>
    <connection from="RB_S_RB_E" to="RB_E_J3_2" fromLane="1" toLane="2" via=":RB_E_2_1" dir="r" state="m"/>
    <connection from="RB_S_RB_E" to="RB_E_RB_N" fromLane="1" toLane="1" via=":RB_E_4_0" dir="s" state="M"/>
    <connection from="RB_S_RB_E" to="RB_E_RB_N" fromLane="2" toLane="2" via=":RB_E_4_1" dir="s" state="M"/>
    <connection from="RB_W_J1_2" to="RB_W_J1_2.L" fromLane="1" toLane="1" via=":RB_W_J1_2_bay_0_0" dir="s" state="M"/>
    <connection from="RB_W_J1_2" to="RB_W_J1_2.L" fromLane="2" toLane="2" via=":RB_W_J1_2_bay_0_1" dir="s" state="M"/>
    <connection from="RB_W_J1_2" to="RB_W_J1_2.L" fromLane="2" toLane="3" via=":RB_W_J1_2_bay_0_2" dir="s" state="M"/>
    <connection from="RB_W_J1_2.L" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_3_0" tl="J1_2" linkIndex="3" dir="r" state="o"/>
    <connection from="RB_W_J1_2.L" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_4_0" tl="J1_2" linkIndex="4" dir="s" state="o"/>
    <connection from="RB_W_J1_2.L" to="J1_2_J0_2" fromLane="2" toLane="2" via=":J1_2_4_1" tl="J1_2" linkIndex="5" dir="s" state="o"/>
    <connection from="RB_W_J1_2.L" to="J1_2_J1_1" fromLane="3" toLane="1" via=":J1_2_6_0" tl="J1_2" linkIndex="6" dir="l" state="o"/>
    <connection from="RB_W_RB_S" to="RB_S_J2_1" fromLane="1" toLane="1" via=":RB_S_2_0" dir="r" state="m"/>
    <connection from="RB_W_RB_S" to="RB_S_J2_1" fromLane="1" toLane="2" via=":RB_S_2_1" dir="r" state="m"/>
    <connection from="RB_W_RB_S" to="RB_S_RB_E" fromLane="1" toLane="1" via=":RB_S_4_0" dir="s" state="M"/>
    <connection from="RB_W_RB_S" to="RB_S_RB_E" fromLane="2" toLane="2" via=":RB_S_4_1" dir="s" state="M"/>

    <connection from=":J0_1_0" to="J0_1_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_0" to="J0_1_J1_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_1_2" to="J0_1_J1_1" fromLane="0" toLane="1" via=":J0_1_8_0" dir="l" state="m"/>
    <connection from=":J0_1_8" to="J0_1_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_1_3" to="J0_1_J0_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_1_4" to="J0_1_J1_0" fromLane="0" toLane="2" dir="l" state="M"/>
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
    <connection from=":J0_3_3" to="J0_3_J1_4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_3_4" to="J0_3_J0_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J0_3_5" to="J0_3_J1_3" fromLane="0" toLane="1" via=":J0_3_9_0" dir="r" state="m"/>
    <connection from=":J0_3_9" to="J0_3_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_3_6" to="J0_3_J1_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_6" to="J0_3_J1_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_0_0" to="J1_0_J0_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_0_1" to="J1_0_J2_0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_0_2" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_8_0" dir="r" state="m"/>
    <connection from=":J1_0_8" to="J1_0_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_0_3" to="J1_0_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_3" to="J1_0_J0_1" fromLane="1" toLane="2" dir="s" state="M"/>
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
    <connection from=":J1_2_2" to="J1_2_RB_W" fromLane="0" toLane="2" via=":J1_2_15_0" dir="l" state="m"/>
    <connection from=":J1_2_15" to="J1_2_RB_W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J1_2_3" to="J1_2_J1_3" fromLane="0" toLane="1" via=":J1_2_16_0" dir="r" state="m"/>
    <connection from=":J1_2_16" to="J1_2_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_4" to="J1_2_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_4" to="J1_2_J0_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_6" to="J1_2_J1_1" fromLane="0" toLane="1" via=":J1_2_17_0" dir="l" state="m"/>
    <connection from=":J1_2_17" to="J1_2_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_7" to="J1_2_RB_W" fromLane="0" toLane="1" via=":J1_2_18_0" dir="r" state="m"/>
    <connection from=":J1_2_18" to="J1_2_RB_W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_8" to="J1_2_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_9" to="J1_2_J0_2" fromLane="0" toLane="2" via=":J1_2_19_0" dir="l" state="m"/>
    <connection from=":J1_2_19" to="J1_2_J0_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J1_2_10" to="J1_2_J1_1" fromLane="0" toLane="1" via=":J1_2_20_0" dir="r" state="m"/>
    <connection from=":J1_2_20" to="J1_2_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_11" to="J1_2_RB_W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_11" to="J1_2_RB_W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_13" to="J1_2_J1_3" fromLane="0" toLane="1" via=":J1_2_21_0" dir="l" state="m"/>
    <connection from=":J1_2_21" to="J1_2_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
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
    <connection from=":J1_4_0" to="J1_4_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_0" to="J1_4_J0_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_4_2" to="J1_4_J1_3" fromLane="0" toLane="1" via=":J1_4_8_0" dir="l" state="m"/>
    <connection from=":J1_4_8" to="J1_4_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_4_3" to="J1_4_J2_4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_4_4" to="J1_4_J0_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_4_5" to="J1_4_J1_3" fromLane="0" toLane="1" via=":J1_4_9_0" dir="r" state="m"/>
    <connection from=":J1_4_9" to="J1_4_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_4_6" to="J1_4_J2_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4_6" to="J1_4_J2_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_0" to="J2_0_J1_0" fromLane="0" toLane="1" via=":J2_0_8_0" dir="r" state="m"/>
    <connection from=":J2_0_8" to="J2_0_J1_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_0_1" to="J2_0_J3_0" fromLane="0" toLane="2" via=":J2_0_9_0" dir="l" state="m"/>
    <connection from=":J2_0_9" to="J2_0_J3_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_0_2" to="J2_0_J2_1" fromLane="0" toLane="1" via=":J2_0_10_0" dir="r" state="m"/>
    <connection from=":J2_0_10" to="J2_0_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_0_3" to="J2_0_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_3" to="J2_0_J1_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_5" to="J2_0_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_5" to="J2_0_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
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
    <connection from=":J2_1_4" to="J2_1_RB_S" fromLane="0" toLane="1" via=":J2_1_16_0" dir="r" state="m"/>
    <connection from=":J2_1_16" to="J2_1_RB_S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_5" to="J2_1_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_6" to="J2_1_J2_0" fromLane="0" toLane="2" via=":J2_1_17_0" dir="l" state="m"/>
    <connection from=":J2_1_17" to="J2_1_J2_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_7" to="J2_1_J3_1" fromLane="0" toLane="1" via=":J2_1_18_0" dir="r" state="m"/>
    <connection from=":J2_1_18" to="J2_1_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_8" to="J2_1_RB_S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_8" to="J2_1_RB_S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_10" to="J2_1_J1_1" fromLane="0" toLane="1" via=":J2_1_19_0" dir="l" state="m"/>
    <connection from=":J2_1_19" to="J2_1_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_1_11" to="J2_1_J2_0" fromLane="0" toLane="1" via=":J2_1_20_0" dir="r" state="m"/>
    <connection from=":J2_1_20" to="J2_1_J2_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_12" to="J2_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_13" to="J2_1_RB_S" fromLane="0" toLane="2" via=":J2_1_21_0" dir="l" state="m"/>
    <connection from=":J2_1_21" to="J2_1_RB_S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_3_0" to="J2_3_J1_3" fromLane="0" toLane="1" via=":J2_3_14_0" dir="r" state="m"/>
    <connection from=":J2_3_14" to="J2_3_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_1" to="J2_3_RB_N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_1" to="J2_3_RB_N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_3" to="J2_3_J3_3" fromLane="0" toLane="1" via=":J2_3_15_0" dir="l" state="m"/>
    <connection from=":J2_3_15" to="J2_3_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_3_4" to="J2_3_J2_4" fromLane="0" toLane="1" via=":J2_3_16_0" dir="r" state="m"/>
    <connection from=":J2_3_16" to="J2_3_J2_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_5" to="J2_3_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_6" to="J2_3_RB_N" fromLane="0" toLane="2" via=":J2_3_17_0" dir="l" state="m"/>
    <connection from=":J2_3_17" to="J2_3_RB_N" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_3_7" to="J2_3_J3_3" fromLane="0" toLane="1" via=":J2_3_18_0" dir="r" state="m"/>
    <connection from=":J2_3_18" to="J2_3_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_8" to="J2_3_J2_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_8" to="J2_3_J2_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_10" to="J2_3_J1_3" fromLane="0" toLane="1" via=":J2_3_19_0" dir="l" state="m"/>
    <connection from=":J2_3_19" to="J2_3_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_3_11" to="J2_3_RB_N" fromLane="0" toLane="1" via=":J2_3_20_0" dir="r" state="m"/>
    <connection from=":J2_3_20" to="J2_3_RB_N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_12" to="J2_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_13" to="J2_3_J2_4" fromLane="0" toLane="2" via=":J2_3_21_0" dir="l" state="m"/>
    <connection from=":J2_3_21" to="J2_3_J2_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_3_J2_4_bay_0" to="J2_3_J2_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_0" to="J2_3_J2_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_0" to="J2_3_J2_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_4_0" to="J2_4_J1_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_0" to="J2_4_J1_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_2" to="J2_4_J2_3" fromLane="0" toLane="2" via=":J2_4_8_0" dir="l" state="m"/>
    <connection from=":J2_4_8" to="J2_4_J2_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_4_3" to="J2_4_J3_4" fromLane="0" toLane="1" via=":J2_4_9_0" dir="r" state="m"/>
    <connection from=":J2_4_9" to="J2_4_J3_4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_4_4" to="J2_4_J1_4" fromLane="0" toLane="2" via=":J2_4_10_0" dir="l" state="m"/>
    <connection from=":J2_4_10" to="J2_4_J1_4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_4_5" to="J2_4_J2_3" fromLane="0" toLane="1" via=":J2_4_11_0" dir="r" state="m"/>
    <connection from=":J2_4_11" to="J2_4_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_4_6" to="J2_4_J3_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_6" to="J2_4_J3_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_0" to="J2_4_J2_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_0" to="J2_4_J2_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_0" to="J2_4_J2_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_0_0" to="J3_0_J2_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_0_1" to="J3_0_J4_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J3_0_2" to="J3_0_J3_1" fromLane="0" toLane="1" via=":J3_0_8_0" dir="r" state="m"/>
    <connection from=":J3_0_8" to="J3_0_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_0_3" to="J3_0_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_3" to="J3_0_J2_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J4_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_7" to="J3_0_J3_1" fromLane="0" toLane="1" via=":J3_0_9_0" dir="l" state="m"/>
    <connection from=":J3_0_9" to="J3_0_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_0" to="J3_1_J2_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_2" to="J3_1_J4_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_1_3" to="J3_1_J3_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_1_4" to="J3_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_5" to="J3_1_J3_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_1_6" to="J3_1_J4_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_1_7" to="J3_1_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_8" to="J3_1_J2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_1_9" to="J3_1_J3_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_1_10" to="J3_1_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_11" to="J3_1_J3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_2_0" to="J3_2_RB_E" fromLane="0" toLane="1" via=":J3_2_14_0" dir="r" state="m"/>
    <connection from=":J3_2_14" to="J3_2_RB_E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_2" to="J3_2_J4_2" fromLane="0" toLane="2" via=":J3_2_15_0" dir="l" state="m"/>
    <connection from=":J3_2_15" to="J3_2_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_3" to="J3_2_J3_3" fromLane="0" toLane="1" via=":J3_2_16_0" dir="r" state="m"/>
    <connection from=":J3_2_16" to="J3_2_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_4" to="J3_2_RB_E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_4" to="J3_2_RB_E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_6" to="J3_2_J3_1" fromLane="0" toLane="1" via=":J3_2_17_0" dir="l" state="m"/>
    <connection from=":J3_2_17" to="J3_2_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_2_7" to="J3_2_J4_2" fromLane="0" toLane="1" via=":J3_2_18_0" dir="r" state="m"/>
    <connection from=":J3_2_18" to="J3_2_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_8" to="J3_2_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_9" to="J3_2_RB_E" fromLane="0" toLane="2" via=":J3_2_19_0" dir="l" state="m"/>
    <connection from=":J3_2_19" to="J3_2_RB_E" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_10" to="J3_2_J3_1" fromLane="0" toLane="1" via=":J3_2_20_0" dir="r" state="m"/>
    <connection from=":J3_2_20" to="J3_2_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_11" to="J3_2_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_11" to="J3_2_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_13" to="J3_2_J3_3" fromLane="0" toLane="1" via=":J3_2_21_0" dir="l" state="m"/>
    <connection from=":J3_2_21" to="J3_2_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_0" to="J3_3_J2_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_3_1" to="J3_3_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_2" to="J3_3_J4_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3_3" to="J3_3_J3_4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_3_4" to="J3_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_5" to="J3_3_J3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3_6" to="J3_3_J4_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_3_7" to="J3_3_J3_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_8" to="J3_3_J2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3_9" to="J3_3_J3_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_3_10" to="J3_3_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_11" to="J3_3_J3_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_4_0" to="J3_4_J2_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_0" to="J3_4_J2_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_2" to="J3_4_J3_3" fromLane="0" toLane="1" via=":J3_4_8_0" dir="l" state="m"/>
    <connection from=":J3_4_8" to="J3_4_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_4_3" to="J3_4_J4_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_4_4" to="J3_4_J2_4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J3_4_5" to="J3_4_J3_3" fromLane="0" toLane="1" via=":J3_4_9_0" dir="r" state="m"/>
    <connection from=":J3_4_9" to="J3_4_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_4_6" to="J3_4_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_6" to="J3_4_J4_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_0" to="J3_4_J2_4.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_0" to="J3_4_J2_4.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_0" to="J3_4_J2_4.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_0" to="J4_1_J3_1" fromLane="0" toLane="1" via=":J4_1_8_0" dir="r" state="m"/>
    <connection from=":J4_1_8" to="J4_1_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_1" to="J4_1_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_1" to="J4_1_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_3" to="J4_1_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_3" to="J4_1_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_5" to="J4_1_J3_1" fromLane="0" toLane="1" via=":J4_1_9_0" dir="l" state="m"/>
    <connection from=":J4_1_9" to="J4_1_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_1_6" to="J4_1_J3_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_1_7" to="J4_1_J4_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J4_1_J4_2_bay_0" to="J4_1_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_0" to="J4_1_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_0" to="J4_1_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_0" to="J4_2_J3_2" fromLane="0" toLane="1" via=":J4_2_8_0" dir="r" state="m"/>
    <connection from=":J4_2_8" to="J4_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_1" to="J4_2_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_1" to="J4_2_J4_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_3" to="J4_2_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_3" to="J4_2_J4_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_5" to="J4_2_J3_2" fromLane="0" toLane="2" via=":J4_2_9_0" dir="l" state="m"/>
    <connection from=":J4_2_9" to="J4_2_J3_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_2_6" to="J4_2_J4_1" fromLane="0" toLane="1" via=":J4_2_10_0" dir="r" state="m"/>
    <connection from=":J4_2_10" to="J4_2_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_7" to="J4_2_J4_3" fromLane="0" toLane="2" via=":J4_2_11_0" dir="l" state="m"/>
    <connection from=":J4_2_11" to="J4_2_J4_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_3_0" to="J4_3_J3_4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_0" to="J4_3_J3_4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_2" to="J4_3_J3_3" fromLane="0" toLane="1" via=":J4_3_8_0" dir="l" state="m"/>
    <connection from=":J4_3_8" to="J4_3_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_3_3" to="J4_3_J4_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_3_4" to="J4_3_J3_4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J4_3_5" to="J4_3_J3_3" fromLane="0" toLane="1" via=":J4_3_9_0" dir="r" state="m"/>
    <connection from=":J4_3_9" to="J4_3_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_3_6" to="J4_3_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_6" to="J4_3_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_E_0" to="RB_E_RB_N" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RB_E_0" to="RB_E_RB_N" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":RB_E_2" to="RB_E_J3_2" fromLane="0" toLane="1" via=":RB_E_6_0" dir="r" state="m"/>
    <connection from=":RB_E_6" to="RB_E_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RB_E_2" to="RB_E_J3_2" fromLane="1" toLane="2" via=":RB_E_6_1" dir="r" state="m"/>
    <connection from=":RB_E_6" to="RB_E_J3_2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RB_E_4" to="RB_E_RB_N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_E_4" to="RB_E_RB_N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_E_J3_2_bay_0" to="RB_E_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_E_J3_2_bay_0" to="RB_E_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_E_J3_2_bay_0" to="RB_E_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RB_N_0" to="RB_N_RB_W" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RB_N_0" to="RB_N_RB_W" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":RB_N_2" to="RB_N_J2_3" fromLane="0" toLane="1" via=":RB_N_6_0" dir="r" state="m"/>
    <connection from=":RB_N_6" to="RB_N_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RB_N_2" to="RB_N_J2_3" fromLane="1" toLane="2" via=":RB_N_6_1" dir="r" state="m"/>
    <connection from=":RB_N_6" to="RB_N_J2_3" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RB_N_4" to="RB_N_RB_W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_N_4" to="RB_N_RB_W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_N_J2_3_bay_0" to="RB_N_J2_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_N_J2_3_bay_0" to="RB_N_J2_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_N_J2_3_bay_0" to="RB_N_J2_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RB_S_0" to="RB_S_RB_E" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RB_S_0" to="RB_S_RB_E" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":RB_S_2" to="RB_S_J2_1" fromLane="0" toLane="1" via=":RB_S_6_0" dir="r" state="m"/>
    <connection from=":RB_S_6" to="RB_S_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RB_S_2" to="RB_S_J2_1" fromLane="1" toLane="2" via=":RB_S_6_1" dir="r" state="m"/>
    <connection from=":RB_S_6" to="RB_S_J2_1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RB_S_4" to="RB_S_RB_E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_S_4" to="RB_S_RB_E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_S_J2_1_bay_0" to="RB_S_J2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_S_J2_1_bay_0" to="RB_S_J2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_S_J2_1_bay_0" to="RB_S_J2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":RB_W_0" to="RB_W_J1_2" fromLane="0" toLane="1" via=":RB_W_6_0" dir="r" state="m"/>
    <connection from=":RB_W_6" to="RB_W_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":RB_W_0" to="RB_W_J1_2" fromLane="1" toLane="2" via=":RB_W_6_1" dir="r" state="m"/>
    <connection from=":RB_W_6" to="RB_W_J1_2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":RB_W_2" to="RB_W_RB_S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_W_2" to="RB_W_RB_S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_W_4" to="RB_W_RB_S" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":RB_W_4" to="RB_W_RB_S" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":RB_W_J1_2_bay_0" to="RB_W_J1_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":RB_W_J1_2_bay_0" to="RB_W_J1_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":RB_W_J1_2_bay_0" to="RB_W_J1_2.L" fromLane="2" toLane="3" dir="s" state="M"/>

    <connection from=":J0_1_c0" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c2" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w0" to=":J0_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w0" to="J0_1_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w1" to=":J0_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w1" to="J0_1_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w2" to=":J0_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w2" to="J0_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J0_1" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="J1_4_J0_3" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w1" to=":J0_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w1" to="J0_3_J1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J0_3" to=":J0_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w2" to=":J0_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w2" to="J0_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to=":J0_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_w0" to="J0_3_J0_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to=":J0_3_J0_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c1" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c2" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w0" to=":J1_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w0" to="J1_0_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w1" to=":J1_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w1" to="J1_0_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w2" to=":J1_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w2" to="J1_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J1_0" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="RB_W_J1_2.L" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w2" to=":J1_2_c1" fromLane="0" toLane="0" tl="J1_2" linkIndex="15" dir="s" state="M"/>
    <connection from=":J1_2_w2" to="J1_2_RB_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w3" to=":J1_2_c2" fromLane="0" toLane="0" tl="J1_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J1_2_w3" to="J1_2_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J1_2.L" to=":J1_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_w0" to="J1_2_J0_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to=":J1_2_J0_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J1_4_w0" to=":J1_4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_4_w0" to="J1_4_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J1_4" to=":J1_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_w1" to=":J1_4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_4_w1" to="J1_4_J2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J1_4" to=":J1_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4_w2" to=":J1_4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_4_w2" to="J1_4_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J1_4" to=":J1_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c0" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c1" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c2" to=":J2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w0" to=":J2_0_c2" fromLane="0" toLane="0" tl="J2_0" linkIndex="10" dir="s" state="M"/>
    <connection from=":J2_0_w0" to="J2_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_0.L" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w1" to=":J2_0_c0" fromLane="0" toLane="0" tl="J2_0" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_0_w1" to="J2_0_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J2_0" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w2" to=":J2_0_c1" fromLane="0" toLane="0" tl="J2_0" linkIndex="9" dir="s" state="M"/>
    <connection from=":J2_0_w2" to="J2_0_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J2_0.L" to=":J2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_J2_1_bay_w0" to="J2_0_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to=":J2_0_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c0" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c2" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c3" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w0" to=":J2_1_c3" fromLane="0" toLane="0" tl="J2_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":J2_1_w0" to="J2_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_S_J2_1.L" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w1" to=":J2_1_c0" fromLane="0" toLane="0" tl="J2_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":J2_1_w1" to="J2_1_RB_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w2" to=":J2_1_c1" fromLane="0" toLane="0" tl="J2_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":J2_1_w2" to="J2_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J2_1.L" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w3" to=":J2_1_c2" fromLane="0" toLane="0" tl="J2_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":J2_1_w3" to="J2_1_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_w0" to="J2_1_J2_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to=":J2_1_J2_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="RB_N_J2_3.L" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w3" to=":J2_3_c2" fromLane="0" toLane="0" tl="J2_3" linkIndex="16" dir="s" state="M"/>
    <connection from=":J2_3_w3" to="J2_3_RB_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J2_3" to=":J2_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_J2_4_bay_w0" to="J2_3_J2_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_4" to=":J2_3_J2_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c0" to=":J2_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c1" to=":J2_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_c2" to=":J2_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w0" to=":J2_4_c2" fromLane="0" toLane="0" tl="J2_4" linkIndex="10" dir="s" state="M"/>
    <connection from=":J2_4_w0" to="J2_4_J1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J2_4.L" to=":J2_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w1" to=":J2_4_c0" fromLane="0" toLane="0" tl="J2_4" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_4_w1" to="J2_4_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_4.L" to=":J2_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_w2" to=":J2_4_c1" fromLane="0" toLane="0" tl="J2_4" linkIndex="9" dir="s" state="M"/>
    <connection from=":J2_4_w2" to="J2_4_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_4_J2_4" to=":J2_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4_J2_3_bay_w0" to="J2_4_J2_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J2_3" to=":J2_4_J2_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c1" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c2" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w0" to=":J3_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w0" to="J3_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w1" to=":J3_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w1" to="J3_0_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J3_0" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w2" to=":J3_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w2" to="J3_0_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c0" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c2" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c3" to=":J3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w0" to=":J3_1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w0" to="J3_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w1" to=":J3_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w1" to="J3_1_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w2" to=":J3_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w2" to="J3_1_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w3" to=":J3_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w3" to="J3_1_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to=":J3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c0" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c1" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c3" to=":J3_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w0" to=":J3_2_c3" fromLane="0" toLane="0" tl="J3_2" linkIndex="17" dir="s" state="M"/>
    <connection from=":J3_2_w0" to="J3_2_RB_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w1" to=":J3_2_c0" fromLane="0" toLane="0" tl="J3_2" linkIndex="14" dir="s" state="M"/>
    <connection from=":J3_2_w1" to="J3_2_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J3_2.L" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w2" to=":J3_2_c1" fromLane="0" toLane="0" tl="J3_2" linkIndex="15" dir="s" state="M"/>
    <connection from=":J3_2_w2" to="J3_2_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w3" to=":J3_2_c2" fromLane="0" toLane="0" tl="J3_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J3_2_w3" to="J3_2_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_E_J3_2.L" to=":J3_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_w0" to="J3_2_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to=":J3_2_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c0" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c1" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c2" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c3" to=":J3_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w0" to=":J3_3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w0" to="J3_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J3_3" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w1" to=":J3_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w1" to="J3_3_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w2" to=":J3_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w2" to="J3_3_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w3" to=":J3_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w3" to="J3_3_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J3_3" to=":J3_3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c0" to=":J3_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c1" to=":J3_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_c2" to=":J3_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w0" to=":J3_4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_4_w0" to="J3_4_J2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J3_4" to=":J3_4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w1" to=":J3_4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_4_w1" to="J3_4_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_4" to=":J3_4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_w2" to=":J3_4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_4_w2" to="J3_4_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_4_J3_4" to=":J3_4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4_J2_4_bay_w0" to="J3_4_J2_4.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J2_4" to=":J3_4_J2_4_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c0" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c2" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w0" to=":J4_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w0" to="J4_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w1" to=":J4_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w1" to="J4_1_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J4_1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w2" to=":J4_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w2" to="J4_1_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_J4_2_bay_w0" to="J4_1_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to=":J4_1_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c0" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c1" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c2" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w0" to=":J4_2_c2" fromLane="0" toLane="0" tl="J4_2" linkIndex="10" dir="s" state="M"/>
    <connection from=":J4_2_w0" to="J4_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_2" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w1" to=":J4_2_c0" fromLane="0" toLane="0" tl="J4_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J4_2_w1" to="J4_2_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_2.L" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w2" to=":J4_2_c1" fromLane="0" toLane="0" tl="J4_2" linkIndex="9" dir="s" state="M"/>
    <connection from=":J4_2_w2" to="J4_2_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J4_2.L" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_w0" to="J4_2_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to=":J4_2_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c0" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c1" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c2" to=":J4_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w0" to=":J4_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w0" to="J4_3_J3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w1" to=":J4_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w1" to="J4_3_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J4_3" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w2" to=":J4_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w2" to="J4_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_4_J4_3" to=":J4_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_E_c0" to=":RB_E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_E_w0" to="RB_E_RB_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_RB_E" to=":RB_E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_E_w1" to=":RB_E_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":RB_E_w1" to="RB_E_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_S_RB_E" to=":RB_E_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_E_J3_2_bay_w0" to="RB_E_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_E_J3_2" to=":RB_E_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_N_c0" to=":RB_N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_N_w0" to="RB_N_RB_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_RB_N" to=":RB_N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_N_w1" to=":RB_N_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":RB_N_w1" to="RB_N_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_E_RB_N" to=":RB_N_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_N_J2_3_bay_w0" to="RB_N_J2_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_N_J2_3" to=":RB_N_J2_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_S_c0" to=":RB_S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_S_w0" to="RB_S_RB_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_RB_S" to=":RB_S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_S_w1" to=":RB_S_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":RB_S_w1" to="RB_S_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_W_RB_S" to=":RB_S_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_S_J2_1_bay_w0" to="RB_S_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_S_J2_1" to=":RB_S_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_W_c0" to=":RB_W_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_W_w0" to=":RB_W_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":RB_W_w0" to="RB_W_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_N_RB_W" to=":RB_W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_W_w1" to="RB_W_RB_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_RB_W" to=":RB_W_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RB_W_J1_2_bay_w0" to="RB_W_J1_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RB_W_J1_2" to=":RB_W_J1_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="RB_E RB_N RB_S RB_W" edges="RB_E_RB_N RB_N_RB_W RB_S_RB_E RB_W_RB_S"/>

</net>
