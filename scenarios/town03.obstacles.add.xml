<additional>
    <poly id="building_0000" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,-12.00 -34.00,-12.00 -34.00,-34.00 -12.00,-34.00 -12.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0001" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,12.00 -34.00,12.00 -34.00,-10.00 -12.00,-10.00 -12.00,12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0002" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,36.00 -34.00,36.00 -34.00,14.00 -12.00,14.00 -12.00,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0003" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,60.00 -34.00,60.00 -34.00,38.00 -12.00,38.00 -12.00,60.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0004" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,62.00 -12.00,70.98 -12.67,73.84 -13.27,84.00 -34.00,84.00 -34.00,62.00 -12.00,62.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0005" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,108.00 -34.00,108.00 -34.00,86.00 -13.35,86.00 -13.90,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0006" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,132.00 -34.00,132.00 -34.00,110.00 -13.90,110.00 -13.90,132.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0007" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,156.00 -34.00,156.00 -34.00,134.00 -13.90,134.00 -13.90,156.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0008" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,180.00 -34.00,180.00 -34.00,158.00 -13.90,158.00 -13.90,180.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0009" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,204.00 -34.00,204.00 -34.00,182.00 -13.90,182.00 -13.90,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0010" type="building" color="176,164,148" fill="1" layer="1" shape="-14.08,228.00 -34.00,228.00 -34.00,206.00 -13.90,206.00 -14.08,228.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0011" type="building" color="176,164,148" fill="1" layer="1" shape="-16.93,252.00 -34.00,252.00 -34.00,230.00 -14.29,230.00 -16.93,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0012" type="building" color="176,164,148" fill="1" layer="1" shape="-17.10,276.00 -34.00,276.00 -34.00,254.00 -17.01,254.00 -17.10,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0013" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,300.00 -34.00,300.00 -34.00,278.00 -17.10,278.00 -16.78,281.99 -13.90,292.56 -13.90,300.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0014" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,324.00 -34.00,324.00 -34.00,302.00 -13.90,302.00 -13.90,324.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0015" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,348.00 -34.00,348.00 -34.00,326.00 -13.90,326.00 -13.90,348.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0016" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,372.00 -34.00,372.00 -34.00,350.00 -13.90,350.00 -13.90,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0017" type="building" color="176,164,148" fill="1" layer="1" shape="-13.26,396.00 -34.00,396.00 -34.00,374.00 -13.90,374.00 -13.26,396.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0018" type="building" color="176,164,148" fill="1" layer="1" shape="-13.32,398.00 -12.66,406.26 -12.00,409.02 -12.00,420.00 -34.00,420.00 -34.00,398.00 -13.32,398.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0019" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,444.00 -34.00,444.00 -34.00,422.00 -12.00,422.00 -12.00,444.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0020" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,468.00 -34.00,468.00 -34.00,446.00 -12.00,446.00 -12.00,468.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0021" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,492.00 -34.00,492.00 -34.00,470.00 -12.00,470.00 -12.00,492.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0022" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,494.00 -12.00,514.00 -34.00,514.00 -34.00,494.00 -12.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0023" type="building" color="176,164,148" fill="1" layer="1" shape="-10.00,-12.00 -10.00,-34.00 12.00,-34.00 12.00,-12.00 -10.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0024" type="building" color="176,164,148" fill="1" layer="1" shape="12.00,14.00 12.00,21.77 5.91,28.91 1.56,36.00 -10.00,36.00 -10.00,14.00 12.00,14.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0025" type="building" color="176,164,148" fill="1" layer="1" shape="-10.00,446.00 2.78,446.00 5.91,451.09 12.00,458.23 12.00,468.00 -10.00,468.00 -10.00,446.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0026" type="building" color="176,164,148" fill="1" layer="1" shape="12.00,494.00 12.00,514.00 -10.00,514.00 -10.00,494.00 12.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0027" type="building" color="176,164,148" fill="1" layer="1" shape="14.00,-12.00 14.00,-34.00 36.00,-34.00 36.00,-12.00 14.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0028" type="building" color="176,164,148" fill="1" layer="1" shape="36.00,-10.00 36.00,1.56 28.91,5.91 21.77,12.00 14.00,12.00 14.00,-10.00 36.00,-10.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0029" type="building" color="176,164,148" fill="1" layer="1" shape="14.00,470.00 24.11,470.00 28.91,474.09 36.00,478.44 36.00,492.00 14.00,492.00 14.00,470.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0030" type="building" color="176,164,148" fill="1" layer="1" shape="36.00,494.00 36.00,514.00 14.00,514.00 14.00,494.00 36.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0031" type="building" color="176,164,148" fill="1" layer="1" shape="38.00,-12.00 38.00,-34.00 60.00,-34.00 60.00,-12.00 38.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0032" type="building" color="176,164,148" fill="1" layer="1" shape="60.00,494.00 60.00,514.00 38.00,514.00 38.00,494.00 60.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0033" type="building" color="176,164,148" fill="1" layer="1" shape="84.00,-34.00 84.00,-13.26 73.84,-12.67 70.98,-12.00 62.00,-12.00 62.00,-34.00 84.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0034" type="building" color="176,164,148" fill="1" layer="1" shape="84.00,494.00 84.00,514.00 62.00,514.00 62.00,494.00 84.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0035" type="building" color="176,164,148" fill="1" layer="1" shape="108.00,-34.00 108.00,-13.90 86.00,-13.34 86.00,-34.00 108.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0036" type="building" color="176,164,148" fill="1" layer="1" shape="108.00,494.00 108.00,514.00 86.00,514.00 86.00,494.00 108.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0037" type="building" color="176,164,148" fill="1" layer="1" shape="132.00,-34.00 132.00,-13.90 110.00,-13.90 110.00,-34.00 132.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0038" type="building" color="176,164,148" fill="1" layer="1" shape="132.00,494.00 132.00,514.00 110.00,514.00 110.00,494.00 132.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0039" type="building" color="176,164,148" fill="1" layer="1" shape="156.00,-34.00 156.00,-13.90 134.00,-13.90 134.00,-34.00 156.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0040" type="building" color="176,164,148" fill="1" layer="1" shape="156.00,494.00 156.00,514.00 134.00,514.00 134.00,494.00 156.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0041" type="building" color="176,164,148" fill="1" layer="1" shape="180.00,-34.00 180.00,-13.90 158.00,-13.90 158.00,-34.00 180.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0042" type="building" color="176,164,148" fill="1" layer="1" shape="180.00,494.00 180.00,514.00 158.00,514.00 158.00,494.00 180.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0043" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,-34.00 204.00,-17.10 198.12,-16.80 187.44,-13.90 182.00,-13.90 182.00,-34.00 204.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0044" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,494.00 204.00,514.00 182.00,514.00 182.00,494.00 204.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0045" type="building" color="176,164,148" fill="1" layer="1" shape="228.00,-34.00 228.00,-16.93 206.00,-17.10 206.00,-34.00 228.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0046" type="building" color="176,164,148" fill="1" layer="1" shape="228.00,494.00 228.00,514.00 206.00,514.00 206.00,494.00 228.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0047" type="building" color="176,164,148" fill="1" layer="1" shape="252.00,-34.00 252.00,-14.08 230.00,-16.86 230.00,-34.00 252.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0048" type="building" color="176,164,148" fill="1" layer="1" shape="252.00,496.93 252.00,514.00 230.00,514.00 230.00,494.07 252.00,496.93">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0049" type="building" color="176,164,148" fill="1" layer="1" shape="254.00,-13.90 254.00,-34.00 276.00,-34.00 276.00,-13.90 254.00,-13.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0050" type="building" color="176,164,148" fill="1" layer="1" shape="276.00,497.10 276.00,514.00 254.00,514.00 254.00,497.01 276.00,497.10">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0051" type="building" color="176,164,148" fill="1" layer="1" shape="300.00,-34.00 300.00,-13.90 278.00,-13.90 278.00,-34.00 300.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0052" type="building" color="176,164,148" fill="1" layer="1" shape="300.00,494.00 300.00,514.00 278.00,514.00 278.00,497.10 281.99,496.78 289.82,494.09 300.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0053" type="building" color="176,164,148" fill="1" layer="1" shape="324.00,-34.00 324.00,-13.90 302.00,-13.90 302.00,-34.00 324.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0054" type="building" color="176,164,148" fill="1" layer="1" shape="324.00,494.00 324.00,514.00 302.00,514.00 302.00,494.00 324.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0055" type="building" color="176,164,148" fill="1" layer="1" shape="348.00,-34.00 348.00,-13.90 326.00,-13.90 326.00,-34.00 348.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0056" type="building" color="176,164,148" fill="1" layer="1" shape="348.00,494.00 348.00,514.00 326.00,514.00 326.00,494.00 348.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0057" type="building" color="176,164,148" fill="1" layer="1" shape="372.00,-34.00 372.00,-13.90 350.00,-13.90 350.00,-34.00 372.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0058" type="building" color="176,164,148" fill="1" layer="1" shape="372.00,494.00 372.00,514.00 350.00,514.00 350.00,494.00 372.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0059" type="building" color="176,164,148" fill="1" layer="1" shape="396.00,-34.00 396.00,-13.27 374.00,-13.90 374.00,-34.00 396.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0060" type="building" color="176,164,148" fill="1" layer="1" shape="396.00,494.00 396.00,514.00 374.00,514.00 374.00,494.00 396.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0061" type="building" color="176,164,148" fill="1" layer="1" shape="420.00,-12.00 409.02,-12.00 406.16,-12.67 398.00,-13.19 398.00,-34.00 420.00,-34.00 420.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0062" type="building" color="176,164,148" fill="1" layer="1" shape="420.00,494.00 420.00,514.00 398.00,514.00 398.00,494.00 420.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0063" type="building" color="176,164,148" fill="1" layer="1" shape="422.00,-12.00 422.00,-34.00 444.00,-34.00 444.00,-12.00 422.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0064" type="building" color="176,164,148" fill="1" layer="1" shape="444.00,494.00 444.00,514.00 422.00,514.00 422.00,494.00 444.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0065" type="building" color="176,164,148" fill="1" layer="1" shape="446.00,-12.00 446.00,-34.00 468.00,-34.00 468.00,-12.00 446.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0066" type="building" color="176,164,148" fill="1" layer="1" shape="468.00,12.00 458.23,12.00 451.09,5.91 446.00,2.78 446.00,-10.00 468.00,-10.00 468.00,12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0067" type="building" color="176,164,148" fill="1" layer="1" shape="446.00,492.00 446.00,477.22 451.09,474.09 455.89,470.00 468.00,470.00 468.00,492.00 446.00,492.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0068" type="building" color="176,164,148" fill="1" layer="1" shape="468.00,494.00 468.00,514.00 446.00,514.00 446.00,494.00 468.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0069" type="building" color="176,164,148" fill="1" layer="1" shape="470.00,-12.00 470.00,-34.00 492.00,-34.00 492.00,-12.00 470.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0070" type="building" color="176,164,148" fill="1" layer="1" shape="492.00,36.00 478.44,36.00 474.09,28.91 470.00,24.11 470.00,14.00 492.00,14.00 492.00,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0071" type="building" color="176,164,148" fill="1" layer="1" shape="470.00,468.00 470.00,455.89 474.09,451.09 477.22,446.00 492.00,446.00 492.00,468.00 470.00,468.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0072" type="building" color="176,164,148" fill="1" layer="1" shape="492.00,494.00 492.00,514.00 470.00,514.00 470.00,494.00 492.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0073" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,-12.00 494.00,-34.00 514.00,-34.00 514.00,-12.00 494.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0074" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,-10.00 514.00,-10.00 514.00,12.00 494.00,12.00 494.00,-10.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0075" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,14.00 514.00,14.00 514.00,36.00 494.00,36.00 494.00,14.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0076" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,38.00 514.00,38.00 514.00,60.00 494.00,60.00 494.00,38.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0077" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,62.00 514.00,62.00 514.00,84.00 494.00,84.00 494.00,62.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0078" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,86.00 514.00,86.00 514.00,108.00 494.00,108.00 494.00,86.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0079" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,110.00 514.00,110.00 514.00,132.00 494.00,132.00 494.00,110.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0080" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,134.00 514.00,134.00 514.00,156.00 494.00,156.00 494.00,134.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0081" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,158.00 514.00,158.00 514.00,180.00 494.00,180.00 494.00,158.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0082" type="building" color="176,164,148" fill="1" layer="1" shape="514.00,204.00 497.10,204.00 496.80,198.12 494.09,190.18 494.00,182.00 514.00,182.00 514.00,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0083" type="building" color="176,164,148" fill="1" layer="1" shape="514.00,228.00 496.93,228.00 497.10,206.00 514.00,206.00 514.00,228.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0084" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,252.00 494.69,244.07 496.86,230.00 514.00,230.00 514.00,252.00 494.00,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0085" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,254.00 514.00,254.00 514.00,276.00 494.00,276.00 494.00,254.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0086" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,278.00 514.00,278.00 514.00,300.00 494.00,300.00 494.00,278.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0087" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,302.00 514.00,302.00 514.00,324.00 494.00,324.00 494.00,302.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0088" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,326.00 514.00,326.00 514.00,348.00 494.00,348.00 494.00,326.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0089" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,350.00 514.00,350.00 514.00,372.00 494.00,372.00 494.00,350.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0090" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,374.00 514.00,374.00 514.00,396.00 494.00,396.00 494.00,374.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0091" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,398.00 514.00,398.00 514.00,420.00 494.00,420.00 494.00,398.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0092" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,422.00 514.00,422.00 514.00,444.00 494.00,444.00 494.00,422.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0093" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,446.00 514.00,446.00 514.00,468.00 494.00,468.00 494.00,446.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0094" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,470.00 514.00,470.00 514.00,492.00 494.00,492.00 494.00,470.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0095" type="building" color="176,164,148" fill="1" layer="1" shape="494.00,494.00 514.00,494.00 514.00,514.00 494.00,514.00 494.00,494.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0096" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,122.20 13.90,122.20 13.90,101.91 15.78,100.20 35.90,100.20 35.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0097" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,146.20 13.90,146.20 13.90,124.20 35.90,124.20 35.90,146.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0098" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,170.20 13.90,170.20 13.90,148.20 35.90,148.20 35.90,170.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0099" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,194.20 13.90,194.20 13.90,172.20 35.90,172.20 35.90,194.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0100" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,218.20 13.90,218.20 13.90,196.20 35.90,196.20 35.90,218.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0101" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,122.20 37.90,100.20 59.90,100.20 59.90,122.20 37.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0102" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,196.20 59.90,196.20 59.90,218.20 37.90,218.20 37.90,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0103" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,122.20 61.90,100.20 77.73,100.20 79.80,102.27 79.80,122.20 61.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0104" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,124.20 79.80,124.20 79.80,146.20 61.90,146.20 61.90,124.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0105" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,148.20 79.80,148.20 79.80,170.20 61.90,170.20 61.90,148.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0106" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,172.20 79.80,172.20 79.80,194.20 61.90,194.20 61.90,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0107" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,196.20 79.80,196.20 79.80,218.20 61.90,218.20 61.90,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0108" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,275.90 13.90,275.90 13.90,258.67 15.47,257.10 35.90,257.10 35.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0109" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,299.90 13.90,299.90 13.90,277.90 35.90,277.90 35.90,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0110" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,323.90 13.90,323.90 13.90,301.90 35.90,301.90 35.90,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0111" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,347.90 13.90,347.90 13.90,325.90 35.90,325.90 35.90,347.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0112" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,371.90 13.90,371.90 13.90,349.90 35.90,349.90 35.90,371.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0113" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,275.90 37.90,257.10 41.88,256.80 52.56,253.90 59.90,253.90 59.90,275.90 37.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0114" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,349.90 59.90,349.90 59.90,371.90 37.90,371.90 37.90,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0115" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,275.90 61.90,253.90 77.43,253.90 79.80,257.95 79.80,275.90 61.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0116" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,277.90 79.80,277.90 79.80,299.90 61.90,299.90 61.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0117" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,301.90 79.80,301.90 79.80,323.90 61.90,323.90 61.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0118" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,325.90 79.80,325.90 79.80,347.90 61.90,347.90 61.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0119" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,349.90 79.80,349.90 79.80,371.90 61.90,371.90 61.90,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0120" type="building" color="176,164,148" fill="1" layer="1" shape="36.70,60.70 20.07,60.70 22.24,55.48 28.47,45.29 34.11,38.70 36.70,38.70 36.70,60.70">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0121" type="building" color="176,164,148" fill="1" layer="1" shape="36.70,62.70 36.70,79.80 16.03,79.80 14.79,78.47 17.66,66.50 19.24,62.70 36.70,62.70">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0122" type="building" color="176,164,148" fill="1" layer="1" shape="38.70,36.70 38.70,34.11 45.29,28.47 55.48,22.24 60.70,20.07 60.70,36.70 38.70,36.70">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0123" type="building" color="176,164,148" fill="1" layer="1" shape="38.70,38.70 60.70,38.70 60.70,60.70 38.70,60.70 38.70,38.70">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0124" type="building" color="176,164,148" fill="1" layer="1" shape="60.70,62.70 60.70,79.80 38.70,79.80 38.70,62.70 60.70,62.70">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0125" type="building" color="176,164,148" fill="1" layer="1" shape="62.70,36.70 62.70,19.24 66.50,17.66 78.47,14.79 79.80,16.03 79.80,36.70 62.70,36.70">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0126" type="building" color="176,164,148" fill="1" layer="1" shape="62.70,38.70 79.80,38.70 79.80,60.70 62.70,60.70 62.70,38.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0127" type="building" color="176,164,148" fill="1" layer="1" shape="62.70,62.70 79.80,62.70 79.80,77.73 77.73,79.80 62.70,79.80 62.70,62.70">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0128" type="building" color="176,164,148" fill="1" layer="1" shape="36.70,422.20 21.27,422.20 17.66,413.50 14.79,401.53 16.03,400.20 36.70,400.20 36.70,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0129" type="building" color="176,164,148" fill="1" layer="1" shape="38.70,422.20 38.70,400.20 60.70,400.20 60.70,422.20 38.70,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0130" type="building" color="176,164,148" fill="1" layer="1" shape="60.70,446.20 39.06,446.20 38.70,445.89 38.70,424.20 60.70,424.20 60.70,446.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0131" type="building" color="176,164,148" fill="1" layer="1" shape="62.70,422.20 62.70,400.20 76.72,400.20 79.80,406.34 79.80,422.20 62.70,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0132" type="building" color="176,164,148" fill="1" layer="1" shape="62.70,424.20 79.80,424.20 79.80,446.20 62.70,446.20 62.70,424.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0133" type="building" color="176,164,148" fill="1" layer="1" shape="62.70,448.20 79.80,448.20 79.80,463.97 78.47,465.21 66.50,462.34 62.70,460.76 62.70,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0134" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,35.90 100.20,35.90 100.20,15.78 101.91,13.90 122.20,13.90 122.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0135" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,59.90 100.20,59.90 100.20,37.90 122.20,37.90 122.20,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0136" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,61.90 122.20,79.80 102.27,79.80 100.20,77.73 100.20,61.90 122.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0137" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,35.90 124.20,13.90 146.20,13.90 146.20,35.90 124.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0138" type="building" color="176,164,148" fill="1" layer="1" shape="146.20,61.90 146.20,79.80 124.20,79.80 124.20,61.90 146.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0139" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,35.90 148.20,13.90 170.20,13.90 170.20,35.90 148.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0140" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,61.90 170.20,79.80 148.20,79.80 148.20,61.90 170.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0141" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,35.90 172.20,13.90 194.20,13.90 194.20,35.90 172.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0142" type="building" color="176,164,148" fill="1" layer="1" shape="194.20,61.90 194.20,79.80 172.20,79.80 172.20,61.90 194.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0143" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,35.90 196.20,13.90 218.20,13.90 218.20,35.90 196.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0144" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,37.90 218.20,37.90 218.20,59.90 196.20,59.90 196.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0145" type="building" color="176,164,148" fill="1" layer="1" shape="218.20,61.90 218.20,79.80 196.20,79.80 196.20,61.90 218.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0146" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,122.20 100.20,122.20 100.20,102.27 102.27,100.20 122.20,100.20 122.20,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0147" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,146.20 100.20,146.20 100.20,124.20 122.20,124.20 122.20,146.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0148" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,170.20 100.20,170.20 100.20,148.20 122.20,148.20 122.20,170.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0149" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,194.20 100.20,194.20 100.20,172.20 122.20,172.20 122.20,194.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0150" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,218.20 100.20,218.20 100.20,196.20 122.20,196.20 122.20,218.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0151" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,122.20 124.20,100.20 146.20,100.20 146.20,122.20 124.20,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0152" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,196.20 146.20,196.20 146.20,218.20 124.20,218.20 124.20,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0153" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,122.20 148.20,100.20 170.20,100.20 170.20,122.20 148.20,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0154" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,196.20 170.20,196.20 170.20,218.20 148.20,218.20 148.20,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0155" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,122.20 172.20,100.20 194.20,100.20 194.20,122.20 172.20,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0156" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,196.20 194.20,196.20 194.20,218.20 172.20,218.20 172.20,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0157" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,122.20 196.20,100.20 218.20,100.20 218.20,122.20 196.20,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0158" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,124.20 218.20,124.20 218.20,146.20 196.20,146.20 196.20,124.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0159" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,148.20 218.20,148.20 218.20,170.20 196.20,170.20 196.20,148.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0160" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,172.20 218.20,172.20 218.20,194.20 196.20,194.20 196.20,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0161" type="building" color="176,164,148" fill="1" layer="1" shape="218.20,196.20 218.20,205.01 214.03,207.67 207.58,214.14 205.01,218.20 196.20,218.20 196.20,196.20 218.20,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0162" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,275.90 100.20,275.90 100.20,258.67 101.77,257.10 122.20,257.10 122.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0163" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,299.90 100.20,299.90 100.20,277.90 122.20,277.90 122.20,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0164" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,323.90 100.20,323.90 100.20,301.90 122.20,301.90 122.20,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0165" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,347.90 100.20,347.90 100.20,325.90 122.20,325.90 122.20,347.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0166" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,371.90 100.20,371.90 100.20,349.90 122.20,349.90 122.20,371.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0167" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,395.90 118.42,395.86 108.65,390.71 100.20,378.26 100.20,373.90 122.20,373.90 122.20,395.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0168" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,275.90 124.20,257.10 131.88,256.80 142.56,253.90 146.20,253.90 146.20,275.90 124.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0169" type="building" color="176,164,148" fill="1" layer="1" shape="146.20,373.90 146.20,390.79 136.58,395.86 124.20,395.90 124.20,373.90 146.20,373.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0170" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,275.90 148.20,253.90 170.20,253.90 170.20,275.90 148.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0171" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,349.90 170.20,349.90 170.20,371.90 148.20,371.90 148.20,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0172" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,275.90 172.20,253.90 194.20,253.90 194.20,275.90 172.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0173" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,325.90 194.20,325.90 194.20,347.90 172.20,347.90 172.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0174" type="building" color="176,164,148" fill="1" layer="1" shape="194.20,349.90 194.20,363.21 186.58,364.69 172.88,371.90 172.20,371.90 172.20,349.90 194.20,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0175" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,275.90 196.20,253.90 199.33,253.90 201.83,255.76 202.70,258.12 207.58,265.86 214.14,272.42 218.20,274.99 218.20,275.90 196.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0176" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,277.90 218.20,277.90 218.20,299.90 196.20,299.90 196.20,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0177" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,301.90 218.20,301.90 218.20,323.90 196.20,323.90 196.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0178" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,325.90 218.20,325.90 218.20,347.90 196.20,347.90 196.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0179" type="building" color="176,164,148" fill="1" layer="1" shape="218.20,349.90 218.20,364.63 202.50,361.62 196.20,362.82 196.20,349.90 218.20,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0180" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,428.37 100.20,428.37 100.20,409.32 111.58,415.31 122.20,417.37 122.20,428.37">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0181" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,452.37 100.20,452.37 100.20,430.37 122.20,430.37 122.20,452.37">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0182" type="building" color="176,164,148" fill="1" layer="1" shape="122.20,454.37 122.20,466.10 101.91,466.10 100.20,464.22 100.20,454.37 122.20,454.37">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0183" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,428.37 124.20,417.75 127.71,418.35 143.25,415.36 146.20,413.86 146.20,428.37 124.20,428.37">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0184" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,430.37 146.20,430.37 146.20,452.37 124.20,452.37 124.20,430.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0185" type="building" color="176,164,148" fill="1" layer="1" shape="146.20,454.37 146.20,466.10 124.20,466.10 124.20,454.37 146.20,454.37">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0186" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,428.37 148.20,412.80 159.72,406.37 170.20,406.37 170.20,428.37 148.20,428.37">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0187" type="building" color="176,164,148" fill="1" layer="1" shape="148.20,430.37 170.20,430.37 170.20,452.37 148.20,452.37 148.20,430.37">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0188" type="building" color="176,164,148" fill="1" layer="1" shape="170.20,454.37 170.20,466.10 148.20,466.10 148.20,454.37 170.20,454.37">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0189" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,404.37 172.20,397.38 182.89,389.69 194.20,383.99 194.20,404.37 172.20,404.37">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0190" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,406.37 194.20,406.37 194.20,428.37 172.20,428.37 172.20,406.37">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0191" type="building" color="176,164,148" fill="1" layer="1" shape="172.20,430.37 194.20,430.37 194.20,452.37 172.20,452.37 172.20,430.37">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0192" type="building" color="176,164,148" fill="1" layer="1" shape="194.20,454.37 194.20,466.10 172.20,466.10 172.20,454.37 194.20,454.37">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0193" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,404.37 196.20,383.61 202.50,382.39 211.58,384.14 217.27,387.14 218.20,389.39 218.20,404.37 196.20,404.37">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0194" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,406.37 218.20,406.37 218.20,428.37 196.20,428.37 196.20,406.37">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0195" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,430.37 218.20,430.37 218.20,452.37 196.20,452.37 196.20,430.37">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0196" type="building" color="176,164,148" fill="1" layer="1" shape="218.20,454.37 218.20,466.10 196.20,466.10 196.20,454.37 218.20,454.37">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0197" type="building" color="176,164,148" fill="1" layer="1" shape="216.88,238.71 219.31,230.03 222.04,225.68 225.68,222.04 230.04,219.30 238.71,216.88 238.71,238.71 216.88,238.71">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0198" type="building" color="176,164,148" fill="1" layer="1" shape="216.79,240.71 238.71,240.71 238.71,262.71 236.44,262.71 230.03,260.69 225.68,257.96 222.04,254.32 219.30,249.96 216.79,240.71">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0199" type="building" color="176,164,148" fill="1" layer="1" shape="240.71,216.79 249.97,219.31 254.32,222.04 257.96,225.68 260.70,230.04 262.71,236.44 262.71,238.71 240.71,238.71 240.71,216.79">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0200" type="building" color="176,164,148" fill="1" layer="1" shape="262.71,240.71 262.71,243.56 260.69,249.97 257.96,254.32 254.32,257.96 249.96,260.70 243.56,262.71 240.71,262.71 240.71,240.71 262.71,240.71">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0201" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,35.90 253.90,35.90 253.90,15.47 255.47,13.90 275.90,13.90 275.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0202" type="building" color="176,164,148" fill="1" layer="1" shape="254.01,37.90 275.90,37.90 275.90,59.90 257.10,59.90 256.80,48.12 254.01,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0203" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,61.90 275.90,79.80 258.67,79.80 257.10,78.23 257.10,61.90 275.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0204" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,35.90 277.90,13.90 299.90,13.90 299.90,35.90 277.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0205" type="building" color="176,164,148" fill="1" layer="1" shape="299.90,61.90 299.90,79.80 277.90,79.80 277.90,61.90 299.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0206" type="building" color="176,164,148" fill="1" layer="1" shape="301.90,35.90 301.90,13.90 323.90,13.90 323.90,35.90 301.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0207" type="building" color="176,164,148" fill="1" layer="1" shape="323.90,61.90 323.90,79.80 301.90,79.80 301.90,61.90 323.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0208" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,35.90 325.90,13.90 347.90,13.90 347.90,35.90 325.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0209" type="building" color="176,164,148" fill="1" layer="1" shape="347.90,61.90 347.90,79.80 325.90,79.80 325.90,61.90 347.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0210" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,35.90 349.90,13.90 371.90,13.90 371.90,35.90 349.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0211" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,37.90 371.90,37.90 371.90,59.90 349.90,59.90 349.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0212" type="building" color="176,164,148" fill="1" layer="1" shape="371.90,61.90 371.90,79.80 349.90,79.80 349.90,61.90 371.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0213" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,122.20 253.90,122.20 253.90,102.57 257.95,100.20 275.90,100.20 275.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0214" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,146.20 253.90,146.20 253.90,124.20 275.90,124.20 275.90,146.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0215" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,170.20 253.90,170.20 253.90,148.20 275.90,148.20 275.90,170.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0216" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,194.20 253.90,194.20 253.90,172.20 275.90,172.20 275.90,194.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0217" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,218.20 274.99,218.20 272.42,214.14 265.86,207.58 258.12,202.70 255.76,201.84 253.90,199.33 253.90,196.20 275.90,196.20 275.90,218.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0218" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,122.20 277.90,100.20 299.90,100.20 299.90,122.20 277.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0219" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,196.20 299.90,196.20 299.90,218.20 277.90,218.20 277.90,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0220" type="building" color="176,164,148" fill="1" layer="1" shape="301.90,122.20 301.90,100.20 323.90,100.20 323.90,122.20 301.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0221" type="building" color="176,164,148" fill="1" layer="1" shape="301.90,196.20 323.90,196.20 323.90,218.20 301.90,218.20 301.90,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0222" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,122.20 325.90,100.20 347.90,100.20 347.90,122.20 325.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0223" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,172.20 347.90,172.20 347.90,194.20 325.90,194.20 325.90,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0224" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,196.20 347.90,196.20 347.90,218.20 325.90,218.20 325.90,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0225" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,122.20 349.90,100.20 371.90,100.20 371.90,122.20 349.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0226" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,148.20 371.90,148.20 371.90,170.20 349.90,170.20 349.90,148.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0227" type="building" color="176,164,148" fill="1" layer="1" shape="371.90,172.20 371.90,172.88 364.69,186.58 363.21,194.20 349.90,194.20 349.90,172.20 371.90,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0228" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,196.20 362.82,196.20 361.62,202.50 364.63,218.20 349.90,218.20 349.90,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0229" type="building" color="176,164,148" fill="1" layer="1" shape="373.90,122.20 373.90,100.20 378.26,100.20 390.71,108.65 395.86,118.42 395.90,122.20 373.90,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0230" type="building" color="176,164,148" fill="1" layer="1" shape="395.90,124.20 395.86,136.58 390.79,146.20 373.90,146.20 373.90,124.20 395.90,124.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0231" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,299.90 253.90,299.90 253.90,280.67 255.76,278.17 275.90,277.90 275.90,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0232" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,323.90 253.90,323.90 253.90,301.90 275.90,301.90 275.90,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0233" type="building" color="176,164,148" fill="1" layer="1" shape="256.75,347.90 253.90,337.44 253.90,325.90 275.90,325.90 275.90,347.90 256.75,347.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0234" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,371.90 257.14,371.90 256.95,349.90 275.90,349.90 275.90,371.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0235" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,275.90 278.16,255.76 280.67,253.90 299.90,253.90 299.90,275.90 277.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0236" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,277.90 299.90,277.90 299.90,299.90 277.90,299.90 277.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0237" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,349.90 299.90,349.90 299.90,371.90 277.90,371.90 277.90,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0238" type="building" color="176,164,148" fill="1" layer="1" shape="301.90,275.90 301.90,253.90 323.90,253.90 323.90,275.90 301.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0239" type="building" color="176,164,148" fill="1" layer="1" shape="301.90,349.90 323.90,349.90 323.90,371.90 301.90,371.90 301.90,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0240" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,275.90 325.90,253.90 347.90,253.90 347.90,275.90 325.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0241" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,349.90 347.90,349.90 347.90,371.90 325.90,371.90 325.90,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0242" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,275.90 349.90,253.90 369.54,253.90 371.90,255.20 371.90,275.90 349.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0243" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,277.90 371.90,277.90 371.90,299.90 349.90,299.90 349.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0244" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,301.90 371.90,301.90 371.90,323.90 349.90,323.90 349.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0245" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,325.90 371.90,325.90 371.90,347.90 349.90,347.90 349.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0246" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,349.90 371.90,349.90 371.90,371.90 349.90,371.90 349.90,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0247" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,422.20 253.90,422.20 253.90,402.57 257.95,400.20 275.90,400.20 275.90,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0248" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,446.20 257.10,446.20 256.80,438.12 253.90,427.44 253.90,424.20 275.90,424.20 275.90,446.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0249" type="building" color="176,164,148" fill="1" layer="1" shape="275.90,448.20 275.90,466.10 258.67,466.10 257.10,464.53 257.10,448.20 275.90,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0250" type="building" color="176,164,148" fill="1" layer="1" shape="277.90,422.20 277.90,400.20 299.90,400.20 299.90,422.20 277.90,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0251" type="building" color="176,164,148" fill="1" layer="1" shape="299.90,448.20 299.90,466.10 277.90,466.10 277.90,448.20 299.90,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0252" type="building" color="176,164,148" fill="1" layer="1" shape="301.90,422.20 301.90,400.20 323.90,400.20 323.90,422.20 301.90,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0253" type="building" color="176,164,148" fill="1" layer="1" shape="323.90,448.20 323.90,466.10 301.90,466.10 301.90,448.20 323.90,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0254" type="building" color="176,164,148" fill="1" layer="1" shape="325.90,422.20 325.90,400.20 347.90,400.20 347.90,422.20 325.90,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0255" type="building" color="176,164,148" fill="1" layer="1" shape="347.90,448.20 347.90,466.10 325.90,466.10 325.90,448.20 347.90,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0256" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,422.20 349.90,400.20 371.90,400.20 371.90,422.20 349.90,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0257" type="building" color="176,164,148" fill="1" layer="1" shape="349.90,424.20 371.90,424.20 371.90,446.20 349.90,446.20 349.90,424.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0258" type="building" color="176,164,148" fill="1" layer="1" shape="371.90,448.20 371.90,466.10 349.90,466.10 349.90,448.20 371.90,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0259" type="building" color="176,164,148" fill="1" layer="1" shape="404.37,194.20 383.99,194.20 389.69,182.89 397.38,172.20 404.37,172.20 404.37,194.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0260" type="building" color="176,164,148" fill="1" layer="1" shape="404.37,218.20 390.64,218.20 385.72,214.57 384.14,211.58 382.39,202.50 383.61,196.20 404.37,196.20 404.37,218.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0261" type="building" color="176,164,148" fill="1" layer="1" shape="428.37,122.20 417.37,122.20 415.31,111.58 409.32,100.20 428.37,100.20 428.37,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0262" type="building" color="176,164,148" fill="1" layer="1" shape="428.37,146.20 413.86,146.20 415.36,143.25 418.35,127.71 417.75,124.20 428.37,124.20 428.37,146.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0263" type="building" color="176,164,148" fill="1" layer="1" shape="406.37,170.20 406.37,159.72 412.80,148.20 428.37,148.20 428.37,170.20 406.37,170.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0264" type="building" color="176,164,148" fill="1" layer="1" shape="406.37,172.20 428.37,172.20 428.37,194.20 406.37,194.20 406.37,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0265" type="building" color="176,164,148" fill="1" layer="1" shape="406.37,196.20 428.37,196.20 428.37,218.20 406.37,218.20 406.37,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0266" type="building" color="176,164,148" fill="1" layer="1" shape="430.37,122.20 430.37,100.20 452.37,100.20 452.37,122.20 430.37,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0267" type="building" color="176,164,148" fill="1" layer="1" shape="430.37,124.20 452.37,124.20 452.37,146.20 430.37,146.20 430.37,124.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0268" type="building" color="176,164,148" fill="1" layer="1" shape="430.37,148.20 452.37,148.20 452.37,170.20 430.37,170.20 430.37,148.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0269" type="building" color="176,164,148" fill="1" layer="1" shape="430.37,172.20 452.37,172.20 452.37,194.20 430.37,194.20 430.37,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0270" type="building" color="176,164,148" fill="1" layer="1" shape="430.37,196.20 452.37,196.20 452.37,218.20 430.37,218.20 430.37,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0271" type="building" color="176,164,148" fill="1" layer="1" shape="454.37,122.20 454.37,100.20 464.22,100.20 466.10,101.91 466.10,122.20 454.37,122.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0272" type="building" color="176,164,148" fill="1" layer="1" shape="454.37,124.20 466.10,124.20 466.10,146.20 454.37,146.20 454.37,124.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0273" type="building" color="176,164,148" fill="1" layer="1" shape="454.37,148.20 466.10,148.20 466.10,170.20 454.37,170.20 454.37,148.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0274" type="building" color="176,164,148" fill="1" layer="1" shape="454.37,172.20 466.10,172.20 466.10,194.20 454.37,194.20 454.37,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0275" type="building" color="176,164,148" fill="1" layer="1" shape="454.37,196.20 466.10,196.20 466.10,218.20 454.37,218.20 454.37,196.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0276" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,36.70 400.20,36.70 400.20,16.03 401.53,14.79 413.50,17.66 422.20,21.27 422.20,36.70">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0277" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,60.70 400.20,60.70 400.20,38.70 422.20,38.70 422.20,60.70">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0278" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,62.70 422.20,79.80 406.34,79.80 400.20,76.72 400.20,62.70 422.20,62.70">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0279" type="building" color="176,164,148" fill="1" layer="1" shape="424.20,38.70 445.89,38.70 446.20,39.06 446.20,60.70 424.20,60.70 424.20,38.70">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0280" type="building" color="176,164,148" fill="1" layer="1" shape="446.20,62.70 446.20,79.80 424.20,79.80 424.20,62.70 446.20,62.70">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0281" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,62.70 460.76,62.70 462.34,66.50 465.21,78.47 463.97,79.80 448.20,79.80 448.20,62.70">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0282" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,275.90 400.20,275.90 400.20,258.67 401.77,257.10 422.20,257.10 422.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0283" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,299.90 400.20,299.90 400.20,277.90 422.20,277.90 422.20,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0284" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,323.90 400.20,323.90 400.20,301.90 422.20,301.90 422.20,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0285" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,347.90 400.20,347.90 400.20,325.90 422.20,325.90 422.20,347.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0286" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,371.90 400.20,371.90 400.20,349.90 422.20,349.90 422.20,371.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0287" type="building" color="176,164,148" fill="1" layer="1" shape="424.20,275.90 424.20,257.10 431.88,256.80 442.56,253.90 446.20,253.90 446.20,275.90 424.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0288" type="building" color="176,164,148" fill="1" layer="1" shape="424.20,349.90 446.20,349.90 446.20,371.90 424.20,371.90 424.20,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0289" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,275.90 448.20,253.90 464.53,253.90 466.10,255.47 466.10,275.90 448.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0290" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,277.90 466.10,277.90 466.10,299.90 448.20,299.90 448.20,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0291" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,301.90 466.10,301.90 466.10,323.90 448.20,323.90 448.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0292" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,325.90 466.10,325.90 466.10,347.90 448.20,347.90 448.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0293" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,349.90 466.10,349.90 466.10,371.90 448.20,371.90 448.20,349.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0294" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,422.20 400.20,422.20 400.20,402.27 402.27,400.20 422.20,400.20 422.20,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0295" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,446.20 400.20,446.20 400.20,424.20 422.20,424.20 422.20,446.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0296" type="building" color="176,164,148" fill="1" layer="1" shape="422.20,448.20 422.20,458.73 413.50,462.34 401.53,465.21 400.20,463.97 400.20,448.20 422.20,448.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0297" type="building" color="176,164,148" fill="1" layer="1" shape="424.20,422.20 424.20,400.20 446.20,400.20 446.20,422.20 424.20,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0298" type="building" color="176,164,148" fill="1" layer="1" shape="446.20,424.20 446.20,440.94 443.78,443.78 440.94,446.20 424.20,446.20 424.20,424.20 446.20,424.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0299" type="building" color="176,164,148" fill="1" layer="1" shape="448.20,422.20 448.20,400.20 463.97,400.20 465.21,401.53 462.34,413.50 458.73,422.20 448.20,422.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="traffic_light_pole_0000" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="9.75,225.92 9.75,226.28 9.40,226.28 9.40,225.92 9.75,225.92">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0001" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="-12.60,256.93 -12.60,257.28 -12.95,257.28 -12.95,256.93 -12.60,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0002" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="14.07,252.60 14.07,252.95 13.72,252.95 13.72,252.60 14.07,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0003" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="79.97,227.05 79.97,227.40 79.62,227.40 79.62,227.05 79.97,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0004" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="96.05,222.72 96.05,223.08 95.70,223.08 95.70,222.72 96.05,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0005" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="84.30,256.93 84.30,257.28 83.95,257.28 83.95,256.93 84.30,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0006" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="100.38,252.60 100.38,252.95 100.03,252.95 100.03,252.60 100.38,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0007" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="223.08,-12.95 223.08,-12.60 222.72,-12.60 222.72,-12.95 223.08,-12.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0008" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="227.40,13.72 227.40,14.07 227.05,14.07 227.05,13.72 227.40,13.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0009" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="254.08,9.40 254.08,9.75 253.72,9.75 253.72,9.40 254.08,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0010" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="223.08,83.95 223.08,84.30 222.72,84.30 222.72,83.95 223.08,83.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0011" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="252.95,79.62 252.95,79.97 252.60,79.97 252.60,79.62 252.95,79.62">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0012" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="257.28,95.70 257.28,96.05 256.93,96.05 256.93,95.70 257.28,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0013" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="227.40,100.03 227.40,100.38 227.05,100.38 227.05,100.03 227.40,100.03">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0014" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="227.12,373.89 227.12,374.24 226.77,374.24 226.77,373.89 227.12,373.89">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0015" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="227.40,400.02 227.40,400.38 227.05,400.38 227.05,400.02 227.40,400.02">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0016" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="257.28,395.70 257.28,396.05 256.93,396.05 256.93,395.70 257.28,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0017" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="252.95,372.00 252.95,372.36 252.60,372.36 252.60,372.00 252.95,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0018" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="226.28,470.25 226.28,470.60 225.92,470.60 225.92,470.25 226.28,470.25">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0019" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="252.95,465.93 252.95,466.28 252.60,466.28 252.60,465.93 252.95,465.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0020" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="257.28,492.60 257.28,492.95 256.93,492.95 256.93,492.60 257.28,492.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0021" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="382.36,216.98 382.36,217.33 382.01,217.33 382.01,216.98 382.36,216.98">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0022" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="384.30,256.93 384.30,257.28 383.95,257.28 383.95,256.93 384.30,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0023" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="400.38,252.60 400.38,252.95 400.02,252.95 400.02,252.60 400.38,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0024" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="370.50,227.05 370.50,227.40 370.15,227.40 370.15,227.05 370.50,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0025" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="466.28,227.05 466.28,227.40 465.93,227.40 465.93,227.05 466.28,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0026" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="492.95,222.72 492.95,223.08 492.60,223.08 492.60,222.72 492.95,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0027" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="470.60,253.72 470.60,254.08 470.25,254.08 470.25,253.72 470.60,253.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="tree_0000" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,106.70 10.11,106.91 9.90,107.00 9.69,106.91 9.60,106.70 9.69,106.49 9.90,106.40 10.11,106.49 10.20,106.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0001" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,120.70 10.11,120.91 9.90,121.00 9.69,120.91 9.60,120.70 9.69,120.49 9.90,120.40 10.11,120.49 10.20,120.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0002" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,134.70 10.11,134.91 9.90,135.00 9.69,134.91 9.60,134.70 9.69,134.49 9.90,134.40 10.11,134.49 10.20,134.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0003" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,148.70 10.11,148.91 9.90,149.00 9.69,148.91 9.60,148.70 9.69,148.49 9.90,148.40 10.11,148.49 10.20,148.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0004" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,162.70 10.11,162.91 9.90,163.00 9.69,162.91 9.60,162.70 9.69,162.49 9.90,162.40 10.11,162.49 10.20,162.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0005" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,176.70 10.11,176.91 9.90,177.00 9.69,176.91 9.60,176.70 9.69,176.49 9.90,176.40 10.11,176.49 10.20,176.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0006" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,190.70 10.11,190.91 9.90,191.00 9.69,190.91 9.60,190.70 9.69,190.49 9.90,190.40 10.11,190.49 10.20,190.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0007" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,204.70 10.11,204.91 9.90,205.00 9.69,204.91 9.60,204.70 9.69,204.49 9.90,204.40 10.11,204.49 10.20,204.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0008" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,218.70 10.11,218.91 9.90,219.00 9.69,218.91 9.60,218.70 9.69,218.49 9.90,218.40 10.11,218.49 10.20,218.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0000" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,110.37 9.48,110.45 9.40,110.49 9.32,110.45 9.28,110.37 9.32,110.28 9.40,110.25 9.48,110.28 9.52,110.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0001" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,142.37 9.48,142.45 9.40,142.49 9.32,142.45 9.28,142.37 9.32,142.28 9.40,142.25 9.48,142.28 9.52,142.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0002" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,174.37 9.48,174.45 9.40,174.49 9.32,174.45 9.28,174.37 9.32,174.28 9.40,174.25 9.48,174.28 9.52,174.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0009" type="tree" color="46,125,50" fill="1" layer="3" shape="-7.81,71.91 -7.90,72.13 -8.11,72.21 -8.32,72.13 -8.41,71.91 -8.32,71.70 -8.11,71.61 -7.90,71.70 -7.81,71.91">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0010" type="tree" color="46,125,50" fill="1" layer="3" shape="-4.42,58.34 -4.51,58.55 -4.72,58.64 -4.93,58.55 -5.02,58.34 -4.93,58.13 -4.72,58.04 -4.51,58.13 -4.42,58.34">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0011" type="tree" color="46,125,50" fill="1" layer="3" shape="0.94,45.41 0.85,45.62 0.64,45.71 0.42,45.62 0.34,45.41 0.42,45.19 0.64,45.11 0.85,45.19 0.94,45.41">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0012" type="tree" color="46,125,50" fill="1" layer="3" shape="8.14,33.41 8.05,33.62 7.84,33.71 7.62,33.62 7.54,33.41 7.62,33.20 7.84,33.11 8.05,33.20 8.14,33.41">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0013" type="tree" color="46,125,50" fill="1" layer="3" shape="16.91,22.53 16.82,22.74 16.61,22.83 16.39,22.74 16.31,22.53 16.39,22.32 16.61,22.23 16.82,22.32 16.91,22.53">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0014" type="tree" color="46,125,50" fill="1" layer="3" shape="27.09,12.97 27.00,13.18 26.79,13.27 26.58,13.18 26.49,12.97 26.58,12.76 26.79,12.67 27.00,12.76 27.09,12.97">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0015" type="tree" color="46,125,50" fill="1" layer="3" shape="38.48,4.91 38.40,5.12 38.18,5.21 37.97,5.12 37.88,4.91 37.97,4.70 38.18,4.61 38.40,4.70 38.48,4.91">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0016" type="tree" color="46,125,50" fill="1" layer="3" shape="50.88,-1.51 50.79,-1.30 50.58,-1.21 50.37,-1.30 50.28,-1.51 50.37,-1.72 50.58,-1.81 50.79,-1.72 50.88,-1.51">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0017" type="tree" color="46,125,50" fill="1" layer="3" shape="64.04,-6.15 63.96,-5.94 63.74,-5.85 63.53,-5.94 63.44,-6.15 63.53,-6.37 63.74,-6.45 63.96,-6.37 64.04,-6.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0003" type="pole" color="90,90,100" fill="1" layer="4" shape="-6.63,68.39 -6.67,68.47 -6.75,68.51 -6.84,68.47 -6.87,68.39 -6.84,68.30 -6.75,68.27 -6.67,68.30 -6.63,68.39">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0004" type="pole" color="90,90,100" fill="1" layer="4" shape="5.20,38.87 5.16,38.96 5.08,38.99 4.99,38.96 4.96,38.87 4.99,38.79 5.08,38.75 5.16,38.79 5.20,38.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0005" type="pole" color="90,90,100" fill="1" layer="4" shape="25.76,14.61 25.72,14.70 25.64,14.73 25.55,14.70 25.52,14.61 25.55,14.53 25.64,14.49 25.72,14.53 25.76,14.61">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0006" type="pole" color="90,90,100" fill="1" layer="4" shape="52.94,-1.89 52.90,-1.81 52.82,-1.77 52.73,-1.81 52.70,-1.89 52.73,-1.98 52.82,-2.01 52.90,-1.98 52.94,-1.89">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0018" type="tree" color="46,125,50" fill="1" layer="3" shape="21.14,83.80 21.05,84.01 20.84,84.10 20.63,84.01 20.54,83.80 20.63,83.59 20.84,83.50 21.05,83.59 21.14,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0019" type="tree" color="46,125,50" fill="1" layer="3" shape="35.14,83.80 35.05,84.01 34.84,84.10 34.63,84.01 34.54,83.80 34.63,83.59 34.84,83.50 35.05,83.59 35.14,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0020" type="tree" color="46,125,50" fill="1" layer="3" shape="49.14,83.80 49.05,84.01 48.84,84.10 48.63,84.01 48.54,83.80 48.63,83.59 48.84,83.50 49.05,83.59 49.14,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0021" type="tree" color="46,125,50" fill="1" layer="3" shape="63.14,83.80 63.05,84.01 62.84,84.10 62.63,84.01 62.54,83.80 62.63,83.59 62.84,83.50 63.05,83.59 63.14,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0007" type="pole" color="90,90,100" fill="1" layer="4" shape="24.63,84.30 24.59,84.38 24.51,84.42 24.42,84.38 24.39,84.30 24.42,84.22 24.51,84.18 24.59,84.22 24.63,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0008" type="pole" color="90,90,100" fill="1" layer="4" shape="56.63,84.30 56.59,84.38 56.51,84.42 56.42,84.38 56.39,84.30 56.42,84.22 56.51,84.18 56.59,84.22 56.63,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0022" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,219.60 -9.69,219.81 -9.90,219.90 -10.11,219.81 -10.20,219.60 -10.11,219.39 -9.90,219.30 -9.69,219.39 -9.60,219.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0023" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,205.60 -9.69,205.81 -9.90,205.90 -10.11,205.81 -10.20,205.60 -10.11,205.39 -9.90,205.30 -9.69,205.39 -9.60,205.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0024" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,191.60 -9.69,191.81 -9.90,191.90 -10.11,191.81 -10.20,191.60 -10.11,191.39 -9.90,191.30 -9.69,191.39 -9.60,191.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0025" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,177.60 -9.69,177.81 -9.90,177.90 -10.11,177.81 -10.20,177.60 -10.11,177.39 -9.90,177.30 -9.69,177.39 -9.60,177.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0026" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,163.60 -9.69,163.81 -9.90,163.90 -10.11,163.81 -10.20,163.60 -10.11,163.39 -9.90,163.30 -9.69,163.39 -9.60,163.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0027" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,149.60 -9.69,149.81 -9.90,149.90 -10.11,149.81 -10.20,149.60 -10.11,149.39 -9.90,149.30 -9.69,149.39 -9.60,149.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0028" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,135.60 -9.69,135.81 -9.90,135.90 -10.11,135.81 -10.20,135.60 -10.11,135.39 -9.90,135.30 -9.69,135.39 -9.60,135.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0029" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,121.60 -9.69,121.81 -9.90,121.90 -10.11,121.81 -10.20,121.60 -10.11,121.39 -9.90,121.30 -9.69,121.39 -9.60,121.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0030" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,107.60 -9.69,107.81 -9.90,107.90 -10.11,107.81 -10.20,107.60 -10.11,107.39 -9.90,107.30 -9.69,107.39 -9.60,107.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0009" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,215.93 -9.32,216.02 -9.40,216.05 -9.48,216.02 -9.52,215.93 -9.48,215.85 -9.40,215.81 -9.32,215.85 -9.28,215.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0010" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,183.93 -9.32,184.02 -9.40,184.05 -9.48,184.02 -9.52,183.93 -9.48,183.85 -9.40,183.81 -9.32,183.85 -9.28,183.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0011" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,151.93 -9.32,152.02 -9.40,152.05 -9.48,152.02 -9.52,151.93 -9.48,151.85 -9.40,151.81 -9.32,151.85 -9.28,151.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0031" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,263.60 10.11,263.81 9.90,263.90 9.69,263.81 9.60,263.60 9.69,263.39 9.90,263.30 10.11,263.39 10.20,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0032" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,277.60 10.11,277.81 9.90,277.90 9.69,277.81 9.60,277.60 9.69,277.39 9.90,277.30 10.11,277.39 10.20,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0033" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,291.60 10.11,291.81 9.90,291.90 9.69,291.81 9.60,291.60 9.69,291.39 9.90,291.30 10.11,291.39 10.20,291.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0034" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,305.60 10.11,305.81 9.90,305.90 9.69,305.81 9.60,305.60 9.69,305.39 9.90,305.30 10.11,305.39 10.20,305.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0035" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,319.60 10.11,319.81 9.90,319.90 9.69,319.81 9.60,319.60 9.69,319.39 9.90,319.30 10.11,319.39 10.20,319.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0036" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,333.60 10.11,333.81 9.90,333.90 9.69,333.81 9.60,333.60 9.69,333.39 9.90,333.30 10.11,333.39 10.20,333.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0037" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,347.60 10.11,347.81 9.90,347.90 9.69,347.81 9.60,347.60 9.69,347.39 9.90,347.30 10.11,347.39 10.20,347.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0038" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,361.60 10.11,361.81 9.90,361.90 9.69,361.81 9.60,361.60 9.69,361.39 9.90,361.30 10.11,361.39 10.20,361.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0039" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,375.60 10.11,375.81 9.90,375.90 9.69,375.81 9.60,375.60 9.69,375.39 9.90,375.30 10.11,375.39 10.20,375.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0012" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,267.27 9.48,267.35 9.40,267.39 9.32,267.35 9.28,267.27 9.32,267.18 9.40,267.15 9.48,267.18 9.52,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0013" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,299.27 9.48,299.35 9.40,299.39 9.32,299.35 9.28,299.27 9.32,299.18 9.40,299.15 9.48,299.18 9.52,299.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0014" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,331.27 9.48,331.35 9.40,331.39 9.32,331.35 9.28,331.27 9.32,331.18 9.40,331.15 9.48,331.18 9.52,331.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0040" type="tree" color="46,125,50" fill="1" layer="3" shape="59.30,226.90 59.21,227.11 59.00,227.20 58.79,227.11 58.70,226.90 58.79,226.69 59.00,226.60 59.21,226.69 59.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0041" type="tree" color="46,125,50" fill="1" layer="3" shape="73.30,226.90 73.21,227.11 73.00,227.20 72.79,227.11 72.70,226.90 72.79,226.69 73.00,226.60 73.21,226.69 73.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0042" type="tree" color="46,125,50" fill="1" layer="3" shape="20.70,230.10 20.61,230.31 20.40,230.40 20.19,230.31 20.10,230.10 20.19,229.89 20.40,229.80 20.61,229.89 20.70,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0043" type="tree" color="46,125,50" fill="1" layer="3" shape="34.70,230.10 34.61,230.31 34.40,230.40 34.19,230.31 34.10,230.10 34.19,229.89 34.40,229.80 34.61,229.89 34.70,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0044" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,271.00 -12.89,271.21 -13.10,271.30 -13.31,271.21 -13.40,271.00 -13.31,270.79 -13.10,270.70 -12.89,270.79 -12.80,271.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0045" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,373.30 -9.69,373.51 -9.90,373.60 -10.11,373.51 -10.20,373.30 -10.11,373.09 -9.90,373.00 -9.69,373.09 -9.60,373.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0046" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,359.30 -9.69,359.51 -9.90,359.60 -10.11,359.51 -10.20,359.30 -10.11,359.09 -9.90,359.00 -9.69,359.09 -9.60,359.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0047" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,345.30 -9.69,345.51 -9.90,345.60 -10.11,345.51 -10.20,345.30 -10.11,345.09 -9.90,345.00 -9.69,345.09 -9.60,345.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0048" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,331.30 -9.69,331.51 -9.90,331.60 -10.11,331.51 -10.20,331.30 -10.11,331.09 -9.90,331.00 -9.69,331.09 -9.60,331.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0049" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,317.30 -9.69,317.51 -9.90,317.60 -10.11,317.51 -10.20,317.30 -10.11,317.09 -9.90,317.00 -9.69,317.09 -9.60,317.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0050" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,303.30 -9.69,303.51 -9.90,303.60 -10.11,303.51 -10.20,303.30 -10.11,303.09 -9.90,303.00 -9.69,303.09 -9.60,303.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0015" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,369.63 -9.32,369.72 -9.40,369.75 -9.48,369.72 -9.52,369.63 -9.48,369.55 -9.40,369.51 -9.32,369.55 -9.28,369.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0016" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,337.63 -9.32,337.72 -9.40,337.75 -9.48,337.72 -9.52,337.63 -9.48,337.55 -9.40,337.51 -9.32,337.55 -9.28,337.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0017" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,305.63 -9.32,305.72 -9.40,305.75 -9.48,305.72 -9.52,305.63 -9.48,305.55 -9.40,305.51 -9.32,305.55 -9.28,305.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0051" type="tree" color="46,125,50" fill="1" layer="3" shape="21.14,383.80 21.05,384.01 20.84,384.10 20.63,384.01 20.54,383.80 20.63,383.59 20.84,383.50 21.05,383.59 21.14,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0052" type="tree" color="46,125,50" fill="1" layer="3" shape="35.14,383.80 35.05,384.01 34.84,384.10 34.63,384.01 34.54,383.80 34.63,383.59 34.84,383.50 35.05,383.59 35.14,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0053" type="tree" color="46,125,50" fill="1" layer="3" shape="49.14,383.80 49.05,384.01 48.84,384.10 48.63,384.01 48.54,383.80 48.63,383.59 48.84,383.50 49.05,383.59 49.14,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0054" type="tree" color="46,125,50" fill="1" layer="3" shape="63.14,383.80 63.05,384.01 62.84,384.10 62.63,384.01 62.54,383.80 62.63,383.59 62.84,383.50 63.05,383.59 63.14,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0018" type="pole" color="90,90,100" fill="1" layer="4" shape="24.63,384.30 24.59,384.38 24.51,384.42 24.42,384.38 24.39,384.30 24.42,384.22 24.51,384.18 24.59,384.22 24.63,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0019" type="pole" color="90,90,100" fill="1" layer="4" shape="56.63,384.30 56.59,384.38 56.51,384.42 56.42,384.38 56.39,384.30 56.42,384.22 56.51,384.18 56.59,384.22 56.63,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0055" type="tree" color="46,125,50" fill="1" layer="3" shape="12.17,406.49 12.08,406.70 11.87,406.79 11.66,406.70 11.57,406.49 11.66,406.27 11.87,406.19 12.08,406.27 12.17,406.49">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0056" type="tree" color="46,125,50" fill="1" layer="3" shape="16.26,419.83 16.17,420.04 15.96,420.13 15.75,420.04 15.66,419.83 15.75,419.62 15.96,419.53 16.17,419.62 16.26,419.83">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0057" type="tree" color="46,125,50" fill="1" layer="3" shape="22.59,432.27 22.50,432.48 22.29,432.57 22.08,432.48 21.99,432.27 22.08,432.06 22.29,431.97 22.50,432.06 22.59,432.27">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0058" type="tree" color="46,125,50" fill="1" layer="3" shape="30.97,443.43 30.88,443.65 30.67,443.73 30.46,443.65 30.37,443.43 30.46,443.22 30.67,443.13 30.88,443.22 30.97,443.43">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0059" type="tree" color="46,125,50" fill="1" layer="3" shape="41.15,452.99 41.06,453.20 40.85,453.29 40.64,453.20 40.55,452.99 40.64,452.78 40.85,452.69 41.06,452.78 41.15,452.99">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0060" type="tree" color="46,125,50" fill="1" layer="3" shape="52.83,460.65 52.75,460.86 52.53,460.95 52.32,460.86 52.23,460.65 52.32,460.44 52.53,460.35 52.75,460.44 52.83,460.65">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0061" type="tree" color="46,125,50" fill="1" layer="3" shape="65.68,466.18 65.59,466.39 65.38,466.48 65.17,466.39 65.08,466.18 65.17,465.97 65.38,465.88 65.59,465.97 65.68,466.18">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0020" type="pole" color="90,90,100" fill="1" layer="4" shape="12.34,410.09 12.30,410.18 12.22,410.21 12.13,410.18 12.10,410.09 12.13,410.01 12.22,409.97 12.30,410.01 12.34,410.09">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0021" type="pole" color="90,90,100" fill="1" layer="4" shape="26.09,438.70 26.05,438.79 25.97,438.82 25.88,438.79 25.85,438.70 25.88,438.62 25.97,438.58 26.05,438.62 26.09,438.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0022" type="pole" color="90,90,100" fill="1" layer="4" shape="50.00,459.61 49.96,459.70 49.88,459.73 49.79,459.70 49.76,459.61 49.79,459.53 49.88,459.49 49.96,459.53 50.00,459.61">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0062" type="tree" color="46,125,50" fill="1" layer="3" shape="73.81,11.87 73.73,12.08 73.51,12.17 73.30,12.08 73.21,11.87 73.30,11.66 73.51,11.57 73.73,11.66 73.81,11.87">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0063" type="tree" color="46,125,50" fill="1" layer="3" shape="60.47,15.96 60.38,16.17 60.17,16.26 59.96,16.17 59.87,15.96 59.96,15.75 60.17,15.66 60.38,15.75 60.47,15.96">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0064" type="tree" color="46,125,50" fill="1" layer="3" shape="48.03,22.29 47.94,22.50 47.73,22.59 47.52,22.50 47.43,22.29 47.52,22.08 47.73,21.99 47.94,22.08 48.03,22.29">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0065" type="tree" color="46,125,50" fill="1" layer="3" shape="36.87,30.67 36.78,30.88 36.57,30.97 36.35,30.88 36.27,30.67 36.35,30.46 36.57,30.37 36.78,30.46 36.87,30.67">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0066" type="tree" color="46,125,50" fill="1" layer="3" shape="27.31,40.85 27.22,41.06 27.01,41.15 26.80,41.06 26.71,40.85 26.80,40.64 27.01,40.55 27.22,40.64 27.31,40.85">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0067" type="tree" color="46,125,50" fill="1" layer="3" shape="19.65,52.53 19.56,52.75 19.35,52.83 19.14,52.75 19.05,52.53 19.14,52.32 19.35,52.23 19.56,52.32 19.65,52.53">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0068" type="tree" color="46,125,50" fill="1" layer="3" shape="14.12,65.38 14.03,65.59 13.82,65.68 13.61,65.59 13.52,65.38 13.61,65.17 13.82,65.08 14.03,65.17 14.12,65.38">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0023" type="pole" color="90,90,100" fill="1" layer="4" shape="70.03,12.22 69.99,12.30 69.91,12.34 69.82,12.30 69.79,12.22 69.82,12.13 69.91,12.10 69.99,12.13 70.03,12.22">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0024" type="pole" color="90,90,100" fill="1" layer="4" shape="41.42,25.97 41.38,26.05 41.30,26.09 41.21,26.05 41.18,25.97 41.21,25.88 41.30,25.85 41.38,25.88 41.42,25.97">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0025" type="pole" color="90,90,100" fill="1" layer="4" shape="20.51,49.88 20.47,49.96 20.39,50.00 20.30,49.96 20.27,49.88 20.30,49.79 20.39,49.76 20.47,49.79 20.51,49.88">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0069" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,20.84 96.41,21.05 96.20,21.14 95.99,21.05 95.90,20.84 95.99,20.63 96.20,20.54 96.41,20.63 96.50,20.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0070" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,34.84 96.41,35.05 96.20,35.14 95.99,35.05 95.90,34.84 95.99,34.63 96.20,34.54 96.41,34.63 96.50,34.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0071" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,48.84 96.41,49.05 96.20,49.14 95.99,49.05 95.90,48.84 95.99,48.63 96.20,48.54 96.41,48.63 96.50,48.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0072" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,62.84 96.41,63.05 96.20,63.14 95.99,63.05 95.90,62.84 95.99,62.63 96.20,62.54 96.41,62.63 96.50,62.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0026" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,24.51 95.78,24.59 95.70,24.63 95.62,24.59 95.58,24.51 95.62,24.42 95.70,24.39 95.78,24.42 95.82,24.51">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0027" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,56.51 95.78,56.59 95.70,56.63 95.62,56.59 95.58,56.51 95.62,56.42 95.70,56.39 95.78,56.42 95.82,56.51">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0073" type="tree" color="46,125,50" fill="1" layer="3" shape="209.30,-13.10 209.21,-12.89 209.00,-12.80 208.79,-12.89 208.70,-13.10 208.79,-13.31 209.00,-13.40 209.21,-13.31 209.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0074" type="tree" color="46,125,50" fill="1" layer="3" shape="107.00,-9.90 106.91,-9.69 106.70,-9.60 106.49,-9.69 106.40,-9.90 106.49,-10.11 106.70,-10.20 106.91,-10.11 107.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0075" type="tree" color="46,125,50" fill="1" layer="3" shape="121.00,-9.90 120.91,-9.69 120.70,-9.60 120.49,-9.69 120.40,-9.90 120.49,-10.11 120.70,-10.20 120.91,-10.11 121.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0076" type="tree" color="46,125,50" fill="1" layer="3" shape="135.00,-9.90 134.91,-9.69 134.70,-9.60 134.49,-9.69 134.40,-9.90 134.49,-10.11 134.70,-10.20 134.91,-10.11 135.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0077" type="tree" color="46,125,50" fill="1" layer="3" shape="149.00,-9.90 148.91,-9.69 148.70,-9.60 148.49,-9.69 148.40,-9.90 148.49,-10.11 148.70,-10.20 148.91,-10.11 149.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0078" type="tree" color="46,125,50" fill="1" layer="3" shape="163.00,-9.90 162.91,-9.69 162.70,-9.60 162.49,-9.69 162.40,-9.90 162.49,-10.11 162.70,-10.20 162.91,-10.11 163.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0079" type="tree" color="46,125,50" fill="1" layer="3" shape="177.00,-9.90 176.91,-9.69 176.70,-9.60 176.49,-9.69 176.40,-9.90 176.49,-10.11 176.70,-10.20 176.91,-10.11 177.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0028" type="pole" color="90,90,100" fill="1" layer="4" shape="110.49,-9.40 110.45,-9.32 110.37,-9.28 110.28,-9.32 110.25,-9.40 110.28,-9.48 110.37,-9.52 110.45,-9.48 110.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0029" type="pole" color="90,90,100" fill="1" layer="4" shape="142.49,-9.40 142.45,-9.32 142.37,-9.28 142.28,-9.32 142.25,-9.40 142.28,-9.48 142.37,-9.52 142.45,-9.48 142.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0030" type="pole" color="90,90,100" fill="1" layer="4" shape="174.49,-9.40 174.45,-9.32 174.37,-9.28 174.28,-9.32 174.25,-9.40 174.28,-9.48 174.37,-9.52 174.45,-9.48 174.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0080" type="tree" color="46,125,50" fill="1" layer="3" shape="73.10,96.20 73.01,96.41 72.80,96.50 72.59,96.41 72.50,96.20 72.59,95.99 72.80,95.90 73.01,95.99 73.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0081" type="tree" color="46,125,50" fill="1" layer="3" shape="59.10,96.20 59.01,96.41 58.80,96.50 58.59,96.41 58.50,96.20 58.59,95.99 58.80,95.90 59.01,95.99 59.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0082" type="tree" color="46,125,50" fill="1" layer="3" shape="45.10,96.20 45.01,96.41 44.80,96.50 44.59,96.41 44.50,96.20 44.59,95.99 44.80,95.90 45.01,95.99 45.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0083" type="tree" color="46,125,50" fill="1" layer="3" shape="31.10,96.20 31.01,96.41 30.80,96.50 30.59,96.41 30.50,96.20 30.59,95.99 30.80,95.90 31.01,95.99 31.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0031" type="pole" color="90,90,100" fill="1" layer="4" shape="69.25,95.70 69.22,95.78 69.13,95.82 69.05,95.78 69.01,95.70 69.05,95.62 69.13,95.58 69.22,95.62 69.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0032" type="pole" color="90,90,100" fill="1" layer="4" shape="37.25,95.70 37.22,95.78 37.13,95.82 37.05,95.78 37.01,95.70 37.05,95.62 37.13,95.58 37.22,95.62 37.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0084" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,72.80 84.01,73.01 83.80,73.10 83.59,73.01 83.50,72.80 83.59,72.59 83.80,72.50 84.01,72.59 84.10,72.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0085" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,58.80 84.01,59.01 83.80,59.10 83.59,59.01 83.50,58.80 83.59,58.59 83.80,58.50 84.01,58.59 84.10,58.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0086" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,44.80 84.01,45.01 83.80,45.10 83.59,45.01 83.50,44.80 83.59,44.59 83.80,44.50 84.01,44.59 84.10,44.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0087" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,30.80 84.01,31.01 83.80,31.10 83.59,31.01 83.50,30.80 83.59,30.59 83.80,30.50 84.01,30.59 84.10,30.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0033" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,69.13 84.38,69.22 84.30,69.25 84.22,69.22 84.18,69.13 84.22,69.05 84.30,69.01 84.38,69.05 84.42,69.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0034" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,37.13 84.38,37.22 84.30,37.25 84.22,37.22 84.18,37.13 84.22,37.05 84.30,37.01 84.38,37.05 84.42,37.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0088" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,107.20 96.41,107.41 96.20,107.50 95.99,107.41 95.90,107.20 95.99,106.99 96.20,106.90 96.41,106.99 96.50,107.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0089" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,121.20 96.41,121.41 96.20,121.50 95.99,121.41 95.90,121.20 95.99,120.99 96.20,120.90 96.41,120.99 96.50,121.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0090" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,135.20 96.41,135.41 96.20,135.50 95.99,135.41 95.90,135.20 95.99,134.99 96.20,134.90 96.41,134.99 96.50,135.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0091" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,149.20 96.41,149.41 96.20,149.50 95.99,149.41 95.90,149.20 95.99,148.99 96.20,148.90 96.41,148.99 96.50,149.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0092" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,163.20 96.41,163.41 96.20,163.50 95.99,163.41 95.90,163.20 95.99,162.99 96.20,162.90 96.41,162.99 96.50,163.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0093" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,177.20 96.41,177.41 96.20,177.50 95.99,177.41 95.90,177.20 95.99,176.99 96.20,176.90 96.41,176.99 96.50,177.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0094" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,191.20 96.41,191.41 96.20,191.50 95.99,191.41 95.90,191.20 95.99,190.99 96.20,190.90 96.41,190.99 96.50,191.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0095" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,205.20 96.41,205.41 96.20,205.50 95.99,205.41 95.90,205.20 95.99,204.99 96.20,204.90 96.41,204.99 96.50,205.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0096" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,219.20 96.41,219.41 96.20,219.50 95.99,219.41 95.90,219.20 95.99,218.99 96.20,218.90 96.41,218.99 96.50,219.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0035" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,110.87 95.78,110.95 95.70,110.99 95.62,110.95 95.58,110.87 95.62,110.78 95.70,110.75 95.78,110.78 95.82,110.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0036" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,142.87 95.78,142.95 95.70,142.99 95.62,142.95 95.58,142.87 95.62,142.78 95.70,142.75 95.78,142.78 95.82,142.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0037" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,174.87 95.78,174.95 95.70,174.99 95.62,174.95 95.58,174.87 95.62,174.78 95.70,174.75 95.78,174.78 95.82,174.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0097" type="tree" color="46,125,50" fill="1" layer="3" shape="107.50,83.80 107.41,84.01 107.20,84.10 106.99,84.01 106.90,83.80 106.99,83.59 107.20,83.50 107.41,83.59 107.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0098" type="tree" color="46,125,50" fill="1" layer="3" shape="121.50,83.80 121.41,84.01 121.20,84.10 120.99,84.01 120.90,83.80 120.99,83.59 121.20,83.50 121.41,83.59 121.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0099" type="tree" color="46,125,50" fill="1" layer="3" shape="135.50,83.80 135.41,84.01 135.20,84.10 134.99,84.01 134.90,83.80 134.99,83.59 135.20,83.50 135.41,83.59 135.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0100" type="tree" color="46,125,50" fill="1" layer="3" shape="149.50,83.80 149.41,84.01 149.20,84.10 148.99,84.01 148.90,83.80 148.99,83.59 149.20,83.50 149.41,83.59 149.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0101" type="tree" color="46,125,50" fill="1" layer="3" shape="163.50,83.80 163.41,84.01 163.20,84.10 162.99,84.01 162.90,83.80 162.99,83.59 163.20,83.50 163.41,83.59 163.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0102" type="tree" color="46,125,50" fill="1" layer="3" shape="177.50,83.80 177.41,84.01 177.20,84.10 176.99,84.01 176.90,83.80 176.99,83.59 177.20,83.50 177.41,83.59 177.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0103" type="tree" color="46,125,50" fill="1" layer="3" shape="191.50,83.80 191.41,84.01 191.20,84.10 190.99,84.01 190.90,83.80 190.99,83.59 191.20,83.50 191.41,83.59 191.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0104" type="tree" color="46,125,50" fill="1" layer="3" shape="205.50,83.80 205.41,84.01 205.20,84.10 204.99,84.01 204.90,83.80 204.99,83.59 205.20,83.50 205.41,83.59 205.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0105" type="tree" color="46,125,50" fill="1" layer="3" shape="219.50,83.80 219.41,84.01 219.20,84.10 218.99,84.01 218.90,83.80 218.99,83.59 219.20,83.50 219.41,83.59 219.50,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0038" type="pole" color="90,90,100" fill="1" layer="4" shape="110.99,84.30 110.95,84.38 110.87,84.42 110.78,84.38 110.75,84.30 110.78,84.22 110.87,84.18 110.95,84.22 110.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0039" type="pole" color="90,90,100" fill="1" layer="4" shape="142.99,84.30 142.95,84.38 142.87,84.42 142.78,84.38 142.75,84.30 142.78,84.22 142.87,84.18 142.95,84.22 142.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0040" type="pole" color="90,90,100" fill="1" layer="4" shape="174.99,84.30 174.95,84.38 174.87,84.42 174.78,84.38 174.75,84.30 174.78,84.22 174.87,84.18 174.95,84.22 174.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0106" type="tree" color="46,125,50" fill="1" layer="3" shape="31.30,253.10 31.21,253.31 31.00,253.40 30.79,253.31 30.70,253.10 30.79,252.89 31.00,252.80 31.21,252.89 31.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0107" type="tree" color="46,125,50" fill="1" layer="3" shape="17.30,253.10 17.21,253.31 17.00,253.40 16.79,253.31 16.70,253.10 16.79,252.89 17.00,252.80 17.21,252.89 17.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0108" type="tree" color="46,125,50" fill="1" layer="3" shape="73.60,249.90 73.51,250.11 73.30,250.20 73.09,250.11 73.00,249.90 73.09,249.69 73.30,249.60 73.51,249.69 73.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0109" type="tree" color="46,125,50" fill="1" layer="3" shape="59.60,249.90 59.51,250.11 59.30,250.20 59.09,250.11 59.00,249.90 59.09,249.69 59.30,249.60 59.51,249.69 59.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0110" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,216.40 84.01,216.61 83.80,216.70 83.59,216.61 83.50,216.40 83.59,216.19 83.80,216.10 84.01,216.19 84.10,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0111" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,202.40 84.01,202.61 83.80,202.70 83.59,202.61 83.50,202.40 83.59,202.19 83.80,202.10 84.01,202.19 84.10,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0112" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,188.40 84.01,188.61 83.80,188.70 83.59,188.61 83.50,188.40 83.59,188.19 83.80,188.10 84.01,188.19 84.10,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0113" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,174.40 84.01,174.61 83.80,174.70 83.59,174.61 83.50,174.40 83.59,174.19 83.80,174.10 84.01,174.19 84.10,174.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0114" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,160.40 84.01,160.61 83.80,160.70 83.59,160.61 83.50,160.40 83.59,160.19 83.80,160.10 84.01,160.19 84.10,160.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0115" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,146.40 84.01,146.61 83.80,146.70 83.59,146.61 83.50,146.40 83.59,146.19 83.80,146.10 84.01,146.19 84.10,146.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0116" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,132.40 84.01,132.61 83.80,132.70 83.59,132.61 83.50,132.40 83.59,132.19 83.80,132.10 84.01,132.19 84.10,132.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0117" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,118.40 84.01,118.61 83.80,118.70 83.59,118.61 83.50,118.40 83.59,118.19 83.80,118.10 84.01,118.19 84.10,118.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0118" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,104.40 84.01,104.61 83.80,104.70 83.59,104.61 83.50,104.40 83.59,104.19 83.80,104.10 84.01,104.19 84.10,104.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0041" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,212.73 84.38,212.82 84.30,212.85 84.22,212.82 84.18,212.73 84.22,212.65 84.30,212.61 84.38,212.65 84.42,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0042" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,180.73 84.38,180.82 84.30,180.85 84.22,180.82 84.18,180.73 84.22,180.65 84.30,180.61 84.38,180.65 84.42,180.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0043" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,148.73 84.38,148.82 84.30,148.85 84.22,148.82 84.18,148.73 84.22,148.65 84.30,148.61 84.38,148.65 84.42,148.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0119" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,263.60 96.41,263.81 96.20,263.90 95.99,263.81 95.90,263.60 95.99,263.39 96.20,263.30 96.41,263.39 96.50,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0120" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,277.60 96.41,277.81 96.20,277.90 95.99,277.81 95.90,277.60 95.99,277.39 96.20,277.30 96.41,277.39 96.50,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0121" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,291.60 96.41,291.81 96.20,291.90 95.99,291.81 95.90,291.60 95.99,291.39 96.20,291.30 96.41,291.39 96.50,291.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0122" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,305.60 96.41,305.81 96.20,305.90 95.99,305.81 95.90,305.60 95.99,305.39 96.20,305.30 96.41,305.39 96.50,305.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0123" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,319.60 96.41,319.81 96.20,319.90 95.99,319.81 95.90,319.60 95.99,319.39 96.20,319.30 96.41,319.39 96.50,319.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0124" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,333.60 96.41,333.81 96.20,333.90 95.99,333.81 95.90,333.60 95.99,333.39 96.20,333.30 96.41,333.39 96.50,333.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0125" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,347.60 96.41,347.81 96.20,347.90 95.99,347.81 95.90,347.60 95.99,347.39 96.20,347.30 96.41,347.39 96.50,347.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0126" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,361.60 96.41,361.81 96.20,361.90 95.99,361.81 95.90,361.60 95.99,361.39 96.20,361.30 96.41,361.39 96.50,361.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0127" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,375.60 96.41,375.81 96.20,375.90 95.99,375.81 95.90,375.60 95.99,375.39 96.20,375.30 96.41,375.39 96.50,375.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0044" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,267.27 95.78,267.35 95.70,267.39 95.62,267.35 95.58,267.27 95.62,267.18 95.70,267.15 95.78,267.18 95.82,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0045" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,299.27 95.78,299.35 95.70,299.39 95.62,299.35 95.58,299.27 95.62,299.18 95.70,299.15 95.78,299.18 95.82,299.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0046" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,331.27 95.78,331.35 95.70,331.39 95.62,331.35 95.58,331.27 95.62,331.18 95.70,331.15 95.78,331.18 95.82,331.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0128" type="tree" color="46,125,50" fill="1" layer="3" shape="107.00,230.10 106.91,230.31 106.70,230.40 106.49,230.31 106.40,230.10 106.49,229.89 106.70,229.80 106.91,229.89 107.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0129" type="tree" color="46,125,50" fill="1" layer="3" shape="121.00,230.10 120.91,230.31 120.70,230.40 120.49,230.31 120.40,230.10 120.49,229.89 120.70,229.80 120.91,229.89 121.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0130" type="tree" color="46,125,50" fill="1" layer="3" shape="135.00,230.10 134.91,230.31 134.70,230.40 134.49,230.31 134.40,230.10 134.49,229.89 134.70,229.80 134.91,229.89 135.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0131" type="tree" color="46,125,50" fill="1" layer="3" shape="149.00,230.10 148.91,230.31 148.70,230.40 148.49,230.31 148.40,230.10 148.49,229.89 148.70,229.80 148.91,229.89 149.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0132" type="tree" color="46,125,50" fill="1" layer="3" shape="163.00,230.10 162.91,230.31 162.70,230.40 162.49,230.31 162.40,230.10 162.49,229.89 162.70,229.80 162.91,229.89 163.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0133" type="tree" color="46,125,50" fill="1" layer="3" shape="177.00,230.10 176.91,230.31 176.70,230.40 176.49,230.31 176.40,230.10 176.49,229.89 176.70,229.80 176.91,229.89 177.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0134" type="tree" color="46,125,50" fill="1" layer="3" shape="191.00,230.10 190.91,230.31 190.70,230.40 190.49,230.31 190.40,230.10 190.49,229.89 190.70,229.80 190.91,229.89 191.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0047" type="pole" color="90,90,100" fill="1" layer="4" shape="110.49,230.60 110.45,230.68 110.37,230.72 110.28,230.68 110.25,230.60 110.28,230.52 110.37,230.48 110.45,230.52 110.49,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0048" type="pole" color="90,90,100" fill="1" layer="4" shape="142.49,230.60 142.45,230.68 142.37,230.72 142.28,230.68 142.25,230.60 142.28,230.52 142.37,230.48 142.45,230.52 142.49,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0049" type="pole" color="90,90,100" fill="1" layer="4" shape="174.49,230.60 174.45,230.68 174.37,230.72 174.28,230.68 174.25,230.60 174.28,230.52 174.37,230.48 174.45,230.52 174.49,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0135" type="tree" color="46,125,50" fill="1" layer="3" shape="73.10,396.20 73.01,396.41 72.80,396.50 72.59,396.41 72.50,396.20 72.59,395.99 72.80,395.90 73.01,395.99 73.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0136" type="tree" color="46,125,50" fill="1" layer="3" shape="59.10,396.20 59.01,396.41 58.80,396.50 58.59,396.41 58.50,396.20 58.59,395.99 58.80,395.90 59.01,395.99 59.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0137" type="tree" color="46,125,50" fill="1" layer="3" shape="45.10,396.20 45.01,396.41 44.80,396.50 44.59,396.41 44.50,396.20 44.59,395.99 44.80,395.90 45.01,395.99 45.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0138" type="tree" color="46,125,50" fill="1" layer="3" shape="31.10,396.20 31.01,396.41 30.80,396.50 30.59,396.41 30.50,396.20 30.59,395.99 30.80,395.90 31.01,395.99 31.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0050" type="pole" color="90,90,100" fill="1" layer="4" shape="69.25,395.70 69.22,395.78 69.13,395.82 69.05,395.78 69.01,395.70 69.05,395.62 69.13,395.58 69.22,395.62 69.25,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0051" type="pole" color="90,90,100" fill="1" layer="4" shape="37.25,395.70 37.22,395.78 37.13,395.82 37.05,395.78 37.01,395.70 37.05,395.62 37.13,395.58 37.22,395.62 37.25,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0139" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,372.80 84.01,373.01 83.80,373.10 83.59,373.01 83.50,372.80 83.59,372.59 83.80,372.50 84.01,372.59 84.10,372.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0140" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,358.80 84.01,359.01 83.80,359.10 83.59,359.01 83.50,358.80 83.59,358.59 83.80,358.50 84.01,358.59 84.10,358.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0141" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,344.80 84.01,345.01 83.80,345.10 83.59,345.01 83.50,344.80 83.59,344.59 83.80,344.50 84.01,344.59 84.10,344.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0142" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,330.80 84.01,331.01 83.80,331.10 83.59,331.01 83.50,330.80 83.59,330.59 83.80,330.50 84.01,330.59 84.10,330.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0143" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,316.80 84.01,317.01 83.80,317.10 83.59,317.01 83.50,316.80 83.59,316.59 83.80,316.50 84.01,316.59 84.10,316.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0144" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,302.80 84.01,303.01 83.80,303.10 83.59,303.01 83.50,302.80 83.59,302.59 83.80,302.50 84.01,302.59 84.10,302.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0145" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,288.80 84.01,289.01 83.80,289.10 83.59,289.01 83.50,288.80 83.59,288.59 83.80,288.50 84.01,288.59 84.10,288.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0146" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,274.80 84.01,275.01 83.80,275.10 83.59,275.01 83.50,274.80 83.59,274.59 83.80,274.50 84.01,274.59 84.10,274.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0147" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,260.80 84.01,261.01 83.80,261.10 83.59,261.01 83.50,260.80 83.59,260.59 83.80,260.50 84.01,260.59 84.10,260.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0052" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,369.13 84.38,369.22 84.30,369.25 84.22,369.22 84.18,369.13 84.22,369.05 84.30,369.01 84.38,369.05 84.42,369.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0053" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,337.13 84.38,337.22 84.30,337.25 84.22,337.22 84.18,337.13 84.22,337.05 84.30,337.01 84.38,337.05 84.42,337.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0054" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,305.13 84.38,305.22 84.30,305.25 84.22,305.22 84.18,305.13 84.22,305.05 84.30,305.01 84.38,305.05 84.42,305.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0148" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,412.15 96.41,412.36 96.20,412.45 95.99,412.36 95.90,412.15 95.99,411.94 96.20,411.85 96.41,411.94 96.50,412.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0149" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,426.15 96.41,426.36 96.20,426.45 95.99,426.36 95.90,426.15 95.99,425.94 96.20,425.85 96.41,425.94 96.50,426.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0150" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,440.15 96.41,440.36 96.20,440.45 95.99,440.36 95.90,440.15 95.99,439.94 96.20,439.85 96.41,439.94 96.50,440.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0151" type="tree" color="46,125,50" fill="1" layer="3" shape="96.50,454.15 96.41,454.36 96.20,454.45 95.99,454.36 95.90,454.15 95.99,453.94 96.20,453.85 96.41,453.94 96.50,454.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0055" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,415.82 95.78,415.90 95.70,415.94 95.62,415.90 95.58,415.82 95.62,415.73 95.70,415.70 95.78,415.73 95.82,415.82">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0056" type="pole" color="90,90,100" fill="1" layer="4" shape="95.82,447.82 95.78,447.90 95.70,447.94 95.62,447.90 95.58,447.82 95.62,447.73 95.70,447.70 95.78,447.73 95.82,447.82">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0152" type="tree" color="46,125,50" fill="1" layer="3" shape="112.18,396.93 112.09,397.14 111.88,397.23 111.66,397.14 111.58,396.93 111.66,396.72 111.88,396.63 112.09,396.72 112.18,396.93">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0153" type="tree" color="46,125,50" fill="1" layer="3" shape="125.35,401.21 125.26,401.42 125.05,401.51 124.84,401.42 124.75,401.21 124.84,401.00 125.05,400.91 125.26,401.00 125.35,401.21">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0154" type="tree" color="46,125,50" fill="1" layer="3" shape="139.01,399.26 138.92,399.47 138.71,399.56 138.50,399.47 138.41,399.26 138.50,399.04 138.71,398.96 138.92,399.04 139.01,399.26">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0155" type="tree" color="46,125,50" fill="1" layer="3" shape="151.24,392.48 151.15,392.69 150.94,392.78 150.73,392.69 150.64,392.48 150.73,392.27 150.94,392.18 151.15,392.27 151.24,392.48">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0156" type="tree" color="46,125,50" fill="1" layer="3" shape="162.60,384.30 162.52,384.51 162.30,384.60 162.09,384.51 162.00,384.30 162.09,384.09 162.30,384.00 162.52,384.09 162.60,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0157" type="tree" color="46,125,50" fill="1" layer="3" shape="173.96,376.12 173.88,376.33 173.66,376.42 173.45,376.33 173.36,376.12 173.45,375.91 173.66,375.82 173.88,375.91 173.96,376.12">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0158" type="tree" color="46,125,50" fill="1" layer="3" shape="186.30,369.51 186.21,369.72 186.00,369.81 185.79,369.72 185.70,369.51 185.79,369.29 186.00,369.21 186.21,369.29 186.30,369.51">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0159" type="tree" color="46,125,50" fill="1" layer="3" shape="199.84,366.25 199.75,366.47 199.54,366.55 199.33,366.47 199.24,366.25 199.33,366.04 199.54,365.95 199.75,366.04 199.84,366.25">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0160" type="tree" color="46,125,50" fill="1" layer="3" shape="213.59,367.76 213.51,367.98 213.29,368.06 213.08,367.98 212.99,367.76 213.08,367.55 213.29,367.46 213.51,367.55 213.59,367.76">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0057" type="pole" color="90,90,100" fill="1" layer="4" shape="115.01,399.08 114.97,399.17 114.89,399.20 114.80,399.17 114.77,399.08 114.80,399.00 114.89,398.96 114.97,399.00 115.01,399.08">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0058" type="pole" color="90,90,100" fill="1" layer="4" shape="145.41,396.35 145.38,396.44 145.29,396.47 145.21,396.44 145.17,396.35 145.21,396.27 145.29,396.23 145.38,396.27 145.41,396.35">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0059" type="pole" color="90,90,100" fill="1" layer="4" shape="171.73,378.22 171.69,378.30 171.61,378.34 171.53,378.30 171.49,378.22 171.53,378.13 171.61,378.10 171.69,378.13 171.73,378.22">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0161" type="tree" color="46,125,50" fill="1" layer="3" shape="72.21,488.11 72.13,488.32 71.91,488.41 71.70,488.32 71.61,488.11 71.70,487.90 71.91,487.81 72.13,487.90 72.21,488.11">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0162" type="tree" color="46,125,50" fill="1" layer="3" shape="58.64,484.72 58.55,484.93 58.34,485.02 58.13,484.93 58.04,484.72 58.13,484.51 58.34,484.42 58.55,484.51 58.64,484.72">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0163" type="tree" color="46,125,50" fill="1" layer="3" shape="45.71,479.36 45.62,479.58 45.41,479.66 45.19,479.58 45.11,479.36 45.19,479.15 45.41,479.06 45.62,479.15 45.71,479.36">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0164" type="tree" color="46,125,50" fill="1" layer="3" shape="33.71,472.16 33.62,472.38 33.41,472.46 33.20,472.38 33.11,472.16 33.20,471.95 33.41,471.86 33.62,471.95 33.71,472.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0165" type="tree" color="46,125,50" fill="1" layer="3" shape="22.83,463.39 22.74,463.61 22.53,463.69 22.32,463.61 22.23,463.39 22.32,463.18 22.53,463.09 22.74,463.18 22.83,463.39">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0166" type="tree" color="46,125,50" fill="1" layer="3" shape="13.27,453.21 13.18,453.42 12.97,453.51 12.76,453.42 12.67,453.21 12.76,453.00 12.97,452.91 13.18,453.00 13.27,453.21">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0167" type="tree" color="46,125,50" fill="1" layer="3" shape="5.21,441.82 5.12,442.03 4.91,442.12 4.70,442.03 4.61,441.82 4.70,441.60 4.91,441.52 5.12,441.60 5.21,441.82">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0168" type="tree" color="46,125,50" fill="1" layer="3" shape="-1.21,429.42 -1.30,429.63 -1.51,429.72 -1.72,429.63 -1.81,429.42 -1.72,429.21 -1.51,429.12 -1.30,429.21 -1.21,429.42">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0169" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.85,416.26 -5.94,416.47 -6.15,416.56 -6.37,416.47 -6.45,416.26 -6.37,416.04 -6.15,415.96 -5.94,416.04 -5.85,416.26">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0060" type="pole" color="90,90,100" fill="1" layer="4" shape="68.51,486.75 68.47,486.84 68.39,486.87 68.30,486.84 68.27,486.75 68.30,486.67 68.39,486.63 68.47,486.67 68.51,486.75">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0061" type="pole" color="90,90,100" fill="1" layer="4" shape="38.99,474.92 38.96,475.01 38.87,475.04 38.79,475.01 38.75,474.92 38.79,474.84 38.87,474.80 38.96,474.84 38.99,474.92">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0062" type="pole" color="90,90,100" fill="1" layer="4" shape="14.73,454.36 14.70,454.45 14.61,454.48 14.53,454.45 14.49,454.36 14.53,454.28 14.61,454.24 14.70,454.28 14.73,454.36">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0063" type="pole" color="90,90,100" fill="1" layer="4" shape="-1.77,427.18 -1.81,427.27 -1.89,427.30 -1.98,427.27 -2.01,427.18 -1.98,427.10 -1.89,427.06 -1.81,427.10 -1.77,427.18">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0170" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,459.16 84.01,459.37 83.80,459.46 83.59,459.37 83.50,459.16 83.59,458.95 83.80,458.86 84.01,458.95 84.10,459.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0171" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,445.16 84.01,445.37 83.80,445.46 83.59,445.37 83.50,445.16 83.59,444.95 83.80,444.86 84.01,444.95 84.10,445.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0172" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,431.16 84.01,431.37 83.80,431.46 83.59,431.37 83.50,431.16 83.59,430.95 83.80,430.86 84.01,430.95 84.10,431.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0173" type="tree" color="46,125,50" fill="1" layer="3" shape="84.10,417.16 84.01,417.37 83.80,417.46 83.59,417.37 83.50,417.16 83.59,416.95 83.80,416.86 84.01,416.95 84.10,417.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0064" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,455.49 84.38,455.58 84.30,455.61 84.22,455.58 84.18,455.49 84.22,455.41 84.30,455.37 84.38,455.41 84.42,455.49">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0065" type="pole" color="90,90,100" fill="1" layer="4" shape="84.42,423.49 84.38,423.58 84.30,423.61 84.22,423.58 84.18,423.49 84.22,423.41 84.30,423.37 84.38,423.41 84.42,423.49">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0174" type="tree" color="46,125,50" fill="1" layer="3" shape="107.00,470.10 106.91,470.31 106.70,470.40 106.49,470.31 106.40,470.10 106.49,469.89 106.70,469.80 106.91,469.89 107.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0175" type="tree" color="46,125,50" fill="1" layer="3" shape="121.00,470.10 120.91,470.31 120.70,470.40 120.49,470.31 120.40,470.10 120.49,469.89 120.70,469.80 120.91,469.89 121.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0176" type="tree" color="46,125,50" fill="1" layer="3" shape="135.00,470.10 134.91,470.31 134.70,470.40 134.49,470.31 134.40,470.10 134.49,469.89 134.70,469.80 134.91,469.89 135.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0177" type="tree" color="46,125,50" fill="1" layer="3" shape="149.00,470.10 148.91,470.31 148.70,470.40 148.49,470.31 148.40,470.10 148.49,469.89 148.70,469.80 148.91,469.89 149.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0178" type="tree" color="46,125,50" fill="1" layer="3" shape="163.00,470.10 162.91,470.31 162.70,470.40 162.49,470.31 162.40,470.10 162.49,469.89 162.70,469.80 162.91,469.89 163.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0179" type="tree" color="46,125,50" fill="1" layer="3" shape="177.00,470.10 176.91,470.31 176.70,470.40 176.49,470.31 176.40,470.10 176.49,469.89 176.70,469.80 176.91,469.89 177.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0180" type="tree" color="46,125,50" fill="1" layer="3" shape="191.00,470.10 190.91,470.31 190.70,470.40 190.49,470.31 190.40,470.10 190.49,469.89 190.70,469.80 190.91,469.89 191.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0181" type="tree" color="46,125,50" fill="1" layer="3" shape="205.00,470.10 204.91,470.31 204.70,470.40 204.49,470.31 204.40,470.10 204.49,469.89 204.70,469.80 204.91,469.89 205.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0182" type="tree" color="46,125,50" fill="1" layer="3" shape="219.00,470.10 218.91,470.31 218.70,470.40 218.49,470.31 218.40,470.10 218.49,469.89 218.70,469.80 218.91,469.89 219.00,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0066" type="pole" color="90,90,100" fill="1" layer="4" shape="110.49,470.60 110.45,470.68 110.37,470.72 110.28,470.68 110.25,470.60 110.28,470.52 110.37,470.48 110.45,470.52 110.49,470.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0067" type="pole" color="90,90,100" fill="1" layer="4" shape="142.49,470.60 142.45,470.68 142.37,470.72 142.28,470.68 142.25,470.60 142.28,470.52 142.37,470.48 142.45,470.52 142.49,470.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0068" type="pole" color="90,90,100" fill="1" layer="4" shape="174.49,470.60 174.45,470.68 174.37,470.72 174.28,470.68 174.25,470.60 174.28,470.52 174.37,470.48 174.45,470.52 174.49,470.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0183" type="tree" color="46,125,50" fill="1" layer="3" shape="216.70,9.90 216.61,10.11 216.40,10.20 216.19,10.11 216.10,9.90 216.19,9.69 216.40,9.60 216.61,9.69 216.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0184" type="tree" color="46,125,50" fill="1" layer="3" shape="202.70,9.90 202.61,10.11 202.40,10.20 202.19,10.11 202.10,9.90 202.19,9.69 202.40,9.60 202.61,9.69 202.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0185" type="tree" color="46,125,50" fill="1" layer="3" shape="188.70,9.90 188.61,10.11 188.40,10.20 188.19,10.11 188.10,9.90 188.19,9.69 188.40,9.60 188.61,9.69 188.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0186" type="tree" color="46,125,50" fill="1" layer="3" shape="174.70,9.90 174.61,10.11 174.40,10.20 174.19,10.11 174.10,9.90 174.19,9.69 174.40,9.60 174.61,9.69 174.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0187" type="tree" color="46,125,50" fill="1" layer="3" shape="160.70,9.90 160.61,10.11 160.40,10.20 160.19,10.11 160.10,9.90 160.19,9.69 160.40,9.60 160.61,9.69 160.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0188" type="tree" color="46,125,50" fill="1" layer="3" shape="146.70,9.90 146.61,10.11 146.40,10.20 146.19,10.11 146.10,9.90 146.19,9.69 146.40,9.60 146.61,9.69 146.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0189" type="tree" color="46,125,50" fill="1" layer="3" shape="132.70,9.90 132.61,10.11 132.40,10.20 132.19,10.11 132.10,9.90 132.19,9.69 132.40,9.60 132.61,9.69 132.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0190" type="tree" color="46,125,50" fill="1" layer="3" shape="118.70,9.90 118.61,10.11 118.40,10.20 118.19,10.11 118.10,9.90 118.19,9.69 118.40,9.60 118.61,9.69 118.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0191" type="tree" color="46,125,50" fill="1" layer="3" shape="104.70,9.90 104.61,10.11 104.40,10.20 104.19,10.11 104.10,9.90 104.19,9.69 104.40,9.60 104.61,9.69 104.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0069" type="pole" color="90,90,100" fill="1" layer="4" shape="212.85,9.40 212.82,9.48 212.73,9.52 212.65,9.48 212.61,9.40 212.65,9.32 212.73,9.28 212.82,9.32 212.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0070" type="pole" color="90,90,100" fill="1" layer="4" shape="180.85,9.40 180.82,9.48 180.73,9.52 180.65,9.48 180.61,9.40 180.65,9.32 180.73,9.28 180.82,9.32 180.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0071" type="pole" color="90,90,100" fill="1" layer="4" shape="148.85,9.40 148.82,9.48 148.73,9.52 148.65,9.48 148.61,9.40 148.65,9.32 148.73,9.28 148.82,9.32 148.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0192" type="tree" color="46,125,50" fill="1" layer="3" shape="253.40,59.00 253.31,59.21 253.10,59.30 252.89,59.21 252.80,59.00 252.89,58.79 253.10,58.70 253.31,58.79 253.40,59.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0193" type="tree" color="46,125,50" fill="1" layer="3" shape="253.40,73.00 253.31,73.21 253.10,73.30 252.89,73.21 252.80,73.00 252.89,72.79 253.10,72.70 253.31,72.79 253.40,73.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0194" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,20.40 250.11,20.61 249.90,20.70 249.69,20.61 249.60,20.40 249.69,20.19 249.90,20.10 250.11,20.19 250.20,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0195" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,34.40 250.11,34.61 249.90,34.70 249.69,34.61 249.60,34.40 249.69,34.19 249.90,34.10 250.11,34.19 250.20,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0196" type="tree" color="46,125,50" fill="1" layer="3" shape="260.70,-9.90 260.61,-9.69 260.40,-9.60 260.19,-9.69 260.10,-9.90 260.19,-10.11 260.40,-10.20 260.61,-10.11 260.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0197" type="tree" color="46,125,50" fill="1" layer="3" shape="274.70,-9.90 274.61,-9.69 274.40,-9.60 274.19,-9.69 274.10,-9.90 274.19,-10.11 274.40,-10.20 274.61,-10.11 274.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0198" type="tree" color="46,125,50" fill="1" layer="3" shape="288.70,-9.90 288.61,-9.69 288.40,-9.60 288.19,-9.69 288.10,-9.90 288.19,-10.11 288.40,-10.20 288.61,-10.11 288.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0199" type="tree" color="46,125,50" fill="1" layer="3" shape="302.70,-9.90 302.61,-9.69 302.40,-9.60 302.19,-9.69 302.10,-9.90 302.19,-10.11 302.40,-10.20 302.61,-10.11 302.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0200" type="tree" color="46,125,50" fill="1" layer="3" shape="316.70,-9.90 316.61,-9.69 316.40,-9.60 316.19,-9.69 316.10,-9.90 316.19,-10.11 316.40,-10.20 316.61,-10.11 316.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0201" type="tree" color="46,125,50" fill="1" layer="3" shape="330.70,-9.90 330.61,-9.69 330.40,-9.60 330.19,-9.69 330.10,-9.90 330.19,-10.11 330.40,-10.20 330.61,-10.11 330.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0202" type="tree" color="46,125,50" fill="1" layer="3" shape="344.70,-9.90 344.61,-9.69 344.40,-9.60 344.19,-9.69 344.10,-9.90 344.19,-10.11 344.40,-10.20 344.61,-10.11 344.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0203" type="tree" color="46,125,50" fill="1" layer="3" shape="358.70,-9.90 358.61,-9.69 358.40,-9.60 358.19,-9.69 358.10,-9.90 358.19,-10.11 358.40,-10.20 358.61,-10.11 358.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0204" type="tree" color="46,125,50" fill="1" layer="3" shape="372.70,-9.90 372.61,-9.69 372.40,-9.60 372.19,-9.69 372.10,-9.90 372.19,-10.11 372.40,-10.20 372.61,-10.11 372.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0072" type="pole" color="90,90,100" fill="1" layer="4" shape="264.19,-9.40 264.15,-9.32 264.07,-9.28 263.98,-9.32 263.95,-9.40 263.98,-9.48 264.07,-9.52 264.15,-9.48 264.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0073" type="pole" color="90,90,100" fill="1" layer="4" shape="296.19,-9.40 296.15,-9.32 296.07,-9.28 295.98,-9.32 295.95,-9.40 295.98,-9.48 296.07,-9.52 296.15,-9.48 296.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0074" type="pole" color="90,90,100" fill="1" layer="4" shape="328.19,-9.40 328.15,-9.32 328.07,-9.28 327.98,-9.32 327.95,-9.40 327.98,-9.48 328.07,-9.52 328.15,-9.48 328.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0205" type="tree" color="46,125,50" fill="1" layer="3" shape="216.70,96.20 216.61,96.41 216.40,96.50 216.19,96.41 216.10,96.20 216.19,95.99 216.40,95.90 216.61,95.99 216.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0206" type="tree" color="46,125,50" fill="1" layer="3" shape="202.70,96.20 202.61,96.41 202.40,96.50 202.19,96.41 202.10,96.20 202.19,95.99 202.40,95.90 202.61,95.99 202.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0207" type="tree" color="46,125,50" fill="1" layer="3" shape="188.70,96.20 188.61,96.41 188.40,96.50 188.19,96.41 188.10,96.20 188.19,95.99 188.40,95.90 188.61,95.99 188.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0208" type="tree" color="46,125,50" fill="1" layer="3" shape="174.70,96.20 174.61,96.41 174.40,96.50 174.19,96.41 174.10,96.20 174.19,95.99 174.40,95.90 174.61,95.99 174.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0209" type="tree" color="46,125,50" fill="1" layer="3" shape="160.70,96.20 160.61,96.41 160.40,96.50 160.19,96.41 160.10,96.20 160.19,95.99 160.40,95.90 160.61,95.99 160.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0210" type="tree" color="46,125,50" fill="1" layer="3" shape="146.70,96.20 146.61,96.41 146.40,96.50 146.19,96.41 146.10,96.20 146.19,95.99 146.40,95.90 146.61,95.99 146.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0211" type="tree" color="46,125,50" fill="1" layer="3" shape="132.70,96.20 132.61,96.41 132.40,96.50 132.19,96.41 132.10,96.20 132.19,95.99 132.40,95.90 132.61,95.99 132.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0212" type="tree" color="46,125,50" fill="1" layer="3" shape="118.70,96.20 118.61,96.41 118.40,96.50 118.19,96.41 118.10,96.20 118.19,95.99 118.40,95.90 118.61,95.99 118.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0213" type="tree" color="46,125,50" fill="1" layer="3" shape="104.70,96.20 104.61,96.41 104.40,96.50 104.19,96.41 104.10,96.20 104.19,95.99 104.40,95.90 104.61,95.99 104.70,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0075" type="pole" color="90,90,100" fill="1" layer="4" shape="212.85,95.70 212.82,95.78 212.73,95.82 212.65,95.78 212.61,95.70 212.65,95.62 212.73,95.58 212.82,95.62 212.85,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0076" type="pole" color="90,90,100" fill="1" layer="4" shape="180.85,95.70 180.82,95.78 180.73,95.82 180.65,95.78 180.61,95.70 180.65,95.62 180.73,95.58 180.82,95.62 180.85,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0077" type="pole" color="90,90,100" fill="1" layer="4" shape="148.85,95.70 148.82,95.78 148.73,95.82 148.65,95.78 148.61,95.70 148.65,95.62 148.73,95.58 148.82,95.62 148.85,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0214" type="tree" color="46,125,50" fill="1" layer="3" shape="227.20,31.00 227.11,31.21 226.90,31.30 226.69,31.21 226.60,31.00 226.69,30.79 226.90,30.70 227.11,30.79 227.20,31.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0215" type="tree" color="46,125,50" fill="1" layer="3" shape="227.20,17.00 227.11,17.21 226.90,17.30 226.69,17.21 226.60,17.00 226.69,16.79 226.90,16.70 227.11,16.79 227.20,17.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0216" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,73.30 230.31,73.51 230.10,73.60 229.89,73.51 229.80,73.30 229.89,73.09 230.10,73.00 230.31,73.09 230.40,73.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0217" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,59.30 230.31,59.51 230.10,59.60 229.89,59.51 229.80,59.30 229.89,59.09 230.10,59.00 230.31,59.09 230.40,59.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0218" type="tree" color="46,125,50" fill="1" layer="3" shape="263.90,83.80 263.81,84.01 263.60,84.10 263.39,84.01 263.30,83.80 263.39,83.59 263.60,83.50 263.81,83.59 263.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0219" type="tree" color="46,125,50" fill="1" layer="3" shape="277.90,83.80 277.81,84.01 277.60,84.10 277.39,84.01 277.30,83.80 277.39,83.59 277.60,83.50 277.81,83.59 277.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0220" type="tree" color="46,125,50" fill="1" layer="3" shape="291.90,83.80 291.81,84.01 291.60,84.10 291.39,84.01 291.30,83.80 291.39,83.59 291.60,83.50 291.81,83.59 291.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0221" type="tree" color="46,125,50" fill="1" layer="3" shape="305.90,83.80 305.81,84.01 305.60,84.10 305.39,84.01 305.30,83.80 305.39,83.59 305.60,83.50 305.81,83.59 305.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0222" type="tree" color="46,125,50" fill="1" layer="3" shape="319.90,83.80 319.81,84.01 319.60,84.10 319.39,84.01 319.30,83.80 319.39,83.59 319.60,83.50 319.81,83.59 319.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0223" type="tree" color="46,125,50" fill="1" layer="3" shape="333.90,83.80 333.81,84.01 333.60,84.10 333.39,84.01 333.30,83.80 333.39,83.59 333.60,83.50 333.81,83.59 333.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0224" type="tree" color="46,125,50" fill="1" layer="3" shape="347.90,83.80 347.81,84.01 347.60,84.10 347.39,84.01 347.30,83.80 347.39,83.59 347.60,83.50 347.81,83.59 347.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0225" type="tree" color="46,125,50" fill="1" layer="3" shape="361.90,83.80 361.81,84.01 361.60,84.10 361.39,84.01 361.30,83.80 361.39,83.59 361.60,83.50 361.81,83.59 361.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0226" type="tree" color="46,125,50" fill="1" layer="3" shape="375.90,83.80 375.81,84.01 375.60,84.10 375.39,84.01 375.30,83.80 375.39,83.59 375.60,83.50 375.81,83.59 375.90,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0078" type="pole" color="90,90,100" fill="1" layer="4" shape="267.39,84.30 267.35,84.38 267.27,84.42 267.18,84.38 267.15,84.30 267.18,84.22 267.27,84.18 267.35,84.22 267.39,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0079" type="pole" color="90,90,100" fill="1" layer="4" shape="299.39,84.30 299.35,84.38 299.27,84.42 299.18,84.38 299.15,84.30 299.18,84.22 299.27,84.18 299.35,84.22 299.39,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0080" type="pole" color="90,90,100" fill="1" layer="4" shape="331.39,84.30 331.35,84.38 331.27,84.42 331.18,84.38 331.15,84.30 331.18,84.22 331.27,84.18 331.35,84.22 331.39,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0227" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,106.70 250.11,106.91 249.90,107.00 249.69,106.91 249.60,106.70 249.69,106.49 249.90,106.40 250.11,106.49 250.20,106.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0228" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,120.70 250.11,120.91 249.90,121.00 249.69,120.91 249.60,120.70 249.69,120.49 249.90,120.40 250.11,120.49 250.20,120.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0229" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,134.70 250.11,134.91 249.90,135.00 249.69,134.91 249.60,134.70 249.69,134.49 249.90,134.40 250.11,134.49 250.20,134.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0230" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,148.70 250.11,148.91 249.90,149.00 249.69,148.91 249.60,148.70 249.69,148.49 249.90,148.40 250.11,148.49 250.20,148.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0231" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,162.70 250.11,162.91 249.90,163.00 249.69,162.91 249.60,162.70 249.69,162.49 249.90,162.40 250.11,162.49 250.20,162.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0232" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,176.70 250.11,176.91 249.90,177.00 249.69,176.91 249.60,176.70 249.69,176.49 249.90,176.40 250.11,176.49 250.20,176.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0233" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,190.70 250.11,190.91 249.90,191.00 249.69,190.91 249.60,190.70 249.69,190.49 249.90,190.40 250.11,190.49 250.20,190.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0081" type="pole" color="90,90,100" fill="1" layer="4" shape="249.52,110.37 249.48,110.45 249.40,110.49 249.32,110.45 249.28,110.37 249.32,110.28 249.40,110.25 249.48,110.28 249.52,110.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0082" type="pole" color="90,90,100" fill="1" layer="4" shape="249.52,142.37 249.48,142.45 249.40,142.49 249.32,142.45 249.28,142.37 249.32,142.28 249.40,142.25 249.48,142.28 249.52,142.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0083" type="pole" color="90,90,100" fill="1" layer="4" shape="249.52,174.37 249.48,174.45 249.40,174.49 249.32,174.45 249.28,174.37 249.32,174.28 249.40,174.25 249.48,174.28 249.52,174.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0234" type="tree" color="46,125,50" fill="1" layer="3" shape="214.83,381.18 214.75,381.39 214.53,381.48 214.32,381.39 214.23,381.18 214.32,380.97 214.53,380.88 214.75,380.97 214.83,381.18">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0235" type="tree" color="46,125,50" fill="1" layer="3" shape="201.27,378.61 201.18,378.83 200.97,378.91 200.75,378.83 200.67,378.61 200.75,378.40 200.97,378.31 201.18,378.40 201.27,378.61">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0236" type="tree" color="46,125,50" fill="1" layer="3" shape="188.00,382.64 187.91,382.85 187.70,382.94 187.49,382.85 187.40,382.64 187.49,382.42 187.70,382.34 187.91,382.42 188.00,382.64">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0237" type="tree" color="46,125,50" fill="1" layer="3" shape="176.07,389.89 175.98,390.10 175.77,390.19 175.55,390.10 175.47,389.89 175.55,389.68 175.77,389.59 175.98,389.68 176.07,389.89">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0238" type="tree" color="46,125,50" fill="1" layer="3" shape="164.70,398.07 164.62,398.28 164.40,398.37 164.19,398.28 164.10,398.07 164.19,397.86 164.40,397.77 164.62,397.86 164.70,398.07">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0239" type="tree" color="46,125,50" fill="1" layer="3" shape="153.10,405.86 153.01,406.07 152.80,406.16 152.58,406.07 152.50,405.86 152.58,405.64 152.80,405.56 153.01,405.64 153.10,405.86">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0240" type="tree" color="46,125,50" fill="1" layer="3" shape="140.53,411.87 140.44,412.08 140.23,412.17 140.01,412.08 139.93,411.87 140.01,411.65 140.23,411.57 140.44,411.65 140.53,411.87">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0241" type="tree" color="46,125,50" fill="1" layer="3" shape="126.77,414.12 126.68,414.33 126.47,414.42 126.26,414.33 126.17,414.12 126.26,413.91 126.47,413.82 126.68,413.91 126.77,414.12">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0242" type="tree" color="46,125,50" fill="1" layer="3" shape="113.04,411.41 112.95,411.62 112.74,411.71 112.53,411.62 112.44,411.41 112.53,411.20 112.74,411.11 112.95,411.20 113.04,411.41">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0084" type="pole" color="90,90,100" fill="1" layer="4" shape="211.47,379.52 211.44,379.60 211.35,379.64 211.27,379.60 211.23,379.52 211.27,379.43 211.35,379.40 211.44,379.43 211.47,379.52">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0085" type="pole" color="90,90,100" fill="1" layer="4" shape="181.24,385.54 181.20,385.62 181.12,385.66 181.03,385.62 181.00,385.54 181.03,385.45 181.12,385.42 181.20,385.45 181.24,385.54">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0086" type="pole" color="90,90,100" fill="1" layer="4" shape="155.18,404.10 155.15,404.18 155.06,404.22 154.98,404.18 154.94,404.10 154.98,404.01 155.06,403.98 155.15,404.01 155.18,404.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0243" type="tree" color="46,125,50" fill="1" layer="3" shape="253.40,449.00 253.31,449.21 253.10,449.30 252.89,449.21 252.80,449.00 252.89,448.79 253.10,448.70 253.31,448.79 253.40,449.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0244" type="tree" color="46,125,50" fill="1" layer="3" shape="253.40,463.00 253.31,463.21 253.10,463.30 252.89,463.21 252.80,463.00 252.89,462.79 253.10,462.70 253.31,462.79 253.40,463.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0245" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,406.70 250.11,406.91 249.90,407.00 249.69,406.91 249.60,406.70 249.69,406.49 249.90,406.40 250.11,406.49 250.20,406.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0246" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,420.70 250.11,420.91 249.90,421.00 249.69,420.91 249.60,420.70 249.69,420.49 249.90,420.40 250.11,420.49 250.20,420.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0247" type="tree" color="46,125,50" fill="1" layer="3" shape="263.90,383.80 263.81,384.01 263.60,384.10 263.39,384.01 263.30,383.80 263.39,383.59 263.60,383.50 263.81,383.59 263.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0248" type="tree" color="46,125,50" fill="1" layer="3" shape="277.90,383.80 277.81,384.01 277.60,384.10 277.39,384.01 277.30,383.80 277.39,383.59 277.60,383.50 277.81,383.59 277.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0249" type="tree" color="46,125,50" fill="1" layer="3" shape="291.90,383.80 291.81,384.01 291.60,384.10 291.39,384.01 291.30,383.80 291.39,383.59 291.60,383.50 291.81,383.59 291.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0250" type="tree" color="46,125,50" fill="1" layer="3" shape="305.90,383.80 305.81,384.01 305.60,384.10 305.39,384.01 305.30,383.80 305.39,383.59 305.60,383.50 305.81,383.59 305.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0251" type="tree" color="46,125,50" fill="1" layer="3" shape="319.90,383.80 319.81,384.01 319.60,384.10 319.39,384.01 319.30,383.80 319.39,383.59 319.60,383.50 319.81,383.59 319.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0252" type="tree" color="46,125,50" fill="1" layer="3" shape="333.90,383.80 333.81,384.01 333.60,384.10 333.39,384.01 333.30,383.80 333.39,383.59 333.60,383.50 333.81,383.59 333.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0253" type="tree" color="46,125,50" fill="1" layer="3" shape="347.90,383.80 347.81,384.01 347.60,384.10 347.39,384.01 347.30,383.80 347.39,383.59 347.60,383.50 347.81,383.59 347.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0254" type="tree" color="46,125,50" fill="1" layer="3" shape="361.90,383.80 361.81,384.01 361.60,384.10 361.39,384.01 361.30,383.80 361.39,383.59 361.60,383.50 361.81,383.59 361.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0255" type="tree" color="46,125,50" fill="1" layer="3" shape="375.90,383.80 375.81,384.01 375.60,384.10 375.39,384.01 375.30,383.80 375.39,383.59 375.60,383.50 375.81,383.59 375.90,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0087" type="pole" color="90,90,100" fill="1" layer="4" shape="267.39,384.30 267.35,384.38 267.27,384.42 267.18,384.38 267.15,384.30 267.18,384.22 267.27,384.18 267.35,384.22 267.39,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0088" type="pole" color="90,90,100" fill="1" layer="4" shape="299.39,384.30 299.35,384.38 299.27,384.42 299.18,384.38 299.15,384.30 299.18,384.22 299.27,384.18 299.35,384.22 299.39,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0089" type="pole" color="90,90,100" fill="1" layer="4" shape="331.39,384.30 331.35,384.38 331.27,384.42 331.18,384.38 331.15,384.30 331.18,384.22 331.27,384.18 331.35,384.22 331.39,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0256" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,365.68 230.31,365.89 230.10,365.98 229.89,365.89 229.80,365.68 229.89,365.47 230.10,365.38 230.31,365.47 230.40,365.68">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0257" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,351.68 230.31,351.89 230.10,351.98 229.89,351.89 229.80,351.68 229.89,351.47 230.10,351.38 230.31,351.47 230.40,351.68">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0258" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,337.68 230.31,337.89 230.10,337.98 229.89,337.89 229.80,337.68 229.89,337.47 230.10,337.38 230.31,337.47 230.40,337.68">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0259" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,323.68 230.31,323.89 230.10,323.98 229.89,323.89 229.80,323.68 229.89,323.47 230.10,323.38 230.31,323.47 230.40,323.68">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0260" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,309.68 230.31,309.89 230.10,309.98 229.89,309.89 229.80,309.68 229.89,309.47 230.10,309.38 230.31,309.47 230.40,309.68">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0261" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,295.68 230.31,295.89 230.10,295.98 229.89,295.89 229.80,295.68 229.89,295.47 230.10,295.38 230.31,295.47 230.40,295.68">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0090" type="pole" color="90,90,100" fill="1" layer="4" shape="230.72,362.01 230.68,362.10 230.60,362.13 230.52,362.10 230.48,362.01 230.52,361.93 230.60,361.89 230.68,361.93 230.72,362.01">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0091" type="pole" color="90,90,100" fill="1" layer="4" shape="230.72,330.01 230.68,330.10 230.60,330.13 230.52,330.10 230.48,330.01 230.52,329.93 230.60,329.89 230.68,329.93 230.72,330.01">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0092" type="pole" color="90,90,100" fill="1" layer="4" shape="230.72,298.01 230.68,298.10 230.60,298.13 230.52,298.10 230.48,298.01 230.52,297.93 230.60,297.89 230.68,297.93 230.72,298.01">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0262" type="tree" color="46,125,50" fill="1" layer="3" shape="219.90,489.90 219.81,490.11 219.60,490.20 219.39,490.11 219.30,489.90 219.39,489.69 219.60,489.60 219.81,489.69 219.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0263" type="tree" color="46,125,50" fill="1" layer="3" shape="205.90,489.90 205.81,490.11 205.60,490.20 205.39,490.11 205.30,489.90 205.39,489.69 205.60,489.60 205.81,489.69 205.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0264" type="tree" color="46,125,50" fill="1" layer="3" shape="191.90,489.90 191.81,490.11 191.60,490.20 191.39,490.11 191.30,489.90 191.39,489.69 191.60,489.60 191.81,489.69 191.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0265" type="tree" color="46,125,50" fill="1" layer="3" shape="177.90,489.90 177.81,490.11 177.60,490.20 177.39,490.11 177.30,489.90 177.39,489.69 177.60,489.60 177.81,489.69 177.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0266" type="tree" color="46,125,50" fill="1" layer="3" shape="163.90,489.90 163.81,490.11 163.60,490.20 163.39,490.11 163.30,489.90 163.39,489.69 163.60,489.60 163.81,489.69 163.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0267" type="tree" color="46,125,50" fill="1" layer="3" shape="149.90,489.90 149.81,490.11 149.60,490.20 149.39,490.11 149.30,489.90 149.39,489.69 149.60,489.60 149.81,489.69 149.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0268" type="tree" color="46,125,50" fill="1" layer="3" shape="135.90,489.90 135.81,490.11 135.60,490.20 135.39,490.11 135.30,489.90 135.39,489.69 135.60,489.60 135.81,489.69 135.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0269" type="tree" color="46,125,50" fill="1" layer="3" shape="121.90,489.90 121.81,490.11 121.60,490.20 121.39,490.11 121.30,489.90 121.39,489.69 121.60,489.60 121.81,489.69 121.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0270" type="tree" color="46,125,50" fill="1" layer="3" shape="107.90,489.90 107.81,490.11 107.60,490.20 107.39,490.11 107.30,489.90 107.39,489.69 107.60,489.60 107.81,489.69 107.90,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0093" type="pole" color="90,90,100" fill="1" layer="4" shape="216.05,489.40 216.02,489.48 215.93,489.52 215.85,489.48 215.81,489.40 215.85,489.32 215.93,489.28 216.02,489.32 216.05,489.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0094" type="pole" color="90,90,100" fill="1" layer="4" shape="184.05,489.40 184.02,489.48 183.93,489.52 183.85,489.48 183.81,489.40 183.85,489.32 183.93,489.28 184.02,489.32 184.05,489.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0095" type="pole" color="90,90,100" fill="1" layer="4" shape="152.05,489.40 152.02,489.48 151.93,489.52 151.85,489.48 151.81,489.40 151.85,489.32 151.93,489.28 152.02,489.32 152.05,489.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0271" type="tree" color="46,125,50" fill="1" layer="3" shape="227.20,421.00 227.11,421.21 226.90,421.30 226.69,421.21 226.60,421.00 226.69,420.79 226.90,420.70 227.11,420.79 227.20,421.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0272" type="tree" color="46,125,50" fill="1" layer="3" shape="227.20,407.00 227.11,407.21 226.90,407.30 226.69,407.21 226.60,407.00 226.69,406.79 226.90,406.70 227.11,406.79 227.20,407.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0273" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,459.60 230.31,459.81 230.10,459.90 229.89,459.81 229.80,459.60 229.89,459.39 230.10,459.30 230.31,459.39 230.40,459.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0274" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,445.60 230.31,445.81 230.10,445.90 229.89,445.81 229.80,445.60 229.89,445.39 230.10,445.30 230.31,445.39 230.40,445.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0275" type="tree" color="46,125,50" fill="1" layer="3" shape="263.90,470.10 263.81,470.31 263.60,470.40 263.39,470.31 263.30,470.10 263.39,469.89 263.60,469.80 263.81,469.89 263.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0276" type="tree" color="46,125,50" fill="1" layer="3" shape="277.90,470.10 277.81,470.31 277.60,470.40 277.39,470.31 277.30,470.10 277.39,469.89 277.60,469.80 277.81,469.89 277.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0277" type="tree" color="46,125,50" fill="1" layer="3" shape="291.90,470.10 291.81,470.31 291.60,470.40 291.39,470.31 291.30,470.10 291.39,469.89 291.60,469.80 291.81,469.89 291.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0278" type="tree" color="46,125,50" fill="1" layer="3" shape="305.90,470.10 305.81,470.31 305.60,470.40 305.39,470.31 305.30,470.10 305.39,469.89 305.60,469.80 305.81,469.89 305.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0279" type="tree" color="46,125,50" fill="1" layer="3" shape="319.90,470.10 319.81,470.31 319.60,470.40 319.39,470.31 319.30,470.10 319.39,469.89 319.60,469.80 319.81,469.89 319.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0280" type="tree" color="46,125,50" fill="1" layer="3" shape="333.90,470.10 333.81,470.31 333.60,470.40 333.39,470.31 333.30,470.10 333.39,469.89 333.60,469.80 333.81,469.89 333.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0281" type="tree" color="46,125,50" fill="1" layer="3" shape="347.90,470.10 347.81,470.31 347.60,470.40 347.39,470.31 347.30,470.10 347.39,469.89 347.60,469.80 347.81,469.89 347.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0282" type="tree" color="46,125,50" fill="1" layer="3" shape="361.90,470.10 361.81,470.31 361.60,470.40 361.39,470.31 361.30,470.10 361.39,469.89 361.60,469.80 361.81,469.89 361.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0283" type="tree" color="46,125,50" fill="1" layer="3" shape="375.90,470.10 375.81,470.31 375.60,470.40 375.39,470.31 375.30,470.10 375.39,469.89 375.60,469.80 375.81,469.89 375.90,470.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0096" type="pole" color="90,90,100" fill="1" layer="4" shape="267.39,470.60 267.35,470.68 267.27,470.72 267.18,470.68 267.15,470.60 267.18,470.52 267.27,470.48 267.35,470.52 267.39,470.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0097" type="pole" color="90,90,100" fill="1" layer="4" shape="299.39,470.60 299.35,470.68 299.27,470.72 299.18,470.68 299.15,470.60 299.18,470.52 299.27,470.48 299.35,470.52 299.39,470.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0098" type="pole" color="90,90,100" fill="1" layer="4" shape="331.39,470.60 331.35,470.68 331.27,470.72 331.18,470.68 331.15,470.60 331.18,470.52 331.27,470.48 331.35,470.52 331.39,470.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0284" type="tree" color="46,125,50" fill="1" layer="3" shape="373.60,9.90 373.51,10.11 373.30,10.20 373.09,10.11 373.00,9.90 373.09,9.69 373.30,9.60 373.51,9.69 373.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0285" type="tree" color="46,125,50" fill="1" layer="3" shape="359.60,9.90 359.51,10.11 359.30,10.20 359.09,10.11 359.00,9.90 359.09,9.69 359.30,9.60 359.51,9.69 359.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0286" type="tree" color="46,125,50" fill="1" layer="3" shape="345.60,9.90 345.51,10.11 345.30,10.20 345.09,10.11 345.00,9.90 345.09,9.69 345.30,9.60 345.51,9.69 345.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0287" type="tree" color="46,125,50" fill="1" layer="3" shape="331.60,9.90 331.51,10.11 331.30,10.20 331.09,10.11 331.00,9.90 331.09,9.69 331.30,9.60 331.51,9.69 331.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0288" type="tree" color="46,125,50" fill="1" layer="3" shape="317.60,9.90 317.51,10.11 317.30,10.20 317.09,10.11 317.00,9.90 317.09,9.69 317.30,9.60 317.51,9.69 317.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0289" type="tree" color="46,125,50" fill="1" layer="3" shape="303.60,9.90 303.51,10.11 303.30,10.20 303.09,10.11 303.00,9.90 303.09,9.69 303.30,9.60 303.51,9.69 303.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0290" type="tree" color="46,125,50" fill="1" layer="3" shape="289.60,9.90 289.51,10.11 289.30,10.20 289.09,10.11 289.00,9.90 289.09,9.69 289.30,9.60 289.51,9.69 289.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0291" type="tree" color="46,125,50" fill="1" layer="3" shape="275.60,9.90 275.51,10.11 275.30,10.20 275.09,10.11 275.00,9.90 275.09,9.69 275.30,9.60 275.51,9.69 275.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0292" type="tree" color="46,125,50" fill="1" layer="3" shape="261.60,9.90 261.51,10.11 261.30,10.20 261.09,10.11 261.00,9.90 261.09,9.69 261.30,9.60 261.51,9.69 261.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0099" type="pole" color="90,90,100" fill="1" layer="4" shape="369.75,9.40 369.72,9.48 369.63,9.52 369.55,9.48 369.51,9.40 369.55,9.32 369.63,9.28 369.72,9.32 369.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0100" type="pole" color="90,90,100" fill="1" layer="4" shape="337.75,9.40 337.72,9.48 337.63,9.52 337.55,9.48 337.51,9.40 337.55,9.32 337.63,9.28 337.72,9.32 337.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0101" type="pole" color="90,90,100" fill="1" layer="4" shape="305.75,9.40 305.72,9.48 305.63,9.52 305.55,9.48 305.51,9.40 305.55,9.32 305.63,9.28 305.72,9.32 305.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0293" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,20.84 396.41,21.05 396.20,21.14 395.99,21.05 395.90,20.84 395.99,20.63 396.20,20.54 396.41,20.63 396.50,20.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0294" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,34.84 396.41,35.05 396.20,35.14 395.99,35.05 395.90,34.84 395.99,34.63 396.20,34.54 396.41,34.63 396.50,34.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0295" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,48.84 396.41,49.05 396.20,49.14 395.99,49.05 395.90,48.84 395.99,48.63 396.20,48.54 396.41,48.63 396.50,48.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0296" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,62.84 396.41,63.05 396.20,63.14 395.99,63.05 395.90,62.84 395.99,62.63 396.20,62.54 396.41,62.63 396.50,62.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0102" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,24.51 395.78,24.59 395.70,24.63 395.62,24.59 395.58,24.51 395.62,24.42 395.70,24.39 395.78,24.42 395.82,24.51">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0103" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,56.51 395.78,56.59 395.70,56.63 395.62,56.59 395.58,56.51 395.62,56.42 395.70,56.39 395.78,56.42 395.82,56.51">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0297" type="tree" color="46,125,50" fill="1" layer="3" shape="408.39,-8.11 408.30,-7.90 408.09,-7.81 407.87,-7.90 407.79,-8.11 407.87,-8.32 408.09,-8.41 408.30,-8.32 408.39,-8.11">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0298" type="tree" color="46,125,50" fill="1" layer="3" shape="421.96,-4.72 421.87,-4.51 421.66,-4.42 421.45,-4.51 421.36,-4.72 421.45,-4.93 421.66,-5.02 421.87,-4.93 421.96,-4.72">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0299" type="tree" color="46,125,50" fill="1" layer="3" shape="434.89,0.64 434.81,0.85 434.59,0.94 434.38,0.85 434.29,0.64 434.38,0.42 434.59,0.34 434.81,0.42 434.89,0.64">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0300" type="tree" color="46,125,50" fill="1" layer="3" shape="446.89,7.84 446.80,8.05 446.59,8.14 446.38,8.05 446.29,7.84 446.38,7.62 446.59,7.54 446.80,7.62 446.89,7.84">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0301" type="tree" color="46,125,50" fill="1" layer="3" shape="457.77,16.61 457.68,16.82 457.47,16.91 457.26,16.82 457.17,16.61 457.26,16.39 457.47,16.31 457.68,16.39 457.77,16.61">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0302" type="tree" color="46,125,50" fill="1" layer="3" shape="467.33,26.79 467.24,27.00 467.03,27.09 466.82,27.00 466.73,26.79 466.82,26.58 467.03,26.49 467.24,26.58 467.33,26.79">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0303" type="tree" color="46,125,50" fill="1" layer="3" shape="475.39,38.18 475.30,38.40 475.09,38.48 474.88,38.40 474.79,38.18 474.88,37.97 475.09,37.88 475.30,37.97 475.39,38.18">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0304" type="tree" color="46,125,50" fill="1" layer="3" shape="481.81,50.58 481.72,50.79 481.51,50.88 481.30,50.79 481.21,50.58 481.30,50.37 481.51,50.28 481.72,50.37 481.81,50.58">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0305" type="tree" color="46,125,50" fill="1" layer="3" shape="486.45,63.74 486.37,63.96 486.15,64.04 485.94,63.96 485.85,63.74 485.94,63.53 486.15,63.44 486.37,63.53 486.45,63.74">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0104" type="pole" color="90,90,100" fill="1" layer="4" shape="411.73,-6.75 411.70,-6.67 411.61,-6.63 411.53,-6.67 411.49,-6.75 411.53,-6.84 411.61,-6.87 411.70,-6.84 411.73,-6.75">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0105" type="pole" color="90,90,100" fill="1" layer="4" shape="441.25,5.08 441.21,5.16 441.13,5.20 441.04,5.16 441.01,5.08 441.04,4.99 441.13,4.96 441.21,4.99 441.25,5.08">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0106" type="pole" color="90,90,100" fill="1" layer="4" shape="465.51,25.64 465.47,25.72 465.39,25.76 465.30,25.72 465.27,25.64 465.30,25.55 465.39,25.52 465.47,25.55 465.51,25.64">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0107" type="pole" color="90,90,100" fill="1" layer="4" shape="482.01,52.82 481.98,52.90 481.89,52.94 481.81,52.90 481.77,52.82 481.81,52.73 481.89,52.70 481.98,52.73 482.01,52.82">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0306" type="tree" color="46,125,50" fill="1" layer="3" shape="373.10,96.20 373.01,96.41 372.80,96.50 372.59,96.41 372.50,96.20 372.59,95.99 372.80,95.90 373.01,95.99 373.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0307" type="tree" color="46,125,50" fill="1" layer="3" shape="359.10,96.20 359.01,96.41 358.80,96.50 358.59,96.41 358.50,96.20 358.59,95.99 358.80,95.90 359.01,95.99 359.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0308" type="tree" color="46,125,50" fill="1" layer="3" shape="345.10,96.20 345.01,96.41 344.80,96.50 344.59,96.41 344.50,96.20 344.59,95.99 344.80,95.90 345.01,95.99 345.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0309" type="tree" color="46,125,50" fill="1" layer="3" shape="331.10,96.20 331.01,96.41 330.80,96.50 330.59,96.41 330.50,96.20 330.59,95.99 330.80,95.90 331.01,95.99 331.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0310" type="tree" color="46,125,50" fill="1" layer="3" shape="317.10,96.20 317.01,96.41 316.80,96.50 316.59,96.41 316.50,96.20 316.59,95.99 316.80,95.90 317.01,95.99 317.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0311" type="tree" color="46,125,50" fill="1" layer="3" shape="303.10,96.20 303.01,96.41 302.80,96.50 302.59,96.41 302.50,96.20 302.59,95.99 302.80,95.90 303.01,95.99 303.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0312" type="tree" color="46,125,50" fill="1" layer="3" shape="289.10,96.20 289.01,96.41 288.80,96.50 288.59,96.41 288.50,96.20 288.59,95.99 288.80,95.90 289.01,95.99 289.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0313" type="tree" color="46,125,50" fill="1" layer="3" shape="275.10,96.20 275.01,96.41 274.80,96.50 274.59,96.41 274.50,96.20 274.59,95.99 274.80,95.90 275.01,95.99 275.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0314" type="tree" color="46,125,50" fill="1" layer="3" shape="261.10,96.20 261.01,96.41 260.80,96.50 260.59,96.41 260.50,96.20 260.59,95.99 260.80,95.90 261.01,95.99 261.10,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0108" type="pole" color="90,90,100" fill="1" layer="4" shape="369.25,95.70 369.22,95.78 369.13,95.82 369.05,95.78 369.01,95.70 369.05,95.62 369.13,95.58 369.22,95.62 369.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0109" type="pole" color="90,90,100" fill="1" layer="4" shape="337.25,95.70 337.22,95.78 337.13,95.82 337.05,95.78 337.01,95.70 337.05,95.62 337.13,95.58 337.22,95.62 337.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0110" type="pole" color="90,90,100" fill="1" layer="4" shape="305.25,95.70 305.22,95.78 305.13,95.82 305.05,95.78 305.01,95.70 305.05,95.62 305.13,95.58 305.22,95.62 305.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0315" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,72.80 384.01,73.01 383.80,73.10 383.59,73.01 383.50,72.80 383.59,72.59 383.80,72.50 384.01,72.59 384.10,72.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0316" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,58.80 384.01,59.01 383.80,59.10 383.59,59.01 383.50,58.80 383.59,58.59 383.80,58.50 384.01,58.59 384.10,58.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0317" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,44.80 384.01,45.01 383.80,45.10 383.59,45.01 383.50,44.80 383.59,44.59 383.80,44.50 384.01,44.59 384.10,44.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0318" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,30.80 384.01,31.01 383.80,31.10 383.59,31.01 383.50,30.80 383.59,30.59 383.80,30.50 384.01,30.59 384.10,30.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0111" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,69.13 384.38,69.22 384.30,69.25 384.22,69.22 384.18,69.13 384.22,69.05 384.30,69.01 384.38,69.05 384.42,69.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0112" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,37.13 384.38,37.22 384.30,37.25 384.22,37.22 384.18,37.13 384.22,37.05 384.30,37.01 384.38,37.05 384.42,37.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0319" type="tree" color="46,125,50" fill="1" layer="3" shape="407.53,104.80 407.44,105.02 407.23,105.10 407.01,105.02 406.93,104.80 407.01,104.59 407.23,104.50 407.44,104.59 407.53,104.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0320" type="tree" color="46,125,50" fill="1" layer="3" shape="412.72,117.66 412.63,117.87 412.42,117.96 412.21,117.87 412.12,117.66 412.21,117.45 412.42,117.36 412.63,117.45 412.72,117.66">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0321" type="tree" color="46,125,50" fill="1" layer="3" shape="413.86,131.42 413.77,131.63 413.56,131.72 413.35,131.63 413.26,131.42 413.35,131.21 413.56,131.12 413.77,131.21 413.86,131.42">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0322" type="tree" color="46,125,50" fill="1" layer="3" shape="410.34,144.86 410.25,145.08 410.04,145.16 409.83,145.08 409.74,144.86 409.83,144.65 410.04,144.56 410.25,144.65 410.34,144.86">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0323" type="tree" color="46,125,50" fill="1" layer="3" shape="403.61,157.13 403.52,157.34 403.31,157.43 403.10,157.34 403.01,157.13 403.10,156.91 403.31,156.83 403.52,156.91 403.61,157.13">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0324" type="tree" color="46,125,50" fill="1" layer="3" shape="395.43,168.49 395.34,168.70 395.13,168.79 394.92,168.70 394.83,168.49 394.92,168.27 395.13,168.19 395.34,168.27 395.43,168.49">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0325" type="tree" color="46,125,50" fill="1" layer="3" shape="387.25,179.85 387.16,180.06 386.95,180.15 386.74,180.06 386.65,179.85 386.74,179.64 386.95,179.55 387.16,179.64 387.25,179.85">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0326" type="tree" color="46,125,50" fill="1" layer="3" shape="380.61,192.16 380.52,192.37 380.31,192.46 380.10,192.37 380.01,192.16 380.10,191.95 380.31,191.86 380.52,191.95 380.61,192.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0327" type="tree" color="46,125,50" fill="1" layer="3" shape="379.27,205.90 379.19,206.12 378.97,206.20 378.76,206.12 378.67,205.90 378.76,205.69 378.97,205.60 379.19,205.69 379.27,205.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0113" type="pole" color="90,90,100" fill="1" layer="4" shape="408.65,108.34 408.61,108.43 408.53,108.46 408.44,108.43 408.41,108.34 408.44,108.26 408.53,108.22 408.61,108.26 408.65,108.34">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0114" type="pole" color="90,90,100" fill="1" layer="4" shape="411.66,139.25 411.63,139.34 411.54,139.37 411.46,139.34 411.42,139.25 411.46,139.17 411.54,139.13 411.63,139.17 411.66,139.25">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0115" type="pole" color="90,90,100" fill="1" layer="4" shape="379.55,194.10 379.51,194.19 379.43,194.22 379.34,194.19 379.31,194.10 379.34,194.02 379.43,193.98 379.51,194.02 379.55,194.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0328" type="tree" color="46,125,50" fill="1" layer="3" shape="412.45,83.80 412.36,84.01 412.15,84.10 411.94,84.01 411.85,83.80 411.94,83.59 412.15,83.50 412.36,83.59 412.45,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0329" type="tree" color="46,125,50" fill="1" layer="3" shape="426.45,83.80 426.36,84.01 426.15,84.10 425.94,84.01 425.85,83.80 425.94,83.59 426.15,83.50 426.36,83.59 426.45,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0330" type="tree" color="46,125,50" fill="1" layer="3" shape="440.45,83.80 440.36,84.01 440.15,84.10 439.94,84.01 439.85,83.80 439.94,83.59 440.15,83.50 440.36,83.59 440.45,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0331" type="tree" color="46,125,50" fill="1" layer="3" shape="454.45,83.80 454.36,84.01 454.15,84.10 453.94,84.01 453.85,83.80 453.94,83.59 454.15,83.50 454.36,83.59 454.45,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0116" type="pole" color="90,90,100" fill="1" layer="4" shape="415.94,84.30 415.90,84.38 415.82,84.42 415.73,84.38 415.70,84.30 415.73,84.22 415.82,84.18 415.90,84.22 415.94,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0117" type="pole" color="90,90,100" fill="1" layer="4" shape="447.94,84.30 447.90,84.38 447.82,84.42 447.73,84.38 447.70,84.30 447.73,84.22 447.82,84.18 447.90,84.22 447.94,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0332" type="tree" color="46,125,50" fill="1" layer="3" shape="369.32,218.07 369.23,218.28 369.02,218.37 368.80,218.28 368.72,218.07 368.80,217.86 369.02,217.77 369.23,217.86 369.32,218.07">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0333" type="tree" color="46,125,50" fill="1" layer="3" shape="366.35,204.43 366.27,204.64 366.05,204.73 365.84,204.64 365.75,204.43 365.84,204.22 366.05,204.13 366.27,204.22 366.35,204.43">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0334" type="tree" color="46,125,50" fill="1" layer="3" shape="368.26,190.67 368.17,190.88 367.96,190.97 367.75,190.88 367.66,190.67 367.75,190.46 367.96,190.37 368.17,190.46 368.26,190.67">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0335" type="tree" color="46,125,50" fill="1" layer="3" shape="374.02,178.01 373.93,178.22 373.72,178.31 373.51,178.22 373.42,178.01 373.51,177.80 373.72,177.71 373.93,177.80 374.02,178.01">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0336" type="tree" color="46,125,50" fill="1" layer="3" shape="381.70,166.34 381.61,166.55 381.40,166.64 381.18,166.55 381.10,166.34 381.18,166.13 381.40,166.04 381.61,166.13 381.70,166.34">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0337" type="tree" color="46,125,50" fill="1" layer="3" shape="389.88,154.98 389.79,155.19 389.58,155.28 389.36,155.19 389.28,154.98 389.36,154.76 389.58,154.68 389.79,154.76 389.88,154.98">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0338" type="tree" color="46,125,50" fill="1" layer="3" shape="397.24,143.11 397.15,143.32 396.94,143.41 396.73,143.32 396.64,143.11 396.73,142.90 396.94,142.81 397.15,142.90 397.24,143.11">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0339" type="tree" color="46,125,50" fill="1" layer="3" shape="401.51,129.93 401.43,130.14 401.21,130.23 401.00,130.14 400.91,129.93 401.00,129.72 401.21,129.63 401.43,129.72 401.51,129.93">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0340" type="tree" color="46,125,50" fill="1" layer="3" shape="399.55,116.27 399.46,116.49 399.25,116.57 399.04,116.49 398.95,116.27 399.04,116.06 399.25,115.97 399.46,116.06 399.55,116.27">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0118" type="pole" color="90,90,100" fill="1" layer="4" shape="368.59,214.34 368.56,214.42 368.47,214.46 368.39,214.42 368.35,214.34 368.39,214.25 368.47,214.22 368.56,214.25 368.59,214.34">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0119" type="pole" color="90,90,100" fill="1" layer="4" shape="371.55,183.42 371.52,183.50 371.43,183.54 371.35,183.50 371.31,183.42 371.35,183.33 371.43,183.30 371.52,183.33 371.55,183.42">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0120" type="pole" color="90,90,100" fill="1" layer="4" shape="402.20,128.06 402.17,128.15 402.08,128.18 402.00,128.15 401.96,128.06 402.00,127.98 402.08,127.94 402.17,127.98 402.20,128.06">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0341" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,263.60 396.41,263.81 396.20,263.90 395.99,263.81 395.90,263.60 395.99,263.39 396.20,263.30 396.41,263.39 396.50,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0342" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,277.60 396.41,277.81 396.20,277.90 395.99,277.81 395.90,277.60 395.99,277.39 396.20,277.30 396.41,277.39 396.50,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0343" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,291.60 396.41,291.81 396.20,291.90 395.99,291.81 395.90,291.60 395.99,291.39 396.20,291.30 396.41,291.39 396.50,291.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0344" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,305.60 396.41,305.81 396.20,305.90 395.99,305.81 395.90,305.60 395.99,305.39 396.20,305.30 396.41,305.39 396.50,305.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0345" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,319.60 396.41,319.81 396.20,319.90 395.99,319.81 395.90,319.60 395.99,319.39 396.20,319.30 396.41,319.39 396.50,319.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0346" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,333.60 396.41,333.81 396.20,333.90 395.99,333.81 395.90,333.60 395.99,333.39 396.20,333.30 396.41,333.39 396.50,333.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0347" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,347.60 396.41,347.81 396.20,347.90 395.99,347.81 395.90,347.60 395.99,347.39 396.20,347.30 396.41,347.39 396.50,347.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0348" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,361.60 396.41,361.81 396.20,361.90 395.99,361.81 395.90,361.60 395.99,361.39 396.20,361.30 396.41,361.39 396.50,361.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0349" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,375.60 396.41,375.81 396.20,375.90 395.99,375.81 395.90,375.60 395.99,375.39 396.20,375.30 396.41,375.39 396.50,375.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0121" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,267.27 395.78,267.35 395.70,267.39 395.62,267.35 395.58,267.27 395.62,267.18 395.70,267.15 395.78,267.18 395.82,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0122" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,299.27 395.78,299.35 395.70,299.39 395.62,299.35 395.58,299.27 395.62,299.18 395.70,299.15 395.78,299.18 395.82,299.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0123" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,331.27 395.78,331.35 395.70,331.39 395.62,331.35 395.58,331.27 395.62,331.18 395.70,331.15 395.78,331.18 395.82,331.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0350" type="tree" color="46,125,50" fill="1" layer="3" shape="449.30,226.90 449.21,227.11 449.00,227.20 448.79,227.11 448.70,226.90 448.79,226.69 449.00,226.60 449.21,226.69 449.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0351" type="tree" color="46,125,50" fill="1" layer="3" shape="463.30,226.90 463.21,227.11 463.00,227.20 462.79,227.11 462.70,226.90 462.79,226.69 463.00,226.60 463.21,226.69 463.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0352" type="tree" color="46,125,50" fill="1" layer="3" shape="407.00,230.10 406.91,230.31 406.70,230.40 406.49,230.31 406.40,230.10 406.49,229.89 406.70,229.80 406.91,229.89 407.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0353" type="tree" color="46,125,50" fill="1" layer="3" shape="421.00,230.10 420.91,230.31 420.70,230.40 420.49,230.31 420.40,230.10 420.49,229.89 420.70,229.80 420.91,229.89 421.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0354" type="tree" color="46,125,50" fill="1" layer="3" shape="364.13,249.90 364.04,250.11 363.83,250.20 363.62,250.11 363.53,249.90 363.62,249.69 363.83,249.60 364.04,249.69 364.13,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0355" type="tree" color="46,125,50" fill="1" layer="3" shape="350.13,249.90 350.04,250.11 349.83,250.20 349.62,250.11 349.53,249.90 349.62,249.69 349.83,249.60 350.04,249.69 350.13,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0356" type="tree" color="46,125,50" fill="1" layer="3" shape="336.13,249.90 336.04,250.11 335.83,250.20 335.62,250.11 335.53,249.90 335.62,249.69 335.83,249.60 336.04,249.69 336.13,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0357" type="tree" color="46,125,50" fill="1" layer="3" shape="322.13,249.90 322.04,250.11 321.83,250.20 321.62,250.11 321.53,249.90 321.62,249.69 321.83,249.60 322.04,249.69 322.13,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0358" type="tree" color="46,125,50" fill="1" layer="3" shape="308.13,249.90 308.04,250.11 307.83,250.20 307.62,250.11 307.53,249.90 307.62,249.69 307.83,249.60 308.04,249.69 308.13,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0359" type="tree" color="46,125,50" fill="1" layer="3" shape="294.13,249.90 294.04,250.11 293.83,250.20 293.62,250.11 293.53,249.90 293.62,249.69 293.83,249.60 294.04,249.69 294.13,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0124" type="pole" color="90,90,100" fill="1" layer="4" shape="360.28,249.40 360.25,249.48 360.16,249.52 360.08,249.48 360.04,249.40 360.08,249.32 360.16,249.28 360.25,249.32 360.28,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0125" type="pole" color="90,90,100" fill="1" layer="4" shape="328.28,249.40 328.25,249.48 328.16,249.52 328.08,249.48 328.04,249.40 328.08,249.32 328.16,249.28 328.25,249.32 328.28,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0126" type="pole" color="90,90,100" fill="1" layer="4" shape="296.28,249.40 296.25,249.48 296.16,249.52 296.08,249.48 296.04,249.40 296.08,249.32 296.16,249.28 296.25,249.32 296.28,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0360" type="tree" color="46,125,50" fill="1" layer="3" shape="373.10,396.20 373.01,396.41 372.80,396.50 372.59,396.41 372.50,396.20 372.59,395.99 372.80,395.90 373.01,395.99 373.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0361" type="tree" color="46,125,50" fill="1" layer="3" shape="359.10,396.20 359.01,396.41 358.80,396.50 358.59,396.41 358.50,396.20 358.59,395.99 358.80,395.90 359.01,395.99 359.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0362" type="tree" color="46,125,50" fill="1" layer="3" shape="345.10,396.20 345.01,396.41 344.80,396.50 344.59,396.41 344.50,396.20 344.59,395.99 344.80,395.90 345.01,395.99 345.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0363" type="tree" color="46,125,50" fill="1" layer="3" shape="331.10,396.20 331.01,396.41 330.80,396.50 330.59,396.41 330.50,396.20 330.59,395.99 330.80,395.90 331.01,395.99 331.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0364" type="tree" color="46,125,50" fill="1" layer="3" shape="317.10,396.20 317.01,396.41 316.80,396.50 316.59,396.41 316.50,396.20 316.59,395.99 316.80,395.90 317.01,395.99 317.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0365" type="tree" color="46,125,50" fill="1" layer="3" shape="303.10,396.20 303.01,396.41 302.80,396.50 302.59,396.41 302.50,396.20 302.59,395.99 302.80,395.90 303.01,395.99 303.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0366" type="tree" color="46,125,50" fill="1" layer="3" shape="289.10,396.20 289.01,396.41 288.80,396.50 288.59,396.41 288.50,396.20 288.59,395.99 288.80,395.90 289.01,395.99 289.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0367" type="tree" color="46,125,50" fill="1" layer="3" shape="275.10,396.20 275.01,396.41 274.80,396.50 274.59,396.41 274.50,396.20 274.59,395.99 274.80,395.90 275.01,395.99 275.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0368" type="tree" color="46,125,50" fill="1" layer="3" shape="261.10,396.20 261.01,396.41 260.80,396.50 260.59,396.41 260.50,396.20 260.59,395.99 260.80,395.90 261.01,395.99 261.10,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0127" type="pole" color="90,90,100" fill="1" layer="4" shape="369.25,395.70 369.22,395.78 369.13,395.82 369.05,395.78 369.01,395.70 369.05,395.62 369.13,395.58 369.22,395.62 369.25,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0128" type="pole" color="90,90,100" fill="1" layer="4" shape="337.25,395.70 337.22,395.78 337.13,395.82 337.05,395.78 337.01,395.70 337.05,395.62 337.13,395.58 337.22,395.62 337.25,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0129" type="pole" color="90,90,100" fill="1" layer="4" shape="305.25,395.70 305.22,395.78 305.13,395.82 305.05,395.78 305.01,395.70 305.05,395.62 305.13,395.58 305.22,395.62 305.25,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0369" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,372.80 384.01,373.01 383.80,373.10 383.59,373.01 383.50,372.80 383.59,372.59 383.80,372.50 384.01,372.59 384.10,372.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0370" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,358.80 384.01,359.01 383.80,359.10 383.59,359.01 383.50,358.80 383.59,358.59 383.80,358.50 384.01,358.59 384.10,358.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0371" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,344.80 384.01,345.01 383.80,345.10 383.59,345.01 383.50,344.80 383.59,344.59 383.80,344.50 384.01,344.59 384.10,344.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0372" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,330.80 384.01,331.01 383.80,331.10 383.59,331.01 383.50,330.80 383.59,330.59 383.80,330.50 384.01,330.59 384.10,330.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0373" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,316.80 384.01,317.01 383.80,317.10 383.59,317.01 383.50,316.80 383.59,316.59 383.80,316.50 384.01,316.59 384.10,316.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0374" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,302.80 384.01,303.01 383.80,303.10 383.59,303.01 383.50,302.80 383.59,302.59 383.80,302.50 384.01,302.59 384.10,302.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0375" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,288.80 384.01,289.01 383.80,289.10 383.59,289.01 383.50,288.80 383.59,288.59 383.80,288.50 384.01,288.59 384.10,288.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0376" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,274.80 384.01,275.01 383.80,275.10 383.59,275.01 383.50,274.80 383.59,274.59 383.80,274.50 384.01,274.59 384.10,274.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0377" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,260.80 384.01,261.01 383.80,261.10 383.59,261.01 383.50,260.80 383.59,260.59 383.80,260.50 384.01,260.59 384.10,260.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0130" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,369.13 384.38,369.22 384.30,369.25 384.22,369.22 384.18,369.13 384.22,369.05 384.30,369.01 384.38,369.05 384.42,369.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0131" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,337.13 384.38,337.22 384.30,337.25 384.22,337.22 384.18,337.13 384.22,337.05 384.30,337.01 384.38,337.05 384.42,337.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0132" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,305.13 384.38,305.22 384.30,305.25 384.22,305.22 384.18,305.13 384.22,305.05 384.30,305.01 384.38,305.05 384.42,305.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0378" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,407.20 396.41,407.41 396.20,407.50 395.99,407.41 395.90,407.20 395.99,406.99 396.20,406.90 396.41,406.99 396.50,407.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0379" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,421.20 396.41,421.41 396.20,421.50 395.99,421.41 395.90,421.20 395.99,420.99 396.20,420.90 396.41,420.99 396.50,421.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0380" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,435.20 396.41,435.41 396.20,435.50 395.99,435.41 395.90,435.20 395.99,434.99 396.20,434.90 396.41,434.99 396.50,435.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0381" type="tree" color="46,125,50" fill="1" layer="3" shape="396.50,449.20 396.41,449.41 396.20,449.50 395.99,449.41 395.90,449.20 395.99,448.99 396.20,448.90 396.41,448.99 396.50,449.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0133" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,410.87 395.78,410.95 395.70,410.99 395.62,410.95 395.58,410.87 395.62,410.78 395.70,410.75 395.78,410.78 395.82,410.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0134" type="pole" color="90,90,100" fill="1" layer="4" shape="395.82,442.87 395.78,442.95 395.70,442.99 395.62,442.95 395.58,442.87 395.62,442.78 395.70,442.75 395.78,442.78 395.82,442.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0382" type="tree" color="46,125,50" fill="1" layer="3" shape="407.50,383.80 407.41,384.01 407.20,384.10 406.99,384.01 406.90,383.80 406.99,383.59 407.20,383.50 407.41,383.59 407.50,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0383" type="tree" color="46,125,50" fill="1" layer="3" shape="421.50,383.80 421.41,384.01 421.20,384.10 420.99,384.01 420.90,383.80 420.99,383.59 421.20,383.50 421.41,383.59 421.50,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0384" type="tree" color="46,125,50" fill="1" layer="3" shape="435.50,383.80 435.41,384.01 435.20,384.10 434.99,384.01 434.90,383.80 434.99,383.59 435.20,383.50 435.41,383.59 435.50,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0385" type="tree" color="46,125,50" fill="1" layer="3" shape="449.50,383.80 449.41,384.01 449.20,384.10 448.99,384.01 448.90,383.80 448.99,383.59 449.20,383.50 449.41,383.59 449.50,383.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0135" type="pole" color="90,90,100" fill="1" layer="4" shape="410.99,384.30 410.95,384.38 410.87,384.42 410.78,384.38 410.75,384.30 410.78,384.22 410.87,384.18 410.95,384.22 410.99,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0136" type="pole" color="90,90,100" fill="1" layer="4" shape="442.99,384.30 442.95,384.38 442.87,384.42 442.78,384.38 442.75,384.30 442.78,384.22 442.87,384.18 442.95,384.22 442.99,384.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0386" type="tree" color="46,125,50" fill="1" layer="3" shape="271.30,493.10 271.21,493.31 271.00,493.40 270.79,493.31 270.70,493.10 270.79,492.89 271.00,492.80 271.21,492.89 271.30,493.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0387" type="tree" color="46,125,50" fill="1" layer="3" shape="373.60,489.90 373.51,490.11 373.30,490.20 373.09,490.11 373.00,489.90 373.09,489.69 373.30,489.60 373.51,489.69 373.60,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0388" type="tree" color="46,125,50" fill="1" layer="3" shape="359.60,489.90 359.51,490.11 359.30,490.20 359.09,490.11 359.00,489.90 359.09,489.69 359.30,489.60 359.51,489.69 359.60,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0389" type="tree" color="46,125,50" fill="1" layer="3" shape="345.60,489.90 345.51,490.11 345.30,490.20 345.09,490.11 345.00,489.90 345.09,489.69 345.30,489.60 345.51,489.69 345.60,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0390" type="tree" color="46,125,50" fill="1" layer="3" shape="331.60,489.90 331.51,490.11 331.30,490.20 331.09,490.11 331.00,489.90 331.09,489.69 331.30,489.60 331.51,489.69 331.60,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0391" type="tree" color="46,125,50" fill="1" layer="3" shape="317.60,489.90 317.51,490.11 317.30,490.20 317.09,490.11 317.00,489.90 317.09,489.69 317.30,489.60 317.51,489.69 317.60,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0392" type="tree" color="46,125,50" fill="1" layer="3" shape="303.60,489.90 303.51,490.11 303.30,490.20 303.09,490.11 303.00,489.90 303.09,489.69 303.30,489.60 303.51,489.69 303.60,489.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0137" type="pole" color="90,90,100" fill="1" layer="4" shape="369.75,489.40 369.72,489.48 369.63,489.52 369.55,489.48 369.51,489.40 369.55,489.32 369.63,489.28 369.72,489.32 369.75,489.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0138" type="pole" color="90,90,100" fill="1" layer="4" shape="337.75,489.40 337.72,489.48 337.63,489.52 337.55,489.48 337.51,489.40 337.55,489.32 337.63,489.28 337.72,489.32 337.75,489.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0139" type="pole" color="90,90,100" fill="1" layer="4" shape="305.75,489.40 305.72,489.48 305.63,489.52 305.55,489.48 305.51,489.40 305.55,489.32 305.63,489.28 305.72,489.32 305.75,489.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0393" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,459.16 384.01,459.37 383.80,459.46 383.59,459.37 383.50,459.16 383.59,458.95 383.80,458.86 384.01,458.95 384.10,459.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0394" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,445.16 384.01,445.37 383.80,445.46 383.59,445.37 383.50,445.16 383.59,444.95 383.80,444.86 384.01,444.95 384.10,445.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0395" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,431.16 384.01,431.37 383.80,431.46 383.59,431.37 383.50,431.16 383.59,430.95 383.80,430.86 384.01,430.95 384.10,431.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0396" type="tree" color="46,125,50" fill="1" layer="3" shape="384.10,417.16 384.01,417.37 383.80,417.46 383.59,417.37 383.50,417.16 383.59,416.95 383.80,416.86 384.01,416.95 384.10,417.16">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0140" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,455.49 384.38,455.58 384.30,455.61 384.22,455.58 384.18,455.49 384.22,455.41 384.30,455.37 384.38,455.41 384.42,455.49">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0141" type="pole" color="90,90,100" fill="1" layer="4" shape="384.42,423.49 384.38,423.58 384.30,423.61 384.22,423.58 384.18,423.49 384.22,423.41 384.30,423.37 384.38,423.41 384.42,423.49">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0397" type="tree" color="46,125,50" fill="1" layer="3" shape="406.79,468.13 406.70,468.34 406.49,468.43 406.27,468.34 406.19,468.13 406.27,467.92 406.49,467.83 406.70,467.92 406.79,468.13">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0398" type="tree" color="46,125,50" fill="1" layer="3" shape="420.13,464.04 420.04,464.25 419.83,464.34 419.62,464.25 419.53,464.04 419.62,463.83 419.83,463.74 420.04,463.83 420.13,464.04">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0399" type="tree" color="46,125,50" fill="1" layer="3" shape="432.57,457.71 432.48,457.92 432.27,458.01 432.06,457.92 431.97,457.71 432.06,457.50 432.27,457.41 432.48,457.50 432.57,457.71">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0400" type="tree" color="46,125,50" fill="1" layer="3" shape="443.73,449.33 443.65,449.54 443.43,449.63 443.22,449.54 443.13,449.33 443.22,449.12 443.43,449.03 443.65,449.12 443.73,449.33">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0401" type="tree" color="46,125,50" fill="1" layer="3" shape="453.29,439.15 453.20,439.36 452.99,439.45 452.78,439.36 452.69,439.15 452.78,438.94 452.99,438.85 453.20,438.94 453.29,439.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0402" type="tree" color="46,125,50" fill="1" layer="3" shape="460.95,427.47 460.86,427.68 460.65,427.77 460.44,427.68 460.35,427.47 460.44,427.25 460.65,427.17 460.86,427.25 460.95,427.47">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0403" type="tree" color="46,125,50" fill="1" layer="3" shape="466.48,414.62 466.39,414.83 466.18,414.92 465.97,414.83 465.88,414.62 465.97,414.41 466.18,414.32 466.39,414.41 466.48,414.62">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0142" type="pole" color="90,90,100" fill="1" layer="4" shape="410.21,467.78 410.18,467.87 410.09,467.90 410.01,467.87 409.97,467.78 410.01,467.70 410.09,467.66 410.18,467.70 410.21,467.78">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0143" type="pole" color="90,90,100" fill="1" layer="4" shape="438.82,454.03 438.79,454.12 438.70,454.15 438.62,454.12 438.58,454.03 438.62,453.95 438.70,453.91 438.79,453.95 438.82,454.03">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0144" type="pole" color="90,90,100" fill="1" layer="4" shape="459.73,430.12 459.70,430.21 459.61,430.24 459.53,430.21 459.49,430.12 459.53,430.04 459.61,430.00 459.70,430.04 459.73,430.12">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0404" type="tree" color="46,125,50" fill="1" layer="3" shape="468.43,73.51 468.34,73.73 468.13,73.81 467.92,73.73 467.83,73.51 467.92,73.30 468.13,73.21 468.34,73.30 468.43,73.51">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0405" type="tree" color="46,125,50" fill="1" layer="3" shape="464.34,60.17 464.25,60.38 464.04,60.47 463.83,60.38 463.74,60.17 463.83,59.96 464.04,59.87 464.25,59.96 464.34,60.17">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0406" type="tree" color="46,125,50" fill="1" layer="3" shape="458.01,47.73 457.92,47.94 457.71,48.03 457.50,47.94 457.41,47.73 457.50,47.52 457.71,47.43 457.92,47.52 458.01,47.73">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0407" type="tree" color="46,125,50" fill="1" layer="3" shape="449.63,36.57 449.54,36.78 449.33,36.87 449.12,36.78 449.03,36.57 449.12,36.35 449.33,36.27 449.54,36.35 449.63,36.57">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0408" type="tree" color="46,125,50" fill="1" layer="3" shape="439.45,27.01 439.36,27.22 439.15,27.31 438.94,27.22 438.85,27.01 438.94,26.80 439.15,26.71 439.36,26.80 439.45,27.01">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0409" type="tree" color="46,125,50" fill="1" layer="3" shape="427.77,19.35 427.68,19.56 427.47,19.65 427.25,19.56 427.17,19.35 427.25,19.14 427.47,19.05 427.68,19.14 427.77,19.35">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0410" type="tree" color="46,125,50" fill="1" layer="3" shape="414.92,13.82 414.83,14.03 414.62,14.12 414.41,14.03 414.32,13.82 414.41,13.61 414.62,13.52 414.83,13.61 414.92,13.82">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0145" type="pole" color="90,90,100" fill="1" layer="4" shape="467.90,69.91 467.87,69.99 467.78,70.03 467.70,69.99 467.66,69.91 467.70,69.82 467.78,69.79 467.87,69.82 467.90,69.91">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0146" type="pole" color="90,90,100" fill="1" layer="4" shape="454.15,41.30 454.12,41.38 454.03,41.42 453.95,41.38 453.91,41.30 453.95,41.21 454.03,41.18 454.12,41.21 454.15,41.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0147" type="pole" color="90,90,100" fill="1" layer="4" shape="430.24,20.39 430.21,20.47 430.12,20.51 430.04,20.47 430.00,20.39 430.04,20.30 430.12,20.27 430.21,20.30 430.24,20.39">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0411" type="tree" color="46,125,50" fill="1" layer="3" shape="459.46,96.20 459.37,96.41 459.16,96.50 458.95,96.41 458.86,96.20 458.95,95.99 459.16,95.90 459.37,95.99 459.46,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0412" type="tree" color="46,125,50" fill="1" layer="3" shape="445.46,96.20 445.37,96.41 445.16,96.50 444.95,96.41 444.86,96.20 444.95,95.99 445.16,95.90 445.37,95.99 445.46,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0413" type="tree" color="46,125,50" fill="1" layer="3" shape="431.46,96.20 431.37,96.41 431.16,96.50 430.95,96.41 430.86,96.20 430.95,95.99 431.16,95.90 431.37,95.99 431.46,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0414" type="tree" color="46,125,50" fill="1" layer="3" shape="417.46,96.20 417.37,96.41 417.16,96.50 416.95,96.41 416.86,96.20 416.95,95.99 417.16,95.90 417.37,95.99 417.46,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0148" type="pole" color="90,90,100" fill="1" layer="4" shape="455.61,95.70 455.58,95.78 455.49,95.82 455.41,95.78 455.37,95.70 455.41,95.62 455.49,95.58 455.58,95.62 455.61,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0149" type="pole" color="90,90,100" fill="1" layer="4" shape="423.61,95.70 423.58,95.78 423.49,95.82 423.41,95.78 423.37,95.70 423.41,95.62 423.49,95.58 423.58,95.62 423.61,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0415" type="tree" color="46,125,50" fill="1" layer="3" shape="493.40,209.00 493.31,209.21 493.10,209.30 492.89,209.21 492.80,209.00 492.89,208.79 493.10,208.70 493.31,208.79 493.40,209.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0416" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,106.70 490.11,106.91 489.90,107.00 489.69,106.91 489.60,106.70 489.69,106.49 489.90,106.40 490.11,106.49 490.20,106.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0417" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,120.70 490.11,120.91 489.90,121.00 489.69,120.91 489.60,120.70 489.69,120.49 489.90,120.40 490.11,120.49 490.20,120.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0418" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,134.70 490.11,134.91 489.90,135.00 489.69,134.91 489.60,134.70 489.69,134.49 489.90,134.40 490.11,134.49 490.20,134.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0419" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,148.70 490.11,148.91 489.90,149.00 489.69,148.91 489.60,148.70 489.69,148.49 489.90,148.40 490.11,148.49 490.20,148.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0420" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,162.70 490.11,162.91 489.90,163.00 489.69,162.91 489.60,162.70 489.69,162.49 489.90,162.40 490.11,162.49 490.20,162.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0421" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,176.70 490.11,176.91 489.90,177.00 489.69,176.91 489.60,176.70 489.69,176.49 489.90,176.40 490.11,176.49 490.20,176.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0150" type="pole" color="90,90,100" fill="1" layer="4" shape="489.52,110.37 489.48,110.45 489.40,110.49 489.32,110.45 489.28,110.37 489.32,110.28 489.40,110.25 489.48,110.28 489.52,110.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0151" type="pole" color="90,90,100" fill="1" layer="4" shape="489.52,142.37 489.48,142.45 489.40,142.49 489.32,142.45 489.28,142.37 489.32,142.28 489.40,142.25 489.48,142.28 489.52,142.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0152" type="pole" color="90,90,100" fill="1" layer="4" shape="489.52,174.37 489.48,174.45 489.40,174.49 489.32,174.45 489.28,174.37 489.32,174.28 489.40,174.25 489.48,174.28 489.52,174.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0422" type="tree" color="46,125,50" fill="1" layer="3" shape="421.30,253.10 421.21,253.31 421.00,253.40 420.79,253.31 420.70,253.10 420.79,252.89 421.00,252.80 421.21,252.89 421.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0423" type="tree" color="46,125,50" fill="1" layer="3" shape="407.30,253.10 407.21,253.31 407.00,253.40 406.79,253.31 406.70,253.10 406.79,252.89 407.00,252.80 407.21,252.89 407.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0424" type="tree" color="46,125,50" fill="1" layer="3" shape="459.90,249.90 459.81,250.11 459.60,250.20 459.39,250.11 459.30,249.90 459.39,249.69 459.60,249.60 459.81,249.69 459.90,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0425" type="tree" color="46,125,50" fill="1" layer="3" shape="445.90,249.90 445.81,250.11 445.60,250.20 445.39,250.11 445.30,249.90 445.39,249.69 445.60,249.60 445.81,249.69 445.90,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0426" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,216.40 470.31,216.61 470.10,216.70 469.89,216.61 469.80,216.40 469.89,216.19 470.10,216.10 470.31,216.19 470.40,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0427" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,202.40 470.31,202.61 470.10,202.70 469.89,202.61 469.80,202.40 469.89,202.19 470.10,202.10 470.31,202.19 470.40,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0428" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,188.40 470.31,188.61 470.10,188.70 469.89,188.61 469.80,188.40 469.89,188.19 470.10,188.10 470.31,188.19 470.40,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0429" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,174.40 470.31,174.61 470.10,174.70 469.89,174.61 469.80,174.40 469.89,174.19 470.10,174.10 470.31,174.19 470.40,174.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0430" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,160.40 470.31,160.61 470.10,160.70 469.89,160.61 469.80,160.40 469.89,160.19 470.10,160.10 470.31,160.19 470.40,160.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0431" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,146.40 470.31,146.61 470.10,146.70 469.89,146.61 469.80,146.40 469.89,146.19 470.10,146.10 470.31,146.19 470.40,146.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0432" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,132.40 470.31,132.61 470.10,132.70 469.89,132.61 469.80,132.40 469.89,132.19 470.10,132.10 470.31,132.19 470.40,132.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0433" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,118.40 470.31,118.61 470.10,118.70 469.89,118.61 469.80,118.40 469.89,118.19 470.10,118.10 470.31,118.19 470.40,118.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0434" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,104.40 470.31,104.61 470.10,104.70 469.89,104.61 469.80,104.40 469.89,104.19 470.10,104.10 470.31,104.19 470.40,104.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0153" type="pole" color="90,90,100" fill="1" layer="4" shape="470.72,212.73 470.68,212.82 470.60,212.85 470.52,212.82 470.48,212.73 470.52,212.65 470.60,212.61 470.68,212.65 470.72,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0154" type="pole" color="90,90,100" fill="1" layer="4" shape="470.72,180.73 470.68,180.82 470.60,180.85 470.52,180.82 470.48,180.73 470.52,180.65 470.60,180.61 470.68,180.65 470.72,180.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0155" type="pole" color="90,90,100" fill="1" layer="4" shape="470.72,148.73 470.68,148.82 470.60,148.85 470.52,148.82 470.48,148.73 470.52,148.65 470.60,148.61 470.68,148.65 470.72,148.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0435" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,260.40 490.11,260.61 489.90,260.70 489.69,260.61 489.60,260.40 489.69,260.19 489.90,260.10 490.11,260.19 490.20,260.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0436" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,274.40 490.11,274.61 489.90,274.70 489.69,274.61 489.60,274.40 489.69,274.19 489.90,274.10 490.11,274.19 490.20,274.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0437" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,288.40 490.11,288.61 489.90,288.70 489.69,288.61 489.60,288.40 489.69,288.19 489.90,288.10 490.11,288.19 490.20,288.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0438" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,302.40 490.11,302.61 489.90,302.70 489.69,302.61 489.60,302.40 489.69,302.19 489.90,302.10 490.11,302.19 490.20,302.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0439" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,316.40 490.11,316.61 489.90,316.70 489.69,316.61 489.60,316.40 489.69,316.19 489.90,316.10 490.11,316.19 490.20,316.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0440" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,330.40 490.11,330.61 489.90,330.70 489.69,330.61 489.60,330.40 489.69,330.19 489.90,330.10 490.11,330.19 490.20,330.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0441" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,344.40 490.11,344.61 489.90,344.70 489.69,344.61 489.60,344.40 489.69,344.19 489.90,344.10 490.11,344.19 490.20,344.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0442" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,358.40 490.11,358.61 489.90,358.70 489.69,358.61 489.60,358.40 489.69,358.19 489.90,358.10 490.11,358.19 490.20,358.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0443" type="tree" color="46,125,50" fill="1" layer="3" shape="490.20,372.40 490.11,372.61 489.90,372.70 489.69,372.61 489.60,372.40 489.69,372.19 489.90,372.10 490.11,372.19 490.20,372.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0156" type="pole" color="90,90,100" fill="1" layer="4" shape="489.52,264.07 489.48,264.15 489.40,264.19 489.32,264.15 489.28,264.07 489.32,263.98 489.40,263.95 489.48,263.98 489.52,264.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0157" type="pole" color="90,90,100" fill="1" layer="4" shape="489.52,296.07 489.48,296.15 489.40,296.19 489.32,296.15 489.28,296.07 489.32,295.98 489.40,295.95 489.48,295.98 489.52,296.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0158" type="pole" color="90,90,100" fill="1" layer="4" shape="489.52,328.07 489.48,328.15 489.40,328.19 489.32,328.15 489.28,328.07 489.32,327.98 489.40,327.95 489.48,327.98 489.52,328.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0444" type="tree" color="46,125,50" fill="1" layer="3" shape="459.46,396.20 459.37,396.41 459.16,396.50 458.95,396.41 458.86,396.20 458.95,395.99 459.16,395.90 459.37,395.99 459.46,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0445" type="tree" color="46,125,50" fill="1" layer="3" shape="445.46,396.20 445.37,396.41 445.16,396.50 444.95,396.41 444.86,396.20 444.95,395.99 445.16,395.90 445.37,395.99 445.46,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0446" type="tree" color="46,125,50" fill="1" layer="3" shape="431.46,396.20 431.37,396.41 431.16,396.50 430.95,396.41 430.86,396.20 430.95,395.99 431.16,395.90 431.37,395.99 431.46,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0447" type="tree" color="46,125,50" fill="1" layer="3" shape="417.46,396.20 417.37,396.41 417.16,396.50 416.95,396.41 416.86,396.20 416.95,395.99 417.16,395.90 417.37,395.99 417.46,396.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0159" type="pole" color="90,90,100" fill="1" layer="4" shape="455.61,395.70 455.58,395.78 455.49,395.82 455.41,395.78 455.37,395.70 455.41,395.62 455.49,395.58 455.58,395.62 455.61,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0160" type="pole" color="90,90,100" fill="1" layer="4" shape="423.61,395.70 423.58,395.78 423.49,395.82 423.41,395.78 423.37,395.70 423.41,395.62 423.49,395.58 423.58,395.62 423.61,395.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0448" type="tree" color="46,125,50" fill="1" layer="3" shape="488.41,408.09 488.32,408.30 488.11,408.39 487.90,408.30 487.81,408.09 487.90,407.87 488.11,407.79 488.32,407.87 488.41,408.09">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0449" type="tree" color="46,125,50" fill="1" layer="3" shape="485.02,421.66 484.93,421.87 484.72,421.96 484.51,421.87 484.42,421.66 484.51,421.45 484.72,421.36 484.93,421.45 485.02,421.66">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0450" type="tree" color="46,125,50" fill="1" layer="3" shape="479.66,434.59 479.58,434.81 479.36,434.89 479.15,434.81 479.06,434.59 479.15,434.38 479.36,434.29 479.58,434.38 479.66,434.59">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0451" type="tree" color="46,125,50" fill="1" layer="3" shape="472.46,446.59 472.38,446.80 472.16,446.89 471.95,446.80 471.86,446.59 471.95,446.38 472.16,446.29 472.38,446.38 472.46,446.59">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0452" type="tree" color="46,125,50" fill="1" layer="3" shape="463.69,457.47 463.61,457.68 463.39,457.77 463.18,457.68 463.09,457.47 463.18,457.26 463.39,457.17 463.61,457.26 463.69,457.47">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0453" type="tree" color="46,125,50" fill="1" layer="3" shape="453.51,467.03 453.42,467.24 453.21,467.33 453.00,467.24 452.91,467.03 453.00,466.82 453.21,466.73 453.42,466.82 453.51,467.03">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0454" type="tree" color="46,125,50" fill="1" layer="3" shape="442.12,475.09 442.03,475.30 441.82,475.39 441.60,475.30 441.52,475.09 441.60,474.88 441.82,474.79 442.03,474.88 442.12,475.09">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0455" type="tree" color="46,125,50" fill="1" layer="3" shape="429.72,481.51 429.63,481.72 429.42,481.81 429.21,481.72 429.12,481.51 429.21,481.30 429.42,481.21 429.63,481.30 429.72,481.51">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0456" type="tree" color="46,125,50" fill="1" layer="3" shape="416.56,486.15 416.47,486.37 416.26,486.45 416.04,486.37 415.96,486.15 416.04,485.94 416.26,485.85 416.47,485.94 416.56,486.15">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0161" type="pole" color="90,90,100" fill="1" layer="4" shape="486.87,411.61 486.84,411.70 486.75,411.73 486.67,411.70 486.63,411.61 486.67,411.53 486.75,411.49 486.84,411.53 486.87,411.61">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0162" type="pole" color="90,90,100" fill="1" layer="4" shape="475.04,441.13 475.01,441.21 474.92,441.25 474.84,441.21 474.80,441.13 474.84,441.04 474.92,441.01 475.01,441.04 475.04,441.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0163" type="pole" color="90,90,100" fill="1" layer="4" shape="454.48,465.39 454.45,465.47 454.36,465.51 454.28,465.47 454.24,465.39 454.28,465.30 454.36,465.27 454.45,465.30 454.48,465.39">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0164" type="pole" color="90,90,100" fill="1" layer="4" shape="427.30,481.89 427.27,481.98 427.18,482.01 427.10,481.98 427.06,481.89 427.10,481.81 427.18,481.77 427.27,481.81 427.30,481.89">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0457" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,373.30 470.31,373.51 470.10,373.60 469.89,373.51 469.80,373.30 469.89,373.09 470.10,373.00 470.31,373.09 470.40,373.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0458" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,359.30 470.31,359.51 470.10,359.60 469.89,359.51 469.80,359.30 469.89,359.09 470.10,359.00 470.31,359.09 470.40,359.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0459" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,345.30 470.31,345.51 470.10,345.60 469.89,345.51 469.80,345.30 469.89,345.09 470.10,345.00 470.31,345.09 470.40,345.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0460" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,331.30 470.31,331.51 470.10,331.60 469.89,331.51 469.80,331.30 469.89,331.09 470.10,331.00 470.31,331.09 470.40,331.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0461" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,317.30 470.31,317.51 470.10,317.60 469.89,317.51 469.80,317.30 469.89,317.09 470.10,317.00 470.31,317.09 470.40,317.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0462" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,303.30 470.31,303.51 470.10,303.60 469.89,303.51 469.80,303.30 469.89,303.09 470.10,303.00 470.31,303.09 470.40,303.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0463" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,289.30 470.31,289.51 470.10,289.60 469.89,289.51 469.80,289.30 469.89,289.09 470.10,289.00 470.31,289.09 470.40,289.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0464" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,275.30 470.31,275.51 470.10,275.60 469.89,275.51 469.80,275.30 469.89,275.09 470.10,275.00 470.31,275.09 470.40,275.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0465" type="tree" color="46,125,50" fill="1" layer="3" shape="470.40,261.30 470.31,261.51 470.10,261.60 469.89,261.51 469.80,261.30 469.89,261.09 470.10,261.00 470.31,261.09 470.40,261.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0165" type="pole" color="90,90,100" fill="1" layer="4" shape="470.72,369.63 470.68,369.72 470.60,369.75 470.52,369.72 470.48,369.63 470.52,369.55 470.60,369.51 470.68,369.55 470.72,369.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0166" type="pole" color="90,90,100" fill="1" layer="4" shape="470.72,337.63 470.68,337.72 470.60,337.75 470.52,337.72 470.48,337.63 470.52,337.55 470.60,337.51 470.68,337.55 470.72,337.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0167" type="pole" color="90,90,100" fill="1" layer="4" shape="470.72,305.63 470.68,305.72 470.60,305.75 470.52,305.72 470.48,305.63 470.52,305.55 470.60,305.51 470.68,305.55 470.72,305.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0466" type="tree" color="46,125,50" fill="1" layer="3" shape="359.30,226.90 359.21,227.11 359.00,227.20 358.79,227.11 358.70,226.90 358.79,226.69 359.00,226.60 359.21,226.69 359.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0467" type="tree" color="46,125,50" fill="1" layer="3" shape="286.32,230.10 286.23,230.31 286.02,230.40 285.81,230.31 285.72,230.10 285.81,229.89 286.02,229.80 286.23,229.89 286.32,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0468" type="tree" color="46,125,50" fill="1" layer="3" shape="300.32,230.10 300.23,230.31 300.02,230.40 299.81,230.31 299.72,230.10 299.81,229.89 300.02,229.80 300.23,229.89 300.32,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0469" type="tree" color="46,125,50" fill="1" layer="3" shape="314.32,230.10 314.23,230.31 314.02,230.40 313.81,230.31 313.72,230.10 313.81,229.89 314.02,229.80 314.23,229.89 314.32,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0470" type="tree" color="46,125,50" fill="1" layer="3" shape="328.32,230.10 328.23,230.31 328.02,230.40 327.81,230.31 327.72,230.10 327.81,229.89 328.02,229.80 328.23,229.89 328.32,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0168" type="pole" color="90,90,100" fill="1" layer="4" shape="289.81,230.60 289.77,230.68 289.69,230.72 289.60,230.68 289.57,230.60 289.60,230.52 289.69,230.48 289.77,230.52 289.81,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0169" type="pole" color="90,90,100" fill="1" layer="4" shape="321.81,230.60 321.77,230.68 321.69,230.72 321.60,230.68 321.57,230.60 321.60,230.52 321.69,230.48 321.77,230.52 321.81,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0471" type="tree" color="46,125,50" fill="1" layer="3" shape="272.16,259.25 272.08,259.47 271.86,259.55 271.65,259.47 271.56,259.25 271.65,259.04 271.86,258.95 272.08,259.04 272.16,259.25">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0472" type="tree" color="46,125,50" fill="1" layer="3" shape="263.00,269.70 262.91,269.91 262.70,270.00 262.49,269.91 262.40,269.70 262.49,269.48 262.70,269.40 262.91,269.48 263.00,269.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0473" type="tree" color="46,125,50" fill="1" layer="3" shape="253.40,359.00 253.31,359.21 253.10,359.30 252.89,359.21 252.80,359.00 252.89,358.79 253.10,358.70 253.31,358.79 253.40,359.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0474" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,286.02 250.11,286.23 249.90,286.32 249.69,286.23 249.60,286.02 249.69,285.81 249.90,285.72 250.11,285.81 250.20,286.02">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0475" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,300.02 250.11,300.23 249.90,300.32 249.69,300.23 249.60,300.02 249.69,299.81 249.90,299.72 250.11,299.81 250.20,300.02">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0476" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,314.02 250.11,314.23 249.90,314.32 249.69,314.23 249.60,314.02 249.69,313.81 249.90,313.72 250.11,313.81 250.20,314.02">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0477" type="tree" color="46,125,50" fill="1" layer="3" shape="250.20,328.02 250.11,328.23 249.90,328.32 249.69,328.23 249.60,328.02 249.69,327.81 249.90,327.72 250.11,327.81 250.20,328.02">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0170" type="pole" color="90,90,100" fill="1" layer="4" shape="249.52,289.69 249.48,289.77 249.40,289.81 249.32,289.77 249.28,289.69 249.32,289.60 249.40,289.57 249.48,289.60 249.52,289.69">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0171" type="pole" color="90,90,100" fill="1" layer="4" shape="249.52,321.69 249.48,321.77 249.40,321.81 249.32,321.77 249.28,321.69 249.32,321.60 249.40,321.57 249.48,321.60 249.52,321.69">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0478" type="tree" color="46,125,50" fill="1" layer="3" shape="221.05,271.86 220.96,272.08 220.75,272.16 220.53,272.08 220.45,271.86 220.53,271.65 220.75,271.56 220.96,271.65 221.05,271.86">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0479" type="tree" color="46,125,50" fill="1" layer="3" shape="210.60,262.70 210.52,262.91 210.30,263.00 210.09,262.91 210.00,262.70 210.09,262.49 210.30,262.40 210.52,262.49 210.60,262.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0480" type="tree" color="46,125,50" fill="1" layer="3" shape="227.20,121.00 227.11,121.21 226.90,121.30 226.69,121.21 226.60,121.00 226.69,120.79 226.90,120.70 227.11,120.79 227.20,121.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0481" type="tree" color="46,125,50" fill="1" layer="3" shape="227.20,107.00 227.11,107.21 226.90,107.30 226.69,107.21 226.60,107.00 226.69,106.79 226.90,106.70 227.11,106.79 227.20,107.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0482" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,193.98 230.31,194.19 230.10,194.28 229.89,194.19 229.80,193.98 229.89,193.77 230.10,193.68 230.31,193.77 230.40,193.98">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0483" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,179.98 230.31,180.19 230.10,180.28 229.89,180.19 229.80,179.98 229.89,179.77 230.10,179.68 230.31,179.77 230.40,179.98">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0484" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,165.98 230.31,166.19 230.10,166.28 229.89,166.19 229.80,165.98 229.89,165.77 230.10,165.68 230.31,165.77 230.40,165.98">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0485" type="tree" color="46,125,50" fill="1" layer="3" shape="230.40,151.98 230.31,152.19 230.10,152.28 229.89,152.19 229.80,151.98 229.89,151.77 230.10,151.68 230.31,151.77 230.40,151.98">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0172" type="pole" color="90,90,100" fill="1" layer="4" shape="230.72,190.31 230.68,190.40 230.60,190.43 230.52,190.40 230.48,190.31 230.52,190.23 230.60,190.19 230.68,190.23 230.72,190.31">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0173" type="pole" color="90,90,100" fill="1" layer="4" shape="230.72,158.31 230.68,158.40 230.60,158.43 230.52,158.40 230.48,158.31 230.52,158.23 230.60,158.19 230.68,158.23 230.72,158.31">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0486" type="tree" color="46,125,50" fill="1" layer="3" shape="259.55,208.14 259.47,208.35 259.25,208.44 259.04,208.35 258.95,208.14 259.04,207.92 259.25,207.84 259.47,207.92 259.55,208.14">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0487" type="tree" color="46,125,50" fill="1" layer="3" shape="270.00,217.30 269.91,217.51 269.70,217.60 269.48,217.51 269.40,217.30 269.48,217.09 269.70,217.00 269.91,217.09 270.00,217.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0488" type="tree" color="46,125,50" fill="1" layer="3" shape="121.30,253.10 121.21,253.31 121.00,253.40 120.79,253.31 120.70,253.10 120.79,252.89 121.00,252.80 121.21,252.89 121.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0489" type="tree" color="46,125,50" fill="1" layer="3" shape="107.30,253.10 107.21,253.31 107.00,253.40 106.79,253.31 106.70,253.10 106.79,252.89 107.00,252.80 107.21,252.89 107.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0490" type="tree" color="46,125,50" fill="1" layer="3" shape="194.28,249.90 194.19,250.11 193.98,250.20 193.77,250.11 193.68,249.90 193.77,249.69 193.98,249.60 194.19,249.69 194.28,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0491" type="tree" color="46,125,50" fill="1" layer="3" shape="180.28,249.90 180.19,250.11 179.98,250.20 179.77,250.11 179.68,249.90 179.77,249.69 179.98,249.60 180.19,249.69 180.28,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0492" type="tree" color="46,125,50" fill="1" layer="3" shape="166.28,249.90 166.19,250.11 165.98,250.20 165.77,250.11 165.68,249.90 165.77,249.69 165.98,249.60 166.19,249.69 166.28,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0493" type="tree" color="46,125,50" fill="1" layer="3" shape="152.28,249.90 152.19,250.11 151.98,250.20 151.77,250.11 151.68,249.90 151.77,249.69 151.98,249.60 152.19,249.69 152.28,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0174" type="pole" color="90,90,100" fill="1" layer="4" shape="190.43,249.40 190.40,249.48 190.31,249.52 190.23,249.48 190.19,249.40 190.23,249.32 190.31,249.28 190.40,249.32 190.43,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0175" type="pole" color="90,90,100" fill="1" layer="4" shape="158.43,249.40 158.40,249.48 158.31,249.52 158.23,249.48 158.19,249.40 158.23,249.32 158.31,249.28 158.40,249.32 158.43,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0494" type="tree" color="46,125,50" fill="1" layer="3" shape="208.44,220.75 208.35,220.96 208.14,221.05 207.92,220.96 207.84,220.75 207.92,220.53 208.14,220.45 208.35,220.53 208.44,220.75">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0495" type="tree" color="46,125,50" fill="1" layer="3" shape="217.60,210.30 217.51,210.52 217.30,210.60 217.09,210.52 217.00,210.30 217.09,210.09 217.30,210.00 217.51,210.09 217.60,210.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
</additional>
