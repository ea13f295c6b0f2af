<types>
    <type id="side" numLanes="1" speed="8.33" priority="2" width="3.20"/>
</types>
