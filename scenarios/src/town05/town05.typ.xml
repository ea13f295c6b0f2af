<types>
    <type id="arterial" numLanes="2" speed="13.89" priority="4" width="3.20"/>
    <type id="boulevard" numLanes="3" speed="13.89" priority="5" width="3.20"/>
    <type id="elevated" numLanes="2" speed="18.06" priority="3" width="3.20" disallow="pedestrian bicycle"/>
    <type id="ramp" numLanes="2" speed="13.89" priority="3" width="3.20" disallow="pedestrian bicycle"/>
    <type id="side" numLanes="1" speed="8.33" priority="2" width="3.20"/>
</types>
