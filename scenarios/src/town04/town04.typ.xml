<types>
    <type id="arterial" numLanes="2" speed="13.89" priority="4" width="3.20"/>
    <type id="highway" numLanes="2" speed="22.22" priority="7" width="3.20" disallow="pedestrian bicycle"/>
    <type id="highway_ramp" numLanes="1" speed="13.89" priority="2" width="3.20" disallow="pedestrian bicycle"/>
    <type id="overpass" numLanes="2" speed="13.89" priority="3" width="3.20" disallow="pedestrian bicycle"/>
    <type id="street" numLanes="1" speed="11.11" priority="2" width="3.20"/>
</types>
