<additional>
    <poly id="building_0000" type="building" color="176,164,148" fill="1" layer="1" shape="-10.00,-10.00 -34.00,-10.00 -34.00,-34.00 -10.00,-34.00 -10.00,-10.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0001" type="building" color="176,164,148" fill="1" layer="1" shape="-10.00,-8.00 -10.00,-5.28 -11.42,-3.28 -13.33,2.43 -13.90,8.74 -13.90,16.00 -34.00,16.00 -34.00,-8.00 -10.00,-8.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0002" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,42.00 -34.00,42.00 -34.00,18.00 -13.90,18.00 -13.90,42.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0003" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,68.00 -34.00,68.00 -34.00,44.00 -13.90,44.00 -13.90,68.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0004" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,94.00 -34.00,94.00 -34.00,70.00 -13.90,70.00 -13.90,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0005" type="building" color="176,164,148" fill="1" layer="1" shape="-14.50,120.00 -34.00,120.00 -34.00,96.00 -13.90,96.00 -13.90,113.18 -14.50,120.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0006" type="building" color="176,164,148" fill="1" layer="1" shape="-16.99,146.00 -34.00,146.00 -34.00,122.00 -14.68,122.00 -16.99,146.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0007" type="building" color="176,164,148" fill="1" layer="1" shape="-17.10,172.00 -34.00,172.00 -34.00,148.00 -17.05,148.00 -17.10,172.00">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0008" type="building" color="176,164,148" fill="1" layer="1" shape="-17.04,174.00 -16.78,176.99 -13.90,187.56 -13.90,198.00 -34.00,198.00 -34.00,174.00 -17.04,174.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0009" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,224.00 -34.00,224.00 -34.00,200.00 -13.90,200.00 -13.90,224.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0010" type="building" color="176,164,148" fill="1" layer="1" shape="-14.50,250.00 -34.00,250.00 -34.00,226.00 -13.90,226.00 -13.90,243.18 -14.50,250.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0011" type="building" color="176,164,148" fill="1" layer="1" shape="-16.99,276.00 -34.00,276.00 -34.00,252.00 -14.68,252.00 -16.99,276.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0012" type="building" color="176,164,148" fill="1" layer="1" shape="-17.10,302.00 -34.00,302.00 -34.00,278.00 -17.05,278.00 -17.10,302.00">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0013" type="building" color="176,164,148" fill="1" layer="1" shape="-17.04,304.00 -16.78,306.99 -13.90,317.56 -13.90,328.00 -34.00,328.00 -34.00,304.00 -17.04,304.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0014" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,354.00 -34.00,354.00 -34.00,330.00 -13.90,330.00 -13.90,354.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0015" type="building" color="176,164,148" fill="1" layer="1" shape="-13.90,380.00 -34.00,380.00 -34.00,356.00 -13.90,356.00 -13.90,380.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0016" type="building" color="176,164,148" fill="1" layer="1" shape="-13.84,382.00 -13.29,387.71 -11.42,393.28 -10.00,395.28 -10.00,406.00 -34.00,406.00 -34.00,382.00 -13.84,382.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0017" type="building" color="176,164,148" fill="1" layer="1" shape="-10.00,408.00 -10.00,424.00 -34.00,424.00 -34.00,408.00 -10.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0018" type="building" color="176,164,148" fill="1" layer="1" shape="16.00,-34.00 16.00,-13.90 8.74,-13.90 2.43,-13.33 -3.28,-11.42 -5.28,-10.00 -8.00,-10.00 -8.00,-34.00 16.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0019" type="building" color="176,164,148" fill="1" layer="1" shape="16.00,408.00 16.00,424.00 -8.00,424.00 -8.00,408.00 16.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0020" type="building" color="176,164,148" fill="1" layer="1" shape="42.00,-34.00 42.00,-13.90 18.00,-13.90 18.00,-34.00 42.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0021" type="building" color="176,164,148" fill="1" layer="1" shape="42.00,408.00 42.00,424.00 18.00,424.00 18.00,408.00 42.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0022" type="building" color="176,164,148" fill="1" layer="1" shape="68.00,-34.00 68.00,-13.90 44.00,-13.90 44.00,-34.00 68.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.50"/>
    </poly>
    <poly id="building_0023" type="building" color="176,164,148" fill="1" layer="1" shape="68.00,408.00 68.00,424.00 44.00,424.00 44.00,408.00 68.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0024" type="building" color="176,164,148" fill="1" layer="1" shape="94.00,-34.00 94.00,-13.90 70.00,-13.90 70.00,-34.00 94.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0025" type="building" color="176,164,148" fill="1" layer="1" shape="94.00,408.00 94.00,424.00 70.00,424.00 70.00,408.00 94.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0026" type="building" color="176,164,148" fill="1" layer="1" shape="120.00,-34.00 120.00,-13.90 96.00,-13.90 96.00,-34.00 120.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0027" type="building" color="176,164,148" fill="1" layer="1" shape="120.00,408.00 120.00,424.00 96.00,424.00 96.00,408.00 120.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0028" type="building" color="176,164,148" fill="1" layer="1" shape="146.00,-34.00 146.00,-13.90 122.00,-13.90 122.00,-34.00 146.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0029" type="building" color="176,164,148" fill="1" layer="1" shape="146.00,408.00 146.00,424.00 122.00,424.00 122.00,408.00 146.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0030" type="building" color="176,164,148" fill="1" layer="1" shape="172.00,-34.00 172.00,-13.90 148.00,-13.90 148.00,-34.00 172.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0031" type="building" color="176,164,148" fill="1" layer="1" shape="172.00,408.00 172.00,424.00 148.00,424.00 148.00,408.00 172.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0032" type="building" color="176,164,148" fill="1" layer="1" shape="198.00,-34.00 198.00,-13.90 174.00,-13.90 174.00,-34.00 198.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="43.50"/>
    </poly>
    <poly id="building_0033" type="building" color="176,164,148" fill="1" layer="1" shape="198.00,408.00 198.00,424.00 174.00,424.00 174.00,408.00 198.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0034" type="building" color="176,164,148" fill="1" layer="1" shape="224.00,-34.00 224.00,-13.90 200.00,-13.90 200.00,-34.00 224.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0035" type="building" color="176,164,148" fill="1" layer="1" shape="224.00,408.00 224.00,424.00 200.00,424.00 200.00,408.00 224.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0036" type="building" color="176,164,148" fill="1" layer="1" shape="250.00,-34.00 250.00,-15.95 242.44,-13.90 226.00,-13.90 226.00,-34.00 250.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0037" type="building" color="176,164,148" fill="1" layer="1" shape="250.00,408.00 250.00,424.00 226.00,424.00 226.00,408.00 250.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="42.50"/>
    </poly>
    <poly id="building_0038" type="building" color="176,164,148" fill="1" layer="1" shape="276.00,-34.00 276.00,-17.10 256.86,-17.10 252.00,-16.51 252.00,-34.00 276.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0039" type="building" color="176,164,148" fill="1" layer="1" shape="276.00,408.00 276.00,424.00 252.00,424.00 252.00,408.00 276.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0040" type="building" color="176,164,148" fill="1" layer="1" shape="302.00,-34.00 302.00,-15.14 290.28,-16.84 278.00,-17.10 278.00,-34.00 302.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0041" type="building" color="176,164,148" fill="1" layer="1" shape="302.00,408.00 302.00,424.00 278.00,424.00 278.00,408.00 302.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0042" type="building" color="176,164,148" fill="1" layer="1" shape="328.00,-34.00 328.00,-13.90 313.67,-13.90 304.00,-14.93 304.00,-34.00 328.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0043" type="building" color="176,164,148" fill="1" layer="1" shape="328.00,408.00 328.00,424.00 304.00,424.00 304.00,408.00 328.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="44.00"/>
    </poly>
    <poly id="building_0044" type="building" color="176,164,148" fill="1" layer="1" shape="354.00,-34.00 354.00,-13.90 330.00,-13.90 330.00,-34.00 354.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0045" type="building" color="176,164,148" fill="1" layer="1" shape="354.00,408.00 354.00,424.00 330.00,424.00 330.00,408.00 354.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0046" type="building" color="176,164,148" fill="1" layer="1" shape="380.00,-34.00 380.00,-13.90 356.00,-13.90 356.00,-34.00 380.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0047" type="building" color="176,164,148" fill="1" layer="1" shape="380.00,408.00 380.00,424.00 356.00,424.00 356.00,408.00 380.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0048" type="building" color="176,164,148" fill="1" layer="1" shape="406.00,-34.00 406.00,-17.04 400.21,-16.03 395.18,-14.09 382.00,-13.90 382.00,-34.00 406.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0049" type="building" color="176,164,148" fill="1" layer="1" shape="406.00,408.00 406.00,424.00 382.00,424.00 382.00,408.00 406.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0050" type="building" color="176,164,148" fill="1" layer="1" shape="432.00,-34.00 432.00,-17.10 408.00,-17.10 408.00,-34.00 432.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="41.00"/>
    </poly>
    <poly id="building_0051" type="building" color="176,164,148" fill="1" layer="1" shape="432.00,408.00 432.00,424.00 408.00,424.00 408.00,408.00 432.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0052" type="building" color="176,164,148" fill="1" layer="1" shape="434.00,-17.08 434.00,-34.00 458.00,-34.00 458.00,-14.50 440.28,-16.84 434.00,-17.08">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0053" type="building" color="176,164,148" fill="1" layer="1" shape="458.00,408.00 458.00,424.00 434.00,424.00 434.00,408.00 458.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0054" type="building" color="176,164,148" fill="1" layer="1" shape="484.00,-34.00 484.00,-13.90 463.67,-13.90 460.00,-14.29 460.00,-34.00 484.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0055" type="building" color="176,164,148" fill="1" layer="1" shape="484.00,408.00 484.00,424.00 460.00,424.00 460.00,408.00 484.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0056" type="building" color="176,164,148" fill="1" layer="1" shape="510.00,-34.00 510.00,-13.90 486.00,-13.90 486.00,-34.00 510.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0057" type="building" color="176,164,148" fill="1" layer="1" shape="510.00,408.00 510.00,424.00 486.00,424.00 486.00,408.00 510.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0058" type="building" color="176,164,148" fill="1" layer="1" shape="536.00,-34.00 536.00,-13.90 512.00,-13.90 512.00,-34.00 536.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0059" type="building" color="176,164,148" fill="1" layer="1" shape="536.00,408.00 536.00,424.00 512.00,424.00 512.00,408.00 536.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="40.50"/>
    </poly>
    <poly id="building_0060" type="building" color="176,164,148" fill="1" layer="1" shape="562.00,-34.00 562.00,-13.90 538.00,-13.90 538.00,-34.00 562.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0061" type="building" color="176,164,148" fill="1" layer="1" shape="562.00,408.00 562.00,424.00 538.00,424.00 538.00,408.00 562.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0062" type="building" color="176,164,148" fill="1" layer="1" shape="588.00,-34.00 588.00,-13.90 564.00,-13.90 564.00,-34.00 588.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0063" type="building" color="176,164,148" fill="1" layer="1" shape="588.00,408.00 588.00,424.00 564.00,424.00 564.00,408.00 588.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0064" type="building" color="176,164,148" fill="1" layer="1" shape="614.00,-34.00 614.00,-13.90 590.00,-13.90 590.00,-34.00 614.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0065" type="building" color="176,164,148" fill="1" layer="1" shape="614.00,408.00 614.00,424.00 590.00,424.00 590.00,408.00 614.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="41.50"/>
    </poly>
    <poly id="building_0066" type="building" color="176,164,148" fill="1" layer="1" shape="640.00,-34.00 640.00,-13.90 616.00,-13.90 616.00,-34.00 640.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0067" type="building" color="176,164,148" fill="1" layer="1" shape="640.00,408.00 640.00,424.00 616.00,424.00 616.00,408.00 640.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0068" type="building" color="176,164,148" fill="1" layer="1" shape="666.00,-34.00 666.00,-13.90 642.00,-13.90 642.00,-34.00 666.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0069" type="building" color="176,164,148" fill="1" layer="1" shape="666.00,408.00 666.00,424.00 642.00,424.00 642.00,408.00 666.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0070" type="building" color="176,164,148" fill="1" layer="1" shape="692.00,-34.00 692.00,-13.90 668.00,-13.90 668.00,-34.00 692.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0071" type="building" color="176,164,148" fill="1" layer="1" shape="692.00,408.00 692.00,424.00 668.00,424.00 668.00,408.00 692.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="45.00"/>
    </poly>
    <poly id="building_0072" type="building" color="176,164,148" fill="1" layer="1" shape="718.00,-34.00 718.00,-13.90 694.00,-13.90 694.00,-34.00 718.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0073" type="building" color="176,164,148" fill="1" layer="1" shape="718.00,408.00 718.00,424.00 694.00,424.00 694.00,408.00 718.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0074" type="building" color="176,164,148" fill="1" layer="1" shape="744.00,-34.00 744.00,-13.66 720.00,-13.90 720.00,-34.00 744.00,-34.00">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0075" type="building" color="176,164,148" fill="1" layer="1" shape="744.00,408.00 744.00,424.00 720.00,424.00 720.00,408.00 744.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0076" type="building" color="176,164,148" fill="1" layer="1" shape="770.00,-10.00 755.28,-10.00 753.12,-11.48 746.00,-13.48 746.00,-34.00 770.00,-34.00 770.00,-10.00">
        <param key="z" value="0.00"/>
        <param key="height" value="44.50"/>
    </poly>
    <poly id="building_0077" type="building" color="176,164,148" fill="1" layer="1" shape="746.00,406.00 746.00,403.48 753.28,401.42 758.15,397.88 761.48,393.12 763.33,387.57 763.84,382.00 770.00,382.00 770.00,406.00 746.00,406.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0078" type="building" color="176,164,148" fill="1" layer="1" shape="770.00,408.00 770.00,424.00 746.00,424.00 746.00,408.00 770.00,408.00">
        <param key="z" value="0.00"/>
        <param key="height" value="44.50"/>
    </poly>
    <poly id="building_0079" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,-10.00 772.00,-34.00 784.00,-34.00 784.00,-10.00 772.00,-10.00">
        <param key="z" value="0.00"/>
        <param key="height" value="41.00"/>
    </poly>
    <poly id="building_0080" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,-8.00 784.00,-8.00 784.00,16.00 772.00,16.00 772.00,-8.00">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0081" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,18.00 784.00,18.00 784.00,42.00 772.00,42.00 772.00,18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="41.00"/>
    </poly>
    <poly id="building_0082" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,44.00 784.00,44.00 784.00,68.00 772.00,68.00 772.00,44.00">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0083" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,70.00 784.00,70.00 784.00,94.00 772.00,94.00 772.00,70.00">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0084" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,96.00 784.00,96.00 784.00,120.00 772.00,120.00 772.00,96.00">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0085" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,122.00 784.00,122.00 784.00,146.00 772.00,146.00 772.00,122.00">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0086" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,148.00 784.00,148.00 784.00,172.00 772.00,172.00 772.00,148.00">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0087" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,174.00 784.00,174.00 784.00,198.00 772.00,198.00 772.00,174.00">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0088" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,200.00 784.00,200.00 784.00,224.00 772.00,224.00 772.00,200.00">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0089" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,226.00 784.00,226.00 784.00,250.00 772.00,250.00 772.00,226.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0090" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,252.00 784.00,252.00 784.00,276.00 772.00,276.00 772.00,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0091" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,278.00 784.00,278.00 784.00,302.00 772.00,302.00 772.00,278.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0092" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,304.00 784.00,304.00 784.00,328.00 772.00,328.00 772.00,304.00">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0093" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,330.00 784.00,330.00 784.00,354.00 772.00,354.00 772.00,330.00">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0094" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,356.00 784.00,356.00 784.00,380.00 772.00,380.00 772.00,356.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0095" type="building" color="176,164,148" fill="1" layer="1" shape="772.00,382.00 784.00,382.00 784.00,406.00 772.00,406.00 772.00,382.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0096" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,37.90 13.90,37.90 13.90,13.90 37.90,13.90 37.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0097" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,63.90 13.90,63.90 13.90,39.90 37.90,39.90 37.90,63.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0098" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,89.90 13.90,89.90 13.90,65.90 37.90,65.90 37.90,89.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0099" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,91.90 37.90,112.40 14.97,112.40 13.90,111.33 13.90,91.90 37.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0100" type="building" color="176,164,148" fill="1" layer="1" shape="39.90,37.90 39.90,13.90 63.90,13.90 63.90,37.90 39.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0101" type="building" color="176,164,148" fill="1" layer="1" shape="63.90,91.90 63.90,112.40 39.90,112.40 39.90,91.90 63.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="42.50"/>
    </poly>
    <poly id="building_0102" type="building" color="176,164,148" fill="1" layer="1" shape="65.90,37.90 65.90,13.90 89.90,13.90 89.90,37.90 65.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0103" type="building" color="176,164,148" fill="1" layer="1" shape="89.90,91.90 89.90,112.40 65.90,112.40 65.90,91.90 89.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0104" type="building" color="176,164,148" fill="1" layer="1" shape="91.90,37.90 91.90,13.90 115.90,13.90 115.90,37.90 91.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="41.00"/>
    </poly>
    <poly id="building_0105" type="building" color="176,164,148" fill="1" layer="1" shape="91.90,65.90 115.90,65.90 115.90,89.90 91.90,89.90 91.90,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0106" type="building" color="176,164,148" fill="1" layer="1" shape="115.90,91.90 115.90,109.20 103.12,109.50 98.43,111.03 91.90,112.40 91.90,91.90 115.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0107" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,37.90 117.90,13.90 138.23,13.90 139.80,15.47 139.80,37.90 117.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0108" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,39.90 139.80,39.90 139.80,63.90 117.90,63.90 117.90,39.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0109" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,65.90 139.80,65.90 139.80,89.90 117.90,89.90 117.90,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0110" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,91.90 139.80,91.90 139.80,108.13 138.73,109.20 117.90,109.20 117.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0111" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,171.60 13.90,171.60 13.90,151.87 14.97,150.80 37.90,150.80 37.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0112" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,197.60 13.90,197.60 13.90,173.60 37.90,173.60 37.90,197.60">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0113" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,223.60 13.90,223.60 13.90,199.60 37.90,199.60 37.90,223.60">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0114" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,225.60 37.90,242.40 14.97,242.40 13.90,241.33 13.90,225.60 37.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0115" type="building" color="176,164,148" fill="1" layer="1" shape="39.90,171.60 39.90,150.80 46.88,150.50 54.82,147.79 63.90,147.60 63.90,171.60 39.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="44.00"/>
    </poly>
    <poly id="building_0116" type="building" color="176,164,148" fill="1" layer="1" shape="39.90,199.60 63.90,199.60 63.90,223.60 39.90,223.60 39.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="42.50"/>
    </poly>
    <poly id="building_0117" type="building" color="176,164,148" fill="1" layer="1" shape="63.90,225.60 63.90,242.40 39.90,242.40 39.90,225.60 63.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0118" type="building" color="176,164,148" fill="1" layer="1" shape="65.90,171.60 65.90,147.60 89.90,147.60 89.90,171.60 65.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0119" type="building" color="176,164,148" fill="1" layer="1" shape="65.90,199.60 89.90,199.60 89.90,223.60 65.90,223.60 65.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0120" type="building" color="176,164,148" fill="1" layer="1" shape="89.90,225.60 89.90,242.40 65.90,242.40 65.90,225.60 89.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0121" type="building" color="176,164,148" fill="1" layer="1" shape="91.90,171.60 91.90,147.60 115.90,147.60 115.90,171.60 91.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0122" type="building" color="176,164,148" fill="1" layer="1" shape="91.90,199.60 115.90,199.60 115.90,223.60 91.90,223.60 91.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0123" type="building" color="176,164,148" fill="1" layer="1" shape="115.90,225.60 115.90,242.40 91.90,242.40 91.90,225.60 115.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0124" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,171.60 117.90,147.60 137.86,147.60 139.80,151.10 139.80,171.60 117.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0125" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,173.60 139.80,173.60 139.80,197.60 117.90,197.60 117.90,173.60">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0126" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,199.60 139.80,199.60 139.80,223.60 117.90,223.60 117.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0127" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,225.60 139.80,225.60 139.80,241.33 138.73,242.40 117.90,242.40 117.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0128" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,301.60 13.90,301.60 13.90,281.87 14.97,280.80 37.90,280.80 37.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0129" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,327.60 13.90,327.60 13.90,303.60 37.90,303.60 37.90,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0130" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,353.60 13.90,353.60 13.90,329.60 37.90,329.60 37.90,353.60">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0131" type="building" color="176,164,148" fill="1" layer="1" shape="37.90,355.60 37.90,376.10 13.90,376.10 13.90,355.60 37.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0132" type="building" color="176,164,148" fill="1" layer="1" shape="39.90,301.60 39.90,280.80 46.88,280.50 57.56,277.60 63.90,277.60 63.90,301.60 39.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0133" type="building" color="176,164,148" fill="1" layer="1" shape="63.90,355.60 63.90,376.10 39.90,376.10 39.90,355.60 63.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0134" type="building" color="176,164,148" fill="1" layer="1" shape="65.90,301.60 65.90,277.60 89.90,277.60 89.90,301.60 65.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0135" type="building" color="176,164,148" fill="1" layer="1" shape="89.90,355.60 89.90,376.10 65.90,376.10 65.90,355.60 89.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0136" type="building" color="176,164,148" fill="1" layer="1" shape="91.90,301.60 91.90,277.60 115.90,277.60 115.90,301.60 91.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0137" type="building" color="176,164,148" fill="1" layer="1" shape="115.90,355.60 115.90,376.10 91.90,376.10 91.90,355.60 115.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0138" type="building" color="176,164,148" fill="1" layer="1" shape="117.90,301.60 117.90,277.60 141.90,277.60 141.90,301.60 117.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0139" type="building" color="176,164,148" fill="1" layer="1" shape="141.90,355.60 141.90,376.10 117.90,376.10 117.90,355.60 141.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0140" type="building" color="176,164,148" fill="1" layer="1" shape="143.90,301.60 143.90,277.60 167.90,277.60 167.90,301.60 143.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0141" type="building" color="176,164,148" fill="1" layer="1" shape="167.90,355.60 167.90,376.10 143.90,376.10 143.90,355.60 167.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0142" type="building" color="176,164,148" fill="1" layer="1" shape="169.90,301.60 169.90,277.60 193.90,277.60 193.90,301.60 169.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0143" type="building" color="176,164,148" fill="1" layer="1" shape="193.90,355.60 193.90,376.10 169.90,376.10 169.90,355.60 193.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0144" type="building" color="176,164,148" fill="1" layer="1" shape="195.90,301.60 195.90,277.60 219.90,277.60 219.90,301.60 195.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0145" type="building" color="176,164,148" fill="1" layer="1" shape="219.90,355.60 219.90,376.10 195.90,376.10 195.90,355.60 219.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="22.50"/>
    </poly>
    <poly id="building_0146" type="building" color="176,164,148" fill="1" layer="1" shape="221.90,301.60 221.90,277.60 245.90,277.60 245.90,301.60 221.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0147" type="building" color="176,164,148" fill="1" layer="1" shape="245.90,355.60 245.90,376.10 221.90,376.10 221.90,355.60 245.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0148" type="building" color="176,164,148" fill="1" layer="1" shape="247.90,301.60 247.90,277.60 271.90,277.60 271.90,301.60 247.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0149" type="building" color="176,164,148" fill="1" layer="1" shape="247.90,303.60 271.90,303.60 271.90,327.60 247.90,327.60 247.90,303.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0150" type="building" color="176,164,148" fill="1" layer="1" shape="247.90,329.60 271.90,329.60 271.90,353.60 247.90,353.60 247.90,329.60">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0151" type="building" color="176,164,148" fill="1" layer="1" shape="271.90,355.60 271.90,376.10 247.90,376.10 247.90,355.60 271.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0152" type="building" color="176,164,148" fill="1" layer="1" shape="273.90,303.60 282.93,303.60 283.22,306.99 285.91,314.82 286.10,327.60 273.90,327.60 273.90,303.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0153" type="building" color="176,164,148" fill="1" layer="1" shape="273.90,329.60 286.10,329.60 286.10,353.60 273.90,353.60 273.90,329.60">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0154" type="building" color="176,164,148" fill="1" layer="1" shape="273.90,355.60 286.10,355.60 286.10,374.53 284.53,376.10 273.90,376.10 273.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0155" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,37.90 160.20,37.90 160.20,15.47 161.77,13.90 184.20,13.90 184.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="41.50"/>
    </poly>
    <poly id="building_0156" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,63.90 160.20,63.90 160.20,39.90 184.20,39.90 184.20,63.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0157" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,89.90 160.20,89.90 160.20,65.90 184.20,65.90 184.20,89.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0158" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,91.90 184.20,112.40 162.14,112.40 160.20,108.90 160.20,91.90 184.20,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0159" type="building" color="176,164,148" fill="1" layer="1" shape="186.20,37.90 186.20,13.90 210.20,13.90 210.20,37.90 186.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0160" type="building" color="176,164,148" fill="1" layer="1" shape="210.20,91.90 210.20,112.40 186.20,112.40 186.20,91.90 210.20,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0161" type="building" color="176,164,148" fill="1" layer="1" shape="212.20,37.90 212.20,13.90 236.20,13.90 236.20,37.90 212.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="31.50"/>
    </poly>
    <poly id="building_0162" type="building" color="176,164,148" fill="1" layer="1" shape="236.20,91.90 236.20,112.40 212.20,112.40 212.20,91.90 236.20,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0163" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,37.90 238.20,13.90 262.20,13.90 262.20,37.90 238.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0164" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,65.90 262.20,65.90 262.20,89.90 238.20,89.90 238.20,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="41.50"/>
    </poly>
    <poly id="building_0165" type="building" color="176,164,148" fill="1" layer="1" shape="262.20,91.90 262.20,109.20 253.12,109.50 242.44,112.40 238.20,112.40 238.20,91.90 262.20,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0166" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,37.90 264.20,13.90 281.33,13.90 282.90,15.47 282.90,37.90 264.20,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0167" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,39.90 282.90,39.90 283.20,46.88 285.91,54.82 286.10,63.90 264.20,63.90 264.20,39.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0168" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,65.90 286.10,65.90 286.10,89.90 264.20,89.90 264.20,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0169" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,91.90 286.10,91.90 286.10,107.26 282.60,109.20 264.20,109.20 264.20,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0170" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,171.60 160.20,171.60 160.20,151.87 161.27,150.80 184.20,150.80 184.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0171" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,197.60 160.20,197.60 160.20,173.60 184.20,173.60 184.20,197.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0172" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,223.60 160.20,223.60 160.20,199.60 184.20,199.60 184.20,223.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0173" type="building" color="176,164,148" fill="1" layer="1" shape="184.20,225.60 184.20,242.40 161.27,242.40 160.20,241.33 160.20,225.60 184.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0174" type="building" color="176,164,148" fill="1" layer="1" shape="186.20,171.60 186.20,150.80 196.88,150.50 204.82,147.79 210.20,147.60 210.20,171.60 186.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0175" type="building" color="176,164,148" fill="1" layer="1" shape="186.20,199.60 210.20,199.60 210.20,223.60 186.20,223.60 186.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0176" type="building" color="176,164,148" fill="1" layer="1" shape="210.20,225.60 210.20,242.40 186.20,242.40 186.20,225.60 210.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0177" type="building" color="176,164,148" fill="1" layer="1" shape="212.20,171.60 212.20,147.60 236.20,147.60 236.20,171.60 212.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0178" type="building" color="176,164,148" fill="1" layer="1" shape="212.20,199.60 236.20,199.60 236.20,223.60 212.20,223.60 212.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="44.00"/>
    </poly>
    <poly id="building_0179" type="building" color="176,164,148" fill="1" layer="1" shape="236.20,225.60 236.20,242.40 212.20,242.40 212.20,225.60 236.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0180" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,171.60 238.20,147.60 262.20,147.60 262.20,171.60 238.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0181" type="building" color="176,164,148" fill="1" layer="1" shape="238.20,199.60 262.20,199.60 262.20,223.60 238.20,223.60 238.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0182" type="building" color="176,164,148" fill="1" layer="1" shape="262.20,225.60 262.20,239.20 253.12,239.50 245.18,242.21 238.20,242.40 238.20,225.60 262.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0183" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,171.60 264.20,147.60 280.96,147.60 282.90,151.10 282.90,171.60 264.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0184" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,173.60 282.93,173.60 283.22,176.99 285.91,184.82 286.10,197.60 264.20,197.60 264.20,173.60">
        <param key="z" value="0.00"/>
        <param key="height" value="44.00"/>
    </poly>
    <poly id="building_0185" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,199.60 286.10,199.60 286.10,223.60 264.20,223.60 264.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0186" type="building" color="176,164,148" fill="1" layer="1" shape="264.20,225.60 286.10,225.60 286.10,237.26 282.60,239.20 264.20,239.20 264.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="42.50"/>
    </poly>
    <poly id="building_0187" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,37.90 313.90,37.90 313.90,15.47 315.47,13.90 337.90,13.90 337.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0188" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,63.90 313.90,63.90 313.90,39.90 337.90,39.90 337.90,63.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0189" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,89.90 317.10,89.90 316.80,83.12 314.09,75.18 313.90,65.90 337.90,65.90 337.90,89.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0190" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,91.90 337.90,112.40 319.04,112.40 317.10,108.90 317.10,91.90 337.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0191" type="building" color="176,164,148" fill="1" layer="1" shape="339.90,37.90 339.90,13.90 363.90,13.90 363.90,37.90 339.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0192" type="building" color="176,164,148" fill="1" layer="1" shape="363.90,91.90 363.90,112.40 339.90,112.40 339.90,91.90 363.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0193" type="building" color="176,164,148" fill="1" layer="1" shape="365.90,37.90 365.90,13.90 389.90,13.90 389.90,37.90 365.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0194" type="building" color="176,164,148" fill="1" layer="1" shape="389.90,91.90 389.90,112.40 365.90,112.40 365.90,91.90 389.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0195" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,37.90 391.90,13.90 415.90,13.90 415.90,37.90 391.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0196" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,39.90 415.90,39.90 415.90,63.90 391.90,63.90 391.90,39.90">
        <param key="z" value="0.00"/>
        <param key="height" value="45.00"/>
    </poly>
    <poly id="building_0197" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,65.90 415.90,65.90 415.90,89.90 391.90,89.90 391.90,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0198" type="building" color="176,164,148" fill="1" layer="1" shape="415.90,91.90 415.90,109.20 403.12,109.50 398.43,111.03 391.90,112.40 391.90,91.90 415.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0199" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,37.90 417.90,13.90 431.33,13.90 432.90,15.47 432.90,37.90 417.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="34.50"/>
    </poly>
    <poly id="building_0200" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,39.90 432.90,39.90 433.20,46.88 435.91,54.82 436.10,63.90 417.90,63.90 417.90,39.90">
        <param key="z" value="0.00"/>
        <param key="height" value="22.00"/>
    </poly>
    <poly id="building_0201" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,65.90 436.10,65.90 436.10,89.90 417.90,89.90 417.90,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0202" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,91.90 436.10,91.90 436.10,107.26 432.60,109.20 417.90,109.20 417.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0203" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,171.60 313.90,171.60 313.90,152.74 317.40,150.80 337.90,150.80 337.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0204" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,197.60 313.90,197.60 313.90,173.60 337.90,173.60 337.90,197.60">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0205" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,223.60 317.10,223.60 316.80,213.12 314.09,205.18 313.90,199.60 337.90,199.60 337.90,223.60">
        <param key="z" value="0.00"/>
        <param key="height" value="26.00"/>
    </poly>
    <poly id="building_0206" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,225.60 337.90,242.40 319.04,242.40 317.10,238.90 317.10,225.60 337.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="27.50"/>
    </poly>
    <poly id="building_0207" type="building" color="176,164,148" fill="1" layer="1" shape="339.90,171.60 339.90,150.80 346.88,150.50 354.82,147.79 363.90,147.60 363.90,171.60 339.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0208" type="building" color="176,164,148" fill="1" layer="1" shape="339.90,199.60 363.90,199.60 363.90,223.60 339.90,223.60 339.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0209" type="building" color="176,164,148" fill="1" layer="1" shape="363.90,225.60 363.90,242.40 339.90,242.40 339.90,225.60 363.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="28.00"/>
    </poly>
    <poly id="building_0210" type="building" color="176,164,148" fill="1" layer="1" shape="365.90,171.60 365.90,147.60 389.90,147.60 389.90,171.60 365.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0211" type="building" color="176,164,148" fill="1" layer="1" shape="365.90,199.60 389.90,199.60 389.90,223.60 365.90,223.60 365.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="28.50"/>
    </poly>
    <poly id="building_0212" type="building" color="176,164,148" fill="1" layer="1" shape="389.90,225.60 389.90,242.40 365.90,242.40 365.90,225.60 389.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0213" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,171.60 391.90,147.60 415.90,147.60 415.90,171.60 391.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0214" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,173.60 415.90,173.60 415.90,197.60 391.90,197.60 391.90,173.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0215" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,199.60 415.90,199.60 415.90,223.60 391.90,223.60 391.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0216" type="building" color="176,164,148" fill="1" layer="1" shape="415.90,225.60 415.90,239.20 403.12,239.50 395.18,242.21 391.90,242.40 391.90,225.60 415.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0217" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,171.60 417.90,147.60 430.96,147.60 432.90,151.10 432.90,171.60 417.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0218" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,173.60 432.93,173.60 433.22,176.99 435.91,184.82 436.10,197.60 417.90,197.60 417.90,173.60">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0219" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,199.60 436.10,199.60 436.10,223.60 417.90,223.60 417.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0220" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,225.60 436.10,225.60 436.10,237.26 432.60,239.20 417.90,239.20 417.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0221" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,301.60 313.90,301.60 313.90,282.74 317.40,280.80 337.90,280.80 337.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0222" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,327.60 313.90,327.60 313.90,303.60 337.90,303.60 337.90,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0223" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,353.60 317.10,353.60 316.80,343.12 314.09,335.18 313.90,329.60 337.90,329.60 337.90,353.60">
        <param key="z" value="0.00"/>
        <param key="height" value="21.00"/>
    </poly>
    <poly id="building_0224" type="building" color="176,164,148" fill="1" layer="1" shape="337.90,355.60 337.90,376.10 318.67,376.10 317.10,374.53 317.10,355.60 337.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0225" type="building" color="176,164,148" fill="1" layer="1" shape="339.90,301.60 339.90,280.80 346.88,280.50 357.56,277.60 363.90,277.60 363.90,301.60 339.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0226" type="building" color="176,164,148" fill="1" layer="1" shape="363.90,355.60 363.90,376.10 339.90,376.10 339.90,355.60 363.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0227" type="building" color="176,164,148" fill="1" layer="1" shape="365.90,301.60 365.90,277.60 389.90,277.60 389.90,301.60 365.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0228" type="building" color="176,164,148" fill="1" layer="1" shape="389.90,355.60 389.90,376.10 365.90,376.10 365.90,355.60 389.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0229" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,301.60 391.90,277.60 415.90,277.60 415.90,301.60 391.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="21.50"/>
    </poly>
    <poly id="building_0230" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,303.60 415.90,303.60 415.90,327.60 391.90,327.60 391.90,303.60">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0231" type="building" color="176,164,148" fill="1" layer="1" shape="391.90,329.60 415.90,329.60 415.90,353.60 391.90,353.60 391.90,329.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0232" type="building" color="176,164,148" fill="1" layer="1" shape="415.90,355.60 415.90,376.10 391.90,376.10 391.90,355.60 415.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="24.00"/>
    </poly>
    <poly id="building_0233" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,301.60 417.90,277.60 430.96,277.60 432.90,281.10 432.90,301.60 417.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="45.00"/>
    </poly>
    <poly id="building_0234" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,303.60 432.93,303.60 433.22,306.99 435.91,314.82 436.10,327.60 417.90,327.60 417.90,303.60">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0235" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,329.60 436.10,329.60 436.10,353.60 417.90,353.60 417.90,329.60">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0236" type="building" color="176,164,148" fill="1" layer="1" shape="417.90,355.60 436.10,355.60 436.10,374.53 434.53,376.10 417.90,376.10 417.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0237" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,37.90 463.90,37.90 463.90,15.47 465.47,13.90 487.90,13.90 487.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.50"/>
    </poly>
    <poly id="building_0238" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,63.90 463.90,63.90 463.90,39.90 487.90,39.90 487.90,63.90">
        <param key="z" value="0.00"/>
        <param key="height" value="38.00"/>
    </poly>
    <poly id="building_0239" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,89.90 467.10,89.90 466.80,83.12 464.09,75.18 463.90,65.90 487.90,65.90 487.90,89.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0240" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,91.90 487.90,112.40 469.04,112.40 467.10,108.90 467.10,91.90 487.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0241" type="building" color="176,164,148" fill="1" layer="1" shape="489.90,37.90 489.90,13.90 513.90,13.90 513.90,37.90 489.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="44.00"/>
    </poly>
    <poly id="building_0242" type="building" color="176,164,148" fill="1" layer="1" shape="513.90,91.90 513.90,112.40 489.90,112.40 489.90,91.90 513.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0243" type="building" color="176,164,148" fill="1" layer="1" shape="515.90,37.90 515.90,13.90 539.90,13.90 539.90,37.90 515.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0244" type="building" color="176,164,148" fill="1" layer="1" shape="539.90,91.90 539.90,112.40 515.90,112.40 515.90,91.90 539.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0245" type="building" color="176,164,148" fill="1" layer="1" shape="541.90,37.90 541.90,13.90 565.90,13.90 565.90,37.90 541.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0246" type="building" color="176,164,148" fill="1" layer="1" shape="565.90,91.90 565.90,112.40 541.90,112.40 541.90,91.90 565.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0247" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,37.90 567.90,13.90 591.90,13.90 591.90,37.90 567.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0248" type="building" color="176,164,148" fill="1" layer="1" shape="591.90,91.90 591.90,112.40 567.90,112.40 567.90,91.90 591.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0249" type="building" color="176,164,148" fill="1" layer="1" shape="593.90,37.90 593.90,13.90 617.90,13.90 617.90,37.90 593.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0250" type="building" color="176,164,148" fill="1" layer="1" shape="617.90,91.90 617.90,112.40 593.90,112.40 593.90,91.90 617.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0251" type="building" color="176,164,148" fill="1" layer="1" shape="619.90,37.90 619.90,13.90 643.90,13.90 643.90,37.90 619.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0252" type="building" color="176,164,148" fill="1" layer="1" shape="643.90,91.90 643.90,112.40 619.90,112.40 619.90,91.90 643.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0253" type="building" color="176,164,148" fill="1" layer="1" shape="645.90,37.90 645.90,13.90 669.90,13.90 669.90,37.90 645.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="29.00"/>
    </poly>
    <poly id="building_0254" type="building" color="176,164,148" fill="1" layer="1" shape="669.90,91.90 669.90,112.40 645.90,112.40 645.90,91.90 669.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0255" type="building" color="176,164,148" fill="1" layer="1" shape="671.90,37.90 671.90,13.90 695.90,13.90 695.90,37.90 671.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0256" type="building" color="176,164,148" fill="1" layer="1" shape="695.90,91.90 695.90,111.61 692.44,112.40 671.90,112.40 671.90,91.90 695.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0257" type="building" color="176,164,148" fill="1" layer="1" shape="697.90,37.90 697.90,13.90 721.90,13.90 721.90,37.90 697.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="42.50"/>
    </poly>
    <poly id="building_0258" type="building" color="176,164,148" fill="1" layer="1" shape="697.90,39.90 721.90,39.90 721.90,63.90 697.90,63.90 697.90,39.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.50"/>
    </poly>
    <poly id="building_0259" type="building" color="176,164,148" fill="1" layer="1" shape="697.90,65.90 721.90,65.90 721.90,89.90 697.90,89.90 697.90,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="26.50"/>
    </poly>
    <poly id="building_0260" type="building" color="176,164,148" fill="1" layer="1" shape="721.90,91.90 721.90,109.20 703.23,109.48 697.90,111.15 697.90,91.90 721.90,91.90">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0261" type="building" color="176,164,148" fill="1" layer="1" shape="723.90,37.90 723.90,13.90 736.10,13.90 736.10,37.90 723.90,37.90">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0262" type="building" color="176,164,148" fill="1" layer="1" shape="723.90,39.90 736.10,39.90 736.10,63.90 723.90,63.90 723.90,39.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0263" type="building" color="176,164,148" fill="1" layer="1" shape="723.90,65.90 736.10,65.90 736.10,89.90 723.90,89.90 723.90,65.90">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0264" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,171.60 463.90,171.60 463.90,152.74 467.40,150.80 487.90,150.80 487.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0265" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,197.60 463.90,197.60 463.90,173.60 487.90,173.60 487.90,197.60">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0266" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,223.60 467.10,223.60 466.80,213.12 464.09,205.18 463.90,199.60 487.90,199.60 487.90,223.60">
        <param key="z" value="0.00"/>
        <param key="height" value="44.50"/>
    </poly>
    <poly id="building_0267" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,225.60 487.90,242.40 469.04,242.40 467.10,238.90 467.10,225.60 487.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0268" type="building" color="176,164,148" fill="1" layer="1" shape="489.90,171.60 489.90,150.80 496.88,150.50 504.82,147.79 513.90,147.60 513.90,171.60 489.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0269" type="building" color="176,164,148" fill="1" layer="1" shape="489.90,199.60 513.90,199.60 513.90,223.60 489.90,223.60 489.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="36.50"/>
    </poly>
    <poly id="building_0270" type="building" color="176,164,148" fill="1" layer="1" shape="513.90,225.60 513.90,242.40 489.90,242.40 489.90,225.60 513.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="33.50"/>
    </poly>
    <poly id="building_0271" type="building" color="176,164,148" fill="1" layer="1" shape="515.90,171.60 515.90,147.60 539.90,147.60 539.90,171.60 515.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="35.50"/>
    </poly>
    <poly id="building_0272" type="building" color="176,164,148" fill="1" layer="1" shape="515.90,199.60 539.90,199.60 539.90,223.60 515.90,223.60 515.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="33.00"/>
    </poly>
    <poly id="building_0273" type="building" color="176,164,148" fill="1" layer="1" shape="539.90,225.60 539.90,242.40 515.90,242.40 515.90,225.60 539.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0274" type="building" color="176,164,148" fill="1" layer="1" shape="541.90,171.60 541.90,147.60 565.90,147.60 565.90,171.60 541.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0275" type="building" color="176,164,148" fill="1" layer="1" shape="541.90,199.60 565.90,199.60 565.90,223.60 541.90,223.60 541.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0276" type="building" color="176,164,148" fill="1" layer="1" shape="565.90,225.60 565.90,239.20 553.12,239.50 545.18,242.21 541.90,242.40 541.90,225.60 565.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="40.00"/>
    </poly>
    <poly id="building_0277" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,171.60 567.90,147.60 588.73,147.60 589.80,148.67 589.80,171.60 567.90,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0278" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,173.60 589.80,173.60 589.80,197.60 567.90,197.60 567.90,173.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0279" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,199.60 589.80,199.60 589.80,223.60 567.90,223.60 567.90,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0280" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,225.60 589.80,225.60 589.80,238.13 588.73,239.20 567.90,239.20 567.90,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0281" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,301.60 463.90,301.60 463.90,282.74 467.40,280.80 487.90,280.80 487.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0282" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,327.60 463.90,327.60 463.90,303.60 487.90,303.60 487.90,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.50"/>
    </poly>
    <poly id="building_0283" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,353.60 467.10,353.60 466.80,343.12 464.09,335.18 463.90,329.60 487.90,329.60 487.90,353.60">
        <param key="z" value="0.00"/>
        <param key="height" value="36.00"/>
    </poly>
    <poly id="building_0284" type="building" color="176,164,148" fill="1" layer="1" shape="487.90,355.60 487.90,376.10 468.67,376.10 467.10,374.53 467.10,355.60 487.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="45.00"/>
    </poly>
    <poly id="building_0285" type="building" color="176,164,148" fill="1" layer="1" shape="489.90,301.60 489.90,280.80 496.88,280.50 507.56,277.60 513.90,277.60 513.90,301.60 489.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="35.00"/>
    </poly>
    <poly id="building_0286" type="building" color="176,164,148" fill="1" layer="1" shape="513.90,355.60 513.90,376.10 489.90,376.10 489.90,355.60 513.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="34.00"/>
    </poly>
    <poly id="building_0287" type="building" color="176,164,148" fill="1" layer="1" shape="515.90,301.60 515.90,277.60 539.90,277.60 539.90,301.60 515.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="37.00"/>
    </poly>
    <poly id="building_0288" type="building" color="176,164,148" fill="1" layer="1" shape="539.90,355.60 539.90,376.10 515.90,376.10 515.90,355.60 539.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0289" type="building" color="176,164,148" fill="1" layer="1" shape="541.90,301.60 541.90,277.60 565.90,277.60 565.90,301.60 541.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0290" type="building" color="176,164,148" fill="1" layer="1" shape="565.90,355.60 565.90,376.10 541.90,376.10 541.90,355.60 565.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0291" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,301.60 567.90,277.60 587.86,277.60 589.80,281.10 589.80,301.60 567.90,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="23.00"/>
    </poly>
    <poly id="building_0292" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,303.60 589.80,303.60 589.80,327.60 567.90,327.60 567.90,303.60">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0293" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,329.60 589.80,329.60 589.80,353.60 567.90,353.60 567.90,329.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0294" type="building" color="176,164,148" fill="1" layer="1" shape="567.90,355.60 589.80,355.60 589.80,374.53 588.23,376.10 567.90,376.10 567.90,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0295" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,171.60 610.20,171.60 610.20,148.67 611.27,147.60 634.20,147.60 634.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="42.00"/>
    </poly>
    <poly id="building_0296" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,197.60 610.20,197.60 610.20,173.60 634.20,173.60 634.20,197.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0297" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,223.60 610.20,223.60 610.20,199.60 634.20,199.60 634.20,223.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.00"/>
    </poly>
    <poly id="building_0298" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,225.60 634.20,242.40 612.14,242.40 610.20,238.90 610.20,225.60 634.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0299" type="building" color="176,164,148" fill="1" layer="1" shape="636.20,171.60 636.20,147.60 660.20,147.60 660.20,171.60 636.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0300" type="building" color="176,164,148" fill="1" layer="1" shape="636.20,199.60 660.20,199.60 660.20,223.60 636.20,223.60 636.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0301" type="building" color="176,164,148" fill="1" layer="1" shape="660.20,225.60 660.20,242.40 636.20,242.40 636.20,225.60 660.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0302" type="building" color="176,164,148" fill="1" layer="1" shape="662.20,171.60 662.20,147.60 686.20,147.60 686.20,171.60 662.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0303" type="building" color="176,164,148" fill="1" layer="1" shape="662.20,199.60 686.20,199.60 686.20,223.60 662.20,223.60 662.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0304" type="building" color="176,164,148" fill="1" layer="1" shape="686.20,225.60 686.20,242.40 662.20,242.40 662.20,225.60 686.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="39.00"/>
    </poly>
    <poly id="building_0305" type="building" color="176,164,148" fill="1" layer="1" shape="688.20,171.60 688.20,147.60 712.20,147.60 712.20,171.60 688.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0306" type="building" color="176,164,148" fill="1" layer="1" shape="688.20,199.60 712.20,199.60 712.20,223.60 688.20,223.60 688.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="30.50"/>
    </poly>
    <poly id="building_0307" type="building" color="176,164,148" fill="1" layer="1" shape="712.20,225.60 712.20,239.20 703.12,239.50 695.18,242.21 688.20,242.40 688.20,225.60 712.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0308" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,171.60 714.20,147.60 735.03,147.60 736.10,148.67 736.10,171.60 714.20,171.60">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0309" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,173.60 736.10,173.60 736.10,197.60 714.20,197.60 714.20,173.60">
        <param key="z" value="0.00"/>
        <param key="height" value="24.50"/>
    </poly>
    <poly id="building_0310" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,199.60 736.10,199.60 736.10,223.60 714.20,223.60 714.20,199.60">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0311" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,225.60 736.10,225.60 736.10,238.13 735.03,239.20 714.20,239.20 714.20,225.60">
        <param key="z" value="0.00"/>
        <param key="height" value="44.00"/>
    </poly>
    <poly id="building_0312" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,301.60 610.20,301.60 610.20,281.87 611.27,280.80 634.20,280.80 634.20,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="23.50"/>
    </poly>
    <poly id="building_0313" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,327.60 610.20,327.60 610.20,303.60 634.20,303.60 634.20,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="31.00"/>
    </poly>
    <poly id="building_0314" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,353.60 610.20,353.60 610.20,329.60 634.20,329.60 634.20,353.60">
        <param key="z" value="0.00"/>
        <param key="height" value="29.50"/>
    </poly>
    <poly id="building_0315" type="building" color="176,164,148" fill="1" layer="1" shape="634.20,355.60 634.20,376.10 611.77,376.10 610.20,374.53 610.20,355.60 634.20,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="32.00"/>
    </poly>
    <poly id="building_0316" type="building" color="176,164,148" fill="1" layer="1" shape="636.20,301.60 636.20,280.80 646.88,280.50 657.56,277.60 660.20,277.60 660.20,301.60 636.20,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="27.00"/>
    </poly>
    <poly id="building_0317" type="building" color="176,164,148" fill="1" layer="1" shape="660.20,355.60 660.20,376.10 636.20,376.10 636.20,355.60 660.20,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0318" type="building" color="176,164,148" fill="1" layer="1" shape="662.20,301.60 662.20,277.60 686.20,277.60 686.20,301.60 662.20,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0319" type="building" color="176,164,148" fill="1" layer="1" shape="686.20,355.60 686.20,376.10 662.20,376.10 662.20,355.60 686.20,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="41.00"/>
    </poly>
    <poly id="building_0320" type="building" color="176,164,148" fill="1" layer="1" shape="688.20,301.60 688.20,277.60 712.20,277.60 712.20,301.60 688.20,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0321" type="building" color="176,164,148" fill="1" layer="1" shape="712.20,355.60 712.20,376.10 688.20,376.10 688.20,355.60 712.20,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="25.50"/>
    </poly>
    <poly id="building_0322" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,301.60 714.20,277.60 735.03,277.60 736.10,278.67 736.10,301.60 714.20,301.60">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="building_0323" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,303.60 736.10,303.60 736.10,327.60 714.20,327.60 714.20,303.60">
        <param key="z" value="0.00"/>
        <param key="height" value="30.00"/>
    </poly>
    <poly id="building_0324" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,329.60 736.10,329.60 736.10,353.60 714.20,353.60 714.20,329.60">
        <param key="z" value="0.00"/>
        <param key="height" value="43.00"/>
    </poly>
    <poly id="building_0325" type="building" color="176,164,148" fill="1" layer="1" shape="714.20,355.60 736.10,355.60 736.10,376.10 714.20,376.10 714.20,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="38.50"/>
    </poly>
    <poly id="traffic_light_pole_0000" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="9.75,112.73 9.75,113.08 9.40,113.08 9.40,112.73 9.75,112.73">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0001" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="-12.60,150.12 -12.60,150.48 -12.95,150.48 -12.95,150.12 -12.60,150.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0002" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="13.57,146.30 13.57,146.65 13.22,146.65 13.22,146.30 13.57,146.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0003" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="9.75,242.72 9.75,243.08 9.40,243.08 9.40,242.72 9.75,242.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0004" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="-12.60,280.12 -12.60,280.48 -12.95,280.48 -12.95,280.12 -12.60,280.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0005" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="13.57,276.30 13.57,276.65 13.22,276.65 13.22,276.30 13.57,276.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0006" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="140.48,113.35 140.48,113.70 140.12,113.70 140.12,113.35 140.48,113.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0007" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="156.05,109.53 156.05,109.88 155.70,109.88 155.70,109.53 156.05,109.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0008" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="144.30,150.12 144.30,150.48 143.95,150.48 143.95,150.12 144.30,150.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0009" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="159.88,146.30 159.88,146.65 159.52,146.65 159.52,146.30 159.88,146.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0010" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="283.07,-12.95 283.07,-12.60 282.72,-12.60 282.72,-12.95 283.07,-12.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0011" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="287.40,13.72 287.40,14.07 287.05,14.07 287.05,13.72 287.40,13.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0012" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="314.07,9.40 314.07,9.75 313.72,9.75 313.72,9.40 314.07,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0013" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="283.57,113.35 283.57,113.70 283.22,113.70 283.22,113.35 283.57,113.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0014" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="312.95,109.53 312.95,109.88 312.60,109.88 312.60,109.53 312.95,109.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0015" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="287.40,150.12 287.40,150.48 287.05,150.48 287.05,150.12 287.40,150.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0016" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="316.78,146.30 316.78,146.65 316.43,146.65 316.43,146.30 316.78,146.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0017" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="283.57,243.35 283.57,243.70 283.22,243.70 283.22,243.35 283.57,243.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0018" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="312.95,239.52 312.95,239.88 312.60,239.88 312.60,239.52 312.95,239.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0019" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="287.40,280.12 287.40,280.48 287.05,280.48 287.05,280.12 287.40,280.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0020" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="316.78,276.30 316.78,276.65 316.43,276.65 316.43,276.30 316.78,276.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0021" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="286.28,380.25 286.28,380.60 285.93,380.60 285.93,380.25 286.28,380.25">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0022" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="312.95,375.93 312.95,376.28 312.60,376.28 312.60,375.93 312.95,375.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0023" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="317.28,402.60 317.28,402.95 316.93,402.95 316.93,402.60 317.28,402.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0024" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="433.07,-12.95 433.07,-12.60 432.72,-12.60 432.72,-12.95 433.07,-12.95">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0025" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="437.40,13.72 437.40,14.07 437.05,14.07 437.05,13.72 437.40,13.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0026" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="464.07,9.40 464.07,9.75 463.72,9.75 463.72,9.40 464.07,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0027" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="433.57,113.35 433.57,113.70 433.22,113.70 433.22,113.35 433.57,113.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0028" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="462.95,109.53 462.95,109.88 462.60,109.88 462.60,109.53 462.95,109.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0029" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="437.40,150.12 437.40,150.48 437.05,150.48 437.05,150.12 437.40,150.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0030" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="466.78,146.30 466.78,146.65 466.43,146.65 466.43,146.30 466.78,146.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0031" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="433.57,243.35 433.57,243.70 433.22,243.70 433.22,243.35 433.57,243.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0032" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="462.95,239.52 462.95,239.88 462.60,239.88 462.60,239.52 462.95,239.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0033" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="437.40,280.12 437.40,280.48 437.05,280.48 437.05,280.12 437.40,280.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0034" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="466.78,276.30 466.78,276.65 466.43,276.65 466.43,276.30 466.78,276.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0035" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="436.28,380.25 436.28,380.60 435.93,380.60 435.93,380.25 436.28,380.25">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0036" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="462.95,375.93 462.95,376.28 462.60,376.28 462.60,375.93 462.95,375.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0037" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="467.28,402.60 467.28,402.95 466.93,402.95 466.93,402.60 467.28,402.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0038" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="590.47,243.35 590.47,243.70 590.12,243.70 590.12,243.35 590.47,243.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0039" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="606.05,239.52 606.05,239.88 605.70,239.88 605.70,239.52 606.05,239.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0040" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="594.30,280.12 594.30,280.48 593.95,280.48 593.95,280.12 594.30,280.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0041" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="609.88,276.30 609.88,276.65 609.53,276.65 609.53,276.30 609.88,276.30">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0042" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="736.77,113.35 736.77,113.70 736.43,113.70 736.43,113.35 736.77,113.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0043" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="762.95,109.53 762.95,109.88 762.60,109.88 762.60,109.53 762.95,109.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0044" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="740.60,146.92 740.60,147.28 740.25,147.28 740.25,146.92 740.60,146.92">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0045" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="736.77,243.35 736.77,243.70 736.43,243.70 736.43,243.35 736.77,243.35">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0046" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="762.95,239.52 762.95,239.88 762.60,239.88 762.60,239.52 762.95,239.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0047" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="740.60,276.93 740.60,277.28 740.25,277.28 740.25,276.93 740.60,276.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="tree_0000" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,15.90 10.11,16.11 9.90,16.20 9.69,16.11 9.60,15.90 9.69,15.69 9.90,15.60 10.11,15.69 10.20,15.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0001" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,29.90 10.11,30.11 9.90,30.20 9.69,30.11 9.60,29.90 9.69,29.69 9.90,29.60 10.11,29.69 10.20,29.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0002" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,43.90 10.11,44.11 9.90,44.20 9.69,44.11 9.60,43.90 9.69,43.69 9.90,43.60 10.11,43.69 10.20,43.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0003" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,57.90 10.11,58.11 9.90,58.20 9.69,58.11 9.60,57.90 9.69,57.69 9.90,57.60 10.11,57.69 10.20,57.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0004" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,71.90 10.11,72.11 9.90,72.20 9.69,72.11 9.60,71.90 9.69,71.69 9.90,71.60 10.11,71.69 10.20,71.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0005" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,85.90 10.11,86.11 9.90,86.20 9.69,86.11 9.60,85.90 9.69,85.69 9.90,85.60 10.11,85.69 10.20,85.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0006" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,99.90 10.11,100.11 9.90,100.20 9.69,100.11 9.60,99.90 9.69,99.69 9.90,99.60 10.11,99.69 10.20,99.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0000" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,19.57 9.48,19.65 9.40,19.69 9.32,19.65 9.28,19.57 9.32,19.48 9.40,19.45 9.48,19.48 9.52,19.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0001" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,51.57 9.48,51.65 9.40,51.69 9.32,51.65 9.28,51.57 9.32,51.48 9.40,51.45 9.48,51.48 9.52,51.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0002" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,83.57 9.48,83.65 9.40,83.69 9.32,83.65 9.28,83.57 9.32,83.48 9.40,83.45 9.48,83.48 9.52,83.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0007" type="tree" color="46,125,50" fill="1" layer="3" shape="16.20,-9.90 16.11,-9.69 15.90,-9.60 15.69,-9.69 15.60,-9.90 15.69,-10.11 15.90,-10.20 16.11,-10.11 16.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0008" type="tree" color="46,125,50" fill="1" layer="3" shape="30.20,-9.90 30.11,-9.69 29.90,-9.60 29.69,-9.69 29.60,-9.90 29.69,-10.11 29.90,-10.20 30.11,-10.11 30.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0009" type="tree" color="46,125,50" fill="1" layer="3" shape="44.20,-9.90 44.11,-9.69 43.90,-9.60 43.69,-9.69 43.60,-9.90 43.69,-10.11 43.90,-10.20 44.11,-10.11 44.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0010" type="tree" color="46,125,50" fill="1" layer="3" shape="58.20,-9.90 58.11,-9.69 57.90,-9.60 57.69,-9.69 57.60,-9.90 57.69,-10.11 57.90,-10.20 58.11,-10.11 58.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0011" type="tree" color="46,125,50" fill="1" layer="3" shape="72.20,-9.90 72.11,-9.69 71.90,-9.60 71.69,-9.69 71.60,-9.90 71.69,-10.11 71.90,-10.20 72.11,-10.11 72.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0012" type="tree" color="46,125,50" fill="1" layer="3" shape="86.20,-9.90 86.11,-9.69 85.90,-9.60 85.69,-9.69 85.60,-9.90 85.69,-10.11 85.90,-10.20 86.11,-10.11 86.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0013" type="tree" color="46,125,50" fill="1" layer="3" shape="100.20,-9.90 100.11,-9.69 99.90,-9.60 99.69,-9.69 99.60,-9.90 99.69,-10.11 99.90,-10.20 100.11,-10.11 100.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0014" type="tree" color="46,125,50" fill="1" layer="3" shape="114.20,-9.90 114.11,-9.69 113.90,-9.60 113.69,-9.69 113.60,-9.90 113.69,-10.11 113.90,-10.20 114.11,-10.11 114.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0015" type="tree" color="46,125,50" fill="1" layer="3" shape="128.20,-9.90 128.11,-9.69 127.90,-9.60 127.69,-9.69 127.60,-9.90 127.69,-10.11 127.90,-10.20 128.11,-10.11 128.20,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0003" type="pole" color="90,90,100" fill="1" layer="4" shape="19.69,-9.40 19.65,-9.32 19.57,-9.28 19.48,-9.32 19.45,-9.40 19.48,-9.48 19.57,-9.52 19.65,-9.48 19.69,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0004" type="pole" color="90,90,100" fill="1" layer="4" shape="51.69,-9.40 51.65,-9.32 51.57,-9.28 51.48,-9.32 51.45,-9.40 51.48,-9.48 51.57,-9.52 51.65,-9.48 51.69,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0005" type="pole" color="90,90,100" fill="1" layer="4" shape="83.69,-9.40 83.65,-9.32 83.57,-9.28 83.48,-9.32 83.45,-9.40 83.48,-9.48 83.57,-9.52 83.65,-9.48 83.69,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0016" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,106.40 -9.69,106.61 -9.90,106.70 -10.11,106.61 -10.20,106.40 -10.11,106.19 -9.90,106.10 -9.69,106.19 -9.60,106.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0017" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,92.40 -9.69,92.61 -9.90,92.70 -10.11,92.61 -10.20,92.40 -10.11,92.19 -9.90,92.10 -9.69,92.19 -9.60,92.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0018" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,78.40 -9.69,78.61 -9.90,78.70 -10.11,78.61 -10.20,78.40 -10.11,78.19 -9.90,78.10 -9.69,78.19 -9.60,78.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0019" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,64.40 -9.69,64.61 -9.90,64.70 -10.11,64.61 -10.20,64.40 -10.11,64.19 -9.90,64.10 -9.69,64.19 -9.60,64.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0020" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,50.40 -9.69,50.61 -9.90,50.70 -10.11,50.61 -10.20,50.40 -10.11,50.19 -9.90,50.10 -9.69,50.19 -9.60,50.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0021" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,36.40 -9.69,36.61 -9.90,36.70 -10.11,36.61 -10.20,36.40 -10.11,36.19 -9.90,36.10 -9.69,36.19 -9.60,36.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0022" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,22.40 -9.69,22.61 -9.90,22.70 -10.11,22.61 -10.20,22.40 -10.11,22.19 -9.90,22.10 -9.69,22.19 -9.60,22.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0006" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,102.73 -9.32,102.82 -9.40,102.85 -9.48,102.82 -9.52,102.73 -9.48,102.65 -9.40,102.61 -9.32,102.65 -9.28,102.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0007" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,70.73 -9.32,70.82 -9.40,70.85 -9.48,70.82 -9.52,70.73 -9.48,70.65 -9.40,70.61 -9.32,70.65 -9.28,70.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0008" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,38.73 -9.32,38.82 -9.40,38.85 -9.48,38.82 -9.52,38.73 -9.48,38.65 -9.40,38.61 -9.32,38.65 -9.28,38.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0023" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,156.80 10.11,157.01 9.90,157.10 9.69,157.01 9.60,156.80 9.69,156.59 9.90,156.50 10.11,156.59 10.20,156.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0024" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,170.80 10.11,171.01 9.90,171.10 9.69,171.01 9.60,170.80 9.69,170.59 9.90,170.50 10.11,170.59 10.20,170.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0025" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,184.80 10.11,185.01 9.90,185.10 9.69,185.01 9.60,184.80 9.69,184.59 9.90,184.50 10.11,184.59 10.20,184.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0026" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,198.80 10.11,199.01 9.90,199.10 9.69,199.01 9.60,198.80 9.69,198.59 9.90,198.50 10.11,198.59 10.20,198.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0027" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,212.80 10.11,213.01 9.90,213.10 9.69,213.01 9.60,212.80 9.69,212.59 9.90,212.50 10.11,212.59 10.20,212.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0028" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,226.80 10.11,227.01 9.90,227.10 9.69,227.01 9.60,226.80 9.69,226.59 9.90,226.50 10.11,226.59 10.20,226.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0009" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,160.47 9.48,160.55 9.40,160.59 9.32,160.55 9.28,160.47 9.32,160.38 9.40,160.35 9.48,160.38 9.52,160.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0010" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,192.47 9.48,192.55 9.40,192.59 9.32,192.55 9.28,192.47 9.32,192.38 9.40,192.35 9.48,192.38 9.52,192.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0011" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,224.47 9.48,224.55 9.40,224.59 9.32,224.55 9.28,224.47 9.32,224.38 9.40,224.35 9.48,224.38 9.52,224.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0029" type="tree" color="46,125,50" fill="1" layer="3" shape="114.30,113.20 114.21,113.41 114.00,113.50 113.79,113.41 113.70,113.20 113.79,112.99 114.00,112.90 114.21,112.99 114.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0030" type="tree" color="46,125,50" fill="1" layer="3" shape="128.30,113.20 128.21,113.41 128.00,113.50 127.79,113.41 127.70,113.20 127.79,112.99 128.00,112.90 128.21,112.99 128.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0012" type="pole" color="90,90,100" fill="1" layer="4" shape="117.79,113.70 117.75,113.78 117.67,113.82 117.58,113.78 117.55,113.70 117.58,113.62 117.67,113.58 117.75,113.62 117.79,113.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0031" type="tree" color="46,125,50" fill="1" layer="3" shape="20.20,116.40 20.11,116.61 19.90,116.70 19.69,116.61 19.60,116.40 19.69,116.19 19.90,116.10 20.11,116.19 20.20,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0032" type="tree" color="46,125,50" fill="1" layer="3" shape="34.20,116.40 34.11,116.61 33.90,116.70 33.69,116.61 33.60,116.40 33.69,116.19 33.90,116.10 34.11,116.19 34.20,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0033" type="tree" color="46,125,50" fill="1" layer="3" shape="48.20,116.40 48.11,116.61 47.90,116.70 47.69,116.61 47.60,116.40 47.69,116.19 47.90,116.10 48.11,116.19 48.20,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0034" type="tree" color="46,125,50" fill="1" layer="3" shape="62.20,116.40 62.11,116.61 61.90,116.70 61.69,116.61 61.60,116.40 61.69,116.19 61.90,116.10 62.11,116.19 62.20,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0035" type="tree" color="46,125,50" fill="1" layer="3" shape="76.20,116.40 76.11,116.61 75.90,116.70 75.69,116.61 75.60,116.40 75.69,116.19 75.90,116.10 76.11,116.19 76.20,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0036" type="tree" color="46,125,50" fill="1" layer="3" shape="90.20,116.40 90.11,116.61 89.90,116.70 89.69,116.61 89.60,116.40 89.69,116.19 89.90,116.10 90.11,116.19 90.20,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0013" type="pole" color="90,90,100" fill="1" layer="4" shape="23.69,116.90 23.65,116.98 23.57,117.02 23.48,116.98 23.45,116.90 23.48,116.82 23.57,116.78 23.65,116.82 23.69,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0014" type="pole" color="90,90,100" fill="1" layer="4" shape="55.69,116.90 55.65,116.98 55.57,117.02 55.48,116.98 55.45,116.90 55.48,116.82 55.57,116.78 55.65,116.82 55.69,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0015" type="pole" color="90,90,100" fill="1" layer="4" shape="87.69,116.90 87.65,116.98 87.57,117.02 87.48,116.98 87.45,116.90 87.48,116.82 87.57,116.78 87.65,116.82 87.69,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0037" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,166.00 -12.89,166.21 -13.10,166.30 -13.31,166.21 -13.40,166.00 -13.31,165.79 -13.10,165.70 -12.89,165.79 -12.80,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0038" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,236.40 -9.69,236.61 -9.90,236.70 -10.11,236.61 -10.20,236.40 -10.11,236.19 -9.90,236.10 -9.69,236.19 -9.60,236.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0039" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,222.40 -9.69,222.61 -9.90,222.70 -10.11,222.61 -10.20,222.40 -10.11,222.19 -9.90,222.10 -9.69,222.19 -9.60,222.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0040" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,208.40 -9.69,208.61 -9.90,208.70 -10.11,208.61 -10.20,208.40 -10.11,208.19 -9.90,208.10 -9.69,208.19 -9.60,208.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0041" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,194.40 -9.69,194.61 -9.90,194.70 -10.11,194.61 -10.20,194.40 -10.11,194.19 -9.90,194.10 -9.69,194.19 -9.60,194.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0016" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,232.73 -9.32,232.82 -9.40,232.85 -9.48,232.82 -9.52,232.73 -9.48,232.65 -9.40,232.61 -9.32,232.65 -9.28,232.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0017" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,200.73 -9.32,200.82 -9.40,200.85 -9.48,200.82 -9.52,200.73 -9.48,200.65 -9.40,200.61 -9.32,200.65 -9.28,200.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0042" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,286.80 10.11,287.01 9.90,287.10 9.69,287.01 9.60,286.80 9.69,286.59 9.90,286.50 10.11,286.59 10.20,286.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0043" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,300.80 10.11,301.01 9.90,301.10 9.69,301.01 9.60,300.80 9.69,300.59 9.90,300.50 10.11,300.59 10.20,300.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0044" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,314.80 10.11,315.01 9.90,315.10 9.69,315.01 9.60,314.80 9.69,314.59 9.90,314.50 10.11,314.59 10.20,314.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0045" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,328.80 10.11,329.01 9.90,329.10 9.69,329.01 9.60,328.80 9.69,328.59 9.90,328.50 10.11,328.59 10.20,328.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0046" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,342.80 10.11,343.01 9.90,343.10 9.69,343.01 9.60,342.80 9.69,342.59 9.90,342.50 10.11,342.59 10.20,342.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0047" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,356.80 10.11,357.01 9.90,357.10 9.69,357.01 9.60,356.80 9.69,356.59 9.90,356.50 10.11,356.59 10.20,356.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0048" type="tree" color="46,125,50" fill="1" layer="3" shape="10.20,370.80 10.11,371.01 9.90,371.10 9.69,371.01 9.60,370.80 9.69,370.59 9.90,370.50 10.11,370.59 10.20,370.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0018" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,290.47 9.48,290.55 9.40,290.59 9.32,290.55 9.28,290.47 9.32,290.38 9.40,290.35 9.48,290.38 9.52,290.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0019" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,322.47 9.48,322.55 9.40,322.59 9.32,322.55 9.28,322.47 9.32,322.38 9.40,322.35 9.48,322.38 9.52,322.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0020" type="pole" color="90,90,100" fill="1" layer="4" shape="9.52,354.47 9.48,354.55 9.40,354.59 9.32,354.55 9.28,354.47 9.32,354.38 9.40,354.35 9.48,354.38 9.52,354.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0049" type="tree" color="46,125,50" fill="1" layer="3" shape="20.20,246.40 20.11,246.61 19.90,246.70 19.69,246.61 19.60,246.40 19.69,246.19 19.90,246.10 20.11,246.19 20.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0050" type="tree" color="46,125,50" fill="1" layer="3" shape="34.20,246.40 34.11,246.61 33.90,246.70 33.69,246.61 33.60,246.40 33.69,246.19 33.90,246.10 34.11,246.19 34.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0051" type="tree" color="46,125,50" fill="1" layer="3" shape="48.20,246.40 48.11,246.61 47.90,246.70 47.69,246.61 47.60,246.40 47.69,246.19 47.90,246.10 48.11,246.19 48.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0052" type="tree" color="46,125,50" fill="1" layer="3" shape="62.20,246.40 62.11,246.61 61.90,246.70 61.69,246.61 61.60,246.40 61.69,246.19 61.90,246.10 62.11,246.19 62.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0053" type="tree" color="46,125,50" fill="1" layer="3" shape="76.20,246.40 76.11,246.61 75.90,246.70 75.69,246.61 75.60,246.40 75.69,246.19 75.90,246.10 76.11,246.19 76.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0054" type="tree" color="46,125,50" fill="1" layer="3" shape="90.20,246.40 90.11,246.61 89.90,246.70 89.69,246.61 89.60,246.40 89.69,246.19 89.90,246.10 90.11,246.19 90.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0055" type="tree" color="46,125,50" fill="1" layer="3" shape="104.20,246.40 104.11,246.61 103.90,246.70 103.69,246.61 103.60,246.40 103.69,246.19 103.90,246.10 104.11,246.19 104.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0056" type="tree" color="46,125,50" fill="1" layer="3" shape="118.20,246.40 118.11,246.61 117.90,246.70 117.69,246.61 117.60,246.40 117.69,246.19 117.90,246.10 118.11,246.19 118.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0057" type="tree" color="46,125,50" fill="1" layer="3" shape="132.20,246.40 132.11,246.61 131.90,246.70 131.69,246.61 131.60,246.40 131.69,246.19 131.90,246.10 132.11,246.19 132.20,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0021" type="pole" color="90,90,100" fill="1" layer="4" shape="23.69,246.90 23.65,246.98 23.57,247.02 23.48,246.98 23.45,246.90 23.48,246.82 23.57,246.78 23.65,246.82 23.69,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0022" type="pole" color="90,90,100" fill="1" layer="4" shape="55.69,246.90 55.65,246.98 55.57,247.02 55.48,246.98 55.45,246.90 55.48,246.82 55.57,246.78 55.65,246.82 55.69,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0023" type="pole" color="90,90,100" fill="1" layer="4" shape="87.69,246.90 87.65,246.98 87.57,247.02 87.48,246.98 87.45,246.90 87.48,246.82 87.57,246.78 87.65,246.82 87.69,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0058" type="tree" color="46,125,50" fill="1" layer="3" shape="-12.80,296.00 -12.89,296.21 -13.10,296.30 -13.31,296.21 -13.40,296.00 -13.31,295.79 -13.10,295.70 -12.89,295.79 -12.80,296.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0059" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,374.10 -9.69,374.31 -9.90,374.40 -10.11,374.31 -10.20,374.10 -10.11,373.89 -9.90,373.80 -9.69,373.89 -9.60,374.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0060" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,360.10 -9.69,360.31 -9.90,360.40 -10.11,360.31 -10.20,360.10 -10.11,359.89 -9.90,359.80 -9.69,359.89 -9.60,360.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0061" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,346.10 -9.69,346.31 -9.90,346.40 -10.11,346.31 -10.20,346.10 -10.11,345.89 -9.90,345.80 -9.69,345.89 -9.60,346.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0062" type="tree" color="46,125,50" fill="1" layer="3" shape="-9.60,332.10 -9.69,332.31 -9.90,332.40 -10.11,332.31 -10.20,332.10 -10.11,331.89 -9.90,331.80 -9.69,331.89 -9.60,332.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0024" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,370.43 -9.32,370.52 -9.40,370.55 -9.48,370.52 -9.52,370.43 -9.48,370.35 -9.40,370.31 -9.32,370.35 -9.28,370.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0025" type="pole" color="90,90,100" fill="1" layer="4" shape="-9.28,338.43 -9.32,338.52 -9.40,338.55 -9.48,338.52 -9.52,338.43 -9.48,338.35 -9.40,338.31 -9.32,338.35 -9.28,338.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0063" type="tree" color="46,125,50" fill="1" layer="3" shape="16.20,380.10 16.11,380.31 15.90,380.40 15.69,380.31 15.60,380.10 15.69,379.89 15.90,379.80 16.11,379.89 16.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0064" type="tree" color="46,125,50" fill="1" layer="3" shape="30.20,380.10 30.11,380.31 29.90,380.40 29.69,380.31 29.60,380.10 29.69,379.89 29.90,379.80 30.11,379.89 30.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0065" type="tree" color="46,125,50" fill="1" layer="3" shape="44.20,380.10 44.11,380.31 43.90,380.40 43.69,380.31 43.60,380.10 43.69,379.89 43.90,379.80 44.11,379.89 44.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0066" type="tree" color="46,125,50" fill="1" layer="3" shape="58.20,380.10 58.11,380.31 57.90,380.40 57.69,380.31 57.60,380.10 57.69,379.89 57.90,379.80 58.11,379.89 58.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0067" type="tree" color="46,125,50" fill="1" layer="3" shape="72.20,380.10 72.11,380.31 71.90,380.40 71.69,380.31 71.60,380.10 71.69,379.89 71.90,379.80 72.11,379.89 72.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0068" type="tree" color="46,125,50" fill="1" layer="3" shape="86.20,380.10 86.11,380.31 85.90,380.40 85.69,380.31 85.60,380.10 85.69,379.89 85.90,379.80 86.11,379.89 86.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0069" type="tree" color="46,125,50" fill="1" layer="3" shape="100.20,380.10 100.11,380.31 99.90,380.40 99.69,380.31 99.60,380.10 99.69,379.89 99.90,379.80 100.11,379.89 100.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0070" type="tree" color="46,125,50" fill="1" layer="3" shape="114.20,380.10 114.11,380.31 113.90,380.40 113.69,380.31 113.60,380.10 113.69,379.89 113.90,379.80 114.11,379.89 114.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0071" type="tree" color="46,125,50" fill="1" layer="3" shape="128.20,380.10 128.11,380.31 127.90,380.40 127.69,380.31 127.60,380.10 127.69,379.89 127.90,379.80 128.11,379.89 128.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0072" type="tree" color="46,125,50" fill="1" layer="3" shape="142.20,380.10 142.11,380.31 141.90,380.40 141.69,380.31 141.60,380.10 141.69,379.89 141.90,379.80 142.11,379.89 142.20,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0026" type="pole" color="90,90,100" fill="1" layer="4" shape="19.69,380.60 19.65,380.68 19.57,380.72 19.48,380.68 19.45,380.60 19.48,380.52 19.57,380.48 19.65,380.52 19.69,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0027" type="pole" color="90,90,100" fill="1" layer="4" shape="51.69,380.60 51.65,380.68 51.57,380.72 51.48,380.68 51.45,380.60 51.48,380.52 51.57,380.48 51.65,380.52 51.69,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0028" type="pole" color="90,90,100" fill="1" layer="4" shape="83.69,380.60 83.65,380.68 83.57,380.72 83.48,380.68 83.45,380.60 83.48,380.52 83.57,380.48 83.65,380.52 83.69,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0073" type="tree" color="46,125,50" fill="1" layer="3" shape="133.60,9.90 133.51,10.11 133.30,10.20 133.09,10.11 133.00,9.90 133.09,9.69 133.30,9.60 133.51,9.69 133.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0074" type="tree" color="46,125,50" fill="1" layer="3" shape="119.60,9.90 119.51,10.11 119.30,10.20 119.09,10.11 119.00,9.90 119.09,9.69 119.30,9.60 119.51,9.69 119.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0075" type="tree" color="46,125,50" fill="1" layer="3" shape="105.60,9.90 105.51,10.11 105.30,10.20 105.09,10.11 105.00,9.90 105.09,9.69 105.30,9.60 105.51,9.69 105.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0076" type="tree" color="46,125,50" fill="1" layer="3" shape="91.60,9.90 91.51,10.11 91.30,10.20 91.09,10.11 91.00,9.90 91.09,9.69 91.30,9.60 91.51,9.69 91.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0077" type="tree" color="46,125,50" fill="1" layer="3" shape="77.60,9.90 77.51,10.11 77.30,10.20 77.09,10.11 77.00,9.90 77.09,9.69 77.30,9.60 77.51,9.69 77.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0078" type="tree" color="46,125,50" fill="1" layer="3" shape="63.60,9.90 63.51,10.11 63.30,10.20 63.09,10.11 63.00,9.90 63.09,9.69 63.30,9.60 63.51,9.69 63.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0079" type="tree" color="46,125,50" fill="1" layer="3" shape="49.60,9.90 49.51,10.11 49.30,10.20 49.09,10.11 49.00,9.90 49.09,9.69 49.30,9.60 49.51,9.69 49.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0080" type="tree" color="46,125,50" fill="1" layer="3" shape="35.60,9.90 35.51,10.11 35.30,10.20 35.09,10.11 35.00,9.90 35.09,9.69 35.30,9.60 35.51,9.69 35.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0081" type="tree" color="46,125,50" fill="1" layer="3" shape="21.60,9.90 21.51,10.11 21.30,10.20 21.09,10.11 21.00,9.90 21.09,9.69 21.30,9.60 21.51,9.69 21.60,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0029" type="pole" color="90,90,100" fill="1" layer="4" shape="129.75,9.40 129.72,9.48 129.63,9.52 129.55,9.48 129.51,9.40 129.55,9.32 129.63,9.28 129.72,9.32 129.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0030" type="pole" color="90,90,100" fill="1" layer="4" shape="97.75,9.40 97.72,9.48 97.63,9.52 97.55,9.48 97.51,9.40 97.55,9.32 97.63,9.28 97.72,9.32 97.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0031" type="pole" color="90,90,100" fill="1" layer="4" shape="65.75,9.40 65.72,9.48 65.63,9.52 65.55,9.48 65.51,9.40 65.55,9.32 65.63,9.28 65.72,9.32 65.75,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0082" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,20.40 156.41,20.61 156.20,20.70 155.99,20.61 155.90,20.40 155.99,20.19 156.20,20.10 156.41,20.19 156.50,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0083" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,34.40 156.41,34.61 156.20,34.70 155.99,34.61 155.90,34.40 155.99,34.19 156.20,34.10 156.41,34.19 156.50,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0084" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,48.40 156.41,48.61 156.20,48.70 155.99,48.61 155.90,48.40 155.99,48.19 156.20,48.10 156.41,48.19 156.50,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0085" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,62.40 156.41,62.61 156.20,62.70 155.99,62.61 155.90,62.40 155.99,62.19 156.20,62.10 156.41,62.19 156.50,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0086" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,76.40 156.41,76.61 156.20,76.70 155.99,76.61 155.90,76.40 155.99,76.19 156.20,76.10 156.41,76.19 156.50,76.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0087" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,90.40 156.41,90.61 156.20,90.70 155.99,90.61 155.90,90.40 155.99,90.19 156.20,90.10 156.41,90.19 156.50,90.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0088" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,104.40 156.41,104.61 156.20,104.70 155.99,104.61 155.90,104.40 155.99,104.19 156.20,104.10 156.41,104.19 156.50,104.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0032" type="pole" color="90,90,100" fill="1" layer="4" shape="155.82,24.07 155.78,24.15 155.70,24.19 155.62,24.15 155.58,24.07 155.62,23.98 155.70,23.95 155.78,23.98 155.82,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0033" type="pole" color="90,90,100" fill="1" layer="4" shape="155.82,56.07 155.78,56.15 155.70,56.19 155.62,56.15 155.58,56.07 155.62,55.98 155.70,55.95 155.78,55.98 155.82,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0034" type="pole" color="90,90,100" fill="1" layer="4" shape="155.82,88.07 155.78,88.15 155.70,88.19 155.62,88.15 155.58,88.07 155.62,87.98 155.70,87.95 155.78,87.98 155.82,88.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0089" type="tree" color="46,125,50" fill="1" layer="3" shape="264.30,-13.10 264.21,-12.89 264.00,-12.80 263.79,-12.89 263.70,-13.10 263.79,-13.31 264.00,-13.40 264.21,-13.31 264.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0090" type="tree" color="46,125,50" fill="1" layer="3" shape="278.30,-13.10 278.21,-12.89 278.00,-12.80 277.79,-12.89 277.70,-13.10 277.79,-13.31 278.00,-13.40 278.21,-13.31 278.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0091" type="tree" color="46,125,50" fill="1" layer="3" shape="167.00,-9.90 166.91,-9.69 166.70,-9.60 166.49,-9.69 166.40,-9.90 166.49,-10.11 166.70,-10.20 166.91,-10.11 167.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0092" type="tree" color="46,125,50" fill="1" layer="3" shape="181.00,-9.90 180.91,-9.69 180.70,-9.60 180.49,-9.69 180.40,-9.90 180.49,-10.11 180.70,-10.20 180.91,-10.11 181.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0093" type="tree" color="46,125,50" fill="1" layer="3" shape="195.00,-9.90 194.91,-9.69 194.70,-9.60 194.49,-9.69 194.40,-9.90 194.49,-10.11 194.70,-10.20 194.91,-10.11 195.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0094" type="tree" color="46,125,50" fill="1" layer="3" shape="209.00,-9.90 208.91,-9.69 208.70,-9.60 208.49,-9.69 208.40,-9.90 208.49,-10.11 208.70,-10.20 208.91,-10.11 209.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0095" type="tree" color="46,125,50" fill="1" layer="3" shape="223.00,-9.90 222.91,-9.69 222.70,-9.60 222.49,-9.69 222.40,-9.90 222.49,-10.11 222.70,-10.20 222.91,-10.11 223.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0096" type="tree" color="46,125,50" fill="1" layer="3" shape="237.00,-9.90 236.91,-9.69 236.70,-9.60 236.49,-9.69 236.40,-9.90 236.49,-10.11 236.70,-10.20 236.91,-10.11 237.00,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0035" type="pole" color="90,90,100" fill="1" layer="4" shape="170.49,-9.40 170.45,-9.32 170.37,-9.28 170.28,-9.32 170.25,-9.40 170.28,-9.48 170.37,-9.52 170.45,-9.48 170.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0036" type="pole" color="90,90,100" fill="1" layer="4" shape="202.49,-9.40 202.45,-9.32 202.37,-9.28 202.28,-9.32 202.25,-9.40 202.28,-9.48 202.37,-9.52 202.45,-9.48 202.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0037" type="pole" color="90,90,100" fill="1" layer="4" shape="234.49,-9.40 234.45,-9.32 234.37,-9.28 234.28,-9.32 234.25,-9.40 234.28,-9.48 234.37,-9.52 234.45,-9.48 234.49,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0097" type="tree" color="46,125,50" fill="1" layer="3" shape="36.30,146.80 36.21,147.01 36.00,147.10 35.79,147.01 35.70,146.80 35.79,146.59 36.00,146.50 36.21,146.59 36.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0098" type="tree" color="46,125,50" fill="1" layer="3" shape="22.30,146.80 22.21,147.01 22.00,147.10 21.79,147.01 21.70,146.80 21.79,146.59 22.00,146.50 22.21,146.59 22.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0099" type="tree" color="46,125,50" fill="1" layer="3" shape="134.10,143.60 134.01,143.81 133.80,143.90 133.59,143.81 133.50,143.60 133.59,143.39 133.80,143.30 134.01,143.39 134.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0100" type="tree" color="46,125,50" fill="1" layer="3" shape="120.10,143.60 120.01,143.81 119.80,143.90 119.59,143.81 119.50,143.60 119.59,143.39 119.80,143.30 120.01,143.39 120.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0101" type="tree" color="46,125,50" fill="1" layer="3" shape="106.10,143.60 106.01,143.81 105.80,143.90 105.59,143.81 105.50,143.60 105.59,143.39 105.80,143.30 106.01,143.39 106.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0102" type="tree" color="46,125,50" fill="1" layer="3" shape="92.10,143.60 92.01,143.81 91.80,143.90 91.59,143.81 91.50,143.60 91.59,143.39 91.80,143.30 92.01,143.39 92.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0103" type="tree" color="46,125,50" fill="1" layer="3" shape="78.10,143.60 78.01,143.81 77.80,143.90 77.59,143.81 77.50,143.60 77.59,143.39 77.80,143.30 78.01,143.39 78.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0104" type="tree" color="46,125,50" fill="1" layer="3" shape="64.10,143.60 64.01,143.81 63.80,143.90 63.59,143.81 63.50,143.60 63.59,143.39 63.80,143.30 64.01,143.39 64.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0038" type="pole" color="90,90,100" fill="1" layer="4" shape="130.25,143.10 130.22,143.18 130.13,143.22 130.05,143.18 130.01,143.10 130.05,143.02 130.13,142.98 130.22,143.02 130.25,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0039" type="pole" color="90,90,100" fill="1" layer="4" shape="98.25,143.10 98.22,143.18 98.13,143.22 98.05,143.18 98.01,143.10 98.05,143.02 98.13,142.98 98.22,143.02 98.25,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0040" type="pole" color="90,90,100" fill="1" layer="4" shape="66.25,143.10 66.22,143.18 66.13,143.22 66.05,143.18 66.01,143.10 66.05,143.02 66.13,142.98 66.22,143.02 66.25,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0105" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,103.20 144.01,103.41 143.80,103.50 143.59,103.41 143.50,103.20 143.59,102.99 143.80,102.90 144.01,102.99 144.10,103.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0106" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,89.20 144.01,89.41 143.80,89.50 143.59,89.41 143.50,89.20 143.59,88.99 143.80,88.90 144.01,88.99 144.10,89.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0107" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,75.20 144.01,75.41 143.80,75.50 143.59,75.41 143.50,75.20 143.59,74.99 143.80,74.90 144.01,74.99 144.10,75.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0108" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,61.20 144.01,61.41 143.80,61.50 143.59,61.41 143.50,61.20 143.59,60.99 143.80,60.90 144.01,60.99 144.10,61.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0109" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,47.20 144.01,47.41 143.80,47.50 143.59,47.41 143.50,47.20 143.59,46.99 143.80,46.90 144.01,46.99 144.10,47.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0110" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,33.20 144.01,33.41 143.80,33.50 143.59,33.41 143.50,33.20 143.59,32.99 143.80,32.90 144.01,32.99 144.10,33.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0111" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,19.20 144.01,19.41 143.80,19.50 143.59,19.41 143.50,19.20 143.59,18.99 143.80,18.90 144.01,18.99 144.10,19.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0041" type="pole" color="90,90,100" fill="1" layer="4" shape="144.42,99.53 144.38,99.62 144.30,99.65 144.22,99.62 144.18,99.53 144.22,99.45 144.30,99.41 144.38,99.45 144.42,99.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0042" type="pole" color="90,90,100" fill="1" layer="4" shape="144.42,67.53 144.38,67.62 144.30,67.65 144.22,67.62 144.18,67.53 144.22,67.45 144.30,67.41 144.38,67.45 144.42,67.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0043" type="pole" color="90,90,100" fill="1" layer="4" shape="144.42,35.53 144.38,35.62 144.30,35.65 144.22,35.62 144.18,35.53 144.22,35.45 144.30,35.41 144.38,35.45 144.42,35.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0112" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,156.80 156.41,157.01 156.20,157.10 155.99,157.01 155.90,156.80 155.99,156.59 156.20,156.50 156.41,156.59 156.50,156.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0113" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,170.80 156.41,171.01 156.20,171.10 155.99,171.01 155.90,170.80 155.99,170.59 156.20,170.50 156.41,170.59 156.50,170.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0114" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,184.80 156.41,185.01 156.20,185.10 155.99,185.01 155.90,184.80 155.99,184.59 156.20,184.50 156.41,184.59 156.50,184.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0115" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,198.80 156.41,199.01 156.20,199.10 155.99,199.01 155.90,198.80 155.99,198.59 156.20,198.50 156.41,198.59 156.50,198.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0116" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,212.80 156.41,213.01 156.20,213.10 155.99,213.01 155.90,212.80 155.99,212.59 156.20,212.50 156.41,212.59 156.50,212.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0117" type="tree" color="46,125,50" fill="1" layer="3" shape="156.50,226.80 156.41,227.01 156.20,227.10 155.99,227.01 155.90,226.80 155.99,226.59 156.20,226.50 156.41,226.59 156.50,226.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0044" type="pole" color="90,90,100" fill="1" layer="4" shape="155.82,160.47 155.78,160.55 155.70,160.59 155.62,160.55 155.58,160.47 155.62,160.38 155.70,160.35 155.78,160.38 155.82,160.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0045" type="pole" color="90,90,100" fill="1" layer="4" shape="155.82,192.47 155.78,192.55 155.70,192.59 155.62,192.55 155.58,192.47 155.62,192.38 155.70,192.35 155.78,192.38 155.82,192.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0046" type="pole" color="90,90,100" fill="1" layer="4" shape="155.82,224.47 155.78,224.55 155.70,224.59 155.62,224.55 155.58,224.47 155.62,224.38 155.70,224.35 155.78,224.38 155.82,224.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0118" type="tree" color="46,125,50" fill="1" layer="3" shape="264.30,113.20 264.21,113.41 264.00,113.50 263.79,113.41 263.70,113.20 263.79,112.99 264.00,112.90 264.21,112.99 264.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0119" type="tree" color="46,125,50" fill="1" layer="3" shape="278.30,113.20 278.21,113.41 278.00,113.50 277.79,113.41 277.70,113.20 277.79,112.99 278.00,112.90 278.21,112.99 278.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0120" type="tree" color="46,125,50" fill="1" layer="3" shape="166.50,116.40 166.41,116.61 166.20,116.70 165.99,116.61 165.90,116.40 165.99,116.19 166.20,116.10 166.41,116.19 166.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0121" type="tree" color="46,125,50" fill="1" layer="3" shape="180.50,116.40 180.41,116.61 180.20,116.70 179.99,116.61 179.90,116.40 179.99,116.19 180.20,116.10 180.41,116.19 180.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0122" type="tree" color="46,125,50" fill="1" layer="3" shape="194.50,116.40 194.41,116.61 194.20,116.70 193.99,116.61 193.90,116.40 193.99,116.19 194.20,116.10 194.41,116.19 194.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0123" type="tree" color="46,125,50" fill="1" layer="3" shape="208.50,116.40 208.41,116.61 208.20,116.70 207.99,116.61 207.90,116.40 207.99,116.19 208.20,116.10 208.41,116.19 208.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0124" type="tree" color="46,125,50" fill="1" layer="3" shape="222.50,116.40 222.41,116.61 222.20,116.70 221.99,116.61 221.90,116.40 221.99,116.19 222.20,116.10 222.41,116.19 222.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0125" type="tree" color="46,125,50" fill="1" layer="3" shape="236.50,116.40 236.41,116.61 236.20,116.70 235.99,116.61 235.90,116.40 235.99,116.19 236.20,116.10 236.41,116.19 236.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0047" type="pole" color="90,90,100" fill="1" layer="4" shape="169.99,116.90 169.95,116.98 169.87,117.02 169.78,116.98 169.75,116.90 169.78,116.82 169.87,116.78 169.95,116.82 169.99,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0048" type="pole" color="90,90,100" fill="1" layer="4" shape="201.99,116.90 201.95,116.98 201.87,117.02 201.78,116.98 201.75,116.90 201.78,116.82 201.87,116.78 201.95,116.82 201.99,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0049" type="pole" color="90,90,100" fill="1" layer="4" shape="233.99,116.90 233.95,116.98 233.87,117.02 233.78,116.98 233.75,116.90 233.78,116.82 233.87,116.78 233.95,116.82 233.99,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0126" type="tree" color="46,125,50" fill="1" layer="3" shape="36.30,276.80 36.21,277.01 36.00,277.10 35.79,277.01 35.70,276.80 35.79,276.59 36.00,276.50 36.21,276.59 36.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0127" type="tree" color="46,125,50" fill="1" layer="3" shape="22.30,276.80 22.21,277.01 22.00,277.10 21.79,277.01 21.70,276.80 21.79,276.59 22.00,276.50 22.21,276.59 22.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0128" type="tree" color="46,125,50" fill="1" layer="3" shape="134.10,273.60 134.01,273.81 133.80,273.90 133.59,273.81 133.50,273.60 133.59,273.39 133.80,273.30 134.01,273.39 134.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0129" type="tree" color="46,125,50" fill="1" layer="3" shape="120.10,273.60 120.01,273.81 119.80,273.90 119.59,273.81 119.50,273.60 119.59,273.39 119.80,273.30 120.01,273.39 120.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0130" type="tree" color="46,125,50" fill="1" layer="3" shape="106.10,273.60 106.01,273.81 105.80,273.90 105.59,273.81 105.50,273.60 105.59,273.39 105.80,273.30 106.01,273.39 106.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0131" type="tree" color="46,125,50" fill="1" layer="3" shape="92.10,273.60 92.01,273.81 91.80,273.90 91.59,273.81 91.50,273.60 91.59,273.39 91.80,273.30 92.01,273.39 92.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0132" type="tree" color="46,125,50" fill="1" layer="3" shape="78.10,273.60 78.01,273.81 77.80,273.90 77.59,273.81 77.50,273.60 77.59,273.39 77.80,273.30 78.01,273.39 78.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0133" type="tree" color="46,125,50" fill="1" layer="3" shape="64.10,273.60 64.01,273.81 63.80,273.90 63.59,273.81 63.50,273.60 63.59,273.39 63.80,273.30 64.01,273.39 64.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0050" type="pole" color="90,90,100" fill="1" layer="4" shape="130.25,273.10 130.22,273.18 130.13,273.22 130.05,273.18 130.01,273.10 130.05,273.02 130.13,272.98 130.22,273.02 130.25,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0051" type="pole" color="90,90,100" fill="1" layer="4" shape="98.25,273.10 98.22,273.18 98.13,273.22 98.05,273.18 98.01,273.10 98.05,273.02 98.13,272.98 98.22,273.02 98.25,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0052" type="pole" color="90,90,100" fill="1" layer="4" shape="66.25,273.10 66.22,273.18 66.13,273.22 66.05,273.18 66.01,273.10 66.05,273.02 66.13,272.98 66.22,273.02 66.25,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0134" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,236.40 144.01,236.61 143.80,236.70 143.59,236.61 143.50,236.40 143.59,236.19 143.80,236.10 144.01,236.19 144.10,236.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0135" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,222.40 144.01,222.61 143.80,222.70 143.59,222.61 143.50,222.40 143.59,222.19 143.80,222.10 144.01,222.19 144.10,222.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0136" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,208.40 144.01,208.61 143.80,208.70 143.59,208.61 143.50,208.40 143.59,208.19 143.80,208.10 144.01,208.19 144.10,208.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0137" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,194.40 144.01,194.61 143.80,194.70 143.59,194.61 143.50,194.40 143.59,194.19 143.80,194.10 144.01,194.19 144.10,194.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0138" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,180.40 144.01,180.61 143.80,180.70 143.59,180.61 143.50,180.40 143.59,180.19 143.80,180.10 144.01,180.19 144.10,180.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0139" type="tree" color="46,125,50" fill="1" layer="3" shape="144.10,166.40 144.01,166.61 143.80,166.70 143.59,166.61 143.50,166.40 143.59,166.19 143.80,166.10 144.01,166.19 144.10,166.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0053" type="pole" color="90,90,100" fill="1" layer="4" shape="144.42,232.73 144.38,232.82 144.30,232.85 144.22,232.82 144.18,232.73 144.22,232.65 144.30,232.61 144.38,232.65 144.42,232.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0054" type="pole" color="90,90,100" fill="1" layer="4" shape="144.42,200.73 144.38,200.82 144.30,200.85 144.22,200.82 144.18,200.73 144.22,200.65 144.30,200.61 144.38,200.65 144.42,200.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0055" type="pole" color="90,90,100" fill="1" layer="4" shape="144.42,168.73 144.38,168.82 144.30,168.85 144.22,168.82 144.18,168.73 144.22,168.65 144.30,168.61 144.38,168.65 144.42,168.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0140" type="tree" color="46,125,50" fill="1" layer="3" shape="264.30,243.20 264.21,243.41 264.00,243.50 263.79,243.41 263.70,243.20 263.79,242.99 264.00,242.90 264.21,242.99 264.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0141" type="tree" color="46,125,50" fill="1" layer="3" shape="278.30,243.20 278.21,243.41 278.00,243.50 277.79,243.41 277.70,243.20 277.79,242.99 278.00,242.90 278.21,242.99 278.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0142" type="tree" color="46,125,50" fill="1" layer="3" shape="166.50,246.40 166.41,246.61 166.20,246.70 165.99,246.61 165.90,246.40 165.99,246.19 166.20,246.10 166.41,246.19 166.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0143" type="tree" color="46,125,50" fill="1" layer="3" shape="180.50,246.40 180.41,246.61 180.20,246.70 179.99,246.61 179.90,246.40 179.99,246.19 180.20,246.10 180.41,246.19 180.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0144" type="tree" color="46,125,50" fill="1" layer="3" shape="194.50,246.40 194.41,246.61 194.20,246.70 193.99,246.61 193.90,246.40 193.99,246.19 194.20,246.10 194.41,246.19 194.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0145" type="tree" color="46,125,50" fill="1" layer="3" shape="208.50,246.40 208.41,246.61 208.20,246.70 207.99,246.61 207.90,246.40 207.99,246.19 208.20,246.10 208.41,246.19 208.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0146" type="tree" color="46,125,50" fill="1" layer="3" shape="222.50,246.40 222.41,246.61 222.20,246.70 221.99,246.61 221.90,246.40 221.99,246.19 222.20,246.10 222.41,246.19 222.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0147" type="tree" color="46,125,50" fill="1" layer="3" shape="236.50,246.40 236.41,246.61 236.20,246.70 235.99,246.61 235.90,246.40 235.99,246.19 236.20,246.10 236.41,246.19 236.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0056" type="pole" color="90,90,100" fill="1" layer="4" shape="169.99,246.90 169.95,246.98 169.87,247.02 169.78,246.98 169.75,246.90 169.78,246.82 169.87,246.78 169.95,246.82 169.99,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0057" type="pole" color="90,90,100" fill="1" layer="4" shape="201.99,246.90 201.95,246.98 201.87,247.02 201.78,246.98 201.75,246.90 201.78,246.82 201.87,246.78 201.95,246.82 201.99,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0058" type="pole" color="90,90,100" fill="1" layer="4" shape="233.99,246.90 233.95,246.98 233.87,247.02 233.78,246.98 233.75,246.90 233.78,246.82 233.87,246.78 233.95,246.82 233.99,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0148" type="tree" color="46,125,50" fill="1" layer="3" shape="141.30,399.90 141.21,400.11 141.00,400.20 140.79,400.11 140.70,399.90 140.79,399.69 141.00,399.60 141.21,399.69 141.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0149" type="tree" color="46,125,50" fill="1" layer="3" shape="127.30,399.90 127.21,400.11 127.00,400.20 126.79,400.11 126.70,399.90 126.79,399.69 127.00,399.60 127.21,399.69 127.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0150" type="tree" color="46,125,50" fill="1" layer="3" shape="113.30,399.90 113.21,400.11 113.00,400.20 112.79,400.11 112.70,399.90 112.79,399.69 113.00,399.60 113.21,399.69 113.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0151" type="tree" color="46,125,50" fill="1" layer="3" shape="99.30,399.90 99.21,400.11 99.00,400.20 98.79,400.11 98.70,399.90 98.79,399.69 99.00,399.60 99.21,399.69 99.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0152" type="tree" color="46,125,50" fill="1" layer="3" shape="85.30,399.90 85.21,400.11 85.00,400.20 84.79,400.11 84.70,399.90 84.79,399.69 85.00,399.60 85.21,399.69 85.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0153" type="tree" color="46,125,50" fill="1" layer="3" shape="71.30,399.90 71.21,400.11 71.00,400.20 70.79,400.11 70.70,399.90 70.79,399.69 71.00,399.60 71.21,399.69 71.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0154" type="tree" color="46,125,50" fill="1" layer="3" shape="57.30,399.90 57.21,400.11 57.00,400.20 56.79,400.11 56.70,399.90 56.79,399.69 57.00,399.60 57.21,399.69 57.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0155" type="tree" color="46,125,50" fill="1" layer="3" shape="43.30,399.90 43.21,400.11 43.00,400.20 42.79,400.11 42.70,399.90 42.79,399.69 43.00,399.60 43.21,399.69 43.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0156" type="tree" color="46,125,50" fill="1" layer="3" shape="29.30,399.90 29.21,400.11 29.00,400.20 28.79,400.11 28.70,399.90 28.79,399.69 29.00,399.60 29.21,399.69 29.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0157" type="tree" color="46,125,50" fill="1" layer="3" shape="15.30,399.90 15.21,400.11 15.00,400.20 14.79,400.11 14.70,399.90 14.79,399.69 15.00,399.60 15.21,399.69 15.30,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0059" type="pole" color="90,90,100" fill="1" layer="4" shape="137.45,399.40 137.42,399.48 137.33,399.52 137.25,399.48 137.21,399.40 137.25,399.32 137.33,399.28 137.42,399.32 137.45,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0060" type="pole" color="90,90,100" fill="1" layer="4" shape="105.45,399.40 105.42,399.48 105.33,399.52 105.25,399.48 105.21,399.40 105.25,399.32 105.33,399.28 105.42,399.32 105.45,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0061" type="pole" color="90,90,100" fill="1" layer="4" shape="73.45,399.40 73.42,399.48 73.33,399.52 73.25,399.48 73.21,399.40 73.25,399.32 73.33,399.28 73.42,399.32 73.45,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0158" type="tree" color="46,125,50" fill="1" layer="3" shape="159.30,380.10 159.21,380.31 159.00,380.40 158.79,380.31 158.70,380.10 158.79,379.89 159.00,379.80 159.21,379.89 159.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0159" type="tree" color="46,125,50" fill="1" layer="3" shape="173.30,380.10 173.21,380.31 173.00,380.40 172.79,380.31 172.70,380.10 172.79,379.89 173.00,379.80 173.21,379.89 173.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0160" type="tree" color="46,125,50" fill="1" layer="3" shape="187.30,380.10 187.21,380.31 187.00,380.40 186.79,380.31 186.70,380.10 186.79,379.89 187.00,379.80 187.21,379.89 187.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0161" type="tree" color="46,125,50" fill="1" layer="3" shape="201.30,380.10 201.21,380.31 201.00,380.40 200.79,380.31 200.70,380.10 200.79,379.89 201.00,379.80 201.21,379.89 201.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0162" type="tree" color="46,125,50" fill="1" layer="3" shape="215.30,380.10 215.21,380.31 215.00,380.40 214.79,380.31 214.70,380.10 214.79,379.89 215.00,379.80 215.21,379.89 215.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0163" type="tree" color="46,125,50" fill="1" layer="3" shape="229.30,380.10 229.21,380.31 229.00,380.40 228.79,380.31 228.70,380.10 228.79,379.89 229.00,379.80 229.21,379.89 229.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0164" type="tree" color="46,125,50" fill="1" layer="3" shape="243.30,380.10 243.21,380.31 243.00,380.40 242.79,380.31 242.70,380.10 242.79,379.89 243.00,379.80 243.21,379.89 243.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0165" type="tree" color="46,125,50" fill="1" layer="3" shape="257.30,380.10 257.21,380.31 257.00,380.40 256.79,380.31 256.70,380.10 256.79,379.89 257.00,379.80 257.21,379.89 257.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0166" type="tree" color="46,125,50" fill="1" layer="3" shape="271.30,380.10 271.21,380.31 271.00,380.40 270.79,380.31 270.70,380.10 270.79,379.89 271.00,379.80 271.21,379.89 271.30,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0062" type="pole" color="90,90,100" fill="1" layer="4" shape="162.79,380.60 162.75,380.68 162.67,380.72 162.58,380.68 162.55,380.60 162.58,380.52 162.67,380.48 162.75,380.52 162.79,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0063" type="pole" color="90,90,100" fill="1" layer="4" shape="194.79,380.60 194.75,380.68 194.67,380.72 194.58,380.68 194.55,380.60 194.58,380.52 194.67,380.48 194.75,380.52 194.79,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0064" type="pole" color="90,90,100" fill="1" layer="4" shape="226.79,380.60 226.75,380.68 226.67,380.72 226.58,380.68 226.55,380.60 226.58,380.52 226.67,380.48 226.75,380.52 226.79,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0167" type="tree" color="46,125,50" fill="1" layer="3" shape="276.70,9.90 276.61,10.11 276.40,10.20 276.19,10.11 276.10,9.90 276.19,9.69 276.40,9.60 276.61,9.69 276.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0168" type="tree" color="46,125,50" fill="1" layer="3" shape="262.70,9.90 262.61,10.11 262.40,10.20 262.19,10.11 262.10,9.90 262.19,9.69 262.40,9.60 262.61,9.69 262.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0169" type="tree" color="46,125,50" fill="1" layer="3" shape="248.70,9.90 248.61,10.11 248.40,10.20 248.19,10.11 248.10,9.90 248.19,9.69 248.40,9.60 248.61,9.69 248.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0170" type="tree" color="46,125,50" fill="1" layer="3" shape="234.70,9.90 234.61,10.11 234.40,10.20 234.19,10.11 234.10,9.90 234.19,9.69 234.40,9.60 234.61,9.69 234.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0171" type="tree" color="46,125,50" fill="1" layer="3" shape="220.70,9.90 220.61,10.11 220.40,10.20 220.19,10.11 220.10,9.90 220.19,9.69 220.40,9.60 220.61,9.69 220.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0172" type="tree" color="46,125,50" fill="1" layer="3" shape="206.70,9.90 206.61,10.11 206.40,10.20 206.19,10.11 206.10,9.90 206.19,9.69 206.40,9.60 206.61,9.69 206.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0173" type="tree" color="46,125,50" fill="1" layer="3" shape="192.70,9.90 192.61,10.11 192.40,10.20 192.19,10.11 192.10,9.90 192.19,9.69 192.40,9.60 192.61,9.69 192.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0174" type="tree" color="46,125,50" fill="1" layer="3" shape="178.70,9.90 178.61,10.11 178.40,10.20 178.19,10.11 178.10,9.90 178.19,9.69 178.40,9.60 178.61,9.69 178.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0175" type="tree" color="46,125,50" fill="1" layer="3" shape="164.70,9.90 164.61,10.11 164.40,10.20 164.19,10.11 164.10,9.90 164.19,9.69 164.40,9.60 164.61,9.69 164.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0065" type="pole" color="90,90,100" fill="1" layer="4" shape="272.85,9.40 272.82,9.48 272.73,9.52 272.65,9.48 272.61,9.40 272.65,9.32 272.73,9.28 272.82,9.32 272.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0066" type="pole" color="90,90,100" fill="1" layer="4" shape="240.85,9.40 240.82,9.48 240.73,9.52 240.65,9.48 240.61,9.40 240.65,9.32 240.73,9.28 240.82,9.32 240.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0067" type="pole" color="90,90,100" fill="1" layer="4" shape="208.85,9.40 208.82,9.48 208.73,9.52 208.65,9.48 208.61,9.40 208.65,9.32 208.73,9.28 208.82,9.32 208.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0176" type="tree" color="46,125,50" fill="1" layer="3" shape="313.40,94.00 313.31,94.21 313.10,94.30 312.89,94.21 312.80,94.00 312.89,93.79 313.10,93.70 313.31,93.79 313.40,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0177" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,20.40 310.11,20.61 309.90,20.70 309.69,20.61 309.60,20.40 309.69,20.19 309.90,20.10 310.11,20.19 310.20,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0178" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,34.40 310.11,34.61 309.90,34.70 309.69,34.61 309.60,34.40 309.69,34.19 309.90,34.10 310.11,34.19 310.20,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0179" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,48.40 310.11,48.61 309.90,48.70 309.69,48.61 309.60,48.40 309.69,48.19 309.90,48.10 310.11,48.19 310.20,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0180" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,62.40 310.11,62.61 309.90,62.70 309.69,62.61 309.60,62.40 309.69,62.19 309.90,62.10 310.11,62.19 310.20,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0068" type="pole" color="90,90,100" fill="1" layer="4" shape="309.52,24.07 309.48,24.15 309.40,24.19 309.32,24.15 309.28,24.07 309.32,23.98 309.40,23.95 309.48,23.98 309.52,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0069" type="pole" color="90,90,100" fill="1" layer="4" shape="309.52,56.07 309.48,56.15 309.40,56.19 309.32,56.15 309.28,56.07 309.32,55.98 309.40,55.95 309.48,55.98 309.52,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0181" type="tree" color="46,125,50" fill="1" layer="3" shape="414.30,-13.10 414.21,-12.89 414.00,-12.80 413.79,-12.89 413.70,-13.10 413.79,-13.31 414.00,-13.40 414.21,-13.31 414.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0182" type="tree" color="46,125,50" fill="1" layer="3" shape="428.30,-13.10 428.21,-12.89 428.00,-12.80 427.79,-12.89 427.70,-13.10 427.79,-13.31 428.00,-13.40 428.21,-13.31 428.30,-13.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0183" type="tree" color="46,125,50" fill="1" layer="3" shape="320.70,-9.90 320.61,-9.69 320.40,-9.60 320.19,-9.69 320.10,-9.90 320.19,-10.11 320.40,-10.20 320.61,-10.11 320.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0184" type="tree" color="46,125,50" fill="1" layer="3" shape="334.70,-9.90 334.61,-9.69 334.40,-9.60 334.19,-9.69 334.10,-9.90 334.19,-10.11 334.40,-10.20 334.61,-10.11 334.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0185" type="tree" color="46,125,50" fill="1" layer="3" shape="348.70,-9.90 348.61,-9.69 348.40,-9.60 348.19,-9.69 348.10,-9.90 348.19,-10.11 348.40,-10.20 348.61,-10.11 348.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0186" type="tree" color="46,125,50" fill="1" layer="3" shape="362.70,-9.90 362.61,-9.69 362.40,-9.60 362.19,-9.69 362.10,-9.90 362.19,-10.11 362.40,-10.20 362.61,-10.11 362.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0187" type="tree" color="46,125,50" fill="1" layer="3" shape="376.70,-9.90 376.61,-9.69 376.40,-9.60 376.19,-9.69 376.10,-9.90 376.19,-10.11 376.40,-10.20 376.61,-10.11 376.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0070" type="pole" color="90,90,100" fill="1" layer="4" shape="324.19,-9.40 324.15,-9.32 324.07,-9.28 323.98,-9.32 323.95,-9.40 323.98,-9.48 324.07,-9.52 324.15,-9.48 324.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0071" type="pole" color="90,90,100" fill="1" layer="4" shape="356.19,-9.40 356.15,-9.32 356.07,-9.28 355.98,-9.32 355.95,-9.40 355.98,-9.48 356.07,-9.52 356.15,-9.48 356.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0072" type="pole" color="90,90,100" fill="1" layer="4" shape="388.19,-9.40 388.15,-9.32 388.07,-9.28 387.98,-9.32 387.95,-9.40 387.98,-9.48 388.07,-9.52 388.15,-9.48 388.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0188" type="tree" color="46,125,50" fill="1" layer="3" shape="186.30,146.80 186.21,147.01 186.00,147.10 185.79,147.01 185.70,146.80 185.79,146.59 186.00,146.50 186.21,146.59 186.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0189" type="tree" color="46,125,50" fill="1" layer="3" shape="172.30,146.80 172.21,147.01 172.00,147.10 171.79,147.01 171.70,146.80 171.79,146.59 172.00,146.50 172.21,146.59 172.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0073" type="pole" color="90,90,100" fill="1" layer="4" shape="182.45,146.30 182.42,146.38 182.33,146.42 182.25,146.38 182.21,146.30 182.25,146.22 182.33,146.18 182.42,146.22 182.45,146.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0190" type="tree" color="46,125,50" fill="1" layer="3" shape="277.20,143.60 277.11,143.81 276.90,143.90 276.69,143.81 276.60,143.60 276.69,143.39 276.90,143.30 277.11,143.39 277.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0191" type="tree" color="46,125,50" fill="1" layer="3" shape="263.20,143.60 263.11,143.81 262.90,143.90 262.69,143.81 262.60,143.60 262.69,143.39 262.90,143.30 263.11,143.39 263.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0192" type="tree" color="46,125,50" fill="1" layer="3" shape="249.20,143.60 249.11,143.81 248.90,143.90 248.69,143.81 248.60,143.60 248.69,143.39 248.90,143.30 249.11,143.39 249.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0193" type="tree" color="46,125,50" fill="1" layer="3" shape="235.20,143.60 235.11,143.81 234.90,143.90 234.69,143.81 234.60,143.60 234.69,143.39 234.90,143.30 235.11,143.39 235.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0194" type="tree" color="46,125,50" fill="1" layer="3" shape="221.20,143.60 221.11,143.81 220.90,143.90 220.69,143.81 220.60,143.60 220.69,143.39 220.90,143.30 221.11,143.39 221.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0074" type="pole" color="90,90,100" fill="1" layer="4" shape="273.35,143.10 273.32,143.18 273.23,143.22 273.15,143.18 273.11,143.10 273.15,143.02 273.23,142.98 273.32,143.02 273.35,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0075" type="pole" color="90,90,100" fill="1" layer="4" shape="241.35,143.10 241.32,143.18 241.23,143.22 241.15,143.18 241.11,143.10 241.15,143.02 241.23,142.98 241.32,143.02 241.35,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0195" type="tree" color="46,125,50" fill="1" layer="3" shape="287.20,36.00 287.11,36.21 286.90,36.30 286.69,36.21 286.60,36.00 286.69,35.79 286.90,35.70 287.11,35.79 287.20,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0196" type="tree" color="46,125,50" fill="1" layer="3" shape="287.20,22.00 287.11,22.21 286.90,22.30 286.69,22.21 286.60,22.00 286.69,21.79 286.90,21.70 287.11,21.79 287.20,22.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0197" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,103.20 290.31,103.41 290.10,103.50 289.89,103.41 289.80,103.20 289.89,102.99 290.10,102.90 290.31,102.99 290.40,103.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0198" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,89.20 290.31,89.41 290.10,89.50 289.89,89.41 289.80,89.20 289.89,88.99 290.10,88.90 290.31,88.99 290.40,89.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0199" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,75.20 290.31,75.41 290.10,75.50 289.89,75.41 289.80,75.20 289.89,74.99 290.10,74.90 290.31,74.99 290.40,75.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0200" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,61.20 290.31,61.41 290.10,61.50 289.89,61.41 289.80,61.20 289.89,60.99 290.10,60.90 290.31,60.99 290.40,61.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0076" type="pole" color="90,90,100" fill="1" layer="4" shape="290.72,99.53 290.68,99.62 290.60,99.65 290.52,99.62 290.48,99.53 290.52,99.45 290.60,99.41 290.68,99.45 290.72,99.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0077" type="pole" color="90,90,100" fill="1" layer="4" shape="290.72,67.53 290.68,67.62 290.60,67.65 290.52,67.62 290.48,67.53 290.52,67.45 290.60,67.41 290.68,67.45 290.72,67.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0201" type="tree" color="46,125,50" fill="1" layer="3" shape="313.40,224.00 313.31,224.21 313.10,224.30 312.89,224.21 312.80,224.00 312.89,223.79 313.10,223.70 313.31,223.79 313.40,224.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0202" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,156.80 310.11,157.01 309.90,157.10 309.69,157.01 309.60,156.80 309.69,156.59 309.90,156.50 310.11,156.59 310.20,156.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0203" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,170.80 310.11,171.01 309.90,171.10 309.69,171.01 309.60,170.80 309.69,170.59 309.90,170.50 310.11,170.59 310.20,170.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0204" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,184.80 310.11,185.01 309.90,185.10 309.69,185.01 309.60,184.80 309.69,184.59 309.90,184.50 310.11,184.59 310.20,184.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0205" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,198.80 310.11,199.01 309.90,199.10 309.69,199.01 309.60,198.80 309.69,198.59 309.90,198.50 310.11,198.59 310.20,198.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0078" type="pole" color="90,90,100" fill="1" layer="4" shape="309.52,160.47 309.48,160.55 309.40,160.59 309.32,160.55 309.28,160.47 309.32,160.38 309.40,160.35 309.48,160.38 309.52,160.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0079" type="pole" color="90,90,100" fill="1" layer="4" shape="309.52,192.47 309.48,192.55 309.40,192.59 309.32,192.55 309.28,192.47 309.32,192.38 309.40,192.35 309.48,192.38 309.52,192.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0206" type="tree" color="46,125,50" fill="1" layer="3" shape="414.30,113.20 414.21,113.41 414.00,113.50 413.79,113.41 413.70,113.20 413.79,112.99 414.00,112.90 414.21,112.99 414.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0207" type="tree" color="46,125,50" fill="1" layer="3" shape="428.30,113.20 428.21,113.41 428.00,113.50 427.79,113.41 427.70,113.20 427.79,112.99 428.00,112.90 428.21,112.99 428.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0208" type="tree" color="46,125,50" fill="1" layer="3" shape="323.40,116.40 323.31,116.61 323.10,116.70 322.89,116.61 322.80,116.40 322.89,116.19 323.10,116.10 323.31,116.19 323.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0209" type="tree" color="46,125,50" fill="1" layer="3" shape="337.40,116.40 337.31,116.61 337.10,116.70 336.89,116.61 336.80,116.40 336.89,116.19 337.10,116.10 337.31,116.19 337.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0210" type="tree" color="46,125,50" fill="1" layer="3" shape="351.40,116.40 351.31,116.61 351.10,116.70 350.89,116.61 350.80,116.40 350.89,116.19 351.10,116.10 351.31,116.19 351.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0211" type="tree" color="46,125,50" fill="1" layer="3" shape="365.40,116.40 365.31,116.61 365.10,116.70 364.89,116.61 364.80,116.40 364.89,116.19 365.10,116.10 365.31,116.19 365.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0212" type="tree" color="46,125,50" fill="1" layer="3" shape="379.40,116.40 379.31,116.61 379.10,116.70 378.89,116.61 378.80,116.40 378.89,116.19 379.10,116.10 379.31,116.19 379.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0080" type="pole" color="90,90,100" fill="1" layer="4" shape="326.89,116.90 326.85,116.98 326.77,117.02 326.68,116.98 326.65,116.90 326.68,116.82 326.77,116.78 326.85,116.82 326.89,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0081" type="pole" color="90,90,100" fill="1" layer="4" shape="358.89,116.90 358.85,116.98 358.77,117.02 358.68,116.98 358.65,116.90 358.68,116.82 358.77,116.78 358.85,116.82 358.89,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0213" type="tree" color="46,125,50" fill="1" layer="3" shape="277.20,273.60 277.11,273.81 276.90,273.90 276.69,273.81 276.60,273.60 276.69,273.39 276.90,273.30 277.11,273.39 277.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0214" type="tree" color="46,125,50" fill="1" layer="3" shape="263.20,273.60 263.11,273.81 262.90,273.90 262.69,273.81 262.60,273.60 262.69,273.39 262.90,273.30 263.11,273.39 263.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0215" type="tree" color="46,125,50" fill="1" layer="3" shape="249.20,273.60 249.11,273.81 248.90,273.90 248.69,273.81 248.60,273.60 248.69,273.39 248.90,273.30 249.11,273.39 249.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0216" type="tree" color="46,125,50" fill="1" layer="3" shape="235.20,273.60 235.11,273.81 234.90,273.90 234.69,273.81 234.60,273.60 234.69,273.39 234.90,273.30 235.11,273.39 235.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0217" type="tree" color="46,125,50" fill="1" layer="3" shape="221.20,273.60 221.11,273.81 220.90,273.90 220.69,273.81 220.60,273.60 220.69,273.39 220.90,273.30 221.11,273.39 221.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0218" type="tree" color="46,125,50" fill="1" layer="3" shape="207.20,273.60 207.11,273.81 206.90,273.90 206.69,273.81 206.60,273.60 206.69,273.39 206.90,273.30 207.11,273.39 207.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0219" type="tree" color="46,125,50" fill="1" layer="3" shape="193.20,273.60 193.11,273.81 192.90,273.90 192.69,273.81 192.60,273.60 192.69,273.39 192.90,273.30 193.11,273.39 193.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0220" type="tree" color="46,125,50" fill="1" layer="3" shape="179.20,273.60 179.11,273.81 178.90,273.90 178.69,273.81 178.60,273.60 178.69,273.39 178.90,273.30 179.11,273.39 179.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0221" type="tree" color="46,125,50" fill="1" layer="3" shape="165.20,273.60 165.11,273.81 164.90,273.90 164.69,273.81 164.60,273.60 164.69,273.39 164.90,273.30 165.11,273.39 165.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0082" type="pole" color="90,90,100" fill="1" layer="4" shape="273.35,273.10 273.32,273.18 273.23,273.22 273.15,273.18 273.11,273.10 273.15,273.02 273.23,272.98 273.32,273.02 273.35,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0083" type="pole" color="90,90,100" fill="1" layer="4" shape="241.35,273.10 241.32,273.18 241.23,273.22 241.15,273.18 241.11,273.10 241.15,273.02 241.23,272.98 241.32,273.02 241.35,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0084" type="pole" color="90,90,100" fill="1" layer="4" shape="209.35,273.10 209.32,273.18 209.23,273.22 209.15,273.18 209.11,273.10 209.15,273.02 209.23,272.98 209.32,273.02 209.35,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0222" type="tree" color="46,125,50" fill="1" layer="3" shape="287.20,166.00 287.11,166.21 286.90,166.30 286.69,166.21 286.60,166.00 286.69,165.79 286.90,165.70 287.11,165.79 287.20,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0223" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,233.20 290.31,233.41 290.10,233.50 289.89,233.41 289.80,233.20 289.89,232.99 290.10,232.90 290.31,232.99 290.40,233.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0224" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,219.20 290.31,219.41 290.10,219.50 289.89,219.41 289.80,219.20 289.89,218.99 290.10,218.90 290.31,218.99 290.40,219.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0225" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,205.20 290.31,205.41 290.10,205.50 289.89,205.41 289.80,205.20 289.89,204.99 290.10,204.90 290.31,204.99 290.40,205.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0226" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,191.20 290.31,191.41 290.10,191.50 289.89,191.41 289.80,191.20 289.89,190.99 290.10,190.90 290.31,190.99 290.40,191.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0085" type="pole" color="90,90,100" fill="1" layer="4" shape="290.72,229.53 290.68,229.62 290.60,229.65 290.52,229.62 290.48,229.53 290.52,229.45 290.60,229.41 290.68,229.45 290.72,229.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0086" type="pole" color="90,90,100" fill="1" layer="4" shape="290.72,197.53 290.68,197.62 290.60,197.65 290.52,197.62 290.48,197.53 290.52,197.45 290.60,197.41 290.68,197.45 290.72,197.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0227" type="tree" color="46,125,50" fill="1" layer="3" shape="313.40,354.00 313.31,354.21 313.10,354.30 312.89,354.21 312.80,354.00 312.89,353.79 313.10,353.70 313.31,353.79 313.40,354.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0228" type="tree" color="46,125,50" fill="1" layer="3" shape="313.40,368.00 313.31,368.21 313.10,368.30 312.89,368.21 312.80,368.00 312.89,367.79 313.10,367.70 313.31,367.79 313.40,368.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0229" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,286.80 310.11,287.01 309.90,287.10 309.69,287.01 309.60,286.80 309.69,286.59 309.90,286.50 310.11,286.59 310.20,286.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0230" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,300.80 310.11,301.01 309.90,301.10 309.69,301.01 309.60,300.80 309.69,300.59 309.90,300.50 310.11,300.59 310.20,300.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0231" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,314.80 310.11,315.01 309.90,315.10 309.69,315.01 309.60,314.80 309.69,314.59 309.90,314.50 310.11,314.59 310.20,314.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0232" type="tree" color="46,125,50" fill="1" layer="3" shape="310.20,328.80 310.11,329.01 309.90,329.10 309.69,329.01 309.60,328.80 309.69,328.59 309.90,328.50 310.11,328.59 310.20,328.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0087" type="pole" color="90,90,100" fill="1" layer="4" shape="309.52,290.47 309.48,290.55 309.40,290.59 309.32,290.55 309.28,290.47 309.32,290.38 309.40,290.35 309.48,290.38 309.52,290.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0088" type="pole" color="90,90,100" fill="1" layer="4" shape="309.52,322.47 309.48,322.55 309.40,322.59 309.32,322.55 309.28,322.47 309.32,322.38 309.40,322.35 309.48,322.38 309.52,322.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0233" type="tree" color="46,125,50" fill="1" layer="3" shape="414.30,243.20 414.21,243.41 414.00,243.50 413.79,243.41 413.70,243.20 413.79,242.99 414.00,242.90 414.21,242.99 414.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0234" type="tree" color="46,125,50" fill="1" layer="3" shape="428.30,243.20 428.21,243.41 428.00,243.50 427.79,243.41 427.70,243.20 427.79,242.99 428.00,242.90 428.21,242.99 428.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0235" type="tree" color="46,125,50" fill="1" layer="3" shape="323.40,246.40 323.31,246.61 323.10,246.70 322.89,246.61 322.80,246.40 322.89,246.19 323.10,246.10 323.31,246.19 323.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0236" type="tree" color="46,125,50" fill="1" layer="3" shape="337.40,246.40 337.31,246.61 337.10,246.70 336.89,246.61 336.80,246.40 336.89,246.19 337.10,246.10 337.31,246.19 337.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0237" type="tree" color="46,125,50" fill="1" layer="3" shape="351.40,246.40 351.31,246.61 351.10,246.70 350.89,246.61 350.80,246.40 350.89,246.19 351.10,246.10 351.31,246.19 351.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0238" type="tree" color="46,125,50" fill="1" layer="3" shape="365.40,246.40 365.31,246.61 365.10,246.70 364.89,246.61 364.80,246.40 364.89,246.19 365.10,246.10 365.31,246.19 365.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0239" type="tree" color="46,125,50" fill="1" layer="3" shape="379.40,246.40 379.31,246.61 379.10,246.70 378.89,246.61 378.80,246.40 378.89,246.19 379.10,246.10 379.31,246.19 379.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0089" type="pole" color="90,90,100" fill="1" layer="4" shape="326.89,246.90 326.85,246.98 326.77,247.02 326.68,246.98 326.65,246.90 326.68,246.82 326.77,246.78 326.85,246.82 326.89,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0090" type="pole" color="90,90,100" fill="1" layer="4" shape="358.89,246.90 358.85,246.98 358.77,247.02 358.68,246.98 358.65,246.90 358.68,246.82 358.77,246.78 358.85,246.82 358.89,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0240" type="tree" color="46,125,50" fill="1" layer="3" shape="279.90,399.90 279.81,400.11 279.60,400.20 279.39,400.11 279.30,399.90 279.39,399.69 279.60,399.60 279.81,399.69 279.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0241" type="tree" color="46,125,50" fill="1" layer="3" shape="265.90,399.90 265.81,400.11 265.60,400.20 265.39,400.11 265.30,399.90 265.39,399.69 265.60,399.60 265.81,399.69 265.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0242" type="tree" color="46,125,50" fill="1" layer="3" shape="251.90,399.90 251.81,400.11 251.60,400.20 251.39,400.11 251.30,399.90 251.39,399.69 251.60,399.60 251.81,399.69 251.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0243" type="tree" color="46,125,50" fill="1" layer="3" shape="237.90,399.90 237.81,400.11 237.60,400.20 237.39,400.11 237.30,399.90 237.39,399.69 237.60,399.60 237.81,399.69 237.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0244" type="tree" color="46,125,50" fill="1" layer="3" shape="223.90,399.90 223.81,400.11 223.60,400.20 223.39,400.11 223.30,399.90 223.39,399.69 223.60,399.60 223.81,399.69 223.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0245" type="tree" color="46,125,50" fill="1" layer="3" shape="209.90,399.90 209.81,400.11 209.60,400.20 209.39,400.11 209.30,399.90 209.39,399.69 209.60,399.60 209.81,399.69 209.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0246" type="tree" color="46,125,50" fill="1" layer="3" shape="195.90,399.90 195.81,400.11 195.60,400.20 195.39,400.11 195.30,399.90 195.39,399.69 195.60,399.60 195.81,399.69 195.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0247" type="tree" color="46,125,50" fill="1" layer="3" shape="181.90,399.90 181.81,400.11 181.60,400.20 181.39,400.11 181.30,399.90 181.39,399.69 181.60,399.60 181.81,399.69 181.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0248" type="tree" color="46,125,50" fill="1" layer="3" shape="167.90,399.90 167.81,400.11 167.60,400.20 167.39,400.11 167.30,399.90 167.39,399.69 167.60,399.60 167.81,399.69 167.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0091" type="pole" color="90,90,100" fill="1" layer="4" shape="276.05,399.40 276.02,399.48 275.93,399.52 275.85,399.48 275.81,399.40 275.85,399.32 275.93,399.28 276.02,399.32 276.05,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0092" type="pole" color="90,90,100" fill="1" layer="4" shape="244.05,399.40 244.02,399.48 243.93,399.52 243.85,399.48 243.81,399.40 243.85,399.32 243.93,399.28 244.02,399.32 244.05,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0093" type="pole" color="90,90,100" fill="1" layer="4" shape="212.05,399.40 212.02,399.48 211.93,399.52 211.85,399.48 211.81,399.40 211.85,399.32 211.93,399.28 212.02,399.32 212.05,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0249" type="tree" color="46,125,50" fill="1" layer="3" shape="287.20,296.00 287.11,296.21 286.90,296.30 286.69,296.21 286.60,296.00 286.69,295.79 286.90,295.70 287.11,295.79 287.20,296.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0250" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,369.60 290.31,369.81 290.10,369.90 289.89,369.81 289.80,369.60 289.89,369.39 290.10,369.30 290.31,369.39 290.40,369.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0251" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,355.60 290.31,355.81 290.10,355.90 289.89,355.81 289.80,355.60 289.89,355.39 290.10,355.30 290.31,355.39 290.40,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0252" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,341.60 290.31,341.81 290.10,341.90 289.89,341.81 289.80,341.60 289.89,341.39 290.10,341.30 290.31,341.39 290.40,341.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0253" type="tree" color="46,125,50" fill="1" layer="3" shape="290.40,327.60 290.31,327.81 290.10,327.90 289.89,327.81 289.80,327.60 289.89,327.39 290.10,327.30 290.31,327.39 290.40,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0094" type="pole" color="90,90,100" fill="1" layer="4" shape="290.72,365.93 290.68,366.02 290.60,366.05 290.52,366.02 290.48,365.93 290.52,365.85 290.60,365.81 290.68,365.85 290.72,365.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0095" type="pole" color="90,90,100" fill="1" layer="4" shape="290.72,333.93 290.68,334.02 290.60,334.05 290.52,334.02 290.48,333.93 290.52,333.85 290.60,333.81 290.68,333.85 290.72,333.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0254" type="tree" color="46,125,50" fill="1" layer="3" shape="323.90,380.10 323.81,380.31 323.60,380.40 323.39,380.31 323.30,380.10 323.39,379.89 323.60,379.80 323.81,379.89 323.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0255" type="tree" color="46,125,50" fill="1" layer="3" shape="337.90,380.10 337.81,380.31 337.60,380.40 337.39,380.31 337.30,380.10 337.39,379.89 337.60,379.80 337.81,379.89 337.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0256" type="tree" color="46,125,50" fill="1" layer="3" shape="351.90,380.10 351.81,380.31 351.60,380.40 351.39,380.31 351.30,380.10 351.39,379.89 351.60,379.80 351.81,379.89 351.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0257" type="tree" color="46,125,50" fill="1" layer="3" shape="365.90,380.10 365.81,380.31 365.60,380.40 365.39,380.31 365.30,380.10 365.39,379.89 365.60,379.80 365.81,379.89 365.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0258" type="tree" color="46,125,50" fill="1" layer="3" shape="379.90,380.10 379.81,380.31 379.60,380.40 379.39,380.31 379.30,380.10 379.39,379.89 379.60,379.80 379.81,379.89 379.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0259" type="tree" color="46,125,50" fill="1" layer="3" shape="393.90,380.10 393.81,380.31 393.60,380.40 393.39,380.31 393.30,380.10 393.39,379.89 393.60,379.80 393.81,379.89 393.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0260" type="tree" color="46,125,50" fill="1" layer="3" shape="407.90,380.10 407.81,380.31 407.60,380.40 407.39,380.31 407.30,380.10 407.39,379.89 407.60,379.80 407.81,379.89 407.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0261" type="tree" color="46,125,50" fill="1" layer="3" shape="421.90,380.10 421.81,380.31 421.60,380.40 421.39,380.31 421.30,380.10 421.39,379.89 421.60,379.80 421.81,379.89 421.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0096" type="pole" color="90,90,100" fill="1" layer="4" shape="327.39,380.60 327.35,380.68 327.27,380.72 327.18,380.68 327.15,380.60 327.18,380.52 327.27,380.48 327.35,380.52 327.39,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0097" type="pole" color="90,90,100" fill="1" layer="4" shape="359.39,380.60 359.35,380.68 359.27,380.72 359.18,380.68 359.15,380.60 359.18,380.52 359.27,380.48 359.35,380.52 359.39,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0098" type="pole" color="90,90,100" fill="1" layer="4" shape="391.39,380.60 391.35,380.68 391.27,380.72 391.18,380.68 391.15,380.60 391.18,380.52 391.27,380.48 391.35,380.52 391.39,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0262" type="tree" color="46,125,50" fill="1" layer="3" shape="426.70,9.90 426.61,10.11 426.40,10.20 426.19,10.11 426.10,9.90 426.19,9.69 426.40,9.60 426.61,9.69 426.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0263" type="tree" color="46,125,50" fill="1" layer="3" shape="412.70,9.90 412.61,10.11 412.40,10.20 412.19,10.11 412.10,9.90 412.19,9.69 412.40,9.60 412.61,9.69 412.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0264" type="tree" color="46,125,50" fill="1" layer="3" shape="398.70,9.90 398.61,10.11 398.40,10.20 398.19,10.11 398.10,9.90 398.19,9.69 398.40,9.60 398.61,9.69 398.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0265" type="tree" color="46,125,50" fill="1" layer="3" shape="384.70,9.90 384.61,10.11 384.40,10.20 384.19,10.11 384.10,9.90 384.19,9.69 384.40,9.60 384.61,9.69 384.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0266" type="tree" color="46,125,50" fill="1" layer="3" shape="370.70,9.90 370.61,10.11 370.40,10.20 370.19,10.11 370.10,9.90 370.19,9.69 370.40,9.60 370.61,9.69 370.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0267" type="tree" color="46,125,50" fill="1" layer="3" shape="356.70,9.90 356.61,10.11 356.40,10.20 356.19,10.11 356.10,9.90 356.19,9.69 356.40,9.60 356.61,9.69 356.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0268" type="tree" color="46,125,50" fill="1" layer="3" shape="342.70,9.90 342.61,10.11 342.40,10.20 342.19,10.11 342.10,9.90 342.19,9.69 342.40,9.60 342.61,9.69 342.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0269" type="tree" color="46,125,50" fill="1" layer="3" shape="328.70,9.90 328.61,10.11 328.40,10.20 328.19,10.11 328.10,9.90 328.19,9.69 328.40,9.60 328.61,9.69 328.70,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0099" type="pole" color="90,90,100" fill="1" layer="4" shape="422.85,9.40 422.82,9.48 422.73,9.52 422.65,9.48 422.61,9.40 422.65,9.32 422.73,9.28 422.82,9.32 422.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0100" type="pole" color="90,90,100" fill="1" layer="4" shape="390.85,9.40 390.82,9.48 390.73,9.52 390.65,9.48 390.61,9.40 390.65,9.32 390.73,9.28 390.82,9.32 390.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0101" type="pole" color="90,90,100" fill="1" layer="4" shape="358.85,9.40 358.82,9.48 358.73,9.52 358.65,9.48 358.61,9.40 358.65,9.32 358.73,9.28 358.82,9.32 358.85,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0270" type="tree" color="46,125,50" fill="1" layer="3" shape="463.40,94.00 463.31,94.21 463.10,94.30 462.89,94.21 462.80,94.00 462.89,93.79 463.10,93.70 463.31,93.79 463.40,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0271" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,20.40 460.11,20.61 459.90,20.70 459.69,20.61 459.60,20.40 459.69,20.19 459.90,20.10 460.11,20.19 460.20,20.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0272" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,34.40 460.11,34.61 459.90,34.70 459.69,34.61 459.60,34.40 459.69,34.19 459.90,34.10 460.11,34.19 460.20,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0273" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,48.40 460.11,48.61 459.90,48.70 459.69,48.61 459.60,48.40 459.69,48.19 459.90,48.10 460.11,48.19 460.20,48.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0274" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,62.40 460.11,62.61 459.90,62.70 459.69,62.61 459.60,62.40 459.69,62.19 459.90,62.10 460.11,62.19 460.20,62.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0102" type="pole" color="90,90,100" fill="1" layer="4" shape="459.52,24.07 459.48,24.15 459.40,24.19 459.32,24.15 459.28,24.07 459.32,23.98 459.40,23.95 459.48,23.98 459.52,24.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0103" type="pole" color="90,90,100" fill="1" layer="4" shape="459.52,56.07 459.48,56.15 459.40,56.19 459.32,56.15 459.28,56.07 459.32,55.98 459.40,55.95 459.48,55.98 459.52,56.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0275" type="tree" color="46,125,50" fill="1" layer="3" shape="470.70,-9.90 470.61,-9.69 470.40,-9.60 470.19,-9.69 470.10,-9.90 470.19,-10.11 470.40,-10.20 470.61,-10.11 470.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0276" type="tree" color="46,125,50" fill="1" layer="3" shape="484.70,-9.90 484.61,-9.69 484.40,-9.60 484.19,-9.69 484.10,-9.90 484.19,-10.11 484.40,-10.20 484.61,-10.11 484.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0277" type="tree" color="46,125,50" fill="1" layer="3" shape="498.70,-9.90 498.61,-9.69 498.40,-9.60 498.19,-9.69 498.10,-9.90 498.19,-10.11 498.40,-10.20 498.61,-10.11 498.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0278" type="tree" color="46,125,50" fill="1" layer="3" shape="512.70,-9.90 512.61,-9.69 512.40,-9.60 512.19,-9.69 512.10,-9.90 512.19,-10.11 512.40,-10.20 512.61,-10.11 512.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0279" type="tree" color="46,125,50" fill="1" layer="3" shape="526.70,-9.90 526.61,-9.69 526.40,-9.60 526.19,-9.69 526.10,-9.90 526.19,-10.11 526.40,-10.20 526.61,-10.11 526.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0280" type="tree" color="46,125,50" fill="1" layer="3" shape="540.70,-9.90 540.61,-9.69 540.40,-9.60 540.19,-9.69 540.10,-9.90 540.19,-10.11 540.40,-10.20 540.61,-10.11 540.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0281" type="tree" color="46,125,50" fill="1" layer="3" shape="554.70,-9.90 554.61,-9.69 554.40,-9.60 554.19,-9.69 554.10,-9.90 554.19,-10.11 554.40,-10.20 554.61,-10.11 554.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0282" type="tree" color="46,125,50" fill="1" layer="3" shape="568.70,-9.90 568.61,-9.69 568.40,-9.60 568.19,-9.69 568.10,-9.90 568.19,-10.11 568.40,-10.20 568.61,-10.11 568.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0283" type="tree" color="46,125,50" fill="1" layer="3" shape="582.70,-9.90 582.61,-9.69 582.40,-9.60 582.19,-9.69 582.10,-9.90 582.19,-10.11 582.40,-10.20 582.61,-10.11 582.70,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0104" type="pole" color="90,90,100" fill="1" layer="4" shape="474.19,-9.40 474.15,-9.32 474.07,-9.28 473.98,-9.32 473.95,-9.40 473.98,-9.48 474.07,-9.52 474.15,-9.48 474.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0105" type="pole" color="90,90,100" fill="1" layer="4" shape="506.19,-9.40 506.15,-9.32 506.07,-9.28 505.98,-9.32 505.95,-9.40 505.98,-9.48 506.07,-9.52 506.15,-9.48 506.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0106" type="pole" color="90,90,100" fill="1" layer="4" shape="538.19,-9.40 538.15,-9.32 538.07,-9.28 537.98,-9.32 537.95,-9.40 537.98,-9.48 538.07,-9.52 538.15,-9.48 538.19,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0284" type="tree" color="46,125,50" fill="1" layer="3" shape="336.30,146.80 336.21,147.01 336.00,147.10 335.79,147.01 335.70,146.80 335.79,146.59 336.00,146.50 336.21,146.59 336.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0285" type="tree" color="46,125,50" fill="1" layer="3" shape="322.30,146.80 322.21,147.01 322.00,147.10 321.79,147.01 321.70,146.80 321.79,146.59 322.00,146.50 322.21,146.59 322.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0286" type="tree" color="46,125,50" fill="1" layer="3" shape="427.20,143.60 427.11,143.81 426.90,143.90 426.69,143.81 426.60,143.60 426.69,143.39 426.90,143.30 427.11,143.39 427.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0287" type="tree" color="46,125,50" fill="1" layer="3" shape="413.20,143.60 413.11,143.81 412.90,143.90 412.69,143.81 412.60,143.60 412.69,143.39 412.90,143.30 413.11,143.39 413.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0288" type="tree" color="46,125,50" fill="1" layer="3" shape="399.20,143.60 399.11,143.81 398.90,143.90 398.69,143.81 398.60,143.60 398.69,143.39 398.90,143.30 399.11,143.39 399.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0289" type="tree" color="46,125,50" fill="1" layer="3" shape="385.20,143.60 385.11,143.81 384.90,143.90 384.69,143.81 384.60,143.60 384.69,143.39 384.90,143.30 385.11,143.39 385.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0290" type="tree" color="46,125,50" fill="1" layer="3" shape="371.20,143.60 371.11,143.81 370.90,143.90 370.69,143.81 370.60,143.60 370.69,143.39 370.90,143.30 371.11,143.39 371.20,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0107" type="pole" color="90,90,100" fill="1" layer="4" shape="423.35,143.10 423.32,143.18 423.23,143.22 423.15,143.18 423.11,143.10 423.15,143.02 423.23,142.98 423.32,143.02 423.35,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0108" type="pole" color="90,90,100" fill="1" layer="4" shape="391.35,143.10 391.32,143.18 391.23,143.22 391.15,143.18 391.11,143.10 391.15,143.02 391.23,142.98 391.32,143.02 391.35,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0291" type="tree" color="46,125,50" fill="1" layer="3" shape="437.20,36.00 437.11,36.21 436.90,36.30 436.69,36.21 436.60,36.00 436.69,35.79 436.90,35.70 437.11,35.79 437.20,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0292" type="tree" color="46,125,50" fill="1" layer="3" shape="437.20,22.00 437.11,22.21 436.90,22.30 436.69,22.21 436.60,22.00 436.69,21.79 436.90,21.70 437.11,21.79 437.20,22.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0293" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,103.20 440.31,103.41 440.10,103.50 439.89,103.41 439.80,103.20 439.89,102.99 440.10,102.90 440.31,102.99 440.40,103.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0294" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,89.20 440.31,89.41 440.10,89.50 439.89,89.41 439.80,89.20 439.89,88.99 440.10,88.90 440.31,88.99 440.40,89.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0295" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,75.20 440.31,75.41 440.10,75.50 439.89,75.41 439.80,75.20 439.89,74.99 440.10,74.90 440.31,74.99 440.40,75.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0296" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,61.20 440.31,61.41 440.10,61.50 439.89,61.41 439.80,61.20 439.89,60.99 440.10,60.90 440.31,60.99 440.40,61.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0109" type="pole" color="90,90,100" fill="1" layer="4" shape="440.72,99.53 440.68,99.62 440.60,99.65 440.52,99.62 440.48,99.53 440.52,99.45 440.60,99.41 440.68,99.45 440.72,99.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0110" type="pole" color="90,90,100" fill="1" layer="4" shape="440.72,67.53 440.68,67.62 440.60,67.65 440.52,67.62 440.48,67.53 440.52,67.45 440.60,67.41 440.68,67.45 440.72,67.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0297" type="tree" color="46,125,50" fill="1" layer="3" shape="463.40,224.00 463.31,224.21 463.10,224.30 462.89,224.21 462.80,224.00 462.89,223.79 463.10,223.70 463.31,223.79 463.40,224.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0298" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,156.80 460.11,157.01 459.90,157.10 459.69,157.01 459.60,156.80 459.69,156.59 459.90,156.50 460.11,156.59 460.20,156.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0299" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,170.80 460.11,171.01 459.90,171.10 459.69,171.01 459.60,170.80 459.69,170.59 459.90,170.50 460.11,170.59 460.20,170.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0300" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,184.80 460.11,185.01 459.90,185.10 459.69,185.01 459.60,184.80 459.69,184.59 459.90,184.50 460.11,184.59 460.20,184.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0301" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,198.80 460.11,199.01 459.90,199.10 459.69,199.01 459.60,198.80 459.69,198.59 459.90,198.50 460.11,198.59 460.20,198.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0111" type="pole" color="90,90,100" fill="1" layer="4" shape="459.52,160.47 459.48,160.55 459.40,160.59 459.32,160.55 459.28,160.47 459.32,160.38 459.40,160.35 459.48,160.38 459.52,160.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0112" type="pole" color="90,90,100" fill="1" layer="4" shape="459.52,192.47 459.48,192.55 459.40,192.59 459.32,192.55 459.28,192.47 459.32,192.38 459.40,192.35 459.48,192.38 459.52,192.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0302" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,116.40 473.31,116.61 473.10,116.70 472.89,116.61 472.80,116.40 472.89,116.19 473.10,116.10 473.31,116.19 473.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0303" type="tree" color="46,125,50" fill="1" layer="3" shape="487.40,116.40 487.31,116.61 487.10,116.70 486.89,116.61 486.80,116.40 486.89,116.19 487.10,116.10 487.31,116.19 487.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0304" type="tree" color="46,125,50" fill="1" layer="3" shape="501.40,116.40 501.31,116.61 501.10,116.70 500.89,116.61 500.80,116.40 500.89,116.19 501.10,116.10 501.31,116.19 501.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0305" type="tree" color="46,125,50" fill="1" layer="3" shape="515.40,116.40 515.31,116.61 515.10,116.70 514.89,116.61 514.80,116.40 514.89,116.19 515.10,116.10 515.31,116.19 515.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0306" type="tree" color="46,125,50" fill="1" layer="3" shape="529.40,116.40 529.31,116.61 529.10,116.70 528.89,116.61 528.80,116.40 528.89,116.19 529.10,116.10 529.31,116.19 529.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0307" type="tree" color="46,125,50" fill="1" layer="3" shape="543.40,116.40 543.31,116.61 543.10,116.70 542.89,116.61 542.80,116.40 542.89,116.19 543.10,116.10 543.31,116.19 543.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0308" type="tree" color="46,125,50" fill="1" layer="3" shape="557.40,116.40 557.31,116.61 557.10,116.70 556.89,116.61 556.80,116.40 556.89,116.19 557.10,116.10 557.31,116.19 557.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0309" type="tree" color="46,125,50" fill="1" layer="3" shape="571.40,116.40 571.31,116.61 571.10,116.70 570.89,116.61 570.80,116.40 570.89,116.19 571.10,116.10 571.31,116.19 571.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0310" type="tree" color="46,125,50" fill="1" layer="3" shape="585.40,116.40 585.31,116.61 585.10,116.70 584.89,116.61 584.80,116.40 584.89,116.19 585.10,116.10 585.31,116.19 585.40,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0113" type="pole" color="90,90,100" fill="1" layer="4" shape="476.89,116.90 476.85,116.98 476.77,117.02 476.68,116.98 476.65,116.90 476.68,116.82 476.77,116.78 476.85,116.82 476.89,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0114" type="pole" color="90,90,100" fill="1" layer="4" shape="508.89,116.90 508.85,116.98 508.77,117.02 508.68,116.98 508.65,116.90 508.68,116.82 508.77,116.78 508.85,116.82 508.89,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0115" type="pole" color="90,90,100" fill="1" layer="4" shape="540.89,116.90 540.85,116.98 540.77,117.02 540.68,116.98 540.65,116.90 540.68,116.82 540.77,116.78 540.85,116.82 540.89,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0311" type="tree" color="46,125,50" fill="1" layer="3" shape="336.30,276.80 336.21,277.01 336.00,277.10 335.79,277.01 335.70,276.80 335.79,276.59 336.00,276.50 336.21,276.59 336.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0312" type="tree" color="46,125,50" fill="1" layer="3" shape="322.30,276.80 322.21,277.01 322.00,277.10 321.79,277.01 321.70,276.80 321.79,276.59 322.00,276.50 322.21,276.59 322.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0313" type="tree" color="46,125,50" fill="1" layer="3" shape="427.20,273.60 427.11,273.81 426.90,273.90 426.69,273.81 426.60,273.60 426.69,273.39 426.90,273.30 427.11,273.39 427.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0314" type="tree" color="46,125,50" fill="1" layer="3" shape="413.20,273.60 413.11,273.81 412.90,273.90 412.69,273.81 412.60,273.60 412.69,273.39 412.90,273.30 413.11,273.39 413.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0315" type="tree" color="46,125,50" fill="1" layer="3" shape="399.20,273.60 399.11,273.81 398.90,273.90 398.69,273.81 398.60,273.60 398.69,273.39 398.90,273.30 399.11,273.39 399.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0316" type="tree" color="46,125,50" fill="1" layer="3" shape="385.20,273.60 385.11,273.81 384.90,273.90 384.69,273.81 384.60,273.60 384.69,273.39 384.90,273.30 385.11,273.39 385.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0317" type="tree" color="46,125,50" fill="1" layer="3" shape="371.20,273.60 371.11,273.81 370.90,273.90 370.69,273.81 370.60,273.60 370.69,273.39 370.90,273.30 371.11,273.39 371.20,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0116" type="pole" color="90,90,100" fill="1" layer="4" shape="423.35,273.10 423.32,273.18 423.23,273.22 423.15,273.18 423.11,273.10 423.15,273.02 423.23,272.98 423.32,273.02 423.35,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0117" type="pole" color="90,90,100" fill="1" layer="4" shape="391.35,273.10 391.32,273.18 391.23,273.22 391.15,273.18 391.11,273.10 391.15,273.02 391.23,272.98 391.32,273.02 391.35,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0318" type="tree" color="46,125,50" fill="1" layer="3" shape="437.20,166.00 437.11,166.21 436.90,166.30 436.69,166.21 436.60,166.00 436.69,165.79 436.90,165.70 437.11,165.79 437.20,166.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0319" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,233.20 440.31,233.41 440.10,233.50 439.89,233.41 439.80,233.20 439.89,232.99 440.10,232.90 440.31,232.99 440.40,233.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0320" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,219.20 440.31,219.41 440.10,219.50 439.89,219.41 439.80,219.20 439.89,218.99 440.10,218.90 440.31,218.99 440.40,219.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0321" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,205.20 440.31,205.41 440.10,205.50 439.89,205.41 439.80,205.20 439.89,204.99 440.10,204.90 440.31,204.99 440.40,205.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0322" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,191.20 440.31,191.41 440.10,191.50 439.89,191.41 439.80,191.20 439.89,190.99 440.10,190.90 440.31,190.99 440.40,191.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0118" type="pole" color="90,90,100" fill="1" layer="4" shape="440.72,229.53 440.68,229.62 440.60,229.65 440.52,229.62 440.48,229.53 440.52,229.45 440.60,229.41 440.68,229.45 440.72,229.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0119" type="pole" color="90,90,100" fill="1" layer="4" shape="440.72,197.53 440.68,197.62 440.60,197.65 440.52,197.62 440.48,197.53 440.52,197.45 440.60,197.41 440.68,197.45 440.72,197.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0323" type="tree" color="46,125,50" fill="1" layer="3" shape="463.40,354.00 463.31,354.21 463.10,354.30 462.89,354.21 462.80,354.00 462.89,353.79 463.10,353.70 463.31,353.79 463.40,354.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0324" type="tree" color="46,125,50" fill="1" layer="3" shape="463.40,368.00 463.31,368.21 463.10,368.30 462.89,368.21 462.80,368.00 462.89,367.79 463.10,367.70 463.31,367.79 463.40,368.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0325" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,286.80 460.11,287.01 459.90,287.10 459.69,287.01 459.60,286.80 459.69,286.59 459.90,286.50 460.11,286.59 460.20,286.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0326" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,300.80 460.11,301.01 459.90,301.10 459.69,301.01 459.60,300.80 459.69,300.59 459.90,300.50 460.11,300.59 460.20,300.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0327" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,314.80 460.11,315.01 459.90,315.10 459.69,315.01 459.60,314.80 459.69,314.59 459.90,314.50 460.11,314.59 460.20,314.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0328" type="tree" color="46,125,50" fill="1" layer="3" shape="460.20,328.80 460.11,329.01 459.90,329.10 459.69,329.01 459.60,328.80 459.69,328.59 459.90,328.50 460.11,328.59 460.20,328.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0120" type="pole" color="90,90,100" fill="1" layer="4" shape="459.52,290.47 459.48,290.55 459.40,290.59 459.32,290.55 459.28,290.47 459.32,290.38 459.40,290.35 459.48,290.38 459.52,290.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0121" type="pole" color="90,90,100" fill="1" layer="4" shape="459.52,322.47 459.48,322.55 459.40,322.59 459.32,322.55 459.28,322.47 459.32,322.38 459.40,322.35 459.48,322.38 459.52,322.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0329" type="tree" color="46,125,50" fill="1" layer="3" shape="564.30,243.20 564.21,243.41 564.00,243.50 563.79,243.41 563.70,243.20 563.79,242.99 564.00,242.90 564.21,242.99 564.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0330" type="tree" color="46,125,50" fill="1" layer="3" shape="578.30,243.20 578.21,243.41 578.00,243.50 577.79,243.41 577.70,243.20 577.79,242.99 578.00,242.90 578.21,242.99 578.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0122" type="pole" color="90,90,100" fill="1" layer="4" shape="567.79,243.70 567.75,243.78 567.67,243.82 567.58,243.78 567.55,243.70 567.58,243.62 567.67,243.58 567.75,243.62 567.79,243.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0331" type="tree" color="46,125,50" fill="1" layer="3" shape="473.40,246.40 473.31,246.61 473.10,246.70 472.89,246.61 472.80,246.40 472.89,246.19 473.10,246.10 473.31,246.19 473.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0332" type="tree" color="46,125,50" fill="1" layer="3" shape="487.40,246.40 487.31,246.61 487.10,246.70 486.89,246.61 486.80,246.40 486.89,246.19 487.10,246.10 487.31,246.19 487.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0333" type="tree" color="46,125,50" fill="1" layer="3" shape="501.40,246.40 501.31,246.61 501.10,246.70 500.89,246.61 500.80,246.40 500.89,246.19 501.10,246.10 501.31,246.19 501.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0334" type="tree" color="46,125,50" fill="1" layer="3" shape="515.40,246.40 515.31,246.61 515.10,246.70 514.89,246.61 514.80,246.40 514.89,246.19 515.10,246.10 515.31,246.19 515.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0335" type="tree" color="46,125,50" fill="1" layer="3" shape="529.40,246.40 529.31,246.61 529.10,246.70 528.89,246.61 528.80,246.40 528.89,246.19 529.10,246.10 529.31,246.19 529.40,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0123" type="pole" color="90,90,100" fill="1" layer="4" shape="476.89,246.90 476.85,246.98 476.77,247.02 476.68,246.98 476.65,246.90 476.68,246.82 476.77,246.78 476.85,246.82 476.89,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0124" type="pole" color="90,90,100" fill="1" layer="4" shape="508.89,246.90 508.85,246.98 508.77,247.02 508.68,246.98 508.65,246.90 508.68,246.82 508.77,246.78 508.85,246.82 508.89,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0336" type="tree" color="46,125,50" fill="1" layer="3" shape="336.30,403.10 336.21,403.31 336.00,403.40 335.79,403.31 335.70,403.10 335.79,402.89 336.00,402.80 336.21,402.89 336.30,403.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0337" type="tree" color="46,125,50" fill="1" layer="3" shape="322.30,403.10 322.21,403.31 322.00,403.40 321.79,403.31 321.70,403.10 321.79,402.89 322.00,402.80 322.21,402.89 322.30,403.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0338" type="tree" color="46,125,50" fill="1" layer="3" shape="429.90,399.90 429.81,400.11 429.60,400.20 429.39,400.11 429.30,399.90 429.39,399.69 429.60,399.60 429.81,399.69 429.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0339" type="tree" color="46,125,50" fill="1" layer="3" shape="415.90,399.90 415.81,400.11 415.60,400.20 415.39,400.11 415.30,399.90 415.39,399.69 415.60,399.60 415.81,399.69 415.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0340" type="tree" color="46,125,50" fill="1" layer="3" shape="401.90,399.90 401.81,400.11 401.60,400.20 401.39,400.11 401.30,399.90 401.39,399.69 401.60,399.60 401.81,399.69 401.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0341" type="tree" color="46,125,50" fill="1" layer="3" shape="387.90,399.90 387.81,400.11 387.60,400.20 387.39,400.11 387.30,399.90 387.39,399.69 387.60,399.60 387.81,399.69 387.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0342" type="tree" color="46,125,50" fill="1" layer="3" shape="373.90,399.90 373.81,400.11 373.60,400.20 373.39,400.11 373.30,399.90 373.39,399.69 373.60,399.60 373.81,399.69 373.90,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0125" type="pole" color="90,90,100" fill="1" layer="4" shape="426.05,399.40 426.02,399.48 425.93,399.52 425.85,399.48 425.81,399.40 425.85,399.32 425.93,399.28 426.02,399.32 426.05,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0126" type="pole" color="90,90,100" fill="1" layer="4" shape="394.05,399.40 394.02,399.48 393.93,399.52 393.85,399.48 393.81,399.40 393.85,399.32 393.93,399.28 394.02,399.32 394.05,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0127" type="pole" color="90,90,100" fill="1" layer="4" shape="362.05,399.40 362.02,399.48 361.93,399.52 361.85,399.48 361.81,399.40 361.85,399.32 361.93,399.28 362.02,399.32 362.05,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0343" type="tree" color="46,125,50" fill="1" layer="3" shape="437.20,296.00 437.11,296.21 436.90,296.30 436.69,296.21 436.60,296.00 436.69,295.79 436.90,295.70 437.11,295.79 437.20,296.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0344" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,369.60 440.31,369.81 440.10,369.90 439.89,369.81 439.80,369.60 439.89,369.39 440.10,369.30 440.31,369.39 440.40,369.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0345" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,355.60 440.31,355.81 440.10,355.90 439.89,355.81 439.80,355.60 439.89,355.39 440.10,355.30 440.31,355.39 440.40,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0346" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,341.60 440.31,341.81 440.10,341.90 439.89,341.81 439.80,341.60 439.89,341.39 440.10,341.30 440.31,341.39 440.40,341.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0347" type="tree" color="46,125,50" fill="1" layer="3" shape="440.40,327.60 440.31,327.81 440.10,327.90 439.89,327.81 439.80,327.60 439.89,327.39 440.10,327.30 440.31,327.39 440.40,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0128" type="pole" color="90,90,100" fill="1" layer="4" shape="440.72,365.93 440.68,366.02 440.60,366.05 440.52,366.02 440.48,365.93 440.52,365.85 440.60,365.81 440.68,365.85 440.72,365.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0129" type="pole" color="90,90,100" fill="1" layer="4" shape="440.72,333.93 440.68,334.02 440.60,334.05 440.52,334.02 440.48,333.93 440.52,333.85 440.60,333.81 440.68,333.85 440.72,333.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0348" type="tree" color="46,125,50" fill="1" layer="3" shape="473.90,380.10 473.81,380.31 473.60,380.40 473.39,380.31 473.30,380.10 473.39,379.89 473.60,379.80 473.81,379.89 473.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0349" type="tree" color="46,125,50" fill="1" layer="3" shape="487.90,380.10 487.81,380.31 487.60,380.40 487.39,380.31 487.30,380.10 487.39,379.89 487.60,379.80 487.81,379.89 487.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0350" type="tree" color="46,125,50" fill="1" layer="3" shape="501.90,380.10 501.81,380.31 501.60,380.40 501.39,380.31 501.30,380.10 501.39,379.89 501.60,379.80 501.81,379.89 501.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0351" type="tree" color="46,125,50" fill="1" layer="3" shape="515.90,380.10 515.81,380.31 515.60,380.40 515.39,380.31 515.30,380.10 515.39,379.89 515.60,379.80 515.81,379.89 515.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0352" type="tree" color="46,125,50" fill="1" layer="3" shape="529.90,380.10 529.81,380.31 529.60,380.40 529.39,380.31 529.30,380.10 529.39,379.89 529.60,379.80 529.81,379.89 529.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0353" type="tree" color="46,125,50" fill="1" layer="3" shape="543.90,380.10 543.81,380.31 543.60,380.40 543.39,380.31 543.30,380.10 543.39,379.89 543.60,379.80 543.81,379.89 543.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0354" type="tree" color="46,125,50" fill="1" layer="3" shape="557.90,380.10 557.81,380.31 557.60,380.40 557.39,380.31 557.30,380.10 557.39,379.89 557.60,379.80 557.81,379.89 557.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0355" type="tree" color="46,125,50" fill="1" layer="3" shape="571.90,380.10 571.81,380.31 571.60,380.40 571.39,380.31 571.30,380.10 571.39,379.89 571.60,379.80 571.81,379.89 571.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0356" type="tree" color="46,125,50" fill="1" layer="3" shape="585.90,380.10 585.81,380.31 585.60,380.40 585.39,380.31 585.30,380.10 585.39,379.89 585.60,379.80 585.81,379.89 585.90,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0130" type="pole" color="90,90,100" fill="1" layer="4" shape="477.39,380.60 477.35,380.68 477.27,380.72 477.18,380.68 477.15,380.60 477.18,380.52 477.27,380.48 477.35,380.52 477.39,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0131" type="pole" color="90,90,100" fill="1" layer="4" shape="509.39,380.60 509.35,380.68 509.27,380.72 509.18,380.68 509.15,380.60 509.18,380.52 509.27,380.48 509.35,380.52 509.39,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0132" type="pole" color="90,90,100" fill="1" layer="4" shape="541.39,380.60 541.35,380.68 541.27,380.72 541.18,380.68 541.15,380.60 541.18,380.52 541.27,380.48 541.35,380.52 541.39,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0357" type="tree" color="46,125,50" fill="1" layer="3" shape="591.30,9.90 591.21,10.11 591.00,10.20 590.79,10.11 590.70,9.90 590.79,9.69 591.00,9.60 591.21,9.69 591.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0358" type="tree" color="46,125,50" fill="1" layer="3" shape="577.30,9.90 577.21,10.11 577.00,10.20 576.79,10.11 576.70,9.90 576.79,9.69 577.00,9.60 577.21,9.69 577.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0359" type="tree" color="46,125,50" fill="1" layer="3" shape="563.30,9.90 563.21,10.11 563.00,10.20 562.79,10.11 562.70,9.90 562.79,9.69 563.00,9.60 563.21,9.69 563.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0360" type="tree" color="46,125,50" fill="1" layer="3" shape="549.30,9.90 549.21,10.11 549.00,10.20 548.79,10.11 548.70,9.90 548.79,9.69 549.00,9.60 549.21,9.69 549.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0361" type="tree" color="46,125,50" fill="1" layer="3" shape="535.30,9.90 535.21,10.11 535.00,10.20 534.79,10.11 534.70,9.90 534.79,9.69 535.00,9.60 535.21,9.69 535.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0362" type="tree" color="46,125,50" fill="1" layer="3" shape="521.30,9.90 521.21,10.11 521.00,10.20 520.79,10.11 520.70,9.90 520.79,9.69 521.00,9.60 521.21,9.69 521.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0363" type="tree" color="46,125,50" fill="1" layer="3" shape="507.30,9.90 507.21,10.11 507.00,10.20 506.79,10.11 506.70,9.90 506.79,9.69 507.00,9.60 507.21,9.69 507.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0364" type="tree" color="46,125,50" fill="1" layer="3" shape="493.30,9.90 493.21,10.11 493.00,10.20 492.79,10.11 492.70,9.90 492.79,9.69 493.00,9.60 493.21,9.69 493.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0365" type="tree" color="46,125,50" fill="1" layer="3" shape="479.30,9.90 479.21,10.11 479.00,10.20 478.79,10.11 478.70,9.90 478.79,9.69 479.00,9.60 479.21,9.69 479.30,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0133" type="pole" color="90,90,100" fill="1" layer="4" shape="587.45,9.40 587.42,9.48 587.33,9.52 587.25,9.48 587.21,9.40 587.25,9.32 587.33,9.28 587.42,9.32 587.45,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0134" type="pole" color="90,90,100" fill="1" layer="4" shape="555.45,9.40 555.42,9.48 555.33,9.52 555.25,9.48 555.21,9.40 555.25,9.32 555.33,9.28 555.42,9.32 555.45,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0135" type="pole" color="90,90,100" fill="1" layer="4" shape="523.45,9.40 523.42,9.48 523.33,9.52 523.25,9.48 523.21,9.40 523.25,9.32 523.33,9.28 523.42,9.32 523.45,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0366" type="tree" color="46,125,50" fill="1" layer="3" shape="609.30,-9.90 609.21,-9.69 609.00,-9.60 608.79,-9.69 608.70,-9.90 608.79,-10.11 609.00,-10.20 609.21,-10.11 609.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0367" type="tree" color="46,125,50" fill="1" layer="3" shape="623.30,-9.90 623.21,-9.69 623.00,-9.60 622.79,-9.69 622.70,-9.90 622.79,-10.11 623.00,-10.20 623.21,-10.11 623.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0368" type="tree" color="46,125,50" fill="1" layer="3" shape="637.30,-9.90 637.21,-9.69 637.00,-9.60 636.79,-9.69 636.70,-9.90 636.79,-10.11 637.00,-10.20 637.21,-10.11 637.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0369" type="tree" color="46,125,50" fill="1" layer="3" shape="651.30,-9.90 651.21,-9.69 651.00,-9.60 650.79,-9.69 650.70,-9.90 650.79,-10.11 651.00,-10.20 651.21,-10.11 651.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0370" type="tree" color="46,125,50" fill="1" layer="3" shape="665.30,-9.90 665.21,-9.69 665.00,-9.60 664.79,-9.69 664.70,-9.90 664.79,-10.11 665.00,-10.20 665.21,-10.11 665.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0371" type="tree" color="46,125,50" fill="1" layer="3" shape="679.30,-9.90 679.21,-9.69 679.00,-9.60 678.79,-9.69 678.70,-9.90 678.79,-10.11 679.00,-10.20 679.21,-10.11 679.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0372" type="tree" color="46,125,50" fill="1" layer="3" shape="693.30,-9.90 693.21,-9.69 693.00,-9.60 692.79,-9.69 692.70,-9.90 692.79,-10.11 693.00,-10.20 693.21,-10.11 693.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0373" type="tree" color="46,125,50" fill="1" layer="3" shape="707.30,-9.90 707.21,-9.69 707.00,-9.60 706.79,-9.69 706.70,-9.90 706.79,-10.11 707.00,-10.20 707.21,-10.11 707.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0374" type="tree" color="46,125,50" fill="1" layer="3" shape="721.30,-9.90 721.21,-9.69 721.00,-9.60 720.79,-9.69 720.70,-9.90 720.79,-10.11 721.00,-10.20 721.21,-10.11 721.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0375" type="tree" color="46,125,50" fill="1" layer="3" shape="735.30,-9.90 735.21,-9.69 735.00,-9.60 734.79,-9.69 734.70,-9.90 734.79,-10.11 735.00,-10.20 735.21,-10.11 735.30,-9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0136" type="pole" color="90,90,100" fill="1" layer="4" shape="612.79,-9.40 612.75,-9.32 612.67,-9.28 612.58,-9.32 612.55,-9.40 612.58,-9.48 612.67,-9.52 612.75,-9.48 612.79,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0137" type="pole" color="90,90,100" fill="1" layer="4" shape="644.79,-9.40 644.75,-9.32 644.67,-9.28 644.58,-9.32 644.55,-9.40 644.58,-9.48 644.67,-9.52 644.75,-9.48 644.79,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0138" type="pole" color="90,90,100" fill="1" layer="4" shape="676.79,-9.40 676.75,-9.32 676.67,-9.28 676.58,-9.32 676.55,-9.40 676.58,-9.48 676.67,-9.52 676.75,-9.48 676.79,-9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0376" type="tree" color="46,125,50" fill="1" layer="3" shape="486.30,146.80 486.21,147.01 486.00,147.10 485.79,147.01 485.70,146.80 485.79,146.59 486.00,146.50 486.21,146.59 486.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0377" type="tree" color="46,125,50" fill="1" layer="3" shape="472.30,146.80 472.21,147.01 472.00,147.10 471.79,147.01 471.70,146.80 471.79,146.59 472.00,146.50 472.21,146.59 472.30,146.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0378" type="tree" color="46,125,50" fill="1" layer="3" shape="584.10,143.60 584.01,143.81 583.80,143.90 583.59,143.81 583.50,143.60 583.59,143.39 583.80,143.30 584.01,143.39 584.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0379" type="tree" color="46,125,50" fill="1" layer="3" shape="570.10,143.60 570.01,143.81 569.80,143.90 569.59,143.81 569.50,143.60 569.59,143.39 569.80,143.30 570.01,143.39 570.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0380" type="tree" color="46,125,50" fill="1" layer="3" shape="556.10,143.60 556.01,143.81 555.80,143.90 555.59,143.81 555.50,143.60 555.59,143.39 555.80,143.30 556.01,143.39 556.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0381" type="tree" color="46,125,50" fill="1" layer="3" shape="542.10,143.60 542.01,143.81 541.80,143.90 541.59,143.81 541.50,143.60 541.59,143.39 541.80,143.30 542.01,143.39 542.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0382" type="tree" color="46,125,50" fill="1" layer="3" shape="528.10,143.60 528.01,143.81 527.80,143.90 527.59,143.81 527.50,143.60 527.59,143.39 527.80,143.30 528.01,143.39 528.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0383" type="tree" color="46,125,50" fill="1" layer="3" shape="514.10,143.60 514.01,143.81 513.80,143.90 513.59,143.81 513.50,143.60 513.59,143.39 513.80,143.30 514.01,143.39 514.10,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0139" type="pole" color="90,90,100" fill="1" layer="4" shape="580.25,143.10 580.22,143.18 580.13,143.22 580.05,143.18 580.01,143.10 580.05,143.02 580.13,142.98 580.22,143.02 580.25,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0140" type="pole" color="90,90,100" fill="1" layer="4" shape="548.25,143.10 548.22,143.18 548.13,143.22 548.05,143.18 548.01,143.10 548.05,143.02 548.13,142.98 548.22,143.02 548.25,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0141" type="pole" color="90,90,100" fill="1" layer="4" shape="516.25,143.10 516.22,143.18 516.13,143.22 516.05,143.18 516.01,143.10 516.05,143.02 516.13,142.98 516.22,143.02 516.25,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0384" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,153.60 606.41,153.81 606.20,153.90 605.99,153.81 605.90,153.60 605.99,153.39 606.20,153.30 606.41,153.39 606.50,153.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0385" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,167.60 606.41,167.81 606.20,167.90 605.99,167.81 605.90,167.60 605.99,167.39 606.20,167.30 606.41,167.39 606.50,167.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0386" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,181.60 606.41,181.81 606.20,181.90 605.99,181.81 605.90,181.60 605.99,181.39 606.20,181.30 606.41,181.39 606.50,181.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0387" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,195.60 606.41,195.81 606.20,195.90 605.99,195.81 605.90,195.60 605.99,195.39 606.20,195.30 606.41,195.39 606.50,195.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0388" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,209.60 606.41,209.81 606.20,209.90 605.99,209.81 605.90,209.60 605.99,209.39 606.20,209.30 606.41,209.39 606.50,209.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0389" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,223.60 606.41,223.81 606.20,223.90 605.99,223.81 605.90,223.60 605.99,223.39 606.20,223.30 606.41,223.39 606.50,223.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0142" type="pole" color="90,90,100" fill="1" layer="4" shape="605.82,157.27 605.78,157.35 605.70,157.39 605.62,157.35 605.58,157.27 605.62,157.18 605.70,157.15 605.78,157.18 605.82,157.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0143" type="pole" color="90,90,100" fill="1" layer="4" shape="605.82,189.27 605.78,189.35 605.70,189.39 605.62,189.35 605.58,189.27 605.62,189.18 605.70,189.15 605.78,189.18 605.82,189.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0144" type="pole" color="90,90,100" fill="1" layer="4" shape="605.82,221.27 605.78,221.35 605.70,221.39 605.62,221.35 605.58,221.27 605.62,221.18 605.70,221.15 605.78,221.18 605.82,221.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0390" type="tree" color="46,125,50" fill="1" layer="3" shape="714.30,113.20 714.21,113.41 714.00,113.50 713.79,113.41 713.70,113.20 713.79,112.99 714.00,112.90 714.21,112.99 714.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0391" type="tree" color="46,125,50" fill="1" layer="3" shape="728.30,113.20 728.21,113.41 728.00,113.50 727.79,113.41 727.70,113.20 727.79,112.99 728.00,112.90 728.21,112.99 728.30,113.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0392" type="tree" color="46,125,50" fill="1" layer="3" shape="616.50,116.40 616.41,116.61 616.20,116.70 615.99,116.61 615.90,116.40 615.99,116.19 616.20,116.10 616.41,116.19 616.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0393" type="tree" color="46,125,50" fill="1" layer="3" shape="630.50,116.40 630.41,116.61 630.20,116.70 629.99,116.61 629.90,116.40 629.99,116.19 630.20,116.10 630.41,116.19 630.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0394" type="tree" color="46,125,50" fill="1" layer="3" shape="644.50,116.40 644.41,116.61 644.20,116.70 643.99,116.61 643.90,116.40 643.99,116.19 644.20,116.10 644.41,116.19 644.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0395" type="tree" color="46,125,50" fill="1" layer="3" shape="658.50,116.40 658.41,116.61 658.20,116.70 657.99,116.61 657.90,116.40 657.99,116.19 658.20,116.10 658.41,116.19 658.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0396" type="tree" color="46,125,50" fill="1" layer="3" shape="672.50,116.40 672.41,116.61 672.20,116.70 671.99,116.61 671.90,116.40 671.99,116.19 672.20,116.10 672.41,116.19 672.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0397" type="tree" color="46,125,50" fill="1" layer="3" shape="686.50,116.40 686.41,116.61 686.20,116.70 685.99,116.61 685.90,116.40 685.99,116.19 686.20,116.10 686.41,116.19 686.50,116.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0145" type="pole" color="90,90,100" fill="1" layer="4" shape="619.99,116.90 619.95,116.98 619.87,117.02 619.78,116.98 619.75,116.90 619.78,116.82 619.87,116.78 619.95,116.82 619.99,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0146" type="pole" color="90,90,100" fill="1" layer="4" shape="651.99,116.90 651.95,116.98 651.87,117.02 651.78,116.98 651.75,116.90 651.78,116.82 651.87,116.78 651.95,116.82 651.99,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0147" type="pole" color="90,90,100" fill="1" layer="4" shape="683.99,116.90 683.95,116.98 683.87,117.02 683.78,116.98 683.75,116.90 683.78,116.82 683.87,116.78 683.95,116.82 683.99,116.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0398" type="tree" color="46,125,50" fill="1" layer="3" shape="486.30,276.80 486.21,277.01 486.00,277.10 485.79,277.01 485.70,276.80 485.79,276.59 486.00,276.50 486.21,276.59 486.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0399" type="tree" color="46,125,50" fill="1" layer="3" shape="472.30,276.80 472.21,277.01 472.00,277.10 471.79,277.01 471.70,276.80 471.79,276.59 472.00,276.50 472.21,276.59 472.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0400" type="tree" color="46,125,50" fill="1" layer="3" shape="584.10,273.60 584.01,273.81 583.80,273.90 583.59,273.81 583.50,273.60 583.59,273.39 583.80,273.30 584.01,273.39 584.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0401" type="tree" color="46,125,50" fill="1" layer="3" shape="570.10,273.60 570.01,273.81 569.80,273.90 569.59,273.81 569.50,273.60 569.59,273.39 569.80,273.30 570.01,273.39 570.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0402" type="tree" color="46,125,50" fill="1" layer="3" shape="556.10,273.60 556.01,273.81 555.80,273.90 555.59,273.81 555.50,273.60 555.59,273.39 555.80,273.30 556.01,273.39 556.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0403" type="tree" color="46,125,50" fill="1" layer="3" shape="542.10,273.60 542.01,273.81 541.80,273.90 541.59,273.81 541.50,273.60 541.59,273.39 541.80,273.30 542.01,273.39 542.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0404" type="tree" color="46,125,50" fill="1" layer="3" shape="528.10,273.60 528.01,273.81 527.80,273.90 527.59,273.81 527.50,273.60 527.59,273.39 527.80,273.30 528.01,273.39 528.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0405" type="tree" color="46,125,50" fill="1" layer="3" shape="514.10,273.60 514.01,273.81 513.80,273.90 513.59,273.81 513.50,273.60 513.59,273.39 513.80,273.30 514.01,273.39 514.10,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0148" type="pole" color="90,90,100" fill="1" layer="4" shape="580.25,273.10 580.22,273.18 580.13,273.22 580.05,273.18 580.01,273.10 580.05,273.02 580.13,272.98 580.22,273.02 580.25,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0149" type="pole" color="90,90,100" fill="1" layer="4" shape="548.25,273.10 548.22,273.18 548.13,273.22 548.05,273.18 548.01,273.10 548.05,273.02 548.13,272.98 548.22,273.02 548.25,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0150" type="pole" color="90,90,100" fill="1" layer="4" shape="516.25,273.10 516.22,273.18 516.13,273.22 516.05,273.18 516.01,273.10 516.05,273.02 516.13,272.98 516.22,273.02 516.25,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0406" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,233.20 594.01,233.41 593.80,233.50 593.59,233.41 593.50,233.20 593.59,232.99 593.80,232.90 594.01,232.99 594.10,233.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0407" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,219.20 594.01,219.41 593.80,219.50 593.59,219.41 593.50,219.20 593.59,218.99 593.80,218.90 594.01,218.99 594.10,219.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0408" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,205.20 594.01,205.41 593.80,205.50 593.59,205.41 593.50,205.20 593.59,204.99 593.80,204.90 594.01,204.99 594.10,205.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0409" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,191.20 594.01,191.41 593.80,191.50 593.59,191.41 593.50,191.20 593.59,190.99 593.80,190.90 594.01,190.99 594.10,191.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0410" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,177.20 594.01,177.41 593.80,177.50 593.59,177.41 593.50,177.20 593.59,176.99 593.80,176.90 594.01,176.99 594.10,177.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0411" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,163.20 594.01,163.41 593.80,163.50 593.59,163.41 593.50,163.20 593.59,162.99 593.80,162.90 594.01,162.99 594.10,163.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0151" type="pole" color="90,90,100" fill="1" layer="4" shape="594.42,229.53 594.38,229.62 594.30,229.65 594.22,229.62 594.18,229.53 594.22,229.45 594.30,229.41 594.38,229.45 594.42,229.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0152" type="pole" color="90,90,100" fill="1" layer="4" shape="594.42,197.53 594.38,197.62 594.30,197.65 594.22,197.62 594.18,197.53 594.22,197.45 594.30,197.41 594.38,197.45 594.42,197.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0153" type="pole" color="90,90,100" fill="1" layer="4" shape="594.42,165.53 594.38,165.62 594.30,165.65 594.22,165.62 594.18,165.53 594.22,165.45 594.30,165.41 594.38,165.45 594.42,165.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0412" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,286.80 606.41,287.01 606.20,287.10 605.99,287.01 605.90,286.80 605.99,286.59 606.20,286.50 606.41,286.59 606.50,286.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0413" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,300.80 606.41,301.01 606.20,301.10 605.99,301.01 605.90,300.80 605.99,300.59 606.20,300.50 606.41,300.59 606.50,300.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0414" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,314.80 606.41,315.01 606.20,315.10 605.99,315.01 605.90,314.80 605.99,314.59 606.20,314.50 606.41,314.59 606.50,314.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0415" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,328.80 606.41,329.01 606.20,329.10 605.99,329.01 605.90,328.80 605.99,328.59 606.20,328.50 606.41,328.59 606.50,328.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0416" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,342.80 606.41,343.01 606.20,343.10 605.99,343.01 605.90,342.80 605.99,342.59 606.20,342.50 606.41,342.59 606.50,342.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0417" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,356.80 606.41,357.01 606.20,357.10 605.99,357.01 605.90,356.80 605.99,356.59 606.20,356.50 606.41,356.59 606.50,356.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0418" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,370.80 606.41,371.01 606.20,371.10 605.99,371.01 605.90,370.80 605.99,370.59 606.20,370.50 606.41,370.59 606.50,370.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0154" type="pole" color="90,90,100" fill="1" layer="4" shape="605.82,290.47 605.78,290.55 605.70,290.59 605.62,290.55 605.58,290.47 605.62,290.38 605.70,290.35 605.78,290.38 605.82,290.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0155" type="pole" color="90,90,100" fill="1" layer="4" shape="605.82,322.47 605.78,322.55 605.70,322.59 605.62,322.55 605.58,322.47 605.62,322.38 605.70,322.35 605.78,322.38 605.82,322.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0156" type="pole" color="90,90,100" fill="1" layer="4" shape="605.82,354.47 605.78,354.55 605.70,354.59 605.62,354.55 605.58,354.47 605.62,354.38 605.70,354.35 605.78,354.38 605.82,354.47">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0419" type="tree" color="46,125,50" fill="1" layer="3" shape="714.30,243.20 714.21,243.41 714.00,243.50 713.79,243.41 713.70,243.20 713.79,242.99 714.00,242.90 714.21,242.99 714.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0420" type="tree" color="46,125,50" fill="1" layer="3" shape="728.30,243.20 728.21,243.41 728.00,243.50 727.79,243.41 727.70,243.20 727.79,242.99 728.00,242.90 728.21,242.99 728.30,243.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0421" type="tree" color="46,125,50" fill="1" layer="3" shape="616.50,246.40 616.41,246.61 616.20,246.70 615.99,246.61 615.90,246.40 615.99,246.19 616.20,246.10 616.41,246.19 616.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0422" type="tree" color="46,125,50" fill="1" layer="3" shape="630.50,246.40 630.41,246.61 630.20,246.70 629.99,246.61 629.90,246.40 629.99,246.19 630.20,246.10 630.41,246.19 630.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0423" type="tree" color="46,125,50" fill="1" layer="3" shape="644.50,246.40 644.41,246.61 644.20,246.70 643.99,246.61 643.90,246.40 643.99,246.19 644.20,246.10 644.41,246.19 644.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0424" type="tree" color="46,125,50" fill="1" layer="3" shape="658.50,246.40 658.41,246.61 658.20,246.70 657.99,246.61 657.90,246.40 657.99,246.19 658.20,246.10 658.41,246.19 658.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0425" type="tree" color="46,125,50" fill="1" layer="3" shape="672.50,246.40 672.41,246.61 672.20,246.70 671.99,246.61 671.90,246.40 671.99,246.19 672.20,246.10 672.41,246.19 672.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0426" type="tree" color="46,125,50" fill="1" layer="3" shape="686.50,246.40 686.41,246.61 686.20,246.70 685.99,246.61 685.90,246.40 685.99,246.19 686.20,246.10 686.41,246.19 686.50,246.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0157" type="pole" color="90,90,100" fill="1" layer="4" shape="619.99,246.90 619.95,246.98 619.87,247.02 619.78,246.98 619.75,246.90 619.78,246.82 619.87,246.78 619.95,246.82 619.99,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0158" type="pole" color="90,90,100" fill="1" layer="4" shape="651.99,246.90 651.95,246.98 651.87,247.02 651.78,246.98 651.75,246.90 651.78,246.82 651.87,246.78 651.95,246.82 651.99,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0159" type="pole" color="90,90,100" fill="1" layer="4" shape="683.99,246.90 683.95,246.98 683.87,247.02 683.78,246.98 683.75,246.90 683.78,246.82 683.87,246.78 683.95,246.82 683.99,246.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0427" type="tree" color="46,125,50" fill="1" layer="3" shape="486.30,403.10 486.21,403.31 486.00,403.40 485.79,403.31 485.70,403.10 485.79,402.89 486.00,402.80 486.21,402.89 486.30,403.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0428" type="tree" color="46,125,50" fill="1" layer="3" shape="472.30,403.10 472.21,403.31 472.00,403.40 471.79,403.31 471.70,403.10 471.79,402.89 472.00,402.80 472.21,402.89 472.30,403.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0429" type="tree" color="46,125,50" fill="1" layer="3" shape="583.60,399.90 583.51,400.11 583.30,400.20 583.09,400.11 583.00,399.90 583.09,399.69 583.30,399.60 583.51,399.69 583.60,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0430" type="tree" color="46,125,50" fill="1" layer="3" shape="569.60,399.90 569.51,400.11 569.30,400.20 569.09,400.11 569.00,399.90 569.09,399.69 569.30,399.60 569.51,399.69 569.60,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0431" type="tree" color="46,125,50" fill="1" layer="3" shape="555.60,399.90 555.51,400.11 555.30,400.20 555.09,400.11 555.00,399.90 555.09,399.69 555.30,399.60 555.51,399.69 555.60,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0432" type="tree" color="46,125,50" fill="1" layer="3" shape="541.60,399.90 541.51,400.11 541.30,400.20 541.09,400.11 541.00,399.90 541.09,399.69 541.30,399.60 541.51,399.69 541.60,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0433" type="tree" color="46,125,50" fill="1" layer="3" shape="527.60,399.90 527.51,400.11 527.30,400.20 527.09,400.11 527.00,399.90 527.09,399.69 527.30,399.60 527.51,399.69 527.60,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0434" type="tree" color="46,125,50" fill="1" layer="3" shape="513.60,399.90 513.51,400.11 513.30,400.20 513.09,400.11 513.00,399.90 513.09,399.69 513.30,399.60 513.51,399.69 513.60,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0160" type="pole" color="90,90,100" fill="1" layer="4" shape="579.75,399.40 579.72,399.48 579.63,399.52 579.55,399.48 579.51,399.40 579.55,399.32 579.63,399.28 579.72,399.32 579.75,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0161" type="pole" color="90,90,100" fill="1" layer="4" shape="547.75,399.40 547.72,399.48 547.63,399.52 547.55,399.48 547.51,399.40 547.55,399.32 547.63,399.28 547.72,399.32 547.75,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0162" type="pole" color="90,90,100" fill="1" layer="4" shape="515.75,399.40 515.72,399.48 515.63,399.52 515.55,399.48 515.51,399.40 515.55,399.32 515.63,399.28 515.72,399.32 515.75,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0435" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,369.60 594.01,369.81 593.80,369.90 593.59,369.81 593.50,369.60 593.59,369.39 593.80,369.30 594.01,369.39 594.10,369.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0436" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,355.60 594.01,355.81 593.80,355.90 593.59,355.81 593.50,355.60 593.59,355.39 593.80,355.30 594.01,355.39 594.10,355.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0437" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,341.60 594.01,341.81 593.80,341.90 593.59,341.81 593.50,341.60 593.59,341.39 593.80,341.30 594.01,341.39 594.10,341.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0438" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,327.60 594.01,327.81 593.80,327.90 593.59,327.81 593.50,327.60 593.59,327.39 593.80,327.30 594.01,327.39 594.10,327.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0439" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,313.60 594.01,313.81 593.80,313.90 593.59,313.81 593.50,313.60 593.59,313.39 593.80,313.30 594.01,313.39 594.10,313.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0440" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,299.60 594.01,299.81 593.80,299.90 593.59,299.81 593.50,299.60 593.59,299.39 593.80,299.30 594.01,299.39 594.10,299.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0441" type="tree" color="46,125,50" fill="1" layer="3" shape="594.10,285.60 594.01,285.81 593.80,285.90 593.59,285.81 593.50,285.60 593.59,285.39 593.80,285.30 594.01,285.39 594.10,285.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0163" type="pole" color="90,90,100" fill="1" layer="4" shape="594.42,365.93 594.38,366.02 594.30,366.05 594.22,366.02 594.18,365.93 594.22,365.85 594.30,365.81 594.38,365.85 594.42,365.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0164" type="pole" color="90,90,100" fill="1" layer="4" shape="594.42,333.93 594.38,334.02 594.30,334.05 594.22,334.02 594.18,333.93 594.22,333.85 594.30,333.81 594.38,333.85 594.42,333.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0165" type="pole" color="90,90,100" fill="1" layer="4" shape="594.42,301.93 594.38,302.02 594.30,302.05 594.22,302.02 594.18,301.93 594.22,301.85 594.30,301.81 594.38,301.85 594.42,301.93">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0442" type="tree" color="46,125,50" fill="1" layer="3" shape="617.00,380.10 616.91,380.31 616.70,380.40 616.49,380.31 616.40,380.10 616.49,379.89 616.70,379.80 616.91,379.89 617.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0443" type="tree" color="46,125,50" fill="1" layer="3" shape="631.00,380.10 630.91,380.31 630.70,380.40 630.49,380.31 630.40,380.10 630.49,379.89 630.70,379.80 630.91,379.89 631.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0444" type="tree" color="46,125,50" fill="1" layer="3" shape="645.00,380.10 644.91,380.31 644.70,380.40 644.49,380.31 644.40,380.10 644.49,379.89 644.70,379.80 644.91,379.89 645.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0445" type="tree" color="46,125,50" fill="1" layer="3" shape="659.00,380.10 658.91,380.31 658.70,380.40 658.49,380.31 658.40,380.10 658.49,379.89 658.70,379.80 658.91,379.89 659.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0446" type="tree" color="46,125,50" fill="1" layer="3" shape="673.00,380.10 672.91,380.31 672.70,380.40 672.49,380.31 672.40,380.10 672.49,379.89 672.70,379.80 672.91,379.89 673.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0447" type="tree" color="46,125,50" fill="1" layer="3" shape="687.00,380.10 686.91,380.31 686.70,380.40 686.49,380.31 686.40,380.10 686.49,379.89 686.70,379.80 686.91,379.89 687.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0448" type="tree" color="46,125,50" fill="1" layer="3" shape="701.00,380.10 700.91,380.31 700.70,380.40 700.49,380.31 700.40,380.10 700.49,379.89 700.70,379.80 700.91,379.89 701.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0449" type="tree" color="46,125,50" fill="1" layer="3" shape="715.00,380.10 714.91,380.31 714.70,380.40 714.49,380.31 714.40,380.10 714.49,379.89 714.70,379.80 714.91,379.89 715.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0450" type="tree" color="46,125,50" fill="1" layer="3" shape="729.00,380.10 728.91,380.31 728.70,380.40 728.49,380.31 728.40,380.10 728.49,379.89 728.70,379.80 728.91,379.89 729.00,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0166" type="pole" color="90,90,100" fill="1" layer="4" shape="620.49,380.60 620.45,380.68 620.37,380.72 620.28,380.68 620.25,380.60 620.28,380.52 620.37,380.48 620.45,380.52 620.49,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0167" type="pole" color="90,90,100" fill="1" layer="4" shape="652.49,380.60 652.45,380.68 652.37,380.72 652.28,380.68 652.25,380.60 652.28,380.52 652.37,380.48 652.45,380.52 652.49,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0168" type="pole" color="90,90,100" fill="1" layer="4" shape="684.49,380.60 684.45,380.68 684.37,380.72 684.28,380.68 684.25,380.60 684.28,380.52 684.37,380.48 684.45,380.52 684.49,380.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0451" type="tree" color="46,125,50" fill="1" layer="3" shape="734.40,9.90 734.31,10.11 734.10,10.20 733.89,10.11 733.80,9.90 733.89,9.69 734.10,9.60 734.31,9.69 734.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0452" type="tree" color="46,125,50" fill="1" layer="3" shape="720.40,9.90 720.31,10.11 720.10,10.20 719.89,10.11 719.80,9.90 719.89,9.69 720.10,9.60 720.31,9.69 720.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0453" type="tree" color="46,125,50" fill="1" layer="3" shape="706.40,9.90 706.31,10.11 706.10,10.20 705.89,10.11 705.80,9.90 705.89,9.69 706.10,9.60 706.31,9.69 706.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0454" type="tree" color="46,125,50" fill="1" layer="3" shape="692.40,9.90 692.31,10.11 692.10,10.20 691.89,10.11 691.80,9.90 691.89,9.69 692.10,9.60 692.31,9.69 692.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0455" type="tree" color="46,125,50" fill="1" layer="3" shape="678.40,9.90 678.31,10.11 678.10,10.20 677.89,10.11 677.80,9.90 677.89,9.69 678.10,9.60 678.31,9.69 678.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0456" type="tree" color="46,125,50" fill="1" layer="3" shape="664.40,9.90 664.31,10.11 664.10,10.20 663.89,10.11 663.80,9.90 663.89,9.69 664.10,9.60 664.31,9.69 664.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0457" type="tree" color="46,125,50" fill="1" layer="3" shape="650.40,9.90 650.31,10.11 650.10,10.20 649.89,10.11 649.80,9.90 649.89,9.69 650.10,9.60 650.31,9.69 650.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0458" type="tree" color="46,125,50" fill="1" layer="3" shape="636.40,9.90 636.31,10.11 636.10,10.20 635.89,10.11 635.80,9.90 635.89,9.69 636.10,9.60 636.31,9.69 636.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0459" type="tree" color="46,125,50" fill="1" layer="3" shape="622.40,9.90 622.31,10.11 622.10,10.20 621.89,10.11 621.80,9.90 621.89,9.69 622.10,9.60 622.31,9.69 622.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0460" type="tree" color="46,125,50" fill="1" layer="3" shape="608.40,9.90 608.31,10.11 608.10,10.20 607.89,10.11 607.80,9.90 607.89,9.69 608.10,9.60 608.31,9.69 608.40,9.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0169" type="pole" color="90,90,100" fill="1" layer="4" shape="730.55,9.40 730.52,9.48 730.43,9.52 730.35,9.48 730.31,9.40 730.35,9.32 730.43,9.28 730.52,9.32 730.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0170" type="pole" color="90,90,100" fill="1" layer="4" shape="698.55,9.40 698.52,9.48 698.43,9.52 698.35,9.48 698.31,9.40 698.35,9.32 698.43,9.28 698.52,9.32 698.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0171" type="pole" color="90,90,100" fill="1" layer="4" shape="666.55,9.40 666.52,9.48 666.43,9.52 666.35,9.48 666.31,9.40 666.35,9.32 666.43,9.28 666.52,9.32 666.55,9.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0461" type="tree" color="46,125,50" fill="1" layer="3" shape="763.40,94.00 763.31,94.21 763.10,94.30 762.89,94.21 762.80,94.00 762.89,93.79 763.10,93.70 763.31,93.79 763.40,94.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0462" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,15.90 760.11,16.11 759.90,16.20 759.69,16.11 759.60,15.90 759.69,15.69 759.90,15.60 760.11,15.69 760.20,15.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0463" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,29.90 760.11,30.11 759.90,30.20 759.69,30.11 759.60,29.90 759.69,29.69 759.90,29.60 760.11,29.69 760.20,29.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0464" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,43.90 760.11,44.11 759.90,44.20 759.69,44.11 759.60,43.90 759.69,43.69 759.90,43.60 760.11,43.69 760.20,43.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0465" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,57.90 760.11,58.11 759.90,58.20 759.69,58.11 759.60,57.90 759.69,57.69 759.90,57.60 760.11,57.69 760.20,57.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0172" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,19.57 759.48,19.65 759.40,19.69 759.32,19.65 759.28,19.57 759.32,19.48 759.40,19.45 759.48,19.48 759.52,19.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0173" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,51.57 759.48,51.65 759.40,51.69 759.32,51.65 759.28,51.57 759.32,51.48 759.40,51.45 759.48,51.48 759.52,51.57">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0466" type="tree" color="46,125,50" fill="1" layer="3" shape="730.40,143.60 730.31,143.81 730.10,143.90 729.89,143.81 729.80,143.60 729.89,143.39 730.10,143.30 730.31,143.39 730.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0467" type="tree" color="46,125,50" fill="1" layer="3" shape="716.40,143.60 716.31,143.81 716.10,143.90 715.89,143.81 715.80,143.60 715.89,143.39 716.10,143.30 716.31,143.39 716.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0468" type="tree" color="46,125,50" fill="1" layer="3" shape="702.40,143.60 702.31,143.81 702.10,143.90 701.89,143.81 701.80,143.60 701.89,143.39 702.10,143.30 702.31,143.39 702.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0469" type="tree" color="46,125,50" fill="1" layer="3" shape="688.40,143.60 688.31,143.81 688.10,143.90 687.89,143.81 687.80,143.60 687.89,143.39 688.10,143.30 688.31,143.39 688.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0470" type="tree" color="46,125,50" fill="1" layer="3" shape="674.40,143.60 674.31,143.81 674.10,143.90 673.89,143.81 673.80,143.60 673.89,143.39 674.10,143.30 674.31,143.39 674.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0471" type="tree" color="46,125,50" fill="1" layer="3" shape="660.40,143.60 660.31,143.81 660.10,143.90 659.89,143.81 659.80,143.60 659.89,143.39 660.10,143.30 660.31,143.39 660.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0472" type="tree" color="46,125,50" fill="1" layer="3" shape="646.40,143.60 646.31,143.81 646.10,143.90 645.89,143.81 645.80,143.60 645.89,143.39 646.10,143.30 646.31,143.39 646.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0473" type="tree" color="46,125,50" fill="1" layer="3" shape="632.40,143.60 632.31,143.81 632.10,143.90 631.89,143.81 631.80,143.60 631.89,143.39 632.10,143.30 632.31,143.39 632.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0474" type="tree" color="46,125,50" fill="1" layer="3" shape="618.40,143.60 618.31,143.81 618.10,143.90 617.89,143.81 617.80,143.60 617.89,143.39 618.10,143.30 618.31,143.39 618.40,143.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0174" type="pole" color="90,90,100" fill="1" layer="4" shape="726.55,143.10 726.52,143.18 726.43,143.22 726.35,143.18 726.31,143.10 726.35,143.02 726.43,142.98 726.52,143.02 726.55,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0175" type="pole" color="90,90,100" fill="1" layer="4" shape="694.55,143.10 694.52,143.18 694.43,143.22 694.35,143.18 694.31,143.10 694.35,143.02 694.43,142.98 694.52,143.02 694.55,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0176" type="pole" color="90,90,100" fill="1" layer="4" shape="662.55,143.10 662.52,143.18 662.43,143.22 662.35,143.18 662.31,143.10 662.35,143.02 662.43,142.98 662.52,143.02 662.55,143.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0475" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,103.20 740.31,103.41 740.10,103.50 739.89,103.41 739.80,103.20 739.89,102.99 740.10,102.90 740.31,102.99 740.40,103.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0476" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,89.20 740.31,89.41 740.10,89.50 739.89,89.41 739.80,89.20 739.89,88.99 740.10,88.90 740.31,88.99 740.40,89.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0477" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,75.20 740.31,75.41 740.10,75.50 739.89,75.41 739.80,75.20 739.89,74.99 740.10,74.90 740.31,74.99 740.40,75.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0478" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,61.20 740.31,61.41 740.10,61.50 739.89,61.41 739.80,61.20 739.89,60.99 740.10,60.90 740.31,60.99 740.40,61.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0479" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,47.20 740.31,47.41 740.10,47.50 739.89,47.41 739.80,47.20 739.89,46.99 740.10,46.90 740.31,46.99 740.40,47.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0480" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,33.20 740.31,33.41 740.10,33.50 739.89,33.41 739.80,33.20 739.89,32.99 740.10,32.90 740.31,32.99 740.40,33.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0481" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,19.20 740.31,19.41 740.10,19.50 739.89,19.41 739.80,19.20 739.89,18.99 740.10,18.90 740.31,18.99 740.40,19.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0177" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,99.53 740.68,99.62 740.60,99.65 740.52,99.62 740.48,99.53 740.52,99.45 740.60,99.41 740.68,99.45 740.72,99.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0178" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,67.53 740.68,67.62 740.60,67.65 740.52,67.62 740.48,67.53 740.52,67.45 740.60,67.41 740.68,67.45 740.72,67.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0179" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,35.53 740.68,35.62 740.60,35.65 740.52,35.62 740.48,35.53 740.52,35.45 740.60,35.41 740.68,35.45 740.72,35.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0482" type="tree" color="46,125,50" fill="1" layer="3" shape="763.40,224.00 763.31,224.21 763.10,224.30 762.89,224.21 762.80,224.00 762.89,223.79 763.10,223.70 763.31,223.79 763.40,224.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0483" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,153.60 760.11,153.81 759.90,153.90 759.69,153.81 759.60,153.60 759.69,153.39 759.90,153.30 760.11,153.39 760.20,153.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0484" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,167.60 760.11,167.81 759.90,167.90 759.69,167.81 759.60,167.60 759.69,167.39 759.90,167.30 760.11,167.39 760.20,167.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0485" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,181.60 760.11,181.81 759.90,181.90 759.69,181.81 759.60,181.60 759.69,181.39 759.90,181.30 760.11,181.39 760.20,181.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0486" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,195.60 760.11,195.81 759.90,195.90 759.69,195.81 759.60,195.60 759.69,195.39 759.90,195.30 760.11,195.39 760.20,195.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0180" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,157.27 759.48,157.35 759.40,157.39 759.32,157.35 759.28,157.27 759.32,157.18 759.40,157.15 759.48,157.18 759.52,157.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0181" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,189.27 759.48,189.35 759.40,189.39 759.32,189.35 759.28,189.27 759.32,189.18 759.40,189.15 759.48,189.18 759.52,189.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0487" type="tree" color="46,125,50" fill="1" layer="3" shape="636.30,276.80 636.21,277.01 636.00,277.10 635.79,277.01 635.70,276.80 635.79,276.59 636.00,276.50 636.21,276.59 636.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0488" type="tree" color="46,125,50" fill="1" layer="3" shape="622.30,276.80 622.21,277.01 622.00,277.10 621.79,277.01 621.70,276.80 621.79,276.59 622.00,276.50 622.21,276.59 622.30,276.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0182" type="pole" color="90,90,100" fill="1" layer="4" shape="632.45,276.30 632.42,276.38 632.33,276.42 632.25,276.38 632.21,276.30 632.25,276.22 632.33,276.18 632.42,276.22 632.45,276.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0489" type="tree" color="46,125,50" fill="1" layer="3" shape="730.40,273.60 730.31,273.81 730.10,273.90 729.89,273.81 729.80,273.60 729.89,273.39 730.10,273.30 730.31,273.39 730.40,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0490" type="tree" color="46,125,50" fill="1" layer="3" shape="716.40,273.60 716.31,273.81 716.10,273.90 715.89,273.81 715.80,273.60 715.89,273.39 716.10,273.30 716.31,273.39 716.40,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0491" type="tree" color="46,125,50" fill="1" layer="3" shape="702.40,273.60 702.31,273.81 702.10,273.90 701.89,273.81 701.80,273.60 701.89,273.39 702.10,273.30 702.31,273.39 702.40,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0492" type="tree" color="46,125,50" fill="1" layer="3" shape="688.40,273.60 688.31,273.81 688.10,273.90 687.89,273.81 687.80,273.60 687.89,273.39 688.10,273.30 688.31,273.39 688.40,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0493" type="tree" color="46,125,50" fill="1" layer="3" shape="674.40,273.60 674.31,273.81 674.10,273.90 673.89,273.81 673.80,273.60 673.89,273.39 674.10,273.30 674.31,273.39 674.40,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0494" type="tree" color="46,125,50" fill="1" layer="3" shape="660.40,273.60 660.31,273.81 660.10,273.90 659.89,273.81 659.80,273.60 659.89,273.39 660.10,273.30 660.31,273.39 660.40,273.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0183" type="pole" color="90,90,100" fill="1" layer="4" shape="726.55,273.10 726.52,273.18 726.43,273.22 726.35,273.18 726.31,273.10 726.35,273.02 726.43,272.98 726.52,273.02 726.55,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0184" type="pole" color="90,90,100" fill="1" layer="4" shape="694.55,273.10 694.52,273.18 694.43,273.22 694.35,273.18 694.31,273.10 694.35,273.02 694.43,272.98 694.52,273.02 694.55,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0185" type="pole" color="90,90,100" fill="1" layer="4" shape="662.55,273.10 662.52,273.18 662.43,273.22 662.35,273.18 662.31,273.10 662.35,273.02 662.43,272.98 662.52,273.02 662.55,273.10">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0495" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,233.20 740.31,233.41 740.10,233.50 739.89,233.41 739.80,233.20 739.89,232.99 740.10,232.90 740.31,232.99 740.40,233.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0496" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,219.20 740.31,219.41 740.10,219.50 739.89,219.41 739.80,219.20 739.89,218.99 740.10,218.90 740.31,218.99 740.40,219.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0497" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,205.20 740.31,205.41 740.10,205.50 739.89,205.41 739.80,205.20 739.89,204.99 740.10,204.90 740.31,204.99 740.40,205.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0498" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,191.20 740.31,191.41 740.10,191.50 739.89,191.41 739.80,191.20 739.89,190.99 740.10,190.90 740.31,190.99 740.40,191.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0499" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,177.20 740.31,177.41 740.10,177.50 739.89,177.41 739.80,177.20 739.89,176.99 740.10,176.90 740.31,176.99 740.40,177.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0500" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,163.20 740.31,163.41 740.10,163.50 739.89,163.41 739.80,163.20 739.89,162.99 740.10,162.90 740.31,162.99 740.40,163.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0186" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,229.53 740.68,229.62 740.60,229.65 740.52,229.62 740.48,229.53 740.52,229.45 740.60,229.41 740.68,229.45 740.72,229.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0187" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,197.53 740.68,197.62 740.60,197.65 740.52,197.62 740.48,197.53 740.52,197.45 740.60,197.41 740.68,197.45 740.72,197.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0188" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,165.53 740.68,165.62 740.60,165.65 740.52,165.62 740.48,165.53 740.52,165.45 740.60,165.41 740.68,165.45 740.72,165.53">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0501" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,283.60 760.11,283.81 759.90,283.90 759.69,283.81 759.60,283.60 759.69,283.39 759.90,283.30 760.11,283.39 760.20,283.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0502" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,297.60 760.11,297.81 759.90,297.90 759.69,297.81 759.60,297.60 759.69,297.39 759.90,297.30 760.11,297.39 760.20,297.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0503" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,311.60 760.11,311.81 759.90,311.90 759.69,311.81 759.60,311.60 759.69,311.39 759.90,311.30 760.11,311.39 760.20,311.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0504" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,325.60 760.11,325.81 759.90,325.90 759.69,325.81 759.60,325.60 759.69,325.39 759.90,325.30 760.11,325.39 760.20,325.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0505" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,339.60 760.11,339.81 759.90,339.90 759.69,339.81 759.60,339.60 759.69,339.39 759.90,339.30 760.11,339.39 760.20,339.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0506" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,353.60 760.11,353.81 759.90,353.90 759.69,353.81 759.60,353.60 759.69,353.39 759.90,353.30 760.11,353.39 760.20,353.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0507" type="tree" color="46,125,50" fill="1" layer="3" shape="760.20,367.60 760.11,367.81 759.90,367.90 759.69,367.81 759.60,367.60 759.69,367.39 759.90,367.30 760.11,367.39 760.20,367.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0189" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,287.27 759.48,287.35 759.40,287.39 759.32,287.35 759.28,287.27 759.32,287.18 759.40,287.15 759.48,287.18 759.52,287.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0190" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,319.27 759.48,319.35 759.40,319.39 759.32,319.35 759.28,319.27 759.32,319.18 759.40,319.15 759.48,319.18 759.52,319.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0191" type="pole" color="90,90,100" fill="1" layer="4" shape="759.52,351.27 759.48,351.35 759.40,351.39 759.32,351.35 759.28,351.27 759.32,351.18 759.40,351.15 759.48,351.18 759.52,351.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0508" type="tree" color="46,125,50" fill="1" layer="3" shape="734.40,399.90 734.31,400.11 734.10,400.20 733.89,400.11 733.80,399.90 733.89,399.69 734.10,399.60 734.31,399.69 734.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0509" type="tree" color="46,125,50" fill="1" layer="3" shape="720.40,399.90 720.31,400.11 720.10,400.20 719.89,400.11 719.80,399.90 719.89,399.69 720.10,399.60 720.31,399.69 720.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0510" type="tree" color="46,125,50" fill="1" layer="3" shape="706.40,399.90 706.31,400.11 706.10,400.20 705.89,400.11 705.80,399.90 705.89,399.69 706.10,399.60 706.31,399.69 706.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0511" type="tree" color="46,125,50" fill="1" layer="3" shape="692.40,399.90 692.31,400.11 692.10,400.20 691.89,400.11 691.80,399.90 691.89,399.69 692.10,399.60 692.31,399.69 692.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0512" type="tree" color="46,125,50" fill="1" layer="3" shape="678.40,399.90 678.31,400.11 678.10,400.20 677.89,400.11 677.80,399.90 677.89,399.69 678.10,399.60 678.31,399.69 678.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0513" type="tree" color="46,125,50" fill="1" layer="3" shape="664.40,399.90 664.31,400.11 664.10,400.20 663.89,400.11 663.80,399.90 663.89,399.69 664.10,399.60 664.31,399.69 664.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0514" type="tree" color="46,125,50" fill="1" layer="3" shape="650.40,399.90 650.31,400.11 650.10,400.20 649.89,400.11 649.80,399.90 649.89,399.69 650.10,399.60 650.31,399.69 650.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0515" type="tree" color="46,125,50" fill="1" layer="3" shape="636.40,399.90 636.31,400.11 636.10,400.20 635.89,400.11 635.80,399.90 635.89,399.69 636.10,399.60 636.31,399.69 636.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0516" type="tree" color="46,125,50" fill="1" layer="3" shape="622.40,399.90 622.31,400.11 622.10,400.20 621.89,400.11 621.80,399.90 621.89,399.69 622.10,399.60 622.31,399.69 622.40,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0192" type="pole" color="90,90,100" fill="1" layer="4" shape="730.55,399.40 730.52,399.48 730.43,399.52 730.35,399.48 730.31,399.40 730.35,399.32 730.43,399.28 730.52,399.32 730.55,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0193" type="pole" color="90,90,100" fill="1" layer="4" shape="698.55,399.40 698.52,399.48 698.43,399.52 698.35,399.48 698.31,399.40 698.35,399.32 698.43,399.28 698.52,399.32 698.55,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0194" type="pole" color="90,90,100" fill="1" layer="4" shape="666.55,399.40 666.52,399.48 666.43,399.52 666.35,399.48 666.31,399.40 666.35,399.32 666.43,399.28 666.52,399.32 666.55,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0517" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,374.10 740.31,374.31 740.10,374.40 739.89,374.31 739.80,374.10 739.89,373.89 740.10,373.80 740.31,373.89 740.40,374.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0518" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,360.10 740.31,360.31 740.10,360.40 739.89,360.31 739.80,360.10 739.89,359.89 740.10,359.80 740.31,359.89 740.40,360.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0519" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,346.10 740.31,346.31 740.10,346.40 739.89,346.31 739.80,346.10 739.89,345.89 740.10,345.80 740.31,345.89 740.40,346.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0520" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,332.10 740.31,332.31 740.10,332.40 739.89,332.31 739.80,332.10 739.89,331.89 740.10,331.80 740.31,331.89 740.40,332.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0521" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,318.10 740.31,318.31 740.10,318.40 739.89,318.31 739.80,318.10 739.89,317.89 740.10,317.80 740.31,317.89 740.40,318.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0522" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,304.10 740.31,304.31 740.10,304.40 739.89,304.31 739.80,304.10 739.89,303.89 740.10,303.80 740.31,303.89 740.40,304.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0523" type="tree" color="46,125,50" fill="1" layer="3" shape="740.40,290.10 740.31,290.31 740.10,290.40 739.89,290.31 739.80,290.10 739.89,289.89 740.10,289.80 740.31,289.89 740.40,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0195" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,370.43 740.68,370.52 740.60,370.55 740.52,370.52 740.48,370.43 740.52,370.35 740.60,370.31 740.68,370.35 740.72,370.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0196" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,338.43 740.68,338.52 740.60,338.55 740.52,338.52 740.48,338.43 740.52,338.35 740.60,338.31 740.68,338.35 740.72,338.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0197" type="pole" color="90,90,100" fill="1" layer="4" shape="740.72,306.43 740.68,306.52 740.60,306.55 740.52,306.52 740.48,306.43 740.52,306.35 740.60,306.31 740.68,306.35 740.72,306.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
</additional>
