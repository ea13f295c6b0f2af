<types>
    <type id="arterial" numLanes="2" speed="13.89" priority="4" width="3.20"/>
    <type id="roundabout" numLanes="2" speed="8.33" priority="6" width="3.20"/>
    <type id="side" numLanes="1" speed="8.33" priority="2" width="3.20"/>
</types>
