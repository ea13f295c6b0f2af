<additional>
    <poly id="building_0000" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,-12.00 -34.00,-12.00 -34.00,-34.00 -12.00,-34.00 -12.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0001" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,-10.00 -12.00,-1.57 -13.35,2.57 -13.90,12.00 -34.00,12.00 -34.00,-10.00 -12.00,-10.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0002" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,36.00 -34.00,36.00 -34.00,14.00 -13.90,14.00 -13.90,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0003" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,60.00 -34.00,60.00 -34.00,38.00 -13.90,38.00 -13.90,60.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0004" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,84.00 -34.00,84.00 -34.00,62.00 -13.90,62.00 -13.90,84.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0005" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,108.00 -34.00,108.00 -34.00,86.00 -13.90,86.00 -13.90,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0006" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,132.00 -34.00,132.00 -34.00,110.00 -13.90,110.00 -13.90,132.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0007" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,156.00 -34.00,156.00 -34.00,134.00 -13.90,134.00 -13.90,156.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0008" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,180.00 -34.00,180.00 -34.00,158.00 -13.90,158.00 -13.90,180.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0009" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,204.00 -34.00,204.00 -34.00,182.00 -13.90,182.00 -13.90,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0010" type="building" color="176,164,148" fill="1" layer="1" shape="-14.08,228.00 -34.00,228.00 -34.00,206.00 -13.90,206.00 -14.08,228.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0011" type="building" color="176,164,148" fill="1" layer="1" shape="-16.93,252.00 -34.00,252.00 -34.00,230.00 -14.29,230.00 -16.93,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0012" type="building" color="176,164,148" fill="1" layer="1" shape="-17.10,276.00 -34.00,276.00 -34.00,254.00 -17.01,254.00 -17.10,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0013" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,300.00 -34.00,300.00 -34.00,278.00 -17.10,278.00 -16.80,286.88 -13.90,297.56 -13.90,300.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0014" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,324.00 -34.00,324.00 -34.00,302.00 -13.90,302.00 -13.90,324.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0015" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,348.00 -34.00,348.00 -34.00,326.00 -13.90,326.00 -13.90,348.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0016" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,372.00 -34.00,372.00 -34.00,350.00 -13.90,350.00 -13.90,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0017" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,396.00 -34.00,396.00 -34.00,374.00 -13.90,374.00 -13.90,396.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0018" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,420.00 -34.00,420.00 -34.00,398.00 -13.90,398.00 -13.90,420.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0019" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,444.00 -34.00,444.00 -34.00,422.00 -13.90,422.00 -13.90,444.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0020" type="building" color="176,164,148" fill="1" layer="1" shape="-16.63,468.00 -34.00,468.00 -34.00,446.00 -13.90,446.00 -16.63,468.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0021" type="building" color="176,164,148" fill="1" layer="1" shape="-17.10,492.00 -34.00,492.00 -34.00,470.00 -16.86,470.00 -17.10,492.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0022" type="building" color="176,164,148" fill="1" layer="1" shape="-14.26,516.00 -34.00,516.00 -34.00,494.00 -17.10,494.00 -16.80,506.88 -14.26,516.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0023" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,518.00 -13.90,540.00 -34.00,540.00 -34.00,518.00 -13.90,518.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0024" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,564.00 -34.00,564.00 -34.00,542.00 -13.90,542.00 -13.90,564.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0025" type="building" color="176,164,148" fill="1" layer="1" shape="-13.19,588.00 -34.00,588.00 -34.00,566.00 -13.90,566.00 -13.90,581.26 -13.19,588.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0026" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,612.00 -34.00,612.00 -34.00,590.00 -12.52,590.00 -12.00,591.57 -12.00,612.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0027" type="building" color="176,164,148" fill="1" layer="1" shape="-12.00,614.00 -12.00,624.00 -34.00,624.00 -34.00,614.00 -12.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0028" type="building" color="176,164,148" fill="1" layer="1" shape="12.00,-34.00 12.00,-13.90 2.57,-13.35 -1.57,-12.00 -10.00,-12.00 -10.00,-34.00 12.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0029" type="building" color="176,164,148" fill="1" layer="1" shape="-10.00,595.28 -8.03,598.03 -3.28,601.42 2.43,603.33 12.00,603.90 12.00,612.00 -10.00,612.00 -10.00,595.28">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0030" type="building" color="176,164,148" fill="1" layer="1" shape="12.00,614.00 12.00,624.00 -10.00,624.00 -10.00,614.00 12.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0031" type="building" color="176,164,148" fill="1" layer="1" shape="36.00,-34.00 36.00,-13.90 14.00,-13.90 14.00,-34.00 36.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0032" type="building" color="176,164,148" fill="1" layer="1" shape="36.00,614.00 36.00,624.00 14.00,624.00 14.00,614.00 36.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0033" type="building" color="176,164,148" fill="1" layer="1" shape="60.00,-34.00 60.00,-13.90 38.00,-13.90 38.00,-34.00 60.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0034" type="building" color="176,164,148" fill="1" layer="1" shape="60.00,614.00 60.00,624.00 38.00,624.00 38.00,614.00 60.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0035" type="building" color="176,164,148" fill="1" layer="1" shape="84.00,-34.00 84.00,-13.90 62.00,-13.90 62.00,-34.00 84.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0036" type="building" color="176,164,148" fill="1" layer="1" shape="84.00,614.00 84.00,624.00 62.00,624.00 62.00,614.00 84.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0037" type="building" color="176,164,148" fill="1" layer="1" shape="108.00,-34.00 108.00,-13.90 86.00,-13.90 86.00,-34.00 108.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0038" type="building" color="176,164,148" fill="1" layer="1" shape="108.00,614.00 108.00,624.00 86.00,624.00 86.00,614.00 108.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0039" type="building" color="176,164,148" fill="1" layer="1" shape="132.00,-34.00 132.00,-13.90 110.00,-13.90 110.00,-34.00 132.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0040" type="building" color="176,164,148" fill="1" layer="1" shape="132.00,614.00 132.00,624.00 110.00,624.00 110.00,614.00 132.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0041" type="building" color="176,164,148" fill="1" layer="1" shape="156.00,-34.00 156.00,-13.90 134.00,-13.90 134.00,-34.00 156.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0042" type="building" color="176,164,148" fill="1" layer="1" shape="156.00,614.00 156.00,624.00 134.00,624.00 134.00,614.00 156.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0043" type="building" color="176,164,148" fill="1" layer="1" shape="180.00,-34.00 180.00,-17.10 173.12,-16.80 162.44,-13.90 158.00,-13.90 158.00,-34.00 180.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0044" type="building" color="176,164,148" fill="1" layer="1" shape="180.00,614.00 180.00,624.00 158.00,624.00 158.00,614.00 180.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0045" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,-34.00 204.00,-17.08 182.00,-17.10 182.00,-34.00 204.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0046" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,614.00 204.00,624.00 182.00,624.00 182.00,614.00 204.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0047" type="building" color="176,164,148" fill="1" layer="1" shape="228.00,-34.00 228.00,-14.50 210.28,-16.84 206.00,-17.01 206.00,-34.00 228.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0048" type="building" color="176,164,148" fill="1" layer="1" shape="228.00,614.00 228.00,624.00 206.00,624.00 206.00,614.00 228.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0049" type="building" color="176,164,148" fill="1" layer="1" shape="252.00,-34.00 252.00,-13.90 233.67,-13.90 230.00,-14.29 230.00,-34.00 252.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0050" type="building" color="176,164,148" fill="1" layer="1" shape="252.00,614.00 252.00,624.00 230.00,624.00 230.00,614.00 252.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0051" type="building" color="176,164,148" fill="1" layer="1" shape="276.00,-34.00 276.00,-13.90 254.00,-13.90 254.00,-34.00 276.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0052" type="building" color="176,164,148" fill="1" layer="1" shape="276.00,614.00 276.00,624.00 254.00,624.00 254.00,614.00 276.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0053" type="building" color="176,164,148" fill="1" layer="1" shape="300.00,-34.00 300.00,-15.95 294.41,-14.03 278.00,-13.90 278.00,-34.00 300.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0054" type="building" color="176,164,148" fill="1" layer="1" shape="300.00,614.00 300.00,624.00 278.00,624.00 278.00,614.00 300.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0055" type="building" color="176,164,148" fill="1" layer="1" shape="324.00,-34.00 324.00,-17.10 306.86,-17.10 302.00,-16.51 302.00,-34.00 324.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0056" type="building" color="176,164,148" fill="1" layer="1" shape="324.00,614.00 324.00,624.00 302.00,624.00 302.00,614.00 324.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0057" type="building" color="176,164,148" fill="1" layer="1" shape="348.00,-34.00 348.00,-15.63 338.25,-16.85 326.00,-17.10 326.00,-34.00 348.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0058" type="building" color="176,164,148" fill="1" layer="1" shape="348.00,614.00 348.00,624.00 326.00,624.00 326.00,614.00 348.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0059" type="building" color="176,164,148" fill="1" layer="1" shape="372.00,-34.00 372.00,-13.90 366.82,-13.90 350.00,-15.38 350.00,-34.00 372.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0060" type="building" color="176,164,148" fill="1" layer="1" shape="372.00,614.00 372.00,624.00 350.00,624.00 350.00,614.00 372.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0061" type="building" color="176,164,148" fill="1" layer="1" shape="396.00,-34.00 396.00,-13.90 374.00,-13.90 374.00,-34.00 396.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0062" type="building" color="176,164,148" fill="1" layer="1" shape="396.00,614.00 396.00,624.00 374.00,624.00 374.00,614.00 396.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0063" type="building" color="176,164,148" fill="1" layer="1" shape="420.00,-34.00 420.00,-17.10 413.12,-16.80 402.44,-13.90 398.00,-13.90 398.00,-34.00 420.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0064" type="building" color="176,164,148" fill="1" layer="1" shape="420.00,614.00 420.00,624.00 398.00,624.00 398.00,614.00 420.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0065" type="building" color="176,164,148" fill="1" layer="1" shape="444.00,-34.00 444.00,-17.08 422.00,-17.10 422.00,-34.00 444.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0066" type="building" color="176,164,148" fill="1" layer="1" shape="444.00,614.00 444.00,624.00 422.00,624.00 422.00,614.00 444.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0067" type="building" color="176,164,148" fill="1" layer="1" shape="468.00,-34.00 468.00,-14.50 450.28,-16.84 446.00,-17.01 446.00,-34.00 468.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0068" type="building" color="176,164,148" fill="1" layer="1" shape="468.00,614.00 468.00,624.00 446.00,624.00 446.00,614.00 468.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0069" type="building" color="176,164,148" fill="1" layer="1" shape="492.00,-34.00 492.00,-13.90 473.67,-13.90 470.00,-14.29 470.00,-34.00 492.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0070" type="building" color="176,164,148" fill="1" layer="1" shape="492.00,614.00 492.00,624.00 470.00,624.00 470.00,614.00 492.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0071" type="building" color="176,164,148" fill="1" layer="1" shape="516.00,-34.00 516.00,-13.90 494.00,-13.90 494.00,-34.00 516.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0072" type="building" color="176,164,148" fill="1" layer="1" shape="516.00,614.00 516.00,624.00 494.00,624.00 494.00,614.00 516.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0073" type="building" color="176,164,148" fill="1" layer="1" shape="540.00,-34.00 540.00,-13.90 518.00,-13.90 518.00,-34.00 540.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0074" type="building" color="176,164,148" fill="1" layer="1" shape="540.00,614.00 540.00,624.00 518.00,624.00 518.00,614.00 540.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0075" type="building" color="176,164,148" fill="1" layer="1" shape="564.00,-34.00 564.00,-13.90 542.00,-13.90 542.00,-34.00 564.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0076" type="building" color="176,164,148" fill="1" layer="1" shape="564.00,614.00 564.00,624.00 542.00,624.00 542.00,614.00 564.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0077" type="building" color="176,164,148" fill="1" layer="1" shape="588.00,-34.00 588.00,-13.90 566.00,-13.90 566.00,-34.00 588.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0078" type="building" color="176,164,148" fill="1" layer="1" shape="588.00,614.00 588.00,624.00 566.00,624.00 566.00,614.00 588.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0079" type="building" color="176,164,148" fill="1" layer="1" shape="612.00,-34.00 612.00,-13.90 590.00,-13.90 590.00,-34.00 612.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0080" type="building" color="176,164,148" fill="1" layer="1" shape="612.00,614.00 612.00,624.00 590.00,624.00 590.00,614.00 612.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0081" type="building" color="176,164,148" fill="1" layer="1" shape="636.00,-34.00 636.00,-13.90 614.00,-13.90 614.00,-34.00 636.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0082" type="building" color="176,164,148" fill="1" layer="1" shape="636.00,614.00 636.00,624.00 614.00,624.00 614.00,614.00 636.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0083" type="building" color="176,164,148" fill="1" layer="1" shape="660.00,-34.00 660.00,-13.90 638.00,-13.90 638.00,-34.00 660.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0084" type="building" color="176,164,148" fill="1" layer="1" shape="660.00,614.00 660.00,624.00 638.00,624.00 638.00,614.00 660.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0085" type="building" color="176,164,148" fill="1" layer="1" shape="684.00,-12.00 681.57,-12.00 677.57,-13.33 671.39,-13.89 662.00,-13.90 662.00,-34.00 684.00,-34.00 684.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0086" type="building" color="176,164,148" fill="1" layer="1" shape="684.00,614.00 684.00,624.00 662.00,624.00 662.00,614.00 684.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0087" type="building" color="176,164,148" fill="1" layer="1" shape="686.00,-12.00 686.00,-34.00 708.00,-34.00 708.00,-12.00 686.00,-12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0088" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,12.00 693.90,12.00 693.33,2.43 691.48,-3.12 688.15,-7.88 686.00,-9.49 686.00,-10.00 708.00,-10.00 708.00,12.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0089" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,36.00 693.90,36.00 693.90,14.00 708.00,14.00 708.00,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0090" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,60.00 693.90,60.00 693.90,38.00 708.00,38.00 708.00,60.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0091" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,84.00 693.90,84.00 693.90,62.00 708.00,62.00 708.00,84.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0092" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,108.00 693.90,108.00 693.90,86.00 708.00,86.00 708.00,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0093" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,132.00 693.90,132.00 693.90,110.00 708.00,110.00 708.00,132.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0094" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,156.00 693.90,156.00 693.90,134.00 708.00,134.00 708.00,156.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0095" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,180.00 693.90,180.00 693.90,158.00 708.00,158.00 708.00,180.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0096" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,204.00 697.10,204.00 696.80,193.12 693.90,182.00 708.00,182.00 708.00,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0097" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,228.00 696.93,228.00 697.10,206.00 708.00,206.00 708.00,228.00">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0098" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,252.00 694.08,252.00 696.86,230.00 708.00,230.00 708.00,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0099" type="building" color="176,164,148" fill="1" layer="1" shape="693.90,254.00 708.00,254.00 708.00,276.00 693.90,276.00 693.90,254.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0100" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,300.00 693.90,300.00 693.90,278.00 708.00,278.00 708.00,300.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0101" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,324.00 693.90,324.00 693.90,302.00 708.00,302.00 708.00,324.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0102" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,348.00 693.90,348.00 693.90,326.00 708.00,326.00 708.00,348.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0103" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,372.00 693.90,372.00 693.90,350.00 708.00,350.00 708.00,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0104" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,396.00 693.90,396.00 693.90,374.00 708.00,374.00 708.00,396.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0105" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,420.00 697.10,420.00 696.80,413.12 693.90,402.44 693.90,398.00 708.00,398.00 708.00,420.00">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0106" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,444.00 697.08,444.00 697.10,422.00 708.00,422.00 708.00,444.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0107" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,468.00 694.50,468.00 696.84,450.28 697.01,446.00 708.00,446.00 708.00,468.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0108" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,492.00 693.90,492.00 693.90,473.67 694.29,470.00 708.00,470.00 708.00,492.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0109" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,516.00 693.90,516.00 693.90,494.00 708.00,494.00 708.00,516.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0110" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,540.00 693.90,540.00 693.90,518.00 708.00,518.00 708.00,540.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0111" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,564.00 693.90,564.00 693.90,542.00 708.00,542.00 708.00,564.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0112" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,588.00 693.19,588.00 693.90,581.26 693.90,566.00 708.00,566.00 708.00,588.00">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0113" type="building" color="176,164,148" fill="1" layer="1" shape="686.00,612.00 686.00,599.49 688.03,598.03 691.32,593.43 692.52,590.00 708.00,590.00 708.00,612.00 686.00,612.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0114" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,614.00 708.00,624.00 686.00,624.00 686.00,614.00 708.00,614.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0115" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,35.90 13.90,35.90 13.90,13.90 35.90,13.90 35.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0116" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,59.90 13.90,59.90 13.90,37.90 35.90,37.90 35.90,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0117" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,83.90 13.90,83.90 13.90,61.90 35.90,61.90 35.90,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0118" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,107.90 13.90,107.90 13.90,85.90 35.90,85.90 35.90,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0119" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,109.90 35.90,119.80 15.47,119.80 13.90,118.23 13.90,109.90 35.90,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0120" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,35.90 37.90,13.90 59.90,13.90 59.90,35.90 37.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0121" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,85.90 59.90,85.90 59.90,107.90 37.90,107.90 37.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0122" type="building" color="176,164,148" fill="1" layer="1" shape="59.90,109.90 59.90,119.80 37.90,119.80 37.90,109.90 59.90,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0123" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,35.90 61.90,13.90 83.90,13.90 83.90,35.90 61.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0124" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,37.90 83.90,37.90 83.90,59.90 61.90,59.90 61.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0125" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,61.90 83.90,61.90 83.90,83.90 61.90,83.90 61.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0126" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,85.90 83.90,85.90 83.90,107.90 61.90,107.90 61.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0127" type="building" color="176,164,148" fill="1" layer="1" shape="83.90,109.90 83.90,119.80 61.90,119.80 61.90,109.90 83.90,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0128" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,35.90 85.90,13.90 98.23,13.90 99.80,15.47 99.80,35.90 85.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0129" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,37.90 99.80,37.90 99.80,59.90 85.90,59.90 85.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0130" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,61.90 99.80,61.90 99.80,83.90 85.90,83.90 85.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0131" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,85.90 99.80,85.90 99.80,107.90 85.90,107.90 85.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0132" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,162.20 13.90,162.20 13.90,141.77 15.47,140.20 35.90,140.20 35.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0133" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,186.20 13.90,186.20 13.90,164.20 35.90,164.20 35.90,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0134" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,210.20 13.90,210.20 13.90,188.20 35.90,188.20 35.90,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0135" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,212.20 35.90,226.10 15.47,226.10 13.90,224.53 13.90,212.20 35.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0136" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,162.20 37.90,140.20 59.90,140.20 59.90,162.20 37.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0137" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,188.20 59.90,188.20 59.90,210.20 37.90,210.20 37.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0138" type="building" color="176,164,148" fill="1" layer="1" shape="59.90,212.20 59.90,224.09 52.44,226.10 37.90,226.10 37.90,212.20 59.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0139" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,162.20 61.90,140.20 83.90,140.20 83.90,162.20 61.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0140" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,164.20 83.90,164.20 83.90,186.20 61.90,186.20 61.90,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0141" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,188.20 83.90,188.20 83.90,210.20 61.90,210.20 61.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0142" type="building" color="176,164,148" fill="1" layer="1" shape="83.90,212.20 83.90,222.90 66.86,222.90 61.90,223.52 61.90,212.20 83.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0143" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,162.20 85.90,140.20 97.73,140.20 99.80,142.27 99.80,162.20 85.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0144" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,164.20 99.80,164.20 99.80,186.20 85.90,186.20 85.90,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0145" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,188.20 99.80,188.20 99.80,210.20 85.90,210.20 85.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0146" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,275.90 13.90,275.90 13.90,258.67 15.47,257.10 35.90,257.10 35.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0147" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,299.90 13.90,299.90 13.90,277.90 35.90,277.90 35.90,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0148" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,323.90 13.90,323.90 13.90,301.90 35.90,301.90 35.90,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0149" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,325.90 35.90,339.80 15.47,339.80 13.90,338.23 13.90,325.90 35.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0150" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,275.90 37.90,257.10 46.88,256.80 57.56,253.90 59.90,253.90 59.90,275.90 37.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0151" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,301.90 59.90,301.90 59.90,323.90 37.90,323.90 37.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0152" type="building" color="176,164,148" fill="1" layer="1" shape="59.90,325.90 59.90,339.80 37.90,339.80 37.90,325.90 59.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0153" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,275.90 61.90,253.90 83.90,253.90 83.90,275.90 61.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0154" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,277.90 83.90,277.90 83.90,299.90 61.90,299.90 61.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0155" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,301.90 83.90,301.90 83.90,323.90 61.90,323.90 61.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0156" type="building" color="176,164,148" fill="1" layer="1" shape="83.90,325.90 83.90,339.80 61.90,339.80 61.90,325.90 83.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0157" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,275.90 85.90,253.90 97.43,253.90 99.80,257.95 99.80,275.90 85.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0158" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,277.90 99.80,277.90 99.80,299.90 85.90,299.90 85.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0159" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,301.90 99.80,301.90 99.80,323.90 85.90,323.90 85.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0160" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,382.20 13.90,382.20 13.90,361.77 15.47,360.20 35.90,360.20 35.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0161" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,406.20 13.90,406.20 13.90,384.20 35.90,384.20 35.90,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0162" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,430.20 13.90,430.20 13.90,408.20 35.90,408.20 35.90,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0163" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,432.20 35.90,446.10 15.47,446.10 13.90,444.53 13.90,432.20 35.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0164" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,382.20 37.90,360.20 59.90,360.20 59.90,382.20 37.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0165" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,408.20 59.90,408.20 59.90,430.20 37.90,430.20 37.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0166" type="building" color="176,164,148" fill="1" layer="1" shape="59.90,432.20 59.90,444.09 55.18,445.91 37.90,446.10 37.90,432.20 59.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0167" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,382.20 61.90,360.20 83.90,360.20 83.90,382.20 61.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0168" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,384.20 83.90,384.20 83.90,406.20 61.90,406.20 61.90,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0169" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,408.20 83.90,408.20 83.90,430.20 61.90,430.20 61.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0170" type="building" color="176,164,148" fill="1" layer="1" shape="83.90,432.20 83.90,442.90 66.86,442.90 61.90,443.52 61.90,432.20 83.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0171" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,382.20 85.90,360.20 97.73,360.20 99.80,362.27 99.80,382.20 85.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0172" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,384.20 99.80,384.20 99.80,406.20 85.90,406.20 85.90,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0173" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,408.20 99.80,408.20 99.80,430.20 85.90,430.20 85.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0174" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,495.90 13.90,495.90 13.90,478.67 15.47,477.10 35.90,477.10 35.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0175" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,519.90 13.90,519.90 13.90,497.90 35.90,497.90 35.90,519.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0176" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,543.90 13.90,543.90 13.90,521.90 35.90,521.90 35.90,543.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0177" type="building" color="176,164,148" fill="1" layer="1" shape="35.90,567.90 13.90,567.90 13.90,545.90 35.90,545.90 35.90,567.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0178" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,495.90 37.90,477.10 46.88,476.80 54.82,474.09 59.90,473.90 59.90,495.90 37.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0179" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,545.90 59.90,545.90 59.90,567.90 37.90,567.90 37.90,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0180" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,495.90 61.90,473.90 83.90,473.90 83.90,495.90 61.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0181" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,497.90 83.90,497.90 83.90,519.90 61.90,519.90 61.90,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0182" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,521.90 83.90,521.90 83.90,543.90 61.90,543.90 61.90,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0183" type="building" color="176,164,148" fill="1" layer="1" shape="61.90,545.90 83.90,545.90 83.90,567.90 61.90,567.90 61.90,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0184" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,495.90 85.90,473.90 97.43,473.90 99.80,477.95 99.80,495.90 85.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0185" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,497.90 99.80,497.90 99.80,519.90 85.90,519.90 85.90,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0186" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,521.90 99.80,521.90 99.80,543.90 85.90,543.90 85.90,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0187" type="building" color="176,164,148" fill="1" layer="1" shape="85.90,545.90 99.80,545.90 99.80,567.90 85.90,567.90 85.90,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0188" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,35.90 120.20,35.90 120.20,15.47 121.77,13.90 142.20,13.90 142.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0189" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,59.90 120.20,59.90 120.20,37.90 142.20,37.90 142.20,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0190" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,83.90 120.20,83.90 120.20,61.90 142.20,61.90 142.20,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0191" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,107.90 120.20,107.90 120.20,85.90 142.20,85.90 142.20,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0192" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,109.90 142.20,119.80 122.27,119.80 120.20,117.73 120.20,109.90 142.20,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0193" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,35.90 144.20,13.90 166.20,13.90 166.20,35.90 144.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0194" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,85.90 166.20,85.90 166.20,107.90 144.20,107.90 144.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0195" type="building" color="176,164,148" fill="1" layer="1" shape="166.20,109.90 166.20,119.80 144.20,119.80 144.20,109.90 166.20,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0196" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,35.90 168.20,13.90 190.20,13.90 190.20,35.90 168.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0197" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,37.90 190.20,37.90 190.20,59.90 168.20,59.90 168.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0198" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,61.90 190.20,61.90 190.20,83.90 168.20,83.90 168.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0199" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,85.90 190.20,85.90 190.20,107.90 168.20,107.90 168.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0200" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,109.90 190.20,119.80 168.20,119.80 168.20,109.90 190.20,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0201" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,35.90 192.20,13.90 201.33,13.90 202.90,15.47 202.90,35.90 192.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0202" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,37.90 202.90,37.90 203.20,46.88 206.10,57.56 206.10,59.90 192.20,59.90 192.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0203" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,61.90 206.10,61.90 206.10,83.90 192.20,83.90 192.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0204" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,85.90 206.10,85.90 206.10,107.90 192.20,107.90 192.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0205" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,162.20 120.20,162.20 120.20,142.27 122.27,140.20 142.20,140.20 142.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0206" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,186.20 120.20,186.20 120.20,164.20 142.20,164.20 142.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0207" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,210.20 120.20,210.20 120.20,188.20 142.20,188.20 142.20,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0208" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,212.20 142.20,226.10 122.57,226.10 120.20,222.05 120.20,212.20 142.20,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0209" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,162.20 144.20,140.20 166.20,140.20 166.20,162.20 144.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0210" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,188.20 166.20,188.20 166.20,210.20 144.20,210.20 144.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0211" type="building" color="176,164,148" fill="1" layer="1" shape="166.20,212.20 166.20,225.24 162.44,226.10 144.20,226.10 144.20,212.20 166.20,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0212" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,162.20 168.20,140.20 190.20,140.20 190.20,162.20 168.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0213" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,164.20 190.20,164.20 190.20,186.20 168.20,186.20 168.20,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0214" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,188.20 190.20,188.20 190.20,210.20 168.20,210.20 168.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0215" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,212.20 190.20,222.90 173.23,223.18 168.20,224.78 168.20,212.20 190.20,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0216" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,162.20 192.20,140.20 201.33,140.20 202.90,141.77 202.90,162.20 192.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0217" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,164.20 202.90,164.20 203.20,176.88 205.79,186.20 192.20,186.20 192.20,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0218" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,188.20 206.10,188.20 206.10,210.20 192.20,210.20 192.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0219" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,275.90 120.20,275.90 120.20,258.67 121.77,257.10 142.20,257.10 142.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0220" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,299.90 120.20,299.90 120.20,277.90 142.20,277.90 142.20,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0221" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,323.90 120.20,323.90 120.20,301.90 142.20,301.90 142.20,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0222" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,325.90 142.20,339.80 122.27,339.80 120.20,337.73 120.20,325.90 142.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0223" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,275.90 144.20,257.10 156.88,256.80 166.20,254.21 166.20,275.90 144.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0224" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,301.90 166.20,301.90 166.20,323.90 144.20,323.90 144.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0225" type="building" color="176,164,148" fill="1" layer="1" shape="166.20,325.90 166.20,339.80 144.20,339.80 144.20,325.90 166.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0226" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,253.90 190.20,253.90 190.20,275.90 168.20,275.90 168.20,253.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0227" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,277.90 190.20,277.90 190.20,299.90 168.20,299.90 168.20,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0228" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,301.90 190.20,301.90 190.20,323.90 168.20,323.90 168.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0229" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,325.90 190.20,339.80 168.20,339.80 168.20,325.90 190.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0230" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,275.90 192.20,253.90 200.53,253.90 202.90,257.95 202.90,275.90 192.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0231" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,277.90 202.90,277.90 203.20,286.88 206.10,297.56 206.10,299.90 192.20,299.90 192.20,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0232" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,301.90 206.10,301.90 206.10,323.90 192.20,323.90 192.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0233" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,382.20 120.20,382.20 120.20,362.27 122.27,360.20 142.20,360.20 142.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0234" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,406.20 120.20,406.20 120.20,384.20 142.20,384.20 142.20,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0235" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,430.20 120.20,430.20 120.20,408.20 142.20,408.20 142.20,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0236" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,432.20 142.20,446.10 122.57,446.10 120.20,442.05 120.20,432.20 142.20,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0237" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,382.20 144.20,360.20 166.20,360.20 166.20,382.20 144.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0238" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,408.20 166.20,408.20 166.20,430.20 144.20,430.20 144.20,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0239" type="building" color="176,164,148" fill="1" layer="1" shape="166.20,432.20 166.20,445.64 162.80,446.10 144.20,446.10 144.20,432.20 166.20,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0240" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,382.20 168.20,360.20 190.20,360.20 190.20,382.20 168.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0241" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,384.20 190.20,384.20 190.20,406.20 168.20,406.20 168.20,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0242" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,408.20 190.20,408.20 190.20,430.20 168.20,430.20 168.20,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0243" type="building" color="176,164,148" fill="1" layer="1" shape="190.20,432.20 190.20,442.90 173.23,443.18 168.20,444.83 168.20,432.20 190.20,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0244" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,382.20 192.20,360.20 201.33,360.20 202.90,361.77 202.90,382.20 192.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0245" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,384.20 202.90,384.20 203.20,396.88 205.79,406.20 192.20,406.20 192.20,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0246" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,408.20 206.10,408.20 206.10,430.20 192.20,430.20 192.20,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0247" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,495.90 120.20,495.90 120.20,478.67 121.77,477.10 142.20,477.10 142.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0248" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,519.90 120.20,519.90 120.20,497.90 142.20,497.90 142.20,519.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0249" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,543.90 120.20,543.90 120.20,521.90 142.20,521.90 142.20,543.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0250" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,567.90 120.20,567.90 120.20,545.90 142.20,545.90 142.20,567.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0251" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,495.90 144.20,477.10 156.88,476.80 163.42,474.46 166.20,473.98 166.20,495.90 144.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0252" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,545.90 166.20,545.90 166.20,567.90 144.20,567.90 144.20,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0253" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,495.90 168.20,473.90 190.20,473.90 190.20,495.90 168.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0254" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,497.90 190.20,497.90 190.20,519.90 168.20,519.90 168.20,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0255" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,521.90 190.20,521.90 190.20,543.90 168.20,543.90 168.20,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0256" type="building" color="176,164,148" fill="1" layer="1" shape="168.20,545.90 190.20,545.90 190.20,567.90 168.20,567.90 168.20,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0257" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,495.90 192.20,473.90 200.53,473.90 202.90,477.95 202.90,495.90 192.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0258" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,497.90 202.90,497.90 203.20,506.88 206.10,517.56 206.10,519.90 192.20,519.90 192.20,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0259" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,521.90 206.10,521.90 206.10,543.90 192.20,543.90 192.20,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0260" type="building" color="176,164,148" fill="1" layer="1" shape="192.20,545.90 206.10,545.90 206.10,567.90 192.20,567.90 192.20,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0261" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,35.90 233.90,35.90 233.90,15.47 235.47,13.90 255.90,13.90 255.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0262" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,59.90 233.90,59.90 233.90,37.90 255.90,37.90 255.90,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0263" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,83.90 236.87,83.90 233.90,72.44 233.90,61.90 255.90,61.90 255.90,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0264" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,107.90 237.10,107.90 237.03,85.90 255.90,85.90 255.90,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0265" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,35.90 257.90,13.90 272.03,13.90 273.60,15.48 273.60,35.90 257.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0266" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,37.90 273.60,37.90 273.60,59.90 257.90,59.90 257.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0267" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,61.90 273.60,61.90 273.60,83.90 257.90,83.90 257.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0268" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,85.90 273.60,85.90 273.60,107.90 257.90,107.90 257.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0269" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,162.20 233.90,162.20 233.90,142.57 237.95,140.20 255.90,140.20 255.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0270" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,186.20 234.76,186.20 233.90,182.44 233.90,164.20 255.90,164.20 255.90,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0271" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,210.20 237.10,210.20 236.82,193.23 235.22,188.20 255.90,188.20 255.90,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0272" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,212.20 255.90,226.10 239.47,226.10 237.10,222.05 237.10,212.20 255.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0273" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,162.20 257.90,140.20 273.60,140.20 273.60,162.20 257.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0274" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,164.20 273.60,164.20 273.60,186.20 257.90,186.20 257.90,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0275" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,188.20 273.60,188.20 273.60,210.20 257.90,210.20 257.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0276" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,212.20 273.60,212.20 273.60,226.10 257.90,226.10 257.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0277" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,276.55 233.90,276.55 233.90,259.47 237.95,257.10 255.90,257.10 255.90,276.55">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0278" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,300.55 236.12,300.55 233.90,292.44 233.90,278.55 255.90,278.55 255.90,300.55">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0279" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,324.55 237.10,324.55 237.10,306.86 236.66,302.55 255.90,302.55 255.90,324.55">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0280" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,326.55 255.90,339.80 238.67,339.80 237.10,338.23 237.10,326.55 255.90,326.55">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0281" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,276.55 257.90,257.10 266.88,256.80 273.60,254.81 273.60,276.55 257.90,276.55">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0282" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,278.55 273.60,278.55 273.60,300.55 257.90,300.55 257.90,278.55">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0283" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,302.55 273.60,302.55 273.60,324.55 257.90,324.55 257.90,302.55">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0284" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,326.55 273.60,326.55 273.60,339.80 257.90,339.80 257.90,326.55">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0285" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,382.20 233.90,382.20 233.90,362.57 237.95,360.20 255.90,360.20 255.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0286" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,406.20 234.76,406.20 233.90,402.44 233.90,384.20 255.90,384.20 255.90,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0287" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,430.20 237.10,430.20 236.82,413.23 235.22,408.20 255.90,408.20 255.90,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0288" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,432.20 255.90,446.10 239.47,446.10 237.10,442.05 237.10,432.20 255.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0289" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,382.20 257.90,360.20 273.60,360.20 273.60,382.20 257.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0290" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,384.20 273.60,384.20 273.60,406.20 257.90,406.20 257.90,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0291" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,408.20 273.60,408.20 273.60,430.20 257.90,430.20 257.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0292" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,432.20 273.60,432.20 273.60,446.10 257.90,446.10 257.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0293" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,495.86 233.90,495.86 233.90,479.47 237.95,477.10 255.90,477.10 255.90,495.86">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0294" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,519.86 233.90,519.86 233.90,497.86 255.90,497.86 255.90,519.86">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0295" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,543.86 236.87,543.86 233.90,532.44 233.90,521.86 255.90,521.86 255.90,543.86">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0296" type="building" color="176,164,148" fill="1" layer="1" shape="255.90,567.86 237.10,567.86 237.03,545.86 255.90,545.86 255.90,567.86">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0297" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,495.86 257.90,477.10 266.88,476.80 273.60,474.39 273.60,495.86 257.90,495.86">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0298" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,497.86 273.60,497.86 273.60,519.86 257.90,519.86 257.90,497.86">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0299" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,521.86 273.60,521.86 273.60,543.86 257.90,543.86 257.90,521.86">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0300" type="building" color="176,164,148" fill="1" layer="1" shape="257.90,545.86 273.60,545.86 273.60,567.86 257.90,567.86 257.90,545.86">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0301" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,35.90 296.40,35.90 296.40,15.48 297.97,13.90 318.40,13.90 318.40,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0302" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,59.90 296.40,59.90 296.40,37.90 318.40,37.90 318.40,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0303" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,83.90 296.40,83.90 296.40,61.90 318.40,61.90 318.40,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0304" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,107.90 296.40,107.90 296.40,85.90 318.40,85.90 318.40,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0305" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,109.90 318.40,119.80 296.40,119.80 296.40,109.90 318.40,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0306" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,37.90 329.20,37.90 329.50,46.88 332.40,57.56 332.40,59.90 320.40,59.90 320.40,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0307" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,61.90 332.40,61.90 332.40,83.90 320.40,83.90 320.40,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0308" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,85.90 332.40,85.90 332.40,107.90 320.40,107.90 320.40,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0309" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,162.20 296.40,162.20 296.40,140.20 318.40,140.20 318.40,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0310" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,186.20 296.40,186.20 296.40,164.20 318.40,164.20 318.40,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0311" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,210.20 296.40,210.20 296.40,188.20 318.40,188.20 318.40,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0312" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,212.20 318.40,222.90 303.23,223.18 296.40,225.19 296.40,212.20 318.40,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0313" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,164.20 329.20,164.20 329.50,176.88 332.09,186.20 320.40,186.20 320.40,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0314" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,188.20 332.40,188.20 332.40,210.20 320.40,210.20 320.40,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0315" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,275.90 296.40,275.90 296.40,253.90 318.40,253.90 318.40,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0316" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,299.90 296.40,299.90 296.40,277.90 318.40,277.90 318.40,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0317" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,323.90 296.40,323.90 296.40,301.90 318.40,301.90 318.40,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0318" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,325.90 318.40,339.80 296.40,339.80 296.40,325.90 318.40,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0319" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,277.90 329.20,277.90 329.50,286.88 332.40,297.56 332.40,299.90 320.40,299.90 320.40,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0320" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,301.90 332.40,301.90 332.40,323.90 320.40,323.90 320.40,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0321" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,382.20 296.40,382.20 296.40,360.20 318.40,360.20 318.40,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0322" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,406.20 296.40,406.20 296.40,384.20 318.40,384.20 318.40,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0323" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,430.20 296.40,430.20 296.40,408.20 318.40,408.20 318.40,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0324" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,432.20 318.40,442.90 303.23,443.18 296.40,445.61 296.40,432.20 318.40,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0325" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,384.20 329.20,384.20 329.50,396.88 332.09,406.20 320.40,406.20 320.40,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0326" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,408.20 332.40,408.20 332.40,430.20 320.40,430.20 320.40,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0327" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,495.90 296.40,495.90 296.40,473.90 318.40,473.90 318.40,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0328" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,519.90 296.40,519.90 296.40,497.90 318.40,497.90 318.40,519.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0329" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,543.90 296.40,543.90 296.40,521.90 318.40,521.90 318.40,543.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0330" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,567.90 296.40,567.90 296.40,545.90 318.40,545.90 318.40,567.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0331" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,497.90 329.20,497.90 329.50,506.88 332.40,517.56 332.40,519.90 320.40,519.90 320.40,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0332" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,521.90 332.40,521.90 332.40,543.90 320.40,543.90 320.40,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0333" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,545.90 332.40,545.90 332.40,567.90 320.40,567.90 320.40,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0334" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,35.90 367.60,35.90 367.60,14.97 368.67,13.90 389.60,13.90 389.60,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0335" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,59.90 367.60,59.90 367.60,37.90 389.60,37.90 389.60,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0336" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,83.90 370.57,83.90 367.60,72.44 367.60,61.90 389.60,61.90 389.60,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0337" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,107.90 370.80,107.90 370.73,85.90 389.60,85.90 389.60,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0338" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,35.90 391.60,13.90 413.60,13.90 413.60,35.90 391.60,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0339" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,85.90 413.60,85.90 413.60,107.90 391.60,107.90 391.60,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0340" type="building" color="176,164,148" fill="1" layer="1" shape="413.60,109.90 413.60,119.80 391.60,119.80 391.60,109.90 413.60,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0341" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,35.90 415.60,13.90 437.60,13.90 437.60,35.90 415.60,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0342" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,37.90 437.60,37.90 437.60,59.90 415.60,59.90 415.60,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0343" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,61.90 437.60,61.90 437.60,83.90 415.60,83.90 415.60,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0344" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,85.90 437.60,85.90 437.60,107.90 415.60,107.90 415.60,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0345" type="building" color="176,164,148" fill="1" layer="1" shape="437.60,109.90 437.60,119.80 415.60,119.80 415.60,109.90 437.60,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0346" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,162.20 367.60,162.20 367.60,142.14 371.10,140.20 389.60,140.20 389.60,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0347" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,186.20 368.46,186.20 367.60,182.44 367.60,164.20 389.60,164.20 389.60,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0348" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,210.20 370.80,210.20 370.52,193.23 368.92,188.20 389.60,188.20 389.60,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0349" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,212.20 389.60,226.10 372.74,226.10 370.80,222.60 370.80,212.20 389.60,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0350" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,162.20 391.60,140.20 413.60,140.20 413.60,162.20 391.60,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0351" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,188.20 413.60,188.20 413.60,210.20 391.60,210.20 391.60,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0352" type="building" color="176,164,148" fill="1" layer="1" shape="413.60,212.20 413.60,223.15 402.44,226.10 391.60,226.10 391.60,212.20 413.60,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0353" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,162.20 415.60,140.20 437.60,140.20 437.60,162.20 415.60,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0354" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,164.20 437.60,164.20 437.60,186.20 415.60,186.20 415.60,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0355" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,188.20 437.60,188.20 437.60,210.20 415.60,210.20 415.60,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0356" type="building" color="176,164,148" fill="1" layer="1" shape="437.60,212.20 437.60,222.90 415.60,223.00 415.60,212.20 437.60,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0357" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,275.90 367.60,275.90 367.60,259.04 371.10,257.10 389.60,257.10 389.60,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0358" type="building" color="176,164,148" fill="1" layer="1" shape="369.61,299.90 367.60,292.44 367.60,277.90 389.60,277.90 389.60,299.90 369.61,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0359" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,323.90 370.80,323.90 370.80,306.86 370.18,301.90 389.60,301.90 389.60,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0360" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,325.90 389.60,339.80 371.87,339.80 370.80,338.73 370.80,325.90 389.60,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0361" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,275.90 391.60,257.10 396.88,256.80 407.56,253.90 413.60,253.90 413.60,275.90 391.60,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0362" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,301.90 413.60,301.90 413.60,323.90 391.60,323.90 391.60,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0363" type="building" color="176,164,148" fill="1" layer="1" shape="413.60,325.90 413.60,339.80 391.60,339.80 391.60,325.90 413.60,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0364" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,275.90 415.60,253.90 437.60,253.90 437.60,275.90 415.60,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0365" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,277.90 437.60,277.90 437.60,299.90 415.60,299.90 415.60,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0366" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,301.90 437.60,301.90 437.60,323.90 415.60,323.90 415.60,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0367" type="building" color="176,164,148" fill="1" layer="1" shape="437.60,325.90 437.60,339.80 415.60,339.80 415.60,325.90 437.60,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0368" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,382.20 367.60,382.20 367.60,362.14 371.10,360.20 389.60,360.20 389.60,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0369" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,406.20 368.46,406.20 367.60,402.44 367.60,384.20 389.60,384.20 389.60,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0370" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,430.20 370.80,430.20 370.52,413.23 368.92,408.20 389.60,408.20 389.60,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0371" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,432.20 389.60,446.10 372.74,446.10 370.80,442.60 370.80,432.20 389.60,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0372" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,382.20 391.60,360.20 413.60,360.20 413.60,382.20 391.60,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0373" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,408.20 413.60,408.20 413.60,430.20 391.60,430.20 391.60,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0374" type="building" color="176,164,148" fill="1" layer="1" shape="413.60,432.20 413.60,443.15 405.18,445.91 391.60,446.10 391.60,432.20 413.60,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0375" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,382.20 415.60,360.20 437.60,360.20 437.60,382.20 415.60,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0376" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,384.20 437.60,384.20 437.60,406.20 415.60,406.20 415.60,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0377" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,408.20 437.60,408.20 437.60,430.20 415.60,430.20 415.60,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0378" type="building" color="176,164,148" fill="1" layer="1" shape="437.60,432.20 437.60,442.90 415.60,443.00 415.60,432.20 437.60,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0379" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,495.90 367.60,495.90 367.60,479.04 371.10,477.10 389.60,477.10 389.60,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0380" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,519.90 367.60,519.90 367.60,497.90 389.60,497.90 389.60,519.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0381" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,543.90 370.57,543.90 367.60,532.44 367.60,521.90 389.60,521.90 389.60,543.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0382" type="building" color="176,164,148" fill="1" layer="1" shape="389.60,567.90 370.80,567.90 370.73,545.90 389.60,545.90 389.60,567.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0383" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,495.90 391.60,477.10 396.99,476.78 404.82,474.09 413.60,473.90 413.60,495.90 391.60,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0384" type="building" color="176,164,148" fill="1" layer="1" shape="391.60,545.90 413.60,545.90 413.60,567.90 391.60,567.90 391.60,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0385" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,495.90 415.60,473.90 437.60,473.90 437.60,495.90 415.60,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0386" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,497.90 437.60,497.90 437.60,519.90 415.60,519.90 415.60,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0387" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,521.90 437.60,521.90 437.60,543.90 415.60,543.90 415.60,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0388" type="building" color="176,164,148" fill="1" layer="1" shape="415.60,545.90 437.60,545.90 437.60,567.90 415.60,567.90 415.60,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0389" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,35.90 473.90,35.90 473.90,15.47 475.47,13.90 495.90,13.90 495.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0390" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,59.90 473.90,59.90 473.90,37.90 495.90,37.90 495.90,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0391" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,83.90 476.87,83.90 476.00,80.12 474.09,75.18 473.90,61.90 495.90,61.90 495.90,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0392" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,107.90 477.10,107.90 477.03,85.90 495.90,85.90 495.90,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0393" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,35.90 497.90,13.90 519.90,13.90 519.90,35.90 497.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0394" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,85.90 519.90,85.90 519.90,107.90 497.90,107.90 497.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0395" type="building" color="176,164,148" fill="1" layer="1" shape="519.90,109.90 519.90,119.80 497.90,119.80 497.90,109.90 519.90,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0396" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,35.90 521.90,13.90 543.90,13.90 543.90,35.90 521.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0397" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,37.90 543.90,37.90 543.90,59.90 521.90,59.90 521.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0398" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,61.90 543.90,61.90 543.90,83.90 521.90,83.90 521.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0399" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,85.90 543.90,85.90 543.90,107.90 521.90,107.90 521.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0400" type="building" color="176,164,148" fill="1" layer="1" shape="543.90,109.90 543.90,119.80 521.90,119.80 521.90,109.90 543.90,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0401" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,35.90 545.90,13.90 558.23,13.90 559.80,15.47 559.80,35.90 545.90,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0402" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,37.90 559.80,37.90 559.80,59.90 545.90,59.90 545.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0403" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,61.90 559.80,61.90 559.80,83.90 545.90,83.90 545.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0404" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,85.90 559.80,85.90 559.80,107.90 545.90,107.90 545.90,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0405" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,162.20 473.90,162.20 473.90,142.57 477.95,140.20 495.90,140.20 495.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0406" type="building" color="176,164,148" fill="1" layer="1" shape="474.36,186.20 473.90,182.80 473.90,164.20 495.90,164.20 495.90,186.20 474.36,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0407" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,210.20 477.10,210.20 476.82,193.23 475.17,188.20 495.90,188.20 495.90,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0408" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,212.20 495.90,226.10 479.47,226.10 477.10,222.05 477.10,212.20 495.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0409" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,162.20 497.90,140.20 519.90,140.20 519.90,162.20 497.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0410" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,188.20 519.90,188.20 519.90,210.20 497.90,210.20 497.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0411" type="building" color="176,164,148" fill="1" layer="1" shape="519.90,212.20 519.90,224.09 512.44,226.10 497.90,226.10 497.90,212.20 519.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0412" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,162.20 521.90,140.20 543.90,140.20 543.90,162.20 521.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0413" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,164.20 543.90,164.20 543.90,186.20 521.90,186.20 521.90,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0414" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,188.20 543.90,188.20 543.90,210.20 521.90,210.20 521.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0415" type="building" color="176,164,148" fill="1" layer="1" shape="543.90,212.20 543.90,222.90 526.86,222.90 521.90,223.52 521.90,212.20 543.90,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0416" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,162.20 545.90,140.20 557.73,140.20 559.80,142.27 559.80,162.20 545.90,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0417" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,164.20 559.80,164.20 559.80,186.20 545.90,186.20 545.90,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0418" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,188.20 559.80,188.20 559.80,210.20 545.90,210.20 545.90,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0419" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,275.90 473.90,275.90 473.90,259.47 477.95,257.10 495.90,257.10 495.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0420" type="building" color="176,164,148" fill="1" layer="1" shape="475.91,299.90 474.09,295.18 473.90,277.90 495.90,277.90 495.90,299.90 475.91,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0421" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,323.90 477.10,323.90 477.10,306.86 476.48,301.90 495.90,301.90 495.90,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0422" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,325.90 495.90,339.80 478.67,339.80 477.10,338.23 477.10,325.90 495.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0423" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,275.90 497.90,257.10 506.88,256.80 517.56,253.90 519.90,253.90 519.90,275.90 497.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0424" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,301.90 519.90,301.90 519.90,323.90 497.90,323.90 497.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0425" type="building" color="176,164,148" fill="1" layer="1" shape="519.90,325.90 519.90,339.80 497.90,339.80 497.90,325.90 519.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0426" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,275.90 521.90,253.90 543.90,253.90 543.90,275.90 521.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0427" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,277.90 543.90,277.90 543.90,299.90 521.90,299.90 521.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0428" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,301.90 543.90,301.90 543.90,323.90 521.90,323.90 521.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0429" type="building" color="176,164,148" fill="1" layer="1" shape="543.90,325.90 543.90,339.80 521.90,339.80 521.90,325.90 543.90,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0430" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,275.90 545.90,253.90 557.43,253.90 559.80,257.95 559.80,275.90 545.90,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0431" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,277.90 559.80,277.90 559.80,299.90 545.90,299.90 545.90,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0432" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,301.90 559.80,301.90 559.80,323.90 545.90,323.90 545.90,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0433" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,382.20 473.90,382.20 473.90,362.57 477.95,360.20 495.90,360.20 495.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0434" type="building" color="176,164,148" fill="1" layer="1" shape="474.36,406.20 473.90,402.80 473.90,384.20 495.90,384.20 495.90,406.20 474.36,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0435" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,430.20 477.10,430.20 476.82,413.23 475.17,408.20 495.90,408.20 495.90,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0436" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,432.20 495.90,446.10 479.47,446.10 477.10,442.05 477.10,432.20 495.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0437" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,382.20 497.90,360.20 519.90,360.20 519.90,382.20 497.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0438" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,408.20 519.90,408.20 519.90,430.20 497.90,430.20 497.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0439" type="building" color="176,164,148" fill="1" layer="1" shape="519.90,432.20 519.90,444.09 515.18,445.91 497.90,446.10 497.90,432.20 519.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0440" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,382.20 521.90,360.20 543.90,360.20 543.90,382.20 521.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0441" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,384.20 543.90,384.20 543.90,406.20 521.90,406.20 521.90,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0442" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,408.20 543.90,408.20 543.90,430.20 521.90,430.20 521.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0443" type="building" color="176,164,148" fill="1" layer="1" shape="543.90,432.20 543.90,442.90 526.86,442.90 521.90,443.52 521.90,432.20 543.90,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0444" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,382.20 545.90,360.20 557.73,360.20 559.80,362.27 559.80,382.20 545.90,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0445" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,384.20 559.80,384.20 559.80,406.20 545.90,406.20 545.90,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0446" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,408.20 559.80,408.20 559.80,430.20 545.90,430.20 545.90,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0447" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,495.90 473.90,495.90 473.90,479.47 477.95,477.10 495.90,477.10 495.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0448" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,519.90 473.90,519.90 473.90,497.90 495.90,497.90 495.90,519.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0449" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,543.90 476.87,543.90 476.00,540.12 474.09,535.18 473.90,521.90 495.90,521.90 495.90,543.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0450" type="building" color="176,164,148" fill="1" layer="1" shape="495.90,567.90 477.10,567.90 477.03,545.90 495.90,545.90 495.90,567.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0451" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,495.90 497.90,477.10 506.88,476.80 514.82,474.09 519.90,473.90 519.90,495.90 497.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0452" type="building" color="176,164,148" fill="1" layer="1" shape="497.90,545.90 519.90,545.90 519.90,567.90 497.90,567.90 497.90,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0453" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,495.90 521.90,473.90 543.90,473.90 543.90,495.90 521.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0454" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,497.90 543.90,497.90 543.90,519.90 521.90,519.90 521.90,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0455" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,521.90 543.90,521.90 543.90,543.90 521.90,543.90 521.90,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0456" type="building" color="176,164,148" fill="1" layer="1" shape="521.90,545.90 543.90,545.90 543.90,567.90 521.90,567.90 521.90,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0457" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,495.90 545.90,473.90 557.43,473.90 559.80,477.95 559.80,495.90 545.90,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0458" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,497.90 559.80,497.90 559.80,519.90 545.90,519.90 545.90,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0459" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,521.90 559.80,521.90 559.80,543.90 545.90,543.90 545.90,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0460" type="building" color="176,164,148" fill="1" layer="1" shape="545.90,545.90 559.80,545.90 559.80,567.90 545.90,567.90 545.90,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0461" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,35.90 580.20,35.90 580.20,15.47 581.77,13.90 602.20,13.90 602.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0462" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,59.90 580.20,59.90 580.20,37.90 602.20,37.90 602.20,59.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0463" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,83.90 580.20,83.90 580.20,61.90 602.20,61.90 602.20,83.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0464" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,107.90 580.20,107.90 580.20,85.90 602.20,85.90 602.20,107.90">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0465" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,109.90 602.20,119.80 582.27,119.80 580.20,117.73 580.20,109.90 602.20,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0466" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,35.90 604.20,13.90 626.20,13.90 626.20,35.90 604.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0467" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,85.90 626.20,85.90 626.20,107.90 604.20,107.90 604.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0468" type="building" color="176,164,148" fill="1" layer="1" shape="626.20,109.90 626.20,119.80 604.20,119.80 604.20,109.90 626.20,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0469" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,35.90 628.20,13.90 650.20,13.90 650.20,35.90 628.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0470" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,37.90 650.20,37.90 650.20,59.90 628.20,59.90 628.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0471" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,61.90 650.20,61.90 650.20,83.90 628.20,83.90 628.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0472" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,85.90 650.20,85.90 650.20,107.90 628.20,107.90 628.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0473" type="building" color="176,164,148" fill="1" layer="1" shape="650.20,109.90 650.20,119.80 628.20,119.80 628.20,109.90 650.20,109.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0474" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,35.90 652.20,13.90 666.10,13.90 666.10,35.90 652.20,35.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0475" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,37.90 666.10,37.90 666.10,59.90 652.20,59.90 652.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0476" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,61.90 666.10,61.90 666.10,83.90 652.20,83.90 652.20,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0477" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,85.90 666.10,85.90 666.10,107.90 652.20,107.90 652.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0478" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,162.20 580.20,162.20 580.20,142.27 582.27,140.20 602.20,140.20 602.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0479" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,186.20 580.20,186.20 580.20,164.20 602.20,164.20 602.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0480" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,210.20 580.20,210.20 580.20,188.20 602.20,188.20 602.20,210.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0481" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,212.20 602.20,226.10 582.57,226.10 580.20,222.05 580.20,212.20 602.20,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0482" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,162.20 604.20,140.20 626.20,140.20 626.20,162.20 604.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0483" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,188.20 626.20,188.20 626.20,210.20 604.20,210.20 604.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0484" type="building" color="176,164,148" fill="1" layer="1" shape="626.20,212.20 626.20,225.24 622.44,226.10 604.20,226.10 604.20,212.20 626.20,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0485" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,162.20 628.20,140.20 650.20,140.20 650.20,162.20 628.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0486" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,164.20 650.20,164.20 650.20,186.20 628.20,186.20 628.20,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0487" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,188.20 650.20,188.20 650.20,210.20 628.20,210.20 628.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0488" type="building" color="176,164,148" fill="1" layer="1" shape="650.20,212.20 650.20,222.90 633.23,223.18 628.20,224.78 628.20,212.20 650.20,212.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0489" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,162.20 652.20,140.20 664.53,140.20 666.10,141.77 666.10,162.20 652.20,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0490" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,164.20 666.10,164.20 666.10,186.20 652.20,186.20 652.20,164.20">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0491" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,188.20 666.10,188.20 666.10,210.20 652.20,210.20 652.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0492" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,275.90 580.20,275.90 580.20,258.67 581.77,257.10 602.20,257.10 602.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0493" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,299.90 580.20,299.90 580.20,277.90 602.20,277.90 602.20,299.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0494" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,323.90 580.20,323.90 580.20,301.90 602.20,301.90 602.20,323.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0495" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,325.90 602.20,339.80 582.27,339.80 580.20,337.73 580.20,325.90 602.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0496" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,275.90 604.20,257.10 616.88,256.80 626.20,254.21 626.20,275.90 604.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0497" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,301.90 626.20,301.90 626.20,323.90 604.20,323.90 604.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0498" type="building" color="176,164,148" fill="1" layer="1" shape="626.20,325.90 626.20,339.80 604.20,339.80 604.20,325.90 626.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0499" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,253.90 650.20,253.90 650.20,275.90 628.20,275.90 628.20,253.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0500" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,277.90 650.20,277.90 650.20,299.90 628.20,299.90 628.20,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0501" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,301.90 650.20,301.90 650.20,323.90 628.20,323.90 628.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0502" type="building" color="176,164,148" fill="1" layer="1" shape="650.20,325.90 650.20,339.80 628.20,339.80 628.20,325.90 650.20,325.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0503" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,275.90 652.20,253.90 664.53,253.90 666.10,255.47 666.10,275.90 652.20,275.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0504" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,277.90 666.10,277.90 666.10,299.90 652.20,299.90 652.20,277.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0505" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,301.90 666.10,301.90 666.10,323.90 652.20,323.90 652.20,301.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0506" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,382.20 580.20,382.20 580.20,362.27 582.27,360.20 602.20,360.20 602.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0507" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,406.20 580.20,406.20 580.20,384.20 602.20,384.20 602.20,406.20">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0508" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,430.20 580.20,430.20 580.20,408.20 602.20,408.20 602.20,430.20">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0509" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,432.20 602.20,446.10 582.57,446.10 580.20,442.05 580.20,432.20 602.20,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0510" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,382.20 604.20,360.20 626.20,360.20 626.20,382.20 604.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0511" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,408.20 626.20,408.20 626.20,430.20 604.20,430.20 604.20,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0512" type="building" color="176,164,148" fill="1" layer="1" shape="626.20,432.20 626.20,445.64 622.80,446.10 604.20,446.10 604.20,432.20 626.20,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0513" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,382.20 628.20,360.20 650.20,360.20 650.20,382.20 628.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0514" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,384.20 650.20,384.20 650.20,406.20 628.20,406.20 628.20,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0515" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,408.20 650.20,408.20 650.20,430.20 628.20,430.20 628.20,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0516" type="building" color="176,164,148" fill="1" layer="1" shape="650.20,432.20 650.20,442.90 633.23,443.18 628.20,444.83 628.20,432.20 650.20,432.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0517" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,382.20 652.20,360.20 664.53,360.20 666.10,361.77 666.10,382.20 652.20,382.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0518" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,384.20 666.10,384.20 666.10,406.20 652.20,406.20 652.20,384.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0519" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,408.20 666.10,408.20 666.10,430.20 652.20,430.20 652.20,408.20">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0520" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,495.90 580.20,495.90 580.20,478.67 581.77,477.10 602.20,477.10 602.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0521" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,519.90 580.20,519.90 580.20,497.90 602.20,497.90 602.20,519.90">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0522" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,543.90 580.20,543.90 580.20,521.90 602.20,521.90 602.20,543.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0523" type="building" color="176,164,148" fill="1" layer="1" shape="602.20,567.90 580.20,567.90 580.20,545.90 602.20,545.90 602.20,567.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0524" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,495.90 604.20,477.10 616.88,476.80 623.42,474.46 626.20,473.98 626.20,495.90 604.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0525" type="building" color="176,164,148" fill="1" layer="1" shape="604.20,545.90 626.20,545.90 626.20,567.90 604.20,567.90 604.20,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0526" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,495.90 628.20,473.90 650.20,473.90 650.20,495.90 628.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0527" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,497.90 650.20,497.90 650.20,519.90 628.20,519.90 628.20,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0528" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,521.90 650.20,521.90 650.20,543.90 628.20,543.90 628.20,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0529" type="building" color="176,164,148" fill="1" layer="1" shape="628.20,545.90 650.20,545.90 650.20,567.90 628.20,567.90 628.20,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0530" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,495.90 652.20,473.90 664.53,473.90 666.10,475.47 666.10,495.90 652.20,495.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0531" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,497.90 666.10,497.90 666.10,519.90 652.20,519.90 652.20,497.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0532" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,521.90 666.10,521.90 666.10,543.90 652.20,543.90 652.20,521.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0533" type="building" color="176,164,148" fill="1" layer="1" shape="652.20,545.90 666.10,545.90 666.10,567.90 652.20,567.90 652.20,545.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="guardrail_0000" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,554.31 278.30,554.31 278.30,561.74 278.00,561.74 278.00,554.31">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0001" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,546.88 278.30,546.88 278.30,554.31 278.00,554.31 278.00,546.88">
        <param key="z" value="1.62"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0002" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,539.45 278.30,539.45 278.30,546.88 278.00,546.88 278.00,539.45">
        <param key="z" value="2.15"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0003" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,532.02 278.30,532.02 278.30,539.45 278.00,539.45 278.00,532.02">
        <param key="z" value="2.69"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0004" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,524.58 278.30,524.58 278.30,532.02 278.00,532.02 278.00,524.58">
        <param key="z" value="3.23"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0005" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,517.15 278.30,517.15 278.30,524.58 278.00,524.58 278.00,517.15">
        <param key="z" value="3.77"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0006" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,509.72 278.30,509.72 278.30,517.15 278.00,517.15 278.00,509.72">
        <param key="z" value="4.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0007" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,502.29 278.30,502.29 278.30,509.72 278.00,509.72 278.00,502.29">
        <param key="z" value="4.85"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0008" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,494.86 278.30,494.86 278.30,502.29 278.00,502.29 278.00,494.86">
        <param key="z" value="5.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0009" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,487.43 278.30,487.43 278.30,494.86 278.00,494.86 278.00,487.43">
        <param key="z" value="5.92"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0010" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,480.00 278.30,480.00 278.30,487.43 278.00,487.43 278.00,480.00">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0011" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,487.43 291.70,487.43 291.70,480.00 292.00,480.00 292.00,487.43">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0012" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,494.86 291.70,494.86 291.70,487.43 292.00,487.43 292.00,494.86">
        <param key="z" value="5.92"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0013" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,502.29 291.70,502.29 291.70,494.86 292.00,494.86 292.00,502.29">
        <param key="z" value="5.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0014" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,509.72 291.70,509.72 291.70,502.29 292.00,502.29 292.00,509.72">
        <param key="z" value="4.85"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0015" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,517.15 291.70,517.15 291.70,509.72 292.00,509.72 292.00,517.15">
        <param key="z" value="4.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0016" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,524.58 291.70,524.58 291.70,517.15 292.00,517.15 292.00,524.58">
        <param key="z" value="3.77"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0017" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,532.02 291.70,532.02 291.70,524.58 292.00,524.58 292.00,532.02">
        <param key="z" value="3.23"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0018" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,539.45 291.70,539.45 291.70,532.02 292.00,532.02 292.00,539.45">
        <param key="z" value="2.69"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0019" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,546.88 291.70,546.88 291.70,539.45 292.00,539.45 292.00,546.88">
        <param key="z" value="2.15"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0020" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,554.31 291.70,554.31 291.70,546.88 292.00,546.88 292.00,554.31">
        <param key="z" value="1.62"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0021" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,561.74 291.70,561.74 291.70,554.31 292.00,554.31 292.00,561.74">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0022" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,472.13 278.30,472.13 278.30,480.00 278.00,480.00 278.00,472.13">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0023" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,472.13 278.00,469.15 278.30,469.15 278.30,472.13 278.00,472.13">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0024" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,448.51 278.30,448.51 278.30,450.85 278.00,450.85 278.00,448.51">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0025" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,440.64 278.30,440.64 278.30,448.51 278.00,448.51 278.00,440.64">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0026" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,432.77 278.30,432.77 278.30,440.64 278.00,440.64 278.00,432.77">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0027" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,424.89 278.30,424.89 278.30,432.77 278.00,432.77 278.00,424.89">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0028" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,417.02 278.30,417.02 278.30,424.89 278.00,424.89 278.00,417.02">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0029" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,409.15 278.30,409.15 278.30,417.02 278.00,417.02 278.00,409.15">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0030" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,401.28 278.30,401.28 278.30,409.15 278.00,409.15 278.00,401.28">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0031" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,393.40 278.30,393.40 278.30,401.28 278.00,401.28 278.00,393.40">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0032" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,385.53 278.30,385.53 278.30,393.40 278.00,393.40 278.00,385.53">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0033" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,377.66 278.30,377.66 278.30,385.53 278.00,385.53 278.00,377.66">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0034" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,369.79 278.30,369.79 278.30,377.66 278.00,377.66 278.00,369.79">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0035" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,361.91 278.30,361.91 278.30,369.79 278.00,369.79 278.00,361.91">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0036" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,361.91 278.00,355.45 278.30,355.45 278.30,361.91 278.00,361.91">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0037" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,338.30 278.30,338.30 278.30,344.55 278.00,344.55 278.00,338.30">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0038" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,330.43 278.30,330.43 278.30,338.30 278.00,338.30 278.00,330.43">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0039" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,322.55 278.30,322.55 278.30,330.43 278.00,330.43 278.00,322.55">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0040" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,314.68 278.30,314.68 278.30,322.55 278.00,322.55 278.00,314.68">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0041" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,306.81 278.30,306.81 278.30,314.68 278.00,314.68 278.00,306.81">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0042" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,298.94 278.30,298.94 278.30,306.81 278.00,306.81 278.00,298.94">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0043" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,291.06 278.30,291.06 278.30,298.94 278.00,298.94 278.00,291.06">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0044" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,283.19 278.30,283.19 278.30,291.06 278.00,291.06 278.00,283.19">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0045" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,275.32 278.30,275.32 278.30,283.19 278.00,283.19 278.00,275.32">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0046" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,267.45 278.30,267.45 278.30,275.32 278.00,275.32 278.00,267.45">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0047" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,259.57 278.30,259.57 278.30,267.45 278.00,267.45 278.00,259.57">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0048" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,251.70 278.30,251.70 278.30,259.57 278.00,259.57 278.00,251.70">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0049" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,251.70 278.00,249.15 278.30,249.15 278.30,251.70 278.00,251.70">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0050" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,228.09 278.30,228.09 278.30,230.85 278.00,230.85 278.00,228.09">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0051" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,220.21 278.30,220.21 278.30,228.09 278.00,228.09 278.00,220.21">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0052" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,212.34 278.30,212.34 278.30,220.21 278.00,220.21 278.00,212.34">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0053" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,204.47 278.30,204.47 278.30,212.34 278.00,212.34 278.00,204.47">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0054" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,196.60 278.30,196.60 278.30,204.47 278.00,204.47 278.00,196.60">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0055" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,188.72 278.30,188.72 278.30,196.60 278.00,196.60 278.00,188.72">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0056" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,180.85 278.30,180.85 278.30,188.72 278.00,188.72 278.00,180.85">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0057" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,172.98 278.30,172.98 278.30,180.85 278.00,180.85 278.00,172.98">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0058" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,165.11 278.30,165.11 278.30,172.98 278.00,172.98 278.00,165.11">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0059" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,157.23 278.30,157.23 278.30,165.11 278.00,165.11 278.00,157.23">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0060" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,149.36 278.30,149.36 278.30,157.23 278.00,157.23 278.00,149.36">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0061" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,141.49 278.30,141.49 278.30,149.36 278.00,149.36 278.00,141.49">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0062" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,141.49 278.00,135.45 278.30,135.45 278.30,141.49 278.00,141.49">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0063" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,117.87 278.30,117.87 278.30,124.55 278.00,124.55 278.00,117.87">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0064" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,110.00 278.30,110.00 278.30,117.87 278.00,117.87 278.00,110.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0065" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,35.69 291.70,35.69 291.70,28.26 292.00,28.26 292.00,35.69">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0066" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,43.12 291.70,43.12 291.70,35.69 292.00,35.69 292.00,43.12">
        <param key="z" value="1.62"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0067" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,50.55 291.70,50.55 291.70,43.12 292.00,43.12 292.00,50.55">
        <param key="z" value="2.15"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0068" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,57.98 291.70,57.98 291.70,50.55 292.00,50.55 292.00,57.98">
        <param key="z" value="2.69"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0069" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,65.42 291.70,65.42 291.70,57.98 292.00,57.98 292.00,65.42">
        <param key="z" value="3.23"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0070" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,72.85 291.70,72.85 291.70,65.42 292.00,65.42 292.00,72.85">
        <param key="z" value="3.77"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0071" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,80.28 291.70,80.28 291.70,72.85 292.00,72.85 292.00,80.28">
        <param key="z" value="4.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0072" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,87.71 291.70,87.71 291.70,80.28 292.00,80.28 292.00,87.71">
        <param key="z" value="4.85"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0073" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,95.14 291.70,95.14 291.70,87.71 292.00,87.71 292.00,95.14">
        <param key="z" value="5.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0074" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,102.57 291.70,102.57 291.70,95.14 292.00,95.14 292.00,102.57">
        <param key="z" value="5.92"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0075" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,110.00 291.70,110.00 291.70,102.57 292.00,102.57 292.00,110.00">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0076" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,117.87 291.70,117.87 291.70,110.00 292.00,110.00 292.00,117.87">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0077" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,117.87 292.00,124.55 291.70,124.55 291.70,117.87 292.00,117.87">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0078" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,141.49 291.70,141.49 291.70,135.45 292.00,135.45 292.00,141.49">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0079" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,149.36 291.70,149.36 291.70,141.49 292.00,141.49 292.00,149.36">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0080" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,157.23 291.70,157.23 291.70,149.36 292.00,149.36 292.00,157.23">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0081" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,165.11 291.70,165.11 291.70,157.23 292.00,157.23 292.00,165.11">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0082" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,172.98 291.70,172.98 291.70,165.11 292.00,165.11 292.00,172.98">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0083" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,180.85 291.70,180.85 291.70,172.98 292.00,172.98 292.00,180.85">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0084" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,188.72 291.70,188.72 291.70,180.85 292.00,180.85 292.00,188.72">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0085" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,196.60 291.70,196.60 291.70,188.72 292.00,188.72 292.00,196.60">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0086" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,204.47 291.70,204.47 291.70,196.60 292.00,196.60 292.00,204.47">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0087" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,212.34 291.70,212.34 291.70,204.47 292.00,204.47 292.00,212.34">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0088" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,220.21 291.70,220.21 291.70,212.34 292.00,212.34 292.00,220.21">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0089" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,228.09 291.70,228.09 291.70,220.21 292.00,220.21 292.00,228.09">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0090" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,228.09 292.00,230.85 291.70,230.85 291.70,228.09 292.00,228.09">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0091" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,251.70 291.70,251.70 291.70,249.15 292.00,249.15 292.00,251.70">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0092" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,259.57 291.70,259.57 291.70,251.70 292.00,251.70 292.00,259.57">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0093" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,267.45 291.70,267.45 291.70,259.57 292.00,259.57 292.00,267.45">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0094" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,275.32 291.70,275.32 291.70,267.45 292.00,267.45 292.00,275.32">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0095" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,283.19 291.70,283.19 291.70,275.32 292.00,275.32 292.00,283.19">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0096" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,291.06 291.70,291.06 291.70,283.19 292.00,283.19 292.00,291.06">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0097" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,298.94 291.70,298.94 291.70,291.06 292.00,291.06 292.00,298.94">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0098" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,306.81 291.70,306.81 291.70,298.94 292.00,298.94 292.00,306.81">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0099" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,314.68 291.70,314.68 291.70,306.81 292.00,306.81 292.00,314.68">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0100" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,322.55 291.70,322.55 291.70,314.68 292.00,314.68 292.00,322.55">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0101" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,330.43 291.70,330.43 291.70,322.55 292.00,322.55 292.00,330.43">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0102" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,338.30 291.70,338.30 291.70,330.43 292.00,330.43 292.00,338.30">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0103" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,338.30 292.00,344.55 291.70,344.55 291.70,338.30 292.00,338.30">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0104" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,361.91 291.70,361.91 291.70,355.45 292.00,355.45 292.00,361.91">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0105" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,369.79 291.70,369.79 291.70,361.91 292.00,361.91 292.00,369.79">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0106" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,377.66 291.70,377.66 291.70,369.79 292.00,369.79 292.00,377.66">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0107" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,385.53 291.70,385.53 291.70,377.66 292.00,377.66 292.00,385.53">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0108" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,393.40 291.70,393.40 291.70,385.53 292.00,385.53 292.00,393.40">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0109" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,401.28 291.70,401.28 291.70,393.40 292.00,393.40 292.00,401.28">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0110" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,409.15 291.70,409.15 291.70,401.28 292.00,401.28 292.00,409.15">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0111" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,417.02 291.70,417.02 291.70,409.15 292.00,409.15 292.00,417.02">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0112" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,424.89 291.70,424.89 291.70,417.02 292.00,417.02 292.00,424.89">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0113" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,432.77 291.70,432.77 291.70,424.89 292.00,424.89 292.00,432.77">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0114" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,440.64 291.70,440.64 291.70,432.77 292.00,432.77 292.00,440.64">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0115" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,448.51 291.70,448.51 291.70,440.64 292.00,440.64 292.00,448.51">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0116" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,448.51 292.00,450.85 291.70,450.85 291.70,448.51 292.00,448.51">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0117" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,472.13 291.70,472.13 291.70,469.15 292.00,469.15 292.00,472.13">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0118" type="guardrail" color="210,210,215" fill="1" layer="5" shape="292.00,480.00 291.70,480.00 291.70,472.13 292.00,472.13 292.00,480.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0119" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,102.57 278.30,102.57 278.30,110.00 278.00,110.00 278.00,102.57">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0120" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,95.14 278.30,95.14 278.30,102.57 278.00,102.57 278.00,95.14">
        <param key="z" value="5.92"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0121" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,87.71 278.30,87.71 278.30,95.14 278.00,95.14 278.00,87.71">
        <param key="z" value="5.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0122" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,80.28 278.30,80.28 278.30,87.71 278.00,87.71 278.00,80.28">
        <param key="z" value="4.85"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0123" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,72.85 278.30,72.85 278.30,80.28 278.00,80.28 278.00,72.85">
        <param key="z" value="4.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0124" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,65.42 278.30,65.42 278.30,72.85 278.00,72.85 278.00,65.42">
        <param key="z" value="3.77"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0125" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,57.98 278.30,57.98 278.30,65.42 278.00,65.42 278.00,57.98">
        <param key="z" value="3.23"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0126" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,50.55 278.30,50.55 278.30,57.98 278.00,57.98 278.00,50.55">
        <param key="z" value="2.69"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0127" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,43.12 278.30,43.12 278.30,50.55 278.00,50.55 278.00,43.12">
        <param key="z" value="2.15"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0128" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,35.69 278.30,35.69 278.30,43.12 278.00,43.12 278.00,35.69">
        <param key="z" value="1.62"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0129" type="guardrail" color="210,210,215" fill="1" layer="5" shape="278.00,28.26 278.30,28.26 278.30,35.69 278.00,35.69 278.00,28.26">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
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
    <poly id="traffic_light_pole_0003" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="9.75,445.93 9.75,446.28 9.40,446.28 9.40,445.93 9.75,445.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0004" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="-12.60,476.93 -12.60,477.28 -12.95,477.28 -12.95,476.93 -12.60,476.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0005" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="14.07,472.60 14.07,472.95 13.72,472.95 13.72,472.60 14.07,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0006" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="99.97,227.05 99.97,227.40 99.62,227.40 99.62,227.05 99.97,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0007" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="116.05,222.72 116.05,223.08 115.70,223.08 115.70,222.72 116.05,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0008" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="104.30,256.93 104.30,257.28 103.95,257.28 103.95,256.93 104.30,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0009" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="120.38,252.60 120.38,252.95 120.03,252.95 120.03,252.60 120.38,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0010" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="99.97,447.05 99.97,447.40 99.62,447.40 99.62,447.05 99.97,447.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0011" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="116.05,442.72 116.05,443.07 115.70,443.07 115.70,442.72 116.05,442.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0012" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="104.30,476.93 104.30,477.28 103.95,477.28 103.95,476.93 104.30,476.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0013" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="120.38,472.60 120.38,472.95 120.03,472.95 120.03,472.60 120.38,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0014" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="234.08,9.40 234.08,9.75 233.72,9.75 233.72,9.40 234.08,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0015" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="203.08,-12.95 203.08,-12.60 202.72,-12.60 202.72,-12.95 203.08,-12.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0016" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="207.40,13.72 207.40,14.07 207.05,14.07 207.05,13.72 207.40,13.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0017" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="203.08,123.95 203.08,124.30 202.72,124.30 202.72,123.95 203.08,123.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0018" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="232.95,119.62 232.95,119.97 232.60,119.97 232.60,119.62 232.95,119.62">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0019" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="207.40,140.02 207.40,140.38 207.05,140.38 207.05,140.02 207.40,140.02">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0020" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="237.28,135.70 237.28,136.05 236.92,136.05 236.92,135.70 237.28,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0021" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="203.08,227.05 203.08,227.40 202.72,227.40 202.72,227.05 203.08,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0022" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="232.95,222.72 232.95,223.08 232.60,223.08 232.60,222.72 232.95,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0023" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="207.40,256.93 207.40,257.28 207.05,257.28 207.05,256.93 207.40,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0024" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="237.28,252.60 237.28,252.95 236.92,252.95 236.92,252.60 237.28,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0025" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="203.08,343.95 203.08,344.30 202.72,344.30 202.72,343.95 203.08,343.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0026" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="232.95,339.62 232.95,339.98 232.60,339.98 232.60,339.62 232.95,339.62">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0027" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="207.40,360.02 207.40,360.38 207.05,360.38 207.05,360.02 207.40,360.02">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0028" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="237.28,355.70 237.28,356.05 236.92,356.05 236.92,355.70 237.28,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0029" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="203.08,447.05 203.08,447.40 202.72,447.40 202.72,447.05 203.08,447.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0030" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="232.95,442.72 232.95,443.07 232.60,443.07 232.60,442.72 232.95,442.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0031" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="207.40,476.93 207.40,477.28 207.05,477.28 207.05,476.93 207.40,476.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0032" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="237.28,472.60 237.28,472.95 236.92,472.95 236.92,472.60 237.28,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0033" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="237.28,602.60 237.28,602.95 236.92,602.95 236.92,602.60 237.28,602.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0034" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="206.28,580.25 206.28,580.60 205.92,580.60 205.92,580.25 206.28,580.25">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0035" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="232.95,575.93 232.95,576.27 232.60,576.27 232.60,575.93 232.95,575.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0036" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="329.88,-12.95 329.88,-12.60 329.52,-12.60 329.52,-12.95 329.88,-12.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0037" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="333.70,13.22 333.70,13.57 333.35,13.57 333.35,13.22 333.70,13.22">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0038" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="367.28,9.40 367.28,9.75 366.93,9.75 366.93,9.40 367.28,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0039" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="329.88,123.95 329.88,124.30 329.52,124.30 329.52,123.95 329.88,123.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0040" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="366.65,120.12 366.65,120.47 366.30,120.47 366.30,120.12 366.65,120.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0041" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="333.70,139.52 333.70,139.88 333.35,139.88 333.35,139.52 333.70,139.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0042" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="370.48,135.70 370.48,136.05 370.12,136.05 370.12,135.70 370.48,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0043" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="329.88,227.05 329.88,227.40 329.52,227.40 329.52,227.05 329.88,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0044" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="366.65,223.22 366.65,223.58 366.30,223.58 366.30,223.22 366.65,223.22">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0045" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="333.70,256.43 333.70,256.78 333.35,256.78 333.35,256.43 333.70,256.43">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0046" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="370.48,252.60 370.48,252.95 370.12,252.95 370.12,252.60 370.48,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0047" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="329.88,343.95 329.88,344.30 329.52,344.30 329.52,343.95 329.88,343.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0048" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="366.65,340.12 366.65,340.48 366.30,340.48 366.30,340.12 366.65,340.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0049" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="333.70,359.52 333.70,359.88 333.35,359.88 333.35,359.52 333.70,359.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0050" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="370.48,355.70 370.48,356.05 370.12,356.05 370.12,355.70 370.48,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0051" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="329.88,447.05 329.88,447.40 329.52,447.40 329.52,447.05 329.88,447.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0052" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="366.65,443.22 366.65,443.57 366.30,443.57 366.30,443.22 366.65,443.22">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0053" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="333.70,476.43 333.70,476.78 333.35,476.78 333.35,476.43 333.70,476.43">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0054" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="370.48,472.60 370.48,472.95 370.12,472.95 370.12,472.60 370.48,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0055" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="333.07,580.25 333.07,580.60 332.72,580.60 332.72,580.25 333.07,580.25">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0056" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="366.65,576.43 366.65,576.77 366.30,576.77 366.30,576.43 366.65,576.43">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0057" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="370.48,602.60 370.48,602.95 370.12,602.95 370.12,602.60 370.48,602.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0058" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="443.07,-12.95 443.07,-12.60 442.72,-12.60 442.72,-12.95 443.07,-12.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0059" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="447.40,13.72 447.40,14.07 447.05,14.07 447.05,13.72 447.40,13.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0060" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="474.07,9.40 474.07,9.75 473.72,9.75 473.72,9.40 474.07,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0061" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="443.07,123.95 443.07,124.30 442.72,124.30 442.72,123.95 443.07,123.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0062" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="472.95,119.62 472.95,119.97 472.60,119.97 472.60,119.62 472.95,119.62">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0063" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="447.40,140.02 447.40,140.38 447.05,140.38 447.05,140.02 447.40,140.02">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0064" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="477.28,135.70 477.28,136.05 476.93,136.05 476.93,135.70 477.28,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0065" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="443.07,227.05 443.07,227.40 442.72,227.40 442.72,227.05 443.07,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0066" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="472.95,222.72 472.95,223.08 472.60,223.08 472.60,222.72 472.95,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0067" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="447.40,256.93 447.40,257.28 447.05,257.28 447.05,256.93 447.40,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0068" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="477.28,252.60 477.28,252.95 476.93,252.95 476.93,252.60 477.28,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0069" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="443.07,343.95 443.07,344.30 442.72,344.30 442.72,343.95 443.07,343.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0070" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="472.95,339.62 472.95,339.98 472.60,339.98 472.60,339.62 472.95,339.62">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0071" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="447.40,360.02 447.40,360.38 447.05,360.38 447.05,360.02 447.40,360.02">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0072" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="477.28,355.70 477.28,356.05 476.93,356.05 476.93,355.70 477.28,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0073" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="443.07,447.05 443.07,447.40 442.72,447.40 442.72,447.05 443.07,447.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0074" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="472.95,442.72 472.95,443.07 472.60,443.07 472.60,442.72 472.95,442.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0075" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="447.40,476.93 447.40,477.28 447.05,477.28 447.05,476.93 447.40,476.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0076" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="477.28,472.60 477.28,472.95 476.93,472.95 476.93,472.60 477.28,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0077" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="446.28,580.25 446.28,580.60 445.93,580.60 445.93,580.25 446.28,580.25">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0078" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="472.95,575.93 472.95,576.27 472.60,576.27 472.60,575.93 472.95,575.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0079" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="477.28,602.60 477.28,602.95 476.93,602.95 476.93,602.60 477.28,602.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0080" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="559.97,227.05 559.97,227.40 559.62,227.40 559.62,227.05 559.97,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0081" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="576.05,222.72 576.05,223.08 575.70,223.08 575.70,222.72 576.05,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0082" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="564.30,256.93 564.30,257.28 563.95,257.28 563.95,256.93 564.30,256.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0083" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="580.38,252.60 580.38,252.95 580.03,252.95 580.03,252.60 580.38,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0084" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="559.47,343.95 559.47,344.30 559.12,344.30 559.12,343.95 559.47,343.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0085" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="576.05,339.12 576.05,339.48 575.70,339.48 575.70,339.12 576.05,339.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0086" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="564.30,360.52 564.30,360.88 563.95,360.88 563.95,360.52 564.30,360.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0087" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="580.88,355.70 580.88,356.05 580.53,356.05 580.53,355.70 580.88,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0088" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="559.97,447.05 559.97,447.40 559.62,447.40 559.62,447.05 559.97,447.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0089" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="576.05,442.72 576.05,443.07 575.70,443.07 575.70,442.72 576.05,442.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0090" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="564.30,476.93 564.30,477.28 563.95,477.28 563.95,476.93 564.30,476.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0091" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="580.38,472.60 580.38,472.95 580.03,472.95 580.03,472.60 580.38,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0092" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="666.27,227.05 666.27,227.40 665.93,227.40 665.93,227.05 666.27,227.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0093" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="692.95,222.72 692.95,223.08 692.60,223.08 692.60,222.72 692.95,222.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0094" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="670.60,253.72 670.60,254.08 670.25,254.08 670.25,253.72 670.60,253.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0095" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="666.27,447.05 666.27,447.40 665.93,447.40 665.93,447.05 666.27,447.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0096" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="692.95,442.72 692.95,443.07 692.60,443.07 692.60,442.72 692.95,442.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0097" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="670.60,473.72 670.60,474.07 670.25,474.07 670.25,473.72 670.60,473.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="tree_0000" type="tree" color="46,125,50" fill="1" layer="3" shape="256.30,603.10 256.21,603.31 256.00,603.40 255.79,603.31 255.70,603.10 255.79,602.89 256.00,602.80 256.21,602.89 256.30,603.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0001" type="tree" color="46,125,50" fill="1" layer="3" shape="242.30,603.10 242.21,603.31 242.00,603.40 241.79,603.31 241.70,603.10 241.79,602.89 242.00,602.80 242.21,602.89 242.30,603.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0002" type="tree" color="46,125,50" fill="1" layer="3" shape="303.20,580.10 303.11,580.31 302.90,580.40 302.69,580.31 302.60,580.10 302.69,579.89 302.90,579.80 303.11,579.89 303.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0003" type="tree" color="46,125,50" fill="1" layer="3" shape="317.20,580.10 317.11,580.31 316.90,580.40 316.69,580.31 316.60,580.10 316.69,579.89 316.90,579.80 317.11,579.89 317.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0000" type="pole" color="90,90,100" fill="1" layer="4" shape="306.69,580.60 306.65,580.68 306.57,580.72 306.48,580.68 306.45,580.60 306.48,580.52 306.57,580.48 306.65,580.52 306.69,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0004" type="tree" color="46,125,50" fill="1" layer="3" shape="267.40,9.90 267.31,10.11 267.10,10.20 266.89,10.11 266.80,9.90 266.89,9.69 267.10,9.60 267.31,9.69 267.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0005" type="tree" color="46,125,50" fill="1" layer="3" shape="253.40,9.90 253.31,10.11 253.10,10.20 252.89,10.11 252.80,9.90 252.89,9.69 253.10,9.60 253.31,9.69 253.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0006" type="tree" color="46,125,50" fill="1" layer="3" shape="239.40,9.90 239.31,10.11 239.10,10.20 238.89,10.11 238.80,9.90 238.89,9.69 239.10,9.60 239.31,9.69 239.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0001" type="pole" color="90,90,100" fill="1" layer="4" shape="263.55,9.40 263.52,9.48 263.43,9.52 263.35,9.48 263.31,9.40 263.35,9.32 263.43,9.28 263.52,9.32 263.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0007" type="tree" color="46,125,50" fill="1" layer="3" shape="314.30,-13.10 314.21,-12.89 314.00,-12.80 313.79,-12.89 313.70,-13.10 313.79,-13.31 314.00,-13.40 314.21,-13.31 314.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0008" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,15.90 10.11,16.11 9.90,16.20 9.69,16.11 9.60,15.90 9.69,15.69 9.90,15.60 10.11,15.69 10.20,15.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0009" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,29.90 10.11,30.11 9.90,30.20 9.69,30.11 9.60,29.90 9.69,29.69 9.90,29.60 10.11,29.69 10.20,29.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0010" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,43.90 10.11,44.11 9.90,44.20 9.69,44.11 9.60,43.90 9.69,43.69 9.90,43.60 10.11,43.69 10.20,43.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0011" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,57.90 10.11,58.11 9.90,58.20 9.69,58.11 9.60,57.90 9.69,57.69 9.90,57.60 10.11,57.69 10.20,57.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0012" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,71.90 10.11,72.11 9.90,72.20 9.69,72.11 9.60,71.90 9.69,71.69 9.90,71.60 10.11,71.69 10.20,71.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0013" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,85.90 10.11,86.11 9.90,86.20 9.69,86.11 9.60,85.90 9.69,85.69 9.90,85.60 10.11,85.69 10.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0014" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,99.90 10.11,100.11 9.90,100.20 9.69,100.11 9.60,99.90 9.69,99.69 9.90,99.60 10.11,99.69 10.20,99.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0015" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,113.90 10.11,114.11 9.90,114.20 9.69,114.11 9.60,113.90 9.69,113.69 9.90,113.60 10.11,113.69 10.20,113.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0002" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,19.57 9.48,19.65 9.40,19.69 9.32,19.65 9.28,19.57 9.32,19.48 9.40,19.45 9.48,19.48 9.52,19.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0003" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,51.57 9.48,51.65 9.40,51.69 9.32,51.65 9.28,51.57 9.32,51.48 9.40,51.45 9.48,51.48 9.52,51.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0004" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,83.57 9.48,83.65 9.40,83.69 9.32,83.65 9.28,83.57 9.32,83.48 9.40,83.45 9.48,83.48 9.52,83.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0016" type="tree" color="46,125,50" fill="1" layer="3" shape="16.20,-9.90 16.11,-9.69 15.90,-9.60 15.69,-9.69 15.60,-9.90 15.69,-10.11 15.90,-10.20 16.11,-10.11 16.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0017" type="tree" color="46,125,50" fill="1" layer="3" shape="30.20,-9.90 30.11,-9.69 29.90,-9.60 29.69,-9.69 29.60,-9.90 29.69,-10.11 29.90,-10.20 30.11,-10.11 30.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0018" type="tree" color="46,125,50" fill="1" layer="3" shape="44.20,-9.90 44.11,-9.69 43.90,-9.60 43.69,-9.69 43.60,-9.90 43.69,-10.11 43.90,-10.20 44.11,-10.11 44.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0019" type="tree" color="46,125,50" fill="1" layer="3" shape="58.20,-9.90 58.11,-9.69 57.90,-9.60 57.69,-9.69 57.60,-9.90 57.69,-10.11 57.90,-10.20 58.11,-10.11 58.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0020" type="tree" color="46,125,50" fill="1" layer="3" shape="72.20,-9.90 72.11,-9.69 71.90,-9.60 71.69,-9.69 71.60,-9.90 71.69,-10.11 71.90,-10.20 72.11,-10.11 72.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0021" type="tree" color="46,125,50" fill="1" layer="3" shape="86.20,-9.90 86.11,-9.69 85.90,-9.60 85.69,-9.69 85.60,-9.90 85.69,-10.11 85.90,-10.20 86.11,-10.11 86.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0005" type="pole" color="90,90,100" fill="1" layer="4" shape="19.69,-9.40 19.65,-9.32 19.57,-9.28 19.48,-9.32 19.45,-9.40 19.48,-9.48 19.57,-9.52 19.65,-9.48 19.69,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0006" type="pole" color="90,90,100" fill="1" layer="4" shape="51.69,-9.40 51.65,-9.32 51.57,-9.28 51.48,-9.32 51.45,-9.40 51.48,-9.48 51.57,-9.52 51.65,-9.48 51.69,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0007" type="pole" color="90,90,100" fill="1" layer="4" shape="83.69,-9.40 83.65,-9.32 83.57,-9.28 83.48,-9.32 83.45,-9.40 83.48,-9.48 83.57,-9.52 83.65,-9.48 83.69,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0022" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,113.30 -9.69,113.51 -9.90,113.60 -10.11,113.51 -10.20,113.30 -10.11,113.09 -9.90,113.00 -9.69,113.09 -9.60,113.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0023" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,99.30 -9.69,99.51 -9.90,99.60 -10.11,99.51 -10.20,99.30 -10.11,99.09 -9.90,99.00 -9.69,99.09 -9.60,99.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0024" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,85.30 -9.69,85.51 -9.90,85.60 -10.11,85.51 -10.20,85.30 -10.11,85.09 -9.90,85.00 -9.69,85.09 -9.60,85.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0025" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,71.30 -9.69,71.51 -9.90,71.60 -10.11,71.51 -10.20,71.30 -10.11,71.09 -9.90,71.00 -9.69,71.09 -9.60,71.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0026" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,57.30 -9.69,57.51 -9.90,57.60 -10.11,57.51 -10.20,57.30 -10.11,57.09 -9.90,57.00 -9.69,57.09 -9.60,57.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0027" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,43.30 -9.69,43.51 -9.90,43.60 -10.11,43.51 -10.20,43.30 -10.11,43.09 -9.90,43.00 -9.69,43.09 -9.60,43.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0028" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,29.30 -9.69,29.51 -9.90,29.60 -10.11,29.51 -10.20,29.30 -10.11,29.09 -9.90,29.00 -9.69,29.09 -9.60,29.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0029" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,15.30 -9.69,15.51 -9.90,15.60 -10.11,15.51 -10.20,15.30 -10.11,15.09 -9.90,15.00 -9.69,15.09 -9.60,15.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0008" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,109.63 -9.32,109.72 -9.40,109.75 -9.48,109.72 -9.52,109.63 -9.48,109.55 -9.40,109.51 -9.32,109.55 -9.28,109.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0009" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,77.63 -9.32,77.72 -9.40,77.75 -9.48,77.72 -9.52,77.63 -9.48,77.55 -9.40,77.51 -9.32,77.55 -9.28,77.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0010" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,45.63 -9.32,45.72 -9.40,45.75 -9.48,45.72 -9.52,45.63 -9.48,45.55 -9.40,45.51 -9.32,45.55 -9.28,45.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0030" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,146.70 10.11,146.91 9.90,147.00 9.69,146.91 9.60,146.70 9.69,146.49 9.90,146.40 10.11,146.49 10.20,146.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0031" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,160.70 10.11,160.91 9.90,161.00 9.69,160.91 9.60,160.70 9.69,160.49 9.90,160.40 10.11,160.49 10.20,160.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0032" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,174.70 10.11,174.91 9.90,175.00 9.69,174.91 9.60,174.70 9.69,174.49 9.90,174.40 10.11,174.49 10.20,174.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0033" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,188.70 10.11,188.91 9.90,189.00 9.69,188.91 9.60,188.70 9.69,188.49 9.90,188.40 10.11,188.49 10.20,188.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0034" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,202.70 10.11,202.91 9.90,203.00 9.69,202.91 9.60,202.70 9.69,202.49 9.90,202.40 10.11,202.49 10.20,202.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0035" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,216.70 10.11,216.91 9.90,217.00 9.69,216.91 9.60,216.70 9.69,216.49 9.90,216.40 10.11,216.49 10.20,216.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0011" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,150.37 9.48,150.45 9.40,150.49 9.32,150.45 9.28,150.37 9.32,150.28 9.40,150.25 9.48,150.28 9.52,150.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0012" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,182.37 9.48,182.45 9.40,182.49 9.32,182.45 9.28,182.37 9.32,182.28 9.40,182.25 9.48,182.28 9.52,182.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0013" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,214.37 9.48,214.45 9.40,214.49 9.32,214.45 9.28,214.37 9.32,214.28 9.40,214.25 9.48,214.28 9.52,214.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0036" type="tree" color="46,125,50" fill="1" layer="3" shape="20.70,123.80 20.61,124.01 20.40,124.10 20.19,124.01 20.10,123.80 20.19,123.59 20.40,123.50 20.61,123.59 20.70,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0037" type="tree" color="46,125,50" fill="1" layer="3" shape="34.70,123.80 34.61,124.01 34.40,124.10 34.19,124.01 34.10,123.80 34.19,123.59 34.40,123.50 34.61,123.59 34.70,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0038" type="tree" color="46,125,50" fill="1" layer="3" shape="48.70,123.80 48.61,124.01 48.40,124.10 48.19,124.01 48.10,123.80 48.19,123.59 48.40,123.50 48.61,123.59 48.70,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0039" type="tree" color="46,125,50" fill="1" layer="3" shape="62.70,123.80 62.61,124.01 62.40,124.10 62.19,124.01 62.10,123.80 62.19,123.59 62.40,123.50 62.61,123.59 62.70,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0040" type="tree" color="46,125,50" fill="1" layer="3" shape="76.70,123.80 76.61,124.01 76.40,124.10 76.19,124.01 76.10,123.80 76.19,123.59 76.40,123.50 76.61,123.59 76.70,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0041" type="tree" color="46,125,50" fill="1" layer="3" shape="90.70,123.80 90.61,124.01 90.40,124.10 90.19,124.01 90.10,123.80 90.19,123.59 90.40,123.50 90.61,123.59 90.70,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0014" type="pole" color="90,90,100" fill="1" layer="4" shape="24.19,124.30 24.15,124.38 24.07,124.42 23.98,124.38 23.95,124.30 23.98,124.22 24.07,124.18 24.15,124.22 24.19,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0015" type="pole" color="90,90,100" fill="1" layer="4" shape="56.19,124.30 56.15,124.38 56.07,124.42 55.98,124.38 55.95,124.30 55.98,124.22 56.07,124.18 56.15,124.22 56.19,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0016" type="pole" color="90,90,100" fill="1" layer="4" shape="88.19,124.30 88.15,124.38 88.07,124.42 87.98,124.38 87.95,124.30 87.98,124.22 88.07,124.18 88.15,124.22 88.19,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0042" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,219.60 -9.69,219.81 -9.90,219.90 -10.11,219.81 -10.20,219.60 -10.11,219.39 -9.90,219.30 -9.69,219.39 -9.60,219.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0043" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,205.60 -9.69,205.81 -9.90,205.90 -10.11,205.81 -10.20,205.60 -10.11,205.39 -9.90,205.30 -9.69,205.39 -9.60,205.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0044" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,191.60 -9.69,191.81 -9.90,191.90 -10.11,191.81 -10.20,191.60 -10.11,191.39 -9.90,191.30 -9.69,191.39 -9.60,191.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0045" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,177.60 -9.69,177.81 -9.90,177.90 -10.11,177.81 -10.20,177.60 -10.11,177.39 -9.90,177.30 -9.69,177.39 -9.60,177.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0046" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,163.60 -9.69,163.81 -9.90,163.90 -10.11,163.81 -10.20,163.60 -10.11,163.39 -9.90,163.30 -9.69,163.39 -9.60,163.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0047" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,149.60 -9.69,149.81 -9.90,149.90 -10.11,149.81 -10.20,149.60 -10.11,149.39 -9.90,149.30 -9.69,149.39 -9.60,149.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0017" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,215.93 -9.32,216.02 -9.40,216.05 -9.48,216.02 -9.52,215.93 -9.48,215.85 -9.40,215.81 -9.32,215.85 -9.28,215.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0018" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,183.93 -9.32,184.02 -9.40,184.05 -9.48,184.02 -9.52,183.93 -9.48,183.85 -9.40,183.81 -9.32,183.85 -9.28,183.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0019" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,151.93 -9.32,152.02 -9.40,152.05 -9.48,152.02 -9.52,151.93 -9.48,151.85 -9.40,151.81 -9.32,151.85 -9.28,151.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0048" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,263.60 10.11,263.81 9.90,263.90 9.69,263.81 9.60,263.60 9.69,263.39 9.90,263.30 10.11,263.39 10.20,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0049" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,277.60 10.11,277.81 9.90,277.90 9.69,277.81 9.60,277.60 9.69,277.39 9.90,277.30 10.11,277.39 10.20,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0050" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,291.60 10.11,291.81 9.90,291.90 9.69,291.81 9.60,291.60 9.69,291.39 9.90,291.30 10.11,291.39 10.20,291.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0051" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,305.60 10.11,305.81 9.90,305.90 9.69,305.81 9.60,305.60 9.69,305.39 9.90,305.30 10.11,305.39 10.20,305.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0052" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,319.60 10.11,319.81 9.90,319.90 9.69,319.81 9.60,319.60 9.69,319.39 9.90,319.30 10.11,319.39 10.20,319.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0053" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,333.60 10.11,333.81 9.90,333.90 9.69,333.81 9.60,333.60 9.69,333.39 9.90,333.30 10.11,333.39 10.20,333.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0020" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,267.27 9.48,267.35 9.40,267.39 9.32,267.35 9.28,267.27 9.32,267.18 9.40,267.15 9.48,267.18 9.52,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0021" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,299.27 9.48,299.35 9.40,299.39 9.32,299.35 9.28,299.27 9.32,299.18 9.40,299.15 9.48,299.18 9.52,299.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0022" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,331.27 9.48,331.35 9.40,331.39 9.32,331.35 9.28,331.27 9.32,331.18 9.40,331.15 9.48,331.18 9.52,331.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0054" type="tree" color="46,125,50" fill="1" layer="3" shape="74.30,226.90 74.21,227.11 74.00,227.20 73.79,227.11 73.70,226.90 73.79,226.69 74.00,226.60 74.21,226.69 74.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0055" type="tree" color="46,125,50" fill="1" layer="3" shape="88.30,226.90 88.21,227.11 88.00,227.20 87.79,227.11 87.70,226.90 87.79,226.69 88.00,226.60 88.21,226.69 88.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0023" type="pole" color="90,90,100" fill="1" layer="4" shape="77.79,227.40 77.75,227.48 77.67,227.52 77.58,227.48 77.55,227.40 77.58,227.32 77.67,227.28 77.75,227.32 77.79,227.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0056" type="tree" color="46,125,50" fill="1" layer="3" shape="20.70,230.10 20.61,230.31 20.40,230.40 20.19,230.31 20.10,230.10 20.19,229.89 20.40,229.80 20.61,229.89 20.70,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0057" type="tree" color="46,125,50" fill="1" layer="3" shape="34.70,230.10 34.61,230.31 34.40,230.40 34.19,230.31 34.10,230.10 34.19,229.89 34.40,229.80 34.61,229.89 34.70,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0058" type="tree" color="46,125,50" fill="1" layer="3" shape="48.70,230.10 48.61,230.31 48.40,230.40 48.19,230.31 48.10,230.10 48.19,229.89 48.40,229.80 48.61,229.89 48.70,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0024" type="pole" color="90,90,100" fill="1" layer="4" shape="24.19,230.60 24.15,230.68 24.07,230.72 23.98,230.68 23.95,230.60 23.98,230.52 24.07,230.48 24.15,230.52 24.19,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0059" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,276.00 -12.89,276.21 -13.10,276.30 -13.31,276.21 -13.40,276.00 -13.31,275.79 -13.10,275.70 -12.89,275.79 -12.80,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0060" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,262.00 -12.89,262.21 -13.10,262.30 -13.31,262.21 -13.40,262.00 -13.31,261.79 -13.10,261.70 -12.89,261.79 -12.80,262.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0061" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,333.30 -9.69,333.51 -9.90,333.60 -10.11,333.51 -10.20,333.30 -10.11,333.09 -9.90,333.00 -9.69,333.09 -9.60,333.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0062" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,319.30 -9.69,319.51 -9.90,319.60 -10.11,319.51 -10.20,319.30 -10.11,319.09 -9.90,319.00 -9.69,319.09 -9.60,319.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0063" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,305.30 -9.69,305.51 -9.90,305.60 -10.11,305.51 -10.20,305.30 -10.11,305.09 -9.90,305.00 -9.69,305.09 -9.60,305.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0025" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,329.63 -9.32,329.72 -9.40,329.75 -9.48,329.72 -9.52,329.63 -9.48,329.55 -9.40,329.51 -9.32,329.55 -9.28,329.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0064" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,366.70 10.11,366.91 9.90,367.00 9.69,366.91 9.60,366.70 9.69,366.49 9.90,366.40 10.11,366.49 10.20,366.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0065" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,380.70 10.11,380.91 9.90,381.00 9.69,380.91 9.60,380.70 9.69,380.49 9.90,380.40 10.11,380.49 10.20,380.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0066" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,394.70 10.11,394.91 9.90,395.00 9.69,394.91 9.60,394.70 9.69,394.49 9.90,394.40 10.11,394.49 10.20,394.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0067" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,408.70 10.11,408.91 9.90,409.00 9.69,408.91 9.60,408.70 9.69,408.49 9.90,408.40 10.11,408.49 10.20,408.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0068" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,422.70 10.11,422.91 9.90,423.00 9.69,422.91 9.60,422.70 9.69,422.49 9.90,422.40 10.11,422.49 10.20,422.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0069" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,436.70 10.11,436.91 9.90,437.00 9.69,436.91 9.60,436.70 9.69,436.49 9.90,436.40 10.11,436.49 10.20,436.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0026" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,370.37 9.48,370.45 9.40,370.49 9.32,370.45 9.28,370.37 9.32,370.28 9.40,370.25 9.48,370.28 9.52,370.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0027" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,402.37 9.48,402.45 9.40,402.49 9.32,402.45 9.28,402.37 9.32,402.28 9.40,402.25 9.48,402.28 9.52,402.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0028" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,434.37 9.48,434.45 9.40,434.49 9.32,434.45 9.28,434.37 9.32,434.28 9.40,434.25 9.48,434.28 9.52,434.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0070" type="tree" color="46,125,50" fill="1" layer="3" shape="20.70,343.80 20.61,344.01 20.40,344.10 20.19,344.01 20.10,343.80 20.19,343.59 20.40,343.50 20.61,343.59 20.70,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0071" type="tree" color="46,125,50" fill="1" layer="3" shape="34.70,343.80 34.61,344.01 34.40,344.10 34.19,344.01 34.10,343.80 34.19,343.59 34.40,343.50 34.61,343.59 34.70,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0072" type="tree" color="46,125,50" fill="1" layer="3" shape="48.70,343.80 48.61,344.01 48.40,344.10 48.19,344.01 48.10,343.80 48.19,343.59 48.40,343.50 48.61,343.59 48.70,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0073" type="tree" color="46,125,50" fill="1" layer="3" shape="62.70,343.80 62.61,344.01 62.40,344.10 62.19,344.01 62.10,343.80 62.19,343.59 62.40,343.50 62.61,343.59 62.70,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0074" type="tree" color="46,125,50" fill="1" layer="3" shape="76.70,343.80 76.61,344.01 76.40,344.10 76.19,344.01 76.10,343.80 76.19,343.59 76.40,343.50 76.61,343.59 76.70,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0075" type="tree" color="46,125,50" fill="1" layer="3" shape="90.70,343.80 90.61,344.01 90.40,344.10 90.19,344.01 90.10,343.80 90.19,343.59 90.40,343.50 90.61,343.59 90.70,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0029" type="pole" color="90,90,100" fill="1" layer="4" shape="24.19,344.30 24.15,344.38 24.07,344.42 23.98,344.38 23.95,344.30 23.98,344.22 24.07,344.18 24.15,344.22 24.19,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0030" type="pole" color="90,90,100" fill="1" layer="4" shape="56.19,344.30 56.15,344.38 56.07,344.42 55.98,344.38 55.95,344.30 55.98,344.22 56.07,344.18 56.15,344.22 56.19,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0031" type="pole" color="90,90,100" fill="1" layer="4" shape="88.19,344.30 88.15,344.38 88.07,344.42 87.98,344.38 87.95,344.30 87.98,344.22 88.07,344.18 88.15,344.22 88.19,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0076" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,439.60 -9.69,439.81 -9.90,439.90 -10.11,439.81 -10.20,439.60 -10.11,439.39 -9.90,439.30 -9.69,439.39 -9.60,439.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0077" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,425.60 -9.69,425.81 -9.90,425.90 -10.11,425.81 -10.20,425.60 -10.11,425.39 -9.90,425.30 -9.69,425.39 -9.60,425.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0078" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,411.60 -9.69,411.81 -9.90,411.90 -10.11,411.81 -10.20,411.60 -10.11,411.39 -9.90,411.30 -9.69,411.39 -9.60,411.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0079" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,397.60 -9.69,397.81 -9.90,397.90 -10.11,397.81 -10.20,397.60 -10.11,397.39 -9.90,397.30 -9.69,397.39 -9.60,397.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0080" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,383.60 -9.69,383.81 -9.90,383.90 -10.11,383.81 -10.20,383.60 -10.11,383.39 -9.90,383.30 -9.69,383.39 -9.60,383.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0081" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,369.60 -9.69,369.81 -9.90,369.90 -10.11,369.81 -10.20,369.60 -10.11,369.39 -9.90,369.30 -9.69,369.39 -9.60,369.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0032" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,435.93 -9.32,436.02 -9.40,436.05 -9.48,436.02 -9.52,435.93 -9.48,435.85 -9.40,435.81 -9.32,435.85 -9.28,435.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0033" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,403.93 -9.32,404.02 -9.40,404.05 -9.48,404.02 -9.52,403.93 -9.48,403.85 -9.40,403.81 -9.32,403.85 -9.28,403.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0034" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,371.93 -9.32,372.02 -9.40,372.05 -9.48,372.02 -9.52,371.93 -9.48,371.85 -9.40,371.81 -9.32,371.85 -9.28,371.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0082" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,483.60 10.11,483.81 9.90,483.90 9.69,483.81 9.60,483.60 9.69,483.39 9.90,483.30 10.11,483.39 10.20,483.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0083" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,497.60 10.11,497.81 9.90,497.90 9.69,497.81 9.60,497.60 9.69,497.39 9.90,497.30 10.11,497.39 10.20,497.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0084" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,511.60 10.11,511.81 9.90,511.90 9.69,511.81 9.60,511.60 9.69,511.39 9.90,511.30 10.11,511.39 10.20,511.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0085" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,525.60 10.11,525.81 9.90,525.90 9.69,525.81 9.60,525.60 9.69,525.39 9.90,525.30 10.11,525.39 10.20,525.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0086" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,539.60 10.11,539.81 9.90,539.90 9.69,539.81 9.60,539.60 9.69,539.39 9.90,539.30 10.11,539.39 10.20,539.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0087" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,553.60 10.11,553.81 9.90,553.90 9.69,553.81 9.60,553.60 9.69,553.39 9.90,553.30 10.11,553.39 10.20,553.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0088" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,567.60 10.11,567.81 9.90,567.90 9.69,567.81 9.60,567.60 9.69,567.39 9.90,567.30 10.11,567.39 10.20,567.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0035" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,487.27 9.48,487.35 9.40,487.39 9.32,487.35 9.28,487.27 9.32,487.18 9.40,487.15 9.48,487.18 9.52,487.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0036" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,519.27 9.48,519.35 9.40,519.39 9.32,519.35 9.28,519.27 9.32,519.18 9.40,519.15 9.48,519.18 9.52,519.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0037" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,551.27 9.48,551.35 9.40,551.39 9.32,551.35 9.28,551.27 9.32,551.18 9.40,551.15 9.48,551.18 9.52,551.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0089" type="tree" color="46,125,50" fill="1" layer="3" shape="74.30,446.90 74.21,447.11 74.00,447.20 73.79,447.11 73.70,446.90 73.79,446.69 74.00,446.60 74.21,446.69 74.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0090" type="tree" color="46,125,50" fill="1" layer="3" shape="88.30,446.90 88.21,447.11 88.00,447.20 87.79,447.11 87.70,446.90 87.79,446.69 88.00,446.60 88.21,446.69 88.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0038" type="pole" color="90,90,100" fill="1" layer="4" shape="77.79,447.40 77.75,447.48 77.67,447.52 77.58,447.48 77.55,447.40 77.58,447.32 77.67,447.28 77.75,447.32 77.79,447.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0091" type="tree" color="46,125,50" fill="1" layer="3" shape="20.70,450.10 20.61,450.31 20.40,450.40 20.19,450.31 20.10,450.10 20.19,449.89 20.40,449.80 20.61,449.89 20.70,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0092" type="tree" color="46,125,50" fill="1" layer="3" shape="34.70,450.10 34.61,450.31 34.40,450.40 34.19,450.31 34.10,450.10 34.19,449.89 34.40,449.80 34.61,449.89 34.70,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0093" type="tree" color="46,125,50" fill="1" layer="3" shape="48.70,450.10 48.61,450.31 48.40,450.40 48.19,450.31 48.10,450.10 48.19,449.89 48.40,449.80 48.61,449.89 48.70,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0039" type="pole" color="90,90,100" fill="1" layer="4" shape="24.19,450.60 24.15,450.68 24.07,450.72 23.98,450.68 23.95,450.60 23.98,450.52 24.07,450.48 24.15,450.52 24.19,450.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0094" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,496.00 -12.89,496.21 -13.10,496.30 -13.31,496.21 -13.40,496.00 -13.31,495.79 -13.10,495.70 -12.89,495.79 -12.80,496.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0095" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,482.00 -12.89,482.21 -13.10,482.30 -13.31,482.21 -13.40,482.00 -13.31,481.79 -13.10,481.70 -12.89,481.79 -12.80,482.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0096" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,574.10 -9.69,574.31 -9.90,574.40 -10.11,574.31 -10.20,574.10 -10.11,573.89 -9.90,573.80 -9.69,573.89 -9.60,574.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0097" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,560.10 -9.69,560.31 -9.90,560.40 -10.11,560.31 -10.20,560.10 -10.11,559.89 -9.90,559.80 -9.69,559.89 -9.60,560.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0098" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,546.10 -9.69,546.31 -9.90,546.40 -10.11,546.31 -10.20,546.10 -10.11,545.89 -9.90,545.80 -9.69,545.89 -9.60,546.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0099" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,532.10 -9.69,532.31 -9.90,532.40 -10.11,532.31 -10.20,532.10 -10.11,531.89 -9.90,531.80 -9.69,531.89 -9.60,532.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0040" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,570.43 -9.32,570.52 -9.40,570.55 -9.48,570.52 -9.52,570.43 -9.48,570.35 -9.40,570.31 -9.32,570.35 -9.28,570.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0041" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,538.43 -9.32,538.52 -9.40,538.55 -9.48,538.52 -9.52,538.43 -9.48,538.35 -9.40,538.31 -9.32,538.35 -9.28,538.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0100" type="tree" color="46,125,50" fill="1" layer="3" shape="16.20,580.10 16.11,580.31 15.90,580.40 15.69,580.31 15.60,580.10 15.69,579.89 15.90,579.80 16.11,579.89 16.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0101" type="tree" color="46,125,50" fill="1" layer="3" shape="30.20,580.10 30.11,580.31 29.90,580.40 29.69,580.31 29.60,580.10 29.69,579.89 29.90,579.80 30.11,579.89 30.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0102" type="tree" color="46,125,50" fill="1" layer="3" shape="44.20,580.10 44.11,580.31 43.90,580.40 43.69,580.31 43.60,580.10 43.69,579.89 43.90,579.80 44.11,579.89 44.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0103" type="tree" color="46,125,50" fill="1" layer="3" shape="58.20,580.10 58.11,580.31 57.90,580.40 57.69,580.31 57.60,580.10 57.69,579.89 57.90,579.80 58.11,579.89 58.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0104" type="tree" color="46,125,50" fill="1" layer="3" shape="72.20,580.10 72.11,580.31 71.90,580.40 71.69,580.31 71.60,580.10 71.69,579.89 71.90,579.80 72.11,579.89 72.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0105" type="tree" color="46,125,50" fill="1" layer="3" shape="86.20,580.10 86.11,580.31 85.90,580.40 85.69,580.31 85.60,580.10 85.69,579.89 85.90,579.80 86.11,579.89 86.20,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0042" type="pole" color="90,90,100" fill="1" layer="4" shape="19.69,580.60 19.65,580.68 19.57,580.72 19.48,580.68 19.45,580.60 19.48,580.52 19.57,580.48 19.65,580.52 19.69,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0043" type="pole" color="90,90,100" fill="1" layer="4" shape="51.69,580.60 51.65,580.68 51.57,580.72 51.48,580.68 51.45,580.60 51.48,580.52 51.57,580.48 51.65,580.52 51.69,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0044" type="pole" color="90,90,100" fill="1" layer="4" shape="83.69,580.60 83.65,580.68 83.57,580.72 83.48,580.68 83.45,580.60 83.48,580.52 83.57,580.48 83.65,580.52 83.69,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0106" type="tree" color="46,125,50" fill="1" layer="3" shape="93.60,9.90 93.51,10.11 93.30,10.20 93.09,10.11 93.00,9.90 93.09,9.69 93.30,9.60 93.51,9.69 93.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0107" type="tree" color="46,125,50" fill="1" layer="3" shape="79.60,9.90 79.51,10.11 79.30,10.20 79.09,10.11 79.00,9.90 79.09,9.69 79.30,9.60 79.51,9.69 79.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0108" type="tree" color="46,125,50" fill="1" layer="3" shape="65.60,9.90 65.51,10.11 65.30,10.20 65.09,10.11 65.00,9.90 65.09,9.69 65.30,9.60 65.51,9.69 65.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0109" type="tree" color="46,125,50" fill="1" layer="3" shape="51.60,9.90 51.51,10.11 51.30,10.20 51.09,10.11 51.00,9.90 51.09,9.69 51.30,9.60 51.51,9.69 51.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0110" type="tree" color="46,125,50" fill="1" layer="3" shape="37.60,9.90 37.51,10.11 37.30,10.20 37.09,10.11 37.00,9.90 37.09,9.69 37.30,9.60 37.51,9.69 37.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0111" type="tree" color="46,125,50" fill="1" layer="3" shape="23.60,9.90 23.51,10.11 23.30,10.20 23.09,10.11 23.00,9.90 23.09,9.69 23.30,9.60 23.51,9.69 23.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0045" type="pole" color="90,90,100" fill="1" layer="4" shape="89.75,9.40 89.72,9.48 89.63,9.52 89.55,9.48 89.51,9.40 89.55,9.32 89.63,9.28 89.72,9.32 89.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0046" type="pole" color="90,90,100" fill="1" layer="4" shape="57.75,9.40 57.72,9.48 57.63,9.52 57.55,9.48 57.51,9.40 57.55,9.32 57.63,9.28 57.72,9.32 57.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0047" type="pole" color="90,90,100" fill="1" layer="4" shape="25.75,9.40 25.72,9.48 25.63,9.52 25.55,9.48 25.51,9.40 25.55,9.32 25.63,9.28 25.72,9.32 25.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0112" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,20.40 116.41,20.61 116.20,20.70 115.99,20.61 115.90,20.40 115.99,20.19 116.20,20.10 116.41,20.19 116.50,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0113" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,34.40 116.41,34.61 116.20,34.70 115.99,34.61 115.90,34.40 115.99,34.19 116.20,34.10 116.41,34.19 116.50,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0114" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,48.40 116.41,48.61 116.20,48.70 115.99,48.61 115.90,48.40 115.99,48.19 116.20,48.10 116.41,48.19 116.50,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0115" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,62.40 116.41,62.61 116.20,62.70 115.99,62.61 115.90,62.40 115.99,62.19 116.20,62.10 116.41,62.19 116.50,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0116" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,76.40 116.41,76.61 116.20,76.70 115.99,76.61 115.90,76.40 115.99,76.19 116.20,76.10 116.41,76.19 116.50,76.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0117" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,90.40 116.41,90.61 116.20,90.70 115.99,90.61 115.90,90.40 115.99,90.19 116.20,90.10 116.41,90.19 116.50,90.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0118" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,104.40 116.41,104.61 116.20,104.70 115.99,104.61 115.90,104.40 115.99,104.19 116.20,104.10 116.41,104.19 116.50,104.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0048" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,24.07 115.78,24.15 115.70,24.19 115.62,24.15 115.58,24.07 115.62,23.98 115.70,23.95 115.78,23.98 115.82,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0049" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,56.07 115.78,56.15 115.70,56.19 115.62,56.15 115.58,56.07 115.62,55.98 115.70,55.95 115.78,55.98 115.82,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0050" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,88.07 115.78,88.15 115.70,88.19 115.62,88.15 115.58,88.07 115.62,87.98 115.70,87.95 115.78,87.98 115.82,88.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0119" type="tree" color="46,125,50" fill="1" layer="3" shape="184.30,-13.10 184.21,-12.89 184.00,-12.80 183.79,-12.89 183.70,-13.10 183.79,-13.31 184.00,-13.40 184.21,-13.31 184.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0120" type="tree" color="46,125,50" fill="1" layer="3" shape="198.30,-13.10 198.21,-12.89 198.00,-12.80 197.79,-12.89 197.70,-13.10 197.79,-13.31 198.00,-13.40 198.21,-13.31 198.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0121" type="tree" color="46,125,50" fill="1" layer="3" shape="127.00,-9.90 126.91,-9.69 126.70,-9.60 126.49,-9.69 126.40,-9.90 126.49,-10.11 126.70,-10.20 126.91,-10.11 127.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0122" type="tree" color="46,125,50" fill="1" layer="3" shape="141.00,-9.90 140.91,-9.69 140.70,-9.60 140.49,-9.69 140.40,-9.90 140.49,-10.11 140.70,-10.20 140.91,-10.11 141.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0123" type="tree" color="46,125,50" fill="1" layer="3" shape="155.00,-9.90 154.91,-9.69 154.70,-9.60 154.49,-9.69 154.40,-9.90 154.49,-10.11 154.70,-10.20 154.91,-10.11 155.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0051" type="pole" color="90,90,100" fill="1" layer="4" shape="130.49,-9.40 130.45,-9.32 130.37,-9.28 130.28,-9.32 130.25,-9.40 130.28,-9.48 130.37,-9.52 130.45,-9.48 130.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0124" type="tree" color="46,125,50" fill="1" layer="3" shape="93.10,136.20 93.01,136.41 92.80,136.50 92.59,136.41 92.50,136.20 92.59,135.99 92.80,135.90 93.01,135.99 93.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0125" type="tree" color="46,125,50" fill="1" layer="3" shape="79.10,136.20 79.01,136.41 78.80,136.50 78.59,136.41 78.50,136.20 78.59,135.99 78.80,135.90 79.01,135.99 79.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0126" type="tree" color="46,125,50" fill="1" layer="3" shape="65.10,136.20 65.01,136.41 64.80,136.50 64.59,136.41 64.50,136.20 64.59,135.99 64.80,135.90 65.01,135.99 65.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0127" type="tree" color="46,125,50" fill="1" layer="3" shape="51.10,136.20 51.01,136.41 50.80,136.50 50.59,136.41 50.50,136.20 50.59,135.99 50.80,135.90 51.01,135.99 51.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0128" type="tree" color="46,125,50" fill="1" layer="3" shape="37.10,136.20 37.01,136.41 36.80,136.50 36.59,136.41 36.50,136.20 36.59,135.99 36.80,135.90 37.01,135.99 37.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0129" type="tree" color="46,125,50" fill="1" layer="3" shape="23.10,136.20 23.01,136.41 22.80,136.50 22.59,136.41 22.50,136.20 22.59,135.99 22.80,135.90 23.01,135.99 23.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0052" type="pole" color="90,90,100" fill="1" layer="4" shape="89.25,135.70 89.22,135.78 89.13,135.82 89.05,135.78 89.01,135.70 89.05,135.62 89.13,135.58 89.22,135.62 89.25,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0053" type="pole" color="90,90,100" fill="1" layer="4" shape="57.25,135.70 57.22,135.78 57.13,135.82 57.05,135.78 57.01,135.70 57.05,135.62 57.13,135.58 57.22,135.62 57.25,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0054" type="pole" color="90,90,100" fill="1" layer="4" shape="25.25,135.70 25.22,135.78 25.13,135.82 25.05,135.78 25.01,135.70 25.05,135.62 25.13,135.58 25.22,135.62 25.25,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0130" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,112.80 104.01,113.01 103.80,113.10 103.59,113.01 103.50,112.80 103.59,112.59 103.80,112.50 104.01,112.59 104.10,112.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0131" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,98.80 104.01,99.01 103.80,99.10 103.59,99.01 103.50,98.80 103.59,98.59 103.80,98.50 104.01,98.59 104.10,98.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0132" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,84.80 104.01,85.01 103.80,85.10 103.59,85.01 103.50,84.80 103.59,84.59 103.80,84.50 104.01,84.59 104.10,84.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0133" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,70.80 104.01,71.01 103.80,71.10 103.59,71.01 103.50,70.80 103.59,70.59 103.80,70.50 104.01,70.59 104.10,70.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0134" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,56.80 104.01,57.01 103.80,57.10 103.59,57.01 103.50,56.80 103.59,56.59 103.80,56.50 104.01,56.59 104.10,56.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0135" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,42.80 104.01,43.01 103.80,43.10 103.59,43.01 103.50,42.80 103.59,42.59 103.80,42.50 104.01,42.59 104.10,42.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0136" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,28.80 104.01,29.01 103.80,29.10 103.59,29.01 103.50,28.80 103.59,28.59 103.80,28.50 104.01,28.59 104.10,28.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0055" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,109.13 104.38,109.22 104.30,109.25 104.22,109.22 104.18,109.13 104.22,109.05 104.30,109.01 104.38,109.05 104.42,109.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0056" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,77.13 104.38,77.22 104.30,77.25 104.22,77.22 104.18,77.13 104.22,77.05 104.30,77.01 104.38,77.05 104.42,77.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0057" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,45.13 104.38,45.22 104.30,45.25 104.22,45.22 104.18,45.13 104.22,45.05 104.30,45.01 104.38,45.05 104.42,45.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0137" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,147.20 116.41,147.41 116.20,147.50 115.99,147.41 115.90,147.20 115.99,146.99 116.20,146.90 116.41,146.99 116.50,147.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0138" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,161.20 116.41,161.41 116.20,161.50 115.99,161.41 115.90,161.20 115.99,160.99 116.20,160.90 116.41,160.99 116.50,161.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0139" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,175.20 116.41,175.41 116.20,175.50 115.99,175.41 115.90,175.20 115.99,174.99 116.20,174.90 116.41,174.99 116.50,175.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0140" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,189.20 116.41,189.41 116.20,189.50 115.99,189.41 115.90,189.20 115.99,188.99 116.20,188.90 116.41,188.99 116.50,189.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0141" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,203.20 116.41,203.41 116.20,203.50 115.99,203.41 115.90,203.20 115.99,202.99 116.20,202.90 116.41,202.99 116.50,203.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0142" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,217.20 116.41,217.41 116.20,217.50 115.99,217.41 115.90,217.20 115.99,216.99 116.20,216.90 116.41,216.99 116.50,217.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0058" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,150.87 115.78,150.95 115.70,150.99 115.62,150.95 115.58,150.87 115.62,150.78 115.70,150.75 115.78,150.78 115.82,150.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0059" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,182.87 115.78,182.95 115.70,182.99 115.62,182.95 115.58,182.87 115.62,182.78 115.70,182.75 115.78,182.78 115.82,182.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0060" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,214.87 115.78,214.95 115.70,214.99 115.62,214.95 115.58,214.87 115.62,214.78 115.70,214.75 115.78,214.78 115.82,214.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0143" type="tree" color="46,125,50" fill="1" layer="3" shape="127.50,123.80 127.41,124.01 127.20,124.10 126.99,124.01 126.90,123.80 126.99,123.59 127.20,123.50 127.41,123.59 127.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0144" type="tree" color="46,125,50" fill="1" layer="3" shape="141.50,123.80 141.41,124.01 141.20,124.10 140.99,124.01 140.90,123.80 140.99,123.59 141.20,123.50 141.41,123.59 141.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0145" type="tree" color="46,125,50" fill="1" layer="3" shape="155.50,123.80 155.41,124.01 155.20,124.10 154.99,124.01 154.90,123.80 154.99,123.59 155.20,123.50 155.41,123.59 155.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0146" type="tree" color="46,125,50" fill="1" layer="3" shape="169.50,123.80 169.41,124.01 169.20,124.10 168.99,124.01 168.90,123.80 168.99,123.59 169.20,123.50 169.41,123.59 169.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0147" type="tree" color="46,125,50" fill="1" layer="3" shape="183.50,123.80 183.41,124.01 183.20,124.10 182.99,124.01 182.90,123.80 182.99,123.59 183.20,123.50 183.41,123.59 183.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0148" type="tree" color="46,125,50" fill="1" layer="3" shape="197.50,123.80 197.41,124.01 197.20,124.10 196.99,124.01 196.90,123.80 196.99,123.59 197.20,123.50 197.41,123.59 197.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0061" type="pole" color="90,90,100" fill="1" layer="4" shape="130.99,124.30 130.95,124.38 130.87,124.42 130.78,124.38 130.75,124.30 130.78,124.22 130.87,124.18 130.95,124.22 130.99,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0062" type="pole" color="90,90,100" fill="1" layer="4" shape="162.99,124.30 162.95,124.38 162.87,124.42 162.78,124.38 162.75,124.30 162.78,124.22 162.87,124.18 162.95,124.22 162.99,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0063" type="pole" color="90,90,100" fill="1" layer="4" shape="194.99,124.30 194.95,124.38 194.87,124.42 194.78,124.38 194.75,124.30 194.78,124.22 194.87,124.18 194.95,124.22 194.99,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0149" type="tree" color="46,125,50" fill="1" layer="3" shape="36.30,253.10 36.21,253.31 36.00,253.40 35.79,253.31 35.70,253.10 35.79,252.89 36.00,252.80 36.21,252.89 36.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0150" type="tree" color="46,125,50" fill="1" layer="3" shape="22.30,253.10 22.21,253.31 22.00,253.40 21.79,253.31 21.70,253.10 21.79,252.89 22.00,252.80 22.21,252.89 22.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0151" type="tree" color="46,125,50" fill="1" layer="3" shape="93.60,249.90 93.51,250.11 93.30,250.20 93.09,250.11 93.00,249.90 93.09,249.69 93.30,249.60 93.51,249.69 93.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0152" type="tree" color="46,125,50" fill="1" layer="3" shape="79.60,249.90 79.51,250.11 79.30,250.20 79.09,250.11 79.00,249.90 79.09,249.69 79.30,249.60 79.51,249.69 79.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0153" type="tree" color="46,125,50" fill="1" layer="3" shape="65.60,249.90 65.51,250.11 65.30,250.20 65.09,250.11 65.00,249.90 65.09,249.69 65.30,249.60 65.51,249.69 65.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0064" type="pole" color="90,90,100" fill="1" layer="4" shape="89.75,249.40 89.72,249.48 89.63,249.52 89.55,249.48 89.51,249.40 89.55,249.32 89.63,249.28 89.72,249.32 89.75,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0154" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,216.40 104.01,216.61 103.80,216.70 103.59,216.61 103.50,216.40 103.59,216.19 103.80,216.10 104.01,216.19 104.10,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0155" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,202.40 104.01,202.61 103.80,202.70 103.59,202.61 103.50,202.40 103.59,202.19 103.80,202.10 104.01,202.19 104.10,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0156" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,188.40 104.01,188.61 103.80,188.70 103.59,188.61 103.50,188.40 103.59,188.19 103.80,188.10 104.01,188.19 104.10,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0157" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,174.40 104.01,174.61 103.80,174.70 103.59,174.61 103.50,174.40 103.59,174.19 103.80,174.10 104.01,174.19 104.10,174.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0158" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,160.40 104.01,160.61 103.80,160.70 103.59,160.61 103.50,160.40 103.59,160.19 103.80,160.10 104.01,160.19 104.10,160.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0159" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,146.40 104.01,146.61 103.80,146.70 103.59,146.61 103.50,146.40 103.59,146.19 103.80,146.10 104.01,146.19 104.10,146.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0065" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,212.73 104.38,212.82 104.30,212.85 104.22,212.82 104.18,212.73 104.22,212.65 104.30,212.61 104.38,212.65 104.42,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0066" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,180.73 104.38,180.82 104.30,180.85 104.22,180.82 104.18,180.73 104.22,180.65 104.30,180.61 104.38,180.65 104.42,180.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0067" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,148.73 104.38,148.82 104.30,148.85 104.22,148.82 104.18,148.73 104.22,148.65 104.30,148.61 104.38,148.65 104.42,148.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0160" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,263.60 116.41,263.81 116.20,263.90 115.99,263.81 115.90,263.60 115.99,263.39 116.20,263.30 116.41,263.39 116.50,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0161" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,277.60 116.41,277.81 116.20,277.90 115.99,277.81 115.90,277.60 115.99,277.39 116.20,277.30 116.41,277.39 116.50,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0162" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,291.60 116.41,291.81 116.20,291.90 115.99,291.81 115.90,291.60 115.99,291.39 116.20,291.30 116.41,291.39 116.50,291.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0163" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,305.60 116.41,305.81 116.20,305.90 115.99,305.81 115.90,305.60 115.99,305.39 116.20,305.30 116.41,305.39 116.50,305.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0164" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,319.60 116.41,319.81 116.20,319.90 115.99,319.81 115.90,319.60 115.99,319.39 116.20,319.30 116.41,319.39 116.50,319.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0165" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,333.60 116.41,333.81 116.20,333.90 115.99,333.81 115.90,333.60 115.99,333.39 116.20,333.30 116.41,333.39 116.50,333.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0068" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,267.27 115.78,267.35 115.70,267.39 115.62,267.35 115.58,267.27 115.62,267.18 115.70,267.15 115.78,267.18 115.82,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0069" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,299.27 115.78,299.35 115.70,299.39 115.62,299.35 115.58,299.27 115.62,299.18 115.70,299.15 115.78,299.18 115.82,299.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0070" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,331.27 115.78,331.35 115.70,331.39 115.62,331.35 115.58,331.27 115.62,331.18 115.70,331.15 115.78,331.18 115.82,331.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0166" type="tree" color="46,125,50" fill="1" layer="3" shape="184.30,226.90 184.21,227.11 184.00,227.20 183.79,227.11 183.70,226.90 183.79,226.69 184.00,226.60 184.21,226.69 184.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0167" type="tree" color="46,125,50" fill="1" layer="3" shape="198.30,226.90 198.21,227.11 198.00,227.20 197.79,227.11 197.70,226.90 197.79,226.69 198.00,226.60 198.21,226.69 198.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0168" type="tree" color="46,125,50" fill="1" layer="3" shape="127.00,230.10 126.91,230.31 126.70,230.40 126.49,230.31 126.40,230.10 126.49,229.89 126.70,229.80 126.91,229.89 127.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0169" type="tree" color="46,125,50" fill="1" layer="3" shape="141.00,230.10 140.91,230.31 140.70,230.40 140.49,230.31 140.40,230.10 140.49,229.89 140.70,229.80 140.91,229.89 141.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0170" type="tree" color="46,125,50" fill="1" layer="3" shape="155.00,230.10 154.91,230.31 154.70,230.40 154.49,230.31 154.40,230.10 154.49,229.89 154.70,229.80 154.91,229.89 155.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0071" type="pole" color="90,90,100" fill="1" layer="4" shape="130.49,230.60 130.45,230.68 130.37,230.72 130.28,230.68 130.25,230.60 130.28,230.52 130.37,230.48 130.45,230.52 130.49,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0171" type="tree" color="46,125,50" fill="1" layer="3" shape="93.10,356.20 93.01,356.41 92.80,356.50 92.59,356.41 92.50,356.20 92.59,355.99 92.80,355.90 93.01,355.99 93.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0172" type="tree" color="46,125,50" fill="1" layer="3" shape="79.10,356.20 79.01,356.41 78.80,356.50 78.59,356.41 78.50,356.20 78.59,355.99 78.80,355.90 79.01,355.99 79.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0173" type="tree" color="46,125,50" fill="1" layer="3" shape="65.10,356.20 65.01,356.41 64.80,356.50 64.59,356.41 64.50,356.20 64.59,355.99 64.80,355.90 65.01,355.99 65.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0174" type="tree" color="46,125,50" fill="1" layer="3" shape="51.10,356.20 51.01,356.41 50.80,356.50 50.59,356.41 50.50,356.20 50.59,355.99 50.80,355.90 51.01,355.99 51.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0175" type="tree" color="46,125,50" fill="1" layer="3" shape="37.10,356.20 37.01,356.41 36.80,356.50 36.59,356.41 36.50,356.20 36.59,355.99 36.80,355.90 37.01,355.99 37.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0176" type="tree" color="46,125,50" fill="1" layer="3" shape="23.10,356.20 23.01,356.41 22.80,356.50 22.59,356.41 22.50,356.20 22.59,355.99 22.80,355.90 23.01,355.99 23.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0072" type="pole" color="90,90,100" fill="1" layer="4" shape="89.25,355.70 89.22,355.78 89.13,355.82 89.05,355.78 89.01,355.70 89.05,355.62 89.13,355.58 89.22,355.62 89.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0073" type="pole" color="90,90,100" fill="1" layer="4" shape="57.25,355.70 57.22,355.78 57.13,355.82 57.05,355.78 57.01,355.70 57.05,355.62 57.13,355.58 57.22,355.62 57.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0074" type="pole" color="90,90,100" fill="1" layer="4" shape="25.25,355.70 25.22,355.78 25.13,355.82 25.05,355.78 25.01,355.70 25.05,355.62 25.13,355.58 25.22,355.62 25.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0177" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,332.80 104.01,333.01 103.80,333.10 103.59,333.01 103.50,332.80 103.59,332.59 103.80,332.50 104.01,332.59 104.10,332.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0178" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,318.80 104.01,319.01 103.80,319.10 103.59,319.01 103.50,318.80 103.59,318.59 103.80,318.50 104.01,318.59 104.10,318.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0179" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,304.80 104.01,305.01 103.80,305.10 103.59,305.01 103.50,304.80 103.59,304.59 103.80,304.50 104.01,304.59 104.10,304.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0180" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,290.80 104.01,291.01 103.80,291.10 103.59,291.01 103.50,290.80 103.59,290.59 103.80,290.50 104.01,290.59 104.10,290.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0181" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,276.80 104.01,277.01 103.80,277.10 103.59,277.01 103.50,276.80 103.59,276.59 103.80,276.50 104.01,276.59 104.10,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0182" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,262.80 104.01,263.01 103.80,263.10 103.59,263.01 103.50,262.80 103.59,262.59 103.80,262.50 104.01,262.59 104.10,262.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0075" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,329.13 104.38,329.22 104.30,329.25 104.22,329.22 104.18,329.13 104.22,329.05 104.30,329.01 104.38,329.05 104.42,329.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0076" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,297.13 104.38,297.22 104.30,297.25 104.22,297.22 104.18,297.13 104.22,297.05 104.30,297.01 104.38,297.05 104.42,297.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0077" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,265.13 104.38,265.22 104.30,265.25 104.22,265.22 104.18,265.13 104.22,265.05 104.30,265.01 104.38,265.05 104.42,265.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0183" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,367.20 116.41,367.41 116.20,367.50 115.99,367.41 115.90,367.20 115.99,366.99 116.20,366.90 116.41,366.99 116.50,367.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0184" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,381.20 116.41,381.41 116.20,381.50 115.99,381.41 115.90,381.20 115.99,380.99 116.20,380.90 116.41,380.99 116.50,381.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0185" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,395.20 116.41,395.41 116.20,395.50 115.99,395.41 115.90,395.20 115.99,394.99 116.20,394.90 116.41,394.99 116.50,395.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0186" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,409.20 116.41,409.41 116.20,409.50 115.99,409.41 115.90,409.20 115.99,408.99 116.20,408.90 116.41,408.99 116.50,409.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0187" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,423.20 116.41,423.41 116.20,423.50 115.99,423.41 115.90,423.20 115.99,422.99 116.20,422.90 116.41,422.99 116.50,423.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0188" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,437.20 116.41,437.41 116.20,437.50 115.99,437.41 115.90,437.20 115.99,436.99 116.20,436.90 116.41,436.99 116.50,437.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0078" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,370.87 115.78,370.95 115.70,370.99 115.62,370.95 115.58,370.87 115.62,370.78 115.70,370.75 115.78,370.78 115.82,370.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0079" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,402.87 115.78,402.95 115.70,402.99 115.62,402.95 115.58,402.87 115.62,402.78 115.70,402.75 115.78,402.78 115.82,402.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0080" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,434.87 115.78,434.95 115.70,434.99 115.62,434.95 115.58,434.87 115.62,434.78 115.70,434.75 115.78,434.78 115.82,434.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0189" type="tree" color="46,125,50" fill="1" layer="3" shape="127.50,343.80 127.41,344.01 127.20,344.10 126.99,344.01 126.90,343.80 126.99,343.59 127.20,343.50 127.41,343.59 127.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0190" type="tree" color="46,125,50" fill="1" layer="3" shape="141.50,343.80 141.41,344.01 141.20,344.10 140.99,344.01 140.90,343.80 140.99,343.59 141.20,343.50 141.41,343.59 141.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0191" type="tree" color="46,125,50" fill="1" layer="3" shape="155.50,343.80 155.41,344.01 155.20,344.10 154.99,344.01 154.90,343.80 154.99,343.59 155.20,343.50 155.41,343.59 155.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0192" type="tree" color="46,125,50" fill="1" layer="3" shape="169.50,343.80 169.41,344.01 169.20,344.10 168.99,344.01 168.90,343.80 168.99,343.59 169.20,343.50 169.41,343.59 169.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0193" type="tree" color="46,125,50" fill="1" layer="3" shape="183.50,343.80 183.41,344.01 183.20,344.10 182.99,344.01 182.90,343.80 182.99,343.59 183.20,343.50 183.41,343.59 183.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0194" type="tree" color="46,125,50" fill="1" layer="3" shape="197.50,343.80 197.41,344.01 197.20,344.10 196.99,344.01 196.90,343.80 196.99,343.59 197.20,343.50 197.41,343.59 197.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0081" type="pole" color="90,90,100" fill="1" layer="4" shape="130.99,344.30 130.95,344.38 130.87,344.42 130.78,344.38 130.75,344.30 130.78,344.22 130.87,344.18 130.95,344.22 130.99,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0082" type="pole" color="90,90,100" fill="1" layer="4" shape="162.99,344.30 162.95,344.38 162.87,344.42 162.78,344.38 162.75,344.30 162.78,344.22 162.87,344.18 162.95,344.22 162.99,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0083" type="pole" color="90,90,100" fill="1" layer="4" shape="194.99,344.30 194.95,344.38 194.87,344.42 194.78,344.38 194.75,344.30 194.78,344.22 194.87,344.18 194.95,344.22 194.99,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0195" type="tree" color="46,125,50" fill="1" layer="3" shape="36.30,473.10 36.21,473.31 36.00,473.40 35.79,473.31 35.70,473.10 35.79,472.89 36.00,472.80 36.21,472.89 36.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0196" type="tree" color="46,125,50" fill="1" layer="3" shape="22.30,473.10 22.21,473.31 22.00,473.40 21.79,473.31 21.70,473.10 21.79,472.89 22.00,472.80 22.21,472.89 22.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0197" type="tree" color="46,125,50" fill="1" layer="3" shape="93.60,469.90 93.51,470.11 93.30,470.20 93.09,470.11 93.00,469.90 93.09,469.69 93.30,469.60 93.51,469.69 93.60,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0198" type="tree" color="46,125,50" fill="1" layer="3" shape="79.60,469.90 79.51,470.11 79.30,470.20 79.09,470.11 79.00,469.90 79.09,469.69 79.30,469.60 79.51,469.69 79.60,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0199" type="tree" color="46,125,50" fill="1" layer="3" shape="65.60,469.90 65.51,470.11 65.30,470.20 65.09,470.11 65.00,469.90 65.09,469.69 65.30,469.60 65.51,469.69 65.60,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0084" type="pole" color="90,90,100" fill="1" layer="4" shape="89.75,469.40 89.72,469.48 89.63,469.52 89.55,469.48 89.51,469.40 89.55,469.32 89.63,469.28 89.72,469.32 89.75,469.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0200" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,436.40 104.01,436.61 103.80,436.70 103.59,436.61 103.50,436.40 103.59,436.19 103.80,436.10 104.01,436.19 104.10,436.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0201" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,422.40 104.01,422.61 103.80,422.70 103.59,422.61 103.50,422.40 103.59,422.19 103.80,422.10 104.01,422.19 104.10,422.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0202" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,408.40 104.01,408.61 103.80,408.70 103.59,408.61 103.50,408.40 103.59,408.19 103.80,408.10 104.01,408.19 104.10,408.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0203" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,394.40 104.01,394.61 103.80,394.70 103.59,394.61 103.50,394.40 103.59,394.19 103.80,394.10 104.01,394.19 104.10,394.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0204" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,380.40 104.01,380.61 103.80,380.70 103.59,380.61 103.50,380.40 103.59,380.19 103.80,380.10 104.01,380.19 104.10,380.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0205" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,366.40 104.01,366.61 103.80,366.70 103.59,366.61 103.50,366.40 103.59,366.19 103.80,366.10 104.01,366.19 104.10,366.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0085" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,432.73 104.38,432.82 104.30,432.85 104.22,432.82 104.18,432.73 104.22,432.65 104.30,432.61 104.38,432.65 104.42,432.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0086" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,400.73 104.38,400.82 104.30,400.85 104.22,400.82 104.18,400.73 104.22,400.65 104.30,400.61 104.38,400.65 104.42,400.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0087" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,368.73 104.38,368.82 104.30,368.85 104.22,368.82 104.18,368.73 104.22,368.65 104.30,368.61 104.38,368.65 104.42,368.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0206" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,483.60 116.41,483.81 116.20,483.90 115.99,483.81 115.90,483.60 115.99,483.39 116.20,483.30 116.41,483.39 116.50,483.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0207" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,497.60 116.41,497.81 116.20,497.90 115.99,497.81 115.90,497.60 115.99,497.39 116.20,497.30 116.41,497.39 116.50,497.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0208" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,511.60 116.41,511.81 116.20,511.90 115.99,511.81 115.90,511.60 115.99,511.39 116.20,511.30 116.41,511.39 116.50,511.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0209" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,525.60 116.41,525.81 116.20,525.90 115.99,525.81 115.90,525.60 115.99,525.39 116.20,525.30 116.41,525.39 116.50,525.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0210" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,539.60 116.41,539.81 116.20,539.90 115.99,539.81 115.90,539.60 115.99,539.39 116.20,539.30 116.41,539.39 116.50,539.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0211" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,553.60 116.41,553.81 116.20,553.90 115.99,553.81 115.90,553.60 115.99,553.39 116.20,553.30 116.41,553.39 116.50,553.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0212" type="tree" color="46,125,50" fill="1" layer="3" shape="116.50,567.60 116.41,567.81 116.20,567.90 115.99,567.81 115.90,567.60 115.99,567.39 116.20,567.30 116.41,567.39 116.50,567.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0088" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,487.27 115.78,487.35 115.70,487.39 115.62,487.35 115.58,487.27 115.62,487.18 115.70,487.15 115.78,487.18 115.82,487.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0089" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,519.27 115.78,519.35 115.70,519.39 115.62,519.35 115.58,519.27 115.62,519.18 115.70,519.15 115.78,519.18 115.82,519.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0090" type="pole" color="90,90,100" fill="1" layer="4" shape="115.82,551.27 115.78,551.35 115.70,551.39 115.62,551.35 115.58,551.27 115.62,551.18 115.70,551.15 115.78,551.18 115.82,551.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0213" type="tree" color="46,125,50" fill="1" layer="3" shape="184.30,446.90 184.21,447.11 184.00,447.20 183.79,447.11 183.70,446.90 183.79,446.69 184.00,446.60 184.21,446.69 184.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0214" type="tree" color="46,125,50" fill="1" layer="3" shape="198.30,446.90 198.21,447.11 198.00,447.20 197.79,447.11 197.70,446.90 197.79,446.69 198.00,446.60 198.21,446.69 198.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0215" type="tree" color="46,125,50" fill="1" layer="3" shape="127.00,450.10 126.91,450.31 126.70,450.40 126.49,450.31 126.40,450.10 126.49,449.89 126.70,449.80 126.91,449.89 127.00,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0216" type="tree" color="46,125,50" fill="1" layer="3" shape="141.00,450.10 140.91,450.31 140.70,450.40 140.49,450.31 140.40,450.10 140.49,449.89 140.70,449.80 140.91,449.89 141.00,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0217" type="tree" color="46,125,50" fill="1" layer="3" shape="155.00,450.10 154.91,450.31 154.70,450.40 154.49,450.31 154.40,450.10 154.49,449.89 154.70,449.80 154.91,449.89 155.00,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0091" type="pole" color="90,90,100" fill="1" layer="4" shape="130.49,450.60 130.45,450.68 130.37,450.72 130.28,450.68 130.25,450.60 130.28,450.52 130.37,450.48 130.45,450.52 130.49,450.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0218" type="tree" color="46,125,50" fill="1" layer="3" shape="93.60,599.90 93.51,600.11 93.30,600.20 93.09,600.11 93.00,599.90 93.09,599.69 93.30,599.60 93.51,599.69 93.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0219" type="tree" color="46,125,50" fill="1" layer="3" shape="79.60,599.90 79.51,600.11 79.30,600.20 79.09,600.11 79.00,599.90 79.09,599.69 79.30,599.60 79.51,599.69 79.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0220" type="tree" color="46,125,50" fill="1" layer="3" shape="65.60,599.90 65.51,600.11 65.30,600.20 65.09,600.11 65.00,599.90 65.09,599.69 65.30,599.60 65.51,599.69 65.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0221" type="tree" color="46,125,50" fill="1" layer="3" shape="51.60,599.90 51.51,600.11 51.30,600.20 51.09,600.11 51.00,599.90 51.09,599.69 51.30,599.60 51.51,599.69 51.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0222" type="tree" color="46,125,50" fill="1" layer="3" shape="37.60,599.90 37.51,600.11 37.30,600.20 37.09,600.11 37.00,599.90 37.09,599.69 37.30,599.60 37.51,599.69 37.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0223" type="tree" color="46,125,50" fill="1" layer="3" shape="23.60,599.90 23.51,600.11 23.30,600.20 23.09,600.11 23.00,599.90 23.09,599.69 23.30,599.60 23.51,599.69 23.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0092" type="pole" color="90,90,100" fill="1" layer="4" shape="89.75,599.40 89.72,599.48 89.63,599.52 89.55,599.48 89.51,599.40 89.55,599.32 89.63,599.28 89.72,599.32 89.75,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0093" type="pole" color="90,90,100" fill="1" layer="4" shape="57.75,599.40 57.72,599.48 57.63,599.52 57.55,599.48 57.51,599.40 57.55,599.32 57.63,599.28 57.72,599.32 57.75,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0094" type="pole" color="90,90,100" fill="1" layer="4" shape="25.75,599.40 25.72,599.48 25.63,599.52 25.55,599.48 25.51,599.40 25.55,599.32 25.63,599.28 25.72,599.32 25.75,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0224" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,569.60 104.01,569.81 103.80,569.90 103.59,569.81 103.50,569.60 103.59,569.39 103.80,569.30 104.01,569.39 104.10,569.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0225" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,555.60 104.01,555.81 103.80,555.90 103.59,555.81 103.50,555.60 103.59,555.39 103.80,555.30 104.01,555.39 104.10,555.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0226" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,541.60 104.01,541.81 103.80,541.90 103.59,541.81 103.50,541.60 103.59,541.39 103.80,541.30 104.01,541.39 104.10,541.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0227" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,527.60 104.01,527.81 103.80,527.90 103.59,527.81 103.50,527.60 103.59,527.39 103.80,527.30 104.01,527.39 104.10,527.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0228" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,513.60 104.01,513.81 103.80,513.90 103.59,513.81 103.50,513.60 103.59,513.39 103.80,513.30 104.01,513.39 104.10,513.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0229" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,499.60 104.01,499.81 103.80,499.90 103.59,499.81 103.50,499.60 103.59,499.39 103.80,499.30 104.01,499.39 104.10,499.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0230" type="tree" color="46,125,50" fill="1" layer="3" shape="104.10,485.60 104.01,485.81 103.80,485.90 103.59,485.81 103.50,485.60 103.59,485.39 103.80,485.30 104.01,485.39 104.10,485.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0095" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,565.93 104.38,566.02 104.30,566.05 104.22,566.02 104.18,565.93 104.22,565.85 104.30,565.81 104.38,565.85 104.42,565.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0096" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,533.93 104.38,534.02 104.30,534.05 104.22,534.02 104.18,533.93 104.22,533.85 104.30,533.81 104.38,533.85 104.42,533.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0097" type="pole" color="90,90,100" fill="1" layer="4" shape="104.42,501.93 104.38,502.02 104.30,502.05 104.22,502.02 104.18,501.93 104.22,501.85 104.30,501.81 104.38,501.85 104.42,501.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0231" type="tree" color="46,125,50" fill="1" layer="3" shape="127.00,580.10 126.91,580.31 126.70,580.40 126.49,580.31 126.40,580.10 126.49,579.89 126.70,579.80 126.91,579.89 127.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0232" type="tree" color="46,125,50" fill="1" layer="3" shape="141.00,580.10 140.91,580.31 140.70,580.40 140.49,580.31 140.40,580.10 140.49,579.89 140.70,579.80 140.91,579.89 141.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0233" type="tree" color="46,125,50" fill="1" layer="3" shape="155.00,580.10 154.91,580.31 154.70,580.40 154.49,580.31 154.40,580.10 154.49,579.89 154.70,579.80 154.91,579.89 155.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0234" type="tree" color="46,125,50" fill="1" layer="3" shape="169.00,580.10 168.91,580.31 168.70,580.40 168.49,580.31 168.40,580.10 168.49,579.89 168.70,579.80 168.91,579.89 169.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0235" type="tree" color="46,125,50" fill="1" layer="3" shape="183.00,580.10 182.91,580.31 182.70,580.40 182.49,580.31 182.40,580.10 182.49,579.89 182.70,579.80 182.91,579.89 183.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0236" type="tree" color="46,125,50" fill="1" layer="3" shape="197.00,580.10 196.91,580.31 196.70,580.40 196.49,580.31 196.40,580.10 196.49,579.89 196.70,579.80 196.91,579.89 197.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0098" type="pole" color="90,90,100" fill="1" layer="4" shape="130.49,580.60 130.45,580.68 130.37,580.72 130.28,580.68 130.25,580.60 130.28,580.52 130.37,580.48 130.45,580.52 130.49,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0099" type="pole" color="90,90,100" fill="1" layer="4" shape="162.49,580.60 162.45,580.68 162.37,580.72 162.28,580.68 162.25,580.60 162.28,580.52 162.37,580.48 162.45,580.52 162.49,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0100" type="pole" color="90,90,100" fill="1" layer="4" shape="194.49,580.60 194.45,580.68 194.37,580.72 194.28,580.68 194.25,580.60 194.28,580.52 194.37,580.48 194.45,580.52 194.49,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0237" type="tree" color="46,125,50" fill="1" layer="3" shape="240.70,-9.90 240.61,-9.69 240.40,-9.60 240.19,-9.69 240.10,-9.90 240.19,-10.11 240.40,-10.20 240.61,-10.11 240.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0238" type="tree" color="46,125,50" fill="1" layer="3" shape="254.70,-9.90 254.61,-9.69 254.40,-9.60 254.19,-9.69 254.10,-9.90 254.19,-10.11 254.40,-10.20 254.61,-10.11 254.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0239" type="tree" color="46,125,50" fill="1" layer="3" shape="268.70,-9.90 268.61,-9.69 268.40,-9.60 268.19,-9.69 268.10,-9.90 268.19,-10.11 268.40,-10.20 268.61,-10.11 268.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0101" type="pole" color="90,90,100" fill="1" layer="4" shape="244.19,-9.40 244.15,-9.32 244.07,-9.28 243.98,-9.32 243.95,-9.40 243.98,-9.48 244.07,-9.52 244.15,-9.48 244.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0240" type="tree" color="46,125,50" fill="1" layer="3" shape="196.70,9.90 196.61,10.11 196.40,10.20 196.19,10.11 196.10,9.90 196.19,9.69 196.40,9.60 196.61,9.69 196.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0241" type="tree" color="46,125,50" fill="1" layer="3" shape="182.70,9.90 182.61,10.11 182.40,10.20 182.19,10.11 182.10,9.90 182.19,9.69 182.40,9.60 182.61,9.69 182.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0242" type="tree" color="46,125,50" fill="1" layer="3" shape="168.70,9.90 168.61,10.11 168.40,10.20 168.19,10.11 168.10,9.90 168.19,9.69 168.40,9.60 168.61,9.69 168.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0243" type="tree" color="46,125,50" fill="1" layer="3" shape="154.70,9.90 154.61,10.11 154.40,10.20 154.19,10.11 154.10,9.90 154.19,9.69 154.40,9.60 154.61,9.69 154.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0244" type="tree" color="46,125,50" fill="1" layer="3" shape="140.70,9.90 140.61,10.11 140.40,10.20 140.19,10.11 140.10,9.90 140.19,9.69 140.40,9.60 140.61,9.69 140.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0245" type="tree" color="46,125,50" fill="1" layer="3" shape="126.70,9.90 126.61,10.11 126.40,10.20 126.19,10.11 126.10,9.90 126.19,9.69 126.40,9.60 126.61,9.69 126.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0102" type="pole" color="90,90,100" fill="1" layer="4" shape="192.85,9.40 192.82,9.48 192.73,9.52 192.65,9.48 192.61,9.40 192.65,9.32 192.73,9.28 192.82,9.32 192.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0103" type="pole" color="90,90,100" fill="1" layer="4" shape="160.85,9.40 160.82,9.48 160.73,9.52 160.65,9.48 160.61,9.40 160.65,9.32 160.73,9.28 160.82,9.32 160.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0104" type="pole" color="90,90,100" fill="1" layer="4" shape="128.85,9.40 128.82,9.48 128.73,9.52 128.65,9.48 128.61,9.40 128.65,9.32 128.73,9.28 128.82,9.32 128.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0246" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,94.00 233.31,94.21 233.10,94.30 232.89,94.21 232.80,94.00 232.89,93.79 233.10,93.70 233.31,93.79 233.40,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0247" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,108.00 233.31,108.21 233.10,108.30 232.89,108.21 232.80,108.00 232.89,107.79 233.10,107.70 233.31,107.79 233.40,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0105" type="pole" color="90,90,100" fill="1" layer="4" shape="232.72,97.67 232.68,97.75 232.60,97.79 232.52,97.75 232.48,97.67 232.52,97.58 232.60,97.55 232.68,97.58 232.72,97.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0248" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,20.40 230.11,20.61 229.90,20.70 229.69,20.61 229.60,20.40 229.69,20.19 229.90,20.10 230.11,20.19 230.20,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0249" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,34.40 230.11,34.61 229.90,34.70 229.69,34.61 229.60,34.40 229.69,34.19 229.90,34.10 230.11,34.19 230.20,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0250" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,48.40 230.11,48.61 229.90,48.70 229.69,48.61 229.60,48.40 229.69,48.19 229.90,48.10 230.11,48.19 230.20,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0251" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,62.40 230.11,62.61 229.90,62.70 229.69,62.61 229.60,62.40 229.69,62.19 229.90,62.10 230.11,62.19 230.20,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0106" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,24.07 229.48,24.15 229.40,24.19 229.32,24.15 229.28,24.07 229.32,23.98 229.40,23.95 229.48,23.98 229.52,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0107" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,56.07 229.48,56.15 229.40,56.19 229.32,56.15 229.28,56.07 229.32,55.98 229.40,55.95 229.48,55.98 229.52,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0252" type="tree" color="46,125,50" fill="1" layer="3" shape="196.70,136.20 196.61,136.41 196.40,136.50 196.19,136.41 196.10,136.20 196.19,135.99 196.40,135.90 196.61,135.99 196.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0253" type="tree" color="46,125,50" fill="1" layer="3" shape="182.70,136.20 182.61,136.41 182.40,136.50 182.19,136.41 182.10,136.20 182.19,135.99 182.40,135.90 182.61,135.99 182.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0254" type="tree" color="46,125,50" fill="1" layer="3" shape="168.70,136.20 168.61,136.41 168.40,136.50 168.19,136.41 168.10,136.20 168.19,135.99 168.40,135.90 168.61,135.99 168.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0255" type="tree" color="46,125,50" fill="1" layer="3" shape="154.70,136.20 154.61,136.41 154.40,136.50 154.19,136.41 154.10,136.20 154.19,135.99 154.40,135.90 154.61,135.99 154.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0256" type="tree" color="46,125,50" fill="1" layer="3" shape="140.70,136.20 140.61,136.41 140.40,136.50 140.19,136.41 140.10,136.20 140.19,135.99 140.40,135.90 140.61,135.99 140.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0257" type="tree" color="46,125,50" fill="1" layer="3" shape="126.70,136.20 126.61,136.41 126.40,136.50 126.19,136.41 126.10,136.20 126.19,135.99 126.40,135.90 126.61,135.99 126.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0108" type="pole" color="90,90,100" fill="1" layer="4" shape="192.85,135.70 192.82,135.78 192.73,135.82 192.65,135.78 192.61,135.70 192.65,135.62 192.73,135.58 192.82,135.62 192.85,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0109" type="pole" color="90,90,100" fill="1" layer="4" shape="160.85,135.70 160.82,135.78 160.73,135.82 160.65,135.78 160.61,135.70 160.65,135.62 160.73,135.58 160.82,135.62 160.85,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0110" type="pole" color="90,90,100" fill="1" layer="4" shape="128.85,135.70 128.82,135.78 128.73,135.82 128.65,135.78 128.61,135.70 128.65,135.62 128.73,135.58 128.82,135.62 128.85,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0258" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,36.00 207.11,36.21 206.90,36.30 206.69,36.21 206.60,36.00 206.69,35.79 206.90,35.70 207.11,35.79 207.20,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0259" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,22.00 207.11,22.21 206.90,22.30 206.69,22.21 206.60,22.00 206.69,21.79 206.90,21.70 207.11,21.79 207.20,22.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0260" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,113.30 210.31,113.51 210.10,113.60 209.89,113.51 209.80,113.30 209.89,113.09 210.10,113.00 210.31,113.09 210.40,113.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0261" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,99.30 210.31,99.51 210.10,99.60 209.89,99.51 209.80,99.30 209.89,99.09 210.10,99.00 210.31,99.09 210.40,99.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0262" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,85.30 210.31,85.51 210.10,85.60 209.89,85.51 209.80,85.30 209.89,85.09 210.10,85.00 210.31,85.09 210.40,85.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0263" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,71.30 210.31,71.51 210.10,71.60 209.89,71.51 209.80,71.30 209.89,71.09 210.10,71.00 210.31,71.09 210.40,71.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0111" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,109.63 210.68,109.72 210.60,109.75 210.52,109.72 210.48,109.63 210.52,109.55 210.60,109.51 210.68,109.55 210.72,109.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0112" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,77.63 210.68,77.72 210.60,77.75 210.52,77.72 210.48,77.63 210.52,77.55 210.60,77.51 210.68,77.55 210.72,77.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0264" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,204.00 233.31,204.21 233.10,204.30 232.89,204.21 232.80,204.00 232.89,203.79 233.10,203.70 233.31,203.79 233.40,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0265" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,218.00 233.31,218.21 233.10,218.30 232.89,218.21 232.80,218.00 232.89,217.79 233.10,217.70 233.31,217.79 233.40,218.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0266" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,146.70 230.11,146.91 229.90,147.00 229.69,146.91 229.60,146.70 229.69,146.49 229.90,146.40 230.11,146.49 230.20,146.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0267" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,160.70 230.11,160.91 229.90,161.00 229.69,160.91 229.60,160.70 229.69,160.49 229.90,160.40 230.11,160.49 230.20,160.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0268" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,174.70 230.11,174.91 229.90,175.00 229.69,174.91 229.60,174.70 229.69,174.49 229.90,174.40 230.11,174.49 230.20,174.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0113" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,150.37 229.48,150.45 229.40,150.49 229.32,150.45 229.28,150.37 229.32,150.28 229.40,150.25 229.48,150.28 229.52,150.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0269" type="tree" color="46,125,50" fill="1" layer="3" shape="243.90,123.80 243.81,124.01 243.60,124.10 243.39,124.01 243.30,123.80 243.39,123.59 243.60,123.50 243.81,123.59 243.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0270" type="tree" color="46,125,50" fill="1" layer="3" shape="257.90,123.80 257.81,124.01 257.60,124.10 257.39,124.01 257.30,123.80 257.39,123.59 257.60,123.50 257.81,123.59 257.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0271" type="tree" color="46,125,50" fill="1" layer="3" shape="271.90,123.80 271.81,124.01 271.60,124.10 271.39,124.01 271.30,123.80 271.39,123.59 271.60,123.50 271.81,123.59 271.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0272" type="tree" color="46,125,50" fill="1" layer="3" shape="299.90,123.80 299.81,124.01 299.60,124.10 299.39,124.01 299.30,123.80 299.39,123.59 299.60,123.50 299.81,123.59 299.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0273" type="tree" color="46,125,50" fill="1" layer="3" shape="313.90,123.80 313.81,124.01 313.60,124.10 313.39,124.01 313.30,123.80 313.39,123.59 313.60,123.50 313.81,123.59 313.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0114" type="pole" color="90,90,100" fill="1" layer="4" shape="247.39,124.30 247.35,124.38 247.27,124.42 247.18,124.38 247.15,124.30 247.18,124.22 247.27,124.18 247.35,124.22 247.39,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0115" type="pole" color="90,90,100" fill="1" layer="4" shape="311.39,124.30 311.35,124.38 311.27,124.42 311.18,124.38 311.15,124.30 311.18,124.22 311.27,124.18 311.35,124.22 311.39,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0274" type="tree" color="46,125,50" fill="1" layer="3" shape="146.30,253.10 146.21,253.31 146.00,253.40 145.79,253.31 145.70,253.10 145.79,252.89 146.00,252.80 146.21,252.89 146.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0275" type="tree" color="46,125,50" fill="1" layer="3" shape="132.30,253.10 132.21,253.31 132.00,253.40 131.79,253.31 131.70,253.10 131.79,252.89 132.00,252.80 132.21,252.89 132.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0116" type="pole" color="90,90,100" fill="1" layer="4" shape="142.45,252.60 142.42,252.68 142.33,252.72 142.25,252.68 142.21,252.60 142.25,252.52 142.33,252.48 142.42,252.52 142.45,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0276" type="tree" color="46,125,50" fill="1" layer="3" shape="196.70,249.90 196.61,250.11 196.40,250.20 196.19,250.11 196.10,249.90 196.19,249.69 196.40,249.60 196.61,249.69 196.70,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0277" type="tree" color="46,125,50" fill="1" layer="3" shape="182.70,249.90 182.61,250.11 182.40,250.20 182.19,250.11 182.10,249.90 182.19,249.69 182.40,249.60 182.61,249.69 182.70,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0117" type="pole" color="90,90,100" fill="1" layer="4" shape="192.85,249.40 192.82,249.48 192.73,249.52 192.65,249.48 192.61,249.40 192.65,249.32 192.73,249.28 192.82,249.32 192.85,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0278" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,166.00 207.11,166.21 206.90,166.30 206.69,166.21 206.60,166.00 206.69,165.79 206.90,165.70 207.11,165.79 207.20,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0279" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,152.00 207.11,152.21 206.90,152.30 206.69,152.21 206.60,152.00 206.69,151.79 206.90,151.70 207.11,151.79 207.20,152.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0118" type="pole" color="90,90,100" fill="1" layer="4" shape="207.52,162.33 207.48,162.42 207.40,162.45 207.32,162.42 207.28,162.33 207.32,162.25 207.40,162.21 207.48,162.25 207.52,162.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0280" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,216.40 210.31,216.61 210.10,216.70 209.89,216.61 209.80,216.40 209.89,216.19 210.10,216.10 210.31,216.19 210.40,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0281" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,202.40 210.31,202.61 210.10,202.70 209.89,202.61 209.80,202.40 209.89,202.19 210.10,202.10 210.31,202.19 210.40,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0119" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,212.73 210.68,212.82 210.60,212.85 210.52,212.82 210.48,212.73 210.52,212.65 210.60,212.61 210.68,212.65 210.72,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0282" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,314.00 233.31,314.21 233.10,314.30 232.89,314.21 232.80,314.00 232.89,313.79 233.10,313.70 233.31,313.79 233.40,314.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0283" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,328.00 233.31,328.21 233.10,328.30 232.89,328.21 232.80,328.00 232.89,327.79 233.10,327.70 233.31,327.79 233.40,328.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0120" type="pole" color="90,90,100" fill="1" layer="4" shape="232.72,317.67 232.68,317.75 232.60,317.79 232.52,317.75 232.48,317.67 232.52,317.58 232.60,317.55 232.68,317.58 232.72,317.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0284" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,263.60 230.11,263.81 229.90,263.90 229.69,263.81 229.60,263.60 229.69,263.39 229.90,263.30 230.11,263.39 230.20,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0285" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,277.60 230.11,277.81 229.90,277.90 229.69,277.81 229.60,277.60 229.69,277.39 229.90,277.30 230.11,277.39 230.20,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0121" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,267.27 229.48,267.35 229.40,267.39 229.32,267.35 229.28,267.27 229.32,267.18 229.40,267.15 229.48,267.18 229.52,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0286" type="tree" color="46,125,50" fill="1" layer="3" shape="314.30,226.90 314.21,227.11 314.00,227.20 313.79,227.11 313.70,226.90 313.79,226.69 314.00,226.60 314.21,226.69 314.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0287" type="tree" color="46,125,50" fill="1" layer="3" shape="243.90,230.10 243.81,230.31 243.60,230.40 243.39,230.31 243.30,230.10 243.39,229.89 243.60,229.80 243.81,229.89 243.90,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0288" type="tree" color="46,125,50" fill="1" layer="3" shape="257.90,230.10 257.81,230.31 257.60,230.40 257.39,230.31 257.30,230.10 257.39,229.89 257.60,229.80 257.81,229.89 257.90,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0289" type="tree" color="46,125,50" fill="1" layer="3" shape="271.90,230.10 271.81,230.31 271.60,230.40 271.39,230.31 271.30,230.10 271.39,229.89 271.60,229.80 271.81,229.89 271.90,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0122" type="pole" color="90,90,100" fill="1" layer="4" shape="247.39,230.60 247.35,230.68 247.27,230.72 247.18,230.68 247.15,230.60 247.18,230.52 247.27,230.48 247.35,230.52 247.39,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0290" type="tree" color="46,125,50" fill="1" layer="3" shape="196.70,356.20 196.61,356.41 196.40,356.50 196.19,356.41 196.10,356.20 196.19,355.99 196.40,355.90 196.61,355.99 196.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0291" type="tree" color="46,125,50" fill="1" layer="3" shape="182.70,356.20 182.61,356.41 182.40,356.50 182.19,356.41 182.10,356.20 182.19,355.99 182.40,355.90 182.61,355.99 182.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0292" type="tree" color="46,125,50" fill="1" layer="3" shape="168.70,356.20 168.61,356.41 168.40,356.50 168.19,356.41 168.10,356.20 168.19,355.99 168.40,355.90 168.61,355.99 168.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0293" type="tree" color="46,125,50" fill="1" layer="3" shape="154.70,356.20 154.61,356.41 154.40,356.50 154.19,356.41 154.10,356.20 154.19,355.99 154.40,355.90 154.61,355.99 154.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0294" type="tree" color="46,125,50" fill="1" layer="3" shape="140.70,356.20 140.61,356.41 140.40,356.50 140.19,356.41 140.10,356.20 140.19,355.99 140.40,355.90 140.61,355.99 140.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0295" type="tree" color="46,125,50" fill="1" layer="3" shape="126.70,356.20 126.61,356.41 126.40,356.50 126.19,356.41 126.10,356.20 126.19,355.99 126.40,355.90 126.61,355.99 126.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0123" type="pole" color="90,90,100" fill="1" layer="4" shape="192.85,355.70 192.82,355.78 192.73,355.82 192.65,355.78 192.61,355.70 192.65,355.62 192.73,355.58 192.82,355.62 192.85,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0124" type="pole" color="90,90,100" fill="1" layer="4" shape="160.85,355.70 160.82,355.78 160.73,355.82 160.65,355.78 160.61,355.70 160.65,355.62 160.73,355.58 160.82,355.62 160.85,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0125" type="pole" color="90,90,100" fill="1" layer="4" shape="128.85,355.70 128.82,355.78 128.73,355.82 128.65,355.78 128.61,355.70 128.65,355.62 128.73,355.58 128.82,355.62 128.85,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0296" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,276.00 207.11,276.21 206.90,276.30 206.69,276.21 206.60,276.00 206.69,275.79 206.90,275.70 207.11,275.79 207.20,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0297" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,262.00 207.11,262.21 206.90,262.30 206.69,262.21 206.60,262.00 206.69,261.79 206.90,261.70 207.11,261.79 207.20,262.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0298" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,333.30 210.31,333.51 210.10,333.60 209.89,333.51 209.80,333.30 209.89,333.09 210.10,333.00 210.31,333.09 210.40,333.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0299" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,319.30 210.31,319.51 210.10,319.60 209.89,319.51 209.80,319.30 209.89,319.09 210.10,319.00 210.31,319.09 210.40,319.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0300" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,305.30 210.31,305.51 210.10,305.60 209.89,305.51 209.80,305.30 209.89,305.09 210.10,305.00 210.31,305.09 210.40,305.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0126" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,329.63 210.68,329.72 210.60,329.75 210.52,329.72 210.48,329.63 210.52,329.55 210.60,329.51 210.68,329.55 210.72,329.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0301" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,424.00 233.31,424.21 233.10,424.30 232.89,424.21 232.80,424.00 232.89,423.79 233.10,423.70 233.31,423.79 233.40,424.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0302" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,438.00 233.31,438.21 233.10,438.30 232.89,438.21 232.80,438.00 232.89,437.79 233.10,437.70 233.31,437.79 233.40,438.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0303" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,366.70 230.11,366.91 229.90,367.00 229.69,366.91 229.60,366.70 229.69,366.49 229.90,366.40 230.11,366.49 230.20,366.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0304" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,380.70 230.11,380.91 229.90,381.00 229.69,380.91 229.60,380.70 229.69,380.49 229.90,380.40 230.11,380.49 230.20,380.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0305" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,394.70 230.11,394.91 229.90,395.00 229.69,394.91 229.60,394.70 229.69,394.49 229.90,394.40 230.11,394.49 230.20,394.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0127" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,370.37 229.48,370.45 229.40,370.49 229.32,370.45 229.28,370.37 229.32,370.28 229.40,370.25 229.48,370.28 229.52,370.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0306" type="tree" color="46,125,50" fill="1" layer="3" shape="243.90,343.80 243.81,344.01 243.60,344.10 243.39,344.01 243.30,343.80 243.39,343.59 243.60,343.50 243.81,343.59 243.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0307" type="tree" color="46,125,50" fill="1" layer="3" shape="257.90,343.80 257.81,344.01 257.60,344.10 257.39,344.01 257.30,343.80 257.39,343.59 257.60,343.50 257.81,343.59 257.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0308" type="tree" color="46,125,50" fill="1" layer="3" shape="271.90,343.80 271.81,344.01 271.60,344.10 271.39,344.01 271.30,343.80 271.39,343.59 271.60,343.50 271.81,343.59 271.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0309" type="tree" color="46,125,50" fill="1" layer="3" shape="299.90,343.80 299.81,344.01 299.60,344.10 299.39,344.01 299.30,343.80 299.39,343.59 299.60,343.50 299.81,343.59 299.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0310" type="tree" color="46,125,50" fill="1" layer="3" shape="313.90,343.80 313.81,344.01 313.60,344.10 313.39,344.01 313.30,343.80 313.39,343.59 313.60,343.50 313.81,343.59 313.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0128" type="pole" color="90,90,100" fill="1" layer="4" shape="247.39,344.30 247.35,344.38 247.27,344.42 247.18,344.38 247.15,344.30 247.18,344.22 247.27,344.18 247.35,344.22 247.39,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0129" type="pole" color="90,90,100" fill="1" layer="4" shape="311.39,344.30 311.35,344.38 311.27,344.42 311.18,344.38 311.15,344.30 311.18,344.22 311.27,344.18 311.35,344.22 311.39,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0311" type="tree" color="46,125,50" fill="1" layer="3" shape="146.30,473.10 146.21,473.31 146.00,473.40 145.79,473.31 145.70,473.10 145.79,472.89 146.00,472.80 146.21,472.89 146.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0312" type="tree" color="46,125,50" fill="1" layer="3" shape="132.30,473.10 132.21,473.31 132.00,473.40 131.79,473.31 131.70,473.10 131.79,472.89 132.00,472.80 132.21,472.89 132.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0130" type="pole" color="90,90,100" fill="1" layer="4" shape="142.45,472.60 142.42,472.68 142.33,472.72 142.25,472.68 142.21,472.60 142.25,472.52 142.33,472.48 142.42,472.52 142.45,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0313" type="tree" color="46,125,50" fill="1" layer="3" shape="196.70,469.90 196.61,470.11 196.40,470.20 196.19,470.11 196.10,469.90 196.19,469.69 196.40,469.60 196.61,469.69 196.70,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0314" type="tree" color="46,125,50" fill="1" layer="3" shape="182.70,469.90 182.61,470.11 182.40,470.20 182.19,470.11 182.10,469.90 182.19,469.69 182.40,469.60 182.61,469.69 182.70,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0131" type="pole" color="90,90,100" fill="1" layer="4" shape="192.85,469.40 192.82,469.48 192.73,469.52 192.65,469.48 192.61,469.40 192.65,469.32 192.73,469.28 192.82,469.32 192.85,469.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0315" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,386.00 207.11,386.21 206.90,386.30 206.69,386.21 206.60,386.00 206.69,385.79 206.90,385.70 207.11,385.79 207.20,386.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0316" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,372.00 207.11,372.21 206.90,372.30 206.69,372.21 206.60,372.00 206.69,371.79 206.90,371.70 207.11,371.79 207.20,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0132" type="pole" color="90,90,100" fill="1" layer="4" shape="207.52,382.33 207.48,382.42 207.40,382.45 207.32,382.42 207.28,382.33 207.32,382.25 207.40,382.21 207.48,382.25 207.52,382.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0317" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,436.40 210.31,436.61 210.10,436.70 209.89,436.61 209.80,436.40 209.89,436.19 210.10,436.10 210.31,436.19 210.40,436.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0318" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,422.40 210.31,422.61 210.10,422.70 209.89,422.61 209.80,422.40 209.89,422.19 210.10,422.10 210.31,422.19 210.40,422.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0133" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,432.73 210.68,432.82 210.60,432.85 210.52,432.82 210.48,432.73 210.52,432.65 210.60,432.61 210.68,432.65 210.72,432.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0319" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,554.00 233.31,554.21 233.10,554.30 232.89,554.21 232.80,554.00 232.89,553.79 233.10,553.70 233.31,553.79 233.40,554.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0320" type="tree" color="46,125,50" fill="1" layer="3" shape="233.40,568.00 233.31,568.21 233.10,568.30 232.89,568.21 232.80,568.00 232.89,567.79 233.10,567.70 233.31,567.79 233.40,568.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0321" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,483.60 230.11,483.81 229.90,483.90 229.69,483.81 229.60,483.60 229.69,483.39 229.90,483.30 230.11,483.39 230.20,483.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0322" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,497.60 230.11,497.81 229.90,497.90 229.69,497.81 229.60,497.60 229.69,497.39 229.90,497.30 230.11,497.39 230.20,497.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0323" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,511.60 230.11,511.81 229.90,511.90 229.69,511.81 229.60,511.60 229.69,511.39 229.90,511.30 230.11,511.39 230.20,511.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0324" type="tree" color="46,125,50" fill="1" layer="3" shape="230.20,525.60 230.11,525.81 229.90,525.90 229.69,525.81 229.60,525.60 229.69,525.39 229.90,525.30 230.11,525.39 230.20,525.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0134" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,487.27 229.48,487.35 229.40,487.39 229.32,487.35 229.28,487.27 229.32,487.18 229.40,487.15 229.48,487.18 229.52,487.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0135" type="pole" color="90,90,100" fill="1" layer="4" shape="229.52,519.27 229.48,519.35 229.40,519.39 229.32,519.35 229.28,519.27 229.32,519.18 229.40,519.15 229.48,519.18 229.52,519.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0325" type="tree" color="46,125,50" fill="1" layer="3" shape="314.30,446.90 314.21,447.11 314.00,447.20 313.79,447.11 313.70,446.90 313.79,446.69 314.00,446.60 314.21,446.69 314.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0326" type="tree" color="46,125,50" fill="1" layer="3" shape="243.90,450.10 243.81,450.31 243.60,450.40 243.39,450.31 243.30,450.10 243.39,449.89 243.60,449.80 243.81,449.89 243.90,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0327" type="tree" color="46,125,50" fill="1" layer="3" shape="257.90,450.10 257.81,450.31 257.60,450.40 257.39,450.31 257.30,450.10 257.39,449.89 257.60,449.80 257.81,449.89 257.90,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0328" type="tree" color="46,125,50" fill="1" layer="3" shape="271.90,450.10 271.81,450.31 271.60,450.40 271.39,450.31 271.30,450.10 271.39,449.89 271.60,449.80 271.81,449.89 271.90,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0136" type="pole" color="90,90,100" fill="1" layer="4" shape="247.39,450.60 247.35,450.68 247.27,450.72 247.18,450.68 247.15,450.60 247.18,450.52 247.27,450.48 247.35,450.52 247.39,450.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0329" type="tree" color="46,125,50" fill="1" layer="3" shape="243.90,580.10 243.81,580.31 243.60,580.40 243.39,580.31 243.30,580.10 243.39,579.89 243.60,579.80 243.81,579.89 243.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0330" type="tree" color="46,125,50" fill="1" layer="3" shape="257.90,580.10 257.81,580.31 257.60,580.40 257.39,580.31 257.30,580.10 257.39,579.89 257.60,579.80 257.81,579.89 257.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0137" type="pole" color="90,90,100" fill="1" layer="4" shape="247.39,580.60 247.35,580.68 247.27,580.72 247.18,580.68 247.15,580.60 247.18,580.52 247.27,580.48 247.35,580.52 247.39,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0331" type="tree" color="46,125,50" fill="1" layer="3" shape="199.90,599.90 199.81,600.11 199.60,600.20 199.39,600.11 199.30,599.90 199.39,599.69 199.60,599.60 199.81,599.69 199.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0332" type="tree" color="46,125,50" fill="1" layer="3" shape="185.90,599.90 185.81,600.11 185.60,600.20 185.39,600.11 185.30,599.90 185.39,599.69 185.60,599.60 185.81,599.69 185.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0333" type="tree" color="46,125,50" fill="1" layer="3" shape="171.90,599.90 171.81,600.11 171.60,600.20 171.39,600.11 171.30,599.90 171.39,599.69 171.60,599.60 171.81,599.69 171.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0334" type="tree" color="46,125,50" fill="1" layer="3" shape="157.90,599.90 157.81,600.11 157.60,600.20 157.39,600.11 157.30,599.90 157.39,599.69 157.60,599.60 157.81,599.69 157.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0335" type="tree" color="46,125,50" fill="1" layer="3" shape="143.90,599.90 143.81,600.11 143.60,600.20 143.39,600.11 143.30,599.90 143.39,599.69 143.60,599.60 143.81,599.69 143.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0336" type="tree" color="46,125,50" fill="1" layer="3" shape="129.90,599.90 129.81,600.11 129.60,600.20 129.39,600.11 129.30,599.90 129.39,599.69 129.60,599.60 129.81,599.69 129.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0138" type="pole" color="90,90,100" fill="1" layer="4" shape="196.05,599.40 196.02,599.48 195.93,599.52 195.85,599.48 195.81,599.40 195.85,599.32 195.93,599.28 196.02,599.32 196.05,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0139" type="pole" color="90,90,100" fill="1" layer="4" shape="164.05,599.40 164.02,599.48 163.93,599.52 163.85,599.48 163.81,599.40 163.85,599.32 163.93,599.28 164.02,599.32 164.05,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0140" type="pole" color="90,90,100" fill="1" layer="4" shape="132.05,599.40 132.02,599.48 131.93,599.52 131.85,599.48 131.81,599.40 131.85,599.32 131.93,599.28 132.02,599.32 132.05,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0337" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,496.00 207.11,496.21 206.90,496.30 206.69,496.21 206.60,496.00 206.69,495.79 206.90,495.70 207.11,495.79 207.20,496.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0338" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,482.00 207.11,482.21 206.90,482.30 206.69,482.21 206.60,482.00 206.69,481.79 206.90,481.70 207.11,481.79 207.20,482.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0339" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,569.60 210.31,569.81 210.10,569.90 209.89,569.81 209.80,569.60 209.89,569.39 210.10,569.30 210.31,569.39 210.40,569.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0340" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,555.60 210.31,555.81 210.10,555.90 209.89,555.81 209.80,555.60 209.89,555.39 210.10,555.30 210.31,555.39 210.40,555.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0341" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,541.60 210.31,541.81 210.10,541.90 209.89,541.81 209.80,541.60 209.89,541.39 210.10,541.30 210.31,541.39 210.40,541.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0342" type="tree" color="46,125,50" fill="1" layer="3" shape="210.40,527.60 210.31,527.81 210.10,527.90 209.89,527.81 209.80,527.60 209.89,527.39 210.10,527.30 210.31,527.39 210.40,527.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0141" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,565.93 210.68,566.02 210.60,566.05 210.52,566.02 210.48,565.93 210.52,565.85 210.60,565.81 210.68,565.85 210.72,565.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0142" type="pole" color="90,90,100" fill="1" layer="4" shape="210.72,533.93 210.68,534.02 210.60,534.05 210.52,534.02 210.48,533.93 210.52,533.85 210.60,533.81 210.68,533.85 210.72,533.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0343" type="tree" color="46,125,50" fill="1" layer="3" shape="323.50,9.90 323.41,10.11 323.20,10.20 322.99,10.11 322.90,9.90 322.99,9.69 323.20,9.60 323.41,9.69 323.50,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0344" type="tree" color="46,125,50" fill="1" layer="3" shape="309.50,9.90 309.41,10.11 309.20,10.20 308.99,10.11 308.90,9.90 308.99,9.69 309.20,9.60 309.41,9.69 309.50,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0143" type="pole" color="90,90,100" fill="1" layer="4" shape="319.65,9.40 319.62,9.48 319.53,9.52 319.45,9.48 319.41,9.40 319.45,9.32 319.53,9.28 319.62,9.32 319.65,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0345" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,94.00 367.01,94.21 366.80,94.30 366.59,94.21 366.50,94.00 366.59,93.79 366.80,93.70 367.01,93.79 367.10,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0346" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,108.00 367.01,108.21 366.80,108.30 366.59,108.21 366.50,108.00 366.59,107.79 366.80,107.70 367.01,107.79 367.10,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0144" type="pole" color="90,90,100" fill="1" layer="4" shape="366.42,97.67 366.38,97.75 366.30,97.79 366.22,97.75 366.18,97.67 366.22,97.58 366.30,97.55 366.38,97.58 366.42,97.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0347" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,19.90 363.81,20.11 363.60,20.20 363.39,20.11 363.30,19.90 363.39,19.69 363.60,19.60 363.81,19.69 363.90,19.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0348" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,33.90 363.81,34.11 363.60,34.20 363.39,34.11 363.30,33.90 363.39,33.69 363.60,33.60 363.81,33.69 363.90,33.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0349" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,47.90 363.81,48.11 363.60,48.20 363.39,48.11 363.30,47.90 363.39,47.69 363.60,47.60 363.81,47.69 363.90,47.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0350" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,61.90 363.81,62.11 363.60,62.20 363.39,62.11 363.30,61.90 363.39,61.69 363.60,61.60 363.81,61.69 363.90,61.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0145" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,23.57 363.18,23.65 363.10,23.69 363.02,23.65 362.98,23.57 363.02,23.48 363.10,23.45 363.18,23.48 363.22,23.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0146" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,55.57 363.18,55.65 363.10,55.69 363.02,55.65 362.98,55.57 363.02,55.48 363.10,55.45 363.18,55.48 363.22,55.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0351" type="tree" color="46,125,50" fill="1" layer="3" shape="424.30,-13.10 424.21,-12.89 424.00,-12.80 423.79,-12.89 423.70,-13.10 423.79,-13.31 424.00,-13.40 424.21,-13.31 424.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0352" type="tree" color="46,125,50" fill="1" layer="3" shape="438.30,-13.10 438.21,-12.89 438.00,-12.80 437.79,-12.89 437.70,-13.10 437.79,-13.31 438.00,-13.40 438.21,-13.31 438.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0353" type="tree" color="46,125,50" fill="1" layer="3" shape="373.90,-9.90 373.81,-9.69 373.60,-9.60 373.39,-9.69 373.30,-9.90 373.39,-10.11 373.60,-10.20 373.81,-10.11 373.90,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0354" type="tree" color="46,125,50" fill="1" layer="3" shape="387.90,-9.90 387.81,-9.69 387.60,-9.60 387.39,-9.69 387.30,-9.90 387.39,-10.11 387.60,-10.20 387.81,-10.11 387.90,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0147" type="pole" color="90,90,100" fill="1" layer="4" shape="377.39,-9.40 377.35,-9.32 377.27,-9.28 377.18,-9.32 377.15,-9.40 377.18,-9.48 377.27,-9.52 377.35,-9.48 377.39,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0355" type="tree" color="46,125,50" fill="1" layer="3" shape="323.50,136.20 323.41,136.41 323.20,136.50 322.99,136.41 322.90,136.20 322.99,135.99 323.20,135.90 323.41,135.99 323.50,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0356" type="tree" color="46,125,50" fill="1" layer="3" shape="309.50,136.20 309.41,136.41 309.20,136.50 308.99,136.41 308.90,136.20 308.99,135.99 309.20,135.90 309.41,135.99 309.50,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0357" type="tree" color="46,125,50" fill="1" layer="3" shape="295.50,136.20 295.41,136.41 295.20,136.50 294.99,136.41 294.90,136.20 294.99,135.99 295.20,135.90 295.41,135.99 295.50,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0358" type="tree" color="46,125,50" fill="1" layer="3" shape="267.50,136.20 267.41,136.41 267.20,136.50 266.99,136.41 266.90,136.20 266.99,135.99 267.20,135.90 267.41,135.99 267.50,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0359" type="tree" color="46,125,50" fill="1" layer="3" shape="253.50,136.20 253.41,136.41 253.20,136.50 252.99,136.41 252.90,136.20 252.99,135.99 253.20,135.90 253.41,135.99 253.50,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0148" type="pole" color="90,90,100" fill="1" layer="4" shape="319.65,135.70 319.62,135.78 319.53,135.82 319.45,135.78 319.41,135.70 319.45,135.62 319.53,135.58 319.62,135.62 319.65,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0149" type="pole" color="90,90,100" fill="1" layer="4" shape="255.65,135.70 255.62,135.78 255.53,135.82 255.45,135.78 255.41,135.70 255.45,135.62 255.53,135.58 255.62,135.62 255.65,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0360" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,36.00 333.41,36.21 333.20,36.30 332.99,36.21 332.90,36.00 332.99,35.79 333.20,35.70 333.41,35.79 333.50,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0361" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,22.00 333.41,22.21 333.20,22.30 332.99,22.21 332.90,22.00 332.99,21.79 333.20,21.70 333.41,21.79 333.50,22.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0362" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,113.80 336.61,114.01 336.40,114.10 336.19,114.01 336.10,113.80 336.19,113.59 336.40,113.50 336.61,113.59 336.70,113.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0363" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,99.80 336.61,100.01 336.40,100.10 336.19,100.01 336.10,99.80 336.19,99.59 336.40,99.50 336.61,99.59 336.70,99.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0364" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,85.80 336.61,86.01 336.40,86.10 336.19,86.01 336.10,85.80 336.19,85.59 336.40,85.50 336.61,85.59 336.70,85.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0365" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,71.80 336.61,72.01 336.40,72.10 336.19,72.01 336.10,71.80 336.19,71.59 336.40,71.50 336.61,71.59 336.70,71.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0150" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,110.13 336.98,110.22 336.90,110.25 336.82,110.22 336.78,110.13 336.82,110.05 336.90,110.01 336.98,110.05 337.02,110.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0151" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,78.13 336.98,78.22 336.90,78.25 336.82,78.22 336.78,78.13 336.82,78.05 336.90,78.01 336.98,78.05 337.02,78.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0366" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,204.00 367.01,204.21 366.80,204.30 366.59,204.21 366.50,204.00 366.59,203.79 366.80,203.70 367.01,203.79 367.10,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0367" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,218.00 367.01,218.21 366.80,218.30 366.59,218.21 366.50,218.00 366.59,217.79 366.80,217.70 367.01,217.79 367.10,218.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0368" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,146.20 363.81,146.41 363.60,146.50 363.39,146.41 363.30,146.20 363.39,145.99 363.60,145.90 363.81,145.99 363.90,146.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0369" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,160.20 363.81,160.41 363.60,160.50 363.39,160.41 363.30,160.20 363.39,159.99 363.60,159.90 363.81,159.99 363.90,160.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0370" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,174.20 363.81,174.41 363.60,174.50 363.39,174.41 363.30,174.20 363.39,173.99 363.60,173.90 363.81,173.99 363.90,174.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0152" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,149.87 363.18,149.95 363.10,149.99 363.02,149.95 362.98,149.87 363.02,149.78 363.10,149.75 363.18,149.78 363.22,149.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0371" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,123.80 377.01,124.01 376.80,124.10 376.59,124.01 376.50,123.80 376.59,123.59 376.80,123.50 377.01,123.59 377.10,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0372" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,123.80 391.01,124.01 390.80,124.10 390.59,124.01 390.50,123.80 390.59,123.59 390.80,123.50 391.01,123.59 391.10,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0373" type="tree" color="46,125,50" fill="1" layer="3" shape="405.10,123.80 405.01,124.01 404.80,124.10 404.59,124.01 404.50,123.80 404.59,123.59 404.80,123.50 405.01,123.59 405.10,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0374" type="tree" color="46,125,50" fill="1" layer="3" shape="419.10,123.80 419.01,124.01 418.80,124.10 418.59,124.01 418.50,123.80 418.59,123.59 418.80,123.50 419.01,123.59 419.10,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0375" type="tree" color="46,125,50" fill="1" layer="3" shape="433.10,123.80 433.01,124.01 432.80,124.10 432.59,124.01 432.50,123.80 432.59,123.59 432.80,123.50 433.01,123.59 433.10,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0153" type="pole" color="90,90,100" fill="1" layer="4" shape="380.59,124.30 380.55,124.38 380.47,124.42 380.38,124.38 380.35,124.30 380.38,124.22 380.47,124.18 380.55,124.22 380.59,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0154" type="pole" color="90,90,100" fill="1" layer="4" shape="412.59,124.30 412.55,124.38 412.47,124.42 412.38,124.38 412.35,124.30 412.38,124.22 412.47,124.18 412.55,124.22 412.59,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0376" type="tree" color="46,125,50" fill="1" layer="3" shape="256.30,253.10 256.21,253.31 256.00,253.40 255.79,253.31 255.70,253.10 255.79,252.89 256.00,252.80 256.21,252.89 256.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0377" type="tree" color="46,125,50" fill="1" layer="3" shape="242.30,253.10 242.21,253.31 242.00,253.40 241.79,253.31 241.70,253.10 241.79,252.89 242.00,252.80 242.21,252.89 242.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0378" type="tree" color="46,125,50" fill="1" layer="3" shape="323.50,249.90 323.41,250.11 323.20,250.20 322.99,250.11 322.90,249.90 322.99,249.69 323.20,249.60 323.41,249.69 323.50,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0379" type="tree" color="46,125,50" fill="1" layer="3" shape="309.50,249.90 309.41,250.11 309.20,250.20 308.99,250.11 308.90,249.90 308.99,249.69 309.20,249.60 309.41,249.69 309.50,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0380" type="tree" color="46,125,50" fill="1" layer="3" shape="295.50,249.90 295.41,250.11 295.20,250.20 294.99,250.11 294.90,249.90 294.99,249.69 295.20,249.60 295.41,249.69 295.50,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0155" type="pole" color="90,90,100" fill="1" layer="4" shape="319.65,249.40 319.62,249.48 319.53,249.52 319.45,249.48 319.41,249.40 319.45,249.32 319.53,249.28 319.62,249.32 319.65,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0381" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,166.00 333.41,166.21 333.20,166.30 332.99,166.21 332.90,166.00 332.99,165.79 333.20,165.70 333.41,165.79 333.50,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0382" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,152.00 333.41,152.21 333.20,152.30 332.99,152.21 332.90,152.00 332.99,151.79 333.20,151.70 333.41,151.79 333.50,152.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0156" type="pole" color="90,90,100" fill="1" layer="4" shape="333.82,162.33 333.78,162.42 333.70,162.45 333.62,162.42 333.58,162.33 333.62,162.25 333.70,162.21 333.78,162.25 333.82,162.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0383" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,216.90 336.61,217.11 336.40,217.20 336.19,217.11 336.10,216.90 336.19,216.69 336.40,216.60 336.61,216.69 336.70,216.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0384" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,202.90 336.61,203.11 336.40,203.20 336.19,203.11 336.10,202.90 336.19,202.69 336.40,202.60 336.61,202.69 336.70,202.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0157" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,213.23 336.98,213.32 336.90,213.35 336.82,213.32 336.78,213.23 336.82,213.15 336.90,213.11 336.98,213.15 337.02,213.23">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0385" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,314.00 367.01,314.21 366.80,314.30 366.59,314.21 366.50,314.00 366.59,313.79 366.80,313.70 367.01,313.79 367.10,314.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0386" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,328.00 367.01,328.21 366.80,328.30 366.59,328.21 366.50,328.00 366.59,327.79 366.80,327.70 367.01,327.79 367.10,328.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0158" type="pole" color="90,90,100" fill="1" layer="4" shape="366.42,317.67 366.38,317.75 366.30,317.79 366.22,317.75 366.18,317.67 366.22,317.58 366.30,317.55 366.38,317.58 366.42,317.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0387" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,263.10 363.81,263.31 363.60,263.40 363.39,263.31 363.30,263.10 363.39,262.89 363.60,262.80 363.81,262.89 363.90,263.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0388" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,277.10 363.81,277.31 363.60,277.40 363.39,277.31 363.30,277.10 363.39,276.89 363.60,276.80 363.81,276.89 363.90,277.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0159" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,266.77 363.18,266.85 363.10,266.89 363.02,266.85 362.98,266.77 363.02,266.68 363.10,266.65 363.18,266.68 363.22,266.77">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0389" type="tree" color="46,125,50" fill="1" layer="3" shape="424.30,226.90 424.21,227.11 424.00,227.20 423.79,227.11 423.70,226.90 423.79,226.69 424.00,226.60 424.21,226.69 424.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0390" type="tree" color="46,125,50" fill="1" layer="3" shape="438.30,226.90 438.21,227.11 438.00,227.20 437.79,227.11 437.70,226.90 437.79,226.69 438.00,226.60 438.21,226.69 438.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0391" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,230.10 377.01,230.31 376.80,230.40 376.59,230.31 376.50,230.10 376.59,229.89 376.80,229.80 377.01,229.89 377.10,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0392" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,230.10 391.01,230.31 390.80,230.40 390.59,230.31 390.50,230.10 390.59,229.89 390.80,229.80 391.01,229.89 391.10,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0160" type="pole" color="90,90,100" fill="1" layer="4" shape="380.59,230.60 380.55,230.68 380.47,230.72 380.38,230.68 380.35,230.60 380.38,230.52 380.47,230.48 380.55,230.52 380.59,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0393" type="tree" color="46,125,50" fill="1" layer="3" shape="323.50,356.20 323.41,356.41 323.20,356.50 322.99,356.41 322.90,356.20 322.99,355.99 323.20,355.90 323.41,355.99 323.50,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0394" type="tree" color="46,125,50" fill="1" layer="3" shape="309.50,356.20 309.41,356.41 309.20,356.50 308.99,356.41 308.90,356.20 308.99,355.99 309.20,355.90 309.41,355.99 309.50,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0395" type="tree" color="46,125,50" fill="1" layer="3" shape="295.50,356.20 295.41,356.41 295.20,356.50 294.99,356.41 294.90,356.20 294.99,355.99 295.20,355.90 295.41,355.99 295.50,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0396" type="tree" color="46,125,50" fill="1" layer="3" shape="267.50,356.20 267.41,356.41 267.20,356.50 266.99,356.41 266.90,356.20 266.99,355.99 267.20,355.90 267.41,355.99 267.50,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0397" type="tree" color="46,125,50" fill="1" layer="3" shape="253.50,356.20 253.41,356.41 253.20,356.50 252.99,356.41 252.90,356.20 252.99,355.99 253.20,355.90 253.41,355.99 253.50,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0161" type="pole" color="90,90,100" fill="1" layer="4" shape="319.65,355.70 319.62,355.78 319.53,355.82 319.45,355.78 319.41,355.70 319.45,355.62 319.53,355.58 319.62,355.62 319.65,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0162" type="pole" color="90,90,100" fill="1" layer="4" shape="255.65,355.70 255.62,355.78 255.53,355.82 255.45,355.78 255.41,355.70 255.45,355.62 255.53,355.58 255.62,355.62 255.65,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0398" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,276.00 333.41,276.21 333.20,276.30 332.99,276.21 332.90,276.00 332.99,275.79 333.20,275.70 333.41,275.79 333.50,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0399" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,262.00 333.41,262.21 333.20,262.30 332.99,262.21 332.90,262.00 332.99,261.79 333.20,261.70 333.41,261.79 333.50,262.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0400" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,333.80 336.61,334.01 336.40,334.10 336.19,334.01 336.10,333.80 336.19,333.59 336.40,333.50 336.61,333.59 336.70,333.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0401" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,319.80 336.61,320.01 336.40,320.10 336.19,320.01 336.10,319.80 336.19,319.59 336.40,319.50 336.61,319.59 336.70,319.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0402" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,305.80 336.61,306.01 336.40,306.10 336.19,306.01 336.10,305.80 336.19,305.59 336.40,305.50 336.61,305.59 336.70,305.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0163" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,330.13 336.98,330.22 336.90,330.25 336.82,330.22 336.78,330.13 336.82,330.05 336.90,330.01 336.98,330.05 337.02,330.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0403" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,424.00 367.01,424.21 366.80,424.30 366.59,424.21 366.50,424.00 366.59,423.79 366.80,423.70 367.01,423.79 367.10,424.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0404" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,438.00 367.01,438.21 366.80,438.30 366.59,438.21 366.50,438.00 366.59,437.79 366.80,437.70 367.01,437.79 367.10,438.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0405" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,366.20 363.81,366.41 363.60,366.50 363.39,366.41 363.30,366.20 363.39,365.99 363.60,365.90 363.81,365.99 363.90,366.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0406" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,380.20 363.81,380.41 363.60,380.50 363.39,380.41 363.30,380.20 363.39,379.99 363.60,379.90 363.81,379.99 363.90,380.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0407" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,394.20 363.81,394.41 363.60,394.50 363.39,394.41 363.30,394.20 363.39,393.99 363.60,393.90 363.81,393.99 363.90,394.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0164" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,369.87 363.18,369.95 363.10,369.99 363.02,369.95 362.98,369.87 363.02,369.78 363.10,369.75 363.18,369.78 363.22,369.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0408" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,343.80 377.01,344.01 376.80,344.10 376.59,344.01 376.50,343.80 376.59,343.59 376.80,343.50 377.01,343.59 377.10,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0409" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,343.80 391.01,344.01 390.80,344.10 390.59,344.01 390.50,343.80 390.59,343.59 390.80,343.50 391.01,343.59 391.10,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0410" type="tree" color="46,125,50" fill="1" layer="3" shape="405.10,343.80 405.01,344.01 404.80,344.10 404.59,344.01 404.50,343.80 404.59,343.59 404.80,343.50 405.01,343.59 405.10,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0411" type="tree" color="46,125,50" fill="1" layer="3" shape="419.10,343.80 419.01,344.01 418.80,344.10 418.59,344.01 418.50,343.80 418.59,343.59 418.80,343.50 419.01,343.59 419.10,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0412" type="tree" color="46,125,50" fill="1" layer="3" shape="433.10,343.80 433.01,344.01 432.80,344.10 432.59,344.01 432.50,343.80 432.59,343.59 432.80,343.50 433.01,343.59 433.10,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0165" type="pole" color="90,90,100" fill="1" layer="4" shape="380.59,344.30 380.55,344.38 380.47,344.42 380.38,344.38 380.35,344.30 380.38,344.22 380.47,344.18 380.55,344.22 380.59,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0166" type="pole" color="90,90,100" fill="1" layer="4" shape="412.59,344.30 412.55,344.38 412.47,344.42 412.38,344.38 412.35,344.30 412.38,344.22 412.47,344.18 412.55,344.22 412.59,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0413" type="tree" color="46,125,50" fill="1" layer="3" shape="256.30,473.10 256.21,473.31 256.00,473.40 255.79,473.31 255.70,473.10 255.79,472.89 256.00,472.80 256.21,472.89 256.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0414" type="tree" color="46,125,50" fill="1" layer="3" shape="242.30,473.10 242.21,473.31 242.00,473.40 241.79,473.31 241.70,473.10 241.79,472.89 242.00,472.80 242.21,472.89 242.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0415" type="tree" color="46,125,50" fill="1" layer="3" shape="323.50,469.90 323.41,470.11 323.20,470.20 322.99,470.11 322.90,469.90 322.99,469.69 323.20,469.60 323.41,469.69 323.50,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0416" type="tree" color="46,125,50" fill="1" layer="3" shape="309.50,469.90 309.41,470.11 309.20,470.20 308.99,470.11 308.90,469.90 308.99,469.69 309.20,469.60 309.41,469.69 309.50,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0417" type="tree" color="46,125,50" fill="1" layer="3" shape="295.50,469.90 295.41,470.11 295.20,470.20 294.99,470.11 294.90,469.90 294.99,469.69 295.20,469.60 295.41,469.69 295.50,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0167" type="pole" color="90,90,100" fill="1" layer="4" shape="319.65,469.40 319.62,469.48 319.53,469.52 319.45,469.48 319.41,469.40 319.45,469.32 319.53,469.28 319.62,469.32 319.65,469.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0418" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,386.00 333.41,386.21 333.20,386.30 332.99,386.21 332.90,386.00 332.99,385.79 333.20,385.70 333.41,385.79 333.50,386.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0419" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,372.00 333.41,372.21 333.20,372.30 332.99,372.21 332.90,372.00 332.99,371.79 333.20,371.70 333.41,371.79 333.50,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0168" type="pole" color="90,90,100" fill="1" layer="4" shape="333.82,382.33 333.78,382.42 333.70,382.45 333.62,382.42 333.58,382.33 333.62,382.25 333.70,382.21 333.78,382.25 333.82,382.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0420" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,436.90 336.61,437.11 336.40,437.20 336.19,437.11 336.10,436.90 336.19,436.69 336.40,436.60 336.61,436.69 336.70,436.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0421" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,422.90 336.61,423.11 336.40,423.20 336.19,423.11 336.10,422.90 336.19,422.69 336.40,422.60 336.61,422.69 336.70,422.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0169" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,433.23 336.98,433.32 336.90,433.35 336.82,433.32 336.78,433.23 336.82,433.15 336.90,433.11 336.98,433.15 337.02,433.23">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0422" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,554.00 367.01,554.21 366.80,554.30 366.59,554.21 366.50,554.00 366.59,553.79 366.80,553.70 367.01,553.79 367.10,554.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0423" type="tree" color="46,125,50" fill="1" layer="3" shape="367.10,568.00 367.01,568.21 366.80,568.30 366.59,568.21 366.50,568.00 366.59,567.79 366.80,567.70 367.01,567.79 367.10,568.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0424" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,483.10 363.81,483.31 363.60,483.40 363.39,483.31 363.30,483.10 363.39,482.89 363.60,482.80 363.81,482.89 363.90,483.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0425" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,497.10 363.81,497.31 363.60,497.40 363.39,497.31 363.30,497.10 363.39,496.89 363.60,496.80 363.81,496.89 363.90,497.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0426" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,511.10 363.81,511.31 363.60,511.40 363.39,511.31 363.30,511.10 363.39,510.89 363.60,510.80 363.81,510.89 363.90,511.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0427" type="tree" color="46,125,50" fill="1" layer="3" shape="363.90,525.10 363.81,525.31 363.60,525.40 363.39,525.31 363.30,525.10 363.39,524.89 363.60,524.80 363.81,524.89 363.90,525.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0170" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,486.77 363.18,486.85 363.10,486.89 363.02,486.85 362.98,486.77 363.02,486.68 363.10,486.65 363.18,486.68 363.22,486.77">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0171" type="pole" color="90,90,100" fill="1" layer="4" shape="363.22,518.77 363.18,518.85 363.10,518.89 363.02,518.85 362.98,518.77 363.02,518.68 363.10,518.65 363.18,518.68 363.22,518.77">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0428" type="tree" color="46,125,50" fill="1" layer="3" shape="424.30,446.90 424.21,447.11 424.00,447.20 423.79,447.11 423.70,446.90 423.79,446.69 424.00,446.60 424.21,446.69 424.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0429" type="tree" color="46,125,50" fill="1" layer="3" shape="438.30,446.90 438.21,447.11 438.00,447.20 437.79,447.11 437.70,446.90 437.79,446.69 438.00,446.60 438.21,446.69 438.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0430" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,450.10 377.01,450.31 376.80,450.40 376.59,450.31 376.50,450.10 376.59,449.89 376.80,449.80 377.01,449.89 377.10,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0431" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,450.10 391.01,450.31 390.80,450.40 390.59,450.31 390.50,450.10 390.59,449.89 390.80,449.80 391.01,449.89 391.10,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0172" type="pole" color="90,90,100" fill="1" layer="4" shape="380.59,450.60 380.55,450.68 380.47,450.72 380.38,450.68 380.35,450.60 380.38,450.52 380.47,450.48 380.55,450.52 380.59,450.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0432" type="tree" color="46,125,50" fill="1" layer="3" shape="326.70,599.90 326.61,600.11 326.40,600.20 326.19,600.11 326.10,599.90 326.19,599.69 326.40,599.60 326.61,599.69 326.70,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0433" type="tree" color="46,125,50" fill="1" layer="3" shape="312.70,599.90 312.61,600.11 312.40,600.20 312.19,600.11 312.10,599.90 312.19,599.69 312.40,599.60 312.61,599.69 312.70,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0173" type="pole" color="90,90,100" fill="1" layer="4" shape="322.85,599.40 322.82,599.48 322.73,599.52 322.65,599.48 322.61,599.40 322.65,599.32 322.73,599.28 322.82,599.32 322.85,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0434" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,496.00 333.41,496.21 333.20,496.30 332.99,496.21 332.90,496.00 332.99,495.79 333.20,495.70 333.41,495.79 333.50,496.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0435" type="tree" color="46,125,50" fill="1" layer="3" shape="333.50,482.00 333.41,482.21 333.20,482.30 332.99,482.21 332.90,482.00 332.99,481.79 333.20,481.70 333.41,481.79 333.50,482.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0436" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,570.10 336.61,570.31 336.40,570.40 336.19,570.31 336.10,570.10 336.19,569.89 336.40,569.80 336.61,569.89 336.70,570.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0437" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,556.10 336.61,556.31 336.40,556.40 336.19,556.31 336.10,556.10 336.19,555.89 336.40,555.80 336.61,555.89 336.70,556.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0438" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,542.10 336.61,542.31 336.40,542.40 336.19,542.31 336.10,542.10 336.19,541.89 336.40,541.80 336.61,541.89 336.70,542.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0439" type="tree" color="46,125,50" fill="1" layer="3" shape="336.70,528.10 336.61,528.31 336.40,528.40 336.19,528.31 336.10,528.10 336.19,527.89 336.40,527.80 336.61,527.89 336.70,528.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0174" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,566.43 336.98,566.52 336.90,566.55 336.82,566.52 336.78,566.43 336.82,566.35 336.90,566.31 336.98,566.35 337.02,566.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0175" type="pole" color="90,90,100" fill="1" layer="4" shape="337.02,534.43 336.98,534.52 336.90,534.55 336.82,534.52 336.78,534.43 336.82,534.35 336.90,534.31 336.98,534.35 337.02,534.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0440" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,580.10 377.01,580.31 376.80,580.40 376.59,580.31 376.50,580.10 376.59,579.89 376.80,579.80 377.01,579.89 377.10,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0441" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,580.10 391.01,580.31 390.80,580.40 390.59,580.31 390.50,580.10 390.59,579.89 390.80,579.80 391.01,579.89 391.10,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0442" type="tree" color="46,125,50" fill="1" layer="3" shape="405.10,580.10 405.01,580.31 404.80,580.40 404.59,580.31 404.50,580.10 404.59,579.89 404.80,579.80 405.01,579.89 405.10,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0443" type="tree" color="46,125,50" fill="1" layer="3" shape="419.10,580.10 419.01,580.31 418.80,580.40 418.59,580.31 418.50,580.10 418.59,579.89 418.80,579.80 419.01,579.89 419.10,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0444" type="tree" color="46,125,50" fill="1" layer="3" shape="433.10,580.10 433.01,580.31 432.80,580.40 432.59,580.31 432.50,580.10 432.59,579.89 432.80,579.80 433.01,579.89 433.10,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0176" type="pole" color="90,90,100" fill="1" layer="4" shape="380.59,580.60 380.55,580.68 380.47,580.72 380.38,580.68 380.35,580.60 380.38,580.52 380.47,580.48 380.55,580.52 380.59,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0177" type="pole" color="90,90,100" fill="1" layer="4" shape="412.59,580.60 412.55,580.68 412.47,580.72 412.38,580.68 412.35,580.60 412.38,580.52 412.47,580.48 412.55,580.52 412.59,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0445" type="tree" color="46,125,50" fill="1" layer="3" shape="436.70,9.90 436.61,10.11 436.40,10.20 436.19,10.11 436.10,9.90 436.19,9.69 436.40,9.60 436.61,9.69 436.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0446" type="tree" color="46,125,50" fill="1" layer="3" shape="422.70,9.90 422.61,10.11 422.40,10.20 422.19,10.11 422.10,9.90 422.19,9.69 422.40,9.60 422.61,9.69 422.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0447" type="tree" color="46,125,50" fill="1" layer="3" shape="408.70,9.90 408.61,10.11 408.40,10.20 408.19,10.11 408.10,9.90 408.19,9.69 408.40,9.60 408.61,9.69 408.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0448" type="tree" color="46,125,50" fill="1" layer="3" shape="394.70,9.90 394.61,10.11 394.40,10.20 394.19,10.11 394.10,9.90 394.19,9.69 394.40,9.60 394.61,9.69 394.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0449" type="tree" color="46,125,50" fill="1" layer="3" shape="380.70,9.90 380.61,10.11 380.40,10.20 380.19,10.11 380.10,9.90 380.19,9.69 380.40,9.60 380.61,9.69 380.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0178" type="pole" color="90,90,100" fill="1" layer="4" shape="432.85,9.40 432.82,9.48 432.73,9.52 432.65,9.48 432.61,9.40 432.65,9.32 432.73,9.28 432.82,9.32 432.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0179" type="pole" color="90,90,100" fill="1" layer="4" shape="400.85,9.40 400.82,9.48 400.73,9.52 400.65,9.48 400.61,9.40 400.65,9.32 400.73,9.28 400.82,9.32 400.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0450" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,94.00 473.31,94.21 473.10,94.30 472.89,94.21 472.80,94.00 472.89,93.79 473.10,93.70 473.31,93.79 473.40,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0451" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,108.00 473.31,108.21 473.10,108.30 472.89,108.21 472.80,108.00 472.89,107.79 473.10,107.70 473.31,107.79 473.40,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0180" type="pole" color="90,90,100" fill="1" layer="4" shape="472.72,97.67 472.68,97.75 472.60,97.79 472.52,97.75 472.48,97.67 472.52,97.58 472.60,97.55 472.68,97.58 472.72,97.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0452" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,20.40 470.11,20.61 469.90,20.70 469.69,20.61 469.60,20.40 469.69,20.19 469.90,20.10 470.11,20.19 470.20,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0453" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,34.40 470.11,34.61 469.90,34.70 469.69,34.61 469.60,34.40 469.69,34.19 469.90,34.10 470.11,34.19 470.20,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0454" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,48.40 470.11,48.61 469.90,48.70 469.69,48.61 469.60,48.40 469.69,48.19 469.90,48.10 470.11,48.19 470.20,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0455" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,62.40 470.11,62.61 469.90,62.70 469.69,62.61 469.60,62.40 469.69,62.19 469.90,62.10 470.11,62.19 470.20,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0181" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,24.07 469.48,24.15 469.40,24.19 469.32,24.15 469.28,24.07 469.32,23.98 469.40,23.95 469.48,23.98 469.52,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0182" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,56.07 469.48,56.15 469.40,56.19 469.32,56.15 469.28,56.07 469.32,55.98 469.40,55.95 469.48,55.98 469.52,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0456" type="tree" color="46,125,50" fill="1" layer="3" shape="480.70,-9.90 480.61,-9.69 480.40,-9.60 480.19,-9.69 480.10,-9.90 480.19,-10.11 480.40,-10.20 480.61,-10.11 480.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0457" type="tree" color="46,125,50" fill="1" layer="3" shape="494.70,-9.90 494.61,-9.69 494.40,-9.60 494.19,-9.69 494.10,-9.90 494.19,-10.11 494.40,-10.20 494.61,-10.11 494.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0458" type="tree" color="46,125,50" fill="1" layer="3" shape="508.70,-9.90 508.61,-9.69 508.40,-9.60 508.19,-9.69 508.10,-9.90 508.19,-10.11 508.40,-10.20 508.61,-10.11 508.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0459" type="tree" color="46,125,50" fill="1" layer="3" shape="522.70,-9.90 522.61,-9.69 522.40,-9.60 522.19,-9.69 522.10,-9.90 522.19,-10.11 522.40,-10.20 522.61,-10.11 522.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0460" type="tree" color="46,125,50" fill="1" layer="3" shape="536.70,-9.90 536.61,-9.69 536.40,-9.60 536.19,-9.69 536.10,-9.90 536.19,-10.11 536.40,-10.20 536.61,-10.11 536.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0461" type="tree" color="46,125,50" fill="1" layer="3" shape="550.70,-9.90 550.61,-9.69 550.40,-9.60 550.19,-9.69 550.10,-9.90 550.19,-10.11 550.40,-10.20 550.61,-10.11 550.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0183" type="pole" color="90,90,100" fill="1" layer="4" shape="484.19,-9.40 484.15,-9.32 484.07,-9.28 483.98,-9.32 483.95,-9.40 483.98,-9.48 484.07,-9.52 484.15,-9.48 484.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0184" type="pole" color="90,90,100" fill="1" layer="4" shape="516.19,-9.40 516.15,-9.32 516.07,-9.28 515.98,-9.32 515.95,-9.40 515.98,-9.48 516.07,-9.52 516.15,-9.48 516.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0185" type="pole" color="90,90,100" fill="1" layer="4" shape="548.19,-9.40 548.15,-9.32 548.07,-9.28 547.98,-9.32 547.95,-9.40 547.98,-9.48 548.07,-9.52 548.15,-9.48 548.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0462" type="tree" color="46,125,50" fill="1" layer="3" shape="436.70,136.20 436.61,136.41 436.40,136.50 436.19,136.41 436.10,136.20 436.19,135.99 436.40,135.90 436.61,135.99 436.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0463" type="tree" color="46,125,50" fill="1" layer="3" shape="422.70,136.20 422.61,136.41 422.40,136.50 422.19,136.41 422.10,136.20 422.19,135.99 422.40,135.90 422.61,135.99 422.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0464" type="tree" color="46,125,50" fill="1" layer="3" shape="408.70,136.20 408.61,136.41 408.40,136.50 408.19,136.41 408.10,136.20 408.19,135.99 408.40,135.90 408.61,135.99 408.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0465" type="tree" color="46,125,50" fill="1" layer="3" shape="394.70,136.20 394.61,136.41 394.40,136.50 394.19,136.41 394.10,136.20 394.19,135.99 394.40,135.90 394.61,135.99 394.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0466" type="tree" color="46,125,50" fill="1" layer="3" shape="380.70,136.20 380.61,136.41 380.40,136.50 380.19,136.41 380.10,136.20 380.19,135.99 380.40,135.90 380.61,135.99 380.70,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0186" type="pole" color="90,90,100" fill="1" layer="4" shape="432.85,135.70 432.82,135.78 432.73,135.82 432.65,135.78 432.61,135.70 432.65,135.62 432.73,135.58 432.82,135.62 432.85,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0187" type="pole" color="90,90,100" fill="1" layer="4" shape="400.85,135.70 400.82,135.78 400.73,135.82 400.65,135.78 400.61,135.70 400.65,135.62 400.73,135.58 400.82,135.62 400.85,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0467" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,36.00 447.11,36.21 446.90,36.30 446.69,36.21 446.60,36.00 446.69,35.79 446.90,35.70 447.11,35.79 447.20,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0468" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,22.00 447.11,22.21 446.90,22.30 446.69,22.21 446.60,22.00 446.69,21.79 446.90,21.70 447.11,21.79 447.20,22.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0469" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,113.30 450.31,113.51 450.10,113.60 449.89,113.51 449.80,113.30 449.89,113.09 450.10,113.00 450.31,113.09 450.40,113.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0470" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,99.30 450.31,99.51 450.10,99.60 449.89,99.51 449.80,99.30 449.89,99.09 450.10,99.00 450.31,99.09 450.40,99.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0471" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,85.30 450.31,85.51 450.10,85.60 449.89,85.51 449.80,85.30 449.89,85.09 450.10,85.00 450.31,85.09 450.40,85.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0472" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,71.30 450.31,71.51 450.10,71.60 449.89,71.51 449.80,71.30 449.89,71.09 450.10,71.00 450.31,71.09 450.40,71.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0188" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,109.63 450.68,109.72 450.60,109.75 450.52,109.72 450.48,109.63 450.52,109.55 450.60,109.51 450.68,109.55 450.72,109.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0189" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,77.63 450.68,77.72 450.60,77.75 450.52,77.72 450.48,77.63 450.52,77.55 450.60,77.51 450.68,77.55 450.72,77.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0473" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,204.00 473.31,204.21 473.10,204.30 472.89,204.21 472.80,204.00 472.89,203.79 473.10,203.70 473.31,203.79 473.40,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0474" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,218.00 473.31,218.21 473.10,218.30 472.89,218.21 472.80,218.00 472.89,217.79 473.10,217.70 473.31,217.79 473.40,218.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0475" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,146.70 470.11,146.91 469.90,147.00 469.69,146.91 469.60,146.70 469.69,146.49 469.90,146.40 470.11,146.49 470.20,146.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0476" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,160.70 470.11,160.91 469.90,161.00 469.69,160.91 469.60,160.70 469.69,160.49 469.90,160.40 470.11,160.49 470.20,160.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0477" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,174.70 470.11,174.91 469.90,175.00 469.69,174.91 469.60,174.70 469.69,174.49 469.90,174.40 470.11,174.49 470.20,174.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0190" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,150.37 469.48,150.45 469.40,150.49 469.32,150.45 469.28,150.37 469.32,150.28 469.40,150.25 469.48,150.28 469.52,150.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0478" type="tree" color="46,125,50" fill="1" layer="3" shape="483.90,123.80 483.81,124.01 483.60,124.10 483.39,124.01 483.30,123.80 483.39,123.59 483.60,123.50 483.81,123.59 483.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0479" type="tree" color="46,125,50" fill="1" layer="3" shape="497.90,123.80 497.81,124.01 497.60,124.10 497.39,124.01 497.30,123.80 497.39,123.59 497.60,123.50 497.81,123.59 497.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0480" type="tree" color="46,125,50" fill="1" layer="3" shape="511.90,123.80 511.81,124.01 511.60,124.10 511.39,124.01 511.30,123.80 511.39,123.59 511.60,123.50 511.81,123.59 511.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0481" type="tree" color="46,125,50" fill="1" layer="3" shape="525.90,123.80 525.81,124.01 525.60,124.10 525.39,124.01 525.30,123.80 525.39,123.59 525.60,123.50 525.81,123.59 525.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0482" type="tree" color="46,125,50" fill="1" layer="3" shape="539.90,123.80 539.81,124.01 539.60,124.10 539.39,124.01 539.30,123.80 539.39,123.59 539.60,123.50 539.81,123.59 539.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0483" type="tree" color="46,125,50" fill="1" layer="3" shape="553.90,123.80 553.81,124.01 553.60,124.10 553.39,124.01 553.30,123.80 553.39,123.59 553.60,123.50 553.81,123.59 553.90,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0191" type="pole" color="90,90,100" fill="1" layer="4" shape="487.39,124.30 487.35,124.38 487.27,124.42 487.18,124.38 487.15,124.30 487.18,124.22 487.27,124.18 487.35,124.22 487.39,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0192" type="pole" color="90,90,100" fill="1" layer="4" shape="519.39,124.30 519.35,124.38 519.27,124.42 519.18,124.38 519.15,124.30 519.18,124.22 519.27,124.18 519.35,124.22 519.39,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0193" type="pole" color="90,90,100" fill="1" layer="4" shape="551.39,124.30 551.35,124.38 551.27,124.42 551.18,124.38 551.15,124.30 551.18,124.22 551.27,124.18 551.35,124.22 551.39,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0484" type="tree" color="46,125,50" fill="1" layer="3" shape="386.30,253.10 386.21,253.31 386.00,253.40 385.79,253.31 385.70,253.10 385.79,252.89 386.00,252.80 386.21,252.89 386.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0485" type="tree" color="46,125,50" fill="1" layer="3" shape="436.70,249.90 436.61,250.11 436.40,250.20 436.19,250.11 436.10,249.90 436.19,249.69 436.40,249.60 436.61,249.69 436.70,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0486" type="tree" color="46,125,50" fill="1" layer="3" shape="422.70,249.90 422.61,250.11 422.40,250.20 422.19,250.11 422.10,249.90 422.19,249.69 422.40,249.60 422.61,249.69 422.70,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0194" type="pole" color="90,90,100" fill="1" layer="4" shape="432.85,249.40 432.82,249.48 432.73,249.52 432.65,249.48 432.61,249.40 432.65,249.32 432.73,249.28 432.82,249.32 432.85,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0487" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,166.00 447.11,166.21 446.90,166.30 446.69,166.21 446.60,166.00 446.69,165.79 446.90,165.70 447.11,165.79 447.20,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0488" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,152.00 447.11,152.21 446.90,152.30 446.69,152.21 446.60,152.00 446.69,151.79 446.90,151.70 447.11,151.79 447.20,152.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0195" type="pole" color="90,90,100" fill="1" layer="4" shape="447.52,162.33 447.48,162.42 447.40,162.45 447.32,162.42 447.28,162.33 447.32,162.25 447.40,162.21 447.48,162.25 447.52,162.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0489" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,216.40 450.31,216.61 450.10,216.70 449.89,216.61 449.80,216.40 449.89,216.19 450.10,216.10 450.31,216.19 450.40,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0490" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,202.40 450.31,202.61 450.10,202.70 449.89,202.61 449.80,202.40 449.89,202.19 450.10,202.10 450.31,202.19 450.40,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0196" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,212.73 450.68,212.82 450.60,212.85 450.52,212.82 450.48,212.73 450.52,212.65 450.60,212.61 450.68,212.65 450.72,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0491" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,314.00 473.31,314.21 473.10,314.30 472.89,314.21 472.80,314.00 472.89,313.79 473.10,313.70 473.31,313.79 473.40,314.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0492" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,328.00 473.31,328.21 473.10,328.30 472.89,328.21 472.80,328.00 472.89,327.79 473.10,327.70 473.31,327.79 473.40,328.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0197" type="pole" color="90,90,100" fill="1" layer="4" shape="472.72,317.67 472.68,317.75 472.60,317.79 472.52,317.75 472.48,317.67 472.52,317.58 472.60,317.55 472.68,317.58 472.72,317.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0493" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,263.60 470.11,263.81 469.90,263.90 469.69,263.81 469.60,263.60 469.69,263.39 469.90,263.30 470.11,263.39 470.20,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0494" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,277.60 470.11,277.81 469.90,277.90 469.69,277.81 469.60,277.60 469.69,277.39 469.90,277.30 470.11,277.39 470.20,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0198" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,267.27 469.48,267.35 469.40,267.39 469.32,267.35 469.28,267.27 469.32,267.18 469.40,267.15 469.48,267.18 469.52,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0495" type="tree" color="46,125,50" fill="1" layer="3" shape="534.30,226.90 534.21,227.11 534.00,227.20 533.79,227.11 533.70,226.90 533.79,226.69 534.00,226.60 534.21,226.69 534.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0496" type="tree" color="46,125,50" fill="1" layer="3" shape="548.30,226.90 548.21,227.11 548.00,227.20 547.79,227.11 547.70,226.90 547.79,226.69 548.00,226.60 548.21,226.69 548.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0199" type="pole" color="90,90,100" fill="1" layer="4" shape="537.79,227.40 537.75,227.48 537.67,227.52 537.58,227.48 537.55,227.40 537.58,227.32 537.67,227.28 537.75,227.32 537.79,227.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0497" type="tree" color="46,125,50" fill="1" layer="3" shape="483.90,230.10 483.81,230.31 483.60,230.40 483.39,230.31 483.30,230.10 483.39,229.89 483.60,229.80 483.81,229.89 483.90,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0498" type="tree" color="46,125,50" fill="1" layer="3" shape="497.90,230.10 497.81,230.31 497.60,230.40 497.39,230.31 497.30,230.10 497.39,229.89 497.60,229.80 497.81,229.89 497.90,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0200" type="pole" color="90,90,100" fill="1" layer="4" shape="487.39,230.60 487.35,230.68 487.27,230.72 487.18,230.68 487.15,230.60 487.18,230.52 487.27,230.48 487.35,230.52 487.39,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0499" type="tree" color="46,125,50" fill="1" layer="3" shape="436.70,356.20 436.61,356.41 436.40,356.50 436.19,356.41 436.10,356.20 436.19,355.99 436.40,355.90 436.61,355.99 436.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0500" type="tree" color="46,125,50" fill="1" layer="3" shape="422.70,356.20 422.61,356.41 422.40,356.50 422.19,356.41 422.10,356.20 422.19,355.99 422.40,355.90 422.61,355.99 422.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0501" type="tree" color="46,125,50" fill="1" layer="3" shape="408.70,356.20 408.61,356.41 408.40,356.50 408.19,356.41 408.10,356.20 408.19,355.99 408.40,355.90 408.61,355.99 408.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0502" type="tree" color="46,125,50" fill="1" layer="3" shape="394.70,356.20 394.61,356.41 394.40,356.50 394.19,356.41 394.10,356.20 394.19,355.99 394.40,355.90 394.61,355.99 394.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0503" type="tree" color="46,125,50" fill="1" layer="3" shape="380.70,356.20 380.61,356.41 380.40,356.50 380.19,356.41 380.10,356.20 380.19,355.99 380.40,355.90 380.61,355.99 380.70,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0201" type="pole" color="90,90,100" fill="1" layer="4" shape="432.85,355.70 432.82,355.78 432.73,355.82 432.65,355.78 432.61,355.70 432.65,355.62 432.73,355.58 432.82,355.62 432.85,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0202" type="pole" color="90,90,100" fill="1" layer="4" shape="400.85,355.70 400.82,355.78 400.73,355.82 400.65,355.78 400.61,355.70 400.65,355.62 400.73,355.58 400.82,355.62 400.85,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0504" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,276.00 447.11,276.21 446.90,276.30 446.69,276.21 446.60,276.00 446.69,275.79 446.90,275.70 447.11,275.79 447.20,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0505" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,262.00 447.11,262.21 446.90,262.30 446.69,262.21 446.60,262.00 446.69,261.79 446.90,261.70 447.11,261.79 447.20,262.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0506" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,333.30 450.31,333.51 450.10,333.60 449.89,333.51 449.80,333.30 449.89,333.09 450.10,333.00 450.31,333.09 450.40,333.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0507" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,319.30 450.31,319.51 450.10,319.60 449.89,319.51 449.80,319.30 449.89,319.09 450.10,319.00 450.31,319.09 450.40,319.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0508" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,305.30 450.31,305.51 450.10,305.60 449.89,305.51 449.80,305.30 449.89,305.09 450.10,305.00 450.31,305.09 450.40,305.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0203" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,329.63 450.68,329.72 450.60,329.75 450.52,329.72 450.48,329.63 450.52,329.55 450.60,329.51 450.68,329.55 450.72,329.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0509" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,424.00 473.31,424.21 473.10,424.30 472.89,424.21 472.80,424.00 472.89,423.79 473.10,423.70 473.31,423.79 473.40,424.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0510" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,438.00 473.31,438.21 473.10,438.30 472.89,438.21 472.80,438.00 472.89,437.79 473.10,437.70 473.31,437.79 473.40,438.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0511" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,366.70 470.11,366.91 469.90,367.00 469.69,366.91 469.60,366.70 469.69,366.49 469.90,366.40 470.11,366.49 470.20,366.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0512" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,380.70 470.11,380.91 469.90,381.00 469.69,380.91 469.60,380.70 469.69,380.49 469.90,380.40 470.11,380.49 470.20,380.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0513" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,394.70 470.11,394.91 469.90,395.00 469.69,394.91 469.60,394.70 469.69,394.49 469.90,394.40 470.11,394.49 470.20,394.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0204" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,370.37 469.48,370.45 469.40,370.49 469.32,370.45 469.28,370.37 469.32,370.28 469.40,370.25 469.48,370.28 469.52,370.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0514" type="tree" color="46,125,50" fill="1" layer="3" shape="483.90,343.80 483.81,344.01 483.60,344.10 483.39,344.01 483.30,343.80 483.39,343.59 483.60,343.50 483.81,343.59 483.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0515" type="tree" color="46,125,50" fill="1" layer="3" shape="497.90,343.80 497.81,344.01 497.60,344.10 497.39,344.01 497.30,343.80 497.39,343.59 497.60,343.50 497.81,343.59 497.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0516" type="tree" color="46,125,50" fill="1" layer="3" shape="511.90,343.80 511.81,344.01 511.60,344.10 511.39,344.01 511.30,343.80 511.39,343.59 511.60,343.50 511.81,343.59 511.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0517" type="tree" color="46,125,50" fill="1" layer="3" shape="525.90,343.80 525.81,344.01 525.60,344.10 525.39,344.01 525.30,343.80 525.39,343.59 525.60,343.50 525.81,343.59 525.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0518" type="tree" color="46,125,50" fill="1" layer="3" shape="539.90,343.80 539.81,344.01 539.60,344.10 539.39,344.01 539.30,343.80 539.39,343.59 539.60,343.50 539.81,343.59 539.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0519" type="tree" color="46,125,50" fill="1" layer="3" shape="553.90,343.80 553.81,344.01 553.60,344.10 553.39,344.01 553.30,343.80 553.39,343.59 553.60,343.50 553.81,343.59 553.90,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0205" type="pole" color="90,90,100" fill="1" layer="4" shape="487.39,344.30 487.35,344.38 487.27,344.42 487.18,344.38 487.15,344.30 487.18,344.22 487.27,344.18 487.35,344.22 487.39,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0206" type="pole" color="90,90,100" fill="1" layer="4" shape="519.39,344.30 519.35,344.38 519.27,344.42 519.18,344.38 519.15,344.30 519.18,344.22 519.27,344.18 519.35,344.22 519.39,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0207" type="pole" color="90,90,100" fill="1" layer="4" shape="551.39,344.30 551.35,344.38 551.27,344.42 551.18,344.38 551.15,344.30 551.18,344.22 551.27,344.18 551.35,344.22 551.39,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0520" type="tree" color="46,125,50" fill="1" layer="3" shape="386.30,473.10 386.21,473.31 386.00,473.40 385.79,473.31 385.70,473.10 385.79,472.89 386.00,472.80 386.21,472.89 386.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0521" type="tree" color="46,125,50" fill="1" layer="3" shape="436.70,469.90 436.61,470.11 436.40,470.20 436.19,470.11 436.10,469.90 436.19,469.69 436.40,469.60 436.61,469.69 436.70,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0522" type="tree" color="46,125,50" fill="1" layer="3" shape="422.70,469.90 422.61,470.11 422.40,470.20 422.19,470.11 422.10,469.90 422.19,469.69 422.40,469.60 422.61,469.69 422.70,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0208" type="pole" color="90,90,100" fill="1" layer="4" shape="432.85,469.40 432.82,469.48 432.73,469.52 432.65,469.48 432.61,469.40 432.65,469.32 432.73,469.28 432.82,469.32 432.85,469.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0523" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,386.00 447.11,386.21 446.90,386.30 446.69,386.21 446.60,386.00 446.69,385.79 446.90,385.70 447.11,385.79 447.20,386.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0524" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,372.00 447.11,372.21 446.90,372.30 446.69,372.21 446.60,372.00 446.69,371.79 446.90,371.70 447.11,371.79 447.20,372.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0209" type="pole" color="90,90,100" fill="1" layer="4" shape="447.52,382.33 447.48,382.42 447.40,382.45 447.32,382.42 447.28,382.33 447.32,382.25 447.40,382.21 447.48,382.25 447.52,382.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0525" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,436.40 450.31,436.61 450.10,436.70 449.89,436.61 449.80,436.40 449.89,436.19 450.10,436.10 450.31,436.19 450.40,436.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0526" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,422.40 450.31,422.61 450.10,422.70 449.89,422.61 449.80,422.40 449.89,422.19 450.10,422.10 450.31,422.19 450.40,422.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0210" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,432.73 450.68,432.82 450.60,432.85 450.52,432.82 450.48,432.73 450.52,432.65 450.60,432.61 450.68,432.65 450.72,432.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0527" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,554.00 473.31,554.21 473.10,554.30 472.89,554.21 472.80,554.00 472.89,553.79 473.10,553.70 473.31,553.79 473.40,554.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0528" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,568.00 473.31,568.21 473.10,568.30 472.89,568.21 472.80,568.00 472.89,567.79 473.10,567.70 473.31,567.79 473.40,568.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0529" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,483.60 470.11,483.81 469.90,483.90 469.69,483.81 469.60,483.60 469.69,483.39 469.90,483.30 470.11,483.39 470.20,483.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0530" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,497.60 470.11,497.81 469.90,497.90 469.69,497.81 469.60,497.60 469.69,497.39 469.90,497.30 470.11,497.39 470.20,497.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0531" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,511.60 470.11,511.81 469.90,511.90 469.69,511.81 469.60,511.60 469.69,511.39 469.90,511.30 470.11,511.39 470.20,511.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0532" type="tree" color="46,125,50" fill="1" layer="3" shape="470.20,525.60 470.11,525.81 469.90,525.90 469.69,525.81 469.60,525.60 469.69,525.39 469.90,525.30 470.11,525.39 470.20,525.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0211" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,487.27 469.48,487.35 469.40,487.39 469.32,487.35 469.28,487.27 469.32,487.18 469.40,487.15 469.48,487.18 469.52,487.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0212" type="pole" color="90,90,100" fill="1" layer="4" shape="469.52,519.27 469.48,519.35 469.40,519.39 469.32,519.35 469.28,519.27 469.32,519.18 469.40,519.15 469.48,519.18 469.52,519.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0533" type="tree" color="46,125,50" fill="1" layer="3" shape="534.30,446.90 534.21,447.11 534.00,447.20 533.79,447.11 533.70,446.90 533.79,446.69 534.00,446.60 534.21,446.69 534.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0534" type="tree" color="46,125,50" fill="1" layer="3" shape="548.30,446.90 548.21,447.11 548.00,447.20 547.79,447.11 547.70,446.90 547.79,446.69 548.00,446.60 548.21,446.69 548.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0213" type="pole" color="90,90,100" fill="1" layer="4" shape="537.79,447.40 537.75,447.48 537.67,447.52 537.58,447.48 537.55,447.40 537.58,447.32 537.67,447.28 537.75,447.32 537.79,447.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0535" type="tree" color="46,125,50" fill="1" layer="3" shape="483.90,450.10 483.81,450.31 483.60,450.40 483.39,450.31 483.30,450.10 483.39,449.89 483.60,449.80 483.81,449.89 483.90,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0536" type="tree" color="46,125,50" fill="1" layer="3" shape="497.90,450.10 497.81,450.31 497.60,450.40 497.39,450.31 497.30,450.10 497.39,449.89 497.60,449.80 497.81,449.89 497.90,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0214" type="pole" color="90,90,100" fill="1" layer="4" shape="487.39,450.60 487.35,450.68 487.27,450.72 487.18,450.68 487.15,450.60 487.18,450.52 487.27,450.48 487.35,450.52 487.39,450.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0537" type="tree" color="46,125,50" fill="1" layer="3" shape="386.30,603.10 386.21,603.31 386.00,603.40 385.79,603.31 385.70,603.10 385.79,602.89 386.00,602.80 386.21,602.89 386.30,603.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0538" type="tree" color="46,125,50" fill="1" layer="3" shape="439.90,599.90 439.81,600.11 439.60,600.20 439.39,600.11 439.30,599.90 439.39,599.69 439.60,599.60 439.81,599.69 439.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0539" type="tree" color="46,125,50" fill="1" layer="3" shape="425.90,599.90 425.81,600.11 425.60,600.20 425.39,600.11 425.30,599.90 425.39,599.69 425.60,599.60 425.81,599.69 425.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0540" type="tree" color="46,125,50" fill="1" layer="3" shape="411.90,599.90 411.81,600.11 411.60,600.20 411.39,600.11 411.30,599.90 411.39,599.69 411.60,599.60 411.81,599.69 411.90,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0215" type="pole" color="90,90,100" fill="1" layer="4" shape="436.05,599.40 436.02,599.48 435.93,599.52 435.85,599.48 435.81,599.40 435.85,599.32 435.93,599.28 436.02,599.32 436.05,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0541" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,496.00 447.11,496.21 446.90,496.30 446.69,496.21 446.60,496.00 446.69,495.79 446.90,495.70 447.11,495.79 447.20,496.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0542" type="tree" color="46,125,50" fill="1" layer="3" shape="447.20,482.00 447.11,482.21 446.90,482.30 446.69,482.21 446.60,482.00 446.69,481.79 446.90,481.70 447.11,481.79 447.20,482.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0543" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,569.60 450.31,569.81 450.10,569.90 449.89,569.81 449.80,569.60 449.89,569.39 450.10,569.30 450.31,569.39 450.40,569.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0544" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,555.60 450.31,555.81 450.10,555.90 449.89,555.81 449.80,555.60 449.89,555.39 450.10,555.30 450.31,555.39 450.40,555.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0545" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,541.60 450.31,541.81 450.10,541.90 449.89,541.81 449.80,541.60 449.89,541.39 450.10,541.30 450.31,541.39 450.40,541.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0546" type="tree" color="46,125,50" fill="1" layer="3" shape="450.40,527.60 450.31,527.81 450.10,527.90 449.89,527.81 449.80,527.60 449.89,527.39 450.10,527.30 450.31,527.39 450.40,527.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0216" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,565.93 450.68,566.02 450.60,566.05 450.52,566.02 450.48,565.93 450.52,565.85 450.60,565.81 450.68,565.85 450.72,565.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0217" type="pole" color="90,90,100" fill="1" layer="4" shape="450.72,533.93 450.68,534.02 450.60,534.05 450.52,534.02 450.48,533.93 450.52,533.85 450.60,533.81 450.68,533.85 450.72,533.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0547" type="tree" color="46,125,50" fill="1" layer="3" shape="483.90,580.10 483.81,580.31 483.60,580.40 483.39,580.31 483.30,580.10 483.39,579.89 483.60,579.80 483.81,579.89 483.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0548" type="tree" color="46,125,50" fill="1" layer="3" shape="497.90,580.10 497.81,580.31 497.60,580.40 497.39,580.31 497.30,580.10 497.39,579.89 497.60,579.80 497.81,579.89 497.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0549" type="tree" color="46,125,50" fill="1" layer="3" shape="511.90,580.10 511.81,580.31 511.60,580.40 511.39,580.31 511.30,580.10 511.39,579.89 511.60,579.80 511.81,579.89 511.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0550" type="tree" color="46,125,50" fill="1" layer="3" shape="525.90,580.10 525.81,580.31 525.60,580.40 525.39,580.31 525.30,580.10 525.39,579.89 525.60,579.80 525.81,579.89 525.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0551" type="tree" color="46,125,50" fill="1" layer="3" shape="539.90,580.10 539.81,580.31 539.60,580.40 539.39,580.31 539.30,580.10 539.39,579.89 539.60,579.80 539.81,579.89 539.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0552" type="tree" color="46,125,50" fill="1" layer="3" shape="553.90,580.10 553.81,580.31 553.60,580.40 553.39,580.31 553.30,580.10 553.39,579.89 553.60,579.80 553.81,579.89 553.90,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0218" type="pole" color="90,90,100" fill="1" layer="4" shape="487.39,580.60 487.35,580.68 487.27,580.72 487.18,580.68 487.15,580.60 487.18,580.52 487.27,580.48 487.35,580.52 487.39,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0219" type="pole" color="90,90,100" fill="1" layer="4" shape="519.39,580.60 519.35,580.68 519.27,580.72 519.18,580.68 519.15,580.60 519.18,580.52 519.27,580.48 519.35,580.52 519.39,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0220" type="pole" color="90,90,100" fill="1" layer="4" shape="551.39,580.60 551.35,580.68 551.27,580.72 551.18,580.68 551.15,580.60 551.18,580.52 551.27,580.48 551.35,580.52 551.39,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0553" type="tree" color="46,125,50" fill="1" layer="3" shape="553.60,9.90 553.51,10.11 553.30,10.20 553.09,10.11 553.00,9.90 553.09,9.69 553.30,9.60 553.51,9.69 553.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0554" type="tree" color="46,125,50" fill="1" layer="3" shape="539.60,9.90 539.51,10.11 539.30,10.20 539.09,10.11 539.00,9.90 539.09,9.69 539.30,9.60 539.51,9.69 539.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0555" type="tree" color="46,125,50" fill="1" layer="3" shape="525.60,9.90 525.51,10.11 525.30,10.20 525.09,10.11 525.00,9.90 525.09,9.69 525.30,9.60 525.51,9.69 525.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0556" type="tree" color="46,125,50" fill="1" layer="3" shape="511.60,9.90 511.51,10.11 511.30,10.20 511.09,10.11 511.00,9.90 511.09,9.69 511.30,9.60 511.51,9.69 511.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0557" type="tree" color="46,125,50" fill="1" layer="3" shape="497.60,9.90 497.51,10.11 497.30,10.20 497.09,10.11 497.00,9.90 497.09,9.69 497.30,9.60 497.51,9.69 497.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0558" type="tree" color="46,125,50" fill="1" layer="3" shape="483.60,9.90 483.51,10.11 483.30,10.20 483.09,10.11 483.00,9.90 483.09,9.69 483.30,9.60 483.51,9.69 483.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0221" type="pole" color="90,90,100" fill="1" layer="4" shape="549.75,9.40 549.72,9.48 549.63,9.52 549.55,9.48 549.51,9.40 549.55,9.32 549.63,9.28 549.72,9.32 549.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0222" type="pole" color="90,90,100" fill="1" layer="4" shape="517.75,9.40 517.72,9.48 517.63,9.52 517.55,9.48 517.51,9.40 517.55,9.32 517.63,9.28 517.72,9.32 517.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0223" type="pole" color="90,90,100" fill="1" layer="4" shape="485.75,9.40 485.72,9.48 485.63,9.52 485.55,9.48 485.51,9.40 485.55,9.32 485.63,9.28 485.72,9.32 485.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0559" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,20.40 576.41,20.61 576.20,20.70 575.99,20.61 575.90,20.40 575.99,20.19 576.20,20.10 576.41,20.19 576.50,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0560" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,34.40 576.41,34.61 576.20,34.70 575.99,34.61 575.90,34.40 575.99,34.19 576.20,34.10 576.41,34.19 576.50,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0561" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,48.40 576.41,48.61 576.20,48.70 575.99,48.61 575.90,48.40 575.99,48.19 576.20,48.10 576.41,48.19 576.50,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0562" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,62.40 576.41,62.61 576.20,62.70 575.99,62.61 575.90,62.40 575.99,62.19 576.20,62.10 576.41,62.19 576.50,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0563" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,76.40 576.41,76.61 576.20,76.70 575.99,76.61 575.90,76.40 575.99,76.19 576.20,76.10 576.41,76.19 576.50,76.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0564" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,90.40 576.41,90.61 576.20,90.70 575.99,90.61 575.90,90.40 575.99,90.19 576.20,90.10 576.41,90.19 576.50,90.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0565" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,104.40 576.41,104.61 576.20,104.70 575.99,104.61 575.90,104.40 575.99,104.19 576.20,104.10 576.41,104.19 576.50,104.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0224" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,24.07 575.78,24.15 575.70,24.19 575.62,24.15 575.58,24.07 575.62,23.98 575.70,23.95 575.78,23.98 575.82,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0225" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,56.07 575.78,56.15 575.70,56.19 575.62,56.15 575.58,56.07 575.62,55.98 575.70,55.95 575.78,55.98 575.82,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0226" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,88.07 575.78,88.15 575.70,88.19 575.62,88.15 575.58,88.07 575.62,87.98 575.70,87.95 575.78,87.98 575.82,88.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0566" type="tree" color="46,125,50" fill="1" layer="3" shape="587.00,-9.90 586.91,-9.69 586.70,-9.60 586.49,-9.69 586.40,-9.90 586.49,-10.11 586.70,-10.20 586.91,-10.11 587.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0567" type="tree" color="46,125,50" fill="1" layer="3" shape="601.00,-9.90 600.91,-9.69 600.70,-9.60 600.49,-9.69 600.40,-9.90 600.49,-10.11 600.70,-10.20 600.91,-10.11 601.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0568" type="tree" color="46,125,50" fill="1" layer="3" shape="615.00,-9.90 614.91,-9.69 614.70,-9.60 614.49,-9.69 614.40,-9.90 614.49,-10.11 614.70,-10.20 614.91,-10.11 615.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0569" type="tree" color="46,125,50" fill="1" layer="3" shape="629.00,-9.90 628.91,-9.69 628.70,-9.60 628.49,-9.69 628.40,-9.90 628.49,-10.11 628.70,-10.20 628.91,-10.11 629.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0570" type="tree" color="46,125,50" fill="1" layer="3" shape="643.00,-9.90 642.91,-9.69 642.70,-9.60 642.49,-9.69 642.40,-9.90 642.49,-10.11 642.70,-10.20 642.91,-10.11 643.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0571" type="tree" color="46,125,50" fill="1" layer="3" shape="657.00,-9.90 656.91,-9.69 656.70,-9.60 656.49,-9.69 656.40,-9.90 656.49,-10.11 656.70,-10.20 656.91,-10.11 657.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0227" type="pole" color="90,90,100" fill="1" layer="4" shape="590.49,-9.40 590.45,-9.32 590.37,-9.28 590.28,-9.32 590.25,-9.40 590.28,-9.48 590.37,-9.52 590.45,-9.48 590.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0228" type="pole" color="90,90,100" fill="1" layer="4" shape="622.49,-9.40 622.45,-9.32 622.37,-9.28 622.28,-9.32 622.25,-9.40 622.28,-9.48 622.37,-9.52 622.45,-9.48 622.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0229" type="pole" color="90,90,100" fill="1" layer="4" shape="654.49,-9.40 654.45,-9.32 654.37,-9.28 654.28,-9.32 654.25,-9.40 654.28,-9.48 654.37,-9.52 654.45,-9.48 654.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0572" type="tree" color="46,125,50" fill="1" layer="3" shape="553.10,136.20 553.01,136.41 552.80,136.50 552.59,136.41 552.50,136.20 552.59,135.99 552.80,135.90 553.01,135.99 553.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0573" type="tree" color="46,125,50" fill="1" layer="3" shape="539.10,136.20 539.01,136.41 538.80,136.50 538.59,136.41 538.50,136.20 538.59,135.99 538.80,135.90 539.01,135.99 539.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0574" type="tree" color="46,125,50" fill="1" layer="3" shape="525.10,136.20 525.01,136.41 524.80,136.50 524.59,136.41 524.50,136.20 524.59,135.99 524.80,135.90 525.01,135.99 525.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0575" type="tree" color="46,125,50" fill="1" layer="3" shape="511.10,136.20 511.01,136.41 510.80,136.50 510.59,136.41 510.50,136.20 510.59,135.99 510.80,135.90 511.01,135.99 511.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0576" type="tree" color="46,125,50" fill="1" layer="3" shape="497.10,136.20 497.01,136.41 496.80,136.50 496.59,136.41 496.50,136.20 496.59,135.99 496.80,135.90 497.01,135.99 497.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0577" type="tree" color="46,125,50" fill="1" layer="3" shape="483.10,136.20 483.01,136.41 482.80,136.50 482.59,136.41 482.50,136.20 482.59,135.99 482.80,135.90 483.01,135.99 483.10,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0230" type="pole" color="90,90,100" fill="1" layer="4" shape="549.25,135.70 549.22,135.78 549.13,135.82 549.05,135.78 549.01,135.70 549.05,135.62 549.13,135.58 549.22,135.62 549.25,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0231" type="pole" color="90,90,100" fill="1" layer="4" shape="517.25,135.70 517.22,135.78 517.13,135.82 517.05,135.78 517.01,135.70 517.05,135.62 517.13,135.58 517.22,135.62 517.25,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0232" type="pole" color="90,90,100" fill="1" layer="4" shape="485.25,135.70 485.22,135.78 485.13,135.82 485.05,135.78 485.01,135.70 485.05,135.62 485.13,135.58 485.22,135.62 485.25,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0578" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,112.80 564.01,113.01 563.80,113.10 563.59,113.01 563.50,112.80 563.59,112.59 563.80,112.50 564.01,112.59 564.10,112.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0579" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,98.80 564.01,99.01 563.80,99.10 563.59,99.01 563.50,98.80 563.59,98.59 563.80,98.50 564.01,98.59 564.10,98.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0580" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,84.80 564.01,85.01 563.80,85.10 563.59,85.01 563.50,84.80 563.59,84.59 563.80,84.50 564.01,84.59 564.10,84.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0581" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,70.80 564.01,71.01 563.80,71.10 563.59,71.01 563.50,70.80 563.59,70.59 563.80,70.50 564.01,70.59 564.10,70.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0582" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,56.80 564.01,57.01 563.80,57.10 563.59,57.01 563.50,56.80 563.59,56.59 563.80,56.50 564.01,56.59 564.10,56.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0583" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,42.80 564.01,43.01 563.80,43.10 563.59,43.01 563.50,42.80 563.59,42.59 563.80,42.50 564.01,42.59 564.10,42.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0584" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,28.80 564.01,29.01 563.80,29.10 563.59,29.01 563.50,28.80 563.59,28.59 563.80,28.50 564.01,28.59 564.10,28.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0233" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,109.13 564.38,109.22 564.30,109.25 564.22,109.22 564.18,109.13 564.22,109.05 564.30,109.01 564.38,109.05 564.42,109.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0234" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,77.13 564.38,77.22 564.30,77.25 564.22,77.22 564.18,77.13 564.22,77.05 564.30,77.01 564.38,77.05 564.42,77.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0235" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,45.13 564.38,45.22 564.30,45.25 564.22,45.22 564.18,45.13 564.22,45.05 564.30,45.01 564.38,45.05 564.42,45.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0585" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,147.20 576.41,147.41 576.20,147.50 575.99,147.41 575.90,147.20 575.99,146.99 576.20,146.90 576.41,146.99 576.50,147.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0586" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,161.20 576.41,161.41 576.20,161.50 575.99,161.41 575.90,161.20 575.99,160.99 576.20,160.90 576.41,160.99 576.50,161.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0587" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,175.20 576.41,175.41 576.20,175.50 575.99,175.41 575.90,175.20 575.99,174.99 576.20,174.90 576.41,174.99 576.50,175.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0588" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,189.20 576.41,189.41 576.20,189.50 575.99,189.41 575.90,189.20 575.99,188.99 576.20,188.90 576.41,188.99 576.50,189.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0589" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,203.20 576.41,203.41 576.20,203.50 575.99,203.41 575.90,203.20 575.99,202.99 576.20,202.90 576.41,202.99 576.50,203.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0590" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,217.20 576.41,217.41 576.20,217.50 575.99,217.41 575.90,217.20 575.99,216.99 576.20,216.90 576.41,216.99 576.50,217.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0236" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,150.87 575.78,150.95 575.70,150.99 575.62,150.95 575.58,150.87 575.62,150.78 575.70,150.75 575.78,150.78 575.82,150.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0237" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,182.87 575.78,182.95 575.70,182.99 575.62,182.95 575.58,182.87 575.62,182.78 575.70,182.75 575.78,182.78 575.82,182.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0238" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,214.87 575.78,214.95 575.70,214.99 575.62,214.95 575.58,214.87 575.62,214.78 575.70,214.75 575.78,214.78 575.82,214.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0591" type="tree" color="46,125,50" fill="1" layer="3" shape="587.50,123.80 587.41,124.01 587.20,124.10 586.99,124.01 586.90,123.80 586.99,123.59 587.20,123.50 587.41,123.59 587.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0592" type="tree" color="46,125,50" fill="1" layer="3" shape="601.50,123.80 601.41,124.01 601.20,124.10 600.99,124.01 600.90,123.80 600.99,123.59 601.20,123.50 601.41,123.59 601.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0593" type="tree" color="46,125,50" fill="1" layer="3" shape="615.50,123.80 615.41,124.01 615.20,124.10 614.99,124.01 614.90,123.80 614.99,123.59 615.20,123.50 615.41,123.59 615.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0594" type="tree" color="46,125,50" fill="1" layer="3" shape="629.50,123.80 629.41,124.01 629.20,124.10 628.99,124.01 628.90,123.80 628.99,123.59 629.20,123.50 629.41,123.59 629.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0595" type="tree" color="46,125,50" fill="1" layer="3" shape="643.50,123.80 643.41,124.01 643.20,124.10 642.99,124.01 642.90,123.80 642.99,123.59 643.20,123.50 643.41,123.59 643.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0596" type="tree" color="46,125,50" fill="1" layer="3" shape="657.50,123.80 657.41,124.01 657.20,124.10 656.99,124.01 656.90,123.80 656.99,123.59 657.20,123.50 657.41,123.59 657.50,123.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0239" type="pole" color="90,90,100" fill="1" layer="4" shape="590.99,124.30 590.95,124.38 590.87,124.42 590.78,124.38 590.75,124.30 590.78,124.22 590.87,124.18 590.95,124.22 590.99,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0240" type="pole" color="90,90,100" fill="1" layer="4" shape="622.99,124.30 622.95,124.38 622.87,124.42 622.78,124.38 622.75,124.30 622.78,124.22 622.87,124.18 622.95,124.22 622.99,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0241" type="pole" color="90,90,100" fill="1" layer="4" shape="654.99,124.30 654.95,124.38 654.87,124.42 654.78,124.38 654.75,124.30 654.78,124.22 654.87,124.18 654.95,124.22 654.99,124.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0597" type="tree" color="46,125,50" fill="1" layer="3" shape="496.30,253.10 496.21,253.31 496.00,253.40 495.79,253.31 495.70,253.10 495.79,252.89 496.00,252.80 496.21,252.89 496.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0598" type="tree" color="46,125,50" fill="1" layer="3" shape="482.30,253.10 482.21,253.31 482.00,253.40 481.79,253.31 481.70,253.10 481.79,252.89 482.00,252.80 482.21,252.89 482.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0599" type="tree" color="46,125,50" fill="1" layer="3" shape="553.60,249.90 553.51,250.11 553.30,250.20 553.09,250.11 553.00,249.90 553.09,249.69 553.30,249.60 553.51,249.69 553.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0600" type="tree" color="46,125,50" fill="1" layer="3" shape="539.60,249.90 539.51,250.11 539.30,250.20 539.09,250.11 539.00,249.90 539.09,249.69 539.30,249.60 539.51,249.69 539.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0601" type="tree" color="46,125,50" fill="1" layer="3" shape="525.60,249.90 525.51,250.11 525.30,250.20 525.09,250.11 525.00,249.90 525.09,249.69 525.30,249.60 525.51,249.69 525.60,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0242" type="pole" color="90,90,100" fill="1" layer="4" shape="549.75,249.40 549.72,249.48 549.63,249.52 549.55,249.48 549.51,249.40 549.55,249.32 549.63,249.28 549.72,249.32 549.75,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0602" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,216.40 564.01,216.61 563.80,216.70 563.59,216.61 563.50,216.40 563.59,216.19 563.80,216.10 564.01,216.19 564.10,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0603" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,202.40 564.01,202.61 563.80,202.70 563.59,202.61 563.50,202.40 563.59,202.19 563.80,202.10 564.01,202.19 564.10,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0604" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,188.40 564.01,188.61 563.80,188.70 563.59,188.61 563.50,188.40 563.59,188.19 563.80,188.10 564.01,188.19 564.10,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0605" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,174.40 564.01,174.61 563.80,174.70 563.59,174.61 563.50,174.40 563.59,174.19 563.80,174.10 564.01,174.19 564.10,174.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0606" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,160.40 564.01,160.61 563.80,160.70 563.59,160.61 563.50,160.40 563.59,160.19 563.80,160.10 564.01,160.19 564.10,160.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0607" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,146.40 564.01,146.61 563.80,146.70 563.59,146.61 563.50,146.40 563.59,146.19 563.80,146.10 564.01,146.19 564.10,146.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0243" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,212.73 564.38,212.82 564.30,212.85 564.22,212.82 564.18,212.73 564.22,212.65 564.30,212.61 564.38,212.65 564.42,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0244" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,180.73 564.38,180.82 564.30,180.85 564.22,180.82 564.18,180.73 564.22,180.65 564.30,180.61 564.38,180.65 564.42,180.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0245" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,148.73 564.38,148.82 564.30,148.85 564.22,148.82 564.18,148.73 564.22,148.65 564.30,148.61 564.38,148.65 564.42,148.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0608" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,263.60 576.41,263.81 576.20,263.90 575.99,263.81 575.90,263.60 575.99,263.39 576.20,263.30 576.41,263.39 576.50,263.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0609" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,277.60 576.41,277.81 576.20,277.90 575.99,277.81 575.90,277.60 575.99,277.39 576.20,277.30 576.41,277.39 576.50,277.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0610" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,291.60 576.41,291.81 576.20,291.90 575.99,291.81 575.90,291.60 575.99,291.39 576.20,291.30 576.41,291.39 576.50,291.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0611" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,305.60 576.41,305.81 576.20,305.90 575.99,305.81 575.90,305.60 575.99,305.39 576.20,305.30 576.41,305.39 576.50,305.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0612" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,319.60 576.41,319.81 576.20,319.90 575.99,319.81 575.90,319.60 575.99,319.39 576.20,319.30 576.41,319.39 576.50,319.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0613" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,333.60 576.41,333.81 576.20,333.90 575.99,333.81 575.90,333.60 575.99,333.39 576.20,333.30 576.41,333.39 576.50,333.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0246" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,267.27 575.78,267.35 575.70,267.39 575.62,267.35 575.58,267.27 575.62,267.18 575.70,267.15 575.78,267.18 575.82,267.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0247" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,299.27 575.78,299.35 575.70,299.39 575.62,299.35 575.58,299.27 575.62,299.18 575.70,299.15 575.78,299.18 575.82,299.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0248" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,331.27 575.78,331.35 575.70,331.39 575.62,331.35 575.58,331.27 575.62,331.18 575.70,331.15 575.78,331.18 575.82,331.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0614" type="tree" color="46,125,50" fill="1" layer="3" shape="644.30,226.90 644.21,227.11 644.00,227.20 643.79,227.11 643.70,226.90 643.79,226.69 644.00,226.60 644.21,226.69 644.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0615" type="tree" color="46,125,50" fill="1" layer="3" shape="658.30,226.90 658.21,227.11 658.00,227.20 657.79,227.11 657.70,226.90 657.79,226.69 658.00,226.60 658.21,226.69 658.30,226.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0616" type="tree" color="46,125,50" fill="1" layer="3" shape="587.00,230.10 586.91,230.31 586.70,230.40 586.49,230.31 586.40,230.10 586.49,229.89 586.70,229.80 586.91,229.89 587.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0617" type="tree" color="46,125,50" fill="1" layer="3" shape="601.00,230.10 600.91,230.31 600.70,230.40 600.49,230.31 600.40,230.10 600.49,229.89 600.70,229.80 600.91,229.89 601.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0618" type="tree" color="46,125,50" fill="1" layer="3" shape="615.00,230.10 614.91,230.31 614.70,230.40 614.49,230.31 614.40,230.10 614.49,229.89 614.70,229.80 614.91,229.89 615.00,230.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0249" type="pole" color="90,90,100" fill="1" layer="4" shape="590.49,230.60 590.45,230.68 590.37,230.72 590.28,230.68 590.25,230.60 590.28,230.52 590.37,230.48 590.45,230.52 590.49,230.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0619" type="tree" color="46,125,50" fill="1" layer="3" shape="553.10,356.20 553.01,356.41 552.80,356.50 552.59,356.41 552.50,356.20 552.59,355.99 552.80,355.90 553.01,355.99 553.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0620" type="tree" color="46,125,50" fill="1" layer="3" shape="539.10,356.20 539.01,356.41 538.80,356.50 538.59,356.41 538.50,356.20 538.59,355.99 538.80,355.90 539.01,355.99 539.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0621" type="tree" color="46,125,50" fill="1" layer="3" shape="525.10,356.20 525.01,356.41 524.80,356.50 524.59,356.41 524.50,356.20 524.59,355.99 524.80,355.90 525.01,355.99 525.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0622" type="tree" color="46,125,50" fill="1" layer="3" shape="511.10,356.20 511.01,356.41 510.80,356.50 510.59,356.41 510.50,356.20 510.59,355.99 510.80,355.90 511.01,355.99 511.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0623" type="tree" color="46,125,50" fill="1" layer="3" shape="497.10,356.20 497.01,356.41 496.80,356.50 496.59,356.41 496.50,356.20 496.59,355.99 496.80,355.90 497.01,355.99 497.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0624" type="tree" color="46,125,50" fill="1" layer="3" shape="483.10,356.20 483.01,356.41 482.80,356.50 482.59,356.41 482.50,356.20 482.59,355.99 482.80,355.90 483.01,355.99 483.10,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0250" type="pole" color="90,90,100" fill="1" layer="4" shape="549.25,355.70 549.22,355.78 549.13,355.82 549.05,355.78 549.01,355.70 549.05,355.62 549.13,355.58 549.22,355.62 549.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0251" type="pole" color="90,90,100" fill="1" layer="4" shape="517.25,355.70 517.22,355.78 517.13,355.82 517.05,355.78 517.01,355.70 517.05,355.62 517.13,355.58 517.22,355.62 517.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0252" type="pole" color="90,90,100" fill="1" layer="4" shape="485.25,355.70 485.22,355.78 485.13,355.82 485.05,355.78 485.01,355.70 485.05,355.62 485.13,355.58 485.22,355.62 485.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0625" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,332.80 564.01,333.01 563.80,333.10 563.59,333.01 563.50,332.80 563.59,332.59 563.80,332.50 564.01,332.59 564.10,332.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0626" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,318.80 564.01,319.01 563.80,319.10 563.59,319.01 563.50,318.80 563.59,318.59 563.80,318.50 564.01,318.59 564.10,318.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0627" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,304.80 564.01,305.01 563.80,305.10 563.59,305.01 563.50,304.80 563.59,304.59 563.80,304.50 564.01,304.59 564.10,304.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0628" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,290.80 564.01,291.01 563.80,291.10 563.59,291.01 563.50,290.80 563.59,290.59 563.80,290.50 564.01,290.59 564.10,290.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0629" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,276.80 564.01,277.01 563.80,277.10 563.59,277.01 563.50,276.80 563.59,276.59 563.80,276.50 564.01,276.59 564.10,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0630" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,262.80 564.01,263.01 563.80,263.10 563.59,263.01 563.50,262.80 563.59,262.59 563.80,262.50 564.01,262.59 564.10,262.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0253" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,329.13 564.38,329.22 564.30,329.25 564.22,329.22 564.18,329.13 564.22,329.05 564.30,329.01 564.38,329.05 564.42,329.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0254" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,297.13 564.38,297.22 564.30,297.25 564.22,297.22 564.18,297.13 564.22,297.05 564.30,297.01 564.38,297.05 564.42,297.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0255" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,265.13 564.38,265.22 564.30,265.25 564.22,265.22 564.18,265.13 564.22,265.05 564.30,265.01 564.38,265.05 564.42,265.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0631" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,367.20 576.41,367.41 576.20,367.50 575.99,367.41 575.90,367.20 575.99,366.99 576.20,366.90 576.41,366.99 576.50,367.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0632" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,381.20 576.41,381.41 576.20,381.50 575.99,381.41 575.90,381.20 575.99,380.99 576.20,380.90 576.41,380.99 576.50,381.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0633" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,395.20 576.41,395.41 576.20,395.50 575.99,395.41 575.90,395.20 575.99,394.99 576.20,394.90 576.41,394.99 576.50,395.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0634" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,409.20 576.41,409.41 576.20,409.50 575.99,409.41 575.90,409.20 575.99,408.99 576.20,408.90 576.41,408.99 576.50,409.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0635" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,423.20 576.41,423.41 576.20,423.50 575.99,423.41 575.90,423.20 575.99,422.99 576.20,422.90 576.41,422.99 576.50,423.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0636" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,437.20 576.41,437.41 576.20,437.50 575.99,437.41 575.90,437.20 575.99,436.99 576.20,436.90 576.41,436.99 576.50,437.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0256" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,370.87 575.78,370.95 575.70,370.99 575.62,370.95 575.58,370.87 575.62,370.78 575.70,370.75 575.78,370.78 575.82,370.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0257" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,402.87 575.78,402.95 575.70,402.99 575.62,402.95 575.58,402.87 575.62,402.78 575.70,402.75 575.78,402.78 575.82,402.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0258" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,434.87 575.78,434.95 575.70,434.99 575.62,434.95 575.58,434.87 575.62,434.78 575.70,434.75 575.78,434.78 575.82,434.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0637" type="tree" color="46,125,50" fill="1" layer="3" shape="587.50,343.80 587.41,344.01 587.20,344.10 586.99,344.01 586.90,343.80 586.99,343.59 587.20,343.50 587.41,343.59 587.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0638" type="tree" color="46,125,50" fill="1" layer="3" shape="601.50,343.80 601.41,344.01 601.20,344.10 600.99,344.01 600.90,343.80 600.99,343.59 601.20,343.50 601.41,343.59 601.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0639" type="tree" color="46,125,50" fill="1" layer="3" shape="615.50,343.80 615.41,344.01 615.20,344.10 614.99,344.01 614.90,343.80 614.99,343.59 615.20,343.50 615.41,343.59 615.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0640" type="tree" color="46,125,50" fill="1" layer="3" shape="629.50,343.80 629.41,344.01 629.20,344.10 628.99,344.01 628.90,343.80 628.99,343.59 629.20,343.50 629.41,343.59 629.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0641" type="tree" color="46,125,50" fill="1" layer="3" shape="643.50,343.80 643.41,344.01 643.20,344.10 642.99,344.01 642.90,343.80 642.99,343.59 643.20,343.50 643.41,343.59 643.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0642" type="tree" color="46,125,50" fill="1" layer="3" shape="657.50,343.80 657.41,344.01 657.20,344.10 656.99,344.01 656.90,343.80 656.99,343.59 657.20,343.50 657.41,343.59 657.50,343.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0259" type="pole" color="90,90,100" fill="1" layer="4" shape="590.99,344.30 590.95,344.38 590.87,344.42 590.78,344.38 590.75,344.30 590.78,344.22 590.87,344.18 590.95,344.22 590.99,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0260" type="pole" color="90,90,100" fill="1" layer="4" shape="622.99,344.30 622.95,344.38 622.87,344.42 622.78,344.38 622.75,344.30 622.78,344.22 622.87,344.18 622.95,344.22 622.99,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0261" type="pole" color="90,90,100" fill="1" layer="4" shape="654.99,344.30 654.95,344.38 654.87,344.42 654.78,344.38 654.75,344.30 654.78,344.22 654.87,344.18 654.95,344.22 654.99,344.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0643" type="tree" color="46,125,50" fill="1" layer="3" shape="496.30,473.10 496.21,473.31 496.00,473.40 495.79,473.31 495.70,473.10 495.79,472.89 496.00,472.80 496.21,472.89 496.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0644" type="tree" color="46,125,50" fill="1" layer="3" shape="482.30,473.10 482.21,473.31 482.00,473.40 481.79,473.31 481.70,473.10 481.79,472.89 482.00,472.80 482.21,472.89 482.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0645" type="tree" color="46,125,50" fill="1" layer="3" shape="553.60,469.90 553.51,470.11 553.30,470.20 553.09,470.11 553.00,469.90 553.09,469.69 553.30,469.60 553.51,469.69 553.60,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0646" type="tree" color="46,125,50" fill="1" layer="3" shape="539.60,469.90 539.51,470.11 539.30,470.20 539.09,470.11 539.00,469.90 539.09,469.69 539.30,469.60 539.51,469.69 539.60,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0647" type="tree" color="46,125,50" fill="1" layer="3" shape="525.60,469.90 525.51,470.11 525.30,470.20 525.09,470.11 525.00,469.90 525.09,469.69 525.30,469.60 525.51,469.69 525.60,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0262" type="pole" color="90,90,100" fill="1" layer="4" shape="549.75,469.40 549.72,469.48 549.63,469.52 549.55,469.48 549.51,469.40 549.55,469.32 549.63,469.28 549.72,469.32 549.75,469.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0648" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,436.40 564.01,436.61 563.80,436.70 563.59,436.61 563.50,436.40 563.59,436.19 563.80,436.10 564.01,436.19 564.10,436.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0649" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,422.40 564.01,422.61 563.80,422.70 563.59,422.61 563.50,422.40 563.59,422.19 563.80,422.10 564.01,422.19 564.10,422.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0650" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,408.40 564.01,408.61 563.80,408.70 563.59,408.61 563.50,408.40 563.59,408.19 563.80,408.10 564.01,408.19 564.10,408.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0651" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,394.40 564.01,394.61 563.80,394.70 563.59,394.61 563.50,394.40 563.59,394.19 563.80,394.10 564.01,394.19 564.10,394.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0652" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,380.40 564.01,380.61 563.80,380.70 563.59,380.61 563.50,380.40 563.59,380.19 563.80,380.10 564.01,380.19 564.10,380.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0653" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,366.40 564.01,366.61 563.80,366.70 563.59,366.61 563.50,366.40 563.59,366.19 563.80,366.10 564.01,366.19 564.10,366.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0263" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,432.73 564.38,432.82 564.30,432.85 564.22,432.82 564.18,432.73 564.22,432.65 564.30,432.61 564.38,432.65 564.42,432.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0264" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,400.73 564.38,400.82 564.30,400.85 564.22,400.82 564.18,400.73 564.22,400.65 564.30,400.61 564.38,400.65 564.42,400.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0265" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,368.73 564.38,368.82 564.30,368.85 564.22,368.82 564.18,368.73 564.22,368.65 564.30,368.61 564.38,368.65 564.42,368.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0654" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,483.60 576.41,483.81 576.20,483.90 575.99,483.81 575.90,483.60 575.99,483.39 576.20,483.30 576.41,483.39 576.50,483.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0655" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,497.60 576.41,497.81 576.20,497.90 575.99,497.81 575.90,497.60 575.99,497.39 576.20,497.30 576.41,497.39 576.50,497.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0656" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,511.60 576.41,511.81 576.20,511.90 575.99,511.81 575.90,511.60 575.99,511.39 576.20,511.30 576.41,511.39 576.50,511.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0657" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,525.60 576.41,525.81 576.20,525.90 575.99,525.81 575.90,525.60 575.99,525.39 576.20,525.30 576.41,525.39 576.50,525.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0658" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,539.60 576.41,539.81 576.20,539.90 575.99,539.81 575.90,539.60 575.99,539.39 576.20,539.30 576.41,539.39 576.50,539.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0659" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,553.60 576.41,553.81 576.20,553.90 575.99,553.81 575.90,553.60 575.99,553.39 576.20,553.30 576.41,553.39 576.50,553.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0660" type="tree" color="46,125,50" fill="1" layer="3" shape="576.50,567.60 576.41,567.81 576.20,567.90 575.99,567.81 575.90,567.60 575.99,567.39 576.20,567.30 576.41,567.39 576.50,567.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0266" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,487.27 575.78,487.35 575.70,487.39 575.62,487.35 575.58,487.27 575.62,487.18 575.70,487.15 575.78,487.18 575.82,487.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0267" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,519.27 575.78,519.35 575.70,519.39 575.62,519.35 575.58,519.27 575.62,519.18 575.70,519.15 575.78,519.18 575.82,519.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0268" type="pole" color="90,90,100" fill="1" layer="4" shape="575.82,551.27 575.78,551.35 575.70,551.39 575.62,551.35 575.58,551.27 575.62,551.18 575.70,551.15 575.78,551.18 575.82,551.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0661" type="tree" color="46,125,50" fill="1" layer="3" shape="644.30,446.90 644.21,447.11 644.00,447.20 643.79,447.11 643.70,446.90 643.79,446.69 644.00,446.60 644.21,446.69 644.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0662" type="tree" color="46,125,50" fill="1" layer="3" shape="658.30,446.90 658.21,447.11 658.00,447.20 657.79,447.11 657.70,446.90 657.79,446.69 658.00,446.60 658.21,446.69 658.30,446.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0663" type="tree" color="46,125,50" fill="1" layer="3" shape="587.00,450.10 586.91,450.31 586.70,450.40 586.49,450.31 586.40,450.10 586.49,449.89 586.70,449.80 586.91,449.89 587.00,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0664" type="tree" color="46,125,50" fill="1" layer="3" shape="601.00,450.10 600.91,450.31 600.70,450.40 600.49,450.31 600.40,450.10 600.49,449.89 600.70,449.80 600.91,449.89 601.00,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0665" type="tree" color="46,125,50" fill="1" layer="3" shape="615.00,450.10 614.91,450.31 614.70,450.40 614.49,450.31 614.40,450.10 614.49,449.89 614.70,449.80 614.91,449.89 615.00,450.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0269" type="pole" color="90,90,100" fill="1" layer="4" shape="590.49,450.60 590.45,450.68 590.37,450.72 590.28,450.68 590.25,450.60 590.28,450.52 590.37,450.48 590.45,450.52 590.49,450.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0666" type="tree" color="46,125,50" fill="1" layer="3" shape="496.30,603.10 496.21,603.31 496.00,603.40 495.79,603.31 495.70,603.10 495.79,602.89 496.00,602.80 496.21,602.89 496.30,603.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0667" type="tree" color="46,125,50" fill="1" layer="3" shape="482.30,603.10 482.21,603.31 482.00,603.40 481.79,603.31 481.70,603.10 481.79,602.89 482.00,602.80 482.21,602.89 482.30,603.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0668" type="tree" color="46,125,50" fill="1" layer="3" shape="553.60,599.90 553.51,600.11 553.30,600.20 553.09,600.11 553.00,599.90 553.09,599.69 553.30,599.60 553.51,599.69 553.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0669" type="tree" color="46,125,50" fill="1" layer="3" shape="539.60,599.90 539.51,600.11 539.30,600.20 539.09,600.11 539.00,599.90 539.09,599.69 539.30,599.60 539.51,599.69 539.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0670" type="tree" color="46,125,50" fill="1" layer="3" shape="525.60,599.90 525.51,600.11 525.30,600.20 525.09,600.11 525.00,599.90 525.09,599.69 525.30,599.60 525.51,599.69 525.60,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0270" type="pole" color="90,90,100" fill="1" layer="4" shape="549.75,599.40 549.72,599.48 549.63,599.52 549.55,599.48 549.51,599.40 549.55,599.32 549.63,599.28 549.72,599.32 549.75,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0671" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,569.60 564.01,569.81 563.80,569.90 563.59,569.81 563.50,569.60 563.59,569.39 563.80,569.30 564.01,569.39 564.10,569.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0672" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,555.60 564.01,555.81 563.80,555.90 563.59,555.81 563.50,555.60 563.59,555.39 563.80,555.30 564.01,555.39 564.10,555.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0673" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,541.60 564.01,541.81 563.80,541.90 563.59,541.81 563.50,541.60 563.59,541.39 563.80,541.30 564.01,541.39 564.10,541.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0674" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,527.60 564.01,527.81 563.80,527.90 563.59,527.81 563.50,527.60 563.59,527.39 563.80,527.30 564.01,527.39 564.10,527.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0675" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,513.60 564.01,513.81 563.80,513.90 563.59,513.81 563.50,513.60 563.59,513.39 563.80,513.30 564.01,513.39 564.10,513.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0676" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,499.60 564.01,499.81 563.80,499.90 563.59,499.81 563.50,499.60 563.59,499.39 563.80,499.30 564.01,499.39 564.10,499.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0677" type="tree" color="46,125,50" fill="1" layer="3" shape="564.10,485.60 564.01,485.81 563.80,485.90 563.59,485.81 563.50,485.60 563.59,485.39 563.80,485.30 564.01,485.39 564.10,485.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0271" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,565.93 564.38,566.02 564.30,566.05 564.22,566.02 564.18,565.93 564.22,565.85 564.30,565.81 564.38,565.85 564.42,565.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0272" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,533.93 564.38,534.02 564.30,534.05 564.22,534.02 564.18,533.93 564.22,533.85 564.30,533.81 564.38,533.85 564.42,533.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0273" type="pole" color="90,90,100" fill="1" layer="4" shape="564.42,501.93 564.38,502.02 564.30,502.05 564.22,502.02 564.18,501.93 564.22,501.85 564.30,501.81 564.38,501.85 564.42,501.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0678" type="tree" color="46,125,50" fill="1" layer="3" shape="587.00,580.10 586.91,580.31 586.70,580.40 586.49,580.31 586.40,580.10 586.49,579.89 586.70,579.80 586.91,579.89 587.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0679" type="tree" color="46,125,50" fill="1" layer="3" shape="601.00,580.10 600.91,580.31 600.70,580.40 600.49,580.31 600.40,580.10 600.49,579.89 600.70,579.80 600.91,579.89 601.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0680" type="tree" color="46,125,50" fill="1" layer="3" shape="615.00,580.10 614.91,580.31 614.70,580.40 614.49,580.31 614.40,580.10 614.49,579.89 614.70,579.80 614.91,579.89 615.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0681" type="tree" color="46,125,50" fill="1" layer="3" shape="629.00,580.10 628.91,580.31 628.70,580.40 628.49,580.31 628.40,580.10 628.49,579.89 628.70,579.80 628.91,579.89 629.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0682" type="tree" color="46,125,50" fill="1" layer="3" shape="643.00,580.10 642.91,580.31 642.70,580.40 642.49,580.31 642.40,580.10 642.49,579.89 642.70,579.80 642.91,579.89 643.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0683" type="tree" color="46,125,50" fill="1" layer="3" shape="657.00,580.10 656.91,580.31 656.70,580.40 656.49,580.31 656.40,580.10 656.49,579.89 656.70,579.80 656.91,579.89 657.00,580.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0274" type="pole" color="90,90,100" fill="1" layer="4" shape="590.49,580.60 590.45,580.68 590.37,580.72 590.28,580.68 590.25,580.60 590.28,580.52 590.37,580.48 590.45,580.52 590.49,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0275" type="pole" color="90,90,100" fill="1" layer="4" shape="622.49,580.60 622.45,580.68 622.37,580.72 622.28,580.68 622.25,580.60 622.28,580.52 622.37,580.48 622.45,580.52 622.49,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0276" type="pole" color="90,90,100" fill="1" layer="4" shape="654.49,580.60 654.45,580.68 654.37,580.72 654.28,580.68 654.25,580.60 654.28,580.52 654.37,580.48 654.45,580.52 654.49,580.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0684" type="tree" color="46,125,50" fill="1" layer="3" shape="664.40,9.90 664.31,10.11 664.10,10.20 663.89,10.11 663.80,9.90 663.89,9.69 664.10,9.60 664.31,9.69 664.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0685" type="tree" color="46,125,50" fill="1" layer="3" shape="650.40,9.90 650.31,10.11 650.10,10.20 649.89,10.11 649.80,9.90 649.89,9.69 650.10,9.60 650.31,9.69 650.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0686" type="tree" color="46,125,50" fill="1" layer="3" shape="636.40,9.90 636.31,10.11 636.10,10.20 635.89,10.11 635.80,9.90 635.89,9.69 636.10,9.60 636.31,9.69 636.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0687" type="tree" color="46,125,50" fill="1" layer="3" shape="622.40,9.90 622.31,10.11 622.10,10.20 621.89,10.11 621.80,9.90 621.89,9.69 622.10,9.60 622.31,9.69 622.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0688" type="tree" color="46,125,50" fill="1" layer="3" shape="608.40,9.90 608.31,10.11 608.10,10.20 607.89,10.11 607.80,9.90 607.89,9.69 608.10,9.60 608.31,9.69 608.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0689" type="tree" color="46,125,50" fill="1" layer="3" shape="594.40,9.90 594.31,10.11 594.10,10.20 593.89,10.11 593.80,9.90 593.89,9.69 594.10,9.60 594.31,9.69 594.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0277" type="pole" color="90,90,100" fill="1" layer="4" shape="660.55,9.40 660.52,9.48 660.43,9.52 660.35,9.48 660.31,9.40 660.35,9.32 660.43,9.28 660.52,9.32 660.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0278" type="pole" color="90,90,100" fill="1" layer="4" shape="628.55,9.40 628.52,9.48 628.43,9.52 628.35,9.48 628.31,9.40 628.35,9.32 628.43,9.28 628.52,9.32 628.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0279" type="pole" color="90,90,100" fill="1" layer="4" shape="596.55,9.40 596.52,9.48 596.43,9.52 596.35,9.48 596.31,9.40 596.35,9.32 596.43,9.28 596.52,9.32 596.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0690" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,15.90 690.11,16.11 689.90,16.20 689.69,16.11 689.60,15.90 689.69,15.69 689.90,15.60 690.11,15.69 690.20,15.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0691" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,29.90 690.11,30.11 689.90,30.20 689.69,30.11 689.60,29.90 689.69,29.69 689.90,29.60 690.11,29.69 690.20,29.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0692" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,43.90 690.11,44.11 689.90,44.20 689.69,44.11 689.60,43.90 689.69,43.69 689.90,43.60 690.11,43.69 690.20,43.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0693" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,57.90 690.11,58.11 689.90,58.20 689.69,58.11 689.60,57.90 689.69,57.69 689.90,57.60 690.11,57.69 690.20,57.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0694" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,71.90 690.11,72.11 689.90,72.20 689.69,72.11 689.60,71.90 689.69,71.69 689.90,71.60 690.11,71.69 690.20,71.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0695" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,85.90 690.11,86.11 689.90,86.20 689.69,86.11 689.60,85.90 689.69,85.69 689.90,85.60 690.11,85.69 690.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0696" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,99.90 690.11,100.11 689.90,100.20 689.69,100.11 689.60,99.90 689.69,99.69 689.90,99.60 690.11,99.69 690.20,99.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0697" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,113.90 690.11,114.11 689.90,114.20 689.69,114.11 689.60,113.90 689.69,113.69 689.90,113.60 690.11,113.69 690.20,113.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0280" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,19.57 689.48,19.65 689.40,19.69 689.32,19.65 689.28,19.57 689.32,19.48 689.40,19.45 689.48,19.48 689.52,19.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0281" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,51.57 689.48,51.65 689.40,51.69 689.32,51.65 689.28,51.57 689.32,51.48 689.40,51.45 689.48,51.48 689.52,51.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0282" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,83.57 689.48,83.65 689.40,83.69 689.32,83.65 689.28,83.57 689.32,83.48 689.40,83.45 689.48,83.48 689.52,83.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0698" type="tree" color="46,125,50" fill="1" layer="3" shape="659.90,136.20 659.81,136.41 659.60,136.50 659.39,136.41 659.30,136.20 659.39,135.99 659.60,135.90 659.81,135.99 659.90,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0699" type="tree" color="46,125,50" fill="1" layer="3" shape="645.90,136.20 645.81,136.41 645.60,136.50 645.39,136.41 645.30,136.20 645.39,135.99 645.60,135.90 645.81,135.99 645.90,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0700" type="tree" color="46,125,50" fill="1" layer="3" shape="631.90,136.20 631.81,136.41 631.60,136.50 631.39,136.41 631.30,136.20 631.39,135.99 631.60,135.90 631.81,135.99 631.90,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0701" type="tree" color="46,125,50" fill="1" layer="3" shape="617.90,136.20 617.81,136.41 617.60,136.50 617.39,136.41 617.30,136.20 617.39,135.99 617.60,135.90 617.81,135.99 617.90,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0702" type="tree" color="46,125,50" fill="1" layer="3" shape="603.90,136.20 603.81,136.41 603.60,136.50 603.39,136.41 603.30,136.20 603.39,135.99 603.60,135.90 603.81,135.99 603.90,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0703" type="tree" color="46,125,50" fill="1" layer="3" shape="589.90,136.20 589.81,136.41 589.60,136.50 589.39,136.41 589.30,136.20 589.39,135.99 589.60,135.90 589.81,135.99 589.90,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0283" type="pole" color="90,90,100" fill="1" layer="4" shape="656.05,135.70 656.02,135.78 655.93,135.82 655.85,135.78 655.81,135.70 655.85,135.62 655.93,135.58 656.02,135.62 656.05,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0284" type="pole" color="90,90,100" fill="1" layer="4" shape="624.05,135.70 624.02,135.78 623.93,135.82 623.85,135.78 623.81,135.70 623.85,135.62 623.93,135.58 624.02,135.62 624.05,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0285" type="pole" color="90,90,100" fill="1" layer="4" shape="592.05,135.70 592.02,135.78 591.93,135.82 591.85,135.78 591.81,135.70 591.85,135.62 591.93,135.58 592.02,135.62 592.05,135.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0704" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,113.30 670.31,113.51 670.10,113.60 669.89,113.51 669.80,113.30 669.89,113.09 670.10,113.00 670.31,113.09 670.40,113.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0705" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,99.30 670.31,99.51 670.10,99.60 669.89,99.51 669.80,99.30 669.89,99.09 670.10,99.00 670.31,99.09 670.40,99.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0706" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,85.30 670.31,85.51 670.10,85.60 669.89,85.51 669.80,85.30 669.89,85.09 670.10,85.00 670.31,85.09 670.40,85.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0707" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,71.30 670.31,71.51 670.10,71.60 669.89,71.51 669.80,71.30 669.89,71.09 670.10,71.00 670.31,71.09 670.40,71.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0708" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,57.30 670.31,57.51 670.10,57.60 669.89,57.51 669.80,57.30 669.89,57.09 670.10,57.00 670.31,57.09 670.40,57.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0709" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,43.30 670.31,43.51 670.10,43.60 669.89,43.51 669.80,43.30 669.89,43.09 670.10,43.00 670.31,43.09 670.40,43.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0710" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,29.30 670.31,29.51 670.10,29.60 669.89,29.51 669.80,29.30 669.89,29.09 670.10,29.00 670.31,29.09 670.40,29.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0711" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,15.30 670.31,15.51 670.10,15.60 669.89,15.51 669.80,15.30 669.89,15.09 670.10,15.00 670.31,15.09 670.40,15.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0286" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,109.63 670.68,109.72 670.60,109.75 670.52,109.72 670.48,109.63 670.52,109.55 670.60,109.51 670.68,109.55 670.72,109.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0287" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,77.63 670.68,77.72 670.60,77.75 670.52,77.72 670.48,77.63 670.52,77.55 670.60,77.51 670.68,77.55 670.72,77.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0288" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,45.63 670.68,45.72 670.60,45.75 670.52,45.72 670.48,45.63 670.52,45.55 670.60,45.51 670.68,45.55 670.72,45.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0712" type="tree" color="46,125,50" fill="1" layer="3" shape="693.40,204.00 693.31,204.21 693.10,204.30 692.89,204.21 692.80,204.00 692.89,203.79 693.10,203.70 693.31,203.79 693.40,204.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0713" type="tree" color="46,125,50" fill="1" layer="3" shape="693.40,218.00 693.31,218.21 693.10,218.30 692.89,218.21 692.80,218.00 692.89,217.79 693.10,217.70 693.31,217.79 693.40,218.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0714" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,146.70 690.11,146.91 689.90,147.00 689.69,146.91 689.60,146.70 689.69,146.49 689.90,146.40 690.11,146.49 690.20,146.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0715" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,160.70 690.11,160.91 689.90,161.00 689.69,160.91 689.60,160.70 689.69,160.49 689.90,160.40 690.11,160.49 690.20,160.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0716" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,174.70 690.11,174.91 689.90,175.00 689.69,174.91 689.60,174.70 689.69,174.49 689.90,174.40 690.11,174.49 690.20,174.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0289" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,150.37 689.48,150.45 689.40,150.49 689.32,150.45 689.28,150.37 689.32,150.28 689.40,150.25 689.48,150.28 689.52,150.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0717" type="tree" color="46,125,50" fill="1" layer="3" shape="606.30,253.10 606.21,253.31 606.00,253.40 605.79,253.31 605.70,253.10 605.79,252.89 606.00,252.80 606.21,252.89 606.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0718" type="tree" color="46,125,50" fill="1" layer="3" shape="592.30,253.10 592.21,253.31 592.00,253.40 591.79,253.31 591.70,253.10 591.79,252.89 592.00,252.80 592.21,252.89 592.30,253.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0290" type="pole" color="90,90,100" fill="1" layer="4" shape="602.45,252.60 602.42,252.68 602.33,252.72 602.25,252.68 602.21,252.60 602.25,252.52 602.33,252.48 602.42,252.52 602.45,252.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0719" type="tree" color="46,125,50" fill="1" layer="3" shape="659.90,249.90 659.81,250.11 659.60,250.20 659.39,250.11 659.30,249.90 659.39,249.69 659.60,249.60 659.81,249.69 659.90,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0720" type="tree" color="46,125,50" fill="1" layer="3" shape="645.90,249.90 645.81,250.11 645.60,250.20 645.39,250.11 645.30,249.90 645.39,249.69 645.60,249.60 645.81,249.69 645.90,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0721" type="tree" color="46,125,50" fill="1" layer="3" shape="631.90,249.90 631.81,250.11 631.60,250.20 631.39,250.11 631.30,249.90 631.39,249.69 631.60,249.60 631.81,249.69 631.90,249.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0291" type="pole" color="90,90,100" fill="1" layer="4" shape="656.05,249.40 656.02,249.48 655.93,249.52 655.85,249.48 655.81,249.40 655.85,249.32 655.93,249.28 656.02,249.32 656.05,249.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0722" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,216.40 670.31,216.61 670.10,216.70 669.89,216.61 669.80,216.40 669.89,216.19 670.10,216.10 670.31,216.19 670.40,216.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0723" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,202.40 670.31,202.61 670.10,202.70 669.89,202.61 669.80,202.40 669.89,202.19 670.10,202.10 670.31,202.19 670.40,202.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0724" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,188.40 670.31,188.61 670.10,188.70 669.89,188.61 669.80,188.40 669.89,188.19 670.10,188.10 670.31,188.19 670.40,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0725" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,174.40 670.31,174.61 670.10,174.70 669.89,174.61 669.80,174.40 669.89,174.19 670.10,174.10 670.31,174.19 670.40,174.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0726" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,160.40 670.31,160.61 670.10,160.70 669.89,160.61 669.80,160.40 669.89,160.19 670.10,160.10 670.31,160.19 670.40,160.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0727" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,146.40 670.31,146.61 670.10,146.70 669.89,146.61 669.80,146.40 669.89,146.19 670.10,146.10 670.31,146.19 670.40,146.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0292" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,212.73 670.68,212.82 670.60,212.85 670.52,212.82 670.48,212.73 670.52,212.65 670.60,212.61 670.68,212.65 670.72,212.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0293" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,180.73 670.68,180.82 670.60,180.85 670.52,180.82 670.48,180.73 670.52,180.65 670.60,180.61 670.68,180.65 670.72,180.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0294" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,148.73 670.68,148.82 670.60,148.85 670.52,148.82 670.48,148.73 670.52,148.65 670.60,148.61 670.68,148.65 670.72,148.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0728" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,260.40 690.11,260.61 689.90,260.70 689.69,260.61 689.60,260.40 689.69,260.19 689.90,260.10 690.11,260.19 690.20,260.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0729" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,274.40 690.11,274.61 689.90,274.70 689.69,274.61 689.60,274.40 689.69,274.19 689.90,274.10 690.11,274.19 690.20,274.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0730" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,288.40 690.11,288.61 689.90,288.70 689.69,288.61 689.60,288.40 689.69,288.19 689.90,288.10 690.11,288.19 690.20,288.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0731" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,302.40 690.11,302.61 689.90,302.70 689.69,302.61 689.60,302.40 689.69,302.19 689.90,302.10 690.11,302.19 690.20,302.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0732" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,316.40 690.11,316.61 689.90,316.70 689.69,316.61 689.60,316.40 689.69,316.19 689.90,316.10 690.11,316.19 690.20,316.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0733" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,330.40 690.11,330.61 689.90,330.70 689.69,330.61 689.60,330.40 689.69,330.19 689.90,330.10 690.11,330.19 690.20,330.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0295" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,264.07 689.48,264.15 689.40,264.19 689.32,264.15 689.28,264.07 689.32,263.98 689.40,263.95 689.48,263.98 689.52,264.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0296" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,296.07 689.48,296.15 689.40,296.19 689.32,296.15 689.28,296.07 689.32,295.98 689.40,295.95 689.48,295.98 689.52,296.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0297" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,328.07 689.48,328.15 689.40,328.19 689.32,328.15 689.28,328.07 689.32,327.98 689.40,327.95 689.48,327.98 689.52,328.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0734" type="tree" color="46,125,50" fill="1" layer="3" shape="659.90,356.20 659.81,356.41 659.60,356.50 659.39,356.41 659.30,356.20 659.39,355.99 659.60,355.90 659.81,355.99 659.90,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0735" type="tree" color="46,125,50" fill="1" layer="3" shape="645.90,356.20 645.81,356.41 645.60,356.50 645.39,356.41 645.30,356.20 645.39,355.99 645.60,355.90 645.81,355.99 645.90,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0736" type="tree" color="46,125,50" fill="1" layer="3" shape="631.90,356.20 631.81,356.41 631.60,356.50 631.39,356.41 631.30,356.20 631.39,355.99 631.60,355.90 631.81,355.99 631.90,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0737" type="tree" color="46,125,50" fill="1" layer="3" shape="617.90,356.20 617.81,356.41 617.60,356.50 617.39,356.41 617.30,356.20 617.39,355.99 617.60,355.90 617.81,355.99 617.90,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0738" type="tree" color="46,125,50" fill="1" layer="3" shape="603.90,356.20 603.81,356.41 603.60,356.50 603.39,356.41 603.30,356.20 603.39,355.99 603.60,355.90 603.81,355.99 603.90,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0739" type="tree" color="46,125,50" fill="1" layer="3" shape="589.90,356.20 589.81,356.41 589.60,356.50 589.39,356.41 589.30,356.20 589.39,355.99 589.60,355.90 589.81,355.99 589.90,356.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0298" type="pole" color="90,90,100" fill="1" layer="4" shape="656.05,355.70 656.02,355.78 655.93,355.82 655.85,355.78 655.81,355.70 655.85,355.62 655.93,355.58 656.02,355.62 656.05,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0299" type="pole" color="90,90,100" fill="1" layer="4" shape="624.05,355.70 624.02,355.78 623.93,355.82 623.85,355.78 623.81,355.70 623.85,355.62 623.93,355.58 624.02,355.62 624.05,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0300" type="pole" color="90,90,100" fill="1" layer="4" shape="592.05,355.70 592.02,355.78 591.93,355.82 591.85,355.78 591.81,355.70 591.85,355.62 591.93,355.58 592.02,355.62 592.05,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0740" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,333.30 670.31,333.51 670.10,333.60 669.89,333.51 669.80,333.30 669.89,333.09 670.10,333.00 670.31,333.09 670.40,333.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0741" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,319.30 670.31,319.51 670.10,319.60 669.89,319.51 669.80,319.30 669.89,319.09 670.10,319.00 670.31,319.09 670.40,319.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0742" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,305.30 670.31,305.51 670.10,305.60 669.89,305.51 669.80,305.30 669.89,305.09 670.10,305.00 670.31,305.09 670.40,305.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0743" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,291.30 670.31,291.51 670.10,291.60 669.89,291.51 669.80,291.30 669.89,291.09 670.10,291.00 670.31,291.09 670.40,291.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0744" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,277.30 670.31,277.51 670.10,277.60 669.89,277.51 669.80,277.30 669.89,277.09 670.10,277.00 670.31,277.09 670.40,277.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0745" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,263.30 670.31,263.51 670.10,263.60 669.89,263.51 669.80,263.30 669.89,263.09 670.10,263.00 670.31,263.09 670.40,263.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0301" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,329.63 670.68,329.72 670.60,329.75 670.52,329.72 670.48,329.63 670.52,329.55 670.60,329.51 670.68,329.55 670.72,329.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0302" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,297.63 670.68,297.72 670.60,297.75 670.52,297.72 670.48,297.63 670.52,297.55 670.60,297.51 670.68,297.55 670.72,297.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0303" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,265.63 670.68,265.72 670.60,265.75 670.52,265.72 670.48,265.63 670.52,265.55 670.60,265.51 670.68,265.55 670.72,265.63">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0746" type="tree" color="46,125,50" fill="1" layer="3" shape="693.40,424.00 693.31,424.21 693.10,424.30 692.89,424.21 692.80,424.00 692.89,423.79 693.10,423.70 693.31,423.79 693.40,424.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0747" type="tree" color="46,125,50" fill="1" layer="3" shape="693.40,438.00 693.31,438.21 693.10,438.30 692.89,438.21 692.80,438.00 692.89,437.79 693.10,437.70 693.31,437.79 693.40,438.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0748" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,366.70 690.11,366.91 689.90,367.00 689.69,366.91 689.60,366.70 689.69,366.49 689.90,366.40 690.11,366.49 690.20,366.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0749" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,380.70 690.11,380.91 689.90,381.00 689.69,380.91 689.60,380.70 689.69,380.49 689.90,380.40 690.11,380.49 690.20,380.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0750" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,394.70 690.11,394.91 689.90,395.00 689.69,394.91 689.60,394.70 689.69,394.49 689.90,394.40 690.11,394.49 690.20,394.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0304" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,370.37 689.48,370.45 689.40,370.49 689.32,370.45 689.28,370.37 689.32,370.28 689.40,370.25 689.48,370.28 689.52,370.37">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0751" type="tree" color="46,125,50" fill="1" layer="3" shape="606.30,473.10 606.21,473.31 606.00,473.40 605.79,473.31 605.70,473.10 605.79,472.89 606.00,472.80 606.21,472.89 606.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0752" type="tree" color="46,125,50" fill="1" layer="3" shape="592.30,473.10 592.21,473.31 592.00,473.40 591.79,473.31 591.70,473.10 591.79,472.89 592.00,472.80 592.21,472.89 592.30,473.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0305" type="pole" color="90,90,100" fill="1" layer="4" shape="602.45,472.60 602.42,472.68 602.33,472.72 602.25,472.68 602.21,472.60 602.25,472.52 602.33,472.48 602.42,472.52 602.45,472.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0753" type="tree" color="46,125,50" fill="1" layer="3" shape="659.90,469.90 659.81,470.11 659.60,470.20 659.39,470.11 659.30,469.90 659.39,469.69 659.60,469.60 659.81,469.69 659.90,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0754" type="tree" color="46,125,50" fill="1" layer="3" shape="645.90,469.90 645.81,470.11 645.60,470.20 645.39,470.11 645.30,469.90 645.39,469.69 645.60,469.60 645.81,469.69 645.90,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0755" type="tree" color="46,125,50" fill="1" layer="3" shape="631.90,469.90 631.81,470.11 631.60,470.20 631.39,470.11 631.30,469.90 631.39,469.69 631.60,469.60 631.81,469.69 631.90,469.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0306" type="pole" color="90,90,100" fill="1" layer="4" shape="656.05,469.40 656.02,469.48 655.93,469.52 655.85,469.48 655.81,469.40 655.85,469.32 655.93,469.28 656.02,469.32 656.05,469.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0756" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,436.40 670.31,436.61 670.10,436.70 669.89,436.61 669.80,436.40 669.89,436.19 670.10,436.10 670.31,436.19 670.40,436.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0757" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,422.40 670.31,422.61 670.10,422.70 669.89,422.61 669.80,422.40 669.89,422.19 670.10,422.10 670.31,422.19 670.40,422.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0758" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,408.40 670.31,408.61 670.10,408.70 669.89,408.61 669.80,408.40 669.89,408.19 670.10,408.10 670.31,408.19 670.40,408.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0759" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,394.40 670.31,394.61 670.10,394.70 669.89,394.61 669.80,394.40 669.89,394.19 670.10,394.10 670.31,394.19 670.40,394.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0760" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,380.40 670.31,380.61 670.10,380.70 669.89,380.61 669.80,380.40 669.89,380.19 670.10,380.10 670.31,380.19 670.40,380.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0761" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,366.40 670.31,366.61 670.10,366.70 669.89,366.61 669.80,366.40 669.89,366.19 670.10,366.10 670.31,366.19 670.40,366.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0307" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,432.73 670.68,432.82 670.60,432.85 670.52,432.82 670.48,432.73 670.52,432.65 670.60,432.61 670.68,432.65 670.72,432.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0308" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,400.73 670.68,400.82 670.60,400.85 670.52,400.82 670.48,400.73 670.52,400.65 670.60,400.61 670.68,400.65 670.72,400.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0309" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,368.73 670.68,368.82 670.60,368.85 670.52,368.82 670.48,368.73 670.52,368.65 670.60,368.61 670.68,368.65 670.72,368.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0762" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,480.40 690.11,480.61 689.90,480.70 689.69,480.61 689.60,480.40 689.69,480.19 689.90,480.10 690.11,480.19 690.20,480.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0763" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,494.40 690.11,494.61 689.90,494.70 689.69,494.61 689.60,494.40 689.69,494.19 689.90,494.10 690.11,494.19 690.20,494.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0764" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,508.40 690.11,508.61 689.90,508.70 689.69,508.61 689.60,508.40 689.69,508.19 689.90,508.10 690.11,508.19 690.20,508.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0765" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,522.40 690.11,522.61 689.90,522.70 689.69,522.61 689.60,522.40 689.69,522.19 689.90,522.10 690.11,522.19 690.20,522.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0766" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,536.40 690.11,536.61 689.90,536.70 689.69,536.61 689.60,536.40 689.69,536.19 689.90,536.10 690.11,536.19 690.20,536.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0767" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,550.40 690.11,550.61 689.90,550.70 689.69,550.61 689.60,550.40 689.69,550.19 689.90,550.10 690.11,550.19 690.20,550.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0768" type="tree" color="46,125,50" fill="1" layer="3" shape="690.20,564.40 690.11,564.61 689.90,564.70 689.69,564.61 689.60,564.40 689.69,564.19 689.90,564.10 690.11,564.19 690.20,564.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0310" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,484.07 689.48,484.15 689.40,484.19 689.32,484.15 689.28,484.07 689.32,483.98 689.40,483.95 689.48,483.98 689.52,484.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0311" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,516.07 689.48,516.15 689.40,516.19 689.32,516.15 689.28,516.07 689.32,515.98 689.40,515.95 689.48,515.98 689.52,516.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0312" type="pole" color="90,90,100" fill="1" layer="4" shape="689.52,548.07 689.48,548.15 689.40,548.19 689.32,548.15 689.28,548.07 689.32,547.98 689.40,547.95 689.48,547.98 689.52,548.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0769" type="tree" color="46,125,50" fill="1" layer="3" shape="664.40,599.90 664.31,600.11 664.10,600.20 663.89,600.11 663.80,599.90 663.89,599.69 664.10,599.60 664.31,599.69 664.40,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0770" type="tree" color="46,125,50" fill="1" layer="3" shape="650.40,599.90 650.31,600.11 650.10,600.20 649.89,600.11 649.80,599.90 649.89,599.69 650.10,599.60 650.31,599.69 650.40,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0771" type="tree" color="46,125,50" fill="1" layer="3" shape="636.40,599.90 636.31,600.11 636.10,600.20 635.89,600.11 635.80,599.90 635.89,599.69 636.10,599.60 636.31,599.69 636.40,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0772" type="tree" color="46,125,50" fill="1" layer="3" shape="622.40,599.90 622.31,600.11 622.10,600.20 621.89,600.11 621.80,599.90 621.89,599.69 622.10,599.60 622.31,599.69 622.40,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0773" type="tree" color="46,125,50" fill="1" layer="3" shape="608.40,599.90 608.31,600.11 608.10,600.20 607.89,600.11 607.80,599.90 607.89,599.69 608.10,599.60 608.31,599.69 608.40,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0774" type="tree" color="46,125,50" fill="1" layer="3" shape="594.40,599.90 594.31,600.11 594.10,600.20 593.89,600.11 593.80,599.90 593.89,599.69 594.10,599.60 594.31,599.69 594.40,599.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0313" type="pole" color="90,90,100" fill="1" layer="4" shape="660.55,599.40 660.52,599.48 660.43,599.52 660.35,599.48 660.31,599.40 660.35,599.32 660.43,599.28 660.52,599.32 660.55,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0314" type="pole" color="90,90,100" fill="1" layer="4" shape="628.55,599.40 628.52,599.48 628.43,599.52 628.35,599.48 628.31,599.40 628.35,599.32 628.43,599.28 628.52,599.32 628.55,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0315" type="pole" color="90,90,100" fill="1" layer="4" shape="596.55,599.40 596.52,599.48 596.43,599.52 596.35,599.48 596.31,599.40 596.35,599.32 596.43,599.28 596.52,599.32 596.55,599.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0775" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,574.10 670.31,574.31 670.10,574.40 669.89,574.31 669.80,574.10 669.89,573.89 670.10,573.80 670.31,573.89 670.40,574.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0776" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,560.10 670.31,560.31 670.10,560.40 669.89,560.31 669.80,560.10 669.89,559.89 670.10,559.80 670.31,559.89 670.40,560.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0777" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,546.10 670.31,546.31 670.10,546.40 669.89,546.31 669.80,546.10 669.89,545.89 670.10,545.80 670.31,545.89 670.40,546.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0778" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,532.10 670.31,532.31 670.10,532.40 669.89,532.31 669.80,532.10 669.89,531.89 670.10,531.80 670.31,531.89 670.40,532.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0779" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,518.10 670.31,518.31 670.10,518.40 669.89,518.31 669.80,518.10 669.89,517.89 670.10,517.80 670.31,517.89 670.40,518.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0780" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,504.10 670.31,504.31 670.10,504.40 669.89,504.31 669.80,504.10 669.89,503.89 670.10,503.80 670.31,503.89 670.40,504.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0781" type="tree" color="46,125,50" fill="1" layer="3" shape="670.40,490.10 670.31,490.31 670.10,490.40 669.89,490.31 669.80,490.10 669.89,489.89 670.10,489.80 670.31,489.89 670.40,490.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0316" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,570.43 670.68,570.52 670.60,570.55 670.52,570.52 670.48,570.43 670.52,570.35 670.60,570.31 670.68,570.35 670.72,570.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0317" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,538.43 670.68,538.52 670.60,538.55 670.52,538.52 670.48,538.43 670.52,538.35 670.60,538.31 670.68,538.35 670.72,538.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0318" type="pole" color="90,90,100" fill="1" layer="4" shape="670.72,506.43 670.68,506.52 670.60,506.55 670.52,506.52 670.48,506.43 670.52,506.35 670.60,506.31 670.68,506.35 670.72,506.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
</additional>
