<types>
    <type id="street" numLanes="1" speed="11.11" priority="2" width="3.20"/>
</types>
