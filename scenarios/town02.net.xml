<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:42:14.961248+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town02.nod.xml"/>
        <edge-files value="town02.edg.xml"/>
        <connection-files value="town02.con.xml"/>
        <type-files value="town02.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town02.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,250.00,250.00" origBoundary="0.00,0.00,250.00,250.00" projParameter="!"/>

    <type id="side" priority="2" numLanes="1" speed="8.33" width="3.20"/>

    <edge id=":J0_0_0" function="internal">
        <lane id=":J0_0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.17,2.23 0.10,0.10 2.23,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":J0_0_1" function="internal">
        <lane id=":J0_0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.83 2.50,2.50 1.82,3.63 1.60,5.20"/>
    </edge>
    <edge id=":J0_0_c0" function="crossing" crossingEdges="J0_0_J0_1 J0_1_J0_0">
        <lane id=":J0_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.20,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":J0_0_w0" function="walkingarea">
        <lane id=":J0_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":J0_0_w1" function="walkingarea">
        <lane id=":J0_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":J0_1_0" function="internal">
        <lane id=":J0_1_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.20" shape="-1.60,92.00 -1.60,88.00"/>
    </edge>
    <edge id=":J0_1_1" function="internal">
        <lane id=":J0_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.00" width="3.20" shape="1.60,88.00 1.60,92.00"/>
    </edge>
    <edge id=":J0_1_c0" function="crossing" crossingEdges="J0_1_J0_2 J0_2_J0_1">
        <lane id=":J0_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,90.00 -3.20,90.00" outlineShape="3.20,92.00 -3.20,92.00 -4.20,88.00 -5.20,88.00 -5.20,92.00 -3.30,92.00 -3.20,88.00 3.20,88.00"/>
    </edge>
    <edge id=":J0_1_w0" function="walkingarea">
        <lane id=":J0_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-3.20,88.00 -5.20,88.00 -5.20,92.00 -3.20,92.00 -3.20,88.00"/>
    </edge>
    <edge id=":J0_1_w1" function="walkingarea">
        <lane id=":J0_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="3.20,88.00 3.20,92.00 5.20,92.00 5.20,88.00 3.20,88.00"/>
    </edge>
    <edge id=":J0_2_0" function="internal">
        <lane id=":J0_2_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="-1.60,170.20 -1.60,149.80"/>
    </edge>
    <edge id=":J0_2_1" function="internal">
        <lane id=":J0_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="-1.60,170.20 -0.89,165.24"/>
    </edge>
    <edge id=":J0_2_6" function="internal">
        <lane id=":J0_2_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="-0.89,165.24 -0.86,165.04 1.35,161.35 5.04,159.14 10.20,158.40"/>
    </edge>
    <edge id=":J0_2_2" function="internal">
        <lane id=":J0_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="10.20,161.60 6.44,162.14 3.75,163.75 2.14,166.44 1.60,170.20"/>
    </edge>
    <edge id=":J0_2_3" function="internal">
        <lane id=":J0_2_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="10.20,161.60 5.04,160.86 1.35,158.65 -0.86,154.96 -1.60,149.80"/>
    </edge>
    <edge id=":J0_2_4" function="internal">
        <lane id=":J0_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="1.60,149.80 2.14,153.56 3.75,156.25 6.20,157.72"/>
    </edge>
    <edge id=":J0_2_5" function="internal">
        <lane id=":J0_2_5_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="1.60,149.80 1.60,170.20"/>
    </edge>
    <edge id=":J0_2_7" function="internal">
        <lane id=":J0_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="6.20,157.72 6.44,157.86 10.20,158.40"/>
    </edge>
    <edge id=":J0_2_c0" function="crossing" crossingEdges="J0_2_J0_3 J0_3_J0_2">
        <lane id=":J0_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,168.20 -3.20,168.20" outlineShape="3.20,170.20 -3.20,170.20 -3.20,166.20 4.06,166.20 3.98,166.31 3.39,168.06"/>
    </edge>
    <edge id=":J0_2_c1" function="crossing" crossingEdges="J0_2_J1_2 J1_2_J0_2">
        <lane id=":J0_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="8.20,156.80 8.20,163.20" outlineShape="10.20,156.70 10.20,163.30 8.06,163.39 6.31,163.98 6.20,164.06 6.20,155.94 6.31,156.02 8.06,156.61"/>
    </edge>
    <edge id=":J0_2_c2" function="crossing" crossingEdges="J0_2_J0_1 J0_1_J0_2">
        <lane id=":J0_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,151.80 3.20,151.80" outlineShape="-3.20,149.80 3.20,149.80 3.39,151.94 3.98,153.69 4.06,153.80 -3.20,153.80"/>
    </edge>
    <edge id=":J0_2_w0" function="walkingarea">
        <lane id=":J0_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="-3.20,153.80 -3.20,149.80 -5.20,149.80 -5.20,170.20 -3.20,170.20 -3.20,166.20"/>
    </edge>
    <edge id=":J0_2_w1" function="walkingarea">
        <lane id=":J0_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="3.20,170.20 5.20,170.20 10.20,165.20 10.20,163.20 8.06,163.39 6.31,163.98 4.95,164.95 3.98,166.31 3.39,168.06"/>
    </edge>
    <edge id=":J0_2_w2" function="walkingarea">
        <lane id=":J0_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="10.20,156.80 10.20,154.80 5.20,149.80 3.20,149.80 3.39,151.94 3.98,153.69 4.95,155.05 6.31,156.02 8.06,156.61"/>
    </edge>
    <edge id=":J0_3_0" function="internal">
        <lane id=":J0_3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,251.60 2.23,251.18 0.10,249.90 -1.17,247.78 -1.60,244.80"/>
    </edge>
    <edge id=":J0_3_1" function="internal">
        <lane id=":J0_3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,244.80 1.83,246.38 2.50,247.50 3.63,248.18 5.20,248.40"/>
    </edge>
    <edge id=":J0_3_c0" function="crossing" crossingEdges="J0_3_J1_3 J1_3_J0_3">
        <lane id=":J0_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,246.80 3.20,253.20" outlineShape="5.20,246.70 5.20,253.30 1.20,254.64 2.02,254.91 5.20,255.20 5.20,253.20 1.20,253.20 1.20,246.80 3.20,244.80 3.26,245.41 3.42,245.91 3.70,246.30 4.09,246.58 4.59,246.74"/>
    </edge>
    <edge id=":J0_3_w0" function="walkingarea">
        <lane id=":J0_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,244.80 -5.20,244.80 -4.91,247.98 -4.04,250.58 -2.60,252.60 -0.58,254.04 2.02,254.91 5.20,255.20 5.20,253.20 2.63,252.97 0.53,252.27 -1.10,251.10 -2.27,249.47 -2.97,247.37"/>
    </edge>
    <edge id=":J0_3_w1" function="walkingarea">
        <lane id=":J0_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,246.80 5.20,244.80 3.20,244.80 3.26,245.41 3.42,245.91 3.70,246.30 4.09,246.58 4.59,246.74"/>
    </edge>
    <edge id=":J1_0_0" function="internal">
        <lane id=":J1_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="78.40,10.20 77.86,6.44 76.25,3.75 73.80,2.28"/>
    </edge>
    <edge id=":J1_0_1" function="internal">
        <lane id=":J1_0_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.99" width="3.20" shape="78.40,10.20 79.14,5.04 81.35,1.35 85.04,-0.86 86.20,-1.03"/>
    </edge>
    <edge id=":J1_0_6" function="internal">
        <lane id=":J1_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="73.80,2.28 73.56,2.14 69.80,1.60"/>
    </edge>
    <edge id=":J1_0_7" function="internal">
        <lane id=":J1_0_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="86.20,-1.03 90.20,-1.60"/>
    </edge>
    <edge id=":J1_0_2" function="internal">
        <lane id=":J1_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="90.20,1.60 86.44,2.14 83.75,3.75 82.28,6.20"/>
    </edge>
    <edge id=":J1_0_3" function="internal">
        <lane id=":J1_0_3_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="90.20,1.60 69.80,1.60"/>
    </edge>
    <edge id=":J1_0_8" function="internal">
        <lane id=":J1_0_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="82.28,6.20 82.14,6.44 81.60,10.20"/>
    </edge>
    <edge id=":J1_0_4" function="internal">
        <lane id=":J1_0_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="69.80,-1.60 90.20,-1.60"/>
    </edge>
    <edge id=":J1_0_5" function="internal">
        <lane id=":J1_0_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="69.80,-1.60 74.76,-0.89"/>
    </edge>
    <edge id=":J1_0_9" function="internal">
        <lane id=":J1_0_9_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="74.76,-0.89 74.96,-0.86 78.65,1.35 80.86,5.04 81.60,10.20"/>
    </edge>
    <edge id=":J1_0_c0" function="crossing" crossingEdges="J1_0_J1_1 J1_1_J1_0">
        <lane id=":J1_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,8.20 76.80,8.20" outlineShape="83.30,10.20 76.70,10.20 76.61,8.06 76.02,6.31 75.94,6.20 84.06,6.20 83.98,6.31 83.39,8.06"/>
    </edge>
    <edge id=":J1_0_c1" function="crossing" crossingEdges="J1_0_J2_0 J2_0_J1_0">
        <lane id=":J1_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="88.20,-3.20 88.20,3.20" outlineShape="90.20,-3.20 90.20,3.20 88.06,3.39 86.31,3.98 86.20,4.06 86.20,-3.20"/>
    </edge>
    <edge id=":J1_0_c2" function="crossing" crossingEdges="J1_0_J0_0 J0_0_J1_0">
        <lane id=":J1_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="71.80,3.20 71.80,-3.20" outlineShape="69.80,3.20 69.80,-3.20 73.80,-3.20 73.80,4.06 73.69,3.98 71.94,3.39"/>
    </edge>
    <edge id=":J1_0_w0" function="walkingarea">
        <lane id=":J1_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="69.80,3.20 69.80,5.20 74.80,10.20 76.80,10.20 76.61,8.06 76.02,6.31 75.05,4.95 73.69,3.98 71.94,3.39"/>
    </edge>
    <edge id=":J1_0_w1" function="walkingarea">
        <lane id=":J1_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="83.20,10.20 85.20,10.20 90.20,5.20 90.20,3.20 88.06,3.39 86.31,3.98 84.95,4.95 83.98,6.31 83.39,8.06"/>
    </edge>
    <edge id=":J1_0_w2" function="walkingarea">
        <lane id=":J1_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="86.20,-3.20 90.20,-3.20 90.20,-5.20 69.80,-5.20 69.80,-3.20 73.80,-3.20"/>
    </edge>
    <edge id=":J1_1_0" function="internal">
        <lane id=":J1_1_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="78.40,100.20 78.40,79.80"/>
    </edge>
    <edge id=":J1_1_1" function="internal">
        <lane id=":J1_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="78.40,100.20 79.11,95.24"/>
    </edge>
    <edge id=":J1_1_6" function="internal">
        <lane id=":J1_1_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="79.11,95.24 79.14,95.04 81.35,91.35 85.04,89.14 90.20,88.40"/>
    </edge>
    <edge id=":J1_1_2" function="internal">
        <lane id=":J1_1_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="90.20,91.60 86.44,92.14 83.75,93.75 82.14,96.44 81.60,100.20"/>
    </edge>
    <edge id=":J1_1_3" function="internal">
        <lane id=":J1_1_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="90.20,91.60 85.04,90.86 81.35,88.65 79.14,84.96 78.40,79.80"/>
    </edge>
    <edge id=":J1_1_4" function="internal">
        <lane id=":J1_1_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="81.60,79.80 82.14,83.56 83.75,86.25 86.20,87.72"/>
    </edge>
    <edge id=":J1_1_5" function="internal">
        <lane id=":J1_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="81.60,79.80 81.60,100.20"/>
    </edge>
    <edge id=":J1_1_7" function="internal">
        <lane id=":J1_1_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="86.20,87.72 86.44,87.86 90.20,88.40"/>
    </edge>
    <edge id=":J1_1_c0" function="crossing" crossingEdges="J1_1_J1_2 J1_2_J1_1">
        <lane id=":J1_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,98.20 76.80,98.20" outlineShape="83.30,100.20 76.70,100.20 76.80,96.20 84.06,96.20 83.98,96.31 83.39,98.06"/>
    </edge>
    <edge id=":J1_1_c1" function="crossing" crossingEdges="J1_1_J2_1 J2_1_J1_1">
        <lane id=":J1_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="88.20,86.80 88.20,93.20" outlineShape="90.20,86.70 90.20,93.30 88.06,93.39 86.31,93.98 86.20,94.06 86.20,85.94 86.31,86.02 88.06,86.61"/>
    </edge>
    <edge id=":J1_1_c2" function="crossing" crossingEdges="J1_1_J1_0 J1_0_J1_1">
        <lane id=":J1_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,81.80 83.20,81.80" outlineShape="76.70,79.80 83.30,79.80 83.39,81.94 83.98,83.69 84.06,83.80 76.80,83.80"/>
    </edge>
    <edge id=":J1_1_w0" function="walkingarea">
        <lane id=":J1_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="76.80,83.80 76.80,79.80 74.80,79.80 74.80,100.20 76.80,100.20 76.80,96.20"/>
    </edge>
    <edge id=":J1_1_w1" function="walkingarea">
        <lane id=":J1_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="83.20,100.20 85.20,100.20 90.20,95.20 90.20,93.20 88.06,93.39 86.31,93.98 84.95,94.95 83.98,96.31 83.39,98.06"/>
    </edge>
    <edge id=":J1_1_w2" function="walkingarea">
        <lane id=":J1_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="90.20,86.80 90.20,84.80 85.20,79.80 83.20,79.80 83.39,81.94 83.98,83.69 84.95,85.05 86.31,86.02 88.06,86.61"/>
    </edge>
    <edge id=":J1_2_0" function="internal">
        <lane id=":J1_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="78.40,170.20 77.86,166.44 76.25,163.75 73.80,162.28"/>
    </edge>
    <edge id=":J1_2_1" function="internal">
        <lane id=":J1_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="78.40,170.20 78.40,149.80"/>
    </edge>
    <edge id=":J1_2_6" function="internal">
        <lane id=":J1_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="73.80,162.28 73.56,162.14 69.80,161.60"/>
    </edge>
    <edge id=":J1_2_2" function="internal">
        <lane id=":J1_2_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="81.60,149.80 81.60,170.20"/>
    </edge>
    <edge id=":J1_2_3" function="internal">
        <lane id=":J1_2_3_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="81.60,149.80 80.89,154.76"/>
    </edge>
    <edge id=":J1_2_7" function="internal">
        <lane id=":J1_2_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="80.89,154.76 80.86,154.96 78.65,158.65 74.96,160.86 69.80,161.60"/>
    </edge>
    <edge id=":J1_2_4" function="internal">
        <lane id=":J1_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="69.80,158.40 73.56,157.86 76.25,156.25 77.86,153.56 78.40,149.80"/>
    </edge>
    <edge id=":J1_2_5" function="internal">
        <lane id=":J1_2_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="69.80,158.40 74.96,159.14 78.65,161.35 80.86,165.04 81.60,170.20"/>
    </edge>
    <edge id=":J1_2_c0" function="crossing" crossingEdges="J1_2_J1_3 J1_3_J1_2">
        <lane id=":J1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="83.20,168.20 76.80,168.20" outlineShape="83.30,170.20 76.70,170.20 76.61,168.06 76.02,166.31 75.94,166.20 83.20,166.20"/>
    </edge>
    <edge id=":J1_2_c1" function="crossing" crossingEdges="J1_2_J1_1 J1_1_J1_2">
        <lane id=":J1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,151.80 83.20,151.80" outlineShape="76.70,149.80 83.30,149.80 83.20,153.80 75.94,153.80 76.02,153.69 76.61,151.94"/>
    </edge>
    <edge id=":J1_2_c2" function="crossing" crossingEdges="J1_2_J0_2 J0_2_J1_2">
        <lane id=":J1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="71.80,163.20 71.80,156.80" outlineShape="69.80,163.30 69.80,156.70 71.94,156.61 73.69,156.02 73.80,155.94 73.80,164.06 73.69,163.98 71.94,163.39"/>
    </edge>
    <edge id=":J1_2_w0" function="walkingarea">
        <lane id=":J1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="69.80,163.20 69.80,165.20 74.80,170.20 76.80,170.20 76.61,168.06 76.02,166.31 75.05,164.95 73.69,163.98 71.94,163.39"/>
    </edge>
    <edge id=":J1_2_w1" function="walkingarea">
        <lane id=":J1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="83.20,166.20 83.20,170.20 85.20,170.20 85.20,149.80 83.20,149.80 83.20,153.80"/>
    </edge>
    <edge id=":J1_2_w2" function="walkingarea">
        <lane id=":J1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="76.80,149.80 74.80,149.80 69.80,154.80 69.80,156.80 71.94,156.61 73.69,156.02 75.05,155.05 76.02,153.69 76.61,151.94"/>
    </edge>
    <edge id=":J1_3_0" function="internal">
        <lane id=":J1_3_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="90.20,251.60 69.80,251.60"/>
    </edge>
    <edge id=":J1_3_1" function="internal">
        <lane id=":J1_3_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="90.20,251.60 85.24,250.89"/>
    </edge>
    <edge id=":J1_3_6" function="internal">
        <lane id=":J1_3_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="85.24,250.89 85.04,250.86 81.35,248.65 79.14,244.96 78.40,239.80"/>
    </edge>
    <edge id=":J1_3_2" function="internal">
        <lane id=":J1_3_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="81.60,239.80 82.14,243.56 83.75,246.25 86.44,247.86 90.20,248.40"/>
    </edge>
    <edge id=":J1_3_3" function="internal">
        <lane id=":J1_3_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="81.60,239.80 80.86,244.96 78.65,248.65 74.96,250.86 69.80,251.60"/>
    </edge>
    <edge id=":J1_3_4" function="internal">
        <lane id=":J1_3_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="69.80,248.40 73.56,247.86 76.25,246.25 77.72,243.80"/>
    </edge>
    <edge id=":J1_3_5" function="internal">
        <lane id=":J1_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="69.80,248.40 90.20,248.40"/>
    </edge>
    <edge id=":J1_3_7" function="internal">
        <lane id=":J1_3_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="77.72,243.80 77.86,243.56 78.40,239.80"/>
    </edge>
    <edge id=":J1_3_c0" function="crossing" crossingEdges="J1_3_J2_3 J2_3_J1_3">
        <lane id=":J1_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="88.20,246.80 88.20,253.20" outlineShape="90.20,246.70 90.20,253.30 86.20,253.20 86.20,245.94 86.31,246.02 88.06,246.61"/>
    </edge>
    <edge id=":J1_3_c1" function="crossing" crossingEdges="J1_3_J1_2 J1_2_J1_3">
        <lane id=":J1_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.80,241.80 83.20,241.80" outlineShape="76.70,239.80 83.30,239.80 83.39,241.94 83.98,243.69 84.06,243.80 75.94,243.80 76.02,243.69 76.61,241.94"/>
    </edge>
    <edge id=":J1_3_c2" function="crossing" crossingEdges="J1_3_J0_3 J0_3_J1_3">
        <lane id=":J1_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="71.80,253.20 71.80,246.80" outlineShape="69.80,253.30 69.80,246.70 71.94,246.61 73.69,246.02 73.80,245.94 73.80,253.20"/>
    </edge>
    <edge id=":J1_3_w0" function="walkingarea">
        <lane id=":J1_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="73.80,253.20 69.80,253.20 69.80,255.20 90.20,255.20 90.20,253.20 86.20,253.20"/>
    </edge>
    <edge id=":J1_3_w1" function="walkingarea">
        <lane id=":J1_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="90.20,246.80 90.20,244.80 85.20,239.80 83.20,239.80 83.39,241.94 83.98,243.69 84.95,245.05 86.31,246.02 88.06,246.61"/>
    </edge>
    <edge id=":J1_3_w2" function="walkingarea">
        <lane id=":J1_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="76.80,239.80 74.80,239.80 69.80,244.80 69.80,246.80 71.94,246.61 73.69,246.02 75.05,245.05 76.02,243.69 76.61,241.94"/>
    </edge>
    <edge id=":J2_0_0" function="internal">
        <lane id=":J2_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="168.40,10.20 167.86,6.44 166.25,3.75 163.56,2.14 159.80,1.60"/>
    </edge>
    <edge id=":J2_0_1" function="internal">
        <lane id=":J2_0_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="168.40,10.20 169.14,5.04 171.35,1.35 175.04,-0.86 180.20,-1.60"/>
    </edge>
    <edge id=":J2_0_2" function="internal">
        <lane id=":J2_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="180.20,1.60 176.44,2.14 173.75,3.75 172.28,6.20"/>
    </edge>
    <edge id=":J2_0_3" function="internal">
        <lane id=":J2_0_3_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="180.20,1.60 159.80,1.60"/>
    </edge>
    <edge id=":J2_0_6" function="internal">
        <lane id=":J2_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="172.28,6.20 172.14,6.44 171.60,10.20"/>
    </edge>
    <edge id=":J2_0_4" function="internal">
        <lane id=":J2_0_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="159.80,-1.60 180.20,-1.60"/>
    </edge>
    <edge id=":J2_0_5" function="internal">
        <lane id=":J2_0_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="159.80,-1.60 164.76,-0.89"/>
    </edge>
    <edge id=":J2_0_7" function="internal">
        <lane id=":J2_0_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="164.76,-0.89 164.96,-0.86 168.65,1.35 170.86,5.04 171.60,10.20"/>
    </edge>
    <edge id=":J2_0_c0" function="crossing" crossingEdges="J2_0_J2_1 J2_1_J2_0">
        <lane id=":J2_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,8.20 166.80,8.20" outlineShape="173.30,10.20 166.70,10.20 166.61,8.06 166.02,6.31 165.94,6.20 174.06,6.20 173.98,6.31 173.39,8.06"/>
    </edge>
    <edge id=":J2_0_c1" function="crossing" crossingEdges="J2_0_J3_0 J3_0_J2_0">
        <lane id=":J2_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.20,-3.20 178.20,3.20" outlineShape="180.20,-3.20 180.20,3.20 178.06,3.39 176.31,3.98 176.20,4.06 176.20,-3.20"/>
    </edge>
    <edge id=":J2_0_c2" function="crossing" crossingEdges="J2_0_J1_0 J1_0_J2_0">
        <lane id=":J2_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="161.80,3.20 161.80,-3.20" outlineShape="159.80,3.20 159.80,-3.20 163.80,-3.20 163.80,4.06 163.69,3.98 161.94,3.39"/>
    </edge>
    <edge id=":J2_0_w0" function="walkingarea">
        <lane id=":J2_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="159.80,3.20 159.80,5.20 164.80,10.20 166.80,10.20 166.61,8.06 166.02,6.31 165.05,4.95 163.69,3.98 161.94,3.39"/>
    </edge>
    <edge id=":J2_0_w1" function="walkingarea">
        <lane id=":J2_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="173.20,10.20 175.20,10.20 180.20,5.20 180.20,3.20 178.06,3.39 176.31,3.98 174.95,4.95 173.98,6.31 173.39,8.06"/>
    </edge>
    <edge id=":J2_0_w2" function="walkingarea">
        <lane id=":J2_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="176.20,-3.20 180.20,-3.20 180.20,-5.20 159.80,-5.20 159.80,-3.20 163.80,-3.20"/>
    </edge>
    <edge id=":J2_1_0" function="internal">
        <lane id=":J2_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="168.40,100.20 167.86,96.44 166.25,93.75 163.56,92.14 159.80,91.60"/>
    </edge>
    <edge id=":J2_1_1" function="internal">
        <lane id=":J2_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="168.40,100.20 168.40,79.80"/>
    </edge>
    <edge id=":J2_1_2" function="internal">
        <lane id=":J2_1_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="168.40,100.20 169.14,95.04 171.35,91.35 175.04,89.14 180.20,88.40"/>
    </edge>
    <edge id=":J2_1_3" function="internal">
        <lane id=":J2_1_3_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="180.20,91.60 176.44,92.14 173.75,93.75 172.14,96.44 171.60,100.20"/>
    </edge>
    <edge id=":J2_1_4" function="internal">
        <lane id=":J2_1_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="180.20,91.60 159.80,91.60"/>
    </edge>
    <edge id=":J2_1_5" function="internal">
        <lane id=":J2_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="180.20,91.60 175.04,90.86 171.35,88.65 169.14,84.96 168.40,79.80"/>
    </edge>
    <edge id=":J2_1_6" function="internal">
        <lane id=":J2_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="171.60,79.80 172.14,83.56 173.75,86.25 176.44,87.86 180.20,88.40"/>
    </edge>
    <edge id=":J2_1_7" function="internal">
        <lane id=":J2_1_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="171.60,79.80 171.60,100.20"/>
    </edge>
    <edge id=":J2_1_8" function="internal">
        <lane id=":J2_1_8_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="171.60,79.80 170.86,84.96 168.65,88.65 164.96,90.86 159.80,91.60"/>
    </edge>
    <edge id=":J2_1_9" function="internal">
        <lane id=":J2_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="159.80,88.40 163.56,87.86 166.25,86.25 167.86,83.56 168.40,79.80"/>
    </edge>
    <edge id=":J2_1_10" function="internal">
        <lane id=":J2_1_10_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="159.80,88.40 180.20,88.40"/>
    </edge>
    <edge id=":J2_1_11" function="internal">
        <lane id=":J2_1_11_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="159.80,88.40 164.96,89.14 168.65,91.35 170.86,95.04 171.60,100.20"/>
    </edge>
    <edge id=":J2_1_c0" function="crossing" crossingEdges="J2_1_J2_2 J2_2_J2_1">
        <lane id=":J2_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,98.20 166.80,98.20" outlineShape="173.30,100.20 166.70,100.20 166.61,98.06 166.02,96.31 165.94,96.20 174.06,96.20 173.98,96.31 173.39,98.06"/>
    </edge>
    <edge id=":J2_1_c1" function="crossing" crossingEdges="J2_1_J3_1 J3_1_J2_1">
        <lane id=":J2_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.20,86.80 178.20,93.20" outlineShape="180.20,86.70 180.20,93.30 178.06,93.39 176.31,93.98 176.20,94.06 176.20,85.94 176.31,86.02 178.06,86.61"/>
    </edge>
    <edge id=":J2_1_c2" function="crossing" crossingEdges="J2_1_J2_0 J2_0_J2_1">
        <lane id=":J2_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,81.80 173.20,81.80" outlineShape="166.70,79.80 173.30,79.80 173.39,81.94 173.98,83.69 174.06,83.80 165.94,83.80 166.02,83.69 166.61,81.94"/>
    </edge>
    <edge id=":J2_1_c3" function="crossing" crossingEdges="J2_1_J1_1 J1_1_J2_1">
        <lane id=":J2_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="161.80,93.20 161.80,86.80" outlineShape="159.80,93.30 159.80,86.70 161.94,86.61 163.69,86.02 163.80,85.94 163.80,94.06 163.69,93.98 161.94,93.39"/>
    </edge>
    <edge id=":J2_1_w0" function="walkingarea">
        <lane id=":J2_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="159.80,93.20 159.80,95.20 164.80,100.20 166.80,100.20 166.61,98.06 166.02,96.31 165.05,94.95 163.69,93.98 161.94,93.39"/>
    </edge>
    <edge id=":J2_1_w1" function="walkingarea">
        <lane id=":J2_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="173.20,100.20 175.20,100.20 180.20,95.20 180.20,93.20 178.06,93.39 176.31,93.98 174.95,94.95 173.98,96.31 173.39,98.06"/>
    </edge>
    <edge id=":J2_1_w2" function="walkingarea">
        <lane id=":J2_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="180.20,86.80 180.20,84.80 175.20,79.80 173.20,79.80 173.39,81.94 173.98,83.69 174.95,85.05 176.31,86.02 178.06,86.61"/>
    </edge>
    <edge id=":J2_1_w3" function="walkingarea">
        <lane id=":J2_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="166.80,79.80 164.80,79.80 159.80,84.80 159.80,86.80 161.94,86.61 163.69,86.02 165.05,85.05 166.02,83.69 166.61,81.94"/>
    </edge>
    <edge id=":J2_2_0" function="internal">
        <lane id=":J2_2_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="168.40,170.20 168.40,149.80"/>
    </edge>
    <edge id=":J2_2_1" function="internal">
        <lane id=":J2_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="168.40,170.20 169.11,165.24"/>
    </edge>
    <edge id=":J2_2_6" function="internal">
        <lane id=":J2_2_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="169.11,165.24 169.14,165.04 171.35,161.35 175.04,159.14 180.20,158.40"/>
    </edge>
    <edge id=":J2_2_2" function="internal">
        <lane id=":J2_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="180.20,161.60 176.44,162.14 173.75,163.75 172.28,166.20"/>
    </edge>
    <edge id=":J2_2_3" function="internal">
        <lane id=":J2_2_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.99" width="3.20" shape="180.20,161.60 175.04,160.86 171.35,158.65 169.14,154.96 168.97,153.80"/>
    </edge>
    <edge id=":J2_2_7" function="internal">
        <lane id=":J2_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="172.28,166.20 172.14,166.44 171.60,170.20"/>
    </edge>
    <edge id=":J2_2_8" function="internal">
        <lane id=":J2_2_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="168.97,153.80 168.40,149.80"/>
    </edge>
    <edge id=":J2_2_4" function="internal">
        <lane id=":J2_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="171.60,149.80 172.14,153.56 173.75,156.25 176.20,157.72"/>
    </edge>
    <edge id=":J2_2_5" function="internal">
        <lane id=":J2_2_5_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="171.60,149.80 171.60,170.20"/>
    </edge>
    <edge id=":J2_2_9" function="internal">
        <lane id=":J2_2_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="176.20,157.72 176.44,157.86 180.20,158.40"/>
    </edge>
    <edge id=":J2_2_c0" function="crossing" crossingEdges="J2_2_J2_3 J2_3_J2_2">
        <lane id=":J2_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,168.20 166.80,168.20" outlineShape="173.30,170.20 166.70,170.20 166.80,166.20 174.06,166.20 173.98,166.31 173.39,168.06"/>
    </edge>
    <edge id=":J2_2_c1" function="crossing" crossingEdges="J2_2_J3_2 J3_2_J2_2">
        <lane id=":J2_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.20,156.80 178.20,163.20" outlineShape="180.20,156.70 180.20,163.30 178.06,163.39 176.31,163.98 176.20,164.06 176.20,155.94 176.31,156.02 178.06,156.61"/>
    </edge>
    <edge id=":J2_2_c2" function="crossing" crossingEdges="J2_2_J2_1 J2_1_J2_2">
        <lane id=":J2_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,151.80 173.20,151.80" outlineShape="166.70,149.80 173.30,149.80 173.39,151.94 173.98,153.69 174.06,153.80 166.80,153.80"/>
    </edge>
    <edge id=":J2_2_w0" function="walkingarea">
        <lane id=":J2_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="166.80,153.80 166.80,149.80 164.80,149.80 164.80,170.20 166.80,170.20 166.80,166.20"/>
    </edge>
    <edge id=":J2_2_w1" function="walkingarea">
        <lane id=":J2_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="173.20,170.20 175.20,170.20 180.20,165.20 180.20,163.20 178.06,163.39 176.31,163.98 174.95,164.95 173.98,166.31 173.39,168.06"/>
    </edge>
    <edge id=":J2_2_w2" function="walkingarea">
        <lane id=":J2_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="180.20,156.80 180.20,154.80 175.20,149.80 173.20,149.80 173.39,151.94 173.98,153.69 174.95,155.05 176.31,156.02 178.06,156.61"/>
    </edge>
    <edge id=":J2_3_0" function="internal">
        <lane id=":J2_3_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="180.20,251.60 159.80,251.60"/>
    </edge>
    <edge id=":J2_3_1" function="internal">
        <lane id=":J2_3_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="180.20,251.60 175.24,250.89"/>
    </edge>
    <edge id=":J2_3_6" function="internal">
        <lane id=":J2_3_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="175.24,250.89 175.04,250.86 171.35,248.65 169.14,244.96 168.40,239.80"/>
    </edge>
    <edge id=":J2_3_2" function="internal">
        <lane id=":J2_3_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="171.60,239.80 172.14,243.56 173.75,246.25 176.44,247.86 180.20,248.40"/>
    </edge>
    <edge id=":J2_3_3" function="internal">
        <lane id=":J2_3_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="171.60,239.80 170.86,244.96 168.65,248.65 164.96,250.86 159.80,251.60"/>
    </edge>
    <edge id=":J2_3_4" function="internal">
        <lane id=":J2_3_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="159.80,248.40 163.56,247.86 166.25,246.25 167.72,243.80"/>
    </edge>
    <edge id=":J2_3_5" function="internal">
        <lane id=":J2_3_5_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="159.80,248.40 180.20,248.40"/>
    </edge>
    <edge id=":J2_3_7" function="internal">
        <lane id=":J2_3_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="167.72,243.80 167.86,243.56 168.40,239.80"/>
    </edge>
    <edge id=":J2_3_c0" function="crossing" crossingEdges="J2_3_J3_3 J3_3_J2_3">
        <lane id=":J2_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.20,246.80 178.20,253.20" outlineShape="180.20,246.70 180.20,253.30 176.20,253.20 176.20,245.94 176.31,246.02 178.06,246.61"/>
    </edge>
    <edge id=":J2_3_c1" function="crossing" crossingEdges="J2_3_J2_2 J2_2_J2_3">
        <lane id=":J2_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,241.80 173.20,241.80" outlineShape="166.70,239.80 173.30,239.80 173.39,241.94 173.98,243.69 174.06,243.80 165.94,243.80 166.02,243.69 166.61,241.94"/>
    </edge>
    <edge id=":J2_3_c2" function="crossing" crossingEdges="J2_3_J1_3 J1_3_J2_3">
        <lane id=":J2_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="161.80,253.20 161.80,246.80" outlineShape="159.80,253.30 159.80,246.70 161.94,246.61 163.69,246.02 163.80,245.94 163.80,253.20"/>
    </edge>
    <edge id=":J2_3_w0" function="walkingarea">
        <lane id=":J2_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="163.80,253.20 159.80,253.20 159.80,255.20 180.20,255.20 180.20,253.20 176.20,253.20"/>
    </edge>
    <edge id=":J2_3_w1" function="walkingarea">
        <lane id=":J2_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="180.20,246.80 180.20,244.80 175.20,239.80 173.20,239.80 173.39,241.94 173.98,243.69 174.95,245.05 176.31,246.02 178.06,246.61"/>
    </edge>
    <edge id=":J2_3_w2" function="walkingarea">
        <lane id=":J2_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="166.80,239.80 164.80,239.80 159.80,244.80 159.80,246.80 161.94,246.61 163.69,246.02 165.05,245.05 166.02,243.69 166.61,241.94"/>
    </edge>
    <edge id=":J3_0_0" function="internal">
        <lane id=":J3_0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="248.40,5.20 248.18,3.63 247.50,2.50 246.38,1.83 244.80,1.60"/>
    </edge>
    <edge id=":J3_0_1" function="internal">
        <lane id=":J3_0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="244.80,-1.60 247.78,-1.17 249.90,0.10 251.18,2.23 251.60,5.20"/>
    </edge>
    <edge id=":J3_0_c0" function="crossing" crossingEdges="J3_0_J3_1 J3_1_J3_0">
        <lane id=":J3_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="253.20,3.20 246.80,3.20" outlineShape="253.30,5.20 246.70,5.20 244.80,3.20 244.80,5.20 246.79,5.20 246.80,1.20 253.20,1.20 254.64,1.20 254.04,-0.58 252.60,-2.60 250.58,-4.04 247.98,-4.91 244.80,-5.20 244.80,-3.20 247.37,-2.97 249.47,-2.27 251.10,-1.10 252.27,0.53 252.97,2.63"/>
    </edge>
    <edge id=":J3_0_w0" function="walkingarea">
        <lane id=":J3_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="244.80,3.20 244.80,5.20 246.80,5.20 246.74,4.59 246.58,4.09 246.30,3.70 245.91,3.42 245.41,3.26"/>
    </edge>
    <edge id=":J3_0_w1" function="walkingarea">
        <lane id=":J3_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="253.20,5.20 255.20,5.20 254.91,2.02 254.04,-0.58 252.60,-2.60 250.58,-4.04 247.98,-4.91 244.80,-5.20 244.80,-3.20 247.37,-2.97 249.47,-2.27 251.10,-1.10 252.27,0.53 252.97,2.63"/>
    </edge>
    <edge id=":J3_1_0" function="internal">
        <lane id=":J3_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="248.40,100.20 247.86,96.44 246.25,93.75 243.80,92.28"/>
    </edge>
    <edge id=":J3_1_1" function="internal">
        <lane id=":J3_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="248.40,100.20 248.40,79.80"/>
    </edge>
    <edge id=":J3_1_6" function="internal">
        <lane id=":J3_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="243.80,92.28 243.56,92.14 239.80,91.60"/>
    </edge>
    <edge id=":J3_1_2" function="internal">
        <lane id=":J3_1_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="251.60,79.80 251.60,100.20"/>
    </edge>
    <edge id=":J3_1_3" function="internal">
        <lane id=":J3_1_3_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="251.60,79.80 250.89,84.76"/>
    </edge>
    <edge id=":J3_1_7" function="internal">
        <lane id=":J3_1_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="250.89,84.76 250.86,84.96 248.65,88.65 244.96,90.86 239.80,91.60"/>
    </edge>
    <edge id=":J3_1_4" function="internal">
        <lane id=":J3_1_4_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="239.80,88.40 243.56,87.86 246.25,86.25 247.86,83.56 248.40,79.80"/>
    </edge>
    <edge id=":J3_1_5" function="internal">
        <lane id=":J3_1_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="239.80,88.40 244.96,89.14 248.65,91.35 250.86,95.04 251.60,100.20"/>
    </edge>
    <edge id=":J3_1_c0" function="crossing" crossingEdges="J3_1_J3_2 J3_2_J3_1">
        <lane id=":J3_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="253.20,98.20 246.80,98.20" outlineShape="253.30,100.20 246.70,100.20 246.61,98.06 246.02,96.31 245.94,96.20 253.20,96.20"/>
    </edge>
    <edge id=":J3_1_c1" function="crossing" crossingEdges="J3_1_J3_0 J3_0_J3_1">
        <lane id=":J3_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="246.80,81.80 253.20,81.80" outlineShape="246.70,79.80 253.30,79.80 253.20,83.80 245.94,83.80 246.02,83.69 246.61,81.94"/>
    </edge>
    <edge id=":J3_1_c2" function="crossing" crossingEdges="J3_1_J2_1 J2_1_J3_1">
        <lane id=":J3_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="241.80,93.20 241.80,86.80" outlineShape="239.80,93.30 239.80,86.70 241.94,86.61 243.69,86.02 243.80,85.94 243.80,94.06 243.69,93.98 241.94,93.39"/>
    </edge>
    <edge id=":J3_1_w0" function="walkingarea">
        <lane id=":J3_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="239.80,93.20 239.80,95.20 244.80,100.20 246.80,100.20 246.61,98.06 246.02,96.31 245.05,94.95 243.69,93.98 241.94,93.39"/>
    </edge>
    <edge id=":J3_1_w1" function="walkingarea">
        <lane id=":J3_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="253.20,96.20 253.20,100.20 255.20,100.20 255.20,79.80 253.20,79.80 253.20,83.80"/>
    </edge>
    <edge id=":J3_1_w2" function="walkingarea">
        <lane id=":J3_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="246.80,79.80 244.80,79.80 239.80,84.80 239.80,86.80 241.94,86.61 243.69,86.02 245.05,85.05 246.02,83.69 246.61,81.94"/>
    </edge>
    <edge id=":J3_2_0" function="internal">
        <lane id=":J3_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="248.40,170.20 247.86,166.44 246.25,163.75 243.80,162.28"/>
    </edge>
    <edge id=":J3_2_1" function="internal">
        <lane id=":J3_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="248.40,170.20 248.40,149.80"/>
    </edge>
    <edge id=":J3_2_6" function="internal">
        <lane id=":J3_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="243.80,162.28 243.56,162.14 239.80,161.60"/>
    </edge>
    <edge id=":J3_2_2" function="internal">
        <lane id=":J3_2_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.40" width="3.20" shape="251.60,149.80 251.60,170.20"/>
    </edge>
    <edge id=":J3_2_3" function="internal">
        <lane id=":J3_2_3_0" index="0" disallow="pedestrian" speed="8.33" length="5.01" width="3.20" shape="251.60,149.80 250.89,154.76"/>
    </edge>
    <edge id=":J3_2_7" function="internal">
        <lane id=":J3_2_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.02" width="3.20" shape="250.89,154.76 250.86,154.96 248.65,158.65 244.96,160.86 239.80,161.60"/>
    </edge>
    <edge id=":J3_2_4" function="internal">
        <lane id=":J3_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="239.80,158.40 243.56,157.86 246.25,156.25 247.86,153.56 248.40,149.80"/>
    </edge>
    <edge id=":J3_2_5" function="internal">
        <lane id=":J3_2_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.03" width="3.20" shape="239.80,158.40 244.96,159.14 248.65,161.35 250.86,165.04 251.60,170.20"/>
    </edge>
    <edge id=":J3_2_c0" function="crossing" crossingEdges="J3_2_J3_3 J3_3_J3_2">
        <lane id=":J3_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="253.20,168.20 246.80,168.20" outlineShape="253.30,170.20 246.70,170.20 246.61,168.06 246.02,166.31 245.94,166.20 253.20,166.20"/>
    </edge>
    <edge id=":J3_2_c1" function="crossing" crossingEdges="J3_2_J3_1 J3_1_J3_2">
        <lane id=":J3_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="246.80,151.80 253.20,151.80" outlineShape="246.70,149.80 253.30,149.80 253.20,153.80 245.94,153.80 246.02,153.69 246.61,151.94"/>
    </edge>
    <edge id=":J3_2_c2" function="crossing" crossingEdges="J3_2_J2_2 J2_2_J3_2">
        <lane id=":J3_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="241.80,163.20 241.80,156.80" outlineShape="239.80,163.30 239.80,156.70 241.94,156.61 243.69,156.02 243.80,155.94 243.80,164.06 243.69,163.98 241.94,163.39"/>
    </edge>
    <edge id=":J3_2_w0" function="walkingarea">
        <lane id=":J3_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="239.80,163.20 239.80,165.20 244.80,170.20 246.80,170.20 246.61,168.06 246.02,166.31 245.05,164.95 243.69,163.98 241.94,163.39"/>
    </edge>
    <edge id=":J3_2_w1" function="walkingarea">
        <lane id=":J3_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="253.20,166.20 253.20,170.20 255.20,170.20 255.20,149.80 253.20,149.80 253.20,153.80"/>
    </edge>
    <edge id=":J3_2_w2" function="walkingarea">
        <lane id=":J3_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="246.80,149.80 244.80,149.80 239.80,154.80 239.80,156.80 241.94,156.61 243.69,156.02 245.05,155.05 246.02,153.69 246.61,151.94"/>
    </edge>
    <edge id=":J3_3_0" function="internal">
        <lane id=":J3_3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="251.60,244.80 251.18,247.78 249.90,249.90 247.78,251.18 244.80,251.60"/>
    </edge>
    <edge id=":J3_3_1" function="internal">
        <lane id=":J3_3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="244.80,248.40 246.38,248.18 247.50,247.50 248.18,246.38 248.40,244.80"/>
    </edge>
    <edge id=":J3_3_c0" function="crossing" crossingEdges="J3_3_J3_2 J3_2_J3_3">
        <lane id=":J3_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="246.80,246.80 253.20,246.80" outlineShape="246.70,244.80 253.30,244.80 254.64,248.80 254.91,247.98 255.20,244.80 253.20,244.80 253.20,248.80 246.80,248.80 244.80,246.80 245.41,246.74 245.91,246.58 246.30,246.30 246.58,245.91 246.74,245.41"/>
    </edge>
    <edge id=":J3_3_w0" function="walkingarea">
        <lane id=":J3_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="244.80,253.20 244.80,255.20 247.98,254.91 250.58,254.04 252.60,252.60 254.04,250.58 254.91,247.98 255.20,244.80 253.20,244.80 252.97,247.37 252.27,249.47 251.10,251.10 249.47,252.27 247.37,252.97"/>
    </edge>
    <edge id=":J3_3_w1" function="walkingarea">
        <lane id=":J3_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="246.80,244.80 244.80,244.80 244.80,246.80 245.41,246.74 245.91,246.58 246.30,246.30 246.58,245.91 246.74,245.41"/>
    </edge>

    <edge id="J0_0_J0_1" from="J0_0" to="J0_1" priority="2" type="side">
        <lane id="J0_0_J0_1_0" index="0" allow="pedestrian" speed="8.33" length="82.80" width="2.00" shape="4.20,5.20 4.20,88.00"/>
        <lane id="J0_0_J0_1_1" index="1" disallow="pedestrian" speed="8.33" length="82.80" width="3.20" shape="1.60,5.20 1.60,88.00"/>
    </edge>
    <edge id="J0_0_J1_0" from="J0_0" to="J1_0" priority="2" type="side">
        <lane id="J0_0_J1_0_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="5.20,-4.20 69.80,-4.20"/>
        <lane id="J0_0_J1_0_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="5.20,-1.60 69.80,-1.60"/>
    </edge>
    <edge id="J0_1_J0_0" from="J0_1" to="J0_0" priority="2" type="side">
        <lane id="J0_1_J0_0_0" index="0" allow="pedestrian" speed="8.33" length="82.80" width="2.00" shape="-4.20,88.00 -4.20,5.20"/>
        <lane id="J0_1_J0_0_1" index="1" disallow="pedestrian" speed="8.33" length="82.80" width="3.20" shape="-1.60,88.00 -1.60,5.20"/>
    </edge>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" priority="2" type="side">
        <lane id="J0_1_J0_2_0" index="0" allow="pedestrian" speed="8.33" length="57.80" width="2.00" shape="4.20,92.00 4.20,149.80"/>
        <lane id="J0_1_J0_2_1" index="1" disallow="pedestrian" speed="8.33" length="57.80" width="3.20" shape="1.60,92.00 1.60,149.80"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_1" priority="2" type="side">
        <lane id="J0_2_J0_1_0" index="0" allow="pedestrian" speed="8.33" length="57.80" width="2.00" shape="-4.20,149.80 -4.20,92.00"/>
        <lane id="J0_2_J0_1_1" index="1" disallow="pedestrian" speed="8.33" length="57.80" width="3.20" shape="-1.60,149.80 -1.60,92.00"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" priority="2" type="side">
        <lane id="J0_2_J0_3_0" index="0" allow="pedestrian" speed="8.33" length="74.60" width="2.00" shape="4.20,170.20 4.20,244.80"/>
        <lane id="J0_2_J0_3_1" index="1" disallow="pedestrian" speed="8.33" length="74.60" width="3.20" shape="1.60,170.20 1.60,244.80"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J1_2" priority="2" type="side">
        <lane id="J0_2_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="59.60" width="2.00" shape="10.20,155.80 69.80,155.80"/>
        <lane id="J0_2_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="59.60" width="3.20" shape="10.20,158.40 69.80,158.40"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_2" priority="2" type="side">
        <lane id="J0_3_J0_2_0" index="0" allow="pedestrian" speed="8.33" length="74.60" width="2.00" shape="-4.20,244.80 -4.20,170.20"/>
        <lane id="J0_3_J0_2_1" index="1" disallow="pedestrian" speed="8.33" length="74.60" width="3.20" shape="-1.60,244.80 -1.60,170.20"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" priority="2" type="side">
        <lane id="J0_3_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="5.20,245.80 69.80,245.80"/>
        <lane id="J0_3_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="5.20,248.40 69.80,248.40"/>
    </edge>
    <edge id="J1_0_J0_0" from="J1_0" to="J0_0" priority="2" type="side">
        <lane id="J1_0_J0_0_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="69.80,4.20 5.20,4.20"/>
        <lane id="J1_0_J0_0_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="69.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" priority="2" type="side">
        <lane id="J1_0_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="84.20,10.20 84.20,79.80"/>
        <lane id="J1_0_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="81.60,10.20 81.60,79.80"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J2_0" priority="2" type="side">
        <lane id="J1_0_J2_0_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="90.20,-4.20 159.80,-4.20"/>
        <lane id="J1_0_J2_0_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="90.20,-1.60 159.80,-1.60"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" priority="2" type="side">
        <lane id="J1_1_J1_0_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="75.80,79.80 75.80,10.20"/>
        <lane id="J1_1_J1_0_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="78.40,79.80 78.40,10.20"/>
    </edge>
    <edge id="J1_1_J1_2" from="J1_1" to="J1_2" priority="2" type="side">
        <lane id="J1_1_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="49.60" width="2.00" shape="84.20,100.20 84.20,149.80"/>
        <lane id="J1_1_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="49.60" width="3.20" shape="81.60,100.20 81.60,149.80"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J2_1" priority="2" type="side">
        <lane id="J1_1_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="90.20,85.80 159.80,85.80"/>
        <lane id="J1_1_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="90.20,88.40 159.80,88.40"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J0_2" priority="2" type="side">
        <lane id="J1_2_J0_2_0" index="0" allow="pedestrian" speed="8.33" length="59.60" width="2.00" shape="69.80,164.20 10.20,164.20"/>
        <lane id="J1_2_J0_2_1" index="1" disallow="pedestrian" speed="8.33" length="59.60" width="3.20" shape="69.80,161.60 10.20,161.60"/>
    </edge>
    <edge id="J1_2_J1_1" from="J1_2" to="J1_1" priority="2" type="side">
        <lane id="J1_2_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="49.60" width="2.00" shape="75.80,149.80 75.80,100.20"/>
        <lane id="J1_2_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="49.60" width="3.20" shape="78.40,149.80 78.40,100.20"/>
    </edge>
    <edge id="J1_2_J1_3" from="J1_2" to="J1_3" priority="2" type="side">
        <lane id="J1_2_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="84.20,170.20 84.20,239.80"/>
        <lane id="J1_2_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="81.60,170.20 81.60,239.80"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" priority="2" type="side">
        <lane id="J1_3_J0_3_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="69.80,254.20 5.20,254.20"/>
        <lane id="J1_3_J0_3_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="69.80,251.60 5.20,251.60"/>
    </edge>
    <edge id="J1_3_J1_2" from="J1_3" to="J1_2" priority="2" type="side">
        <lane id="J1_3_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="75.80,239.80 75.80,170.20"/>
        <lane id="J1_3_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="78.40,239.80 78.40,170.20"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" priority="2" type="side">
        <lane id="J1_3_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="90.20,245.80 159.80,245.80"/>
        <lane id="J1_3_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="90.20,248.40 159.80,248.40"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" priority="2" type="side">
        <lane id="J2_0_J1_0_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="159.80,4.20 90.20,4.20"/>
        <lane id="J2_0_J1_0_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="159.80,1.60 90.20,1.60"/>
    </edge>
    <edge id="J2_0_J2_1" from="J2_0" to="J2_1" priority="2" type="side">
        <lane id="J2_0_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="174.20,10.20 174.20,79.80"/>
        <lane id="J2_0_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="171.60,10.20 171.60,79.80"/>
    </edge>
    <edge id="J2_0_J3_0" from="J2_0" to="J3_0" priority="2" type="side">
        <lane id="J2_0_J3_0_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="180.20,-4.20 244.80,-4.20"/>
        <lane id="J2_0_J3_0_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="180.20,-1.60 244.80,-1.60"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J1_1" priority="2" type="side">
        <lane id="J2_1_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="159.80,94.20 90.20,94.20"/>
        <lane id="J2_1_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="159.80,91.60 90.20,91.60"/>
    </edge>
    <edge id="J2_1_J2_0" from="J2_1" to="J2_0" priority="2" type="side">
        <lane id="J2_1_J2_0_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="165.80,79.80 165.80,10.20"/>
        <lane id="J2_1_J2_0_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="168.40,79.80 168.40,10.20"/>
    </edge>
    <edge id="J2_1_J2_2" from="J2_1" to="J2_2" priority="2" type="side">
        <lane id="J2_1_J2_2_0" index="0" allow="pedestrian" speed="8.33" length="49.60" width="2.00" shape="174.20,100.20 174.20,149.80"/>
        <lane id="J2_1_J2_2_1" index="1" disallow="pedestrian" speed="8.33" length="49.60" width="3.20" shape="171.60,100.20 171.60,149.80"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" priority="2" type="side">
        <lane id="J2_1_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="59.60" width="2.00" shape="180.20,85.80 239.80,85.80"/>
        <lane id="J2_1_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="59.60" width="3.20" shape="180.20,88.40 239.80,88.40"/>
    </edge>
    <edge id="J2_2_J2_1" from="J2_2" to="J2_1" priority="2" type="side">
        <lane id="J2_2_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="49.60" width="2.00" shape="165.80,149.80 165.80,100.20"/>
        <lane id="J2_2_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="49.60" width="3.20" shape="168.40,149.80 168.40,100.20"/>
    </edge>
    <edge id="J2_2_J2_3" from="J2_2" to="J2_3" priority="2" type="side">
        <lane id="J2_2_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="174.20,170.20 174.20,239.80"/>
        <lane id="J2_2_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="171.60,170.20 171.60,239.80"/>
    </edge>
    <edge id="J2_2_J3_2" from="J2_2" to="J3_2" priority="2" type="side">
        <lane id="J2_2_J3_2_0" index="0" allow="pedestrian" speed="8.33" length="59.60" width="2.00" shape="180.20,155.80 239.80,155.80"/>
        <lane id="J2_2_J3_2_1" index="1" disallow="pedestrian" speed="8.33" length="59.60" width="3.20" shape="180.20,158.40 239.80,158.40"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" priority="2" type="side">
        <lane id="J2_3_J1_3_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="159.80,254.20 90.20,254.20"/>
        <lane id="J2_3_J1_3_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="159.80,251.60 90.20,251.60"/>
    </edge>
    <edge id="J2_3_J2_2" from="J2_3" to="J2_2" priority="2" type="side">
        <lane id="J2_3_J2_2_0" index="0" allow="pedestrian" speed="8.33" length="69.60" width="2.00" shape="165.80,239.80 165.80,170.20"/>
        <lane id="J2_3_J2_2_1" index="1" disallow="pedestrian" speed="8.33" length="69.60" width="3.20" shape="168.40,239.80 168.40,170.20"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" priority="2" type="side">
        <lane id="J2_3_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="180.20,245.80 244.80,245.80"/>
        <lane id="J2_3_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="180.20,248.40 244.80,248.40"/>
    </edge>
    <edge id="J3_0_J2_0" from="J3_0" to="J2_0" priority="2" type="side">
        <lane id="J3_0_J2_0_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="244.80,4.20 180.20,4.20"/>
        <lane id="J3_0_J2_0_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="244.80,1.60 180.20,1.60"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_1" priority="2" type="side">
        <lane id="J3_0_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="74.60" width="2.00" shape="254.20,5.20 254.20,79.80"/>
        <lane id="J3_0_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="74.60" width="3.20" shape="251.60,5.20 251.60,79.80"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" priority="2" type="side">
        <lane id="J3_1_J2_1_0" index="0" allow="pedestrian" speed="8.33" length="59.60" width="2.00" shape="239.80,94.20 180.20,94.20"/>
        <lane id="J3_1_J2_1_1" index="1" disallow="pedestrian" speed="8.33" length="59.60" width="3.20" shape="239.80,91.60 180.20,91.60"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_0" priority="2" type="side">
        <lane id="J3_1_J3_0_0" index="0" allow="pedestrian" speed="8.33" length="74.60" width="2.00" shape="245.80,79.80 245.80,5.20"/>
        <lane id="J3_1_J3_0_1" index="1" disallow="pedestrian" speed="8.33" length="74.60" width="3.20" shape="248.40,79.80 248.40,5.20"/>
    </edge>
    <edge id="J3_1_J3_2" from="J3_1" to="J3_2" priority="2" type="side">
        <lane id="J3_1_J3_2_0" index="0" allow="pedestrian" speed="8.33" length="49.60" width="2.00" shape="254.20,100.20 254.20,149.80"/>
        <lane id="J3_1_J3_2_1" index="1" disallow="pedestrian" speed="8.33" length="49.60" width="3.20" shape="251.60,100.20 251.60,149.80"/>
    </edge>
    <edge id="J3_2_J2_2" from="J3_2" to="J2_2" priority="2" type="side">
        <lane id="J3_2_J2_2_0" index="0" allow="pedestrian" speed="8.33" length="59.60" width="2.00" shape="239.80,164.20 180.20,164.20"/>
        <lane id="J3_2_J2_2_1" index="1" disallow="pedestrian" speed="8.33" length="59.60" width="3.20" shape="239.80,161.60 180.20,161.60"/>
    </edge>
    <edge id="J3_2_J3_1" from="J3_2" to="J3_1" priority="2" type="side">
        <lane id="J3_2_J3_1_0" index="0" allow="pedestrian" speed="8.33" length="49.60" width="2.00" shape="245.80,149.80 245.80,100.20"/>
        <lane id="J3_2_J3_1_1" index="1" disallow="pedestrian" speed="8.33" length="49.60" width="3.20" shape="248.40,149.80 248.40,100.20"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_3" priority="2" type="side">
        <lane id="J3_2_J3_3_0" index="0" allow="pedestrian" speed="8.33" length="74.60" width="2.00" shape="254.20,170.20 254.20,244.80"/>
        <lane id="J3_2_J3_3_1" index="1" disallow="pedestrian" speed="8.33" length="74.60" width="3.20" shape="251.60,170.20 251.60,244.80"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" priority="2" type="side">
        <lane id="J3_3_J2_3_0" index="0" allow="pedestrian" speed="8.33" length="64.60" width="2.00" shape="244.80,254.20 180.20,254.20"/>
        <lane id="J3_3_J2_3_1" index="1" disallow="pedestrian" speed="8.33" length="64.60" width="3.20" shape="244.80,251.60 180.20,251.60"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_2" priority="2" type="side">
        <lane id="J3_3_J3_2_0" index="0" allow="pedestrian" speed="8.33" length="74.60" width="2.00" shape="245.80,244.80 245.80,170.20"/>
        <lane id="J3_3_J3_2_1" index="1" disallow="pedestrian" speed="8.33" length="74.60" width="3.20" shape="248.40,244.80 248.40,170.20"/>
    </edge>

    <tlLogic id="J1_0" type="static" programID="0" offset="0">
        <phase duration="31" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_2" type="static" programID="0" offset="0">
        <phase duration="31" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>

    <junction id="J0_0" type="priority" x="0.00" y="0.00" incLanes="J0_1_J0_0_0 J0_1_J0_0_1 J1_0_J0_0_0 J1_0_J0_0_1 :J0_0_w1_0" intLanes=":J0_0_0_0 :J0_0_1_0 :J0_0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="J0_1" type="priority" x="0.00" y="90.00" incLanes="J0_2_J0_1_0 J0_2_J0_1_1 J0_0_J0_1_0 J0_0_J0_1_1 :J0_1_w1_0" intLanes=":J0_1_0_0 :J0_1_1_0 :J0_1_c0_0" shape="-5.20,92.00 5.20,92.00 5.20,88.00 -5.20,88.00" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="J0_2" type="priority_stop" x="0.00" y="160.00" incLanes="J0_3_J0_2_0 J0_3_J0_2_1 J1_2_J0_2_0 J1_2_J0_2_1 J0_1_J0_2_0 J0_1_J0_2_1 :J0_2_w1_0 :J0_2_w2_0 :J0_2_w0_0" intLanes=":J0_2_0_0 :J0_2_6_0 :J0_2_2_0 :J0_2_3_0 :J0_2_7_0 :J0_2_5_0 :J0_2_c0_0 :J0_2_c1_0 :J0_2_c2_0" shape="-5.20,170.20 5.20,170.20 5.76,167.42 6.45,166.45 7.42,165.76 8.67,165.34 10.20,165.20 10.20,154.80 7.42,154.24 6.45,153.55 5.76,152.58 5.34,151.33 5.20,149.80 -5.20,149.80" radius="5.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="J0_3" type="priority" x="0.00" y="250.00" incLanes="J1_3_J0_3_0 J1_3_J0_3_1 J0_2_J0_3_0 J0_2_J0_3_1 :J0_3_w1_0" intLanes=":J0_3_0_0 :J0_3_1_0 :J0_3_c0_0" shape="5.20,255.20 5.20,244.80 -5.20,244.80 -4.91,247.98 -4.04,250.58 -2.60,252.60 -0.58,254.04 2.02,254.91" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="J1_0" type="traffic_light" x="80.00" y="0.00" incLanes="J1_1_J1_0_0 J1_1_J1_0_1 J2_0_J1_0_0 J2_0_J1_0_1 J0_0_J1_0_0 J0_0_J1_0_1 :J1_0_w1_0 :J1_0_w2_0 :J1_0_w0_0" intLanes=":J1_0_6_0 :J1_0_7_0 :J1_0_8_0 :J1_0_3_0 :J1_0_4_0 :J1_0_9_0 :J1_0_c0_0 :J1_0_c1_0 :J1_0_c2_0" shape="74.80,10.20 85.20,10.20 85.76,7.42 86.45,6.45 87.42,5.76 88.67,5.34 90.20,5.20 90.20,-5.20 69.80,-5.20 69.80,5.20 72.58,5.76 73.55,6.45 74.24,7.42 74.66,8.67" radius="5.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J1_1" type="priority_stop" x="80.00" y="90.00" incLanes="J1_2_J1_1_0 J1_2_J1_1_1 J2_1_J1_1_0 J2_1_J1_1_1 J1_0_J1_1_0 J1_0_J1_1_1 :J1_1_w1_0 :J1_1_w2_0 :J1_1_w0_0" intLanes=":J1_1_0_0 :J1_1_6_0 :J1_1_2_0 :J1_1_3_0 :J1_1_7_0 :J1_1_5_0 :J1_1_c0_0 :J1_1_c1_0 :J1_1_c2_0" shape="74.80,100.20 85.20,100.20 85.76,97.42 86.45,96.45 87.42,95.76 88.67,95.34 90.20,95.20 90.20,84.80 87.42,84.24 86.45,83.55 85.76,82.58 85.34,81.33 85.20,79.80 74.80,79.80" radius="5.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="J1_2" type="priority_stop" x="80.00" y="160.00" incLanes="J1_3_J1_2_0 J1_3_J1_2_1 J1_1_J1_2_0 J1_1_J1_2_1 J0_2_J1_2_0 J0_2_J1_2_1 :J1_2_w1_0 :J1_2_w2_0 :J1_2_w0_0" intLanes=":J1_2_6_0 :J1_2_1_0 :J1_2_2_0 :J1_2_7_0 :J1_2_4_0 :J1_2_5_0 :J1_2_c0_0 :J1_2_c1_0 :J1_2_c2_0" shape="74.80,170.20 85.20,170.20 85.20,149.80 74.80,149.80 74.24,152.58 73.55,153.55 72.58,154.24 71.33,154.66 69.80,154.80 69.80,165.20 72.58,165.76 73.55,166.45 74.24,167.42 74.66,168.67" radius="5.00">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J1_3" type="priority_stop" x="80.00" y="250.00" incLanes="J2_3_J1_3_0 J2_3_J1_3_1 J1_2_J1_3_0 J1_2_J1_3_1 J0_3_J1_3_0 J0_3_J1_3_1 :J1_3_w1_0 :J1_3_w2_0 :J1_3_w0_0" intLanes=":J1_3_0_0 :J1_3_6_0 :J1_3_2_0 :J1_3_3_0 :J1_3_7_0 :J1_3_5_0 :J1_3_c0_0 :J1_3_c1_0 :J1_3_c2_0" shape="90.20,255.20 90.20,244.80 87.42,244.24 86.45,243.55 85.76,242.58 85.34,241.33 85.20,239.80 74.80,239.80 74.24,242.58 73.55,243.55 72.58,244.24 71.33,244.66 69.80,244.80 69.80,255.20" radius="5.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="J2_0" type="priority_stop" x="170.00" y="0.00" incLanes="J2_1_J2_0_0 J2_1_J2_0_1 J3_0_J2_0_0 J3_0_J2_0_1 J1_0_J2_0_0 J1_0_J2_0_1 :J2_0_w1_0 :J2_0_w2_0 :J2_0_w0_0" intLanes=":J2_0_0_0 :J2_0_1_0 :J2_0_6_0 :J2_0_3_0 :J2_0_4_0 :J2_0_7_0 :J2_0_c0_0 :J2_0_c1_0 :J2_0_c2_0" shape="164.80,10.20 175.20,10.20 175.76,7.42 176.45,6.45 177.42,5.76 178.67,5.34 180.20,5.20 180.20,-5.20 159.80,-5.20 159.80,5.20 162.58,5.76 163.55,6.45 164.24,7.42 164.66,8.67" radius="5.00">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J2_1" type="allway_stop" x="170.00" y="90.00" incLanes="J2_2_J2_1_0 J2_2_J2_1_1 J3_1_J2_1_0 J3_1_J2_1_1 J2_0_J2_1_0 J2_0_J2_1_1 J1_1_J2_1_0 J1_1_J2_1_1 :J2_1_w1_0 :J2_1_w2_0 :J2_1_w3_0 :J2_1_w0_0" intLanes=":J2_1_0_0 :J2_1_1_0 :J2_1_2_0 :J2_1_3_0 :J2_1_4_0 :J2_1_5_0 :J2_1_6_0 :J2_1_7_0 :J2_1_8_0 :J2_1_9_0 :J2_1_10_0 :J2_1_11_0 :J2_1_c0_0 :J2_1_c1_0 :J2_1_c2_0 :J2_1_c3_0" shape="164.80,100.20 175.20,100.20 175.76,97.42 176.45,96.45 177.42,95.76 178.67,95.34 180.20,95.20 180.20,84.80 177.42,84.24 176.45,83.55 175.76,82.58 175.34,81.33 175.20,79.80 164.80,79.80 164.24,82.58 163.55,83.55 162.58,84.24 161.33,84.66 159.80,84.80 159.80,95.20 162.58,95.76 163.55,96.45 164.24,97.42 164.66,98.67" radius="5.00">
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
    <junction id="J2_2" type="traffic_light" x="170.00" y="160.00" incLanes="J2_3_J2_2_0 J2_3_J2_2_1 J3_2_J2_2_0 J3_2_J2_2_1 J2_1_J2_2_0 J2_1_J2_2_1 :J2_2_w1_0 :J2_2_w2_0 :J2_2_w0_0" intLanes=":J2_2_0_0 :J2_2_6_0 :J2_2_7_0 :J2_2_8_0 :J2_2_9_0 :J2_2_5_0 :J2_2_c0_0 :J2_2_c1_0 :J2_2_c2_0" shape="164.80,170.20 175.20,170.20 175.76,167.42 176.45,166.45 177.42,165.76 178.67,165.34 180.20,165.20 180.20,154.80 177.42,154.24 176.45,153.55 175.76,152.58 175.34,151.33 175.20,149.80 164.80,149.80" radius="5.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J2_3" type="priority_stop" x="170.00" y="250.00" incLanes="J3_3_J2_3_0 J3_3_J2_3_1 J2_2_J2_3_0 J2_2_J2_3_1 J1_3_J2_3_0 J1_3_J2_3_1 :J2_3_w1_0 :J2_3_w2_0 :J2_3_w0_0" intLanes=":J2_3_0_0 :J2_3_6_0 :J2_3_2_0 :J2_3_3_0 :J2_3_7_0 :J2_3_5_0 :J2_3_c0_0 :J2_3_c1_0 :J2_3_c2_0" shape="180.20,255.20 180.20,244.80 177.42,244.24 176.45,243.55 175.76,242.58 175.34,241.33 175.20,239.80 164.80,239.80 164.24,242.58 163.55,243.55 162.58,244.24 161.33,244.66 159.80,244.80 159.80,255.20" radius="5.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="J3_0" type="priority" x="250.00" y="0.00" incLanes="J3_1_J3_0_0 J3_1_J3_0_1 J2_0_J3_0_0 J2_0_J3_0_1 :J3_0_w1_0" intLanes=":J3_0_0_0 :J3_0_1_0 :J3_0_c0_0" shape="244.80,5.20 255.20,5.20 254.91,2.02 254.04,-0.58 252.60,-2.60 250.58,-4.04 247.98,-4.91 244.80,-5.20" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="J3_1" type="priority_stop" x="250.00" y="90.00" incLanes="J3_2_J3_1_0 J3_2_J3_1_1 J3_0_J3_1_0 J3_0_J3_1_1 J2_1_J3_1_0 J2_1_J3_1_1 :J3_1_w1_0 :J3_1_w2_0 :J3_1_w0_0" intLanes=":J3_1_6_0 :J3_1_1_0 :J3_1_2_0 :J3_1_7_0 :J3_1_4_0 :J3_1_5_0 :J3_1_c0_0 :J3_1_c1_0 :J3_1_c2_0" shape="244.80,100.20 255.20,100.20 255.20,79.80 244.80,79.80 244.24,82.58 243.55,83.55 242.58,84.24 241.33,84.66 239.80,84.80 239.80,95.20 242.58,95.76 243.55,96.45 244.24,97.42 244.66,98.67" radius="5.00">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J3_2" type="priority_stop" x="250.00" y="160.00" incLanes="J3_3_J3_2_0 J3_3_J3_2_1 J3_1_J3_2_0 J3_1_J3_2_1 J2_2_J3_2_0 J2_2_J3_2_1 :J3_2_w1_0 :J3_2_w2_0 :J3_2_w0_0" intLanes=":J3_2_6_0 :J3_2_1_0 :J3_2_2_0 :J3_2_7_0 :J3_2_4_0 :J3_2_5_0 :J3_2_c0_0 :J3_2_c1_0 :J3_2_c2_0" shape="244.80,170.20 255.20,170.20 255.20,149.80 244.80,149.80 244.24,152.58 243.55,153.55 242.58,154.24 241.33,154.66 239.80,154.80 239.80,165.20 242.58,165.76 243.55,166.45 244.24,167.42 244.66,168.67" radius="5.00">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J3_3" type="priority" x="250.00" y="250.00" incLanes="J3_2_J3_3_0 J3_2_J3_3_1 J2_3_J3_3_0 J2_3_J3_3_1 :J3_3_w1_0" intLanes=":J3_3_0_0 :J3_3_1_0 :J3_3_c0_0" shape="255.20,244.80 244.80,244.80 244.80,255.20 247.98,254.91 250.58,254.04 252.60,252.60 254.04,250.58 254.91,247.98" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":J0_2_6_0" type="internal" x="-0.89" y="165.24" incLanes=":J0_2_1_0 J0_1_J0_2_1" intLanes=":J0_2_3_0 :J0_2_4_0 :J0_2_5_0 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_7_0" type="internal" x="6.20" y="157.72" incLanes=":J0_2_4_0" intLanes=":J0_2_1_0 :J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J1_0_6_0" type="internal" x="73.80" y="2.28" incLanes=":J1_0_0_0" intLanes=":J1_0_3_0 :J1_0_c0_0 :J1_0_c2_0"/>
    <junction id=":J1_0_7_0" type="internal" x="86.20" y="-1.03" incLanes=":J1_0_1_0" intLanes=":J1_0_3_0 :J1_0_4_0 :J1_0_5_0 :J1_0_c0_0 :J1_0_c1_0"/>
    <junction id=":J1_0_8_0" type="internal" x="82.28" y="6.20" incLanes=":J1_0_2_0" intLanes=":J1_0_5_0 :J1_0_c0_0 :J1_0_c1_0"/>
    <junction id=":J1_0_9_0" type="internal" x="74.76" y="-0.89" incLanes=":J1_0_5_0 J2_0_J1_0_1" intLanes=":J1_0_1_0 :J1_0_2_0 :J1_0_3_0 :J1_0_c0_0 :J1_0_c2_0"/>
    <junction id=":J1_1_6_0" type="internal" x="79.11" y="95.24" incLanes=":J1_1_1_0 J1_0_J1_1_1" intLanes=":J1_1_3_0 :J1_1_4_0 :J1_1_5_0 :J1_1_c0_0 :J1_1_c1_0"/>
    <junction id=":J1_1_7_0" type="internal" x="86.20" y="87.72" incLanes=":J1_1_4_0" intLanes=":J1_1_1_0 :J1_1_c1_0 :J1_1_c2_0"/>
    <junction id=":J1_2_6_0" type="internal" x="73.80" y="162.28" incLanes=":J1_2_0_0" intLanes=":J1_2_3_0 :J1_2_c0_0 :J1_2_c2_0"/>
    <junction id=":J1_2_7_0" type="internal" x="80.89" y="154.76" incLanes=":J1_2_3_0 J1_3_J1_2_1" intLanes=":J1_2_0_0 :J1_2_1_0 :J1_2_5_0 :J1_2_c1_0 :J1_2_c2_0"/>
    <junction id=":J1_3_6_0" type="internal" x="85.24" y="250.89" incLanes=":J1_3_1_0 J0_3_J1_3_1" intLanes=":J1_3_3_0 :J1_3_4_0 :J1_3_5_0 :J1_3_c0_0 :J1_3_c1_0"/>
    <junction id=":J1_3_7_0" type="internal" x="77.72" y="243.80" incLanes=":J1_3_4_0" intLanes=":J1_3_1_0 :J1_3_c1_0 :J1_3_c2_0"/>
    <junction id=":J2_0_6_0" type="internal" x="172.28" y="6.20" incLanes=":J2_0_2_0" intLanes=":J2_0_5_0 :J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_7_0" type="internal" x="164.76" y="-0.89" incLanes=":J2_0_5_0 J3_0_J2_0_1" intLanes=":J2_0_1_0 :J2_0_2_0 :J2_0_3_0 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_2_6_0" type="internal" x="169.11" y="165.24" incLanes=":J2_2_1_0 J2_1_J2_2_1" intLanes=":J2_2_3_0 :J2_2_4_0 :J2_2_5_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_7_0" type="internal" x="172.28" y="166.20" incLanes=":J2_2_2_0" intLanes=":J2_2_5_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_8_0" type="internal" x="168.97" y="153.80" incLanes=":J2_2_3_0" intLanes=":J2_2_0_0 :J2_2_1_0 :J2_2_5_0 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_2_9_0" type="internal" x="176.20" y="157.72" incLanes=":J2_2_4_0" intLanes=":J2_2_1_0 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_3_6_0" type="internal" x="175.24" y="250.89" incLanes=":J2_3_1_0 J1_3_J2_3_1" intLanes=":J2_3_3_0 :J2_3_4_0 :J2_3_5_0 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_7_0" type="internal" x="167.72" y="243.80" incLanes=":J2_3_4_0" intLanes=":J2_3_1_0 :J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J3_1_6_0" type="internal" x="243.80" y="92.28" incLanes=":J3_1_0_0" intLanes=":J3_1_3_0 :J3_1_c0_0 :J3_1_c2_0"/>
    <junction id=":J3_1_7_0" type="internal" x="250.89" y="84.76" incLanes=":J3_1_3_0 J3_2_J3_1_1" intLanes=":J3_1_0_0 :J3_1_1_0 :J3_1_5_0 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_2_6_0" type="internal" x="243.80" y="162.28" incLanes=":J3_2_0_0" intLanes=":J3_2_3_0 :J3_2_c0_0 :J3_2_c2_0"/>
    <junction id=":J3_2_7_0" type="internal" x="250.89" y="154.76" incLanes=":J3_2_3_0 J3_3_J3_2_1" intLanes=":J3_2_0_0 :J3_2_1_0 :J3_2_5_0 :J3_2_c1_0 :J3_2_c2_0"/>

    <connection from="J0_0_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_1_0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_4_0" tl="J1_0" linkIndex="4" dir="s" state="o"/>
    <connection from="J0_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_5_0" tl="J1_0" linkIndex="5" dir="l" state="o"/>
    <connection from="J0_1_J0_0" to="J0_0_J1_0" fromLane="1" toLane="1" via=":J0_0_0_0" dir="l" state="M"/>
    <connection from="J0_1_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_4_0" dir="r" state="m"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_5_0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_1_J0_0" fromLane="1" toLane="1" via=":J0_1_0_0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_3" fromLane="1" toLane="1" via=":J0_3_1_0" dir="r" state="m"/>
    <connection from="J0_2_J1_2" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_4_0" dir="r" state="s"/>
    <connection from="J0_2_J1_2" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_5_0" dir="l" state="s"/>
    <connection from="J0_3_J0_2" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_0_0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_1_0" dir="l" state="m"/>
    <connection from="J0_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_4_0" dir="r" state="m"/>
    <connection from="J0_3_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_5_0" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to="J0_0_J0_1" fromLane="1" toLane="1" via=":J0_0_1_0" dir="r" state="m"/>
    <connection from="J1_0_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_4_0" dir="r" state="m"/>
    <connection from="J1_0_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_5_0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J2_0_J3_0" fromLane="1" toLane="1" via=":J2_0_4_0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J2_0_J2_1" fromLane="1" toLane="1" via=":J2_0_5_0" dir="l" state="m"/>
    <connection from="J1_1_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_0_0" tl="J1_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J1_1_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_1_0" tl="J1_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J1_1_J1_2" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_2_0" dir="s" state="M"/>
    <connection from="J1_1_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_3_0" dir="l" state="m"/>
    <connection from="J1_1_J2_1" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_9_0" dir="r" state="w"/>
    <connection from="J1_1_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_10_0" dir="s" state="w"/>
    <connection from="J1_1_J2_1" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_11_0" dir="l" state="w"/>
    <connection from="J1_2_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_2_0" dir="r" state="s"/>
    <connection from="J1_2_J0_2" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_3_0" dir="l" state="s"/>
    <connection from="J1_2_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_0_0" dir="s" state="M"/>
    <connection from="J1_2_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_1_0" dir="l" state="m"/>
    <connection from="J1_2_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_2_0" dir="r" state="s"/>
    <connection from="J1_2_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_3_0" dir="l" state="s"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_2" fromLane="1" toLane="1" via=":J0_3_0_0" dir="l" state="M"/>
    <connection from="J1_3_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_0_0" dir="r" state="m"/>
    <connection from="J1_3_J1_2" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_1_0" dir="s" state="M"/>
    <connection from="J1_3_J2_3" to="J2_3_J2_2" fromLane="1" toLane="1" via=":J2_3_4_0" dir="r" state="m"/>
    <connection from="J1_3_J2_3" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_5_0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_2_0" tl="J1_0" linkIndex="2" dir="r" state="o"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_3_0" tl="J1_0" linkIndex="3" dir="s" state="o"/>
    <connection from="J2_0_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_6_0" dir="r" state="w"/>
    <connection from="J2_0_J2_1" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_7_0" dir="s" state="w"/>
    <connection from="J2_0_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_8_0" dir="l" state="w"/>
    <connection from="J2_0_J3_0" to="J3_0_J3_1" fromLane="1" toLane="1" via=":J3_0_1_0" dir="l" state="m"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_2_0" dir="r" state="s"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_3_0" dir="l" state="s"/>
    <connection from="J2_1_J2_0" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_0_0" dir="r" state="s"/>
    <connection from="J2_1_J2_0" to="J2_0_J3_0" fromLane="1" toLane="1" via=":J2_0_1_0" dir="l" state="s"/>
    <connection from="J2_1_J2_2" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_4_0" tl="J2_2" linkIndex="4" dir="r" state="o"/>
    <connection from="J2_1_J2_2" to="J2_2_J2_3" fromLane="1" toLane="1" via=":J2_2_5_0" tl="J2_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_4_0" dir="r" state="s"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_5_0" dir="l" state="s"/>
    <connection from="J2_2_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_0_0" dir="r" state="w"/>
    <connection from="J2_2_J2_1" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_1_0" dir="s" state="w"/>
    <connection from="J2_2_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_2_0" dir="l" state="w"/>
    <connection from="J2_2_J2_3" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_2_0" dir="r" state="s"/>
    <connection from="J2_2_J2_3" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_3_0" dir="l" state="s"/>
    <connection from="J2_2_J3_2" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_4_0" dir="r" state="s"/>
    <connection from="J2_2_J3_2" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_5_0" dir="l" state="s"/>
    <connection from="J2_3_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_0_0" dir="s" state="M"/>
    <connection from="J2_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_1_0" dir="l" state="m"/>
    <connection from="J2_3_J2_2" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_0_0" tl="J2_2" linkIndex="0" dir="s" state="o"/>
    <connection from="J2_3_J2_2" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_1_0" tl="J2_2" linkIndex="1" dir="l" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_1_0" dir="r" state="m"/>
    <connection from="J3_0_J2_0" to="J2_0_J2_1" fromLane="1" toLane="1" via=":J2_0_2_0" dir="r" state="m"/>
    <connection from="J3_0_J2_0" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_3_0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_2_0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_3_0" dir="l" state="m"/>
    <connection from="J3_1_J2_1" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_3_0" dir="r" state="w"/>
    <connection from="J3_1_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_4_0" dir="s" state="w"/>
    <connection from="J3_1_J2_1" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_5_0" dir="l" state="w"/>
    <connection from="J3_1_J3_0" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_0_0" dir="r" state="M"/>
    <connection from="J3_1_J3_2" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_2_0" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_3_0" dir="l" state="m"/>
    <connection from="J3_2_J2_2" to="J2_2_J2_3" fromLane="1" toLane="1" via=":J2_2_2_0" tl="J2_2" linkIndex="2" dir="r" state="o"/>
    <connection from="J3_2_J2_2" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_3_0" tl="J2_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J3_2_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_0_0" dir="r" state="m"/>
    <connection from="J3_2_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_1_0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_0_0" dir="l" state="M"/>
    <connection from="J3_3_J2_3" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_0_0" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to="J2_3_J2_2" fromLane="1" toLane="1" via=":J2_3_1_0" dir="l" state="m"/>
    <connection from="J3_3_J3_2" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_0_0" dir="r" state="m"/>
    <connection from="J3_3_J3_2" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_1_0" dir="s" state="M"/>

    <connection from=":J0_0_0" to="J0_0_J1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_0_1" to="J0_0_J0_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_1_0" to="J0_1_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_1" to="J0_1_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_0" to="J0_2_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_1" to="J0_2_J1_2" fromLane="0" toLane="1" via=":J0_2_6_0" dir="l" state="m"/>
    <connection from=":J0_2_6" to="J0_2_J1_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_2_2" to="J0_2_J0_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_2_3" to="J0_2_J0_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_2_4" to="J0_2_J1_2" fromLane="0" toLane="1" via=":J0_2_7_0" dir="r" state="m"/>
    <connection from=":J0_2_7" to="J0_2_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_2_5" to="J0_2_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_0" to="J0_3_J0_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_3_1" to="J0_3_J1_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_0_0" to="J1_0_J0_0" fromLane="0" toLane="1" via=":J1_0_6_0" dir="r" state="m"/>
    <connection from=":J1_0_6" to="J1_0_J0_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_0_1" to="J1_0_J2_0" fromLane="0" toLane="1" via=":J1_0_7_0" dir="l" state="m"/>
    <connection from=":J1_0_7" to="J1_0_J2_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_0_2" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_8_0" dir="r" state="m"/>
    <connection from=":J1_0_8" to="J1_0_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_0_3" to="J1_0_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_4" to="J1_0_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_5" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_9_0" dir="l" state="m"/>
    <connection from=":J1_0_9" to="J1_0_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_0" to="J1_1_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_1" to="J1_1_J2_1" fromLane="0" toLane="1" via=":J1_1_6_0" dir="l" state="m"/>
    <connection from=":J1_1_6" to="J1_1_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_2" to="J1_1_J1_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_1_3" to="J1_1_J1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_1_4" to="J1_1_J2_1" fromLane="0" toLane="1" via=":J1_1_7_0" dir="r" state="m"/>
    <connection from=":J1_1_7" to="J1_1_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_5" to="J1_1_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_0" to="J1_2_J0_2" fromLane="0" toLane="1" via=":J1_2_6_0" dir="r" state="m"/>
    <connection from=":J1_2_6" to="J1_2_J0_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_1" to="J1_2_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_2" to="J1_2_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_3" to="J1_2_J0_2" fromLane="0" toLane="1" via=":J1_2_7_0" dir="l" state="m"/>
    <connection from=":J1_2_7" to="J1_2_J0_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_4" to="J1_2_J1_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_2_5" to="J1_2_J1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3_0" to="J1_3_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_1" to="J1_3_J1_2" fromLane="0" toLane="1" via=":J1_3_6_0" dir="l" state="m"/>
    <connection from=":J1_3_6" to="J1_3_J1_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_3_2" to="J1_3_J2_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_3_3" to="J1_3_J0_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3_4" to="J1_3_J1_2" fromLane="0" toLane="1" via=":J1_3_7_0" dir="r" state="m"/>
    <connection from=":J1_3_7" to="J1_3_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_3_5" to="J1_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_0" to="J2_0_J1_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_0_1" to="J2_0_J3_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_0_2" to="J2_0_J2_1" fromLane="0" toLane="1" via=":J2_0_6_0" dir="r" state="m"/>
    <connection from=":J2_0_6" to="J2_0_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_0_3" to="J2_0_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_4" to="J2_0_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_5" to="J2_0_J2_1" fromLane="0" toLane="1" via=":J2_0_7_0" dir="l" state="m"/>
    <connection from=":J2_0_7" to="J2_0_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_1_0" to="J2_1_J1_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_1_1" to="J2_1_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_2" to="J2_1_J3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_1_3" to="J2_1_J2_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_1_4" to="J2_1_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_5" to="J2_1_J2_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_1_6" to="J2_1_J3_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_1_7" to="J2_1_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_8" to="J2_1_J1_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_1_9" to="J2_1_J2_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_1_10" to="J2_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_11" to="J2_1_J2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_2_0" to="J2_2_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_1" to="J2_2_J3_2" fromLane="0" toLane="1" via=":J2_2_6_0" dir="l" state="m"/>
    <connection from=":J2_2_6" to="J2_2_J3_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_2_2" to="J2_2_J2_3" fromLane="0" toLane="1" via=":J2_2_7_0" dir="r" state="m"/>
    <connection from=":J2_2_7" to="J2_2_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_3" to="J2_2_J2_1" fromLane="0" toLane="1" via=":J2_2_8_0" dir="l" state="m"/>
    <connection from=":J2_2_8" to="J2_2_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_2_4" to="J2_2_J3_2" fromLane="0" toLane="1" via=":J2_2_9_0" dir="r" state="m"/>
    <connection from=":J2_2_9" to="J2_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_5" to="J2_2_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_0" to="J2_3_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_1" to="J2_3_J2_2" fromLane="0" toLane="1" via=":J2_3_6_0" dir="l" state="m"/>
    <connection from=":J2_3_6" to="J2_3_J2_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_3_2" to="J2_3_J3_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J2_3_3" to="J2_3_J1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_3_4" to="J2_3_J2_2" fromLane="0" toLane="1" via=":J2_3_7_0" dir="r" state="m"/>
    <connection from=":J2_3_7" to="J2_3_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_5" to="J2_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_0" to="J3_0_J2_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_0_1" to="J3_0_J3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_1_0" to="J3_1_J2_1" fromLane="0" toLane="1" via=":J3_1_6_0" dir="r" state="m"/>
    <connection from=":J3_1_6" to="J3_1_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_2" to="J3_1_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_3" to="J3_1_J2_1" fromLane="0" toLane="1" via=":J3_1_7_0" dir="l" state="m"/>
    <connection from=":J3_1_7" to="J3_1_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_4" to="J3_1_J3_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_1_5" to="J3_1_J3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_2_0" to="J3_2_J2_2" fromLane="0" toLane="1" via=":J3_2_6_0" dir="r" state="m"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_2" to="J3_2_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_3" to="J3_2_J2_2" fromLane="0" toLane="1" via=":J3_2_7_0" dir="l" state="m"/>
    <connection from=":J3_2_7" to="J3_2_J2_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_2_4" to="J3_2_J3_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_2_5" to="J3_2_J3_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3_0" to="J3_3_J2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3_1" to="J3_3_J3_2" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":J0_0_c0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w0" to="J0_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w1" to=":J0_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_0_w1" to="J0_0_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to=":J0_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c0" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w0" to="J0_1_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w1" to=":J0_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_1_w1" to="J0_1_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J0_1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c0" to=":J0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c1" to=":J0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c2" to=":J0_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w0" to=":J0_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_2_w0" to="J0_2_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to=":J0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w1" to=":J0_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_2_w1" to="J0_2_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to=":J0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w2" to=":J0_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_2_w2" to="J0_2_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_2" to=":J0_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_c0" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w0" to="J0_3_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J0_3" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w1" to=":J0_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w1" to="J0_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to=":J0_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c1" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_c2" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w0" to=":J1_0_c2" fromLane="0" toLane="0" tl="J1_0" linkIndex="8" dir="s" state="M"/>
    <connection from=":J1_0_w0" to="J1_0_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w1" to=":J1_0_c0" fromLane="0" toLane="0" tl="J1_0" linkIndex="6" dir="s" state="M"/>
    <connection from=":J1_0_w1" to="J1_0_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w2" to=":J1_0_c1" fromLane="0" toLane="0" tl="J1_0" linkIndex="7" dir="s" state="M"/>
    <connection from=":J1_0_w2" to="J1_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c0" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c1" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c2" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w0" to=":J1_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w0" to="J1_1_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J1_1" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w1" to=":J1_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w1" to="J1_1_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w2" to=":J1_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_1_w2" to="J1_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J1_1" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c0" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c1" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w0" to=":J1_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_2_w0" to="J1_2_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J1_2" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w1" to=":J1_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_2_w1" to="J1_2_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_2" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w2" to=":J1_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_2_w2" to="J1_2_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c0" to=":J1_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c1" to=":J1_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c2" to=":J1_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w0" to=":J1_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w0" to="J1_3_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J1_3" to=":J1_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w1" to=":J1_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w1" to="J1_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J1_3" to=":J1_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w2" to=":J1_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w2" to="J1_3_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J1_3" to=":J1_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c0" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c1" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_c2" to=":J2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w0" to=":J2_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_0_w0" to="J2_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w1" to=":J2_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_0_w1" to="J2_0_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J2_0" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w2" to=":J2_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_0_w2" to="J2_0_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to=":J2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c0" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c2" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c3" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w0" to=":J2_1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_1_w0" to="J2_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w1" to=":J2_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_1_w1" to="J2_1_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w2" to=":J2_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_1_w2" to="J2_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w3" to=":J2_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_1_w3" to="J2_1_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c0" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c1" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c2" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w0" to=":J2_2_c2" fromLane="0" toLane="0" tl="J2_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_2_w0" to="J2_2_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w1" to=":J2_2_c0" fromLane="0" toLane="0" tl="J2_2" linkIndex="6" dir="s" state="M"/>
    <connection from=":J2_2_w1" to="J2_2_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w2" to=":J2_2_c1" fromLane="0" toLane="0" tl="J2_2" linkIndex="7" dir="s" state="M"/>
    <connection from=":J2_2_w2" to="J2_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c0" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c1" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c2" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w0" to=":J2_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_3_w0" to="J2_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w1" to=":J2_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_3_w1" to="J2_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w2" to=":J2_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_3_w2" to="J2_3_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J2_3" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w0" to="J3_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w1" to=":J3_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w1" to="J3_0_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c0" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c2" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w0" to=":J3_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w0" to="J3_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w1" to=":J3_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w1" to="J3_1_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w2" to=":J3_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_1_w2" to="J3_1_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c0" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c1" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w0" to=":J3_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_2_w0" to="J3_2_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w1" to=":J3_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_2_w1" to="J3_2_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w2" to=":J3_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_2_w2" to="J3_2_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c0" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w0" to="J3_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w1" to=":J3_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w1" to="J3_3_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J3_3" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
