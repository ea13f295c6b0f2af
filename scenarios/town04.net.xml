<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:41:29.395674+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town04.nod.xml"/>
        <edge-files value="town04.edg.xml"/>
        <connection-files value="town04.con.xml"/>
        <type-files value="town04.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/town04.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-70.00,-1.00,970.00,601.00" origBoundary="-70.00,-1.00,970.00,601.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.20"/>
    <type id="highway" priority="7" numLanes="2" speed="22.22" disallow="pedestrian bicycle" width="3.20"/>
    <type id="highway_ramp" priority="2" numLanes="1" speed="13.89" disallow="pedestrian bicycle" width="3.20"/>
    <type id="overpass" priority="3" numLanes="2" speed="13.89" disallow="pedestrian bicycle" width="3.20"/>
    <type id="street" priority="2" numLanes="1" speed="11.11" width="3.20"/>

    <edge id=":I_E0_0" function="internal">
        <lane id=":I_E0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="894.20,100.25 894.20,100.13"/>
        <lane id=":I_E0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="897.40,100.25 897.39,99.87"/>
    </edge>
    <edge id=":I_E1_0" function="internal">
        <lane id=":I_E1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="894.20,499.87 894.20,499.75"/>
        <lane id=":I_E1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="897.39,500.13 897.40,499.75"/>
    </edge>
    <edge id=":I_Ea_0" function="internal">
        <lane id=":I_Ea_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="894.20,172.68 894.20,162.57"/>
        <lane id=":I_Ea_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="897.40,172.68 897.40,162.57"/>
    </edge>
    <edge id=":I_Ea_2" function="internal">
        <lane id=":I_Ea_2_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="890.24,171.59 891.92,169.09 893.16,167.34 893.94,165.46 894.20,162.57"/>
    </edge>
    <edge id=":I_Eb_0" function="internal">
        <lane id=":I_Eb_0_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="894.20,437.43 893.94,434.54 893.16,432.66 891.92,430.91 890.24,428.41"/>
    </edge>
    <edge id=":I_Eb_1" function="internal">
        <lane id=":I_Eb_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="894.20,437.43 894.20,427.32"/>
        <lane id=":I_Eb_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="897.40,437.43 897.40,427.32"/>
    </edge>
    <edge id=":I_N0_0" function="internal">
        <lane id=":I_N0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="100.13,594.20 100.25,594.20"/>
        <lane id=":I_N0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="99.87,597.39 100.25,597.40"/>
    </edge>
    <edge id=":I_N1_0" function="internal">
        <lane id=":I_N1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="799.75,594.20 799.87,594.20"/>
        <lane id=":I_N1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="799.75,597.40 800.13,597.39"/>
    </edge>
    <edge id=":I_S0_0" function="internal">
        <lane id=":I_S0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="100.25,5.80 100.13,5.80"/>
        <lane id=":I_S0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="100.25,2.60 99.87,2.61"/>
    </edge>
    <edge id=":I_S1_0" function="internal">
        <lane id=":I_S1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="799.87,5.80 799.75,5.80"/>
        <lane id=":I_S1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="800.13,2.61 799.75,2.60"/>
    </edge>
    <edge id=":I_W0_0" function="internal">
        <lane id=":I_W0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="5.80,100.13 5.80,100.25"/>
        <lane id=":I_W0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="2.61,99.87 2.60,100.25"/>
    </edge>
    <edge id=":I_W1_0" function="internal">
        <lane id=":I_W1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="5.80,499.75 5.80,499.87"/>
        <lane id=":I_W1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="2.60,499.75 2.61,500.13"/>
    </edge>
    <edge id=":I_Wa_0" function="internal">
        <lane id=":I_Wa_0_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="5.80,162.57 6.06,165.46 6.84,167.34 8.08,169.09 9.76,171.59"/>
    </edge>
    <edge id=":I_Wa_1" function="internal">
        <lane id=":I_Wa_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="5.80,162.57 5.80,172.68"/>
        <lane id=":I_Wa_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="2.60,162.57 2.60,172.68"/>
    </edge>
    <edge id=":I_Wb_0" function="internal">
        <lane id=":I_Wb_0_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="9.76,428.41 8.08,430.91 6.84,432.66 6.06,434.54 5.80,437.43"/>
    </edge>
    <edge id=":I_Wb_1" function="internal">
        <lane id=":I_Wb_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="5.80,427.32 5.80,437.43"/>
        <lane id=":I_Wb_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="2.60,427.32 2.60,437.43"/>
    </edge>
    <edge id=":O_E0_0" function="internal">
        <lane id=":O_E0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="905.79,99.62 905.80,100.00"/>
        <lane id=":O_E0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="902.60,99.87 902.60,100.00"/>
    </edge>
    <edge id=":O_E1_0" function="internal">
        <lane id=":O_E1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="905.80,500.00 905.79,500.38"/>
        <lane id=":O_E1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="902.60,500.00 902.60,500.13"/>
    </edge>
    <edge id=":O_Ea_0" function="internal">
        <lane id=":O_Ea_0_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="905.80,162.57 906.06,165.46 906.84,167.34 908.08,169.09 909.76,171.59"/>
    </edge>
    <edge id=":O_Ea_1" function="internal">
        <lane id=":O_Ea_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="905.80,162.57 905.80,172.68"/>
        <lane id=":O_Ea_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="902.60,162.57 902.60,172.68"/>
    </edge>
    <edge id=":O_Eb_0" function="internal">
        <lane id=":O_Eb_0_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="909.76,428.41 908.08,430.91 906.84,432.66 906.06,434.54 905.80,437.43"/>
    </edge>
    <edge id=":O_Eb_1" function="internal">
        <lane id=":O_Eb_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="905.80,427.32 905.80,437.43"/>
        <lane id=":O_Eb_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="902.60,427.32 902.60,437.43"/>
    </edge>
    <edge id=":O_N0_0" function="internal">
        <lane id=":O_N0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="100.00,605.80 99.62,605.79"/>
        <lane id=":O_N0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="100.00,602.60 99.87,602.60"/>
    </edge>
    <edge id=":O_N1_0" function="internal">
        <lane id=":O_N1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="800.38,605.79 800.00,605.80"/>
        <lane id=":O_N1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="800.13,602.60 800.00,602.60"/>
    </edge>
    <edge id=":O_S0_0" function="internal">
        <lane id=":O_S0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="99.62,-5.79 100.00,-5.80"/>
        <lane id=":O_S0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="99.87,-2.60 100.00,-2.60"/>
    </edge>
    <edge id=":O_S1_0" function="internal">
        <lane id=":O_S1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="800.00,-5.80 800.38,-5.79"/>
        <lane id=":O_S1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="800.00,-2.60 800.13,-2.60"/>
    </edge>
    <edge id=":O_W0_0" function="internal">
        <lane id=":O_W0_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="-5.80,100.00 -5.79,99.62"/>
        <lane id=":O_W0_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="-2.60,100.00 -2.60,99.87"/>
    </edge>
    <edge id=":O_W1_0" function="internal">
        <lane id=":O_W1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="-5.79,500.38 -5.80,500.00"/>
        <lane id=":O_W1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.25" width="3.20" shape="-2.60,500.13 -2.60,500.00"/>
    </edge>
    <edge id=":O_Wa_0" function="internal">
        <lane id=":O_Wa_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="-5.80,172.68 -5.80,162.57"/>
        <lane id=":O_Wa_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="-2.60,172.68 -2.60,162.57"/>
    </edge>
    <edge id=":O_Wa_2" function="internal">
        <lane id=":O_Wa_2_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="-9.76,171.59 -8.08,169.09 -6.84,167.34 -6.06,165.46 -5.80,162.57"/>
    </edge>
    <edge id=":O_Wb_0" function="internal">
        <lane id=":O_Wb_0_0" index="0" disallow="pedestrian bicycle" speed="14.36" length="10.09" width="3.20" shape="-5.80,437.43 -6.06,434.54 -6.84,432.66 -8.08,430.91 -9.76,428.41"/>
    </edge>
    <edge id=":O_Wb_1" function="internal">
        <lane id=":O_Wb_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="-5.80,437.43 -5.80,427.32"/>
        <lane id=":O_Wb_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="10.11" width="3.20" shape="-2.60,437.43 -2.60,427.32"/>
    </edge>
    <edge id=":T0_0_0" function="internal">
        <lane id=":T0_0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="198.40,155.20 198.82,152.22 200.10,150.10 202.23,148.83 205.20,148.40"/>
    </edge>
    <edge id=":T0_0_1" function="internal">
        <lane id=":T0_0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="205.20,151.60 203.62,151.82 202.50,152.50 201.82,153.62 201.60,155.20"/>
    </edge>
    <edge id=":T0_0_c0" function="crossing" crossingEdges="T0_0_T0_1 T0_1_T0_0">
        <lane id=":T0_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,153.20 196.80,153.20" outlineShape="203.30,155.20 196.70,155.20 195.36,151.20 195.09,152.02 194.80,155.20 196.80,155.20 196.80,151.20 203.20,151.20 205.20,153.20 204.59,153.26 204.09,153.42 203.70,153.70 203.42,154.09 203.26,154.59"/>
    </edge>
    <edge id=":T0_0_w0" function="walkingarea">
        <lane id=":T0_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="205.20,146.80 205.20,144.80 202.02,145.09 199.42,145.96 197.40,147.40 195.96,149.42 195.09,152.02 194.80,155.20 196.80,155.20 197.03,152.63 197.73,150.53 198.90,148.90 200.53,147.73 202.63,147.03"/>
    </edge>
    <edge id=":T0_0_w1" function="walkingarea">
        <lane id=":T0_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="203.20,155.20 205.20,155.20 205.20,153.20 204.59,153.26 204.09,153.42 203.70,153.70 203.42,154.09 203.26,154.59"/>
    </edge>
    <edge id=":T0_1_0" function="internal">
        <lane id=":T0_1_0_0" index="0" disallow="pedestrian bicycle" speed="8.70" length="12.81" width="3.20" shape="198.40,317.10 197.86,311.72 196.25,307.88 193.80,305.77"/>
    </edge>
    <edge id=":T0_1_1" function="internal">
        <lane id=":T0_1_1_0" index="0" disallow="pedestrian" speed="11.11" length="31.00" width="3.20" shape="198.40,317.10 198.40,286.10"/>
    </edge>
    <edge id=":T0_1_2" function="internal">
        <lane id=":T0_1_2_0" index="0" disallow="pedestrian" speed="10.43" length="7.84" width="3.20" shape="198.40,317.10 199.10,309.29"/>
    </edge>
    <edge id=":T0_1_14" function="internal">
        <lane id=":T0_1_14_0" index="0" disallow="pedestrian bicycle" speed="8.70" length="4.15" width="3.20" shape="193.80,305.77 193.56,305.57 189.80,304.80"/>
    </edge>
    <edge id=":T0_1_15" function="internal">
        <lane id=":T0_1_15_0" index="0" disallow="pedestrian" speed="10.43" length="17.01" width="3.20" shape="199.10,309.29 199.14,308.92 201.35,303.07 205.04,299.57 210.20,298.40"/>
    </edge>
    <edge id=":T0_1_3" function="internal">
        <lane id=":T0_1_3_0" index="0" disallow="pedestrian" speed="8.02" length="10.26" width="3.20" shape="210.20,308.00 206.44,308.57 203.75,310.27 202.14,313.12"/>
    </edge>
    <edge id=":T0_1_4" function="internal">
        <lane id=":T0_1_4_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="20.73" width="3.20" shape="210.20,308.00 204.06,307.50 199.88,306.40 195.75,305.30 189.80,304.80"/>
        <lane id=":T0_1_4_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="20.73" width="3.20" shape="210.20,304.80 204.06,304.30 199.88,303.20 195.75,302.10 189.80,301.60"/>
    </edge>
    <edge id=":T0_1_6" function="internal">
        <lane id=":T0_1_6_0" index="0" disallow="pedestrian" speed="9.86" length="3.88" width="3.20" shape="210.20,301.60 206.39,300.88"/>
    </edge>
    <edge id=":T0_1_16" function="internal">
        <lane id=":T0_1_16_0" index="0" disallow="pedestrian" speed="8.02" length="4.02" width="3.20" shape="202.14,313.12 201.60,317.10"/>
    </edge>
    <edge id=":T0_1_17" function="internal">
        <lane id=":T0_1_17_0" index="0" disallow="pedestrian" speed="9.86" length="18.21" width="3.20" shape="206.39,300.88 205.04,300.63 201.35,297.73 199.14,292.88 198.40,286.10"/>
    </edge>
    <edge id=":T0_1_7" function="internal">
        <lane id=":T0_1_7_0" index="0" disallow="pedestrian" speed="8.02" length="10.19" width="3.20" shape="201.60,286.10 202.14,290.08 203.75,292.93 206.20,294.48"/>
    </edge>
    <edge id=":T0_1_8" function="internal">
        <lane id=":T0_1_8_0" index="0" disallow="pedestrian" speed="11.11" length="31.00" width="3.20" shape="201.60,286.10 201.60,317.10"/>
    </edge>
    <edge id=":T0_1_9" function="internal">
        <lane id=":T0_1_9_0" index="0" disallow="pedestrian bicycle" speed="9.86" length="6.52" width="3.20" shape="201.60,286.10 200.89,292.58"/>
    </edge>
    <edge id=":T0_1_18" function="internal">
        <lane id=":T0_1_18_0" index="0" disallow="pedestrian" speed="8.02" length="4.09" width="3.20" shape="206.20,294.48 206.44,294.63 210.20,295.20"/>
    </edge>
    <edge id=":T0_1_19" function="internal">
        <lane id=":T0_1_19_0" index="0" disallow="pedestrian bicycle" speed="9.86" length="15.57" width="3.20" shape="200.89,292.58 200.86,292.88 198.65,297.73 194.96,300.63 189.80,301.60"/>
    </edge>
    <edge id=":T0_1_10" function="internal">
        <lane id=":T0_1_10_0" index="0" disallow="pedestrian bicycle" speed="8.02" length="10.26" width="3.20" shape="189.80,295.20 193.56,294.63 196.25,292.92 197.86,290.08"/>
    </edge>
    <edge id=":T0_1_11" function="internal">
        <lane id=":T0_1_11_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="20.40" width="3.20" shape="189.80,295.20 210.20,295.20"/>
        <lane id=":T0_1_11_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="20.40" width="3.20" shape="189.80,298.40 210.20,298.40"/>
    </edge>
    <edge id=":T0_1_13" function="internal">
        <lane id=":T0_1_13_0" index="0" disallow="pedestrian bicycle" speed="10.43" length="5.04" width="3.20" shape="189.80,298.40 194.71,299.51"/>
    </edge>
    <edge id=":T0_1_20" function="internal">
        <lane id=":T0_1_20_0" index="0" disallow="pedestrian bicycle" speed="8.02" length="4.02" width="3.20" shape="197.86,290.08 198.40,286.10"/>
    </edge>
    <edge id=":T0_1_21" function="internal">
        <lane id=":T0_1_21_0" index="0" disallow="pedestrian bicycle" speed="10.43" length="19.81" width="3.20" shape="194.71,299.51 194.96,299.57 198.65,303.07 200.86,308.92 201.60,317.10"/>
    </edge>
    <edge id=":T0_1_c0" function="crossing" crossingEdges="T0_1_T0_2 T0_2_T0_1">
        <lane id=":T0_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,315.10 196.80,315.10" outlineShape="203.30,317.10 196.70,317.10 196.61,313.83 196.45,313.10 203.93,313.10 203.39,314.81"/>
    </edge>
    <edge id=":T0_1_c1" function="crossing" crossingEdges="T0_1_T1_1 T1_1_T0_1.L">
        <lane id=":T0_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="208.20,293.60 208.20,309.60" outlineShape="210.20,293.60 210.20,309.60 208.06,309.81 206.31,310.43 206.20,310.52 206.20,292.68 206.31,292.77 208.06,293.39"/>
    </edge>
    <edge id=":T0_1_c2" function="crossing" crossingEdges="T0_1_T0_0 T0_0_T0_1">
        <lane id=":T0_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,288.10 203.20,288.10" outlineShape="196.70,286.10 203.30,286.10 203.39,288.39 203.93,290.10 196.07,290.10 196.61,288.39"/>
    </edge>
    <edge id=":T0_1_c3" function="crossing" crossingEdges="T0_1_XW_in XW_in_T0_1">
        <lane id=":T0_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="191.80,306.40,-0.12 191.80,293.60,-0.12" outlineShape="189.80,306.40,-0.12 189.80,293.60,-0.12 191.94,293.39 193.69,292.77 193.79,292.69 193.80,292.68,-0.12 193.80,307.71,-0.12 193.80,307.71 193.69,307.59 191.94,306.70"/>
    </edge>
    <edge id=":T0_1_w0" function="walkingarea">
        <lane id=":T0_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.90" width="4.00" shape="189.80,306.40,-0.12 194.80,317.10 196.80,317.10 196.61,313.83 196.02,311.16 195.05,309.08 193.69,307.59 191.94,306.70"/>
    </edge>
    <edge id=":T0_1_w1" function="walkingarea">
        <lane id=":T0_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.23" width="4.00" shape="203.20,317.10 205.20,317.10 210.20,312.10 210.20,309.60 208.06,309.81 206.31,310.43 204.95,311.48 203.98,312.93 203.39,314.81"/>
    </edge>
    <edge id=":T0_1_w2" function="walkingarea">
        <lane id=":T0_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.23" width="4.00" shape="210.20,293.60 210.20,291.10 205.20,286.10 203.20,286.10 203.39,288.39 203.98,290.27 204.95,291.72 206.31,292.77 208.06,293.39"/>
    </edge>
    <edge id=":T0_1_w3" function="walkingarea">
        <lane id=":T0_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.06" width="4.00" shape="196.80,286.10 194.80,286.10 189.80,293.60,-0.12 191.94,293.39 193.69,292.77 195.05,291.73 196.02,290.27 196.61,288.39"/>
    </edge>
    <edge id=":T0_1_T1_1_bay_0" function="internal">
        <lane id=":T0_1_T1_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="278.00,295.20 282.21,294.70 285.00,293.60 287.79,292.50 292.00,292.00"/>
        <lane id=":T0_1_T1_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="278.00,298.40 282.21,297.90 285.00,296.80 287.79,295.70 292.00,295.20"/>
        <lane id=":T0_1_T1_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="278.00,298.40 292.00,298.40"/>
    </edge>
    <edge id=":T0_1_T1_1_bay_w0" function="walkingarea">
        <lane id=":T0_1_T1_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="292.00,290.40 292.00,287.90 288.97,288.14 286.77,288.73 285.00,289.50 283.23,290.27 281.03,290.86 278.00,291.10 278.00,293.60 281.03,293.36 283.23,292.77 285.00,292.00 286.77,291.23 288.97,290.64"/>
    </edge>
    <edge id=":T0_2_0" function="internal">
        <lane id=":T0_2_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="205.20,451.60 202.22,451.18 200.10,449.90 198.82,447.78 198.40,444.80"/>
    </edge>
    <edge id=":T0_2_1" function="internal">
        <lane id=":T0_2_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="201.60,444.80 201.82,446.38 202.50,447.50 203.62,448.17 205.20,448.40"/>
    </edge>
    <edge id=":T0_2_c0" function="crossing" crossingEdges="T0_2_T1_2 T1_2_T0_2">
        <lane id=":T0_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,446.80 203.20,453.20" outlineShape="205.20,446.80 205.20,453.20 201.20,454.64 202.02,454.91 205.20,455.20 205.20,453.20 201.20,453.20 201.20,446.80 203.20,444.80 203.26,445.41 203.42,445.91 203.70,446.30 204.09,446.58 204.59,446.74"/>
    </edge>
    <edge id=":T0_2_w0" function="walkingarea">
        <lane id=":T0_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="196.80,444.80 194.80,444.80 195.09,447.98 195.96,450.58 197.40,452.60 199.42,454.04 202.02,454.91 205.20,455.20 205.20,453.20 202.63,452.97 200.53,452.27 198.90,451.10 197.73,449.47 197.03,447.37"/>
    </edge>
    <edge id=":T0_2_w1" function="walkingarea">
        <lane id=":T0_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="205.20,446.80 205.20,444.80 203.20,444.80 203.26,445.41 203.42,445.91 203.70,446.30 204.09,446.58 204.59,446.74"/>
    </edge>
    <edge id=":T1_0_0" function="internal">
        <lane id=":T1_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="323.40,160.20 322.86,156.44 321.25,153.75 318.56,152.14 314.80,151.60"/>
    </edge>
    <edge id=":T1_0_1" function="internal">
        <lane id=":T1_0_1_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="323.40,160.20 324.14,155.04 326.35,151.35 330.04,149.14 335.20,148.40"/>
    </edge>
    <edge id=":T1_0_2" function="internal">
        <lane id=":T1_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="335.20,151.60 331.44,152.14 328.75,153.75 327.28,156.20"/>
    </edge>
    <edge id=":T1_0_3" function="internal">
        <lane id=":T1_0_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="335.20,151.60 314.80,151.60"/>
    </edge>
    <edge id=":T1_0_6" function="internal">
        <lane id=":T1_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="327.28,156.20 327.14,156.44 326.60,160.20"/>
    </edge>
    <edge id=":T1_0_4" function="internal">
        <lane id=":T1_0_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="314.80,148.40 335.20,148.40"/>
    </edge>
    <edge id=":T1_0_5" function="internal">
        <lane id=":T1_0_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="314.80,148.40 319.76,149.11"/>
    </edge>
    <edge id=":T1_0_7" function="internal">
        <lane id=":T1_0_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="319.76,149.11 319.96,149.14 323.65,151.35 325.86,155.04 326.60,160.20"/>
    </edge>
    <edge id=":T1_0_c0" function="crossing" crossingEdges="T1_0_T1_1 T1_1_T1_0">
        <lane id=":T1_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.20,158.20 321.80,158.20" outlineShape="328.20,160.20 321.80,160.20 321.61,158.06 321.02,156.31 320.94,156.20 329.06,156.20 328.98,156.31 328.39,158.06"/>
    </edge>
    <edge id=":T1_0_c1" function="crossing" crossingEdges="T1_0_T2_0 T2_0_T1_0">
        <lane id=":T1_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="333.20,146.80 333.20,153.20" outlineShape="335.20,146.70 335.20,153.30 333.06,153.39 331.31,153.98 331.20,154.06 331.20,146.80"/>
    </edge>
    <edge id=":T1_0_c2" function="crossing" crossingEdges="T1_0_T0_0 T0_0_T1_0">
        <lane id=":T1_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,153.20 316.80,146.80" outlineShape="314.80,153.30 314.80,146.70 318.80,146.80 318.80,154.06 318.69,153.98 316.94,153.39"/>
    </edge>
    <edge id=":T1_0_w0" function="walkingarea">
        <lane id=":T1_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="314.80,153.20 314.80,155.20 319.80,160.20 321.80,160.20 321.61,158.06 321.02,156.31 320.05,154.95 318.69,153.98 316.94,153.39"/>
    </edge>
    <edge id=":T1_0_w1" function="walkingarea">
        <lane id=":T1_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="328.20,160.20 330.20,160.20 335.20,155.20 335.20,153.20 333.06,153.39 331.31,153.98 329.95,154.95 328.98,156.31 328.39,158.06"/>
    </edge>
    <edge id=":T1_0_w2" function="walkingarea">
        <lane id=":T1_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="331.20,146.80 335.20,146.80 335.20,144.80 314.80,144.80 314.80,146.80 318.80,146.80"/>
    </edge>
    <edge id=":T1_1_0" function="internal">
        <lane id=":T1_1_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="323.40,316.60 322.89,311.44 321.38,307.75 319.30,305.94"/>
    </edge>
    <edge id=":T1_1_1" function="internal">
        <lane id=":T1_1_1_0" index="0" disallow="pedestrian" speed="11.11" length="33.20" width="3.20" shape="323.40,316.60 323.40,283.40"/>
    </edge>
    <edge id=":T1_1_2" function="internal">
        <lane id=":T1_1_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="323.40,316.60 324.11,308.64"/>
    </edge>
    <edge id=":T1_1_14" function="internal">
        <lane id=":T1_1_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="319.30,305.94 318.84,305.54 315.30,304.80"/>
    </edge>
    <edge id=":T1_1_15" function="internal">
        <lane id=":T1_1_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="324.11,308.64 326.22,302.95 329.76,299.54 334.70,298.40"/>
    </edge>
    <edge id=":T1_1_3" function="internal">
        <lane id=":T1_1_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="334.70,308.00 331.16,308.54 328.62,310.15 327.24,312.60"/>
    </edge>
    <edge id=":T1_1_4" function="internal">
        <lane id=":T1_1_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="334.70,308.00 328.90,307.50 325.00,306.40 321.10,305.30 315.30,304.80"/>
        <lane id=":T1_1_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="334.70,304.80 328.90,304.30 325.00,303.20 321.10,302.10 315.30,301.60"/>
    </edge>
    <edge id=":T1_1_6" function="internal">
        <lane id=":T1_1_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="334.70,301.60 329.96,300.51"/>
    </edge>
    <edge id=":T1_1_16" function="internal">
        <lane id=":T1_1_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="327.24,312.60 327.11,312.84 326.60,316.60"/>
    </edge>
    <edge id=":T1_1_17" function="internal">
        <lane id=":T1_1_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="329.96,300.51 329.76,300.46 326.23,297.05 324.11,291.36 323.40,283.40"/>
    </edge>
    <edge id=":T1_1_7" function="internal">
        <lane id=":T1_1_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="326.60,283.40 327.11,288.56 328.62,292.25 330.70,294.06"/>
    </edge>
    <edge id=":T1_1_8" function="internal">
        <lane id=":T1_1_8_0" index="0" disallow="pedestrian" speed="11.11" length="33.20" width="3.20" shape="326.60,283.40 326.60,316.60"/>
    </edge>
    <edge id=":T1_1_9" function="internal">
        <lane id=":T1_1_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="326.60,283.40 325.89,291.36"/>
    </edge>
    <edge id=":T1_1_18" function="internal">
        <lane id=":T1_1_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="330.70,294.06 331.16,294.46 334.70,295.20"/>
    </edge>
    <edge id=":T1_1_19" function="internal">
        <lane id=":T1_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="325.89,291.36 323.78,297.05 320.24,300.46 315.30,301.60"/>
    </edge>
    <edge id=":T1_1_10" function="internal">
        <lane id=":T1_1_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="315.30,292.00 318.84,291.46 321.38,289.85 322.76,287.40"/>
    </edge>
    <edge id=":T1_1_11" function="internal">
        <lane id=":T1_1_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="315.30,292.00 321.10,292.50 325.00,293.60 328.90,294.70 334.70,295.20"/>
        <lane id=":T1_1_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="315.30,295.20 321.10,295.70 325.00,296.80 328.90,297.90 334.70,298.40"/>
    </edge>
    <edge id=":T1_1_13" function="internal">
        <lane id=":T1_1_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="315.30,298.40 320.04,299.49"/>
    </edge>
    <edge id=":T1_1_20" function="internal">
        <lane id=":T1_1_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="322.76,287.40 322.89,287.16 323.40,283.40"/>
    </edge>
    <edge id=":T1_1_21" function="internal">
        <lane id=":T1_1_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="320.04,299.49 320.24,299.54 323.77,302.95 325.89,308.64 326.60,316.60"/>
    </edge>
    <edge id=":T1_1_c0" function="crossing" crossingEdges="T1_1_T1_2 T1_2_T1_1">
        <lane id=":T1_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.20,314.60 321.80,314.60" outlineShape="328.20,316.60 321.80,316.60 321.62,313.48 321.43,312.60 329.00,312.60 328.92,312.71 328.38,314.46"/>
    </edge>
    <edge id=":T1_1_c1" function="crossing" crossingEdges="T1_1_T2_1 T2_1_T1_1.L">
        <lane id=":T1_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="332.70,293.60 332.70,309.60" outlineShape="334.70,293.60 334.70,309.60 332.71,309.79 331.09,310.38 330.70,310.68 330.70,292.03 331.09,292.47 332.71,293.32"/>
    </edge>
    <edge id=":T1_1_c2" function="crossing" crossingEdges="T1_1_T1_0 T1_0_T1_1">
        <lane id=":T1_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="321.80,285.40 328.20,285.40" outlineShape="321.80,283.40 328.20,283.40 328.38,286.52 328.57,287.40 321.00,287.40 321.08,287.29 321.62,285.54"/>
    </edge>
    <edge id=":T1_1_c3" function="crossing" crossingEdges="T1_1_T0_1 T0_1_T1_1.L">
        <lane id=":T1_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="317.30,306.40 317.30,290.40" outlineShape="315.30,306.40 315.30,290.40 317.29,290.21 318.91,289.62 319.30,289.32 319.30,307.97 318.91,307.53 317.29,306.68"/>
    </edge>
    <edge id=":T1_1_w0" function="walkingarea">
        <lane id=":T1_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="315.30,306.40 315.30,308.90 319.80,316.60 321.80,316.60 321.62,313.48 321.08,310.93 320.17,308.95 318.91,307.53 317.29,306.68"/>
    </edge>
    <edge id=":T1_1_w1" function="walkingarea">
        <lane id=":T1_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="328.20,316.60 330.20,316.60 334.70,312.10 334.70,309.60 332.71,309.79 331.09,310.38 329.83,311.35 328.92,312.71 328.38,314.46"/>
    </edge>
    <edge id=":T1_1_w2" function="walkingarea">
        <lane id=":T1_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="334.70,293.60 334.70,291.10 330.20,283.40 328.20,283.40 328.38,286.52 328.92,289.07 329.83,291.05 331.09,292.47 332.71,293.32"/>
    </edge>
    <edge id=":T1_1_w3" function="walkingarea">
        <lane id=":T1_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="321.80,283.40 319.80,283.40 315.30,287.90 315.30,290.40 317.29,290.21 318.91,289.62 320.17,288.65 321.08,287.29 321.62,285.54"/>
    </edge>
    <edge id=":T1_1_T0_1_bay_0" function="internal">
        <lane id=":T1_1_T0_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="247.00,304.80 242.79,305.30 240.00,306.40 237.21,307.50 233.00,308.00"/>
        <lane id=":T1_1_T0_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="247.00,301.60 242.79,302.10 240.00,303.20 237.21,304.30 233.00,304.80"/>
        <lane id=":T1_1_T0_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="247.00,301.60 233.00,301.60"/>
    </edge>
    <edge id=":T1_1_T0_1_bay_w0" function="walkingarea">
        <lane id=":T1_1_T0_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="233.00,309.60 233.00,312.10 236.03,311.86 238.23,311.27 240.00,310.50 241.77,309.73 243.97,309.14 247.00,308.90 247.00,306.40 243.97,306.64 241.77,307.23 240.00,308.00 238.23,308.77 236.03,309.36"/>
    </edge>
    <edge id=":T1_1_T2_1_bay_0" function="internal">
        <lane id=":T1_1_T2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,295.20 407.21,294.70 410.00,293.60 412.79,292.50 417.00,292.00"/>
        <lane id=":T1_1_T2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,298.40 407.21,297.90 410.00,296.80 412.79,295.70 417.00,295.20"/>
        <lane id=":T1_1_T2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="403.00,298.40 417.00,298.40"/>
    </edge>
    <edge id=":T1_1_T2_1_bay_w0" function="walkingarea">
        <lane id=":T1_1_T2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="417.00,290.40 417.00,287.90 413.97,288.14 411.77,288.73 410.00,289.50 408.23,290.27 406.03,290.86 403.00,291.10 403.00,293.60 406.03,293.36 408.23,292.77 410.00,292.00 411.77,291.23 413.97,290.64"/>
    </edge>
    <edge id=":T1_2_0" function="internal">
        <lane id=":T1_2_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="335.20,451.60 314.80,451.60"/>
    </edge>
    <edge id=":T1_2_1" function="internal">
        <lane id=":T1_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="335.20,451.60 330.24,450.89"/>
    </edge>
    <edge id=":T1_2_6" function="internal">
        <lane id=":T1_2_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="330.24,450.89 330.04,450.86 326.35,448.65 324.14,444.96 323.40,439.80"/>
    </edge>
    <edge id=":T1_2_2" function="internal">
        <lane id=":T1_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="326.60,439.80 327.14,443.56 328.75,446.25 331.44,447.86 335.20,448.40"/>
    </edge>
    <edge id=":T1_2_3" function="internal">
        <lane id=":T1_2_3_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="326.60,439.80 325.86,444.96 323.65,448.65 319.96,450.86 314.80,451.60"/>
    </edge>
    <edge id=":T1_2_4" function="internal">
        <lane id=":T1_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="314.80,448.40 318.56,447.86 321.25,446.25 322.72,443.80"/>
    </edge>
    <edge id=":T1_2_5" function="internal">
        <lane id=":T1_2_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="314.80,448.40 335.20,448.40"/>
    </edge>
    <edge id=":T1_2_7" function="internal">
        <lane id=":T1_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="322.72,443.80 322.86,443.56 323.40,439.80"/>
    </edge>
    <edge id=":T1_2_c0" function="crossing" crossingEdges="T1_2_T2_2 T2_2_T1_2">
        <lane id=":T1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="333.20,446.80 333.20,453.20" outlineShape="335.20,446.80 335.20,453.20 331.20,453.20 331.20,445.94 331.31,446.02 333.06,446.61"/>
    </edge>
    <edge id=":T1_2_c1" function="crossing" crossingEdges="T1_2_T1_1 T1_1_T1_2">
        <lane id=":T1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="321.80,441.80 328.20,441.80" outlineShape="321.80,439.80 328.20,439.80 328.39,441.94 328.98,443.69 329.06,443.80 320.94,443.80 321.02,443.69 321.61,441.94"/>
    </edge>
    <edge id=":T1_2_c2" function="crossing" crossingEdges="T1_2_T0_2 T0_2_T1_2">
        <lane id=":T1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="316.80,453.20 316.80,446.80" outlineShape="314.80,453.20 314.80,446.80 316.94,446.61 318.69,446.02 318.80,445.94 318.80,453.20"/>
    </edge>
    <edge id=":T1_2_w0" function="walkingarea">
        <lane id=":T1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="318.80,453.20 314.80,453.20 314.80,455.20 335.20,455.20 335.20,453.20 331.20,453.20"/>
    </edge>
    <edge id=":T1_2_w1" function="walkingarea">
        <lane id=":T1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="335.20,446.80 335.20,444.80 330.20,439.80 328.20,439.80 328.39,441.94 328.98,443.69 329.95,445.05 331.31,446.02 333.06,446.61"/>
    </edge>
    <edge id=":T1_2_w2" function="walkingarea">
        <lane id=":T1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="321.80,439.80 319.80,439.80 314.80,444.80 314.80,446.80 316.94,446.61 318.69,446.02 320.05,445.05 321.02,443.69 321.61,441.94"/>
    </edge>
    <edge id=":T2_0_0" function="internal">
        <lane id=":T2_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="448.40,160.20 447.86,156.44 446.25,153.75 443.56,152.14 439.80,151.60"/>
    </edge>
    <edge id=":T2_0_1" function="internal">
        <lane id=":T2_0_1_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="448.40,160.20 449.14,155.04 451.35,151.35 455.04,149.14 460.20,148.40"/>
    </edge>
    <edge id=":T2_0_2" function="internal">
        <lane id=":T2_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="460.20,151.60 456.44,152.14 453.75,153.75 452.28,156.20"/>
    </edge>
    <edge id=":T2_0_3" function="internal">
        <lane id=":T2_0_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="460.20,151.60 439.80,151.60"/>
    </edge>
    <edge id=":T2_0_6" function="internal">
        <lane id=":T2_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="452.28,156.20 452.14,156.44 451.60,160.20"/>
    </edge>
    <edge id=":T2_0_4" function="internal">
        <lane id=":T2_0_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="439.80,148.40 460.20,148.40"/>
    </edge>
    <edge id=":T2_0_5" function="internal">
        <lane id=":T2_0_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="439.80,148.40 444.76,149.11"/>
    </edge>
    <edge id=":T2_0_7" function="internal">
        <lane id=":T2_0_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="444.76,149.11 444.96,149.14 448.65,151.35 450.86,155.04 451.60,160.20"/>
    </edge>
    <edge id=":T2_0_c0" function="crossing" crossingEdges="T2_0_T2_1 T2_1_T2_0">
        <lane id=":T2_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="453.20,158.20 446.80,158.20" outlineShape="453.20,160.20 446.80,160.20 446.61,158.06 446.02,156.31 445.94,156.20 454.06,156.20 453.98,156.31 453.39,158.06"/>
    </edge>
    <edge id=":T2_0_c1" function="crossing" crossingEdges="T2_0_T3_0 T3_0_T2_0">
        <lane id=":T2_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="458.20,146.80 458.20,153.20" outlineShape="460.20,146.70 460.20,153.30 458.06,153.39 456.31,153.98 456.20,154.06 456.20,146.80"/>
    </edge>
    <edge id=":T2_0_c2" function="crossing" crossingEdges="T2_0_T1_0 T1_0_T2_0">
        <lane id=":T2_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="441.80,153.20 441.80,146.80" outlineShape="439.80,153.30 439.80,146.70 443.80,146.80 443.80,154.06 443.69,153.98 441.94,153.39"/>
    </edge>
    <edge id=":T2_0_w0" function="walkingarea">
        <lane id=":T2_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="439.80,153.20 439.80,155.20 444.80,160.20 446.80,160.20 446.61,158.06 446.02,156.31 445.05,154.95 443.69,153.98 441.94,153.39"/>
    </edge>
    <edge id=":T2_0_w1" function="walkingarea">
        <lane id=":T2_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="453.20,160.20 455.20,160.20 460.20,155.20 460.20,153.20 458.06,153.39 456.31,153.98 454.95,154.95 453.98,156.31 453.39,158.06"/>
    </edge>
    <edge id=":T2_0_w2" function="walkingarea">
        <lane id=":T2_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="456.20,146.80 460.20,146.80 460.20,144.80 439.80,144.80 439.80,146.80 443.80,146.80"/>
    </edge>
    <edge id=":T2_1_0" function="internal">
        <lane id=":T2_1_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="448.40,316.60 447.89,311.44 446.37,307.75 444.30,305.94"/>
    </edge>
    <edge id=":T2_1_1" function="internal">
        <lane id=":T2_1_1_0" index="0" disallow="pedestrian" speed="11.11" length="33.20" width="3.20" shape="448.40,316.60 448.40,283.40"/>
    </edge>
    <edge id=":T2_1_2" function="internal">
        <lane id=":T2_1_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="448.40,316.60 449.11,308.64"/>
    </edge>
    <edge id=":T2_1_14" function="internal">
        <lane id=":T2_1_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="444.30,305.94 443.84,305.54 440.30,304.80"/>
    </edge>
    <edge id=":T2_1_15" function="internal">
        <lane id=":T2_1_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="449.11,308.64 451.22,302.95 454.76,299.54 459.70,298.40"/>
    </edge>
    <edge id=":T2_1_3" function="internal">
        <lane id=":T2_1_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="459.70,308.00 456.16,308.54 453.62,310.15 452.24,312.60"/>
    </edge>
    <edge id=":T2_1_4" function="internal">
        <lane id=":T2_1_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="459.70,308.00 453.90,307.50 450.00,306.40 446.10,305.30 440.30,304.80"/>
        <lane id=":T2_1_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="459.70,304.80 453.90,304.30 450.00,303.20 446.10,302.10 440.30,301.60"/>
    </edge>
    <edge id=":T2_1_6" function="internal">
        <lane id=":T2_1_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="459.70,301.60 454.96,300.51"/>
    </edge>
    <edge id=":T2_1_16" function="internal">
        <lane id=":T2_1_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="452.24,312.60 452.11,312.84 451.60,316.60"/>
    </edge>
    <edge id=":T2_1_17" function="internal">
        <lane id=":T2_1_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="454.96,300.51 454.76,300.46 451.23,297.05 449.11,291.36 448.40,283.40"/>
    </edge>
    <edge id=":T2_1_7" function="internal">
        <lane id=":T2_1_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="451.60,283.40 452.11,288.56 453.63,292.25 455.70,294.06"/>
    </edge>
    <edge id=":T2_1_8" function="internal">
        <lane id=":T2_1_8_0" index="0" disallow="pedestrian" speed="11.11" length="33.20" width="3.20" shape="451.60,283.40 451.60,316.60"/>
    </edge>
    <edge id=":T2_1_9" function="internal">
        <lane id=":T2_1_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="451.60,283.40 450.89,291.36"/>
    </edge>
    <edge id=":T2_1_18" function="internal">
        <lane id=":T2_1_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="455.70,294.06 456.16,294.46 459.70,295.20"/>
    </edge>
    <edge id=":T2_1_19" function="internal">
        <lane id=":T2_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="450.89,291.36 448.78,297.05 445.24,300.46 440.30,301.60"/>
    </edge>
    <edge id=":T2_1_10" function="internal">
        <lane id=":T2_1_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="440.30,292.00 443.84,291.46 446.38,289.85 447.76,287.40"/>
    </edge>
    <edge id=":T2_1_11" function="internal">
        <lane id=":T2_1_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="440.30,292.00 446.10,292.50 450.00,293.60 453.90,294.70 459.70,295.20"/>
        <lane id=":T2_1_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="440.30,295.20 446.10,295.70 450.00,296.80 453.90,297.90 459.70,298.40"/>
    </edge>
    <edge id=":T2_1_13" function="internal">
        <lane id=":T2_1_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="440.30,298.40 445.04,299.49"/>
    </edge>
    <edge id=":T2_1_20" function="internal">
        <lane id=":T2_1_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="447.76,287.40 447.89,287.16 448.40,283.40"/>
    </edge>
    <edge id=":T2_1_21" function="internal">
        <lane id=":T2_1_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="445.04,299.49 445.24,299.54 448.77,302.95 450.89,308.64 451.60,316.60"/>
    </edge>
    <edge id=":T2_1_c0" function="crossing" crossingEdges="T2_1_T2_2 T2_2_T2_1">
        <lane id=":T2_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="453.20,314.60 446.80,314.60" outlineShape="453.20,316.60 446.80,316.60 446.62,313.48 446.43,312.60 454.00,312.60 453.92,312.71 453.38,314.46"/>
    </edge>
    <edge id=":T2_1_c1" function="crossing" crossingEdges="T2_1_T3_1 T3_1_T2_1.L">
        <lane id=":T2_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="457.70,293.60 457.70,309.60" outlineShape="459.70,293.60 459.70,309.60 457.71,309.79 456.09,310.38 455.70,310.68 455.70,292.03 456.09,292.47 457.71,293.32"/>
    </edge>
    <edge id=":T2_1_c2" function="crossing" crossingEdges="T2_1_T2_0 T2_0_T2_1">
        <lane id=":T2_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.80,285.40 453.20,285.40" outlineShape="446.80,283.40 453.20,283.40 453.38,286.52 453.57,287.40 446.00,287.40 446.08,287.29 446.62,285.54"/>
    </edge>
    <edge id=":T2_1_c3" function="crossing" crossingEdges="T2_1_T1_1 T1_1_T2_1.L">
        <lane id=":T2_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="442.30,306.40 442.30,290.40" outlineShape="440.30,306.40 440.30,290.40 442.29,290.21 443.91,289.62 444.30,289.32 444.30,307.97 443.91,307.53 442.29,306.68"/>
    </edge>
    <edge id=":T2_1_w0" function="walkingarea">
        <lane id=":T2_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="440.30,306.40 440.30,308.90 444.80,316.60 446.80,316.60 446.62,313.48 446.08,310.93 445.17,308.95 443.91,307.53 442.29,306.68"/>
    </edge>
    <edge id=":T2_1_w1" function="walkingarea">
        <lane id=":T2_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="453.20,316.60 455.20,316.60 459.70,312.10 459.70,309.60 457.71,309.79 456.09,310.38 454.83,311.35 453.92,312.71 453.38,314.46"/>
    </edge>
    <edge id=":T2_1_w2" function="walkingarea">
        <lane id=":T2_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="459.70,293.60 459.70,291.10 455.20,283.40 453.20,283.40 453.38,286.52 453.92,289.07 454.83,291.05 456.09,292.47 457.71,293.32"/>
    </edge>
    <edge id=":T2_1_w3" function="walkingarea">
        <lane id=":T2_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="446.80,283.40 444.80,283.40 440.30,287.90 440.30,290.40 442.29,290.21 443.91,289.62 445.17,288.65 446.08,287.29 446.62,285.54"/>
    </edge>
    <edge id=":T2_1_T1_1_bay_0" function="internal">
        <lane id=":T2_1_T1_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="372.00,304.80 367.79,305.30 365.00,306.40 362.21,307.50 358.00,308.00"/>
        <lane id=":T2_1_T1_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="372.00,301.60 367.79,302.10 365.00,303.20 362.21,304.30 358.00,304.80"/>
        <lane id=":T2_1_T1_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="372.00,301.60 358.00,301.60"/>
    </edge>
    <edge id=":T2_1_T1_1_bay_w0" function="walkingarea">
        <lane id=":T2_1_T1_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="358.00,309.60 358.00,312.10 361.03,311.86 363.23,311.27 365.00,310.50 366.77,309.73 368.97,309.14 372.00,308.90 372.00,306.40 368.97,306.64 366.77,307.23 365.00,308.00 363.23,308.77 361.03,309.36"/>
    </edge>
    <edge id=":T2_1_T3_1_bay_0" function="internal">
        <lane id=":T2_1_T3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="528.00,295.20 532.21,294.70 535.00,293.60 537.79,292.50 542.00,292.00"/>
        <lane id=":T2_1_T3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="528.00,298.40 532.21,297.90 535.00,296.80 537.79,295.70 542.00,295.20"/>
        <lane id=":T2_1_T3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="528.00,298.40 542.00,298.40"/>
    </edge>
    <edge id=":T2_1_T3_1_bay_w0" function="walkingarea">
        <lane id=":T2_1_T3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="542.00,290.40 542.00,287.90 538.97,288.14 536.77,288.73 535.00,289.50 533.23,290.27 531.03,290.86 528.00,291.10 528.00,293.60 531.03,293.36 533.23,292.77 535.00,292.00 536.77,291.23 538.97,290.64"/>
    </edge>
    <edge id=":T2_2_0" function="internal">
        <lane id=":T2_2_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="460.20,451.60 439.80,451.60"/>
    </edge>
    <edge id=":T2_2_1" function="internal">
        <lane id=":T2_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="460.20,451.60 455.24,450.89"/>
    </edge>
    <edge id=":T2_2_6" function="internal">
        <lane id=":T2_2_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="455.24,450.89 455.04,450.86 451.35,448.65 449.14,444.96 448.40,439.80"/>
    </edge>
    <edge id=":T2_2_2" function="internal">
        <lane id=":T2_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="451.60,439.80 452.14,443.56 453.75,446.25 456.44,447.86 460.20,448.40"/>
    </edge>
    <edge id=":T2_2_3" function="internal">
        <lane id=":T2_2_3_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="451.60,439.80 450.86,444.96 448.65,448.65 444.96,450.86 439.80,451.60"/>
    </edge>
    <edge id=":T2_2_4" function="internal">
        <lane id=":T2_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="439.80,448.40 443.56,447.86 446.25,446.25 447.72,443.80"/>
    </edge>
    <edge id=":T2_2_5" function="internal">
        <lane id=":T2_2_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="439.80,448.40 460.20,448.40"/>
    </edge>
    <edge id=":T2_2_7" function="internal">
        <lane id=":T2_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="447.72,443.80 447.86,443.56 448.40,439.80"/>
    </edge>
    <edge id=":T2_2_c0" function="crossing" crossingEdges="T2_2_T3_2 T3_2_T2_2">
        <lane id=":T2_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="458.20,446.80 458.20,453.20" outlineShape="460.20,446.80 460.20,453.20 456.20,453.20 456.20,445.94 456.31,446.02 458.06,446.61"/>
    </edge>
    <edge id=":T2_2_c1" function="crossing" crossingEdges="T2_2_T2_1 T2_1_T2_2">
        <lane id=":T2_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.80,441.80 453.20,441.80" outlineShape="446.80,439.80 453.20,439.80 453.39,441.94 453.98,443.69 454.06,443.80 445.94,443.80 446.02,443.69 446.61,441.94"/>
    </edge>
    <edge id=":T2_2_c2" function="crossing" crossingEdges="T2_2_T1_2 T1_2_T2_2">
        <lane id=":T2_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="441.80,453.20 441.80,446.80" outlineShape="439.80,453.20 439.80,446.80 441.94,446.61 443.69,446.02 443.80,445.94 443.80,453.20"/>
    </edge>
    <edge id=":T2_2_w0" function="walkingarea">
        <lane id=":T2_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="443.80,453.20 439.80,453.20 439.80,455.20 460.20,455.20 460.20,453.20 456.20,453.20"/>
    </edge>
    <edge id=":T2_2_w1" function="walkingarea">
        <lane id=":T2_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="460.20,446.80 460.20,444.80 455.20,439.80 453.20,439.80 453.39,441.94 453.98,443.69 454.95,445.05 456.31,446.02 458.06,446.61"/>
    </edge>
    <edge id=":T2_2_w2" function="walkingarea">
        <lane id=":T2_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="446.80,439.80 444.80,439.80 439.80,444.80 439.80,446.80 441.94,446.61 443.69,446.02 445.05,445.05 446.02,443.69 446.61,441.94"/>
    </edge>
    <edge id=":T3_0_0" function="internal">
        <lane id=":T3_0_0_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="573.40,160.20 572.86,156.44 571.25,153.75 568.56,152.14 564.80,151.60"/>
    </edge>
    <edge id=":T3_0_1" function="internal">
        <lane id=":T3_0_1_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="573.40,160.20 574.14,155.04 576.35,151.35 580.04,149.14 585.20,148.40"/>
    </edge>
    <edge id=":T3_0_2" function="internal">
        <lane id=":T3_0_2_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="585.20,151.60 581.44,152.14 578.75,153.75 577.28,156.20"/>
    </edge>
    <edge id=":T3_0_3" function="internal">
        <lane id=":T3_0_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="585.20,151.60 564.80,151.60"/>
    </edge>
    <edge id=":T3_0_6" function="internal">
        <lane id=":T3_0_6_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="577.28,156.20 577.14,156.44 576.60,160.20"/>
    </edge>
    <edge id=":T3_0_4" function="internal">
        <lane id=":T3_0_4_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="564.80,148.40 585.20,148.40"/>
    </edge>
    <edge id=":T3_0_5" function="internal">
        <lane id=":T3_0_5_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="564.80,148.40 569.76,149.11"/>
    </edge>
    <edge id=":T3_0_7" function="internal">
        <lane id=":T3_0_7_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="569.76,149.11 569.96,149.14 573.65,151.35 575.86,155.04 576.60,160.20"/>
    </edge>
    <edge id=":T3_0_c0" function="crossing" crossingEdges="T3_0_T3_1 T3_1_T3_0">
        <lane id=":T3_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="578.20,158.20 571.80,158.20" outlineShape="578.20,160.20 571.80,160.20 571.61,158.06 571.02,156.31 570.94,156.20 579.06,156.20 578.98,156.31 578.39,158.06"/>
    </edge>
    <edge id=":T3_0_c1" function="crossing" crossingEdges="T3_0_T4_0 T4_0_T3_0">
        <lane id=":T3_0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="583.20,146.80 583.20,153.20" outlineShape="585.20,146.70 585.20,153.30 583.06,153.39 581.31,153.98 581.20,154.06 581.20,146.80"/>
    </edge>
    <edge id=":T3_0_c2" function="crossing" crossingEdges="T3_0_T2_0 T2_0_T3_0">
        <lane id=":T3_0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,153.20 566.80,146.80" outlineShape="564.80,153.30 564.80,146.70 568.80,146.80 568.80,154.06 568.69,153.98 566.94,153.39"/>
    </edge>
    <edge id=":T3_0_w0" function="walkingarea">
        <lane id=":T3_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="564.80,153.20 564.80,155.20 569.80,160.20 571.80,160.20 571.61,158.06 571.02,156.31 570.05,154.95 568.69,153.98 566.94,153.39"/>
    </edge>
    <edge id=":T3_0_w1" function="walkingarea">
        <lane id=":T3_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="578.20,160.20 580.20,160.20 585.20,155.20 585.20,153.20 583.06,153.39 581.31,153.98 579.95,154.95 578.98,156.31 578.39,158.06"/>
    </edge>
    <edge id=":T3_0_w2" function="walkingarea">
        <lane id=":T3_0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="581.20,146.80 585.20,146.80 585.20,144.80 564.80,144.80 564.80,146.80 568.80,146.80"/>
    </edge>
    <edge id=":T3_1_0" function="internal">
        <lane id=":T3_1_0_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="573.40,316.60 572.89,311.44 571.38,307.75 569.30,305.94"/>
    </edge>
    <edge id=":T3_1_1" function="internal">
        <lane id=":T3_1_1_0" index="0" disallow="pedestrian" speed="11.11" length="33.20" width="3.20" shape="573.40,316.60 573.40,283.40"/>
    </edge>
    <edge id=":T3_1_2" function="internal">
        <lane id=":T3_1_2_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="573.40,316.60 574.11,308.64"/>
    </edge>
    <edge id=":T3_1_14" function="internal">
        <lane id=":T3_1_14_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="569.30,305.94 568.84,305.54 565.30,304.80"/>
    </edge>
    <edge id=":T3_1_15" function="internal">
        <lane id=":T3_1_15_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="574.11,308.64 576.22,302.95 579.76,299.54 584.70,298.40"/>
    </edge>
    <edge id=":T3_1_3" function="internal">
        <lane id=":T3_1_3_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="584.70,308.00 581.16,308.54 578.62,310.15 577.24,312.60"/>
    </edge>
    <edge id=":T3_1_4" function="internal">
        <lane id=":T3_1_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="584.70,308.00 578.90,307.50 575.00,306.40 571.10,305.30 565.30,304.80"/>
        <lane id=":T3_1_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="584.70,304.80 578.90,304.30 575.00,303.20 571.10,302.10 565.30,301.60"/>
    </edge>
    <edge id=":T3_1_6" function="internal">
        <lane id=":T3_1_6_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="584.70,301.60 579.96,300.51"/>
    </edge>
    <edge id=":T3_1_16" function="internal">
        <lane id=":T3_1_16_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="577.24,312.60 577.11,312.84 576.60,316.60"/>
    </edge>
    <edge id=":T3_1_17" function="internal">
        <lane id=":T3_1_17_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="579.96,300.51 579.76,300.46 576.23,297.05 574.11,291.36 573.40,283.40"/>
    </edge>
    <edge id=":T3_1_7" function="internal">
        <lane id=":T3_1_7_0" index="0" disallow="pedestrian" speed="8.50" length="11.93" width="3.20" shape="576.60,283.40 577.11,288.56 578.62,292.25 580.70,294.06"/>
    </edge>
    <edge id=":T3_1_8" function="internal">
        <lane id=":T3_1_8_0" index="0" disallow="pedestrian" speed="11.11" length="33.20" width="3.20" shape="576.60,283.40 576.60,316.60"/>
    </edge>
    <edge id=":T3_1_9" function="internal">
        <lane id=":T3_1_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="576.60,283.40 575.89,291.36"/>
    </edge>
    <edge id=":T3_1_18" function="internal">
        <lane id=":T3_1_18_0" index="0" disallow="pedestrian" speed="8.50" length="4.23" width="3.20" shape="580.70,294.06 581.16,294.46 584.70,295.20"/>
    </edge>
    <edge id=":T3_1_19" function="internal">
        <lane id=":T3_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="575.89,291.36 573.78,297.05 570.24,300.46 565.30,301.60"/>
    </edge>
    <edge id=":T3_1_10" function="internal">
        <lane id=":T3_1_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="565.30,292.00 568.84,291.46 571.38,289.85 572.76,287.40"/>
    </edge>
    <edge id=":T3_1_11" function="internal">
        <lane id=":T3_1_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="565.30,292.00 571.10,292.50 575.00,293.60 578.90,294.70 584.70,295.20"/>
        <lane id=":T3_1_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.75" width="3.20" shape="565.30,295.20 571.10,295.70 575.00,296.80 578.90,297.90 584.70,298.40"/>
    </edge>
    <edge id=":T3_1_13" function="internal">
        <lane id=":T3_1_13_0" index="0" disallow="pedestrian" speed="10.27" length="4.86" width="3.20" shape="565.30,298.40 570.04,299.49"/>
    </edge>
    <edge id=":T3_1_20" function="internal">
        <lane id=":T3_1_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="572.76,287.40 572.89,287.16 573.40,283.40"/>
    </edge>
    <edge id=":T3_1_21" function="internal">
        <lane id=":T3_1_21_0" index="0" disallow="pedestrian" speed="10.27" length="19.19" width="3.20" shape="570.04,299.49 570.24,299.54 573.77,302.95 575.89,308.64 576.60,316.60"/>
    </edge>
    <edge id=":T3_1_c0" function="crossing" crossingEdges="T3_1_T3_2 T3_2_T3_1">
        <lane id=":T3_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="578.20,314.60 571.80,314.60" outlineShape="578.20,316.60 571.80,316.60 571.62,313.48 571.43,312.60 579.00,312.60 578.92,312.71 578.38,314.46"/>
    </edge>
    <edge id=":T3_1_c1" function="crossing" crossingEdges="T3_1_T4_1 T4_1_T3_1.L">
        <lane id=":T3_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="582.70,293.60 582.70,309.60" outlineShape="584.70,293.60 584.70,309.60 582.71,309.79 581.09,310.38 580.70,310.68 580.70,292.03 581.09,292.47 582.71,293.32"/>
    </edge>
    <edge id=":T3_1_c2" function="crossing" crossingEdges="T3_1_T3_0 T3_0_T3_1">
        <lane id=":T3_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="571.80,285.40 578.20,285.40" outlineShape="571.80,283.40 578.20,283.40 578.38,286.52 578.57,287.40 571.00,287.40 571.08,287.29 571.62,285.54"/>
    </edge>
    <edge id=":T3_1_c3" function="crossing" crossingEdges="T3_1_T2_1 T2_1_T3_1.L">
        <lane id=":T3_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="567.30,306.40 567.30,290.40" outlineShape="565.30,306.40 565.30,290.40 567.29,290.21 568.91,289.62 569.30,289.32 569.30,307.97 568.91,307.53 567.29,306.68"/>
    </edge>
    <edge id=":T3_1_w0" function="walkingarea">
        <lane id=":T3_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="565.30,306.40 565.30,308.90 569.80,316.60 571.80,316.60 571.62,313.48 571.08,310.93 570.17,308.95 568.91,307.53 567.29,306.68"/>
    </edge>
    <edge id=":T3_1_w1" function="walkingarea">
        <lane id=":T3_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="578.20,316.60 580.20,316.60 584.70,312.10 584.70,309.60 582.71,309.79 581.09,310.38 579.83,311.35 578.92,312.71 578.38,314.46"/>
    </edge>
    <edge id=":T3_1_w2" function="walkingarea">
        <lane id=":T3_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="584.70,293.60 584.70,291.10 580.20,283.40 578.20,283.40 578.38,286.52 578.92,289.07 579.83,291.05 581.09,292.47 582.71,293.32"/>
    </edge>
    <edge id=":T3_1_w3" function="walkingarea">
        <lane id=":T3_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="571.80,283.40 569.80,283.40 565.30,287.90 565.30,290.40 567.29,290.21 568.91,289.62 570.17,288.65 571.08,287.29 571.62,285.54"/>
    </edge>
    <edge id=":T3_1_T2_1_bay_0" function="internal">
        <lane id=":T3_1_T2_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="497.00,304.80 492.79,305.30 490.00,306.40 487.21,307.50 483.00,308.00"/>
        <lane id=":T3_1_T2_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="497.00,301.60 492.79,302.10 490.00,303.20 487.21,304.30 483.00,304.80"/>
        <lane id=":T3_1_T2_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="497.00,301.60 483.00,301.60"/>
    </edge>
    <edge id=":T3_1_T2_1_bay_w0" function="walkingarea">
        <lane id=":T3_1_T2_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="483.00,309.60 483.00,312.10 486.03,311.86 488.23,311.27 490.00,310.50 491.77,309.73 493.97,309.14 497.00,308.90 497.00,306.40 493.97,306.64 491.77,307.23 490.00,308.00 488.23,308.77 486.03,309.36"/>
    </edge>
    <edge id=":T3_1_T4_1_bay_0" function="internal">
        <lane id=":T3_1_T4_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="653.00,295.20 657.21,294.70 660.00,293.60 662.79,292.50 667.00,292.00"/>
        <lane id=":T3_1_T4_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="653.00,298.40 657.21,297.90 660.00,296.80 662.79,295.70 667.00,295.20"/>
        <lane id=":T3_1_T4_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="653.00,298.40 667.00,298.40"/>
    </edge>
    <edge id=":T3_1_T4_1_bay_w0" function="walkingarea">
        <lane id=":T3_1_T4_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="667.00,290.40 667.00,287.90 663.97,288.14 661.77,288.73 660.00,289.50 658.23,290.27 656.03,290.86 653.00,291.10 653.00,293.60 656.03,293.36 658.23,292.77 660.00,292.00 661.77,291.23 663.97,290.64"/>
    </edge>
    <edge id=":T3_2_0" function="internal">
        <lane id=":T3_2_0_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="585.20,451.60 564.80,451.60"/>
    </edge>
    <edge id=":T3_2_1" function="internal">
        <lane id=":T3_2_1_0" index="0" disallow="pedestrian" speed="9.18" length="5.01" width="3.20" shape="585.20,451.60 580.24,450.89"/>
    </edge>
    <edge id=":T3_2_6" function="internal">
        <lane id=":T3_2_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.02" width="3.20" shape="580.24,450.89 580.04,450.86 576.35,448.65 574.14,444.96 573.40,439.80"/>
    </edge>
    <edge id=":T3_2_2" function="internal">
        <lane id=":T3_2_2_0" index="0" disallow="pedestrian" speed="7.92" length="13.87" width="3.20" shape="576.60,439.80 577.14,443.56 578.75,446.25 581.44,447.86 585.20,448.40"/>
    </edge>
    <edge id=":T3_2_3" function="internal">
        <lane id=":T3_2_3_0" index="0" disallow="pedestrian" speed="9.18" length="19.03" width="3.20" shape="576.60,439.80 575.86,444.96 573.65,448.65 569.96,450.86 564.80,451.60"/>
    </edge>
    <edge id=":T3_2_4" function="internal">
        <lane id=":T3_2_4_0" index="0" disallow="pedestrian" speed="7.92" length="9.79" width="3.20" shape="564.80,448.40 568.56,447.86 571.25,446.25 572.72,443.80"/>
    </edge>
    <edge id=":T3_2_5" function="internal">
        <lane id=":T3_2_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.40" width="3.20" shape="564.80,448.40 585.20,448.40"/>
    </edge>
    <edge id=":T3_2_7" function="internal">
        <lane id=":T3_2_7_0" index="0" disallow="pedestrian" speed="7.92" length="4.08" width="3.20" shape="572.72,443.80 572.86,443.56 573.40,439.80"/>
    </edge>
    <edge id=":T3_2_c0" function="crossing" crossingEdges="T3_2_T4_2 T4_2_T3_2">
        <lane id=":T3_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="583.20,446.80 583.20,453.20" outlineShape="585.20,446.80 585.20,453.20 581.20,453.20 581.20,445.94 581.31,446.02 583.06,446.61"/>
    </edge>
    <edge id=":T3_2_c1" function="crossing" crossingEdges="T3_2_T3_1 T3_1_T3_2">
        <lane id=":T3_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="571.80,441.80 578.20,441.80" outlineShape="571.80,439.80 578.20,439.80 578.39,441.94 578.98,443.69 579.06,443.80 570.94,443.80 571.02,443.69 571.61,441.94"/>
    </edge>
    <edge id=":T3_2_c2" function="crossing" crossingEdges="T3_2_T2_2 T2_2_T3_2">
        <lane id=":T3_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.80,453.20 566.80,446.80" outlineShape="564.80,453.20 564.80,446.80 566.94,446.61 568.69,446.02 568.80,445.94 568.80,453.20"/>
    </edge>
    <edge id=":T3_2_w0" function="walkingarea">
        <lane id=":T3_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.02" width="4.00" shape="568.80,453.20 564.80,453.20 564.80,455.20 585.20,455.20 585.20,453.20 581.20,453.20"/>
    </edge>
    <edge id=":T3_2_w1" function="walkingarea">
        <lane id=":T3_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="585.20,446.80 585.20,444.80 580.20,439.80 578.20,439.80 578.39,441.94 578.98,443.69 579.95,445.05 581.31,446.02 583.06,446.61"/>
    </edge>
    <edge id=":T3_2_w2" function="walkingarea">
        <lane id=":T3_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.03" width="4.00" shape="571.80,439.80 569.80,439.80 564.80,444.80 564.80,446.80 566.94,446.61 568.69,446.02 570.05,445.05 571.02,443.69 571.61,441.94"/>
    </edge>
    <edge id=":T4_0_0" function="internal">
        <lane id=":T4_0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="698.40,155.20 698.17,153.62 697.50,152.50 696.38,151.82 694.80,151.60"/>
    </edge>
    <edge id=":T4_0_1" function="internal">
        <lane id=":T4_0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="694.80,148.40 697.77,148.82 699.90,150.10 701.18,152.23 701.60,155.20"/>
    </edge>
    <edge id=":T4_0_c0" function="crossing" crossingEdges="T4_0_T4_1 T4_1_T4_0">
        <lane id=":T4_0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="703.20,153.20 696.80,153.20" outlineShape="703.20,155.20 696.80,155.20 694.80,153.20 694.80,155.20 696.75,155.20 696.80,151.20 703.20,151.20 704.64,151.20 704.04,149.42 702.60,147.40 700.58,145.96 697.98,145.09 694.80,144.80 694.80,146.80 697.37,147.03 699.47,147.73 701.10,148.90 702.27,150.53 702.97,152.63"/>
    </edge>
    <edge id=":T4_0_w0" function="walkingarea">
        <lane id=":T4_0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="694.80,153.20 694.80,155.20 696.80,155.20 696.74,154.59 696.58,154.09 696.30,153.70 695.91,153.42 695.41,153.26"/>
    </edge>
    <edge id=":T4_0_w1" function="walkingarea">
        <lane id=":T4_0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="703.20,155.20 705.20,155.20 704.91,152.02 704.04,149.42 702.60,147.40 700.58,145.96 697.98,145.09 694.80,144.80 694.80,146.80 697.37,147.03 699.47,147.73 701.10,148.90 702.27,150.53 702.97,152.63"/>
    </edge>
    <edge id=":T4_1_0" function="internal">
        <lane id=":T4_1_0_0" index="0" disallow="pedestrian" speed="7.81" length="9.34" width="3.20" shape="698.40,313.40 697.89,309.64 696.38,306.95 694.30,305.63"/>
    </edge>
    <edge id=":T4_1_1" function="internal">
        <lane id=":T4_1_1_0" index="0" disallow="pedestrian" speed="11.11" length="30.00" width="3.20" shape="698.40,313.40 698.40,283.40"/>
    </edge>
    <edge id=":T4_1_2" function="internal">
        <lane id=":T4_1_2_0" index="0" disallow="pedestrian bicycle" speed="9.69" length="6.49" width="3.20" shape="698.40,313.40 699.09,306.95"/>
    </edge>
    <edge id=":T4_1_14" function="internal">
        <lane id=":T4_1_14_0" index="0" disallow="pedestrian" speed="7.81" length="4.13" width="3.20" shape="694.30,305.63 693.84,305.34 690.30,304.80"/>
    </edge>
    <edge id=":T4_1_15" function="internal">
        <lane id=":T4_1_15_0" index="0" disallow="pedestrian bicycle" speed="9.69" length="14.80" width="3.20" shape="699.09,306.95 699.11,306.84 701.22,302.15 704.76,299.34 709.70,298.40"/>
    </edge>
    <edge id=":T4_1_3" function="internal">
        <lane id=":T4_1_3_0" index="0" disallow="pedestrian bicycle" speed="7.81" length="9.40" width="3.20" shape="709.70,304.80 706.16,305.34 703.62,306.95 702.24,309.40"/>
    </edge>
    <edge id=":T4_1_4" function="internal">
        <lane id=":T4_1_4_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="19.40" width="3.20" shape="709.70,304.80 690.30,304.80"/>
        <lane id=":T4_1_4_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="19.40" width="3.20" shape="709.70,301.60 690.30,301.60"/>
    </edge>
    <edge id=":T4_1_6" function="internal">
        <lane id=":T4_1_6_0" index="0" disallow="pedestrian bicycle" speed="10.27" length="4.86" width="3.20" shape="709.70,301.60 704.96,300.51"/>
    </edge>
    <edge id=":T4_1_16" function="internal">
        <lane id=":T4_1_16_0" index="0" disallow="pedestrian bicycle" speed="7.81" length="4.07" width="3.20" shape="702.24,309.40 702.11,309.64 701.60,313.40"/>
    </edge>
    <edge id=":T4_1_17" function="internal">
        <lane id=":T4_1_17_0" index="0" disallow="pedestrian bicycle" speed="10.27" length="19.19" width="3.20" shape="704.96,300.51 704.76,300.46 701.23,297.05 699.11,291.36 698.40,283.40"/>
    </edge>
    <edge id=":T4_1_7" function="internal">
        <lane id=":T4_1_7_0" index="0" disallow="pedestrian bicycle" speed="8.50" length="11.94" width="3.20" shape="701.60,283.40 702.11,288.56 703.62,292.25 705.70,294.07"/>
    </edge>
    <edge id=":T4_1_8" function="internal">
        <lane id=":T4_1_8_0" index="0" disallow="pedestrian" speed="11.11" length="30.00" width="3.20" shape="701.60,283.40 701.60,313.40"/>
    </edge>
    <edge id=":T4_1_9" function="internal">
        <lane id=":T4_1_9_0" index="0" disallow="pedestrian" speed="10.27" length="7.99" width="3.20" shape="701.60,283.40 700.89,291.36"/>
    </edge>
    <edge id=":T4_1_18" function="internal">
        <lane id=":T4_1_18_0" index="0" disallow="pedestrian bicycle" speed="8.50" length="4.22" width="3.20" shape="705.70,294.07 706.16,294.46 709.70,295.20"/>
    </edge>
    <edge id=":T4_1_19" function="internal">
        <lane id=":T4_1_19_0" index="0" disallow="pedestrian" speed="10.27" length="16.05" width="3.20" shape="700.89,291.36 698.78,297.05 695.24,300.46 690.30,301.60"/>
    </edge>
    <edge id=":T4_1_10" function="internal">
        <lane id=":T4_1_10_0" index="0" disallow="pedestrian" speed="7.81" length="9.40" width="3.20" shape="690.30,292.00 693.84,291.46 696.38,289.85 697.76,287.40"/>
    </edge>
    <edge id=":T4_1_11" function="internal">
        <lane id=":T4_1_11_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="19.75" width="3.20" shape="690.30,292.00 696.10,292.50 700.00,293.60 703.90,294.70 709.70,295.20"/>
        <lane id=":T4_1_11_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="19.75" width="3.20" shape="690.30,295.20 696.10,295.70 700.00,296.80 703.90,297.90 709.70,298.40"/>
    </edge>
    <edge id=":T4_1_13" function="internal">
        <lane id=":T4_1_13_0" index="0" disallow="pedestrian" speed="9.69" length="3.84" width="3.20" shape="690.30,298.40 694.07,299.12"/>
    </edge>
    <edge id=":T4_1_20" function="internal">
        <lane id=":T4_1_20_0" index="0" disallow="pedestrian" speed="7.81" length="4.07" width="3.20" shape="697.76,287.40 697.89,287.16 698.40,283.40"/>
    </edge>
    <edge id=":T4_1_21" function="internal">
        <lane id=":T4_1_21_0" index="0" disallow="pedestrian" speed="9.69" length="17.45" width="3.20" shape="694.07,299.12 695.24,299.34 698.77,302.15 700.89,306.84 701.60,313.40"/>
    </edge>
    <edge id=":T4_1_c0" function="crossing" crossingEdges="T4_1_T4_2 T4_2_T4_1">
        <lane id=":T4_1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="703.20,311.40 696.80,311.40" outlineShape="703.20,313.40 696.80,313.40 696.62,311.26 696.08,309.51 696.00,309.40 704.00,309.40 703.92,309.51 703.38,311.26"/>
    </edge>
    <edge id=":T4_1_c1" function="crossing" crossingEdges="T4_1_XE_in XE_in_T4_1">
        <lane id=":T4_1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="707.70,293.60,-0.12 707.70,306.40,-0.12" outlineShape="709.70,293.60,-0.12 709.70,306.40,-0.12 707.71,306.59 706.09,307.18 705.71,307.47 705.70,307.47,-0.12 705.70,292.04,-0.12 705.70,292.03 706.09,292.47 707.71,293.32"/>
    </edge>
    <edge id=":T4_1_c2" function="crossing" crossingEdges="T4_1_T4_0 T4_0_T4_1">
        <lane id=":T4_1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="696.80,285.40 703.20,285.40" outlineShape="696.80,283.40 703.20,283.40 703.38,286.52 703.57,287.40 696.00,287.40 696.08,287.29 696.62,285.54"/>
    </edge>
    <edge id=":T4_1_c3" function="crossing" crossingEdges="T4_1_T3_1 T3_1_T4_1.L">
        <lane id=":T4_1_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="692.30,306.40 692.30,290.40" outlineShape="690.30,306.40 690.30,290.40 692.29,290.21 693.91,289.62 694.30,289.32 694.30,307.48 693.91,307.18 692.29,306.59"/>
    </edge>
    <edge id=":T4_1_w0" function="walkingarea">
        <lane id=":T4_1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="690.30,306.40 690.30,308.90 694.80,313.40 696.80,313.40 696.62,311.26 696.08,309.51 695.17,308.15 693.91,307.18 692.29,306.59"/>
    </edge>
    <edge id=":T4_1_w1" function="walkingarea">
        <lane id=":T4_1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="703.20,313.40 705.20,313.40 709.70,306.40,-0.12 707.71,306.59 706.09,307.18 704.83,308.15 703.92,309.51 703.38,311.26"/>
    </edge>
    <edge id=":T4_1_w2" function="walkingarea">
        <lane id=":T4_1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.46" width="4.00" shape="709.70,293.60,-0.12 705.20,283.40 703.20,283.40 703.38,286.52 703.92,289.07 704.83,291.05 706.09,292.47 707.71,293.32"/>
    </edge>
    <edge id=":T4_1_w3" function="walkingarea">
        <lane id=":T4_1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="696.80,283.40 694.80,283.40 690.30,287.90 690.30,290.40 692.29,290.21 693.91,289.62 695.17,288.65 696.08,287.29 696.62,285.54"/>
    </edge>
    <edge id=":T4_1_T3_1_bay_0" function="internal">
        <lane id=":T4_1_T3_1_bay_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="622.00,304.80 617.79,305.30 615.00,306.40 612.21,307.50 608.00,308.00"/>
        <lane id=":T4_1_T3_1_bay_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="622.00,301.60 617.79,302.10 615.00,303.20 612.21,304.30 608.00,304.80"/>
        <lane id=":T4_1_T3_1_bay_0_2" index="2" disallow="pedestrian" speed="13.89" length="14.32" width="3.20" shape="622.00,301.60 608.00,301.60"/>
    </edge>
    <edge id=":T4_1_T3_1_bay_w0" function="walkingarea">
        <lane id=":T4_1_T3_1_bay_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="2.50" shape="608.00,309.60 608.00,312.10 611.03,311.86 613.23,311.27 615.00,310.50 616.77,309.73 618.97,309.14 622.00,308.90 622.00,306.40 618.97,306.64 616.77,307.23 615.00,308.00 613.23,308.77 611.03,309.36"/>
    </edge>
    <edge id=":T4_2_0" function="internal">
        <lane id=":T4_2_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="701.60,444.80 701.17,447.78 699.90,449.90 697.78,451.18 694.80,451.60"/>
    </edge>
    <edge id=":T4_2_1" function="internal">
        <lane id=":T4_2_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="694.80,448.40 696.37,448.18 697.50,447.50 698.17,446.38 698.40,444.80"/>
    </edge>
    <edge id=":T4_2_c0" function="crossing" crossingEdges="T4_2_T4_1 T4_1_T4_2">
        <lane id=":T4_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="696.80,446.80 703.20,446.80" outlineShape="696.80,444.80 703.20,444.80 704.64,448.80 704.91,447.98 705.20,444.80 703.20,444.80 703.20,448.80 696.80,448.80 694.80,446.80 695.41,446.74 695.91,446.58 696.30,446.30 696.58,445.91 696.74,445.41"/>
    </edge>
    <edge id=":T4_2_w0" function="walkingarea">
        <lane id=":T4_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="694.80,453.20 694.80,455.20 697.98,454.91 700.58,454.04 702.60,452.60 704.04,450.58 704.91,447.98 705.20,444.80 703.20,444.80 702.97,447.37 702.27,449.47 701.10,451.10 699.47,452.27 697.37,452.97"/>
    </edge>
    <edge id=":T4_2_w1" function="walkingarea">
        <lane id=":T4_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="696.80,444.80 694.80,444.80 694.80,446.80 695.41,446.74 695.91,446.58 696.30,446.30 696.58,445.91 696.74,445.41"/>
    </edge>
    <edge id=":XE_in_0" function="internal">
        <lane id=":XE_in_0_0" index="0" disallow="pedestrian bicycle" speed="8.19" length="12.34" width="3.20" shape="831.16,312.19,7.00 829.99,308.96,7.00 828.17,306.65,7.00 825.71,305.26,7.00 822.61,304.80,7.00"/>
    </edge>
    <edge id=":XE_in_1" function="internal">
        <lane id=":XE_in_1_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="24.47" width="3.20" shape="831.16,312.19,7.00 830.53,307.01,7.00 830.32,300.00,7.00 830.53,292.99,7.00 831.16,287.81,7.00"/>
    </edge>
    <edge id=":XE_in_2" function="internal">
        <lane id=":XE_in_2_0" index="0" disallow="pedestrian bicycle" speed="8.24" length="17.74" width="3.20" shape="831.16,312.19,7.00 830.34,306.16,7.00 831.05,301.85,7.00 833.28,299.26,7.00 837.04,298.40,7.00"/>
    </edge>
    <edge id=":XE_in_3" function="internal">
        <lane id=":XE_in_3_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="837.04,304.80,7.00 822.61,304.80,7.00"/>
        <lane id=":XE_in_3_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="837.04,301.60,7.00 822.61,301.60,7.00"/>
    </edge>
    <edge id=":XE_in_5" function="internal">
        <lane id=":XE_in_5_0" index="0" disallow="pedestrian bicycle" speed="8.24" length="3.24" width="3.20" shape="837.04,301.60,7.00 833.89,300.88,7.00"/>
    </edge>
    <edge id=":XE_in_9" function="internal">
        <lane id=":XE_in_9_0" index="0" disallow="pedestrian bicycle" speed="8.24" length="14.50" width="3.20" shape="833.89,300.88,7.00 833.28,300.74,7.00 831.05,298.15,7.00 830.34,293.84,7.00 831.16,287.81,7.00"/>
    </edge>
    <edge id=":XE_in_6" function="internal">
        <lane id=":XE_in_6_0" index="0" disallow="pedestrian bicycle" speed="8.19" length="12.34" width="3.20" shape="822.61,295.20,7.00 825.71,294.74,7.00 828.17,293.35,7.00 829.99,291.04,7.00 831.16,287.81,7.00"/>
    </edge>
    <edge id=":XE_in_7" function="internal">
        <lane id=":XE_in_7_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="822.61,295.20,7.00 837.04,295.20,7.00"/>
        <lane id=":XE_in_7_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="822.61,298.40,7.00 837.04,298.40,7.00"/>
    </edge>
    <edge id=":XE_out_0" function="internal">
        <lane id=":XE_out_0_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.55" width="3.20" shape="969.75,291.78,7.00 970.38,295.72,7.00 970.59,300.00,7.00 970.38,304.28,7.00 969.75,308.22,7.00"/>
    </edge>
    <edge id=":XE_out_1" function="internal">
        <lane id=":XE_out_1_0" index="0" disallow="pedestrian bicycle" speed="7.63" length="15.03" width="3.20" shape="969.75,291.78,7.00 970.71,297.48,7.00 970.57,301.55,7.00 969.34,303.99,7.00 967.03,304.80,7.00"/>
        <lane id=":XE_out_1_1" index="1" disallow="pedestrian bicycle" speed="6.81" length="11.72" width="3.20" shape="969.75,291.78,7.00 970.43,296.08,7.00 970.20,299.15,7.00 969.07,300.99,7.00 967.03,301.60,7.00"/>
    </edge>
    <edge id=":XE_out_3" function="internal">
        <lane id=":XE_out_3_0" index="0" disallow="pedestrian bicycle" speed="7.63" length="15.03" width="3.20" shape="967.03,295.20,7.00 969.34,296.01,7.00 970.57,298.45,7.00 970.71,302.52,7.00 969.75,308.22,7.00"/>
    </edge>
    <edge id=":XW_in_0" function="internal">
        <lane id=":XW_in_0_0" index="0" disallow="pedestrian bicycle" speed="8.19" length="12.34" width="3.20" shape="77.39,304.80,7.00 74.29,305.26,7.00 71.83,306.65,7.00 70.01,308.96,7.00 68.84,312.19,7.00"/>
    </edge>
    <edge id=":XW_in_1" function="internal">
        <lane id=":XW_in_1_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="77.39,304.80,7.00 62.96,304.80,7.00"/>
        <lane id=":XW_in_1_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="77.39,301.60,7.00 62.96,301.60,7.00"/>
    </edge>
    <edge id=":XW_in_3" function="internal">
        <lane id=":XW_in_3_0" index="0" disallow="pedestrian bicycle" speed="8.19" length="12.34" width="3.20" shape="68.84,287.81,7.00 70.01,291.04,7.00 71.83,293.35,7.00 74.29,294.74,7.00 77.39,295.20,7.00"/>
    </edge>
    <edge id=":XW_in_4" function="internal">
        <lane id=":XW_in_4_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="24.47" width="3.20" shape="68.84,287.81,7.00 69.47,292.99,7.00 69.68,300.00,7.00 69.47,307.01,7.00 68.84,312.19,7.00"/>
    </edge>
    <edge id=":XW_in_5" function="internal">
        <lane id=":XW_in_5_0" index="0" disallow="pedestrian bicycle" speed="8.24" length="17.74" width="3.20" shape="68.84,287.81,7.00 69.66,293.84,7.00 68.95,298.15,7.00 66.72,300.74,7.00 62.96,301.60,7.00"/>
    </edge>
    <edge id=":XW_in_6" function="internal">
        <lane id=":XW_in_6_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="62.96,295.20,7.00 77.39,295.20,7.00"/>
        <lane id=":XW_in_6_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="14.43" width="3.20" shape="62.96,298.40,7.00 77.39,298.40,7.00"/>
    </edge>
    <edge id=":XW_in_8" function="internal">
        <lane id=":XW_in_8_0" index="0" disallow="pedestrian bicycle" speed="8.24" length="3.24" width="3.20" shape="62.96,298.40,7.00 66.11,299.12,7.00"/>
    </edge>
    <edge id=":XW_in_9" function="internal">
        <lane id=":XW_in_9_0" index="0" disallow="pedestrian bicycle" speed="8.24" length="14.50" width="3.20" shape="66.11,299.12,7.00 66.72,299.26,7.00 68.95,301.85,7.00 69.66,306.16,7.00 68.84,312.19,7.00"/>
    </edge>
    <edge id=":XW_out_0" function="internal">
        <lane id=":XW_out_0_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.55" width="3.20" shape="-69.75,308.22,7.00 -70.38,304.28,7.00 -70.59,300.00,7.00 -70.38,295.72,7.00 -69.75,291.78,7.00"/>
    </edge>
    <edge id=":XW_out_1" function="internal">
        <lane id=":XW_out_1_0" index="0" disallow="pedestrian bicycle" speed="7.63" length="15.03" width="3.20" shape="-69.75,308.22,7.00 -70.71,302.52,7.00 -70.57,298.45,7.00 -69.34,296.01,7.00 -67.03,295.20,7.00"/>
        <lane id=":XW_out_1_1" index="1" disallow="pedestrian bicycle" speed="6.81" length="11.72" width="3.20" shape="-69.75,308.22,7.00 -70.43,303.92,7.00 -70.20,300.85,7.00 -69.07,299.01,7.00 -67.03,298.40,7.00"/>
    </edge>
    <edge id=":XW_out_3" function="internal">
        <lane id=":XW_out_3_0" index="0" disallow="pedestrian bicycle" speed="7.63" length="15.03" width="3.20" shape="-67.03,304.80,7.00 -69.34,303.99,7.00 -70.57,301.55,7.00 -70.71,297.48,7.00 -69.75,291.78,7.00"/>
    </edge>

    <edge id="I_E0_I_S1" from="I_E0" to="I_S1" name="Loop highway" priority="7" type="highway" shape="899.00,100.00 897.78,84.51 894.15,69.41 888.21,55.05 880.09,41.81 870.00,30.00 858.19,19.91 844.95,11.79 830.59,5.85 815.49,2.22 800.00,1.00">
        <lane id="I_E0_I_S1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="894.20,100.13 893.02,85.26 889.57,70.90 883.92,57.24 876.20,44.64 866.60,33.40 855.36,23.80 842.76,16.08 829.10,10.43 814.74,6.98 799.87,5.80"/>
        <lane id="I_E0_I_S1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="897.39,99.87 896.19,84.76 892.62,69.91 886.78,55.78 878.79,42.75 868.87,31.13 857.25,21.21 844.22,13.22 830.09,7.38 815.24,3.81 800.13,2.61"/>
    </edge>
    <edge id="I_E1_I_Eb" from="I_E1" to="I_Eb" name="Loop highway" priority="7" type="highway">
        <lane id="I_E1_I_Eb_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="894.20,499.75 894.20,437.43"/>
        <lane id="I_E1_I_Eb_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="897.40,499.75 897.40,437.43"/>
    </edge>
    <edge id="I_Ea_I_E0" from="I_Ea" to="I_E0" name="Loop highway" priority="7" type="highway">
        <lane id="I_Ea_I_E0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="894.20,162.57 894.20,100.25"/>
        <lane id="I_Ea_I_E0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="897.40,162.57 897.40,100.25"/>
    </edge>
    <edge id="I_Eb_I_Ea" from="I_Eb" to="I_Ea" name="Loop highway" priority="7" type="highway">
        <lane id="I_Eb_I_Ea_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="894.20,427.32 894.20,172.68"/>
        <lane id="I_Eb_I_Ea_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="897.40,427.32 897.40,172.68"/>
    </edge>
    <edge id="I_N0_I_N1" from="I_N0" to="I_N1" name="Loop highway" priority="7" type="highway">
        <lane id="I_N0_I_N1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="699.50" width="3.20" shape="100.25,594.20 799.75,594.20"/>
        <lane id="I_N0_I_N1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="699.50" width="3.20" shape="100.25,597.40 799.75,597.40"/>
    </edge>
    <edge id="I_N1_I_E1" from="I_N1" to="I_E1" name="Loop highway" priority="7" type="highway" shape="800.00,599.00 815.49,597.78 830.59,594.15 844.95,588.21 858.19,580.09 870.00,570.00 880.09,558.19 888.21,544.95 894.15,530.59 897.78,515.49 899.00,500.00">
        <lane id="I_N1_I_E1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="799.87,594.20 814.74,593.02 829.10,589.57 842.76,583.92 855.36,576.20 866.60,566.60 876.20,555.36 883.92,542.76 889.57,529.10 893.02,514.74 894.20,499.87"/>
        <lane id="I_N1_I_E1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="800.13,597.39 815.24,596.19 830.09,592.62 844.22,586.78 857.25,578.79 868.87,568.87 878.79,557.25 886.78,544.22 892.62,530.09 896.19,515.24 897.39,500.13"/>
    </edge>
    <edge id="I_S0_I_W0" from="I_S0" to="I_W0" name="Loop highway" priority="7" type="highway" shape="100.00,1.00 84.51,2.22 69.41,5.85 55.05,11.79 41.81,19.91 30.00,30.00 19.91,41.81 11.79,55.05 5.85,69.41 2.22,84.51 1.00,100.00">
        <lane id="I_S0_I_W0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="100.13,5.80 85.26,6.98 70.90,10.43 57.24,16.08 44.64,23.80 33.40,33.40 23.80,44.64 16.08,57.24 10.43,70.90 6.98,85.26 5.80,100.13"/>
        <lane id="I_S0_I_W0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="99.87,2.61 84.76,3.81 69.91,7.38 55.78,13.22 42.75,21.21 31.13,31.13 21.21,42.75 13.22,55.78 7.38,69.91 3.81,84.76 2.61,99.87"/>
    </edge>
    <edge id="I_S1_I_S0" from="I_S1" to="I_S0" name="Loop highway" priority="7" type="highway">
        <lane id="I_S1_I_S0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="699.50" width="3.20" shape="799.75,5.80 100.25,5.80"/>
        <lane id="I_S1_I_S0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="699.50" width="3.20" shape="799.75,2.60 100.25,2.60"/>
    </edge>
    <edge id="I_W0_I_Wa" from="I_W0" to="I_Wa" name="Loop highway" priority="7" type="highway">
        <lane id="I_W0_I_Wa_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="5.80,100.25 5.80,162.57"/>
        <lane id="I_W0_I_Wa_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="2.60,100.25 2.60,162.57"/>
    </edge>
    <edge id="I_W1_I_N0" from="I_W1" to="I_N0" name="Loop highway" priority="7" type="highway" shape="1.00,500.00 2.22,515.49 5.85,530.59 11.79,544.95 19.91,558.19 30.00,570.00 41.81,580.09 55.05,588.21 69.41,594.15 84.51,597.78 100.00,599.00">
        <lane id="I_W1_I_N0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="5.80,499.87 6.98,514.74 10.43,529.10 16.08,542.76 23.80,555.36 33.40,566.60 44.64,576.20 57.24,583.92 70.90,589.57 85.26,593.02 100.13,594.20"/>
        <lane id="I_W1_I_N0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="150.31" width="3.20" shape="2.61,500.13 3.81,515.24 7.38,530.09 13.22,544.22 21.21,557.25 31.13,568.87 42.75,578.79 55.78,586.78 69.91,592.62 84.76,596.19 99.87,597.39"/>
    </edge>
    <edge id="I_Wa_I_Wb" from="I_Wa" to="I_Wb" name="Loop highway" priority="7" type="highway">
        <lane id="I_Wa_I_Wb_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="5.80,172.68 5.80,427.32"/>
        <lane id="I_Wa_I_Wb_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="2.60,172.68 2.60,427.32"/>
    </edge>
    <edge id="I_Wb_I_W1" from="I_Wb" to="I_W1" name="Loop highway" priority="7" type="highway">
        <lane id="I_Wb_I_W1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="5.80,437.43 5.80,499.75"/>
        <lane id="I_Wb_I_W1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.32" width="3.20" shape="2.60,437.43 2.60,499.75"/>
    </edge>
    <edge id="O_E0_O_Ea" from="O_E0" to="O_Ea" name="Loop highway" priority="7" type="highway">
        <lane id="O_E0_O_Ea_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="905.80,100.00 905.80,162.57"/>
        <lane id="O_E0_O_Ea_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="902.60,100.00 902.60,162.57"/>
    </edge>
    <edge id="O_E1_O_N1" from="O_E1" to="O_N1" name="Loop highway" priority="7" type="highway" shape="901.00,500.00 899.76,515.80 896.06,531.21 889.99,545.85 881.71,559.37 871.42,571.42 859.37,581.71 845.85,589.99 831.21,596.06 815.80,599.76 800.00,601.00">
        <lane id="O_E1_O_N1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="905.79,500.38 904.52,516.55 900.64,532.70 894.28,548.04 885.61,562.20 874.82,574.82 862.20,585.61 848.04,594.28 832.70,600.64 816.55,604.52 800.38,605.79"/>
        <lane id="O_E1_O_N1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="902.60,500.13 901.35,516.05 897.59,531.71 891.42,546.58 883.01,560.31 872.55,572.55 860.31,583.01 846.58,591.42 831.71,597.59 816.05,601.35 800.13,602.60"/>
    </edge>
    <edge id="O_Ea_O_Eb" from="O_Ea" to="O_Eb" name="Loop highway" priority="7" type="highway">
        <lane id="O_Ea_O_Eb_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="905.80,172.68 905.80,427.32"/>
        <lane id="O_Ea_O_Eb_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="902.60,172.68 902.60,427.32"/>
    </edge>
    <edge id="O_Eb_O_E1" from="O_Eb" to="O_E1" name="Loop highway" priority="7" type="highway">
        <lane id="O_Eb_O_E1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="905.80,437.43 905.80,500.00"/>
        <lane id="O_Eb_O_E1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="902.60,437.43 902.60,500.00"/>
    </edge>
    <edge id="O_N0_O_W1" from="O_N0" to="O_W1" name="Loop highway" priority="7" type="highway" shape="100.00,601.00 84.20,599.76 68.79,596.06 54.15,589.99 40.63,581.71 28.58,571.42 18.29,559.37 10.01,545.85 3.94,531.21 0.24,515.80 -1.00,500.00">
        <lane id="O_N0_O_W1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="99.62,605.79 83.45,604.52 67.30,600.64 51.96,594.28 37.80,585.61 25.18,574.82 14.39,562.20 5.72,548.04 -0.64,532.70 -4.52,516.55 -5.79,500.38"/>
        <lane id="O_N0_O_W1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="99.87,602.60 83.95,601.35 68.29,597.59 53.42,591.42 39.69,583.01 27.45,572.55 16.99,560.31 8.58,546.58 2.41,531.71 -1.35,516.05 -2.60,500.13"/>
    </edge>
    <edge id="O_N1_O_N0" from="O_N1" to="O_N0" name="Loop highway" priority="7" type="highway">
        <lane id="O_N1_O_N0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="700.00" width="3.20" shape="800.00,605.80 100.00,605.80"/>
        <lane id="O_N1_O_N0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="700.00" width="3.20" shape="800.00,602.60 100.00,602.60"/>
    </edge>
    <edge id="O_S0_O_S1" from="O_S0" to="O_S1" name="Loop highway" priority="7" type="highway">
        <lane id="O_S0_O_S1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="700.00" width="3.20" shape="100.00,-5.80 800.00,-5.80"/>
        <lane id="O_S0_O_S1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="700.00" width="3.20" shape="100.00,-2.60 800.00,-2.60"/>
    </edge>
    <edge id="O_S1_O_E0" from="O_S1" to="O_E0" name="Loop highway" priority="7" type="highway" shape="800.00,-1.00 815.80,0.24 831.21,3.94 845.85,10.01 859.37,18.29 871.42,28.58 881.71,40.63 889.99,54.15 896.06,68.79 899.76,84.20 901.00,100.00">
        <lane id="O_S1_O_E0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="800.38,-5.79 816.55,-4.52 832.70,-0.64 848.04,5.72 862.20,14.39 874.82,25.18 885.61,37.80 894.28,51.96 900.64,67.30 904.52,83.45 905.79,99.62"/>
        <lane id="O_S1_O_E0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="800.13,-2.60 816.05,-1.35 831.71,2.41 846.58,8.58 860.31,16.99 872.55,27.45 883.01,39.69 891.42,53.42 897.59,68.29 901.35,83.95 902.60,99.87"/>
    </edge>
    <edge id="O_W0_O_S0" from="O_W0" to="O_S0" name="Loop highway" priority="7" type="highway" shape="-1.00,100.00 0.24,84.20 3.94,68.79 10.01,54.15 18.29,40.63 28.58,28.58 40.63,18.29 54.15,10.01 68.79,3.94 84.20,0.24 100.00,-1.00">
        <lane id="O_W0_O_S0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="-5.79,99.62 -4.52,83.45 -0.64,67.30 5.72,51.96 14.39,37.80 25.18,25.18 37.80,14.39 51.96,5.72 67.30,-0.64 83.45,-4.52 99.62,-5.79"/>
        <lane id="O_W0_O_S0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="163.02" width="3.20" shape="-2.60,99.87 -1.35,83.95 2.41,68.29 8.58,53.42 16.99,39.69 27.45,27.45 39.69,16.99 53.42,8.58 68.29,2.41 83.95,-1.35 99.87,-2.60"/>
    </edge>
    <edge id="O_W1_O_Wb" from="O_W1" to="O_Wb" name="Loop highway" priority="7" type="highway">
        <lane id="O_W1_O_Wb_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="-5.80,500.00 -5.80,437.43"/>
        <lane id="O_W1_O_Wb_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="-2.60,500.00 -2.60,437.43"/>
    </edge>
    <edge id="O_Wa_O_W0" from="O_Wa" to="O_W0" name="Loop highway" priority="7" type="highway">
        <lane id="O_Wa_O_W0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="-5.80,162.57 -5.80,100.00"/>
        <lane id="O_Wa_O_W0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.57" width="3.20" shape="-2.60,162.57 -2.60,100.00"/>
    </edge>
    <edge id="O_Wb_O_Wa" from="O_Wb" to="O_Wa" name="Loop highway" priority="7" type="highway">
        <lane id="O_Wb_O_Wa_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="-5.80,427.32 -5.80,172.68"/>
        <lane id="O_Wb_O_Wa_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="254.64" width="3.20" shape="-2.60,427.32 -2.60,172.68"/>
    </edge>
    <edge id="T0_0_T0_1" from="T0_0" to="T0_1" priority="2" type="street">
        <lane id="T0_0_T0_1_0" index="0" allow="pedestrian" speed="11.11" length="130.90" width="2.00" shape="204.20,155.20 204.20,286.10"/>
        <lane id="T0_0_T0_1_1" index="1" disallow="pedestrian" speed="11.11" length="130.90" width="3.20" shape="201.60,155.20 201.60,286.10"/>
    </edge>
    <edge id="T0_0_T1_0" from="T0_0" to="T1_0" priority="2" type="street">
        <lane id="T0_0_T1_0_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="205.20,145.80 314.80,145.80"/>
        <lane id="T0_0_T1_0_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="205.20,148.40 314.80,148.40"/>
    </edge>
    <edge id="T0_1_T0_0" from="T0_1" to="T0_0" priority="2" type="street">
        <lane id="T0_1_T0_0_0" index="0" allow="pedestrian" speed="11.11" length="130.90" width="2.00" shape="195.80,286.10 195.80,155.20"/>
        <lane id="T0_1_T0_0_1" index="1" disallow="pedestrian" speed="11.11" length="130.90" width="3.20" shape="198.40,286.10 198.40,155.20"/>
    </edge>
    <edge id="T0_1_T0_2" from="T0_1" to="T0_2" priority="2" type="street">
        <lane id="T0_1_T0_2_0" index="0" allow="pedestrian" speed="11.11" length="127.70" width="2.00" shape="204.20,317.10 204.20,444.80"/>
        <lane id="T0_1_T0_2_1" index="1" disallow="pedestrian" speed="11.11" length="127.70" width="3.20" shape="201.60,317.10 201.60,444.80"/>
    </edge>
    <edge id="T0_1_T1_1" from="T0_1" to="T0_1_T1_1_bay" priority="4" type="arterial">
        <lane id="T0_1_T1_1_0" index="0" allow="pedestrian" speed="13.89" length="67.80" width="2.50" shape="210.20,292.35 278.00,292.35"/>
        <lane id="T0_1_T1_1_1" index="1" disallow="pedestrian" speed="13.89" length="67.80" width="3.20" shape="210.20,295.20 278.00,295.20"/>
        <lane id="T0_1_T1_1_2" index="2" disallow="pedestrian" speed="13.89" length="67.80" width="3.20" shape="210.20,298.40 278.00,298.40"/>
    </edge>
    <edge id="T0_1_T1_1.L" from="T0_1_T1_1_bay" to="T1_1" priority="4" type="arterial">
        <lane id="T0_1_T1_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="292.00,289.15 315.30,289.15"/>
        <lane id="T0_1_T1_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="292.00,292.00 315.30,292.00"/>
        <lane id="T0_1_T1_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="292.00,295.20 315.30,295.20"/>
        <lane id="T0_1_T1_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="292.00,298.40 315.30,298.40"/>
    </edge>
    <edge id="T0_1_XW_in" from="T0_1" to="XW_in" name="W bridge road" priority="3" type="overpass">
        <lane id="T0_1_XW_in_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="112.63" width="3.20" shape="189.80,304.80 77.39,304.80,7.00"/>
        <lane id="T0_1_XW_in_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="112.63" width="3.20" shape="189.80,301.60 77.39,301.60,7.00"/>
    </edge>
    <edge id="T0_2_T0_1" from="T0_2" to="T0_1" priority="2" type="street">
        <lane id="T0_2_T0_1_0" index="0" allow="pedestrian" speed="11.11" length="127.70" width="2.00" shape="195.80,444.80 195.80,317.10"/>
        <lane id="T0_2_T0_1_1" index="1" disallow="pedestrian" speed="11.11" length="127.70" width="3.20" shape="198.40,444.80 198.40,317.10"/>
    </edge>
    <edge id="T0_2_T1_2" from="T0_2" to="T1_2" priority="2" type="street">
        <lane id="T0_2_T1_2_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="205.20,445.80 314.80,445.80"/>
        <lane id="T0_2_T1_2_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="205.20,448.40 314.80,448.40"/>
    </edge>
    <edge id="T1_0_T0_0" from="T1_0" to="T0_0" priority="2" type="street">
        <lane id="T1_0_T0_0_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="314.80,154.20 205.20,154.20"/>
        <lane id="T1_0_T0_0_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="314.80,151.60 205.20,151.60"/>
    </edge>
    <edge id="T1_0_T1_1" from="T1_0" to="T1_1" priority="2" type="street">
        <lane id="T1_0_T1_1_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="329.20,160.20 329.20,283.40"/>
        <lane id="T1_0_T1_1_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="326.60,160.20 326.60,283.40"/>
    </edge>
    <edge id="T1_0_T2_0" from="T1_0" to="T2_0" priority="2" type="street">
        <lane id="T1_0_T2_0_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="335.20,145.80 439.80,145.80"/>
        <lane id="T1_0_T2_0_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="335.20,148.40 439.80,148.40"/>
    </edge>
    <edge id="T1_1_T0_1" from="T1_1" to="T1_1_T0_1_bay" priority="4" type="arterial">
        <lane id="T1_1_T0_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="315.30,307.65 247.00,307.65"/>
        <lane id="T1_1_T0_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="315.30,304.80 247.00,304.80"/>
        <lane id="T1_1_T0_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="315.30,301.60 247.00,301.60"/>
    </edge>
    <edge id="T1_1_T0_1.L" from="T1_1_T0_1_bay" to="T0_1" priority="4" type="arterial">
        <lane id="T1_1_T0_1.L_0" index="0" allow="pedestrian" speed="13.89" length="22.80" width="2.50" shape="233.00,310.85 210.20,310.85"/>
        <lane id="T1_1_T0_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="22.80" width="3.20" shape="233.00,308.00 210.20,308.00"/>
        <lane id="T1_1_T0_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="22.80" width="3.20" shape="233.00,304.80 210.20,304.80"/>
        <lane id="T1_1_T0_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="22.80" width="3.20" shape="233.00,301.60 210.20,301.60"/>
    </edge>
    <edge id="T1_1_T1_0" from="T1_1" to="T1_0" priority="2" type="street">
        <lane id="T1_1_T1_0_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="320.80,283.40 320.80,160.20"/>
        <lane id="T1_1_T1_0_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="323.40,283.40 323.40,160.20"/>
    </edge>
    <edge id="T1_1_T1_2" from="T1_1" to="T1_2" priority="2" type="street">
        <lane id="T1_1_T1_2_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="329.20,316.60 329.20,439.80"/>
        <lane id="T1_1_T1_2_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="326.60,316.60 326.60,439.80"/>
    </edge>
    <edge id="T1_1_T2_1" from="T1_1" to="T1_1_T2_1_bay" priority="4" type="arterial">
        <lane id="T1_1_T2_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="334.70,292.35 403.00,292.35"/>
        <lane id="T1_1_T2_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="334.70,295.20 403.00,295.20"/>
        <lane id="T1_1_T2_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="334.70,298.40 403.00,298.40"/>
    </edge>
    <edge id="T1_1_T2_1.L" from="T1_1_T2_1_bay" to="T2_1" priority="4" type="arterial">
        <lane id="T1_1_T2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="417.00,289.15 440.30,289.15"/>
        <lane id="T1_1_T2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="417.00,292.00 440.30,292.00"/>
        <lane id="T1_1_T2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="417.00,295.20 440.30,295.20"/>
        <lane id="T1_1_T2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="417.00,298.40 440.30,298.40"/>
    </edge>
    <edge id="T1_2_T0_2" from="T1_2" to="T0_2" priority="2" type="street">
        <lane id="T1_2_T0_2_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="314.80,454.20 205.20,454.20"/>
        <lane id="T1_2_T0_2_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="314.80,451.60 205.20,451.60"/>
    </edge>
    <edge id="T1_2_T1_1" from="T1_2" to="T1_1" priority="2" type="street">
        <lane id="T1_2_T1_1_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="320.80,439.80 320.80,316.60"/>
        <lane id="T1_2_T1_1_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="323.40,439.80 323.40,316.60"/>
    </edge>
    <edge id="T1_2_T2_2" from="T1_2" to="T2_2" priority="2" type="street">
        <lane id="T1_2_T2_2_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="335.20,445.80 439.80,445.80"/>
        <lane id="T1_2_T2_2_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="335.20,448.40 439.80,448.40"/>
    </edge>
    <edge id="T2_0_T1_0" from="T2_0" to="T1_0" priority="2" type="street">
        <lane id="T2_0_T1_0_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="439.80,154.20 335.20,154.20"/>
        <lane id="T2_0_T1_0_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="439.80,151.60 335.20,151.60"/>
    </edge>
    <edge id="T2_0_T2_1" from="T2_0" to="T2_1" priority="2" type="street">
        <lane id="T2_0_T2_1_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="454.20,160.20 454.20,283.40"/>
        <lane id="T2_0_T2_1_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="451.60,160.20 451.60,283.40"/>
    </edge>
    <edge id="T2_0_T3_0" from="T2_0" to="T3_0" priority="2" type="street">
        <lane id="T2_0_T3_0_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="460.20,145.80 564.80,145.80"/>
        <lane id="T2_0_T3_0_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="460.20,148.40 564.80,148.40"/>
    </edge>
    <edge id="T2_1_T1_1" from="T2_1" to="T2_1_T1_1_bay" priority="4" type="arterial">
        <lane id="T2_1_T1_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="440.30,307.65 372.00,307.65"/>
        <lane id="T2_1_T1_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="440.30,304.80 372.00,304.80"/>
        <lane id="T2_1_T1_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="440.30,301.60 372.00,301.60"/>
    </edge>
    <edge id="T2_1_T1_1.L" from="T2_1_T1_1_bay" to="T1_1" priority="4" type="arterial">
        <lane id="T2_1_T1_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="358.00,310.85 334.70,310.85"/>
        <lane id="T2_1_T1_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="358.00,308.00 334.70,308.00"/>
        <lane id="T2_1_T1_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="358.00,304.80 334.70,304.80"/>
        <lane id="T2_1_T1_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="358.00,301.60 334.70,301.60"/>
    </edge>
    <edge id="T2_1_T2_0" from="T2_1" to="T2_0" priority="2" type="street">
        <lane id="T2_1_T2_0_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="445.80,283.40 445.80,160.20"/>
        <lane id="T2_1_T2_0_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="448.40,283.40 448.40,160.20"/>
    </edge>
    <edge id="T2_1_T2_2" from="T2_1" to="T2_2" priority="2" type="street">
        <lane id="T2_1_T2_2_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="454.20,316.60 454.20,439.80"/>
        <lane id="T2_1_T2_2_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="451.60,316.60 451.60,439.80"/>
    </edge>
    <edge id="T2_1_T3_1" from="T2_1" to="T2_1_T3_1_bay" priority="4" type="arterial">
        <lane id="T2_1_T3_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="459.70,292.35 528.00,292.35"/>
        <lane id="T2_1_T3_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="459.70,295.20 528.00,295.20"/>
        <lane id="T2_1_T3_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="459.70,298.40 528.00,298.40"/>
    </edge>
    <edge id="T2_1_T3_1.L" from="T2_1_T3_1_bay" to="T3_1" priority="4" type="arterial">
        <lane id="T2_1_T3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="542.00,289.15 565.30,289.15"/>
        <lane id="T2_1_T3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="542.00,292.00 565.30,292.00"/>
        <lane id="T2_1_T3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="542.00,295.20 565.30,295.20"/>
        <lane id="T2_1_T3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="542.00,298.40 565.30,298.40"/>
    </edge>
    <edge id="T2_2_T1_2" from="T2_2" to="T1_2" priority="2" type="street">
        <lane id="T2_2_T1_2_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="439.80,454.20 335.20,454.20"/>
        <lane id="T2_2_T1_2_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="439.80,451.60 335.20,451.60"/>
    </edge>
    <edge id="T2_2_T2_1" from="T2_2" to="T2_1" priority="2" type="street">
        <lane id="T2_2_T2_1_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="445.80,439.80 445.80,316.60"/>
        <lane id="T2_2_T2_1_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="448.40,439.80 448.40,316.60"/>
    </edge>
    <edge id="T2_2_T3_2" from="T2_2" to="T3_2" priority="2" type="street">
        <lane id="T2_2_T3_2_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="460.20,445.80 564.80,445.80"/>
        <lane id="T2_2_T3_2_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="460.20,448.40 564.80,448.40"/>
    </edge>
    <edge id="T3_0_T2_0" from="T3_0" to="T2_0" priority="2" type="street">
        <lane id="T3_0_T2_0_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="564.80,154.20 460.20,154.20"/>
        <lane id="T3_0_T2_0_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="564.80,151.60 460.20,151.60"/>
    </edge>
    <edge id="T3_0_T3_1" from="T3_0" to="T3_1" priority="2" type="street">
        <lane id="T3_0_T3_1_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="579.20,160.20 579.20,283.40"/>
        <lane id="T3_0_T3_1_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="576.60,160.20 576.60,283.40"/>
    </edge>
    <edge id="T3_0_T4_0" from="T3_0" to="T4_0" priority="2" type="street">
        <lane id="T3_0_T4_0_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="585.20,145.80 694.80,145.80"/>
        <lane id="T3_0_T4_0_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="585.20,148.40 694.80,148.40"/>
    </edge>
    <edge id="T3_1_T2_1" from="T3_1" to="T3_1_T2_1_bay" priority="4" type="arterial">
        <lane id="T3_1_T2_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="565.30,307.65 497.00,307.65"/>
        <lane id="T3_1_T2_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="565.30,304.80 497.00,304.80"/>
        <lane id="T3_1_T2_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="565.30,301.60 497.00,301.60"/>
    </edge>
    <edge id="T3_1_T2_1.L" from="T3_1_T2_1_bay" to="T2_1" priority="4" type="arterial">
        <lane id="T3_1_T2_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="483.00,310.85 459.70,310.85"/>
        <lane id="T3_1_T2_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="483.00,308.00 459.70,308.00"/>
        <lane id="T3_1_T2_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="483.00,304.80 459.70,304.80"/>
        <lane id="T3_1_T2_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="483.00,301.60 459.70,301.60"/>
    </edge>
    <edge id="T3_1_T3_0" from="T3_1" to="T3_0" priority="2" type="street">
        <lane id="T3_1_T3_0_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="570.80,283.40 570.80,160.20"/>
        <lane id="T3_1_T3_0_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="573.40,283.40 573.40,160.20"/>
    </edge>
    <edge id="T3_1_T3_2" from="T3_1" to="T3_2" priority="2" type="street">
        <lane id="T3_1_T3_2_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="579.20,316.60 579.20,439.80"/>
        <lane id="T3_1_T3_2_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="576.60,316.60 576.60,439.80"/>
    </edge>
    <edge id="T3_1_T4_1" from="T3_1" to="T3_1_T4_1_bay" priority="4" type="arterial">
        <lane id="T3_1_T4_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="584.70,292.35 653.00,292.35"/>
        <lane id="T3_1_T4_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="584.70,295.20 653.00,295.20"/>
        <lane id="T3_1_T4_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="584.70,298.40 653.00,298.40"/>
    </edge>
    <edge id="T3_1_T4_1.L" from="T3_1_T4_1_bay" to="T4_1" priority="4" type="arterial">
        <lane id="T3_1_T4_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="667.00,289.15 690.30,289.15"/>
        <lane id="T3_1_T4_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="667.00,292.00 690.30,292.00"/>
        <lane id="T3_1_T4_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="667.00,295.20 690.30,295.20"/>
        <lane id="T3_1_T4_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="667.00,298.40 690.30,298.40"/>
    </edge>
    <edge id="T3_2_T2_2" from="T3_2" to="T2_2" priority="2" type="street">
        <lane id="T3_2_T2_2_0" index="0" allow="pedestrian" speed="11.11" length="104.60" width="2.00" shape="564.80,454.20 460.20,454.20"/>
        <lane id="T3_2_T2_2_1" index="1" disallow="pedestrian" speed="11.11" length="104.60" width="3.20" shape="564.80,451.60 460.20,451.60"/>
    </edge>
    <edge id="T3_2_T3_1" from="T3_2" to="T3_1" priority="2" type="street">
        <lane id="T3_2_T3_1_0" index="0" allow="pedestrian" speed="11.11" length="123.20" width="2.00" shape="570.80,439.80 570.80,316.60"/>
        <lane id="T3_2_T3_1_1" index="1" disallow="pedestrian" speed="11.11" length="123.20" width="3.20" shape="573.40,439.80 573.40,316.60"/>
    </edge>
    <edge id="T3_2_T4_2" from="T3_2" to="T4_2" priority="2" type="street">
        <lane id="T3_2_T4_2_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="585.20,445.80 694.80,445.80"/>
        <lane id="T3_2_T4_2_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="585.20,448.40 694.80,448.40"/>
    </edge>
    <edge id="T4_0_T3_0" from="T4_0" to="T3_0" priority="2" type="street">
        <lane id="T4_0_T3_0_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="694.80,154.20 585.20,154.20"/>
        <lane id="T4_0_T3_0_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="694.80,151.60 585.20,151.60"/>
    </edge>
    <edge id="T4_0_T4_1" from="T4_0" to="T4_1" priority="2" type="street">
        <lane id="T4_0_T4_1_0" index="0" allow="pedestrian" speed="11.11" length="128.20" width="2.00" shape="704.20,155.20 704.20,283.40"/>
        <lane id="T4_0_T4_1_1" index="1" disallow="pedestrian" speed="11.11" length="128.20" width="3.20" shape="701.60,155.20 701.60,283.40"/>
    </edge>
    <edge id="T4_1_T3_1" from="T4_1" to="T4_1_T3_1_bay" priority="4" type="arterial">
        <lane id="T4_1_T3_1_0" index="0" allow="pedestrian" speed="13.89" length="68.30" width="2.50" shape="690.30,307.65 622.00,307.65"/>
        <lane id="T4_1_T3_1_1" index="1" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="690.30,304.80 622.00,304.80"/>
        <lane id="T4_1_T3_1_2" index="2" disallow="pedestrian" speed="13.89" length="68.30" width="3.20" shape="690.30,301.60 622.00,301.60"/>
    </edge>
    <edge id="T4_1_T3_1.L" from="T4_1_T3_1_bay" to="T3_1" priority="4" type="arterial">
        <lane id="T4_1_T3_1.L_0" index="0" allow="pedestrian" speed="13.89" length="23.30" width="2.50" shape="608.00,310.85 584.70,310.85"/>
        <lane id="T4_1_T3_1.L_1" index="1" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="608.00,308.00 584.70,308.00"/>
        <lane id="T4_1_T3_1.L_2" index="2" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="608.00,304.80 584.70,304.80"/>
        <lane id="T4_1_T3_1.L_3" index="3" disallow="pedestrian" speed="13.89" length="23.30" width="3.20" shape="608.00,301.60 584.70,301.60"/>
    </edge>
    <edge id="T4_1_T4_0" from="T4_1" to="T4_0" priority="2" type="street">
        <lane id="T4_1_T4_0_0" index="0" allow="pedestrian" speed="11.11" length="128.20" width="2.00" shape="695.80,283.40 695.80,155.20"/>
        <lane id="T4_1_T4_0_1" index="1" disallow="pedestrian" speed="11.11" length="128.20" width="3.20" shape="698.40,283.40 698.40,155.20"/>
    </edge>
    <edge id="T4_1_T4_2" from="T4_1" to="T4_2" priority="2" type="street">
        <lane id="T4_1_T4_2_0" index="0" allow="pedestrian" speed="11.11" length="131.40" width="2.00" shape="704.20,313.40 704.20,444.80"/>
        <lane id="T4_1_T4_2_1" index="1" disallow="pedestrian" speed="11.11" length="131.40" width="3.20" shape="701.60,313.40 701.60,444.80"/>
    </edge>
    <edge id="T4_1_XE_in" from="T4_1" to="XE_in" name="E bridge road" priority="3" type="overpass">
        <lane id="T4_1_XE_in_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="113.13" width="3.20" shape="709.70,295.20 822.61,295.20,7.00"/>
        <lane id="T4_1_XE_in_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="113.13" width="3.20" shape="709.70,298.40 822.61,298.40,7.00"/>
    </edge>
    <edge id="T4_2_T3_2" from="T4_2" to="T3_2" priority="2" type="street">
        <lane id="T4_2_T3_2_0" index="0" allow="pedestrian" speed="11.11" length="109.60" width="2.00" shape="694.80,454.20 585.20,454.20"/>
        <lane id="T4_2_T3_2_1" index="1" disallow="pedestrian" speed="11.11" length="109.60" width="3.20" shape="694.80,451.60 585.20,451.60"/>
    </edge>
    <edge id="T4_2_T4_1" from="T4_2" to="T4_1" priority="2" type="street">
        <lane id="T4_2_T4_1_0" index="0" allow="pedestrian" speed="11.11" length="131.40" width="2.00" shape="695.80,444.80 695.80,313.40"/>
        <lane id="T4_2_T4_1_1" index="1" disallow="pedestrian" speed="11.11" length="131.40" width="3.20" shape="698.40,444.80 698.40,313.40"/>
    </edge>
    <edge id="XE_in_T4_1" from="XE_in" to="T4_1" name="E bridge road" priority="3" type="overpass">
        <lane id="XE_in_T4_1_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="113.13" width="3.20" shape="822.61,304.80,7.00 709.70,304.80"/>
        <lane id="XE_in_T4_1_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="113.13" width="3.20" shape="822.61,301.60,7.00 709.70,301.60"/>
    </edge>
    <edge id="XE_in_XE_out" from="XE_in" to="XE_out" name="E bridge" priority="3" type="overpass">
        <lane id="XE_in_XE_out_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="837.04,295.20,7.00 967.03,295.20,7.00"/>
        <lane id="XE_in_XE_out_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="837.04,298.40,7.00 967.03,298.40,7.00"/>
    </edge>
    <edge id="XE_out_XE_in" from="XE_out" to="XE_in" name="E bridge" priority="3" type="overpass">
        <lane id="XE_out_XE_in_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="967.03,304.80,7.00 837.04,304.80,7.00"/>
        <lane id="XE_out_XE_in_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="967.03,301.60,7.00 837.04,301.60,7.00"/>
    </edge>
    <edge id="XW_in_T0_1" from="XW_in" to="T0_1" name="W bridge road" priority="3" type="overpass">
        <lane id="XW_in_T0_1_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="112.63" width="3.20" shape="77.39,295.20,7.00 189.80,295.20"/>
        <lane id="XW_in_T0_1_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="112.63" width="3.20" shape="77.39,298.40,7.00 189.80,298.40"/>
    </edge>
    <edge id="XW_in_XW_out" from="XW_in" to="XW_out" name="W bridge" priority="3" type="overpass">
        <lane id="XW_in_XW_out_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="62.96,304.80,7.00 -67.03,304.80,7.00"/>
        <lane id="XW_in_XW_out_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="62.96,301.60,7.00 -67.03,301.60,7.00"/>
    </edge>
    <edge id="XW_out_XW_in" from="XW_out" to="XW_in" name="W bridge" priority="3" type="overpass">
        <lane id="XW_out_XW_in_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="-67.03,295.20,7.00 62.96,295.20,7.00"/>
        <lane id="XW_out_XW_in_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="129.99" width="3.20" shape="-67.03,298.40,7.00 62.96,298.40,7.00"/>
    </edge>
    <edge id="ramp_I_Eb_XE_in" from="I_Eb" to="XE_in" name="Ramp" priority="2" type="highway_ramp" shape="899.00,440.00 869.00,389.60,2.00 839.00,339.20,5.00 830.00,300.00,7.00">
        <lane id="ramp_I_Eb_XE_in_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="131.64" width="3.20" shape="890.24,428.41 867.63,390.42,2.00 837.50,339.80,5.00 831.16,312.19,7.00"/>
    </edge>
    <edge id="ramp_I_Wa_XW_in" from="I_Wa" to="XW_in" name="Ramp" priority="2" type="highway_ramp" shape="1.00,160.00 31.00,210.40,2.00 61.00,260.80,5.00 70.00,300.00,7.00">
        <lane id="ramp_I_Wa_XW_in_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="131.64" width="3.20" shape="9.76,171.59 32.37,209.58,2.00 62.50,260.20,5.00 68.84,287.81,7.00"/>
    </edge>
    <edge id="ramp_O_Ea_XE_out" from="O_Ea" to="XE_out" name="Ramp" priority="2" type="highway_ramp" shape="901.00,160.00 931.00,210.40,2.00 961.00,260.80,5.00 970.00,300.00,7.00">
        <lane id="ramp_O_Ea_XE_out_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="135.71" width="3.20" shape="909.76,171.59 932.37,209.58,2.00 962.50,260.20,5.00 969.75,291.78,7.00"/>
    </edge>
    <edge id="ramp_O_Wb_XW_out" from="O_Wb" to="XW_out" name="Ramp" priority="2" type="highway_ramp" shape="-1.00,440.00 -31.00,389.60,2.00 -61.00,339.20,5.00 -70.00,300.00,7.00">
        <lane id="ramp_O_Wb_XW_out_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="135.71" width="3.20" shape="-9.76,428.41 -32.37,390.42,2.00 -62.50,339.80,5.00 -69.75,308.22,7.00"/>
    </edge>
    <edge id="ramp_XE_in_I_Ea" from="XE_in" to="I_Ea" name="Ramp" priority="2" type="highway_ramp" shape="830.00,300.00,7.00 839.00,260.80,5.00 869.00,210.40,2.00 899.00,160.00">
        <lane id="ramp_XE_in_I_Ea_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="131.64" width="3.20" shape="831.16,287.81,7.00 837.50,260.20,5.00 867.63,209.58,2.00 890.24,171.59"/>
    </edge>
    <edge id="ramp_XE_out_O_Eb" from="XE_out" to="O_Eb" name="Ramp" priority="2" type="highway_ramp" shape="970.00,300.00,7.00 961.00,339.20,5.00 931.00,389.60,2.00 901.00,440.00">
        <lane id="ramp_XE_out_O_Eb_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="135.71" width="3.20" shape="969.75,308.22,7.00 962.50,339.80,5.00 932.37,390.42,2.00 909.76,428.41"/>
    </edge>
    <edge id="ramp_XW_in_I_Wb" from="XW_in" to="I_Wb" name="Ramp" priority="2" type="highway_ramp" shape="70.00,300.00,7.00 61.00,339.20,5.00 31.00,389.60,2.00 1.00,440.00">
        <lane id="ramp_XW_in_I_Wb_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="131.64" width="3.20" shape="68.84,312.19,7.00 62.50,339.80,5.00 32.37,390.42,2.00 9.76,428.41"/>
    </edge>
    <edge id="ramp_XW_out_O_Wa" from="XW_out" to="O_Wa" name="Ramp" priority="2" type="highway_ramp" shape="-70.00,300.00,7.00 -61.00,260.80,5.00 -31.00,210.40,2.00 -1.00,160.00">
        <lane id="ramp_XW_out_O_Wa_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="135.71" width="3.20" shape="-69.75,291.78,7.00 -62.50,260.20,5.00 -32.37,209.58,2.00 -9.76,171.59"/>
    </edge>

    <tlLogic id="T0_1" type="static" programID="0" offset="0">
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
    <tlLogic id="T1_1" type="static" programID="0" offset="0">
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
    <tlLogic id="T2_1" type="static" programID="0" offset="0">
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
    <tlLogic id="T3_1" type="static" programID="0" offset="0">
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
    <tlLogic id="T4_1" type="static" programID="0" offset="0">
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
    <tlLogic id="XE_in" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrGGgGGG"/>
        <phase duration="3"  state="rrryyyyyy"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="GGGrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="XW_in" type="static" programID="0" offset="0">
        <phase duration="36" state="GGGrrrGGg"/>
        <phase duration="3"  state="yyyrrryyy"/>
        <phase duration="1"  state="rrrrrrrrr"/>
        <phase duration="36" state="rrrGGGrrr"/>
        <phase duration="3"  state="rrryyyrrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>

    <junction id="I_E0" type="priority" x="899.00" y="100.00" incLanes="I_Ea_I_E0_0 I_Ea_I_E0_1" intLanes=":I_E0_0_0 :I_E0_0_1" shape="892.60,100.25 899.00,100.25 898.98,99.75" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_E1" type="priority" x="899.00" y="500.00" incLanes="I_N1_I_E1_0 I_N1_I_E1_1" intLanes=":I_E1_0_0 :I_E1_0_1" shape="899.00,499.75 892.60,499.75 898.98,500.25" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_Ea" type="priority" x="899.00" y="160.00" incLanes="I_Eb_I_Ea_0 I_Eb_I_Ea_1 ramp_XE_in_I_Ea_0" intLanes=":I_Ea_0_0 :I_Ea_0_1 :I_Ea_2_0" shape="892.60,172.68 899.00,172.68 899.00,162.57 892.60,162.57 892.14,165.84 891.60,166.91 890.86,167.92 889.94,169.13 888.87,170.77 891.62,172.41" radius="1.93">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="I_Eb" type="priority" x="899.00" y="440.00" incLanes="I_E1_I_Eb_0 I_E1_I_Eb_1" intLanes=":I_Eb_0_0 :I_Eb_1_0 :I_Eb_1_1" shape="892.60,437.43 899.00,437.43 899.00,427.32 892.60,427.32 891.62,427.59 888.87,429.23 890.86,432.08 891.60,433.09 892.14,434.16 892.48,435.53" radius="1.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="I_N0" type="priority" x="100.00" y="599.00" incLanes="I_W1_I_N0_0 I_W1_I_N0_1" intLanes=":I_N0_0_0 :I_N0_0_1" shape="100.25,599.00 100.25,592.60 99.75,598.98" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_N1" type="priority" x="800.00" y="599.00" incLanes="I_N0_I_N1_0 I_N0_I_N1_1" intLanes=":I_N1_0_0 :I_N1_0_1" shape="800.25,598.98 799.75,592.60 799.75,599.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_S0" type="priority" x="100.00" y="1.00" incLanes="I_S1_I_S0_0 I_S1_I_S0_1" intLanes=":I_S0_0_0 :I_S0_0_1" shape="100.25,7.40 100.25,1.00 99.75,1.02" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_S1" type="priority" x="800.00" y="1.00" incLanes="I_E0_I_S1_0 I_E0_I_S1_1" intLanes=":I_S1_0_0 :I_S1_0_1" shape="799.75,7.40 800.25,1.02 799.75,1.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_W0" type="priority" x="1.00" y="100.00" incLanes="I_S0_I_W0_0 I_S0_I_W0_1" intLanes=":I_W0_0_0 :I_W0_0_1" shape="1.00,100.25 7.40,100.25 1.02,99.75" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_W1" type="priority" x="1.00" y="500.00" incLanes="I_Wb_I_W1_0 I_Wb_I_W1_1" intLanes=":I_W1_0_0 :I_W1_0_1" shape="1.02,500.25 7.40,499.75 1.00,499.75" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="I_Wa" type="priority" x="1.00" y="160.00" incLanes="I_W0_I_Wa_0 I_W0_I_Wa_1" intLanes=":I_Wa_0_0 :I_Wa_1_0 :I_Wa_1_1" shape="1.00,172.68 7.40,172.68 8.38,172.41 11.13,170.77 9.14,167.92 8.40,166.91 7.86,165.84 7.52,164.47 7.40,162.57 1.00,162.57" radius="1.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="I_Wb" type="priority" x="1.00" y="440.00" incLanes="ramp_XW_in_I_Wb_0 I_Wa_I_Wb_0 I_Wa_I_Wb_1" intLanes=":I_Wb_0_0 :I_Wb_1_0 :I_Wb_1_1" shape="1.00,437.43 7.40,437.43 7.86,434.16 8.40,433.09 9.14,432.08 10.06,430.87 11.13,429.23 8.38,427.59 7.40,427.32 1.00,427.32" radius="1.93">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="O_E0" type="priority" x="901.00" y="100.00" incLanes="O_S1_O_E0_0 O_S1_O_E0_1" intLanes=":O_E0_0_0 :O_E0_0_1" shape="901.00,100.00 907.40,100.00 907.38,99.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_E1" type="priority" x="901.00" y="500.00" incLanes="O_Eb_O_E1_0 O_Eb_O_E1_1" intLanes=":O_E1_0_0 :O_E1_0_1" shape="907.40,500.00 901.00,500.00 907.38,500.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_Ea" type="priority" x="901.00" y="160.00" incLanes="O_E0_O_Ea_0 O_E0_O_Ea_1" intLanes=":O_Ea_0_0 :O_Ea_1_0 :O_Ea_1_1" shape="901.00,172.68 907.40,172.68 908.38,172.41 911.13,170.77 909.14,167.92 908.40,166.91 907.86,165.84 907.52,164.47 907.40,162.57 901.00,162.57" radius="1.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="O_Eb" type="priority" x="901.00" y="440.00" incLanes="ramp_XE_out_O_Eb_0 O_Ea_O_Eb_0 O_Ea_O_Eb_1" intLanes=":O_Eb_0_0 :O_Eb_1_0 :O_Eb_1_1" shape="901.00,437.43 907.40,437.43 907.86,434.16 908.40,433.09 909.14,432.08 910.06,430.87 911.13,429.23 908.38,427.59 907.40,427.32 901.00,427.32" radius="1.93">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="O_N0" type="priority" x="100.00" y="601.00" incLanes="O_N1_O_N0_0 O_N1_O_N0_1" intLanes=":O_N0_0_0 :O_N0_0_1" shape="100.00,607.40 100.00,601.00 99.50,607.38" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_N1" type="priority" x="800.00" y="601.00" incLanes="O_E1_O_N1_0 O_E1_O_N1_1" intLanes=":O_N1_0_0 :O_N1_0_1" shape="800.50,607.38 800.00,601.00 800.00,607.40" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_S0" type="priority" x="100.00" y="-1.00" incLanes="O_W0_O_S0_0 O_W0_O_S0_1" intLanes=":O_S0_0_0 :O_S0_0_1" shape="100.00,-1.00 100.00,-7.40 99.50,-7.38" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_S1" type="priority" x="800.00" y="-1.00" incLanes="O_S0_O_S1_0 O_S0_O_S1_1" intLanes=":O_S1_0_0 :O_S1_0_1" shape="800.00,-1.00 800.50,-7.38 800.00,-7.40" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_W0" type="priority" x="-1.00" y="100.00" incLanes="O_Wa_O_W0_0 O_Wa_O_W0_1" intLanes=":O_W0_0_0 :O_W0_0_1" shape="-7.40,100.00 -1.00,100.00 -7.38,99.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_W1" type="priority" x="-1.00" y="500.00" incLanes="O_N0_O_W1_0 O_N0_O_W1_1" intLanes=":O_W1_0_0 :O_W1_0_1" shape="-7.38,500.50 -1.00,500.00 -7.40,500.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="O_Wa" type="priority" x="-1.00" y="160.00" incLanes="O_Wb_O_Wa_0 O_Wb_O_Wa_1 ramp_XW_out_O_Wa_0" intLanes=":O_Wa_0_0 :O_Wa_0_1 :O_Wa_2_0" shape="-7.40,172.68 -1.00,172.68 -1.00,162.57 -7.40,162.57 -7.86,165.84 -8.40,166.91 -9.14,167.92 -10.06,169.13 -11.13,170.77 -8.38,172.41" radius="1.93">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="O_Wb" type="priority" x="-1.00" y="440.00" incLanes="O_W1_O_Wb_0 O_W1_O_Wb_1" intLanes=":O_Wb_0_0 :O_Wb_1_0 :O_Wb_1_1" shape="-7.40,437.43 -1.00,437.43 -1.00,427.32 -7.40,427.32 -8.38,427.59 -11.13,429.23 -9.14,432.08 -8.40,433.09 -7.86,434.16 -7.52,435.53" radius="1.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T0_0" type="priority" x="200.00" y="150.00" incLanes="T0_1_T0_0_0 T0_1_T0_0_1 T1_0_T0_0_0 T1_0_T0_0_1 :T0_0_w1_0" intLanes=":T0_0_0_0 :T0_0_1_0 :T0_0_c0_0" shape="194.80,155.20 205.20,155.20 205.20,144.80 202.02,145.09 199.42,145.96 197.40,147.40 195.96,149.42 195.09,152.02" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="T0_1" type="traffic_light" x="200.00" y="300.00" incLanes="T0_2_T0_1_0 T0_2_T0_1_1 T1_1_T0_1.L_0 T1_1_T0_1.L_1 T1_1_T0_1.L_2 T1_1_T0_1.L_3 T0_0_T0_1_0 T0_0_T0_1_1 XW_in_T0_1_0 XW_in_T0_1_1 :T0_1_w1_0 :T0_1_w2_0 :T0_1_w3_0 :T0_1_w0_0" intLanes=":T0_1_14_0 :T0_1_1_0 :T0_1_15_0 :T0_1_16_0 :T0_1_4_0 :T0_1_4_1 :T0_1_17_0 :T0_1_18_0 :T0_1_8_0 :T0_1_19_0 :T0_1_20_0 :T0_1_11_0 :T0_1_11_1 :T0_1_21_0 :T0_1_c0_0 :T0_1_c1_0 :T0_1_c2_0 :T0_1_c3_0" shape="194.80,317.10 205.20,317.10 205.76,314.32 206.45,313.35 207.42,312.66 208.67,312.24 210.20,312.10 210.20,291.10 207.42,290.54 206.45,289.85 205.76,288.88 205.34,287.63 205.20,286.10 194.80,286.10 194.66,288.39 194.24,290.27 193.55,291.72 192.58,292.77 191.33,293.39 189.80,293.60 189.80,306.40 192.58,307.59 193.55,309.08 194.24,311.16 194.66,313.83" radius="5.00">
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
    <junction id="T0_1_T1_1_bay" type="priority" x="285.00" y="300.00" incLanes="T0_1_T1_1_0 T0_1_T1_1_1 T0_1_T1_1_2" intLanes=":T0_1_T1_1_bay_0_0 :T0_1_T1_1_bay_0_1 :T0_1_T1_1_bay_0_2" shape="292.00,300.00 292.00,287.90 288.97,288.14 286.77,288.73 283.23,290.27 281.03,290.86 278.00,291.10 278.00,300.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T0_2" type="priority" x="200.00" y="450.00" incLanes="T1_2_T0_2_0 T1_2_T0_2_1 T0_1_T0_2_0 T0_1_T0_2_1 :T0_2_w1_0" intLanes=":T0_2_0_0 :T0_2_1_0 :T0_2_c0_0" shape="205.20,455.20 205.20,444.80 194.80,444.80 195.09,447.98 195.96,450.58 197.40,452.60 199.42,454.04 202.02,454.91" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="T1_0" type="priority_stop" x="325.00" y="150.00" incLanes="T1_1_T1_0_0 T1_1_T1_0_1 T2_0_T1_0_0 T2_0_T1_0_1 T0_0_T1_0_0 T0_0_T1_0_1 :T1_0_w1_0 :T1_0_w2_0 :T1_0_w0_0" intLanes=":T1_0_0_0 :T1_0_1_0 :T1_0_6_0 :T1_0_3_0 :T1_0_4_0 :T1_0_7_0 :T1_0_c0_0 :T1_0_c1_0 :T1_0_c2_0" shape="319.80,160.20 330.20,160.20 330.76,157.42 331.45,156.45 332.42,155.76 333.67,155.34 335.20,155.20 335.20,144.80 314.80,144.80 314.80,155.20 317.58,155.76 318.55,156.45 319.24,157.42 319.66,158.67" radius="5.00">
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
    <junction id="T1_1" type="traffic_light" x="325.00" y="300.00" incLanes="T1_2_T1_1_0 T1_2_T1_1_1 T2_1_T1_1.L_0 T2_1_T1_1.L_1 T2_1_T1_1.L_2 T2_1_T1_1.L_3 T1_0_T1_1_0 T1_0_T1_1_1 T0_1_T1_1.L_0 T0_1_T1_1.L_1 T0_1_T1_1.L_2 T0_1_T1_1.L_3 :T1_1_w1_0 :T1_1_w2_0 :T1_1_w3_0 :T1_1_w0_0" intLanes=":T1_1_14_0 :T1_1_1_0 :T1_1_15_0 :T1_1_16_0 :T1_1_4_0 :T1_1_4_1 :T1_1_17_0 :T1_1_18_0 :T1_1_8_0 :T1_1_19_0 :T1_1_20_0 :T1_1_11_0 :T1_1_11_1 :T1_1_21_0 :T1_1_c0_0 :T1_1_c1_0 :T1_1_c2_0 :T1_1_c3_0" shape="319.80,316.60 330.20,316.60 330.70,314.10 331.32,313.23 332.20,312.60 333.32,312.23 334.70,312.10 334.70,291.10 332.20,290.24 331.32,289.18 330.70,287.68 330.32,285.75 330.20,283.40 319.80,283.40 319.30,285.90 318.68,286.77 317.80,287.40 316.68,287.77 315.30,287.90 315.30,308.90 317.80,309.76 318.68,310.82 319.30,312.32 319.68,314.25" radius="4.50">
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
    <junction id="T1_1_T0_1_bay" type="priority" x="240.00" y="300.00" incLanes="T1_1_T0_1_0 T1_1_T0_1_1 T1_1_T0_1_2" intLanes=":T1_1_T0_1_bay_0_0 :T1_1_T0_1_bay_0_1 :T1_1_T0_1_bay_0_2" shape="247.00,308.90 247.00,300.00 233.00,300.00 233.00,312.10 236.03,311.86 238.23,311.27 241.77,309.73 243.97,309.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T1_1_T2_1_bay" type="priority" x="410.00" y="300.00" incLanes="T1_1_T2_1_0 T1_1_T2_1_1 T1_1_T2_1_2" intLanes=":T1_1_T2_1_bay_0_0 :T1_1_T2_1_bay_0_1 :T1_1_T2_1_bay_0_2" shape="417.00,300.00 417.00,287.90 413.97,288.14 411.77,288.73 408.23,290.27 406.03,290.86 403.00,291.10 403.00,300.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T1_2" type="priority_stop" x="325.00" y="450.00" incLanes="T2_2_T1_2_0 T2_2_T1_2_1 T1_1_T1_2_0 T1_1_T1_2_1 T0_2_T1_2_0 T0_2_T1_2_1 :T1_2_w1_0 :T1_2_w2_0 :T1_2_w0_0" intLanes=":T1_2_0_0 :T1_2_6_0 :T1_2_2_0 :T1_2_3_0 :T1_2_7_0 :T1_2_5_0 :T1_2_c0_0 :T1_2_c1_0 :T1_2_c2_0" shape="335.20,455.20 335.20,444.80 332.42,444.24 331.45,443.55 330.76,442.58 330.34,441.33 330.20,439.80 319.80,439.80 319.24,442.58 318.55,443.55 317.58,444.24 316.33,444.66 314.80,444.80 314.80,455.20" radius="5.00">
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
    <junction id="T2_0" type="priority_stop" x="450.00" y="150.00" incLanes="T2_1_T2_0_0 T2_1_T2_0_1 T3_0_T2_0_0 T3_0_T2_0_1 T1_0_T2_0_0 T1_0_T2_0_1 :T2_0_w1_0 :T2_0_w2_0 :T2_0_w0_0" intLanes=":T2_0_0_0 :T2_0_1_0 :T2_0_6_0 :T2_0_3_0 :T2_0_4_0 :T2_0_7_0 :T2_0_c0_0 :T2_0_c1_0 :T2_0_c2_0" shape="444.80,160.20 455.20,160.20 455.76,157.42 456.45,156.45 457.42,155.76 458.67,155.34 460.20,155.20 460.20,144.80 439.80,144.80 439.80,155.20 442.58,155.76 443.55,156.45 444.24,157.42 444.66,158.67" radius="5.00">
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
    <junction id="T2_1" type="traffic_light" x="450.00" y="300.00" incLanes="T2_2_T2_1_0 T2_2_T2_1_1 T3_1_T2_1.L_0 T3_1_T2_1.L_1 T3_1_T2_1.L_2 T3_1_T2_1.L_3 T2_0_T2_1_0 T2_0_T2_1_1 T1_1_T2_1.L_0 T1_1_T2_1.L_1 T1_1_T2_1.L_2 T1_1_T2_1.L_3 :T2_1_w1_0 :T2_1_w2_0 :T2_1_w3_0 :T2_1_w0_0" intLanes=":T2_1_14_0 :T2_1_1_0 :T2_1_15_0 :T2_1_16_0 :T2_1_4_0 :T2_1_4_1 :T2_1_17_0 :T2_1_18_0 :T2_1_8_0 :T2_1_19_0 :T2_1_20_0 :T2_1_11_0 :T2_1_11_1 :T2_1_21_0 :T2_1_c0_0 :T2_1_c1_0 :T2_1_c2_0 :T2_1_c3_0" shape="444.80,316.60 455.20,316.60 455.70,314.10 456.32,313.23 457.20,312.60 458.32,312.23 459.70,312.10 459.70,291.10 457.20,290.24 456.32,289.18 455.70,287.68 455.32,285.75 455.20,283.40 444.80,283.40 444.30,285.90 443.68,286.77 442.80,287.40 441.68,287.77 440.30,287.90 440.30,308.90 442.80,309.76 443.68,310.82 444.30,312.32 444.68,314.25" radius="4.50">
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
    <junction id="T2_1_T1_1_bay" type="priority" x="365.00" y="300.00" incLanes="T2_1_T1_1_0 T2_1_T1_1_1 T2_1_T1_1_2" intLanes=":T2_1_T1_1_bay_0_0 :T2_1_T1_1_bay_0_1 :T2_1_T1_1_bay_0_2" shape="372.00,308.90 372.00,300.00 358.00,300.00 358.00,312.10 361.03,311.86 363.23,311.27 366.77,309.73 368.97,309.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T2_1_T3_1_bay" type="priority" x="535.00" y="300.00" incLanes="T2_1_T3_1_0 T2_1_T3_1_1 T2_1_T3_1_2" intLanes=":T2_1_T3_1_bay_0_0 :T2_1_T3_1_bay_0_1 :T2_1_T3_1_bay_0_2" shape="542.00,300.00 542.00,287.90 538.97,288.14 536.77,288.73 533.23,290.27 531.03,290.86 528.00,291.10 528.00,300.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T2_2" type="priority_stop" x="450.00" y="450.00" incLanes="T3_2_T2_2_0 T3_2_T2_2_1 T2_1_T2_2_0 T2_1_T2_2_1 T1_2_T2_2_0 T1_2_T2_2_1 :T2_2_w1_0 :T2_2_w2_0 :T2_2_w0_0" intLanes=":T2_2_0_0 :T2_2_6_0 :T2_2_2_0 :T2_2_3_0 :T2_2_7_0 :T2_2_5_0 :T2_2_c0_0 :T2_2_c1_0 :T2_2_c2_0" shape="460.20,455.20 460.20,444.80 457.42,444.24 456.45,443.55 455.76,442.58 455.34,441.33 455.20,439.80 444.80,439.80 444.24,442.58 443.55,443.55 442.58,444.24 441.33,444.66 439.80,444.80 439.80,455.20" radius="5.00">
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
    <junction id="T3_0" type="priority_stop" x="575.00" y="150.00" incLanes="T3_1_T3_0_0 T3_1_T3_0_1 T4_0_T3_0_0 T4_0_T3_0_1 T2_0_T3_0_0 T2_0_T3_0_1 :T3_0_w1_0 :T3_0_w2_0 :T3_0_w0_0" intLanes=":T3_0_0_0 :T3_0_1_0 :T3_0_6_0 :T3_0_3_0 :T3_0_4_0 :T3_0_7_0 :T3_0_c0_0 :T3_0_c1_0 :T3_0_c2_0" shape="569.80,160.20 580.20,160.20 580.76,157.42 581.45,156.45 582.42,155.76 583.67,155.34 585.20,155.20 585.20,144.80 564.80,144.80 564.80,155.20 567.58,155.76 568.55,156.45 569.24,157.42 569.66,158.67" radius="5.00">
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
    <junction id="T3_1" type="traffic_light" x="575.00" y="300.00" incLanes="T3_2_T3_1_0 T3_2_T3_1_1 T4_1_T3_1.L_0 T4_1_T3_1.L_1 T4_1_T3_1.L_2 T4_1_T3_1.L_3 T3_0_T3_1_0 T3_0_T3_1_1 T2_1_T3_1.L_0 T2_1_T3_1.L_1 T2_1_T3_1.L_2 T2_1_T3_1.L_3 :T3_1_w1_0 :T3_1_w2_0 :T3_1_w3_0 :T3_1_w0_0" intLanes=":T3_1_14_0 :T3_1_1_0 :T3_1_15_0 :T3_1_16_0 :T3_1_4_0 :T3_1_4_1 :T3_1_17_0 :T3_1_18_0 :T3_1_8_0 :T3_1_19_0 :T3_1_20_0 :T3_1_11_0 :T3_1_11_1 :T3_1_21_0 :T3_1_c0_0 :T3_1_c1_0 :T3_1_c2_0 :T3_1_c3_0" shape="569.80,316.60 580.20,316.60 580.70,314.10 581.33,313.23 582.20,312.60 583.33,312.23 584.70,312.10 584.70,291.10 582.20,290.24 581.33,289.18 580.70,287.68 580.33,285.75 580.20,283.40 569.80,283.40 569.30,285.90 568.67,286.77 567.80,287.40 566.67,287.77 565.30,287.90 565.30,308.90 567.80,309.76 568.67,310.82 569.30,312.32 569.67,314.25" radius="4.50">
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
    <junction id="T3_1_T2_1_bay" type="priority" x="490.00" y="300.00" incLanes="T3_1_T2_1_0 T3_1_T2_1_1 T3_1_T2_1_2" intLanes=":T3_1_T2_1_bay_0_0 :T3_1_T2_1_bay_0_1 :T3_1_T2_1_bay_0_2" shape="497.00,308.90 497.00,300.00 483.00,300.00 483.00,312.10 486.03,311.86 488.23,311.27 491.77,309.73 493.97,309.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T3_1_T4_1_bay" type="priority" x="660.00" y="300.00" incLanes="T3_1_T4_1_0 T3_1_T4_1_1 T3_1_T4_1_2" intLanes=":T3_1_T4_1_bay_0_0 :T3_1_T4_1_bay_0_1 :T3_1_T4_1_bay_0_2" shape="667.00,300.00 667.00,287.90 663.97,288.14 661.77,288.73 658.23,290.27 656.03,290.86 653.00,291.10 653.00,300.00" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T3_2" type="priority_stop" x="575.00" y="450.00" incLanes="T4_2_T3_2_0 T4_2_T3_2_1 T3_1_T3_2_0 T3_1_T3_2_1 T2_2_T3_2_0 T2_2_T3_2_1 :T3_2_w1_0 :T3_2_w2_0 :T3_2_w0_0" intLanes=":T3_2_0_0 :T3_2_6_0 :T3_2_2_0 :T3_2_3_0 :T3_2_7_0 :T3_2_5_0 :T3_2_c0_0 :T3_2_c1_0 :T3_2_c2_0" shape="585.20,455.20 585.20,444.80 582.42,444.24 581.45,443.55 580.76,442.58 580.34,441.33 580.20,439.80 569.80,439.80 569.24,442.58 568.55,443.55 567.58,444.24 566.33,444.66 564.80,444.80 564.80,455.20" radius="5.00">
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
    <junction id="T4_0" type="priority" x="700.00" y="150.00" incLanes="T4_1_T4_0_0 T4_1_T4_0_1 T3_0_T4_0_0 T3_0_T4_0_1 :T4_0_w1_0" intLanes=":T4_0_0_0 :T4_0_1_0 :T4_0_c0_0" shape="694.80,155.20 705.20,155.20 704.91,152.02 704.04,149.42 702.60,147.40 700.58,145.96 697.98,145.09 694.80,144.80" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="T4_1" type="traffic_light" x="700.00" y="300.00" incLanes="T4_2_T4_1_0 T4_2_T4_1_1 XE_in_T4_1_0 XE_in_T4_1_1 T4_0_T4_1_0 T4_0_T4_1_1 T3_1_T4_1.L_0 T3_1_T4_1.L_1 T3_1_T4_1.L_2 T3_1_T4_1.L_3 :T4_1_w1_0 :T4_1_w2_0 :T4_1_w3_0 :T4_1_w0_0" intLanes=":T4_1_14_0 :T4_1_1_0 :T4_1_15_0 :T4_1_16_0 :T4_1_4_0 :T4_1_4_1 :T4_1_17_0 :T4_1_18_0 :T4_1_8_0 :T4_1_19_0 :T4_1_20_0 :T4_1_11_0 :T4_1_11_1 :T4_1_21_0 :T4_1_c0_0 :T4_1_c1_0 :T4_1_c2_0 :T4_1_c3_0" shape="694.80,313.40 705.20,313.40 705.33,311.26 705.70,309.51 706.33,308.15 707.20,307.18 708.33,306.59 709.70,306.40 709.70,293.60 707.20,292.47 706.33,291.05 705.70,289.07 705.33,286.52 705.20,283.40 694.80,283.40 694.30,285.90 693.67,286.77 692.80,287.40 691.67,287.77 690.30,287.90 690.30,308.90 692.80,309.40 693.67,310.02 694.30,310.90 694.67,312.02" radius="4.50">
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
    <junction id="T4_1_T3_1_bay" type="priority" x="615.00" y="300.00" incLanes="T4_1_T3_1_0 T4_1_T3_1_1 T4_1_T3_1_2" intLanes=":T4_1_T3_1_bay_0_0 :T4_1_T3_1_bay_0_1 :T4_1_T3_1_bay_0_2" shape="622.00,308.90 622.00,300.00 608.00,300.00 608.00,312.10 611.03,311.86 613.23,311.27 616.77,309.73 618.97,309.14" radius="7.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="T4_2" type="priority" x="700.00" y="450.00" incLanes="T4_1_T4_2_0 T4_1_T4_2_1 T3_2_T4_2_0 T3_2_T4_2_1 :T4_2_w1_0" intLanes=":T4_2_0_0 :T4_2_1_0 :T4_2_c0_0" shape="705.20,444.80 694.80,444.80 694.80,455.20 697.98,454.91 700.58,454.04 702.60,452.60 704.04,450.58 704.91,447.98" radius="5.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="XE_in" type="traffic_light" x="830.00" y="300.00" z="7.00" incLanes="ramp_I_Eb_XE_in_0 XE_out_XE_in_0 XE_out_XE_in_1 T4_1_XE_in_0 T4_1_XE_in_1" intLanes=":XE_in_0_0 :XE_in_1_0 :XE_in_2_0 :XE_in_3_0 :XE_in_3_1 :XE_in_9_0 :XE_in_6_0 :XE_in_7_0 :XE_in_7_1" shape="829.60,312.55,7.00 832.72,311.83,7.00 832.64,308.81,7.00 833.18,307.76,7.00 834.09,307.00,7.00 835.38,306.55,7.00 837.04,306.40,7.00 837.04,293.60,7.00 834.09,293.00,7.00 833.18,292.24,7.00 832.64,291.19,7.00 832.49,289.83,7.00 832.72,288.17,7.00 829.60,287.45,7.00 828.19,290.87,7.00 827.15,292.06,7.00 825.87,292.92,7.00 824.35,293.43,7.00 822.61,293.60,7.00 822.61,306.40,7.00 825.87,307.08,7.00 827.15,307.94,7.00 828.19,309.13,7.00 829.01,310.67,7.00" radius="5.57">
        <request index="0" response="000011000" foes="000011000" cont="0"/>
        <request index="1" response="111111000" foes="111111000" cont="0"/>
        <request index="2" response="110111000" foes="110111000" cont="0"/>
        <request index="3" response="000000000" foes="000000111" cont="0"/>
        <request index="4" response="000000000" foes="000000111" cont="0"/>
        <request index="5" response="111000000" foes="111000110" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000000" foes="000100110" cont="0"/>
    </junction>
    <junction id="XE_out" type="priority" x="970.00" y="300.00" z="7.00" incLanes="ramp_O_Ea_XE_out_0 XE_in_XE_out_0 XE_in_XE_out_1" intLanes=":XE_out_0_0 :XE_out_1_0 :XE_out_1_1 :XE_out_3_0" shape="971.31,291.42,7.00 968.19,292.14,7.00 968.21,292.95,7.00 968.07,293.23,7.00 967.83,293.44,7.00 967.48,293.56,7.00 967.03,293.60,7.00 967.03,306.40,7.00 967.83,306.56,7.00 968.07,306.77,7.00 968.21,307.05,7.00 968.26,307.42,7.00 968.19,307.86,7.00 971.31,308.58,7.00 972.11,304.98,7.00 972.59,302.27,7.00 972.75,300.00,7.00 972.59,297.73,7.00 972.11,295.02,7.00" radius="1.50">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0111" cont="0"/>
    </junction>
    <junction id="XW_in" type="traffic_light" x="70.00" y="300.00" z="7.00" incLanes="T0_1_XW_in_0 T0_1_XW_in_1 ramp_I_Wa_XW_in_0 XW_out_XW_in_0 XW_out_XW_in_1" intLanes=":XW_in_0_0 :XW_in_1_0 :XW_in_1_1 :XW_in_3_0 :XW_in_4_0 :XW_in_5_0 :XW_in_6_0 :XW_in_6_1 :XW_in_9_0" shape="77.39,306.40,7.00 77.39,293.60,7.00 74.13,292.92,7.00 72.85,292.06,7.00 71.81,290.87,7.00 70.99,289.33,7.00 70.40,287.45,7.00 67.28,288.17,7.00 67.36,291.19,7.00 66.82,292.24,7.00 65.91,293.00,7.00 64.62,293.45,7.00 62.96,293.60,7.00 62.96,306.40,7.00 65.91,307.00,7.00 66.82,307.76,7.00 67.36,308.81,7.00 67.51,310.17,7.00 67.28,311.83,7.00 70.40,312.55,7.00 71.81,309.13,7.00 72.85,307.94,7.00 74.13,307.08,7.00 75.65,306.57,7.00" radius="5.57">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="100110000" cont="0"/>
        <request index="2" response="000000000" foes="100110000" cont="0"/>
        <request index="3" response="011000000" foes="011000000" cont="0"/>
        <request index="4" response="111000111" foes="111000111" cont="0"/>
        <request index="5" response="111000110" foes="111000110" cont="0"/>
        <request index="6" response="000000000" foes="000111000" cont="0"/>
        <request index="7" response="000000000" foes="000111000" cont="0"/>
        <request index="8" response="000000111" foes="000110111" cont="1"/>
    </junction>
    <junction id="XW_out" type="priority" x="-70.00" y="300.00" z="7.00" incLanes="ramp_O_Wb_XW_out_0 XW_in_XW_out_0 XW_in_XW_out_1" intLanes=":XW_out_0_0 :XW_out_1_0 :XW_out_1_1 :XW_out_3_0" shape="-71.31,308.58,7.00 -68.19,307.86,7.00 -68.21,307.05,7.00 -68.07,306.77,7.00 -67.83,306.56,7.00 -67.48,306.44,7.00 -67.03,306.40,7.00 -67.03,293.60,7.00 -67.83,293.44,7.00 -68.07,293.23,7.00 -68.21,292.95,7.00 -68.26,292.58,7.00 -68.19,292.14,7.00 -71.31,291.42,7.00 -72.11,295.02,7.00 -72.59,297.73,7.00 -72.75,300.00,7.00 -72.59,302.27,7.00 -72.11,304.98,7.00" radius="1.50">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0111" cont="0"/>
    </junction>

    <junction id=":T0_1_14_0" type="internal" x="193.80" y="305.77" incLanes=":T0_1_0_0" intLanes=":T0_1_4_0 :T0_1_4_1 :T0_1_9_0 :T0_1_c0_0 :T0_1_c3_0"/>
    <junction id=":T0_1_15_0" type="internal" x="199.10" y="309.29" incLanes=":T0_1_2_0 T0_0_T0_1_1" intLanes=":T0_1_4_0 :T0_1_4_1 :T0_1_6_0 :T0_1_7_0 :T0_1_8_0 :T0_1_11_0 :T0_1_11_1 :T0_1_13_0 :T0_1_c0_0 :T0_1_c1_0"/>
    <junction id=":T0_1_16_0" type="internal" x="202.14" y="313.12" incLanes=":T0_1_3_0" intLanes=":T0_1_8_0 :T0_1_13_0 :T0_1_c0_0 :T0_1_c1_0"/>
    <junction id=":T0_1_17_0" type="internal" x="206.39" y="300.88" incLanes=":T0_1_6_0 XW_in_T0_1_0 XW_in_T0_1_1" intLanes=":T0_1_1_0 :T0_1_2_0 :T0_1_8_0 :T0_1_9_0 :T0_1_10_0 :T0_1_11_0 :T0_1_11_1 :T0_1_c1_0 :T0_1_c2_0"/>
    <junction id=":T0_1_18_0" type="internal" x="206.20" y="294.48" incLanes=":T0_1_7_0" intLanes=":T0_1_2_0 :T0_1_11_0 :T0_1_11_1 :T0_1_c1_0 :T0_1_c2_0"/>
    <junction id=":T0_1_19_0" type="internal" x="200.89" y="292.58" incLanes=":T0_1_9_0 T0_2_T0_1_1" intLanes=":T0_1_0_0 :T0_1_1_0 :T0_1_4_0 :T0_1_4_1 :T0_1_6_0 :T0_1_11_0 :T0_1_11_1 :T0_1_13_0 :T0_1_c2_0 :T0_1_c3_0"/>
    <junction id=":T0_1_20_0" type="internal" x="197.86" y="290.08" incLanes=":T0_1_10_0" intLanes=":T0_1_1_0 :T0_1_6_0 :T0_1_c2_0 :T0_1_c3_0"/>
    <junction id=":T0_1_21_0" type="internal" x="194.71" y="299.51" incLanes=":T0_1_13_0 T1_1_T0_1.L_1 T1_1_T0_1.L_2" intLanes=":T0_1_1_0 :T0_1_2_0 :T0_1_3_0 :T0_1_4_0 :T0_1_4_1 :T0_1_8_0 :T0_1_9_0 :T0_1_c0_0 :T0_1_c3_0"/>
    <junction id=":T1_0_6_0" type="internal" x="327.28" y="156.20" incLanes=":T1_0_2_0" intLanes=":T1_0_5_0 :T1_0_c0_0 :T1_0_c1_0"/>
    <junction id=":T1_0_7_0" type="internal" x="319.76" y="149.11" incLanes=":T1_0_5_0 T2_0_T1_0_1" intLanes=":T1_0_1_0 :T1_0_2_0 :T1_0_3_0 :T1_0_c0_0 :T1_0_c2_0"/>
    <junction id=":T1_1_14_0" type="internal" x="319.30" y="305.94" incLanes=":T1_1_0_0" intLanes=":T1_1_4_0 :T1_1_4_1 :T1_1_9_0 :T1_1_c0_0 :T1_1_c3_0"/>
    <junction id=":T1_1_15_0" type="internal" x="324.11" y="308.64" incLanes=":T1_1_2_0 T1_0_T1_1_1" intLanes=":T1_1_4_0 :T1_1_4_1 :T1_1_6_0 :T1_1_7_0 :T1_1_8_0 :T1_1_11_0 :T1_1_11_1 :T1_1_13_0 :T1_1_c0_0 :T1_1_c1_0"/>
    <junction id=":T1_1_16_0" type="internal" x="327.24" y="312.60" incLanes=":T1_1_3_0" intLanes=":T1_1_8_0 :T1_1_13_0 :T1_1_c0_0 :T1_1_c1_0"/>
    <junction id=":T1_1_17_0" type="internal" x="329.96" y="300.51" incLanes=":T1_1_6_0 T0_1_T1_1.L_1 T0_1_T1_1.L_2" intLanes=":T1_1_1_0 :T1_1_2_0 :T1_1_8_0 :T1_1_9_0 :T1_1_10_0 :T1_1_11_0 :T1_1_11_1 :T1_1_c1_0 :T1_1_c2_0"/>
    <junction id=":T1_1_18_0" type="internal" x="330.70" y="294.06" incLanes=":T1_1_7_0" intLanes=":T1_1_2_0 :T1_1_11_0 :T1_1_11_1 :T1_1_c1_0 :T1_1_c2_0"/>
    <junction id=":T1_1_19_0" type="internal" x="325.89" y="291.36" incLanes=":T1_1_9_0 T1_2_T1_1_1" intLanes=":T1_1_0_0 :T1_1_1_0 :T1_1_4_0 :T1_1_4_1 :T1_1_6_0 :T1_1_11_0 :T1_1_11_1 :T1_1_13_0 :T1_1_c2_0 :T1_1_c3_0"/>
    <junction id=":T1_1_20_0" type="internal" x="322.76" y="287.40" incLanes=":T1_1_10_0" intLanes=":T1_1_1_0 :T1_1_6_0 :T1_1_c2_0 :T1_1_c3_0"/>
    <junction id=":T1_1_21_0" type="internal" x="320.04" y="299.49" incLanes=":T1_1_13_0 T2_1_T1_1.L_1 T2_1_T1_1.L_2" intLanes=":T1_1_1_0 :T1_1_2_0 :T1_1_3_0 :T1_1_4_0 :T1_1_4_1 :T1_1_8_0 :T1_1_9_0 :T1_1_c0_0 :T1_1_c3_0"/>
    <junction id=":T1_2_6_0" type="internal" x="330.24" y="450.89" incLanes=":T1_2_1_0 T0_2_T1_2_1" intLanes=":T1_2_3_0 :T1_2_4_0 :T1_2_5_0 :T1_2_c0_0 :T1_2_c1_0"/>
    <junction id=":T1_2_7_0" type="internal" x="322.72" y="443.80" incLanes=":T1_2_4_0" intLanes=":T1_2_1_0 :T1_2_c1_0 :T1_2_c2_0"/>
    <junction id=":T2_0_6_0" type="internal" x="452.28" y="156.20" incLanes=":T2_0_2_0" intLanes=":T2_0_5_0 :T2_0_c0_0 :T2_0_c1_0"/>
    <junction id=":T2_0_7_0" type="internal" x="444.76" y="149.11" incLanes=":T2_0_5_0 T3_0_T2_0_1" intLanes=":T2_0_1_0 :T2_0_2_0 :T2_0_3_0 :T2_0_c0_0 :T2_0_c2_0"/>
    <junction id=":T2_1_14_0" type="internal" x="444.30" y="305.94" incLanes=":T2_1_0_0" intLanes=":T2_1_4_0 :T2_1_4_1 :T2_1_9_0 :T2_1_c0_0 :T2_1_c3_0"/>
    <junction id=":T2_1_15_0" type="internal" x="449.11" y="308.64" incLanes=":T2_1_2_0 T2_0_T2_1_1" intLanes=":T2_1_4_0 :T2_1_4_1 :T2_1_6_0 :T2_1_7_0 :T2_1_8_0 :T2_1_11_0 :T2_1_11_1 :T2_1_13_0 :T2_1_c0_0 :T2_1_c1_0"/>
    <junction id=":T2_1_16_0" type="internal" x="452.24" y="312.60" incLanes=":T2_1_3_0" intLanes=":T2_1_8_0 :T2_1_13_0 :T2_1_c0_0 :T2_1_c1_0"/>
    <junction id=":T2_1_17_0" type="internal" x="454.96" y="300.51" incLanes=":T2_1_6_0 T1_1_T2_1.L_1 T1_1_T2_1.L_2" intLanes=":T2_1_1_0 :T2_1_2_0 :T2_1_8_0 :T2_1_9_0 :T2_1_10_0 :T2_1_11_0 :T2_1_11_1 :T2_1_c1_0 :T2_1_c2_0"/>
    <junction id=":T2_1_18_0" type="internal" x="455.70" y="294.06" incLanes=":T2_1_7_0" intLanes=":T2_1_2_0 :T2_1_11_0 :T2_1_11_1 :T2_1_c1_0 :T2_1_c2_0"/>
    <junction id=":T2_1_19_0" type="internal" x="450.89" y="291.36" incLanes=":T2_1_9_0 T2_2_T2_1_1" intLanes=":T2_1_0_0 :T2_1_1_0 :T2_1_4_0 :T2_1_4_1 :T2_1_6_0 :T2_1_11_0 :T2_1_11_1 :T2_1_13_0 :T2_1_c2_0 :T2_1_c3_0"/>
    <junction id=":T2_1_20_0" type="internal" x="447.76" y="287.40" incLanes=":T2_1_10_0" intLanes=":T2_1_1_0 :T2_1_6_0 :T2_1_c2_0 :T2_1_c3_0"/>
    <junction id=":T2_1_21_0" type="internal" x="445.04" y="299.49" incLanes=":T2_1_13_0 T3_1_T2_1.L_1 T3_1_T2_1.L_2" intLanes=":T2_1_1_0 :T2_1_2_0 :T2_1_3_0 :T2_1_4_0 :T2_1_4_1 :T2_1_8_0 :T2_1_9_0 :T2_1_c0_0 :T2_1_c3_0"/>
    <junction id=":T2_2_6_0" type="internal" x="455.24" y="450.89" incLanes=":T2_2_1_0 T1_2_T2_2_1" intLanes=":T2_2_3_0 :T2_2_4_0 :T2_2_5_0 :T2_2_c0_0 :T2_2_c1_0"/>
    <junction id=":T2_2_7_0" type="internal" x="447.72" y="443.80" incLanes=":T2_2_4_0" intLanes=":T2_2_1_0 :T2_2_c1_0 :T2_2_c2_0"/>
    <junction id=":T3_0_6_0" type="internal" x="577.28" y="156.20" incLanes=":T3_0_2_0" intLanes=":T3_0_5_0 :T3_0_c0_0 :T3_0_c1_0"/>
    <junction id=":T3_0_7_0" type="internal" x="569.76" y="149.11" incLanes=":T3_0_5_0 T4_0_T3_0_1" intLanes=":T3_0_1_0 :T3_0_2_0 :T3_0_3_0 :T3_0_c0_0 :T3_0_c2_0"/>
    <junction id=":T3_1_14_0" type="internal" x="569.30" y="305.94" incLanes=":T3_1_0_0" intLanes=":T3_1_4_0 :T3_1_4_1 :T3_1_9_0 :T3_1_c0_0 :T3_1_c3_0"/>
    <junction id=":T3_1_15_0" type="internal" x="574.11" y="308.64" incLanes=":T3_1_2_0 T3_0_T3_1_1" intLanes=":T3_1_4_0 :T3_1_4_1 :T3_1_6_0 :T3_1_7_0 :T3_1_8_0 :T3_1_11_0 :T3_1_11_1 :T3_1_13_0 :T3_1_c0_0 :T3_1_c1_0"/>
    <junction id=":T3_1_16_0" type="internal" x="577.24" y="312.60" incLanes=":T3_1_3_0" intLanes=":T3_1_8_0 :T3_1_13_0 :T3_1_c0_0 :T3_1_c1_0"/>
    <junction id=":T3_1_17_0" type="internal" x="579.96" y="300.51" incLanes=":T3_1_6_0 T2_1_T3_1.L_1 T2_1_T3_1.L_2" intLanes=":T3_1_1_0 :T3_1_2_0 :T3_1_8_0 :T3_1_9_0 :T3_1_10_0 :T3_1_11_0 :T3_1_11_1 :T3_1_c1_0 :T3_1_c2_0"/>
    <junction id=":T3_1_18_0" type="internal" x="580.70" y="294.06" incLanes=":T3_1_7_0" intLanes=":T3_1_2_0 :T3_1_11_0 :T3_1_11_1 :T3_1_c1_0 :T3_1_c2_0"/>
    <junction id=":T3_1_19_0" type="internal" x="575.89" y="291.36" incLanes=":T3_1_9_0 T3_2_T3_1_1" intLanes=":T3_1_0_0 :T3_1_1_0 :T3_1_4_0 :T3_1_4_1 :T3_1_6_0 :T3_1_11_0 :T3_1_11_1 :T3_1_13_0 :T3_1_c2_0 :T3_1_c3_0"/>
    <junction id=":T3_1_20_0" type="internal" x="572.76" y="287.40" incLanes=":T3_1_10_0" intLanes=":T3_1_1_0 :T3_1_6_0 :T3_1_c2_0 :T3_1_c3_0"/>
    <junction id=":T3_1_21_0" type="internal" x="570.04" y="299.49" incLanes=":T3_1_13_0 T4_1_T3_1.L_1 T4_1_T3_1.L_2" intLanes=":T3_1_1_0 :T3_1_2_0 :T3_1_3_0 :T3_1_4_0 :T3_1_4_1 :T3_1_8_0 :T3_1_9_0 :T3_1_c0_0 :T3_1_c3_0"/>
    <junction id=":T3_2_6_0" type="internal" x="580.24" y="450.89" incLanes=":T3_2_1_0 T2_2_T3_2_1" intLanes=":T3_2_3_0 :T3_2_4_0 :T3_2_5_0 :T3_2_c0_0 :T3_2_c1_0"/>
    <junction id=":T3_2_7_0" type="internal" x="572.72" y="443.80" incLanes=":T3_2_4_0" intLanes=":T3_2_1_0 :T3_2_c1_0 :T3_2_c2_0"/>
    <junction id=":T4_1_14_0" type="internal" x="694.30" y="305.63" incLanes=":T4_1_0_0" intLanes=":T4_1_4_0 :T4_1_4_1 :T4_1_9_0 :T4_1_c0_0 :T4_1_c3_0"/>
    <junction id=":T4_1_15_0" type="internal" x="699.09" y="306.95" incLanes=":T4_1_2_0 T4_0_T4_1_1" intLanes=":T4_1_4_0 :T4_1_4_1 :T4_1_6_0 :T4_1_7_0 :T4_1_8_0 :T4_1_11_0 :T4_1_11_1 :T4_1_13_0 :T4_1_c0_0 :T4_1_c1_0"/>
    <junction id=":T4_1_16_0" type="internal" x="702.24" y="309.40" incLanes=":T4_1_3_0" intLanes=":T4_1_8_0 :T4_1_13_0 :T4_1_c0_0 :T4_1_c1_0"/>
    <junction id=":T4_1_17_0" type="internal" x="704.96" y="300.51" incLanes=":T4_1_6_0 T3_1_T4_1.L_1 T3_1_T4_1.L_2" intLanes=":T4_1_1_0 :T4_1_2_0 :T4_1_8_0 :T4_1_9_0 :T4_1_10_0 :T4_1_11_0 :T4_1_11_1 :T4_1_c1_0 :T4_1_c2_0"/>
    <junction id=":T4_1_18_0" type="internal" x="705.70" y="294.07" incLanes=":T4_1_7_0" intLanes=":T4_1_2_0 :T4_1_11_0 :T4_1_11_1 :T4_1_c1_0 :T4_1_c2_0"/>
    <junction id=":T4_1_19_0" type="internal" x="700.89" y="291.36" incLanes=":T4_1_9_0 T4_2_T4_1_1" intLanes=":T4_1_0_0 :T4_1_1_0 :T4_1_4_0 :T4_1_4_1 :T4_1_6_0 :T4_1_11_0 :T4_1_11_1 :T4_1_13_0 :T4_1_c2_0 :T4_1_c3_0"/>
    <junction id=":T4_1_20_0" type="internal" x="697.76" y="287.40" incLanes=":T4_1_10_0" intLanes=":T4_1_1_0 :T4_1_6_0 :T4_1_c2_0 :T4_1_c3_0"/>
    <junction id=":T4_1_21_0" type="internal" x="694.07" y="299.12" incLanes=":T4_1_13_0 XE_in_T4_1_0 XE_in_T4_1_1" intLanes=":T4_1_1_0 :T4_1_2_0 :T4_1_3_0 :T4_1_4_0 :T4_1_4_1 :T4_1_8_0 :T4_1_9_0 :T4_1_c0_0 :T4_1_c3_0"/>
    <junction id=":XE_in_9_0" type="internal" x="833.89" y="300.88" z="7.00" incLanes=":XE_in_5_0 T4_1_XE_in_0 T4_1_XE_in_1" intLanes=":XE_in_1_0 :XE_in_2_0 :XE_in_6_0 :XE_in_7_0 :XE_in_7_1"/>
    <junction id=":XW_in_9_0" type="internal" x="66.11" y="299.12" z="7.00" incLanes=":XW_in_8_0 T0_1_XW_in_0 T0_1_XW_in_1" intLanes=":XW_in_0_0 :XW_in_1_0 :XW_in_1_1 :XW_in_4_0 :XW_in_5_0"/>

    <connection from="I_E0_I_S1" to="I_S1_I_S0" fromLane="0" toLane="0" via=":I_S1_0_0" dir="s" state="M"/>
    <connection from="I_E0_I_S1" to="I_S1_I_S0" fromLane="1" toLane="1" via=":I_S1_0_1" dir="s" state="M"/>
    <connection from="I_E1_I_Eb" to="ramp_I_Eb_XE_in" fromLane="0" toLane="0" via=":I_Eb_0_0" dir="R" state="M"/>
    <connection from="I_E1_I_Eb" to="I_Eb_I_Ea" fromLane="0" toLane="0" via=":I_Eb_1_0" dir="s" state="M"/>
    <connection from="I_E1_I_Eb" to="I_Eb_I_Ea" fromLane="1" toLane="1" via=":I_Eb_1_1" dir="s" state="M"/>
    <connection from="I_Ea_I_E0" to="I_E0_I_S1" fromLane="0" toLane="0" via=":I_E0_0_0" dir="s" state="M"/>
    <connection from="I_Ea_I_E0" to="I_E0_I_S1" fromLane="1" toLane="1" via=":I_E0_0_1" dir="s" state="M"/>
    <connection from="I_Eb_I_Ea" to="I_Ea_I_E0" fromLane="0" toLane="0" via=":I_Ea_0_0" dir="s" state="M"/>
    <connection from="I_Eb_I_Ea" to="I_Ea_I_E0" fromLane="1" toLane="1" via=":I_Ea_0_1" dir="s" state="M"/>
    <connection from="I_N0_I_N1" to="I_N1_I_E1" fromLane="0" toLane="0" via=":I_N1_0_0" dir="s" state="M"/>
    <connection from="I_N0_I_N1" to="I_N1_I_E1" fromLane="1" toLane="1" via=":I_N1_0_1" dir="s" state="M"/>
    <connection from="I_N1_I_E1" to="I_E1_I_Eb" fromLane="0" toLane="0" via=":I_E1_0_0" dir="s" state="M"/>
    <connection from="I_N1_I_E1" to="I_E1_I_Eb" fromLane="1" toLane="1" via=":I_E1_0_1" dir="s" state="M"/>
    <connection from="I_S0_I_W0" to="I_W0_I_Wa" fromLane="0" toLane="0" via=":I_W0_0_0" dir="s" state="M"/>
    <connection from="I_S0_I_W0" to="I_W0_I_Wa" fromLane="1" toLane="1" via=":I_W0_0_1" dir="s" state="M"/>
    <connection from="I_S1_I_S0" to="I_S0_I_W0" fromLane="0" toLane="0" via=":I_S0_0_0" dir="s" state="M"/>
    <connection from="I_S1_I_S0" to="I_S0_I_W0" fromLane="1" toLane="1" via=":I_S0_0_1" dir="s" state="M"/>
    <connection from="I_W0_I_Wa" to="ramp_I_Wa_XW_in" fromLane="0" toLane="0" via=":I_Wa_0_0" dir="R" state="M"/>
    <connection from="I_W0_I_Wa" to="I_Wa_I_Wb" fromLane="0" toLane="0" via=":I_Wa_1_0" dir="s" state="M"/>
    <connection from="I_W0_I_Wa" to="I_Wa_I_Wb" fromLane="1" toLane="1" via=":I_Wa_1_1" dir="s" state="M"/>
    <connection from="I_W1_I_N0" to="I_N0_I_N1" fromLane="0" toLane="0" via=":I_N0_0_0" dir="s" state="M"/>
    <connection from="I_W1_I_N0" to="I_N0_I_N1" fromLane="1" toLane="1" via=":I_N0_0_1" dir="s" state="M"/>
    <connection from="I_Wa_I_Wb" to="I_Wb_I_W1" fromLane="0" toLane="0" via=":I_Wb_1_0" dir="s" state="M"/>
    <connection from="I_Wa_I_Wb" to="I_Wb_I_W1" fromLane="1" toLane="1" via=":I_Wb_1_1" dir="s" state="M"/>
    <connection from="I_Wb_I_W1" to="I_W1_I_N0" fromLane="0" toLane="0" via=":I_W1_0_0" dir="s" state="M"/>
    <connection from="I_Wb_I_W1" to="I_W1_I_N0" fromLane="1" toLane="1" via=":I_W1_0_1" dir="s" state="M"/>
    <connection from="O_E0_O_Ea" to="ramp_O_Ea_XE_out" fromLane="0" toLane="0" via=":O_Ea_0_0" dir="R" state="M"/>
    <connection from="O_E0_O_Ea" to="O_Ea_O_Eb" fromLane="0" toLane="0" via=":O_Ea_1_0" dir="s" state="M"/>
    <connection from="O_E0_O_Ea" to="O_Ea_O_Eb" fromLane="1" toLane="1" via=":O_Ea_1_1" dir="s" state="M"/>
    <connection from="O_E1_O_N1" to="O_N1_O_N0" fromLane="0" toLane="0" via=":O_N1_0_0" dir="s" state="M"/>
    <connection from="O_E1_O_N1" to="O_N1_O_N0" fromLane="1" toLane="1" via=":O_N1_0_1" dir="s" state="M"/>
    <connection from="O_Ea_O_Eb" to="O_Eb_O_E1" fromLane="0" toLane="0" via=":O_Eb_1_0" dir="s" state="M"/>
    <connection from="O_Ea_O_Eb" to="O_Eb_O_E1" fromLane="1" toLane="1" via=":O_Eb_1_1" dir="s" state="M"/>
    <connection from="O_Eb_O_E1" to="O_E1_O_N1" fromLane="0" toLane="0" via=":O_E1_0_0" dir="s" state="M"/>
    <connection from="O_Eb_O_E1" to="O_E1_O_N1" fromLane="1" toLane="1" via=":O_E1_0_1" dir="s" state="M"/>
    <connection from="O_N0_O_W1" to="O_W1_O_Wb" fromLane="0" toLane="0" via=":O_W1_0_0" dir="s" state="M"/>
    <connection from="O_N0_O_W1" to="O_W1_O_Wb" fromLane="1" toLane="1" via=":O_W1_0_1" dir="s" state="M"/>
    <connection from="O_N1_O_N0" to="O_N0_O_W1" fromLane="0" toLane="0" via=":O_N0_0_0" dir="s" state="M"/>
    <connection from="O_N1_O_N0" to="O_N0_O_W1" fromLane="1" toLane="1" via=":O_N0_0_1" dir="s" state="M"/>
    <connection from="O_S0_O_S1" to="O_S1_O_E0" fromLane="0" toLane="0" via=":O_S1_0_0" dir="s" state="M"/>
    <connection from="O_S0_O_S1" to="O_S1_O_E0" fromLane="1" toLane="1" via=":O_S1_0_1" dir="s" state="M"/>
    <connection from="O_S1_O_E0" to="O_E0_O_Ea" fromLane="0" toLane="0" via=":O_E0_0_0" dir="s" state="M"/>
    <connection from="O_S1_O_E0" to="O_E0_O_Ea" fromLane="1" toLane="1" via=":O_E0_0_1" dir="s" state="M"/>
    <connection from="O_W0_O_S0" to="O_S0_O_S1" fromLane="0" toLane="0" via=":O_S0_0_0" dir="s" state="M"/>
    <connection from="O_W0_O_S0" to="O_S0_O_S1" fromLane="1" toLane="1" via=":O_S0_0_1" dir="s" state="M"/>
    <connection from="O_W1_O_Wb" to="ramp_O_Wb_XW_out" fromLane="0" toLane="0" via=":O_Wb_0_0" dir="R" state="M"/>
    <connection from="O_W1_O_Wb" to="O_Wb_O_Wa" fromLane="0" toLane="0" via=":O_Wb_1_0" dir="s" state="M"/>
    <connection from="O_W1_O_Wb" to="O_Wb_O_Wa" fromLane="1" toLane="1" via=":O_Wb_1_1" dir="s" state="M"/>
    <connection from="O_Wa_O_W0" to="O_W0_O_S0" fromLane="0" toLane="0" via=":O_W0_0_0" dir="s" state="M"/>
    <connection from="O_Wa_O_W0" to="O_W0_O_S0" fromLane="1" toLane="1" via=":O_W0_0_1" dir="s" state="M"/>
    <connection from="O_Wb_O_Wa" to="O_Wa_O_W0" fromLane="0" toLane="0" via=":O_Wa_0_0" dir="s" state="M"/>
    <connection from="O_Wb_O_Wa" to="O_Wa_O_W0" fromLane="1" toLane="1" via=":O_Wa_0_1" dir="s" state="M"/>
    <connection from="T0_0_T0_1" to="T0_1_T1_1" fromLane="1" toLane="1" via=":T0_1_7_0" tl="T0_1" linkIndex="7" dir="r" state="o"/>
    <connection from="T0_0_T0_1" to="T0_1_T0_2" fromLane="1" toLane="1" via=":T0_1_8_0" tl="T0_1" linkIndex="8" dir="s" state="o"/>
    <connection from="T0_0_T0_1" to="T0_1_XW_in" fromLane="1" toLane="1" via=":T0_1_9_0" tl="T0_1" linkIndex="9" dir="l" state="o"/>
    <connection from="T0_0_T1_0" to="T1_0_T2_0" fromLane="1" toLane="1" via=":T1_0_4_0" dir="s" state="M"/>
    <connection from="T0_0_T1_0" to="T1_0_T1_1" fromLane="1" toLane="1" via=":T1_0_5_0" dir="l" state="m"/>
    <connection from="T0_1_T0_0" to="T0_0_T1_0" fromLane="1" toLane="1" via=":T0_0_0_0" dir="l" state="M"/>
    <connection from="T0_1_T0_2" to="T0_2_T1_2" fromLane="1" toLane="1" via=":T0_2_1_0" dir="r" state="m"/>
    <connection from="T0_1_T1_1" to="T0_1_T1_1.L" fromLane="1" toLane="1" via=":T0_1_T1_1_bay_0_0" dir="s" state="M"/>
    <connection from="T0_1_T1_1" to="T0_1_T1_1.L" fromLane="2" toLane="2" via=":T0_1_T1_1_bay_0_1" dir="s" state="M"/>
    <connection from="T0_1_T1_1" to="T0_1_T1_1.L" fromLane="2" toLane="3" via=":T0_1_T1_1_bay_0_2" dir="s" state="M"/>
    <connection from="T0_1_T1_1.L" to="T1_1_T1_0" fromLane="1" toLane="1" via=":T1_1_10_0" tl="T1_1" linkIndex="10" dir="r" state="o"/>
    <connection from="T0_1_T1_1.L" to="T1_1_T2_1" fromLane="1" toLane="1" via=":T1_1_11_0" tl="T1_1" linkIndex="11" dir="s" state="o"/>
    <connection from="T0_1_T1_1.L" to="T1_1_T2_1" fromLane="2" toLane="2" via=":T1_1_11_1" tl="T1_1" linkIndex="12" dir="s" state="o"/>
    <connection from="T0_1_T1_1.L" to="T1_1_T1_2" fromLane="3" toLane="1" via=":T1_1_13_0" tl="T1_1" linkIndex="13" dir="l" state="o"/>
    <connection from="T0_1_XW_in" to="ramp_XW_in_I_Wb" fromLane="0" toLane="0" via=":XW_in_0_0" tl="XW_in" linkIndex="0" dir="r" state="O"/>
    <connection from="T0_1_XW_in" to="XW_in_XW_out" fromLane="0" toLane="0" via=":XW_in_1_0" tl="XW_in" linkIndex="1" dir="s" state="O"/>
    <connection from="T0_1_XW_in" to="XW_in_XW_out" fromLane="1" toLane="1" via=":XW_in_1_1" tl="XW_in" linkIndex="2" dir="s" state="O"/>
    <connection from="T0_2_T0_1" to="T0_1_XW_in" fromLane="1" toLane="0" via=":T0_1_0_0" tl="T0_1" linkIndex="0" dir="r" state="o"/>
    <connection from="T0_2_T0_1" to="T0_1_T0_0" fromLane="1" toLane="1" via=":T0_1_1_0" tl="T0_1" linkIndex="1" dir="s" state="o"/>
    <connection from="T0_2_T0_1" to="T0_1_T1_1" fromLane="1" toLane="2" via=":T0_1_2_0" tl="T0_1" linkIndex="2" dir="l" state="o"/>
    <connection from="T0_2_T1_2" to="T1_2_T1_1" fromLane="1" toLane="1" via=":T1_2_4_0" dir="r" state="m"/>
    <connection from="T0_2_T1_2" to="T1_2_T2_2" fromLane="1" toLane="1" via=":T1_2_5_0" dir="s" state="M"/>
    <connection from="T1_0_T0_0" to="T0_0_T0_1" fromLane="1" toLane="1" via=":T0_0_1_0" dir="r" state="m"/>
    <connection from="T1_0_T1_1" to="T1_1_T2_1" fromLane="1" toLane="1" via=":T1_1_7_0" tl="T1_1" linkIndex="7" dir="r" state="o"/>
    <connection from="T1_0_T1_1" to="T1_1_T1_2" fromLane="1" toLane="1" via=":T1_1_8_0" tl="T1_1" linkIndex="8" dir="s" state="o"/>
    <connection from="T1_0_T1_1" to="T1_1_T0_1" fromLane="1" toLane="2" via=":T1_1_9_0" tl="T1_1" linkIndex="9" dir="l" state="o"/>
    <connection from="T1_0_T2_0" to="T2_0_T3_0" fromLane="1" toLane="1" via=":T2_0_4_0" dir="s" state="M"/>
    <connection from="T1_0_T2_0" to="T2_0_T2_1" fromLane="1" toLane="1" via=":T2_0_5_0" dir="l" state="m"/>
    <connection from="T1_1_T0_1" to="T1_1_T0_1.L" fromLane="1" toLane="1" via=":T1_1_T0_1_bay_0_0" dir="s" state="M"/>
    <connection from="T1_1_T0_1" to="T1_1_T0_1.L" fromLane="2" toLane="2" via=":T1_1_T0_1_bay_0_1" dir="s" state="M"/>
    <connection from="T1_1_T0_1" to="T1_1_T0_1.L" fromLane="2" toLane="3" via=":T1_1_T0_1_bay_0_2" dir="s" state="M"/>
    <connection from="T1_1_T0_1.L" to="T0_1_T0_2" fromLane="1" toLane="1" via=":T0_1_3_0" tl="T0_1" linkIndex="3" dir="r" state="o"/>
    <connection from="T1_1_T0_1.L" to="T0_1_XW_in" fromLane="1" toLane="0" via=":T0_1_4_0" tl="T0_1" linkIndex="4" dir="s" state="o"/>
    <connection from="T1_1_T0_1.L" to="T0_1_XW_in" fromLane="2" toLane="1" via=":T0_1_4_1" tl="T0_1" linkIndex="5" dir="s" state="o"/>
    <connection from="T1_1_T0_1.L" to="T0_1_T0_0" fromLane="3" toLane="1" via=":T0_1_6_0" tl="T0_1" linkIndex="6" dir="l" state="o"/>
    <connection from="T1_1_T1_0" to="T1_0_T0_0" fromLane="1" toLane="1" via=":T1_0_0_0" dir="r" state="s"/>
    <connection from="T1_1_T1_0" to="T1_0_T2_0" fromLane="1" toLane="1" via=":T1_0_1_0" dir="l" state="s"/>
    <connection from="T1_1_T1_2" to="T1_2_T2_2" fromLane="1" toLane="1" via=":T1_2_2_0" dir="r" state="s"/>
    <connection from="T1_1_T1_2" to="T1_2_T0_2" fromLane="1" toLane="1" via=":T1_2_3_0" dir="l" state="s"/>
    <connection from="T1_1_T2_1" to="T1_1_T2_1.L" fromLane="1" toLane="1" via=":T1_1_T2_1_bay_0_0" dir="s" state="M"/>
    <connection from="T1_1_T2_1" to="T1_1_T2_1.L" fromLane="2" toLane="2" via=":T1_1_T2_1_bay_0_1" dir="s" state="M"/>
    <connection from="T1_1_T2_1" to="T1_1_T2_1.L" fromLane="2" toLane="3" via=":T1_1_T2_1_bay_0_2" dir="s" state="M"/>
    <connection from="T1_1_T2_1.L" to="T2_1_T2_0" fromLane="1" toLane="1" via=":T2_1_10_0" tl="T2_1" linkIndex="10" dir="r" state="o"/>
    <connection from="T1_1_T2_1.L" to="T2_1_T3_1" fromLane="1" toLane="1" via=":T2_1_11_0" tl="T2_1" linkIndex="11" dir="s" state="o"/>
    <connection from="T1_1_T2_1.L" to="T2_1_T3_1" fromLane="2" toLane="2" via=":T2_1_11_1" tl="T2_1" linkIndex="12" dir="s" state="o"/>
    <connection from="T1_1_T2_1.L" to="T2_1_T2_2" fromLane="3" toLane="1" via=":T2_1_13_0" tl="T2_1" linkIndex="13" dir="l" state="o"/>
    <connection from="T1_2_T0_2" to="T0_2_T0_1" fromLane="1" toLane="1" via=":T0_2_0_0" dir="l" state="M"/>
    <connection from="T1_2_T1_1" to="T1_1_T0_1" fromLane="1" toLane="1" via=":T1_1_0_0" tl="T1_1" linkIndex="0" dir="r" state="o"/>
    <connection from="T1_2_T1_1" to="T1_1_T1_0" fromLane="1" toLane="1" via=":T1_1_1_0" tl="T1_1" linkIndex="1" dir="s" state="o"/>
    <connection from="T1_2_T1_1" to="T1_1_T2_1" fromLane="1" toLane="2" via=":T1_1_2_0" tl="T1_1" linkIndex="2" dir="l" state="o"/>
    <connection from="T1_2_T2_2" to="T2_2_T2_1" fromLane="1" toLane="1" via=":T2_2_4_0" dir="r" state="m"/>
    <connection from="T1_2_T2_2" to="T2_2_T3_2" fromLane="1" toLane="1" via=":T2_2_5_0" dir="s" state="M"/>
    <connection from="T2_0_T1_0" to="T1_0_T1_1" fromLane="1" toLane="1" via=":T1_0_2_0" dir="r" state="m"/>
    <connection from="T2_0_T1_0" to="T1_0_T0_0" fromLane="1" toLane="1" via=":T1_0_3_0" dir="s" state="M"/>
    <connection from="T2_0_T2_1" to="T2_1_T3_1" fromLane="1" toLane="1" via=":T2_1_7_0" tl="T2_1" linkIndex="7" dir="r" state="o"/>
    <connection from="T2_0_T2_1" to="T2_1_T2_2" fromLane="1" toLane="1" via=":T2_1_8_0" tl="T2_1" linkIndex="8" dir="s" state="o"/>
    <connection from="T2_0_T2_1" to="T2_1_T1_1" fromLane="1" toLane="2" via=":T2_1_9_0" tl="T2_1" linkIndex="9" dir="l" state="o"/>
    <connection from="T2_0_T3_0" to="T3_0_T4_0" fromLane="1" toLane="1" via=":T3_0_4_0" dir="s" state="M"/>
    <connection from="T2_0_T3_0" to="T3_0_T3_1" fromLane="1" toLane="1" via=":T3_0_5_0" dir="l" state="m"/>
    <connection from="T2_1_T1_1" to="T2_1_T1_1.L" fromLane="1" toLane="1" via=":T2_1_T1_1_bay_0_0" dir="s" state="M"/>
    <connection from="T2_1_T1_1" to="T2_1_T1_1.L" fromLane="2" toLane="2" via=":T2_1_T1_1_bay_0_1" dir="s" state="M"/>
    <connection from="T2_1_T1_1" to="T2_1_T1_1.L" fromLane="2" toLane="3" via=":T2_1_T1_1_bay_0_2" dir="s" state="M"/>
    <connection from="T2_1_T1_1.L" to="T1_1_T1_2" fromLane="1" toLane="1" via=":T1_1_3_0" tl="T1_1" linkIndex="3" dir="r" state="o"/>
    <connection from="T2_1_T1_1.L" to="T1_1_T0_1" fromLane="1" toLane="1" via=":T1_1_4_0" tl="T1_1" linkIndex="4" dir="s" state="o"/>
    <connection from="T2_1_T1_1.L" to="T1_1_T0_1" fromLane="2" toLane="2" via=":T1_1_4_1" tl="T1_1" linkIndex="5" dir="s" state="o"/>
    <connection from="T2_1_T1_1.L" to="T1_1_T1_0" fromLane="3" toLane="1" via=":T1_1_6_0" tl="T1_1" linkIndex="6" dir="l" state="o"/>
    <connection from="T2_1_T2_0" to="T2_0_T1_0" fromLane="1" toLane="1" via=":T2_0_0_0" dir="r" state="s"/>
    <connection from="T2_1_T2_0" to="T2_0_T3_0" fromLane="1" toLane="1" via=":T2_0_1_0" dir="l" state="s"/>
    <connection from="T2_1_T2_2" to="T2_2_T3_2" fromLane="1" toLane="1" via=":T2_2_2_0" dir="r" state="s"/>
    <connection from="T2_1_T2_2" to="T2_2_T1_2" fromLane="1" toLane="1" via=":T2_2_3_0" dir="l" state="s"/>
    <connection from="T2_1_T3_1" to="T2_1_T3_1.L" fromLane="1" toLane="1" via=":T2_1_T3_1_bay_0_0" dir="s" state="M"/>
    <connection from="T2_1_T3_1" to="T2_1_T3_1.L" fromLane="2" toLane="2" via=":T2_1_T3_1_bay_0_1" dir="s" state="M"/>
    <connection from="T2_1_T3_1" to="T2_1_T3_1.L" fromLane="2" toLane="3" via=":T2_1_T3_1_bay_0_2" dir="s" state="M"/>
    <connection from="T2_1_T3_1.L" to="T3_1_T3_0" fromLane="1" toLane="1" via=":T3_1_10_0" tl="T3_1" linkIndex="10" dir="r" state="o"/>
    <connection from="T2_1_T3_1.L" to="T3_1_T4_1" fromLane="1" toLane="1" via=":T3_1_11_0" tl="T3_1" linkIndex="11" dir="s" state="o"/>
    <connection from="T2_1_T3_1.L" to="T3_1_T4_1" fromLane="2" toLane="2" via=":T3_1_11_1" tl="T3_1" linkIndex="12" dir="s" state="o"/>
    <connection from="T2_1_T3_1.L" to="T3_1_T3_2" fromLane="3" toLane="1" via=":T3_1_13_0" tl="T3_1" linkIndex="13" dir="l" state="o"/>
    <connection from="T2_2_T1_2" to="T1_2_T0_2" fromLane="1" toLane="1" via=":T1_2_0_0" dir="s" state="M"/>
    <connection from="T2_2_T1_2" to="T1_2_T1_1" fromLane="1" toLane="1" via=":T1_2_1_0" dir="l" state="m"/>
    <connection from="T2_2_T2_1" to="T2_1_T1_1" fromLane="1" toLane="1" via=":T2_1_0_0" tl="T2_1" linkIndex="0" dir="r" state="o"/>
    <connection from="T2_2_T2_1" to="T2_1_T2_0" fromLane="1" toLane="1" via=":T2_1_1_0" tl="T2_1" linkIndex="1" dir="s" state="o"/>
    <connection from="T2_2_T2_1" to="T2_1_T3_1" fromLane="1" toLane="2" via=":T2_1_2_0" tl="T2_1" linkIndex="2" dir="l" state="o"/>
    <connection from="T2_2_T3_2" to="T3_2_T3_1" fromLane="1" toLane="1" via=":T3_2_4_0" dir="r" state="m"/>
    <connection from="T2_2_T3_2" to="T3_2_T4_2" fromLane="1" toLane="1" via=":T3_2_5_0" dir="s" state="M"/>
    <connection from="T3_0_T2_0" to="T2_0_T2_1" fromLane="1" toLane="1" via=":T2_0_2_0" dir="r" state="m"/>
    <connection from="T3_0_T2_0" to="T2_0_T1_0" fromLane="1" toLane="1" via=":T2_0_3_0" dir="s" state="M"/>
    <connection from="T3_0_T3_1" to="T3_1_T4_1" fromLane="1" toLane="1" via=":T3_1_7_0" tl="T3_1" linkIndex="7" dir="r" state="o"/>
    <connection from="T3_0_T3_1" to="T3_1_T3_2" fromLane="1" toLane="1" via=":T3_1_8_0" tl="T3_1" linkIndex="8" dir="s" state="o"/>
    <connection from="T3_0_T3_1" to="T3_1_T2_1" fromLane="1" toLane="2" via=":T3_1_9_0" tl="T3_1" linkIndex="9" dir="l" state="o"/>
    <connection from="T3_0_T4_0" to="T4_0_T4_1" fromLane="1" toLane="1" via=":T4_0_1_0" dir="l" state="m"/>
    <connection from="T3_1_T2_1" to="T3_1_T2_1.L" fromLane="1" toLane="1" via=":T3_1_T2_1_bay_0_0" dir="s" state="M"/>
    <connection from="T3_1_T2_1" to="T3_1_T2_1.L" fromLane="2" toLane="2" via=":T3_1_T2_1_bay_0_1" dir="s" state="M"/>
    <connection from="T3_1_T2_1" to="T3_1_T2_1.L" fromLane="2" toLane="3" via=":T3_1_T2_1_bay_0_2" dir="s" state="M"/>
    <connection from="T3_1_T2_1.L" to="T2_1_T2_2" fromLane="1" toLane="1" via=":T2_1_3_0" tl="T2_1" linkIndex="3" dir="r" state="o"/>
    <connection from="T3_1_T2_1.L" to="T2_1_T1_1" fromLane="1" toLane="1" via=":T2_1_4_0" tl="T2_1" linkIndex="4" dir="s" state="o"/>
    <connection from="T3_1_T2_1.L" to="T2_1_T1_1" fromLane="2" toLane="2" via=":T2_1_4_1" tl="T2_1" linkIndex="5" dir="s" state="o"/>
    <connection from="T3_1_T2_1.L" to="T2_1_T2_0" fromLane="3" toLane="1" via=":T2_1_6_0" tl="T2_1" linkIndex="6" dir="l" state="o"/>
    <connection from="T3_1_T3_0" to="T3_0_T2_0" fromLane="1" toLane="1" via=":T3_0_0_0" dir="r" state="s"/>
    <connection from="T3_1_T3_0" to="T3_0_T4_0" fromLane="1" toLane="1" via=":T3_0_1_0" dir="l" state="s"/>
    <connection from="T3_1_T3_2" to="T3_2_T4_2" fromLane="1" toLane="1" via=":T3_2_2_0" dir="r" state="s"/>
    <connection from="T3_1_T3_2" to="T3_2_T2_2" fromLane="1" toLane="1" via=":T3_2_3_0" dir="l" state="s"/>
    <connection from="T3_1_T4_1" to="T3_1_T4_1.L" fromLane="1" toLane="1" via=":T3_1_T4_1_bay_0_0" dir="s" state="M"/>
    <connection from="T3_1_T4_1" to="T3_1_T4_1.L" fromLane="2" toLane="2" via=":T3_1_T4_1_bay_0_1" dir="s" state="M"/>
    <connection from="T3_1_T4_1" to="T3_1_T4_1.L" fromLane="2" toLane="3" via=":T3_1_T4_1_bay_0_2" dir="s" state="M"/>
    <connection from="T3_1_T4_1.L" to="T4_1_T4_0" fromLane="1" toLane="1" via=":T4_1_10_0" tl="T4_1" linkIndex="10" dir="r" state="o"/>
    <connection from="T3_1_T4_1.L" to="T4_1_XE_in" fromLane="1" toLane="0" via=":T4_1_11_0" tl="T4_1" linkIndex="11" dir="s" state="o"/>
    <connection from="T3_1_T4_1.L" to="T4_1_XE_in" fromLane="2" toLane="1" via=":T4_1_11_1" tl="T4_1" linkIndex="12" dir="s" state="o"/>
    <connection from="T3_1_T4_1.L" to="T4_1_T4_2" fromLane="3" toLane="1" via=":T4_1_13_0" tl="T4_1" linkIndex="13" dir="l" state="o"/>
    <connection from="T3_2_T2_2" to="T2_2_T1_2" fromLane="1" toLane="1" via=":T2_2_0_0" dir="s" state="M"/>
    <connection from="T3_2_T2_2" to="T2_2_T2_1" fromLane="1" toLane="1" via=":T2_2_1_0" dir="l" state="m"/>
    <connection from="T3_2_T3_1" to="T3_1_T2_1" fromLane="1" toLane="1" via=":T3_1_0_0" tl="T3_1" linkIndex="0" dir="r" state="o"/>
    <connection from="T3_2_T3_1" to="T3_1_T3_0" fromLane="1" toLane="1" via=":T3_1_1_0" tl="T3_1" linkIndex="1" dir="s" state="o"/>
    <connection from="T3_2_T3_1" to="T3_1_T4_1" fromLane="1" toLane="2" via=":T3_1_2_0" tl="T3_1" linkIndex="2" dir="l" state="o"/>
    <connection from="T3_2_T4_2" to="T4_2_T4_1" fromLane="1" toLane="1" via=":T4_2_1_0" dir="r" state="m"/>
    <connection from="T4_0_T3_0" to="T3_0_T3_1" fromLane="1" toLane="1" via=":T3_0_2_0" dir="r" state="m"/>
    <connection from="T4_0_T3_0" to="T3_0_T2_0" fromLane="1" toLane="1" via=":T3_0_3_0" dir="s" state="M"/>
    <connection from="T4_0_T4_1" to="T4_1_XE_in" fromLane="1" toLane="0" via=":T4_1_7_0" tl="T4_1" linkIndex="7" dir="r" state="o"/>
    <connection from="T4_0_T4_1" to="T4_1_T4_2" fromLane="1" toLane="1" via=":T4_1_8_0" tl="T4_1" linkIndex="8" dir="s" state="o"/>
    <connection from="T4_0_T4_1" to="T4_1_T3_1" fromLane="1" toLane="2" via=":T4_1_9_0" tl="T4_1" linkIndex="9" dir="l" state="o"/>
    <connection from="T4_1_T3_1" to="T4_1_T3_1.L" fromLane="1" toLane="1" via=":T4_1_T3_1_bay_0_0" dir="s" state="M"/>
    <connection from="T4_1_T3_1" to="T4_1_T3_1.L" fromLane="2" toLane="2" via=":T4_1_T3_1_bay_0_1" dir="s" state="M"/>
    <connection from="T4_1_T3_1" to="T4_1_T3_1.L" fromLane="2" toLane="3" via=":T4_1_T3_1_bay_0_2" dir="s" state="M"/>
    <connection from="T4_1_T3_1.L" to="T3_1_T3_2" fromLane="1" toLane="1" via=":T3_1_3_0" tl="T3_1" linkIndex="3" dir="r" state="o"/>
    <connection from="T4_1_T3_1.L" to="T3_1_T2_1" fromLane="1" toLane="1" via=":T3_1_4_0" tl="T3_1" linkIndex="4" dir="s" state="o"/>
    <connection from="T4_1_T3_1.L" to="T3_1_T2_1" fromLane="2" toLane="2" via=":T3_1_4_1" tl="T3_1" linkIndex="5" dir="s" state="o"/>
    <connection from="T4_1_T3_1.L" to="T3_1_T3_0" fromLane="3" toLane="1" via=":T3_1_6_0" tl="T3_1" linkIndex="6" dir="l" state="o"/>
    <connection from="T4_1_T4_0" to="T4_0_T3_0" fromLane="1" toLane="1" via=":T4_0_0_0" dir="r" state="M"/>
    <connection from="T4_1_T4_2" to="T4_2_T3_2" fromLane="1" toLane="1" via=":T4_2_0_0" dir="l" state="M"/>
    <connection from="T4_1_XE_in" to="ramp_XE_in_I_Ea" fromLane="0" toLane="0" via=":XE_in_6_0" tl="XE_in" linkIndex="6" dir="r" state="O"/>
    <connection from="T4_1_XE_in" to="XE_in_XE_out" fromLane="0" toLane="0" via=":XE_in_7_0" tl="XE_in" linkIndex="7" dir="s" state="O"/>
    <connection from="T4_1_XE_in" to="XE_in_XE_out" fromLane="1" toLane="1" via=":XE_in_7_1" tl="XE_in" linkIndex="8" dir="s" state="O"/>
    <connection from="T4_2_T3_2" to="T3_2_T2_2" fromLane="1" toLane="1" via=":T3_2_0_0" dir="s" state="M"/>
    <connection from="T4_2_T3_2" to="T3_2_T3_1" fromLane="1" toLane="1" via=":T3_2_1_0" dir="l" state="m"/>
    <connection from="T4_2_T4_1" to="T4_1_T3_1" fromLane="1" toLane="1" via=":T4_1_0_0" tl="T4_1" linkIndex="0" dir="r" state="o"/>
    <connection from="T4_2_T4_1" to="T4_1_T4_0" fromLane="1" toLane="1" via=":T4_1_1_0" tl="T4_1" linkIndex="1" dir="s" state="o"/>
    <connection from="T4_2_T4_1" to="T4_1_XE_in" fromLane="1" toLane="1" via=":T4_1_2_0" tl="T4_1" linkIndex="2" dir="l" state="o"/>
    <connection from="XE_in_T4_1" to="T4_1_T4_2" fromLane="0" toLane="1" via=":T4_1_3_0" tl="T4_1" linkIndex="3" dir="r" state="o"/>
    <connection from="XE_in_T4_1" to="T4_1_T3_1" fromLane="0" toLane="1" via=":T4_1_4_0" tl="T4_1" linkIndex="4" dir="s" state="o"/>
    <connection from="XE_in_T4_1" to="T4_1_T3_1" fromLane="1" toLane="2" via=":T4_1_4_1" tl="T4_1" linkIndex="5" dir="s" state="o"/>
    <connection from="XE_in_T4_1" to="T4_1_T4_0" fromLane="1" toLane="1" via=":T4_1_6_0" tl="T4_1" linkIndex="6" dir="l" state="o"/>
    <connection from="XE_in_XE_out" to="ramp_XE_out_O_Eb" fromLane="0" toLane="0" via=":XE_out_3_0" dir="l" state="M"/>
    <connection from="XE_out_XE_in" to="XE_in_T4_1" fromLane="0" toLane="0" via=":XE_in_3_0" tl="XE_in" linkIndex="3" dir="s" state="O"/>
    <connection from="XE_out_XE_in" to="XE_in_T4_1" fromLane="1" toLane="1" via=":XE_in_3_1" tl="XE_in" linkIndex="4" dir="s" state="O"/>
    <connection from="XE_out_XE_in" to="ramp_XE_in_I_Ea" fromLane="1" toLane="0" via=":XE_in_5_0" tl="XE_in" linkIndex="5" dir="l" state="o"/>
    <connection from="XW_in_T0_1" to="T0_1_T0_0" fromLane="0" toLane="1" via=":T0_1_10_0" tl="T0_1" linkIndex="10" dir="r" state="o"/>
    <connection from="XW_in_T0_1" to="T0_1_T1_1" fromLane="0" toLane="1" via=":T0_1_11_0" tl="T0_1" linkIndex="11" dir="s" state="o"/>
    <connection from="XW_in_T0_1" to="T0_1_T1_1" fromLane="1" toLane="2" via=":T0_1_11_1" tl="T0_1" linkIndex="12" dir="s" state="o"/>
    <connection from="XW_in_T0_1" to="T0_1_T0_2" fromLane="1" toLane="1" via=":T0_1_13_0" tl="T0_1" linkIndex="13" dir="l" state="o"/>
    <connection from="XW_in_XW_out" to="ramp_XW_out_O_Wa" fromLane="0" toLane="0" via=":XW_out_3_0" dir="l" state="M"/>
    <connection from="XW_out_XW_in" to="XW_in_T0_1" fromLane="0" toLane="0" via=":XW_in_6_0" tl="XW_in" linkIndex="6" dir="s" state="O"/>
    <connection from="XW_out_XW_in" to="XW_in_T0_1" fromLane="1" toLane="1" via=":XW_in_6_1" tl="XW_in" linkIndex="7" dir="s" state="O"/>
    <connection from="XW_out_XW_in" to="ramp_XW_in_I_Wb" fromLane="1" toLane="0" via=":XW_in_8_0" tl="XW_in" linkIndex="8" dir="l" state="o"/>
    <connection from="ramp_I_Eb_XE_in" to="XE_in_T4_1" fromLane="0" toLane="0" via=":XE_in_0_0" tl="XE_in" linkIndex="0" dir="r" state="o"/>
    <connection from="ramp_I_Eb_XE_in" to="ramp_XE_in_I_Ea" fromLane="0" toLane="0" via=":XE_in_1_0" tl="XE_in" linkIndex="1" dir="s" state="o"/>
    <connection from="ramp_I_Eb_XE_in" to="XE_in_XE_out" fromLane="0" toLane="1" via=":XE_in_2_0" tl="XE_in" linkIndex="2" dir="l" state="o"/>
    <connection from="ramp_I_Wa_XW_in" to="XW_in_T0_1" fromLane="0" toLane="0" via=":XW_in_3_0" tl="XW_in" linkIndex="3" dir="r" state="o"/>
    <connection from="ramp_I_Wa_XW_in" to="ramp_XW_in_I_Wb" fromLane="0" toLane="0" via=":XW_in_4_0" tl="XW_in" linkIndex="4" dir="s" state="o"/>
    <connection from="ramp_I_Wa_XW_in" to="XW_in_XW_out" fromLane="0" toLane="1" via=":XW_in_5_0" tl="XW_in" linkIndex="5" dir="l" state="o"/>
    <connection from="ramp_O_Ea_XE_out" to="ramp_XE_out_O_Eb" fromLane="0" toLane="0" via=":XE_out_0_0" dir="s" state="m"/>
    <connection from="ramp_O_Ea_XE_out" to="XE_out_XE_in" fromLane="0" toLane="0" via=":XE_out_1_0" dir="l" state="m"/>
    <connection from="ramp_O_Ea_XE_out" to="XE_out_XE_in" fromLane="0" toLane="1" via=":XE_out_1_1" dir="l" state="m"/>
    <connection from="ramp_O_Wb_XW_out" to="ramp_XW_out_O_Wa" fromLane="0" toLane="0" via=":XW_out_0_0" dir="s" state="m"/>
    <connection from="ramp_O_Wb_XW_out" to="XW_out_XW_in" fromLane="0" toLane="0" via=":XW_out_1_0" dir="l" state="m"/>
    <connection from="ramp_O_Wb_XW_out" to="XW_out_XW_in" fromLane="0" toLane="1" via=":XW_out_1_1" dir="l" state="m"/>
    <connection from="ramp_XE_in_I_Ea" to="I_Ea_I_E0" fromLane="0" toLane="0" via=":I_Ea_2_0" dir="s" state="m" visibility="9.00"/>
    <connection from="ramp_XE_out_O_Eb" to="O_Eb_O_E1" fromLane="0" toLane="0" via=":O_Eb_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="ramp_XW_in_I_Wb" to="I_Wb_I_W1" fromLane="0" toLane="0" via=":I_Wb_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="ramp_XW_out_O_Wa" to="O_Wa_O_W0" fromLane="0" toLane="0" via=":O_Wa_2_0" dir="s" state="m" visibility="9.00"/>

    <connection from=":I_E0_0" to="I_E0_I_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_E0_0" to="I_E0_I_S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_E1_0" to="I_E1_I_Eb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_E1_0" to="I_E1_I_Eb" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_Ea_0" to="I_Ea_I_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_Ea_0" to="I_Ea_I_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_Ea_2" to="I_Ea_I_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_Eb_0" to="ramp_I_Eb_XE_in" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":I_Eb_1" to="I_Eb_I_Ea" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_Eb_1" to="I_Eb_I_Ea" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_N0_0" to="I_N0_I_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_N0_0" to="I_N0_I_N1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_N1_0" to="I_N1_I_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_N1_0" to="I_N1_I_E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_S0_0" to="I_S0_I_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_S0_0" to="I_S0_I_W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_S1_0" to="I_S1_I_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_S1_0" to="I_S1_I_S0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_W0_0" to="I_W0_I_Wa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_W0_0" to="I_W0_I_Wa" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_W1_0" to="I_W1_I_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_W1_0" to="I_W1_I_N0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_Wa_0" to="ramp_I_Wa_XW_in" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":I_Wa_1" to="I_Wa_I_Wb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_Wa_1" to="I_Wa_I_Wb" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":I_Wb_0" to="I_Wb_I_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_Wb_1" to="I_Wb_I_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":I_Wb_1" to="I_Wb_I_W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_E0_0" to="O_E0_O_Ea" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_E0_0" to="O_E0_O_Ea" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_E1_0" to="O_E1_O_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_E1_0" to="O_E1_O_N1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_Ea_0" to="ramp_O_Ea_XE_out" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":O_Ea_1" to="O_Ea_O_Eb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_Ea_1" to="O_Ea_O_Eb" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_Eb_0" to="O_Eb_O_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_Eb_1" to="O_Eb_O_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_Eb_1" to="O_Eb_O_E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_N0_0" to="O_N0_O_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_N0_0" to="O_N0_O_W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_N1_0" to="O_N1_O_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_N1_0" to="O_N1_O_N0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_S0_0" to="O_S0_O_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_S0_0" to="O_S0_O_S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_S1_0" to="O_S1_O_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_S1_0" to="O_S1_O_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_W0_0" to="O_W0_O_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_W0_0" to="O_W0_O_S0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_W1_0" to="O_W1_O_Wb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_W1_0" to="O_W1_O_Wb" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_Wa_0" to="O_Wa_O_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_Wa_0" to="O_Wa_O_W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":O_Wa_2" to="O_Wa_O_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_Wb_0" to="ramp_O_Wb_XW_out" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":O_Wb_1" to="O_Wb_O_Wa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":O_Wb_1" to="O_Wb_O_Wa" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":T0_0_0" to="T0_0_T1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T0_0_1" to="T0_0_T0_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T0_1_0" to="T0_1_XW_in" fromLane="0" toLane="0" via=":T0_1_14_0" dir="r" state="m"/>
    <connection from=":T0_1_14" to="T0_1_XW_in" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":T0_1_1" to="T0_1_T0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T0_1_2" to="T0_1_T1_1" fromLane="0" toLane="2" via=":T0_1_15_0" dir="l" state="m"/>
    <connection from=":T0_1_15" to="T0_1_T1_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T0_1_3" to="T0_1_T0_2" fromLane="0" toLane="1" via=":T0_1_16_0" dir="r" state="m"/>
    <connection from=":T0_1_16" to="T0_1_T0_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T0_1_4" to="T0_1_XW_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_4" to="T0_1_XW_in" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":T0_1_6" to="T0_1_T0_0" fromLane="0" toLane="1" via=":T0_1_17_0" dir="l" state="m"/>
    <connection from=":T0_1_17" to="T0_1_T0_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T0_1_7" to="T0_1_T1_1" fromLane="0" toLane="1" via=":T0_1_18_0" dir="r" state="m"/>
    <connection from=":T0_1_18" to="T0_1_T1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T0_1_8" to="T0_1_T0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T0_1_9" to="T0_1_XW_in" fromLane="0" toLane="1" via=":T0_1_19_0" dir="l" state="m"/>
    <connection from=":T0_1_19" to="T0_1_XW_in" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T0_1_10" to="T0_1_T0_0" fromLane="0" toLane="1" via=":T0_1_20_0" dir="r" state="m"/>
    <connection from=":T0_1_20" to="T0_1_T0_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T0_1_11" to="T0_1_T1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T0_1_11" to="T0_1_T1_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T0_1_13" to="T0_1_T0_2" fromLane="0" toLane="1" via=":T0_1_21_0" dir="l" state="m"/>
    <connection from=":T0_1_21" to="T0_1_T0_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T0_1_T1_1_bay_0" to="T0_1_T1_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T0_1_T1_1_bay_0" to="T0_1_T1_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T0_1_T1_1_bay_0" to="T0_1_T1_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T0_2_0" to="T0_2_T0_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T0_2_1" to="T0_2_T1_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T1_0_0" to="T1_0_T0_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T1_0_1" to="T1_0_T2_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T1_0_2" to="T1_0_T1_1" fromLane="0" toLane="1" via=":T1_0_6_0" dir="r" state="m"/>
    <connection from=":T1_0_6" to="T1_0_T1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T1_0_3" to="T1_0_T0_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_0_4" to="T1_0_T2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_0_5" to="T1_0_T1_1" fromLane="0" toLane="1" via=":T1_0_7_0" dir="l" state="m"/>
    <connection from=":T1_0_7" to="T1_0_T1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T1_1_0" to="T1_1_T0_1" fromLane="0" toLane="1" via=":T1_1_14_0" dir="r" state="m"/>
    <connection from=":T1_1_14" to="T1_1_T0_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T1_1_1" to="T1_1_T1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_1_2" to="T1_1_T2_1" fromLane="0" toLane="2" via=":T1_1_15_0" dir="l" state="m"/>
    <connection from=":T1_1_15" to="T1_1_T2_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T1_1_3" to="T1_1_T1_2" fromLane="0" toLane="1" via=":T1_1_16_0" dir="r" state="m"/>
    <connection from=":T1_1_16" to="T1_1_T1_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T1_1_4" to="T1_1_T0_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_1_4" to="T1_1_T0_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T1_1_6" to="T1_1_T1_0" fromLane="0" toLane="1" via=":T1_1_17_0" dir="l" state="m"/>
    <connection from=":T1_1_17" to="T1_1_T1_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T1_1_7" to="T1_1_T2_1" fromLane="0" toLane="1" via=":T1_1_18_0" dir="r" state="m"/>
    <connection from=":T1_1_18" to="T1_1_T2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T1_1_8" to="T1_1_T1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_1_9" to="T1_1_T0_1" fromLane="0" toLane="2" via=":T1_1_19_0" dir="l" state="m"/>
    <connection from=":T1_1_19" to="T1_1_T0_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T1_1_10" to="T1_1_T1_0" fromLane="0" toLane="1" via=":T1_1_20_0" dir="r" state="m"/>
    <connection from=":T1_1_20" to="T1_1_T1_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T1_1_11" to="T1_1_T2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_1_11" to="T1_1_T2_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T1_1_13" to="T1_1_T1_2" fromLane="0" toLane="1" via=":T1_1_21_0" dir="l" state="m"/>
    <connection from=":T1_1_21" to="T1_1_T1_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T1_1_T0_1_bay_0" to="T1_1_T0_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_1_T0_1_bay_0" to="T1_1_T0_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T1_1_T0_1_bay_0" to="T1_1_T0_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T1_1_T2_1_bay_0" to="T1_1_T2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_1_T2_1_bay_0" to="T1_1_T2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T1_1_T2_1_bay_0" to="T1_1_T2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T1_2_0" to="T1_2_T0_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T1_2_1" to="T1_2_T1_1" fromLane="0" toLane="1" via=":T1_2_6_0" dir="l" state="m"/>
    <connection from=":T1_2_6" to="T1_2_T1_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T1_2_2" to="T1_2_T2_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T1_2_3" to="T1_2_T0_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T1_2_4" to="T1_2_T1_1" fromLane="0" toLane="1" via=":T1_2_7_0" dir="r" state="m"/>
    <connection from=":T1_2_7" to="T1_2_T1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T1_2_5" to="T1_2_T2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_0_0" to="T2_0_T1_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T2_0_1" to="T2_0_T3_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T2_0_2" to="T2_0_T2_1" fromLane="0" toLane="1" via=":T2_0_6_0" dir="r" state="m"/>
    <connection from=":T2_0_6" to="T2_0_T2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T2_0_3" to="T2_0_T1_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_0_4" to="T2_0_T3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_0_5" to="T2_0_T2_1" fromLane="0" toLane="1" via=":T2_0_7_0" dir="l" state="m"/>
    <connection from=":T2_0_7" to="T2_0_T2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T2_1_0" to="T2_1_T1_1" fromLane="0" toLane="1" via=":T2_1_14_0" dir="r" state="m"/>
    <connection from=":T2_1_14" to="T2_1_T1_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T2_1_1" to="T2_1_T2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_1_2" to="T2_1_T3_1" fromLane="0" toLane="2" via=":T2_1_15_0" dir="l" state="m"/>
    <connection from=":T2_1_15" to="T2_1_T3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T2_1_3" to="T2_1_T2_2" fromLane="0" toLane="1" via=":T2_1_16_0" dir="r" state="m"/>
    <connection from=":T2_1_16" to="T2_1_T2_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T2_1_4" to="T2_1_T1_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_1_4" to="T2_1_T1_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T2_1_6" to="T2_1_T2_0" fromLane="0" toLane="1" via=":T2_1_17_0" dir="l" state="m"/>
    <connection from=":T2_1_17" to="T2_1_T2_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T2_1_7" to="T2_1_T3_1" fromLane="0" toLane="1" via=":T2_1_18_0" dir="r" state="m"/>
    <connection from=":T2_1_18" to="T2_1_T3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T2_1_8" to="T2_1_T2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_1_9" to="T2_1_T1_1" fromLane="0" toLane="2" via=":T2_1_19_0" dir="l" state="m"/>
    <connection from=":T2_1_19" to="T2_1_T1_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T2_1_10" to="T2_1_T2_0" fromLane="0" toLane="1" via=":T2_1_20_0" dir="r" state="m"/>
    <connection from=":T2_1_20" to="T2_1_T2_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T2_1_11" to="T2_1_T3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_1_11" to="T2_1_T3_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T2_1_13" to="T2_1_T2_2" fromLane="0" toLane="1" via=":T2_1_21_0" dir="l" state="m"/>
    <connection from=":T2_1_21" to="T2_1_T2_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T2_1_T1_1_bay_0" to="T2_1_T1_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_1_T1_1_bay_0" to="T2_1_T1_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T2_1_T1_1_bay_0" to="T2_1_T1_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T2_1_T3_1_bay_0" to="T2_1_T3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_1_T3_1_bay_0" to="T2_1_T3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T2_1_T3_1_bay_0" to="T2_1_T3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T2_2_0" to="T2_2_T1_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T2_2_1" to="T2_2_T2_1" fromLane="0" toLane="1" via=":T2_2_6_0" dir="l" state="m"/>
    <connection from=":T2_2_6" to="T2_2_T2_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T2_2_2" to="T2_2_T3_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T2_2_3" to="T2_2_T1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T2_2_4" to="T2_2_T2_1" fromLane="0" toLane="1" via=":T2_2_7_0" dir="r" state="m"/>
    <connection from=":T2_2_7" to="T2_2_T2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T2_2_5" to="T2_2_T3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_0_0" to="T3_0_T2_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T3_0_1" to="T3_0_T4_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T3_0_2" to="T3_0_T3_1" fromLane="0" toLane="1" via=":T3_0_6_0" dir="r" state="m"/>
    <connection from=":T3_0_6" to="T3_0_T3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T3_0_3" to="T3_0_T2_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_0_4" to="T3_0_T4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_0_5" to="T3_0_T3_1" fromLane="0" toLane="1" via=":T3_0_7_0" dir="l" state="m"/>
    <connection from=":T3_0_7" to="T3_0_T3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T3_1_0" to="T3_1_T2_1" fromLane="0" toLane="1" via=":T3_1_14_0" dir="r" state="m"/>
    <connection from=":T3_1_14" to="T3_1_T2_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T3_1_1" to="T3_1_T3_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_1_2" to="T3_1_T4_1" fromLane="0" toLane="2" via=":T3_1_15_0" dir="l" state="m"/>
    <connection from=":T3_1_15" to="T3_1_T4_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T3_1_3" to="T3_1_T3_2" fromLane="0" toLane="1" via=":T3_1_16_0" dir="r" state="m"/>
    <connection from=":T3_1_16" to="T3_1_T3_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T3_1_4" to="T3_1_T2_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_1_4" to="T3_1_T2_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T3_1_6" to="T3_1_T3_0" fromLane="0" toLane="1" via=":T3_1_17_0" dir="l" state="m"/>
    <connection from=":T3_1_17" to="T3_1_T3_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T3_1_7" to="T3_1_T4_1" fromLane="0" toLane="1" via=":T3_1_18_0" dir="r" state="m"/>
    <connection from=":T3_1_18" to="T3_1_T4_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T3_1_8" to="T3_1_T3_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_1_9" to="T3_1_T2_1" fromLane="0" toLane="2" via=":T3_1_19_0" dir="l" state="m"/>
    <connection from=":T3_1_19" to="T3_1_T2_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T3_1_10" to="T3_1_T3_0" fromLane="0" toLane="1" via=":T3_1_20_0" dir="r" state="m"/>
    <connection from=":T3_1_20" to="T3_1_T3_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T3_1_11" to="T3_1_T4_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_1_11" to="T3_1_T4_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T3_1_13" to="T3_1_T3_2" fromLane="0" toLane="1" via=":T3_1_21_0" dir="l" state="m"/>
    <connection from=":T3_1_21" to="T3_1_T3_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T3_1_T2_1_bay_0" to="T3_1_T2_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_1_T2_1_bay_0" to="T3_1_T2_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T3_1_T2_1_bay_0" to="T3_1_T2_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T3_1_T4_1_bay_0" to="T3_1_T4_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_1_T4_1_bay_0" to="T3_1_T4_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T3_1_T4_1_bay_0" to="T3_1_T4_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T3_2_0" to="T3_2_T2_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T3_2_1" to="T3_2_T3_1" fromLane="0" toLane="1" via=":T3_2_6_0" dir="l" state="m"/>
    <connection from=":T3_2_6" to="T3_2_T3_1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T3_2_2" to="T3_2_T4_2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T3_2_3" to="T3_2_T2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T3_2_4" to="T3_2_T3_1" fromLane="0" toLane="1" via=":T3_2_7_0" dir="r" state="m"/>
    <connection from=":T3_2_7" to="T3_2_T3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T3_2_5" to="T3_2_T4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T4_0_0" to="T4_0_T3_0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":T4_0_1" to="T4_0_T4_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T4_1_0" to="T4_1_T3_1" fromLane="0" toLane="1" via=":T4_1_14_0" dir="r" state="m"/>
    <connection from=":T4_1_14" to="T4_1_T3_1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T4_1_1" to="T4_1_T4_0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T4_1_2" to="T4_1_XE_in" fromLane="0" toLane="1" via=":T4_1_15_0" dir="l" state="m"/>
    <connection from=":T4_1_15" to="T4_1_XE_in" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T4_1_3" to="T4_1_T4_2" fromLane="0" toLane="1" via=":T4_1_16_0" dir="r" state="m"/>
    <connection from=":T4_1_16" to="T4_1_T4_2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T4_1_4" to="T4_1_T3_1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T4_1_4" to="T4_1_T3_1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T4_1_6" to="T4_1_T4_0" fromLane="0" toLane="1" via=":T4_1_17_0" dir="l" state="m"/>
    <connection from=":T4_1_17" to="T4_1_T4_0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T4_1_7" to="T4_1_XE_in" fromLane="0" toLane="0" via=":T4_1_18_0" dir="r" state="m"/>
    <connection from=":T4_1_18" to="T4_1_XE_in" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":T4_1_8" to="T4_1_T4_2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T4_1_9" to="T4_1_T3_1" fromLane="0" toLane="2" via=":T4_1_19_0" dir="l" state="m"/>
    <connection from=":T4_1_19" to="T4_1_T3_1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":T4_1_10" to="T4_1_T4_0" fromLane="0" toLane="1" via=":T4_1_20_0" dir="r" state="m"/>
    <connection from=":T4_1_20" to="T4_1_T4_0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":T4_1_11" to="T4_1_XE_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_11" to="T4_1_XE_in" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":T4_1_13" to="T4_1_T4_2" fromLane="0" toLane="1" via=":T4_1_21_0" dir="l" state="m"/>
    <connection from=":T4_1_21" to="T4_1_T4_2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":T4_1_T3_1_bay_0" to="T4_1_T3_1.L" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":T4_1_T3_1_bay_0" to="T4_1_T3_1.L" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":T4_1_T3_1_bay_0" to="T4_1_T3_1.L" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":T4_2_0" to="T4_2_T3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":T4_2_1" to="T4_2_T4_1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":XE_in_0" to="XE_in_T4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":XE_in_1" to="ramp_XE_in_I_Ea" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XE_in_2" to="XE_in_XE_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":XE_in_3" to="XE_in_T4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XE_in_3" to="XE_in_T4_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":XE_in_5" to="ramp_XE_in_I_Ea" fromLane="0" toLane="0" via=":XE_in_9_0" dir="l" state="m"/>
    <connection from=":XE_in_9" to="ramp_XE_in_I_Ea" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":XE_in_6" to="ramp_XE_in_I_Ea" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":XE_in_7" to="XE_in_XE_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XE_in_7" to="XE_in_XE_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":XE_out_0" to="ramp_XE_out_O_Eb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XE_out_1" to="XE_out_XE_in" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":XE_out_1" to="XE_out_XE_in" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":XE_out_3" to="ramp_XE_out_O_Eb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":XW_in_0" to="ramp_XW_in_I_Wb" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":XW_in_1" to="XW_in_XW_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XW_in_1" to="XW_in_XW_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":XW_in_3" to="XW_in_T0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":XW_in_4" to="ramp_XW_in_I_Wb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XW_in_5" to="XW_in_XW_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":XW_in_6" to="XW_in_T0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XW_in_6" to="XW_in_T0_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":XW_in_8" to="ramp_XW_in_I_Wb" fromLane="0" toLane="0" via=":XW_in_9_0" dir="l" state="m"/>
    <connection from=":XW_in_9" to="ramp_XW_in_I_Wb" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":XW_out_0" to="ramp_XW_out_O_Wa" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":XW_out_1" to="XW_out_XW_in" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":XW_out_1" to="XW_out_XW_in" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":XW_out_3" to="ramp_XW_out_O_Wa" fromLane="0" toLane="0" dir="l" state="M"/>

    <connection from=":T0_0_c0" to=":T0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_0_w0" to="T0_0_T1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_1_T0_0" to=":T0_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_0_w1" to=":T0_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T0_0_w1" to="T0_0_T0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_0_T0_0" to=":T0_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_c0" to=":T0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_c1" to=":T0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_c2" to=":T0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_c3" to=":T0_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_w0" to=":T0_1_c3" fromLane="0" toLane="0" tl="T0_1" linkIndex="17" dir="s" state="M"/>
    <connection from="T0_2_T0_1" to=":T0_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_w1" to=":T0_1_c0" fromLane="0" toLane="0" tl="T0_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":T0_1_w1" to="T0_1_T0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_1_T0_1.L" to=":T0_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_w2" to=":T0_1_c1" fromLane="0" toLane="0" tl="T0_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":T0_1_w2" to="T0_1_T1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_0_T0_1" to=":T0_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_w3" to=":T0_1_c2" fromLane="0" toLane="0" tl="T0_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":T0_1_w3" to="T0_1_T0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_1_T1_1_bay_w0" to="T0_1_T1_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_1_T1_1" to=":T0_1_T1_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_2_c0" to=":T0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_2_w0" to="T0_2_T0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_2_T0_2" to=":T0_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T0_2_w1" to=":T0_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T0_2_w1" to="T0_2_T1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_1_T0_2" to=":T0_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_0_c0" to=":T1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_0_c1" to=":T1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_0_c2" to=":T1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_0_w0" to=":T1_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T1_0_w0" to="T1_0_T0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_1_T1_0" to=":T1_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_0_w1" to=":T1_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T1_0_w1" to="T1_0_T1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_0_T1_0" to=":T1_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_0_w2" to=":T1_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T1_0_w2" to="T1_0_T2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_0_T1_0" to=":T1_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_c0" to=":T1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_c1" to=":T1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_c2" to=":T1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_c3" to=":T1_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_w0" to=":T1_1_c3" fromLane="0" toLane="0" tl="T1_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":T1_1_w0" to="T1_1_T0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_2_T1_1" to=":T1_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_w1" to=":T1_1_c0" fromLane="0" toLane="0" tl="T1_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":T1_1_w1" to="T1_1_T1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_1_T1_1.L" to=":T1_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_w2" to=":T1_1_c1" fromLane="0" toLane="0" tl="T1_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":T1_1_w2" to="T1_1_T2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_0_T1_1" to=":T1_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_w3" to=":T1_1_c2" fromLane="0" toLane="0" tl="T1_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":T1_1_w3" to="T1_1_T1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_1_T1_1.L" to=":T1_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_T0_1_bay_w0" to="T1_1_T0_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_1_T0_1" to=":T1_1_T0_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_1_T2_1_bay_w0" to="T1_1_T2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_1_T2_1" to=":T1_1_T2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_2_c0" to=":T1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_2_c1" to=":T1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_2_c2" to=":T1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_2_w0" to=":T1_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T1_2_w0" to="T1_2_T0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_2_T1_2" to=":T1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_2_w1" to=":T1_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T1_2_w1" to="T1_2_T2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_1_T1_2" to=":T1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T1_2_w2" to=":T1_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T1_2_w2" to="T1_2_T1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T0_2_T1_2" to=":T1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0_c0" to=":T2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0_c1" to=":T2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0_c2" to=":T2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0_w0" to=":T2_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T2_0_w0" to="T2_0_T1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_1_T2_0" to=":T2_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0_w1" to=":T2_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T2_0_w1" to="T2_0_T2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_0_T2_0" to=":T2_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_0_w2" to=":T2_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T2_0_w2" to="T2_0_T3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_0_T2_0" to=":T2_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_c0" to=":T2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_c1" to=":T2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_c2" to=":T2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_c3" to=":T2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_w0" to=":T2_1_c3" fromLane="0" toLane="0" tl="T2_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":T2_1_w0" to="T2_1_T1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_2_T2_1" to=":T2_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_w1" to=":T2_1_c0" fromLane="0" toLane="0" tl="T2_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":T2_1_w1" to="T2_1_T2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_1_T2_1.L" to=":T2_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_w2" to=":T2_1_c1" fromLane="0" toLane="0" tl="T2_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":T2_1_w2" to="T2_1_T3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_0_T2_1" to=":T2_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_w3" to=":T2_1_c2" fromLane="0" toLane="0" tl="T2_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":T2_1_w3" to="T2_1_T2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_1_T2_1.L" to=":T2_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_T1_1_bay_w0" to="T2_1_T1_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_1_T1_1" to=":T2_1_T1_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_1_T3_1_bay_w0" to="T2_1_T3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_1_T3_1" to=":T2_1_T3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_2_c0" to=":T2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_2_c1" to=":T2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_2_c2" to=":T2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_2_w0" to=":T2_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T2_2_w0" to="T2_2_T1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_2_T2_2" to=":T2_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_2_w1" to=":T2_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T2_2_w1" to="T2_2_T3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_1_T2_2" to=":T2_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T2_2_w2" to=":T2_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T2_2_w2" to="T2_2_T2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T1_2_T2_2" to=":T2_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_0_c0" to=":T3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_0_c1" to=":T3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_0_c2" to=":T3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_0_w0" to=":T3_0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T3_0_w0" to="T3_0_T2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_1_T3_0" to=":T3_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_0_w1" to=":T3_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T3_0_w1" to="T3_0_T3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_0_T3_0" to=":T3_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_0_w2" to=":T3_0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T3_0_w2" to="T3_0_T4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_0_T3_0" to=":T3_0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_c0" to=":T3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_c1" to=":T3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_c2" to=":T3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_c3" to=":T3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_w0" to=":T3_1_c3" fromLane="0" toLane="0" tl="T3_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":T3_1_w0" to="T3_1_T2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_2_T3_1" to=":T3_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_w1" to=":T3_1_c0" fromLane="0" toLane="0" tl="T3_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":T3_1_w1" to="T3_1_T3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_1_T3_1.L" to=":T3_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_w2" to=":T3_1_c1" fromLane="0" toLane="0" tl="T3_1" linkIndex="15" dir="s" state="M"/>
    <connection from=":T3_1_w2" to="T3_1_T4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_0_T3_1" to=":T3_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_w3" to=":T3_1_c2" fromLane="0" toLane="0" tl="T3_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":T3_1_w3" to="T3_1_T3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_1_T3_1.L" to=":T3_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_T2_1_bay_w0" to="T3_1_T2_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_1_T2_1" to=":T3_1_T2_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_1_T4_1_bay_w0" to="T3_1_T4_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_1_T4_1" to=":T3_1_T4_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_2_c0" to=":T3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_2_c1" to=":T3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_2_c2" to=":T3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_2_w0" to=":T3_2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T3_2_w0" to="T3_2_T2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_2_T3_2" to=":T3_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_2_w1" to=":T3_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T3_2_w1" to="T3_2_T4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_1_T3_2" to=":T3_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T3_2_w2" to=":T3_2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T3_2_w2" to="T3_2_T3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T2_2_T3_2" to=":T3_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_0_c0" to=":T4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_0_w0" to="T4_0_T3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_1_T4_0" to=":T4_0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_0_w1" to=":T4_0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T4_0_w1" to="T4_0_T4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_0_T4_0" to=":T4_0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_c0" to=":T4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_c1" to=":T4_1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_c2" to=":T4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_c3" to=":T4_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_w0" to=":T4_1_c3" fromLane="0" toLane="0" tl="T4_1" linkIndex="17" dir="s" state="M"/>
    <connection from=":T4_1_w0" to="T4_1_T3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_2_T4_1" to=":T4_1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_w1" to=":T4_1_c0" fromLane="0" toLane="0" tl="T4_1" linkIndex="14" dir="s" state="M"/>
    <connection from=":T4_1_w1" to="T4_1_T4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_w2" to=":T4_1_c1" fromLane="0" toLane="0" tl="T4_1" linkIndex="15" dir="s" state="M"/>
    <connection from="T4_0_T4_1" to=":T4_1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_w3" to=":T4_1_c2" fromLane="0" toLane="0" tl="T4_1" linkIndex="16" dir="s" state="M"/>
    <connection from=":T4_1_w3" to="T4_1_T4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_1_T4_1.L" to=":T4_1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_1_T3_1_bay_w0" to="T4_1_T3_1.L" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_1_T3_1" to=":T4_1_T3_1_bay_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_2_c0" to=":T4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_2_w0" to="T4_2_T3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T4_1_T4_2" to=":T4_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":T4_2_w1" to=":T4_2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":T4_2_w1" to="T4_2_T4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="T3_2_T4_2" to=":T4_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="I_E0 I_E1 I_Ea I_Eb I_N0 I_N1 I_S0 I_S1 I_W0 I_W1 I_Wa I_Wb" edges="I_E0_I_S1 I_E1_I_Eb I_Ea_I_E0 I_Eb_I_Ea I_N0_I_N1 I_N1_I_E1 I_S0_I_W0 I_S1_I_S0 I_W0_I_Wa I_W1_I_N0 I_Wa_I_Wb I_Wb_I_W1"/>
    <roundabout nodes="O_E0 O_E1 O_Ea O_Eb O_N0 O_N1 O_S0 O_S1 O_W0 O_W1 O_Wa O_Wb" edges="O_E0_O_Ea O_E1_O_N1 O_Ea_O_Eb O_Eb_O_E1 O_N0_O_W1 O_N1_O_N0 O_S0_O_S1 O_S1_O_E0 O_W0_O_S0 O_W1_O_Wb O_Wa_O_W0 O_Wb_O_Wa"/>

</net>
