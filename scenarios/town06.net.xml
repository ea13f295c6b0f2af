<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:41:37.585559+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town06.nod.xml"/>
        <edge-files value="town06.edg.xml"/>
        <connection-files value="town06.con.xml"/>
        <type-files value="town06.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town06.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,750.00,390.00" origBoundary="0.00,0.00,750.00,390.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.20"/>
    <type id="boulevard" priority="5" numLanes="3" speed="13.89" width="3.20"/>
    <type id="side" priority="2" numLanes="1" speed="8.33" width="3.20"/>

    <edge id=":J0_0_0" function="internal">
        <lane id=":J0_0_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="-4.80,8.90 -3.94,2.91 -1.37,-1.37 2.91,-3.94 8.90,-4.80"/>
        <lane id=":J0_0_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="-1.60,8.90 -0.94,4.31 1.03,1.02 4.31,-0.94 8.90,-1.60"/>
    </edge>
    <edge id=":J0_0_2" function="internal">
        <lane id=":J0_0_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="8.90,4.80 8.20,4.90"/>
        <lane id=":J0_0_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="8.90,1.60 5.71,2.06 3.42,3.43 2.54,4.90"/>
    </edge>
    <edge id=":J0_0_4" function="internal">
        <lane id=":J0_0_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="8.20,4.90 7.11,5.06 5.83,5.83 5.06,7.11 4.80,8.90"/>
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
        <lane id=":J0_1_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="-8.00,149.80 -7.50,138.51 -6.40,130.37 -5.30,122.85 -4.80,113.40"/>
        <lane id=":J0_1_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="-4.80,149.80 -4.30,138.51 -3.20,130.37 -2.10,122.85 -1.60,113.40"/>
    </edge>
    <edge id=":J0_1_2" function="internal">
        <lane id=":J0_1_2_0" index="0" disallow="pedestrian" speed="11.77" length="8.38" width="3.20" shape="-1.60,149.80 -0.90,141.45"/>
        <lane id=":J0_1_2_1" index="1" disallow="pedestrian" speed="11.27" length="7.31" width="3.20" shape="-1.60,149.80 -0.90,142.53"/>
    </edge>
    <edge id=":J0_1_9" function="internal">
        <lane id=":J0_1_9_0" index="0" disallow="pedestrian" speed="11.77" length="23.57" width="3.20" shape="-0.90,141.45 -0.69,139.04 2.02,131.35 6.56,126.74 12.90,125.20"/>
        <lane id=":J0_1_9_1" index="1" disallow="pedestrian" speed="11.27" length="21.85" width="3.20" shape="-0.90,142.53 -0.69,140.44 2.02,133.75 6.56,129.74 12.90,128.40"/>
    </edge>
    <edge id=":J0_1_4" function="internal">
        <lane id=":J0_1_4_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="12.90,141.20 9.36,141.74 6.83,143.35 5.44,145.80"/>
    </edge>
    <edge id=":J0_1_5" function="internal">
        <lane id=":J0_1_5_0" index="0" disallow="pedestrian" speed="10.75" length="22.41" width="3.20" shape="12.90,131.60 6.56,130.46 2.03,127.05 -0.69,121.36 -1.14,117.40"/>
    </edge>
    <edge id=":J0_1_10" function="internal">
        <lane id=":J0_1_10_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="5.44,145.80 5.31,146.04 4.80,149.80"/>
    </edge>
    <edge id=":J0_1_11" function="internal">
        <lane id=":J0_1_11_0" index="0" disallow="pedestrian" speed="10.75" length="4.03" width="3.20" shape="-1.14,117.40 -1.60,113.40"/>
    </edge>
    <edge id=":J0_1_6" function="internal">
        <lane id=":J0_1_6_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="4.80,113.40 5.31,117.16 6.82,119.85 8.90,121.17"/>
    </edge>
    <edge id=":J0_1_7" function="internal">
        <lane id=":J0_1_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="4.80,113.40 4.80,149.80"/>
        <lane id=":J0_1_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="1.60,113.40 1.60,149.80"/>
    </edge>
    <edge id=":J0_1_12" function="internal">
        <lane id=":J0_1_12_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="8.90,121.17 9.36,121.46 12.90,122.00"/>
    </edge>
    <edge id=":J0_1_c0" function="crossing" crossingEdges="J0_1_J0_2 J0_2_J0_1.L">
        <lane id=":J0_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="6.40,147.80 -9.60,147.80" outlineShape="6.50,149.80 -9.70,149.80 -9.48,145.80 7.20,145.80 7.12,145.91 6.58,147.66"/>
    </edge>
    <edge id=":J0_1_c1" function="crossing" crossingEdges="J0_1_J1_1 J1_1_J0_1.L">
        <lane id=":J0_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="10.90,120.40 10.90,142.80" outlineShape="12.90,120.30 12.90,142.90 10.91,142.99 9.29,143.58 8.90,143.88 8.90,119.32 9.29,119.62 10.91,120.21"/>
    </edge>
    <edge id=":J0_1_c2" function="crossing" crossingEdges="J0_1_J0_0 J0_0_J0_1">
        <lane id=":J0_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,115.40 6.40,115.40" outlineShape="-6.50,113.40 6.50,113.40 6.58,115.54 7.12,117.29 7.20,117.40 -6.52,117.40"/>
    </edge>
    <edge id=":J0_1_w0" function="walkingarea">
        <lane id=":J0_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.83" width="4.00" shape="-6.40,113.40 -8.90,113.40 -12.10,149.80 -9.60,149.80 -9.36,142.03 -8.77,136.30 -8.00,131.60 -7.23,126.90 -6.64,121.17"/>
    </edge>
    <edge id=":J0_1_w1" function="walkingarea">
        <lane id=":J0_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="6.40,149.80 8.90,149.80 12.90,145.80 12.90,142.80 10.91,142.99 9.29,143.58 8.03,144.55 7.12,145.91 6.58,147.66"/>
    </edge>
    <edge id=":J0_1_w2" function="walkingarea">
        <lane id=":J0_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="12.90,120.40 12.90,117.40 8.90,113.40 6.40,113.40 6.58,115.54 7.12,117.29 8.03,118.65 9.29,119.62 10.91,120.21"/>
    </edge>
    <edge id=":J0_1_J1_1_bay_0" function="internal">
        <lane id=":J0_1_J1_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="93.00,122.00 97.21,121.50 100.00,120.40 102.79,119.30 107.00,118.80"/>
        <lane id=":J0_1_J1_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="93.00,125.20 97.21,124.70 100.00,123.60 102.79,122.50 107.00,122.00"/>
        <lane id=":J0_1_J1_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="93.00,128.40 97.21,127.90 100.00,126.80 102.79,125.70 107.00,125.20"/>
        <lane id=":J0_1_J1_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="93.00,128.40 107.00,128.40"/>
    </edge>
    <edge id=":J0_1_J1_1_bay_w0" function="walkingarea">
        <lane id=":J0_1_J1_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="107.00,117.20 107.00,114.20 93.00,117.40 93.00,120.40 96.03,120.16 98.23,119.57 100.00,118.80 101.77,118.03 103.97,117.44"/>
    </edge>
    <edge id=":J0_2_0" function="internal">
        <lane id=":J0_2_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="-8.00,279.80 -7.50,268.51 -6.40,260.37 -5.30,252.85 -4.80,243.40"/>
        <lane id=":J0_2_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="-4.80,279.80 -4.30,268.51 -3.20,260.37 -2.10,252.85 -1.60,243.40"/>
    </edge>
    <edge id=":J0_2_2" function="internal">
        <lane id=":J0_2_2_0" index="0" disallow="pedestrian" speed="11.77" length="8.38" width="3.20" shape="-1.60,279.80 -0.90,271.45"/>
        <lane id=":J0_2_2_1" index="1" disallow="pedestrian" speed="11.27" length="7.31" width="3.20" shape="-1.60,279.80 -0.90,272.53"/>
    </edge>
    <edge id=":J0_2_9" function="internal">
        <lane id=":J0_2_9_0" index="0" disallow="pedestrian" speed="11.77" length="23.57" width="3.20" shape="-0.90,271.45 -0.69,269.04 2.02,261.35 6.56,256.74 12.90,255.20"/>
        <lane id=":J0_2_9_1" index="1" disallow="pedestrian" speed="11.27" length="21.85" width="3.20" shape="-0.90,272.53 -0.69,270.44 2.02,263.75 6.56,259.74 12.90,258.40"/>
    </edge>
    <edge id=":J0_2_4" function="internal">
        <lane id=":J0_2_4_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="12.90,271.20 9.36,271.74 6.82,273.35 5.44,275.80"/>
    </edge>
    <edge id=":J0_2_5" function="internal">
        <lane id=":J0_2_5_0" index="0" disallow="pedestrian" speed="10.75" length="22.41" width="3.20" shape="12.90,261.60 6.56,260.46 2.03,257.05 -0.69,251.36 -1.14,247.40"/>
    </edge>
    <edge id=":J0_2_10" function="internal">
        <lane id=":J0_2_10_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="5.44,275.80 5.31,276.04 4.80,279.80"/>
    </edge>
    <edge id=":J0_2_11" function="internal">
        <lane id=":J0_2_11_0" index="0" disallow="pedestrian" speed="10.75" length="4.03" width="3.20" shape="-1.14,247.40 -1.60,243.40"/>
    </edge>
    <edge id=":J0_2_6" function="internal">
        <lane id=":J0_2_6_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="4.80,243.40 5.31,247.16 6.82,249.85 8.90,251.17"/>
    </edge>
    <edge id=":J0_2_7" function="internal">
        <lane id=":J0_2_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="4.80,243.40 4.80,279.80"/>
        <lane id=":J0_2_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="1.60,243.40 1.60,279.80"/>
    </edge>
    <edge id=":J0_2_12" function="internal">
        <lane id=":J0_2_12_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="8.90,251.17 9.36,251.46 12.90,252.00"/>
    </edge>
    <edge id=":J0_2_c0" function="crossing" crossingEdges="J0_2_J0_3 J0_3_J0_2.L">
        <lane id=":J0_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="6.40,277.80 -9.60,277.80" outlineShape="6.50,279.80 -9.70,279.80 -9.48,275.80 7.20,275.80 7.12,275.91 6.58,277.66"/>
    </edge>
    <edge id=":J0_2_c1" function="crossing" crossingEdges="J0_2_J1_2 J1_2_J0_2.L">
        <lane id=":J0_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="10.90,250.40 10.90,272.80" outlineShape="12.90,250.30 12.90,272.80 10.91,272.99 9.29,273.58 8.90,273.88 8.90,249.32 9.29,249.62 10.91,250.21"/>
    </edge>
    <edge id=":J0_2_c2" function="crossing" crossingEdges="J0_2_J0_1 J0_1_J0_2">
        <lane id=":J0_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,245.40 6.40,245.40" outlineShape="-6.50,243.40 6.50,243.40 6.58,245.54 7.12,247.29 7.20,247.40 -6.52,247.40"/>
    </edge>
    <edge id=":J0_2_w0" function="walkingarea">
        <lane id=":J0_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.83" width="4.00" shape="-6.40,243.40 -8.90,243.40 -12.10,279.80 -9.60,279.80 -9.36,272.03 -8.77,266.30 -8.00,261.60 -7.23,256.90 -6.64,251.17"/>
    </edge>
    <edge id=":J0_2_w1" function="walkingarea">
        <lane id=":J0_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="6.40,279.80 8.90,279.80 12.90,275.80 12.90,272.80 10.91,272.99 9.29,273.58 8.03,274.55 7.12,275.91 6.58,277.66"/>
    </edge>
    <edge id=":J0_2_w2" function="walkingarea">
        <lane id=":J0_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="12.90,250.40 12.90,247.40 8.90,243.40 6.40,243.40 6.58,245.54 7.12,247.29 8.03,248.65 9.29,249.62 10.91,250.21"/>
    </edge>
    <edge id=":J0_2_J0_1_bay_0" function="internal">
        <lane id=":J0_2_J0_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-4.80,187.00 -5.30,182.79 -6.40,180.00 -7.50,177.21 -8.00,173.00"/>
        <lane id=":J0_2_J0_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,187.00 -2.10,182.79 -3.20,180.00 -4.30,177.21 -4.80,173.00"/>
        <lane id=":J0_2_J0_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,187.00 -1.60,173.00"/>
    </edge>
    <edge id=":J0_2_J0_1_bay_w0" function="walkingarea">
        <lane id=":J0_2_J0_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="-9.60,173.00 -12.10,173.00 -8.90,187.00 -6.40,187.00 -6.64,183.97 -7.23,181.77 -8.00,180.00 -8.77,178.23 -9.36,176.03"/>
    </edge>
    <edge id=":J0_3_0" function="internal">
        <lane id=":J0_3_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="8.90,394.80 2.91,393.94 -1.37,391.38 -3.94,387.09 -4.80,381.10"/>
        <lane id=":J0_3_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="8.90,391.60 4.31,390.94 1.03,388.98 -0.94,385.69 -1.60,381.10"/>
    </edge>
    <edge id=":J0_3_2" function="internal">
        <lane id=":J0_3_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="4.80,381.10 4.90,381.80"/>
        <lane id=":J0_3_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="1.60,381.10 2.06,384.29 3.43,386.58 4.90,387.46"/>
    </edge>
    <edge id=":J0_3_4" function="internal">
        <lane id=":J0_3_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="4.90,381.80 5.06,382.89 5.83,384.18 7.11,384.94 8.90,385.20"/>
        <lane id=":J0_3_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="4.90,387.46 5.71,387.94 8.90,388.40"/>
    </edge>
    <edge id=":J0_3_c0" function="crossing" crossingEdges="J0_3_J1_3 J1_3_J0_3">
        <lane id=":J0_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.90,383.60 6.90,396.40" outlineShape="8.90,383.60 8.90,396.40 4.90,396.04 4.90,396.40 4.90,383.60 6.43,381.46 6.47,381.86 6.68,382.49 7.03,382.97 7.51,383.32 8.14,383.53"/>
    </edge>
    <edge id=":J0_3_w0" function="walkingarea">
        <lane id=":J0_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="-6.40,381.10 -8.90,381.10 -8.41,386.54 -6.92,390.99 -4.45,394.45 -0.99,396.92 3.46,398.41 8.90,398.90 8.90,396.40 4.23,395.98 0.40,394.70 -2.58,392.58 -4.70,389.60 -5.98,385.77"/>
    </edge>
    <edge id=":J0_3_w1" function="walkingarea">
        <lane id=":J0_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="8.90,383.60 8.90,381.10 6.40,381.10 6.47,381.86 6.68,382.49 7.03,382.97 7.51,383.32 8.14,383.53"/>
    </edge>
    <edge id=":J0_3_J0_2_bay_0" function="internal">
        <lane id=":J0_3_J0_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-4.80,317.00 -5.30,312.79 -6.40,310.00 -7.50,307.21 -8.00,303.00"/>
        <lane id=":J0_3_J0_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,317.00 -2.10,312.79 -3.20,310.00 -4.30,307.21 -4.80,303.00"/>
        <lane id=":J0_3_J0_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="-1.60,317.00 -1.60,303.00"/>
    </edge>
    <edge id=":J0_3_J0_2_bay_w0" function="walkingarea">
        <lane id=":J0_3_J0_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="-9.60,303.00 -12.10,303.00 -8.90,317.00 -6.40,317.00 -6.64,313.97 -7.23,311.77 -8.00,310.00 -8.77,308.23 -9.36,306.03"/>
    </edge>
    <edge id=":J1_0_0" function="internal">
        <lane id=":J1_0_0_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="148.40,13.40 147.89,9.64 146.38,6.95 143.84,5.34 140.30,4.80"/>
    </edge>
    <edge id=":J1_0_1" function="internal">
        <lane id=":J1_0_1_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="148.40,13.40 149.11,6.84 151.23,2.15 154.76,-0.66 159.70,-1.60"/>
    </edge>
    <edge id=":J1_0_2" function="internal">
        <lane id=":J1_0_2_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="159.70,4.80 156.16,5.34 153.62,6.95 152.24,9.40"/>
    </edge>
    <edge id=":J1_0_3" function="internal">
        <lane id=":J1_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="159.70,4.80 140.30,4.80"/>
        <lane id=":J1_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="159.70,1.60 140.30,1.60"/>
    </edge>
    <edge id=":J1_0_8" function="internal">
        <lane id=":J1_0_8_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="152.24,9.40 152.11,9.64 151.60,13.40"/>
    </edge>
    <edge id=":J1_0_5" function="internal">
        <lane id=":J1_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="140.30,-4.80 159.70,-4.80"/>
        <lane id=":J1_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="140.30,-1.60 159.70,-1.60"/>
    </edge>
    <edge id=":J1_0_7" function="internal">
        <lane id=":J1_0_7_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="140.30,-1.60 144.07,-0.88"/>
    </edge>
    <edge id=":J1_0_9" function="internal">
        <lane id=":J1_0_9_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="144.07,-0.88 145.24,-0.66 148.78,2.15 150.89,6.84 151.60,13.40"/>
    </edge>
    <edge id=":J1_0_c0" function="crossing" crossingEdges="J1_0_J1_1 J1_1_J1_0">
        <lane id=":J1_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,11.40 146.80,11.40" outlineShape="153.30,13.40 146.70,13.40 146.62,11.26 146.08,9.51 146.00,9.40 154.00,9.40 153.92,9.51 153.38,11.26"/>
    </edge>
    <edge id=":J1_0_c1" function="crossing" crossingEdges="J1_0_J2_0 J2_0_J1_0">
        <lane id=":J1_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="157.70,-6.40 157.70,6.40" outlineShape="159.70,-6.40 159.70,6.50 157.71,6.59 156.09,7.18 155.70,7.48 155.70,-6.40"/>
    </edge>
    <edge id=":J1_0_c2" function="crossing" crossingEdges="J1_0_J0_0 J0_0_J1_0">
        <lane id=":J1_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="142.30,6.40 142.30,-6.40" outlineShape="140.30,6.50 140.30,-6.50 144.30,-6.40 144.30,7.48 143.91,7.18 142.29,6.59"/>
    </edge>
    <edge id=":J1_0_w0" function="walkingarea">
        <lane id=":J1_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="140.30,6.40 140.30,8.90 144.80,13.40 146.80,13.40 146.62,11.26 146.08,9.51 145.18,8.15 143.91,7.18 142.29,6.59"/>
    </edge>
    <edge id=":J1_0_w1" function="walkingarea">
        <lane id=":J1_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="153.20,13.40 155.20,13.40 159.70,8.90 159.70,6.40 157.71,6.59 156.09,7.18 154.82,8.15 153.92,9.51 153.38,11.26"/>
    </edge>
    <edge id=":J1_0_w2" function="walkingarea">
        <lane id=":J1_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="155.70,-6.40 159.70,-6.40 159.70,-8.90 140.30,-8.90 140.30,-6.40 144.30,-6.40"/>
    </edge>
    <edge id=":J1_0_J2_0_bay_0" function="internal">
        <lane id=":J1_0_J2_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="243.00,-4.80 247.21,-5.30 250.00,-6.40 252.79,-7.50 257.00,-8.00"/>
        <lane id=":J1_0_J2_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="243.00,-1.60 247.21,-2.10 250.00,-3.20 252.79,-4.30 257.00,-4.80"/>
        <lane id=":J1_0_J2_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="243.00,-1.60 257.00,-1.60"/>
    </edge>
    <edge id=":J1_0_J2_0_bay_w0" function="walkingarea">
        <lane id=":J1_0_J2_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="257.00,-9.60 257.00,-12.10 243.00,-8.90 243.00,-6.40 246.03,-6.64 248.23,-7.23 250.00,-8.00 251.77,-8.77 253.97,-9.36"/>
    </edge>
    <edge id=":J1_1_0" function="internal">
        <lane id=":J1_1_0_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="148.40,149.80 147.93,144.64 146.50,140.95 144.80,139.37"/>
    </edge>
    <edge id=":J1_1_1" function="internal">
        <lane id=":J1_1_1_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="148.40,149.80 148.40,110.20"/>
    </edge>
    <edge id=":J1_1_2" function="internal">
        <lane id=":J1_1_2_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="148.40,149.80 149.07,140.44"/>
    </edge>
    <edge id=":J1_1_16" function="internal">
        <lane id=":J1_1_16_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="144.80,139.37 144.12,138.74 140.80,138.00"/>
    </edge>
    <edge id=":J1_1_17" function="internal">
        <lane id=":J1_1_17_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="149.07,140.44 151.10,133.75 154.48,129.74 159.20,128.40"/>
    </edge>
    <edge id=":J1_1_3" function="internal">
        <lane id=":J1_1_3_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="159.20,141.20 155.88,141.74 153.50,143.35 152.20,145.80"/>
    </edge>
    <edge id=":J1_1_4" function="internal">
        <lane id=":J1_1_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="159.20,141.20 153.70,140.70 150.00,139.60 146.30,138.50 140.80,138.00"/>
        <lane id=":J1_1_4_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="159.20,138.00 153.70,137.50 150.00,136.40 146.30,135.30 140.80,134.80"/>
        <lane id=":J1_1_4_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="159.20,134.80 153.70,134.30 150.00,133.20 146.30,132.10 140.80,131.60"/>
    </edge>
    <edge id=":J1_1_7" function="internal">
        <lane id=":J1_1_7_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="159.20,131.60 155.53,130.56"/>
    </edge>
    <edge id=":J1_1_18" function="internal">
        <lane id=":J1_1_18_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="152.20,145.80 152.07,146.04 151.60,149.80"/>
    </edge>
    <edge id=":J1_1_19" function="internal">
        <lane id=":J1_1_19_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="155.53,130.56 154.47,130.26 151.10,126.25 149.08,119.56 148.40,110.20"/>
    </edge>
    <edge id=":J1_1_8" function="internal">
        <lane id=":J1_1_8_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="151.60,110.20 152.07,115.36 153.50,119.05 155.20,120.63"/>
    </edge>
    <edge id=":J1_1_9" function="internal">
        <lane id=":J1_1_9_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="151.60,110.20 151.60,149.80"/>
    </edge>
    <edge id=":J1_1_10" function="internal">
        <lane id=":J1_1_10_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="151.60,110.20 150.93,119.56"/>
    </edge>
    <edge id=":J1_1_20" function="internal">
        <lane id=":J1_1_20_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="155.20,120.63 155.88,121.26 159.20,122.00"/>
    </edge>
    <edge id=":J1_1_21" function="internal">
        <lane id=":J1_1_21_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="150.93,119.56 148.90,126.25 145.52,130.26 140.80,131.60"/>
    </edge>
    <edge id=":J1_1_11" function="internal">
        <lane id=":J1_1_11_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="140.80,118.80 144.13,118.26 146.50,116.65 147.80,114.20"/>
    </edge>
    <edge id=":J1_1_12" function="internal">
        <lane id=":J1_1_12_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="140.80,118.80 146.30,119.30 150.00,120.40 153.70,121.50 159.20,122.00"/>
        <lane id=":J1_1_12_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="140.80,122.00 146.30,122.50 150.00,123.60 153.70,124.70 159.20,125.20"/>
        <lane id=":J1_1_12_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="140.80,125.20 146.30,125.70 150.00,126.80 153.70,127.90 159.20,128.40"/>
    </edge>
    <edge id=":J1_1_15" function="internal">
        <lane id=":J1_1_15_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="140.80,128.40 144.47,129.44"/>
    </edge>
    <edge id=":J1_1_22" function="internal">
        <lane id=":J1_1_22_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="147.80,114.20 147.93,113.96 148.40,110.20"/>
    </edge>
    <edge id=":J1_1_23" function="internal">
        <lane id=":J1_1_23_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="144.47,129.44 145.53,129.74 148.90,133.75 150.92,140.44 151.60,149.80"/>
    </edge>
    <edge id=":J1_1_c0" function="crossing" crossingEdges="J1_1_J1_2 J1_2_J1_1">
        <lane id=":J1_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,147.80 146.80,147.80" outlineShape="153.30,149.80 146.70,149.80 146.63,146.68 146.46,145.80 153.93,145.80 153.87,145.91 153.37,147.66"/>
    </edge>
    <edge id=":J1_1_c1" function="crossing" crossingEdges="J1_1_J2_1 J2_1_J1_1.L">
        <lane id=":J1_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="157.20,120.40 157.20,142.80" outlineShape="159.20,120.30 159.20,142.90 157.37,142.99 155.87,143.58 155.20,144.13 155.20,118.46 155.87,119.27 157.37,120.12"/>
    </edge>
    <edge id=":J1_1_c2" function="crossing" crossingEdges="J1_1_J1_0 J1_0_J1_1">
        <lane id=":J1_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,112.20 153.20,112.20" outlineShape="146.70,110.20 153.30,110.20 153.37,113.32 153.54,114.20 146.07,114.20 146.13,114.09 146.63,112.34"/>
    </edge>
    <edge id=":J1_1_c3" function="crossing" crossingEdges="J1_1_J0_1 J0_1_J1_1.L">
        <lane id=":J1_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="142.80,139.60 142.80,117.20" outlineShape="140.80,139.70 140.80,117.10 142.63,117.01 144.13,116.42 144.80,115.87 144.80,141.54 144.13,140.73 142.63,139.88"/>
    </edge>
    <edge id=":J1_1_w0" function="walkingarea">
        <lane id=":J1_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="140.80,139.60 140.80,142.60 144.80,149.80 146.80,149.80 146.63,146.68 146.13,144.13 145.30,142.15 144.13,140.73 142.63,139.88"/>
    </edge>
    <edge id=":J1_1_w1" function="walkingarea">
        <lane id=":J1_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="153.20,149.80 155.20,149.80 159.20,145.80 159.20,142.80 157.37,142.99 155.87,143.58 154.70,144.55 153.87,145.91 153.37,147.66"/>
    </edge>
    <edge id=":J1_1_w2" function="walkingarea">
        <lane id=":J1_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="159.20,120.40 159.20,117.40 155.20,110.20 153.20,110.20 153.37,113.32 153.87,115.87 154.70,117.85 155.87,119.27 157.37,120.12"/>
    </edge>
    <edge id=":J1_1_w3" function="walkingarea">
        <lane id=":J1_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="146.80,110.20 144.80,110.20 140.80,114.20 140.80,117.20 142.63,117.01 144.13,116.42 145.30,115.45 146.13,114.09 146.63,112.34"/>
    </edge>
    <edge id=":J1_1_J0_1_bay_0" function="internal">
        <lane id=":J1_1_J0_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,138.00 52.79,138.50 50.00,139.60 47.21,140.70 43.00,141.20"/>
        <lane id=":J1_1_J0_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,134.80 52.79,135.30 50.00,136.40 47.21,137.50 43.00,138.00"/>
        <lane id=":J1_1_J0_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,131.60 52.79,132.10 50.00,133.20 47.21,134.30 43.00,134.80"/>
        <lane id=":J1_1_J0_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,131.60 43.00,131.60"/>
    </edge>
    <edge id=":J1_1_J0_1_bay_w0" function="walkingarea">
        <lane id=":J1_1_J0_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="43.00,142.80 43.00,145.80 46.03,145.56 48.23,144.97 50.00,144.20 51.77,143.43 53.97,142.84 57.00,142.60 57.00,139.60 53.97,139.84 51.77,140.43 50.00,141.20 48.23,141.97 46.03,142.56"/>
    </edge>
    <edge id=":J1_1_J2_1_bay_0" function="internal">
        <lane id=":J1_1_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,122.00 247.21,121.50 250.00,120.40 252.79,119.30 257.00,118.80"/>
        <lane id=":J1_1_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,125.20 247.21,124.70 250.00,123.60 252.79,122.50 257.00,122.00"/>
        <lane id=":J1_1_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,128.40 247.21,127.90 250.00,126.80 252.79,125.70 257.00,125.20"/>
        <lane id=":J1_1_J2_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,128.40 257.00,128.40"/>
    </edge>
    <edge id=":J1_1_J2_1_bay_w0" function="walkingarea">
        <lane id=":J1_1_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="257.00,117.20 257.00,114.20 243.00,117.40 243.00,120.40 246.03,120.16 248.23,119.57 250.00,118.80 251.77,118.03 253.97,117.44"/>
    </edge>
    <edge id=":J1_2_0" function="internal">
        <lane id=":J1_2_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="159.20,268.00 140.80,268.00"/>
        <lane id=":J1_2_0_1" index="1" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="159.20,264.80 140.80,264.80"/>
        <lane id=":J1_2_0_2" index="2" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="159.20,261.60 140.80,261.60"/>
    </edge>
    <edge id=":J1_2_3" function="internal">
        <lane id=":J1_2_3_0" index="0" disallow="pedestrian" speed="10.19" length="3.10" width="3.20" shape="159.20,261.60 156.19,260.88"/>
    </edge>
    <edge id=":J1_2_11" function="internal">
        <lane id=":J1_2_11_0" index="0" disallow="pedestrian" speed="10.19" length="20.59" width="3.20" shape="156.19,260.88 154.47,260.46 151.10,257.05 149.07,251.36 148.40,243.40"/>
    </edge>
    <edge id=":J1_2_4" function="internal">
        <lane id=":J1_2_4_0" index="0" disallow="pedestrian" speed="7.70" length="13.07" width="3.20" shape="151.60,243.40 152.07,247.16 153.50,249.85 155.88,251.46 159.20,252.00"/>
    </edge>
    <edge id=":J1_2_5" function="internal">
        <lane id=":J1_2_5_0" index="0" disallow="pedestrian" speed="10.76" length="26.53" width="3.20" shape="151.60,243.40 150.93,252.76 148.90,259.45 145.52,263.46 140.80,264.80"/>
        <lane id=":J1_2_5_1" index="1" disallow="pedestrian" speed="10.19" length="23.69" width="3.20" shape="151.60,243.40 150.93,251.36 148.90,257.05 145.52,260.46 140.80,261.60"/>
    </edge>
    <edge id=":J1_2_7" function="internal">
        <lane id=":J1_2_7_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="140.80,252.00 144.12,251.46 146.50,249.85 147.80,247.40"/>
    </edge>
    <edge id=":J1_2_8" function="internal">
        <lane id=":J1_2_8_0" index="0" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="140.80,252.00 159.20,252.00"/>
        <lane id=":J1_2_8_1" index="1" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="140.80,255.20 159.20,255.20"/>
        <lane id=":J1_2_8_2" index="2" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="140.80,258.40 159.20,258.40"/>
    </edge>
    <edge id=":J1_2_12" function="internal">
        <lane id=":J1_2_12_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="147.80,247.40 147.93,247.16 148.40,243.40"/>
    </edge>
    <edge id=":J1_2_c0" function="crossing" crossingEdges="J1_2_J2_2 J2_2_J1_2">
        <lane id=":J1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="157.20,250.40 157.20,269.60" outlineShape="159.20,250.30 159.20,269.60 155.20,269.60 155.20,249.07 155.87,249.62 157.37,250.21"/>
    </edge>
    <edge id=":J1_2_c1" function="crossing" crossingEdges="J1_2_J1_1 J1_1_J1_2">
        <lane id=":J1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,245.40 153.20,245.40" outlineShape="146.70,243.40 153.30,243.40 153.37,245.54 153.87,247.29 153.93,247.40 146.07,247.40 146.13,247.29 146.63,245.54"/>
    </edge>
    <edge id=":J1_2_c2" function="crossing" crossingEdges="J1_2_J0_2 J0_2_J1_2">
        <lane id=":J1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="142.80,269.60 142.80,250.40" outlineShape="140.80,269.60 140.80,250.30 142.63,250.21 144.13,249.62 144.80,249.07 144.80,269.60"/>
    </edge>
    <edge id=":J1_2_w0" function="walkingarea">
        <lane id=":J1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.79" width="4.00" shape="144.80,269.60 140.80,269.60 140.80,272.60 159.20,272.60 159.20,269.60 155.20,269.60"/>
    </edge>
    <edge id=":J1_2_w1" function="walkingarea">
        <lane id=":J1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="159.20,250.40 159.20,247.40 155.20,243.40 153.20,243.40 153.37,245.54 153.87,247.29 154.70,248.65 155.87,249.62 157.37,250.21"/>
    </edge>
    <edge id=":J1_2_w2" function="walkingarea">
        <lane id=":J1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="146.80,243.40 144.80,243.40 140.80,247.40 140.80,250.40 142.63,250.21 144.13,249.62 145.30,248.65 146.13,247.29 146.63,245.54"/>
    </edge>
    <edge id=":J1_2_J0_2_bay_0" function="internal">
        <lane id=":J1_2_J0_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,268.00 52.79,268.50 50.00,269.60 47.21,270.70 43.00,271.20"/>
        <lane id=":J1_2_J0_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,264.80 52.79,265.30 50.00,266.40 47.21,267.50 43.00,268.00"/>
        <lane id=":J1_2_J0_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,261.60 52.79,262.10 50.00,263.20 47.21,264.30 43.00,264.80"/>
        <lane id=":J1_2_J0_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="57.00,261.60 43.00,261.60"/>
    </edge>
    <edge id=":J1_2_J0_2_bay_w0" function="walkingarea">
        <lane id=":J1_2_J0_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="43.00,272.80 43.00,275.80 57.00,272.60 57.00,269.60 53.97,269.84 51.77,270.43 50.00,271.20 48.23,271.97 46.03,272.56"/>
    </edge>
    <edge id=":J1_2_J2_2_bay_0" function="internal">
        <lane id=":J1_2_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,252.00 247.21,251.50 250.00,250.40 252.79,249.30 257.00,248.80"/>
        <lane id=":J1_2_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,255.20 247.21,254.70 250.00,253.60 252.79,252.50 257.00,252.00"/>
        <lane id=":J1_2_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,258.40 247.21,257.90 250.00,256.80 252.79,255.70 257.00,255.20"/>
        <lane id=":J1_2_J2_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="243.00,258.40 257.00,258.40"/>
    </edge>
    <edge id=":J1_2_J2_2_bay_w0" function="walkingarea">
        <lane id=":J1_2_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="257.00,247.20 257.00,244.20 253.97,244.44 251.77,245.03 250.00,245.80 248.23,246.57 246.03,247.16 243.00,247.40 243.00,250.40 246.03,250.16 248.23,249.57 250.00,248.80 251.77,248.03 253.97,247.44"/>
    </edge>
    <edge id=":J1_3_0" function="internal">
        <lane id=":J1_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="152.00,394.80 148.00,394.80"/>
        <lane id=":J1_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="152.00,391.60 148.00,391.60"/>
    </edge>
    <edge id=":J1_3_2" function="internal">
        <lane id=":J1_3_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="148.00,385.20 152.00,385.20"/>
        <lane id=":J1_3_2_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="148.00,388.40 152.00,388.40"/>
    </edge>
    <edge id=":J1_3_c0" function="crossing" crossingEdges="J1_3_J2_3 J2_3_J1_3">
        <lane id=":J1_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="150.00,383.60 150.00,396.40" outlineShape="152.00,383.60 152.00,396.40 148.00,396.40 148.00,398.90 152.00,398.90 152.00,396.40 148.00,396.40 148.00,383.60"/>
    </edge>
    <edge id=":J1_3_w0" function="walkingarea">
        <lane id=":J1_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.91" width="4.00" shape="148.00,396.40 148.00,398.90 152.00,398.90 152.00,396.40 148.00,396.40"/>
    </edge>
    <edge id=":J1_3_w1" function="walkingarea">
        <lane id=":J1_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.91" width="4.00" shape="148.00,383.60 152.00,383.60 152.00,381.10 148.00,381.10 148.00,383.60"/>
    </edge>
    <edge id=":J2_0_0" function="internal">
        <lane id=":J2_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="292.00,13.40 291.46,9.64 289.85,6.95 287.40,5.48"/>
    </edge>
    <edge id=":J2_0_1" function="internal">
        <lane id=":J2_0_1_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="298.40,13.40 299.34,6.84 302.15,2.15 306.84,-0.66 309.40,-1.03"/>
    </edge>
    <edge id=":J2_0_8" function="internal">
        <lane id=":J2_0_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="287.40,5.48 287.16,5.34 283.40,4.80"/>
    </edge>
    <edge id=":J2_0_9" function="internal">
        <lane id=":J2_0_9_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="309.40,-1.03 313.40,-1.60"/>
    </edge>
    <edge id=":J2_0_2" function="internal">
        <lane id=":J2_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="313.40,4.80 309.64,5.34 306.95,6.95 305.48,9.40"/>
    </edge>
    <edge id=":J2_0_3" function="internal">
        <lane id=":J2_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="313.40,4.80 283.40,4.80"/>
        <lane id=":J2_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="313.40,1.60 283.40,1.60"/>
    </edge>
    <edge id=":J2_0_10" function="internal">
        <lane id=":J2_0_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="305.48,9.40 305.34,9.64 304.80,13.40"/>
    </edge>
    <edge id=":J2_0_5" function="internal">
        <lane id=":J2_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="283.40,-8.00 292.34,-7.50 298.43,-6.40 304.51,-5.30 313.40,-4.80"/>
        <lane id=":J2_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="283.40,-4.80 292.34,-4.30 298.43,-3.20 304.51,-2.10 313.40,-1.60"/>
    </edge>
    <edge id=":J2_0_7" function="internal">
        <lane id=":J2_0_7_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="283.40,-1.60 289.40,-0.89"/>
    </edge>
    <edge id=":J2_0_11" function="internal">
        <lane id=":J2_0_11_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="289.40,-0.89 291.36,-0.66 297.05,2.15 300.46,6.84 301.60,13.40"/>
    </edge>
    <edge id=":J2_0_c0" function="crossing" crossingEdges="J2_0_J2_1 J2_1_J2_0.L">
        <lane id=":J2_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="306.40,11.40 290.40,11.40" outlineShape="306.40,13.40 290.40,13.40 290.21,11.26 289.62,9.51 289.54,9.40 307.26,9.40 307.18,9.51 306.59,11.26"/>
    </edge>
    <edge id=":J2_0_c1" function="crossing" crossingEdges="J2_0_J3_0 J3_0_J2_0">
        <lane id=":J2_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="311.40,-6.40 311.40,6.40" outlineShape="313.40,-6.40 313.40,6.50 311.26,6.59 309.51,7.18 309.40,7.26 309.40,-6.55"/>
    </edge>
    <edge id=":J2_0_c2" function="crossing" crossingEdges="J2_0_J1_0 J1_0_J2_0.L">
        <lane id=":J2_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="285.40,6.40 285.40,-9.60" outlineShape="283.40,6.50 283.40,-9.70 287.40,-9.45 287.40,7.26 287.29,7.18 285.54,6.59"/>
    </edge>
    <edge id=":J2_0_w0" function="walkingarea">
        <lane id=":J2_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="283.40,6.40 283.40,8.90 287.90,13.40 290.40,13.40 290.21,11.26 289.62,9.51 288.65,8.15 287.29,7.18 285.54,6.59"/>
    </edge>
    <edge id=":J2_0_w1" function="walkingarea">
        <lane id=":J2_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="306.40,13.40 308.90,13.40 313.40,8.90 313.40,6.40 311.26,6.59 309.51,7.18 308.15,8.15 307.18,9.51 306.59,11.26"/>
    </edge>
    <edge id=":J2_0_w2" function="walkingarea">
        <lane id=":J2_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="313.40,-6.40 313.40,-8.90 283.40,-12.10 283.40,-9.60 289.81,-9.36 294.53,-8.77 298.40,-8.00 302.27,-7.23 306.99,-6.64"/>
    </edge>
    <edge id=":J2_0_J2_1_bay_0" function="internal">
        <lane id=":J2_0_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="304.80,73.00 305.30,77.21 306.40,80.00 307.50,82.79 308.00,87.00"/>
        <lane id=":J2_0_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="301.60,73.00 302.10,77.21 303.20,80.00 304.30,82.79 304.80,87.00"/>
        <lane id=":J2_0_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="301.60,73.00 301.60,87.00"/>
    </edge>
    <edge id=":J2_0_J2_1_bay_w0" function="walkingarea">
        <lane id=":J2_0_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="309.60,87.00 312.10,87.00 311.86,83.97 311.27,81.77 310.50,80.00 309.73,78.23 309.14,76.03 308.90,73.00 306.40,73.00 306.64,76.03 307.23,78.23 308.00,80.00 308.77,81.77 309.36,83.97"/>
    </edge>
    <edge id=":J2_0_J3_0_bay_0" function="internal">
        <lane id=":J2_0_J3_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="393.00,-4.80 397.21,-5.30 400.00,-6.40 402.79,-7.50 407.00,-8.00"/>
        <lane id=":J2_0_J3_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="393.00,-1.60 397.21,-2.10 400.00,-3.20 402.79,-4.30 407.00,-4.80"/>
        <lane id=":J2_0_J3_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="393.00,-1.60 407.00,-1.60"/>
    </edge>
    <edge id=":J2_0_J3_0_bay_w0" function="walkingarea">
        <lane id=":J2_0_J3_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="407.00,-9.60 407.00,-12.10 403.97,-11.86 401.77,-11.27 400.00,-10.50 398.23,-9.73 396.03,-9.14 393.00,-8.90 393.00,-6.40 396.03,-6.64 398.23,-7.23 400.00,-8.00 401.77,-8.77 403.97,-9.36"/>
    </edge>
    <edge id=":J2_1_0" function="internal">
        <lane id=":J2_1_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="292.00,149.80 291.49,144.64 289.98,140.95 287.90,139.14"/>
    </edge>
    <edge id=":J2_1_1" function="internal">
        <lane id=":J2_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="292.00,149.80 295.20,110.20"/>
        <lane id=":J2_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="295.20,149.80 298.40,110.20"/>
    </edge>
    <edge id=":J2_1_3" function="internal">
        <lane id=":J2_1_3_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="298.40,149.80 299.51,139.04 300.02,137.86"/>
        <lane id=":J2_1_3_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="298.40,149.80 299.51,140.44 299.85,139.74"/>
    </edge>
    <edge id=":J2_1_20" function="internal">
        <lane id=":J2_1_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="287.90,139.14 287.44,138.74 283.90,138.00"/>
    </edge>
    <edge id=":J2_1_21" function="internal">
        <lane id=":J2_1_21_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="300.02,137.86 302.82,131.35 308.36,126.74 316.10,125.20"/>
        <lane id=":J2_1_21_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="299.85,139.74 302.82,133.75 308.36,129.74 316.10,128.40"/>
    </edge>
    <edge id=":J2_1_5" function="internal">
        <lane id=":J2_1_5_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="316.10,141.20 311.16,141.74 307.62,143.35 305.69,145.80"/>
    </edge>
    <edge id=":J2_1_6" function="internal">
        <lane id=":J2_1_6_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="316.10,141.20 306.52,140.70 300.00,139.60 293.48,138.50 283.90,138.00"/>
        <lane id=":J2_1_6_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="316.10,138.00 306.52,137.50 300.00,136.40 293.48,135.30 283.90,134.80"/>
        <lane id=":J2_1_6_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="316.10,134.80 306.52,134.30 300.00,133.20 293.48,132.10 283.90,131.60"/>
    </edge>
    <edge id=":J2_1_9" function="internal">
        <lane id=":J2_1_9_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="316.10,131.60 310.27,130.59"/>
    </edge>
    <edge id=":J2_1_22" function="internal">
        <lane id=":J2_1_22_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="305.69,145.80 305.51,146.04 304.80,149.80"/>
    </edge>
    <edge id=":J2_1_23" function="internal">
        <lane id=":J2_1_23_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="310.27,130.59 308.36,130.26 302.82,126.25 299.51,119.56 298.40,110.20"/>
    </edge>
    <edge id=":J2_1_10" function="internal">
        <lane id=":J2_1_10_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="308.00,110.20 308.51,115.36 310.02,119.05 312.10,120.86"/>
    </edge>
    <edge id=":J2_1_11" function="internal">
        <lane id=":J2_1_11_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="308.00,110.20 304.80,149.80"/>
        <lane id=":J2_1_11_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="304.80,110.20 301.60,149.80"/>
    </edge>
    <edge id=":J2_1_13" function="internal">
        <lane id=":J2_1_13_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="301.60,110.20 300.49,120.96 299.98,122.14"/>
        <lane id=":J2_1_13_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="301.60,110.20 300.49,119.56 300.15,120.26"/>
    </edge>
    <edge id=":J2_1_24" function="internal">
        <lane id=":J2_1_24_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="312.10,120.86 312.56,121.26 316.10,122.00"/>
    </edge>
    <edge id=":J2_1_25" function="internal">
        <lane id=":J2_1_25_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="299.98,122.14 297.18,128.65 291.64,133.26 283.90,134.80"/>
        <lane id=":J2_1_25_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="300.15,120.26 297.18,126.25 291.64,130.26 283.90,131.60"/>
    </edge>
    <edge id=":J2_1_15" function="internal">
        <lane id=":J2_1_15_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="283.90,118.80 288.84,118.26 292.38,116.65 294.31,114.20"/>
    </edge>
    <edge id=":J2_1_16" function="internal">
        <lane id=":J2_1_16_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="283.90,118.80 293.48,119.30 300.00,120.40 306.52,121.50 316.10,122.00"/>
        <lane id=":J2_1_16_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="283.90,122.00 293.48,122.50 300.00,123.60 306.52,124.70 316.10,125.20"/>
        <lane id=":J2_1_16_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="283.90,125.20 293.48,125.70 300.00,126.80 306.52,127.90 316.10,128.40"/>
    </edge>
    <edge id=":J2_1_19" function="internal">
        <lane id=":J2_1_19_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="283.90,128.40 289.73,129.41"/>
    </edge>
    <edge id=":J2_1_26" function="internal">
        <lane id=":J2_1_26_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="294.31,114.20 294.49,113.96 295.20,110.20"/>
    </edge>
    <edge id=":J2_1_27" function="internal">
        <lane id=":J2_1_27_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="289.73,129.41 291.64,129.74 297.18,133.75 300.49,140.44 301.60,149.80"/>
    </edge>
    <edge id=":J2_1_c0" function="crossing" crossingEdges="J2_1_J2_2 J2_2_J2_1.L">
        <lane id=":J2_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="306.40,147.80 290.40,147.80" outlineShape="306.40,149.80 290.40,149.80 290.22,146.68 290.03,145.80 307.59,145.80 307.48,145.91 306.67,147.66"/>
    </edge>
    <edge id=":J2_1_c1" function="crossing" crossingEdges="J2_1_J3_1 J3_1_J2_1.L">
        <lane id=":J2_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="314.10,120.40 314.10,142.80" outlineShape="316.10,120.30 316.10,142.90 313.14,142.99 312.10,143.24 312.10,118.83 312.49,119.27 314.11,120.12"/>
    </edge>
    <edge id=":J2_1_c2" function="crossing" crossingEdges="J2_1_J2_0 J2_0_J2_1.L">
        <lane id=":J2_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="293.60,112.20 309.60,112.20" outlineShape="293.60,110.20 309.60,110.20 309.78,113.32 309.97,114.20 292.41,114.20 292.52,114.09 293.33,112.34"/>
    </edge>
    <edge id=":J2_1_c3" function="crossing" crossingEdges="J2_1_J1_1 J1_1_J2_1.L">
        <lane id=":J2_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="285.90,139.60 285.90,117.20" outlineShape="283.90,139.70 283.90,117.10 286.86,117.01 287.90,116.76 287.90,141.17 287.51,140.73 285.89,139.88"/>
    </edge>
    <edge id=":J2_1_w0" function="walkingarea">
        <lane id=":J2_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="283.90,139.60 283.90,142.60 287.90,149.80 290.40,149.80 290.22,146.68 289.68,144.13 288.77,142.15 287.51,140.73 285.89,139.88"/>
    </edge>
    <edge id=":J2_1_w1" function="walkingarea">
        <lane id=":J2_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="306.40,149.80 308.90,149.80 316.10,145.80 316.10,142.80 313.14,142.99 310.71,143.58 308.83,144.55 307.48,145.91 306.67,147.66"/>
    </edge>
    <edge id=":J2_1_w2" function="walkingarea">
        <lane id=":J2_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="316.10,120.40 316.10,117.40 312.10,110.20 309.60,110.20 309.78,113.32 310.32,115.87 311.23,117.85 312.49,119.27 314.11,120.12"/>
    </edge>
    <edge id=":J2_1_w3" function="walkingarea">
        <lane id=":J2_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="293.60,110.20 291.10,110.20 283.90,114.20 283.90,117.20 286.86,117.01 289.29,116.42 291.17,115.45 292.52,114.09 293.33,112.34"/>
    </edge>
    <edge id=":J2_1_J1_1_bay_0" function="internal">
        <lane id=":J2_1_J1_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="207.00,138.00 202.79,138.50 200.00,139.60 197.21,140.70 193.00,141.20"/>
        <lane id=":J2_1_J1_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="207.00,134.80 202.79,135.30 200.00,136.40 197.21,137.50 193.00,138.00"/>
        <lane id=":J2_1_J1_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="207.00,131.60 202.79,132.10 200.00,133.20 197.21,134.30 193.00,134.80"/>
        <lane id=":J2_1_J1_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="207.00,131.60 193.00,131.60"/>
    </edge>
    <edge id=":J2_1_J1_1_bay_w0" function="walkingarea">
        <lane id=":J2_1_J1_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="193.00,142.80 193.00,145.80 196.03,145.56 198.23,144.97 200.00,144.20 201.77,143.43 203.97,142.84 207.00,142.60 207.00,139.60 203.97,139.84 201.77,140.43 200.00,141.20 198.23,141.97 196.03,142.56"/>
    </edge>
    <edge id=":J2_1_J2_0_bay_0" function="internal">
        <lane id=":J2_1_J2_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="295.20,57.00 294.70,52.79 293.60,50.00 292.50,47.21 292.00,43.00"/>
        <lane id=":J2_1_J2_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="298.40,57.00 297.90,52.79 296.80,50.00 295.70,47.21 295.20,43.00"/>
        <lane id=":J2_1_J2_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="298.40,57.00 298.40,43.00"/>
    </edge>
    <edge id=":J2_1_J2_0_bay_w0" function="walkingarea">
        <lane id=":J2_1_J2_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="290.40,43.00 287.90,43.00 288.14,46.03 288.73,48.23 289.50,50.00 290.27,51.77 290.86,53.97 291.10,57.00 293.60,57.00 293.36,53.97 292.77,51.77 292.00,50.00 291.23,48.23 290.64,46.03"/>
    </edge>
    <edge id=":J2_1_J2_2_bay_0" function="internal">
        <lane id=":J2_1_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="304.80,203.00 305.30,207.21 306.40,210.00 307.50,212.79 308.00,217.00"/>
        <lane id=":J2_1_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="301.60,203.00 302.10,207.21 303.20,210.00 304.30,212.79 304.80,217.00"/>
        <lane id=":J2_1_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="301.60,203.00 301.60,217.00"/>
    </edge>
    <edge id=":J2_1_J2_2_bay_w0" function="walkingarea">
        <lane id=":J2_1_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="309.60,217.00 312.10,217.00 311.86,213.97 311.27,211.77 310.50,210.00 309.73,208.23 309.14,206.03 308.90,203.00 306.40,203.00 306.64,206.03 307.23,208.23 308.00,210.00 308.77,211.77 309.36,213.97"/>
    </edge>
    <edge id=":J2_1_J3_1_bay_0" function="internal">
        <lane id=":J2_1_J3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,122.00 397.21,121.50 400.00,120.40 402.79,119.30 407.00,118.80"/>
        <lane id=":J2_1_J3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,125.20 397.21,124.70 400.00,123.60 402.79,122.50 407.00,122.00"/>
        <lane id=":J2_1_J3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,128.40 397.21,127.90 400.00,126.80 402.79,125.70 407.00,125.20"/>
        <lane id=":J2_1_J3_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,128.40 407.00,128.40"/>
    </edge>
    <edge id=":J2_1_J3_1_bay_w0" function="walkingarea">
        <lane id=":J2_1_J3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="407.00,117.20 407.00,114.20 393.00,117.40 393.00,120.40 396.03,120.16 398.23,119.57 400.00,118.80 401.77,118.03 403.97,117.44"/>
    </edge>
    <edge id=":J2_2_0" function="internal">
        <lane id=":J2_2_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="292.00,279.80 291.49,274.64 289.98,270.95 287.90,269.14"/>
    </edge>
    <edge id=":J2_2_1" function="internal">
        <lane id=":J2_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="292.00,279.80 295.20,240.20"/>
        <lane id=":J2_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="295.20,279.80 298.40,240.20"/>
    </edge>
    <edge id=":J2_2_3" function="internal">
        <lane id=":J2_2_3_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="298.40,279.80 299.51,269.04 300.02,267.86"/>
        <lane id=":J2_2_3_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="298.40,279.80 299.51,270.44 299.85,269.74"/>
    </edge>
    <edge id=":J2_2_20" function="internal">
        <lane id=":J2_2_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="287.90,269.14 287.44,268.74 283.90,268.00"/>
    </edge>
    <edge id=":J2_2_21" function="internal">
        <lane id=":J2_2_21_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="300.02,267.86 302.82,261.35 308.36,256.74 316.10,255.20"/>
        <lane id=":J2_2_21_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="299.85,269.74 302.82,263.75 308.36,259.74 316.10,258.40"/>
    </edge>
    <edge id=":J2_2_5" function="internal">
        <lane id=":J2_2_5_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="316.10,271.20 311.16,271.74 307.62,273.35 305.69,275.80"/>
    </edge>
    <edge id=":J2_2_6" function="internal">
        <lane id=":J2_2_6_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="316.10,271.20 306.52,270.70 300.00,269.60 293.48,268.50 283.90,268.00"/>
        <lane id=":J2_2_6_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="316.10,268.00 306.52,267.50 300.00,266.40 293.48,265.30 283.90,264.80"/>
        <lane id=":J2_2_6_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="316.10,264.80 306.52,264.30 300.00,263.20 293.48,262.10 283.90,261.60"/>
    </edge>
    <edge id=":J2_2_9" function="internal">
        <lane id=":J2_2_9_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="316.10,261.60 310.27,260.59"/>
    </edge>
    <edge id=":J2_2_22" function="internal">
        <lane id=":J2_2_22_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="305.69,275.80 305.51,276.04 304.80,279.80"/>
    </edge>
    <edge id=":J2_2_23" function="internal">
        <lane id=":J2_2_23_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="310.27,260.59 308.36,260.26 302.82,256.25 299.51,249.56 298.40,240.20"/>
    </edge>
    <edge id=":J2_2_10" function="internal">
        <lane id=":J2_2_10_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="308.00,240.20 308.51,245.36 310.02,249.05 312.10,250.86"/>
    </edge>
    <edge id=":J2_2_11" function="internal">
        <lane id=":J2_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="308.00,240.20 304.80,279.80"/>
        <lane id=":J2_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="304.80,240.20 301.60,279.80"/>
    </edge>
    <edge id=":J2_2_13" function="internal">
        <lane id=":J2_2_13_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="301.60,240.20 300.49,250.96 299.98,252.14"/>
        <lane id=":J2_2_13_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="301.60,240.20 300.49,249.56 300.15,250.26"/>
    </edge>
    <edge id=":J2_2_24" function="internal">
        <lane id=":J2_2_24_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="312.10,250.86 312.56,251.26 316.10,252.00"/>
    </edge>
    <edge id=":J2_2_25" function="internal">
        <lane id=":J2_2_25_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="299.98,252.14 297.18,258.65 291.64,263.26 283.90,264.80"/>
        <lane id=":J2_2_25_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="300.15,250.26 297.18,256.25 291.64,260.26 283.90,261.60"/>
    </edge>
    <edge id=":J2_2_15" function="internal">
        <lane id=":J2_2_15_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="283.90,248.80 288.84,248.26 292.38,246.65 294.31,244.20"/>
    </edge>
    <edge id=":J2_2_16" function="internal">
        <lane id=":J2_2_16_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="283.90,248.80 293.48,249.30 300.00,250.40 306.52,251.50 316.10,252.00"/>
        <lane id=":J2_2_16_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="283.90,252.00 293.48,252.50 300.00,253.60 306.52,254.70 316.10,255.20"/>
        <lane id=":J2_2_16_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="283.90,255.20 293.48,255.70 300.00,256.80 306.52,257.90 316.10,258.40"/>
    </edge>
    <edge id=":J2_2_19" function="internal">
        <lane id=":J2_2_19_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="283.90,258.40 289.73,259.41"/>
    </edge>
    <edge id=":J2_2_26" function="internal">
        <lane id=":J2_2_26_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="294.31,244.20 294.49,243.96 295.20,240.20"/>
    </edge>
    <edge id=":J2_2_27" function="internal">
        <lane id=":J2_2_27_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="289.73,259.41 291.64,259.74 297.18,263.75 300.49,270.44 301.60,279.80"/>
    </edge>
    <edge id=":J2_2_c0" function="crossing" crossingEdges="J2_2_J2_3 J2_3_J2_2.L">
        <lane id=":J2_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="306.40,277.80 290.40,277.80" outlineShape="306.40,279.80 290.40,279.80 290.22,276.68 290.03,275.80 307.59,275.80 307.48,275.91 306.67,277.66"/>
    </edge>
    <edge id=":J2_2_c1" function="crossing" crossingEdges="J2_2_J3_2 J3_2_J2_2.L">
        <lane id=":J2_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="314.10,250.40 314.10,272.80" outlineShape="316.10,250.30 316.10,272.80 313.14,272.99 312.10,273.24 312.10,248.83 312.49,249.27 314.11,250.12"/>
    </edge>
    <edge id=":J2_2_c2" function="crossing" crossingEdges="J2_2_J2_1 J2_1_J2_2.L">
        <lane id=":J2_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="293.60,242.20 309.60,242.20" outlineShape="293.60,240.20 309.60,240.20 309.78,243.32 309.97,244.20 292.41,244.20 292.52,244.09 293.33,242.34"/>
    </edge>
    <edge id=":J2_2_c3" function="crossing" crossingEdges="J2_2_J1_2 J1_2_J2_2.L">
        <lane id=":J2_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="285.90,269.60 285.90,247.20" outlineShape="283.90,269.60 283.90,247.10 286.86,247.01 287.90,246.76 287.90,271.17 287.51,270.73 285.89,269.88"/>
    </edge>
    <edge id=":J2_2_w0" function="walkingarea">
        <lane id=":J2_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="283.90,269.60 283.90,272.60 287.90,279.80 290.40,279.80 290.22,276.68 289.68,274.13 288.77,272.15 287.51,270.73 285.89,269.88"/>
    </edge>
    <edge id=":J2_2_w1" function="walkingarea">
        <lane id=":J2_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="306.40,279.80 308.90,279.80 316.10,275.80 316.10,272.80 313.14,272.99 310.71,273.58 308.83,274.55 307.48,275.91 306.67,277.66"/>
    </edge>
    <edge id=":J2_2_w2" function="walkingarea">
        <lane id=":J2_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="316.10,250.40 316.10,247.40 312.10,240.20 309.60,240.20 309.78,243.32 310.32,245.87 311.23,247.85 312.49,249.27 314.11,250.12"/>
    </edge>
    <edge id=":J2_2_w3" function="walkingarea">
        <lane id=":J2_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="293.60,240.20 291.10,240.20 283.90,244.20 283.90,247.20 286.86,247.01 289.29,246.42 291.17,245.45 292.52,244.09 293.33,242.34"/>
    </edge>
    <edge id=":J2_2_J2_1_bay_0" function="internal">
        <lane id=":J2_2_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="295.20,187.00 294.70,182.79 293.60,180.00 292.50,177.21 292.00,173.00"/>
        <lane id=":J2_2_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="298.40,187.00 297.90,182.79 296.80,180.00 295.70,177.21 295.20,173.00"/>
        <lane id=":J2_2_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="298.40,187.00 298.40,173.00"/>
    </edge>
    <edge id=":J2_2_J2_1_bay_w0" function="walkingarea">
        <lane id=":J2_2_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="290.40,173.00 287.90,173.00 288.14,176.03 288.73,178.23 289.50,180.00 290.27,181.77 290.86,183.97 291.10,187.00 293.60,187.00 293.36,183.97 292.77,181.77 292.00,180.00 291.23,178.23 290.64,176.03"/>
    </edge>
    <edge id=":J2_2_J2_3_bay_0" function="internal">
        <lane id=":J2_2_J2_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="304.80,333.00 305.30,337.21 306.40,340.00 307.50,342.79 308.00,347.00"/>
        <lane id=":J2_2_J2_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="301.60,333.00 302.10,337.21 303.20,340.00 304.30,342.79 304.80,347.00"/>
        <lane id=":J2_2_J2_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="301.60,333.00 301.60,347.00"/>
    </edge>
    <edge id=":J2_2_J2_3_bay_w0" function="walkingarea">
        <lane id=":J2_2_J2_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="309.60,347.00 312.10,347.00 311.86,343.97 311.27,341.77 310.50,340.00 309.73,338.23 309.14,336.03 308.90,333.00 306.40,333.00 306.64,336.03 307.23,338.23 308.00,340.00 308.77,341.77 309.36,343.97"/>
    </edge>
    <edge id=":J2_2_J3_2_bay_0" function="internal">
        <lane id=":J2_2_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,252.00 397.21,251.50 400.00,250.40 402.79,249.30 407.00,248.80"/>
        <lane id=":J2_2_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,255.20 397.21,254.70 400.00,253.60 402.79,252.50 407.00,252.00"/>
        <lane id=":J2_2_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,258.40 397.21,257.90 400.00,256.80 402.79,255.70 407.00,255.20"/>
        <lane id=":J2_2_J3_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="393.00,258.40 407.00,258.40"/>
    </edge>
    <edge id=":J2_2_J3_2_bay_w0" function="walkingarea">
        <lane id=":J2_2_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="407.00,247.20 407.00,244.20 403.97,244.44 401.77,245.03 400.00,245.80 398.23,246.57 396.03,247.16 393.00,247.40 393.00,250.40 396.03,250.16 398.23,249.57 400.00,248.80 401.77,248.03 403.97,247.44"/>
    </edge>
    <edge id=":J2_3_0" function="internal">
        <lane id=":J2_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="316.60,398.00 307.66,397.50 301.57,396.40 295.49,395.30 286.60,394.80"/>
        <lane id=":J2_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="316.60,394.80 307.66,394.30 301.57,393.20 295.49,392.10 286.60,391.60"/>
    </edge>
    <edge id=":J2_3_2" function="internal">
        <lane id=":J2_3_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="316.60,391.60 310.60,390.89"/>
    </edge>
    <edge id=":J2_3_8" function="internal">
        <lane id=":J2_3_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="310.60,390.89 308.64,390.66 302.95,387.85 299.54,383.16 298.40,376.60"/>
    </edge>
    <edge id=":J2_3_3" function="internal">
        <lane id=":J2_3_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="308.00,376.60 308.54,380.36 310.15,383.05 312.60,384.52"/>
    </edge>
    <edge id=":J2_3_4" function="internal">
        <lane id=":J2_3_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="301.60,376.60 300.66,383.16 297.85,387.85 293.16,390.66 290.60,391.03"/>
    </edge>
    <edge id=":J2_3_9" function="internal">
        <lane id=":J2_3_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="312.60,384.52 312.84,384.66 316.60,385.20"/>
    </edge>
    <edge id=":J2_3_10" function="internal">
        <lane id=":J2_3_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="290.60,391.03 286.60,391.60"/>
    </edge>
    <edge id=":J2_3_5" function="internal">
        <lane id=":J2_3_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="286.60,385.20 290.36,384.66 293.05,383.05 294.52,380.60"/>
    </edge>
    <edge id=":J2_3_6" function="internal">
        <lane id=":J2_3_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="286.60,385.20 316.60,385.20"/>
        <lane id=":J2_3_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="286.60,388.40 316.60,388.40"/>
    </edge>
    <edge id=":J2_3_11" function="internal">
        <lane id=":J2_3_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="294.52,380.60 294.66,380.36 295.20,376.60"/>
    </edge>
    <edge id=":J2_3_c0" function="crossing" crossingEdges="J2_3_J3_3 J3_3_J2_3.L">
        <lane id=":J2_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="314.60,383.60 314.60,399.60" outlineShape="316.60,383.60 316.60,399.60 312.60,399.45 312.60,382.74 312.71,382.82 314.46,383.41"/>
    </edge>
    <edge id=":J2_3_c1" function="crossing" crossingEdges="J2_3_J2_2 J2_2_J2_3.L">
        <lane id=":J2_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="293.60,378.60 309.60,378.60" outlineShape="293.60,376.60 309.60,376.60 309.79,378.74 310.38,380.49 310.46,380.60 292.74,380.60 292.82,380.49 293.41,378.74"/>
    </edge>
    <edge id=":J2_3_c2" function="crossing" crossingEdges="J2_3_J1_3 J1_3_J2_3">
        <lane id=":J2_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="288.60,396.40 288.60,383.60" outlineShape="286.60,396.40 286.60,383.60 288.74,383.41 290.49,382.82 290.60,382.74 290.60,396.55"/>
    </edge>
    <edge id=":J2_3_w0" function="walkingarea">
        <lane id=":J2_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="286.60,396.40 286.60,398.90 291.60,399.14 296.60,399.73 301.60,400.50 306.60,401.27 311.60,401.86 316.60,402.10 316.60,399.60 310.19,399.36 305.47,398.77 301.60,398.00 297.73,397.23 293.01,396.64"/>
    </edge>
    <edge id=":J2_3_w1" function="walkingarea">
        <lane id=":J2_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="316.60,383.60 316.60,381.10 312.10,376.60 309.60,376.60 309.79,378.74 310.38,380.49 311.35,381.85 312.71,382.82 314.46,383.41"/>
    </edge>
    <edge id=":J2_3_w2" function="walkingarea">
        <lane id=":J2_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="293.60,376.60 291.10,376.60 286.60,381.10 286.60,383.60 288.74,383.41 290.49,382.82 291.85,381.85 292.82,380.49 293.41,378.74"/>
    </edge>
    <edge id=":J2_3_J2_2_bay_0" function="internal">
        <lane id=":J2_3_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="295.20,317.00 294.70,312.79 293.60,310.00 292.50,307.21 292.00,303.00"/>
        <lane id=":J2_3_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="298.40,317.00 297.90,312.79 296.80,310.00 295.70,307.21 295.20,303.00"/>
        <lane id=":J2_3_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="298.40,317.00 298.40,303.00"/>
    </edge>
    <edge id=":J2_3_J2_2_bay_w0" function="walkingarea">
        <lane id=":J2_3_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="290.40,303.00 287.90,303.00 288.14,306.03 288.73,308.23 289.50,310.00 290.27,311.77 290.86,313.97 291.10,317.00 293.60,317.00 293.36,313.97 292.77,311.77 292.00,310.00 291.23,308.23 290.64,306.03"/>
    </edge>
    <edge id=":J3_0_0" function="internal">
        <lane id=":J3_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="442.00,13.40 441.46,9.64 439.85,6.95 437.40,5.48"/>
    </edge>
    <edge id=":J3_0_1" function="internal">
        <lane id=":J3_0_1_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="448.40,13.40 449.34,6.84 452.15,2.15 456.84,-0.66 459.40,-1.03"/>
    </edge>
    <edge id=":J3_0_8" function="internal">
        <lane id=":J3_0_8_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="437.40,5.48 437.16,5.34 433.40,4.80"/>
    </edge>
    <edge id=":J3_0_9" function="internal">
        <lane id=":J3_0_9_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="459.40,-1.03 463.40,-1.60"/>
    </edge>
    <edge id=":J3_0_2" function="internal">
        <lane id=":J3_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="463.40,4.80 459.64,5.34 456.95,6.95 455.48,9.40"/>
    </edge>
    <edge id=":J3_0_3" function="internal">
        <lane id=":J3_0_3_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="463.40,4.80 433.40,4.80"/>
        <lane id=":J3_0_3_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="463.40,1.60 433.40,1.60"/>
    </edge>
    <edge id=":J3_0_10" function="internal">
        <lane id=":J3_0_10_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="455.48,9.40 455.34,9.64 454.80,13.40"/>
    </edge>
    <edge id=":J3_0_5" function="internal">
        <lane id=":J3_0_5_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="433.40,-8.00 442.34,-7.50 448.43,-6.40 454.51,-5.30 463.40,-4.80"/>
        <lane id=":J3_0_5_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="433.40,-4.80 442.34,-4.30 448.43,-3.20 454.51,-2.10 463.40,-1.60"/>
    </edge>
    <edge id=":J3_0_7" function="internal">
        <lane id=":J3_0_7_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="433.40,-1.60 439.40,-0.89"/>
    </edge>
    <edge id=":J3_0_11" function="internal">
        <lane id=":J3_0_11_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="439.40,-0.89 441.36,-0.66 447.05,2.15 450.46,6.84 451.60,13.40"/>
    </edge>
    <edge id=":J3_0_c0" function="crossing" crossingEdges="J3_0_J3_1 J3_1_J3_0.L">
        <lane id=":J3_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="456.40,11.40 440.40,11.40" outlineShape="456.40,13.40 440.40,13.40 440.21,11.26 439.62,9.51 439.54,9.40 457.26,9.40 457.18,9.51 456.59,11.26"/>
    </edge>
    <edge id=":J3_0_c1" function="crossing" crossingEdges="J3_0_J4_0 J4_0_J3_0">
        <lane id=":J3_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="461.40,-6.40 461.40,6.40" outlineShape="463.40,-6.50 463.40,6.50 461.26,6.59 459.51,7.18 459.40,7.26 459.40,-6.55"/>
    </edge>
    <edge id=":J3_0_c2" function="crossing" crossingEdges="J3_0_J2_0 J2_0_J3_0.L">
        <lane id=":J3_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="435.40,6.40 435.40,-9.60" outlineShape="433.40,6.50 433.40,-9.70 437.40,-9.45 437.40,7.26 437.29,7.18 435.54,6.59"/>
    </edge>
    <edge id=":J3_0_w0" function="walkingarea">
        <lane id=":J3_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="433.40,6.40 433.40,8.90 437.90,13.40 440.40,13.40 440.21,11.26 439.62,9.51 438.65,8.15 437.29,7.18 435.54,6.59"/>
    </edge>
    <edge id=":J3_0_w1" function="walkingarea">
        <lane id=":J3_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="456.40,13.40 458.90,13.40 463.40,8.90 463.40,6.40 461.26,6.59 459.51,7.18 458.15,8.15 457.18,9.51 456.59,11.26"/>
    </edge>
    <edge id=":J3_0_w2" function="walkingarea">
        <lane id=":J3_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="463.40,-6.40 463.40,-8.90 433.40,-12.10 433.40,-9.60 439.81,-9.36 444.53,-8.77 448.40,-8.00 452.27,-7.23 456.99,-6.64"/>
    </edge>
    <edge id=":J3_0_J3_1_bay_0" function="internal">
        <lane id=":J3_0_J3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="454.80,73.00 455.30,77.21 456.40,80.00 457.50,82.79 458.00,87.00"/>
        <lane id=":J3_0_J3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="451.60,73.00 452.10,77.21 453.20,80.00 454.30,82.79 454.80,87.00"/>
        <lane id=":J3_0_J3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="451.60,73.00 451.60,87.00"/>
    </edge>
    <edge id=":J3_0_J3_1_bay_w0" function="walkingarea">
        <lane id=":J3_0_J3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="459.60,87.00 462.10,87.00 461.86,83.97 461.27,81.77 460.50,80.00 459.73,78.23 459.14,76.03 458.90,73.00 456.40,73.00 456.64,76.03 457.23,78.23 458.00,80.00 458.77,81.77 459.36,83.97"/>
    </edge>
    <edge id=":J3_1_0" function="internal">
        <lane id=":J3_1_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="442.00,149.80 441.49,144.64 439.98,140.95 437.90,139.14"/>
    </edge>
    <edge id=":J3_1_1" function="internal">
        <lane id=":J3_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="442.00,149.80 445.20,110.20"/>
        <lane id=":J3_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="445.20,149.80 448.40,110.20"/>
    </edge>
    <edge id=":J3_1_3" function="internal">
        <lane id=":J3_1_3_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="448.40,149.80 449.51,139.04 450.02,137.86"/>
        <lane id=":J3_1_3_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="448.40,149.80 449.51,140.44 449.85,139.74"/>
    </edge>
    <edge id=":J3_1_20" function="internal">
        <lane id=":J3_1_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="437.90,139.14 437.44,138.74 433.90,138.00"/>
    </edge>
    <edge id=":J3_1_21" function="internal">
        <lane id=":J3_1_21_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="450.02,137.86 452.82,131.35 458.36,126.74 466.10,125.20"/>
        <lane id=":J3_1_21_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="449.85,139.74 452.82,133.75 458.36,129.74 466.10,128.40"/>
    </edge>
    <edge id=":J3_1_5" function="internal">
        <lane id=":J3_1_5_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="466.10,141.20 461.16,141.74 457.62,143.35 455.69,145.80"/>
    </edge>
    <edge id=":J3_1_6" function="internal">
        <lane id=":J3_1_6_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="466.10,141.20 456.52,140.70 450.00,139.60 443.48,138.50 433.90,138.00"/>
        <lane id=":J3_1_6_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="466.10,138.00 456.52,137.50 450.00,136.40 443.48,135.30 433.90,134.80"/>
        <lane id=":J3_1_6_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="466.10,134.80 456.52,134.30 450.00,133.20 443.48,132.10 433.90,131.60"/>
    </edge>
    <edge id=":J3_1_9" function="internal">
        <lane id=":J3_1_9_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="466.10,131.60 460.27,130.59"/>
    </edge>
    <edge id=":J3_1_22" function="internal">
        <lane id=":J3_1_22_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="455.69,145.80 455.51,146.04 454.80,149.80"/>
    </edge>
    <edge id=":J3_1_23" function="internal">
        <lane id=":J3_1_23_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="460.27,130.59 458.36,130.26 452.83,126.25 449.51,119.56 448.40,110.20"/>
    </edge>
    <edge id=":J3_1_10" function="internal">
        <lane id=":J3_1_10_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="458.00,110.20 458.51,115.36 460.02,119.05 462.10,120.86"/>
    </edge>
    <edge id=":J3_1_11" function="internal">
        <lane id=":J3_1_11_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="458.00,110.20 454.80,149.80"/>
        <lane id=":J3_1_11_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="454.80,110.20 451.60,149.80"/>
    </edge>
    <edge id=":J3_1_13" function="internal">
        <lane id=":J3_1_13_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="451.60,110.20 450.49,120.96 449.98,122.14"/>
        <lane id=":J3_1_13_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="451.60,110.20 450.49,119.56 450.15,120.26"/>
    </edge>
    <edge id=":J3_1_24" function="internal">
        <lane id=":J3_1_24_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="462.10,120.86 462.56,121.26 466.10,122.00"/>
    </edge>
    <edge id=":J3_1_25" function="internal">
        <lane id=":J3_1_25_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="449.98,122.14 447.18,128.65 441.64,133.26 433.90,134.80"/>
        <lane id=":J3_1_25_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="450.15,120.26 447.18,126.25 441.64,130.26 433.90,131.60"/>
    </edge>
    <edge id=":J3_1_15" function="internal">
        <lane id=":J3_1_15_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="433.90,118.80 438.84,118.26 442.38,116.65 444.31,114.20"/>
    </edge>
    <edge id=":J3_1_16" function="internal">
        <lane id=":J3_1_16_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="433.90,118.80 443.48,119.30 450.00,120.40 456.52,121.50 466.10,122.00"/>
        <lane id=":J3_1_16_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="433.90,122.00 443.48,122.50 450.00,123.60 456.52,124.70 466.10,125.20"/>
        <lane id=":J3_1_16_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="433.90,125.20 443.48,125.70 450.00,126.80 456.52,127.90 466.10,128.40"/>
    </edge>
    <edge id=":J3_1_19" function="internal">
        <lane id=":J3_1_19_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="433.90,128.40 439.73,129.41"/>
    </edge>
    <edge id=":J3_1_26" function="internal">
        <lane id=":J3_1_26_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="444.31,114.20 444.49,113.96 445.20,110.20"/>
    </edge>
    <edge id=":J3_1_27" function="internal">
        <lane id=":J3_1_27_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="439.73,129.41 441.64,129.74 447.17,133.75 450.49,140.44 451.60,149.80"/>
    </edge>
    <edge id=":J3_1_c0" function="crossing" crossingEdges="J3_1_J3_2 J3_2_J3_1.L">
        <lane id=":J3_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="456.40,147.80 440.40,147.80" outlineShape="456.40,149.80 440.40,149.80 440.22,146.68 440.03,145.80 457.59,145.80 457.48,145.91 456.67,147.66"/>
    </edge>
    <edge id=":J3_1_c1" function="crossing" crossingEdges="J3_1_J4_1 J4_1_J3_1.L">
        <lane id=":J3_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="464.10,120.40 464.10,142.80" outlineShape="466.10,120.30 466.10,142.90 463.14,142.99 462.10,143.24 462.10,118.83 462.49,119.27 464.11,120.12"/>
    </edge>
    <edge id=":J3_1_c2" function="crossing" crossingEdges="J3_1_J3_0 J3_0_J3_1.L">
        <lane id=":J3_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="443.60,112.20 459.60,112.20" outlineShape="443.60,110.20 459.60,110.20 459.78,113.32 459.97,114.20 442.41,114.20 442.52,114.09 443.33,112.34"/>
    </edge>
    <edge id=":J3_1_c3" function="crossing" crossingEdges="J3_1_J2_1 J2_1_J3_1.L">
        <lane id=":J3_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="435.90,139.60 435.90,117.20" outlineShape="433.90,139.70 433.90,117.10 436.86,117.01 437.90,116.76 437.90,141.17 437.51,140.73 435.89,139.88"/>
    </edge>
    <edge id=":J3_1_w0" function="walkingarea">
        <lane id=":J3_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="433.90,139.60 433.90,142.60 437.90,149.80 440.40,149.80 440.22,146.68 439.68,144.13 438.77,142.15 437.51,140.73 435.89,139.88"/>
    </edge>
    <edge id=":J3_1_w1" function="walkingarea">
        <lane id=":J3_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="456.40,149.80 458.90,149.80 466.10,145.80 466.10,142.80 463.14,142.99 460.71,143.58 458.83,144.55 457.48,145.91 456.67,147.66"/>
    </edge>
    <edge id=":J3_1_w2" function="walkingarea">
        <lane id=":J3_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="466.10,120.40 466.10,117.40 462.10,110.20 459.60,110.20 459.78,113.32 460.32,115.87 461.23,117.85 462.49,119.27 464.11,120.12"/>
    </edge>
    <edge id=":J3_1_w3" function="walkingarea">
        <lane id=":J3_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="443.60,110.20 441.10,110.20 433.90,114.20 433.90,117.20 436.86,117.01 439.29,116.42 441.17,115.45 442.52,114.09 443.33,112.34"/>
    </edge>
    <edge id=":J3_1_J2_1_bay_0" function="internal">
        <lane id=":J3_1_J2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,138.00 352.79,138.50 350.00,139.60 347.21,140.70 343.00,141.20"/>
        <lane id=":J3_1_J2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,134.80 352.79,135.30 350.00,136.40 347.21,137.50 343.00,138.00"/>
        <lane id=":J3_1_J2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,131.60 352.79,132.10 350.00,133.20 347.21,134.30 343.00,134.80"/>
        <lane id=":J3_1_J2_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,131.60 343.00,131.60"/>
    </edge>
    <edge id=":J3_1_J2_1_bay_w0" function="walkingarea">
        <lane id=":J3_1_J2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="343.00,142.80 343.00,145.80 346.03,145.56 348.23,144.97 350.00,144.20 351.77,143.43 353.97,142.84 357.00,142.60 357.00,139.60 353.97,139.84 351.77,140.43 350.00,141.20 348.23,141.97 346.03,142.56"/>
    </edge>
    <edge id=":J3_1_J3_0_bay_0" function="internal">
        <lane id=":J3_1_J3_0_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="445.20,57.00 444.70,52.79 443.60,50.00 442.50,47.21 442.00,43.00"/>
        <lane id=":J3_1_J3_0_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="448.40,57.00 447.90,52.79 446.80,50.00 445.70,47.21 445.20,43.00"/>
        <lane id=":J3_1_J3_0_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="448.40,57.00 448.40,43.00"/>
    </edge>
    <edge id=":J3_1_J3_0_bay_w0" function="walkingarea">
        <lane id=":J3_1_J3_0_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="440.40,43.00 437.90,43.00 438.14,46.03 438.73,48.23 439.50,50.00 440.27,51.77 440.86,53.97 441.10,57.00 443.60,57.00 443.36,53.97 442.77,51.77 442.00,50.00 441.23,48.23 440.64,46.03"/>
    </edge>
    <edge id=":J3_1_J3_2_bay_0" function="internal">
        <lane id=":J3_1_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="454.80,203.00 455.30,207.21 456.40,210.00 457.50,212.79 458.00,217.00"/>
        <lane id=":J3_1_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="451.60,203.00 452.10,207.21 453.20,210.00 454.30,212.79 454.80,217.00"/>
        <lane id=":J3_1_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="451.60,203.00 451.60,217.00"/>
    </edge>
    <edge id=":J3_1_J3_2_bay_w0" function="walkingarea">
        <lane id=":J3_1_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="459.60,217.00 462.10,217.00 461.86,213.97 461.27,211.77 460.50,210.00 459.73,208.23 459.14,206.03 458.90,203.00 456.40,203.00 456.64,206.03 457.23,208.23 458.00,210.00 458.77,211.77 459.36,213.97"/>
    </edge>
    <edge id=":J3_2_0" function="internal">
        <lane id=":J3_2_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="442.00,279.80 441.49,274.64 439.98,270.95 437.90,269.14"/>
    </edge>
    <edge id=":J3_2_1" function="internal">
        <lane id=":J3_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="442.00,279.80 445.20,240.20"/>
        <lane id=":J3_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="445.20,279.80 448.40,240.20"/>
    </edge>
    <edge id=":J3_2_3" function="internal">
        <lane id=":J3_2_3_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="448.40,279.80 449.51,269.04 450.02,267.86"/>
        <lane id=":J3_2_3_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="448.40,279.80 449.51,270.44 449.85,269.74"/>
    </edge>
    <edge id=":J3_2_20" function="internal">
        <lane id=":J3_2_20_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="437.90,269.14 437.44,268.74 433.90,268.00"/>
    </edge>
    <edge id=":J3_2_21" function="internal">
        <lane id=":J3_2_21_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="450.02,267.86 452.82,261.35 458.36,256.74 466.10,255.20"/>
        <lane id=":J3_2_21_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="449.85,269.74 452.82,263.75 458.36,259.74 466.10,258.40"/>
    </edge>
    <edge id=":J3_2_5" function="internal">
        <lane id=":J3_2_5_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="466.10,271.20 461.16,271.74 457.62,273.35 455.69,275.80"/>
    </edge>
    <edge id=":J3_2_6" function="internal">
        <lane id=":J3_2_6_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="466.10,271.20 456.52,270.70 450.00,269.60 443.48,268.50 433.90,268.00"/>
        <lane id=":J3_2_6_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="466.10,268.00 456.52,267.50 450.00,266.40 443.48,265.30 433.90,264.80"/>
        <lane id=":J3_2_6_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="466.10,264.80 456.52,264.30 450.00,263.20 443.48,262.10 433.90,261.60"/>
    </edge>
    <edge id=":J3_2_9" function="internal">
        <lane id=":J3_2_9_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="466.10,261.60 460.27,260.59"/>
    </edge>
    <edge id=":J3_2_22" function="internal">
        <lane id=":J3_2_22_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="455.69,275.80 455.51,276.04 454.80,279.80"/>
    </edge>
    <edge id=":J3_2_23" function="internal">
        <lane id=":J3_2_23_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="460.27,260.59 458.36,260.26 452.83,256.25 449.51,249.56 448.40,240.20"/>
    </edge>
    <edge id=":J3_2_10" function="internal">
        <lane id=":J3_2_10_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="458.00,240.20 458.51,245.36 460.02,249.05 462.10,250.86"/>
    </edge>
    <edge id=":J3_2_11" function="internal">
        <lane id=":J3_2_11_0" index="0" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="458.00,240.20 454.80,279.80"/>
        <lane id=":J3_2_11_1" index="1" disallow="pedestrian" speed="13.89" length="39.73" width="3.20" shape="454.80,240.20 451.60,279.80"/>
    </edge>
    <edge id=":J3_2_13" function="internal">
        <lane id=":J3_2_13_0" index="0" disallow="pedestrian" speed="12.18" length="12.10" width="3.20" shape="451.60,240.20 450.49,250.96 449.98,252.14"/>
        <lane id=":J3_2_13_1" index="1" disallow="pedestrian" speed="11.71" length="10.21" width="3.20" shape="451.60,240.20 450.49,249.56 450.15,250.26"/>
    </edge>
    <edge id=":J3_2_24" function="internal">
        <lane id=":J3_2_24_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="462.10,250.86 462.56,251.26 466.10,252.00"/>
    </edge>
    <edge id=":J3_2_25" function="internal">
        <lane id=":J3_2_25_0" index="0" disallow="pedestrian" speed="12.18" length="22.19" width="3.20" shape="449.98,252.14 447.18,258.65 441.64,263.26 433.90,264.80"/>
        <lane id=":J3_2_25_1" index="1" disallow="pedestrian" speed="11.71" length="21.38" width="3.20" shape="450.15,250.26 447.18,256.25 441.64,260.26 433.90,261.60"/>
    </edge>
    <edge id=":J3_2_15" function="internal">
        <lane id=":J3_2_15_0" index="0" disallow="pedestrian" speed="8.49" length="11.97" width="3.20" shape="433.90,248.80 438.84,248.26 442.38,246.65 444.31,244.20"/>
    </edge>
    <edge id=":J3_2_16" function="internal">
        <lane id=":J3_2_16_0" index="0" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="433.90,248.80 443.48,249.30 450.00,250.40 456.52,251.50 466.10,252.00"/>
        <lane id=":J3_2_16_1" index="1" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="433.90,252.00 443.48,252.50 450.00,253.60 456.52,254.70 466.10,255.20"/>
        <lane id=":J3_2_16_2" index="2" disallow="pedestrian" speed="13.89" length="32.41" width="3.20" shape="433.90,255.20 443.48,255.70 450.00,256.80 456.52,257.90 466.10,258.40"/>
    </edge>
    <edge id=":J3_2_19" function="internal">
        <lane id=":J3_2_19_0" index="0" disallow="pedestrian" speed="11.71" length="5.92" width="3.20" shape="433.90,258.40 439.73,259.41"/>
    </edge>
    <edge id=":J3_2_26" function="internal">
        <lane id=":J3_2_26_0" index="0" disallow="pedestrian" speed="8.49" length="4.13" width="3.20" shape="444.31,244.20 444.49,243.96 445.20,240.20"/>
    </edge>
    <edge id=":J3_2_27" function="internal">
        <lane id=":J3_2_27_0" index="0" disallow="pedestrian" speed="11.71" length="25.67" width="3.20" shape="439.73,259.41 441.64,259.74 447.17,263.75 450.49,270.44 451.60,279.80"/>
    </edge>
    <edge id=":J3_2_c0" function="crossing" crossingEdges="J3_2_J3_3 J3_3_J3_2.L">
        <lane id=":J3_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="456.40,277.80 440.40,277.80" outlineShape="456.40,279.80 440.40,279.80 440.22,276.68 440.03,275.80 457.59,275.80 457.48,275.91 456.67,277.66"/>
    </edge>
    <edge id=":J3_2_c1" function="crossing" crossingEdges="J3_2_J4_2 J4_2_J3_2.L">
        <lane id=":J3_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="464.10,250.40 464.10,272.80" outlineShape="466.10,250.30 466.10,272.80 463.14,272.99 462.10,273.24 462.10,248.83 462.49,249.27 464.11,250.12"/>
    </edge>
    <edge id=":J3_2_c2" function="crossing" crossingEdges="J3_2_J3_1 J3_1_J3_2.L">
        <lane id=":J3_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="443.60,242.20 459.60,242.20" outlineShape="443.60,240.20 459.60,240.20 459.78,243.32 459.97,244.20 442.41,244.20 442.52,244.09 443.33,242.34"/>
    </edge>
    <edge id=":J3_2_c3" function="crossing" crossingEdges="J3_2_J2_2 J2_2_J3_2.L">
        <lane id=":J3_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="435.90,269.60 435.90,247.20" outlineShape="433.90,269.60 433.90,247.10 436.86,247.01 437.90,246.76 437.90,271.17 437.51,270.73 435.89,269.88"/>
    </edge>
    <edge id=":J3_2_w0" function="walkingarea">
        <lane id=":J3_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="433.90,269.60 433.90,272.60 437.90,279.80 440.40,279.80 440.22,276.68 439.68,274.13 438.77,272.15 437.51,270.73 435.89,269.88"/>
    </edge>
    <edge id=":J3_2_w1" function="walkingarea">
        <lane id=":J3_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="456.40,279.80 458.90,279.80 466.10,275.80 466.10,272.80 463.14,272.99 460.71,273.58 458.83,274.55 457.48,275.91 456.67,277.66"/>
    </edge>
    <edge id=":J3_2_w2" function="walkingarea">
        <lane id=":J3_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.40" width="4.00" shape="466.10,250.40 466.10,247.40 462.10,240.20 459.60,240.20 459.78,243.32 460.32,245.87 461.23,247.85 462.49,249.27 464.11,250.12"/>
    </edge>
    <edge id=":J3_2_w3" function="walkingarea">
        <lane id=":J3_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.33" width="4.00" shape="443.60,240.20 441.10,240.20 433.90,244.20 433.90,247.20 436.86,247.01 439.29,246.42 441.17,245.45 442.52,244.09 443.33,242.34"/>
    </edge>
    <edge id=":J3_2_J2_2_bay_0" function="internal">
        <lane id=":J3_2_J2_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,268.00 352.79,268.50 350.00,269.60 347.21,270.70 343.00,271.20"/>
        <lane id=":J3_2_J2_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,264.80 352.79,265.30 350.00,266.40 347.21,267.50 343.00,268.00"/>
        <lane id=":J3_2_J2_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,261.60 352.79,262.10 350.00,263.20 347.21,264.30 343.00,264.80"/>
        <lane id=":J3_2_J2_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="357.00,261.60 343.00,261.60"/>
    </edge>
    <edge id=":J3_2_J2_2_bay_w0" function="walkingarea">
        <lane id=":J3_2_J2_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="343.00,272.80 343.00,275.80 357.00,272.60 357.00,269.60 353.97,269.84 351.77,270.43 350.00,271.20 348.23,271.97 346.03,272.56"/>
    </edge>
    <edge id=":J3_2_J3_1_bay_0" function="internal">
        <lane id=":J3_2_J3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="445.20,187.00 444.70,182.79 443.60,180.00 442.50,177.21 442.00,173.00"/>
        <lane id=":J3_2_J3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="448.40,187.00 447.90,182.79 446.80,180.00 445.70,177.21 445.20,173.00"/>
        <lane id=":J3_2_J3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="448.40,187.00 448.40,173.00"/>
    </edge>
    <edge id=":J3_2_J3_1_bay_w0" function="walkingarea">
        <lane id=":J3_2_J3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="440.40,173.00 437.90,173.00 438.14,176.03 438.73,178.23 439.50,180.00 440.27,181.77 440.86,183.97 441.10,187.00 443.60,187.00 443.36,183.97 442.77,181.77 442.00,180.00 441.23,178.23 440.64,176.03"/>
    </edge>
    <edge id=":J3_2_J3_3_bay_0" function="internal">
        <lane id=":J3_2_J3_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="454.80,333.00 455.30,337.21 456.40,340.00 457.50,342.79 458.00,347.00"/>
        <lane id=":J3_2_J3_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="451.60,333.00 452.10,337.21 453.20,340.00 454.30,342.79 454.80,347.00"/>
        <lane id=":J3_2_J3_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="451.60,333.00 451.60,347.00"/>
    </edge>
    <edge id=":J3_2_J3_3_bay_w0" function="walkingarea">
        <lane id=":J3_2_J3_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="459.60,347.00 462.10,347.00 461.86,343.97 461.27,341.77 460.50,340.00 459.73,338.23 459.14,336.03 458.90,333.00 456.40,333.00 456.64,336.03 457.23,338.23 458.00,340.00 458.77,341.77 459.36,343.97"/>
    </edge>
    <edge id=":J3_2_J4_2_bay_0" function="internal">
        <lane id=":J3_2_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="543.00,252.00 547.21,251.50 550.00,250.40 552.79,249.30 557.00,248.80"/>
        <lane id=":J3_2_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="543.00,255.20 547.21,254.70 550.00,253.60 552.79,252.50 557.00,252.00"/>
        <lane id=":J3_2_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="543.00,258.40 547.21,257.90 550.00,256.80 552.79,255.70 557.00,255.20"/>
        <lane id=":J3_2_J4_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="543.00,258.40 557.00,258.40"/>
    </edge>
    <edge id=":J3_2_J4_2_bay_w0" function="walkingarea">
        <lane id=":J3_2_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="557.00,247.20 557.00,244.20 553.97,244.44 551.77,245.03 550.00,245.80 548.23,246.57 546.03,247.16 543.00,247.40 543.00,250.40 546.03,250.16 548.23,249.57 550.00,248.80 551.77,248.03 553.97,247.44"/>
    </edge>
    <edge id=":J3_3_0" function="internal">
        <lane id=":J3_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="466.60,398.00 457.66,397.50 451.57,396.40 445.49,395.30 436.60,394.80"/>
        <lane id=":J3_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="30.23" width="3.20" shape="466.60,394.80 457.66,394.30 451.57,393.20 445.49,392.10 436.60,391.60"/>
    </edge>
    <edge id=":J3_3_2" function="internal">
        <lane id=":J3_3_2_0" index="0" disallow="pedestrian" speed="10.82" length="6.04" width="3.20" shape="466.60,391.60 460.60,390.89"/>
    </edge>
    <edge id=":J3_3_8" function="internal">
        <lane id=":J3_3_8_0" index="0" disallow="pedestrian" speed="10.82" length="20.78" width="3.20" shape="460.60,390.89 458.64,390.66 452.95,387.85 449.54,383.16 448.40,376.60"/>
    </edge>
    <edge id=":J3_3_3" function="internal">
        <lane id=":J3_3_3_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="458.00,376.60 458.54,380.36 460.15,383.05 462.60,384.52"/>
    </edge>
    <edge id=":J3_3_4" function="internal">
        <lane id=":J3_3_4_0" index="0" disallow="pedestrian" speed="10.30" length="20.15" width="3.20" shape="451.60,376.60 450.66,383.16 447.85,387.85 443.16,390.66 440.60,391.03"/>
    </edge>
    <edge id=":J3_3_9" function="internal">
        <lane id=":J3_3_9_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="462.60,384.52 462.84,384.66 466.60,385.20"/>
    </edge>
    <edge id=":J3_3_10" function="internal">
        <lane id=":J3_3_10_0" index="0" disallow="pedestrian" speed="10.30" length="4.04" width="3.20" shape="440.60,391.03 436.60,391.60"/>
    </edge>
    <edge id=":J3_3_5" function="internal">
        <lane id=":J3_3_5_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="436.60,385.20 440.36,384.66 443.05,383.05 444.52,380.60"/>
    </edge>
    <edge id=":J3_3_6" function="internal">
        <lane id=":J3_3_6_0" index="0" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="436.60,385.20 466.60,385.20"/>
        <lane id=":J3_3_6_1" index="1" disallow="pedestrian" speed="13.89" length="30.00" width="3.20" shape="436.60,388.40 466.60,388.40"/>
    </edge>
    <edge id=":J3_3_11" function="internal">
        <lane id=":J3_3_11_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="444.52,380.60 444.66,380.36 445.20,376.60"/>
    </edge>
    <edge id=":J3_3_c0" function="crossing" crossingEdges="J3_3_J4_3 J4_3_J3_3.L">
        <lane id=":J3_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="464.60,383.60 464.60,399.60" outlineShape="466.60,383.60 466.60,399.60 462.60,399.45 462.60,382.74 462.71,382.82 464.46,383.41"/>
    </edge>
    <edge id=":J3_3_c1" function="crossing" crossingEdges="J3_3_J3_2 J3_2_J3_3.L">
        <lane id=":J3_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="443.60,378.60 459.60,378.60" outlineShape="443.60,376.60 459.60,376.60 459.79,378.74 460.38,380.49 460.46,380.60 442.74,380.60 442.82,380.49 443.41,378.74"/>
    </edge>
    <edge id=":J3_3_c2" function="crossing" crossingEdges="J3_3_J2_3 J2_3_J3_3">
        <lane id=":J3_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="438.60,396.40 438.60,383.60" outlineShape="436.60,396.40 436.60,383.60 438.74,383.41 440.49,382.82 440.60,382.74 440.60,396.55"/>
    </edge>
    <edge id=":J3_3_w0" function="walkingarea">
        <lane id=":J3_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="19.58" width="4.00" shape="436.60,396.40 436.60,398.90 441.60,399.14 446.60,399.73 451.60,400.50 456.60,401.27 461.60,401.86 466.60,402.10 466.60,399.60 460.19,399.36 455.47,398.77 451.60,398.00 447.73,397.23 443.01,396.64"/>
    </edge>
    <edge id=":J3_3_w1" function="walkingarea">
        <lane id=":J3_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="466.60,383.60 466.60,381.10 462.10,376.60 459.60,376.60 459.79,378.74 460.38,380.49 461.35,381.85 462.71,382.82 464.46,383.41"/>
    </edge>
    <edge id=":J3_3_w2" function="walkingarea">
        <lane id=":J3_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.97" width="4.00" shape="443.60,376.60 441.10,376.60 436.60,381.10 436.60,383.60 438.74,383.41 440.49,382.82 441.85,381.85 442.82,380.49 443.41,378.74"/>
    </edge>
    <edge id=":J3_3_J2_3_bay_0" function="internal">
        <lane id=":J3_3_J2_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="357.00,394.80 352.79,395.30 350.00,396.40 347.21,397.50 343.00,398.00"/>
        <lane id=":J3_3_J2_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="357.00,391.60 352.79,392.10 350.00,393.20 347.21,394.30 343.00,394.80"/>
        <lane id=":J3_3_J2_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="357.00,391.60 343.00,391.60"/>
    </edge>
    <edge id=":J3_3_J2_3_bay_w0" function="walkingarea">
        <lane id=":J3_3_J2_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="343.00,399.60 343.00,402.10 346.03,401.86 348.23,401.27 350.00,400.50 351.77,399.73 353.97,399.14 357.00,398.90 357.00,396.40 353.97,396.64 351.77,397.23 350.00,398.00 348.23,398.77 346.03,399.36"/>
    </edge>
    <edge id=":J3_3_J3_2_bay_0" function="internal">
        <lane id=":J3_3_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="445.20,317.00 444.70,312.79 443.60,310.00 442.50,307.21 442.00,303.00"/>
        <lane id=":J3_3_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="448.40,317.00 447.90,312.79 446.80,310.00 445.70,307.21 445.20,303.00"/>
        <lane id=":J3_3_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="448.40,317.00 448.40,303.00"/>
    </edge>
    <edge id=":J3_3_J3_2_bay_w0" function="walkingarea">
        <lane id=":J3_3_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="440.40,303.00 437.90,303.00 438.14,306.03 438.73,308.23 439.50,310.00 440.27,311.77 440.86,313.97 441.10,317.00 443.60,317.00 443.36,313.97 442.77,311.77 442.00,310.00 441.23,308.23 440.64,306.03"/>
    </edge>
    <edge id=":J4_0_0" function="internal">
        <lane id=":J4_0_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="602.00,4.80 598.00,4.80"/>
        <lane id=":J4_0_0_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="602.00,1.60 598.00,1.60"/>
    </edge>
    <edge id=":J4_0_2" function="internal">
        <lane id=":J4_0_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="598.00,-4.80 602.00,-4.80"/>
        <lane id=":J4_0_2_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="598.00,-1.60 602.00,-1.60"/>
    </edge>
    <edge id=":J4_0_c0" function="crossing" crossingEdges="J4_0_J5_0 J5_0_J4_0">
        <lane id=":J4_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="600.00,-6.40 600.00,6.40" outlineShape="602.00,-6.50 602.00,6.50 598.00,7.40 598.00,8.90 602.00,8.90 602.00,6.40 598.00,6.40 598.00,-6.40"/>
    </edge>
    <edge id=":J4_0_w0" function="walkingarea">
        <lane id=":J4_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.91" width="4.00" shape="598.00,6.40 598.00,8.90 602.00,8.90 602.00,6.40 598.00,6.40"/>
    </edge>
    <edge id=":J4_0_w1" function="walkingarea">
        <lane id=":J4_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.91" width="4.00" shape="598.00,-6.40 602.00,-6.40 602.00,-8.90 598.00,-8.90 598.00,-6.40"/>
    </edge>
    <edge id=":J4_1_0" function="internal">
        <lane id=":J4_1_0_0" index="0" disallow="pedestrian" speed="7.70" length="13.07" width="3.20" shape="598.40,146.60 597.92,142.84 596.50,140.15 594.12,138.54 590.80,138.00"/>
    </edge>
    <edge id=":J4_1_1" function="internal">
        <lane id=":J4_1_1_0" index="0" disallow="pedestrian" speed="10.76" length="26.53" width="3.20" shape="598.40,146.60 599.08,137.24 601.10,130.55 604.47,126.54 609.20,125.20"/>
        <lane id=":J4_1_1_1" index="1" disallow="pedestrian" speed="10.19" length="23.69" width="3.20" shape="598.40,146.60 599.08,138.64 601.10,132.95 604.47,129.54 609.20,128.40"/>
    </edge>
    <edge id=":J4_1_3" function="internal">
        <lane id=":J4_1_3_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="609.20,138.00 605.88,138.54 603.50,140.15 602.20,142.60"/>
    </edge>
    <edge id=":J4_1_4" function="internal">
        <lane id=":J4_1_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="609.20,138.00 590.80,138.00"/>
        <lane id=":J4_1_4_1" index="1" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="609.20,134.80 590.80,134.80"/>
        <lane id=":J4_1_4_2" index="2" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="609.20,131.60 590.80,131.60"/>
    </edge>
    <edge id=":J4_1_11" function="internal">
        <lane id=":J4_1_11_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="602.20,142.60 602.08,142.84 601.60,146.60"/>
    </edge>
    <edge id=":J4_1_7" function="internal">
        <lane id=":J4_1_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="590.80,122.00 609.20,122.00"/>
        <lane id=":J4_1_7_1" index="1" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="590.80,125.20 609.20,125.20"/>
        <lane id=":J4_1_7_2" index="2" disallow="pedestrian" speed="13.89" length="18.40" width="3.20" shape="590.80,128.40 609.20,128.40"/>
    </edge>
    <edge id=":J4_1_10" function="internal">
        <lane id=":J4_1_10_0" index="0" disallow="pedestrian" speed="10.19" length="3.10" width="3.20" shape="590.80,128.40 593.81,129.12"/>
    </edge>
    <edge id=":J4_1_12" function="internal">
        <lane id=":J4_1_12_0" index="0" disallow="pedestrian" speed="10.19" length="20.59" width="3.20" shape="593.81,129.12 595.52,129.54 598.90,132.95 600.93,138.64 601.60,146.60"/>
    </edge>
    <edge id=":J4_1_c0" function="crossing" crossingEdges="J4_1_J4_2 J4_2_J4_1">
        <lane id=":J4_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,144.60 596.80,144.60" outlineShape="603.20,146.60 596.80,146.60 596.63,144.46 596.13,142.71 596.07,142.60 603.93,142.60 603.87,142.71 603.37,144.46"/>
    </edge>
    <edge id=":J4_1_c1" function="crossing" crossingEdges="J4_1_J5_1 J5_1_J4_1">
        <lane id=":J4_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="607.20,120.40 607.20,139.60" outlineShape="609.20,120.30 609.20,139.70 607.37,139.79 605.87,140.38 605.20,140.93 605.20,120.40"/>
    </edge>
    <edge id=":J4_1_c2" function="crossing" crossingEdges="J4_1_J3_1 J3_1_J4_1">
        <lane id=":J4_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="592.80,139.60 592.80,120.40" outlineShape="590.80,139.70 590.80,120.30 594.80,120.40 594.80,140.93 594.13,140.38 592.63,139.79"/>
    </edge>
    <edge id=":J4_1_w0" function="walkingarea">
        <lane id=":J4_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="590.80,139.60 590.80,142.60 594.80,146.60 596.80,146.60 596.63,144.46 596.13,142.71 595.30,141.35 594.13,140.38 592.63,139.79"/>
    </edge>
    <edge id=":J4_1_w1" function="walkingarea">
        <lane id=":J4_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="603.20,146.60 605.20,146.60 609.20,142.60 609.20,139.60 607.37,139.79 605.87,140.38 604.70,141.35 603.87,142.71 603.37,144.46"/>
    </edge>
    <edge id=":J4_1_w2" function="walkingarea">
        <lane id=":J4_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.79" width="4.00" shape="605.20,120.40 609.20,120.40 609.20,117.40 590.80,117.40 590.80,120.40 594.80,120.40"/>
    </edge>
    <edge id=":J4_1_J3_1_bay_0" function="internal">
        <lane id=":J4_1_J3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,138.00 502.79,138.50 500.00,139.60 497.21,140.70 493.00,141.20"/>
        <lane id=":J4_1_J3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,134.80 502.79,135.30 500.00,136.40 497.21,137.50 493.00,138.00"/>
        <lane id=":J4_1_J3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,131.60 502.79,132.10 500.00,133.20 497.21,134.30 493.00,134.80"/>
        <lane id=":J4_1_J3_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,131.60 493.00,131.60"/>
    </edge>
    <edge id=":J4_1_J3_1_bay_w0" function="walkingarea">
        <lane id=":J4_1_J3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="493.00,142.80 493.00,145.80 496.03,145.56 498.23,144.97 500.00,144.20 501.77,143.43 503.97,142.84 507.00,142.60 507.00,139.60 503.97,139.84 501.77,140.43 500.00,141.20 498.23,141.97 496.03,142.56"/>
    </edge>
    <edge id=":J4_1_J5_1_bay_0" function="internal">
        <lane id=":J4_1_J5_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,122.00 697.21,121.50 700.00,120.40 702.79,119.30 707.00,118.80"/>
        <lane id=":J4_1_J5_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,125.20 697.21,124.70 700.00,123.60 702.79,122.50 707.00,122.00"/>
        <lane id=":J4_1_J5_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,128.40 697.21,127.90 700.00,126.80 702.79,125.70 707.00,125.20"/>
        <lane id=":J4_1_J5_1_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,128.40 707.00,128.40"/>
    </edge>
    <edge id=":J4_1_J5_1_bay_w0" function="walkingarea">
        <lane id=":J4_1_J5_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="707.00,117.20 707.00,114.20 693.00,117.40 693.00,120.40 696.03,120.16 698.23,119.57 700.00,118.80 701.77,118.03 703.97,117.44"/>
    </edge>
    <edge id=":J4_2_0" function="internal">
        <lane id=":J4_2_0_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="598.40,279.80 597.92,274.64 596.50,270.95 594.80,269.37"/>
    </edge>
    <edge id=":J4_2_1" function="internal">
        <lane id=":J4_2_1_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="598.40,279.80 598.40,240.20"/>
    </edge>
    <edge id=":J4_2_2" function="internal">
        <lane id=":J4_2_2_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="598.40,279.80 599.08,270.44"/>
    </edge>
    <edge id=":J4_2_16" function="internal">
        <lane id=":J4_2_16_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="594.80,269.37 594.12,268.74 590.80,268.00"/>
    </edge>
    <edge id=":J4_2_17" function="internal">
        <lane id=":J4_2_17_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="599.08,270.44 601.10,263.75 604.47,259.74 609.20,258.40"/>
    </edge>
    <edge id=":J4_2_3" function="internal">
        <lane id=":J4_2_3_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="609.20,271.20 605.88,271.74 603.50,273.35 602.20,275.80"/>
    </edge>
    <edge id=":J4_2_4" function="internal">
        <lane id=":J4_2_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="609.20,271.20 603.70,270.70 600.00,269.60 596.30,268.50 590.80,268.00"/>
        <lane id=":J4_2_4_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="609.20,268.00 603.70,267.50 600.00,266.40 596.30,265.30 590.80,264.80"/>
        <lane id=":J4_2_4_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="609.20,264.80 603.70,264.30 600.00,263.20 596.30,262.10 590.80,261.60"/>
    </edge>
    <edge id=":J4_2_7" function="internal">
        <lane id=":J4_2_7_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="609.20,261.60 605.53,260.56"/>
    </edge>
    <edge id=":J4_2_18" function="internal">
        <lane id=":J4_2_18_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="602.20,275.80 602.08,276.04 601.60,279.80"/>
    </edge>
    <edge id=":J4_2_19" function="internal">
        <lane id=":J4_2_19_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="605.53,260.56 604.48,260.26 601.10,256.25 599.07,249.56 598.40,240.20"/>
    </edge>
    <edge id=":J4_2_8" function="internal">
        <lane id=":J4_2_8_0" index="0" disallow="pedestrian" speed="8.41" length="11.46" width="3.20" shape="601.60,240.20 602.08,245.36 603.50,249.05 605.20,250.63"/>
    </edge>
    <edge id=":J4_2_9" function="internal">
        <lane id=":J4_2_9_0" index="0" disallow="pedestrian" speed="8.33" length="39.60" width="3.20" shape="601.60,240.20 601.60,279.80"/>
    </edge>
    <edge id=":J4_2_10" function="internal">
        <lane id=":J4_2_10_0" index="0" disallow="pedestrian" speed="10.76" length="9.39" width="3.20" shape="601.60,240.20 600.92,249.56"/>
    </edge>
    <edge id=":J4_2_20" function="internal">
        <lane id=":J4_2_20_0" index="0" disallow="pedestrian" speed="8.41" length="4.33" width="3.20" shape="605.20,250.63 605.88,251.26 609.20,252.00"/>
    </edge>
    <edge id=":J4_2_21" function="internal">
        <lane id=":J4_2_21_0" index="0" disallow="pedestrian" speed="10.76" length="17.14" width="3.20" shape="600.92,249.56 598.90,256.25 595.53,260.26 590.80,261.60"/>
    </edge>
    <edge id=":J4_2_11" function="internal">
        <lane id=":J4_2_11_0" index="0" disallow="pedestrian" speed="7.70" length="9.01" width="3.20" shape="590.80,248.80 594.12,248.26 596.50,246.65 597.80,244.20"/>
    </edge>
    <edge id=":J4_2_12" function="internal">
        <lane id=":J4_2_12_0" index="0" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="590.80,248.80 596.30,249.30 600.00,250.40 603.70,251.50 609.20,252.00"/>
        <lane id=":J4_2_12_1" index="1" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="590.80,252.00 596.30,252.50 600.00,253.60 603.70,254.70 609.20,255.20"/>
        <lane id=":J4_2_12_2" index="2" disallow="pedestrian" speed="13.89" length="18.77" width="3.20" shape="590.80,255.20 596.30,255.70 600.00,256.80 603.70,257.90 609.20,258.40"/>
    </edge>
    <edge id=":J4_2_15" function="internal">
        <lane id=":J4_2_15_0" index="0" disallow="pedestrian" speed="10.76" length="3.81" width="3.20" shape="590.80,258.40 594.47,259.44"/>
    </edge>
    <edge id=":J4_2_22" function="internal">
        <lane id=":J4_2_22_0" index="0" disallow="pedestrian" speed="7.70" length="4.06" width="3.20" shape="597.80,244.20 597.92,243.96 598.40,240.20"/>
    </edge>
    <edge id=":J4_2_23" function="internal">
        <lane id=":J4_2_23_0" index="0" disallow="pedestrian" speed="10.76" length="22.71" width="3.20" shape="594.47,259.44 595.52,259.74 598.90,263.75 600.93,270.44 601.60,279.80"/>
    </edge>
    <edge id=":J4_2_c0" function="crossing" crossingEdges="J4_2_J4_3 J4_3_J4_2">
        <lane id=":J4_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,277.80 596.80,277.80" outlineShape="603.20,279.80 596.80,279.80 596.63,276.68 596.46,275.80 603.93,275.80 603.87,275.91 603.37,277.66"/>
    </edge>
    <edge id=":J4_2_c1" function="crossing" crossingEdges="J4_2_J5_2 J5_2_J4_2.L">
        <lane id=":J4_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="607.20,250.40 607.20,272.80" outlineShape="609.20,250.30 609.20,272.80 607.37,272.99 605.87,273.58 605.20,274.13 605.20,248.46 605.87,249.27 607.37,250.12"/>
    </edge>
    <edge id=":J4_2_c2" function="crossing" crossingEdges="J4_2_J4_1 J4_1_J4_2">
        <lane id=":J4_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,242.20 603.20,242.20" outlineShape="596.80,240.20 603.20,240.20 603.37,243.32 603.54,244.20 596.07,244.20 596.13,244.09 596.63,242.34"/>
    </edge>
    <edge id=":J4_2_c3" function="crossing" crossingEdges="J4_2_J3_2 J3_2_J4_2.L">
        <lane id=":J4_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="592.80,269.60 592.80,247.20" outlineShape="590.80,269.60 590.80,247.10 592.63,247.01 594.13,246.42 594.80,245.87 594.80,271.54 594.13,270.73 592.63,269.88"/>
    </edge>
    <edge id=":J4_2_w0" function="walkingarea">
        <lane id=":J4_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="590.80,269.60 590.80,272.60 594.80,279.80 596.80,279.80 596.63,276.68 596.13,274.13 595.30,272.15 594.13,270.73 592.63,269.88"/>
    </edge>
    <edge id=":J4_2_w1" function="walkingarea">
        <lane id=":J4_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="603.20,279.80 605.20,279.80 609.20,275.80 609.20,272.80 607.37,272.99 605.87,273.58 604.70,274.55 603.87,275.91 603.37,277.66"/>
    </edge>
    <edge id=":J4_2_w2" function="walkingarea">
        <lane id=":J4_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.25" width="4.00" shape="609.20,250.40 609.20,247.40 605.20,240.20 603.20,240.20 603.37,243.32 603.87,245.87 604.70,247.85 605.87,249.27 607.37,250.12"/>
    </edge>
    <edge id=":J4_2_w3" function="walkingarea">
        <lane id=":J4_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="596.80,240.20 594.80,240.20 590.80,244.20 590.80,247.20 592.63,247.01 594.13,246.42 595.30,245.45 596.13,244.09 596.63,242.34"/>
    </edge>
    <edge id=":J4_2_J3_2_bay_0" function="internal">
        <lane id=":J4_2_J3_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,268.00 502.79,268.50 500.00,269.60 497.21,270.70 493.00,271.20"/>
        <lane id=":J4_2_J3_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,264.80 502.79,265.30 500.00,266.40 497.21,267.50 493.00,268.00"/>
        <lane id=":J4_2_J3_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,261.60 502.79,262.10 500.00,263.20 497.21,264.30 493.00,264.80"/>
        <lane id=":J4_2_J3_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="507.00,261.60 493.00,261.60"/>
    </edge>
    <edge id=":J4_2_J3_2_bay_w0" function="walkingarea">
        <lane id=":J4_2_J3_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="493.00,272.80 493.00,275.80 507.00,272.60 507.00,269.60 503.97,269.84 501.77,270.43 500.00,271.20 498.23,271.97 496.03,272.56"/>
    </edge>
    <edge id=":J4_2_J5_2_bay_0" function="internal">
        <lane id=":J4_2_J5_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,252.00 697.21,251.50 700.00,250.40 702.79,249.30 707.00,248.80"/>
        <lane id=":J4_2_J5_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,255.20 697.21,254.70 700.00,253.60 702.79,252.50 707.00,252.00"/>
        <lane id=":J4_2_J5_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,258.40 697.21,257.90 700.00,256.80 702.79,255.70 707.00,255.20"/>
        <lane id=":J4_2_J5_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="693.00,258.40 707.00,258.40"/>
    </edge>
    <edge id=":J4_2_J5_2_bay_w0" function="walkingarea">
        <lane id=":J4_2_J5_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="707.00,247.20 707.00,244.20 703.97,244.44 701.77,245.03 700.00,245.80 698.23,246.57 696.03,247.16 693.00,247.40 693.00,250.40 696.03,250.16 698.23,249.57 700.00,248.80 701.77,248.03 703.97,247.44"/>
    </edge>
    <edge id=":J4_3_0" function="internal">
        <lane id=":J4_3_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="609.70,394.80 590.30,394.80"/>
        <lane id=":J4_3_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="609.70,391.60 590.30,391.60"/>
    </edge>
    <edge id=":J4_3_2" function="internal">
        <lane id=":J4_3_2_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="609.70,391.60 605.93,390.88"/>
    </edge>
    <edge id=":J4_3_8" function="internal">
        <lane id=":J4_3_8_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="605.93,390.88 604.76,390.66 601.23,387.85 599.11,383.16 598.40,376.60"/>
    </edge>
    <edge id=":J4_3_3" function="internal">
        <lane id=":J4_3_3_0" index="0" disallow="pedestrian" speed="7.81" length="13.47" width="3.20" shape="601.60,376.60 602.11,380.36 603.62,383.05 606.16,384.66 609.70,385.20"/>
    </edge>
    <edge id=":J4_3_4" function="internal">
        <lane id=":J4_3_4_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="601.60,376.60 600.89,383.16 598.78,387.85 595.24,390.66 590.30,391.60"/>
    </edge>
    <edge id=":J4_3_5" function="internal">
        <lane id=":J4_3_5_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="590.30,385.20 593.84,384.66 596.38,383.05 597.76,380.60"/>
    </edge>
    <edge id=":J4_3_6" function="internal">
        <lane id=":J4_3_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="590.30,385.20 609.70,385.20"/>
        <lane id=":J4_3_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.40" width="3.20" shape="590.30,388.40 609.70,388.40"/>
    </edge>
    <edge id=":J4_3_9" function="internal">
        <lane id=":J4_3_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="597.76,380.60 597.89,380.36 598.40,376.60"/>
    </edge>
    <edge id=":J4_3_c0" function="crossing" crossingEdges="J4_3_J5_3 J5_3_J4_3">
        <lane id=":J4_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="607.70,383.60 607.70,396.40" outlineShape="609.70,383.60 609.70,396.40 605.70,396.40 605.70,382.52 606.09,382.82 607.71,383.41"/>
    </edge>
    <edge id=":J4_3_c1" function="crossing" crossingEdges="J4_3_J4_2 J4_2_J4_3">
        <lane id=":J4_3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,378.60 603.20,378.60" outlineShape="596.80,376.60 603.20,376.60 603.38,378.74 603.92,380.49 604.00,380.60 596.00,380.60 596.08,380.49 596.62,378.74"/>
    </edge>
    <edge id=":J4_3_c2" function="crossing" crossingEdges="J4_3_J3_3 J3_3_J4_3">
        <lane id=":J4_3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="592.30,396.40 592.30,383.60" outlineShape="590.30,396.40 590.30,383.60 592.29,383.41 593.91,382.82 594.30,382.52 594.30,396.40"/>
    </edge>
    <edge id=":J4_3_w0" function="walkingarea">
        <lane id=":J4_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="4.00" shape="594.30,396.40 590.30,396.40 590.30,398.90 609.70,398.90 609.70,396.40 605.70,396.40"/>
    </edge>
    <edge id=":J4_3_w1" function="walkingarea">
        <lane id=":J4_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="609.70,383.60 609.70,381.10 605.20,376.60 603.20,376.60 603.38,378.74 603.92,380.49 604.83,381.85 606.09,382.82 607.71,383.41"/>
    </edge>
    <edge id=":J4_3_w2" function="walkingarea">
        <lane id=":J4_3_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="596.80,376.60 594.80,376.60 590.30,381.10 590.30,383.60 592.29,383.41 593.91,382.82 595.17,381.85 596.08,380.49 596.62,378.74"/>
    </edge>
    <edge id=":J4_3_J3_3_bay_0" function="internal">
        <lane id=":J4_3_J3_3_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="507.00,394.80 502.79,395.30 500.00,396.40 497.21,397.50 493.00,398.00"/>
        <lane id=":J4_3_J3_3_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="507.00,391.60 502.79,392.10 500.00,393.20 497.21,394.30 493.00,394.80"/>
        <lane id=":J4_3_J3_3_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="507.00,391.60 493.00,391.60"/>
    </edge>
    <edge id=":J4_3_J3_3_bay_w0" function="walkingarea">
        <lane id=":J4_3_J3_3_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="493.00,399.60 493.00,402.10 496.03,401.86 498.23,401.27 500.00,400.50 501.77,399.73 503.97,399.14 507.00,398.90 507.00,396.40 503.97,396.64 501.77,397.23 500.00,398.00 498.23,398.77 496.03,399.36"/>
    </edge>
    <edge id=":J5_0_0" function="internal">
        <lane id=":J5_0_0_0" index="0" disallow="pedestrian" speed="5.67" length="6.61" width="3.20" shape="745.20,8.90 744.94,7.11 744.18,5.83 742.89,5.06 741.10,4.80"/>
        <lane id=":J5_0_0_1" index="1" disallow="pedestrian" speed="7.34" length="11.77" width="3.20" shape="748.40,8.90 747.94,5.71 746.57,3.42 744.29,2.06 741.10,1.60"/>
    </edge>
    <edge id=":J5_0_2" function="internal">
        <lane id=":J5_0_2_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="741.10,-4.80 747.09,-3.94 751.38,-1.38 753.94,2.91 754.80,8.90"/>
        <lane id=":J5_0_2_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="741.10,-1.60 745.69,-0.94 748.98,1.02 750.94,4.31 751.60,8.90"/>
    </edge>
    <edge id=":J5_0_c0" function="crossing" crossingEdges="J5_0_J5_1 J5_1_J5_0">
        <lane id=":J5_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="756.40,6.90 743.60,6.90" outlineShape="756.40,8.90 743.60,8.90 743.50,8.90 743.60,8.90 743.53,8.14 743.32,7.51 742.98,7.03 742.49,6.68 741.86,6.47 741.46,6.43 743.60,4.90 756.40,4.90 756.04,4.90"/>
    </edge>
    <edge id=":J5_0_w0" function="walkingarea">
        <lane id=":J5_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="741.10,6.40 741.10,8.90 743.60,8.90 743.53,8.14 743.32,7.51 742.98,7.03 742.49,6.68 741.86,6.47"/>
    </edge>
    <edge id=":J5_0_w1" function="walkingarea">
        <lane id=":J5_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="756.40,8.90 758.90,8.90 758.41,3.46 756.92,-0.99 754.45,-4.45 750.99,-6.92 746.54,-8.41 741.10,-8.90 741.10,-6.40 745.77,-5.98 749.60,-4.70 752.58,-2.58 754.70,0.40 755.98,4.22"/>
    </edge>
    <edge id=":J5_0_J5_1_bay_0" function="internal">
        <lane id=":J5_0_J5_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="754.80,73.00 755.30,77.21 756.40,80.00 757.50,82.79 758.00,87.00"/>
        <lane id=":J5_0_J5_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="751.60,73.00 752.10,77.21 753.20,80.00 754.30,82.79 754.80,87.00"/>
        <lane id=":J5_0_J5_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="751.60,73.00 751.60,87.00"/>
    </edge>
    <edge id=":J5_0_J5_1_bay_w0" function="walkingarea">
        <lane id=":J5_0_J5_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="759.60,87.00 762.10,87.00 758.90,73.00 756.40,73.00 756.64,76.03 757.23,78.23 758.00,80.00 758.77,81.77 759.36,83.97"/>
    </edge>
    <edge id=":J5_1_0" function="internal">
        <lane id=":J5_1_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="745.20,146.60 744.69,142.84 743.18,140.15 741.10,138.83"/>
    </edge>
    <edge id=":J5_1_1" function="internal">
        <lane id=":J5_1_1_0" index="0" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="745.20,146.60 745.20,110.20"/>
        <lane id=":J5_1_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="748.40,146.60 748.40,110.20"/>
    </edge>
    <edge id=":J5_1_9" function="internal">
        <lane id=":J5_1_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="741.10,138.83 740.64,138.54 737.10,138.00"/>
    </edge>
    <edge id=":J5_1_3" function="internal">
        <lane id=":J5_1_3_0" index="0" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="758.00,110.20 757.50,121.49 756.40,129.63 755.30,137.15 754.80,146.60"/>
        <lane id=":J5_1_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="754.80,110.20 754.30,121.49 753.20,129.63 752.10,137.15 751.60,146.60"/>
    </edge>
    <edge id=":J5_1_5" function="internal">
        <lane id=":J5_1_5_0" index="0" disallow="pedestrian" speed="11.77" length="8.38" width="3.20" shape="751.60,110.20 750.90,118.55"/>
        <lane id=":J5_1_5_1" index="1" disallow="pedestrian" speed="11.27" length="7.31" width="3.20" shape="751.60,110.20 750.90,117.47"/>
    </edge>
    <edge id=":J5_1_10" function="internal">
        <lane id=":J5_1_10_0" index="0" disallow="pedestrian" speed="11.77" length="23.57" width="3.20" shape="750.90,118.55 750.69,120.96 747.98,128.65 743.44,133.26 737.10,134.80"/>
        <lane id=":J5_1_10_1" index="1" disallow="pedestrian" speed="11.27" length="21.85" width="3.20" shape="750.90,117.47 750.69,119.56 747.98,126.25 743.44,130.26 737.10,131.60"/>
    </edge>
    <edge id=":J5_1_7" function="internal">
        <lane id=":J5_1_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="737.10,118.80 740.64,118.26 743.17,116.65 744.56,114.20"/>
    </edge>
    <edge id=":J5_1_8" function="internal">
        <lane id=":J5_1_8_0" index="0" disallow="pedestrian" speed="10.75" length="22.41" width="3.20" shape="737.10,128.40 743.44,129.54 747.98,132.95 750.69,138.64 751.14,142.60"/>
    </edge>
    <edge id=":J5_1_11" function="internal">
        <lane id=":J5_1_11_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="744.56,114.20 744.69,113.96 745.20,110.20"/>
    </edge>
    <edge id=":J5_1_12" function="internal">
        <lane id=":J5_1_12_0" index="0" disallow="pedestrian" speed="10.75" length="4.03" width="3.20" shape="751.14,142.60 751.60,146.60"/>
    </edge>
    <edge id=":J5_1_c0" function="crossing" crossingEdges="J5_1_J5_2 J5_2_J5_1">
        <lane id=":J5_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="756.40,144.60 743.60,144.60" outlineShape="756.40,146.60 743.60,146.60 743.42,144.46 742.88,142.71 742.80,142.60 756.52,142.60"/>
    </edge>
    <edge id=":J5_1_c1" function="crossing" crossingEdges="J5_1_J5_0 J5_0_J5_1.L">
        <lane id=":J5_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="743.60,112.20 759.60,112.20" outlineShape="743.60,110.20 759.60,110.20 759.48,114.20 742.80,114.20 742.88,114.09 743.42,112.34"/>
    </edge>
    <edge id=":J5_1_c2" function="crossing" crossingEdges="J5_1_J4_1 J4_1_J5_1.L">
        <lane id=":J5_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="739.10,139.60 739.10,117.20" outlineShape="737.10,139.70 737.10,117.10 739.09,117.01 740.71,116.42 741.10,116.12 741.10,140.68 740.71,140.38 739.09,139.79"/>
    </edge>
    <edge id=":J5_1_w0" function="walkingarea">
        <lane id=":J5_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="737.10,139.60 737.10,142.60 741.10,146.60 743.60,146.60 743.42,144.46 742.88,142.71 741.98,141.35 740.71,140.38 739.09,139.79"/>
    </edge>
    <edge id=":J5_1_w1" function="walkingarea">
        <lane id=":J5_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="23.83" width="4.00" shape="756.40,146.60 758.90,146.60 762.10,110.20 759.60,110.20 759.36,117.97 758.77,123.70 758.00,128.40 757.23,133.10 756.64,138.83"/>
    </edge>
    <edge id=":J5_1_w2" function="walkingarea">
        <lane id=":J5_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="743.60,110.20 741.10,110.20 737.10,114.20 737.10,117.20 739.09,117.01 740.71,116.42 741.98,115.45 742.88,114.09 743.42,112.34"/>
    </edge>
    <edge id=":J5_1_J5_2_bay_0" function="internal">
        <lane id=":J5_1_J5_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="754.80,203.00 755.30,207.21 756.40,210.00 757.50,212.79 758.00,217.00"/>
        <lane id=":J5_1_J5_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="751.60,203.00 752.10,207.21 753.20,210.00 754.30,212.79 754.80,217.00"/>
        <lane id=":J5_1_J5_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="751.60,203.00 751.60,217.00"/>
    </edge>
    <edge id=":J5_1_J5_2_bay_w0" function="walkingarea">
        <lane id=":J5_1_J5_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="759.60,217.00 762.10,217.00 758.90,203.00 756.40,203.00 756.64,206.03 757.23,208.23 758.00,210.00 758.77,211.77 759.36,213.97"/>
    </edge>
    <edge id=":J5_2_0" function="internal">
        <lane id=":J5_2_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="745.20,276.60 744.69,272.84 743.18,270.15 741.10,268.83"/>
    </edge>
    <edge id=":J5_2_1" function="internal">
        <lane id=":J5_2_1_0" index="0" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="745.20,276.60 745.20,240.20"/>
        <lane id=":J5_2_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.40" width="3.20" shape="748.40,276.60 748.40,240.20"/>
    </edge>
    <edge id=":J5_2_9" function="internal">
        <lane id=":J5_2_9_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="741.10,268.83 740.64,268.54 737.10,268.00"/>
    </edge>
    <edge id=":J5_2_3" function="internal">
        <lane id=":J5_2_3_0" index="0" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="758.00,240.20 757.50,251.49 756.40,259.63 755.30,267.15 754.80,276.60"/>
        <lane id=":J5_2_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.58" width="3.20" shape="754.80,240.20 754.30,251.49 753.20,259.63 752.10,267.15 751.60,276.60"/>
    </edge>
    <edge id=":J5_2_5" function="internal">
        <lane id=":J5_2_5_0" index="0" disallow="pedestrian" speed="11.77" length="8.38" width="3.20" shape="751.60,240.20 750.90,248.55"/>
        <lane id=":J5_2_5_1" index="1" disallow="pedestrian" speed="11.27" length="7.31" width="3.20" shape="751.60,240.20 750.90,247.47"/>
    </edge>
    <edge id=":J5_2_10" function="internal">
        <lane id=":J5_2_10_0" index="0" disallow="pedestrian" speed="11.77" length="23.57" width="3.20" shape="750.90,248.55 750.69,250.96 747.98,258.65 743.44,263.26 737.10,264.80"/>
        <lane id=":J5_2_10_1" index="1" disallow="pedestrian" speed="11.27" length="21.85" width="3.20" shape="750.90,247.47 750.69,249.56 747.98,256.25 743.44,260.26 737.10,261.60"/>
    </edge>
    <edge id=":J5_2_7" function="internal">
        <lane id=":J5_2_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="737.10,248.80 740.64,248.26 743.17,246.65 744.56,244.20"/>
    </edge>
    <edge id=":J5_2_8" function="internal">
        <lane id=":J5_2_8_0" index="0" disallow="pedestrian" speed="10.75" length="22.41" width="3.20" shape="737.10,258.40 743.44,259.54 747.98,262.95 750.69,268.64 751.14,272.60"/>
    </edge>
    <edge id=":J5_2_11" function="internal">
        <lane id=":J5_2_11_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="744.56,244.20 744.69,243.96 745.20,240.20"/>
    </edge>
    <edge id=":J5_2_12" function="internal">
        <lane id=":J5_2_12_0" index="0" disallow="pedestrian" speed="10.75" length="4.03" width="3.20" shape="751.14,272.60 751.60,276.60"/>
    </edge>
    <edge id=":J5_2_c0" function="crossing" crossingEdges="J5_2_J5_3 J5_3_J5_2">
        <lane id=":J5_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="756.40,274.60 743.60,274.60" outlineShape="756.40,276.60 743.60,276.60 743.42,274.46 742.88,272.71 742.80,272.60 756.52,272.60"/>
    </edge>
    <edge id=":J5_2_c1" function="crossing" crossingEdges="J5_2_J5_1 J5_1_J5_2.L">
        <lane id=":J5_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="743.60,242.20 759.60,242.20" outlineShape="743.60,240.20 759.60,240.20 759.48,244.20 742.80,244.20 742.88,244.09 743.42,242.34"/>
    </edge>
    <edge id=":J5_2_c2" function="crossing" crossingEdges="J5_2_J4_2 J4_2_J5_2.L">
        <lane id=":J5_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="739.10,269.60 739.10,247.20" outlineShape="737.10,269.60 737.10,247.10 739.09,247.01 740.71,246.42 741.10,246.12 741.10,270.68 740.71,270.38 739.09,269.79"/>
    </edge>
    <edge id=":J5_2_w0" function="walkingarea">
        <lane id=":J5_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="737.10,269.60 737.10,272.60 741.10,276.60 743.60,276.60 743.42,274.46 742.88,272.71 741.98,271.35 740.71,270.38 739.09,269.79"/>
    </edge>
    <edge id=":J5_2_w1" function="walkingarea">
        <lane id=":J5_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="23.83" width="4.00" shape="756.40,276.60 758.90,276.60 762.10,240.20 759.60,240.20 759.36,247.97 758.77,253.70 758.00,258.40 757.23,263.10 756.64,268.83"/>
    </edge>
    <edge id=":J5_2_w2" function="walkingarea">
        <lane id=":J5_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="743.60,240.20 741.10,240.20 737.10,244.20 737.10,247.20 739.09,247.01 740.71,246.42 741.98,245.45 742.88,244.09 743.42,242.34"/>
    </edge>
    <edge id=":J5_2_J4_2_bay_0" function="internal">
        <lane id=":J5_2_J4_2_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="657.00,268.00 652.79,268.50 650.00,269.60 647.21,270.70 643.00,271.20"/>
        <lane id=":J5_2_J4_2_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="657.00,264.80 652.79,265.30 650.00,266.40 647.21,267.50 643.00,268.00"/>
        <lane id=":J5_2_J4_2_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="657.00,261.60 652.79,262.10 650.00,263.20 647.21,264.30 643.00,264.80"/>
        <lane id=":J5_2_J4_2_bay_0_3" index="3" disallow="pedestrian" speed="13.89" length="14.36" width="3.20" shape="657.00,261.60 643.00,261.60"/>
    </edge>
    <edge id=":J5_2_J4_2_bay_w0" function="walkingarea">
        <lane id=":J5_2_J4_2_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="3.00" shape="643.00,272.80 643.00,275.80 657.00,272.60 657.00,269.60 653.97,269.84 651.77,270.43 650.00,271.20 648.23,271.97 646.03,272.56"/>
    </edge>
    <edge id=":J5_3_0" function="internal">
        <lane id=":J5_3_0_0" index="0" disallow="pedestrian" speed="9.86" length="22.09" width="3.20" shape="754.80,381.10 753.94,387.09 751.37,391.38 747.09,393.94 741.10,394.80"/>
        <lane id=":J5_3_0_1" index="1" disallow="pedestrian" speed="8.69" length="16.93" width="3.20" shape="751.60,381.10 750.94,385.69 748.98,388.98 745.69,390.94 741.10,391.60"/>
    </edge>
    <edge id=":J5_3_2" function="internal">
        <lane id=":J5_3_2_0" index="0" disallow="pedestrian" speed="5.67" length="0.71" width="3.20" shape="741.10,385.20 741.80,385.10"/>
        <lane id=":J5_3_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.61" width="3.20" shape="741.10,388.40 744.29,387.94 746.58,386.57 747.46,385.10"/>
    </edge>
    <edge id=":J5_3_4" function="internal">
        <lane id=":J5_3_4_0" index="0" disallow="pedestrian" speed="5.67" length="5.91" width="3.20" shape="741.80,385.10 742.89,384.94 744.17,384.17 744.94,382.89 745.20,381.10"/>
        <lane id=":J5_3_4_1" index="1" disallow="pedestrian" speed="7.34" length="4.17" width="3.20" shape="747.46,385.10 747.94,384.29 748.40,381.10"/>
    </edge>
    <edge id=":J5_3_c0" function="crossing" crossingEdges="J5_3_J5_2 J5_2_J5_3">
        <lane id=":J5_3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="743.60,383.10 756.40,383.10" outlineShape="743.60,381.10 756.40,381.10 756.04,385.10 756.40,385.10 743.60,385.10 741.46,383.57 741.86,383.53 742.49,383.32 742.98,382.98 743.32,382.49 743.53,381.86"/>
    </edge>
    <edge id=":J5_3_w0" function="walkingarea">
        <lane id=":J5_3_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.63" width="4.00" shape="741.10,396.40 741.10,398.90 746.54,398.41 750.99,396.92 754.45,394.45 756.92,390.99 758.41,386.54 758.90,381.10 756.40,381.10 755.98,385.78 754.70,389.60 752.57,392.58 749.60,394.70 745.78,395.98"/>
    </edge>
    <edge id=":J5_3_w1" function="walkingarea">
        <lane id=":J5_3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="743.60,381.10 741.10,381.10 741.10,383.60 741.86,383.53 742.49,383.32 742.98,382.98 743.32,382.49 743.53,381.86"/>
    </edge>

    <edge id="J0_0_J0_1" from="J0_0" to="J0_1" priority="4" type="arterial">
        <lane id="J0_0_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.50" shape="7.65,8.90 7.65,113.40"/>
        <lane id="J0_0_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="4.80,8.90 4.80,113.40"/>
        <lane id="J0_0_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="1.60,8.90 1.60,113.40"/>
    </edge>
    <edge id="J0_0_J1_0" from="J0_0" to="J1_0" priority="4" type="arterial">
        <lane id="J0_0_J1_0_0" index="0" allow="pedestrian" speed="13.89" length="131.40" width="2.50" shape="8.90,-7.65 140.30,-7.65"/>
        <lane id="J0_0_J1_0_1" index="1" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="8.90,-4.80 140.30,-4.80"/>
        <lane id="J0_0_J1_0_2" index="2" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="8.90,-1.60 140.30,-1.60"/>
    </edge>
    <edge id="J0_1_J0_0" from="J0_1" to="J0_0" priority="4" type="arterial">
        <lane id="J0_1_J0_0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.50" shape="-7.65,113.40 -7.65,8.90"/>
        <lane id="J0_1_J0_0_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="-4.80,113.40 -4.80,8.90"/>
        <lane id="J0_1_J0_0_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="-1.60,113.40 -1.60,8.90"/>
    </edge>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" priority="4" type="arterial">
        <lane id="J0_1_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="93.60" width="2.50" shape="7.65,149.80 7.65,243.40"/>
        <lane id="J0_1_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="93.60" width="3.20" shape="4.80,149.80 4.80,243.40"/>
        <lane id="J0_1_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="93.60" width="3.20" shape="1.60,149.80 1.60,243.40"/>
    </edge>
    <edge id="J0_1_J1_1" from="J0_1" to="J0_1_J1_1_bay" priority="5" type="boulevard">
        <lane id="J0_1_J1_1_0" index="0" allow="pedestrian" speed="13.89" length="80.10" width="3.00" shape="12.90,118.90 93.00,118.90"/>
        <lane id="J0_1_J1_1_1" index="1" disallow="pedestrian" speed="13.89" length="80.10" width="3.20" shape="12.90,122.00 93.00,122.00"/>
        <lane id="J0_1_J1_1_2" index="2" disallow="pedestrian" speed="13.89" length="80.10" width="3.20" shape="12.90,125.20 93.00,125.20"/>
        <lane id="J0_1_J1_1_3" index="3" disallow="pedestrian" speed="13.89" length="80.10" width="3.20" shape="12.90,128.40 93.00,128.40"/>
    </edge>
    <edge id="J0_1_J1_1.L" from="J0_1_J1_1_bay" to="J1_1" priority="5" type="boulevard">
        <lane id="J0_1_J1_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="107.00,115.70 140.80,115.70"/>
        <lane id="J0_1_J1_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="107.00,118.80 140.80,118.80"/>
        <lane id="J0_1_J1_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="107.00,122.00 140.80,122.00"/>
        <lane id="J0_1_J1_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="107.00,125.20 140.80,125.20"/>
        <lane id="J0_1_J1_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="107.00,128.40 140.80,128.40"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_2_J0_1_bay" priority="4" type="arterial">
        <lane id="J0_2_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="2.50" shape="-7.65,243.40 -7.65,187.00"/>
        <lane id="J0_2_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="-4.80,243.40 -4.80,187.00"/>
        <lane id="J0_2_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="-1.60,243.40 -1.60,187.00"/>
    </edge>
    <edge id="J0_2_J0_1.L" from="J0_2_J0_1_bay" to="J0_1" priority="4" type="arterial">
        <lane id="J0_2_J0_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="-10.85,173.00 -10.85,149.80"/>
        <lane id="J0_2_J0_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="-8.00,173.00 -8.00,149.80"/>
        <lane id="J0_2_J0_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="-4.80,173.00 -4.80,149.80"/>
        <lane id="J0_2_J0_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="-1.60,173.00 -1.60,149.80"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" priority="4" type="arterial">
        <lane id="J0_2_J0_3_0" index="0" allow="pedestrian" speed="13.89" length="101.30" width="2.50" shape="7.65,279.80 7.65,381.10"/>
        <lane id="J0_2_J0_3_1" index="1" disallow="pedestrian" speed="13.89" length="101.30" width="3.20" shape="4.80,279.80 4.80,381.10"/>
        <lane id="J0_2_J0_3_2" index="2" disallow="pedestrian" speed="13.89" length="101.30" width="3.20" shape="1.60,279.80 1.60,381.10"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J1_2" priority="5" type="boulevard">
        <lane id="J0_2_J1_2_0" index="0" allow="pedestrian" speed="13.89" length="127.90" width="3.00" shape="12.90,248.90 140.80,248.90"/>
        <lane id="J0_2_J1_2_1" index="1" disallow="pedestrian" speed="13.89" length="127.90" width="3.20" shape="12.90,252.00 140.80,252.00"/>
        <lane id="J0_2_J1_2_2" index="2" disallow="pedestrian" speed="13.89" length="127.90" width="3.20" shape="12.90,255.20 140.80,255.20"/>
        <lane id="J0_2_J1_2_3" index="3" disallow="pedestrian" speed="13.89" length="127.90" width="3.20" shape="12.90,258.40 140.80,258.40"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_3_J0_2_bay" priority="4" type="arterial">
        <lane id="J0_3_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="64.10" width="2.50" shape="-7.65,381.10 -7.65,317.00"/>
        <lane id="J0_3_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="64.10" width="3.20" shape="-4.80,381.10 -4.80,317.00"/>
        <lane id="J0_3_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="64.10" width="3.20" shape="-1.60,381.10 -1.60,317.00"/>
    </edge>
    <edge id="J0_3_J0_2.L" from="J0_3_J0_2_bay" to="J0_2" priority="4" type="arterial">
        <lane id="J0_3_J0_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="-10.85,303.00 -10.85,279.80"/>
        <lane id="J0_3_J0_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="-8.00,303.00 -8.00,279.80"/>
        <lane id="J0_3_J0_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="-4.80,303.00 -4.80,279.80"/>
        <lane id="J0_3_J0_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="-1.60,303.00 -1.60,279.80"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" priority="4" type="arterial">
        <lane id="J0_3_J1_3_0" index="0" allow="pedestrian" speed="13.89" length="139.10" width="2.50" shape="8.90,382.35 148.00,382.35"/>
        <lane id="J0_3_J1_3_1" index="1" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="8.90,385.20 148.00,385.20"/>
        <lane id="J0_3_J1_3_2" index="2" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="8.90,388.40 148.00,388.40"/>
    </edge>
    <edge id="J1_0_J0_0" from="J1_0" to="J0_0" priority="4" type="arterial">
        <lane id="J1_0_J0_0_0" index="0" allow="pedestrian" speed="13.89" length="131.40" width="2.50" shape="140.30,7.65 8.90,7.65"/>
        <lane id="J1_0_J0_0_1" index="1" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="140.30,4.80 8.90,4.80"/>
        <lane id="J1_0_J0_0_2" index="2" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="140.30,1.60 8.90,1.60"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" priority="2" type="side">
        <lane id="J1_0_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="96.80" width="2.00" shape="154.20,13.40 154.20,110.20"/>
        <lane id="J1_0_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="96.80" width="3.20" shape="151.60,13.40 151.60,110.20"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J1_0_J2_0_bay" priority="4" type="arterial">
        <lane id="J1_0_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="83.30" width="2.50" shape="159.70,-7.65 243.00,-7.65"/>
        <lane id="J1_0_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="83.30" width="3.20" shape="159.70,-4.80 243.00,-4.80"/>
        <lane id="J1_0_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="83.30" width="3.20" shape="159.70,-1.60 243.00,-1.60"/>
    </edge>
    <edge id="J1_0_J2_0.L" from="J1_0_J2_0_bay" to="J2_0" priority="4" type="arterial">
        <lane id="J1_0_J2_0.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="257.00,-10.85 283.40,-10.85"/>
        <lane id="J1_0_J2_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="257.00,-8.00 283.40,-8.00"/>
        <lane id="J1_0_J2_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="257.00,-4.80 283.40,-4.80"/>
        <lane id="J1_0_J2_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="257.00,-1.60 283.40,-1.60"/>
    </edge>
    <edge id="J1_1_J0_1" from="J1_1" to="J1_1_J0_1_bay" priority="5" type="boulevard">
        <lane id="J1_1_J0_1_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="140.80,141.10 57.00,141.10"/>
        <lane id="J1_1_J0_1_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="140.80,138.00 57.00,138.00"/>
        <lane id="J1_1_J0_1_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="140.80,134.80 57.00,134.80"/>
        <lane id="J1_1_J0_1_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="140.80,131.60 57.00,131.60"/>
    </edge>
    <edge id="J1_1_J0_1.L" from="J1_1_J0_1_bay" to="J0_1" priority="5" type="boulevard">
        <lane id="J1_1_J0_1.L_0" index="0" allow="pedestrian" speed="13.89" length="30.10" width="3.00" shape="43.00,144.30 12.90,144.30"/>
        <lane id="J1_1_J0_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,141.20 12.90,141.20"/>
        <lane id="J1_1_J0_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,138.00 12.90,138.00"/>
        <lane id="J1_1_J0_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,134.80 12.90,134.80"/>
        <lane id="J1_1_J0_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,131.60 12.90,131.60"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" priority="2" type="side">
        <lane id="J1_1_J1_0_0" index="0" allow="pedestrian" speed="8.33" length="96.80" width="2.00" shape="145.80,110.20 145.80,13.40"/>
        <lane id="J1_1_J1_0_1" index="1" disallow="pedestrian" speed="8.33" length="96.80" width="3.20" shape="148.40,110.20 148.40,13.40"/>
    </edge>
    <edge id="J1_1_J1_2" from="J1_1" to="J1_2" priority="2" type="side">
        <lane id="J1_1_J1_2_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="154.20,149.80 154.20,243.40"/>
        <lane id="J1_1_J1_2_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="151.60,149.80 151.60,243.40"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J1_1_J2_1_bay" priority="5" type="boulevard">
        <lane id="J1_1_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="159.20,118.90 243.00,118.90"/>
        <lane id="J1_1_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="159.20,122.00 243.00,122.00"/>
        <lane id="J1_1_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="159.20,125.20 243.00,125.20"/>
        <lane id="J1_1_J2_1_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="159.20,128.40 243.00,128.40"/>
    </edge>
    <edge id="J1_1_J2_1.L" from="J1_1_J2_1_bay" to="J2_1" priority="5" type="boulevard">
        <lane id="J1_1_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="257.00,115.70 283.90,115.70"/>
        <lane id="J1_1_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,118.80 283.90,118.80"/>
        <lane id="J1_1_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,122.00 283.90,122.00"/>
        <lane id="J1_1_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,125.20 283.90,125.20"/>
        <lane id="J1_1_J2_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,128.40 283.90,128.40"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J1_2_J0_2_bay" priority="5" type="boulevard">
        <lane id="J1_2_J0_2_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="140.80,271.10 57.00,271.10"/>
        <lane id="J1_2_J0_2_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="140.80,268.00 57.00,268.00"/>
        <lane id="J1_2_J0_2_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="140.80,264.80 57.00,264.80"/>
        <lane id="J1_2_J0_2_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="140.80,261.60 57.00,261.60"/>
    </edge>
    <edge id="J1_2_J0_2.L" from="J1_2_J0_2_bay" to="J0_2" priority="5" type="boulevard">
        <lane id="J1_2_J0_2.L_0" index="0" allow="pedestrian" speed="13.89" length="30.10" width="3.00" shape="43.00,274.30 12.90,274.30"/>
        <lane id="J1_2_J0_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,271.20 12.90,271.20"/>
        <lane id="J1_2_J0_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,268.00 12.90,268.00"/>
        <lane id="J1_2_J0_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,264.80 12.90,264.80"/>
        <lane id="J1_2_J0_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="43.00,261.60 12.90,261.60"/>
    </edge>
    <edge id="J1_2_J1_1" from="J1_2" to="J1_1" priority="2" type="side">
        <lane id="J1_2_J1_1_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="145.80,243.40 145.80,149.80"/>
        <lane id="J1_2_J1_1_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="148.40,243.40 148.40,149.80"/>
    </edge>
    <edge id="J1_2_J2_2" from="J1_2" to="J1_2_J2_2_bay" priority="5" type="boulevard">
        <lane id="J1_2_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="159.20,248.90 243.00,248.90"/>
        <lane id="J1_2_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="159.20,252.00 243.00,252.00"/>
        <lane id="J1_2_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="159.20,255.20 243.00,255.20"/>
        <lane id="J1_2_J2_2_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="159.20,258.40 243.00,258.40"/>
    </edge>
    <edge id="J1_2_J2_2.L" from="J1_2_J2_2_bay" to="J2_2" priority="5" type="boulevard">
        <lane id="J1_2_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="257.00,245.70 283.90,245.70"/>
        <lane id="J1_2_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,248.80 283.90,248.80"/>
        <lane id="J1_2_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,252.00 283.90,252.00"/>
        <lane id="J1_2_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,255.20 283.90,255.20"/>
        <lane id="J1_2_J2_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="257.00,258.40 283.90,258.40"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" priority="4" type="arterial">
        <lane id="J1_3_J0_3_0" index="0" allow="pedestrian" speed="13.89" length="139.10" width="2.50" shape="148.00,397.65 8.90,397.65"/>
        <lane id="J1_3_J0_3_1" index="1" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="148.00,394.80 8.90,394.80"/>
        <lane id="J1_3_J0_3_2" index="2" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="148.00,391.60 8.90,391.60"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" priority="4" type="arterial">
        <lane id="J1_3_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="134.60" width="2.50" shape="152.00,382.35 286.60,382.35"/>
        <lane id="J1_3_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="152.00,385.20 286.60,385.20"/>
        <lane id="J1_3_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="152.00,388.40 286.60,388.40"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" priority="4" type="arterial">
        <lane id="J2_0_J1_0_0" index="0" allow="pedestrian" speed="13.89" length="123.70" width="2.50" shape="283.40,7.65 159.70,7.65"/>
        <lane id="J2_0_J1_0_1" index="1" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="283.40,4.80 159.70,4.80"/>
        <lane id="J2_0_J1_0_2" index="2" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="283.40,1.60 159.70,1.60"/>
    </edge>
    <edge id="J2_0_J2_1" from="J2_0" to="J2_0_J2_1_bay" priority="4" type="arterial">
        <lane id="J2_0_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="307.65,13.40 307.65,73.00"/>
        <lane id="J2_0_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="304.80,13.40 304.80,73.00"/>
        <lane id="J2_0_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="301.60,13.40 301.60,73.00"/>
    </edge>
    <edge id="J2_0_J2_1.L" from="J2_0_J2_1_bay" to="J2_1" priority="4" type="arterial">
        <lane id="J2_0_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="310.85,87.00 310.85,110.20"/>
        <lane id="J2_0_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="308.00,87.00 308.00,110.20"/>
        <lane id="J2_0_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="304.80,87.00 304.80,110.20"/>
        <lane id="J2_0_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="301.60,87.00 301.60,110.20"/>
    </edge>
    <edge id="J2_0_J3_0" from="J2_0" to="J2_0_J3_0_bay" priority="4" type="arterial">
        <lane id="J2_0_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="79.60" width="2.50" shape="313.40,-7.65 393.00,-7.65"/>
        <lane id="J2_0_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="79.60" width="3.20" shape="313.40,-4.80 393.00,-4.80"/>
        <lane id="J2_0_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="79.60" width="3.20" shape="313.40,-1.60 393.00,-1.60"/>
    </edge>
    <edge id="J2_0_J3_0.L" from="J2_0_J3_0_bay" to="J3_0" priority="4" type="arterial">
        <lane id="J2_0_J3_0.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="407.00,-10.85 433.40,-10.85"/>
        <lane id="J2_0_J3_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="407.00,-8.00 433.40,-8.00"/>
        <lane id="J2_0_J3_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="407.00,-4.80 433.40,-4.80"/>
        <lane id="J2_0_J3_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="407.00,-1.60 433.40,-1.60"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J2_1_J1_1_bay" priority="5" type="boulevard">
        <lane id="J2_1_J1_1_0" index="0" allow="pedestrian" speed="13.89" length="76.90" width="3.00" shape="283.90,141.10 207.00,141.10"/>
        <lane id="J2_1_J1_1_1" index="1" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="283.90,138.00 207.00,138.00"/>
        <lane id="J2_1_J1_1_2" index="2" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="283.90,134.80 207.00,134.80"/>
        <lane id="J2_1_J1_1_3" index="3" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="283.90,131.60 207.00,131.60"/>
    </edge>
    <edge id="J2_1_J1_1.L" from="J2_1_J1_1_bay" to="J1_1" priority="5" type="boulevard">
        <lane id="J2_1_J1_1.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="193.00,144.30 159.20,144.30"/>
        <lane id="J2_1_J1_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="193.00,141.20 159.20,141.20"/>
        <lane id="J2_1_J1_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="193.00,138.00 159.20,138.00"/>
        <lane id="J2_1_J1_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="193.00,134.80 159.20,134.80"/>
        <lane id="J2_1_J1_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="193.00,131.60 159.20,131.60"/>
    </edge>
    <edge id="J2_1_J2_0" from="J2_1" to="J2_1_J2_0_bay" priority="4" type="arterial">
        <lane id="J2_1_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="292.35,110.20 292.35,57.00"/>
        <lane id="J2_1_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="295.20,110.20 295.20,57.00"/>
        <lane id="J2_1_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="298.40,110.20 298.40,57.00"/>
    </edge>
    <edge id="J2_1_J2_0.L" from="J2_1_J2_0_bay" to="J2_0" priority="4" type="arterial">
        <lane id="J2_1_J2_0.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="289.15,43.00 289.15,13.40"/>
        <lane id="J2_1_J2_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="292.00,43.00 292.00,13.40"/>
        <lane id="J2_1_J2_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="295.20,43.00 295.20,13.40"/>
        <lane id="J2_1_J2_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="298.40,43.00 298.40,13.40"/>
    </edge>
    <edge id="J2_1_J2_2" from="J2_1" to="J2_1_J2_2_bay" priority="4" type="arterial">
        <lane id="J2_1_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="307.65,149.80 307.65,203.00"/>
        <lane id="J2_1_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="304.80,149.80 304.80,203.00"/>
        <lane id="J2_1_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="301.60,149.80 301.60,203.00"/>
    </edge>
    <edge id="J2_1_J2_2.L" from="J2_1_J2_2_bay" to="J2_2" priority="4" type="arterial">
        <lane id="J2_1_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="310.85,217.00 310.85,240.20"/>
        <lane id="J2_1_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="308.00,217.00 308.00,240.20"/>
        <lane id="J2_1_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="304.80,217.00 304.80,240.20"/>
        <lane id="J2_1_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="301.60,217.00 301.60,240.20"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J2_1_J3_1_bay" priority="5" type="boulevard">
        <lane id="J2_1_J3_1_0" index="0" allow="pedestrian" speed="13.89" length="76.90" width="3.00" shape="316.10,118.90 393.00,118.90"/>
        <lane id="J2_1_J3_1_1" index="1" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="316.10,122.00 393.00,122.00"/>
        <lane id="J2_1_J3_1_2" index="2" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="316.10,125.20 393.00,125.20"/>
        <lane id="J2_1_J3_1_3" index="3" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="316.10,128.40 393.00,128.40"/>
    </edge>
    <edge id="J2_1_J3_1.L" from="J2_1_J3_1_bay" to="J3_1" priority="5" type="boulevard">
        <lane id="J2_1_J3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="407.00,115.70 433.90,115.70"/>
        <lane id="J2_1_J3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,118.80 433.90,118.80"/>
        <lane id="J2_1_J3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,122.00 433.90,122.00"/>
        <lane id="J2_1_J3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,125.20 433.90,125.20"/>
        <lane id="J2_1_J3_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,128.40 433.90,128.40"/>
    </edge>
    <edge id="J2_2_J1_2" from="J2_2" to="J1_2" priority="5" type="boulevard">
        <lane id="J2_2_J1_2_0" index="0" allow="pedestrian" speed="13.89" length="124.70" width="3.00" shape="283.90,271.10 159.20,271.10"/>
        <lane id="J2_2_J1_2_1" index="1" disallow="pedestrian" speed="13.89" length="124.70" width="3.20" shape="283.90,268.00 159.20,268.00"/>
        <lane id="J2_2_J1_2_2" index="2" disallow="pedestrian" speed="13.89" length="124.70" width="3.20" shape="283.90,264.80 159.20,264.80"/>
        <lane id="J2_2_J1_2_3" index="3" disallow="pedestrian" speed="13.89" length="124.70" width="3.20" shape="283.90,261.60 159.20,261.60"/>
    </edge>
    <edge id="J2_2_J2_1" from="J2_2" to="J2_2_J2_1_bay" priority="4" type="arterial">
        <lane id="J2_2_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="292.35,240.20 292.35,187.00"/>
        <lane id="J2_2_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="295.20,240.20 295.20,187.00"/>
        <lane id="J2_2_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="298.40,240.20 298.40,187.00"/>
    </edge>
    <edge id="J2_2_J2_1.L" from="J2_2_J2_1_bay" to="J2_1" priority="4" type="arterial">
        <lane id="J2_2_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="289.15,173.00 289.15,149.80"/>
        <lane id="J2_2_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="292.00,173.00 292.00,149.80"/>
        <lane id="J2_2_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="295.20,173.00 295.20,149.80"/>
        <lane id="J2_2_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="298.40,173.00 298.40,149.80"/>
    </edge>
    <edge id="J2_2_J2_3" from="J2_2" to="J2_2_J2_3_bay" priority="4" type="arterial">
        <lane id="J2_2_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="307.65,279.80 307.65,333.00"/>
        <lane id="J2_2_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="304.80,279.80 304.80,333.00"/>
        <lane id="J2_2_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="301.60,279.80 301.60,333.00"/>
    </edge>
    <edge id="J2_2_J2_3.L" from="J2_2_J2_3_bay" to="J2_3" priority="4" type="arterial">
        <lane id="J2_2_J2_3.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="310.85,347.00 310.85,376.60"/>
        <lane id="J2_2_J2_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="308.00,347.00 308.00,376.60"/>
        <lane id="J2_2_J2_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="304.80,347.00 304.80,376.60"/>
        <lane id="J2_2_J2_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="301.60,347.00 301.60,376.60"/>
    </edge>
    <edge id="J2_2_J3_2" from="J2_2" to="J2_2_J3_2_bay" priority="5" type="boulevard">
        <lane id="J2_2_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="76.90" width="3.00" shape="316.10,248.90 393.00,248.90"/>
        <lane id="J2_2_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="316.10,252.00 393.00,252.00"/>
        <lane id="J2_2_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="316.10,255.20 393.00,255.20"/>
        <lane id="J2_2_J3_2_3" index="3" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="316.10,258.40 393.00,258.40"/>
    </edge>
    <edge id="J2_2_J3_2.L" from="J2_2_J3_2_bay" to="J3_2" priority="5" type="boulevard">
        <lane id="J2_2_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="407.00,245.70 433.90,245.70"/>
        <lane id="J2_2_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,248.80 433.90,248.80"/>
        <lane id="J2_2_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,252.00 433.90,252.00"/>
        <lane id="J2_2_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,255.20 433.90,255.20"/>
        <lane id="J2_2_J3_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="407.00,258.40 433.90,258.40"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" priority="4" type="arterial">
        <lane id="J2_3_J1_3_0" index="0" allow="pedestrian" speed="13.89" length="134.60" width="2.50" shape="286.60,397.65 152.00,397.65"/>
        <lane id="J2_3_J1_3_1" index="1" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="286.60,394.80 152.00,394.80"/>
        <lane id="J2_3_J1_3_2" index="2" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="286.60,391.60 152.00,391.60"/>
    </edge>
    <edge id="J2_3_J2_2" from="J2_3" to="J2_3_J2_2_bay" priority="4" type="arterial">
        <lane id="J2_3_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="292.35,376.60 292.35,317.00"/>
        <lane id="J2_3_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="295.20,376.60 295.20,317.00"/>
        <lane id="J2_3_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="298.40,376.60 298.40,317.00"/>
    </edge>
    <edge id="J2_3_J2_2.L" from="J2_3_J2_2_bay" to="J2_2" priority="4" type="arterial">
        <lane id="J2_3_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="289.15,303.00 289.15,279.80"/>
        <lane id="J2_3_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="292.00,303.00 292.00,279.80"/>
        <lane id="J2_3_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="295.20,303.00 295.20,279.80"/>
        <lane id="J2_3_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="298.40,303.00 298.40,279.80"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" priority="4" type="arterial">
        <lane id="J2_3_J3_3_0" index="0" allow="pedestrian" speed="13.89" length="120.00" width="2.50" shape="316.60,382.35 436.60,382.35"/>
        <lane id="J2_3_J3_3_1" index="1" disallow="pedestrian" speed="13.89" length="120.00" width="3.20" shape="316.60,385.20 436.60,385.20"/>
        <lane id="J2_3_J3_3_2" index="2" disallow="pedestrian" speed="13.89" length="120.00" width="3.20" shape="316.60,388.40 436.60,388.40"/>
    </edge>
    <edge id="J3_0_J2_0" from="J3_0" to="J2_0" priority="4" type="arterial">
        <lane id="J3_0_J2_0_0" index="0" allow="pedestrian" speed="13.89" length="120.00" width="2.50" shape="433.40,7.65 313.40,7.65"/>
        <lane id="J3_0_J2_0_1" index="1" disallow="pedestrian" speed="13.89" length="120.00" width="3.20" shape="433.40,4.80 313.40,4.80"/>
        <lane id="J3_0_J2_0_2" index="2" disallow="pedestrian" speed="13.89" length="120.00" width="3.20" shape="433.40,1.60 313.40,1.60"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_0_J3_1_bay" priority="4" type="arterial">
        <lane id="J3_0_J3_1_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="457.65,13.40 457.65,73.00"/>
        <lane id="J3_0_J3_1_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="454.80,13.40 454.80,73.00"/>
        <lane id="J3_0_J3_1_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="451.60,13.40 451.60,73.00"/>
    </edge>
    <edge id="J3_0_J3_1.L" from="J3_0_J3_1_bay" to="J3_1" priority="4" type="arterial">
        <lane id="J3_0_J3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="460.85,87.00 460.85,110.20"/>
        <lane id="J3_0_J3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="458.00,87.00 458.00,110.20"/>
        <lane id="J3_0_J3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="454.80,87.00 454.80,110.20"/>
        <lane id="J3_0_J3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="451.60,87.00 451.60,110.20"/>
    </edge>
    <edge id="J3_0_J4_0" from="J3_0" to="J4_0" priority="4" type="arterial">
        <lane id="J3_0_J4_0_0" index="0" allow="pedestrian" speed="13.89" length="134.60" width="2.50" shape="463.40,-7.65 598.00,-7.65"/>
        <lane id="J3_0_J4_0_1" index="1" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="463.40,-4.80 598.00,-4.80"/>
        <lane id="J3_0_J4_0_2" index="2" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="463.40,-1.60 598.00,-1.60"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J3_1_J2_1_bay" priority="5" type="boulevard">
        <lane id="J3_1_J2_1_0" index="0" allow="pedestrian" speed="13.89" length="76.90" width="3.00" shape="433.90,141.10 357.00,141.10"/>
        <lane id="J3_1_J2_1_1" index="1" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="433.90,138.00 357.00,138.00"/>
        <lane id="J3_1_J2_1_2" index="2" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="433.90,134.80 357.00,134.80"/>
        <lane id="J3_1_J2_1_3" index="3" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="433.90,131.60 357.00,131.60"/>
    </edge>
    <edge id="J3_1_J2_1.L" from="J3_1_J2_1_bay" to="J2_1" priority="5" type="boulevard">
        <lane id="J3_1_J2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="343.00,144.30 316.10,144.30"/>
        <lane id="J3_1_J2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,141.20 316.10,141.20"/>
        <lane id="J3_1_J2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,138.00 316.10,138.00"/>
        <lane id="J3_1_J2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,134.80 316.10,134.80"/>
        <lane id="J3_1_J2_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,131.60 316.10,131.60"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_1_J3_0_bay" priority="4" type="arterial">
        <lane id="J3_1_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="442.35,110.20 442.35,57.00"/>
        <lane id="J3_1_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="445.20,110.20 445.20,57.00"/>
        <lane id="J3_1_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="448.40,110.20 448.40,57.00"/>
    </edge>
    <edge id="J3_1_J3_0.L" from="J3_1_J3_0_bay" to="J3_0" priority="4" type="arterial">
        <lane id="J3_1_J3_0.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="439.15,43.00 439.15,13.40"/>
        <lane id="J3_1_J3_0.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="442.00,43.00 442.00,13.40"/>
        <lane id="J3_1_J3_0.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="445.20,43.00 445.20,13.40"/>
        <lane id="J3_1_J3_0.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="448.40,43.00 448.40,13.40"/>
    </edge>
    <edge id="J3_1_J3_2" from="J3_1" to="J3_1_J3_2_bay" priority="4" type="arterial">
        <lane id="J3_1_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="457.65,149.80 457.65,203.00"/>
        <lane id="J3_1_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="454.80,149.80 454.80,203.00"/>
        <lane id="J3_1_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="451.60,149.80 451.60,203.00"/>
    </edge>
    <edge id="J3_1_J3_2.L" from="J3_1_J3_2_bay" to="J3_2" priority="4" type="arterial">
        <lane id="J3_1_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="460.85,217.00 460.85,240.20"/>
        <lane id="J3_1_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="458.00,217.00 458.00,240.20"/>
        <lane id="J3_1_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="454.80,217.00 454.80,240.20"/>
        <lane id="J3_1_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="451.60,217.00 451.60,240.20"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" priority="5" type="boulevard">
        <lane id="J3_1_J4_1_0" index="0" allow="pedestrian" speed="13.89" length="124.70" width="3.00" shape="466.10,118.90 590.80,118.90"/>
        <lane id="J3_1_J4_1_1" index="1" disallow="pedestrian" speed="13.89" length="124.70" width="3.20" shape="466.10,122.00 590.80,122.00"/>
        <lane id="J3_1_J4_1_2" index="2" disallow="pedestrian" speed="13.89" length="124.70" width="3.20" shape="466.10,125.20 590.80,125.20"/>
        <lane id="J3_1_J4_1_3" index="3" disallow="pedestrian" speed="13.89" length="124.70" width="3.20" shape="466.10,128.40 590.80,128.40"/>
    </edge>
    <edge id="J3_2_J2_2" from="J3_2" to="J3_2_J2_2_bay" priority="5" type="boulevard">
        <lane id="J3_2_J2_2_0" index="0" allow="pedestrian" speed="13.89" length="76.90" width="3.00" shape="433.90,271.10 357.00,271.10"/>
        <lane id="J3_2_J2_2_1" index="1" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="433.90,268.00 357.00,268.00"/>
        <lane id="J3_2_J2_2_2" index="2" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="433.90,264.80 357.00,264.80"/>
        <lane id="J3_2_J2_2_3" index="3" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="433.90,261.60 357.00,261.60"/>
    </edge>
    <edge id="J3_2_J2_2.L" from="J3_2_J2_2_bay" to="J2_2" priority="5" type="boulevard">
        <lane id="J3_2_J2_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="343.00,274.30 316.10,274.30"/>
        <lane id="J3_2_J2_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,271.20 316.10,271.20"/>
        <lane id="J3_2_J2_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,268.00 316.10,268.00"/>
        <lane id="J3_2_J2_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,264.80 316.10,264.80"/>
        <lane id="J3_2_J2_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="343.00,261.60 316.10,261.60"/>
    </edge>
    <edge id="J3_2_J3_1" from="J3_2" to="J3_2_J3_1_bay" priority="4" type="arterial">
        <lane id="J3_2_J3_1_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="442.35,240.20 442.35,187.00"/>
        <lane id="J3_2_J3_1_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="445.20,240.20 445.20,187.00"/>
        <lane id="J3_2_J3_1_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="448.40,240.20 448.40,187.00"/>
    </edge>
    <edge id="J3_2_J3_1.L" from="J3_2_J3_1_bay" to="J3_1" priority="4" type="arterial">
        <lane id="J3_2_J3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="439.15,173.00 439.15,149.80"/>
        <lane id="J3_2_J3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="442.00,173.00 442.00,149.80"/>
        <lane id="J3_2_J3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="445.20,173.00 445.20,149.80"/>
        <lane id="J3_2_J3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="448.40,173.00 448.40,149.80"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_2_J3_3_bay" priority="4" type="arterial">
        <lane id="J3_2_J3_3_0" index="0" allow="pedestrian" speed="13.89" length="53.20" width="2.50" shape="457.65,279.80 457.65,333.00"/>
        <lane id="J3_2_J3_3_1" index="1" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="454.80,279.80 454.80,333.00"/>
        <lane id="J3_2_J3_3_2" index="2" disallow="pedestrian" speed="13.89" length="53.20" width="3.20" shape="451.60,279.80 451.60,333.00"/>
    </edge>
    <edge id="J3_2_J3_3.L" from="J3_2_J3_3_bay" to="J3_3" priority="4" type="arterial">
        <lane id="J3_2_J3_3.L_0" index="0" allow="pedestrian" speed="13.89" length="29.60" width="2.50" shape="460.85,347.00 460.85,376.60"/>
        <lane id="J3_2_J3_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="458.00,347.00 458.00,376.60"/>
        <lane id="J3_2_J3_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="454.80,347.00 454.80,376.60"/>
        <lane id="J3_2_J3_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="29.60" width="3.20" shape="451.60,347.00 451.60,376.60"/>
    </edge>
    <edge id="J3_2_J4_2" from="J3_2" to="J3_2_J4_2_bay" priority="5" type="boulevard">
        <lane id="J3_2_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="76.90" width="3.00" shape="466.10,248.90 543.00,248.90"/>
        <lane id="J3_2_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="466.10,252.00 543.00,252.00"/>
        <lane id="J3_2_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="466.10,255.20 543.00,255.20"/>
        <lane id="J3_2_J4_2_3" index="3" disallow="pedestrian" speed="13.89" length="76.90" width="3.20" shape="466.10,258.40 543.00,258.40"/>
    </edge>
    <edge id="J3_2_J4_2.L" from="J3_2_J4_2_bay" to="J4_2" priority="5" type="boulevard">
        <lane id="J3_2_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="557.00,245.70 590.80,245.70"/>
        <lane id="J3_2_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="557.00,248.80 590.80,248.80"/>
        <lane id="J3_2_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="557.00,252.00 590.80,252.00"/>
        <lane id="J3_2_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="557.00,255.20 590.80,255.20"/>
        <lane id="J3_2_J4_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="557.00,258.40 590.80,258.40"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J3_3_J2_3_bay" priority="4" type="arterial">
        <lane id="J3_3_J2_3_0" index="0" allow="pedestrian" speed="13.89" length="79.60" width="2.50" shape="436.60,397.65 357.00,397.65"/>
        <lane id="J3_3_J2_3_1" index="1" disallow="pedestrian" speed="13.89" length="79.60" width="3.20" shape="436.60,394.80 357.00,394.80"/>
        <lane id="J3_3_J2_3_2" index="2" disallow="pedestrian" speed="13.89" length="79.60" width="3.20" shape="436.60,391.60 357.00,391.60"/>
    </edge>
    <edge id="J3_3_J2_3.L" from="J3_3_J2_3_bay" to="J2_3" priority="4" type="arterial">
        <lane id="J3_3_J2_3.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="343.00,400.85 316.60,400.85"/>
        <lane id="J3_3_J2_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="343.00,398.00 316.60,398.00"/>
        <lane id="J3_3_J2_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="343.00,394.80 316.60,394.80"/>
        <lane id="J3_3_J2_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="343.00,391.60 316.60,391.60"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_3_J3_2_bay" priority="4" type="arterial">
        <lane id="J3_3_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="59.60" width="2.50" shape="442.35,376.60 442.35,317.00"/>
        <lane id="J3_3_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="445.20,376.60 445.20,317.00"/>
        <lane id="J3_3_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="59.60" width="3.20" shape="448.40,376.60 448.40,317.00"/>
    </edge>
    <edge id="J3_3_J3_2.L" from="J3_3_J3_2_bay" to="J3_2" priority="4" type="arterial">
        <lane id="J3_3_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="439.15,303.00 439.15,279.80"/>
        <lane id="J3_3_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="442.00,303.00 442.00,279.80"/>
        <lane id="J3_3_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="445.20,303.00 445.20,279.80"/>
        <lane id="J3_3_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="448.40,303.00 448.40,279.80"/>
    </edge>
    <edge id="J3_3_J4_3" from="J3_3" to="J4_3" priority="4" type="arterial">
        <lane id="J3_3_J4_3_0" index="0" allow="pedestrian" speed="13.89" length="123.70" width="2.50" shape="466.60,382.35 590.30,382.35"/>
        <lane id="J3_3_J4_3_1" index="1" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="466.60,385.20 590.30,385.20"/>
        <lane id="J3_3_J4_3_2" index="2" disallow="pedestrian" speed="13.89" length="123.70" width="3.20" shape="466.60,388.40 590.30,388.40"/>
    </edge>
    <edge id="J4_0_J3_0" from="J4_0" to="J3_0" priority="4" type="arterial">
        <lane id="J4_0_J3_0_0" index="0" allow="pedestrian" speed="13.89" length="134.60" width="2.50" shape="598.00,7.65 463.40,7.65"/>
        <lane id="J4_0_J3_0_1" index="1" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="598.00,4.80 463.40,4.80"/>
        <lane id="J4_0_J3_0_2" index="2" disallow="pedestrian" speed="13.89" length="134.60" width="3.20" shape="598.00,1.60 463.40,1.60"/>
    </edge>
    <edge id="J4_0_J5_0" from="J4_0" to="J5_0" priority="4" type="arterial">
        <lane id="J4_0_J5_0_0" index="0" allow="pedestrian" speed="13.89" length="139.10" width="2.50" shape="602.00,-7.65 741.10,-7.65"/>
        <lane id="J4_0_J5_0_1" index="1" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="602.00,-4.80 741.10,-4.80"/>
        <lane id="J4_0_J5_0_2" index="2" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="602.00,-1.60 741.10,-1.60"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J4_1_J3_1_bay" priority="5" type="boulevard">
        <lane id="J4_1_J3_1_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="590.80,141.10 507.00,141.10"/>
        <lane id="J4_1_J3_1_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="590.80,138.00 507.00,138.00"/>
        <lane id="J4_1_J3_1_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="590.80,134.80 507.00,134.80"/>
        <lane id="J4_1_J3_1_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="590.80,131.60 507.00,131.60"/>
    </edge>
    <edge id="J4_1_J3_1.L" from="J4_1_J3_1_bay" to="J3_1" priority="5" type="boulevard">
        <lane id="J4_1_J3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="493.00,144.30 466.10,144.30"/>
        <lane id="J4_1_J3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,141.20 466.10,141.20"/>
        <lane id="J4_1_J3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,138.00 466.10,138.00"/>
        <lane id="J4_1_J3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,134.80 466.10,134.80"/>
        <lane id="J4_1_J3_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,131.60 466.10,131.60"/>
    </edge>
    <edge id="J4_1_J4_2" from="J4_1" to="J4_2" priority="2" type="side">
        <lane id="J4_1_J4_2_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="604.20,146.60 604.20,240.20"/>
        <lane id="J4_1_J4_2_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="601.60,146.60 601.60,240.20"/>
    </edge>
    <edge id="J4_1_J5_1" from="J4_1" to="J4_1_J5_1_bay" priority="5" type="boulevard">
        <lane id="J4_1_J5_1_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="609.20,118.90 693.00,118.90"/>
        <lane id="J4_1_J5_1_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="609.20,122.00 693.00,122.00"/>
        <lane id="J4_1_J5_1_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="609.20,125.20 693.00,125.20"/>
        <lane id="J4_1_J5_1_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="609.20,128.40 693.00,128.40"/>
    </edge>
    <edge id="J4_1_J5_1.L" from="J4_1_J5_1_bay" to="J5_1" priority="5" type="boulevard">
        <lane id="J4_1_J5_1.L_0" index="0" allow="pedestrian" speed="13.89" length="30.10" width="3.00" shape="707.00,115.70 737.10,115.70"/>
        <lane id="J4_1_J5_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,118.80 737.10,118.80"/>
        <lane id="J4_1_J5_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,122.00 737.10,122.00"/>
        <lane id="J4_1_J5_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,125.20 737.10,125.20"/>
        <lane id="J4_1_J5_1.L_4" index="4" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,128.40 737.10,128.40"/>
    </edge>
    <edge id="J4_2_J3_2" from="J4_2" to="J4_2_J3_2_bay" priority="5" type="boulevard">
        <lane id="J4_2_J3_2_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="590.80,271.10 507.00,271.10"/>
        <lane id="J4_2_J3_2_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="590.80,268.00 507.00,268.00"/>
        <lane id="J4_2_J3_2_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="590.80,264.80 507.00,264.80"/>
        <lane id="J4_2_J3_2_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="590.80,261.60 507.00,261.60"/>
    </edge>
    <edge id="J4_2_J3_2.L" from="J4_2_J3_2_bay" to="J3_2" priority="5" type="boulevard">
        <lane id="J4_2_J3_2.L_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="3.00" shape="493.00,274.30 466.10,274.30"/>
        <lane id="J4_2_J3_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,271.20 466.10,271.20"/>
        <lane id="J4_2_J3_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,268.00 466.10,268.00"/>
        <lane id="J4_2_J3_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,264.80 466.10,264.80"/>
        <lane id="J4_2_J3_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="26.90" width="3.20" shape="493.00,261.60 466.10,261.60"/>
    </edge>
    <edge id="J4_2_J4_1" from="J4_2" to="J4_1" priority="2" type="side">
        <lane id="J4_2_J4_1_0" index="0" allow="pedestrian" speed="8.33" length="93.60" width="2.00" shape="595.80,240.20 595.80,146.60"/>
        <lane id="J4_2_J4_1_1" index="1" disallow="pedestrian" speed="8.33" length="93.60" width="3.20" shape="598.40,240.20 598.40,146.60"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_3" priority="2" type="side">
        <lane id="J4_2_J4_3_0" index="0" allow="pedestrian" speed="8.33" length="96.80" width="2.00" shape="604.20,279.80 604.20,376.60"/>
        <lane id="J4_2_J4_3_1" index="1" disallow="pedestrian" speed="8.33" length="96.80" width="3.20" shape="601.60,279.80 601.60,376.60"/>
    </edge>
    <edge id="J4_2_J5_2" from="J4_2" to="J4_2_J5_2_bay" priority="5" type="boulevard">
        <lane id="J4_2_J5_2_0" index="0" allow="pedestrian" speed="13.89" length="83.80" width="3.00" shape="609.20,248.90 693.00,248.90"/>
        <lane id="J4_2_J5_2_1" index="1" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="609.20,252.00 693.00,252.00"/>
        <lane id="J4_2_J5_2_2" index="2" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="609.20,255.20 693.00,255.20"/>
        <lane id="J4_2_J5_2_3" index="3" disallow="pedestrian" speed="13.89" length="83.80" width="3.20" shape="609.20,258.40 693.00,258.40"/>
    </edge>
    <edge id="J4_2_J5_2.L" from="J4_2_J5_2_bay" to="J5_2" priority="5" type="boulevard">
        <lane id="J4_2_J5_2.L_0" index="0" allow="pedestrian" speed="13.89" length="30.10" width="3.00" shape="707.00,245.70 737.10,245.70"/>
        <lane id="J4_2_J5_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,248.80 737.10,248.80"/>
        <lane id="J4_2_J5_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,252.00 737.10,252.00"/>
        <lane id="J4_2_J5_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,255.20 737.10,255.20"/>
        <lane id="J4_2_J5_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="30.10" width="3.20" shape="707.00,258.40 737.10,258.40"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J4_3_J3_3_bay" priority="4" type="arterial">
        <lane id="J4_3_J3_3_0" index="0" allow="pedestrian" speed="13.89" length="83.30" width="2.50" shape="590.30,397.65 507.00,397.65"/>
        <lane id="J4_3_J3_3_1" index="1" disallow="pedestrian" speed="13.89" length="83.30" width="3.20" shape="590.30,394.80 507.00,394.80"/>
        <lane id="J4_3_J3_3_2" index="2" disallow="pedestrian" speed="13.89" length="83.30" width="3.20" shape="590.30,391.60 507.00,391.60"/>
    </edge>
    <edge id="J4_3_J3_3.L" from="J4_3_J3_3_bay" to="J3_3" priority="4" type="arterial">
        <lane id="J4_3_J3_3.L_0" index="0" allow="pedestrian" speed="13.89" length="26.40" width="2.50" shape="493.00,400.85 466.60,400.85"/>
        <lane id="J4_3_J3_3.L_1" index="1" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="493.00,398.00 466.60,398.00"/>
        <lane id="J4_3_J3_3.L_2" index="2" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="493.00,394.80 466.60,394.80"/>
        <lane id="J4_3_J3_3.L_3" index="3" disallow="pedestrian" speed="13.89" length="26.40" width="3.20" shape="493.00,391.60 466.60,391.60"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_2" priority="2" type="side">
        <lane id="J4_3_J4_2_0" index="0" allow="pedestrian" speed="8.33" length="96.80" width="2.00" shape="595.80,376.60 595.80,279.80"/>
        <lane id="J4_3_J4_2_1" index="1" disallow="pedestrian" speed="8.33" length="96.80" width="3.20" shape="598.40,376.60 598.40,279.80"/>
    </edge>
    <edge id="J4_3_J5_3" from="J4_3" to="J5_3" priority="4" type="arterial">
        <lane id="J4_3_J5_3_0" index="0" allow="pedestrian" speed="13.89" length="131.40" width="2.50" shape="609.70,382.35 741.10,382.35"/>
        <lane id="J4_3_J5_3_1" index="1" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="609.70,385.20 741.10,385.20"/>
        <lane id="J4_3_J5_3_2" index="2" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="609.70,388.40 741.10,388.40"/>
    </edge>
    <edge id="J5_0_J4_0" from="J5_0" to="J4_0" priority="4" type="arterial">
        <lane id="J5_0_J4_0_0" index="0" allow="pedestrian" speed="13.89" length="139.10" width="2.50" shape="741.10,7.65 602.00,7.65"/>
        <lane id="J5_0_J4_0_1" index="1" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="741.10,4.80 602.00,4.80"/>
        <lane id="J5_0_J4_0_2" index="2" disallow="pedestrian" speed="13.89" length="139.10" width="3.20" shape="741.10,1.60 602.00,1.60"/>
    </edge>
    <edge id="J5_0_J5_1" from="J5_0" to="J5_0_J5_1_bay" priority="4" type="arterial">
        <lane id="J5_0_J5_1_0" index="0" allow="pedestrian" speed="13.89" length="64.10" width="2.50" shape="757.65,8.90 757.65,73.00"/>
        <lane id="J5_0_J5_1_1" index="1" disallow="pedestrian" speed="13.89" length="64.10" width="3.20" shape="754.80,8.90 754.80,73.00"/>
        <lane id="J5_0_J5_1_2" index="2" disallow="pedestrian" speed="13.89" length="64.10" width="3.20" shape="751.60,8.90 751.60,73.00"/>
    </edge>
    <edge id="J5_0_J5_1.L" from="J5_0_J5_1_bay" to="J5_1" priority="4" type="arterial">
        <lane id="J5_0_J5_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="760.85,87.00 760.85,110.20"/>
        <lane id="J5_0_J5_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="758.00,87.00 758.00,110.20"/>
        <lane id="J5_0_J5_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="754.80,87.00 754.80,110.20"/>
        <lane id="J5_0_J5_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="751.60,87.00 751.60,110.20"/>
    </edge>
    <edge id="J5_1_J4_1" from="J5_1" to="J4_1" priority="5" type="boulevard">
        <lane id="J5_1_J4_1_0" index="0" allow="pedestrian" speed="13.89" length="127.90" width="3.00" shape="737.10,141.10 609.20,141.10"/>
        <lane id="J5_1_J4_1_1" index="1" disallow="pedestrian" speed="13.89" length="127.90" width="3.20" shape="737.10,138.00 609.20,138.00"/>
        <lane id="J5_1_J4_1_2" index="2" disallow="pedestrian" speed="13.89" length="127.90" width="3.20" shape="737.10,134.80 609.20,134.80"/>
        <lane id="J5_1_J4_1_3" index="3" disallow="pedestrian" speed="13.89" length="127.90" width="3.20" shape="737.10,131.60 609.20,131.60"/>
    </edge>
    <edge id="J5_1_J5_0" from="J5_1" to="J5_0" priority="4" type="arterial">
        <lane id="J5_1_J5_0_0" index="0" allow="pedestrian" speed="13.89" length="101.30" width="2.50" shape="742.35,110.20 742.35,8.90"/>
        <lane id="J5_1_J5_0_1" index="1" disallow="pedestrian" speed="13.89" length="101.30" width="3.20" shape="745.20,110.20 745.20,8.90"/>
        <lane id="J5_1_J5_0_2" index="2" disallow="pedestrian" speed="13.89" length="101.30" width="3.20" shape="748.40,110.20 748.40,8.90"/>
    </edge>
    <edge id="J5_1_J5_2" from="J5_1" to="J5_1_J5_2_bay" priority="4" type="arterial">
        <lane id="J5_1_J5_2_0" index="0" allow="pedestrian" speed="13.89" length="56.40" width="2.50" shape="757.65,146.60 757.65,203.00"/>
        <lane id="J5_1_J5_2_1" index="1" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="754.80,146.60 754.80,203.00"/>
        <lane id="J5_1_J5_2_2" index="2" disallow="pedestrian" speed="13.89" length="56.40" width="3.20" shape="751.60,146.60 751.60,203.00"/>
    </edge>
    <edge id="J5_1_J5_2.L" from="J5_1_J5_2_bay" to="J5_2" priority="4" type="arterial">
        <lane id="J5_1_J5_2.L_0" index="0" allow="pedestrian" speed="13.89" length="23.20" width="2.50" shape="760.85,217.00 760.85,240.20"/>
        <lane id="J5_1_J5_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="758.00,217.00 758.00,240.20"/>
        <lane id="J5_1_J5_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="754.80,217.00 754.80,240.20"/>
        <lane id="J5_1_J5_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.20" width="3.20" shape="751.60,217.00 751.60,240.20"/>
    </edge>
    <edge id="J5_2_J4_2" from="J5_2" to="J5_2_J4_2_bay" priority="5" type="boulevard">
        <lane id="J5_2_J4_2_0" index="0" allow="pedestrian" speed="13.89" length="80.10" width="3.00" shape="737.10,271.10 657.00,271.10"/>
        <lane id="J5_2_J4_2_1" index="1" disallow="pedestrian" speed="13.89" length="80.10" width="3.20" shape="737.10,268.00 657.00,268.00"/>
        <lane id="J5_2_J4_2_2" index="2" disallow="pedestrian" speed="13.89" length="80.10" width="3.20" shape="737.10,264.80 657.00,264.80"/>
        <lane id="J5_2_J4_2_3" index="3" disallow="pedestrian" speed="13.89" length="80.10" width="3.20" shape="737.10,261.60 657.00,261.60"/>
    </edge>
    <edge id="J5_2_J4_2.L" from="J5_2_J4_2_bay" to="J4_2" priority="5" type="boulevard">
        <lane id="J5_2_J4_2.L_0" index="0" allow="pedestrian" speed="13.89" length="33.80" width="3.00" shape="643.00,274.30 609.20,274.30"/>
        <lane id="J5_2_J4_2.L_1" index="1" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="643.00,271.20 609.20,271.20"/>
        <lane id="J5_2_J4_2.L_2" index="2" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="643.00,268.00 609.20,268.00"/>
        <lane id="J5_2_J4_2.L_3" index="3" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="643.00,264.80 609.20,264.80"/>
        <lane id="J5_2_J4_2.L_4" index="4" disallow="pedestrian" speed="13.89" length="33.80" width="3.20" shape="643.00,261.60 609.20,261.60"/>
    </edge>
    <edge id="J5_2_J5_1" from="J5_2" to="J5_1" priority="4" type="arterial">
        <lane id="J5_2_J5_1_0" index="0" allow="pedestrian" speed="13.89" length="93.60" width="2.50" shape="742.35,240.20 742.35,146.60"/>
        <lane id="J5_2_J5_1_1" index="1" disallow="pedestrian" speed="13.89" length="93.60" width="3.20" shape="745.20,240.20 745.20,146.60"/>
        <lane id="J5_2_J5_1_2" index="2" disallow="pedestrian" speed="13.89" length="93.60" width="3.20" shape="748.40,240.20 748.40,146.60"/>
    </edge>
    <edge id="J5_2_J5_3" from="J5_2" to="J5_3" priority="4" type="arterial">
        <lane id="J5_2_J5_3_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.50" shape="757.65,276.60 757.65,381.10"/>
        <lane id="J5_2_J5_3_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="754.80,276.60 754.80,381.10"/>
        <lane id="J5_2_J5_3_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="751.60,276.60 751.60,381.10"/>
    </edge>
    <edge id="J5_3_J4_3" from="J5_3" to="J4_3" priority="4" type="arterial">
        <lane id="J5_3_J4_3_0" index="0" allow="pedestrian" speed="13.89" length="131.40" width="2.50" shape="741.10,397.65 609.70,397.65"/>
        <lane id="J5_3_J4_3_1" index="1" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="741.10,394.80 609.70,394.80"/>
        <lane id="J5_3_J4_3_2" index="2" disallow="pedestrian" speed="13.89" length="131.40" width="3.20" shape="741.10,391.60 609.70,391.60"/>
    </edge>
    <edge id="J5_3_J5_2" from="J5_3" to="J5_2" priority="4" type="arterial">
        <lane id="J5_3_J5_2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.50" shape="742.35,381.10 742.35,276.60"/>
        <lane id="J5_3_J5_2_1" index="1" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="745.20,381.10 745.20,276.60"/>
        <lane id="J5_3_J5_2_2" index="2" disallow="pedestrian" speed="13.89" length="104.50" width="3.20" shape="748.40,381.10 748.40,276.60"/>
    </edge>

    <tlLogic id="J0_1" type="static" programID="0" offset="0">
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
    <tlLogic id="J0_2" type="static" programID="0" offset="0">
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
    <tlLogic id="J1_1" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGGgrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrgGGGgrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrryyyygrrryyyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="gGgrrrrrgGgrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrgGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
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
        <phase duration="20" state="rrrrrgGGGgrrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGGGgrrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyygrrrrryyyygrrrr"/>
        <phase duration="8"  state="rrrrrrrrrGrrrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryrrrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGggrrrrrgGGggrrrrrrGrG"/>
        <phase duration="5"  state="gGGggrrrrrgGGggrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrrrrrr"/>
        <phase duration="8"  state="rrrGGrrrrrrrrGGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_2" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrrgGGGgrrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGGGgrrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyygrrrrryyyygrrrr"/>
        <phase duration="8"  state="rrrrrrrrrGrrrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryrrrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGggrrrrrgGGggrrrrrrGrG"/>
        <phase duration="5"  state="gGGggrrrrrgGGggrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrrrrrr"/>
        <phase duration="8"  state="rrrGGrrrrrrrrGGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2_3" type="static" programID="0" offset="0">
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
    <tlLogic id="J3_1" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrrgGGGgrrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGGGgrrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyygrrrrryyyygrrrr"/>
        <phase duration="8"  state="rrrrrrrrrGrrrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryrrrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGggrrrrrgGGggrrrrrrGrG"/>
        <phase duration="5"  state="gGGggrrrrrgGGggrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrrrrrr"/>
        <phase duration="8"  state="rrrGGrrrrrrrrGGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_2" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrrgGGGgrrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGGGgrrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyygrrrrryyyygrrrr"/>
        <phase duration="8"  state="rrrrrrrrrGrrrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryrrrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGggrrrrrgGGggrrrrrrGrG"/>
        <phase duration="5"  state="gGGggrrrrrgGGggrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrrrrrr"/>
        <phase duration="8"  state="rrrGGrrrrrrrrGGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J3_3" type="static" programID="0" offset="0">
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
    <tlLogic id="J4_2" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrgGGGgrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrgGGGgrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrryyyygrrryyyygrrrr"/>
        <phase duration="8"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="gGgrrrrrgGgrrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrrgGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J5_1" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGGGggrrrrG"/>
        <phase duration="5"  state="gGGGGggrrrrr"/>
        <phase duration="3"  state="yyyGGggrrrrr"/>
        <phase duration="8"  state="rrrGGGGrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrrrrggGGr"/>
        <phase duration="5"  state="rrrrrrrggrrr"/>
        <phase duration="3"  state="rrrrrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J5_2" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGGGggrrrrG"/>
        <phase duration="5"  state="gGGGGggrrrrr"/>
        <phase duration="3"  state="yyyGGggrrrrr"/>
        <phase duration="8"  state="rrrGGGGrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrrrrggGGr"/>
        <phase duration="5"  state="rrrrrrrggrrr"/>
        <phase duration="3"  state="rrrrrrryyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="J0_0" type="priority" x="0.00" y="0.00" incLanes="J0_1_J0_0_0 J0_1_J0_0_1 J0_1_J0_0_2 J1_0_J0_0_0 J1_0_J0_0_1 J1_0_J0_0_2 :J0_0_w1_0" intLanes=":J0_0_0_0 :J0_0_0_1 :J0_0_4_0 :J0_0_4_1 :J0_0_c0_0" shape="-8.90,8.90 8.90,8.90 8.90,-8.90 3.46,-8.41 -0.99,-6.92 -4.45,-4.45 -6.92,-0.99 -8.41,3.46" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="J0_1" type="traffic_light" x="0.00" y="130.00" incLanes="J0_2_J0_1.L_0 J0_2_J0_1.L_1 J0_2_J0_1.L_2 J0_2_J0_1.L_3 J1_1_J0_1.L_0 J1_1_J0_1.L_1 J1_1_J0_1.L_2 J1_1_J0_1.L_3 J1_1_J0_1.L_4 J0_0_J0_1_0 J0_0_J0_1_1 J0_0_J0_1_2 :J0_1_w1_0 :J0_1_w2_0 :J0_1_w0_0" intLanes=":J0_1_0_0 :J0_1_0_1 :J0_1_9_0 :J0_1_9_1 :J0_1_10_0 :J0_1_11_0 :J0_1_12_0 :J0_1_7_0 :J0_1_7_1 :J0_1_c0_0 :J0_1_c1_0 :J0_1_c2_0" shape="-12.10,149.80 8.90,149.80 9.34,147.58 9.90,146.80 10.68,146.24 11.68,145.91 12.90,145.80 12.90,117.40 10.68,116.96 9.90,116.40 9.34,115.62 9.01,114.62 8.90,113.40 -8.90,113.40 -9.14,121.17 -9.73,126.90 -11.27,136.30 -11.86,142.03" radius="4.00">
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
    <junction id="J0_1_J1_1_bay" type="priority" x="100.00" y="130.00" incLanes="J0_1_J1_1_0 J0_1_J1_1_1 J0_1_J1_1_2 J0_1_J1_1_3" intLanes=":J0_1_J1_1_bay_0_0 :J0_1_J1_1_bay_0_1 :J0_1_J1_1_bay_0_2 :J0_1_J1_1_bay_0_3" shape="107.00,130.00 107.00,114.20 103.97,114.44 101.77,115.03 98.23,116.57 96.03,117.16 93.00,117.40 93.00,130.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J0_2" type="traffic_light" x="0.00" y="260.00" incLanes="J0_3_J0_2.L_0 J0_3_J0_2.L_1 J0_3_J0_2.L_2 J0_3_J0_2.L_3 J1_2_J0_2.L_0 J1_2_J0_2.L_1 J1_2_J0_2.L_2 J1_2_J0_2.L_3 J1_2_J0_2.L_4 J0_1_J0_2_0 J0_1_J0_2_1 J0_1_J0_2_2 :J0_2_w1_0 :J0_2_w2_0 :J0_2_w0_0" intLanes=":J0_2_0_0 :J0_2_0_1 :J0_2_9_0 :J0_2_9_1 :J0_2_10_0 :J0_2_11_0 :J0_2_12_0 :J0_2_7_0 :J0_2_7_1 :J0_2_c0_0 :J0_2_c1_0 :J0_2_c2_0" shape="-12.10,279.80 8.90,279.80 9.34,277.58 9.90,276.80 10.68,276.24 11.68,275.91 12.90,275.80 12.90,247.40 10.68,246.96 9.90,246.40 9.34,245.62 9.01,244.62 8.90,243.40 -8.90,243.40 -9.14,251.17 -9.73,256.90 -11.27,266.30 -11.86,272.03" radius="4.00">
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
    <junction id="J0_2_J0_1_bay" type="priority" x="0.00" y="180.00" incLanes="J0_2_J0_1_0 J0_2_J0_1_1 J0_2_J0_1_2" intLanes=":J0_2_J0_1_bay_0_0 :J0_2_J0_1_bay_0_1 :J0_2_J0_1_bay_0_2" shape="-8.90,187.00 0.00,187.00 0.00,173.00 -12.10,173.00 -11.86,176.03 -11.27,178.23 -9.73,181.77 -9.14,183.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J0_3" type="priority" x="0.00" y="390.00" incLanes="J1_3_J0_3_0 J1_3_J0_3_1 J1_3_J0_3_2 J0_2_J0_3_0 J0_2_J0_3_1 J0_2_J0_3_2 :J0_3_w1_0" intLanes=":J0_3_0_0 :J0_3_0_1 :J0_3_4_0 :J0_3_4_1 :J0_3_c0_0" shape="8.90,398.90 8.90,381.10 -8.90,381.10 -8.41,386.54 -6.92,390.99 -4.45,394.45 -0.99,396.92 3.46,398.41" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="J0_3_J0_2_bay" type="priority" x="0.00" y="310.00" incLanes="J0_3_J0_2_0 J0_3_J0_2_1 J0_3_J0_2_2" intLanes=":J0_3_J0_2_bay_0_0 :J0_3_J0_2_bay_0_1 :J0_3_J0_2_bay_0_2" shape="-8.90,317.00 0.00,317.00 0.00,303.00 -12.10,303.00 -11.86,306.03 -11.27,308.23 -9.73,311.77 -9.14,313.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_0" type="priority_stop" x="150.00" y="0.00" incLanes="J1_1_J1_0_0 J1_1_J1_0_1 J2_0_J1_0_0 J2_0_J1_0_1 J2_0_J1_0_2 J0_0_J1_0_0 J0_0_J1_0_1 J0_0_J1_0_2 :J1_0_w1_0 :J1_0_w2_0 :J1_0_w0_0" intLanes=":J1_0_0_0 :J1_0_1_0 :J1_0_8_0 :J1_0_3_0 :J1_0_3_1 :J1_0_5_0 :J1_0_5_1 :J1_0_9_0 :J1_0_c0_0 :J1_0_c1_0 :J1_0_c2_0" shape="144.80,13.40 155.20,13.40 155.70,10.90 156.32,10.03 157.20,9.40 158.32,9.03 159.70,8.90 159.70,-8.90 140.30,-8.90 140.30,8.90 142.80,9.40 143.68,10.02 144.30,10.90 144.68,12.02" radius="4.50">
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
    <junction id="J1_0_J2_0_bay" type="priority" x="250.00" y="0.00" incLanes="J1_0_J2_0_0 J1_0_J2_0_1 J1_0_J2_0_2" intLanes=":J1_0_J2_0_bay_0_0 :J1_0_J2_0_bay_0_1 :J1_0_J2_0_bay_0_2" shape="257.00,0.00 257.00,-12.10 253.97,-11.86 251.77,-11.27 248.23,-9.73 246.03,-9.14 243.00,-8.90 243.00,0.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1_1" type="traffic_light" x="150.00" y="130.00" incLanes="J1_2_J1_1_0 J1_2_J1_1_1 J2_1_J1_1.L_0 J2_1_J1_1.L_1 J2_1_J1_1.L_2 J2_1_J1_1.L_3 J2_1_J1_1.L_4 J1_0_J1_1_0 J1_0_J1_1_1 J0_1_J1_1.L_0 J0_1_J1_1.L_1 J0_1_J1_1.L_2 J0_1_J1_1.L_3 J0_1_J1_1.L_4 :J1_1_w1_0 :J1_1_w2_0 :J1_1_w3_0 :J1_1_w0_0" intLanes=":J1_1_16_0 :J1_1_1_0 :J1_1_17_0 :J1_1_18_0 :J1_1_4_0 :J1_1_4_1 :J1_1_4_2 :J1_1_19_0 :J1_1_20_0 :J1_1_9_0 :J1_1_21_0 :J1_1_22_0 :J1_1_12_0 :J1_1_12_1 :J1_1_12_2 :J1_1_23_0 :J1_1_c0_0 :J1_1_c1_0 :J1_1_c2_0 :J1_1_c3_0" shape="144.80,149.80 155.20,149.80 155.64,147.58 156.20,146.80 156.98,146.24 157.98,145.91 159.20,145.80 159.20,117.40 156.98,116.60 156.20,115.60 155.64,114.20 155.31,112.40 155.20,110.20 144.80,110.20 144.36,112.42 143.80,113.20 143.02,113.76 142.02,114.09 140.80,114.20 140.80,142.60 143.02,143.40 143.80,144.40 144.36,145.80 144.69,147.60" radius="4.00">
        <request index="0"  response="10010000000001110000" foes="10010000000001110000" cont="1"/>
        <request index="1"  response="01011111100011110000" foes="01011111110011110000" cont="0"/>
        <request index="2"  response="00111111001011110000" foes="00111111001011110000" cont="1"/>
        <request index="3"  response="00110000000000000000" foes="00111000001000000000" cont="1"/>
        <request index="4"  response="10100000000000000101" foes="10101000011000000111" cont="0"/>
        <request index="5"  response="10100000000000000100" foes="10101000011000000111" cont="0"/>
        <request index="6"  response="10100000010000000100" foes="10101000011000000111" cont="0"/>
        <request index="7"  response="01100111110000000100" foes="01100111111000000110" cont="1"/>
        <request index="8"  response="01100111000000000000" foes="01100111000000000000" cont="1"/>
        <request index="9"  response="01011111000011111000" foes="01011111000011111100" cont="0"/>
        <request index="10" response="11001111000011110010" foes="11001111000011110010" cont="1"/>
        <request index="11" response="11000000000000000000" foes="11000000000010000010" cont="1"/>
        <request index="12" response="10100000010100000000" foes="10100000011110000110" cont="0"/>
        <request index="13" response="10100000010000000000" foes="10100000011110000110" cont="0"/>
        <request index="14" response="10100000010000000100" foes="10100000011110000110" cont="0"/>
        <request index="15" response="10010000010001111100" foes="10010000011001111110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000001000001111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000111000111111100" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000000111110000010" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111110001110001" cont="0"/>
    </junction>
    <junction id="J1_1_J0_1_bay" type="priority" x="50.00" y="130.00" incLanes="J1_1_J0_1_0 J1_1_J0_1_1 J1_1_J0_1_2 J1_1_J0_1_3" intLanes=":J1_1_J0_1_bay_0_0 :J1_1_J0_1_bay_0_1 :J1_1_J0_1_bay_0_2 :J1_1_J0_1_bay_0_3" shape="57.00,142.60 57.00,130.00 43.00,130.00 43.00,145.80 46.03,145.56 48.23,144.97 51.77,143.43 53.97,142.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J1_1_J2_1_bay" type="priority" x="250.00" y="130.00" incLanes="J1_1_J2_1_0 J1_1_J2_1_1 J1_1_J2_1_2 J1_1_J2_1_3" intLanes=":J1_1_J2_1_bay_0_0 :J1_1_J2_1_bay_0_1 :J1_1_J2_1_bay_0_2 :J1_1_J2_1_bay_0_3" shape="257.00,130.00 257.00,114.20 253.97,114.44 251.77,115.03 248.23,116.57 246.03,117.16 243.00,117.40 243.00,130.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J1_2" type="priority_stop" x="150.00" y="260.00" incLanes="J2_2_J1_2_0 J2_2_J1_2_1 J2_2_J1_2_2 J2_2_J1_2_3 J1_1_J1_2_0 J1_1_J1_2_1 J0_2_J1_2_0 J0_2_J1_2_1 J0_2_J1_2_2 J0_2_J1_2_3 :J1_2_w1_0 :J1_2_w2_0 :J1_2_w0_0" intLanes=":J1_2_0_0 :J1_2_0_1 :J1_2_0_2 :J1_2_11_0 :J1_2_4_0 :J1_2_5_0 :J1_2_5_1 :J1_2_12_0 :J1_2_8_0 :J1_2_8_1 :J1_2_8_2 :J1_2_c0_0 :J1_2_c1_0 :J1_2_c2_0" shape="159.20,272.60 159.20,247.40 156.98,246.96 156.20,246.40 155.64,245.62 155.31,244.62 155.20,243.40 144.80,243.40 144.36,245.62 143.80,246.40 143.02,246.96 142.02,247.29 140.80,247.40 140.80,272.60" radius="4.00">
        <request index="0"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="3"  response="01011110000000" foes="01111111100000" cont="1"/>
        <request index="4"  response="00111100000000" foes="01111100000000" cont="0"/>
        <request index="5"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="6"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001000" cont="1"/>
        <request index="8"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="10" response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="11" response="00011100001111" foes="00011100011111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000011111000" cont="0"/>
        <request index="13" response="00011110000111" foes="00011111100111" cont="0"/>
    </junction>
    <junction id="J1_2_J0_2_bay" type="priority" x="50.00" y="260.00" incLanes="J1_2_J0_2_0 J1_2_J0_2_1 J1_2_J0_2_2 J1_2_J0_2_3" intLanes=":J1_2_J0_2_bay_0_0 :J1_2_J0_2_bay_0_1 :J1_2_J0_2_bay_0_2 :J1_2_J0_2_bay_0_3" shape="57.00,272.60 57.00,260.00 43.00,260.00 43.00,275.80 46.03,275.56 48.23,274.97 51.77,273.43 53.97,272.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J1_2_J2_2_bay" type="priority" x="250.00" y="260.00" incLanes="J1_2_J2_2_0 J1_2_J2_2_1 J1_2_J2_2_2 J1_2_J2_2_3" intLanes=":J1_2_J2_2_bay_0_0 :J1_2_J2_2_bay_0_1 :J1_2_J2_2_bay_0_2 :J1_2_J2_2_bay_0_3" shape="257.00,260.00 257.00,244.20 253.97,244.44 251.77,245.03 248.23,246.57 246.03,247.16 243.00,247.40 243.00,260.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J1_3" type="priority" x="150.00" y="390.00" incLanes="J2_3_J1_3_0 J2_3_J1_3_1 J2_3_J1_3_2 J0_3_J1_3_0 J0_3_J1_3_1 J0_3_J1_3_2 :J1_3_w1_0" intLanes=":J1_3_0_0 :J1_3_0_1 :J1_3_2_0 :J1_3_2_1 :J1_3_c0_0" shape="152.00,398.90 152.00,381.10 148.00,381.10 148.00,398.90" radius="1.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="J2_0" type="traffic_light" x="300.00" y="0.00" incLanes="J2_1_J2_0.L_0 J2_1_J2_0.L_1 J2_1_J2_0.L_2 J2_1_J2_0.L_3 J3_0_J2_0_0 J3_0_J2_0_1 J3_0_J2_0_2 J1_0_J2_0.L_0 J1_0_J2_0.L_1 J1_0_J2_0.L_2 J1_0_J2_0.L_3 :J2_0_w1_0 :J2_0_w2_0 :J2_0_w0_0" intLanes=":J2_0_8_0 :J2_0_9_0 :J2_0_10_0 :J2_0_3_0 :J2_0_3_1 :J2_0_5_0 :J2_0_5_1 :J2_0_11_0 :J2_0_c0_0 :J2_0_c1_0 :J2_0_c2_0" shape="287.90,13.40 308.90,13.40 309.40,10.90 310.02,10.03 310.90,9.40 312.02,9.03 313.40,8.90 313.40,-8.90 306.99,-9.14 302.27,-9.73 294.53,-11.27 289.81,-11.86 283.40,-12.10 283.40,8.90 285.90,9.40 286.77,10.02 287.40,10.90 287.77,12.02" radius="4.50">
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
    <junction id="J2_0_J2_1_bay" type="priority" x="300.00" y="80.00" incLanes="J2_0_J2_1_0 J2_0_J2_1_1 J2_0_J2_1_2" intLanes=":J2_0_J2_1_bay_0_0 :J2_0_J2_1_bay_0_1 :J2_0_J2_1_bay_0_2" shape="300.00,87.00 312.10,87.00 311.86,83.97 311.27,81.77 309.73,78.23 309.14,76.03 308.90,73.00 300.00,73.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_0_J3_0_bay" type="priority" x="400.00" y="0.00" incLanes="J2_0_J3_0_0 J2_0_J3_0_1 J2_0_J3_0_2" intLanes=":J2_0_J3_0_bay_0_0 :J2_0_J3_0_bay_0_1 :J2_0_J3_0_bay_0_2" shape="407.00,0.00 407.00,-12.10 403.97,-11.86 401.77,-11.27 398.23,-9.73 396.03,-9.14 393.00,-8.90 393.00,0.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_1" type="traffic_light" x="300.00" y="130.00" incLanes="J2_2_J2_1.L_0 J2_2_J2_1.L_1 J2_2_J2_1.L_2 J2_2_J2_1.L_3 J3_1_J2_1.L_0 J3_1_J2_1.L_1 J3_1_J2_1.L_2 J3_1_J2_1.L_3 J3_1_J2_1.L_4 J2_0_J2_1.L_0 J2_0_J2_1.L_1 J2_0_J2_1.L_2 J2_0_J2_1.L_3 J1_1_J2_1.L_0 J1_1_J2_1.L_1 J1_1_J2_1.L_2 J1_1_J2_1.L_3 J1_1_J2_1.L_4 :J2_1_w1_0 :J2_1_w2_0 :J2_1_w3_0 :J2_1_w0_0" intLanes=":J2_1_20_0 :J2_1_1_0 :J2_1_1_1 :J2_1_21_0 :J2_1_21_1 :J2_1_22_0 :J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_23_0 :J2_1_24_0 :J2_1_11_0 :J2_1_11_1 :J2_1_25_0 :J2_1_25_1 :J2_1_26_0 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_27_0 :J2_1_c0_0 :J2_1_c1_0 :J2_1_c2_0 :J2_1_c3_0" shape="287.90,149.80 308.90,149.80 309.70,147.58 310.70,146.80 312.10,146.24 313.90,145.91 316.10,145.80 316.10,117.40 313.88,116.60 313.10,115.60 312.54,114.20 312.21,112.40 312.10,110.20 291.10,110.20 290.30,112.42 289.30,113.20 287.90,113.76 286.10,114.09 283.90,114.20 283.90,142.60 286.12,143.40 286.90,144.40 287.46,145.80 287.79,147.60" radius="4.00">
        <request index="0"  response="100100000000000111000000" foes="100100000000000111000000" cont="1"/>
        <request index="1"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="2"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="3"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="4"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="5"  response="001100000000000000000000" foes="001100000001100000000000" cont="1"/>
        <request index="6"  response="101000000000000000011001" foes="101010000111100000011111" cont="0"/>
        <request index="7"  response="101000000010000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="8"  response="101000000110000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="9"  response="011001110110000000011000" foes="011001110111100000011110" cont="1"/>
        <request index="10" response="011001110000000000000000" foes="011001110000000000000000" cont="1"/>
        <request index="11" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="12" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="13" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="14" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="15" response="110000000000000000000000" foes="110000000000000000000110" cont="1"/>
        <request index="16" response="101000000110010000000000" foes="101000000111111000011110" cont="0"/>
        <request index="17" response="101000000110000000001000" foes="101000000111111000011110" cont="0"/>
        <request index="18" response="101000000110000000011000" foes="101000000111111000011110" cont="0"/>
        <request index="19" response="100100000110000111011000" foes="100100000111100111011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000010000001100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000001110000011111111000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111000000110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111110000111000001" cont="0"/>
    </junction>
    <junction id="J2_1_J1_1_bay" type="priority" x="200.00" y="130.00" incLanes="J2_1_J1_1_0 J2_1_J1_1_1 J2_1_J1_1_2 J2_1_J1_1_3" intLanes=":J2_1_J1_1_bay_0_0 :J2_1_J1_1_bay_0_1 :J2_1_J1_1_bay_0_2 :J2_1_J1_1_bay_0_3" shape="207.00,142.60 207.00,130.00 193.00,130.00 193.00,145.80 196.03,145.56 198.23,144.97 201.77,143.43 203.97,142.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J2_1_J2_0_bay" type="priority" x="300.00" y="50.00" incLanes="J2_1_J2_0_0 J2_1_J2_0_1 J2_1_J2_0_2" intLanes=":J2_1_J2_0_bay_0_0 :J2_1_J2_0_bay_0_1 :J2_1_J2_0_bay_0_2" shape="291.10,57.00 300.00,57.00 300.00,43.00 287.90,43.00 288.14,46.03 288.73,48.23 290.27,51.77 290.86,53.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_1_J2_2_bay" type="priority" x="300.00" y="210.00" incLanes="J2_1_J2_2_0 J2_1_J2_2_1 J2_1_J2_2_2" intLanes=":J2_1_J2_2_bay_0_0 :J2_1_J2_2_bay_0_1 :J2_1_J2_2_bay_0_2" shape="300.00,217.00 312.10,217.00 311.86,213.97 311.27,211.77 309.73,208.23 309.14,206.03 308.90,203.00 300.00,203.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_1_J3_1_bay" type="priority" x="400.00" y="130.00" incLanes="J2_1_J3_1_0 J2_1_J3_1_1 J2_1_J3_1_2 J2_1_J3_1_3" intLanes=":J2_1_J3_1_bay_0_0 :J2_1_J3_1_bay_0_1 :J2_1_J3_1_bay_0_2 :J2_1_J3_1_bay_0_3" shape="407.00,130.00 407.00,114.20 403.97,114.44 401.77,115.03 398.23,116.57 396.03,117.16 393.00,117.40 393.00,130.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J2_2" type="traffic_light" x="300.00" y="260.00" incLanes="J2_3_J2_2.L_0 J2_3_J2_2.L_1 J2_3_J2_2.L_2 J2_3_J2_2.L_3 J3_2_J2_2.L_0 J3_2_J2_2.L_1 J3_2_J2_2.L_2 J3_2_J2_2.L_3 J3_2_J2_2.L_4 J2_1_J2_2.L_0 J2_1_J2_2.L_1 J2_1_J2_2.L_2 J2_1_J2_2.L_3 J1_2_J2_2.L_0 J1_2_J2_2.L_1 J1_2_J2_2.L_2 J1_2_J2_2.L_3 J1_2_J2_2.L_4 :J2_2_w1_0 :J2_2_w2_0 :J2_2_w3_0 :J2_2_w0_0" intLanes=":J2_2_20_0 :J2_2_1_0 :J2_2_1_1 :J2_2_21_0 :J2_2_21_1 :J2_2_22_0 :J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_23_0 :J2_2_24_0 :J2_2_11_0 :J2_2_11_1 :J2_2_25_0 :J2_2_25_1 :J2_2_26_0 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_27_0 :J2_2_c0_0 :J2_2_c1_0 :J2_2_c2_0 :J2_2_c3_0" shape="287.90,279.80 308.90,279.80 309.70,277.58 310.70,276.80 312.10,276.24 313.90,275.91 316.10,275.80 316.10,247.40 313.88,246.60 313.10,245.60 312.54,244.20 312.21,242.40 312.10,240.20 291.10,240.20 290.30,242.42 289.30,243.20 287.90,243.76 286.10,244.09 283.90,244.20 283.90,272.60 286.12,273.40 286.90,274.40 287.46,275.80 287.79,277.60" radius="4.00">
        <request index="0"  response="100100000000000111000000" foes="100100000000000111000000" cont="1"/>
        <request index="1"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="2"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="3"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="4"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="5"  response="001100000000000000000000" foes="001100000001100000000000" cont="1"/>
        <request index="6"  response="101000000000000000011001" foes="101010000111100000011111" cont="0"/>
        <request index="7"  response="101000000010000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="8"  response="101000000110000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="9"  response="011001110110000000011000" foes="011001110111100000011110" cont="1"/>
        <request index="10" response="011001110000000000000000" foes="011001110000000000000000" cont="1"/>
        <request index="11" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="12" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="13" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="14" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="15" response="110000000000000000000000" foes="110000000000000000000110" cont="1"/>
        <request index="16" response="101000000110010000000000" foes="101000000111111000011110" cont="0"/>
        <request index="17" response="101000000110000000001000" foes="101000000111111000011110" cont="0"/>
        <request index="18" response="101000000110000000011000" foes="101000000111111000011110" cont="0"/>
        <request index="19" response="100100000110000111011000" foes="100100000111100111011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000010000001100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000001110000011111111000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111000000110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111110000111000001" cont="0"/>
    </junction>
    <junction id="J2_2_J2_1_bay" type="priority" x="300.00" y="180.00" incLanes="J2_2_J2_1_0 J2_2_J2_1_1 J2_2_J2_1_2" intLanes=":J2_2_J2_1_bay_0_0 :J2_2_J2_1_bay_0_1 :J2_2_J2_1_bay_0_2" shape="291.10,187.00 300.00,187.00 300.00,173.00 287.90,173.00 288.14,176.03 288.73,178.23 290.27,181.77 290.86,183.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_2_J2_3_bay" type="priority" x="300.00" y="340.00" incLanes="J2_2_J2_3_0 J2_2_J2_3_1 J2_2_J2_3_2" intLanes=":J2_2_J2_3_bay_0_0 :J2_2_J2_3_bay_0_1 :J2_2_J2_3_bay_0_2" shape="300.00,347.00 312.10,347.00 311.86,343.97 311.27,341.77 309.73,338.23 309.14,336.03 308.90,333.00 300.00,333.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_2_J3_2_bay" type="priority" x="400.00" y="260.00" incLanes="J2_2_J3_2_0 J2_2_J3_2_1 J2_2_J3_2_2 J2_2_J3_2_3" intLanes=":J2_2_J3_2_bay_0_0 :J2_2_J3_2_bay_0_1 :J2_2_J3_2_bay_0_2 :J2_2_J3_2_bay_0_3" shape="407.00,260.00 407.00,244.20 403.97,244.44 401.77,245.03 398.23,246.57 396.03,247.16 393.00,247.40 393.00,260.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J2_3" type="traffic_light" x="300.00" y="390.00" incLanes="J3_3_J2_3.L_0 J3_3_J2_3.L_1 J3_3_J2_3.L_2 J3_3_J2_3.L_3 J2_2_J2_3.L_0 J2_2_J2_3.L_1 J2_2_J2_3.L_2 J2_2_J2_3.L_3 J1_3_J2_3_0 J1_3_J2_3_1 J1_3_J2_3_2 :J2_3_w1_0 :J2_3_w2_0 :J2_3_w0_0" intLanes=":J2_3_0_0 :J2_3_0_1 :J2_3_8_0 :J2_3_9_0 :J2_3_10_0 :J2_3_11_0 :J2_3_6_0 :J2_3_6_1 :J2_3_c0_0 :J2_3_c1_0 :J2_3_c2_0" shape="316.60,402.10 316.60,381.10 314.10,380.60 313.23,379.98 312.60,379.10 312.23,377.98 312.10,376.60 291.10,376.60 290.60,379.10 289.98,379.98 289.10,380.60 287.98,380.98 286.60,381.10 286.60,398.90 293.01,399.14 297.73,399.73 305.47,401.27 310.19,401.86" radius="4.50">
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
    <junction id="J2_3_J2_2_bay" type="priority" x="300.00" y="310.00" incLanes="J2_3_J2_2_0 J2_3_J2_2_1 J2_3_J2_2_2" intLanes=":J2_3_J2_2_bay_0_0 :J2_3_J2_2_bay_0_1 :J2_3_J2_2_bay_0_2" shape="291.10,317.00 300.00,317.00 300.00,303.00 287.90,303.00 288.14,306.03 288.73,308.23 290.27,311.77 290.86,313.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_0" type="traffic_light" x="450.00" y="0.00" incLanes="J3_1_J3_0.L_0 J3_1_J3_0.L_1 J3_1_J3_0.L_2 J3_1_J3_0.L_3 J4_0_J3_0_0 J4_0_J3_0_1 J4_0_J3_0_2 J2_0_J3_0.L_0 J2_0_J3_0.L_1 J2_0_J3_0.L_2 J2_0_J3_0.L_3 :J3_0_w1_0 :J3_0_w2_0 :J3_0_w0_0" intLanes=":J3_0_8_0 :J3_0_9_0 :J3_0_10_0 :J3_0_3_0 :J3_0_3_1 :J3_0_5_0 :J3_0_5_1 :J3_0_11_0 :J3_0_c0_0 :J3_0_c1_0 :J3_0_c2_0" shape="437.90,13.40 458.90,13.40 459.40,10.90 460.02,10.03 460.90,9.40 462.02,9.03 463.40,8.90 463.40,-8.90 456.99,-9.14 452.27,-9.73 444.53,-11.27 439.81,-11.86 433.40,-12.10 433.40,8.90 435.90,9.40 436.77,10.02 437.40,10.90 437.77,12.02" radius="4.50">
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
    <junction id="J3_0_J3_1_bay" type="priority" x="450.00" y="80.00" incLanes="J3_0_J3_1_0 J3_0_J3_1_1 J3_0_J3_1_2" intLanes=":J3_0_J3_1_bay_0_0 :J3_0_J3_1_bay_0_1 :J3_0_J3_1_bay_0_2" shape="450.00,87.00 462.10,87.00 461.86,83.97 461.27,81.77 459.73,78.23 459.14,76.03 458.90,73.00 450.00,73.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_1" type="traffic_light" x="450.00" y="130.00" incLanes="J3_2_J3_1.L_0 J3_2_J3_1.L_1 J3_2_J3_1.L_2 J3_2_J3_1.L_3 J4_1_J3_1.L_0 J4_1_J3_1.L_1 J4_1_J3_1.L_2 J4_1_J3_1.L_3 J4_1_J3_1.L_4 J3_0_J3_1.L_0 J3_0_J3_1.L_1 J3_0_J3_1.L_2 J3_0_J3_1.L_3 J2_1_J3_1.L_0 J2_1_J3_1.L_1 J2_1_J3_1.L_2 J2_1_J3_1.L_3 J2_1_J3_1.L_4 :J3_1_w1_0 :J3_1_w2_0 :J3_1_w3_0 :J3_1_w0_0" intLanes=":J3_1_20_0 :J3_1_1_0 :J3_1_1_1 :J3_1_21_0 :J3_1_21_1 :J3_1_22_0 :J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_23_0 :J3_1_24_0 :J3_1_11_0 :J3_1_11_1 :J3_1_25_0 :J3_1_25_1 :J3_1_26_0 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_27_0 :J3_1_c0_0 :J3_1_c1_0 :J3_1_c2_0 :J3_1_c3_0" shape="437.90,149.80 458.90,149.80 459.70,147.58 460.70,146.80 462.10,146.24 463.90,145.91 466.10,145.80 466.10,117.40 463.88,116.60 463.10,115.60 462.54,114.20 462.21,112.40 462.10,110.20 441.10,110.20 440.30,112.42 439.30,113.20 437.90,113.76 436.10,114.09 433.90,114.20 433.90,142.60 436.12,143.40 436.90,144.40 437.46,145.80 437.79,147.60" radius="4.00">
        <request index="0"  response="100100000000000111000000" foes="100100000000000111000000" cont="1"/>
        <request index="1"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="2"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="3"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="4"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="5"  response="001100000000000000000000" foes="001100000001100000000000" cont="1"/>
        <request index="6"  response="101000000000000000011001" foes="101010000111100000011111" cont="0"/>
        <request index="7"  response="101000000010000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="8"  response="101000000110000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="9"  response="011001110110000000011000" foes="011001110111100000011110" cont="1"/>
        <request index="10" response="011001110000000000000000" foes="011001110000000000000000" cont="1"/>
        <request index="11" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="12" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="13" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="14" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="15" response="110000000000000000000000" foes="110000000000000000000110" cont="1"/>
        <request index="16" response="101000000110010000000000" foes="101000000111111000011110" cont="0"/>
        <request index="17" response="101000000110000000001000" foes="101000000111111000011110" cont="0"/>
        <request index="18" response="101000000110000000011000" foes="101000000111111000011110" cont="0"/>
        <request index="19" response="100100000110000111011000" foes="100100000111100111011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000010000001100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000001110000011111111000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111000000110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111110000111000001" cont="0"/>
    </junction>
    <junction id="J3_1_J2_1_bay" type="priority" x="350.00" y="130.00" incLanes="J3_1_J2_1_0 J3_1_J2_1_1 J3_1_J2_1_2 J3_1_J2_1_3" intLanes=":J3_1_J2_1_bay_0_0 :J3_1_J2_1_bay_0_1 :J3_1_J2_1_bay_0_2 :J3_1_J2_1_bay_0_3" shape="357.00,142.60 357.00,130.00 343.00,130.00 343.00,145.80 346.03,145.56 348.23,144.97 351.77,143.43 353.97,142.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_1_J3_0_bay" type="priority" x="450.00" y="50.00" incLanes="J3_1_J3_0_0 J3_1_J3_0_1 J3_1_J3_0_2" intLanes=":J3_1_J3_0_bay_0_0 :J3_1_J3_0_bay_0_1 :J3_1_J3_0_bay_0_2" shape="441.10,57.00 450.00,57.00 450.00,43.00 437.90,43.00 438.14,46.03 438.73,48.23 440.27,51.77 440.86,53.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_1_J3_2_bay" type="priority" x="450.00" y="210.00" incLanes="J3_1_J3_2_0 J3_1_J3_2_1 J3_1_J3_2_2" intLanes=":J3_1_J3_2_bay_0_0 :J3_1_J3_2_bay_0_1 :J3_1_J3_2_bay_0_2" shape="450.00,217.00 462.10,217.00 461.86,213.97 461.27,211.77 459.73,208.23 459.14,206.03 458.90,203.00 450.00,203.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_2" type="traffic_light" x="450.00" y="260.00" incLanes="J3_3_J3_2.L_0 J3_3_J3_2.L_1 J3_3_J3_2.L_2 J3_3_J3_2.L_3 J4_2_J3_2.L_0 J4_2_J3_2.L_1 J4_2_J3_2.L_2 J4_2_J3_2.L_3 J4_2_J3_2.L_4 J3_1_J3_2.L_0 J3_1_J3_2.L_1 J3_1_J3_2.L_2 J3_1_J3_2.L_3 J2_2_J3_2.L_0 J2_2_J3_2.L_1 J2_2_J3_2.L_2 J2_2_J3_2.L_3 J2_2_J3_2.L_4 :J3_2_w1_0 :J3_2_w2_0 :J3_2_w3_0 :J3_2_w0_0" intLanes=":J3_2_20_0 :J3_2_1_0 :J3_2_1_1 :J3_2_21_0 :J3_2_21_1 :J3_2_22_0 :J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_23_0 :J3_2_24_0 :J3_2_11_0 :J3_2_11_1 :J3_2_25_0 :J3_2_25_1 :J3_2_26_0 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_27_0 :J3_2_c0_0 :J3_2_c1_0 :J3_2_c2_0 :J3_2_c3_0" shape="437.90,279.80 458.90,279.80 459.70,277.58 460.70,276.80 462.10,276.24 463.90,275.91 466.10,275.80 466.10,247.40 463.88,246.60 463.10,245.60 462.54,244.20 462.21,242.40 462.10,240.20 441.10,240.20 440.30,242.42 439.30,243.20 437.90,243.76 436.10,244.09 433.90,244.20 433.90,272.60 436.12,273.40 436.90,274.40 437.46,275.80 437.79,277.60" radius="4.00">
        <request index="0"  response="100100000000000111000000" foes="100100000000000111000000" cont="1"/>
        <request index="1"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="2"  response="010111111000001111000000" foes="010111111110001111000000" cont="0"/>
        <request index="3"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="4"  response="001111110001101111000000" foes="001111110001101111000000" cont="1"/>
        <request index="5"  response="001100000000000000000000" foes="001100000001100000000000" cont="1"/>
        <request index="6"  response="101000000000000000011001" foes="101010000111100000011111" cont="0"/>
        <request index="7"  response="101000000010000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="8"  response="101000000110000000011000" foes="101010000111100000011111" cont="0"/>
        <request index="9"  response="011001110110000000011000" foes="011001110111100000011110" cont="1"/>
        <request index="10" response="011001110000000000000000" foes="011001110000000000000000" cont="1"/>
        <request index="11" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="12" response="010111110000001111100000" foes="010111110000001111111000" cont="0"/>
        <request index="13" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="14" response="110011110000001111000110" foes="110011110000001111000110" cont="1"/>
        <request index="15" response="110000000000000000000000" foes="110000000000000000000110" cont="1"/>
        <request index="16" response="101000000110010000000000" foes="101000000111111000011110" cont="0"/>
        <request index="17" response="101000000110000000001000" foes="101000000111111000011110" cont="0"/>
        <request index="18" response="101000000110000000011000" foes="101000000111111000011110" cont="0"/>
        <request index="19" response="100100000110000111011000" foes="100100000111100111011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000010000001100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000001110000011111111000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111000000110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111110000111000001" cont="0"/>
    </junction>
    <junction id="J3_2_J2_2_bay" type="priority" x="350.00" y="260.00" incLanes="J3_2_J2_2_0 J3_2_J2_2_1 J3_2_J2_2_2 J3_2_J2_2_3" intLanes=":J3_2_J2_2_bay_0_0 :J3_2_J2_2_bay_0_1 :J3_2_J2_2_bay_0_2 :J3_2_J2_2_bay_0_3" shape="357.00,272.60 357.00,260.00 343.00,260.00 343.00,275.80 346.03,275.56 348.23,274.97 351.77,273.43 353.97,272.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_2_J3_1_bay" type="priority" x="450.00" y="180.00" incLanes="J3_2_J3_1_0 J3_2_J3_1_1 J3_2_J3_1_2" intLanes=":J3_2_J3_1_bay_0_0 :J3_2_J3_1_bay_0_1 :J3_2_J3_1_bay_0_2" shape="441.10,187.00 450.00,187.00 450.00,173.00 437.90,173.00 438.14,176.03 438.73,178.23 440.27,181.77 440.86,183.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_2_J3_3_bay" type="priority" x="450.00" y="340.00" incLanes="J3_2_J3_3_0 J3_2_J3_3_1 J3_2_J3_3_2" intLanes=":J3_2_J3_3_bay_0_0 :J3_2_J3_3_bay_0_1 :J3_2_J3_3_bay_0_2" shape="450.00,347.00 462.10,347.00 461.86,343.97 461.27,341.77 459.73,338.23 459.14,336.03 458.90,333.00 450.00,333.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_2_J4_2_bay" type="priority" x="550.00" y="260.00" incLanes="J3_2_J4_2_0 J3_2_J4_2_1 J3_2_J4_2_2 J3_2_J4_2_3" intLanes=":J3_2_J4_2_bay_0_0 :J3_2_J4_2_bay_0_1 :J3_2_J4_2_bay_0_2 :J3_2_J4_2_bay_0_3" shape="557.00,260.00 557.00,244.20 553.97,244.44 551.77,245.03 548.23,246.57 546.03,247.16 543.00,247.40 543.00,260.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J3_3" type="traffic_light" x="450.00" y="390.00" incLanes="J4_3_J3_3.L_0 J4_3_J3_3.L_1 J4_3_J3_3.L_2 J4_3_J3_3.L_3 J3_2_J3_3.L_0 J3_2_J3_3.L_1 J3_2_J3_3.L_2 J3_2_J3_3.L_3 J2_3_J3_3_0 J2_3_J3_3_1 J2_3_J3_3_2 :J3_3_w1_0 :J3_3_w2_0 :J3_3_w0_0" intLanes=":J3_3_0_0 :J3_3_0_1 :J3_3_8_0 :J3_3_9_0 :J3_3_10_0 :J3_3_11_0 :J3_3_6_0 :J3_3_6_1 :J3_3_c0_0 :J3_3_c1_0 :J3_3_c2_0" shape="466.60,402.10 466.60,381.10 464.10,380.60 463.23,379.98 462.60,379.10 462.23,377.98 462.10,376.60 441.10,376.60 440.60,379.10 439.98,379.98 439.10,380.60 437.98,380.98 436.60,381.10 436.60,398.90 443.01,399.14 447.73,399.73 455.47,401.27 460.19,401.86" radius="4.50">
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
    <junction id="J3_3_J2_3_bay" type="priority" x="350.00" y="390.00" incLanes="J3_3_J2_3_0 J3_3_J2_3_1 J3_3_J2_3_2" intLanes=":J3_3_J2_3_bay_0_0 :J3_3_J2_3_bay_0_1 :J3_3_J2_3_bay_0_2" shape="357.00,398.90 357.00,390.00 343.00,390.00 343.00,402.10 346.03,401.86 348.23,401.27 351.77,399.73 353.97,399.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_3_J3_2_bay" type="priority" x="450.00" y="310.00" incLanes="J3_3_J3_2_0 J3_3_J3_2_1 J3_3_J3_2_2" intLanes=":J3_3_J3_2_bay_0_0 :J3_3_J3_2_bay_0_1 :J3_3_J3_2_bay_0_2" shape="441.10,317.00 450.00,317.00 450.00,303.00 437.90,303.00 438.14,306.03 438.73,308.23 440.27,311.77 440.86,313.97" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_0" type="priority" x="600.00" y="0.00" incLanes="J5_0_J4_0_0 J5_0_J4_0_1 J5_0_J4_0_2 J3_0_J4_0_0 J3_0_J4_0_1 J3_0_J4_0_2 :J4_0_w1_0" intLanes=":J4_0_0_0 :J4_0_0_1 :J4_0_2_0 :J4_0_2_1 :J4_0_c0_0" shape="602.00,8.90 602.00,-8.90 598.00,-8.90 598.00,8.90" radius="1.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="J4_1" type="priority_stop" x="600.00" y="130.00" incLanes="J4_2_J4_1_0 J4_2_J4_1_1 J5_1_J4_1_0 J5_1_J4_1_1 J5_1_J4_1_2 J5_1_J4_1_3 J3_1_J4_1_0 J3_1_J4_1_1 J3_1_J4_1_2 J3_1_J4_1_3 :J4_1_w1_0 :J4_1_w2_0 :J4_1_w0_0" intLanes=":J4_1_0_0 :J4_1_1_0 :J4_1_1_1 :J4_1_11_0 :J4_1_4_0 :J4_1_4_1 :J4_1_4_2 :J4_1_7_0 :J4_1_7_1 :J4_1_7_2 :J4_1_12_0 :J4_1_c0_0 :J4_1_c1_0 :J4_1_c2_0" shape="594.80,146.60 605.20,146.60 605.64,144.38 606.20,143.60 606.98,143.04 607.98,142.71 609.20,142.60 609.20,117.40 590.80,117.40 590.80,142.60 593.02,143.04 593.80,143.60 594.36,144.38 594.69,145.38" radius="4.00">
        <request index="0"  response="10000001110000" foes="10100001110000" cont="0"/>
        <request index="1"  response="01011111110000" foes="01111111110000" cont="0"/>
        <request index="2"  response="01011111110000" foes="01111111110000" cont="0"/>
        <request index="3"  response="00100000000000" foes="01110000000000" cont="1"/>
        <request index="4"  response="00000000000000" foes="11010000000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="11010000000111" cont="0"/>
        <request index="6"  response="00000000000000" foes="11010000000111" cont="0"/>
        <request index="7"  response="00000000000000" foes="11000000000110" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000000000110" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000000000110" cont="0"/>
        <request index="10" response="00100001111000" foes="10100001111110" cont="1"/>
        <request index="11" response="00000000000111" foes="00010000001111" cont="0"/>
        <request index="12" response="00001111111000" foes="00001111111110" cont="0"/>
        <request index="13" response="00011111110000" foes="00011111110001" cont="0"/>
    </junction>
    <junction id="J4_1_J3_1_bay" type="priority" x="500.00" y="130.00" incLanes="J4_1_J3_1_0 J4_1_J3_1_1 J4_1_J3_1_2 J4_1_J3_1_3" intLanes=":J4_1_J3_1_bay_0_0 :J4_1_J3_1_bay_0_1 :J4_1_J3_1_bay_0_2 :J4_1_J3_1_bay_0_3" shape="507.00,142.60 507.00,130.00 493.00,130.00 493.00,145.80 496.03,145.56 498.23,144.97 501.77,143.43 503.97,142.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J4_1_J5_1_bay" type="priority" x="700.00" y="130.00" incLanes="J4_1_J5_1_0 J4_1_J5_1_1 J4_1_J5_1_2 J4_1_J5_1_3" intLanes=":J4_1_J5_1_bay_0_0 :J4_1_J5_1_bay_0_1 :J4_1_J5_1_bay_0_2 :J4_1_J5_1_bay_0_3" shape="707.00,130.00 707.00,114.20 703.97,114.44 701.77,115.03 698.23,116.57 696.03,117.16 693.00,117.40 693.00,130.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J4_2" type="traffic_light" x="600.00" y="260.00" incLanes="J4_3_J4_2_0 J4_3_J4_2_1 J5_2_J4_2.L_0 J5_2_J4_2.L_1 J5_2_J4_2.L_2 J5_2_J4_2.L_3 J5_2_J4_2.L_4 J4_1_J4_2_0 J4_1_J4_2_1 J3_2_J4_2.L_0 J3_2_J4_2.L_1 J3_2_J4_2.L_2 J3_2_J4_2.L_3 J3_2_J4_2.L_4 :J4_2_w1_0 :J4_2_w2_0 :J4_2_w3_0 :J4_2_w0_0" intLanes=":J4_2_16_0 :J4_2_1_0 :J4_2_17_0 :J4_2_18_0 :J4_2_4_0 :J4_2_4_1 :J4_2_4_2 :J4_2_19_0 :J4_2_20_0 :J4_2_9_0 :J4_2_21_0 :J4_2_22_0 :J4_2_12_0 :J4_2_12_1 :J4_2_12_2 :J4_2_23_0 :J4_2_c0_0 :J4_2_c1_0 :J4_2_c2_0 :J4_2_c3_0" shape="594.80,279.80 605.20,279.80 605.64,277.58 606.20,276.80 606.98,276.24 607.98,275.91 609.20,275.80 609.20,247.40 606.98,246.60 606.20,245.60 605.64,244.20 605.31,242.40 605.20,240.20 594.80,240.20 594.36,242.42 593.80,243.20 593.02,243.76 592.02,244.09 590.80,244.20 590.80,272.60 593.02,273.40 593.80,274.40 594.36,275.80 594.69,277.60" radius="4.00">
        <request index="0"  response="10010000000001110000" foes="10010000000001110000" cont="1"/>
        <request index="1"  response="01011111100011110000" foes="01011111110011110000" cont="0"/>
        <request index="2"  response="00111111001011110000" foes="00111111001011110000" cont="1"/>
        <request index="3"  response="00110000000000000000" foes="00111000001000000000" cont="1"/>
        <request index="4"  response="10100000000000000101" foes="10101000011000000111" cont="0"/>
        <request index="5"  response="10100000000000000100" foes="10101000011000000111" cont="0"/>
        <request index="6"  response="10100000010000000100" foes="10101000011000000111" cont="0"/>
        <request index="7"  response="01100111110000000100" foes="01100111111000000110" cont="1"/>
        <request index="8"  response="01100111000000000000" foes="01100111000000000000" cont="1"/>
        <request index="9"  response="01011111000011111000" foes="01011111000011111100" cont="0"/>
        <request index="10" response="11001111000011110010" foes="11001111000011110010" cont="1"/>
        <request index="11" response="11000000000000000000" foes="11000000000010000010" cont="1"/>
        <request index="12" response="10100000010100000000" foes="10100000011110000110" cont="0"/>
        <request index="13" response="10100000010000000000" foes="10100000011110000110" cont="0"/>
        <request index="14" response="10100000010000000100" foes="10100000011110000110" cont="0"/>
        <request index="15" response="10010000010001111100" foes="10010000011001111110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000001000001111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000111000111111100" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000000111110000010" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111110001110001" cont="0"/>
    </junction>
    <junction id="J4_2_J3_2_bay" type="priority" x="500.00" y="260.00" incLanes="J4_2_J3_2_0 J4_2_J3_2_1 J4_2_J3_2_2 J4_2_J3_2_3" intLanes=":J4_2_J3_2_bay_0_0 :J4_2_J3_2_bay_0_1 :J4_2_J3_2_bay_0_2 :J4_2_J3_2_bay_0_3" shape="507.00,272.60 507.00,260.00 493.00,260.00 493.00,275.80 496.03,275.56 498.23,274.97 501.77,273.43 503.97,272.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J4_2_J5_2_bay" type="priority" x="700.00" y="260.00" incLanes="J4_2_J5_2_0 J4_2_J5_2_1 J4_2_J5_2_2 J4_2_J5_2_3" intLanes=":J4_2_J5_2_bay_0_0 :J4_2_J5_2_bay_0_1 :J4_2_J5_2_bay_0_2 :J4_2_J5_2_bay_0_3" shape="707.00,260.00 707.00,244.20 703.97,244.44 701.77,245.03 698.23,246.57 696.03,247.16 693.00,247.40 693.00,260.00" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J4_3" type="priority_stop" x="600.00" y="390.00" incLanes="J5_3_J4_3_0 J5_3_J4_3_1 J5_3_J4_3_2 J4_2_J4_3_0 J4_2_J4_3_1 J3_3_J4_3_0 J3_3_J4_3_1 J3_3_J4_3_2 :J4_3_w1_0 :J4_3_w2_0 :J4_3_w0_0" intLanes=":J4_3_0_0 :J4_3_0_1 :J4_3_8_0 :J4_3_3_0 :J4_3_4_0 :J4_3_9_0 :J4_3_6_0 :J4_3_6_1 :J4_3_c0_0 :J4_3_c1_0 :J4_3_c2_0" shape="609.70,398.90 609.70,381.10 607.20,380.60 606.33,379.98 605.70,379.10 605.33,377.98 605.20,376.60 594.80,376.60 594.30,379.10 593.67,379.98 592.80,380.60 591.67,380.98 590.30,381.10 590.30,398.90" radius="4.50">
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
    <junction id="J4_3_J3_3_bay" type="priority" x="500.00" y="390.00" incLanes="J4_3_J3_3_0 J4_3_J3_3_1 J4_3_J3_3_2" intLanes=":J4_3_J3_3_bay_0_0 :J4_3_J3_3_bay_0_1 :J4_3_J3_3_bay_0_2" shape="507.00,398.90 507.00,390.00 493.00,390.00 493.00,402.10 496.03,401.86 498.23,401.27 501.77,399.73 503.97,399.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_0" type="priority" x="750.00" y="0.00" incLanes="J5_1_J5_0_0 J5_1_J5_0_1 J5_1_J5_0_2 J4_0_J5_0_0 J4_0_J5_0_1 J4_0_J5_0_2 :J5_0_w1_0" intLanes=":J5_0_0_0 :J5_0_0_1 :J5_0_2_0 :J5_0_2_1 :J5_0_c0_0" shape="741.10,8.90 758.90,8.90 758.41,3.46 756.92,-0.99 754.45,-4.45 750.99,-6.92 746.54,-8.41 741.10,-8.90" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="J5_0_J5_1_bay" type="priority" x="750.00" y="80.00" incLanes="J5_0_J5_1_0 J5_0_J5_1_1 J5_0_J5_1_2" intLanes=":J5_0_J5_1_bay_0_0 :J5_0_J5_1_bay_0_1 :J5_0_J5_1_bay_0_2" shape="750.00,87.00 762.10,87.00 761.86,83.97 761.27,81.77 759.73,78.23 759.14,76.03 758.90,73.00 750.00,73.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_1" type="traffic_light" x="750.00" y="130.00" incLanes="J5_2_J5_1_0 J5_2_J5_1_1 J5_2_J5_1_2 J5_0_J5_1.L_0 J5_0_J5_1.L_1 J5_0_J5_1.L_2 J5_0_J5_1.L_3 J4_1_J5_1.L_0 J4_1_J5_1.L_1 J4_1_J5_1.L_2 J4_1_J5_1.L_3 J4_1_J5_1.L_4 :J5_1_w1_0 :J5_1_w2_0 :J5_1_w0_0" intLanes=":J5_1_9_0 :J5_1_1_0 :J5_1_1_1 :J5_1_3_0 :J5_1_3_1 :J5_1_10_0 :J5_1_10_1 :J5_1_11_0 :J5_1_12_0 :J5_1_c0_0 :J5_1_c1_0 :J5_1_c2_0" shape="741.10,146.60 758.90,146.60 759.14,138.83 759.73,133.10 761.27,123.70 761.86,117.97 762.10,110.20 741.10,110.20 740.66,112.42 740.10,113.20 739.32,113.76 738.32,114.09 737.10,114.20 737.10,142.60 739.32,143.04 740.10,143.60 740.66,144.38 740.99,145.38" radius="4.00">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101001111110" foes="101001111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="J5_1_J5_2_bay" type="priority" x="750.00" y="210.00" incLanes="J5_1_J5_2_0 J5_1_J5_2_1 J5_1_J5_2_2" intLanes=":J5_1_J5_2_bay_0_0 :J5_1_J5_2_bay_0_1 :J5_1_J5_2_bay_0_2" shape="750.00,217.00 762.10,217.00 761.86,213.97 761.27,211.77 759.73,208.23 759.14,206.03 758.90,203.00 750.00,203.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_2" type="traffic_light" x="750.00" y="260.00" incLanes="J5_3_J5_2_0 J5_3_J5_2_1 J5_3_J5_2_2 J5_1_J5_2.L_0 J5_1_J5_2.L_1 J5_1_J5_2.L_2 J5_1_J5_2.L_3 J4_2_J5_2.L_0 J4_2_J5_2.L_1 J4_2_J5_2.L_2 J4_2_J5_2.L_3 J4_2_J5_2.L_4 :J5_2_w1_0 :J5_2_w2_0 :J5_2_w0_0" intLanes=":J5_2_9_0 :J5_2_1_0 :J5_2_1_1 :J5_2_3_0 :J5_2_3_1 :J5_2_10_0 :J5_2_10_1 :J5_2_11_0 :J5_2_12_0 :J5_2_c0_0 :J5_2_c1_0 :J5_2_c2_0" shape="741.10,276.60 758.90,276.60 759.14,268.83 759.73,263.10 761.27,253.70 761.86,247.97 762.10,240.20 741.10,240.20 740.66,242.42 740.10,243.20 739.32,243.76 738.32,244.09 737.10,244.20 737.10,272.60 739.32,273.04 740.10,273.60 740.66,274.38 740.99,275.38" radius="4.00">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101001111110" foes="101001111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="J5_2_J4_2_bay" type="priority" x="650.00" y="260.00" incLanes="J5_2_J4_2_0 J5_2_J4_2_1 J5_2_J4_2_2 J5_2_J4_2_3" intLanes=":J5_2_J4_2_bay_0_0 :J5_2_J4_2_bay_0_1 :J5_2_J4_2_bay_0_2 :J5_2_J4_2_bay_0_3" shape="657.00,272.60 657.00,260.00 643.00,260.00 643.00,275.80 646.03,275.56 648.23,274.97 651.77,273.43 653.97,272.84" radius="7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="J5_3" type="priority" x="750.00" y="390.00" incLanes="J5_2_J5_3_0 J5_2_J5_3_1 J5_2_J5_3_2 J4_3_J5_3_0 J4_3_J5_3_1 J4_3_J5_3_2 :J5_3_w1_0" intLanes=":J5_3_0_0 :J5_3_0_1 :J5_3_4_0 :J5_3_4_1 :J5_3_c0_0" shape="758.90,381.10 741.10,381.10 741.10,398.90 746.54,398.41 750.99,396.92 754.45,394.45 756.92,390.99 758.41,386.54" radius="4.50">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>

    <junction id=":J0_0_4_0" type="internal" x="8.20" y="4.90" incLanes=":J0_0_2_0" intLanes=":J0_0_c0_0"/>
    <junction id=":J0_0_4_1" type="internal" x="2.54" y="4.90" incLanes=":J0_0_2_1" intLanes=":J0_0_c0_0"/>
    <junction id=":J0_1_9_0" type="internal" x="-0.90" y="141.45" incLanes=":J0_1_2_0 J0_0_J0_1_1 J0_0_J0_1_2" intLanes=":J0_1_5_0 :J0_1_7_0 :J0_1_7_1 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_9_1" type="internal" x="-0.90" y="142.53" incLanes=":J0_1_2_1 J0_0_J0_1_1 J0_0_J0_1_2" intLanes=":J0_1_5_0 :J0_1_7_0 :J0_1_7_1 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_10_0" type="internal" x="5.44" y="145.80" incLanes=":J0_1_4_0" intLanes=":J0_1_7_0 :J0_1_7_1 :J0_1_c0_0 :J0_1_c1_0"/>
    <junction id=":J0_1_11_0" type="internal" x="-1.14" y="117.40" incLanes=":J0_1_5_0" intLanes=":J0_1_0_0 :J0_1_0_1 :J0_1_2_0 :J0_1_2_1 :J0_1_7_0 :J0_1_7_1 :J0_1_c1_0 :J0_1_c2_0"/>
    <junction id=":J0_1_12_0" type="internal" x="8.90" y="121.17" incLanes=":J0_1_6_0" intLanes=":J0_1_c1_0 :J0_1_c2_0"/>
    <junction id=":J0_2_9_0" type="internal" x="-0.90" y="271.45" incLanes=":J0_2_2_0 J0_1_J0_2_1 J0_1_J0_2_2" intLanes=":J0_2_5_0 :J0_2_7_0 :J0_2_7_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_9_1" type="internal" x="-0.90" y="272.53" incLanes=":J0_2_2_1 J0_1_J0_2_1 J0_1_J0_2_2" intLanes=":J0_2_5_0 :J0_2_7_0 :J0_2_7_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_10_0" type="internal" x="5.44" y="275.80" incLanes=":J0_2_4_0" intLanes=":J0_2_7_0 :J0_2_7_1 :J0_2_c0_0 :J0_2_c1_0"/>
    <junction id=":J0_2_11_0" type="internal" x="-1.14" y="247.40" incLanes=":J0_2_5_0" intLanes=":J0_2_0_0 :J0_2_0_1 :J0_2_2_0 :J0_2_2_1 :J0_2_7_0 :J0_2_7_1 :J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J0_2_12_0" type="internal" x="8.90" y="251.17" incLanes=":J0_2_6_0" intLanes=":J0_2_c1_0 :J0_2_c2_0"/>
    <junction id=":J0_3_4_0" type="internal" x="4.90" y="381.80" incLanes=":J0_3_2_0" intLanes=":J0_3_c0_0"/>
    <junction id=":J0_3_4_1" type="internal" x="4.90" y="387.46" incLanes=":J0_3_2_1" intLanes=":J0_3_c0_0"/>
    <junction id=":J1_0_8_0" type="internal" x="152.24" y="9.40" incLanes=":J1_0_2_0" intLanes=":J1_0_7_0 :J1_0_c0_0 :J1_0_c1_0"/>
    <junction id=":J1_0_9_0" type="internal" x="144.07" y="-0.88" incLanes=":J1_0_7_0 J2_0_J1_0_1 J2_0_J1_0_2" intLanes=":J1_0_1_0 :J1_0_2_0 :J1_0_3_0 :J1_0_3_1 :J1_0_c0_0 :J1_0_c2_0"/>
    <junction id=":J1_1_16_0" type="internal" x="144.80" y="139.37" incLanes=":J1_1_0_0" intLanes=":J1_1_4_0 :J1_1_4_1 :J1_1_4_2 :J1_1_10_0 :J1_1_c0_0 :J1_1_c3_0"/>
    <junction id=":J1_1_17_0" type="internal" x="149.07" y="140.44" incLanes=":J1_1_2_0 J1_0_J1_1_1" intLanes=":J1_1_4_0 :J1_1_4_1 :J1_1_4_2 :J1_1_7_0 :J1_1_8_0 :J1_1_9_0 :J1_1_12_0 :J1_1_12_1 :J1_1_12_2 :J1_1_15_0 :J1_1_c0_0 :J1_1_c1_0"/>
    <junction id=":J1_1_18_0" type="internal" x="152.20" y="145.80" incLanes=":J1_1_3_0" intLanes=":J1_1_9_0 :J1_1_15_0 :J1_1_c0_0 :J1_1_c1_0"/>
    <junction id=":J1_1_19_0" type="internal" x="155.53" y="130.56" incLanes=":J1_1_7_0 J0_1_J1_1.L_1 J0_1_J1_1.L_2 J0_1_J1_1.L_3" intLanes=":J1_1_1_0 :J1_1_2_0 :J1_1_9_0 :J1_1_10_0 :J1_1_11_0 :J1_1_12_0 :J1_1_12_1 :J1_1_12_2 :J1_1_c1_0 :J1_1_c2_0"/>
    <junction id=":J1_1_20_0" type="internal" x="155.20" y="120.63" incLanes=":J1_1_8_0" intLanes=":J1_1_2_0 :J1_1_12_0 :J1_1_12_1 :J1_1_12_2 :J1_1_c1_0 :J1_1_c2_0"/>
    <junction id=":J1_1_21_0" type="internal" x="150.93" y="119.56" incLanes=":J1_1_10_0 J1_2_J1_1_1" intLanes=":J1_1_0_0 :J1_1_1_0 :J1_1_4_0 :J1_1_4_1 :J1_1_4_2 :J1_1_7_0 :J1_1_12_0 :J1_1_12_1 :J1_1_12_2 :J1_1_15_0 :J1_1_c2_0 :J1_1_c3_0"/>
    <junction id=":J1_1_22_0" type="internal" x="147.80" y="114.20" incLanes=":J1_1_11_0" intLanes=":J1_1_1_0 :J1_1_7_0 :J1_1_c2_0 :J1_1_c3_0"/>
    <junction id=":J1_1_23_0" type="internal" x="144.47" y="129.44" incLanes=":J1_1_15_0 J2_1_J1_1.L_1 J2_1_J1_1.L_2 J2_1_J1_1.L_3" intLanes=":J1_1_1_0 :J1_1_2_0 :J1_1_3_0 :J1_1_4_0 :J1_1_4_1 :J1_1_4_2 :J1_1_9_0 :J1_1_10_0 :J1_1_c0_0 :J1_1_c3_0"/>
    <junction id=":J1_2_11_0" type="internal" x="156.19" y="260.88" incLanes=":J1_2_3_0 J0_2_J1_2_1 J0_2_J1_2_2 J0_2_J1_2_3" intLanes=":J1_2_5_0 :J1_2_5_1 :J1_2_7_0 :J1_2_8_0 :J1_2_8_1 :J1_2_8_2 :J1_2_c0_0 :J1_2_c1_0"/>
    <junction id=":J1_2_12_0" type="internal" x="147.80" y="247.40" incLanes=":J1_2_7_0" intLanes=":J1_2_3_0 :J1_2_c1_0 :J1_2_c2_0"/>
    <junction id=":J2_0_8_0" type="internal" x="287.40" y="5.48" incLanes=":J2_0_0_0" intLanes=":J2_0_3_0 :J2_0_3_1 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_0_9_0" type="internal" x="309.40" y="-1.03" incLanes=":J2_0_1_0" intLanes=":J2_0_3_0 :J2_0_3_1 :J2_0_5_0 :J2_0_5_1 :J2_0_7_0 :J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_10_0" type="internal" x="305.48" y="9.40" incLanes=":J2_0_2_0" intLanes=":J2_0_c0_0 :J2_0_c1_0"/>
    <junction id=":J2_0_11_0" type="internal" x="289.40" y="-0.89" incLanes=":J2_0_7_0 J3_0_J2_0_1 J3_0_J2_0_2" intLanes=":J2_0_1_0 :J2_0_3_0 :J2_0_3_1 :J2_0_c0_0 :J2_0_c2_0"/>
    <junction id=":J2_1_20_0" type="internal" x="287.90" y="139.14" incLanes=":J2_1_0_0" intLanes=":J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_13_0 :J2_1_13_1 :J2_1_c0_0 :J2_1_c3_0"/>
    <junction id=":J2_1_21_0" type="internal" x="300.02" y="137.86" incLanes=":J2_1_3_0 J2_0_J2_1.L_1 J2_0_J2_1.L_2" intLanes=":J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_9_0 :J2_1_10_0 :J2_1_11_0 :J2_1_11_1 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_19_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_21_1" type="internal" x="299.85" y="139.74" incLanes=":J2_1_3_1 J2_0_J2_1.L_1 J2_0_J2_1.L_2" intLanes=":J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_9_0 :J2_1_10_0 :J2_1_11_0 :J2_1_11_1 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_19_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_22_0" type="internal" x="305.69" y="145.80" incLanes=":J2_1_5_0" intLanes=":J2_1_11_0 :J2_1_11_1 :J2_1_19_0 :J2_1_c0_0 :J2_1_c1_0"/>
    <junction id=":J2_1_23_0" type="internal" x="310.27" y="130.59" incLanes=":J2_1_9_0 J1_1_J2_1.L_1 J1_1_J2_1.L_2 J1_1_J2_1.L_3" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_3_0 :J2_1_3_1 :J2_1_11_0 :J2_1_11_1 :J2_1_13_0 :J2_1_13_1 :J2_1_15_0 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_c1_0 :J2_1_c2_0"/>
    <junction id=":J2_1_24_0" type="internal" x="312.10" y="120.86" incLanes=":J2_1_10_0" intLanes=":J2_1_3_0 :J2_1_3_1 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_c1_0 :J2_1_c2_0"/>
    <junction id=":J2_1_25_0" type="internal" x="299.98" y="122.14" incLanes=":J2_1_13_0 J2_2_J2_1.L_1 J2_2_J2_1.L_2" intLanes=":J2_1_0_0 :J2_1_1_0 :J2_1_1_1 :J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_9_0 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_19_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_25_1" type="internal" x="300.15" y="120.26" incLanes=":J2_1_13_1 J2_2_J2_1.L_1 J2_2_J2_1.L_2" intLanes=":J2_1_0_0 :J2_1_1_0 :J2_1_1_1 :J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_9_0 :J2_1_16_0 :J2_1_16_1 :J2_1_16_2 :J2_1_19_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_26_0" type="internal" x="294.31" y="114.20" incLanes=":J2_1_15_0" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_9_0 :J2_1_c2_0 :J2_1_c3_0"/>
    <junction id=":J2_1_27_0" type="internal" x="289.73" y="129.41" incLanes=":J2_1_19_0 J3_1_J2_1.L_1 J3_1_J2_1.L_2 J3_1_J2_1.L_3" intLanes=":J2_1_1_0 :J2_1_1_1 :J2_1_3_0 :J2_1_3_1 :J2_1_5_0 :J2_1_6_0 :J2_1_6_1 :J2_1_6_2 :J2_1_11_0 :J2_1_11_1 :J2_1_13_0 :J2_1_13_1 :J2_1_c0_0 :J2_1_c3_0"/>
    <junction id=":J2_2_20_0" type="internal" x="287.90" y="269.14" incLanes=":J2_2_0_0" intLanes=":J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_13_0 :J2_2_13_1 :J2_2_c0_0 :J2_2_c3_0"/>
    <junction id=":J2_2_21_0" type="internal" x="300.02" y="267.86" incLanes=":J2_2_3_0 J2_1_J2_2.L_1 J2_1_J2_2.L_2" intLanes=":J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_9_0 :J2_2_10_0 :J2_2_11_0 :J2_2_11_1 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_19_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_21_1" type="internal" x="299.85" y="269.74" incLanes=":J2_2_3_1 J2_1_J2_2.L_1 J2_1_J2_2.L_2" intLanes=":J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_9_0 :J2_2_10_0 :J2_2_11_0 :J2_2_11_1 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_19_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_22_0" type="internal" x="305.69" y="275.80" incLanes=":J2_2_5_0" intLanes=":J2_2_11_0 :J2_2_11_1 :J2_2_19_0 :J2_2_c0_0 :J2_2_c1_0"/>
    <junction id=":J2_2_23_0" type="internal" x="310.27" y="260.59" incLanes=":J2_2_9_0 J1_2_J2_2.L_1 J1_2_J2_2.L_2 J1_2_J2_2.L_3" intLanes=":J2_2_1_0 :J2_2_1_1 :J2_2_3_0 :J2_2_3_1 :J2_2_11_0 :J2_2_11_1 :J2_2_13_0 :J2_2_13_1 :J2_2_15_0 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_2_24_0" type="internal" x="312.10" y="250.86" incLanes=":J2_2_10_0" intLanes=":J2_2_3_0 :J2_2_3_1 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_c1_0 :J2_2_c2_0"/>
    <junction id=":J2_2_25_0" type="internal" x="299.98" y="252.14" incLanes=":J2_2_13_0 J2_3_J2_2.L_1 J2_3_J2_2.L_2" intLanes=":J2_2_0_0 :J2_2_1_0 :J2_2_1_1 :J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_9_0 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_19_0 :J2_2_c2_0 :J2_2_c3_0"/>
    <junction id=":J2_2_25_1" type="internal" x="300.15" y="250.26" incLanes=":J2_2_13_1 J2_3_J2_2.L_1 J2_3_J2_2.L_2" intLanes=":J2_2_0_0 :J2_2_1_0 :J2_2_1_1 :J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_9_0 :J2_2_16_0 :J2_2_16_1 :J2_2_16_2 :J2_2_19_0 :J2_2_c2_0 :J2_2_c3_0"/>
    <junction id=":J2_2_26_0" type="internal" x="294.31" y="244.20" incLanes=":J2_2_15_0" intLanes=":J2_2_1_0 :J2_2_1_1 :J2_2_9_0 :J2_2_c2_0 :J2_2_c3_0"/>
    <junction id=":J2_2_27_0" type="internal" x="289.73" y="259.41" incLanes=":J2_2_19_0 J3_2_J2_2.L_1 J3_2_J2_2.L_2 J3_2_J2_2.L_3" intLanes=":J2_2_1_0 :J2_2_1_1 :J2_2_3_0 :J2_2_3_1 :J2_2_5_0 :J2_2_6_0 :J2_2_6_1 :J2_2_6_2 :J2_2_11_0 :J2_2_11_1 :J2_2_13_0 :J2_2_13_1 :J2_2_c0_0 :J2_2_c3_0"/>
    <junction id=":J2_3_8_0" type="internal" x="310.60" y="390.89" incLanes=":J2_3_2_0 J1_3_J2_3_1 J1_3_J2_3_2" intLanes=":J2_3_4_0 :J2_3_6_0 :J2_3_6_1 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_9_0" type="internal" x="312.60" y="384.52" incLanes=":J2_3_3_0" intLanes=":J2_3_6_0 :J2_3_6_1 :J2_3_c0_0 :J2_3_c1_0"/>
    <junction id=":J2_3_10_0" type="internal" x="290.60" y="391.03" incLanes=":J2_3_4_0" intLanes=":J2_3_0_0 :J2_3_0_1 :J2_3_2_0 :J2_3_6_0 :J2_3_6_1 :J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J2_3_11_0" type="internal" x="294.52" y="380.60" incLanes=":J2_3_5_0" intLanes=":J2_3_c1_0 :J2_3_c2_0"/>
    <junction id=":J3_0_8_0" type="internal" x="437.40" y="5.48" incLanes=":J3_0_0_0" intLanes=":J3_0_3_0 :J3_0_3_1 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_0_9_0" type="internal" x="459.40" y="-1.03" incLanes=":J3_0_1_0" intLanes=":J3_0_3_0 :J3_0_3_1 :J3_0_5_0 :J3_0_5_1 :J3_0_7_0 :J3_0_c0_0 :J3_0_c1_0"/>
    <junction id=":J3_0_10_0" type="internal" x="455.48" y="9.40" incLanes=":J3_0_2_0" intLanes=":J3_0_c0_0 :J3_0_c1_0"/>
    <junction id=":J3_0_11_0" type="internal" x="439.40" y="-0.89" incLanes=":J3_0_7_0 J4_0_J3_0_1 J4_0_J3_0_2" intLanes=":J3_0_1_0 :J3_0_3_0 :J3_0_3_1 :J3_0_c0_0 :J3_0_c2_0"/>
    <junction id=":J3_1_20_0" type="internal" x="437.90" y="139.14" incLanes=":J3_1_0_0" intLanes=":J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_13_0 :J3_1_13_1 :J3_1_c0_0 :J3_1_c3_0"/>
    <junction id=":J3_1_21_0" type="internal" x="450.02" y="137.86" incLanes=":J3_1_3_0 J3_0_J3_1.L_1 J3_0_J3_1.L_2" intLanes=":J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_9_0 :J3_1_10_0 :J3_1_11_0 :J3_1_11_1 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_19_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_21_1" type="internal" x="449.85" y="139.74" incLanes=":J3_1_3_1 J3_0_J3_1.L_1 J3_0_J3_1.L_2" intLanes=":J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_9_0 :J3_1_10_0 :J3_1_11_0 :J3_1_11_1 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_19_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_22_0" type="internal" x="455.69" y="145.80" incLanes=":J3_1_5_0" intLanes=":J3_1_11_0 :J3_1_11_1 :J3_1_19_0 :J3_1_c0_0 :J3_1_c1_0"/>
    <junction id=":J3_1_23_0" type="internal" x="460.27" y="130.59" incLanes=":J3_1_9_0 J2_1_J3_1.L_1 J2_1_J3_1.L_2 J2_1_J3_1.L_3" intLanes=":J3_1_1_0 :J3_1_1_1 :J3_1_3_0 :J3_1_3_1 :J3_1_11_0 :J3_1_11_1 :J3_1_13_0 :J3_1_13_1 :J3_1_15_0 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_1_24_0" type="internal" x="462.10" y="120.86" incLanes=":J3_1_10_0" intLanes=":J3_1_3_0 :J3_1_3_1 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_c1_0 :J3_1_c2_0"/>
    <junction id=":J3_1_25_0" type="internal" x="449.98" y="122.14" incLanes=":J3_1_13_0 J3_2_J3_1.L_1 J3_2_J3_1.L_2" intLanes=":J3_1_0_0 :J3_1_1_0 :J3_1_1_1 :J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_9_0 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_19_0 :J3_1_c2_0 :J3_1_c3_0"/>
    <junction id=":J3_1_25_1" type="internal" x="450.15" y="120.26" incLanes=":J3_1_13_1 J3_2_J3_1.L_1 J3_2_J3_1.L_2" intLanes=":J3_1_0_0 :J3_1_1_0 :J3_1_1_1 :J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_9_0 :J3_1_16_0 :J3_1_16_1 :J3_1_16_2 :J3_1_19_0 :J3_1_c2_0 :J3_1_c3_0"/>
    <junction id=":J3_1_26_0" type="internal" x="444.31" y="114.20" incLanes=":J3_1_15_0" intLanes=":J3_1_1_0 :J3_1_1_1 :J3_1_9_0 :J3_1_c2_0 :J3_1_c3_0"/>
    <junction id=":J3_1_27_0" type="internal" x="439.73" y="129.41" incLanes=":J3_1_19_0 J4_1_J3_1.L_1 J4_1_J3_1.L_2 J4_1_J3_1.L_3" intLanes=":J3_1_1_0 :J3_1_1_1 :J3_1_3_0 :J3_1_3_1 :J3_1_5_0 :J3_1_6_0 :J3_1_6_1 :J3_1_6_2 :J3_1_11_0 :J3_1_11_1 :J3_1_13_0 :J3_1_13_1 :J3_1_c0_0 :J3_1_c3_0"/>
    <junction id=":J3_2_20_0" type="internal" x="437.90" y="269.14" incLanes=":J3_2_0_0" intLanes=":J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_13_0 :J3_2_13_1 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_2_21_0" type="internal" x="450.02" y="267.86" incLanes=":J3_2_3_0 J3_1_J3_2.L_1 J3_1_J3_2.L_2" intLanes=":J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_9_0 :J3_2_10_0 :J3_2_11_0 :J3_2_11_1 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_19_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_21_1" type="internal" x="449.85" y="269.74" incLanes=":J3_2_3_1 J3_1_J3_2.L_1 J3_1_J3_2.L_2" intLanes=":J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_9_0 :J3_2_10_0 :J3_2_11_0 :J3_2_11_1 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_19_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_22_0" type="internal" x="455.69" y="275.80" incLanes=":J3_2_5_0" intLanes=":J3_2_11_0 :J3_2_11_1 :J3_2_19_0 :J3_2_c0_0 :J3_2_c1_0"/>
    <junction id=":J3_2_23_0" type="internal" x="460.27" y="260.59" incLanes=":J3_2_9_0 J2_2_J3_2.L_1 J2_2_J3_2.L_2 J2_2_J3_2.L_3" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_3_0 :J3_2_3_1 :J3_2_11_0 :J3_2_11_1 :J3_2_13_0 :J3_2_13_1 :J3_2_15_0 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_24_0" type="internal" x="462.10" y="250.86" incLanes=":J3_2_10_0" intLanes=":J3_2_3_0 :J3_2_3_1 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_c1_0 :J3_2_c2_0"/>
    <junction id=":J3_2_25_0" type="internal" x="449.98" y="252.14" incLanes=":J3_2_13_0 J3_3_J3_2.L_1 J3_3_J3_2.L_2" intLanes=":J3_2_0_0 :J3_2_1_0 :J3_2_1_1 :J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_9_0 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_19_0 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_25_1" type="internal" x="450.15" y="250.26" incLanes=":J3_2_13_1 J3_3_J3_2.L_1 J3_3_J3_2.L_2" intLanes=":J3_2_0_0 :J3_2_1_0 :J3_2_1_1 :J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_9_0 :J3_2_16_0 :J3_2_16_1 :J3_2_16_2 :J3_2_19_0 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_26_0" type="internal" x="444.31" y="244.20" incLanes=":J3_2_15_0" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_9_0 :J3_2_c2_0 :J3_2_c3_0"/>
    <junction id=":J3_2_27_0" type="internal" x="439.73" y="259.41" incLanes=":J3_2_19_0 J4_2_J3_2.L_1 J4_2_J3_2.L_2 J4_2_J3_2.L_3" intLanes=":J3_2_1_0 :J3_2_1_1 :J3_2_3_0 :J3_2_3_1 :J3_2_5_0 :J3_2_6_0 :J3_2_6_1 :J3_2_6_2 :J3_2_11_0 :J3_2_11_1 :J3_2_13_0 :J3_2_13_1 :J3_2_c0_0 :J3_2_c3_0"/>
    <junction id=":J3_3_8_0" type="internal" x="460.60" y="390.89" incLanes=":J3_3_2_0 J2_3_J3_3_1 J2_3_J3_3_2" intLanes=":J3_3_4_0 :J3_3_6_0 :J3_3_6_1 :J3_3_c0_0 :J3_3_c1_0"/>
    <junction id=":J3_3_9_0" type="internal" x="462.60" y="384.52" incLanes=":J3_3_3_0" intLanes=":J3_3_6_0 :J3_3_6_1 :J3_3_c0_0 :J3_3_c1_0"/>
    <junction id=":J3_3_10_0" type="internal" x="440.60" y="391.03" incLanes=":J3_3_4_0" intLanes=":J3_3_0_0 :J3_3_0_1 :J3_3_2_0 :J3_3_6_0 :J3_3_6_1 :J3_3_c1_0 :J3_3_c2_0"/>
    <junction id=":J3_3_11_0" type="internal" x="444.52" y="380.60" incLanes=":J3_3_5_0" intLanes=":J3_3_c1_0 :J3_3_c2_0"/>
    <junction id=":J4_1_11_0" type="internal" x="602.20" y="142.60" incLanes=":J4_1_3_0" intLanes=":J4_1_10_0 :J4_1_c0_0 :J4_1_c1_0"/>
    <junction id=":J4_1_12_0" type="internal" x="593.81" y="129.12" incLanes=":J4_1_10_0 J5_1_J4_1_1 J5_1_J4_1_2 J5_1_J4_1_3" intLanes=":J4_1_1_0 :J4_1_1_1 :J4_1_3_0 :J4_1_4_0 :J4_1_4_1 :J4_1_4_2 :J4_1_c0_0 :J4_1_c2_0"/>
    <junction id=":J4_2_16_0" type="internal" x="594.80" y="269.37" incLanes=":J4_2_0_0" intLanes=":J4_2_4_0 :J4_2_4_1 :J4_2_4_2 :J4_2_10_0 :J4_2_c0_0 :J4_2_c3_0"/>
    <junction id=":J4_2_17_0" type="internal" x="599.08" y="270.44" incLanes=":J4_2_2_0 J4_1_J4_2_1" intLanes=":J4_2_4_0 :J4_2_4_1 :J4_2_4_2 :J4_2_7_0 :J4_2_8_0 :J4_2_9_0 :J4_2_12_0 :J4_2_12_1 :J4_2_12_2 :J4_2_15_0 :J4_2_c0_0 :J4_2_c1_0"/>
    <junction id=":J4_2_18_0" type="internal" x="602.20" y="275.80" incLanes=":J4_2_3_0" intLanes=":J4_2_9_0 :J4_2_15_0 :J4_2_c0_0 :J4_2_c1_0"/>
    <junction id=":J4_2_19_0" type="internal" x="605.53" y="260.56" incLanes=":J4_2_7_0 J3_2_J4_2.L_1 J3_2_J4_2.L_2 J3_2_J4_2.L_3" intLanes=":J4_2_1_0 :J4_2_2_0 :J4_2_9_0 :J4_2_10_0 :J4_2_11_0 :J4_2_12_0 :J4_2_12_1 :J4_2_12_2 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_20_0" type="internal" x="605.20" y="250.63" incLanes=":J4_2_8_0" intLanes=":J4_2_2_0 :J4_2_12_0 :J4_2_12_1 :J4_2_12_2 :J4_2_c1_0 :J4_2_c2_0"/>
    <junction id=":J4_2_21_0" type="internal" x="600.92" y="249.56" incLanes=":J4_2_10_0 J4_3_J4_2_1" intLanes=":J4_2_0_0 :J4_2_1_0 :J4_2_4_0 :J4_2_4_1 :J4_2_4_2 :J4_2_7_0 :J4_2_12_0 :J4_2_12_1 :J4_2_12_2 :J4_2_15_0 :J4_2_c2_0 :J4_2_c3_0"/>
    <junction id=":J4_2_22_0" type="internal" x="597.80" y="244.20" incLanes=":J4_2_11_0" intLanes=":J4_2_1_0 :J4_2_7_0 :J4_2_c2_0 :J4_2_c3_0"/>
    <junction id=":J4_2_23_0" type="internal" x="594.47" y="259.44" incLanes=":J4_2_15_0 J5_2_J4_2.L_1 J5_2_J4_2.L_2 J5_2_J4_2.L_3" intLanes=":J4_2_1_0 :J4_2_2_0 :J4_2_3_0 :J4_2_4_0 :J4_2_4_1 :J4_2_4_2 :J4_2_9_0 :J4_2_10_0 :J4_2_c0_0 :J4_2_c3_0"/>
    <junction id=":J4_3_8_0" type="internal" x="605.93" y="390.88" incLanes=":J4_3_2_0 J3_3_J4_3_1 J3_3_J4_3_2" intLanes=":J4_3_4_0 :J4_3_5_0 :J4_3_6_0 :J4_3_6_1 :J4_3_c0_0 :J4_3_c1_0"/>
    <junction id=":J4_3_9_0" type="internal" x="597.76" y="380.60" incLanes=":J4_3_5_0" intLanes=":J4_3_2_0 :J4_3_c1_0 :J4_3_c2_0"/>
    <junction id=":J5_1_9_0" type="internal" x="741.10" y="138.83" incLanes=":J5_1_0_0" intLanes=":J5_1_c0_0 :J5_1_c2_0"/>
    <junction id=":J5_1_10_0" type="internal" x="750.90" y="118.55" incLanes=":J5_1_5_0 J5_2_J5_1_1 J5_2_J5_1_2" intLanes=":J5_1_1_0 :J5_1_1_1 :J5_1_8_0 :J5_1_c1_0 :J5_1_c2_0"/>
    <junction id=":J5_1_10_1" type="internal" x="750.90" y="117.47" incLanes=":J5_1_5_1 J5_2_J5_1_1 J5_2_J5_1_2" intLanes=":J5_1_1_0 :J5_1_1_1 :J5_1_8_0 :J5_1_c1_0 :J5_1_c2_0"/>
    <junction id=":J5_1_11_0" type="internal" x="744.56" y="114.20" incLanes=":J5_1_7_0" intLanes=":J5_1_1_0 :J5_1_1_1 :J5_1_c1_0 :J5_1_c2_0"/>
    <junction id=":J5_1_12_0" type="internal" x="751.14" y="142.60" incLanes=":J5_1_8_0" intLanes=":J5_1_1_0 :J5_1_1_1 :J5_1_3_0 :J5_1_3_1 :J5_1_5_0 :J5_1_5_1 :J5_1_c0_0 :J5_1_c2_0"/>
    <junction id=":J5_2_9_0" type="internal" x="741.10" y="268.83" incLanes=":J5_2_0_0" intLanes=":J5_2_c0_0 :J5_2_c2_0"/>
    <junction id=":J5_2_10_0" type="internal" x="750.90" y="248.55" incLanes=":J5_2_5_0 J5_3_J5_2_1 J5_3_J5_2_2" intLanes=":J5_2_1_0 :J5_2_1_1 :J5_2_8_0 :J5_2_c1_0 :J5_2_c2_0"/>
    <junction id=":J5_2_10_1" type="internal" x="750.90" y="247.47" incLanes=":J5_2_5_1 J5_3_J5_2_1 J5_3_J5_2_2" intLanes=":J5_2_1_0 :J5_2_1_1 :J5_2_8_0 :J5_2_c1_0 :J5_2_c2_0"/>
    <junction id=":J5_2_11_0" type="internal" x="744.56" y="244.20" incLanes=":J5_2_7_0" intLanes=":J5_2_1_0 :J5_2_1_1 :J5_2_c1_0 :J5_2_c2_0"/>
    <junction id=":J5_2_12_0" type="internal" x="751.14" y="272.60" incLanes=":J5_2_8_0" intLanes=":J5_2_1_0 :J5_2_1_1 :J5_2_3_0 :J5_2_3_1 :J5_2_5_0 :J5_2_5_1 :J5_2_c0_0 :J5_2_c2_0"/>
    <junction id=":J5_3_4_0" type="internal" x="741.80" y="385.10" incLanes=":J5_3_2_0" intLanes=":J5_3_c0_0"/>
    <junction id=":J5_3_4_1" type="internal" x="747.46" y="385.10" incLanes=":J5_3_2_1" intLanes=":J5_3_c0_0"/>

    <connection from="J0_0_J0_1" to="J0_1_J1_1" fromLane="1" toLane="1" via=":J0_1_6_0" tl="J0_1" linkIndex="6" dir="r" state="o"/>
    <connection from="J0_0_J0_1" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_7_0" tl="J0_1" linkIndex="7" dir="s" state="o"/>
    <connection from="J0_0_J0_1" to="J0_1_J0_2" fromLane="2" toLane="2" via=":J0_1_7_1" tl="J0_1" linkIndex="8" dir="s" state="o"/>
    <connection from="J0_0_J1_0" to="J1_0_J2_0" fromLane="1" toLane="1" via=":J1_0_5_0" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J2_0" fromLane="2" toLane="2" via=":J1_0_5_1" dir="s" state="M"/>
    <connection from="J0_0_J1_0" to="J1_0_J1_1" fromLane="2" toLane="1" via=":J1_0_7_0" dir="l" state="m"/>
    <connection from="J0_1_J0_0" to="J0_0_J1_0" fromLane="1" toLane="1" via=":J0_0_0_0" dir="l" state="M"/>
    <connection from="J0_1_J0_0" to="J0_0_J1_0" fromLane="2" toLane="2" via=":J0_0_0_1" dir="l" state="M"/>
    <connection from="J0_1_J0_2" to="J0_2_J1_2" fromLane="1" toLane="1" via=":J0_2_6_0" tl="J0_2" linkIndex="6" dir="r" state="o"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_7_0" tl="J0_2" linkIndex="7" dir="s" state="o"/>
    <connection from="J0_1_J0_2" to="J0_2_J0_3" fromLane="2" toLane="2" via=":J0_2_7_1" tl="J0_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J0_1_J1_1" to="J0_1_J1_1.L" fromLane="1" toLane="1" via=":J0_1_J1_1_bay_0_0" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to="J0_1_J1_1.L" fromLane="2" toLane="2" via=":J0_1_J1_1_bay_0_1" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to="J0_1_J1_1.L" fromLane="3" toLane="3" via=":J0_1_J1_1_bay_0_2" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to="J0_1_J1_1.L" fromLane="3" toLane="4" via=":J0_1_J1_1_bay_0_3" dir="s" state="M"/>
    <connection from="J0_1_J1_1.L" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_11_0" tl="J1_1" linkIndex="11" dir="r" state="o"/>
    <connection from="J0_1_J1_1.L" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_12_0" tl="J1_1" linkIndex="12" dir="s" state="o"/>
    <connection from="J0_1_J1_1.L" to="J1_1_J2_1" fromLane="2" toLane="2" via=":J1_1_12_1" tl="J1_1" linkIndex="13" dir="s" state="o"/>
    <connection from="J0_1_J1_1.L" to="J1_1_J2_1" fromLane="3" toLane="3" via=":J1_1_12_2" tl="J1_1" linkIndex="14" dir="s" state="o"/>
    <connection from="J0_1_J1_1.L" to="J1_1_J1_2" fromLane="4" toLane="1" via=":J1_1_15_0" tl="J1_1" linkIndex="15" dir="l" state="o"/>
    <connection from="J0_2_J0_1" to="J0_2_J0_1.L" fromLane="1" toLane="1" via=":J0_2_J0_1_bay_0_0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_2_J0_1.L" fromLane="2" toLane="2" via=":J0_2_J0_1_bay_0_1" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to="J0_2_J0_1.L" fromLane="2" toLane="3" via=":J0_2_J0_1_bay_0_2" dir="s" state="M"/>
    <connection from="J0_2_J0_1.L" to="J0_1_J0_0" fromLane="1" toLane="1" via=":J0_1_0_0" tl="J0_1" linkIndex="0" dir="s" state="o"/>
    <connection from="J0_2_J0_1.L" to="J0_1_J0_0" fromLane="2" toLane="2" via=":J0_1_0_1" tl="J0_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J0_2_J0_1.L" to="J0_1_J1_1" fromLane="3" toLane="2" via=":J0_1_2_0" tl="J0_1" linkIndex="2" dir="l" state="o"/>
    <connection from="J0_2_J0_1.L" to="J0_1_J1_1" fromLane="3" toLane="3" via=":J0_1_2_1" tl="J0_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_3" fromLane="1" toLane="1" via=":J0_3_2_0" dir="r" state="m"/>
    <connection from="J0_2_J0_3" to="J0_3_J1_3" fromLane="2" toLane="2" via=":J0_3_2_1" dir="r" state="m"/>
    <connection from="J0_2_J1_2" to="J1_2_J1_1" fromLane="1" toLane="1" via=":J1_2_7_0" dir="r" state="m"/>
    <connection from="J0_2_J1_2" to="J1_2_J2_2" fromLane="1" toLane="1" via=":J1_2_8_0" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J1_2_J2_2" fromLane="2" toLane="2" via=":J1_2_8_1" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to="J1_2_J2_2" fromLane="3" toLane="3" via=":J1_2_8_2" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="1" toLane="1" via=":J0_3_J0_2_bay_0_0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="2" toLane="2" via=":J0_3_J0_2_bay_0_1" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to="J0_3_J0_2.L" fromLane="2" toLane="3" via=":J0_3_J0_2_bay_0_2" dir="s" state="M"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J0_1" fromLane="1" toLane="1" via=":J0_2_0_0" tl="J0_2" linkIndex="0" dir="s" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J0_1" fromLane="2" toLane="2" via=":J0_2_0_1" tl="J0_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J1_2" fromLane="3" toLane="2" via=":J0_2_2_0" tl="J0_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J0_3_J0_2.L" to="J0_2_J1_2" fromLane="3" toLane="3" via=":J0_2_2_1" tl="J0_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J0_3_J1_3" to="J1_3_J2_3" fromLane="1" toLane="1" via=":J1_3_2_0" dir="s" state="M"/>
    <connection from="J0_3_J1_3" to="J1_3_J2_3" fromLane="2" toLane="2" via=":J1_3_2_1" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to="J0_0_J0_1" fromLane="1" toLane="1" via=":J0_0_2_0" dir="r" state="m"/>
    <connection from="J1_0_J0_0" to="J0_0_J0_1" fromLane="2" toLane="2" via=":J0_0_2_1" dir="r" state="m"/>
    <connection from="J1_0_J1_1" to="J1_1_J2_1" fromLane="1" toLane="1" via=":J1_1_8_0" tl="J1_1" linkIndex="8" dir="r" state="o"/>
    <connection from="J1_0_J1_1" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_9_0" tl="J1_1" linkIndex="9" dir="s" state="o"/>
    <connection from="J1_0_J1_1" to="J1_1_J0_1" fromLane="1" toLane="3" via=":J1_1_10_0" tl="J1_1" linkIndex="10" dir="l" state="o"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="1" toLane="1" via=":J1_0_J2_0_bay_0_0" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="2" toLane="2" via=":J1_0_J2_0_bay_0_1" dir="s" state="M"/>
    <connection from="J1_0_J2_0" to="J1_0_J2_0.L" fromLane="2" toLane="3" via=":J1_0_J2_0_bay_0_2" dir="s" state="M"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J3_0" fromLane="1" toLane="1" via=":J2_0_5_0" tl="J2_0" linkIndex="5" dir="s" state="o"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J3_0" fromLane="2" toLane="2" via=":J2_0_5_1" tl="J2_0" linkIndex="6" dir="s" state="o"/>
    <connection from="J1_0_J2_0.L" to="J2_0_J2_1" fromLane="3" toLane="2" via=":J2_0_7_0" tl="J2_0" linkIndex="7" dir="l" state="o"/>
    <connection from="J1_1_J0_1" to="J1_1_J0_1.L" fromLane="1" toLane="1" via=":J1_1_J0_1_bay_0_0" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to="J1_1_J0_1.L" fromLane="2" toLane="2" via=":J1_1_J0_1_bay_0_1" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to="J1_1_J0_1.L" fromLane="3" toLane="3" via=":J1_1_J0_1_bay_0_2" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to="J1_1_J0_1.L" fromLane="3" toLane="4" via=":J1_1_J0_1_bay_0_3" dir="s" state="M"/>
    <connection from="J1_1_J0_1.L" to="J0_1_J0_2" fromLane="1" toLane="1" via=":J0_1_4_0" tl="J0_1" linkIndex="4" dir="r" state="o"/>
    <connection from="J1_1_J0_1.L" to="J0_1_J0_0" fromLane="4" toLane="2" via=":J0_1_5_0" tl="J0_1" linkIndex="5" dir="l" state="o"/>
    <connection from="J1_1_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_0_0" dir="r" state="s"/>
    <connection from="J1_1_J1_0" to="J1_0_J2_0" fromLane="1" toLane="2" via=":J1_0_1_0" dir="l" state="s"/>
    <connection from="J1_1_J1_2" to="J1_2_J2_2" fromLane="1" toLane="1" via=":J1_2_4_0" dir="r" state="s"/>
    <connection from="J1_1_J1_2" to="J1_2_J0_2" fromLane="1" toLane="2" via=":J1_2_5_0" dir="l" state="s"/>
    <connection from="J1_1_J1_2" to="J1_2_J0_2" fromLane="1" toLane="3" via=":J1_2_5_1" dir="l" state="s"/>
    <connection from="J1_1_J2_1" to="J1_1_J2_1.L" fromLane="1" toLane="1" via=":J1_1_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to="J1_1_J2_1.L" fromLane="2" toLane="2" via=":J1_1_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to="J1_1_J2_1.L" fromLane="3" toLane="3" via=":J1_1_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to="J1_1_J2_1.L" fromLane="3" toLane="4" via=":J1_1_J2_1_bay_0_3" dir="s" state="M"/>
    <connection from="J1_1_J2_1.L" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_15_0" tl="J2_1" linkIndex="15" dir="r" state="o"/>
    <connection from="J1_1_J2_1.L" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_16_0" tl="J2_1" linkIndex="16" dir="s" state="o"/>
    <connection from="J1_1_J2_1.L" to="J2_1_J3_1" fromLane="2" toLane="2" via=":J2_1_16_1" tl="J2_1" linkIndex="17" dir="s" state="o"/>
    <connection from="J1_1_J2_1.L" to="J2_1_J3_1" fromLane="3" toLane="3" via=":J2_1_16_2" tl="J2_1" linkIndex="18" dir="s" state="o"/>
    <connection from="J1_1_J2_1.L" to="J2_1_J2_2" fromLane="4" toLane="2" via=":J2_1_19_0" tl="J2_1" linkIndex="19" dir="l" state="o"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="1" toLane="1" via=":J1_2_J0_2_bay_0_0" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="2" toLane="2" via=":J1_2_J0_2_bay_0_1" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="3" toLane="3" via=":J1_2_J0_2_bay_0_2" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to="J1_2_J0_2.L" fromLane="3" toLane="4" via=":J1_2_J0_2_bay_0_3" dir="s" state="M"/>
    <connection from="J1_2_J0_2.L" to="J0_2_J0_3" fromLane="1" toLane="1" via=":J0_2_4_0" tl="J0_2" linkIndex="4" dir="r" state="o"/>
    <connection from="J1_2_J0_2.L" to="J0_2_J0_1" fromLane="4" toLane="2" via=":J0_2_5_0" tl="J0_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J1_2_J1_1" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_0_0" tl="J1_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J1_2_J1_1" to="J1_1_J1_0" fromLane="1" toLane="1" via=":J1_1_1_0" tl="J1_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J1_2_J1_1" to="J1_1_J2_1" fromLane="1" toLane="3" via=":J1_1_2_0" tl="J1_1" linkIndex="2" dir="l" state="o"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="1" toLane="1" via=":J1_2_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="2" toLane="2" via=":J1_2_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="3" toLane="3" via=":J1_2_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to="J1_2_J2_2.L" fromLane="3" toLane="4" via=":J1_2_J2_2_bay_0_3" dir="s" state="M"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_15_0" tl="J2_2" linkIndex="15" dir="r" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_16_0" tl="J2_2" linkIndex="16" dir="s" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J3_2" fromLane="2" toLane="2" via=":J2_2_16_1" tl="J2_2" linkIndex="17" dir="s" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J3_2" fromLane="3" toLane="3" via=":J2_2_16_2" tl="J2_2" linkIndex="18" dir="s" state="o"/>
    <connection from="J1_2_J2_2.L" to="J2_2_J2_3" fromLane="4" toLane="2" via=":J2_2_19_0" tl="J2_2" linkIndex="19" dir="l" state="o"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_2" fromLane="1" toLane="1" via=":J0_3_0_0" dir="l" state="M"/>
    <connection from="J1_3_J0_3" to="J0_3_J0_2" fromLane="2" toLane="2" via=":J0_3_0_1" dir="l" state="M"/>
    <connection from="J1_3_J2_3" to="J2_3_J2_2" fromLane="1" toLane="1" via=":J2_3_5_0" tl="J2_3" linkIndex="5" dir="r" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_6_0" tl="J2_3" linkIndex="6" dir="s" state="o"/>
    <connection from="J1_3_J2_3" to="J2_3_J3_3" fromLane="2" toLane="2" via=":J2_3_6_1" tl="J2_3" linkIndex="7" dir="s" state="o"/>
    <connection from="J2_0_J1_0" to="J1_0_J1_1" fromLane="1" toLane="1" via=":J1_0_2_0" dir="r" state="m"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_0" fromLane="1" toLane="1" via=":J1_0_3_0" dir="s" state="M"/>
    <connection from="J2_0_J1_0" to="J1_0_J0_0" fromLane="2" toLane="2" via=":J1_0_3_1" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="1" toLane="1" via=":J2_0_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="2" toLane="2" via=":J2_0_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_0_J2_1" to="J2_0_J2_1.L" fromLane="2" toLane="3" via=":J2_0_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J3_1" fromLane="1" toLane="1" via=":J2_1_10_0" tl="J2_1" linkIndex="10" dir="r" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_11_0" tl="J2_1" linkIndex="11" dir="s" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J2_2" fromLane="2" toLane="2" via=":J2_1_11_1" tl="J2_1" linkIndex="12" dir="s" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J1_1" fromLane="3" toLane="2" via=":J2_1_13_0" tl="J2_1" linkIndex="13" dir="l" state="o"/>
    <connection from="J2_0_J2_1.L" to="J2_1_J1_1" fromLane="3" toLane="3" via=":J2_1_13_1" tl="J2_1" linkIndex="14" dir="l" state="o"/>
    <connection from="J2_0_J3_0" to="J2_0_J3_0.L" fromLane="1" toLane="1" via=":J2_0_J3_0_bay_0_0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to="J2_0_J3_0.L" fromLane="2" toLane="2" via=":J2_0_J3_0_bay_0_1" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to="J2_0_J3_0.L" fromLane="2" toLane="3" via=":J2_0_J3_0_bay_0_2" dir="s" state="M"/>
    <connection from="J2_0_J3_0.L" to="J3_0_J4_0" fromLane="1" toLane="1" via=":J3_0_5_0" tl="J3_0" linkIndex="5" dir="s" state="o"/>
    <connection from="J2_0_J3_0.L" to="J3_0_J4_0" fromLane="2" toLane="2" via=":J3_0_5_1" tl="J3_0" linkIndex="6" dir="s" state="o"/>
    <connection from="J2_0_J3_0.L" to="J3_0_J3_1" fromLane="3" toLane="2" via=":J3_0_7_0" tl="J3_0" linkIndex="7" dir="l" state="o"/>
    <connection from="J2_1_J1_1" to="J2_1_J1_1.L" fromLane="1" toLane="1" via=":J2_1_J1_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to="J2_1_J1_1.L" fromLane="2" toLane="2" via=":J2_1_J1_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to="J2_1_J1_1.L" fromLane="3" toLane="3" via=":J2_1_J1_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to="J2_1_J1_1.L" fromLane="3" toLane="4" via=":J2_1_J1_1_bay_0_3" dir="s" state="M"/>
    <connection from="J2_1_J1_1.L" to="J1_1_J1_2" fromLane="1" toLane="1" via=":J1_1_3_0" tl="J1_1" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_1_J1_1.L" to="J1_1_J0_1" fromLane="1" toLane="1" via=":J1_1_4_0" tl="J1_1" linkIndex="4" dir="s" state="o"/>
    <connection from="J2_1_J1_1.L" to="J1_1_J0_1" fromLane="2" toLane="2" via=":J1_1_4_1" tl="J1_1" linkIndex="5" dir="s" state="o"/>
    <connection from="J2_1_J1_1.L" to="J1_1_J0_1" fromLane="3" toLane="3" via=":J1_1_4_2" tl="J1_1" linkIndex="6" dir="s" state="o"/>
    <connection from="J2_1_J1_1.L" to="J1_1_J1_0" fromLane="4" toLane="1" via=":J1_1_7_0" tl="J1_1" linkIndex="7" dir="l" state="o"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="1" toLane="1" via=":J2_1_J2_0_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="2" toLane="2" via=":J2_1_J2_0_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to="J2_1_J2_0.L" fromLane="2" toLane="3" via=":J2_1_J2_0_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J2_0.L" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_0_0" tl="J2_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_1_J2_0.L" to="J2_0_J3_0" fromLane="3" toLane="2" via=":J2_0_1_0" tl="J2_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J2_1_J2_2" to="J2_1_J2_2.L" fromLane="1" toLane="1" via=":J2_1_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to="J2_1_J2_2.L" fromLane="2" toLane="2" via=":J2_1_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to="J2_1_J2_2.L" fromLane="2" toLane="3" via=":J2_1_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J3_2" fromLane="1" toLane="1" via=":J2_2_10_0" tl="J2_2" linkIndex="10" dir="r" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J2_3" fromLane="1" toLane="1" via=":J2_2_11_0" tl="J2_2" linkIndex="11" dir="s" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J2_3" fromLane="2" toLane="2" via=":J2_2_11_1" tl="J2_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J1_2" fromLane="3" toLane="2" via=":J2_2_13_0" tl="J2_2" linkIndex="13" dir="l" state="o"/>
    <connection from="J2_1_J2_2.L" to="J2_2_J1_2" fromLane="3" toLane="3" via=":J2_2_13_1" tl="J2_2" linkIndex="14" dir="l" state="o"/>
    <connection from="J2_1_J3_1" to="J2_1_J3_1.L" fromLane="1" toLane="1" via=":J2_1_J3_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to="J2_1_J3_1.L" fromLane="2" toLane="2" via=":J2_1_J3_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to="J2_1_J3_1.L" fromLane="3" toLane="3" via=":J2_1_J3_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to="J2_1_J3_1.L" fromLane="3" toLane="4" via=":J2_1_J3_1_bay_0_3" dir="s" state="M"/>
    <connection from="J2_1_J3_1.L" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_15_0" tl="J3_1" linkIndex="15" dir="r" state="o"/>
    <connection from="J2_1_J3_1.L" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_16_0" tl="J3_1" linkIndex="16" dir="s" state="o"/>
    <connection from="J2_1_J3_1.L" to="J3_1_J4_1" fromLane="2" toLane="2" via=":J3_1_16_1" tl="J3_1" linkIndex="17" dir="s" state="o"/>
    <connection from="J2_1_J3_1.L" to="J3_1_J4_1" fromLane="3" toLane="3" via=":J3_1_16_2" tl="J3_1" linkIndex="18" dir="s" state="o"/>
    <connection from="J2_1_J3_1.L" to="J3_1_J3_2" fromLane="4" toLane="2" via=":J3_1_19_0" tl="J3_1" linkIndex="19" dir="l" state="o"/>
    <connection from="J2_2_J1_2" to="J1_2_J0_2" fromLane="1" toLane="1" via=":J1_2_0_0" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to="J1_2_J0_2" fromLane="2" toLane="2" via=":J1_2_0_1" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to="J1_2_J0_2" fromLane="3" toLane="3" via=":J1_2_0_2" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to="J1_2_J1_1" fromLane="3" toLane="1" via=":J1_2_3_0" dir="l" state="m"/>
    <connection from="J2_2_J2_1" to="J2_2_J2_1.L" fromLane="1" toLane="1" via=":J2_2_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to="J2_2_J2_1.L" fromLane="2" toLane="2" via=":J2_2_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to="J2_2_J2_1.L" fromLane="2" toLane="3" via=":J2_2_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_0_0" tl="J2_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J2_0" fromLane="1" toLane="1" via=":J2_1_1_0" tl="J2_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J2_0" fromLane="2" toLane="2" via=":J2_1_1_1" tl="J2_1" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J3_1" fromLane="3" toLane="2" via=":J2_1_3_0" tl="J2_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_2_J2_1.L" to="J2_1_J3_1" fromLane="3" toLane="3" via=":J2_1_3_1" tl="J2_1" linkIndex="4" dir="l" state="o"/>
    <connection from="J2_2_J2_3" to="J2_2_J2_3.L" fromLane="1" toLane="1" via=":J2_2_J2_3_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to="J2_2_J2_3.L" fromLane="2" toLane="2" via=":J2_2_J2_3_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to="J2_2_J2_3.L" fromLane="2" toLane="3" via=":J2_2_J2_3_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J2_3.L" to="J2_3_J3_3" fromLane="1" toLane="1" via=":J2_3_3_0" tl="J2_3" linkIndex="3" dir="r" state="o"/>
    <connection from="J2_2_J2_3.L" to="J2_3_J1_3" fromLane="3" toLane="2" via=":J2_3_4_0" tl="J2_3" linkIndex="4" dir="l" state="o"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="1" toLane="1" via=":J2_2_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="2" toLane="2" via=":J2_2_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="3" toLane="3" via=":J2_2_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to="J2_2_J3_2.L" fromLane="3" toLane="4" via=":J2_2_J3_2_bay_0_3" dir="s" state="M"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_15_0" tl="J3_2" linkIndex="15" dir="r" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_16_0" tl="J3_2" linkIndex="16" dir="s" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J4_2" fromLane="2" toLane="2" via=":J3_2_16_1" tl="J3_2" linkIndex="17" dir="s" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J4_2" fromLane="3" toLane="3" via=":J3_2_16_2" tl="J3_2" linkIndex="18" dir="s" state="o"/>
    <connection from="J2_2_J3_2.L" to="J3_2_J3_3" fromLane="4" toLane="2" via=":J3_2_19_0" tl="J3_2" linkIndex="19" dir="l" state="o"/>
    <connection from="J2_3_J1_3" to="J1_3_J0_3" fromLane="1" toLane="1" via=":J1_3_0_0" dir="s" state="M"/>
    <connection from="J2_3_J1_3" to="J1_3_J0_3" fromLane="2" toLane="2" via=":J1_3_0_1" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to="J2_3_J2_2.L" fromLane="1" toLane="1" via=":J2_3_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to="J2_3_J2_2.L" fromLane="2" toLane="2" via=":J2_3_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to="J2_3_J2_2.L" fromLane="2" toLane="3" via=":J2_3_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J1_2" fromLane="1" toLane="1" via=":J2_2_0_0" tl="J2_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J2_1" fromLane="1" toLane="1" via=":J2_2_1_0" tl="J2_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J2_1" fromLane="2" toLane="2" via=":J2_2_1_1" tl="J2_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J3_2" fromLane="3" toLane="2" via=":J2_2_3_0" tl="J2_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J2_3_J2_2.L" to="J2_2_J3_2" fromLane="3" toLane="3" via=":J2_2_3_1" tl="J2_2" linkIndex="4" dir="l" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J3_2" fromLane="1" toLane="1" via=":J3_3_5_0" tl="J3_3" linkIndex="5" dir="r" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_6_0" tl="J3_3" linkIndex="6" dir="s" state="o"/>
    <connection from="J2_3_J3_3" to="J3_3_J4_3" fromLane="2" toLane="2" via=":J3_3_6_1" tl="J3_3" linkIndex="7" dir="s" state="o"/>
    <connection from="J3_0_J2_0" to="J2_0_J2_1" fromLane="1" toLane="1" via=":J2_0_2_0" tl="J2_0" linkIndex="2" dir="r" state="o"/>
    <connection from="J3_0_J2_0" to="J2_0_J1_0" fromLane="1" toLane="1" via=":J2_0_3_0" tl="J2_0" linkIndex="3" dir="s" state="o"/>
    <connection from="J3_0_J2_0" to="J2_0_J1_0" fromLane="2" toLane="2" via=":J2_0_3_1" tl="J2_0" linkIndex="4" dir="s" state="o"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="1" toLane="1" via=":J3_0_J3_1_bay_0_0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="2" toLane="2" via=":J3_0_J3_1_bay_0_1" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to="J3_0_J3_1.L" fromLane="2" toLane="3" via=":J3_0_J3_1_bay_0_2" dir="s" state="M"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J4_1" fromLane="1" toLane="1" via=":J3_1_10_0" tl="J3_1" linkIndex="10" dir="r" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_11_0" tl="J3_1" linkIndex="11" dir="s" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J3_2" fromLane="2" toLane="2" via=":J3_1_11_1" tl="J3_1" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J2_1" fromLane="3" toLane="2" via=":J3_1_13_0" tl="J3_1" linkIndex="13" dir="l" state="o"/>
    <connection from="J3_0_J3_1.L" to="J3_1_J2_1" fromLane="3" toLane="3" via=":J3_1_13_1" tl="J3_1" linkIndex="14" dir="l" state="o"/>
    <connection from="J3_0_J4_0" to="J4_0_J5_0" fromLane="1" toLane="1" via=":J4_0_2_0" dir="s" state="M"/>
    <connection from="J3_0_J4_0" to="J4_0_J5_0" fromLane="2" toLane="2" via=":J4_0_2_1" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to="J3_1_J2_1.L" fromLane="1" toLane="1" via=":J3_1_J2_1_bay_0_0" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to="J3_1_J2_1.L" fromLane="2" toLane="2" via=":J3_1_J2_1_bay_0_1" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to="J3_1_J2_1.L" fromLane="3" toLane="3" via=":J3_1_J2_1_bay_0_2" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to="J3_1_J2_1.L" fromLane="3" toLane="4" via=":J3_1_J2_1_bay_0_3" dir="s" state="M"/>
    <connection from="J3_1_J2_1.L" to="J2_1_J2_2" fromLane="1" toLane="1" via=":J2_1_5_0" tl="J2_1" linkIndex="5" dir="r" state="o"/>
    <connection from="J3_1_J2_1.L" to="J2_1_J1_1" fromLane="1" toLane="1" via=":J2_1_6_0" tl="J2_1" linkIndex="6" dir="s" state="o"/>
    <connection from="J3_1_J2_1.L" to="J2_1_J1_1" fromLane="2" toLane="2" via=":J2_1_6_1" tl="J2_1" linkIndex="7" dir="s" state="o"/>
    <connection from="J3_1_J2_1.L" to="J2_1_J1_1" fromLane="3" toLane="3" via=":J2_1_6_2" tl="J2_1" linkIndex="8" dir="s" state="o"/>
    <connection from="J3_1_J2_1.L" to="J2_1_J2_0" fromLane="4" toLane="2" via=":J2_1_9_0" tl="J2_1" linkIndex="9" dir="l" state="o"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="1" toLane="1" via=":J3_1_J3_0_bay_0_0" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="2" toLane="2" via=":J3_1_J3_0_bay_0_1" dir="s" state="M"/>
    <connection from="J3_1_J3_0" to="J3_1_J3_0.L" fromLane="2" toLane="3" via=":J3_1_J3_0_bay_0_2" dir="s" state="M"/>
    <connection from="J3_1_J3_0.L" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_0_0" tl="J3_0" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_1_J3_0.L" to="J3_0_J4_0" fromLane="3" toLane="2" via=":J3_0_1_0" tl="J3_0" linkIndex="1" dir="l" state="o"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="1" toLane="1" via=":J3_1_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="2" toLane="2" via=":J3_1_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_1_J3_2" to="J3_1_J3_2.L" fromLane="2" toLane="3" via=":J3_1_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J4_2" fromLane="1" toLane="1" via=":J3_2_10_0" tl="J3_2" linkIndex="10" dir="r" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_11_0" tl="J3_2" linkIndex="11" dir="s" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J3_3" fromLane="2" toLane="2" via=":J3_2_11_1" tl="J3_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J2_2" fromLane="3" toLane="2" via=":J3_2_13_0" tl="J3_2" linkIndex="13" dir="l" state="o"/>
    <connection from="J3_1_J3_2.L" to="J3_2_J2_2" fromLane="3" toLane="3" via=":J3_2_13_1" tl="J3_2" linkIndex="14" dir="l" state="o"/>
    <connection from="J3_1_J4_1" to="J4_1_J5_1" fromLane="1" toLane="1" via=":J4_1_7_0" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to="J4_1_J5_1" fromLane="2" toLane="2" via=":J4_1_7_1" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to="J4_1_J5_1" fromLane="3" toLane="3" via=":J4_1_7_2" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to="J4_1_J4_2" fromLane="3" toLane="1" via=":J4_1_10_0" dir="l" state="m"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="1" toLane="1" via=":J3_2_J2_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="2" toLane="2" via=":J3_2_J2_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="3" toLane="3" via=":J3_2_J2_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J2_2" to="J3_2_J2_2.L" fromLane="3" toLane="4" via=":J3_2_J2_2_bay_0_3" dir="s" state="M"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J2_3" fromLane="1" toLane="1" via=":J2_2_5_0" tl="J2_2" linkIndex="5" dir="r" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J1_2" fromLane="1" toLane="1" via=":J2_2_6_0" tl="J2_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J1_2" fromLane="2" toLane="2" via=":J2_2_6_1" tl="J2_2" linkIndex="7" dir="s" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J1_2" fromLane="3" toLane="3" via=":J2_2_6_2" tl="J2_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J3_2_J2_2.L" to="J2_2_J2_1" fromLane="4" toLane="2" via=":J2_2_9_0" tl="J2_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="1" toLane="1" via=":J3_2_J3_1_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="2" toLane="2" via=":J3_2_J3_1_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J3_1" to="J3_2_J3_1.L" fromLane="2" toLane="3" via=":J3_2_J3_1_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_0_0" tl="J3_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J3_0" fromLane="1" toLane="1" via=":J3_1_1_0" tl="J3_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J3_0" fromLane="2" toLane="2" via=":J3_1_1_1" tl="J3_1" linkIndex="2" dir="s" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J4_1" fromLane="3" toLane="2" via=":J3_1_3_0" tl="J3_1" linkIndex="3" dir="l" state="o"/>
    <connection from="J3_2_J3_1.L" to="J3_1_J4_1" fromLane="3" toLane="3" via=":J3_1_3_1" tl="J3_1" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="1" toLane="1" via=":J3_2_J3_3_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="2" toLane="2" via=":J3_2_J3_3_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J3_3" to="J3_2_J3_3.L" fromLane="2" toLane="3" via=":J3_2_J3_3_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J4_3" fromLane="1" toLane="1" via=":J3_3_3_0" tl="J3_3" linkIndex="3" dir="r" state="o"/>
    <connection from="J3_2_J3_3.L" to="J3_3_J2_3" fromLane="3" toLane="2" via=":J3_3_4_0" tl="J3_3" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="1" toLane="1" via=":J3_2_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="2" toLane="2" via=":J3_2_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="3" toLane="3" via=":J3_2_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_2_J4_2" to="J3_2_J4_2.L" fromLane="3" toLane="4" via=":J3_2_J4_2_bay_0_3" dir="s" state="M"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_11_0" tl="J4_2" linkIndex="11" dir="r" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J5_2" fromLane="1" toLane="1" via=":J4_2_12_0" tl="J4_2" linkIndex="12" dir="s" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J5_2" fromLane="2" toLane="2" via=":J4_2_12_1" tl="J4_2" linkIndex="13" dir="s" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J5_2" fromLane="3" toLane="3" via=":J4_2_12_2" tl="J4_2" linkIndex="14" dir="s" state="o"/>
    <connection from="J3_2_J4_2.L" to="J4_2_J4_3" fromLane="4" toLane="1" via=":J4_2_15_0" tl="J4_2" linkIndex="15" dir="l" state="o"/>
    <connection from="J3_3_J2_3" to="J3_3_J2_3.L" fromLane="1" toLane="1" via=":J3_3_J2_3_bay_0_0" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to="J3_3_J2_3.L" fromLane="2" toLane="2" via=":J3_3_J2_3_bay_0_1" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to="J3_3_J2_3.L" fromLane="2" toLane="3" via=":J3_3_J2_3_bay_0_2" dir="s" state="M"/>
    <connection from="J3_3_J2_3.L" to="J2_3_J1_3" fromLane="1" toLane="1" via=":J2_3_0_0" tl="J2_3" linkIndex="0" dir="s" state="o"/>
    <connection from="J3_3_J2_3.L" to="J2_3_J1_3" fromLane="2" toLane="2" via=":J2_3_0_1" tl="J2_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_3_J2_3.L" to="J2_3_J2_2" fromLane="3" toLane="2" via=":J2_3_2_0" tl="J2_3" linkIndex="2" dir="l" state="o"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="1" toLane="1" via=":J3_3_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="2" toLane="2" via=":J3_3_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to="J3_3_J3_2.L" fromLane="2" toLane="3" via=":J3_3_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_0_0" tl="J3_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J3_1" fromLane="1" toLane="1" via=":J3_2_1_0" tl="J3_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J3_1" fromLane="2" toLane="2" via=":J3_2_1_1" tl="J3_2" linkIndex="2" dir="s" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J4_2" fromLane="3" toLane="2" via=":J3_2_3_0" tl="J3_2" linkIndex="3" dir="l" state="o"/>
    <connection from="J3_3_J3_2.L" to="J3_2_J4_2" fromLane="3" toLane="3" via=":J3_2_3_1" tl="J3_2" linkIndex="4" dir="l" state="o"/>
    <connection from="J3_3_J4_3" to="J4_3_J4_2" fromLane="1" toLane="1" via=":J4_3_5_0" dir="r" state="m"/>
    <connection from="J3_3_J4_3" to="J4_3_J5_3" fromLane="1" toLane="1" via=":J4_3_6_0" dir="s" state="M"/>
    <connection from="J3_3_J4_3" to="J4_3_J5_3" fromLane="2" toLane="2" via=":J4_3_6_1" dir="s" state="M"/>
    <connection from="J4_0_J3_0" to="J3_0_J3_1" fromLane="1" toLane="1" via=":J3_0_2_0" tl="J3_0" linkIndex="2" dir="r" state="o"/>
    <connection from="J4_0_J3_0" to="J3_0_J2_0" fromLane="1" toLane="1" via=":J3_0_3_0" tl="J3_0" linkIndex="3" dir="s" state="o"/>
    <connection from="J4_0_J3_0" to="J3_0_J2_0" fromLane="2" toLane="2" via=":J3_0_3_1" tl="J3_0" linkIndex="4" dir="s" state="o"/>
    <connection from="J4_0_J5_0" to="J5_0_J5_1" fromLane="1" toLane="1" via=":J5_0_2_0" dir="l" state="m"/>
    <connection from="J4_0_J5_0" to="J5_0_J5_1" fromLane="2" toLane="2" via=":J5_0_2_1" dir="l" state="m"/>
    <connection from="J4_1_J3_1" to="J4_1_J3_1.L" fromLane="1" toLane="1" via=":J4_1_J3_1_bay_0_0" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to="J4_1_J3_1.L" fromLane="2" toLane="2" via=":J4_1_J3_1_bay_0_1" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to="J4_1_J3_1.L" fromLane="3" toLane="3" via=":J4_1_J3_1_bay_0_2" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to="J4_1_J3_1.L" fromLane="3" toLane="4" via=":J4_1_J3_1_bay_0_3" dir="s" state="M"/>
    <connection from="J4_1_J3_1.L" to="J3_1_J3_2" fromLane="1" toLane="1" via=":J3_1_5_0" tl="J3_1" linkIndex="5" dir="r" state="o"/>
    <connection from="J4_1_J3_1.L" to="J3_1_J2_1" fromLane="1" toLane="1" via=":J3_1_6_0" tl="J3_1" linkIndex="6" dir="s" state="o"/>
    <connection from="J4_1_J3_1.L" to="J3_1_J2_1" fromLane="2" toLane="2" via=":J3_1_6_1" tl="J3_1" linkIndex="7" dir="s" state="o"/>
    <connection from="J4_1_J3_1.L" to="J3_1_J2_1" fromLane="3" toLane="3" via=":J3_1_6_2" tl="J3_1" linkIndex="8" dir="s" state="o"/>
    <connection from="J4_1_J3_1.L" to="J3_1_J3_0" fromLane="4" toLane="2" via=":J3_1_9_0" tl="J3_1" linkIndex="9" dir="l" state="o"/>
    <connection from="J4_1_J4_2" to="J4_2_J5_2" fromLane="1" toLane="1" via=":J4_2_8_0" tl="J4_2" linkIndex="8" dir="r" state="o"/>
    <connection from="J4_1_J4_2" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_9_0" tl="J4_2" linkIndex="9" dir="s" state="o"/>
    <connection from="J4_1_J4_2" to="J4_2_J3_2" fromLane="1" toLane="3" via=":J4_2_10_0" tl="J4_2" linkIndex="10" dir="l" state="o"/>
    <connection from="J4_1_J5_1" to="J4_1_J5_1.L" fromLane="1" toLane="1" via=":J4_1_J5_1_bay_0_0" dir="s" state="M"/>
    <connection from="J4_1_J5_1" to="J4_1_J5_1.L" fromLane="2" toLane="2" via=":J4_1_J5_1_bay_0_1" dir="s" state="M"/>
    <connection from="J4_1_J5_1" to="J4_1_J5_1.L" fromLane="3" toLane="3" via=":J4_1_J5_1_bay_0_2" dir="s" state="M"/>
    <connection from="J4_1_J5_1" to="J4_1_J5_1.L" fromLane="3" toLane="4" via=":J4_1_J5_1_bay_0_3" dir="s" state="M"/>
    <connection from="J4_1_J5_1.L" to="J5_1_J5_0" fromLane="1" toLane="1" via=":J5_1_7_0" tl="J5_1" linkIndex="7" dir="r" state="o"/>
    <connection from="J4_1_J5_1.L" to="J5_1_J5_2" fromLane="4" toLane="2" via=":J5_1_8_0" tl="J5_1" linkIndex="8" dir="l" state="o"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="1" toLane="1" via=":J4_2_J3_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="2" toLane="2" via=":J4_2_J3_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="3" toLane="3" via=":J4_2_J3_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to="J4_2_J3_2.L" fromLane="3" toLane="4" via=":J4_2_J3_2_bay_0_3" dir="s" state="M"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_3" fromLane="1" toLane="1" via=":J3_2_5_0" tl="J3_2" linkIndex="5" dir="r" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J2_2" fromLane="1" toLane="1" via=":J3_2_6_0" tl="J3_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J2_2" fromLane="2" toLane="2" via=":J3_2_6_1" tl="J3_2" linkIndex="7" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J2_2" fromLane="3" toLane="3" via=":J3_2_6_2" tl="J3_2" linkIndex="8" dir="s" state="o"/>
    <connection from="J4_2_J3_2.L" to="J3_2_J3_1" fromLane="4" toLane="2" via=":J3_2_9_0" tl="J3_2" linkIndex="9" dir="l" state="o"/>
    <connection from="J4_2_J4_1" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_0_0" dir="r" state="s"/>
    <connection from="J4_2_J4_1" to="J4_1_J5_1" fromLane="1" toLane="2" via=":J4_1_1_0" dir="l" state="s"/>
    <connection from="J4_2_J4_1" to="J4_1_J5_1" fromLane="1" toLane="3" via=":J4_1_1_1" dir="l" state="s"/>
    <connection from="J4_2_J4_3" to="J4_3_J5_3" fromLane="1" toLane="1" via=":J4_3_3_0" dir="r" state="s"/>
    <connection from="J4_2_J4_3" to="J4_3_J3_3" fromLane="1" toLane="2" via=":J4_3_4_0" dir="l" state="s"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="1" toLane="1" via=":J4_2_J5_2_bay_0_0" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="2" toLane="2" via=":J4_2_J5_2_bay_0_1" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="3" toLane="3" via=":J4_2_J5_2_bay_0_2" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to="J4_2_J5_2.L" fromLane="3" toLane="4" via=":J4_2_J5_2_bay_0_3" dir="s" state="M"/>
    <connection from="J4_2_J5_2.L" to="J5_2_J5_1" fromLane="1" toLane="1" via=":J5_2_7_0" tl="J5_2" linkIndex="7" dir="r" state="o"/>
    <connection from="J4_2_J5_2.L" to="J5_2_J5_3" fromLane="4" toLane="2" via=":J5_2_8_0" tl="J5_2" linkIndex="8" dir="l" state="o"/>
    <connection from="J4_3_J3_3" to="J4_3_J3_3.L" fromLane="1" toLane="1" via=":J4_3_J3_3_bay_0_0" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to="J4_3_J3_3.L" fromLane="2" toLane="2" via=":J4_3_J3_3_bay_0_1" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to="J4_3_J3_3.L" fromLane="2" toLane="3" via=":J4_3_J3_3_bay_0_2" dir="s" state="M"/>
    <connection from="J4_3_J3_3.L" to="J3_3_J2_3" fromLane="1" toLane="1" via=":J3_3_0_0" tl="J3_3" linkIndex="0" dir="s" state="o"/>
    <connection from="J4_3_J3_3.L" to="J3_3_J2_3" fromLane="2" toLane="2" via=":J3_3_0_1" tl="J3_3" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_3_J3_3.L" to="J3_3_J3_2" fromLane="3" toLane="2" via=":J3_3_2_0" tl="J3_3" linkIndex="2" dir="l" state="o"/>
    <connection from="J4_3_J4_2" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_0_0" tl="J4_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J4_3_J4_2" to="J4_2_J4_1" fromLane="1" toLane="1" via=":J4_2_1_0" tl="J4_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J4_3_J4_2" to="J4_2_J5_2" fromLane="1" toLane="3" via=":J4_2_2_0" tl="J4_2" linkIndex="2" dir="l" state="o"/>
    <connection from="J4_3_J5_3" to="J5_3_J5_2" fromLane="1" toLane="1" via=":J5_3_2_0" dir="r" state="m"/>
    <connection from="J4_3_J5_3" to="J5_3_J5_2" fromLane="2" toLane="2" via=":J5_3_2_1" dir="r" state="m"/>
    <connection from="J5_0_J4_0" to="J4_0_J3_0" fromLane="1" toLane="1" via=":J4_0_0_0" dir="s" state="M"/>
    <connection from="J5_0_J4_0" to="J4_0_J3_0" fromLane="2" toLane="2" via=":J4_0_0_1" dir="s" state="M"/>
    <connection from="J5_0_J5_1" to="J5_0_J5_1.L" fromLane="1" toLane="1" via=":J5_0_J5_1_bay_0_0" dir="s" state="M"/>
    <connection from="J5_0_J5_1" to="J5_0_J5_1.L" fromLane="2" toLane="2" via=":J5_0_J5_1_bay_0_1" dir="s" state="M"/>
    <connection from="J5_0_J5_1" to="J5_0_J5_1.L" fromLane="2" toLane="3" via=":J5_0_J5_1_bay_0_2" dir="s" state="M"/>
    <connection from="J5_0_J5_1.L" to="J5_1_J5_2" fromLane="1" toLane="1" via=":J5_1_3_0" tl="J5_1" linkIndex="3" dir="s" state="o"/>
    <connection from="J5_0_J5_1.L" to="J5_1_J5_2" fromLane="2" toLane="2" via=":J5_1_3_1" tl="J5_1" linkIndex="4" dir="s" state="o"/>
    <connection from="J5_0_J5_1.L" to="J5_1_J4_1" fromLane="3" toLane="2" via=":J5_1_5_0" tl="J5_1" linkIndex="5" dir="l" state="o"/>
    <connection from="J5_0_J5_1.L" to="J5_1_J4_1" fromLane="3" toLane="3" via=":J5_1_5_1" tl="J5_1" linkIndex="6" dir="l" state="o"/>
    <connection from="J5_1_J4_1" to="J4_1_J4_2" fromLane="1" toLane="1" via=":J4_1_3_0" dir="r" state="m"/>
    <connection from="J5_1_J4_1" to="J4_1_J3_1" fromLane="1" toLane="1" via=":J4_1_4_0" dir="s" state="M"/>
    <connection from="J5_1_J4_1" to="J4_1_J3_1" fromLane="2" toLane="2" via=":J4_1_4_1" dir="s" state="M"/>
    <connection from="J5_1_J4_1" to="J4_1_J3_1" fromLane="3" toLane="3" via=":J4_1_4_2" dir="s" state="M"/>
    <connection from="J5_1_J5_0" to="J5_0_J4_0" fromLane="1" toLane="1" via=":J5_0_0_0" dir="r" state="M"/>
    <connection from="J5_1_J5_0" to="J5_0_J4_0" fromLane="2" toLane="2" via=":J5_0_0_1" dir="r" state="M"/>
    <connection from="J5_1_J5_2" to="J5_1_J5_2.L" fromLane="1" toLane="1" via=":J5_1_J5_2_bay_0_0" dir="s" state="M"/>
    <connection from="J5_1_J5_2" to="J5_1_J5_2.L" fromLane="2" toLane="2" via=":J5_1_J5_2_bay_0_1" dir="s" state="M"/>
    <connection from="J5_1_J5_2" to="J5_1_J5_2.L" fromLane="2" toLane="3" via=":J5_1_J5_2_bay_0_2" dir="s" state="M"/>
    <connection from="J5_1_J5_2.L" to="J5_2_J5_3" fromLane="1" toLane="1" via=":J5_2_3_0" tl="J5_2" linkIndex="3" dir="s" state="o"/>
    <connection from="J5_1_J5_2.L" to="J5_2_J5_3" fromLane="2" toLane="2" via=":J5_2_3_1" tl="J5_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J5_1_J5_2.L" to="J5_2_J4_2" fromLane="3" toLane="2" via=":J5_2_5_0" tl="J5_2" linkIndex="5" dir="l" state="o"/>
    <connection from="J5_1_J5_2.L" to="J5_2_J4_2" fromLane="3" toLane="3" via=":J5_2_5_1" tl="J5_2" linkIndex="6" dir="l" state="o"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="1" toLane="1" via=":J5_2_J4_2_bay_0_0" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="2" toLane="2" via=":J5_2_J4_2_bay_0_1" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="3" toLane="3" via=":J5_2_J4_2_bay_0_2" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to="J5_2_J4_2.L" fromLane="3" toLane="4" via=":J5_2_J4_2_bay_0_3" dir="s" state="M"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J4_3" fromLane="1" toLane="1" via=":J4_2_3_0" tl="J4_2" linkIndex="3" dir="r" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J3_2" fromLane="1" toLane="1" via=":J4_2_4_0" tl="J4_2" linkIndex="4" dir="s" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J3_2" fromLane="2" toLane="2" via=":J4_2_4_1" tl="J4_2" linkIndex="5" dir="s" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J3_2" fromLane="3" toLane="3" via=":J4_2_4_2" tl="J4_2" linkIndex="6" dir="s" state="o"/>
    <connection from="J5_2_J4_2.L" to="J4_2_J4_1" fromLane="4" toLane="1" via=":J4_2_7_0" tl="J4_2" linkIndex="7" dir="l" state="o"/>
    <connection from="J5_2_J5_1" to="J5_1_J4_1" fromLane="1" toLane="1" via=":J5_1_0_0" tl="J5_1" linkIndex="0" dir="r" state="o"/>
    <connection from="J5_2_J5_1" to="J5_1_J5_0" fromLane="1" toLane="1" via=":J5_1_1_0" tl="J5_1" linkIndex="1" dir="s" state="o"/>
    <connection from="J5_2_J5_1" to="J5_1_J5_0" fromLane="2" toLane="2" via=":J5_1_1_1" tl="J5_1" linkIndex="2" dir="s" state="o"/>
    <connection from="J5_2_J5_3" to="J5_3_J4_3" fromLane="1" toLane="1" via=":J5_3_0_0" dir="l" state="M"/>
    <connection from="J5_2_J5_3" to="J5_3_J4_3" fromLane="2" toLane="2" via=":J5_3_0_1" dir="l" state="M"/>
    <connection from="J5_3_J4_3" to="J4_3_J3_3" fromLane="1" toLane="1" via=":J4_3_0_0" dir="s" state="M"/>
    <connection from="J5_3_J4_3" to="J4_3_J3_3" fromLane="2" toLane="2" via=":J4_3_0_1" dir="s" state="M"/>
    <connection from="J5_3_J4_3" to="J4_3_J4_2" fromLane="2" toLane="1" via=":J4_3_2_0" dir="l" state="m"/>
    <connection from="J5_3_J5_2" to="J5_2_J4_2" fromLane="1" toLane="1" via=":J5_2_0_0" tl="J5_2" linkIndex="0" dir="r" state="o"/>
    <connection from="J5_3_J5_2" to="J5_2_J5_1" fromLane="1" toLane="1" via=":J5_2_1_0" tl="J5_2" linkIndex="1" dir="s" state="o"/>
    <connection from="J5_3_J5_2" to="J5_2_J5_1" fromLane="2" toLane="2" via=":J5_2_1_1" tl="J5_2" linkIndex="2" dir="s" state="o"/>

    <connection from=":J0_0_0" to="J0_0_J1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_0_0" to="J0_0_J1_0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J0_0_2" to="J0_0_J0_1" fromLane="0" toLane="1" via=":J0_0_4_0" dir="r" state="m"/>
    <connection from=":J0_0_4" to="J0_0_J0_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_0_2" to="J0_0_J0_1" fromLane="1" toLane="2" via=":J0_0_4_1" dir="r" state="m"/>
    <connection from=":J0_0_4" to="J0_0_J0_1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J0_1_0" to="J0_1_J0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_0" to="J0_1_J0_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_1_2" to="J0_1_J1_1" fromLane="0" toLane="2" via=":J0_1_9_0" dir="l" state="m"/>
    <connection from=":J0_1_9" to="J0_1_J1_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_1_2" to="J0_1_J1_1" fromLane="1" toLane="3" via=":J0_1_9_1" dir="l" state="m"/>
    <connection from=":J0_1_9" to="J0_1_J1_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J0_1_4" to="J0_1_J0_2" fromLane="0" toLane="1" via=":J0_1_10_0" dir="r" state="m"/>
    <connection from=":J0_1_10" to="J0_1_J0_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_1_5" to="J0_1_J0_0" fromLane="0" toLane="2" via=":J0_1_11_0" dir="l" state="m"/>
    <connection from=":J0_1_11" to="J0_1_J0_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_1_6" to="J0_1_J1_1" fromLane="0" toLane="1" via=":J0_1_12_0" dir="r" state="m"/>
    <connection from=":J0_1_12" to="J0_1_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_1_7" to="J0_1_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_7" to="J0_1_J0_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_1_J1_1_bay_0" to="J0_1_J1_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_1_J1_1_bay_0" to="J0_1_J1_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_1_J1_1_bay_0" to="J0_1_J1_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J0_1_J1_1_bay_0" to="J0_1_J1_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J0_2_0" to="J0_2_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_0" to="J0_2_J0_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_2" to="J0_2_J1_2" fromLane="0" toLane="2" via=":J0_2_9_0" dir="l" state="m"/>
    <connection from=":J0_2_9" to="J0_2_J1_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_2_2" to="J0_2_J1_2" fromLane="1" toLane="3" via=":J0_2_9_1" dir="l" state="m"/>
    <connection from=":J0_2_9" to="J0_2_J1_2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J0_2_4" to="J0_2_J0_3" fromLane="0" toLane="1" via=":J0_2_10_0" dir="r" state="m"/>
    <connection from=":J0_2_10" to="J0_2_J0_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_2_5" to="J0_2_J0_1" fromLane="0" toLane="2" via=":J0_2_11_0" dir="l" state="m"/>
    <connection from=":J0_2_11" to="J0_2_J0_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J0_2_6" to="J0_2_J1_2" fromLane="0" toLane="1" via=":J0_2_12_0" dir="r" state="m"/>
    <connection from=":J0_2_12" to="J0_2_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_2_7" to="J0_2_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_7" to="J0_2_J0_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_J0_1_bay_0" to="J0_2_J0_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_2_J0_1_bay_0" to="J0_2_J0_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_2_J0_1_bay_0" to="J0_2_J0_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J0_3_0" to="J0_3_J0_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J0_3_0" to="J0_3_J0_2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J0_3_2" to="J0_3_J1_3" fromLane="0" toLane="1" via=":J0_3_4_0" dir="r" state="m"/>
    <connection from=":J0_3_4" to="J0_3_J1_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J0_3_2" to="J0_3_J1_3" fromLane="1" toLane="2" via=":J0_3_4_1" dir="r" state="m"/>
    <connection from=":J0_3_4" to="J0_3_J1_3" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_0" to="J0_3_J0_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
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
    <connection from=":J1_1_0" to="J1_1_J0_1" fromLane="0" toLane="1" via=":J1_1_16_0" dir="r" state="m"/>
    <connection from=":J1_1_16" to="J1_1_J0_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_1" to="J1_1_J1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_2" to="J1_1_J2_1" fromLane="0" toLane="3" via=":J1_1_17_0" dir="l" state="m"/>
    <connection from=":J1_1_17" to="J1_1_J2_1" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J1_1_3" to="J1_1_J1_2" fromLane="0" toLane="1" via=":J1_1_18_0" dir="r" state="m"/>
    <connection from=":J1_1_18" to="J1_1_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_4" to="J1_1_J0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_4" to="J1_1_J0_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_1_4" to="J1_1_J0_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_1_7" to="J1_1_J1_0" fromLane="0" toLane="1" via=":J1_1_19_0" dir="l" state="m"/>
    <connection from=":J1_1_19" to="J1_1_J1_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_8" to="J1_1_J2_1" fromLane="0" toLane="1" via=":J1_1_20_0" dir="r" state="m"/>
    <connection from=":J1_1_20" to="J1_1_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_9" to="J1_1_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_10" to="J1_1_J0_1" fromLane="0" toLane="3" via=":J1_1_21_0" dir="l" state="m"/>
    <connection from=":J1_1_21" to="J1_1_J0_1" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J1_1_11" to="J1_1_J1_0" fromLane="0" toLane="1" via=":J1_1_22_0" dir="r" state="m"/>
    <connection from=":J1_1_22" to="J1_1_J1_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_1_12" to="J1_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_12" to="J1_1_J2_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_1_12" to="J1_1_J2_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_1_15" to="J1_1_J1_2" fromLane="0" toLane="1" via=":J1_1_23_0" dir="l" state="m"/>
    <connection from=":J1_1_23" to="J1_1_J1_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_1_J0_1_bay_0" to="J1_1_J0_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_J0_1_bay_0" to="J1_1_J0_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_1_J0_1_bay_0" to="J1_1_J0_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_1_J0_1_bay_0" to="J1_1_J0_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J1_1_J2_1_bay_0" to="J1_1_J2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_1_J2_1_bay_0" to="J1_1_J2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_1_J2_1_bay_0" to="J1_1_J2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_1_J2_1_bay_0" to="J1_1_J2_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J1_2_0" to="J1_2_J0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_0" to="J1_2_J0_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_0" to="J1_2_J0_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_2_3" to="J1_2_J1_1" fromLane="0" toLane="1" via=":J1_2_11_0" dir="l" state="m"/>
    <connection from=":J1_2_11" to="J1_2_J1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J1_2_4" to="J1_2_J2_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J1_2_5" to="J1_2_J0_2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_2_5" to="J1_2_J0_2" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":J1_2_7" to="J1_2_J1_1" fromLane="0" toLane="1" via=":J1_2_12_0" dir="r" state="m"/>
    <connection from=":J1_2_12" to="J1_2_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J1_2_8" to="J1_2_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_8" to="J1_2_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_8" to="J1_2_J2_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_0" to="J1_2_J0_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_0" to="J1_2_J2_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J1_3_0" to="J1_3_J0_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_0" to="J1_3_J0_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J1_3_2" to="J1_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J1_3_2" to="J1_3_J2_3" fromLane="1" toLane="2" dir="s" state="M"/>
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
    <connection from=":J2_0_J3_0_bay_0" to="J2_0_J3_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_0_J3_0_bay_0" to="J2_0_J3_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0_J3_0_bay_0" to="J2_0_J3_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_0" to="J2_1_J1_1" fromLane="0" toLane="1" via=":J2_1_20_0" dir="r" state="m"/>
    <connection from=":J2_1_20" to="J2_1_J1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_1" to="J2_1_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_1" to="J2_1_J2_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_3" to="J2_1_J3_1" fromLane="0" toLane="2" via=":J2_1_21_0" dir="l" state="m"/>
    <connection from=":J2_1_21" to="J2_1_J3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_3" to="J2_1_J3_1" fromLane="1" toLane="3" via=":J2_1_21_1" dir="l" state="m"/>
    <connection from=":J2_1_21" to="J2_1_J3_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J2_1_5" to="J2_1_J2_2" fromLane="0" toLane="1" via=":J2_1_22_0" dir="r" state="m"/>
    <connection from=":J2_1_22" to="J2_1_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_6" to="J2_1_J1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_6" to="J2_1_J1_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_6" to="J2_1_J1_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_9" to="J2_1_J2_0" fromLane="0" toLane="2" via=":J2_1_23_0" dir="l" state="m"/>
    <connection from=":J2_1_23" to="J2_1_J2_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_10" to="J2_1_J3_1" fromLane="0" toLane="1" via=":J2_1_24_0" dir="r" state="m"/>
    <connection from=":J2_1_24" to="J2_1_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_11" to="J2_1_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_11" to="J2_1_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_13" to="J2_1_J1_1" fromLane="0" toLane="2" via=":J2_1_25_0" dir="l" state="m"/>
    <connection from=":J2_1_25" to="J2_1_J1_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_13" to="J2_1_J1_1" fromLane="1" toLane="3" via=":J2_1_25_1" dir="l" state="m"/>
    <connection from=":J2_1_25" to="J2_1_J1_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J2_1_15" to="J2_1_J2_0" fromLane="0" toLane="1" via=":J2_1_26_0" dir="r" state="m"/>
    <connection from=":J2_1_26" to="J2_1_J2_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_1_16" to="J2_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_16" to="J2_1_J3_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_16" to="J2_1_J3_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_19" to="J2_1_J2_2" fromLane="0" toLane="2" via=":J2_1_27_0" dir="l" state="m"/>
    <connection from=":J2_1_27" to="J2_1_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_1_J1_1_bay_0" to="J2_1_J1_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J1_1_bay_0" to="J2_1_J1_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J1_1_bay_0" to="J2_1_J1_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_J1_1_bay_0" to="J2_1_J1_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_0" to="J2_1_J2_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_0" to="J2_1_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_0" to="J2_1_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_0" to="J2_1_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_J3_1_bay_0" to="J2_1_J3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_1_J3_1_bay_0" to="J2_1_J3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_1_J3_1_bay_0" to="J2_1_J3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_1_J3_1_bay_0" to="J2_1_J3_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J2_2_0" to="J2_2_J1_2" fromLane="0" toLane="1" via=":J2_2_20_0" dir="r" state="m"/>
    <connection from=":J2_2_20" to="J2_2_J1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_1" to="J2_2_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_1" to="J2_2_J2_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_3" to="J2_2_J3_2" fromLane="0" toLane="2" via=":J2_2_21_0" dir="l" state="m"/>
    <connection from=":J2_2_21" to="J2_2_J3_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_3" to="J2_2_J3_2" fromLane="1" toLane="3" via=":J2_2_21_1" dir="l" state="m"/>
    <connection from=":J2_2_21" to="J2_2_J3_2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J2_2_5" to="J2_2_J2_3" fromLane="0" toLane="1" via=":J2_2_22_0" dir="r" state="m"/>
    <connection from=":J2_2_22" to="J2_2_J2_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_6" to="J2_2_J1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_6" to="J2_2_J1_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_6" to="J2_2_J1_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_9" to="J2_2_J2_1" fromLane="0" toLane="2" via=":J2_2_23_0" dir="l" state="m"/>
    <connection from=":J2_2_23" to="J2_2_J2_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_10" to="J2_2_J3_2" fromLane="0" toLane="1" via=":J2_2_24_0" dir="r" state="m"/>
    <connection from=":J2_2_24" to="J2_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_11" to="J2_2_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_11" to="J2_2_J2_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_13" to="J2_2_J1_2" fromLane="0" toLane="2" via=":J2_2_25_0" dir="l" state="m"/>
    <connection from=":J2_2_25" to="J2_2_J1_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_13" to="J2_2_J1_2" fromLane="1" toLane="3" via=":J2_2_25_1" dir="l" state="m"/>
    <connection from=":J2_2_25" to="J2_2_J1_2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J2_2_15" to="J2_2_J2_1" fromLane="0" toLane="1" via=":J2_2_26_0" dir="r" state="m"/>
    <connection from=":J2_2_26" to="J2_2_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_2_16" to="J2_2_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_16" to="J2_2_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_16" to="J2_2_J3_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_19" to="J2_2_J2_3" fromLane="0" toLane="2" via=":J2_2_27_0" dir="l" state="m"/>
    <connection from=":J2_2_27" to="J2_2_J2_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_2_J2_1_bay_0" to="J2_2_J2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_0" to="J2_2_J2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_0" to="J2_2_J2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_0" to="J2_2_J2_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_0" to="J2_2_J2_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_0" to="J2_2_J2_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_0" to="J2_2_J3_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J2_3_0" to="J2_3_J1_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_0" to="J2_3_J1_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_2" to="J2_3_J2_2" fromLane="0" toLane="2" via=":J2_3_8_0" dir="l" state="m"/>
    <connection from=":J2_3_8" to="J2_3_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_3_3" to="J2_3_J3_3" fromLane="0" toLane="1" via=":J2_3_9_0" dir="r" state="m"/>
    <connection from=":J2_3_9" to="J2_3_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_4" to="J2_3_J1_3" fromLane="0" toLane="2" via=":J2_3_10_0" dir="l" state="m"/>
    <connection from=":J2_3_10" to="J2_3_J1_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J2_3_5" to="J2_3_J2_2" fromLane="0" toLane="1" via=":J2_3_11_0" dir="r" state="m"/>
    <connection from=":J2_3_11" to="J2_3_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J2_3_6" to="J2_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_6" to="J2_3_J3_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_0" to="J2_3_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_0" to="J2_3_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_0" to="J2_3_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_0_0" to="J3_0_J2_0" fromLane="0" toLane="1" via=":J3_0_8_0" dir="r" state="m"/>
    <connection from=":J3_0_8" to="J3_0_J2_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_0_1" to="J3_0_J4_0" fromLane="0" toLane="2" via=":J3_0_9_0" dir="l" state="m"/>
    <connection from=":J3_0_9" to="J3_0_J4_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_0_2" to="J3_0_J3_1" fromLane="0" toLane="1" via=":J3_0_10_0" dir="r" state="m"/>
    <connection from=":J3_0_10" to="J3_0_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_0_3" to="J3_0_J2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_3" to="J3_0_J2_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_5" to="J3_0_J4_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_7" to="J3_0_J3_1" fromLane="0" toLane="2" via=":J3_0_11_0" dir="l" state="m"/>
    <connection from=":J3_0_11" to="J3_0_J3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_0" to="J3_0_J3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_0" to="J3_1_J2_1" fromLane="0" toLane="1" via=":J3_1_20_0" dir="r" state="m"/>
    <connection from=":J3_1_20" to="J3_1_J2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_1" to="J3_1_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_3" to="J3_1_J4_1" fromLane="0" toLane="2" via=":J3_1_21_0" dir="l" state="m"/>
    <connection from=":J3_1_21" to="J3_1_J4_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_1_3" to="J3_1_J4_1" fromLane="1" toLane="3" via=":J3_1_21_1" dir="l" state="m"/>
    <connection from=":J3_1_21" to="J3_1_J4_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_1_5" to="J3_1_J3_2" fromLane="0" toLane="1" via=":J3_1_22_0" dir="r" state="m"/>
    <connection from=":J3_1_22" to="J3_1_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_6" to="J3_1_J2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_6" to="J3_1_J2_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_6" to="J3_1_J2_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_9" to="J3_1_J3_0" fromLane="0" toLane="2" via=":J3_1_23_0" dir="l" state="m"/>
    <connection from=":J3_1_23" to="J3_1_J3_0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_1_10" to="J3_1_J4_1" fromLane="0" toLane="1" via=":J3_1_24_0" dir="r" state="m"/>
    <connection from=":J3_1_24" to="J3_1_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_11" to="J3_1_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_11" to="J3_1_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_13" to="J3_1_J2_1" fromLane="0" toLane="2" via=":J3_1_25_0" dir="l" state="m"/>
    <connection from=":J3_1_25" to="J3_1_J2_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_1_13" to="J3_1_J2_1" fromLane="1" toLane="3" via=":J3_1_25_1" dir="l" state="m"/>
    <connection from=":J3_1_25" to="J3_1_J2_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_1_15" to="J3_1_J3_0" fromLane="0" toLane="1" via=":J3_1_26_0" dir="r" state="m"/>
    <connection from=":J3_1_26" to="J3_1_J3_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_1_16" to="J3_1_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_16" to="J3_1_J4_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_16" to="J3_1_J4_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_19" to="J3_1_J3_2" fromLane="0" toLane="2" via=":J3_1_27_0" dir="l" state="m"/>
    <connection from=":J3_1_27" to="J3_1_J3_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_1_J2_1_bay_0" to="J3_1_J2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_J2_1_bay_0" to="J3_1_J2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_J2_1_bay_0" to="J3_1_J2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_J2_1_bay_0" to="J3_1_J2_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_J3_0_bay_0" to="J3_1_J3_0.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_1_J3_2_bay_0" to="J3_1_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_0" to="J3_2_J2_2" fromLane="0" toLane="1" via=":J3_2_20_0" dir="r" state="m"/>
    <connection from=":J3_2_20" to="J3_2_J2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_1" to="J3_2_J3_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_3" to="J3_2_J4_2" fromLane="0" toLane="2" via=":J3_2_21_0" dir="l" state="m"/>
    <connection from=":J3_2_21" to="J3_2_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_3" to="J3_2_J4_2" fromLane="1" toLane="3" via=":J3_2_21_1" dir="l" state="m"/>
    <connection from=":J3_2_21" to="J3_2_J4_2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_2_5" to="J3_2_J3_3" fromLane="0" toLane="1" via=":J3_2_22_0" dir="r" state="m"/>
    <connection from=":J3_2_22" to="J3_2_J3_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_6" to="J3_2_J2_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_9" to="J3_2_J3_1" fromLane="0" toLane="2" via=":J3_2_23_0" dir="l" state="m"/>
    <connection from=":J3_2_23" to="J3_2_J3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_10" to="J3_2_J4_2" fromLane="0" toLane="1" via=":J3_2_24_0" dir="r" state="m"/>
    <connection from=":J3_2_24" to="J3_2_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_11" to="J3_2_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_11" to="J3_2_J3_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_13" to="J3_2_J2_2" fromLane="0" toLane="2" via=":J3_2_25_0" dir="l" state="m"/>
    <connection from=":J3_2_25" to="J3_2_J2_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_13" to="J3_2_J2_2" fromLane="1" toLane="3" via=":J3_2_25_1" dir="l" state="m"/>
    <connection from=":J3_2_25" to="J3_2_J2_2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J3_2_15" to="J3_2_J3_1" fromLane="0" toLane="1" via=":J3_2_26_0" dir="r" state="m"/>
    <connection from=":J3_2_26" to="J3_2_J3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_2_16" to="J3_2_J4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_16" to="J3_2_J4_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_16" to="J3_2_J4_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_19" to="J3_2_J3_3" fromLane="0" toLane="2" via=":J3_2_27_0" dir="l" state="m"/>
    <connection from=":J3_2_27" to="J3_2_J3_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J2_2_bay_0" to="J3_2_J2_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J3_1_bay_0" to="J3_2_J3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J3_3_bay_0" to="J3_2_J3_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_2_J4_2_bay_0" to="J3_2_J4_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J3_3_0" to="J3_3_J2_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_0" to="J3_3_J2_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_2" to="J3_3_J3_2" fromLane="0" toLane="2" via=":J3_3_8_0" dir="l" state="m"/>
    <connection from=":J3_3_8" to="J3_3_J3_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_3_3" to="J3_3_J4_3" fromLane="0" toLane="1" via=":J3_3_9_0" dir="r" state="m"/>
    <connection from=":J3_3_9" to="J3_3_J4_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_4" to="J3_3_J2_3" fromLane="0" toLane="2" via=":J3_3_10_0" dir="l" state="m"/>
    <connection from=":J3_3_10" to="J3_3_J2_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J3_3_5" to="J3_3_J3_2" fromLane="0" toLane="1" via=":J3_3_11_0" dir="r" state="m"/>
    <connection from=":J3_3_11" to="J3_3_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J3_3_6" to="J3_3_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_6" to="J3_3_J4_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_J2_3_bay_0" to="J3_3_J2_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_J2_3_bay_0" to="J3_3_J2_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_J2_3_bay_0" to="J3_3_J2_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_0" to="J3_3_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_0_0" to="J4_0_J3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_0_0" to="J4_0_J3_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_0_2" to="J4_0_J5_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_0_2" to="J4_0_J5_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_0" to="J4_1_J3_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_1_1" to="J4_1_J5_1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J4_1_1" to="J4_1_J5_1" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":J4_1_3" to="J4_1_J4_2" fromLane="0" toLane="1" via=":J4_1_11_0" dir="r" state="m"/>
    <connection from=":J4_1_11" to="J4_1_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_1_4" to="J4_1_J3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_4" to="J4_1_J3_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_4" to="J4_1_J3_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_7" to="J4_1_J5_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_7" to="J4_1_J5_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_7" to="J4_1_J5_1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_10" to="J4_1_J4_2" fromLane="0" toLane="1" via=":J4_1_12_0" dir="l" state="m"/>
    <connection from=":J4_1_12" to="J4_1_J4_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_1_J3_1_bay_0" to="J4_1_J3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_J3_1_bay_0" to="J4_1_J3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_J3_1_bay_0" to="J4_1_J3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_J3_1_bay_0" to="J4_1_J3_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J4_1_J5_1_bay_0" to="J4_1_J5_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_1_J5_1_bay_0" to="J4_1_J5_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_1_J5_1_bay_0" to="J4_1_J5_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_1_J5_1_bay_0" to="J4_1_J5_1.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J4_2_0" to="J4_2_J3_2" fromLane="0" toLane="1" via=":J4_2_16_0" dir="r" state="m"/>
    <connection from=":J4_2_16" to="J4_2_J3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_1" to="J4_2_J4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_2" to="J4_2_J5_2" fromLane="0" toLane="3" via=":J4_2_17_0" dir="l" state="m"/>
    <connection from=":J4_2_17" to="J4_2_J5_2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J4_2_3" to="J4_2_J4_3" fromLane="0" toLane="1" via=":J4_2_18_0" dir="r" state="m"/>
    <connection from=":J4_2_18" to="J4_2_J4_3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_4" to="J4_2_J3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_4" to="J4_2_J3_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_4" to="J4_2_J3_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_7" to="J4_2_J4_1" fromLane="0" toLane="1" via=":J4_2_19_0" dir="l" state="m"/>
    <connection from=":J4_2_19" to="J4_2_J4_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_2_8" to="J4_2_J5_2" fromLane="0" toLane="1" via=":J4_2_20_0" dir="r" state="m"/>
    <connection from=":J4_2_20" to="J4_2_J5_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_9" to="J4_2_J4_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_10" to="J4_2_J3_2" fromLane="0" toLane="3" via=":J4_2_21_0" dir="l" state="m"/>
    <connection from=":J4_2_21" to="J4_2_J3_2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J4_2_11" to="J4_2_J4_1" fromLane="0" toLane="1" via=":J4_2_22_0" dir="r" state="m"/>
    <connection from=":J4_2_22" to="J4_2_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_2_12" to="J4_2_J5_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_12" to="J4_2_J5_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_12" to="J4_2_J5_2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_15" to="J4_2_J4_3" fromLane="0" toLane="1" via=":J4_2_23_0" dir="l" state="m"/>
    <connection from=":J4_2_23" to="J4_2_J4_3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_0" to="J4_2_J3_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_0" to="J4_2_J5_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J4_3_0" to="J4_3_J3_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_0" to="J4_3_J3_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_2" to="J4_3_J4_2" fromLane="0" toLane="1" via=":J4_3_8_0" dir="l" state="m"/>
    <connection from=":J4_3_8" to="J4_3_J4_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J4_3_3" to="J4_3_J5_3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J4_3_4" to="J4_3_J3_3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J4_3_5" to="J4_3_J4_2" fromLane="0" toLane="1" via=":J4_3_9_0" dir="r" state="m"/>
    <connection from=":J4_3_9" to="J4_3_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J4_3_6" to="J4_3_J5_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_6" to="J4_3_J5_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_J3_3_bay_0" to="J4_3_J3_3.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J4_3_J3_3_bay_0" to="J4_3_J3_3.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J4_3_J3_3_bay_0" to="J4_3_J3_3.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_0_0" to="J5_0_J4_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J5_0_0" to="J5_0_J4_0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":J5_0_2" to="J5_0_J5_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_0_2" to="J5_0_J5_1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J5_0_J5_1_bay_0" to="J5_0_J5_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_0_J5_1_bay_0" to="J5_0_J5_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_0_J5_1_bay_0" to="J5_0_J5_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_1_0" to="J5_1_J4_1" fromLane="0" toLane="1" via=":J5_1_9_0" dir="r" state="m"/>
    <connection from=":J5_1_9" to="J5_1_J4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_1_1" to="J5_1_J5_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_1" to="J5_1_J5_0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_1_3" to="J5_1_J5_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_3" to="J5_1_J5_2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_1_5" to="J5_1_J4_1" fromLane="0" toLane="2" via=":J5_1_10_0" dir="l" state="m"/>
    <connection from=":J5_1_10" to="J5_1_J4_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_1_5" to="J5_1_J4_1" fromLane="1" toLane="3" via=":J5_1_10_1" dir="l" state="m"/>
    <connection from=":J5_1_10" to="J5_1_J4_1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J5_1_7" to="J5_1_J5_0" fromLane="0" toLane="1" via=":J5_1_11_0" dir="r" state="m"/>
    <connection from=":J5_1_11" to="J5_1_J5_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_1_8" to="J5_1_J5_2" fromLane="0" toLane="2" via=":J5_1_12_0" dir="l" state="m"/>
    <connection from=":J5_1_12" to="J5_1_J5_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_1_J5_2_bay_0" to="J5_1_J5_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_1_J5_2_bay_0" to="J5_1_J5_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_1_J5_2_bay_0" to="J5_1_J5_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_2_0" to="J5_2_J4_2" fromLane="0" toLane="1" via=":J5_2_9_0" dir="r" state="m"/>
    <connection from=":J5_2_9" to="J5_2_J4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_2_1" to="J5_2_J5_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_1" to="J5_2_J5_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_3" to="J5_2_J5_3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_3" to="J5_2_J5_3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_5" to="J5_2_J4_2" fromLane="0" toLane="2" via=":J5_2_10_0" dir="l" state="m"/>
    <connection from=":J5_2_10" to="J5_2_J4_2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_2_5" to="J5_2_J4_2" fromLane="1" toLane="3" via=":J5_2_10_1" dir="l" state="m"/>
    <connection from=":J5_2_10" to="J5_2_J4_2" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":J5_2_7" to="J5_2_J5_1" fromLane="0" toLane="1" via=":J5_2_11_0" dir="r" state="m"/>
    <connection from=":J5_2_11" to="J5_2_J5_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_2_8" to="J5_2_J5_3" fromLane="0" toLane="2" via=":J5_2_12_0" dir="l" state="m"/>
    <connection from=":J5_2_12" to="J5_2_J5_3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_0" to="J5_2_J4_2.L" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":J5_3_0" to="J5_3_J4_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_3_0" to="J5_3_J4_3" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":J5_3_2" to="J5_3_J5_2" fromLane="0" toLane="1" via=":J5_3_4_0" dir="r" state="m"/>
    <connection from=":J5_3_4" to="J5_3_J5_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J5_3_2" to="J5_3_J5_2" fromLane="1" toLane="2" via=":J5_3_4_1" dir="r" state="m"/>
    <connection from=":J5_3_4" to="J5_3_J5_2" fromLane="1" toLane="2" dir="r" state="m"/>

    <connection from=":J0_0_c0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w0" to="J0_0_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_0" to=":J0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_0_w1" to=":J0_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_0_w1" to="J0_0_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J0_0" to=":J0_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c0" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c1" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_c2" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w0" to=":J0_1_c2" fromLane="0" toLane="0" tl="J0_1" linkIndex="11" dir="s" state="M"/>
    <connection from=":J0_1_w0" to="J0_1_J0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_1.L" to=":J0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w1" to=":J0_1_c0" fromLane="0" toLane="0" tl="J0_1" linkIndex="9" dir="s" state="M"/>
    <connection from=":J0_1_w1" to="J0_1_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J0_1.L" to=":J0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_w2" to=":J0_1_c1" fromLane="0" toLane="0" tl="J0_1" linkIndex="10" dir="s" state="M"/>
    <connection from=":J0_1_w2" to="J0_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_0_J0_1" to=":J0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_1_J1_1_bay_w0" to="J0_1_J1_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J1_1" to=":J0_1_J1_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c0" to=":J0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c1" to=":J0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_c2" to=":J0_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w0" to=":J0_2_c2" fromLane="0" toLane="0" tl="J0_2" linkIndex="11" dir="s" state="M"/>
    <connection from=":J0_2_w0" to="J0_2_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_2.L" to=":J0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w1" to=":J0_2_c0" fromLane="0" toLane="0" tl="J0_2" linkIndex="9" dir="s" state="M"/>
    <connection from=":J0_2_w1" to="J0_2_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J0_2.L" to=":J0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_w2" to=":J0_2_c1" fromLane="0" toLane="0" tl="J0_2" linkIndex="10" dir="s" state="M"/>
    <connection from=":J0_2_w2" to="J0_2_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J0_2" to=":J0_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_2_J0_1_bay_w0" to="J0_2_J0_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_1" to=":J0_2_J0_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_c0" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w0" to="J0_3_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J0_3" to=":J0_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_w1" to=":J0_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J0_3_w1" to="J0_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J0_3" to=":J0_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J0_3_J0_2_bay_w0" to="J0_3_J0_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J0_2" to=":J0_3_J0_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J1_1_w0" to=":J1_1_c3" fromLane="0" toLane="0" tl="J1_1" linkIndex="19" dir="s" state="M"/>
    <connection from=":J1_1_w0" to="J1_1_J0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J1_1" to=":J1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w1" to=":J1_1_c0" fromLane="0" toLane="0" tl="J1_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":J1_1_w1" to="J1_1_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J1_1.L" to=":J1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w2" to=":J1_1_c1" fromLane="0" toLane="0" tl="J1_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":J1_1_w2" to="J1_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_0_J1_1" to=":J1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_w3" to=":J1_1_c2" fromLane="0" toLane="0" tl="J1_1" linkIndex="18" dir="s" state="M"/>
    <connection from=":J1_1_w3" to="J1_1_J1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_1_J1_1.L" to=":J1_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_J0_1_bay_w0" to="J1_1_J0_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J0_1" to=":J1_1_J0_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1_J2_1_bay_w0" to="J1_1_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J2_1" to=":J1_1_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c0" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c1" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_c2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w0" to=":J1_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_2_w0" to="J1_2_J0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J1_2" to=":J1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w1" to=":J1_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_2_w1" to="J1_2_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J1_2" to=":J1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_w2" to=":J1_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_2_w2" to="J1_2_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_2_J1_2" to=":J1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_J0_2_bay_w0" to="J1_2_J0_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J0_2" to=":J1_2_J0_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2_J2_2_bay_w0" to="J1_2_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J2_2" to=":J1_2_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_c0" to=":J1_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w0" to="J1_3_J0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J1_3" to=":J1_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_3_w1" to=":J1_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J1_3_w1" to="J1_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J0_3_J1_3" to=":J1_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J2_0_J3_0_bay_w0" to="J2_0_J3_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J3_0" to=":J2_0_J3_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c0" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c1" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c2" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_c3" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w0" to=":J2_1_c3" fromLane="0" toLane="0" tl="J2_1" linkIndex="23" dir="s" state="M"/>
    <connection from=":J2_1_w0" to="J2_1_J1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_1.L" to=":J2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w1" to=":J2_1_c0" fromLane="0" toLane="0" tl="J2_1" linkIndex="20" dir="s" state="M"/>
    <connection from=":J2_1_w1" to="J2_1_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J2_1.L" to=":J2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w2" to=":J2_1_c1" fromLane="0" toLane="0" tl="J2_1" linkIndex="21" dir="s" state="M"/>
    <connection from=":J2_1_w2" to="J2_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J2_1.L" to=":J2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_w3" to=":J2_1_c2" fromLane="0" toLane="0" tl="J2_1" linkIndex="22" dir="s" state="M"/>
    <connection from=":J2_1_w3" to="J2_1_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_1_J2_1.L" to=":J2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J1_1_bay_w0" to="J2_1_J1_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J1_1" to=":J2_1_J1_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J2_0_bay_w0" to="J2_1_J2_0.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_0" to=":J2_1_J2_0_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J2_2_bay_w0" to="J2_1_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_2" to=":J2_1_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_1_J3_1_bay_w0" to="J2_1_J3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J3_1" to=":J2_1_J3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c0" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c1" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c2" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_c3" to=":J2_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w0" to=":J2_2_c3" fromLane="0" toLane="0" tl="J2_2" linkIndex="23" dir="s" state="M"/>
    <connection from=":J2_2_w0" to="J2_2_J1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_2.L" to=":J2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w1" to=":J2_2_c0" fromLane="0" toLane="0" tl="J2_2" linkIndex="20" dir="s" state="M"/>
    <connection from=":J2_2_w1" to="J2_2_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J2_2.L" to=":J2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w2" to=":J2_2_c1" fromLane="0" toLane="0" tl="J2_2" linkIndex="21" dir="s" state="M"/>
    <connection from=":J2_2_w2" to="J2_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J2_2.L" to=":J2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_w3" to=":J2_2_c2" fromLane="0" toLane="0" tl="J2_2" linkIndex="22" dir="s" state="M"/>
    <connection from=":J2_2_w3" to="J2_2_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_2_J2_2.L" to=":J2_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J2_1_bay_w0" to="J2_2_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_1" to=":J2_2_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J2_3_bay_w0" to="J2_2_J2_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_3" to=":J2_2_J2_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2_J3_2_bay_w0" to="J2_2_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J3_2" to=":J2_2_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c0" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c1" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_c2" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w0" to=":J2_3_c2" fromLane="0" toLane="0" tl="J2_3" linkIndex="10" dir="s" state="M"/>
    <connection from=":J2_3_w0" to="J2_3_J1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J2_3.L" to=":J2_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w1" to=":J2_3_c0" fromLane="0" toLane="0" tl="J2_3" linkIndex="8" dir="s" state="M"/>
    <connection from=":J2_3_w1" to="J2_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_2_J2_3.L" to=":J2_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_w2" to=":J2_3_c1" fromLane="0" toLane="0" tl="J2_3" linkIndex="9" dir="s" state="M"/>
    <connection from=":J2_3_w2" to="J2_3_J2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J1_3_J2_3" to=":J2_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_3_J2_2_bay_w0" to="J2_3_J2_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J2_2" to=":J2_3_J2_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c0" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c1" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_c2" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w0" to=":J3_0_c2" fromLane="0" toLane="0" tl="J3_0" linkIndex="10" dir="s" state="M"/>
    <connection from=":J3_0_w0" to="J3_0_J2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J3_0.L" to=":J3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w1" to=":J3_0_c0" fromLane="0" toLane="0" tl="J3_0" linkIndex="8" dir="s" state="M"/>
    <connection from=":J3_0_w1" to="J3_0_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J3_0" to=":J3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_w2" to=":J3_0_c1" fromLane="0" toLane="0" tl="J3_0" linkIndex="9" dir="s" state="M"/>
    <connection from=":J3_0_w2" to="J3_0_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_0_J3_0.L" to=":J3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_0_J3_1_bay_w0" to="J3_0_J3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1" to=":J3_0_J3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c0" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c1" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c2" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_c3" to=":J3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w0" to=":J3_1_c3" fromLane="0" toLane="0" tl="J3_1" linkIndex="23" dir="s" state="M"/>
    <connection from=":J3_1_w0" to="J3_1_J2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_1.L" to=":J3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w1" to=":J3_1_c0" fromLane="0" toLane="0" tl="J3_1" linkIndex="20" dir="s" state="M"/>
    <connection from=":J3_1_w1" to="J3_1_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J3_1.L" to=":J3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w2" to=":J3_1_c1" fromLane="0" toLane="0" tl="J3_1" linkIndex="21" dir="s" state="M"/>
    <connection from=":J3_1_w2" to="J3_1_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J3_1.L" to=":J3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_w3" to=":J3_1_c2" fromLane="0" toLane="0" tl="J3_1" linkIndex="22" dir="s" state="M"/>
    <connection from=":J3_1_w3" to="J3_1_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_1_J3_1.L" to=":J3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_1_J2_1_bay_w0" to="J3_1_J2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J2_1" to=":J3_1_J2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J3_3_w0" to=":J3_3_c2" fromLane="0" toLane="0" tl="J3_3" linkIndex="10" dir="s" state="M"/>
    <connection from=":J3_3_w0" to="J3_3_J2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J3_3.L" to=":J3_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w1" to=":J3_3_c0" fromLane="0" toLane="0" tl="J3_3" linkIndex="8" dir="s" state="M"/>
    <connection from=":J3_3_w1" to="J3_3_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J3_3.L" to=":J3_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_w2" to=":J3_3_c1" fromLane="0" toLane="0" tl="J3_3" linkIndex="9" dir="s" state="M"/>
    <connection from=":J3_3_w2" to="J3_3_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2_3_J3_3" to=":J3_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_J2_3_bay_w0" to="J3_3_J2_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J2_3" to=":J3_3_J2_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_3_J3_2_bay_w0" to="J3_3_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J3_2" to=":J3_3_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_c0" to=":J4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w0" to="J4_0_J3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_0_J4_0" to=":J4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_0_w1" to=":J4_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_0_w1" to="J4_0_J5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_0_J4_0" to=":J4_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c0" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_c2" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w0" to=":J4_1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w0" to="J4_1_J3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_1" to=":J4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w1" to=":J4_1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w1" to="J4_1_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J4_1" to=":J4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_w2" to=":J4_1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_1_w2" to="J4_1_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_1_J4_1" to=":J4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_J3_1_bay_w0" to="J4_1_J3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J3_1" to=":J4_1_J3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_1_J5_1_bay_w0" to="J4_1_J5_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J5_1" to=":J4_1_J5_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c0" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c1" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c2" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_c3" to=":J4_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w0" to=":J4_2_c3" fromLane="0" toLane="0" tl="J4_2" linkIndex="19" dir="s" state="M"/>
    <connection from=":J4_2_w0" to="J4_2_J3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J4_2" to=":J4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w1" to=":J4_2_c0" fromLane="0" toLane="0" tl="J4_2" linkIndex="16" dir="s" state="M"/>
    <connection from=":J4_2_w1" to="J4_2_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J4_2.L" to=":J4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w2" to=":J4_2_c1" fromLane="0" toLane="0" tl="J4_2" linkIndex="17" dir="s" state="M"/>
    <connection from=":J4_2_w2" to="J4_2_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J4_2" to=":J4_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_w3" to=":J4_2_c2" fromLane="0" toLane="0" tl="J4_2" linkIndex="18" dir="s" state="M"/>
    <connection from=":J4_2_w3" to="J4_2_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_2_J4_2.L" to=":J4_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J3_2_bay_w0" to="J4_2_J3_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J3_2" to=":J4_2_J3_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2_J5_2_bay_w0" to="J4_2_J5_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J5_2" to=":J4_2_J5_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c0" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c1" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_c2" to=":J4_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w0" to=":J4_3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w0" to="J4_3_J3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_3_J4_3" to=":J4_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w1" to=":J4_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w1" to="J4_3_J5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J4_3" to=":J4_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_w2" to=":J4_3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J4_3_w2" to="J4_3_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J3_3_J4_3" to=":J4_3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_3_J3_3_bay_w0" to="J4_3_J3_3.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J3_3" to=":J4_3_J3_3_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_c0" to=":J5_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_w0" to="J5_0_J4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J5_0" to=":J5_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_w1" to=":J5_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_0_w1" to="J5_0_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_0_J5_0" to=":J5_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_0_J5_1_bay_w0" to="J5_0_J5_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_0_J5_1" to=":J5_0_J5_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c0" to=":J5_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c1" to=":J5_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_c2" to=":J5_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w0" to=":J5_1_c2" fromLane="0" toLane="0" tl="J5_1" linkIndex="11" dir="s" state="M"/>
    <connection from=":J5_1_w0" to="J5_1_J4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J5_1" to=":J5_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w1" to=":J5_1_c0" fromLane="0" toLane="0" tl="J5_1" linkIndex="9" dir="s" state="M"/>
    <connection from=":J5_1_w1" to="J5_1_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_0_J5_1.L" to=":J5_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_w2" to=":J5_1_c1" fromLane="0" toLane="0" tl="J5_1" linkIndex="10" dir="s" state="M"/>
    <connection from=":J5_1_w2" to="J5_1_J5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_1_J5_1.L" to=":J5_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_1_J5_2_bay_w0" to="J5_1_J5_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J5_2" to=":J5_1_J5_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c0" to=":J5_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c1" to=":J5_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_c2" to=":J5_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w0" to=":J5_2_c2" fromLane="0" toLane="0" tl="J5_2" linkIndex="11" dir="s" state="M"/>
    <connection from=":J5_2_w0" to="J5_2_J4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_3_J5_2" to=":J5_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w1" to=":J5_2_c0" fromLane="0" toLane="0" tl="J5_2" linkIndex="9" dir="s" state="M"/>
    <connection from=":J5_2_w1" to="J5_2_J5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_1_J5_2.L" to=":J5_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_w2" to=":J5_2_c1" fromLane="0" toLane="0" tl="J5_2" linkIndex="10" dir="s" state="M"/>
    <connection from=":J5_2_w2" to="J5_2_J5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_2_J5_2.L" to=":J5_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2_J4_2_bay_w0" to="J5_2_J4_2.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J4_2" to=":J5_2_J4_2_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_c0" to=":J5_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_w0" to="J5_3_J4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J5_2_J5_3" to=":J5_3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_3_w1" to=":J5_3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J5_3_w1" to="J5_3_J5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J4_3_J5_3" to=":J5_3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
