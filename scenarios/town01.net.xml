<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:41:20.611420+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town01.nod.xml"/>
        <edge-files value="town01.edg.xml"/>
        <connection-files value="town01.con.xml"/>
        <type-files value="town01.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town01.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,320.00" origBoundary="0.00,0.00,400.00,320.00" projParameter="!"/>

    <type id="street" priority="2" numLanes="1" speed="11.11" width="3.20"/>

    <edge id=":J0_0_0" function="internal">
        <lane id=":J0_0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":J0_0_1" function="internal">
        <lane id=":J0_0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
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
        <lane id=":J0_1_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="-1.60,120.20 -1.60,99.80"/>
    </edge>
    <edge id=":J0_1_1" function="internal">
        <lane id=":J0_1_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="-1.60,120.20 -0.89,115.24"/>
    </edge>
    <edge id=":J0_1_6" function="internal">
        <lane id=":J0_1_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="-0.89,115.24 -0.86,115.04 1.35,111.35 5.04,109.14 10.20,108.40"/>
    </edge>
    <edge id=":J0_1_2" function="internal">
        <lane id=":J0_1_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="10.20,111.60 6.44,112.14 3.75,113.75 2.28,116.20"/>
    </edge>
    <edge id=":J0_1_3" function="internal">
        <lane id=":J0_1_3_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="10.20,111.60 5.04,110.86 1.35,108.65 -0.86,104.96 -1.03,103.80"/>
    </edge>
    <edge id=":J0_1_7" function="internal">
        <lane id=":J0_1_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="2.28,116.20 2.14,116.44 1.60,120.20"/>
    </edge>
    <edge id=":J0_1_8" function="internal">
        <lane id=":J0_1_8_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="-1.03,103.80 -1.60,99.80"/>
    </edge>
    <edge id=":J0_1_4" function="internal">
        <lane id=":J0_1_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="1.60,99.80 2.14,103.56 3.75,106.25 6.20,107.72"/>
    </edge>
    <edge id=":J0_1_5" function="internal">
        <lane id=":J0_1_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="1.60,99.80 1.60,120.20"/>
    </edge>
    <edge id=":J0_1_9" function="internal">
        <lane id=":J0_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="6.20,107.72 6.44,107.86 10.20,108.40"/>
    </edge>
    <edge id=":J0_1_c0" function="crossing" crossingEdges="J0_1_J0_2 J0_2_J0_1">
        <lane id=":J0_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,118.20 -3.20,118.20" outlineShape="3.20,120.20 -3.20,120.20 -3.20,116.20 4.06,116.20 3.98,116.31 3.39,118.06"/>
    </edge>
    <edge id=":J0_1_c1" function="crossing" crossingEdges="J0_1_J1_1 J1_1_J0_1">
        <lane id=":J0_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="8.20,106.80 8.20,113.20" outlineShape="10.20,106.70 10.20,113.30 8.06,113.39 6.31,113.98 6.20,114.06 6.20,105.94 6.31,106.02 8.06,106.61"/>
    </edge>
    <edge id=":J0_1_c2" function="crossing" crossingEdges="J0_1_J0_0 J0_0_J0_1">
        <lane id=":J0_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,101.80 3.20,101.80" outlineShape="-3.20,99.80 3.30,99.80 3.20,99.80 3.39,101.94 3.98,103.69 4.06,103.80 -3.20,103.80"/>
    </edge>
    <edge id=":J0_1_w0" function="walkingarea">
        <lane id=":J0_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="-3.20,103.80 -3.20,99.80 -5.20,99.80 -5.20,120.20 -3.20,120.20 -3.20,116.20"/>
    </edge>
    <edge id=":J0_1_w1" function="walkingarea">
        <lane id=":J0_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="3.20,120.20 5.20,120.20 10.20,115.20 10.20,113.20 8.06,113.39 6.31,113.98 4.95,114.95 3.98,116.31 3.39,118.06"/>
    </edge>
    <edge id=":J0_1_w2" function="walkingarea">
        <lane id=":J0_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="10.20,106.80 10.20,104.80 5.20,99.80 3.20,99.80 3.39,101.94 3.98,103.69 4.95,105.05 6.31,106.02 8.06,106.61"/>
    </edge>
    <edge id=":J0_2_0" function="internal">
        <lane id=":J0_2_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="-1.60,210.20 -1.60,189.80"/>
    </edge>
    <edge id=":J0_2_1" function="internal">
        <lane id=":J0_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="-1.60,210.20 -0.89,205.24"/>
    </edge>
    <edge id=":J0_2_6" function="internal">
        <lane id=":J0_2_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="-0.89,205.24 -0.86,205.04 1.35,201.35 5.04,199.14 10.20,198.40"/>
    </edge>
    <edge id=":J0_2_2" function="internal">
        <lane id=":J0_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="10.20,201.60 6.44,202.14 3.75,203.75 2.14,206.44 1.60,210.20"/>
    </edge>
    <edge id=":J0_2_3" function="internal">
        <lane id=":J0_2_3_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="10.20,201.60 5.04,200.86 1.35,198.65 -0.86,194.96 -1.60,189.80"/>
    </edge>
    <edge id=":J0_2_4" function="internal">
        <lane id=":J0_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="1.60,189.80 2.14,193.56 3.75,196.25 6.20,197.72"/>
    </edge>
    <edge id=":J0_2_5" function="internal">
        <lane id=":J0_2_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="1.60,189.80 1.60,210.20"/>
    </edge>
    <edge id=":J0_2_7" function="internal">
        <lane id=":J0_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="6.20,197.72 6.44,197.86 10.20,198.40"/>
    </edge>
    <edge id=":J0_2_c0" function="crossing" crossingEdges="J0_2_J0_3 J0_3_J0_2">
        <lane id=":J0_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,208.20 -3.20,208.20" outlineShape="3.20,210.20 -3.20,210.20 -3.20,206.20 4.06,206.20 3.98,206.31 3.39,208.06"/>
    </edge>
    <edge id=":J0_2_c1" function="crossing" crossingEdges="J0_2_J1_2 J1_2_J0_2">
        <lane id=":J0_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="8.20,196.80 8.20,203.20" outlineShape="10.20,196.70 10.20,203.30 8.06,203.39 6.31,203.98 6.20,204.06 6.20,195.94 6.31,196.02 8.06,196.61"/>
    </edge>
    <edge id=":J0_2_c2" function="crossing" crossingEdges="J0_2_J0_1 J0_1_J0_2">
        <lane id=":J0_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,191.80 3.20,191.80" outlineShape="-3.20,189.80 3.20,189.80 3.39,191.94 3.98,193.69 4.06,193.80 -3.20,193.80"/>
    </edge>
    <edge id=":J0_2_w0" function="walkingarea">
        <lane id=":J0_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="-3.20,193.80 -3.20,189.80 -5.20,189.80 -5.20,210.20 -3.20,210.20 -3.20,206.20"/>
    </edge>
    <edge id=":J0_2_w1" function="walkingarea">
        <lane id=":J0_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="3.20,210.20 5.20,210.20 10.20,205.20 10.20,203.20 8.06,203.39 6.31,203.98 4.95,204.95 3.98,206.31 3.39,208.06"/>
    </edge>
    <edge id=":J0_2_w2" function="walkingarea">
        <lane id=":J0_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="10.20,196.80 10.20,194.80 5.20,189.80 3.20,189.80 3.39,191.94 3.98,193.69 4.95,195.05 6.31,196.02 8.06,196.61"/>
    </edge>
    <edge id=":J0_3_0" function="internal">
        <lane id=":J0_3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,321.60 2.22,321.18 0.10,319.90 -1.18,317.78 -1.60,314.80"/>
    </edge>
    <edge id=":J0_3_1" function="internal">
        <lane id=":J0_3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,314.80 1.82,316.38 2.50,317.50 3.62,318.17 5.20,318.40"/>
    </edge>
    <edge id=":J0_3_c0" function="crossing" crossingEdges="J0_3_J1_3 J1_3_J0_3">
        <lane id=":J0_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,316.80 3.20,323.20" outlineShape="5.20,316.80 5.20,323.20 1.20,324.64 2.02,324.91 5.20,325.20 5.20,323.20 1.20,323.20 1.20,316.80 3.20,314.80 3.26,315.41 3.42,315.91 3.70,316.30 4.09,316.58 4.59,316.74"/>
    </edge>
    <edge id=":J0_3_w0" function="walkingarea">
        <lane id=":J0_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,314.80 -5.20,314.80 -4.91,317.98 -4.04,320.58 -2.60,322.60 -0.58,324.04 2.02,324.91 5.20,325.20 5.20,323.20 2.63,322.97 0.53,322.27 -1.10,321.10 -2.27,319.47 -2.97,317.37"/>
    </edge>
    <edge id=":J0_3_w1" function="walkingarea">
        <lane id=":J0_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,316.80 5.20,314.80 3.20,314.80 3.26,315.41 3.42,315.91 3.70,316.30 4.09,316.58 4.59,316.74"/>
    </edge>
    <edge id=":J1_0_0" function="internal">
        <lane id=":J1_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="98.40,10.20 97.86,6.44 96.25,3.75 93.56,2.14 89.80,1.60"/>
    </edge>
    <edge id=":J1_0_1" function="internal">
        <lane id=":J1_0_1_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="98.40,10.20 99.14,5.04 101.35,1.35 105.04,-0.86 110.20,-1.60"/>
    </edge>
    <edge id=":J1_0_2" function="internal">
        <lane id=":J1_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="110.20,1.60 106.44,2.14 103.75,3.75 102.28,6.20"/>
    </edge>
    <edge id=":J1_0_3" function="internal">
        <lane id=":J1_0_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="110.20,1.60 89.80,1.60"/>
    </edge>
    <edge id=":J1_0_6" function="internal">
        <lane id=":J1_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="102.28,6.20 102.14,6.44 101.60,10.20"/>
    </edge>
    <edge id=":J1_0_4" function="internal">
        <lane id=":J1_0_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="89.80,-1.60 110.20,-1.60"/>
    </edge>
    <edge id=":J1_0_5" function="internal">
        <lane id=":J1_0_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="89.80,-1.60 94.76,-0.89"/>
    </edge>
    <edge id=":J1_0_7" function="internal">
        <lane id=":J1_0_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="94.76,-0.89 94.96,-0.86 98.65,1.35 100.86,5.04 101.60,10.20"/>
    </edge>
    <edge id=":J1_0_c0" function="crossing" crossingEdges="J1_0_J1_1 J1_1_J1_0">
        <lane id=":J1_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,8.20 96.80,8.20" outlineShape="103.30,10.20 96.70,10.20 96.61,8.06 96.02,6.31 95.94,6.20 104.06,6.20 103.98,6.31 103.39,8.06"/>
    </edge>
    <edge id=":J1_0_c1" function="crossing" crossingEdges="J1_0_J2_0 J2_0_J1_0">
        <lane id=":J1_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="108.20,-3.20 108.20,3.20" outlineShape="110.20,-3.20 110.20,3.20 108.06,3.39 106.31,3.98 106.20,4.06 106.20,-3.20"/>
    </edge>
    <edge id=":J1_0_c2" function="crossing" crossingEdges="J1_0_J0_0 J0_0_J1_0">
        <lane id=":J1_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="91.80,3.20 91.80,-3.20" outlineShape="89.80,3.20 89.80,-3.20 93.80,-3.20 93.80,4.06 93.69,3.98 91.94,3.39"/>
    </edge>
    <edge id=":J1_0_w0" function="walkingarea">
        <lane id=":J1_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="89.80,3.20 89.80,5.20 94.80,10.20 96.80,10.20 96.61,8.06 96.02,6.31 95.05,4.95 93.69,3.98 91.94,3.39"/>
    </edge>
    <edge id=":J1_0_w1" function="walkingarea">
        <lane id=":J1_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="103.20,10.20 105.20,10.20 110.20,5.20 110.20,3.20 108.06,3.39 106.31,3.98 104.95,4.95 103.98,6.31 103.39,8.06"/>
    </edge>
    <edge id=":J1_0_w2" function="walkingarea">
        <lane id=":J1_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="106.20,-3.20 110.20,-3.20 110.20,-5.20 89.80,-5.20 89.80,-3.20 93.80,-3.20"/>
    </edge>
    <edge id=":J1_1_0" function="internal">
        <lane id=":J1_1_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="110.20,111.60 89.80,111.60"/>
    </edge>
    <edge id=":J1_1_1" function="internal">
        <lane id=":J1_1_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="110.20,111.60 105.24,110.89"/>
    </edge>
    <edge id=":J1_1_6" function="internal">
        <lane id=":J1_1_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="105.24,110.89 105.04,110.86 101.35,108.65 99.14,104.96 98.40,99.80"/>
    </edge>
    <edge id=":J1_1_2" function="internal">
        <lane id=":J1_1_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="101.60,99.80 102.14,103.56 103.75,106.25 106.20,107.72"/>
    </edge>
    <edge id=":J1_1_3" function="internal">
        <lane id=":J1_1_3_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="101.60,99.80 100.86,104.96 98.65,108.65 94.96,110.86 93.80,111.03"/>
    </edge>
    <edge id=":J1_1_7" function="internal">
        <lane id=":J1_1_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="106.20,107.72 106.44,107.86 110.20,108.40"/>
    </edge>
    <edge id=":J1_1_8" function="internal">
        <lane id=":J1_1_8_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="93.80,111.03 89.80,111.60"/>
    </edge>
    <edge id=":J1_1_4" function="internal">
        <lane id=":J1_1_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="89.80,108.40 93.56,107.86 96.25,106.25 97.72,103.80"/>
    </edge>
    <edge id=":J1_1_5" function="internal">
        <lane id=":J1_1_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="89.80,108.40 110.20,108.40"/>
    </edge>
    <edge id=":J1_1_9" function="internal">
        <lane id=":J1_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="97.72,103.80 97.86,103.56 98.40,99.80"/>
    </edge>
    <edge id=":J1_1_c0" function="crossing" crossingEdges="J1_1_J2_1 J2_1_J1_1">
        <lane id=":J1_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="108.20,106.80 108.20,113.20" outlineShape="110.20,106.70 110.20,113.30 106.20,113.20 106.20,105.94 106.31,106.02 108.06,106.61"/>
    </edge>
    <edge id=":J1_1_c1" function="crossing" crossingEdges="J1_1_J1_0 J1_0_J1_1">
        <lane id=":J1_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,101.80 103.20,101.80" outlineShape="96.70,99.80 103.30,99.80 103.39,101.94 103.98,103.69 104.06,103.80 95.94,103.80 96.02,103.69 96.61,101.94"/>
    </edge>
    <edge id=":J1_1_c2" function="crossing" crossingEdges="J1_1_J0_1 J0_1_J1_1">
        <lane id=":J1_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="91.80,113.20 91.80,106.80" outlineShape="89.80,113.30 89.80,106.70 91.94,106.61 93.69,106.02 93.80,105.94 93.80,113.20"/>
    </edge>
    <edge id=":J1_1_w0" function="walkingarea">
        <lane id=":J1_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="93.80,113.20 89.80,113.20 89.80,115.20 110.20,115.20 110.20,113.20 106.20,113.20"/>
    </edge>
    <edge id=":J1_1_w1" function="walkingarea">
        <lane id=":J1_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="110.20,106.80 110.20,104.80 105.20,99.80 103.20,99.80 103.39,101.94 103.98,103.69 104.95,105.05 106.31,106.02 108.06,106.61"/>
    </edge>
    <edge id=":J1_1_w2" function="walkingarea">
        <lane id=":J1_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="96.80,99.80 94.80,99.80 89.80,104.80 89.80,106.80 91.94,106.61 93.69,106.02 95.05,105.05 96.02,103.69 96.61,101.94"/>
    </edge>
    <edge id=":J1_2_0" function="internal">
        <lane id=":J1_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="98.40,210.20 97.86,206.44 96.25,203.75 93.80,202.28"/>
    </edge>
    <edge id=":J1_2_1" function="internal">
        <lane id=":J1_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="98.40,210.20 99.14,205.04 101.35,201.35 105.04,199.14 106.20,198.97"/>
    </edge>
    <edge id=":J1_2_6" function="internal">
        <lane id=":J1_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="93.80,202.28 93.56,202.14 89.80,201.60"/>
    </edge>
    <edge id=":J1_2_7" function="internal">
        <lane id=":J1_2_7_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="106.20,198.97 110.20,198.40"/>
    </edge>
    <edge id=":J1_2_2" function="internal">
        <lane id=":J1_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="110.20,201.60 106.44,202.14 103.75,203.75 102.28,206.20"/>
    </edge>
    <edge id=":J1_2_3" function="internal">
        <lane id=":J1_2_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="110.20,201.60 89.80,201.60"/>
    </edge>
    <edge id=":J1_2_8" function="internal">
        <lane id=":J1_2_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="102.28,206.20 102.14,206.44 101.60,210.20"/>
    </edge>
    <edge id=":J1_2_4" function="internal">
        <lane id=":J1_2_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="89.80,198.40 110.20,198.40"/>
    </edge>
    <edge id=":J1_2_5" function="internal">
        <lane id=":J1_2_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="89.80,198.40 94.76,199.11"/>
    </edge>
    <edge id=":J1_2_9" function="internal">
        <lane id=":J1_2_9_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="94.76,199.11 94.96,199.14 98.65,201.35 100.86,205.04 101.60,210.20"/>
    </edge>
    <edge id=":J1_2_c0" function="crossing" crossingEdges="J1_2_J1_3 J1_3_J1_2">
        <lane id=":J1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,208.20 96.80,208.20" outlineShape="103.30,210.20 96.70,210.20 96.61,208.06 96.02,206.31 95.94,206.20 104.06,206.20 103.98,206.31 103.39,208.06"/>
    </edge>
    <edge id=":J1_2_c1" function="crossing" crossingEdges="J1_2_J2_2 J2_2_J1_2">
        <lane id=":J1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="108.20,196.80 108.20,203.20" outlineShape="110.20,196.70 110.20,203.30 108.06,203.39 106.31,203.98 106.20,204.06 106.20,196.80"/>
    </edge>
    <edge id=":J1_2_c2" function="crossing" crossingEdges="J1_2_J0_2 J0_2_J1_2">
        <lane id=":J1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="91.80,203.20 91.80,196.80" outlineShape="89.80,203.30 89.80,196.70 93.80,196.80 93.80,204.06 93.69,203.98 91.94,203.39"/>
    </edge>
    <edge id=":J1_2_w0" function="walkingarea">
        <lane id=":J1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="89.80,203.20 89.80,205.20 94.80,210.20 96.80,210.20 96.61,208.06 96.02,206.31 95.05,204.95 93.69,203.98 91.94,203.39"/>
    </edge>
    <edge id=":J1_2_w1" function="walkingarea">
        <lane id=":J1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="103.20,210.20 105.20,210.20 110.20,205.20 110.20,203.20 108.06,203.39 106.31,203.98 104.95,204.95 103.98,206.31 103.39,208.06"/>
    </edge>
    <edge id=":J1_2_w2" function="walkingarea">
        <lane id=":J1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="106.20,196.80 110.20,196.80 110.20,194.80 89.80,194.80 89.80,196.80 93.80,196.80"/>
    </edge>
    <edge id=":J1_3_0" function="internal">
        <lane id=":J1_3_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="110.20,321.60 89.80,321.60"/>
    </edge>
    <edge id=":J1_3_1" function="internal">
        <lane id=":J1_3_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="110.20,321.60 105.24,320.89"/>
    </edge>
    <edge id=":J1_3_6" function="internal">
        <lane id=":J1_3_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="105.24,320.89 105.04,320.86 101.35,318.65 99.14,314.96 98.40,309.80"/>
    </edge>
    <edge id=":J1_3_2" function="internal">
        <lane id=":J1_3_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="101.60,309.80 102.14,313.56 103.75,316.25 106.44,317.86 110.20,318.40"/>
    </edge>
    <edge id=":J1_3_3" function="internal">
        <lane id=":J1_3_3_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="101.60,309.80 100.86,314.96 98.65,318.65 94.96,320.86 89.80,321.60"/>
    </edge>
    <edge id=":J1_3_4" function="internal">
        <lane id=":J1_3_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="89.80,318.40 93.56,317.86 96.25,316.25 97.72,313.80"/>
    </edge>
    <edge id=":J1_3_5" function="internal">
        <lane id=":J1_3_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="89.80,318.40 110.20,318.40"/>
    </edge>
    <edge id=":J1_3_7" function="internal">
        <lane id=":J1_3_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="97.72,313.80 97.86,313.56 98.40,309.80"/>
    </edge>
    <edge id=":J1_3_c0" function="crossing" crossingEdges="J1_3_J2_3 J2_3_J1_3">
        <lane id=":J1_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="108.20,316.80 108.20,323.20" outlineShape="110.20,316.80 110.20,323.20 106.20,323.20 106.20,315.94 106.31,316.02 108.06,316.61"/>
    </edge>
    <edge id=":J1_3_c1" function="crossing" crossingEdges="J1_3_J1_2 J1_2_J1_3">
        <lane id=":J1_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,311.80 103.20,311.80" outlineShape="96.70,309.80 103.30,309.80 103.39,311.94 103.98,313.69 104.06,313.80 95.94,313.80 96.02,313.69 96.61,311.94"/>
    </edge>
    <edge id=":J1_3_c2" function="crossing" crossingEdges="J1_3_J0_3 J0_3_J1_3">
        <lane id=":J1_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="91.80,323.20 91.80,316.80" outlineShape="89.80,323.20 89.80,316.80 91.94,316.61 93.69,316.02 93.80,315.94 93.80,323.20"/>
    </edge>
    <edge id=":J1_3_w0" function="walkingarea">
        <lane id=":J1_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="93.80,323.20 89.80,323.20 89.80,325.20 110.20,325.20 110.20,323.20 106.20,323.20"/>
    </edge>
    <edge id=":J1_3_w1" function="walkingarea">
        <lane id=":J1_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="110.20,316.80 110.20,314.80 105.20,309.80 103.20,309.80 103.39,311.94 103.98,313.69 104.95,315.05 106.31,316.02 108.06,316.61"/>
    </edge>
    <edge id=":J1_3_w2" function="walkingarea">
        <lane id=":J1_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="96.80,309.80 94.80,309.80 89.80,314.80 89.80,316.80 91.94,316.61 93.69,316.02 95.05,315.05 96.02,313.69 96.61,311.94"/>
    </edge>
    <edge id=":J2_0_0" function="internal">
        <lane id=":J2_0_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.20" shape="212.00,1.60 208.00,1.60"/>
    </edge>
    <edge id=":J2_0_1" function="internal">
        <lane id=":J2_0_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.20" shape="208.00,-1.60 212.00,-1.60"/>
    </edge>
    <edge id=":J2_0_c0" function="crossing" crossingEdges="J2_0_J3_0 J3_0_J2_0">
        <lane id=":J2_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="210.00,-3.20 210.00,3.20" outlineShape="212.00,-3.20 212.00,3.20 208.00,4.20 208.00,5.20 212.00,5.20 212.00,3.20 208.00,3.20 208.00,-3.20"/>
    </edge>
    <edge id=":J2_0_w0" function="walkingarea">
        <lane id=":J2_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="208.00,3.20 208.00,5.20 212.00,5.20 212.00,3.20 208.00,3.20"/>
    </edge>
    <edge id=":J2_0_w1" function="walkingarea">
        <lane id=":J2_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="208.00,-3.20 212.00,-3.20 212.00,-5.20 208.00,-5.20 208.00,-3.20"/>
    </edge>
    <edge id=":J2_1_0" function="internal">
        <lane id=":J2_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="208.40,120.20 207.86,116.44 206.25,113.75 203.80,112.28"/>
    </edge>
    <edge id=":J2_1_1" function="internal">
        <lane id=":J2_1_1_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="208.40,120.20 209.14,115.04 211.35,111.35 215.04,109.14 216.20,108.97"/>
    </edge>
    <edge id=":J2_1_6" function="internal">
        <lane id=":J2_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="203.80,112.28 203.56,112.14 199.80,111.60"/>
    </edge>
    <edge id=":J2_1_7" function="internal">
        <lane id=":J2_1_7_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="216.20,108.97 220.20,108.40"/>
    </edge>
    <edge id=":J2_1_2" function="internal">
        <lane id=":J2_1_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="220.20,111.60 216.44,112.14 213.75,113.75 212.28,116.20"/>
    </edge>
    <edge id=":J2_1_3" function="internal">
        <lane id=":J2_1_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="220.20,111.60 199.80,111.60"/>
    </edge>
    <edge id=":J2_1_8" function="internal">
        <lane id=":J2_1_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="212.28,116.20 212.14,116.44 211.60,120.20"/>
    </edge>
    <edge id=":J2_1_4" function="internal">
        <lane id=":J2_1_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="199.80,108.40 220.20,108.40"/>
    </edge>
    <edge id=":J2_1_5" function="internal">
        <lane id=":J2_1_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="199.80,108.40 204.76,109.11"/>
    </edge>
    <edge id=":J2_1_9" function="internal">
        <lane id=":J2_1_9_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="204.76,109.11 204.96,109.14 208.65,111.35 210.86,115.04 211.60,120.20"/>
    </edge>
    <edge id=":J2_1_c0" function="crossing" crossingEdges="J2_1_J2_2 J2_2_J2_1">
        <lane id=":J2_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="213.20,118.20 206.80,118.20" outlineShape="213.30,120.20 206.70,120.20 206.61,118.06 206.02,116.31 205.94,116.20 214.06,116.20 213.98,116.31 213.39,118.06"/>
    </edge>
    <edge id=":J2_1_c1" function="crossing" crossingEdges="J2_1_J3_1 J3_1_J2_1">
        <lane id=":J2_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="218.20,106.80 218.20,113.20" outlineShape="220.20,106.70 220.20,113.30 218.06,113.39 216.31,113.98 216.20,114.06 216.20,106.80"/>
    </edge>
    <edge id=":J2_1_c2" function="crossing" crossingEdges="J2_1_J1_1 J1_1_J2_1">
        <lane id=":J2_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="201.80,113.20 201.80,106.80" outlineShape="199.80,113.30 199.80,106.70 203.80,106.80 203.80,114.06 203.69,113.98 201.94,113.39"/>
    </edge>
    <edge id=":J2_1_w0" function="walkingarea">
        <lane id=":J2_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="199.80,113.20 199.80,115.20 204.80,120.20 206.80,120.20 206.61,118.06 206.02,116.31 205.05,114.95 203.69,113.98 201.94,113.39"/>
    </edge>
    <edge id=":J2_1_w1" function="walkingarea">
        <lane id=":J2_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="213.20,120.20 215.20,120.20 220.20,115.20 220.20,113.20 218.06,113.39 216.31,113.98 214.95,114.95 213.98,116.31 213.39,118.06"/>
    </edge>
    <edge id=":J2_1_w2" function="walkingarea">
        <lane id=":J2_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="216.20,106.80 220.20,106.80 220.20,104.80 199.80,104.80 199.80,106.80 203.80,106.80"/>
    </edge>
    <edge id=":J2_2_0" function="internal">
        <lane id=":J2_2_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="220.20,201.60 199.80,201.60"/>
    </edge>
    <edge id=":J2_2_1" function="internal">
        <lane id=":J2_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="220.20,201.60 215.24,200.89"/>
    </edge>
    <edge id=":J2_2_6" function="internal">
        <lane id=":J2_2_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="215.24,200.89 215.04,200.86 211.35,198.65 209.14,194.96 208.40,189.80"/>
    </edge>
    <edge id=":J2_2_2" function="internal">
        <lane id=":J2_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="211.60,189.80 212.14,193.56 213.75,196.25 216.20,197.72"/>
    </edge>
    <edge id=":J2_2_3" function="internal">
        <lane id=":J2_2_3_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="211.60,189.80 210.86,194.96 208.65,198.65 204.96,200.86 203.80,201.03"/>
    </edge>
    <edge id=":J2_2_7" function="internal">
        <lane id=":J2_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="216.20,197.72 216.44,197.86 220.20,198.40"/>
    </edge>
    <edge id=":J2_2_8" function="internal">
        <lane id=":J2_2_8_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="203.80,201.03 199.80,201.60"/>
    </edge>
    <edge id=":J2_2_4" function="internal">
        <lane id=":J2_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="199.80,198.40 203.56,197.86 206.25,196.25 207.72,193.80"/>
    </edge>
    <edge id=":J2_2_5" function="internal">
        <lane id=":J2_2_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="199.80,198.40 220.20,198.40"/>
    </edge>
    <edge id=":J2_2_9" function="internal">
        <lane id=":J2_2_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="207.72,193.80 207.86,193.56 208.40,189.80"/>
    </edge>
    <edge id=":J2_2_c0" function="crossing" crossingEdges="J2_2_J3_2 J3_2_J2_2">
        <lane id=":J2_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="218.20,196.80 218.20,203.20" outlineShape="220.20,196.70 220.20,203.30 216.20,203.20 216.20,195.94 216.31,196.02 218.06,196.61"/>
    </edge>
    <edge id=":J2_2_c1" function="crossing" crossingEdges="J2_2_J2_1 J2_1_J2_2">
        <lane id=":J2_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="206.80,191.80 213.20,191.80" outlineShape="206.70,189.80 213.30,189.80 213.39,191.94 213.98,193.69 214.06,193.80 205.94,193.80 206.02,193.69 206.61,191.94"/>
    </edge>
    <edge id=":J2_2_c2" function="crossing" crossingEdges="J2_2_J1_2 J1_2_J2_2">
        <lane id=":J2_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="201.80,203.20 201.80,196.80" outlineShape="199.80,203.30 199.80,196.70 201.94,196.61 203.69,196.02 203.80,195.94 203.80,203.20"/>
    </edge>
    <edge id=":J2_2_w0" function="walkingarea">
        <lane id=":J2_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="203.80,203.20 199.80,203.20 199.80,205.20 220.20,205.20 220.20,203.20 216.20,203.20"/>
    </edge>
    <edge id=":J2_2_w1" function="walkingarea">
        <lane id=":J2_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="220.20,196.80 220.20,194.80 215.20,189.80 213.20,189.80 213.39,191.94 213.98,193.69 214.95,195.05 216.31,196.02 218.06,196.61"/>
    </edge>
    <edge id=":J2_2_w2" function="walkingarea">
        <lane id=":J2_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="206.80,189.80 204.80,189.80 199.80,194.80 199.80,196.80 201.94,196.61 203.69,196.02 205.05,195.05 206.02,193.69 206.61,191.94"/>
    </edge>
    <edge id=":J2_3_0" function="internal">
        <lane id=":J2_3_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.20" shape="212.00,321.60 208.00,321.60"/>
    </edge>
    <edge id=":J2_3_1" function="internal">
        <lane id=":J2_3_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.20" shape="208.00,318.40 212.00,318.40"/>
    </edge>
    <edge id=":J2_3_c0" function="crossing" crossingEdges="J2_3_J3_3 J3_3_J2_3">
        <lane id=":J2_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="210.00,316.80 210.00,323.20" outlineShape="212.00,316.80 212.00,323.20 208.00,324.20 208.00,325.20 212.00,325.20 212.00,323.20 208.00,323.20 208.00,316.80"/>
    </edge>
    <edge id=":J2_3_w0" function="walkingarea">
        <lane id=":J2_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="208.00,323.20 208.00,325.20 212.00,325.20 212.00,323.20 208.00,323.20"/>
    </edge>
    <edge id=":J2_3_w1" function="walkingarea">
        <lane id=":J2_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="208.00,316.80 212.00,316.80 212.00,314.80 208.00,314.80 208.00,316.80"/>
    </edge>
    <edge id=":J3_0_0" function="internal">
        <lane id=":J3_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="318.40,10.20 317.86,6.44 316.25,3.75 313.56,2.14 309.80,1.60"/>
    </edge>
    <edge id=":J3_0_1" function="internal">
        <lane id=":J3_0_1_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="318.40,10.20 319.14,5.04 321.35,1.35 325.04,-0.86 330.20,-1.60"/>
    </edge>
    <edge id=":J3_0_2" function="internal">
        <lane id=":J3_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="330.20,1.60 326.44,2.14 323.75,3.75 322.28,6.20"/>
    </edge>
    <edge id=":J3_0_3" function="internal">
        <lane id=":J3_0_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="330.20,1.60 309.80,1.60"/>
    </edge>
    <edge id=":J3_0_6" function="internal">
        <lane id=":J3_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="322.28,6.20 322.14,6.44 321.60,10.20"/>
    </edge>
    <edge id=":J3_0_4" function="internal">
        <lane id=":J3_0_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="309.80,-1.60 330.20,-1.60"/>
    </edge>
    <edge id=":J3_0_5" function="internal">
        <lane id=":J3_0_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="309.80,-1.60 314.76,-0.89"/>
    </edge>
    <edge id=":J3_0_7" function="internal">
        <lane id=":J3_0_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="314.76,-0.89 314.96,-0.86 318.65,1.35 320.86,5.04 321.60,10.20"/>
    </edge>
    <edge id=":J3_0_c0" function="crossing" crossingEdges="J3_0_J3_1 J3_1_J3_0">
        <lane id=":J3_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="323.20,8.20 316.80,8.20" outlineShape="323.20,10.20 316.80,10.20 316.61,8.06 316.02,6.31 315.94,6.20 324.06,6.20 323.98,6.31 323.39,8.06"/>
    </edge>
    <edge id=":J3_0_c1" function="crossing" crossingEdges="J3_0_J4_0 J4_0_J3_0">
        <lane id=":J3_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.20,-3.20 328.20,3.20" outlineShape="330.20,-3.20 330.20,3.20 328.06,3.39 326.31,3.98 326.20,4.06 326.20,-3.20"/>
    </edge>
    <edge id=":J3_0_c2" function="crossing" crossingEdges="J3_0_J2_0 J2_0_J3_0">
        <lane id=":J3_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="311.80,3.20 311.80,-3.20" outlineShape="309.80,3.20 309.80,-3.20 313.80,-3.20 313.80,4.06 313.69,3.98 311.94,3.39"/>
    </edge>
    <edge id=":J3_0_w0" function="walkingarea">
        <lane id=":J3_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="309.80,3.20 309.80,5.20 314.80,10.20 316.80,10.20 316.61,8.06 316.02,6.31 315.05,4.95 313.69,3.98 311.94,3.39"/>
    </edge>
    <edge id=":J3_0_w1" function="walkingarea">
        <lane id=":J3_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="323.20,10.20 325.20,10.20 330.20,5.20 330.20,3.20 328.06,3.39 326.31,3.98 324.95,4.95 323.98,6.31 323.39,8.06"/>
    </edge>
    <edge id=":J3_0_w2" function="walkingarea">
        <lane id=":J3_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="326.20,-3.20 330.20,-3.20 330.20,-5.20 309.80,-5.20 309.80,-3.20 313.80,-3.20"/>
    </edge>
    <edge id=":J3_1_0" function="internal">
        <lane id=":J3_1_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="330.20,111.60 309.80,111.60"/>
    </edge>
    <edge id=":J3_1_1" function="internal">
        <lane id=":J3_1_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="330.20,111.60 325.24,110.89"/>
    </edge>
    <edge id=":J3_1_6" function="internal">
        <lane id=":J3_1_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="325.24,110.89 325.04,110.86 321.35,108.65 319.14,104.96 318.40,99.80"/>
    </edge>
    <edge id=":J3_1_2" function="internal">
        <lane id=":J3_1_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="321.60,99.80 322.14,103.56 323.75,106.25 326.20,107.72"/>
    </edge>
    <edge id=":J3_1_3" function="internal">
        <lane id=":J3_1_3_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="321.60,99.80 320.86,104.96 318.65,108.65 314.96,110.86 313.80,111.03"/>
    </edge>
    <edge id=":J3_1_7" function="internal">
        <lane id=":J3_1_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="326.20,107.72 326.44,107.86 330.20,108.40"/>
    </edge>
    <edge id=":J3_1_8" function="internal">
        <lane id=":J3_1_8_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="313.80,111.03 309.80,111.60"/>
    </edge>
    <edge id=":J3_1_4" function="internal">
        <lane id=":J3_1_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="309.80,108.40 313.56,107.86 316.25,106.25 317.72,103.80"/>
    </edge>
    <edge id=":J3_1_5" function="internal">
        <lane id=":J3_1_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="309.80,108.40 330.20,108.40"/>
    </edge>
    <edge id=":J3_1_9" function="internal">
        <lane id=":J3_1_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="317.72,103.80 317.86,103.56 318.40,99.80"/>
    </edge>
    <edge id=":J3_1_c0" function="crossing" crossingEdges="J3_1_J4_1 J4_1_J3_1">
        <lane id=":J3_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.20,106.80 328.20,113.20" outlineShape="330.20,106.70 330.20,113.30 326.20,113.20 326.20,105.94 326.31,106.02 328.06,106.61"/>
    </edge>
    <edge id=":J3_1_c1" function="crossing" crossingEdges="J3_1_J3_0 J3_0_J3_1">
        <lane id=":J3_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,101.80 323.20,101.80" outlineShape="316.80,99.80 323.20,99.80 323.39,101.94 323.98,103.69 324.06,103.80 315.94,103.80 316.02,103.69 316.61,101.94"/>
    </edge>
    <edge id=":J3_1_c2" function="crossing" crossingEdges="J3_1_J2_1 J2_1_J3_1">
        <lane id=":J3_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="311.80,113.20 311.80,106.80" outlineShape="309.80,113.30 309.80,106.70 311.94,106.61 313.69,106.02 313.80,105.94 313.80,113.20"/>
    </edge>
    <edge id=":J3_1_w0" function="walkingarea">
        <lane id=":J3_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="313.80,113.20 309.80,113.20 309.80,115.20 330.20,115.20 330.20,113.20 326.20,113.20"/>
    </edge>
    <edge id=":J3_1_w1" function="walkingarea">
        <lane id=":J3_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="330.20,106.80 330.20,104.80 325.20,99.80 323.20,99.80 323.39,101.94 323.98,103.69 324.95,105.05 326.31,106.02 328.06,106.61"/>
    </edge>
    <edge id=":J3_1_w2" function="walkingarea">
        <lane id=":J3_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="316.80,99.80 314.80,99.80 309.80,104.80 309.80,106.80 311.94,106.61 313.69,106.02 315.05,105.05 316.02,103.69 316.61,101.94"/>
    </edge>
    <edge id=":J3_2_0" function="internal">
        <lane id=":J3_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="318.40,210.20 317.86,206.44 316.25,203.75 313.80,202.28"/>
    </edge>
    <edge id=":J3_2_1" function="internal">
        <lane id=":J3_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="318.40,210.20 319.14,205.04 321.35,201.35 325.04,199.14 326.20,198.97"/>
    </edge>
    <edge id=":J3_2_6" function="internal">
        <lane id=":J3_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="313.80,202.28 313.56,202.14 309.80,201.60"/>
    </edge>
    <edge id=":J3_2_7" function="internal">
        <lane id=":J3_2_7_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="326.20,198.97 330.20,198.40"/>
    </edge>
    <edge id=":J3_2_2" function="internal">
        <lane id=":J3_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="330.20,201.60 326.44,202.14 323.75,203.75 322.28,206.20"/>
    </edge>
    <edge id=":J3_2_3" function="internal">
        <lane id=":J3_2_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="330.20,201.60 309.80,201.60"/>
    </edge>
    <edge id=":J3_2_8" function="internal">
        <lane id=":J3_2_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="322.28,206.20 322.14,206.44 321.60,210.20"/>
    </edge>
    <edge id=":J3_2_4" function="internal">
        <lane id=":J3_2_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="309.80,198.40 330.20,198.40"/>
    </edge>
    <edge id=":J3_2_5" function="internal">
        <lane id=":J3_2_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="309.80,198.40 314.76,199.11"/>
    </edge>
    <edge id=":J3_2_9" function="internal">
        <lane id=":J3_2_9_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="314.76,199.11 314.96,199.14 318.65,201.35 320.86,205.04 321.60,210.20"/>
    </edge>
    <edge id=":J3_2_c0" function="crossing" crossingEdges="J3_2_J3_3 J3_3_J3_2">
        <lane id=":J3_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="323.20,208.20 316.80,208.20" outlineShape="323.20,210.20 316.80,210.20 316.61,208.06 316.02,206.31 315.94,206.20 324.06,206.20 323.98,206.31 323.39,208.06"/>
    </edge>
    <edge id=":J3_2_c1" function="crossing" crossingEdges="J3_2_J4_2 J4_2_J3_2">
        <lane id=":J3_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.20,196.80 328.20,203.20" outlineShape="330.20,196.70 330.20,203.30 328.06,203.39 326.31,203.98 326.20,204.06 326.20,196.80"/>
    </edge>
    <edge id=":J3_2_c2" function="crossing" crossingEdges="J3_2_J2_2 J2_2_J3_2">
        <lane id=":J3_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="311.80,203.20 311.80,196.80" outlineShape="309.80,203.30 309.80,196.70 313.80,196.80 313.80,204.06 313.69,203.98 311.94,203.39"/>
    </edge>
    <edge id=":J3_2_w0" function="walkingarea">
        <lane id=":J3_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="309.80,203.20 309.80,205.20 314.80,210.20 316.80,210.20 316.61,208.06 316.02,206.31 315.05,204.95 313.69,203.98 311.94,203.39"/>
    </edge>
    <edge id=":J3_2_w1" function="walkingarea">
        <lane id=":J3_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="323.20,210.20 325.20,210.20 330.20,205.20 330.20,203.20 328.06,203.39 326.31,203.98 324.95,204.95 323.98,206.31 323.39,208.06"/>
    </edge>
    <edge id=":J3_2_w2" function="walkingarea">
        <lane id=":J3_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="326.20,196.80 330.20,196.80 330.20,194.80 309.80,194.80 309.80,196.80 313.80,196.80"/>
    </edge>
    <edge id=":J3_3_0" function="internal">
        <lane id=":J3_3_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="330.20,321.60 309.80,321.60"/>
    </edge>
    <edge id=":J3_3_1" function="internal">
        <lane id=":J3_3_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="330.20,321.60 325.24,320.89"/>
    </edge>
    <edge id=":J3_3_6" function="internal">
        <lane id=":J3_3_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="325.24,320.89 325.04,320.86 321.35,318.65 319.14,314.96 318.40,309.80"/>
    </edge>
    <edge id=":J3_3_2" function="internal">
        <lane id=":J3_3_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="321.60,309.80 322.14,313.56 323.75,316.25 326.44,317.86 330.20,318.40"/>
    </edge>
    <edge id=":J3_3_3" function="internal">
        <lane id=":J3_3_3_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="321.60,309.80 320.86,314.96 318.65,318.65 314.96,320.86 309.80,321.60"/>
    </edge>
    <edge id=":J3_3_4" function="internal">
        <lane id=":J3_3_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="309.80,318.40 313.56,317.86 316.25,316.25 317.72,313.80"/>
    </edge>
    <edge id=":J3_3_5" function="internal">
        <lane id=":J3_3_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="309.80,318.40 330.20,318.40"/>
    </edge>
    <edge id=":J3_3_7" function="internal">
        <lane id=":J3_3_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="317.72,313.80 317.86,313.56 318.40,309.80"/>
    </edge>
    <edge id=":J3_3_c0" function="crossing" crossingEdges="J3_3_J4_3 J4_3_J3_3">
        <lane id=":J3_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.20,316.80 328.20,323.20" outlineShape="330.20,316.80 330.20,323.20 326.20,323.20 326.20,315.94 326.31,316.02 328.06,316.61"/>
    </edge>
    <edge id=":J3_3_c1" function="crossing" crossingEdges="J3_3_J3_2 J3_2_J3_3">
        <lane id=":J3_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,311.80 323.20,311.80" outlineShape="316.80,309.80 323.20,309.80 323.39,311.94 323.98,313.69 324.06,313.80 315.94,313.80 316.02,313.69 316.61,311.94"/>
    </edge>
    <edge id=":J3_3_c2" function="crossing" crossingEdges="J3_3_J2_3 J2_3_J3_3">
        <lane id=":J3_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="311.80,323.20 311.80,316.80" outlineShape="309.80,323.20 309.80,316.80 311.94,316.61 313.69,316.02 313.80,315.94 313.80,323.20"/>
    </edge>
    <edge id=":J3_3_w0" function="walkingarea">
        <lane id=":J3_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="313.80,323.20 309.80,323.20 309.80,325.20 330.20,325.20 330.20,323.20 326.20,323.20"/>
    </edge>
    <edge id=":J3_3_w1" function="walkingarea">
        <lane id=":J3_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="330.20,316.80 330.20,314.80 325.20,309.80 323.20,309.80 323.39,311.94 323.98,313.69 324.95,315.05 326.31,316.02 328.06,316.61"/>
    </edge>
    <edge id=":J3_3_w2" function="walkingarea">
        <lane id=":J3_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="316.80,309.80 314.80,309.80 309.80,314.80 309.80,316.80 311.94,316.61 313.69,316.02 315.05,315.05 316.02,313.69 316.61,311.94"/>
    </edge>
    <edge id=":J4_0_0" function="internal">
        <lane id=":J4_0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="398.40,5.20 398.18,3.62 397.50,2.50 396.38,1.82 394.80,1.60"/>
    </edge>
    <edge id=":J4_0_1" function="internal">
        <lane id=":J4_0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="394.80,-1.60 397.78,-1.18 399.90,0.10 401.18,2.22 401.60,5.20"/>
    </edge>
    <edge id=":J4_0_c0" function="crossing" crossingEdges="J4_0_J4_1 J4_1_J4_0">
        <lane id=":J4_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,3.20 396.80,3.20" outlineShape="403.20,5.20 396.80,5.20 394.80,3.20 394.80,5.20 396.74,5.20 396.80,1.20 403.20,1.20 404.64,1.20 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":J4_0_w0" function="walkingarea">
        <lane id=":J4_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="394.80,3.20 394.80,5.20 396.80,5.20 396.74,4.59 396.58,4.09 396.30,3.70 395.91,3.42 395.41,3.26"/>
    </edge>
    <edge id=":J4_0_w1" function="walkingarea">
        <lane id=":J4_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="403.20,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":J4_1_0" function="internal">
        <lane id=":J4_1_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="398.40,120.20 397.86,116.44 396.25,113.75 393.80,112.28"/>
    </edge>
    <edge id=":J4_1_1" function="internal">
        <lane id=":J4_1_1_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="398.40,120.20 398.40,99.80"/>
    </edge>
    <edge id=":J4_1_6" function="internal">
        <lane id=":J4_1_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="393.80,112.28 393.56,112.14 389.80,111.60"/>
    </edge>
    <edge id=":J4_1_2" function="internal">
        <lane id=":J4_1_2_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="401.60,99.80 401.60,120.20"/>
    </edge>
    <edge id=":J4_1_3" function="internal">
        <lane id=":J4_1_3_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="401.60,99.80 400.89,104.76"/>
    </edge>
    <edge id=":J4_1_7" function="internal">
        <lane id=":J4_1_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="400.89,104.76 400.86,104.96 398.65,108.65 394.96,110.86 389.80,111.60"/>
    </edge>
    <edge id=":J4_1_4" function="internal">
        <lane id=":J4_1_4_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="389.80,108.40 393.56,107.86 396.25,106.25 397.86,103.56 398.40,99.80"/>
    </edge>
    <edge id=":J4_1_5" function="internal">
        <lane id=":J4_1_5_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="389.80,108.40 394.96,109.14 398.65,111.35 400.86,115.04 401.60,120.20"/>
    </edge>
    <edge id=":J4_1_c0" function="crossing" crossingEdges="J4_1_J4_2 J4_2_J4_1">
        <lane id=":J4_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,118.20 396.80,118.20" outlineShape="403.20,120.20 396.80,120.20 396.61,118.06 396.02,116.31 395.94,116.20 403.20,116.20"/>
    </edge>
    <edge id=":J4_1_c1" function="crossing" crossingEdges="J4_1_J4_0 J4_0_J4_1">
        <lane id=":J4_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,101.80 403.20,101.80" outlineShape="396.80,99.80 403.20,99.80 403.20,103.80 395.94,103.80 396.02,103.69 396.61,101.94"/>
    </edge>
    <edge id=":J4_1_c2" function="crossing" crossingEdges="J4_1_J3_1 J3_1_J4_1">
        <lane id=":J4_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391.80,113.20 391.80,106.80" outlineShape="389.80,113.30 389.80,106.70 391.94,106.61 393.69,106.02 393.80,105.94 393.80,114.06 393.69,113.98 391.94,113.39"/>
    </edge>
    <edge id=":J4_1_w0" function="walkingarea">
        <lane id=":J4_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="389.80,113.20 389.80,115.20 394.80,120.20 396.80,120.20 396.61,118.06 396.02,116.31 395.05,114.95 393.69,113.98 391.94,113.39"/>
    </edge>
    <edge id=":J4_1_w1" function="walkingarea">
        <lane id=":J4_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="403.20,116.20 403.20,120.20 405.20,120.20 405.20,99.80 403.20,99.80 403.20,103.80"/>
    </edge>
    <edge id=":J4_1_w2" function="walkingarea">
        <lane id=":J4_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="396.80,99.80 394.80,99.80 389.80,104.80 389.80,106.80 391.94,106.61 393.69,106.02 395.05,105.05 396.02,103.69 396.61,101.94"/>
    </edge>
    <edge id=":J4_2_0" function="internal">
        <lane id=":J4_2_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="398.40,210.20 397.86,206.44 396.25,203.75 393.80,202.28"/>
    </edge>
    <edge id=":J4_2_1" function="internal">
        <lane id=":J4_2_1_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="398.40,210.20 398.40,189.80"/>
    </edge>
    <edge id=":J4_2_6" function="internal">
        <lane id=":J4_2_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="393.80,202.28 393.56,202.14 389.80,201.60"/>
    </edge>
    <edge id=":J4_2_2" function="internal">
        <lane id=":J4_2_2_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="401.60,189.80 401.60,210.20"/>
    </edge>
    <edge id=":J4_2_3" function="internal">
        <lane id=":J4_2_3_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="401.60,189.80 400.89,194.76"/>
    </edge>
    <edge id=":J4_2_7" function="internal">
        <lane id=":J4_2_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="400.89,194.76 400.86,194.96 398.65,198.65 394.96,200.86 389.80,201.60"/>
    </edge>
    <edge id=":J4_2_4" function="internal">
        <lane id=":J4_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="389.80,198.40 393.56,197.86 396.25,196.25 397.72,193.80"/>
    </edge>
    <edge id=":J4_2_5" function="internal">
        <lane id=":J4_2_5_0" index="0" disallow="pedestrian" speed="9.18" length="14.99" width="3.20" shape="389.80,198.40 394.96,199.14 398.65,201.35 400.86,205.04 401.03,206.20"/>
    </edge>
    <edge id=":J4_2_8" function="internal">
        <lane id=":J4_2_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="397.72,193.80 397.86,193.56 398.40,189.80"/>
    </edge>
    <edge id=":J4_2_9" function="internal">
        <lane id=":J4_2_9_0" index="0" disallow="pedestrian" speed="9.18" length="4.04" width="3.20" shape="401.03,206.20 401.60,210.20"/>
    </edge>
    <edge id=":J4_2_c0" function="crossing" crossingEdges="J4_2_J4_3 J4_3_J4_2">
        <lane id=":J4_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,208.20 396.80,208.20" outlineShape="403.20,210.20 396.80,210.20 396.61,208.06 396.02,206.31 395.94,206.20 403.20,206.20"/>
    </edge>
    <edge id=":J4_2_c1" function="crossing" crossingEdges="J4_2_J4_1 J4_1_J4_2">
        <lane id=":J4_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,191.80 403.20,191.80" outlineShape="396.80,189.80 403.20,189.80 403.20,193.80 395.94,193.80 396.02,193.69 396.61,191.94"/>
    </edge>
    <edge id=":J4_2_c2" function="crossing" crossingEdges="J4_2_J3_2 J3_2_J4_2">
        <lane id=":J4_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391.80,203.20 391.80,196.80" outlineShape="389.80,203.30 389.80,196.70 391.94,196.61 393.69,196.02 393.80,195.94 393.80,204.06 393.69,203.98 391.94,203.39"/>
    </edge>
    <edge id=":J4_2_w0" function="walkingarea">
        <lane id=":J4_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="389.80,203.20 389.80,205.20 394.80,210.20 396.80,210.20 396.61,208.06 396.02,206.31 395.05,204.95 393.69,203.98 391.94,203.39"/>
    </edge>
    <edge id=":J4_2_w1" function="walkingarea">
        <lane id=":J4_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="403.20,206.20 403.20,210.20 405.20,210.20 405.20,189.80 403.20,189.80 403.20,193.80"/>
    </edge>
    <edge id=":J4_2_w2" function="walkingarea">
        <lane id=":J4_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="396.80,189.80 394.80,189.80 389.80,194.80 389.80,196.80 391.94,196.61 393.69,196.02 395.05,195.05 396.02,193.69 396.61,191.94"/>
    </edge>
    <edge id=":J4_3_0" function="internal">
        <lane id=":J4_3_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="401.60,314.80 401.18,317.78 399.90,319.90 397.78,321.18 394.80,321.60"/>
    </edge>
    <edge id=":J4_3_1" function="internal">
        <lane id=":J4_3_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="394.80,318.40 396.38,318.18 397.50,317.50 398.17,316.38 398.40,314.80"/>
    </edge>
    <edge id=":J4_3_c0" function="crossing" crossingEdges="J4_3_J4_2 J4_2_J4_3">
        <lane id=":J4_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,316.80 403.20,316.80" outlineShape="396.80,314.80 403.20,314.80 404.64,318.80 404.91,317.98 405.20,314.80 403.20,314.80 403.20,318.80 396.80,318.80 394.80,316.80 395.41,316.74 395.91,316.58 396.30,316.30 396.58,315.91 396.74,315.41"/>
    </edge>
    <edge id=":J4_3_w0" function="walkingarea">
        <lane id=":J4_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="394.80,323.20 394.80,325.20 397.98,324.91 400.58,324.04 402.60,322.60 404.04,320.58 404.91,317.98 405.20,314.80 403.20,314.80 402.97,317.37 402.27,319.47 401.10,321.10 399.47,322.27 397.37,322.97"/>
    </edge>
    <edge id=":J4_3_w1" function="walkingarea">
        <lane id=":J4_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="396.80,314.80 394.80,314.80 394.80,316.80 395.41,316.74 395.91,316.58 396.30,316.30 396.58,315.91 396.74,315.41"/>
    </edge>

    <edge id="J0_0_J0_1" from="J0_0" to="J0_1" priority="2" type="street">
        <lane id="J0_0_J0_1_0" index="0" allow="pedestrian" speed="11.11" length="94.60" width="2.00" shape="4.20,5.20 4.20,99.80"/>
        <lane id="J0_0_J0_1_1" index="1" disallow="pedestrian" speed="11.11" length="94.60" width="3.20" shape="1.60,5.20 1.60,99.80"/>
    </edge>
    <edge id="J0_0_J1_0" from="J0_0" to="J1_0" priority="2" type="street">
        <lane id="J0_0_J1_0_0" index="0" allow="pedestrian" speed="11.11" length="84.60" width="2.00" shape="5.20,-4.20 89.80,-4.20"/>
        <lane id="J0_0_J1_0_1" index="1" disallow="pedestrian" speed="11.11" length="84.60" width="3.20" shape="5.20,-1.60 89.80,-1.60"/>
    </edge>
    <edge id="J0_1_J0_0" from="J0_1" to="J0_0" priority="2" type="street">
        <lane id="J0_1_J0_0_0" index="0" allow="pedestrian" speed="11.11" length="94.60" width="2.00" shape="-4.20,99.80 -4.20,5.20"/>
        <lane id="J0_1_J0_0_1" index="1" disallow="pedestrian" speed="11.11" length="94.60" width="3.20" shape="-1.60,99.80 -1.60,5.20"/>
    </edge>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" priority="2" type="street">
        <lane id="J0_1_J0_2_0" index="0" allow="pedestrian" speed="11.11" length="69.60" width="2.00" shape="4.20,120.20 4.20,189.80"/>
        <lane id="J0_1_J0_2_1" index="1" disallow="pedestrian" speed="11.11" length="69.60" width="3.20" shape="1.60,120.20 1.60,189.80"/>
    </edge>
    <edge id="J0_1_J1_1" from="J0_1" to="J1_1" priority="2" type="street">
        <lane id="J0_1_J1_1_0" index="0" allow="pedestrian" speed="11.11" length="79.60" width="2.00" shape="10.20,105.80 89.80,105.80"/>
        <lane id="J0_1_J1_1_1" index="1" disallow="pedestrian" speed="11.11" length="79.60" width="3.20" shape="10.20,108.40 89.80,108.40"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_1" priority="2" type="street">
        <lane id="J0_2_J0_1_0" index="0" allow="pedestrian" speed="11.11" length="69.60" width="2.00" shape="-4.20,189.80 -4.20,120.20"/>
        <lane id="J0_2_J0_1_1" index="1" disallow="pedestrian" speed="11.11" length="69.60" width="3.20" shape="-1.60,189.80 -1.60,120.20"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" priority="2" type="street">
        <lane id="J0_2_J0_3_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="4.20,210.20 4.20,314.80"/>
        <lane id="J0_2_J0_3_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="1.60,210.20 1.60,314.80"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J1_2" priority="2" type="street">
        <lane id="J0_2_J1_2_0" index="0" allow="pedestrian" speed="11.11" length="79.60" width="2.00" shape="10.20,195.80 89.80,195.80"/>
        <lane id="J0_2_J1_2_1" index="1" disallow="pedestrian" speed="11.11" length="79.60" width="3.20" shape="10.20,198.40 89.80,198.40"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_2" priority="2" type="street">
        <lane id="J0_3_J0_2_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="-4.20,314.80 -4.20,210.20"/>
        <lane id="J0_3_J0_2_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="-1.60,314.80 -1.60,210.20"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" priority="2" type="street">
        <lane id="J0_3_J1_3_0" index="0" allow="pedestrian" speed="11.11" length="84.60" width="2.00" shape="5.20,315.80 89.80,315.80"/>
        <lane id="J0_3_J1_3_1" index="1" disallow="pedestrian" speed="11.11" length="84.60" width="3.20" shape="5.20,318.40 89.80,318.40"/>
    </edge>
    <edge id="J1_0_J0_0" from="J1_0" to="J0_0" priority="2" type="street">
        <lane id="J1_0_J0_0_0" index="0" allow="pedestrian" speed="11.11" length="84.60" width="2.00" shape="89.80,4.20 5.20,4.20"/>
        <lane id="J1_0_J0_0_1" index="1" disallow="pedestrian" speed="11.11" length="84.60" width="3.20" shape="89.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" priority="2" type="street">
        <lane id="J1_0_J1_1_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="104.20,10.20 104.20,99.80"/>
        <lane id="J1_0_J1_1_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="101.60,10.20 101.60,99.80"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J2_0" priority="2" type="street">
        <lane id="J1_0_J2_0_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="110.20,-4.20 208.00,-4.20"/>
        <lane id="J1_0_J2_0_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="110.20,-1.60 208.00,-1.60"/>
    </edge>
    <edge id="J1_1_J0_1" from="J1_1" to="J0_1" priority="2" type="street">
        <lane id="J1_1_J0_1_0" index="0" allow="pedestrian" speed="11.11" length="79.60" width="2.00" shape="89.80,114.20 10.20,114.20"/>
        <lane id="J1_1_J0_1_1" index="1" disallow="pedestrian" speed="11.11" length="79.60" width="3.20" shape="89.80,111.60 10.20,111.60"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" priority="2" type="street">
        <lane id="J1_1_J1_0_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="95.80,99.80 95.80,10.20"/>
        <lane id="J1_1_J1_0_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="98.40,99.80 98.40,10.20"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J2_1" priority="2" type="street">
        <lane id="J1_1_J2_1_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="110.20,105.80 199.80,105.80"/>
        <lane id="J1_1_J2_1_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="110.20,108.40 199.80,108.40"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J0_2" priority="2" type="street">
        <lane id="J1_2_J0_2_0" index="0" allow="pedestrian" speed="11.11" length="79.60" width="2.00" shape="89.80,204.20 10.20,204.20"/>
        <lane id="J1_2_J0_2_1" index="1" disallow="pedestrian" speed="11.11" length="79.60" width="3.20" shape="89.80,201.60 10.20,201.60"/>
    </edge>
    <edge id="J1_2_J1_3" from="J1_2" to="J1_3" priority="2" type="street">
        <lane id="J1_2_J1_3_0" index="0" allow="pedestrian" speed="11.11" length="99.60" width="2.00" shape="104.20,210.20 104.20,309.80"/>
        <lane id="J1_2_J1_3_1" index="1" disallow="pedestrian" speed="11.11" length="99.60" width="3.20" shape="101.60,210.20 101.60,309.80"/>
    </edge>
    <edge id="J1_2_J2_2" from="J1_2" to="J2_2" priority="2" type="street">
        <lane id="J1_2_J2_2_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="110.20,195.80 199.80,195.80"/>
        <lane id="J1_2_J2_2_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="110.20,198.40 199.80,198.40"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" priority="2" type="street">
        <lane id="J1_3_J0_3_0" index="0" allow="pedestrian" speed="11.11" length="84.60" width="2.00" shape="89.80,324.20 5.20,324.20"/>
        <lane id="J1_3_J0_3_1" index="1" disallow="pedestrian" speed="11.11" length="84.60" width="3.20" shape="89.80,321.60 5.20,321.60"/>
    </edge>
    <edge id="J1_3_J1_2" from="J1_3" to="J1_2" priority="2" type="street">
        <lane id="J1_3_J1_2_0" index="0" allow="pedestrian" speed="11.11" length="99.60" width="2.00" shape="95.80,309.80 95.80,210.20"/>
        <lane id="J1_3_J1_2_1" index="1" disallow="pedestrian" speed="11.11" length="99.60" width="3.20" shape="98.40,309.80 98.40,210.20"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" priority="2" type="street">
        <lane id="J1_3_J2_3_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="110.20,315.80 208.00,315.80"/>
        <lane id="J1_3_J2_3_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="110.20,318.40 208.00,318.40"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" priority="2" type="street">
        <lane id="J2_0_J1_0_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="208.00,4.20 110.20,4.20"/>
        <lane id="J2_0_J1_0_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="208.00,1.60 110.20,1.60"/>
    </edge>
    <edge id="J2_0_J3_0" from="J2_0" to="J3_0" priority="2" type="street">
        <lane id="J2_0_J3_0_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="212.00,-4.20 309.80,-4.20"/>
        <lane id="J2_0_J3_0_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="212.00,-1.60 309.80,-1.60"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J1_1" priority="2" type="street">
        <lane id="J2_1_J1_1_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="199.80,114.20 110.20,114.20"/>
        <lane id="J2_1_J1_1_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="199.80,111.60 110.20,111.60"/>
    </edge>
    <edge id="J2_1_J2_2" from="J2_1" to="J2_2" priority="2" type="street">
        <lane id="J2_1_J2_2_0" index="0" allow="pedestrian" speed="11.11" length="69.60" width="2.00" shape="214.20,120.20 214.20,189.80"/>
        <lane id="J2_1_J2_2_1" index="1" disallow="pedestrian" speed="11.11" length="69.60" width="3.20" shape="211.60,120.20 211.60,189.80"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" priority="2" type="street">
        <lane id="J2_1_J3_1_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="220.20,105.80 309.80,105.80"/>
        <lane id="J2_1_J3_1_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="220.20,108.40 309.80,108.40"/>
    </edge>
    <edge id="J2_2_J1_2" from="J2_2" to="J1_2" priority="2" type="street">
        <lane id="J2_2_J1_2_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="199.80,204.20 110.20,204.20"/>
        <lane id="J2_2_J1_2_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="199.80,201.60 110.20,201.60"/>
    </edge>
    <edge id="J2_2_J2_1" from="J2_2" to="J2_1" priority="2" type="street">
        <lane id="J2_2_J2_1_0" index="0" allow="pedestrian" speed="11.11" length="69.60" width="2.00" shape="205.80,189.80 205.80,120.20"/>
        <lane id="J2_2_J2_1_1" index="1" disallow="pedestrian" speed="11.11" length="69.60" width="3.20" shape="208.40,189.80 208.40,120.20"/>
    </edge>
    <edge id="J2_2_J3_2" from="J2_2" to="J3_2" priority="2" type="street">
        <lane id="J2_2_J3_2_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="220.20,195.80 309.80,195.80"/>
        <lane id="J2_2_J3_2_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="220.20,198.40 309.80,198.40"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" priority="2" type="street">
        <lane id="J2_3_J1_3_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="208.00,324.20 110.20,324.20"/>
        <lane id="J2_3_J1_3_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="208.00,321.60 110.20,321.60"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" priority="2" type="street">
        <lane id="J2_3_J3_3_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="212.00,315.80 309.80,315.80"/>
        <lane id="J2_3_J3_3_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="212.00,318.40 309.80,318.40"/>
    </edge>
    <edge id="J3_0_J2_0" from="J3_0" to="J2_0" priority="2" type="street">
        <lane id="J3_0_J2_0_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="309.80,4.20 212.00,4.20"/>
        <lane id="J3_0_J2_0_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="309.80,1.60 212.00,1.60"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_1" priority="2" type="street">
        <lane id="J3_0_J3_1_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="324.20,10.20 324.20,99.80"/>
        <lane id="J3_0_J3_1_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="321.60,10.20 321.60,99.80"/>
    </edge>
    <edge id="J3_0_J4_0" from="J3_0" to="J4_0" priority="2" type="street">
        <lane id="J3_0_J4_0_0" index="0" allow="pedestrian" speed="11.11" length="64.60" width="2.00" shape="330.20,-4.20 394.80,-4.20"/>
        <lane id="J3_0_J4_0_1" index="1" disallow="pedestrian" speed="11.11" length="64.60" width="3.20" shape="330.20,-1.60 394.80,-1.60"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" priority="2" type="street">
        <lane id="J3_1_J2_1_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="309.80,114.20 220.20,114.20"/>
        <lane id="J3_1_J2_1_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="309.80,111.60 220.20,111.60"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_0" priority="2" type="street">
        <lane id="J3_1_J3_0_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="315.80,99.80 315.80,10.20"/>
        <lane id="J3_1_J3_0_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="318.40,99.80 318.40,10.20"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" priority="2" type="street">
        <lane id="J3_1_J4_1_0" index="0" allow="pedestrian" speed="11.11" length="59.60" width="2.00" shape="330.20,105.80 389.80,105.80"/>
        <lane id="J3_1_J4_1_1" index="1" disallow="pedestrian" speed="11.11" length="59.60" width="3.20" shape="330.20,108.40 389.80,108.40"/>
    </edge>
    <edge id="J3_2_J2_2" from="J3_2" to="J2_2" priority="2" type="street">
        <lane id="J3_2_J2_2_0" index="0" allow="pedestrian" speed="11.11" length="89.60" width="2.00" shape="309.80,204.20 220.20,204.20"/>
        <lane id="J3_2_J2_2_1" index="1" disallow="pedestrian" speed="11.11" length="89.60" width="3.20" shape="309.80,201.60 220.20,201.60"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_3" priority="2" type="street">
        <lane id="J3_2_J3_3_0" index="0" allow="pedestrian" speed="11.11" length="99.60" width="2.00" shape="324.20,210.20 324.20,309.80"/>
        <lane id="J3_2_J3_3_1" index="1" disallow="pedestrian" speed="11.11" length="99.60" width="3.20" shape="321.60,210.20 321.60,309.80"/>
    </edge>
    <edge id="J3_2_J4_2" from="J3_2" to="J4_2" priority="2" type="street">
        <lane id="J3_2_J4_2_0" index="0" allow="pedestrian" speed="11.11" length="59.60" width="2.00" shape="330.20,195.80 389.80,195.80"/>
        <lane id="J3_2_J4_2_1" index="1" disallow="pedestrian" speed="11.11" length="59.60" width="3.20" shape="330.20,198.40 389.80,198.40"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" priority="2" type="street">
        <lane id="J3_3_J2_3_0" index="0" allow="pedestrian" speed="11.11" length="97.80" width="2.00" shape="309.80,324.20 212.00,324.20"/>
        <lane id="J3_3_J2_3_1" index="1" disallow="pedestrian" speed="11.11" length="97.80" width="3.20" shape="309.80,321.60 212.00,321.60"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_2" priority="2" type="street">
        <lane id="J3_3_J3_2_0" index="0" allow="pedestrian" speed="11.11" length="99.60" width="2.00" shape="315.80,309.80 315.80,210.20"/>
        <lane id="J3_3_J3_2_1" index="1" disallow="pedestrian" speed="11.11" length="99.60" width="3.20" shape="318.40,309.80 318.40,210.20"/>
    </edge>
    <edge id="J3_3_J4_3" from="J3_3" to="J4_3" priority="2" type="street">
        <lane id="J3_3_J4_3_0" index="0" allow="pedestrian" speed="11.11" length="64.60" width="2.00" shape="330.20,315.80 394.80,315.80"/>
        <lane id="J3_3_J4_3_1" index="1" disallow="pedestrian" speed="11.11" length="64.60" width="3.20" shape="330.20,318.40 394.80,318.40"/>
    </edge>
    <edge id="J4_0_J3_0" from="J4_0" to="J3_0" priority="2" type="street">
        <lane id="J4_0_J3_0_0" index="0" allow="pedestrian" speed="11.11" length="64.60" width="2.00" shape="394.80,4.20 330.20,4.20"/>
        <lane id="J4_0_J3_0_1" index="1" disallow="pedestrian" speed="11.11" length="64.60" width="3.20" shape="394.80,1.60 330.20,1.60"/>
    </edge>
    <edge id="J4_0_J4_1" from="J4_0" to="J4_1" priority="2" type="street">
        <lane id="J4_0_J4_1_0" index="0" allow="pedestrian" speed="11.11" length="94.60" width="2.00" shape="404.20,5.20 404.20,99.80"/>
        <lane id="J4_0_J4_1_1" index="1" disallow="pedestrian" speed="11.11" length="94.60" width="3.20" shape="401.60,5.20 401.60,99.80"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J3_1" priority="2" type="street">
        <lane id="J4_1_J3_1_0" index="0" allow="pedestrian" speed="11.11" length="59.60" width="2.00" shape="389.80,114.20 330.20,114.20"/>
        <lane id="J4_1_J3_1_1" index="1" disallow="pedestrian" speed="11.11" length="59.60" width="3.20" shape="389.80,111.60 330.20,111.60"/>
    </edge>
    <edge id="J4_1_J4_0" from="J4_1" to="J4_0" priority="2" type="street">
        <lane id="J4_1_J4_0_0" index="0" allow="pedestrian" speed="11.11" length="94.60" width="2.00" shape="395.80,99.80 395.80,5.20"/>
        <lane id="J4_1_J4_0_1" index="1" disallow="pedestrian" speed="11.11" length="94.60" width="3.20" shape="398.40,99.80 398.40,5.20"/>
    </edge>
    <edge id="J4_1_J4_2" from="J4_1" to="J4_2" priority="2" type="street">
        <lane id="J4_1_J4_2_0" index="0" allow="pedestrian" speed="11.11" length="69.60" width="2.00" shape="404.20,120.20 404.20,189.80"/>
        <lane id="J4_1_J4_2_1" index="1" disallow="pedestrian" speed="11.11" length="69.60" width="3.20" shape="401.60,120.20 401.60,189.80"/>
    </edge>
    <edge id="J4_2_J3_2" from="J4_2" to="J3_2" priority="2" type="street">
        <lane id="J4_2_J3_2_0" index="0" allow="pedestrian" speed="11.11" length="59.60" width="2.00" shape="389.80,204.20 330.20,204.20"/>
        <lane id="J4_2_J3_2_1" index="1" disallow="pedestrian" speed="11.11" length="59.60" width="3.20" shape="389.80,201.60 330.20,201.60"/>
    </edge>
    <edge id="J4_2_J4_1" from="J4_2" to="J4_1" priority="2" type="street">
        <lane id="J4_2_J4_1_0" index="0" allow="pedestrian" speed="11.11" length="69.60" width="2.00" shape="395.80,189.80 395.80,120.20"/>
        <lane id="J4_2_J4_1_1" index="1" disallow="pedestrian" speed="11.11" length="69.60" width="3.20" shape="398.40,189.80 398.40,120.20"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_3" priority="2" type="street">
        <lane id="J4_2_J4_3_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="404.20,210.20 404.20,314.80"/>
        <lane id="J4_2_J4_3_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="401.60,210.20 401.60,314.80"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J3_3" priority="2" type="street">
        <lane id="J4_3_J3_3_0" index="0" allow="pedestrian" speed="11.11" length="64.60" width="2.00" shape="394.80,324.20 330.20,324.20"/>
        <lane id="J4_3_J3_3_1" index="1" disallow="pedestrian" speed="11.11" length="64.60" width="3.20" shape="394.80,321.60 330.20,321.60"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_2" priority="2" type="street">
        <lane id="J4_3_J4_2_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="395.80,314.80 395.80,210.20"/>
        <lane id="J4_3_J4_2_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="398.40,314.80 398.40,210.20"/>
    </edge>

    <tlLogic id="J0_1" type="static" programID="0" offset="0">
        <phase duration="31" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J1_1" type="static" programID="0" offset="0">
        <phase duration="31" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J1_2" type="static" programID="0" offset="0">
        <phase duration="31" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_1" type="static" programID="0" offset="0">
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
    <tlLogic id="J3_1" type="static" programID="0" offset="0">
        <phase duration="31" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_2" type="static" programID="0" offset="0">
        <phase duration="31" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J4_2" type="static" programID="0" offset="0">
        <phase duration="31" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="31" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>

    <junction id="J0_0" type="priority" x="0.00" y="0.00" incLanes="J0_1_J0_0_0 J0_1_J0_0_1 J1_0_J0_0_0 J1_0_J0_0_1 :J0_0_w1_0" intLanes=":J0_0_0_0 :J0_0_1_0 :J0_0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="J0_1" type="traffic_light" x="0.00" y="110.00" incLanes="J0_2_J0_1_0 J0_2_J0_1_1 J1_1_J0_1_0 J1_1_J0_1_1 J0_0_J0_1_0 J0_0_J0_1_1 :J0_1_w1_0 :J0_1_w2_0 :J0_1_w0_0" intLanes=":J0_1_0_0 :J0_1_6_0 :J0_1_7_0 :J0_1_8_0 :J0_1_9_0 :J0_1_5_0 :J0_1_c0_0 :J0_1_c1_0 :J0_1_c2_0" shape="-5.20,120.20 5.20,120.20 5.76,117.42 6.45,116.45 7.42,115.76 8.67,115.34 10.20,115.20 10.20,104.80 7.42,104.24 6.45,103.55 5.76,102.58 5.34,101.33 5.20,99.80 -5.20,99.80" radius="5.00">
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
    <junction id="J0_2" type="priority_stop" x="0.00" y="200.00" incLanes="J0_3_J0_2_0 J0_3_J0_2_1 J1_2_J0_2_0 J1_2_J0_2_1 J0_1_J0_2_0 J0_1_J0_2_1 :J0_2_w1_0 :J0_2_w2_0 :J0_2_w0_0" intLanes=":J0_2_0_0 :J0_2_6_0 :J0_2_2_0 :J0_2_3_0 :J0_2_7_0 :J0_2_5_0 :J0_2_c0_0 :J0_2_c1_0 :J0_2_c2_0" shape="-5.20,210.20 5.20,210.20 5.76,207.42 6.45,206.45 7.42,205.76 8.67,205.34 10.20,205.20 10.20,194.80 7.42,194.24 6.45,193.55 5.76,192.58 5.34,191.33 5.20,189.80 -5.20,189.80" radius="5.00">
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
    <junction id="J0_3" type="priority" x="0.00" y="320.00" incLanes="J1_3_J0_3_0 J1_3_J0_3_1 J0_2_J0_3_0 J0_2_J0_3_1 :J0_3_w1_0" intLanes=":J0_3_0_0 :J0_3_1_0 :J0_3_c0_0" shape="5.20,325.20 5.20,314.80 -5.20,314.80 -4.91,317.98 -4.04,320.58 -2.60,322.60 -0.58,324.04 2.02,324.91" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="J1_0" type="priority_stop" x="100.00" y="0.00" incLanes="J1_1_J1_0_0 J1_1_J1_0_1 J2_0_J1_0_0 J2_0_J1_0_1 J0_0_J1_0_0 J0_0_J1_0_1 :J1_0_w1_0 :J1_0_w2_0 :J1_0_w0_0" intLanes=":J1_0_0_0 :J1_0_1_0 :J1_0_6_0 :J1_0_3_0 :J1_0_4_0 :J1_0_7_0 :J1_0_c0_0 :J1_0_c1_0 :J1_0_c2_0" shape="94.80,10.20 105.20,10.20 105.76,7.42 106.45,6.45 107.42,5.76 108.67,5.34 110.20,5.20 110.20,-5.20 89.80,-5.20 89.80,5.20 92.58,5.76 93.55,6.45 94.24,7.42 94.66,8.67" radius="5.00">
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
    <junction id="J1_1" type="traffic_light" x="100.00" y="110.00" incLanes="J2_1_J1_1_0 J2_1_J1_1_1 J1_0_J1_1_0 J1_0_J1_1_1 J0_1_J1_1_0 J0_1_J1_1_1 :J1_1_w1_0 :J1_1_w2_0 :J1_1_w0_0" intLanes=":J1_1_0_0 :J1_1_6_0 :J1_1_7_0 :J1_1_8_0 :J1_1_9_0 :J1_1_5_0 :J1_1_c0_0 :J1_1_c1_0 :J1_1_c2_0" shape="110.20,115.20 110.20,104.80 107.42,104.24 106.45,103.55 105.76,102.58 105.34,101.33 105.20,99.80 94.80,99.80 94.24,102.58 93.55,103.55 92.58,104.24 91.33,104.66 89.80,104.80 89.80,115.20" radius="5.00">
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
    <junction id="J1_2" type="traffic_light" x="100.00" y="200.00" incLanes="J1_3_J1_2_0 J1_3_J1_2_1 J2_2_J1_2_0 J2_2_J1_2_1 J0_2_J1_2_0 J0_2_J1_2_1 :J1_2_w1_0 :J1_2_w2_0 :J1_2_w0_0" intLanes=":J1_2_6_0 :J1_2_7_0 :J1_2_8_0 :J1_2_3_0 :J1_2_4_0 :J1_2_9_0 :J1_2_c0_0 :J1_2_c1_0 :J1_2_c2_0" shape="94.80,210.20 105.20,210.20 105.76,207.42 106.45,206.45 107.42,205.76 108.67,205.34 110.20,205.20 110.20,194.80 89.80,194.80 89.80,205.20 92.58,205.76 93.55,206.45 94.24,207.42 94.66,208.67" radius="5.00">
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
    <junction id="J1_3" type="priority_stop" x="100.00" y="320.00" incLanes="J2_3_J1_3_0 J2_3_J1_3_1 J1_2_J1_3_0 J1_2_J1_3_1 J0_3_J1_3_0 J0_3_J1_3_1 :J1_3_w1_0 :J1_3_w2_0 :J1_3_w0_0" intLanes=":J1_3_0_0 :J1_3_6_0 :J1_3_2_0 :J1_3_3_0 :J1_3_7_0 :J1_3_5_0 :J1_3_c0_0 :J1_3_c1_0 :J1_3_c2_0" shape="110.20,325.20 110.20,314.80 107.42,314.24 106.45,313.55 105.76,312.58 105.34,311.33 105.20,309.80 94.80,309.80 94.24,312.58 93.55,313.55 92.58,314.24 91.33,314.66 89.80,314.80 89.80,325.20" radius="5.00">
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
    <junction id="J2_0" type="priority" x="210.00" y="0.00" incLanes="J3_0_J2_0_0 J3_0_J2_0_1 J1_0_J2_0_0 J1_0_J2_0_1 :J2_0_w1_0" intLanes=":J2_0_0_0 :J2_0_1_0 :J2_0_c0_0" shape="212.00,5.20 212.00,-5.20 208.00,-5.20 208.00,5.20" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="J2_1" type="traffic_light" x="210.00" y="110.00" incLanes="J2_2_J2_1_0 J2_2_J2_1_1 J3_1_J2_1_0 J3_1_J2_1_1 J1_1_J2_1_0 J1_1_J2_1_1 :J2_1_w1_0 :J2_1_w2_0 :J2_1_w0_0" intLanes=":J2_1_6_0 :J2_1_7_0 :J2_1_8_0 :J2_1_3_0 :J2_1_4_0 :J2_1_9_0 :J2_1_c0_0 :J2_1_c1_0 :J2_1_c2_0" shape="204.80,120.20 215.20,120.20 215.76,117.42 216.45,116.45 217.42,115.76 218.67,115.34 220.20,115.20 220.20,104.80 199.80,104.80 199.80,115.20 202.58,115.76 203.55,116.45 204.24,117.42 204.66,118.67" radius="5.00">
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
    <junction id="J2_2" type="traffic_light" x="210.00" y="200.00" incLanes="J3_2_J2_2_0 J3_2_J2_2_1 J2_1_J2_2_0 J2_1_J2_2_1 J1_2_J2_2_0 J1_2_J2_2_1 :J2_2_w1_0 :J2_2_w2_0 :J2_2_w0_0" intLanes=":J2_2_0_0 :J2_2_6_0 :J2_2_7_0 :J2_2_8_0 :J2_2_9_0 :J2_2_5_0 :J2_2_c0_0 :J2_2_c1_0 :J2_2_c2_0" shape="220.20,205.20 220.20,194.80 217.42,194.24 216.45,193.55 215.76,192.58 215.34,191.33 215.20,189.80 204.80,189.80 204.24,192.58 203.55,193.55 202.58,194.24 201.33,194.66 199.80,194.80 199.80,205.20" radius="5.00">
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
    <junction id="J2_3" type="priority" x="210.00" y="320.00" incLanes="J3_3_J2_3_0 J3_3_J2_3_1 J1_3_J2_3_0 J1_3_J2_3_1 :J2_3_w1_0" intLanes=":J2_3_0_0 :J2_3_1_0 :J2_3_c0_0" shape="212.00,325.20 212.00,314.80 208.00,314.80 208.00,325.20" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="J3_0" type="priority_stop" x="320.00" y="0.00" incLanes="J3_1_J3_0_0 J3_1_J3_0_1 J4_0_J3_0_0 J4_0_J3_0_1 J2_0_J3_0_0 J2_0_J3_0_1 :J3_0_w1_0 :J3_0_w2_0 :J3_0_w0_0" intLanes=":J3_0_0_0 :J3_0_1_0 :J3_0_6_0 :J3_0_3_0 :J3_0_4_0 :J3_0_7_0 :J3_0_c0_0 :J3_0_c1_0 :J3_0_c2_0" shape="314.80,10.20 325.20,10.20 325.76,7.42 326.45,6.45 327.42,5.76 328.67,5.34 330.20,5.20 330.20,-5.20 309.80,-5.20 309.80,5.20 312.58,5.76 313.55,6.45 314.24,7.42 314.66,8.67" radius="5.00">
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
    <junction id="J3_1" type="traffic_light" x="320.00" y="110.00" incLanes="J4_1_J3_1_0 J4_1_J3_1_1 J3_0_J3_1_0 J3_0_J3_1_1 J2_1_J3_1_0 J2_1_J3_1_1 :J3_1_w1_0 :J3_1_w2_0 :J3_1_w0_0" intLanes=":J3_1_0_0 :J3_1_6_0 :J3_1_7_0 :J3_1_8_0 :J3_1_9_0 :J3_1_5_0 :J3_1_c0_0 :J3_1_c1_0 :J3_1_c2_0" shape="330.20,115.20 330.20,104.80 327.42,104.24 326.45,103.55 325.76,102.58 325.34,101.33 325.20,99.80 314.80,99.80 314.24,102.58 313.55,103.55 312.58,104.24 311.33,104.66 309.80,104.80 309.80,115.20" radius="5.00">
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
    <junction id="J3_2" type="traffic_light" x="320.00" y="200.00" incLanes="J3_3_J3_2_0 J3_3_J3_2_1 J4_2_J3_2_0 J4_2_J3_2_1 J2_2_J3_2_0 J2_2_J3_2_1 :J3_2_w1_0 :J3_2_w2_0 :J3_2_w0_0" intLanes=":J3_2_6_0 :J3_2_7_0 :J3_2_8_0 :J3_2_3_0 :J3_2_4_0 :J3_2_9_0 :J3_2_c0_0 :J3_2_c1_0 :J3_2_c2_0" shape="314.80,210.20 325.20,210.20 325.76,207.42 326.45,206.45 327.42,205.76 328.67,205.34 330.20,205.20 330.20,194.80 309.80,194.80 309.80,205.20 312.58,205.76 313.55,206.45 314.24,207.42 314.66,208.67" radius="5.00">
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
    <junction id="J3_3" type="priority_stop" x="320.00" y="320.00" incLanes="J4_3_J3_3_0 J4_3_J3_3_1 J3_2_J3_3_0 J3_2_J3_3_1 J2_3_J3_3_0 J2_3_J3_3_1 :J3_3_w1_0 :J3_3_w2_0 :J3_3_w0_0" intLanes=":J3_3_0_0 :J3_3_6_0 :J3_3_2_0 :J3_3_3_0 :J3_3_7_0 :J3_3_5_0 :J3_3_c0_0 :J3_3_c1_0 :J3_3_c2_0" shape="330.20,325.20 330.20,314.80 327.42,314.24 326.45,313.55 325.76,312.58 325.34,311.33 325.20,309.80 314.80,309.80 314.24,312.58 313.55,313.55 312.58,314.24 311.33,314.66 309.80,314.80 309.80,325.20" radius="5.00">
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
    <junction id="J4_0" type="priority" x="400.00" y="0.00" incLanes="J4_1_J4_0_0 J4_1_J4_0_1 J3_0_J4_0_0 J3_0_J4_0_1 :J4_0_w1_0" intLanes=":J4_0_0_0 :J4_0_1_0 :J4_0_c0_0" shape="394.80,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="J4_1" type="priority_stop" x="400.00" y="110.00" incLanes="J4_2_J4_1_0 J4_2_J4_1_1 J4_0_J4_1_0 J4_0_J4_1_1 J3_1_J4_1_0 J3_1_J4_1_1 :J4_1_w1_0 :J4_1_w2_0 :J4_1_w0_0" intLanes=":J4_1_6_0 :J4_1_1_0 :J4_1_2_0 :J4_1_7_0 :J4_1_4_0 :J4_1_5_0 :J4_1_c0_0 :J4_1_c1_0 :J4_1_c2_0" shape="394.80,120.20 405.20,120.20 405.20,99.80 394.80,99.80 394.24,102.58 393.55,103.55 392.58,104.24 391.33,104.66 389.80,104.80 389.80,115.20 392.58,115.76 393.55,116.45 394.24,117.42 394.66,118.67" radius="5.00">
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
    <junction id="J4_2" type="traffic_light" x="400.00" y="200.00" incLanes="J4_3_J4_2_0 J4_3_J4_2_1 J4_1_J4_2_0 J4_1_J4_2_1 J3_2_J4_2_0 J3_2_J4_2_1 :J4_2_w1_0 :J4_2_w2_0 :J4_2_w0_0" intLanes=":J4_2_6_0 :J4_2_1_0 :J4_2_2_0 :J4_2_7_0 :J4_2_8_0 :J4_2_9_0 :J4_2_c0_0 :J4_2_c1_0 :J4_2_c2_0" shape="394.80,210.20 405.20,210.20 405.20,189.80 394.80,189.80 394.24,192.58 393.55,193.55 392.58,194.24 391.33,194.66 389.80,194.80 389.80,205.20 392.58,205.76 393.55,206.45 394.24,207.42 394.66,208.67" radius="5.00">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="J4_3" type="priority" x="400.00" y="320.00" incLanes="J4_2_J4_3_0 J4_2_J4_3_1 J3_3_J4_3_0 J3_3_J4_3_1 :J4_3_w1_0" intLanes=":J4_3_0_0 :J4_3_1_0 :J4_3_c0_0" shape="405.20,314.80 394.80,314.80 394.80,325.20 397.98,324.91 400.58,324.04 402.60,322.60 404.04,320.58 404.91,317.98" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":J0_1_6_0" type="internal" x="-0.89" y="115.24" incLanes=":J0_1_1_0 J0_0_J0_1_1" intLanes=":J0_1_3_0 :J0_1_4_0 :J0_1_5_0 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_7_0" type="internal" x="2.28" y="116.20" incLanes=":J0_1_2_0" intLanes=":J0_1_5_0 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_8_0" type="internal" x="-1.03" y="103.80" incLanes=":J0_1_3_0" intLanes=":J0_1_0_0 :J0_1_1_0 :J0_1_5_0 :J0_1_c1_0 :J0_1_c2_0"/>
    <junction id=":J0_1_9_0" type="internal" x="6.20" y="107.72" incLanes=":J0_1_4_0" intLanes=":J0_1_1_0 :J0_1_c1_0 :J0_1_c2_0"/>
    <junction id=":J0_2_6_0" type="internal" x="-0.89" y="205.24" incLanes=":J0_2_1_0 J0_1_J0_2_1" intLanes=":J0_2_3_0 :J0_2_4_0 :J0_2_5_0 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_7_0" type="internal" x="6.20" y="197.72" incLanes=":J0_2_4_0" intLanes=":J0_2_1_0 :J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J1_0_6_0" type="internal" x="102.28" y="6.20" incLanes=":J1_0_2_0" intLanes=":J1_0_5_0 :J1_0_c0_0 :J1_0_c1_0"/>
    <junction id=":J1_0_7_0" type="internal" x="94.76" y="-0.89" incLanes=":J1_0_5_0 J2_0_J1_0_1" intLanes=":J1_0_1_0 :J1_0_2_0 :J1_0_3_0 :J1_0_c0_0 :J1_0_c2_0"/>
    <junction id=":J1_1_6_0" type="internal" x="105.24" y="110.89" incLanes=":J1_1_1_0 J0_1_J1_1_1" intLanes=":J1_1_3_0 :J1_1_4_0 :J1_1_5_0 :J1_1_c0_0 :J1_1_c1_0"/>
    <junction id=":J1_1_7_0" type="internal" x="106.20" y="107.72" incLanes=":J1_1_2_0" intLanes=":J1_1_5_0 :J1_1_c0_0 :J1_1_c1_0"/>
    <junction id=":J1_1_8_0" type="internal" x="93.80" y="111.03" incLanes=":J1_1_3_0" intLanes=":J1_1_0_0 :J1_1_1_0 :J1_1_5_0 :J1_1_c1_0 :J1_1_c2_0"/>
    <junction id=":J1_1_9_0" type="internal" x="97.72" y="103.80" incLanes=":J1_1_4_0" intLanes=":J1_1_1_0 :J1_1_c1_0 :J1_1_c2_0"/>
    <junction id=":J1_2_6_0" type="internal" x="93.80" y="202.28" incLanes=":J1_2_0_0" intLanes=":J1_2_3_0 :J1_2_c0_0 :J1_2_c2_0"/>
    <junction id=":J1_2_7_0" type="internal" x="106.20" y="198.97" incLanes=":J1_2_1_0" intLanes=":J1_2_3_0 :J1_2_4_0 :J1_2_5_0 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_8_0" type="internal" x="102.28" y="206.20" incLanes=":J1_2_2_0" intLanes=":J1_2_5_0 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_9_0" type="internal" x="94.76" y="199.11" incLanes=":J1_2_5_0 J2_2_J1_2_1" intLanes=":J1_2_1_0 :J1_2_2_0 :J1_2_3_0 :J1_2_c0_0 :J1_2_c2_0"/>
    <junction id=":J1_3_6_0" type="internal" x="105.24" y="320.89" incLanes=":J1_3_1_0 J0_3_J1_3_1" intLanes=":J1_3_3_0 :J1_3_4_0 :J1_3_5_0 :J1_3_c0_0 :J1_3_c1_0"/>
    <junction id=":J1_3_7_0" type="internal" x="97.72" y="313.80" incLanes=":J1_3_4_0" intLanes=":J1_3_1_0 :J1_3_c1_0 :J1_3_c2_0"/>
    <junction id=":J2_1_6_0" type="internal" x="203.80" y="112.28" incLanes=":J2_1_0_0" intLanes=":J2_1_3_0 :J2_1_c0_0 :J2_1_c2_0"/>
    <junction id=":J2_1_7_0" type="internal" x="216.20" y="108.97" incLanes=":J2_1_1_0" intLanes=":J2_1_3_0 :J2_1_4_0 :J2_1_5_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_8_0" type="internal" x="212.28" y="116.20" incLanes=":J2_1_2_0" intLanes=":J2_1_5_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_9_0" type="internal" x="204.76" y="109.11" incLanes=":J2_1_5_0 J3_1_J2_1_1" intLanes=":J2_1_1_0 :J2_1_2_0 :J2_1_3_0 :J2_1_c0_0 :J2_1_c2_0"/>
    <junction id=":J2_2_6_0" type="internal" x="215.24" y="200.89" incLanes=":J2_2_1_0 J1_2_J2_2_1" intLanes=":J2_2_3_0 :J2_2_4_0 :J2_2_5_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_7_0" type="internal" x="216.20" y="197.72" incLanes=":J2_2_2_0" intLanes=":J2_2_5_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_8_0" type="internal" x="203.80" y="201.03" incLanes=":J2_2_3_0" intLanes=":J2_2_0_0 :J2_2_1_0 :J2_2_5_0 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_2_9_0" type="internal" x="207.72" y="193.80" incLanes=":J2_2_4_0" intLanes=":J2_2_1_0 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J3_0_6_0" type="internal" x="322.28" y="6.20" incLanes=":J3_0_2_0" intLanes=":J3_0_5_0 :J3_0_c0_0 :J3_0_c1_0"/>
    <junction id=":J3_0_7_0" type="internal" x="314.76" y="-0.89" incLanes=":J3_0_5_0 J4_0_J3_0_1" intLanes=":J3_0_1_0 :J3_0_2_0 :J3_0_3_0 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_1_6_0" type="internal" x="325.24" y="110.89" incLanes=":J3_1_1_0 J2_1_J3_1_1" intLanes=":J3_1_3_0 :J3_1_4_0 :J3_1_5_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_7_0" type="internal" x="326.20" y="107.72" incLanes=":J3_1_2_0" intLanes=":J3_1_5_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_8_0" type="internal" x="313.80" y="111.03" incLanes=":J3_1_3_0" intLanes=":J3_1_0_0 :J3_1_1_0 :J3_1_5_0 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_1_9_0" type="internal" x="317.72" y="103.80" incLanes=":J3_1_4_0" intLanes=":J3_1_1_0 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_2_6_0" type="internal" x="313.80" y="202.28" incLanes=":J3_2_0_0" intLanes=":J3_2_3_0 :J3_2_c0_0 :J3_2_c2_0"/>
    <junction id=":J3_2_7_0" type="internal" x="326.20" y="198.97" incLanes=":J3_2_1_0" intLanes=":J3_2_3_0 :J3_2_4_0 :J3_2_5_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_8_0" type="internal" x="322.28" y="206.20" incLanes=":J3_2_2_0" intLanes=":J3_2_5_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_9_0" type="internal" x="314.76" y="199.11" incLanes=":J3_2_5_0 J4_2_J3_2_1" intLanes=":J3_2_1_0 :J3_2_2_0 :J3_2_3_0 :J3_2_c0_0 :J3_2_c2_0"/>
    <junction id=":J3_3_6_0" type="internal" x="325.24" y="320.89" incLanes=":J3_3_1_0 J2_3_J3_3_1" intLanes=":J3_3_3_0 :J3_3_4_0 :J3_3_5_0 :J3_3_c0_0 :J3_3_c1_0"/>
    <junction id=":J3_3_7_0" type="internal" x="317.72" y="313.80" incLanes=":J3_3_4_0" intLanes=":J3_3_1_0 :J3_3_c1_0 :J3_3_c2_0"/>
    <junction id=":J4_1_6_0" type="internal" x="393.80" y="112.28" incLanes=":J4_1_0_0" intLanes=":J4_1_3_0 :J4_1_c0_0 :J4_1_c2_0"/>
    <junction id=":J4_1_7_0" type="internal" x="400.89" y="104.76" incLanes=":J4_1_3_0 J4_2_J4_1_1" intLanes=":J4_1_0_0 :J4_1_1_0 :J4_1_5_0 :J4_1_c1_0 :J4_1_c2_0"/>
    <junction id=":J4_2_6_0" type="internal" x="393.80" y="202.28" incLanes=":J4_2_0_0" intLanes=":J4_2_3_0 :J4_2_c0_0 :J4_2_c2_0"/>
    <junction id=":J4_2_7_0" type="internal" x="400.89" y="194.76" incLanes=":J4_2_3_0 J4_3_J4_2_1" intLanes=":J4_2_0_0 :J4_2_1_0 :J4_2_5_0 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_8_0" type="internal" x="397.72" y="193.80" incLanes=":J4_2_4_0" intLanes=":J4_2_1_0 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_9_0" type="internal" x="401.03" y="206.20" incLanes=":J4_2_5_0" intLanes=":J4_2_1_0 :J4_2_2_0 :J4_2_3_0 :J4_2_c0_0 :J4_2_c2_0"/>

    <connection from="J0_0_J0_1" to="J0_1_J1_1" fromLane="1" toLane="1" via=":J0_1_4_0" tl="J0_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J0_0_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_5_0" tl="J0_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J0_0_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_4_0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_5_0" dir="l" state="m"/>
    <connection from="J0_1_J0_0" to="J0_0_J1_0" fromLane="1" toLane="1" via=":J0_0_0_0" dir="l" state="M"/>
    <connection from="J0_1_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_4_0" dir="r" state="m"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_5_0" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_4_0" tl="J1_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J0_1_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_5_0" tl="J1_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J0_2_J0_1" to="J0_1_J0_0" fromLane="1" toLane="1" via=":J0_1_0_0" tl="J0_1" linkIndex="0" dir="s" state="o"/>
    <connection from="J0_2_J0_1" to="J0_1_J1_1" fromLane="1" toLane="1" via=":J0_1_1_0" tl="J0_1" linkIndex="1" dir="l" state="o"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_3" fromLane="1" toLane="1" via=":J0_3_1_0" dir="r" state="m"/>
    <connection from="J0_2_J1_2" to="J1_2_J2_2" fromLane="1" toLane="1" via=":J1_2_4_0" tl="J1_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J0_2_J1_2" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_5_0" tl="J1_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J0_3_J0_2" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_0_0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_1_0" dir="l" state="m"/>
    <connection from="J0_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_4_0" dir="r" state="m"/>
    <connection from="J0_3_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_5_0" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to="J0_0_J0_1" fromLane="1" toLane="1" via=":J0_0_1_0" dir="r" state="m"/>
    <connection from="J1_0_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_2_0" tl="J1_1" linkIndex="2" dir="r" state="o"/>
    <connection from="J1_0_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_3_0" tl="J1_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J1_0_J2_0" to="J2_0_J3_0" fromLane="1" toLane="1" via=":J2_0_1_0" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_2_0" tl="J0_1" linkIndex="2" dir="r" state="o"/>
    <connection from="J1_1_J0_1" to="J0_1_J0_0" fromLane="1" toLane="1" via=":J0_1_3_0" tl="J0_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J1_1_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_0_0" dir="r" state="s"/>
    <connection from="J1_1_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_1_0" dir="l" state="s"/>
    <connection from="J1_1_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_4_0" tl="J2_1" linkIndex="4" dir="s" state="o"/>
    <connection from="J1_1_J2_1" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_5_0" tl="J2_1" linkIndex="5" dir="l" state="o"/>
    <connection from="J1_2_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_2_0" dir="r" state="s"/>
    <connection from="J1_2_J0_2" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_3_0" dir="l" state="s"/>
    <connection from="J1_2_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_2_0" dir="r" state="s"/>
    <connection from="J1_2_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_3_0" dir="l" state="s"/>
    <connection from="J1_2_J2_2" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_4_0" tl="J2_2" linkIndex="4" dir="r" state="o"/>
    <connection from="J1_2_J2_2" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_5_0" tl="J2_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_2" fromLane="1" toLane="1" via=":J0_3_0_0" dir="l" state="M"/>
    <connection from="J1_3_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_0_0" tl="J1_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J1_3_J1_2" to="J1_2_J2_2" fromLane="1" toLane="1" via=":J1_2_1_0" tl="J1_2" linkIndex="1" dir="l" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_1_0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_2_0" dir="r" state="m"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_3_0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to="J3_0_J4_0" fromLane="1" toLane="1" via=":J3_0_4_0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to="J3_0_J3_1" fromLane="1" toLane="1" via=":J3_0_5_0" dir="l" state="m"/>
    <connection from="J2_1_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_0_0" tl="J1_1" linkIndex="0" dir="s" state="o"/>
    <connection from="J2_1_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_1_0" tl="J1_1" linkIndex="1" dir="l" state="o"/>
    <connection from="J2_1_J2_2" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_2_0" tl="J2_2" linkIndex="2" dir="r" state="o"/>
    <connection from="J2_1_J2_2" to="J2_2_J1_2" fromLane="1" toLane="1" via=":J2_2_3_0" tl="J2_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_4_0" tl="J3_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J2_1_J3_1" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_5_0" tl="J3_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J2_2_J1_2" to="J1_2_J1_3" fromLane="1" toLane="1" via=":J1_2_2_0" tl="J1_2" linkIndex="2" dir="r" state="o"/>
    <connection from="J2_2_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_3_0" tl="J1_2" linkIndex="3" dir="s" state="o"/>
    <connection from="J2_2_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_0_0" tl="J2_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_2_J2_1" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_1_0" tl="J2_1" linkIndex="1" dir="l" state="o"/>
    <connection from="J2_2_J3_2" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_4_0" tl="J3_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J2_2_J3_2" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_5_0" tl="J3_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J2_3_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_0_0" dir="s" state="M"/>
    <connection from="J2_3_J1_3" to="J1_3_J1_2" fromLane="1" toLane="1" via=":J1_3_1_0" dir="l" state="m"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_4_0" dir="r" state="m"/>
    <connection from="J2_3_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_5_0" dir="s" state="M"/>
    <connection from="J3_0_J2_0" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_0_0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_2_0" tl="J3_1" linkIndex="2" dir="r" state="o"/>
    <connection from="J3_0_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_3_0" tl="J3_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J3_0_J4_0" to="J4_0_J4_1" fromLane="1" toLane="1" via=":J4_0_1_0" dir="l" state="m"/>
    <connection from="J3_1_J2_1" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_2_0" tl="J2_1" linkIndex="2" dir="r" state="o"/>
    <connection from="J3_1_J2_1" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_3_0" tl="J2_1" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_1_J3_0" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_0_0" dir="r" state="s"/>
    <connection from="J3_1_J3_0" to="J3_0_J4_0" fromLane="1" toLane="1" via=":J3_0_1_0" dir="l" state="s"/>
    <connection from="J3_1_J4_1" to="J4_1_J4_0" fromLane="1" toLane="1" via=":J4_1_4_0" dir="r" state="s"/>
    <connection from="J3_1_J4_1" to="J4_1_J4_2" fromLane="1" toLane="1" via=":J4_1_5_0" dir="l" state="s"/>
    <connection from="J3_2_J2_2" to="J2_2_J1_2" fromLane="1" toLane="1" via=":J2_2_0_0" tl="J2_2" linkIndex="0" dir="s" state="o"/>
    <connection from="J3_2_J2_2" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_1_0" tl="J2_2" linkIndex="1" dir="l" state="o"/>
    <connection from="J3_2_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_2_0" dir="r" state="s"/>
    <connection from="J3_2_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_3_0" dir="l" state="s"/>
    <connection from="J3_2_J4_2" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_4_0" tl="J4_2" linkIndex="4" dir="r" state="o"/>
    <connection from="J3_2_J4_2" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_5_0" tl="J4_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J3_3_J2_3" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_0_0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_0_0" tl="J3_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_3_J3_2" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_1_0" tl="J3_2" linkIndex="1" dir="l" state="o"/>
    <connection from="J3_3_J4_3" to="J4_3_J4_2" fromLane="1" toLane="1" via=":J4_3_1_0" dir="r" state="m"/>
    <connection from="J4_0_J3_0" to="J3_0_J3_1" fromLane="1" toLane="1" via=":J3_0_2_0" dir="r" state="m"/>
    <connection from="J4_0_J3_0" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_3_0" dir="s" state="M"/>
    <connection from="J4_0_J4_1" to="J4_1_J4_2" fromLane="1" toLane="1" via=":J4_1_2_0" dir="s" state="M"/>
    <connection from="J4_0_J4_1" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_3_0" dir="l" state="m"/>
    <connection from="J4_1_J3_1" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_0_0" tl="J3_1" linkIndex="0" dir="s" state="o"/>
    <connection from="J4_1_J3_1" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_1_0" tl="J3_1" linkIndex="1" dir="l" state="o"/>
    <connection from="J4_1_J4_0" to="J4_0_J3_0" fromLane="1" toLane="1" via=":J4_0_0_0" dir="r" state="M"/>
    <connection from="J4_1_J4_2" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_2_0" tl="J4_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J4_1_J4_2" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_3_0" tl="J4_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J4_2_J3_2" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_2_0" tl="J3_2" linkIndex="2" dir="r" state="o"/>
    <connection from="J4_2_J3_2" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_3_0" tl="J3_2" linkIndex="3" dir="s" state="o"/>
    <connection from="J4_2_J4_1" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_0_0" dir="r" state="m"/>
    <connection from="J4_2_J4_1" to="J4_1_J4_0" fromLane="1" toLane="1" via=":J4_1_1_0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to="J4_3_J3_3" fromLane="1" toLane="1" via=":J4_3_0_0" dir="l" state="M"/>
    <connection from="J4_3_J3_3" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_0_0" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_1_0" dir="l" state="m"/>
    <connection from="J4_3_J4_2" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_0_0" tl="J4_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_3_J4_2" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_1_0" tl="J4_2" linkIndex="1" dir="s" state="o"/>

    <connection from=":J0_0_0" to="J0_0_J1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_0_1" to="J0_0_J0_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J0_1_0" to="J0_1_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_1" to="J0_1_J1_1" fromLane="0" toLane="1" via=":J0_1_6_0" dir="l" state="m"/>
    <connection from=":J0_1_6" to="J0_1_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_1_2" to="J0_1_J0_2" fromLane="0" toLane="1" via=":J0_1_7_0" dir="r" state="m"/>
    <connection from=":J0_1_7" to="J0_1_J0_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_1_3" to="J0_1_J0_0" fromLane="0" toLane="1" via=":J0_1_8_0" dir="l" state="m"/>
    <connection from=":J0_1_8" to="J0_1_J0_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J0_1_4" to="J0_1_J1_1" fromLane="0" toLane="1" via=":J0_1_9_0" dir="r" state="m"/>
    <connection from=":J0_1_9" to="J0_1_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_1_5" to="J0_1_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":J1_0_0" to="J1_0_J0_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_0_1" to="J1_0_J2_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_0_2" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_6_0" dir="r" state="m"/>
    <connection from=":J1_0_6" to="J1_0_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_0_3" to="J1_0_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_4" to="J1_0_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_0_5" to="J1_0_J1_1" fromLane="0" toLane="1" via=":J1_0_7_0" dir="l" state="m"/>
    <connection from=":J1_0_7" to="J1_0_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_0" to="J1_1_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_1" to="J1_1_J1_0" fromLane="0" toLane="1" via=":J1_1_6_0" dir="l" state="m"/>
    <connection from=":J1_1_6" to="J1_1_J1_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_2" to="J1_1_J2_1" fromLane="0" toLane="1" via=":J1_1_7_0" dir="r" state="m"/>
    <connection from=":J1_1_7" to="J1_1_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_3" to="J1_1_J0_1" fromLane="0" toLane="1" via=":J1_1_8_0" dir="l" state="m"/>
    <connection from=":J1_1_8" to="J1_1_J0_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_4" to="J1_1_J1_0" fromLane="0" toLane="1" via=":J1_1_9_0" dir="r" state="m"/>
    <connection from=":J1_1_9" to="J1_1_J1_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_5" to="J1_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_0" to="J1_2_J0_2" fromLane="0" toLane="1" via=":J1_2_6_0" dir="r" state="m"/>
    <connection from=":J1_2_6" to="J1_2_J0_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_1" to="J1_2_J2_2" fromLane="0" toLane="1" via=":J1_2_7_0" dir="l" state="m"/>
    <connection from=":J1_2_7" to="J1_2_J2_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_2" to="J1_2_J1_3" fromLane="0" toLane="1" via=":J1_2_8_0" dir="r" state="m"/>
    <connection from=":J1_2_8" to="J1_2_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_3" to="J1_2_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_4" to="J1_2_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_5" to="J1_2_J1_3" fromLane="0" toLane="1" via=":J1_2_9_0" dir="l" state="m"/>
    <connection from=":J1_2_9" to="J1_2_J1_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_3_0" to="J1_3_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_1" to="J1_3_J1_2" fromLane="0" toLane="1" via=":J1_3_6_0" dir="l" state="m"/>
    <connection from=":J1_3_6" to="J1_3_J1_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_3_2" to="J1_3_J2_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_3_3" to="J1_3_J0_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3_4" to="J1_3_J1_2" fromLane="0" toLane="1" via=":J1_3_7_0" dir="r" state="m"/>
    <connection from=":J1_3_7" to="J1_3_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_3_5" to="J1_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_0" to="J2_0_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_1" to="J2_0_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_0" to="J2_1_J1_1" fromLane="0" toLane="1" via=":J2_1_6_0" dir="r" state="m"/>
    <connection from=":J2_1_6" to="J2_1_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_1" to="J2_1_J3_1" fromLane="0" toLane="1" via=":J2_1_7_0" dir="l" state="m"/>
    <connection from=":J2_1_7" to="J2_1_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_1_2" to="J2_1_J2_2" fromLane="0" toLane="1" via=":J2_1_8_0" dir="r" state="m"/>
    <connection from=":J2_1_8" to="J2_1_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_3" to="J2_1_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_4" to="J2_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_5" to="J2_1_J2_2" fromLane="0" toLane="1" via=":J2_1_9_0" dir="l" state="m"/>
    <connection from=":J2_1_9" to="J2_1_J2_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_2_0" to="J2_2_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_1" to="J2_2_J2_1" fromLane="0" toLane="1" via=":J2_2_6_0" dir="l" state="m"/>
    <connection from=":J2_2_6" to="J2_2_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_2_2" to="J2_2_J3_2" fromLane="0" toLane="1" via=":J2_2_7_0" dir="r" state="m"/>
    <connection from=":J2_2_7" to="J2_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_3" to="J2_2_J1_2" fromLane="0" toLane="1" via=":J2_2_8_0" dir="l" state="m"/>
    <connection from=":J2_2_8" to="J2_2_J1_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J2_2_4" to="J2_2_J2_1" fromLane="0" toLane="1" via=":J2_2_9_0" dir="r" state="m"/>
    <connection from=":J2_2_9" to="J2_2_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_5" to="J2_2_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_0" to="J2_3_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_1" to="J2_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_0" to="J3_0_J2_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_0_1" to="J3_0_J4_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_0_2" to="J3_0_J3_1" fromLane="0" toLane="1" via=":J3_0_6_0" dir="r" state="m"/>
    <connection from=":J3_0_6" to="J3_0_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_0_3" to="J3_0_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_4" to="J3_0_J4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J3_1" fromLane="0" toLane="1" via=":J3_0_7_0" dir="l" state="m"/>
    <connection from=":J3_0_7" to="J3_0_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_0" to="J3_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="0" toLane="1" via=":J3_1_6_0" dir="l" state="m"/>
    <connection from=":J3_1_6" to="J3_1_J3_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_2" to="J3_1_J4_1" fromLane="0" toLane="1" via=":J3_1_7_0" dir="r" state="m"/>
    <connection from=":J3_1_7" to="J3_1_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_3" to="J3_1_J2_1" fromLane="0" toLane="1" via=":J3_1_8_0" dir="l" state="m"/>
    <connection from=":J3_1_8" to="J3_1_J2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_1_4" to="J3_1_J3_0" fromLane="0" toLane="1" via=":J3_1_9_0" dir="r" state="m"/>
    <connection from=":J3_1_9" to="J3_1_J3_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_5" to="J3_1_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_0" to="J3_2_J2_2" fromLane="0" toLane="1" via=":J3_2_6_0" dir="r" state="m"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_1" to="J3_2_J4_2" fromLane="0" toLane="1" via=":J3_2_7_0" dir="l" state="m"/>
    <connection from=":J3_2_7" to="J3_2_J4_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_2_2" to="J3_2_J3_3" fromLane="0" toLane="1" via=":J3_2_8_0" dir="r" state="m"/>
    <connection from=":J3_2_8" to="J3_2_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_3" to="J3_2_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_4" to="J3_2_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_5" to="J3_2_J3_3" fromLane="0" toLane="1" via=":J3_2_9_0" dir="l" state="m"/>
    <connection from=":J3_2_9" to="J3_2_J3_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_3_0" to="J3_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_1" to="J3_3_J3_2" fromLane="0" toLane="1" via=":J3_3_6_0" dir="l" state="m"/>
    <connection from=":J3_3_6" to="J3_3_J3_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J3_3_2" to="J3_3_J4_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J3_3_3" to="J3_3_J2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3_4" to="J3_3_J3_2" fromLane="0" toLane="1" via=":J3_3_7_0" dir="r" state="m"/>
    <connection from=":J3_3_7" to="J3_3_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_5" to="J3_3_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_0_0" to="J4_0_J3_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_0_1" to="J4_0_J4_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_1_0" to="J4_1_J3_1" fromLane="0" toLane="1" via=":J4_1_6_0" dir="r" state="m"/>
    <connection from=":J4_1_6" to="J4_1_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_1" to="J4_1_J4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_2" to="J4_1_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_3" to="J4_1_J3_1" fromLane="0" toLane="1" via=":J4_1_7_0" dir="l" state="m"/>
    <connection from=":J4_1_7" to="J4_1_J3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_1_4" to="J4_1_J4_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_1_5" to="J4_1_J4_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_2_0" to="J4_2_J3_2" fromLane="0" toLane="1" via=":J4_2_6_0" dir="r" state="m"/>
    <connection from=":J4_2_6" to="J4_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_1" to="J4_2_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_2" to="J4_2_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_3" to="J4_2_J3_2" fromLane="0" toLane="1" via=":J4_2_7_0" dir="l" state="m"/>
    <connection from=":J4_2_7" to="J4_2_J3_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_2_4" to="J4_2_J4_1" fromLane="0" toLane="1" via=":J4_2_8_0" dir="r" state="m"/>
    <connection from=":J4_2_8" to="J4_2_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_5" to="J4_2_J4_3" fromLane="0" toLane="1" via=":J4_2_9_0" dir="l" state="m"/>
    <connection from=":J4_2_9" to="J4_2_J4_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_3_0" to="J4_3_J3_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_3_1" to="J4_3_J4_2" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":J0_0_c0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w0" to="J0_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w1" to=":J0_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_0_w1" to="J0_0_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to=":J0_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c0" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c2" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w0" to=":J0_1_c2" fromLane="0" toLane="0" tl="J0_1" linkIndex="8" dir="s" state="M"/>
    <connection from=":J0_1_w0" to="J0_1_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w1" to=":J0_1_c0" fromLane="0" toLane="0" tl="J0_1" linkIndex="6" dir="s" state="M"/>
    <connection from=":J0_1_w1" to="J0_1_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w2" to=":J0_1_c1" fromLane="0" toLane="0" tl="J0_1" linkIndex="7" dir="s" state="M"/>
    <connection from=":J0_1_w2" to="J0_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J0_1" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J1_0_w0" to=":J1_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w0" to="J1_0_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_0" to=":J1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w1" to=":J1_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w1" to="J1_0_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to=":J1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_0_w2" to=":J1_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_0_w2" to="J1_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to=":J1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c0" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c1" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_c2" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w0" to=":J1_1_c2" fromLane="0" toLane="0" tl="J1_1" linkIndex="8" dir="s" state="M"/>
    <connection from=":J1_1_w0" to="J1_1_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w1" to=":J1_1_c0" fromLane="0" toLane="0" tl="J1_1" linkIndex="6" dir="s" state="M"/>
    <connection from=":J1_1_w1" to="J1_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J1_1" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w2" to=":J1_1_c1" fromLane="0" toLane="0" tl="J1_1" linkIndex="7" dir="s" state="M"/>
    <connection from=":J1_1_w2" to="J1_1_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c0" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c1" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w0" to=":J1_2_c2" fromLane="0" toLane="0" tl="J1_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J1_2_w0" to="J1_2_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J1_2" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w1" to=":J1_2_c0" fromLane="0" toLane="0" tl="J1_2" linkIndex="6" dir="s" state="M"/>
    <connection from=":J1_2_w1" to="J1_2_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w2" to=":J1_2_c1" fromLane="0" toLane="0" tl="J1_2" linkIndex="7" dir="s" state="M"/>
    <connection from=":J1_2_w2" to="J1_2_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J2_0_w0" to="J2_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J2_0" to=":J2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0_w1" to=":J2_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_0_w1" to="J2_0_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to=":J2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c0" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c2" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w0" to=":J2_1_c2" fromLane="0" toLane="0" tl="J2_1" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_1_w0" to="J2_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w1" to=":J2_1_c0" fromLane="0" toLane="0" tl="J2_1" linkIndex="6" dir="s" state="M"/>
    <connection from=":J2_1_w1" to="J2_1_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w2" to=":J2_1_c1" fromLane="0" toLane="0" tl="J2_1" linkIndex="7" dir="s" state="M"/>
    <connection from=":J2_1_w2" to="J2_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c0" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c1" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c2" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w0" to=":J2_2_c2" fromLane="0" toLane="0" tl="J2_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_2_w0" to="J2_2_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w1" to=":J2_2_c0" fromLane="0" toLane="0" tl="J2_2" linkIndex="6" dir="s" state="M"/>
    <connection from=":J2_2_w1" to="J2_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w2" to=":J2_2_c1" fromLane="0" toLane="0" tl="J2_2" linkIndex="7" dir="s" state="M"/>
    <connection from=":J2_2_w2" to="J2_2_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c0" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w0" to="J2_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w1" to=":J2_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J2_3_w1" to="J2_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J2_3" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c1" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c2" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w0" to=":J3_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w0" to="J3_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w1" to=":J3_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w1" to="J3_0_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J3_0" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w2" to=":J3_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_0_w2" to="J3_0_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c0" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c2" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w0" to=":J3_1_c2" fromLane="0" toLane="0" tl="J3_1" linkIndex="8" dir="s" state="M"/>
    <connection from=":J3_1_w0" to="J3_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w1" to=":J3_1_c0" fromLane="0" toLane="0" tl="J3_1" linkIndex="6" dir="s" state="M"/>
    <connection from=":J3_1_w1" to="J3_1_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w2" to=":J3_1_c1" fromLane="0" toLane="0" tl="J3_1" linkIndex="7" dir="s" state="M"/>
    <connection from=":J3_1_w2" to="J3_1_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c0" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c1" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_c2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w0" to=":J3_2_c2" fromLane="0" toLane="0" tl="J3_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J3_2_w0" to="J3_2_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to=":J3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w1" to=":J3_2_c0" fromLane="0" toLane="0" tl="J3_2" linkIndex="6" dir="s" state="M"/>
    <connection from=":J3_2_w1" to="J3_2_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to=":J3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2_w2" to=":J3_2_c1" fromLane="0" toLane="0" tl="J3_2" linkIndex="7" dir="s" state="M"/>
    <connection from=":J3_2_w2" to="J3_2_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to=":J3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c0" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c1" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_c2" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w0" to=":J3_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w0" to="J3_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w1" to=":J3_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w1" to="J3_3_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w2" to=":J3_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J3_3_w2" to="J3_3_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J3_3" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_c0" to=":J4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w0" to="J4_0_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_0" to=":J4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w1" to=":J4_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_0_w1" to="J4_0_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J4_0" to=":J4_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c0" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c2" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w0" to=":J4_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w0" to="J4_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w1" to=":J4_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w1" to="J4_1_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J4_1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w2" to=":J4_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w2" to="J4_1_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c0" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c1" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c2" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w0" to=":J4_2_c2" fromLane="0" toLane="0" tl="J4_2" linkIndex="8" dir="s" state="M"/>
    <connection from=":J4_2_w0" to="J4_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_2" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w1" to=":J4_2_c0" fromLane="0" toLane="0" tl="J4_2" linkIndex="6" dir="s" state="M"/>
    <connection from=":J4_2_w1" to="J4_2_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w2" to=":J4_2_c1" fromLane="0" toLane="0" tl="J4_2" linkIndex="7" dir="s" state="M"/>
    <connection from=":J4_2_w2" to="J4_2_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c0" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w0" to="J4_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w1" to=":J4_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w1" to="J4_3_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J4_3" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
