<additional>
    <poly id="building_0000" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,-16.00 -34.00,-16.00 -34.00,-34.00 -16.00,-34.00 -16.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0001" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,4.00 -34.00,4.00 -34.00,-14.00 -16.00,-14.00 -16.00,4.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0002" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,24.00 -34.00,24.00 -34.00,6.00 -16.00,6.00 -16.00,24.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0003" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,44.00 -34.00,44.00 -34.00,26.00 -16.00,26.00 -16.00,44.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0004" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,64.00 -34.00,64.00 -34.00,46.00 -16.00,46.00 -16.00,64.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0005" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,84.00 -34.00,84.00 -34.00,66.00 -16.00,66.00 -16.00,84.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0006" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,104.00 -34.00,104.00 -34.00,86.00 -16.00,86.00 -16.00,104.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0007" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,124.00 -34.00,124.00 -34.00,106.00 -16.00,106.00 -16.00,124.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0008" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,144.00 -34.00,144.00 -34.00,126.00 -16.00,126.00 -16.00,144.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0009" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,164.00 -34.00,164.00 -34.00,146.00 -16.00,146.00 -16.00,164.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0010" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,184.00 -34.00,184.00 -34.00,166.00 -16.00,166.00 -16.00,184.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0011" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,204.00 -34.00,204.00 -34.00,186.00 -16.00,186.00 -16.00,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0012" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,224.00 -34.00,224.00 -34.00,206.00 -16.00,206.00 -16.00,224.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0013" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,244.00 -34.00,244.00 -34.00,226.00 -16.00,226.00 -16.00,244.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0014" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,264.00 -34.00,264.00 -34.00,246.00 -16.00,246.00 -16.00,264.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0015" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,284.00 -34.00,284.00 -34.00,266.00 -16.00,266.00 -16.00,284.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0016" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,304.00 -34.00,304.00 -34.00,286.00 -16.00,286.00 -16.00,304.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0017" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,324.00 -34.00,324.00 -34.00,306.00 -16.00,306.00 -16.00,324.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0018" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,344.00 -34.00,344.00 -34.00,326.00 -16.00,326.00 -16.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0019" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,346.00 -16.00,354.00 -34.00,354.00 -34.00,346.00 -16.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0020" type="building" color="176,164,148" fill="1" layer="1" shape="-14.00,-16.00 -14.00,-34.00 4.00,-34.00 4.00,-16.00 -14.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0021" type="building" color="176,164,148" fill="1" layer="1" shape="-10.11,4.00 -14.00,4.00 -14.00,-14.00 4.00,-14.00 4.00,-10.11 0.99,-9.83 -2.87,-8.54 -6.30,-6.03 -8.60,-2.71 -9.83,0.99 -10.11,4.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0022" type="building" color="176,164,148" fill="1" layer="1" shape="-14.00,326.00 -6.32,326.00 -2.87,328.54 0.99,329.83 4.00,330.11 4.00,344.00 -14.00,344.00 -14.00,326.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0023" type="building" color="176,164,148" fill="1" layer="1" shape="4.00,346.00 4.00,354.00 -14.00,354.00 -14.00,346.00 4.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0024" type="building" color="176,164,148" fill="1" layer="1" shape="6.00,-16.00 6.00,-34.00 24.00,-34.00 24.00,-16.00 6.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0025" type="building" color="176,164,148" fill="1" layer="1" shape="6.00,330.20 24.00,330.20 24.00,344.00 6.00,344.00 6.00,330.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0026" type="building" color="176,164,148" fill="1" layer="1" shape="24.00,346.00 24.00,354.00 6.00,354.00 6.00,346.00 24.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0027" type="building" color="176,164,148" fill="1" layer="1" shape="26.00,-16.00 26.00,-34.00 44.00,-34.00 44.00,-16.00 26.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0028" type="building" color="176,164,148" fill="1" layer="1" shape="26.00,344.00 26.00,330.20 44.00,330.20 44.00,344.00 26.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0029" type="building" color="176,164,148" fill="1" layer="1" shape="44.00,346.00 44.00,354.00 26.00,354.00 26.00,346.00 44.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0030" type="building" color="176,164,148" fill="1" layer="1" shape="46.00,-16.00 46.00,-34.00 64.00,-34.00 64.00,-16.00 46.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0031" type="building" color="176,164,148" fill="1" layer="1" shape="46.00,344.00 46.00,330.20 64.00,330.20 64.00,344.00 46.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0032" type="building" color="176,164,148" fill="1" layer="1" shape="64.00,346.00 64.00,354.00 46.00,354.00 46.00,346.00 64.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0033" type="building" color="176,164,148" fill="1" layer="1" shape="66.00,-16.00 66.00,-34.00 84.00,-34.00 84.00,-16.00 66.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0034" type="building" color="176,164,148" fill="1" layer="1" shape="66.00,344.00 66.00,330.20 84.00,330.20 84.00,344.00 66.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0035" type="building" color="176,164,148" fill="1" layer="1" shape="84.00,346.00 84.00,354.00 66.00,354.00 66.00,346.00 84.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0036" type="building" color="176,164,148" fill="1" layer="1" shape="86.00,-16.00 86.00,-34.00 104.00,-34.00 104.00,-16.00 86.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0037" type="building" color="176,164,148" fill="1" layer="1" shape="86.00,344.00 86.00,330.20 104.00,330.20 104.00,344.00 86.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0038" type="building" color="176,164,148" fill="1" layer="1" shape="104.00,346.00 104.00,354.00 86.00,354.00 86.00,346.00 104.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0039" type="building" color="176,164,148" fill="1" layer="1" shape="106.00,-16.00 106.00,-34.00 124.00,-34.00 124.00,-16.00 106.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0040" type="building" color="176,164,148" fill="1" layer="1" shape="106.00,344.00 106.00,330.20 124.00,330.20 124.00,344.00 106.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0041" type="building" color="176,164,148" fill="1" layer="1" shape="124.00,346.00 124.00,354.00 106.00,354.00 106.00,346.00 124.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0042" type="building" color="176,164,148" fill="1" layer="1" shape="126.00,-16.00 126.00,-34.00 144.00,-34.00 144.00,-16.00 126.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0043" type="building" color="176,164,148" fill="1" layer="1" shape="126.00,344.00 126.00,330.20 144.00,330.20 144.00,344.00 126.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0044" type="building" color="176,164,148" fill="1" layer="1" shape="144.00,346.00 144.00,354.00 126.00,354.00 126.00,346.00 144.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0045" type="building" color="176,164,148" fill="1" layer="1" shape="146.00,-16.00 146.00,-34.00 164.00,-34.00 164.00,-16.00 146.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0046" type="building" color="176,164,148" fill="1" layer="1" shape="146.00,344.00 146.00,330.20 164.00,330.20 164.00,344.00 146.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0047" type="building" color="176,164,148" fill="1" layer="1" shape="164.00,346.00 164.00,354.00 146.00,354.00 146.00,346.00 164.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0048" type="building" color="176,164,148" fill="1" layer="1" shape="166.00,-16.00 166.00,-34.00 184.00,-34.00 184.00,-16.00 166.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0049" type="building" color="176,164,148" fill="1" layer="1" shape="166.00,344.00 166.00,330.20 184.00,330.20 184.00,344.00 166.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0050" type="building" color="176,164,148" fill="1" layer="1" shape="184.00,346.00 184.00,354.00 166.00,354.00 166.00,346.00 184.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0051" type="building" color="176,164,148" fill="1" layer="1" shape="186.00,-16.00 186.00,-34.00 204.00,-34.00 204.00,-16.00 186.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0052" type="building" color="176,164,148" fill="1" layer="1" shape="186.00,344.00 186.00,330.20 204.00,330.20 204.00,344.00 186.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0053" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,346.00 204.00,354.00 186.00,354.00 186.00,346.00 204.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0054" type="building" color="176,164,148" fill="1" layer="1" shape="206.00,-16.00 206.00,-34.00 224.00,-34.00 224.00,-16.00 206.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0055" type="building" color="176,164,148" fill="1" layer="1" shape="206.00,344.00 206.00,330.20 224.00,330.20 224.00,344.00 206.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0056" type="building" color="176,164,148" fill="1" layer="1" shape="224.00,346.00 224.00,354.00 206.00,354.00 206.00,346.00 224.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0057" type="building" color="176,164,148" fill="1" layer="1" shape="226.00,-16.00 226.00,-34.00 244.00,-34.00 244.00,-16.00 226.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0058" type="building" color="176,164,148" fill="1" layer="1" shape="226.00,344.00 226.00,330.20 244.00,330.20 244.00,344.00 226.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0059" type="building" color="176,164,148" fill="1" layer="1" shape="244.00,346.00 244.00,354.00 226.00,354.00 226.00,346.00 244.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0060" type="building" color="176,164,148" fill="1" layer="1" shape="246.00,-16.00 246.00,-34.00 264.00,-34.00 264.00,-16.00 246.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0061" type="building" color="176,164,148" fill="1" layer="1" shape="246.00,344.00 246.00,330.20 264.00,330.20 264.00,344.00 246.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0062" type="building" color="176,164,148" fill="1" layer="1" shape="264.00,346.00 264.00,354.00 246.00,354.00 246.00,346.00 264.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0063" type="building" color="176,164,148" fill="1" layer="1" shape="266.00,-16.00 266.00,-34.00 284.00,-34.00 284.00,-16.00 266.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0064" type="building" color="176,164,148" fill="1" layer="1" shape="266.00,344.00 266.00,330.20 284.00,330.20 284.00,344.00 266.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0065" type="building" color="176,164,148" fill="1" layer="1" shape="284.00,346.00 284.00,354.00 266.00,354.00 266.00,346.00 284.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0066" type="building" color="176,164,148" fill="1" layer="1" shape="286.00,-16.00 286.00,-34.00 304.00,-34.00 304.00,-16.00 286.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0067" type="building" color="176,164,148" fill="1" layer="1" shape="286.00,344.00 286.00,330.20 304.00,330.20 304.00,344.00 286.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0068" type="building" color="176,164,148" fill="1" layer="1" shape="304.00,346.00 304.00,354.00 286.00,354.00 286.00,346.00 304.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0069" type="building" color="176,164,148" fill="1" layer="1" shape="306.00,-16.00 306.00,-34.00 324.00,-34.00 324.00,-16.00 306.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0070" type="building" color="176,164,148" fill="1" layer="1" shape="306.00,344.00 306.00,330.20 324.00,330.20 324.00,344.00 306.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0071" type="building" color="176,164,148" fill="1" layer="1" shape="324.00,346.00 324.00,354.00 306.00,354.00 306.00,346.00 324.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0072" type="building" color="176,164,148" fill="1" layer="1" shape="326.00,-16.00 326.00,-34.00 344.00,-34.00 344.00,-16.00 326.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0073" type="building" color="176,164,148" fill="1" layer="1" shape="326.00,344.00 326.00,330.20 344.00,330.20 344.00,344.00 326.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0074" type="building" color="176,164,148" fill="1" layer="1" shape="344.00,346.00 344.00,354.00 326.00,354.00 326.00,346.00 344.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0075" type="building" color="176,164,148" fill="1" layer="1" shape="346.00,-16.00 346.00,-34.00 364.00,-34.00 364.00,-16.00 346.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0076" type="building" color="176,164,148" fill="1" layer="1" shape="346.00,344.00 346.00,330.20 364.00,330.20 364.00,344.00 346.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0077" type="building" color="176,164,148" fill="1" layer="1" shape="364.00,346.00 364.00,354.00 346.00,354.00 346.00,346.00 364.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0078" type="building" color="176,164,148" fill="1" layer="1" shape="366.00,-16.00 366.00,-34.00 384.00,-34.00 384.00,-16.00 366.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0079" type="building" color="176,164,148" fill="1" layer="1" shape="366.00,344.00 366.00,330.20 384.00,330.20 384.00,344.00 366.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0080" type="building" color="176,164,148" fill="1" layer="1" shape="384.00,346.00 384.00,354.00 366.00,354.00 366.00,346.00 384.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0081" type="building" color="176,164,148" fill="1" layer="1" shape="386.00,-16.00 386.00,-34.00 404.00,-34.00 404.00,-16.00 386.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0082" type="building" color="176,164,148" fill="1" layer="1" shape="386.00,344.00 386.00,330.20 398.87,329.85 402.87,328.54 404.00,327.74 404.00,344.00 386.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0083" type="building" color="176,164,148" fill="1" layer="1" shape="404.00,346.00 404.00,354.00 386.00,354.00 386.00,346.00 404.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0084" type="building" color="176,164,148" fill="1" layer="1" shape="406.00,-16.00 406.00,-34.00 424.00,-34.00 424.00,-16.00 406.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0085" type="building" color="176,164,148" fill="1" layer="1" shape="410.11,4.00 409.83,0.99 408.54,-2.87 406.00,-6.32 406.00,-14.00 424.00,-14.00 424.00,4.00 410.11,4.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0086" type="building" color="176,164,148" fill="1" layer="1" shape="410.20,6.00 424.00,6.00 424.00,24.00 410.20,24.00 410.20,6.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0087" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,44.00 410.20,44.00 410.20,26.00 424.00,26.00 424.00,44.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0088" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,64.00 410.20,64.00 410.20,46.00 424.00,46.00 424.00,64.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0089" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,84.00 410.20,84.00 410.20,66.00 424.00,66.00 424.00,84.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0090" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,104.00 410.20,104.00 410.20,86.00 424.00,86.00 424.00,104.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0091" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,124.00 410.20,124.00 410.20,106.00 424.00,106.00 424.00,124.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0092" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,144.00 410.20,144.00 410.20,126.00 424.00,126.00 424.00,144.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0093" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,164.00 410.20,164.00 410.20,146.00 424.00,146.00 424.00,164.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0094" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,184.00 410.20,184.00 410.20,166.00 424.00,166.00 424.00,184.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0095" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,204.00 410.20,204.00 410.20,186.00 424.00,186.00 424.00,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0096" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,224.00 410.20,224.00 410.20,206.00 424.00,206.00 424.00,224.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0097" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,244.00 410.20,244.00 410.20,226.00 424.00,226.00 424.00,244.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0098" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,264.00 410.20,264.00 410.20,246.00 424.00,246.00 424.00,264.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0099" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,284.00 410.20,284.00 410.20,266.00 424.00,266.00 424.00,284.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0100" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,304.00 410.20,304.00 410.20,286.00 424.00,286.00 424.00,304.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0101" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,324.00 407.74,324.00 408.54,322.87 409.85,318.87 410.20,306.00 424.00,306.00 424.00,324.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0102" type="building" color="176,164,148" fill="1" layer="1" shape="406.00,344.00 406.00,326.32 406.32,326.00 424.00,326.00 424.00,344.00 406.00,344.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0103" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,346.00 424.00,354.00 406.00,354.00 406.00,346.00 424.00,346.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0104" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,-16.00 426.00,-34.00 434.00,-34.00 434.00,-16.00 426.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0105" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,-14.00 434.00,-14.00 434.00,4.00 426.00,4.00 426.00,-14.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0106" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,6.00 434.00,6.00 434.00,24.00 426.00,24.00 426.00,6.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0107" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,26.00 434.00,26.00 434.00,44.00 426.00,44.00 426.00,26.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0108" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,46.00 434.00,46.00 434.00,64.00 426.00,64.00 426.00,46.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0109" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,66.00 434.00,66.00 434.00,84.00 426.00,84.00 426.00,66.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0110" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,86.00 434.00,86.00 434.00,104.00 426.00,104.00 426.00,86.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0111" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,106.00 434.00,106.00 434.00,124.00 426.00,124.00 426.00,106.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0112" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,126.00 434.00,126.00 434.00,144.00 426.00,144.00 426.00,126.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0113" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,146.00 434.00,146.00 434.00,164.00 426.00,164.00 426.00,146.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0114" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,166.00 434.00,166.00 434.00,184.00 426.00,184.00 426.00,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0115" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,186.00 434.00,186.00 434.00,204.00 426.00,204.00 426.00,186.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0116" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,206.00 434.00,206.00 434.00,224.00 426.00,224.00 426.00,206.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0117" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,226.00 434.00,226.00 434.00,244.00 426.00,244.00 426.00,226.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0118" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,246.00 434.00,246.00 434.00,264.00 426.00,264.00 426.00,246.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0119" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,266.00 434.00,266.00 434.00,284.00 426.00,284.00 426.00,266.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0120" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,286.00 434.00,286.00 434.00,304.00 426.00,304.00 426.00,286.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0121" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,306.00 434.00,306.00 434.00,324.00 426.00,324.00 426.00,306.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0122" type="building" color="176,164,148" fill="1" layer="1" shape="426.00,326.00 434.00,326.00 434.00,344.00 426.00,344.00 426.00,326.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0123" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,28.20 10.20,28.20 10.20,10.20 28.20,10.20 28.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0124" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,48.20 10.20,48.20 10.20,30.20 28.20,30.20 28.20,48.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0125" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,68.20 10.20,68.20 10.20,50.20 28.20,50.20 28.20,68.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0126" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,88.20 10.20,88.20 10.20,70.20 28.20,70.20 28.20,88.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0127" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,90.20 28.20,99.80 12.27,99.80 10.20,97.73 10.20,90.20 28.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0128" type="building" color="176,164,148" fill="1" layer="1" shape="30.20,28.20 30.20,10.20 48.20,10.20 48.20,28.20 30.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0129" type="building" color="176,164,148" fill="1" layer="1" shape="30.20,70.20 48.20,70.20 48.20,88.20 30.20,88.20 30.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0130" type="building" color="176,164,148" fill="1" layer="1" shape="48.20,90.20 48.20,99.80 30.20,99.80 30.20,90.20 48.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0131" type="building" color="176,164,148" fill="1" layer="1" shape="50.20,28.20 50.20,10.20 68.20,10.20 68.20,28.20 50.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0132" type="building" color="176,164,148" fill="1" layer="1" shape="50.20,70.20 68.20,70.20 68.20,88.20 50.20,88.20 50.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0133" type="building" color="176,164,148" fill="1" layer="1" shape="68.20,90.20 68.20,99.80 50.20,99.80 50.20,90.20 68.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0134" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,28.20 70.20,10.20 87.73,10.20 88.20,10.67 88.20,28.20 70.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0135" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,30.20 88.20,30.20 88.20,48.20 70.20,48.20 70.20,30.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0136" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,50.20 88.20,50.20 88.20,68.20 70.20,68.20 70.20,50.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0137" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,70.20 88.20,70.20 88.20,88.20 70.20,88.20 70.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0138" type="building" color="176,164,148" fill="1" layer="1" shape="88.20,90.20 88.20,99.33 87.73,99.80 70.20,99.80 70.20,90.20 88.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0139" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,138.20 10.20,138.20 10.20,122.27 12.27,120.20 28.20,120.20 28.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0140" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,158.20 10.20,158.20 10.20,140.20 28.20,140.20 28.20,158.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0141" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,178.20 10.20,178.20 10.20,160.20 28.20,160.20 28.20,178.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0142" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,180.20 28.20,189.80 12.27,189.80 10.20,187.73 10.20,180.20 28.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0143" type="building" color="176,164,148" fill="1" layer="1" shape="30.20,138.20 30.20,120.20 48.20,120.20 48.20,138.20 30.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0144" type="building" color="176,164,148" fill="1" layer="1" shape="30.20,160.20 48.20,160.20 48.20,178.20 30.20,178.20 30.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0145" type="building" color="176,164,148" fill="1" layer="1" shape="48.20,180.20 48.20,189.80 30.20,189.80 30.20,180.20 48.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0146" type="building" color="176,164,148" fill="1" layer="1" shape="50.20,138.20 50.20,120.20 68.20,120.20 68.20,138.20 50.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0147" type="building" color="176,164,148" fill="1" layer="1" shape="50.20,160.20 68.20,160.20 68.20,178.20 50.20,178.20 50.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0148" type="building" color="176,164,148" fill="1" layer="1" shape="68.20,180.20 68.20,189.80 50.20,189.80 50.20,180.20 68.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0149" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,138.20 70.20,120.20 88.20,120.20 88.20,138.20 70.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0150" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,160.20 88.20,160.20 88.20,178.20 70.20,178.20 70.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0151" type="building" color="176,164,148" fill="1" layer="1" shape="88.20,180.20 88.20,189.80 70.20,189.80 70.20,180.20 88.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0152" type="building" color="176,164,148" fill="1" layer="1" shape="90.20,138.20 90.20,120.20 108.20,120.20 108.20,138.20 90.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0153" type="building" color="176,164,148" fill="1" layer="1" shape="90.20,160.20 108.20,160.20 108.20,178.20 90.20,178.20 90.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0154" type="building" color="176,164,148" fill="1" layer="1" shape="108.20,180.20 108.20,189.80 90.20,189.80 90.20,180.20 108.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0155" type="building" color="176,164,148" fill="1" layer="1" shape="110.20,138.20 110.20,120.20 128.20,120.20 128.20,138.20 110.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0156" type="building" color="176,164,148" fill="1" layer="1" shape="110.20,160.20 128.20,160.20 128.20,178.20 110.20,178.20 110.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0157" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,180.20 128.20,189.80 110.20,189.80 110.20,180.20 128.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0158" type="building" color="176,164,148" fill="1" layer="1" shape="130.20,138.20 130.20,120.20 148.20,120.20 148.20,138.20 130.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0159" type="building" color="176,164,148" fill="1" layer="1" shape="130.20,160.20 148.20,160.20 148.20,178.20 130.20,178.20 130.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0160" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,180.20 148.20,189.80 130.20,189.80 130.20,180.20 148.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0161" type="building" color="176,164,148" fill="1" layer="1" shape="150.20,138.20 150.20,120.20 168.20,120.20 168.20,138.20 150.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0162" type="building" color="176,164,148" fill="1" layer="1" shape="150.20,160.20 168.20,160.20 168.20,178.20 150.20,178.20 150.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0163" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,180.20 168.20,189.80 150.20,189.80 150.20,180.20 168.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0164" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,138.20 170.20,120.20 188.20,120.20 188.20,138.20 170.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0165" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,140.20 188.20,140.20 188.20,158.20 170.20,158.20 170.20,140.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0166" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,160.20 188.20,160.20 188.20,178.20 170.20,178.20 170.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0167" type="building" color="176,164,148" fill="1" layer="1" shape="188.20,180.20 188.20,189.80 170.20,189.80 170.20,180.20 188.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0168" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,138.20 190.20,120.20 197.73,120.20 199.80,122.27 199.80,138.20 190.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0169" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,140.20 199.80,140.20 199.80,158.20 190.20,158.20 190.20,140.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0170" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,160.20 199.80,160.20 199.80,178.20 190.20,178.20 190.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0171" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,228.20 10.20,228.20 10.20,212.27 12.27,210.20 28.20,210.20 28.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0172" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,248.20 10.20,248.20 10.20,230.20 28.20,230.20 28.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0173" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,268.20 10.20,268.20 10.20,250.20 28.20,250.20 28.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0174" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,288.20 10.20,288.20 10.20,270.20 28.20,270.20 28.20,288.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0175" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,308.20 10.20,308.20 10.20,290.20 28.20,290.20 28.20,308.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0176" type="building" color="176,164,148" fill="1" layer="1" shape="30.20,228.20 30.20,210.20 48.20,210.20 48.20,228.20 30.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0177" type="building" color="176,164,148" fill="1" layer="1" shape="30.20,290.20 48.20,290.20 48.20,308.20 30.20,308.20 30.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0178" type="building" color="176,164,148" fill="1" layer="1" shape="50.20,228.20 50.20,210.20 68.20,210.20 68.20,228.20 50.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0179" type="building" color="176,164,148" fill="1" layer="1" shape="50.20,290.20 68.20,290.20 68.20,308.20 50.20,308.20 50.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0180" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,228.20 70.20,210.20 87.73,210.20 88.20,210.67 88.20,228.20 70.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0181" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,230.20 88.20,230.20 88.20,248.20 70.20,248.20 70.20,230.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0182" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,250.20 88.20,250.20 88.20,268.20 70.20,268.20 70.20,250.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0183" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,270.20 88.20,270.20 88.20,288.20 70.20,288.20 70.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0184" type="building" color="176,164,148" fill="1" layer="1" shape="70.20,290.20 88.20,290.20 88.20,308.20 70.20,308.20 70.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0185" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,28.20 110.20,28.20 110.20,12.27 112.27,10.20 128.20,10.20 128.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0186" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,48.20 110.20,48.20 110.20,30.20 128.20,30.20 128.20,48.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0187" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,68.20 110.20,68.20 110.20,50.20 128.20,50.20 128.20,68.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0188" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,88.20 110.20,88.20 110.20,70.20 128.20,70.20 128.20,88.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0189" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,90.20 128.20,99.80 112.27,99.80 110.20,97.73 110.20,90.20 128.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0190" type="building" color="176,164,148" fill="1" layer="1" shape="130.20,28.20 130.20,10.20 148.20,10.20 148.20,28.20 130.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0191" type="building" color="176,164,148" fill="1" layer="1" shape="130.20,70.20 148.20,70.20 148.20,88.20 130.20,88.20 130.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0192" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,90.20 148.20,99.80 130.20,99.80 130.20,90.20 148.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0193" type="building" color="176,164,148" fill="1" layer="1" shape="150.20,28.20 150.20,10.20 168.20,10.20 168.20,28.20 150.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0194" type="building" color="176,164,148" fill="1" layer="1" shape="150.20,70.20 168.20,70.20 168.20,88.20 150.20,88.20 150.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0195" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,90.20 168.20,99.80 150.20,99.80 150.20,90.20 168.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0196" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,28.20 170.20,10.20 188.20,10.20 188.20,28.20 170.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0197" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,70.20 188.20,70.20 188.20,88.20 170.20,88.20 170.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0198" type="building" color="176,164,148" fill="1" layer="1" shape="188.20,90.20 188.20,99.80 170.20,99.80 170.20,90.20 188.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0199" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,28.20 190.20,10.20 208.20,10.20 208.20,28.20 190.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0200" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,70.20 208.20,70.20 208.20,88.20 190.20,88.20 190.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0201" type="building" color="176,164,148" fill="1" layer="1" shape="208.20,90.20 208.20,99.80 190.20,99.80 190.20,90.20 208.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0202" type="building" color="176,164,148" fill="1" layer="1" shape="210.20,28.20 210.20,10.20 228.20,10.20 228.20,28.20 210.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0203" type="building" color="176,164,148" fill="1" layer="1" shape="210.20,70.20 228.20,70.20 228.20,88.20 210.20,88.20 210.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0204" type="building" color="176,164,148" fill="1" layer="1" shape="228.20,90.20 228.20,99.80 210.20,99.80 210.20,90.20 228.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0205" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,28.20 230.20,10.20 248.20,10.20 248.20,28.20 230.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0206" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,70.20 248.20,70.20 248.20,88.20 230.20,88.20 230.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0207" type="building" color="176,164,148" fill="1" layer="1" shape="248.20,90.20 248.20,99.80 230.20,99.80 230.20,90.20 248.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0208" type="building" color="176,164,148" fill="1" layer="1" shape="250.20,28.20 250.20,10.20 268.20,10.20 268.20,28.20 250.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0209" type="building" color="176,164,148" fill="1" layer="1" shape="250.20,70.20 268.20,70.20 268.20,88.20 250.20,88.20 250.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0210" type="building" color="176,164,148" fill="1" layer="1" shape="268.20,90.20 268.20,99.80 250.20,99.80 250.20,90.20 268.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0211" type="building" color="176,164,148" fill="1" layer="1" shape="270.20,28.20 270.20,10.20 288.20,10.20 288.20,28.20 270.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0212" type="building" color="176,164,148" fill="1" layer="1" shape="270.20,70.20 288.20,70.20 288.20,88.20 270.20,88.20 270.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0213" type="building" color="176,164,148" fill="1" layer="1" shape="288.20,90.20 288.20,99.80 270.20,99.80 270.20,90.20 288.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0214" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,28.20 290.20,10.20 307.73,10.20 308.20,10.67 308.20,28.20 290.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0215" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,30.20 308.20,30.20 308.20,48.20 290.20,48.20 290.20,30.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0216" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,50.20 308.20,50.20 308.20,68.20 290.20,68.20 290.20,50.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0217" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,70.20 308.20,70.20 308.20,88.20 290.20,88.20 290.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0218" type="building" color="176,164,148" fill="1" layer="1" shape="308.20,90.20 308.20,99.33 307.73,99.80 290.20,99.80 290.20,90.20 308.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0219" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,228.20 110.20,228.20 110.20,212.27 112.27,210.20 128.20,210.20 128.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0220" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,248.20 110.20,248.20 110.20,230.20 128.20,230.20 128.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0221" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,268.20 110.20,268.20 110.20,250.20 128.20,250.20 128.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0222" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,288.20 110.20,288.20 110.20,270.20 128.20,270.20 128.20,288.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0223" type="building" color="176,164,148" fill="1" layer="1" shape="128.20,308.20 110.67,308.20 110.20,307.73 110.20,290.20 128.20,290.20 128.20,308.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0224" type="building" color="176,164,148" fill="1" layer="1" shape="130.20,228.20 130.20,210.20 148.20,210.20 148.20,228.20 130.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0225" type="building" color="176,164,148" fill="1" layer="1" shape="130.20,290.20 148.20,290.20 148.20,308.20 130.20,308.20 130.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0226" type="building" color="176,164,148" fill="1" layer="1" shape="150.20,228.20 150.20,210.20 168.20,210.20 168.20,228.20 150.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0227" type="building" color="176,164,148" fill="1" layer="1" shape="150.20,290.20 168.20,290.20 168.20,308.20 150.20,308.20 150.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0228" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,228.20 170.20,210.20 188.20,210.20 188.20,228.20 170.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0229" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,290.20 188.20,290.20 188.20,308.20 170.20,308.20 170.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0230" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,228.20 190.20,210.20 208.20,210.20 208.20,228.20 190.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0231" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,290.20 208.20,290.20 208.20,308.20 190.20,308.20 190.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0232" type="building" color="176,164,148" fill="1" layer="1" shape="210.20,228.20 210.20,210.20 228.20,210.20 228.20,228.20 210.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0233" type="building" color="176,164,148" fill="1" layer="1" shape="210.20,290.20 228.20,290.20 228.20,308.20 210.20,308.20 210.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0234" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,228.20 230.20,210.20 248.20,210.20 248.20,228.20 230.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0235" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,290.20 248.20,290.20 248.20,308.20 230.20,308.20 230.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0236" type="building" color="176,164,148" fill="1" layer="1" shape="250.20,228.20 250.20,210.20 268.20,210.20 268.20,228.20 250.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0237" type="building" color="176,164,148" fill="1" layer="1" shape="250.20,290.20 268.20,290.20 268.20,308.20 250.20,308.20 250.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0238" type="building" color="176,164,148" fill="1" layer="1" shape="270.20,228.20 270.20,210.20 288.20,210.20 288.20,228.20 270.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0239" type="building" color="176,164,148" fill="1" layer="1" shape="270.20,290.20 288.20,290.20 288.20,308.20 270.20,308.20 270.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0240" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,228.20 290.20,210.20 307.73,210.20 308.20,210.67 308.20,228.20 290.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0241" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,230.20 308.20,230.20 308.20,248.20 290.20,248.20 290.20,230.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0242" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,250.20 308.20,250.20 308.20,268.20 290.20,268.20 290.20,250.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0243" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,270.20 308.20,270.20 308.20,288.20 290.20,288.20 290.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0244" type="building" color="176,164,148" fill="1" layer="1" shape="290.20,290.20 308.20,290.20 308.20,308.20 290.20,308.20 290.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0245" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,138.20 220.20,138.20 220.20,122.27 222.27,120.20 238.20,120.20 238.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0246" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,158.20 220.20,158.20 220.20,140.20 238.20,140.20 238.20,158.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0247" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,178.20 220.20,178.20 220.20,160.20 238.20,160.20 238.20,178.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0248" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,180.20 238.20,189.80 222.27,189.80 220.20,187.73 220.20,180.20 238.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0249" type="building" color="176,164,148" fill="1" layer="1" shape="240.20,138.20 240.20,120.20 258.20,120.20 258.20,138.20 240.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0250" type="building" color="176,164,148" fill="1" layer="1" shape="240.20,160.20 258.20,160.20 258.20,178.20 240.20,178.20 240.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0251" type="building" color="176,164,148" fill="1" layer="1" shape="258.20,180.20 258.20,189.80 240.20,189.80 240.20,180.20 258.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0252" type="building" color="176,164,148" fill="1" layer="1" shape="260.20,138.20 260.20,120.20 278.20,120.20 278.20,138.20 260.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0253" type="building" color="176,164,148" fill="1" layer="1" shape="260.20,160.20 278.20,160.20 278.20,178.20 260.20,178.20 260.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0254" type="building" color="176,164,148" fill="1" layer="1" shape="278.20,180.20 278.20,189.80 260.20,189.80 260.20,180.20 278.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0255" type="building" color="176,164,148" fill="1" layer="1" shape="280.20,138.20 280.20,120.20 298.20,120.20 298.20,138.20 280.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0256" type="building" color="176,164,148" fill="1" layer="1" shape="280.20,160.20 298.20,160.20 298.20,178.20 280.20,178.20 280.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0257" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,180.20 298.20,189.80 280.20,189.80 280.20,180.20 298.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0258" type="building" color="176,164,148" fill="1" layer="1" shape="300.20,138.20 300.20,120.20 318.20,120.20 318.20,138.20 300.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0259" type="building" color="176,164,148" fill="1" layer="1" shape="300.20,160.20 318.20,160.20 318.20,178.20 300.20,178.20 300.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0260" type="building" color="176,164,148" fill="1" layer="1" shape="318.20,180.20 318.20,189.80 300.20,189.80 300.20,180.20 318.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0261" type="building" color="176,164,148" fill="1" layer="1" shape="320.20,138.20 320.20,120.20 338.20,120.20 338.20,138.20 320.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0262" type="building" color="176,164,148" fill="1" layer="1" shape="320.20,160.20 338.20,160.20 338.20,178.20 320.20,178.20 320.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0263" type="building" color="176,164,148" fill="1" layer="1" shape="338.20,180.20 338.20,189.80 320.20,189.80 320.20,180.20 338.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0264" type="building" color="176,164,148" fill="1" layer="1" shape="340.20,138.20 340.20,120.20 358.20,120.20 358.20,138.20 340.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0265" type="building" color="176,164,148" fill="1" layer="1" shape="340.20,160.20 358.20,160.20 358.20,178.20 340.20,178.20 340.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0266" type="building" color="176,164,148" fill="1" layer="1" shape="358.20,180.20 358.20,189.80 340.20,189.80 340.20,180.20 358.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0267" type="building" color="176,164,148" fill="1" layer="1" shape="360.20,138.20 360.20,120.20 378.20,120.20 378.20,138.20 360.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0268" type="building" color="176,164,148" fill="1" layer="1" shape="360.20,140.20 378.20,140.20 378.20,158.20 360.20,158.20 360.20,140.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0269" type="building" color="176,164,148" fill="1" layer="1" shape="360.20,160.20 378.20,160.20 378.20,178.20 360.20,178.20 360.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0270" type="building" color="176,164,148" fill="1" layer="1" shape="378.20,180.20 378.20,189.80 360.20,189.80 360.20,180.20 378.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0271" type="building" color="176,164,148" fill="1" layer="1" shape="380.20,138.20 380.20,120.20 387.73,120.20 389.80,122.27 389.80,138.20 380.20,138.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0272" type="building" color="176,164,148" fill="1" layer="1" shape="380.20,140.20 389.80,140.20 389.80,158.20 380.20,158.20 380.20,140.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0273" type="building" color="176,164,148" fill="1" layer="1" shape="380.20,160.20 389.80,160.20 389.80,178.20 380.20,178.20 380.20,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0274" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,28.20 330.20,28.20 330.20,12.27 332.27,10.20 348.20,10.20 348.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0275" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,48.20 330.20,48.20 330.20,30.20 348.20,30.20 348.20,48.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0276" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,68.20 330.20,68.20 330.20,50.20 348.20,50.20 348.20,68.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0277" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,88.20 330.20,88.20 330.20,70.20 348.20,70.20 348.20,88.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0278" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,90.20 348.20,99.80 332.27,99.80 330.20,97.73 330.20,90.20 348.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0279" type="building" color="176,164,148" fill="1" layer="1" shape="350.20,28.20 350.20,10.20 368.20,10.20 368.20,28.20 350.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0280" type="building" color="176,164,148" fill="1" layer="1" shape="350.20,70.20 368.20,70.20 368.20,88.20 350.20,88.20 350.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0281" type="building" color="176,164,148" fill="1" layer="1" shape="368.20,90.20 368.20,99.80 350.20,99.80 350.20,90.20 368.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0282" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,28.20 370.20,10.20 388.20,10.20 388.20,28.20 370.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0283" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,30.20 388.20,30.20 388.20,48.20 370.20,48.20 370.20,30.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0284" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,50.20 388.20,50.20 388.20,68.20 370.20,68.20 370.20,50.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0285" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,70.20 388.20,70.20 388.20,88.20 370.20,88.20 370.20,70.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0286" type="building" color="176,164,148" fill="1" layer="1" shape="388.20,90.20 388.20,99.33 387.73,99.80 370.20,99.80 370.20,90.20 388.20,90.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0287" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,228.20 330.20,228.20 330.20,212.27 332.27,210.20 348.20,210.20 348.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0288" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,248.20 330.20,248.20 330.20,230.20 348.20,230.20 348.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0289" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,268.20 330.20,268.20 330.20,250.20 348.20,250.20 348.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0290" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,288.20 330.20,288.20 330.20,270.20 348.20,270.20 348.20,288.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0291" type="building" color="176,164,148" fill="1" layer="1" shape="348.20,308.20 330.67,308.20 330.20,307.73 330.20,290.20 348.20,290.20 348.20,308.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0292" type="building" color="176,164,148" fill="1" layer="1" shape="350.20,228.20 350.20,210.20 368.20,210.20 368.20,228.20 350.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0293" type="building" color="176,164,148" fill="1" layer="1" shape="350.20,290.20 368.20,290.20 368.20,308.20 350.20,308.20 350.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0294" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,228.20 370.20,210.20 387.73,210.20 388.20,210.67 388.20,228.20 370.20,228.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0295" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,230.20 388.20,230.20 388.20,248.20 370.20,248.20 370.20,230.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0296" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,250.20 388.20,250.20 388.20,268.20 370.20,268.20 370.20,250.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0297" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,270.20 388.20,270.20 388.20,288.20 370.20,288.20 370.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0298" type="building" color="176,164,148" fill="1" layer="1" shape="370.20,290.20 388.20,290.20 388.20,308.20 370.20,308.20 370.20,290.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="traffic_light_pole_0000" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="6.05,99.12 6.05,99.47 5.70,99.47 5.70,99.12 6.05,99.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0001" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="-5.70,120.53 -5.70,120.88 -6.05,120.88 -6.05,120.53 -5.70,120.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0002" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="10.88,115.70 10.88,116.05 10.53,116.05 10.53,115.70 10.88,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0003" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="89.47,103.95 89.47,104.30 89.12,104.30 89.12,103.95 89.47,103.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0004" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="106.05,99.12 106.05,99.47 105.70,99.47 105.70,99.12 106.05,99.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0005" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="110.88,115.70 110.88,116.05 110.53,116.05 110.53,115.70 110.88,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0006" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="89.47,193.95 89.47,194.30 89.12,194.30 89.12,193.95 89.47,193.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0007" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="94.30,210.52 94.30,210.88 93.95,210.88 93.95,210.52 94.30,210.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0008" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="110.88,205.70 110.88,206.05 110.53,206.05 110.53,205.70 110.88,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0009" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="199.48,103.95 199.48,104.30 199.12,104.30 199.12,103.95 199.48,103.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0010" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="204.30,120.53 204.30,120.88 203.95,120.88 203.95,120.53 204.30,120.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0011" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="220.88,115.70 220.88,116.05 220.52,116.05 220.52,115.70 220.88,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0012" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="199.48,193.95 199.48,194.30 199.12,194.30 199.12,193.95 199.48,193.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0013" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="216.05,189.12 216.05,189.48 215.70,189.48 215.70,189.12 216.05,189.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0014" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="220.88,205.70 220.88,206.05 220.52,206.05 220.52,205.70 220.88,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0015" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="309.48,103.95 309.48,104.30 309.12,104.30 309.12,103.95 309.48,103.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0016" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="326.05,99.12 326.05,99.47 325.70,99.47 325.70,99.12 326.05,99.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0017" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="330.88,115.70 330.88,116.05 330.52,116.05 330.52,115.70 330.88,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0018" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="309.48,193.95 309.48,194.30 309.12,194.30 309.12,193.95 309.48,193.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0019" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="314.30,210.52 314.30,210.88 313.95,210.88 313.95,210.52 314.30,210.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0020" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="330.88,205.70 330.88,206.05 330.52,206.05 330.52,205.70 330.88,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0021" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="389.48,193.95 389.48,194.30 389.12,194.30 389.12,193.95 389.48,193.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0022" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="406.05,189.12 406.05,189.48 405.70,189.48 405.70,189.12 406.05,189.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0023" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="394.30,210.52 394.30,210.88 393.95,210.88 393.95,210.52 394.30,210.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="tree_0000" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,12.20 6.41,12.41 6.20,12.50 5.99,12.41 5.90,12.20 5.99,11.99 6.20,11.90 6.41,11.99 6.50,12.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0001" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,26.20 6.41,26.41 6.20,26.50 5.99,26.41 5.90,26.20 5.99,25.99 6.20,25.90 6.41,25.99 6.50,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0002" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,40.20 6.41,40.41 6.20,40.50 5.99,40.41 5.90,40.20 5.99,39.99 6.20,39.90 6.41,39.99 6.50,40.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0003" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,54.20 6.41,54.41 6.20,54.50 5.99,54.41 5.90,54.20 5.99,53.99 6.20,53.90 6.41,53.99 6.50,54.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0004" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,68.20 6.41,68.41 6.20,68.50 5.99,68.41 5.90,68.20 5.99,67.99 6.20,67.90 6.41,67.99 6.50,68.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0005" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,82.20 6.41,82.41 6.20,82.50 5.99,82.41 5.90,82.20 5.99,81.99 6.20,81.90 6.41,81.99 6.50,82.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0006" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,96.20 6.41,96.41 6.20,96.50 5.99,96.41 5.90,96.20 5.99,95.99 6.20,95.90 6.41,95.99 6.50,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0000" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,15.87 5.78,15.95 5.70,15.99 5.62,15.95 5.58,15.87 5.62,15.78 5.70,15.75 5.78,15.78 5.82,15.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0001" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,47.87 5.78,47.95 5.70,47.99 5.62,47.95 5.58,47.87 5.62,47.78 5.70,47.75 5.78,47.78 5.82,47.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0002" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,79.87 5.78,79.95 5.70,79.99 5.62,79.95 5.58,79.87 5.62,79.78 5.70,79.75 5.78,79.78 5.82,79.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0007" type="tree" color="46,125,50" fill="1" layer="3" shape="12.50,-6.20 12.41,-5.99 12.20,-5.90 11.99,-5.99 11.90,-6.20 11.99,-6.41 12.20,-6.50 12.41,-6.41 12.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0008" type="tree" color="46,125,50" fill="1" layer="3" shape="26.50,-6.20 26.41,-5.99 26.20,-5.90 25.99,-5.99 25.90,-6.20 25.99,-6.41 26.20,-6.50 26.41,-6.41 26.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0009" type="tree" color="46,125,50" fill="1" layer="3" shape="40.50,-6.20 40.41,-5.99 40.20,-5.90 39.99,-5.99 39.90,-6.20 39.99,-6.41 40.20,-6.50 40.41,-6.41 40.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0010" type="tree" color="46,125,50" fill="1" layer="3" shape="54.50,-6.20 54.41,-5.99 54.20,-5.90 53.99,-5.99 53.90,-6.20 53.99,-6.41 54.20,-6.50 54.41,-6.41 54.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0011" type="tree" color="46,125,50" fill="1" layer="3" shape="68.50,-6.20 68.41,-5.99 68.20,-5.90 67.99,-5.99 67.90,-6.20 67.99,-6.41 68.20,-6.50 68.41,-6.41 68.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0012" type="tree" color="46,125,50" fill="1" layer="3" shape="82.50,-6.20 82.41,-5.99 82.20,-5.90 81.99,-5.99 81.90,-6.20 81.99,-6.41 82.20,-6.50 82.41,-6.41 82.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0003" type="pole" color="90,90,100" fill="1" layer="4" shape="15.99,-5.70 15.95,-5.62 15.87,-5.58 15.78,-5.62 15.75,-5.70 15.78,-5.78 15.87,-5.82 15.95,-5.78 15.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0004" type="pole" color="90,90,100" fill="1" layer="4" shape="47.99,-5.70 47.95,-5.62 47.87,-5.58 47.78,-5.62 47.75,-5.70 47.78,-5.78 47.87,-5.82 47.95,-5.78 47.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0005" type="pole" color="90,90,100" fill="1" layer="4" shape="79.99,-5.70 79.95,-5.62 79.87,-5.58 79.78,-5.62 79.75,-5.70 79.78,-5.78 79.87,-5.82 79.95,-5.78 79.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0013" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,92.80 -5.99,93.01 -6.20,93.10 -6.41,93.01 -6.50,92.80 -6.41,92.59 -6.20,92.50 -5.99,92.59 -5.90,92.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0014" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,78.80 -5.99,79.01 -6.20,79.10 -6.41,79.01 -6.50,78.80 -6.41,78.59 -6.20,78.50 -5.99,78.59 -5.90,78.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0015" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,64.80 -5.99,65.01 -6.20,65.10 -6.41,65.01 -6.50,64.80 -6.41,64.59 -6.20,64.50 -5.99,64.59 -5.90,64.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0016" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,50.80 -5.99,51.01 -6.20,51.10 -6.41,51.01 -6.50,50.80 -6.41,50.59 -6.20,50.50 -5.99,50.59 -5.90,50.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0017" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,36.80 -5.99,37.01 -6.20,37.10 -6.41,37.01 -6.50,36.80 -6.41,36.59 -6.20,36.50 -5.99,36.59 -5.90,36.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0018" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,22.80 -5.99,23.01 -6.20,23.10 -6.41,23.01 -6.50,22.80 -6.41,22.59 -6.20,22.50 -5.99,22.59 -5.90,22.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0019" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,8.80 -5.99,9.01 -6.20,9.10 -6.41,9.01 -6.50,8.80 -6.41,8.59 -6.20,8.50 -5.99,8.59 -5.90,8.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0006" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,89.13 -5.62,89.22 -5.70,89.25 -5.78,89.22 -5.82,89.13 -5.78,89.05 -5.70,89.01 -5.62,89.05 -5.58,89.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0007" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,57.13 -5.62,57.22 -5.70,57.25 -5.78,57.22 -5.82,57.13 -5.78,57.05 -5.70,57.01 -5.62,57.05 -5.58,57.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0008" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,25.13 -5.62,25.22 -5.70,25.25 -5.78,25.22 -5.82,25.13 -5.78,25.05 -5.70,25.01 -5.62,25.05 -5.58,25.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0020" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,127.20 6.41,127.41 6.20,127.50 5.99,127.41 5.90,127.20 5.99,126.99 6.20,126.90 6.41,126.99 6.50,127.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0021" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,141.20 6.41,141.41 6.20,141.50 5.99,141.41 5.90,141.20 5.99,140.99 6.20,140.90 6.41,140.99 6.50,141.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0022" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,155.20 6.41,155.41 6.20,155.50 5.99,155.41 5.90,155.20 5.99,154.99 6.20,154.90 6.41,154.99 6.50,155.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0023" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,169.20 6.41,169.41 6.20,169.50 5.99,169.41 5.90,169.20 5.99,168.99 6.20,168.90 6.41,168.99 6.50,169.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0024" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,183.20 6.41,183.41 6.20,183.50 5.99,183.41 5.90,183.20 5.99,182.99 6.20,182.90 6.41,182.99 6.50,183.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0009" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,130.87 5.78,130.95 5.70,130.99 5.62,130.95 5.58,130.87 5.62,130.78 5.70,130.75 5.78,130.78 5.82,130.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0010" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,162.87 5.78,162.95 5.70,162.99 5.62,162.95 5.58,162.87 5.62,162.78 5.70,162.75 5.78,162.78 5.82,162.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0025" type="tree" color="46,125,50" fill="1" layer="3" shape="17.50,103.80 17.41,104.01 17.20,104.10 16.99,104.01 16.90,103.80 16.99,103.59 17.20,103.50 17.41,103.59 17.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0026" type="tree" color="46,125,50" fill="1" layer="3" shape="31.50,103.80 31.41,104.01 31.20,104.10 30.99,104.01 30.90,103.80 30.99,103.59 31.20,103.50 31.41,103.59 31.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0027" type="tree" color="46,125,50" fill="1" layer="3" shape="45.50,103.80 45.41,104.01 45.20,104.10 44.99,104.01 44.90,103.80 44.99,103.59 45.20,103.50 45.41,103.59 45.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0028" type="tree" color="46,125,50" fill="1" layer="3" shape="59.50,103.80 59.41,104.01 59.20,104.10 58.99,104.01 58.90,103.80 58.99,103.59 59.20,103.50 59.41,103.59 59.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0029" type="tree" color="46,125,50" fill="1" layer="3" shape="73.50,103.80 73.41,104.01 73.20,104.10 72.99,104.01 72.90,103.80 72.99,103.59 73.20,103.50 73.41,103.59 73.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0011" type="pole" color="90,90,100" fill="1" layer="4" shape="20.99,104.30 20.95,104.38 20.87,104.42 20.78,104.38 20.75,104.30 20.78,104.22 20.87,104.18 20.95,104.22 20.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0012" type="pole" color="90,90,100" fill="1" layer="4" shape="52.99,104.30 52.95,104.38 52.87,104.42 52.78,104.38 52.75,104.30 52.78,104.22 52.87,104.18 52.95,104.22 52.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0013" type="pole" color="90,90,100" fill="1" layer="4" shape="84.99,104.30 84.95,104.38 84.87,104.42 84.78,104.38 84.75,104.30 84.78,104.22 84.87,104.18 84.95,104.22 84.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0030" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,182.80 -5.99,183.01 -6.20,183.10 -6.41,183.01 -6.50,182.80 -6.41,182.59 -6.20,182.50 -5.99,182.59 -5.90,182.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0031" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,168.80 -5.99,169.01 -6.20,169.10 -6.41,169.01 -6.50,168.80 -6.41,168.59 -6.20,168.50 -5.99,168.59 -5.90,168.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0032" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,154.80 -5.99,155.01 -6.20,155.10 -6.41,155.01 -6.50,154.80 -6.41,154.59 -6.20,154.50 -5.99,154.59 -5.90,154.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0033" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,140.80 -5.99,141.01 -6.20,141.10 -6.41,141.01 -6.50,140.80 -6.41,140.59 -6.20,140.50 -5.99,140.59 -5.90,140.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0034" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,126.80 -5.99,127.01 -6.20,127.10 -6.41,127.01 -6.50,126.80 -6.41,126.59 -6.20,126.50 -5.99,126.59 -5.90,126.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0014" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,179.13 -5.62,179.22 -5.70,179.25 -5.78,179.22 -5.82,179.13 -5.78,179.05 -5.70,179.01 -5.62,179.05 -5.58,179.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0015" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,147.13 -5.62,147.22 -5.70,147.25 -5.78,147.22 -5.82,147.13 -5.78,147.05 -5.70,147.01 -5.62,147.05 -5.58,147.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0035" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,217.20 6.41,217.41 6.20,217.50 5.99,217.41 5.90,217.20 5.99,216.99 6.20,216.90 6.41,216.99 6.50,217.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0036" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,231.20 6.41,231.41 6.20,231.50 5.99,231.41 5.90,231.20 5.99,230.99 6.20,230.90 6.41,230.99 6.50,231.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0037" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,245.20 6.41,245.41 6.20,245.50 5.99,245.41 5.90,245.20 5.99,244.99 6.20,244.90 6.41,244.99 6.50,245.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0038" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,259.20 6.41,259.41 6.20,259.50 5.99,259.41 5.90,259.20 5.99,258.99 6.20,258.90 6.41,258.99 6.50,259.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0039" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,273.20 6.41,273.41 6.20,273.50 5.99,273.41 5.90,273.20 5.99,272.99 6.20,272.90 6.41,272.99 6.50,273.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0040" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,287.20 6.41,287.41 6.20,287.50 5.99,287.41 5.90,287.20 5.99,286.99 6.20,286.90 6.41,286.99 6.50,287.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0041" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,301.20 6.41,301.41 6.20,301.50 5.99,301.41 5.90,301.20 5.99,300.99 6.20,300.90 6.41,300.99 6.50,301.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0016" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,220.87 5.78,220.95 5.70,220.99 5.62,220.95 5.58,220.87 5.62,220.78 5.70,220.75 5.78,220.78 5.82,220.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0017" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,252.87 5.78,252.95 5.70,252.99 5.62,252.95 5.58,252.87 5.62,252.78 5.70,252.75 5.78,252.78 5.82,252.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0018" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,284.87 5.78,284.95 5.70,284.99 5.62,284.95 5.58,284.87 5.62,284.78 5.70,284.75 5.78,284.78 5.82,284.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0042" type="tree" color="46,125,50" fill="1" layer="3" shape="17.50,193.80 17.41,194.01 17.20,194.10 16.99,194.01 16.90,193.80 16.99,193.59 17.20,193.50 17.41,193.59 17.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0043" type="tree" color="46,125,50" fill="1" layer="3" shape="31.50,193.80 31.41,194.01 31.20,194.10 30.99,194.01 30.90,193.80 30.99,193.59 31.20,193.50 31.41,193.59 31.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0044" type="tree" color="46,125,50" fill="1" layer="3" shape="45.50,193.80 45.41,194.01 45.20,194.10 44.99,194.01 44.90,193.80 44.99,193.59 45.20,193.50 45.41,193.59 45.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0045" type="tree" color="46,125,50" fill="1" layer="3" shape="59.50,193.80 59.41,194.01 59.20,194.10 58.99,194.01 58.90,193.80 58.99,193.59 59.20,193.50 59.41,193.59 59.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0046" type="tree" color="46,125,50" fill="1" layer="3" shape="73.50,193.80 73.41,194.01 73.20,194.10 72.99,194.01 72.90,193.80 72.99,193.59 73.20,193.50 73.41,193.59 73.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0019" type="pole" color="90,90,100" fill="1" layer="4" shape="20.99,194.30 20.95,194.38 20.87,194.42 20.78,194.38 20.75,194.30 20.78,194.22 20.87,194.18 20.95,194.22 20.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0020" type="pole" color="90,90,100" fill="1" layer="4" shape="52.99,194.30 52.95,194.38 52.87,194.42 52.78,194.38 52.75,194.30 52.78,194.22 52.87,194.18 52.95,194.22 52.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0021" type="pole" color="90,90,100" fill="1" layer="4" shape="84.99,194.30 84.95,194.38 84.87,194.42 84.78,194.38 84.75,194.30 84.78,194.22 84.87,194.18 84.95,194.22 84.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0047" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,307.80 -5.99,308.01 -6.20,308.10 -6.41,308.01 -6.50,307.80 -6.41,307.59 -6.20,307.50 -5.99,307.59 -5.90,307.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0048" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,293.80 -5.99,294.01 -6.20,294.10 -6.41,294.01 -6.50,293.80 -6.41,293.59 -6.20,293.50 -5.99,293.59 -5.90,293.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0049" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,279.80 -5.99,280.01 -6.20,280.10 -6.41,280.01 -6.50,279.80 -6.41,279.59 -6.20,279.50 -5.99,279.59 -5.90,279.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0050" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,265.80 -5.99,266.01 -6.20,266.10 -6.41,266.01 -6.50,265.80 -6.41,265.59 -6.20,265.50 -5.99,265.59 -5.90,265.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0051" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,251.80 -5.99,252.01 -6.20,252.10 -6.41,252.01 -6.50,251.80 -6.41,251.59 -6.20,251.50 -5.99,251.59 -5.90,251.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0052" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,237.80 -5.99,238.01 -6.20,238.10 -6.41,238.01 -6.50,237.80 -6.41,237.59 -6.20,237.50 -5.99,237.59 -5.90,237.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0053" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,223.80 -5.99,224.01 -6.20,224.10 -6.41,224.01 -6.50,223.80 -6.41,223.59 -6.20,223.50 -5.99,223.59 -5.90,223.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0022" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,304.13 -5.62,304.22 -5.70,304.25 -5.78,304.22 -5.82,304.13 -5.78,304.05 -5.70,304.01 -5.62,304.05 -5.58,304.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0023" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,272.13 -5.62,272.22 -5.70,272.25 -5.78,272.22 -5.82,272.13 -5.78,272.05 -5.70,272.01 -5.62,272.05 -5.58,272.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0024" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,240.13 -5.62,240.22 -5.70,240.25 -5.78,240.22 -5.82,240.13 -5.78,240.05 -5.70,240.01 -5.62,240.05 -5.58,240.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0054" type="tree" color="46,125,50" fill="1" layer="3" shape="12.50,313.80 12.41,314.01 12.20,314.10 11.99,314.01 11.90,313.80 11.99,313.59 12.20,313.50 12.41,313.59 12.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0055" type="tree" color="46,125,50" fill="1" layer="3" shape="26.50,313.80 26.41,314.01 26.20,314.10 25.99,314.01 25.90,313.80 25.99,313.59 26.20,313.50 26.41,313.59 26.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0056" type="tree" color="46,125,50" fill="1" layer="3" shape="40.50,313.80 40.41,314.01 40.20,314.10 39.99,314.01 39.90,313.80 39.99,313.59 40.20,313.50 40.41,313.59 40.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0057" type="tree" color="46,125,50" fill="1" layer="3" shape="54.50,313.80 54.41,314.01 54.20,314.10 53.99,314.01 53.90,313.80 53.99,313.59 54.20,313.50 54.41,313.59 54.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0058" type="tree" color="46,125,50" fill="1" layer="3" shape="68.50,313.80 68.41,314.01 68.20,314.10 67.99,314.01 67.90,313.80 67.99,313.59 68.20,313.50 68.41,313.59 68.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0059" type="tree" color="46,125,50" fill="1" layer="3" shape="82.50,313.80 82.41,314.01 82.20,314.10 81.99,314.01 81.90,313.80 81.99,313.59 82.20,313.50 82.41,313.59 82.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0025" type="pole" color="90,90,100" fill="1" layer="4" shape="15.99,314.30 15.95,314.38 15.87,314.42 15.78,314.38 15.75,314.30 15.78,314.22 15.87,314.18 15.95,314.22 15.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0026" type="pole" color="90,90,100" fill="1" layer="4" shape="47.99,314.30 47.95,314.38 47.87,314.42 47.78,314.38 47.75,314.30 47.78,314.22 47.87,314.18 47.95,314.22 47.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0027" type="pole" color="90,90,100" fill="1" layer="4" shape="79.99,314.30 79.95,314.38 79.87,314.42 79.78,314.38 79.75,314.30 79.78,314.22 79.87,314.18 79.95,314.22 79.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0060" type="tree" color="46,125,50" fill="1" layer="3" shape="83.10,6.20 83.01,6.41 82.80,6.50 82.59,6.41 82.50,6.20 82.59,5.99 82.80,5.90 83.01,5.99 83.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0061" type="tree" color="46,125,50" fill="1" layer="3" shape="69.10,6.20 69.01,6.41 68.80,6.50 68.59,6.41 68.50,6.20 68.59,5.99 68.80,5.90 69.01,5.99 69.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0062" type="tree" color="46,125,50" fill="1" layer="3" shape="55.10,6.20 55.01,6.41 54.80,6.50 54.59,6.41 54.50,6.20 54.59,5.99 54.80,5.90 55.01,5.99 55.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0063" type="tree" color="46,125,50" fill="1" layer="3" shape="41.10,6.20 41.01,6.41 40.80,6.50 40.59,6.41 40.50,6.20 40.59,5.99 40.80,5.90 41.01,5.99 41.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0064" type="tree" color="46,125,50" fill="1" layer="3" shape="27.10,6.20 27.01,6.41 26.80,6.50 26.59,6.41 26.50,6.20 26.59,5.99 26.80,5.90 27.01,5.99 27.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0065" type="tree" color="46,125,50" fill="1" layer="3" shape="13.10,6.20 13.01,6.41 12.80,6.50 12.59,6.41 12.50,6.20 12.59,5.99 12.80,5.90 13.01,5.99 13.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0028" type="pole" color="90,90,100" fill="1" layer="4" shape="79.25,5.70 79.22,5.78 79.13,5.82 79.05,5.78 79.01,5.70 79.05,5.62 79.13,5.58 79.22,5.62 79.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0029" type="pole" color="90,90,100" fill="1" layer="4" shape="47.25,5.70 47.22,5.78 47.13,5.82 47.05,5.78 47.01,5.70 47.05,5.62 47.13,5.58 47.22,5.62 47.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0030" type="pole" color="90,90,100" fill="1" layer="4" shape="15.25,5.70 15.22,5.78 15.13,5.82 15.05,5.78 15.01,5.70 15.05,5.62 15.13,5.58 15.22,5.62 15.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0066" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,17.20 106.41,17.41 106.20,17.50 105.99,17.41 105.90,17.20 105.99,16.99 106.20,16.90 106.41,16.99 106.50,17.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0067" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,31.20 106.41,31.41 106.20,31.50 105.99,31.41 105.90,31.20 105.99,30.99 106.20,30.90 106.41,30.99 106.50,31.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0068" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,45.20 106.41,45.41 106.20,45.50 105.99,45.41 105.90,45.20 105.99,44.99 106.20,44.90 106.41,44.99 106.50,45.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0069" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,59.20 106.41,59.41 106.20,59.50 105.99,59.41 105.90,59.20 105.99,58.99 106.20,58.90 106.41,58.99 106.50,59.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0070" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,73.20 106.41,73.41 106.20,73.50 105.99,73.41 105.90,73.20 105.99,72.99 106.20,72.90 106.41,72.99 106.50,73.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0071" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,87.20 106.41,87.41 106.20,87.50 105.99,87.41 105.90,87.20 105.99,86.99 106.20,86.90 106.41,86.99 106.50,87.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0031" type="pole" color="90,90,100" fill="1" layer="4" shape="105.82,20.87 105.78,20.95 105.70,20.99 105.62,20.95 105.58,20.87 105.62,20.78 105.70,20.75 105.78,20.78 105.82,20.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0032" type="pole" color="90,90,100" fill="1" layer="4" shape="105.82,52.87 105.78,52.95 105.70,52.99 105.62,52.95 105.58,52.87 105.62,52.78 105.70,52.75 105.78,52.78 105.82,52.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0033" type="pole" color="90,90,100" fill="1" layer="4" shape="105.82,84.87 105.78,84.95 105.70,84.99 105.62,84.95 105.58,84.87 105.62,84.78 105.70,84.75 105.78,84.78 105.82,84.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0072" type="tree" color="46,125,50" fill="1" layer="3" shape="117.50,-6.20 117.41,-5.99 117.20,-5.90 116.99,-5.99 116.90,-6.20 116.99,-6.41 117.20,-6.50 117.41,-6.41 117.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0073" type="tree" color="46,125,50" fill="1" layer="3" shape="131.50,-6.20 131.41,-5.99 131.20,-5.90 130.99,-5.99 130.90,-6.20 130.99,-6.41 131.20,-6.50 131.41,-6.41 131.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0074" type="tree" color="46,125,50" fill="1" layer="3" shape="145.50,-6.20 145.41,-5.99 145.20,-5.90 144.99,-5.99 144.90,-6.20 144.99,-6.41 145.20,-6.50 145.41,-6.41 145.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0075" type="tree" color="46,125,50" fill="1" layer="3" shape="159.50,-6.20 159.41,-5.99 159.20,-5.90 158.99,-5.99 158.90,-6.20 158.99,-6.41 159.20,-6.50 159.41,-6.41 159.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0076" type="tree" color="46,125,50" fill="1" layer="3" shape="173.50,-6.20 173.41,-5.99 173.20,-5.90 172.99,-5.99 172.90,-6.20 172.99,-6.41 173.20,-6.50 173.41,-6.41 173.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0077" type="tree" color="46,125,50" fill="1" layer="3" shape="187.50,-6.20 187.41,-5.99 187.20,-5.90 186.99,-5.99 186.90,-6.20 186.99,-6.41 187.20,-6.50 187.41,-6.41 187.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0078" type="tree" color="46,125,50" fill="1" layer="3" shape="201.50,-6.20 201.41,-5.99 201.20,-5.90 200.99,-5.99 200.90,-6.20 200.99,-6.41 201.20,-6.50 201.41,-6.41 201.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0034" type="pole" color="90,90,100" fill="1" layer="4" shape="120.99,-5.70 120.95,-5.62 120.87,-5.58 120.78,-5.62 120.75,-5.70 120.78,-5.78 120.87,-5.82 120.95,-5.78 120.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0035" type="pole" color="90,90,100" fill="1" layer="4" shape="152.99,-5.70 152.95,-5.62 152.87,-5.58 152.78,-5.62 152.75,-5.70 152.78,-5.78 152.87,-5.82 152.95,-5.78 152.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0036" type="pole" color="90,90,100" fill="1" layer="4" shape="184.99,-5.70 184.95,-5.62 184.87,-5.58 184.78,-5.62 184.75,-5.70 184.78,-5.78 184.87,-5.82 184.95,-5.78 184.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0079" type="tree" color="46,125,50" fill="1" layer="3" shape="83.10,116.20 83.01,116.41 82.80,116.50 82.59,116.41 82.50,116.20 82.59,115.99 82.80,115.90 83.01,115.99 83.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0080" type="tree" color="46,125,50" fill="1" layer="3" shape="69.10,116.20 69.01,116.41 68.80,116.50 68.59,116.41 68.50,116.20 68.59,115.99 68.80,115.90 69.01,115.99 69.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0081" type="tree" color="46,125,50" fill="1" layer="3" shape="55.10,116.20 55.01,116.41 54.80,116.50 54.59,116.41 54.50,116.20 54.59,115.99 54.80,115.90 55.01,115.99 55.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0082" type="tree" color="46,125,50" fill="1" layer="3" shape="41.10,116.20 41.01,116.41 40.80,116.50 40.59,116.41 40.50,116.20 40.59,115.99 40.80,115.90 41.01,115.99 41.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0083" type="tree" color="46,125,50" fill="1" layer="3" shape="27.10,116.20 27.01,116.41 26.80,116.50 26.59,116.41 26.50,116.20 26.59,115.99 26.80,115.90 27.01,115.99 27.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0037" type="pole" color="90,90,100" fill="1" layer="4" shape="79.25,115.70 79.22,115.78 79.13,115.82 79.05,115.78 79.01,115.70 79.05,115.62 79.13,115.58 79.22,115.62 79.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0038" type="pole" color="90,90,100" fill="1" layer="4" shape="47.25,115.70 47.22,115.78 47.13,115.82 47.05,115.78 47.01,115.70 47.05,115.62 47.13,115.58 47.22,115.62 47.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0039" type="pole" color="90,90,100" fill="1" layer="4" shape="15.25,115.70 15.22,115.78 15.13,115.82 15.05,115.78 15.01,115.70 15.05,115.62 15.13,115.58 15.22,115.62 15.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0084" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,92.80 94.01,93.01 93.80,93.10 93.59,93.01 93.50,92.80 93.59,92.59 93.80,92.50 94.01,92.59 94.10,92.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0085" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,78.80 94.01,79.01 93.80,79.10 93.59,79.01 93.50,78.80 93.59,78.59 93.80,78.50 94.01,78.59 94.10,78.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0086" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,64.80 94.01,65.01 93.80,65.10 93.59,65.01 93.50,64.80 93.59,64.59 93.80,64.50 94.01,64.59 94.10,64.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0087" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,50.80 94.01,51.01 93.80,51.10 93.59,51.01 93.50,50.80 93.59,50.59 93.80,50.50 94.01,50.59 94.10,50.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0088" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,36.80 94.01,37.01 93.80,37.10 93.59,37.01 93.50,36.80 93.59,36.59 93.80,36.50 94.01,36.59 94.10,36.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0089" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,22.80 94.01,23.01 93.80,23.10 93.59,23.01 93.50,22.80 93.59,22.59 93.80,22.50 94.01,22.59 94.10,22.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0040" type="pole" color="90,90,100" fill="1" layer="4" shape="94.42,89.13 94.38,89.22 94.30,89.25 94.22,89.22 94.18,89.13 94.22,89.05 94.30,89.01 94.38,89.05 94.42,89.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0041" type="pole" color="90,90,100" fill="1" layer="4" shape="94.42,57.13 94.38,57.22 94.30,57.25 94.22,57.22 94.18,57.13 94.22,57.05 94.30,57.01 94.38,57.05 94.42,57.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0042" type="pole" color="90,90,100" fill="1" layer="4" shape="94.42,25.13 94.38,25.22 94.30,25.25 94.22,25.22 94.18,25.13 94.22,25.05 94.30,25.01 94.38,25.05 94.42,25.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0090" type="tree" color="46,125,50" fill="1" layer="3" shape="117.50,103.80 117.41,104.01 117.20,104.10 116.99,104.01 116.90,103.80 116.99,103.59 117.20,103.50 117.41,103.59 117.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0091" type="tree" color="46,125,50" fill="1" layer="3" shape="131.50,103.80 131.41,104.01 131.20,104.10 130.99,104.01 130.90,103.80 130.99,103.59 131.20,103.50 131.41,103.59 131.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0092" type="tree" color="46,125,50" fill="1" layer="3" shape="145.50,103.80 145.41,104.01 145.20,104.10 144.99,104.01 144.90,103.80 144.99,103.59 145.20,103.50 145.41,103.59 145.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0093" type="tree" color="46,125,50" fill="1" layer="3" shape="159.50,103.80 159.41,104.01 159.20,104.10 158.99,104.01 158.90,103.80 158.99,103.59 159.20,103.50 159.41,103.59 159.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0094" type="tree" color="46,125,50" fill="1" layer="3" shape="173.50,103.80 173.41,104.01 173.20,104.10 172.99,104.01 172.90,103.80 172.99,103.59 173.20,103.50 173.41,103.59 173.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0095" type="tree" color="46,125,50" fill="1" layer="3" shape="187.50,103.80 187.41,104.01 187.20,104.10 186.99,104.01 186.90,103.80 186.99,103.59 187.20,103.50 187.41,103.59 187.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0043" type="pole" color="90,90,100" fill="1" layer="4" shape="120.99,104.30 120.95,104.38 120.87,104.42 120.78,104.38 120.75,104.30 120.78,104.22 120.87,104.18 120.95,104.22 120.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0044" type="pole" color="90,90,100" fill="1" layer="4" shape="152.99,104.30 152.95,104.38 152.87,104.42 152.78,104.38 152.75,104.30 152.78,104.22 152.87,104.18 152.95,104.22 152.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0045" type="pole" color="90,90,100" fill="1" layer="4" shape="184.99,104.30 184.95,104.38 184.87,104.42 184.78,104.38 184.75,104.30 184.78,104.22 184.87,104.18 184.95,104.22 184.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0096" type="tree" color="46,125,50" fill="1" layer="3" shape="83.10,206.20 83.01,206.41 82.80,206.50 82.59,206.41 82.50,206.20 82.59,205.99 82.80,205.90 83.01,205.99 83.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0097" type="tree" color="46,125,50" fill="1" layer="3" shape="69.10,206.20 69.01,206.41 68.80,206.50 68.59,206.41 68.50,206.20 68.59,205.99 68.80,205.90 69.01,205.99 69.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0098" type="tree" color="46,125,50" fill="1" layer="3" shape="55.10,206.20 55.01,206.41 54.80,206.50 54.59,206.41 54.50,206.20 54.59,205.99 54.80,205.90 55.01,205.99 55.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0099" type="tree" color="46,125,50" fill="1" layer="3" shape="41.10,206.20 41.01,206.41 40.80,206.50 40.59,206.41 40.50,206.20 40.59,205.99 40.80,205.90 41.01,205.99 41.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0100" type="tree" color="46,125,50" fill="1" layer="3" shape="27.10,206.20 27.01,206.41 26.80,206.50 26.59,206.41 26.50,206.20 26.59,205.99 26.80,205.90 27.01,205.99 27.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0046" type="pole" color="90,90,100" fill="1" layer="4" shape="79.25,205.70 79.22,205.78 79.13,205.82 79.05,205.78 79.01,205.70 79.05,205.62 79.13,205.58 79.22,205.62 79.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0047" type="pole" color="90,90,100" fill="1" layer="4" shape="47.25,205.70 47.22,205.78 47.13,205.82 47.05,205.78 47.01,205.70 47.05,205.62 47.13,205.58 47.22,205.62 47.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0048" type="pole" color="90,90,100" fill="1" layer="4" shape="15.25,205.70 15.22,205.78 15.13,205.82 15.05,205.78 15.01,205.70 15.05,205.62 15.13,205.58 15.22,205.62 15.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0101" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,217.20 106.41,217.41 106.20,217.50 105.99,217.41 105.90,217.20 105.99,216.99 106.20,216.90 106.41,216.99 106.50,217.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0102" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,231.20 106.41,231.41 106.20,231.50 105.99,231.41 105.90,231.20 105.99,230.99 106.20,230.90 106.41,230.99 106.50,231.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0103" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,245.20 106.41,245.41 106.20,245.50 105.99,245.41 105.90,245.20 105.99,244.99 106.20,244.90 106.41,244.99 106.50,245.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0104" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,259.20 106.41,259.41 106.20,259.50 105.99,259.41 105.90,259.20 105.99,258.99 106.20,258.90 106.41,258.99 106.50,259.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0105" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,273.20 106.41,273.41 106.20,273.50 105.99,273.41 105.90,273.20 105.99,272.99 106.20,272.90 106.41,272.99 106.50,273.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0106" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,287.20 106.41,287.41 106.20,287.50 105.99,287.41 105.90,287.20 105.99,286.99 106.20,286.90 106.41,286.99 106.50,287.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0107" type="tree" color="46,125,50" fill="1" layer="3" shape="106.50,301.20 106.41,301.41 106.20,301.50 105.99,301.41 105.90,301.20 105.99,300.99 106.20,300.90 106.41,300.99 106.50,301.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0049" type="pole" color="90,90,100" fill="1" layer="4" shape="105.82,220.87 105.78,220.95 105.70,220.99 105.62,220.95 105.58,220.87 105.62,220.78 105.70,220.75 105.78,220.78 105.82,220.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0050" type="pole" color="90,90,100" fill="1" layer="4" shape="105.82,252.87 105.78,252.95 105.70,252.99 105.62,252.95 105.58,252.87 105.62,252.78 105.70,252.75 105.78,252.78 105.82,252.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0051" type="pole" color="90,90,100" fill="1" layer="4" shape="105.82,284.87 105.78,284.95 105.70,284.99 105.62,284.95 105.58,284.87 105.62,284.78 105.70,284.75 105.78,284.78 105.82,284.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0108" type="tree" color="46,125,50" fill="1" layer="3" shape="117.50,193.80 117.41,194.01 117.20,194.10 116.99,194.01 116.90,193.80 116.99,193.59 117.20,193.50 117.41,193.59 117.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0109" type="tree" color="46,125,50" fill="1" layer="3" shape="131.50,193.80 131.41,194.01 131.20,194.10 130.99,194.01 130.90,193.80 130.99,193.59 131.20,193.50 131.41,193.59 131.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0110" type="tree" color="46,125,50" fill="1" layer="3" shape="145.50,193.80 145.41,194.01 145.20,194.10 144.99,194.01 144.90,193.80 144.99,193.59 145.20,193.50 145.41,193.59 145.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0111" type="tree" color="46,125,50" fill="1" layer="3" shape="159.50,193.80 159.41,194.01 159.20,194.10 158.99,194.01 158.90,193.80 158.99,193.59 159.20,193.50 159.41,193.59 159.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0112" type="tree" color="46,125,50" fill="1" layer="3" shape="173.50,193.80 173.41,194.01 173.20,194.10 172.99,194.01 172.90,193.80 172.99,193.59 173.20,193.50 173.41,193.59 173.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0113" type="tree" color="46,125,50" fill="1" layer="3" shape="187.50,193.80 187.41,194.01 187.20,194.10 186.99,194.01 186.90,193.80 186.99,193.59 187.20,193.50 187.41,193.59 187.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0052" type="pole" color="90,90,100" fill="1" layer="4" shape="120.99,194.30 120.95,194.38 120.87,194.42 120.78,194.38 120.75,194.30 120.78,194.22 120.87,194.18 120.95,194.22 120.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0053" type="pole" color="90,90,100" fill="1" layer="4" shape="152.99,194.30 152.95,194.38 152.87,194.42 152.78,194.38 152.75,194.30 152.78,194.22 152.87,194.18 152.95,194.22 152.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0054" type="pole" color="90,90,100" fill="1" layer="4" shape="184.99,194.30 184.95,194.38 184.87,194.42 184.78,194.38 184.75,194.30 184.78,194.22 184.87,194.18 184.95,194.22 184.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0114" type="tree" color="46,125,50" fill="1" layer="3" shape="83.10,326.20 83.01,326.41 82.80,326.50 82.59,326.41 82.50,326.20 82.59,325.99 82.80,325.90 83.01,325.99 83.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0115" type="tree" color="46,125,50" fill="1" layer="3" shape="69.10,326.20 69.01,326.41 68.80,326.50 68.59,326.41 68.50,326.20 68.59,325.99 68.80,325.90 69.01,325.99 69.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0116" type="tree" color="46,125,50" fill="1" layer="3" shape="55.10,326.20 55.01,326.41 54.80,326.50 54.59,326.41 54.50,326.20 54.59,325.99 54.80,325.90 55.01,325.99 55.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0117" type="tree" color="46,125,50" fill="1" layer="3" shape="41.10,326.20 41.01,326.41 40.80,326.50 40.59,326.41 40.50,326.20 40.59,325.99 40.80,325.90 41.01,325.99 41.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0118" type="tree" color="46,125,50" fill="1" layer="3" shape="27.10,326.20 27.01,326.41 26.80,326.50 26.59,326.41 26.50,326.20 26.59,325.99 26.80,325.90 27.01,325.99 27.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0119" type="tree" color="46,125,50" fill="1" layer="3" shape="13.10,326.20 13.01,326.41 12.80,326.50 12.59,326.41 12.50,326.20 12.59,325.99 12.80,325.90 13.01,325.99 13.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0055" type="pole" color="90,90,100" fill="1" layer="4" shape="79.25,325.70 79.22,325.78 79.13,325.82 79.05,325.78 79.01,325.70 79.05,325.62 79.13,325.58 79.22,325.62 79.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0056" type="pole" color="90,90,100" fill="1" layer="4" shape="47.25,325.70 47.22,325.78 47.13,325.82 47.05,325.78 47.01,325.70 47.05,325.62 47.13,325.58 47.22,325.62 47.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0057" type="pole" color="90,90,100" fill="1" layer="4" shape="15.25,325.70 15.22,325.78 15.13,325.82 15.05,325.78 15.01,325.70 15.05,325.62 15.13,325.58 15.22,325.62 15.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0120" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,302.80 94.01,303.01 93.80,303.10 93.59,303.01 93.50,302.80 93.59,302.59 93.80,302.50 94.01,302.59 94.10,302.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0121" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,288.80 94.01,289.01 93.80,289.10 93.59,289.01 93.50,288.80 93.59,288.59 93.80,288.50 94.01,288.59 94.10,288.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0122" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,274.80 94.01,275.01 93.80,275.10 93.59,275.01 93.50,274.80 93.59,274.59 93.80,274.50 94.01,274.59 94.10,274.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0123" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,260.80 94.01,261.01 93.80,261.10 93.59,261.01 93.50,260.80 93.59,260.59 93.80,260.50 94.01,260.59 94.10,260.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0124" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,246.80 94.01,247.01 93.80,247.10 93.59,247.01 93.50,246.80 93.59,246.59 93.80,246.50 94.01,246.59 94.10,246.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0125" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,232.80 94.01,233.01 93.80,233.10 93.59,233.01 93.50,232.80 93.59,232.59 93.80,232.50 94.01,232.59 94.10,232.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0126" type="tree" color="46,125,50" fill="1" layer="3" shape="94.10,218.80 94.01,219.01 93.80,219.10 93.59,219.01 93.50,218.80 93.59,218.59 93.80,218.50 94.01,218.59 94.10,218.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0058" type="pole" color="90,90,100" fill="1" layer="4" shape="94.42,299.13 94.38,299.22 94.30,299.25 94.22,299.22 94.18,299.13 94.22,299.05 94.30,299.01 94.38,299.05 94.42,299.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0059" type="pole" color="90,90,100" fill="1" layer="4" shape="94.42,267.13 94.38,267.22 94.30,267.25 94.22,267.22 94.18,267.13 94.22,267.05 94.30,267.01 94.38,267.05 94.42,267.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0060" type="pole" color="90,90,100" fill="1" layer="4" shape="94.42,235.13 94.38,235.22 94.30,235.25 94.22,235.22 94.18,235.13 94.22,235.05 94.30,235.01 94.38,235.05 94.42,235.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0127" type="tree" color="46,125,50" fill="1" layer="3" shape="117.50,313.80 117.41,314.01 117.20,314.10 116.99,314.01 116.90,313.80 116.99,313.59 117.20,313.50 117.41,313.59 117.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0128" type="tree" color="46,125,50" fill="1" layer="3" shape="131.50,313.80 131.41,314.01 131.20,314.10 130.99,314.01 130.90,313.80 130.99,313.59 131.20,313.50 131.41,313.59 131.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0129" type="tree" color="46,125,50" fill="1" layer="3" shape="145.50,313.80 145.41,314.01 145.20,314.10 144.99,314.01 144.90,313.80 144.99,313.59 145.20,313.50 145.41,313.59 145.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0130" type="tree" color="46,125,50" fill="1" layer="3" shape="159.50,313.80 159.41,314.01 159.20,314.10 158.99,314.01 158.90,313.80 158.99,313.59 159.20,313.50 159.41,313.59 159.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0131" type="tree" color="46,125,50" fill="1" layer="3" shape="173.50,313.80 173.41,314.01 173.20,314.10 172.99,314.01 172.90,313.80 172.99,313.59 173.20,313.50 173.41,313.59 173.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0132" type="tree" color="46,125,50" fill="1" layer="3" shape="187.50,313.80 187.41,314.01 187.20,314.10 186.99,314.01 186.90,313.80 186.99,313.59 187.20,313.50 187.41,313.59 187.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0133" type="tree" color="46,125,50" fill="1" layer="3" shape="201.50,313.80 201.41,314.01 201.20,314.10 200.99,314.01 200.90,313.80 200.99,313.59 201.20,313.50 201.41,313.59 201.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0061" type="pole" color="90,90,100" fill="1" layer="4" shape="120.99,314.30 120.95,314.38 120.87,314.42 120.78,314.38 120.75,314.30 120.78,314.22 120.87,314.18 120.95,314.22 120.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0062" type="pole" color="90,90,100" fill="1" layer="4" shape="152.99,314.30 152.95,314.38 152.87,314.42 152.78,314.38 152.75,314.30 152.78,314.22 152.87,314.18 152.95,314.22 152.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0063" type="pole" color="90,90,100" fill="1" layer="4" shape="184.99,314.30 184.95,314.38 184.87,314.42 184.78,314.38 184.75,314.30 184.78,314.22 184.87,314.18 184.95,314.22 184.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0134" type="tree" color="46,125,50" fill="1" layer="3" shape="201.30,6.20 201.21,6.41 201.00,6.50 200.79,6.41 200.70,6.20 200.79,5.99 201.00,5.90 201.21,5.99 201.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0135" type="tree" color="46,125,50" fill="1" layer="3" shape="187.30,6.20 187.21,6.41 187.00,6.50 186.79,6.41 186.70,6.20 186.79,5.99 187.00,5.90 187.21,5.99 187.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0136" type="tree" color="46,125,50" fill="1" layer="3" shape="173.30,6.20 173.21,6.41 173.00,6.50 172.79,6.41 172.70,6.20 172.79,5.99 173.00,5.90 173.21,5.99 173.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0137" type="tree" color="46,125,50" fill="1" layer="3" shape="159.30,6.20 159.21,6.41 159.00,6.50 158.79,6.41 158.70,6.20 158.79,5.99 159.00,5.90 159.21,5.99 159.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0138" type="tree" color="46,125,50" fill="1" layer="3" shape="145.30,6.20 145.21,6.41 145.00,6.50 144.79,6.41 144.70,6.20 144.79,5.99 145.00,5.90 145.21,5.99 145.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0139" type="tree" color="46,125,50" fill="1" layer="3" shape="131.30,6.20 131.21,6.41 131.00,6.50 130.79,6.41 130.70,6.20 130.79,5.99 131.00,5.90 131.21,5.99 131.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0140" type="tree" color="46,125,50" fill="1" layer="3" shape="117.30,6.20 117.21,6.41 117.00,6.50 116.79,6.41 116.70,6.20 116.79,5.99 117.00,5.90 117.21,5.99 117.30,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0064" type="pole" color="90,90,100" fill="1" layer="4" shape="197.45,5.70 197.42,5.78 197.33,5.82 197.25,5.78 197.21,5.70 197.25,5.62 197.33,5.58 197.42,5.62 197.45,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0065" type="pole" color="90,90,100" fill="1" layer="4" shape="165.45,5.70 165.42,5.78 165.33,5.82 165.25,5.78 165.21,5.70 165.25,5.62 165.33,5.58 165.42,5.62 165.45,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0066" type="pole" color="90,90,100" fill="1" layer="4" shape="133.45,5.70 133.42,5.78 133.33,5.82 133.25,5.78 133.21,5.70 133.25,5.62 133.33,5.58 133.42,5.62 133.45,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0141" type="tree" color="46,125,50" fill="1" layer="3" shape="219.30,-6.20 219.21,-5.99 219.00,-5.90 218.79,-5.99 218.70,-6.20 218.79,-6.41 219.00,-6.50 219.21,-6.41 219.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0142" type="tree" color="46,125,50" fill="1" layer="3" shape="233.30,-6.20 233.21,-5.99 233.00,-5.90 232.79,-5.99 232.70,-6.20 232.79,-6.41 233.00,-6.50 233.21,-6.41 233.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0143" type="tree" color="46,125,50" fill="1" layer="3" shape="247.30,-6.20 247.21,-5.99 247.00,-5.90 246.79,-5.99 246.70,-6.20 246.79,-6.41 247.00,-6.50 247.21,-6.41 247.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0144" type="tree" color="46,125,50" fill="1" layer="3" shape="261.30,-6.20 261.21,-5.99 261.00,-5.90 260.79,-5.99 260.70,-6.20 260.79,-6.41 261.00,-6.50 261.21,-6.41 261.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0145" type="tree" color="46,125,50" fill="1" layer="3" shape="275.30,-6.20 275.21,-5.99 275.00,-5.90 274.79,-5.99 274.70,-6.20 274.79,-6.41 275.00,-6.50 275.21,-6.41 275.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0146" type="tree" color="46,125,50" fill="1" layer="3" shape="289.30,-6.20 289.21,-5.99 289.00,-5.90 288.79,-5.99 288.70,-6.20 288.79,-6.41 289.00,-6.50 289.21,-6.41 289.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0147" type="tree" color="46,125,50" fill="1" layer="3" shape="303.30,-6.20 303.21,-5.99 303.00,-5.90 302.79,-5.99 302.70,-6.20 302.79,-6.41 303.00,-6.50 303.21,-6.41 303.30,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0067" type="pole" color="90,90,100" fill="1" layer="4" shape="222.79,-5.70 222.75,-5.62 222.67,-5.58 222.58,-5.62 222.55,-5.70 222.58,-5.78 222.67,-5.82 222.75,-5.78 222.79,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0068" type="pole" color="90,90,100" fill="1" layer="4" shape="254.79,-5.70 254.75,-5.62 254.67,-5.58 254.58,-5.62 254.55,-5.70 254.58,-5.78 254.67,-5.82 254.75,-5.78 254.79,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0069" type="pole" color="90,90,100" fill="1" layer="4" shape="286.79,-5.70 286.75,-5.62 286.67,-5.58 286.58,-5.62 286.55,-5.70 286.58,-5.78 286.67,-5.82 286.75,-5.78 286.79,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0148" type="tree" color="46,125,50" fill="1" layer="3" shape="193.10,116.20 193.01,116.41 192.80,116.50 192.59,116.41 192.50,116.20 192.59,115.99 192.80,115.90 193.01,115.99 193.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0149" type="tree" color="46,125,50" fill="1" layer="3" shape="179.10,116.20 179.01,116.41 178.80,116.50 178.59,116.41 178.50,116.20 178.59,115.99 178.80,115.90 179.01,115.99 179.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0150" type="tree" color="46,125,50" fill="1" layer="3" shape="165.10,116.20 165.01,116.41 164.80,116.50 164.59,116.41 164.50,116.20 164.59,115.99 164.80,115.90 165.01,115.99 165.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0151" type="tree" color="46,125,50" fill="1" layer="3" shape="151.10,116.20 151.01,116.41 150.80,116.50 150.59,116.41 150.50,116.20 150.59,115.99 150.80,115.90 151.01,115.99 151.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0152" type="tree" color="46,125,50" fill="1" layer="3" shape="137.10,116.20 137.01,116.41 136.80,116.50 136.59,116.41 136.50,116.20 136.59,115.99 136.80,115.90 137.01,115.99 137.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0153" type="tree" color="46,125,50" fill="1" layer="3" shape="123.10,116.20 123.01,116.41 122.80,116.50 122.59,116.41 122.50,116.20 122.59,115.99 122.80,115.90 123.01,115.99 123.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0070" type="pole" color="90,90,100" fill="1" layer="4" shape="189.25,115.70 189.22,115.78 189.13,115.82 189.05,115.78 189.01,115.70 189.05,115.62 189.13,115.58 189.22,115.62 189.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0071" type="pole" color="90,90,100" fill="1" layer="4" shape="157.25,115.70 157.22,115.78 157.13,115.82 157.05,115.78 157.01,115.70 157.05,115.62 157.13,115.58 157.22,115.62 157.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0072" type="pole" color="90,90,100" fill="1" layer="4" shape="125.25,115.70 125.22,115.78 125.13,115.82 125.05,115.78 125.01,115.70 125.05,115.62 125.13,115.58 125.22,115.62 125.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0154" type="tree" color="46,125,50" fill="1" layer="3" shape="216.50,127.20 216.41,127.41 216.20,127.50 215.99,127.41 215.90,127.20 215.99,126.99 216.20,126.90 216.41,126.99 216.50,127.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0155" type="tree" color="46,125,50" fill="1" layer="3" shape="216.50,141.20 216.41,141.41 216.20,141.50 215.99,141.41 215.90,141.20 215.99,140.99 216.20,140.90 216.41,140.99 216.50,141.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0156" type="tree" color="46,125,50" fill="1" layer="3" shape="216.50,155.20 216.41,155.41 216.20,155.50 215.99,155.41 215.90,155.20 215.99,154.99 216.20,154.90 216.41,154.99 216.50,155.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0157" type="tree" color="46,125,50" fill="1" layer="3" shape="216.50,169.20 216.41,169.41 216.20,169.50 215.99,169.41 215.90,169.20 215.99,168.99 216.20,168.90 216.41,168.99 216.50,169.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0158" type="tree" color="46,125,50" fill="1" layer="3" shape="216.50,183.20 216.41,183.41 216.20,183.50 215.99,183.41 215.90,183.20 215.99,182.99 216.20,182.90 216.41,182.99 216.50,183.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0073" type="pole" color="90,90,100" fill="1" layer="4" shape="215.82,130.87 215.78,130.95 215.70,130.99 215.62,130.95 215.58,130.87 215.62,130.78 215.70,130.75 215.78,130.78 215.82,130.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0074" type="pole" color="90,90,100" fill="1" layer="4" shape="215.82,162.87 215.78,162.95 215.70,162.99 215.62,162.95 215.58,162.87 215.62,162.78 215.70,162.75 215.78,162.78 215.82,162.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0159" type="tree" color="46,125,50" fill="1" layer="3" shape="227.50,103.80 227.41,104.01 227.20,104.10 226.99,104.01 226.90,103.80 226.99,103.59 227.20,103.50 227.41,103.59 227.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0160" type="tree" color="46,125,50" fill="1" layer="3" shape="241.50,103.80 241.41,104.01 241.20,104.10 240.99,104.01 240.90,103.80 240.99,103.59 241.20,103.50 241.41,103.59 241.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0161" type="tree" color="46,125,50" fill="1" layer="3" shape="255.50,103.80 255.41,104.01 255.20,104.10 254.99,104.01 254.90,103.80 254.99,103.59 255.20,103.50 255.41,103.59 255.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0162" type="tree" color="46,125,50" fill="1" layer="3" shape="269.50,103.80 269.41,104.01 269.20,104.10 268.99,104.01 268.90,103.80 268.99,103.59 269.20,103.50 269.41,103.59 269.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0163" type="tree" color="46,125,50" fill="1" layer="3" shape="283.50,103.80 283.41,104.01 283.20,104.10 282.99,104.01 282.90,103.80 282.99,103.59 283.20,103.50 283.41,103.59 283.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0164" type="tree" color="46,125,50" fill="1" layer="3" shape="297.50,103.80 297.41,104.01 297.20,104.10 296.99,104.01 296.90,103.80 296.99,103.59 297.20,103.50 297.41,103.59 297.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0075" type="pole" color="90,90,100" fill="1" layer="4" shape="230.99,104.30 230.95,104.38 230.87,104.42 230.78,104.38 230.75,104.30 230.78,104.22 230.87,104.18 230.95,104.22 230.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0076" type="pole" color="90,90,100" fill="1" layer="4" shape="262.99,104.30 262.95,104.38 262.87,104.42 262.78,104.38 262.75,104.30 262.78,104.22 262.87,104.18 262.95,104.22 262.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0077" type="pole" color="90,90,100" fill="1" layer="4" shape="294.99,104.30 294.95,104.38 294.87,104.42 294.78,104.38 294.75,104.30 294.78,104.22 294.87,104.18 294.95,104.22 294.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0165" type="tree" color="46,125,50" fill="1" layer="3" shape="193.10,206.20 193.01,206.41 192.80,206.50 192.59,206.41 192.50,206.20 192.59,205.99 192.80,205.90 193.01,205.99 193.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0166" type="tree" color="46,125,50" fill="1" layer="3" shape="179.10,206.20 179.01,206.41 178.80,206.50 178.59,206.41 178.50,206.20 178.59,205.99 178.80,205.90 179.01,205.99 179.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0167" type="tree" color="46,125,50" fill="1" layer="3" shape="165.10,206.20 165.01,206.41 164.80,206.50 164.59,206.41 164.50,206.20 164.59,205.99 164.80,205.90 165.01,205.99 165.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0168" type="tree" color="46,125,50" fill="1" layer="3" shape="151.10,206.20 151.01,206.41 150.80,206.50 150.59,206.41 150.50,206.20 150.59,205.99 150.80,205.90 151.01,205.99 151.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0169" type="tree" color="46,125,50" fill="1" layer="3" shape="137.10,206.20 137.01,206.41 136.80,206.50 136.59,206.41 136.50,206.20 136.59,205.99 136.80,205.90 137.01,205.99 137.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0170" type="tree" color="46,125,50" fill="1" layer="3" shape="123.10,206.20 123.01,206.41 122.80,206.50 122.59,206.41 122.50,206.20 122.59,205.99 122.80,205.90 123.01,205.99 123.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0078" type="pole" color="90,90,100" fill="1" layer="4" shape="189.25,205.70 189.22,205.78 189.13,205.82 189.05,205.78 189.01,205.70 189.05,205.62 189.13,205.58 189.22,205.62 189.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0079" type="pole" color="90,90,100" fill="1" layer="4" shape="157.25,205.70 157.22,205.78 157.13,205.82 157.05,205.78 157.01,205.70 157.05,205.62 157.13,205.58 157.22,205.62 157.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0080" type="pole" color="90,90,100" fill="1" layer="4" shape="125.25,205.70 125.22,205.78 125.13,205.82 125.05,205.78 125.01,205.70 125.05,205.62 125.13,205.58 125.22,205.62 125.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0171" type="tree" color="46,125,50" fill="1" layer="3" shape="204.10,182.80 204.01,183.01 203.80,183.10 203.59,183.01 203.50,182.80 203.59,182.59 203.80,182.50 204.01,182.59 204.10,182.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0172" type="tree" color="46,125,50" fill="1" layer="3" shape="204.10,168.80 204.01,169.01 203.80,169.10 203.59,169.01 203.50,168.80 203.59,168.59 203.80,168.50 204.01,168.59 204.10,168.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0173" type="tree" color="46,125,50" fill="1" layer="3" shape="204.10,154.80 204.01,155.01 203.80,155.10 203.59,155.01 203.50,154.80 203.59,154.59 203.80,154.50 204.01,154.59 204.10,154.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0174" type="tree" color="46,125,50" fill="1" layer="3" shape="204.10,140.80 204.01,141.01 203.80,141.10 203.59,141.01 203.50,140.80 203.59,140.59 203.80,140.50 204.01,140.59 204.10,140.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0175" type="tree" color="46,125,50" fill="1" layer="3" shape="204.10,126.80 204.01,127.01 203.80,127.10 203.59,127.01 203.50,126.80 203.59,126.59 203.80,126.50 204.01,126.59 204.10,126.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0081" type="pole" color="90,90,100" fill="1" layer="4" shape="204.42,179.13 204.38,179.22 204.30,179.25 204.22,179.22 204.18,179.13 204.22,179.05 204.30,179.01 204.38,179.05 204.42,179.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0082" type="pole" color="90,90,100" fill="1" layer="4" shape="204.42,147.13 204.38,147.22 204.30,147.25 204.22,147.22 204.18,147.13 204.22,147.05 204.30,147.01 204.38,147.05 204.42,147.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0176" type="tree" color="46,125,50" fill="1" layer="3" shape="227.50,193.80 227.41,194.01 227.20,194.10 226.99,194.01 226.90,193.80 226.99,193.59 227.20,193.50 227.41,193.59 227.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0177" type="tree" color="46,125,50" fill="1" layer="3" shape="241.50,193.80 241.41,194.01 241.20,194.10 240.99,194.01 240.90,193.80 240.99,193.59 241.20,193.50 241.41,193.59 241.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0178" type="tree" color="46,125,50" fill="1" layer="3" shape="255.50,193.80 255.41,194.01 255.20,194.10 254.99,194.01 254.90,193.80 254.99,193.59 255.20,193.50 255.41,193.59 255.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0179" type="tree" color="46,125,50" fill="1" layer="3" shape="269.50,193.80 269.41,194.01 269.20,194.10 268.99,194.01 268.90,193.80 268.99,193.59 269.20,193.50 269.41,193.59 269.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0180" type="tree" color="46,125,50" fill="1" layer="3" shape="283.50,193.80 283.41,194.01 283.20,194.10 282.99,194.01 282.90,193.80 282.99,193.59 283.20,193.50 283.41,193.59 283.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0181" type="tree" color="46,125,50" fill="1" layer="3" shape="297.50,193.80 297.41,194.01 297.20,194.10 296.99,194.01 296.90,193.80 296.99,193.59 297.20,193.50 297.41,193.59 297.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0083" type="pole" color="90,90,100" fill="1" layer="4" shape="230.99,194.30 230.95,194.38 230.87,194.42 230.78,194.38 230.75,194.30 230.78,194.22 230.87,194.18 230.95,194.22 230.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0084" type="pole" color="90,90,100" fill="1" layer="4" shape="262.99,194.30 262.95,194.38 262.87,194.42 262.78,194.38 262.75,194.30 262.78,194.22 262.87,194.18 262.95,194.22 262.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0085" type="pole" color="90,90,100" fill="1" layer="4" shape="294.99,194.30 294.95,194.38 294.87,194.42 294.78,194.38 294.75,194.30 294.78,194.22 294.87,194.18 294.95,194.22 294.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0182" type="tree" color="46,125,50" fill="1" layer="3" shape="201.30,326.20 201.21,326.41 201.00,326.50 200.79,326.41 200.70,326.20 200.79,325.99 201.00,325.90 201.21,325.99 201.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0183" type="tree" color="46,125,50" fill="1" layer="3" shape="187.30,326.20 187.21,326.41 187.00,326.50 186.79,326.41 186.70,326.20 186.79,325.99 187.00,325.90 187.21,325.99 187.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0184" type="tree" color="46,125,50" fill="1" layer="3" shape="173.30,326.20 173.21,326.41 173.00,326.50 172.79,326.41 172.70,326.20 172.79,325.99 173.00,325.90 173.21,325.99 173.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0185" type="tree" color="46,125,50" fill="1" layer="3" shape="159.30,326.20 159.21,326.41 159.00,326.50 158.79,326.41 158.70,326.20 158.79,325.99 159.00,325.90 159.21,325.99 159.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0186" type="tree" color="46,125,50" fill="1" layer="3" shape="145.30,326.20 145.21,326.41 145.00,326.50 144.79,326.41 144.70,326.20 144.79,325.99 145.00,325.90 145.21,325.99 145.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0187" type="tree" color="46,125,50" fill="1" layer="3" shape="131.30,326.20 131.21,326.41 131.00,326.50 130.79,326.41 130.70,326.20 130.79,325.99 131.00,325.90 131.21,325.99 131.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0188" type="tree" color="46,125,50" fill="1" layer="3" shape="117.30,326.20 117.21,326.41 117.00,326.50 116.79,326.41 116.70,326.20 116.79,325.99 117.00,325.90 117.21,325.99 117.30,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0086" type="pole" color="90,90,100" fill="1" layer="4" shape="197.45,325.70 197.42,325.78 197.33,325.82 197.25,325.78 197.21,325.70 197.25,325.62 197.33,325.58 197.42,325.62 197.45,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0087" type="pole" color="90,90,100" fill="1" layer="4" shape="165.45,325.70 165.42,325.78 165.33,325.82 165.25,325.78 165.21,325.70 165.25,325.62 165.33,325.58 165.42,325.62 165.45,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0088" type="pole" color="90,90,100" fill="1" layer="4" shape="133.45,325.70 133.42,325.78 133.33,325.82 133.25,325.78 133.21,325.70 133.25,325.62 133.33,325.58 133.42,325.62 133.45,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0189" type="tree" color="46,125,50" fill="1" layer="3" shape="219.30,313.80 219.21,314.01 219.00,314.10 218.79,314.01 218.70,313.80 218.79,313.59 219.00,313.50 219.21,313.59 219.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0190" type="tree" color="46,125,50" fill="1" layer="3" shape="233.30,313.80 233.21,314.01 233.00,314.10 232.79,314.01 232.70,313.80 232.79,313.59 233.00,313.50 233.21,313.59 233.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0191" type="tree" color="46,125,50" fill="1" layer="3" shape="247.30,313.80 247.21,314.01 247.00,314.10 246.79,314.01 246.70,313.80 246.79,313.59 247.00,313.50 247.21,313.59 247.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0192" type="tree" color="46,125,50" fill="1" layer="3" shape="261.30,313.80 261.21,314.01 261.00,314.10 260.79,314.01 260.70,313.80 260.79,313.59 261.00,313.50 261.21,313.59 261.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0193" type="tree" color="46,125,50" fill="1" layer="3" shape="275.30,313.80 275.21,314.01 275.00,314.10 274.79,314.01 274.70,313.80 274.79,313.59 275.00,313.50 275.21,313.59 275.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0194" type="tree" color="46,125,50" fill="1" layer="3" shape="289.30,313.80 289.21,314.01 289.00,314.10 288.79,314.01 288.70,313.80 288.79,313.59 289.00,313.50 289.21,313.59 289.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0195" type="tree" color="46,125,50" fill="1" layer="3" shape="303.30,313.80 303.21,314.01 303.00,314.10 302.79,314.01 302.70,313.80 302.79,313.59 303.00,313.50 303.21,313.59 303.30,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0089" type="pole" color="90,90,100" fill="1" layer="4" shape="222.79,314.30 222.75,314.38 222.67,314.42 222.58,314.38 222.55,314.30 222.58,314.22 222.67,314.18 222.75,314.22 222.79,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0090" type="pole" color="90,90,100" fill="1" layer="4" shape="254.79,314.30 254.75,314.38 254.67,314.42 254.58,314.38 254.55,314.30 254.58,314.22 254.67,314.18 254.75,314.22 254.79,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0091" type="pole" color="90,90,100" fill="1" layer="4" shape="286.79,314.30 286.75,314.38 286.67,314.42 286.58,314.38 286.55,314.30 286.58,314.22 286.67,314.18 286.75,314.22 286.79,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0196" type="tree" color="46,125,50" fill="1" layer="3" shape="303.10,6.20 303.01,6.41 302.80,6.50 302.59,6.41 302.50,6.20 302.59,5.99 302.80,5.90 303.01,5.99 303.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0197" type="tree" color="46,125,50" fill="1" layer="3" shape="289.10,6.20 289.01,6.41 288.80,6.50 288.59,6.41 288.50,6.20 288.59,5.99 288.80,5.90 289.01,5.99 289.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0198" type="tree" color="46,125,50" fill="1" layer="3" shape="275.10,6.20 275.01,6.41 274.80,6.50 274.59,6.41 274.50,6.20 274.59,5.99 274.80,5.90 275.01,5.99 275.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0199" type="tree" color="46,125,50" fill="1" layer="3" shape="261.10,6.20 261.01,6.41 260.80,6.50 260.59,6.41 260.50,6.20 260.59,5.99 260.80,5.90 261.01,5.99 261.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0200" type="tree" color="46,125,50" fill="1" layer="3" shape="247.10,6.20 247.01,6.41 246.80,6.50 246.59,6.41 246.50,6.20 246.59,5.99 246.80,5.90 247.01,5.99 247.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0201" type="tree" color="46,125,50" fill="1" layer="3" shape="233.10,6.20 233.01,6.41 232.80,6.50 232.59,6.41 232.50,6.20 232.59,5.99 232.80,5.90 233.01,5.99 233.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0202" type="tree" color="46,125,50" fill="1" layer="3" shape="219.10,6.20 219.01,6.41 218.80,6.50 218.59,6.41 218.50,6.20 218.59,5.99 218.80,5.90 219.01,5.99 219.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0092" type="pole" color="90,90,100" fill="1" layer="4" shape="299.25,5.70 299.22,5.78 299.13,5.82 299.05,5.78 299.01,5.70 299.05,5.62 299.13,5.58 299.22,5.62 299.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0093" type="pole" color="90,90,100" fill="1" layer="4" shape="267.25,5.70 267.22,5.78 267.13,5.82 267.05,5.78 267.01,5.70 267.05,5.62 267.13,5.58 267.22,5.62 267.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0094" type="pole" color="90,90,100" fill="1" layer="4" shape="235.25,5.70 235.22,5.78 235.13,5.82 235.05,5.78 235.01,5.70 235.05,5.62 235.13,5.58 235.22,5.62 235.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0203" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,17.20 326.41,17.41 326.20,17.50 325.99,17.41 325.90,17.20 325.99,16.99 326.20,16.90 326.41,16.99 326.50,17.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0204" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,31.20 326.41,31.41 326.20,31.50 325.99,31.41 325.90,31.20 325.99,30.99 326.20,30.90 326.41,30.99 326.50,31.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0205" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,45.20 326.41,45.41 326.20,45.50 325.99,45.41 325.90,45.20 325.99,44.99 326.20,44.90 326.41,44.99 326.50,45.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0206" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,59.20 326.41,59.41 326.20,59.50 325.99,59.41 325.90,59.20 325.99,58.99 326.20,58.90 326.41,58.99 326.50,59.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0207" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,73.20 326.41,73.41 326.20,73.50 325.99,73.41 325.90,73.20 325.99,72.99 326.20,72.90 326.41,72.99 326.50,73.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0208" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,87.20 326.41,87.41 326.20,87.50 325.99,87.41 325.90,87.20 325.99,86.99 326.20,86.90 326.41,86.99 326.50,87.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0095" type="pole" color="90,90,100" fill="1" layer="4" shape="325.82,20.87 325.78,20.95 325.70,20.99 325.62,20.95 325.58,20.87 325.62,20.78 325.70,20.75 325.78,20.78 325.82,20.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0096" type="pole" color="90,90,100" fill="1" layer="4" shape="325.82,52.87 325.78,52.95 325.70,52.99 325.62,52.95 325.58,52.87 325.62,52.78 325.70,52.75 325.78,52.78 325.82,52.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0097" type="pole" color="90,90,100" fill="1" layer="4" shape="325.82,84.87 325.78,84.95 325.70,84.99 325.62,84.95 325.58,84.87 325.62,84.78 325.70,84.75 325.78,84.78 325.82,84.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0209" type="tree" color="46,125,50" fill="1" layer="3" shape="337.50,-6.20 337.41,-5.99 337.20,-5.90 336.99,-5.99 336.90,-6.20 336.99,-6.41 337.20,-6.50 337.41,-6.41 337.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0210" type="tree" color="46,125,50" fill="1" layer="3" shape="351.50,-6.20 351.41,-5.99 351.20,-5.90 350.99,-5.99 350.90,-6.20 350.99,-6.41 351.20,-6.50 351.41,-6.41 351.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0211" type="tree" color="46,125,50" fill="1" layer="3" shape="365.50,-6.20 365.41,-5.99 365.20,-5.90 364.99,-5.99 364.90,-6.20 364.99,-6.41 365.20,-6.50 365.41,-6.41 365.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0212" type="tree" color="46,125,50" fill="1" layer="3" shape="379.50,-6.20 379.41,-5.99 379.20,-5.90 378.99,-5.99 378.90,-6.20 378.99,-6.41 379.20,-6.50 379.41,-6.41 379.50,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0098" type="pole" color="90,90,100" fill="1" layer="4" shape="340.99,-5.70 340.95,-5.62 340.87,-5.58 340.78,-5.62 340.75,-5.70 340.78,-5.78 340.87,-5.82 340.95,-5.78 340.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0099" type="pole" color="90,90,100" fill="1" layer="4" shape="372.99,-5.70 372.95,-5.62 372.87,-5.58 372.78,-5.62 372.75,-5.70 372.78,-5.78 372.87,-5.82 372.95,-5.78 372.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0213" type="tree" color="46,125,50" fill="1" layer="3" shape="303.10,116.20 303.01,116.41 302.80,116.50 302.59,116.41 302.50,116.20 302.59,115.99 302.80,115.90 303.01,115.99 303.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0214" type="tree" color="46,125,50" fill="1" layer="3" shape="289.10,116.20 289.01,116.41 288.80,116.50 288.59,116.41 288.50,116.20 288.59,115.99 288.80,115.90 289.01,115.99 289.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0215" type="tree" color="46,125,50" fill="1" layer="3" shape="275.10,116.20 275.01,116.41 274.80,116.50 274.59,116.41 274.50,116.20 274.59,115.99 274.80,115.90 275.01,115.99 275.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0216" type="tree" color="46,125,50" fill="1" layer="3" shape="261.10,116.20 261.01,116.41 260.80,116.50 260.59,116.41 260.50,116.20 260.59,115.99 260.80,115.90 261.01,115.99 261.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0217" type="tree" color="46,125,50" fill="1" layer="3" shape="247.10,116.20 247.01,116.41 246.80,116.50 246.59,116.41 246.50,116.20 246.59,115.99 246.80,115.90 247.01,115.99 247.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0218" type="tree" color="46,125,50" fill="1" layer="3" shape="233.10,116.20 233.01,116.41 232.80,116.50 232.59,116.41 232.50,116.20 232.59,115.99 232.80,115.90 233.01,115.99 233.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0100" type="pole" color="90,90,100" fill="1" layer="4" shape="299.25,115.70 299.22,115.78 299.13,115.82 299.05,115.78 299.01,115.70 299.05,115.62 299.13,115.58 299.22,115.62 299.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0101" type="pole" color="90,90,100" fill="1" layer="4" shape="267.25,115.70 267.22,115.78 267.13,115.82 267.05,115.78 267.01,115.70 267.05,115.62 267.13,115.58 267.22,115.62 267.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0102" type="pole" color="90,90,100" fill="1" layer="4" shape="235.25,115.70 235.22,115.78 235.13,115.82 235.05,115.78 235.01,115.70 235.05,115.62 235.13,115.58 235.22,115.62 235.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0219" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,92.80 314.01,93.01 313.80,93.10 313.59,93.01 313.50,92.80 313.59,92.59 313.80,92.50 314.01,92.59 314.10,92.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0220" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,78.80 314.01,79.01 313.80,79.10 313.59,79.01 313.50,78.80 313.59,78.59 313.80,78.50 314.01,78.59 314.10,78.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0221" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,64.80 314.01,65.01 313.80,65.10 313.59,65.01 313.50,64.80 313.59,64.59 313.80,64.50 314.01,64.59 314.10,64.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0222" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,50.80 314.01,51.01 313.80,51.10 313.59,51.01 313.50,50.80 313.59,50.59 313.80,50.50 314.01,50.59 314.10,50.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0223" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,36.80 314.01,37.01 313.80,37.10 313.59,37.01 313.50,36.80 313.59,36.59 313.80,36.50 314.01,36.59 314.10,36.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0224" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,22.80 314.01,23.01 313.80,23.10 313.59,23.01 313.50,22.80 313.59,22.59 313.80,22.50 314.01,22.59 314.10,22.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0103" type="pole" color="90,90,100" fill="1" layer="4" shape="314.42,89.13 314.38,89.22 314.30,89.25 314.22,89.22 314.18,89.13 314.22,89.05 314.30,89.01 314.38,89.05 314.42,89.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0104" type="pole" color="90,90,100" fill="1" layer="4" shape="314.42,57.13 314.38,57.22 314.30,57.25 314.22,57.22 314.18,57.13 314.22,57.05 314.30,57.01 314.38,57.05 314.42,57.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0105" type="pole" color="90,90,100" fill="1" layer="4" shape="314.42,25.13 314.38,25.22 314.30,25.25 314.22,25.22 314.18,25.13 314.22,25.05 314.30,25.01 314.38,25.05 314.42,25.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0225" type="tree" color="46,125,50" fill="1" layer="3" shape="337.50,103.80 337.41,104.01 337.20,104.10 336.99,104.01 336.90,103.80 336.99,103.59 337.20,103.50 337.41,103.59 337.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0226" type="tree" color="46,125,50" fill="1" layer="3" shape="351.50,103.80 351.41,104.01 351.20,104.10 350.99,104.01 350.90,103.80 350.99,103.59 351.20,103.50 351.41,103.59 351.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0227" type="tree" color="46,125,50" fill="1" layer="3" shape="365.50,103.80 365.41,104.01 365.20,104.10 364.99,104.01 364.90,103.80 364.99,103.59 365.20,103.50 365.41,103.59 365.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0228" type="tree" color="46,125,50" fill="1" layer="3" shape="379.50,103.80 379.41,104.01 379.20,104.10 378.99,104.01 378.90,103.80 378.99,103.59 379.20,103.50 379.41,103.59 379.50,103.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0106" type="pole" color="90,90,100" fill="1" layer="4" shape="340.99,104.30 340.95,104.38 340.87,104.42 340.78,104.38 340.75,104.30 340.78,104.22 340.87,104.18 340.95,104.22 340.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0107" type="pole" color="90,90,100" fill="1" layer="4" shape="372.99,104.30 372.95,104.38 372.87,104.42 372.78,104.38 372.75,104.30 372.78,104.22 372.87,104.18 372.95,104.22 372.99,104.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0229" type="tree" color="46,125,50" fill="1" layer="3" shape="303.10,206.20 303.01,206.41 302.80,206.50 302.59,206.41 302.50,206.20 302.59,205.99 302.80,205.90 303.01,205.99 303.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0230" type="tree" color="46,125,50" fill="1" layer="3" shape="289.10,206.20 289.01,206.41 288.80,206.50 288.59,206.41 288.50,206.20 288.59,205.99 288.80,205.90 289.01,205.99 289.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0231" type="tree" color="46,125,50" fill="1" layer="3" shape="275.10,206.20 275.01,206.41 274.80,206.50 274.59,206.41 274.50,206.20 274.59,205.99 274.80,205.90 275.01,205.99 275.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0232" type="tree" color="46,125,50" fill="1" layer="3" shape="261.10,206.20 261.01,206.41 260.80,206.50 260.59,206.41 260.50,206.20 260.59,205.99 260.80,205.90 261.01,205.99 261.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0233" type="tree" color="46,125,50" fill="1" layer="3" shape="247.10,206.20 247.01,206.41 246.80,206.50 246.59,206.41 246.50,206.20 246.59,205.99 246.80,205.90 247.01,205.99 247.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0234" type="tree" color="46,125,50" fill="1" layer="3" shape="233.10,206.20 233.01,206.41 232.80,206.50 232.59,206.41 232.50,206.20 232.59,205.99 232.80,205.90 233.01,205.99 233.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0108" type="pole" color="90,90,100" fill="1" layer="4" shape="299.25,205.70 299.22,205.78 299.13,205.82 299.05,205.78 299.01,205.70 299.05,205.62 299.13,205.58 299.22,205.62 299.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0109" type="pole" color="90,90,100" fill="1" layer="4" shape="267.25,205.70 267.22,205.78 267.13,205.82 267.05,205.78 267.01,205.70 267.05,205.62 267.13,205.58 267.22,205.62 267.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0110" type="pole" color="90,90,100" fill="1" layer="4" shape="235.25,205.70 235.22,205.78 235.13,205.82 235.05,205.78 235.01,205.70 235.05,205.62 235.13,205.58 235.22,205.62 235.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0235" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,217.20 326.41,217.41 326.20,217.50 325.99,217.41 325.90,217.20 325.99,216.99 326.20,216.90 326.41,216.99 326.50,217.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0236" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,231.20 326.41,231.41 326.20,231.50 325.99,231.41 325.90,231.20 325.99,230.99 326.20,230.90 326.41,230.99 326.50,231.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0237" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,245.20 326.41,245.41 326.20,245.50 325.99,245.41 325.90,245.20 325.99,244.99 326.20,244.90 326.41,244.99 326.50,245.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0238" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,259.20 326.41,259.41 326.20,259.50 325.99,259.41 325.90,259.20 325.99,258.99 326.20,258.90 326.41,258.99 326.50,259.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0239" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,273.20 326.41,273.41 326.20,273.50 325.99,273.41 325.90,273.20 325.99,272.99 326.20,272.90 326.41,272.99 326.50,273.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0240" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,287.20 326.41,287.41 326.20,287.50 325.99,287.41 325.90,287.20 325.99,286.99 326.20,286.90 326.41,286.99 326.50,287.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0241" type="tree" color="46,125,50" fill="1" layer="3" shape="326.50,301.20 326.41,301.41 326.20,301.50 325.99,301.41 325.90,301.20 325.99,300.99 326.20,300.90 326.41,300.99 326.50,301.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0111" type="pole" color="90,90,100" fill="1" layer="4" shape="325.82,220.87 325.78,220.95 325.70,220.99 325.62,220.95 325.58,220.87 325.62,220.78 325.70,220.75 325.78,220.78 325.82,220.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0112" type="pole" color="90,90,100" fill="1" layer="4" shape="325.82,252.87 325.78,252.95 325.70,252.99 325.62,252.95 325.58,252.87 325.62,252.78 325.70,252.75 325.78,252.78 325.82,252.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0113" type="pole" color="90,90,100" fill="1" layer="4" shape="325.82,284.87 325.78,284.95 325.70,284.99 325.62,284.95 325.58,284.87 325.62,284.78 325.70,284.75 325.78,284.78 325.82,284.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0242" type="tree" color="46,125,50" fill="1" layer="3" shape="337.50,193.80 337.41,194.01 337.20,194.10 336.99,194.01 336.90,193.80 336.99,193.59 337.20,193.50 337.41,193.59 337.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0243" type="tree" color="46,125,50" fill="1" layer="3" shape="351.50,193.80 351.41,194.01 351.20,194.10 350.99,194.01 350.90,193.80 350.99,193.59 351.20,193.50 351.41,193.59 351.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0244" type="tree" color="46,125,50" fill="1" layer="3" shape="365.50,193.80 365.41,194.01 365.20,194.10 364.99,194.01 364.90,193.80 364.99,193.59 365.20,193.50 365.41,193.59 365.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0245" type="tree" color="46,125,50" fill="1" layer="3" shape="379.50,193.80 379.41,194.01 379.20,194.10 378.99,194.01 378.90,193.80 378.99,193.59 379.20,193.50 379.41,193.59 379.50,193.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0114" type="pole" color="90,90,100" fill="1" layer="4" shape="340.99,194.30 340.95,194.38 340.87,194.42 340.78,194.38 340.75,194.30 340.78,194.22 340.87,194.18 340.95,194.22 340.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0115" type="pole" color="90,90,100" fill="1" layer="4" shape="372.99,194.30 372.95,194.38 372.87,194.42 372.78,194.38 372.75,194.30 372.78,194.22 372.87,194.18 372.95,194.22 372.99,194.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0246" type="tree" color="46,125,50" fill="1" layer="3" shape="303.10,326.20 303.01,326.41 302.80,326.50 302.59,326.41 302.50,326.20 302.59,325.99 302.80,325.90 303.01,325.99 303.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0247" type="tree" color="46,125,50" fill="1" layer="3" shape="289.10,326.20 289.01,326.41 288.80,326.50 288.59,326.41 288.50,326.20 288.59,325.99 288.80,325.90 289.01,325.99 289.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0248" type="tree" color="46,125,50" fill="1" layer="3" shape="275.10,326.20 275.01,326.41 274.80,326.50 274.59,326.41 274.50,326.20 274.59,325.99 274.80,325.90 275.01,325.99 275.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0249" type="tree" color="46,125,50" fill="1" layer="3" shape="261.10,326.20 261.01,326.41 260.80,326.50 260.59,326.41 260.50,326.20 260.59,325.99 260.80,325.90 261.01,325.99 261.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0250" type="tree" color="46,125,50" fill="1" layer="3" shape="247.10,326.20 247.01,326.41 246.80,326.50 246.59,326.41 246.50,326.20 246.59,325.99 246.80,325.90 247.01,325.99 247.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0251" type="tree" color="46,125,50" fill="1" layer="3" shape="233.10,326.20 233.01,326.41 232.80,326.50 232.59,326.41 232.50,326.20 232.59,325.99 232.80,325.90 233.01,325.99 233.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0252" type="tree" color="46,125,50" fill="1" layer="3" shape="219.10,326.20 219.01,326.41 218.80,326.50 218.59,326.41 218.50,326.20 218.59,325.99 218.80,325.90 219.01,325.99 219.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0116" type="pole" color="90,90,100" fill="1" layer="4" shape="299.25,325.70 299.22,325.78 299.13,325.82 299.05,325.78 299.01,325.70 299.05,325.62 299.13,325.58 299.22,325.62 299.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0117" type="pole" color="90,90,100" fill="1" layer="4" shape="267.25,325.70 267.22,325.78 267.13,325.82 267.05,325.78 267.01,325.70 267.05,325.62 267.13,325.58 267.22,325.62 267.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0118" type="pole" color="90,90,100" fill="1" layer="4" shape="235.25,325.70 235.22,325.78 235.13,325.82 235.05,325.78 235.01,325.70 235.05,325.62 235.13,325.58 235.22,325.62 235.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0253" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,302.80 314.01,303.01 313.80,303.10 313.59,303.01 313.50,302.80 313.59,302.59 313.80,302.50 314.01,302.59 314.10,302.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0254" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,288.80 314.01,289.01 313.80,289.10 313.59,289.01 313.50,288.80 313.59,288.59 313.80,288.50 314.01,288.59 314.10,288.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0255" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,274.80 314.01,275.01 313.80,275.10 313.59,275.01 313.50,274.80 313.59,274.59 313.80,274.50 314.01,274.59 314.10,274.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0256" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,260.80 314.01,261.01 313.80,261.10 313.59,261.01 313.50,260.80 313.59,260.59 313.80,260.50 314.01,260.59 314.10,260.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0257" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,246.80 314.01,247.01 313.80,247.10 313.59,247.01 313.50,246.80 313.59,246.59 313.80,246.50 314.01,246.59 314.10,246.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0258" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,232.80 314.01,233.01 313.80,233.10 313.59,233.01 313.50,232.80 313.59,232.59 313.80,232.50 314.01,232.59 314.10,232.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0259" type="tree" color="46,125,50" fill="1" layer="3" shape="314.10,218.80 314.01,219.01 313.80,219.10 313.59,219.01 313.50,218.80 313.59,218.59 313.80,218.50 314.01,218.59 314.10,218.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0119" type="pole" color="90,90,100" fill="1" layer="4" shape="314.42,299.13 314.38,299.22 314.30,299.25 314.22,299.22 314.18,299.13 314.22,299.05 314.30,299.01 314.38,299.05 314.42,299.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0120" type="pole" color="90,90,100" fill="1" layer="4" shape="314.42,267.13 314.38,267.22 314.30,267.25 314.22,267.22 314.18,267.13 314.22,267.05 314.30,267.01 314.38,267.05 314.42,267.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0121" type="pole" color="90,90,100" fill="1" layer="4" shape="314.42,235.13 314.38,235.22 314.30,235.25 314.22,235.22 314.18,235.13 314.22,235.05 314.30,235.01 314.38,235.05 314.42,235.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0260" type="tree" color="46,125,50" fill="1" layer="3" shape="337.50,313.80 337.41,314.01 337.20,314.10 336.99,314.01 336.90,313.80 336.99,313.59 337.20,313.50 337.41,313.59 337.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0261" type="tree" color="46,125,50" fill="1" layer="3" shape="351.50,313.80 351.41,314.01 351.20,314.10 350.99,314.01 350.90,313.80 350.99,313.59 351.20,313.50 351.41,313.59 351.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0262" type="tree" color="46,125,50" fill="1" layer="3" shape="365.50,313.80 365.41,314.01 365.20,314.10 364.99,314.01 364.90,313.80 364.99,313.59 365.20,313.50 365.41,313.59 365.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0263" type="tree" color="46,125,50" fill="1" layer="3" shape="379.50,313.80 379.41,314.01 379.20,314.10 378.99,314.01 378.90,313.80 378.99,313.59 379.20,313.50 379.41,313.59 379.50,313.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0122" type="pole" color="90,90,100" fill="1" layer="4" shape="340.99,314.30 340.95,314.38 340.87,314.42 340.78,314.38 340.75,314.30 340.78,314.22 340.87,314.18 340.95,314.22 340.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0123" type="pole" color="90,90,100" fill="1" layer="4" shape="372.99,314.30 372.95,314.38 372.87,314.42 372.78,314.38 372.75,314.30 372.78,314.22 372.87,314.18 372.95,314.22 372.99,314.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0264" type="tree" color="46,125,50" fill="1" layer="3" shape="388.10,6.20 388.01,6.41 387.80,6.50 387.59,6.41 387.50,6.20 387.59,5.99 387.80,5.90 388.01,5.99 388.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0265" type="tree" color="46,125,50" fill="1" layer="3" shape="374.10,6.20 374.01,6.41 373.80,6.50 373.59,6.41 373.50,6.20 373.59,5.99 373.80,5.90 374.01,5.99 374.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0266" type="tree" color="46,125,50" fill="1" layer="3" shape="360.10,6.20 360.01,6.41 359.80,6.50 359.59,6.41 359.50,6.20 359.59,5.99 359.80,5.90 360.01,5.99 360.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0267" type="tree" color="46,125,50" fill="1" layer="3" shape="346.10,6.20 346.01,6.41 345.80,6.50 345.59,6.41 345.50,6.20 345.59,5.99 345.80,5.90 346.01,5.99 346.10,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0124" type="pole" color="90,90,100" fill="1" layer="4" shape="384.25,5.70 384.22,5.78 384.13,5.82 384.05,5.78 384.01,5.70 384.05,5.62 384.13,5.58 384.22,5.62 384.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0125" type="pole" color="90,90,100" fill="1" layer="4" shape="352.25,5.70 352.22,5.78 352.13,5.82 352.05,5.78 352.01,5.70 352.05,5.62 352.13,5.58 352.22,5.62 352.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0268" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,12.20 406.41,12.41 406.20,12.50 405.99,12.41 405.90,12.20 405.99,11.99 406.20,11.90 406.41,11.99 406.50,12.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0269" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,26.20 406.41,26.41 406.20,26.50 405.99,26.41 405.90,26.20 405.99,25.99 406.20,25.90 406.41,25.99 406.50,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0270" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,40.20 406.41,40.41 406.20,40.50 405.99,40.41 405.90,40.20 405.99,39.99 406.20,39.90 406.41,39.99 406.50,40.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0271" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,54.20 406.41,54.41 406.20,54.50 405.99,54.41 405.90,54.20 405.99,53.99 406.20,53.90 406.41,53.99 406.50,54.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0272" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,68.20 406.41,68.41 406.20,68.50 405.99,68.41 405.90,68.20 405.99,67.99 406.20,67.90 406.41,67.99 406.50,68.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0273" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,82.20 406.41,82.41 406.20,82.50 405.99,82.41 405.90,82.20 405.99,81.99 406.20,81.90 406.41,81.99 406.50,82.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0274" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,96.20 406.41,96.41 406.20,96.50 405.99,96.41 405.90,96.20 405.99,95.99 406.20,95.90 406.41,95.99 406.50,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0126" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,15.87 405.78,15.95 405.70,15.99 405.62,15.95 405.58,15.87 405.62,15.78 405.70,15.75 405.78,15.78 405.82,15.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0127" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,47.87 405.78,47.95 405.70,47.99 405.62,47.95 405.58,47.87 405.62,47.78 405.70,47.75 405.78,47.78 405.82,47.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0128" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,79.87 405.78,79.95 405.70,79.99 405.62,79.95 405.58,79.87 405.62,79.78 405.70,79.75 405.78,79.78 405.82,79.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0275" type="tree" color="46,125,50" fill="1" layer="3" shape="383.10,116.20 383.01,116.41 382.80,116.50 382.59,116.41 382.50,116.20 382.59,115.99 382.80,115.90 383.01,115.99 383.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0276" type="tree" color="46,125,50" fill="1" layer="3" shape="369.10,116.20 369.01,116.41 368.80,116.50 368.59,116.41 368.50,116.20 368.59,115.99 368.80,115.90 369.01,115.99 369.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0277" type="tree" color="46,125,50" fill="1" layer="3" shape="355.10,116.20 355.01,116.41 354.80,116.50 354.59,116.41 354.50,116.20 354.59,115.99 354.80,115.90 355.01,115.99 355.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0278" type="tree" color="46,125,50" fill="1" layer="3" shape="341.10,116.20 341.01,116.41 340.80,116.50 340.59,116.41 340.50,116.20 340.59,115.99 340.80,115.90 341.01,115.99 341.10,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0129" type="pole" color="90,90,100" fill="1" layer="4" shape="379.25,115.70 379.22,115.78 379.13,115.82 379.05,115.78 379.01,115.70 379.05,115.62 379.13,115.58 379.22,115.62 379.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0130" type="pole" color="90,90,100" fill="1" layer="4" shape="347.25,115.70 347.22,115.78 347.13,115.82 347.05,115.78 347.01,115.70 347.05,115.62 347.13,115.58 347.22,115.62 347.25,115.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0279" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,92.80 394.01,93.01 393.80,93.10 393.59,93.01 393.50,92.80 393.59,92.59 393.80,92.50 394.01,92.59 394.10,92.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0280" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,78.80 394.01,79.01 393.80,79.10 393.59,79.01 393.50,78.80 393.59,78.59 393.80,78.50 394.01,78.59 394.10,78.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0281" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,64.80 394.01,65.01 393.80,65.10 393.59,65.01 393.50,64.80 393.59,64.59 393.80,64.50 394.01,64.59 394.10,64.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0282" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,50.80 394.01,51.01 393.80,51.10 393.59,51.01 393.50,50.80 393.59,50.59 393.80,50.50 394.01,50.59 394.10,50.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0283" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,36.80 394.01,37.01 393.80,37.10 393.59,37.01 393.50,36.80 393.59,36.59 393.80,36.50 394.01,36.59 394.10,36.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0284" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,22.80 394.01,23.01 393.80,23.10 393.59,23.01 393.50,22.80 393.59,22.59 393.80,22.50 394.01,22.59 394.10,22.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0285" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,8.80 394.01,9.01 393.80,9.10 393.59,9.01 393.50,8.80 393.59,8.59 393.80,8.50 394.01,8.59 394.10,8.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0131" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,89.13 394.38,89.22 394.30,89.25 394.22,89.22 394.18,89.13 394.22,89.05 394.30,89.01 394.38,89.05 394.42,89.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0132" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,57.13 394.38,57.22 394.30,57.25 394.22,57.22 394.18,57.13 394.22,57.05 394.30,57.01 394.38,57.05 394.42,57.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0133" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,25.13 394.38,25.22 394.30,25.25 394.22,25.22 394.18,25.13 394.22,25.05 394.30,25.01 394.38,25.05 394.42,25.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0286" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,127.20 406.41,127.41 406.20,127.50 405.99,127.41 405.90,127.20 405.99,126.99 406.20,126.90 406.41,126.99 406.50,127.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0287" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,141.20 406.41,141.41 406.20,141.50 405.99,141.41 405.90,141.20 405.99,140.99 406.20,140.90 406.41,140.99 406.50,141.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0288" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,155.20 406.41,155.41 406.20,155.50 405.99,155.41 405.90,155.20 405.99,154.99 406.20,154.90 406.41,154.99 406.50,155.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0289" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,169.20 406.41,169.41 406.20,169.50 405.99,169.41 405.90,169.20 405.99,168.99 406.20,168.90 406.41,168.99 406.50,169.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0290" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,183.20 406.41,183.41 406.20,183.50 405.99,183.41 405.90,183.20 405.99,182.99 406.20,182.90 406.41,182.99 406.50,183.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0134" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,130.87 405.78,130.95 405.70,130.99 405.62,130.95 405.58,130.87 405.62,130.78 405.70,130.75 405.78,130.78 405.82,130.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0135" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,162.87 405.78,162.95 405.70,162.99 405.62,162.95 405.58,162.87 405.62,162.78 405.70,162.75 405.78,162.78 405.82,162.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0291" type="tree" color="46,125,50" fill="1" layer="3" shape="383.10,206.20 383.01,206.41 382.80,206.50 382.59,206.41 382.50,206.20 382.59,205.99 382.80,205.90 383.01,205.99 383.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0292" type="tree" color="46,125,50" fill="1" layer="3" shape="369.10,206.20 369.01,206.41 368.80,206.50 368.59,206.41 368.50,206.20 368.59,205.99 368.80,205.90 369.01,205.99 369.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0293" type="tree" color="46,125,50" fill="1" layer="3" shape="355.10,206.20 355.01,206.41 354.80,206.50 354.59,206.41 354.50,206.20 354.59,205.99 354.80,205.90 355.01,205.99 355.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0294" type="tree" color="46,125,50" fill="1" layer="3" shape="341.10,206.20 341.01,206.41 340.80,206.50 340.59,206.41 340.50,206.20 340.59,205.99 340.80,205.90 341.01,205.99 341.10,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0136" type="pole" color="90,90,100" fill="1" layer="4" shape="379.25,205.70 379.22,205.78 379.13,205.82 379.05,205.78 379.01,205.70 379.05,205.62 379.13,205.58 379.22,205.62 379.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0137" type="pole" color="90,90,100" fill="1" layer="4" shape="347.25,205.70 347.22,205.78 347.13,205.82 347.05,205.78 347.01,205.70 347.05,205.62 347.13,205.58 347.22,205.62 347.25,205.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0295" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,182.80 394.01,183.01 393.80,183.10 393.59,183.01 393.50,182.80 393.59,182.59 393.80,182.50 394.01,182.59 394.10,182.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0296" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,168.80 394.01,169.01 393.80,169.10 393.59,169.01 393.50,168.80 393.59,168.59 393.80,168.50 394.01,168.59 394.10,168.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0297" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,154.80 394.01,155.01 393.80,155.10 393.59,155.01 393.50,154.80 393.59,154.59 393.80,154.50 394.01,154.59 394.10,154.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0298" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,140.80 394.01,141.01 393.80,141.10 393.59,141.01 393.50,140.80 393.59,140.59 393.80,140.50 394.01,140.59 394.10,140.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0299" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,126.80 394.01,127.01 393.80,127.10 393.59,127.01 393.50,126.80 393.59,126.59 393.80,126.50 394.01,126.59 394.10,126.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0138" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,179.13 394.38,179.22 394.30,179.25 394.22,179.22 394.18,179.13 394.22,179.05 394.30,179.01 394.38,179.05 394.42,179.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0139" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,147.13 394.38,147.22 394.30,147.25 394.22,147.22 394.18,147.13 394.22,147.05 394.30,147.01 394.38,147.05 394.42,147.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0300" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,217.20 406.41,217.41 406.20,217.50 405.99,217.41 405.90,217.20 405.99,216.99 406.20,216.90 406.41,216.99 406.50,217.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0301" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,231.20 406.41,231.41 406.20,231.50 405.99,231.41 405.90,231.20 405.99,230.99 406.20,230.90 406.41,230.99 406.50,231.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0302" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,245.20 406.41,245.41 406.20,245.50 405.99,245.41 405.90,245.20 405.99,244.99 406.20,244.90 406.41,244.99 406.50,245.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0303" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,259.20 406.41,259.41 406.20,259.50 405.99,259.41 405.90,259.20 405.99,258.99 406.20,258.90 406.41,258.99 406.50,259.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0304" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,273.20 406.41,273.41 406.20,273.50 405.99,273.41 405.90,273.20 405.99,272.99 406.20,272.90 406.41,272.99 406.50,273.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0305" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,287.20 406.41,287.41 406.20,287.50 405.99,287.41 405.90,287.20 405.99,286.99 406.20,286.90 406.41,286.99 406.50,287.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0306" type="tree" color="46,125,50" fill="1" layer="3" shape="406.50,301.20 406.41,301.41 406.20,301.50 405.99,301.41 405.90,301.20 405.99,300.99 406.20,300.90 406.41,300.99 406.50,301.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0140" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,220.87 405.78,220.95 405.70,220.99 405.62,220.95 405.58,220.87 405.62,220.78 405.70,220.75 405.78,220.78 405.82,220.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0141" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,252.87 405.78,252.95 405.70,252.99 405.62,252.95 405.58,252.87 405.62,252.78 405.70,252.75 405.78,252.78 405.82,252.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0142" type="pole" color="90,90,100" fill="1" layer="4" shape="405.82,284.87 405.78,284.95 405.70,284.99 405.62,284.95 405.58,284.87 405.62,284.78 405.70,284.75 405.78,284.78 405.82,284.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0307" type="tree" color="46,125,50" fill="1" layer="3" shape="388.10,326.20 388.01,326.41 387.80,326.50 387.59,326.41 387.50,326.20 387.59,325.99 387.80,325.90 388.01,325.99 388.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0308" type="tree" color="46,125,50" fill="1" layer="3" shape="374.10,326.20 374.01,326.41 373.80,326.50 373.59,326.41 373.50,326.20 373.59,325.99 373.80,325.90 374.01,325.99 374.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0309" type="tree" color="46,125,50" fill="1" layer="3" shape="360.10,326.20 360.01,326.41 359.80,326.50 359.59,326.41 359.50,326.20 359.59,325.99 359.80,325.90 360.01,325.99 360.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0310" type="tree" color="46,125,50" fill="1" layer="3" shape="346.10,326.20 346.01,326.41 345.80,326.50 345.59,326.41 345.50,326.20 345.59,325.99 345.80,325.90 346.01,325.99 346.10,326.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0143" type="pole" color="90,90,100" fill="1" layer="4" shape="384.25,325.70 384.22,325.78 384.13,325.82 384.05,325.78 384.01,325.70 384.05,325.62 384.13,325.58 384.22,325.62 384.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0144" type="pole" color="90,90,100" fill="1" layer="4" shape="352.25,325.70 352.22,325.78 352.13,325.82 352.05,325.78 352.01,325.70 352.05,325.62 352.13,325.58 352.22,325.62 352.25,325.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0311" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,307.80 394.01,308.01 393.80,308.10 393.59,308.01 393.50,307.80 393.59,307.59 393.80,307.50 394.01,307.59 394.10,307.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0312" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,293.80 394.01,294.01 393.80,294.10 393.59,294.01 393.50,293.80 393.59,293.59 393.80,293.50 394.01,293.59 394.10,293.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0313" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,279.80 394.01,280.01 393.80,280.10 393.59,280.01 393.50,279.80 393.59,279.59 393.80,279.50 394.01,279.59 394.10,279.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0314" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,265.80 394.01,266.01 393.80,266.10 393.59,266.01 393.50,265.80 393.59,265.59 393.80,265.50 394.01,265.59 394.10,265.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0315" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,251.80 394.01,252.01 393.80,252.10 393.59,252.01 393.50,251.80 393.59,251.59 393.80,251.50 394.01,251.59 394.10,251.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0316" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,237.80 394.01,238.01 393.80,238.10 393.59,238.01 393.50,237.80 393.59,237.59 393.80,237.50 394.01,237.59 394.10,237.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0317" type="tree" color="46,125,50" fill="1" layer="3" shape="394.10,223.80 394.01,224.01 393.80,224.10 393.59,224.01 393.50,223.80 393.59,223.59 393.80,223.50 394.01,223.59 394.10,223.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0145" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,304.13 394.38,304.22 394.30,304.25 394.22,304.22 394.18,304.13 394.22,304.05 394.30,304.01 394.38,304.05 394.42,304.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0146" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,272.13 394.38,272.22 394.30,272.25 394.22,272.22 394.18,272.13 394.22,272.05 394.30,272.01 394.38,272.05 394.42,272.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0147" type="pole" color="90,90,100" fill="1" layer="4" shape="394.42,240.13 394.38,240.22 394.30,240.25 394.22,240.22 394.18,240.13 394.22,240.05 394.30,240.01 394.38,240.05 394.42,240.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
</additional>
