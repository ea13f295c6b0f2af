<additional>
    <poly id="building_0000" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,-18.00 -34.00,-18.00 -34.00,-34.00 -18.00,-34.00 -18.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0001" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,0.00 -34.00,0.00 -34.00,-16.00 -18.00,-16.00 -18.00,0.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0002" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,18.00 -34.00,18.00 -34.00,2.00 -18.00,2.00 -18.00,18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0003" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,36.00 -34.00,36.00 -34.00,20.00 -18.00,20.00 -18.00,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0004" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,54.00 -34.00,54.00 -34.00,38.00 -18.00,38.00 -18.00,54.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0005" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,72.00 -34.00,72.00 -34.00,56.00 -18.00,56.00 -18.00,72.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0006" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,90.00 -34.00,90.00 -34.00,74.00 -18.00,74.00 -18.00,90.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0007" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,108.00 -34.00,108.00 -34.00,92.00 -18.00,92.00 -18.00,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0008" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,126.00 -34.00,126.00 -34.00,110.00 -18.00,110.00 -18.00,126.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0009" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,144.00 -34.00,144.00 -34.00,128.00 -18.00,128.00 -18.00,144.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0010" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,162.00 -34.00,162.00 -34.00,146.00 -18.00,146.00 -18.00,162.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0011" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,180.00 -34.00,180.00 -34.00,164.00 -18.00,164.00 -18.00,180.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0012" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,198.00 -34.00,198.00 -34.00,182.00 -18.00,182.00 -18.00,198.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0013" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,216.00 -34.00,216.00 -34.00,200.00 -18.00,200.00 -18.00,216.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0014" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,234.00 -34.00,234.00 -34.00,218.00 -18.00,218.00 -18.00,234.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0015" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,252.00 -34.00,252.00 -34.00,236.00 -18.00,236.00 -18.00,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0016" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,270.00 -34.00,270.00 -34.00,254.00 -18.00,254.00 -18.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0017" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,272.00 -18.00,284.00 -34.00,284.00 -34.00,272.00 -18.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0018" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,-18.00 -16.00,-34.00 0.00,-34.00 0.00,-18.00 -16.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0019" type="building" color="176,164,148" fill="1" layer="1" shape="0.00,-16.00 0.00,-9.51 -2.87,-8.54 -6.18,-6.18 -8.54,-2.87 -9.51,0.00 -16.00,0.00 -16.00,-16.00 0.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0020" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,254.00 -7.74,254.00 -6.18,256.18 -3.02,258.44 0.00,259.51 0.00,270.00 -16.00,270.00 -16.00,254.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0021" type="building" color="176,164,148" fill="1" layer="1" shape="0.00,272.00 0.00,284.00 -16.00,284.00 -16.00,272.00 0.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0022" type="building" color="176,164,148" fill="1" layer="1" shape="2.00,-18.00 2.00,-34.00 18.00,-34.00 18.00,-18.00 2.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0023" type="building" color="176,164,148" fill="1" layer="1" shape="2.00,259.93 18.00,260.20 18.00,270.00 2.00,270.00 2.00,259.93">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0024" type="building" color="176,164,148" fill="1" layer="1" shape="18.00,272.00 18.00,284.00 2.00,284.00 2.00,272.00 18.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0025" type="building" color="176,164,148" fill="1" layer="1" shape="20.00,-18.00 20.00,-34.00 36.00,-34.00 36.00,-18.00 20.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0026" type="building" color="176,164,148" fill="1" layer="1" shape="20.00,270.00 20.00,260.20 36.00,260.20 36.00,270.00 20.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0027" type="building" color="176,164,148" fill="1" layer="1" shape="36.00,272.00 36.00,284.00 20.00,284.00 20.00,272.00 36.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0028" type="building" color="176,164,148" fill="1" layer="1" shape="38.00,-18.00 38.00,-34.00 54.00,-34.00 54.00,-18.00 38.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0029" type="building" color="176,164,148" fill="1" layer="1" shape="38.00,270.00 38.00,260.20 54.00,260.20 54.00,270.00 38.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0030" type="building" color="176,164,148" fill="1" layer="1" shape="54.00,272.00 54.00,284.00 38.00,284.00 38.00,272.00 54.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0031" type="building" color="176,164,148" fill="1" layer="1" shape="56.00,-18.00 56.00,-34.00 72.00,-34.00 72.00,-18.00 56.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0032" type="building" color="176,164,148" fill="1" layer="1" shape="56.00,270.00 56.00,260.20 72.00,260.20 72.00,270.00 56.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0033" type="building" color="176,164,148" fill="1" layer="1" shape="72.00,272.00 72.00,284.00 56.00,284.00 56.00,272.00 72.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0034" type="building" color="176,164,148" fill="1" layer="1" shape="74.00,-18.00 74.00,-34.00 90.00,-34.00 90.00,-18.00 74.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0035" type="building" color="176,164,148" fill="1" layer="1" shape="74.00,270.00 74.00,260.20 90.00,260.20 90.00,270.00 74.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0036" type="building" color="176,164,148" fill="1" layer="1" shape="90.00,272.00 90.00,284.00 74.00,284.00 74.00,272.00 90.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0037" type="building" color="176,164,148" fill="1" layer="1" shape="92.00,-18.00 92.00,-34.00 108.00,-34.00 108.00,-18.00 92.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0038" type="building" color="176,164,148" fill="1" layer="1" shape="92.00,270.00 92.00,260.20 108.00,260.20 108.00,270.00 92.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0039" type="building" color="176,164,148" fill="1" layer="1" shape="108.00,272.00 108.00,284.00 92.00,284.00 92.00,272.00 108.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0040" type="building" color="176,164,148" fill="1" layer="1" shape="110.00,-18.00 110.00,-34.00 126.00,-34.00 126.00,-18.00 110.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0041" type="building" color="176,164,148" fill="1" layer="1" shape="110.00,270.00 110.00,260.20 126.00,260.20 126.00,270.00 110.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0042" type="building" color="176,164,148" fill="1" layer="1" shape="126.00,272.00 126.00,284.00 110.00,284.00 110.00,272.00 126.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0043" type="building" color="176,164,148" fill="1" layer="1" shape="128.00,-18.00 128.00,-34.00 144.00,-34.00 144.00,-18.00 128.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0044" type="building" color="176,164,148" fill="1" layer="1" shape="128.00,270.00 128.00,260.20 144.00,260.20 144.00,270.00 128.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0045" type="building" color="176,164,148" fill="1" layer="1" shape="144.00,272.00 144.00,284.00 128.00,284.00 128.00,272.00 144.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0046" type="building" color="176,164,148" fill="1" layer="1" shape="146.00,-18.00 146.00,-34.00 162.00,-34.00 162.00,-18.00 146.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0047" type="building" color="176,164,148" fill="1" layer="1" shape="146.00,270.00 146.00,260.20 162.00,260.20 162.00,270.00 146.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0048" type="building" color="176,164,148" fill="1" layer="1" shape="162.00,272.00 162.00,284.00 146.00,284.00 146.00,272.00 162.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0049" type="building" color="176,164,148" fill="1" layer="1" shape="164.00,-18.00 164.00,-34.00 180.00,-34.00 180.00,-18.00 164.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0050" type="building" color="176,164,148" fill="1" layer="1" shape="164.00,270.00 164.00,260.20 180.00,260.20 180.00,270.00 164.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0051" type="building" color="176,164,148" fill="1" layer="1" shape="180.00,272.00 180.00,284.00 164.00,284.00 164.00,272.00 180.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0052" type="building" color="176,164,148" fill="1" layer="1" shape="182.00,-18.00 182.00,-34.00 198.00,-34.00 198.00,-18.00 182.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0053" type="building" color="176,164,148" fill="1" layer="1" shape="182.00,270.00 182.00,260.20 198.00,260.20 198.00,270.00 182.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0054" type="building" color="176,164,148" fill="1" layer="1" shape="198.00,272.00 198.00,284.00 182.00,284.00 182.00,272.00 198.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0055" type="building" color="176,164,148" fill="1" layer="1" shape="200.00,-18.00 200.00,-34.00 216.00,-34.00 216.00,-18.00 200.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0056" type="building" color="176,164,148" fill="1" layer="1" shape="200.00,270.00 200.00,260.20 216.00,260.20 216.00,270.00 200.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0057" type="building" color="176,164,148" fill="1" layer="1" shape="216.00,272.00 216.00,284.00 200.00,284.00 200.00,272.00 216.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0058" type="building" color="176,164,148" fill="1" layer="1" shape="218.00,-18.00 218.00,-34.00 234.00,-34.00 234.00,-18.00 218.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0059" type="building" color="176,164,148" fill="1" layer="1" shape="218.00,270.00 218.00,260.20 234.00,260.20 234.00,270.00 218.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0060" type="building" color="176,164,148" fill="1" layer="1" shape="234.00,272.00 234.00,284.00 218.00,284.00 218.00,272.00 234.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0061" type="building" color="176,164,148" fill="1" layer="1" shape="236.00,-18.00 236.00,-34.00 252.00,-34.00 252.00,-18.00 236.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0062" type="building" color="176,164,148" fill="1" layer="1" shape="236.00,270.00 236.00,260.20 245.10,260.19 249.01,259.83 252.00,258.84 252.00,270.00 236.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0063" type="building" color="176,164,148" fill="1" layer="1" shape="252.00,272.00 252.00,284.00 236.00,284.00 236.00,272.00 252.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0064" type="building" color="176,164,148" fill="1" layer="1" shape="254.00,-18.00 254.00,-34.00 270.00,-34.00 270.00,-18.00 254.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0065" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,0.00 259.51,0.00 258.44,-3.02 256.18,-6.18 254.00,-7.74 254.00,-16.00 270.00,-16.00 270.00,0.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0066" type="building" color="176,164,148" fill="1" layer="1" shape="259.93,2.00 270.00,2.00 270.00,18.00 260.20,18.00 259.93,2.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0067" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,36.00 260.20,36.00 260.20,20.00 270.00,20.00 270.00,36.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0068" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,54.00 260.20,54.00 260.20,38.00 270.00,38.00 270.00,54.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0069" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,72.00 260.20,72.00 260.20,56.00 270.00,56.00 270.00,72.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0070" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,90.00 260.20,90.00 260.20,74.00 270.00,74.00 270.00,90.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0071" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,108.00 260.20,108.00 260.20,92.00 270.00,92.00 270.00,108.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0072" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,126.00 260.20,126.00 260.20,110.00 270.00,110.00 270.00,126.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0073" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,144.00 260.20,144.00 260.20,128.00 270.00,128.00 270.00,144.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0074" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,162.00 260.20,162.00 260.20,146.00 270.00,146.00 270.00,162.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0075" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,180.00 260.20,180.00 260.20,164.00 270.00,164.00 270.00,180.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0076" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,198.00 260.20,198.00 260.20,182.00 270.00,182.00 270.00,198.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0077" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,216.00 260.20,216.00 260.20,200.00 270.00,200.00 270.00,216.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0078" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,234.00 260.20,234.00 260.20,218.00 270.00,218.00 270.00,234.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0079" type="building" color="176,164,148" fill="1" layer="1" shape="258.84,252.00 259.83,249.01 260.19,245.10 260.20,236.00 270.00,236.00 270.00,252.00 258.84,252.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0080" type="building" color="176,164,148" fill="1" layer="1" shape="254.00,270.00 254.00,257.74 256.18,256.18 257.74,254.00 270.00,254.00 270.00,270.00 254.00,270.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0081" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,272.00 270.00,284.00 254.00,284.00 254.00,272.00 270.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0082" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,-18.00 272.00,-34.00 284.00,-34.00 284.00,-18.00 272.00,-18.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0083" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,-16.00 284.00,-16.00 284.00,0.00 272.00,0.00 272.00,-16.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0084" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,2.00 284.00,2.00 284.00,18.00 272.00,18.00 272.00,2.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0085" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,20.00 284.00,20.00 284.00,36.00 272.00,36.00 272.00,20.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0086" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,38.00 284.00,38.00 284.00,54.00 272.00,54.00 272.00,38.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0087" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,56.00 284.00,56.00 284.00,72.00 272.00,72.00 272.00,56.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0088" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,74.00 284.00,74.00 284.00,90.00 272.00,90.00 272.00,74.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0089" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,92.00 284.00,92.00 284.00,108.00 272.00,108.00 272.00,92.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0090" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,110.00 284.00,110.00 284.00,126.00 272.00,126.00 272.00,110.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0091" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,128.00 284.00,128.00 284.00,144.00 272.00,144.00 272.00,128.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0092" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,146.00 284.00,146.00 284.00,162.00 272.00,162.00 272.00,146.00">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0093" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,164.00 284.00,164.00 284.00,180.00 272.00,180.00 272.00,164.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0094" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,182.00 284.00,182.00 284.00,198.00 272.00,198.00 272.00,182.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0095" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,200.00 284.00,200.00 284.00,216.00 272.00,216.00 272.00,200.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0096" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,218.00 284.00,218.00 284.00,234.00 272.00,234.00 272.00,218.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0097" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,236.00 284.00,236.00 284.00,252.00 272.00,252.00 272.00,236.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0098" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,254.00 284.00,254.00 284.00,270.00 272.00,270.00 272.00,254.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0099" type="building" color="176,164,148" fill="1" layer="1" shape="272.00,272.00 284.00,272.00 284.00,284.00 272.00,284.00 272.00,272.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0100" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,26.20 10.20,26.20 10.20,10.20 26.20,10.20 26.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0101" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,44.20 10.20,44.20 10.20,28.20 26.20,28.20 26.20,44.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0102" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,62.20 10.20,62.20 10.20,46.20 26.20,46.20 26.20,62.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0103" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,80.20 10.20,80.20 10.20,64.20 26.20,64.20 26.20,80.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0104" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,98.20 10.20,98.20 10.20,82.20 26.20,82.20 26.20,98.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0105" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,116.20 10.20,116.20 10.20,100.20 26.20,100.20 26.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0106" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,134.20 10.20,134.20 10.20,118.20 26.20,118.20 26.20,134.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0107" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,136.20 26.20,149.80 12.27,149.80 10.20,147.73 10.20,136.20 26.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0108" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,26.20 28.20,10.20 44.20,10.20 44.20,26.20 28.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0109" type="building" color="176,164,148" fill="1" layer="1" shape="44.20,136.20 44.20,149.80 28.20,149.80 28.20,136.20 44.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0110" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,26.20 46.20,10.20 62.20,10.20 62.20,26.20 46.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0111" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,28.20 62.20,28.20 62.20,44.20 46.20,44.20 46.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0112" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,46.20 62.20,46.20 62.20,62.20 46.20,62.20 46.20,46.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0113" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,64.20 62.20,64.20 62.20,80.20 46.20,80.20 46.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0114" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,82.20 62.20,82.20 62.20,98.20 46.20,98.20 46.20,82.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0115" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,100.20 62.20,100.20 62.20,116.20 46.20,116.20 46.20,100.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0116" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,118.20 62.20,118.20 62.20,134.20 46.20,134.20 46.20,118.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0117" type="building" color="176,164,148" fill="1" layer="1" shape="62.20,136.20 62.20,149.80 46.20,149.80 46.20,136.20 62.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0118" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,186.20 10.20,186.20 10.20,172.27 12.27,170.20 26.20,170.20 26.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0119" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,204.20 10.20,204.20 10.20,188.20 26.20,188.20 26.20,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0120" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,222.20 10.20,222.20 10.20,206.20 26.20,206.20 26.20,222.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0121" type="building" color="176,164,148" fill="1" layer="1" shape="26.20,224.20 26.20,239.80 10.20,239.80 10.20,224.20 26.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0122" type="building" color="176,164,148" fill="1" layer="1" shape="28.20,186.20 28.20,170.20 44.20,170.20 44.20,186.20 28.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0123" type="building" color="176,164,148" fill="1" layer="1" shape="44.20,224.20 44.20,239.80 28.20,239.80 28.20,224.20 44.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0124" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,186.20 46.20,170.20 62.20,170.20 62.20,186.20 46.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0125" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,188.20 62.20,188.20 62.20,204.20 46.20,204.20 46.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0126" type="building" color="176,164,148" fill="1" layer="1" shape="46.20,206.20 62.20,206.20 62.20,222.20 46.20,222.20 46.20,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0127" type="building" color="176,164,148" fill="1" layer="1" shape="62.20,224.20 62.20,239.80 46.20,239.80 46.20,224.20 62.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0128" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,26.20 90.20,26.20 90.20,12.27 92.27,10.20 106.20,10.20 106.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0129" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,44.20 90.20,44.20 90.20,28.20 106.20,28.20 106.20,44.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0130" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,62.20 90.20,62.20 90.20,46.20 106.20,46.20 106.20,62.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0131" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,64.20 106.20,79.80 92.27,79.80 90.20,77.73 90.20,64.20 106.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0132" type="building" color="176,164,148" fill="1" layer="1" shape="108.20,26.20 108.20,10.20 124.20,10.20 124.20,26.20 108.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0133" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,64.20 124.20,79.80 108.20,79.80 108.20,64.20 124.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0134" type="building" color="176,164,148" fill="1" layer="1" shape="126.20,26.20 126.20,10.20 142.20,10.20 142.20,26.20 126.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0135" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,64.20 142.20,79.80 126.20,79.80 126.20,64.20 142.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0136" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,26.20 144.20,10.20 157.73,10.20 159.80,12.27 159.80,26.20 144.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0137" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,28.20 159.80,28.20 159.80,44.20 144.20,44.20 144.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0138" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,46.20 159.80,46.20 159.80,62.20 144.20,62.20 144.20,46.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0139" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,64.20 159.80,64.20 159.80,77.73 157.73,79.80 144.20,79.80 144.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0140" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,116.20 90.20,116.20 90.20,102.27 92.27,100.20 106.20,100.20 106.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0141" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,134.20 90.20,134.20 90.20,118.20 106.20,118.20 106.20,134.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0142" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,152.20 90.20,152.20 90.20,136.20 106.20,136.20 106.20,152.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0143" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,170.20 90.20,170.20 90.20,154.20 106.20,154.20 106.20,170.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0144" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,188.20 90.20,188.20 90.20,172.20 106.20,172.20 106.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0145" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,206.20 90.20,206.20 90.20,190.20 106.20,190.20 106.20,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0146" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,224.20 90.20,224.20 90.20,208.20 106.20,208.20 106.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0147" type="building" color="176,164,148" fill="1" layer="1" shape="106.20,226.20 106.20,239.80 92.27,239.80 90.20,237.73 90.20,226.20 106.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0148" type="building" color="176,164,148" fill="1" layer="1" shape="108.20,116.20 108.20,100.20 124.20,100.20 124.20,116.20 108.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0149" type="building" color="176,164,148" fill="1" layer="1" shape="124.20,226.20 124.20,239.80 108.20,239.80 108.20,226.20 124.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0150" type="building" color="176,164,148" fill="1" layer="1" shape="126.20,116.20 126.20,100.20 142.20,100.20 142.20,116.20 126.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0151" type="building" color="176,164,148" fill="1" layer="1" shape="142.20,226.20 142.20,239.80 126.20,239.80 126.20,226.20 142.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0152" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,116.20 144.20,100.20 157.73,100.20 159.80,102.27 159.80,116.20 144.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0153" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,118.20 159.80,118.20 159.80,134.20 144.20,134.20 144.20,118.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0154" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,136.20 159.80,136.20 159.80,152.20 144.20,152.20 144.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0155" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,154.20 159.80,154.20 159.80,170.20 144.20,170.20 144.20,154.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0156" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,172.20 159.80,172.20 159.80,188.20 144.20,188.20 144.20,172.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0157" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,190.20 159.80,190.20 159.80,206.20 144.20,206.20 144.20,190.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0158" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,208.20 159.80,208.20 159.80,224.20 144.20,224.20 144.20,208.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0159" type="building" color="176,164,148" fill="1" layer="1" shape="144.20,226.20 159.80,226.20 159.80,237.73 157.73,239.80 144.20,239.80 144.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0160" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,26.20 180.20,26.20 180.20,12.27 182.27,10.20 196.20,10.20 196.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0161" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,44.20 180.20,44.20 180.20,28.20 196.20,28.20 196.20,44.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0162" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,62.20 180.20,62.20 180.20,46.20 196.20,46.20 196.20,62.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0163" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,64.20 196.20,79.80 182.27,79.80 180.20,77.73 180.20,64.20 196.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0164" type="building" color="176,164,148" fill="1" layer="1" shape="198.20,26.20 198.20,10.20 214.20,10.20 214.20,26.20 198.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0165" type="building" color="176,164,148" fill="1" layer="1" shape="214.20,64.20 214.20,79.80 198.20,79.80 198.20,64.20 214.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0166" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,26.20 216.20,10.20 232.20,10.20 232.20,26.20 216.20,26.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0167" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,28.20 232.20,28.20 232.20,44.20 216.20,44.20 216.20,28.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0168" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,46.20 232.20,46.20 232.20,62.20 216.20,62.20 216.20,46.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0169" type="building" color="176,164,148" fill="1" layer="1" shape="232.20,64.20 232.20,79.80 216.20,79.80 216.20,64.20 232.20,64.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0170" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,116.20 180.20,116.20 180.20,102.27 182.27,100.20 196.20,100.20 196.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0171" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,134.20 180.20,134.20 180.20,118.20 196.20,118.20 196.20,134.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.00"/>
    </poly>
    <poly id="building_0172" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,136.20 196.20,149.80 182.27,149.80 180.20,147.73 180.20,136.20 196.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0173" type="building" color="176,164,148" fill="1" layer="1" shape="198.20,116.20 198.20,100.20 214.20,100.20 214.20,116.20 198.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0174" type="building" color="176,164,148" fill="1" layer="1" shape="214.20,136.20 214.20,149.80 198.20,149.80 198.20,136.20 214.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0175" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,116.20 216.20,100.20 232.20,100.20 232.20,116.20 216.20,116.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0176" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,118.20 232.20,118.20 232.20,134.20 216.20,134.20 216.20,118.20">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="building_0177" type="building" color="176,164,148" fill="1" layer="1" shape="232.20,136.20 232.20,149.80 216.20,149.80 216.20,136.20 232.20,136.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0178" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,186.20 180.20,186.20 180.20,172.27 182.27,170.20 196.20,170.20 196.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0179" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,204.20 180.20,204.20 180.20,188.20 196.20,188.20 196.20,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0180" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,222.20 180.20,222.20 180.20,206.20 196.20,206.20 196.20,222.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0181" type="building" color="176,164,148" fill="1" layer="1" shape="196.20,224.20 196.20,239.80 182.27,239.80 180.20,237.73 180.20,224.20 196.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0182" type="building" color="176,164,148" fill="1" layer="1" shape="198.20,186.20 198.20,170.20 214.20,170.20 214.20,186.20 198.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0183" type="building" color="176,164,148" fill="1" layer="1" shape="214.20,224.20 214.20,239.80 198.20,239.80 198.20,224.20 214.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0184" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,186.20 216.20,170.20 232.20,170.20 232.20,186.20 216.20,186.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0185" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,188.20 232.20,188.20 232.20,204.20 216.20,204.20 216.20,188.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0186" type="building" color="176,164,148" fill="1" layer="1" shape="216.20,206.20 232.20,206.20 232.20,222.20 216.20,222.20 216.20,206.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0187" type="building" color="176,164,148" fill="1" layer="1" shape="232.20,224.20 232.20,239.80 216.20,239.80 216.20,224.20 232.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="traffic_light_pole_0000" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="69.47,-6.05 69.47,-5.70 69.12,-5.70 69.12,-6.05 69.47,-6.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0001" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="74.30,10.53 74.30,10.88 73.95,10.88 73.95,10.53 74.30,10.53">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0002" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="90.88,5.70 90.88,6.05 90.53,6.05 90.53,5.70 90.88,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0003" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="176.05,149.12 176.05,149.48 175.70,149.48 175.70,149.12 176.05,149.12">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0004" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="164.30,170.52 164.30,170.88 163.95,170.88 163.95,170.52 164.30,170.52">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0005" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="180.88,165.70 180.88,166.05 180.52,166.05 180.52,165.70 180.88,165.70">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="tree_0000" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,10.70 6.41,10.91 6.20,11.00 5.99,10.91 5.90,10.70 5.99,10.49 6.20,10.40 6.41,10.49 6.50,10.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0001" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,21.70 6.41,21.91 6.20,22.00 5.99,21.91 5.90,21.70 5.99,21.49 6.20,21.40 6.41,21.49 6.50,21.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0002" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,32.70 6.41,32.91 6.20,33.00 5.99,32.91 5.90,32.70 5.99,32.49 6.20,32.40 6.41,32.49 6.50,32.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0003" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,43.70 6.41,43.91 6.20,44.00 5.99,43.91 5.90,43.70 5.99,43.49 6.20,43.40 6.41,43.49 6.50,43.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0004" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,54.70 6.41,54.91 6.20,55.00 5.99,54.91 5.90,54.70 5.99,54.49 6.20,54.40 6.41,54.49 6.50,54.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0005" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,65.70 6.41,65.91 6.20,66.00 5.99,65.91 5.90,65.70 5.99,65.49 6.20,65.40 6.41,65.49 6.50,65.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0006" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,76.70 6.41,76.91 6.20,77.00 5.99,76.91 5.90,76.70 5.99,76.49 6.20,76.40 6.41,76.49 6.50,76.70">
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
    <poly id="tree_0007" type="tree" color="46,125,50" fill="1" layer="3" shape="11.00,-6.20 10.91,-5.99 10.70,-5.90 10.49,-5.99 10.40,-6.20 10.49,-6.41 10.70,-6.50 10.91,-6.41 11.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0008" type="tree" color="46,125,50" fill="1" layer="3" shape="22.00,-6.20 21.91,-5.99 21.70,-5.90 21.49,-5.99 21.40,-6.20 21.49,-6.41 21.70,-6.50 21.91,-6.41 22.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0009" type="tree" color="46,125,50" fill="1" layer="3" shape="33.00,-6.20 32.91,-5.99 32.70,-5.90 32.49,-5.99 32.40,-6.20 32.49,-6.41 32.70,-6.50 32.91,-6.41 33.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0010" type="tree" color="46,125,50" fill="1" layer="3" shape="44.00,-6.20 43.91,-5.99 43.70,-5.90 43.49,-5.99 43.40,-6.20 43.49,-6.41 43.70,-6.50 43.91,-6.41 44.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0011" type="tree" color="46,125,50" fill="1" layer="3" shape="55.00,-6.20 54.91,-5.99 54.70,-5.90 54.49,-5.99 54.40,-6.20 54.49,-6.41 54.70,-6.50 54.91,-6.41 55.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0012" type="tree" color="46,125,50" fill="1" layer="3" shape="66.00,-6.20 65.91,-5.99 65.70,-5.90 65.49,-5.99 65.40,-6.20 65.49,-6.41 65.70,-6.50 65.91,-6.41 66.00,-6.20">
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
    <poly id="tree_0013" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,82.50 -5.99,82.71 -6.20,82.80 -6.41,82.71 -6.50,82.50 -6.41,82.29 -6.20,82.20 -5.99,82.29 -5.90,82.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0014" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,71.50 -5.99,71.71 -6.20,71.80 -6.41,71.71 -6.50,71.50 -6.41,71.29 -6.20,71.20 -5.99,71.29 -5.90,71.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0015" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,60.50 -5.99,60.71 -6.20,60.80 -6.41,60.71 -6.50,60.50 -6.41,60.29 -6.20,60.20 -5.99,60.29 -5.90,60.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0016" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,49.50 -5.99,49.71 -6.20,49.80 -6.41,49.71 -6.50,49.50 -6.41,49.29 -6.20,49.20 -5.99,49.29 -5.90,49.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0017" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,38.50 -5.99,38.71 -6.20,38.80 -6.41,38.71 -6.50,38.50 -6.41,38.29 -6.20,38.20 -5.99,38.29 -5.90,38.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0018" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,27.50 -5.99,27.71 -6.20,27.80 -6.41,27.71 -6.50,27.50 -6.41,27.29 -6.20,27.20 -5.99,27.29 -5.90,27.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0019" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,16.50 -5.99,16.71 -6.20,16.80 -6.41,16.71 -6.50,16.50 -6.41,16.29 -6.20,16.20 -5.99,16.29 -5.90,16.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0005" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,77.33 -5.62,77.42 -5.70,77.45 -5.78,77.42 -5.82,77.33 -5.78,77.25 -5.70,77.21 -5.62,77.25 -5.58,77.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0006" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,45.33 -5.62,45.42 -5.70,45.45 -5.78,45.42 -5.82,45.33 -5.78,45.25 -5.70,45.21 -5.62,45.25 -5.58,45.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0007" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,13.33 -5.62,13.42 -5.70,13.45 -5.78,13.42 -5.82,13.33 -5.78,13.25 -5.70,13.21 -5.62,13.25 -5.58,13.33">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0020" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,97.50 6.41,97.71 6.20,97.80 5.99,97.71 5.90,97.50 5.99,97.29 6.20,97.20 6.41,97.29 6.50,97.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0021" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,108.50 6.41,108.71 6.20,108.80 5.99,108.71 5.90,108.50 5.99,108.29 6.20,108.20 6.41,108.29 6.50,108.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0022" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,119.50 6.41,119.71 6.20,119.80 5.99,119.71 5.90,119.50 5.99,119.29 6.20,119.20 6.41,119.29 6.50,119.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0023" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,130.50 6.41,130.71 6.20,130.80 5.99,130.71 5.90,130.50 5.99,130.29 6.20,130.20 6.41,130.29 6.50,130.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0024" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,141.50 6.41,141.71 6.20,141.80 5.99,141.71 5.90,141.50 5.99,141.29 6.20,141.20 6.41,141.29 6.50,141.50">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0008" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,102.67 5.78,102.75 5.70,102.79 5.62,102.75 5.58,102.67 5.62,102.58 5.70,102.55 5.78,102.58 5.82,102.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0009" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,134.67 5.78,134.75 5.70,134.79 5.62,134.75 5.58,134.67 5.62,134.58 5.70,134.55 5.78,134.58 5.82,134.67">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0025" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,144.30 -5.99,144.51 -6.20,144.60 -6.41,144.51 -6.50,144.30 -6.41,144.09 -6.20,144.00 -5.99,144.09 -5.90,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0026" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,133.30 -5.99,133.51 -6.20,133.60 -6.41,133.51 -6.50,133.30 -6.41,133.09 -6.20,133.00 -5.99,133.09 -5.90,133.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0027" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,122.30 -5.99,122.51 -6.20,122.60 -6.41,122.51 -6.50,122.30 -6.41,122.09 -6.20,122.00 -5.99,122.09 -5.90,122.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0028" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,111.30 -5.99,111.51 -6.20,111.60 -6.41,111.51 -6.50,111.30 -6.41,111.09 -6.20,111.00 -5.99,111.09 -5.90,111.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0029" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,100.30 -5.99,100.51 -6.20,100.60 -6.41,100.51 -6.50,100.30 -6.41,100.09 -6.20,100.00 -5.99,100.09 -5.90,100.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0010" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,139.13 -5.62,139.22 -5.70,139.25 -5.78,139.22 -5.82,139.13 -5.78,139.05 -5.70,139.01 -5.62,139.05 -5.58,139.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0011" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,107.13 -5.62,107.22 -5.70,107.25 -5.78,107.22 -5.82,107.13 -5.78,107.05 -5.70,107.01 -5.62,107.05 -5.58,107.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0030" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,175.70 6.41,175.91 6.20,176.00 5.99,175.91 5.90,175.70 5.99,175.49 6.20,175.40 6.41,175.49 6.50,175.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0031" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,186.70 6.41,186.91 6.20,187.00 5.99,186.91 5.90,186.70 5.99,186.49 6.20,186.40 6.41,186.49 6.50,186.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0032" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,197.70 6.41,197.91 6.20,198.00 5.99,197.91 5.90,197.70 5.99,197.49 6.20,197.40 6.41,197.49 6.50,197.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0033" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,208.70 6.41,208.91 6.20,209.00 5.99,208.91 5.90,208.70 5.99,208.49 6.20,208.40 6.41,208.49 6.50,208.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0034" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,219.70 6.41,219.91 6.20,220.00 5.99,219.91 5.90,219.70 5.99,219.49 6.20,219.40 6.41,219.49 6.50,219.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0035" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,230.70 6.41,230.91 6.20,231.00 5.99,230.91 5.90,230.70 5.99,230.49 6.20,230.40 6.41,230.49 6.50,230.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0036" type="tree" color="46,125,50" fill="1" layer="3" shape="6.50,241.70 6.41,241.91 6.20,242.00 5.99,241.91 5.90,241.70 5.99,241.49 6.20,241.40 6.41,241.49 6.50,241.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0012" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,180.87 5.78,180.95 5.70,180.99 5.62,180.95 5.58,180.87 5.62,180.78 5.70,180.75 5.78,180.78 5.82,180.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0013" type="pole" color="90,90,100" fill="1" layer="4" shape="5.82,212.87 5.78,212.95 5.70,212.99 5.62,212.95 5.58,212.87 5.62,212.78 5.70,212.75 5.78,212.78 5.82,212.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0037" type="tree" color="46,125,50" fill="1" layer="3" shape="16.00,153.80 15.91,154.01 15.70,154.10 15.49,154.01 15.40,153.80 15.49,153.59 15.70,153.50 15.91,153.59 16.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0038" type="tree" color="46,125,50" fill="1" layer="3" shape="27.00,153.80 26.91,154.01 26.70,154.10 26.49,154.01 26.40,153.80 26.49,153.59 26.70,153.50 26.91,153.59 27.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0039" type="tree" color="46,125,50" fill="1" layer="3" shape="38.00,153.80 37.91,154.01 37.70,154.10 37.49,154.01 37.40,153.80 37.49,153.59 37.70,153.50 37.91,153.59 38.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0040" type="tree" color="46,125,50" fill="1" layer="3" shape="49.00,153.80 48.91,154.01 48.70,154.10 48.49,154.01 48.40,153.80 48.49,153.59 48.70,153.50 48.91,153.59 49.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0041" type="tree" color="46,125,50" fill="1" layer="3" shape="60.00,153.80 59.91,154.01 59.70,154.10 59.49,154.01 59.40,153.80 59.49,153.59 59.70,153.50 59.91,153.59 60.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0014" type="pole" color="90,90,100" fill="1" layer="4" shape="20.99,154.30 20.95,154.38 20.87,154.42 20.78,154.38 20.75,154.30 20.78,154.22 20.87,154.18 20.95,154.22 20.99,154.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0015" type="pole" color="90,90,100" fill="1" layer="4" shape="52.99,154.30 52.95,154.38 52.87,154.42 52.78,154.38 52.75,154.30 52.78,154.22 52.87,154.18 52.95,154.22 52.99,154.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0042" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,239.30 -5.99,239.51 -6.20,239.60 -6.41,239.51 -6.50,239.30 -6.41,239.09 -6.20,239.00 -5.99,239.09 -5.90,239.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0043" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,228.30 -5.99,228.51 -6.20,228.60 -6.41,228.51 -6.50,228.30 -6.41,228.09 -6.20,228.00 -5.99,228.09 -5.90,228.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0044" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,217.30 -5.99,217.51 -6.20,217.60 -6.41,217.51 -6.50,217.30 -6.41,217.09 -6.20,217.00 -5.99,217.09 -5.90,217.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0045" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,206.30 -5.99,206.51 -6.20,206.60 -6.41,206.51 -6.50,206.30 -6.41,206.09 -6.20,206.00 -5.99,206.09 -5.90,206.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0046" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,195.30 -5.99,195.51 -6.20,195.60 -6.41,195.51 -6.50,195.30 -6.41,195.09 -6.20,195.00 -5.99,195.09 -5.90,195.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0047" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,184.30 -5.99,184.51 -6.20,184.60 -6.41,184.51 -6.50,184.30 -6.41,184.09 -6.20,184.00 -5.99,184.09 -5.90,184.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0048" type="tree" color="46,125,50" fill="1" layer="3" shape="-5.90,173.30 -5.99,173.51 -6.20,173.60 -6.41,173.51 -6.50,173.30 -6.41,173.09 -6.20,173.00 -5.99,173.09 -5.90,173.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0016" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,234.13 -5.62,234.22 -5.70,234.25 -5.78,234.22 -5.82,234.13 -5.78,234.05 -5.70,234.01 -5.62,234.05 -5.58,234.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0017" type="pole" color="90,90,100" fill="1" layer="4" shape="-5.58,202.13 -5.62,202.22 -5.70,202.25 -5.78,202.22 -5.82,202.13 -5.78,202.05 -5.70,202.01 -5.62,202.05 -5.58,202.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0049" type="tree" color="46,125,50" fill="1" layer="3" shape="11.00,243.80 10.91,244.01 10.70,244.10 10.49,244.01 10.40,243.80 10.49,243.59 10.70,243.50 10.91,243.59 11.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0050" type="tree" color="46,125,50" fill="1" layer="3" shape="22.00,243.80 21.91,244.01 21.70,244.10 21.49,244.01 21.40,243.80 21.49,243.59 21.70,243.50 21.91,243.59 22.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0051" type="tree" color="46,125,50" fill="1" layer="3" shape="33.00,243.80 32.91,244.01 32.70,244.10 32.49,244.01 32.40,243.80 32.49,243.59 32.70,243.50 32.91,243.59 33.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0052" type="tree" color="46,125,50" fill="1" layer="3" shape="44.00,243.80 43.91,244.01 43.70,244.10 43.49,244.01 43.40,243.80 43.49,243.59 43.70,243.50 43.91,243.59 44.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0053" type="tree" color="46,125,50" fill="1" layer="3" shape="55.00,243.80 54.91,244.01 54.70,244.10 54.49,244.01 54.40,243.80 54.49,243.59 54.70,243.50 54.91,243.59 55.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0054" type="tree" color="46,125,50" fill="1" layer="3" shape="66.00,243.80 65.91,244.01 65.70,244.10 65.49,244.01 65.40,243.80 65.49,243.59 65.70,243.50 65.91,243.59 66.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0018" type="pole" color="90,90,100" fill="1" layer="4" shape="15.99,244.30 15.95,244.38 15.87,244.42 15.78,244.38 15.75,244.30 15.78,244.22 15.87,244.18 15.95,244.22 15.99,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0019" type="pole" color="90,90,100" fill="1" layer="4" shape="47.99,244.30 47.95,244.38 47.87,244.42 47.78,244.38 47.75,244.30 47.78,244.22 47.87,244.18 47.95,244.22 47.99,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0055" type="tree" color="46,125,50" fill="1" layer="3" shape="64.60,6.20 64.51,6.41 64.30,6.50 64.09,6.41 64.00,6.20 64.09,5.99 64.30,5.90 64.51,5.99 64.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0056" type="tree" color="46,125,50" fill="1" layer="3" shape="53.60,6.20 53.51,6.41 53.30,6.50 53.09,6.41 53.00,6.20 53.09,5.99 53.30,5.90 53.51,5.99 53.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0057" type="tree" color="46,125,50" fill="1" layer="3" shape="42.60,6.20 42.51,6.41 42.30,6.50 42.09,6.41 42.00,6.20 42.09,5.99 42.30,5.90 42.51,5.99 42.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0058" type="tree" color="46,125,50" fill="1" layer="3" shape="31.60,6.20 31.51,6.41 31.30,6.50 31.09,6.41 31.00,6.20 31.09,5.99 31.30,5.90 31.51,5.99 31.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0059" type="tree" color="46,125,50" fill="1" layer="3" shape="20.60,6.20 20.51,6.41 20.30,6.50 20.09,6.41 20.00,6.20 20.09,5.99 20.30,5.90 20.51,5.99 20.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0060" type="tree" color="46,125,50" fill="1" layer="3" shape="9.60,6.20 9.51,6.41 9.30,6.50 9.09,6.41 9.00,6.20 9.09,5.99 9.30,5.90 9.51,5.99 9.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0020" type="pole" color="90,90,100" fill="1" layer="4" shape="59.25,5.70 59.22,5.78 59.13,5.82 59.05,5.78 59.01,5.70 59.05,5.62 59.13,5.58 59.22,5.62 59.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0021" type="pole" color="90,90,100" fill="1" layer="4" shape="27.25,5.70 27.22,5.78 27.13,5.82 27.05,5.78 27.01,5.70 27.05,5.62 27.13,5.58 27.22,5.62 27.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0061" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,15.70 86.41,15.91 86.20,16.00 85.99,15.91 85.90,15.70 85.99,15.49 86.20,15.40 86.41,15.49 86.50,15.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0062" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,26.70 86.41,26.91 86.20,27.00 85.99,26.91 85.90,26.70 85.99,26.49 86.20,26.40 86.41,26.49 86.50,26.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0063" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,37.70 86.41,37.91 86.20,38.00 85.99,37.91 85.90,37.70 85.99,37.49 86.20,37.40 86.41,37.49 86.50,37.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0064" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,48.70 86.41,48.91 86.20,49.00 85.99,48.91 85.90,48.70 85.99,48.49 86.20,48.40 86.41,48.49 86.50,48.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0065" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,59.70 86.41,59.91 86.20,60.00 85.99,59.91 85.90,59.70 85.99,59.49 86.20,59.40 86.41,59.49 86.50,59.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0066" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,70.70 86.41,70.91 86.20,71.00 85.99,70.91 85.90,70.70 85.99,70.49 86.20,70.40 86.41,70.49 86.50,70.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0022" type="pole" color="90,90,100" fill="1" layer="4" shape="85.82,20.87 85.78,20.95 85.70,20.99 85.62,20.95 85.58,20.87 85.62,20.78 85.70,20.75 85.78,20.78 85.82,20.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0023" type="pole" color="90,90,100" fill="1" layer="4" shape="85.82,52.87 85.78,52.95 85.70,52.99 85.62,52.95 85.58,52.87 85.62,52.78 85.70,52.75 85.78,52.78 85.82,52.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0067" type="tree" color="46,125,50" fill="1" layer="3" shape="96.00,-6.20 95.91,-5.99 95.70,-5.90 95.49,-5.99 95.40,-6.20 95.49,-6.41 95.70,-6.50 95.91,-6.41 96.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0068" type="tree" color="46,125,50" fill="1" layer="3" shape="107.00,-6.20 106.91,-5.99 106.70,-5.90 106.49,-5.99 106.40,-6.20 106.49,-6.41 106.70,-6.50 106.91,-6.41 107.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0069" type="tree" color="46,125,50" fill="1" layer="3" shape="118.00,-6.20 117.91,-5.99 117.70,-5.90 117.49,-5.99 117.40,-6.20 117.49,-6.41 117.70,-6.50 117.91,-6.41 118.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0070" type="tree" color="46,125,50" fill="1" layer="3" shape="129.00,-6.20 128.91,-5.99 128.70,-5.90 128.49,-5.99 128.40,-6.20 128.49,-6.41 128.70,-6.50 128.91,-6.41 129.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0071" type="tree" color="46,125,50" fill="1" layer="3" shape="140.00,-6.20 139.91,-5.99 139.70,-5.90 139.49,-5.99 139.40,-6.20 139.49,-6.41 139.70,-6.50 139.91,-6.41 140.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0072" type="tree" color="46,125,50" fill="1" layer="3" shape="151.00,-6.20 150.91,-5.99 150.70,-5.90 150.49,-5.99 150.40,-6.20 150.49,-6.41 150.70,-6.50 150.91,-6.41 151.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0024" type="pole" color="90,90,100" fill="1" layer="4" shape="100.99,-5.70 100.95,-5.62 100.87,-5.58 100.78,-5.62 100.75,-5.70 100.78,-5.78 100.87,-5.82 100.95,-5.78 100.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0025" type="pole" color="90,90,100" fill="1" layer="4" shape="132.99,-5.70 132.95,-5.62 132.87,-5.58 132.78,-5.62 132.75,-5.70 132.78,-5.78 132.87,-5.82 132.95,-5.78 132.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0073" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,74.30 74.01,74.51 73.80,74.60 73.59,74.51 73.50,74.30 73.59,74.09 73.80,74.00 74.01,74.09 74.10,74.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0074" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,63.30 74.01,63.51 73.80,63.60 73.59,63.51 73.50,63.30 73.59,63.09 73.80,63.00 74.01,63.09 74.10,63.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0075" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,52.30 74.01,52.51 73.80,52.60 73.59,52.51 73.50,52.30 73.59,52.09 73.80,52.00 74.01,52.09 74.10,52.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0076" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,41.30 74.01,41.51 73.80,41.60 73.59,41.51 73.50,41.30 73.59,41.09 73.80,41.00 74.01,41.09 74.10,41.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0077" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,30.30 74.01,30.51 73.80,30.60 73.59,30.51 73.50,30.30 73.59,30.09 73.80,30.00 74.01,30.09 74.10,30.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0078" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,19.30 74.01,19.51 73.80,19.60 73.59,19.51 73.50,19.30 73.59,19.09 73.80,19.00 74.01,19.09 74.10,19.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0026" type="pole" color="90,90,100" fill="1" layer="4" shape="74.42,69.13 74.38,69.22 74.30,69.25 74.22,69.22 74.18,69.13 74.22,69.05 74.30,69.01 74.38,69.05 74.42,69.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0027" type="pole" color="90,90,100" fill="1" layer="4" shape="74.42,37.13 74.38,37.22 74.30,37.25 74.22,37.22 74.18,37.13 74.22,37.05 74.30,37.01 74.38,37.05 74.42,37.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0079" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,105.70 86.41,105.91 86.20,106.00 85.99,105.91 85.90,105.70 85.99,105.49 86.20,105.40 86.41,105.49 86.50,105.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0080" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,116.70 86.41,116.91 86.20,117.00 85.99,116.91 85.90,116.70 85.99,116.49 86.20,116.40 86.41,116.49 86.50,116.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0081" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,127.70 86.41,127.91 86.20,128.00 85.99,127.91 85.90,127.70 85.99,127.49 86.20,127.40 86.41,127.49 86.50,127.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0082" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,138.70 86.41,138.91 86.20,139.00 85.99,138.91 85.90,138.70 85.99,138.49 86.20,138.40 86.41,138.49 86.50,138.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0028" type="pole" color="90,90,100" fill="1" layer="4" shape="85.82,110.87 85.78,110.95 85.70,110.99 85.62,110.95 85.58,110.87 85.62,110.78 85.70,110.75 85.78,110.78 85.82,110.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0029" type="pole" color="90,90,100" fill="1" layer="4" shape="85.82,142.87 85.78,142.95 85.70,142.99 85.62,142.95 85.58,142.87 85.62,142.78 85.70,142.75 85.78,142.78 85.82,142.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0083" type="tree" color="46,125,50" fill="1" layer="3" shape="96.00,83.80 95.91,84.01 95.70,84.10 95.49,84.01 95.40,83.80 95.49,83.59 95.70,83.50 95.91,83.59 96.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0084" type="tree" color="46,125,50" fill="1" layer="3" shape="107.00,83.80 106.91,84.01 106.70,84.10 106.49,84.01 106.40,83.80 106.49,83.59 106.70,83.50 106.91,83.59 107.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0085" type="tree" color="46,125,50" fill="1" layer="3" shape="118.00,83.80 117.91,84.01 117.70,84.10 117.49,84.01 117.40,83.80 117.49,83.59 117.70,83.50 117.91,83.59 118.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0086" type="tree" color="46,125,50" fill="1" layer="3" shape="129.00,83.80 128.91,84.01 128.70,84.10 128.49,84.01 128.40,83.80 128.49,83.59 128.70,83.50 128.91,83.59 129.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0087" type="tree" color="46,125,50" fill="1" layer="3" shape="140.00,83.80 139.91,84.01 139.70,84.10 139.49,84.01 139.40,83.80 139.49,83.59 139.70,83.50 139.91,83.59 140.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0088" type="tree" color="46,125,50" fill="1" layer="3" shape="151.00,83.80 150.91,84.01 150.70,84.10 150.49,84.01 150.40,83.80 150.49,83.59 150.70,83.50 150.91,83.59 151.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0030" type="pole" color="90,90,100" fill="1" layer="4" shape="100.99,84.30 100.95,84.38 100.87,84.42 100.78,84.38 100.75,84.30 100.78,84.22 100.87,84.18 100.95,84.22 100.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0031" type="pole" color="90,90,100" fill="1" layer="4" shape="132.99,84.30 132.95,84.38 132.87,84.42 132.78,84.38 132.75,84.30 132.78,84.22 132.87,84.18 132.95,84.22 132.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0089" type="tree" color="46,125,50" fill="1" layer="3" shape="64.60,166.20 64.51,166.41 64.30,166.50 64.09,166.41 64.00,166.20 64.09,165.99 64.30,165.90 64.51,165.99 64.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0090" type="tree" color="46,125,50" fill="1" layer="3" shape="53.60,166.20 53.51,166.41 53.30,166.50 53.09,166.41 53.00,166.20 53.09,165.99 53.30,165.90 53.51,165.99 53.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0091" type="tree" color="46,125,50" fill="1" layer="3" shape="42.60,166.20 42.51,166.41 42.30,166.50 42.09,166.41 42.00,166.20 42.09,165.99 42.30,165.90 42.51,165.99 42.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0092" type="tree" color="46,125,50" fill="1" layer="3" shape="31.60,166.20 31.51,166.41 31.30,166.50 31.09,166.41 31.00,166.20 31.09,165.99 31.30,165.90 31.51,165.99 31.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0093" type="tree" color="46,125,50" fill="1" layer="3" shape="20.60,166.20 20.51,166.41 20.30,166.50 20.09,166.41 20.00,166.20 20.09,165.99 20.30,165.90 20.51,165.99 20.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0032" type="pole" color="90,90,100" fill="1" layer="4" shape="59.25,165.70 59.22,165.78 59.13,165.82 59.05,165.78 59.01,165.70 59.05,165.62 59.13,165.58 59.22,165.62 59.25,165.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0033" type="pole" color="90,90,100" fill="1" layer="4" shape="27.25,165.70 27.22,165.78 27.13,165.82 27.05,165.78 27.01,165.70 27.05,165.62 27.13,165.58 27.22,165.62 27.25,165.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0094" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,144.30 74.01,144.51 73.80,144.60 73.59,144.51 73.50,144.30 73.59,144.09 73.80,144.00 74.01,144.09 74.10,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0095" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,133.30 74.01,133.51 73.80,133.60 73.59,133.51 73.50,133.30 73.59,133.09 73.80,133.00 74.01,133.09 74.10,133.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0096" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,122.30 74.01,122.51 73.80,122.60 73.59,122.51 73.50,122.30 73.59,122.09 73.80,122.00 74.01,122.09 74.10,122.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0097" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,111.30 74.01,111.51 73.80,111.60 73.59,111.51 73.50,111.30 73.59,111.09 73.80,111.00 74.01,111.09 74.10,111.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0034" type="pole" color="90,90,100" fill="1" layer="4" shape="74.42,139.13 74.38,139.22 74.30,139.25 74.22,139.22 74.18,139.13 74.22,139.05 74.30,139.01 74.38,139.05 74.42,139.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0035" type="pole" color="90,90,100" fill="1" layer="4" shape="74.42,107.13 74.38,107.22 74.30,107.25 74.22,107.22 74.18,107.13 74.22,107.05 74.30,107.01 74.38,107.05 74.42,107.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0098" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,175.70 86.41,175.91 86.20,176.00 85.99,175.91 85.90,175.70 85.99,175.49 86.20,175.40 86.41,175.49 86.50,175.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0099" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,186.70 86.41,186.91 86.20,187.00 85.99,186.91 85.90,186.70 85.99,186.49 86.20,186.40 86.41,186.49 86.50,186.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0100" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,197.70 86.41,197.91 86.20,198.00 85.99,197.91 85.90,197.70 85.99,197.49 86.20,197.40 86.41,197.49 86.50,197.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0101" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,208.70 86.41,208.91 86.20,209.00 85.99,208.91 85.90,208.70 85.99,208.49 86.20,208.40 86.41,208.49 86.50,208.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0102" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,219.70 86.41,219.91 86.20,220.00 85.99,219.91 85.90,219.70 85.99,219.49 86.20,219.40 86.41,219.49 86.50,219.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0103" type="tree" color="46,125,50" fill="1" layer="3" shape="86.50,230.70 86.41,230.91 86.20,231.00 85.99,230.91 85.90,230.70 85.99,230.49 86.20,230.40 86.41,230.49 86.50,230.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0036" type="pole" color="90,90,100" fill="1" layer="4" shape="85.82,180.87 85.78,180.95 85.70,180.99 85.62,180.95 85.58,180.87 85.62,180.78 85.70,180.75 85.78,180.78 85.82,180.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0037" type="pole" color="90,90,100" fill="1" layer="4" shape="85.82,212.87 85.78,212.95 85.70,212.99 85.62,212.95 85.58,212.87 85.62,212.78 85.70,212.75 85.78,212.78 85.82,212.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0104" type="tree" color="46,125,50" fill="1" layer="3" shape="64.60,256.20 64.51,256.41 64.30,256.50 64.09,256.41 64.00,256.20 64.09,255.99 64.30,255.90 64.51,255.99 64.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0105" type="tree" color="46,125,50" fill="1" layer="3" shape="53.60,256.20 53.51,256.41 53.30,256.50 53.09,256.41 53.00,256.20 53.09,255.99 53.30,255.90 53.51,255.99 53.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0106" type="tree" color="46,125,50" fill="1" layer="3" shape="42.60,256.20 42.51,256.41 42.30,256.50 42.09,256.41 42.00,256.20 42.09,255.99 42.30,255.90 42.51,255.99 42.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0107" type="tree" color="46,125,50" fill="1" layer="3" shape="31.60,256.20 31.51,256.41 31.30,256.50 31.09,256.41 31.00,256.20 31.09,255.99 31.30,255.90 31.51,255.99 31.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0108" type="tree" color="46,125,50" fill="1" layer="3" shape="20.60,256.20 20.51,256.41 20.30,256.50 20.09,256.41 20.00,256.20 20.09,255.99 20.30,255.90 20.51,255.99 20.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0109" type="tree" color="46,125,50" fill="1" layer="3" shape="9.60,256.20 9.51,256.41 9.30,256.50 9.09,256.41 9.00,256.20 9.09,255.99 9.30,255.90 9.51,255.99 9.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0038" type="pole" color="90,90,100" fill="1" layer="4" shape="59.25,255.70 59.22,255.78 59.13,255.82 59.05,255.78 59.01,255.70 59.05,255.62 59.13,255.58 59.22,255.62 59.25,255.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0039" type="pole" color="90,90,100" fill="1" layer="4" shape="27.25,255.70 27.22,255.78 27.13,255.82 27.05,255.78 27.01,255.70 27.05,255.62 27.13,255.58 27.22,255.62 27.25,255.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0110" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,234.30 74.01,234.51 73.80,234.60 73.59,234.51 73.50,234.30 73.59,234.09 73.80,234.00 74.01,234.09 74.10,234.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0111" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,223.30 74.01,223.51 73.80,223.60 73.59,223.51 73.50,223.30 73.59,223.09 73.80,223.00 74.01,223.09 74.10,223.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0112" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,212.30 74.01,212.51 73.80,212.60 73.59,212.51 73.50,212.30 73.59,212.09 73.80,212.00 74.01,212.09 74.10,212.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0113" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,201.30 74.01,201.51 73.80,201.60 73.59,201.51 73.50,201.30 73.59,201.09 73.80,201.00 74.01,201.09 74.10,201.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0114" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,190.30 74.01,190.51 73.80,190.60 73.59,190.51 73.50,190.30 73.59,190.09 73.80,190.00 74.01,190.09 74.10,190.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0115" type="tree" color="46,125,50" fill="1" layer="3" shape="74.10,179.30 74.01,179.51 73.80,179.60 73.59,179.51 73.50,179.30 73.59,179.09 73.80,179.00 74.01,179.09 74.10,179.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0040" type="pole" color="90,90,100" fill="1" layer="4" shape="74.42,229.13 74.38,229.22 74.30,229.25 74.22,229.22 74.18,229.13 74.22,229.05 74.30,229.01 74.38,229.05 74.42,229.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0041" type="pole" color="90,90,100" fill="1" layer="4" shape="74.42,197.13 74.38,197.22 74.30,197.25 74.22,197.22 74.18,197.13 74.22,197.05 74.30,197.01 74.38,197.05 74.42,197.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0116" type="tree" color="46,125,50" fill="1" layer="3" shape="96.00,243.80 95.91,244.01 95.70,244.10 95.49,244.01 95.40,243.80 95.49,243.59 95.70,243.50 95.91,243.59 96.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0117" type="tree" color="46,125,50" fill="1" layer="3" shape="107.00,243.80 106.91,244.01 106.70,244.10 106.49,244.01 106.40,243.80 106.49,243.59 106.70,243.50 106.91,243.59 107.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0118" type="tree" color="46,125,50" fill="1" layer="3" shape="118.00,243.80 117.91,244.01 117.70,244.10 117.49,244.01 117.40,243.80 117.49,243.59 117.70,243.50 117.91,243.59 118.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0119" type="tree" color="46,125,50" fill="1" layer="3" shape="129.00,243.80 128.91,244.01 128.70,244.10 128.49,244.01 128.40,243.80 128.49,243.59 128.70,243.50 128.91,243.59 129.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0120" type="tree" color="46,125,50" fill="1" layer="3" shape="140.00,243.80 139.91,244.01 139.70,244.10 139.49,244.01 139.40,243.80 139.49,243.59 139.70,243.50 139.91,243.59 140.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0121" type="tree" color="46,125,50" fill="1" layer="3" shape="151.00,243.80 150.91,244.01 150.70,244.10 150.49,244.01 150.40,243.80 150.49,243.59 150.70,243.50 150.91,243.59 151.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0042" type="pole" color="90,90,100" fill="1" layer="4" shape="100.99,244.30 100.95,244.38 100.87,244.42 100.78,244.38 100.75,244.30 100.78,244.22 100.87,244.18 100.95,244.22 100.99,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0043" type="pole" color="90,90,100" fill="1" layer="4" shape="132.99,244.30 132.95,244.38 132.87,244.42 132.78,244.38 132.75,244.30 132.78,244.22 132.87,244.18 132.95,244.22 132.99,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0122" type="tree" color="46,125,50" fill="1" layer="3" shape="154.60,6.20 154.51,6.41 154.30,6.50 154.09,6.41 154.00,6.20 154.09,5.99 154.30,5.90 154.51,5.99 154.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0123" type="tree" color="46,125,50" fill="1" layer="3" shape="143.60,6.20 143.51,6.41 143.30,6.50 143.09,6.41 143.00,6.20 143.09,5.99 143.30,5.90 143.51,5.99 143.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0124" type="tree" color="46,125,50" fill="1" layer="3" shape="132.60,6.20 132.51,6.41 132.30,6.50 132.09,6.41 132.00,6.20 132.09,5.99 132.30,5.90 132.51,5.99 132.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0125" type="tree" color="46,125,50" fill="1" layer="3" shape="121.60,6.20 121.51,6.41 121.30,6.50 121.09,6.41 121.00,6.20 121.09,5.99 121.30,5.90 121.51,5.99 121.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0126" type="tree" color="46,125,50" fill="1" layer="3" shape="110.60,6.20 110.51,6.41 110.30,6.50 110.09,6.41 110.00,6.20 110.09,5.99 110.30,5.90 110.51,5.99 110.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0127" type="tree" color="46,125,50" fill="1" layer="3" shape="99.60,6.20 99.51,6.41 99.30,6.50 99.09,6.41 99.00,6.20 99.09,5.99 99.30,5.90 99.51,5.99 99.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0044" type="pole" color="90,90,100" fill="1" layer="4" shape="149.25,5.70 149.22,5.78 149.13,5.82 149.05,5.78 149.01,5.70 149.05,5.62 149.13,5.58 149.22,5.62 149.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0045" type="pole" color="90,90,100" fill="1" layer="4" shape="117.25,5.70 117.22,5.78 117.13,5.82 117.05,5.78 117.01,5.70 117.05,5.62 117.13,5.58 117.22,5.62 117.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0128" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,15.70 176.41,15.91 176.20,16.00 175.99,15.91 175.90,15.70 175.99,15.49 176.20,15.40 176.41,15.49 176.50,15.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0129" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,26.70 176.41,26.91 176.20,27.00 175.99,26.91 175.90,26.70 175.99,26.49 176.20,26.40 176.41,26.49 176.50,26.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0130" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,37.70 176.41,37.91 176.20,38.00 175.99,37.91 175.90,37.70 175.99,37.49 176.20,37.40 176.41,37.49 176.50,37.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0131" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,48.70 176.41,48.91 176.20,49.00 175.99,48.91 175.90,48.70 175.99,48.49 176.20,48.40 176.41,48.49 176.50,48.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0132" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,59.70 176.41,59.91 176.20,60.00 175.99,59.91 175.90,59.70 175.99,59.49 176.20,59.40 176.41,59.49 176.50,59.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0133" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,70.70 176.41,70.91 176.20,71.00 175.99,70.91 175.90,70.70 175.99,70.49 176.20,70.40 176.41,70.49 176.50,70.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0046" type="pole" color="90,90,100" fill="1" layer="4" shape="175.82,20.87 175.78,20.95 175.70,20.99 175.62,20.95 175.58,20.87 175.62,20.78 175.70,20.75 175.78,20.78 175.82,20.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0047" type="pole" color="90,90,100" fill="1" layer="4" shape="175.82,52.87 175.78,52.95 175.70,52.99 175.62,52.95 175.58,52.87 175.62,52.78 175.70,52.75 175.78,52.78 175.82,52.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0134" type="tree" color="46,125,50" fill="1" layer="3" shape="186.00,-6.20 185.91,-5.99 185.70,-5.90 185.49,-5.99 185.40,-6.20 185.49,-6.41 185.70,-6.50 185.91,-6.41 186.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0135" type="tree" color="46,125,50" fill="1" layer="3" shape="197.00,-6.20 196.91,-5.99 196.70,-5.90 196.49,-5.99 196.40,-6.20 196.49,-6.41 196.70,-6.50 196.91,-6.41 197.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0136" type="tree" color="46,125,50" fill="1" layer="3" shape="208.00,-6.20 207.91,-5.99 207.70,-5.90 207.49,-5.99 207.40,-6.20 207.49,-6.41 207.70,-6.50 207.91,-6.41 208.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0137" type="tree" color="46,125,50" fill="1" layer="3" shape="219.00,-6.20 218.91,-5.99 218.70,-5.90 218.49,-5.99 218.40,-6.20 218.49,-6.41 218.70,-6.50 218.91,-6.41 219.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0138" type="tree" color="46,125,50" fill="1" layer="3" shape="230.00,-6.20 229.91,-5.99 229.70,-5.90 229.49,-5.99 229.40,-6.20 229.49,-6.41 229.70,-6.50 229.91,-6.41 230.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0139" type="tree" color="46,125,50" fill="1" layer="3" shape="241.00,-6.20 240.91,-5.99 240.70,-5.90 240.49,-5.99 240.40,-6.20 240.49,-6.41 240.70,-6.50 240.91,-6.41 241.00,-6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0048" type="pole" color="90,90,100" fill="1" layer="4" shape="190.99,-5.70 190.95,-5.62 190.87,-5.58 190.78,-5.62 190.75,-5.70 190.78,-5.78 190.87,-5.82 190.95,-5.78 190.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0049" type="pole" color="90,90,100" fill="1" layer="4" shape="222.99,-5.70 222.95,-5.62 222.87,-5.58 222.78,-5.62 222.75,-5.70 222.78,-5.78 222.87,-5.82 222.95,-5.78 222.99,-5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0140" type="tree" color="46,125,50" fill="1" layer="3" shape="154.60,96.20 154.51,96.41 154.30,96.50 154.09,96.41 154.00,96.20 154.09,95.99 154.30,95.90 154.51,95.99 154.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0141" type="tree" color="46,125,50" fill="1" layer="3" shape="143.60,96.20 143.51,96.41 143.30,96.50 143.09,96.41 143.00,96.20 143.09,95.99 143.30,95.90 143.51,95.99 143.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0142" type="tree" color="46,125,50" fill="1" layer="3" shape="132.60,96.20 132.51,96.41 132.30,96.50 132.09,96.41 132.00,96.20 132.09,95.99 132.30,95.90 132.51,95.99 132.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0143" type="tree" color="46,125,50" fill="1" layer="3" shape="121.60,96.20 121.51,96.41 121.30,96.50 121.09,96.41 121.00,96.20 121.09,95.99 121.30,95.90 121.51,95.99 121.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0144" type="tree" color="46,125,50" fill="1" layer="3" shape="110.60,96.20 110.51,96.41 110.30,96.50 110.09,96.41 110.00,96.20 110.09,95.99 110.30,95.90 110.51,95.99 110.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0145" type="tree" color="46,125,50" fill="1" layer="3" shape="99.60,96.20 99.51,96.41 99.30,96.50 99.09,96.41 99.00,96.20 99.09,95.99 99.30,95.90 99.51,95.99 99.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0050" type="pole" color="90,90,100" fill="1" layer="4" shape="149.25,95.70 149.22,95.78 149.13,95.82 149.05,95.78 149.01,95.70 149.05,95.62 149.13,95.58 149.22,95.62 149.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0051" type="pole" color="90,90,100" fill="1" layer="4" shape="117.25,95.70 117.22,95.78 117.13,95.82 117.05,95.78 117.01,95.70 117.05,95.62 117.13,95.58 117.22,95.62 117.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0146" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,74.30 164.01,74.51 163.80,74.60 163.59,74.51 163.50,74.30 163.59,74.09 163.80,74.00 164.01,74.09 164.10,74.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0147" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,63.30 164.01,63.51 163.80,63.60 163.59,63.51 163.50,63.30 163.59,63.09 163.80,63.00 164.01,63.09 164.10,63.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0148" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,52.30 164.01,52.51 163.80,52.60 163.59,52.51 163.50,52.30 163.59,52.09 163.80,52.00 164.01,52.09 164.10,52.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0149" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,41.30 164.01,41.51 163.80,41.60 163.59,41.51 163.50,41.30 163.59,41.09 163.80,41.00 164.01,41.09 164.10,41.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0150" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,30.30 164.01,30.51 163.80,30.60 163.59,30.51 163.50,30.30 163.59,30.09 163.80,30.00 164.01,30.09 164.10,30.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0151" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,19.30 164.01,19.51 163.80,19.60 163.59,19.51 163.50,19.30 163.59,19.09 163.80,19.00 164.01,19.09 164.10,19.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0052" type="pole" color="90,90,100" fill="1" layer="4" shape="164.42,69.13 164.38,69.22 164.30,69.25 164.22,69.22 164.18,69.13 164.22,69.05 164.30,69.01 164.38,69.05 164.42,69.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0053" type="pole" color="90,90,100" fill="1" layer="4" shape="164.42,37.13 164.38,37.22 164.30,37.25 164.22,37.22 164.18,37.13 164.22,37.05 164.30,37.01 164.38,37.05 164.42,37.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0152" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,105.70 176.41,105.91 176.20,106.00 175.99,105.91 175.90,105.70 175.99,105.49 176.20,105.40 176.41,105.49 176.50,105.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0153" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,116.70 176.41,116.91 176.20,117.00 175.99,116.91 175.90,116.70 175.99,116.49 176.20,116.40 176.41,116.49 176.50,116.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0154" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,127.70 176.41,127.91 176.20,128.00 175.99,127.91 175.90,127.70 175.99,127.49 176.20,127.40 176.41,127.49 176.50,127.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0155" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,138.70 176.41,138.91 176.20,139.00 175.99,138.91 175.90,138.70 175.99,138.49 176.20,138.40 176.41,138.49 176.50,138.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0054" type="pole" color="90,90,100" fill="1" layer="4" shape="175.82,110.87 175.78,110.95 175.70,110.99 175.62,110.95 175.58,110.87 175.62,110.78 175.70,110.75 175.78,110.78 175.82,110.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0055" type="pole" color="90,90,100" fill="1" layer="4" shape="175.82,142.87 175.78,142.95 175.70,142.99 175.62,142.95 175.58,142.87 175.62,142.78 175.70,142.75 175.78,142.78 175.82,142.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0156" type="tree" color="46,125,50" fill="1" layer="3" shape="186.00,83.80 185.91,84.01 185.70,84.10 185.49,84.01 185.40,83.80 185.49,83.59 185.70,83.50 185.91,83.59 186.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0157" type="tree" color="46,125,50" fill="1" layer="3" shape="197.00,83.80 196.91,84.01 196.70,84.10 196.49,84.01 196.40,83.80 196.49,83.59 196.70,83.50 196.91,83.59 197.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0158" type="tree" color="46,125,50" fill="1" layer="3" shape="208.00,83.80 207.91,84.01 207.70,84.10 207.49,84.01 207.40,83.80 207.49,83.59 207.70,83.50 207.91,83.59 208.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0159" type="tree" color="46,125,50" fill="1" layer="3" shape="219.00,83.80 218.91,84.01 218.70,84.10 218.49,84.01 218.40,83.80 218.49,83.59 218.70,83.50 218.91,83.59 219.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0160" type="tree" color="46,125,50" fill="1" layer="3" shape="230.00,83.80 229.91,84.01 229.70,84.10 229.49,84.01 229.40,83.80 229.49,83.59 229.70,83.50 229.91,83.59 230.00,83.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0056" type="pole" color="90,90,100" fill="1" layer="4" shape="190.99,84.30 190.95,84.38 190.87,84.42 190.78,84.38 190.75,84.30 190.78,84.22 190.87,84.18 190.95,84.22 190.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0057" type="pole" color="90,90,100" fill="1" layer="4" shape="222.99,84.30 222.95,84.38 222.87,84.42 222.78,84.38 222.75,84.30 222.78,84.22 222.87,84.18 222.95,84.22 222.99,84.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0161" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,144.30 164.01,144.51 163.80,144.60 163.59,144.51 163.50,144.30 163.59,144.09 163.80,144.00 164.01,144.09 164.10,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0162" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,133.30 164.01,133.51 163.80,133.60 163.59,133.51 163.50,133.30 163.59,133.09 163.80,133.00 164.01,133.09 164.10,133.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0163" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,122.30 164.01,122.51 163.80,122.60 163.59,122.51 163.50,122.30 163.59,122.09 163.80,122.00 164.01,122.09 164.10,122.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0164" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,111.30 164.01,111.51 163.80,111.60 163.59,111.51 163.50,111.30 163.59,111.09 163.80,111.00 164.01,111.09 164.10,111.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0058" type="pole" color="90,90,100" fill="1" layer="4" shape="164.42,139.13 164.38,139.22 164.30,139.25 164.22,139.22 164.18,139.13 164.22,139.05 164.30,139.01 164.38,139.05 164.42,139.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0059" type="pole" color="90,90,100" fill="1" layer="4" shape="164.42,107.13 164.38,107.22 164.30,107.25 164.22,107.22 164.18,107.13 164.22,107.05 164.30,107.01 164.38,107.05 164.42,107.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0165" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,175.70 176.41,175.91 176.20,176.00 175.99,175.91 175.90,175.70 175.99,175.49 176.20,175.40 176.41,175.49 176.50,175.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0166" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,186.70 176.41,186.91 176.20,187.00 175.99,186.91 175.90,186.70 175.99,186.49 176.20,186.40 176.41,186.49 176.50,186.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0167" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,197.70 176.41,197.91 176.20,198.00 175.99,197.91 175.90,197.70 175.99,197.49 176.20,197.40 176.41,197.49 176.50,197.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0168" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,208.70 176.41,208.91 176.20,209.00 175.99,208.91 175.90,208.70 175.99,208.49 176.20,208.40 176.41,208.49 176.50,208.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0169" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,219.70 176.41,219.91 176.20,220.00 175.99,219.91 175.90,219.70 175.99,219.49 176.20,219.40 176.41,219.49 176.50,219.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0170" type="tree" color="46,125,50" fill="1" layer="3" shape="176.50,230.70 176.41,230.91 176.20,231.00 175.99,230.91 175.90,230.70 175.99,230.49 176.20,230.40 176.41,230.49 176.50,230.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0060" type="pole" color="90,90,100" fill="1" layer="4" shape="175.82,180.87 175.78,180.95 175.70,180.99 175.62,180.95 175.58,180.87 175.62,180.78 175.70,180.75 175.78,180.78 175.82,180.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0061" type="pole" color="90,90,100" fill="1" layer="4" shape="175.82,212.87 175.78,212.95 175.70,212.99 175.62,212.95 175.58,212.87 175.62,212.78 175.70,212.75 175.78,212.78 175.82,212.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0171" type="tree" color="46,125,50" fill="1" layer="3" shape="186.00,153.80 185.91,154.01 185.70,154.10 185.49,154.01 185.40,153.80 185.49,153.59 185.70,153.50 185.91,153.59 186.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0172" type="tree" color="46,125,50" fill="1" layer="3" shape="197.00,153.80 196.91,154.01 196.70,154.10 196.49,154.01 196.40,153.80 196.49,153.59 196.70,153.50 196.91,153.59 197.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0173" type="tree" color="46,125,50" fill="1" layer="3" shape="208.00,153.80 207.91,154.01 207.70,154.10 207.49,154.01 207.40,153.80 207.49,153.59 207.70,153.50 207.91,153.59 208.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0174" type="tree" color="46,125,50" fill="1" layer="3" shape="219.00,153.80 218.91,154.01 218.70,154.10 218.49,154.01 218.40,153.80 218.49,153.59 218.70,153.50 218.91,153.59 219.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0175" type="tree" color="46,125,50" fill="1" layer="3" shape="230.00,153.80 229.91,154.01 229.70,154.10 229.49,154.01 229.40,153.80 229.49,153.59 229.70,153.50 229.91,153.59 230.00,153.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0062" type="pole" color="90,90,100" fill="1" layer="4" shape="190.99,154.30 190.95,154.38 190.87,154.42 190.78,154.38 190.75,154.30 190.78,154.22 190.87,154.18 190.95,154.22 190.99,154.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0063" type="pole" color="90,90,100" fill="1" layer="4" shape="222.99,154.30 222.95,154.38 222.87,154.42 222.78,154.38 222.75,154.30 222.78,154.22 222.87,154.18 222.95,154.22 222.99,154.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0176" type="tree" color="46,125,50" fill="1" layer="3" shape="154.60,256.20 154.51,256.41 154.30,256.50 154.09,256.41 154.00,256.20 154.09,255.99 154.30,255.90 154.51,255.99 154.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0177" type="tree" color="46,125,50" fill="1" layer="3" shape="143.60,256.20 143.51,256.41 143.30,256.50 143.09,256.41 143.00,256.20 143.09,255.99 143.30,255.90 143.51,255.99 143.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0178" type="tree" color="46,125,50" fill="1" layer="3" shape="132.60,256.20 132.51,256.41 132.30,256.50 132.09,256.41 132.00,256.20 132.09,255.99 132.30,255.90 132.51,255.99 132.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0179" type="tree" color="46,125,50" fill="1" layer="3" shape="121.60,256.20 121.51,256.41 121.30,256.50 121.09,256.41 121.00,256.20 121.09,255.99 121.30,255.90 121.51,255.99 121.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0180" type="tree" color="46,125,50" fill="1" layer="3" shape="110.60,256.20 110.51,256.41 110.30,256.50 110.09,256.41 110.00,256.20 110.09,255.99 110.30,255.90 110.51,255.99 110.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0181" type="tree" color="46,125,50" fill="1" layer="3" shape="99.60,256.20 99.51,256.41 99.30,256.50 99.09,256.41 99.00,256.20 99.09,255.99 99.30,255.90 99.51,255.99 99.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0064" type="pole" color="90,90,100" fill="1" layer="4" shape="149.25,255.70 149.22,255.78 149.13,255.82 149.05,255.78 149.01,255.70 149.05,255.62 149.13,255.58 149.22,255.62 149.25,255.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0065" type="pole" color="90,90,100" fill="1" layer="4" shape="117.25,255.70 117.22,255.78 117.13,255.82 117.05,255.78 117.01,255.70 117.05,255.62 117.13,255.58 117.22,255.62 117.25,255.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0182" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,234.30 164.01,234.51 163.80,234.60 163.59,234.51 163.50,234.30 163.59,234.09 163.80,234.00 164.01,234.09 164.10,234.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0183" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,223.30 164.01,223.51 163.80,223.60 163.59,223.51 163.50,223.30 163.59,223.09 163.80,223.00 164.01,223.09 164.10,223.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0184" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,212.30 164.01,212.51 163.80,212.60 163.59,212.51 163.50,212.30 163.59,212.09 163.80,212.00 164.01,212.09 164.10,212.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0185" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,201.30 164.01,201.51 163.80,201.60 163.59,201.51 163.50,201.30 163.59,201.09 163.80,201.00 164.01,201.09 164.10,201.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0186" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,190.30 164.01,190.51 163.80,190.60 163.59,190.51 163.50,190.30 163.59,190.09 163.80,190.00 164.01,190.09 164.10,190.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0187" type="tree" color="46,125,50" fill="1" layer="3" shape="164.10,179.30 164.01,179.51 163.80,179.60 163.59,179.51 163.50,179.30 163.59,179.09 163.80,179.00 164.01,179.09 164.10,179.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0066" type="pole" color="90,90,100" fill="1" layer="4" shape="164.42,229.13 164.38,229.22 164.30,229.25 164.22,229.22 164.18,229.13 164.22,229.05 164.30,229.01 164.38,229.05 164.42,229.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0067" type="pole" color="90,90,100" fill="1" layer="4" shape="164.42,197.13 164.38,197.22 164.30,197.25 164.22,197.22 164.18,197.13 164.22,197.05 164.30,197.01 164.38,197.05 164.42,197.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0188" type="tree" color="46,125,50" fill="1" layer="3" shape="186.00,243.80 185.91,244.01 185.70,244.10 185.49,244.01 185.40,243.80 185.49,243.59 185.70,243.50 185.91,243.59 186.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0189" type="tree" color="46,125,50" fill="1" layer="3" shape="197.00,243.80 196.91,244.01 196.70,244.10 196.49,244.01 196.40,243.80 196.49,243.59 196.70,243.50 196.91,243.59 197.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0190" type="tree" color="46,125,50" fill="1" layer="3" shape="208.00,243.80 207.91,244.01 207.70,244.10 207.49,244.01 207.40,243.80 207.49,243.59 207.70,243.50 207.91,243.59 208.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0191" type="tree" color="46,125,50" fill="1" layer="3" shape="219.00,243.80 218.91,244.01 218.70,244.10 218.49,244.01 218.40,243.80 218.49,243.59 218.70,243.50 218.91,243.59 219.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0192" type="tree" color="46,125,50" fill="1" layer="3" shape="230.00,243.80 229.91,244.01 229.70,244.10 229.49,244.01 229.40,243.80 229.49,243.59 229.70,243.50 229.91,243.59 230.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0193" type="tree" color="46,125,50" fill="1" layer="3" shape="241.00,243.80 240.91,244.01 240.70,244.10 240.49,244.01 240.40,243.80 240.49,243.59 240.70,243.50 240.91,243.59 241.00,243.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0068" type="pole" color="90,90,100" fill="1" layer="4" shape="190.99,244.30 190.95,244.38 190.87,244.42 190.78,244.38 190.75,244.30 190.78,244.22 190.87,244.18 190.95,244.22 190.99,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0069" type="pole" color="90,90,100" fill="1" layer="4" shape="222.99,244.30 222.95,244.38 222.87,244.42 222.78,244.38 222.75,244.30 222.78,244.22 222.87,244.18 222.95,244.22 222.99,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0194" type="tree" color="46,125,50" fill="1" layer="3" shape="239.60,6.20 239.51,6.41 239.30,6.50 239.09,6.41 239.00,6.20 239.09,5.99 239.30,5.90 239.51,5.99 239.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0195" type="tree" color="46,125,50" fill="1" layer="3" shape="228.60,6.20 228.51,6.41 228.30,6.50 228.09,6.41 228.00,6.20 228.09,5.99 228.30,5.90 228.51,5.99 228.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0196" type="tree" color="46,125,50" fill="1" layer="3" shape="217.60,6.20 217.51,6.41 217.30,6.50 217.09,6.41 217.00,6.20 217.09,5.99 217.30,5.90 217.51,5.99 217.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0197" type="tree" color="46,125,50" fill="1" layer="3" shape="206.60,6.20 206.51,6.41 206.30,6.50 206.09,6.41 206.00,6.20 206.09,5.99 206.30,5.90 206.51,5.99 206.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0198" type="tree" color="46,125,50" fill="1" layer="3" shape="195.60,6.20 195.51,6.41 195.30,6.50 195.09,6.41 195.00,6.20 195.09,5.99 195.30,5.90 195.51,5.99 195.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0199" type="tree" color="46,125,50" fill="1" layer="3" shape="184.60,6.20 184.51,6.41 184.30,6.50 184.09,6.41 184.00,6.20 184.09,5.99 184.30,5.90 184.51,5.99 184.60,6.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0070" type="pole" color="90,90,100" fill="1" layer="4" shape="234.25,5.70 234.22,5.78 234.13,5.82 234.05,5.78 234.01,5.70 234.05,5.62 234.13,5.58 234.22,5.62 234.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0071" type="pole" color="90,90,100" fill="1" layer="4" shape="202.25,5.70 202.22,5.78 202.13,5.82 202.05,5.78 202.01,5.70 202.05,5.62 202.13,5.58 202.22,5.62 202.25,5.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0200" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,10.70 256.41,10.91 256.20,11.00 255.99,10.91 255.90,10.70 255.99,10.49 256.20,10.40 256.41,10.49 256.50,10.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0201" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,21.70 256.41,21.91 256.20,22.00 255.99,21.91 255.90,21.70 255.99,21.49 256.20,21.40 256.41,21.49 256.50,21.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0202" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,32.70 256.41,32.91 256.20,33.00 255.99,32.91 255.90,32.70 255.99,32.49 256.20,32.40 256.41,32.49 256.50,32.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0203" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,43.70 256.41,43.91 256.20,44.00 255.99,43.91 255.90,43.70 255.99,43.49 256.20,43.40 256.41,43.49 256.50,43.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0204" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,54.70 256.41,54.91 256.20,55.00 255.99,54.91 255.90,54.70 255.99,54.49 256.20,54.40 256.41,54.49 256.50,54.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0205" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,65.70 256.41,65.91 256.20,66.00 255.99,65.91 255.90,65.70 255.99,65.49 256.20,65.40 256.41,65.49 256.50,65.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0206" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,76.70 256.41,76.91 256.20,77.00 255.99,76.91 255.90,76.70 255.99,76.49 256.20,76.40 256.41,76.49 256.50,76.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0072" type="pole" color="90,90,100" fill="1" layer="4" shape="255.82,15.87 255.78,15.95 255.70,15.99 255.62,15.95 255.58,15.87 255.62,15.78 255.70,15.75 255.78,15.78 255.82,15.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0073" type="pole" color="90,90,100" fill="1" layer="4" shape="255.82,47.87 255.78,47.95 255.70,47.99 255.62,47.95 255.58,47.87 255.62,47.78 255.70,47.75 255.78,47.78 255.82,47.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0207" type="tree" color="46,125,50" fill="1" layer="3" shape="234.60,96.20 234.51,96.41 234.30,96.50 234.09,96.41 234.00,96.20 234.09,95.99 234.30,95.90 234.51,95.99 234.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0208" type="tree" color="46,125,50" fill="1" layer="3" shape="223.60,96.20 223.51,96.41 223.30,96.50 223.09,96.41 223.00,96.20 223.09,95.99 223.30,95.90 223.51,95.99 223.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0209" type="tree" color="46,125,50" fill="1" layer="3" shape="212.60,96.20 212.51,96.41 212.30,96.50 212.09,96.41 212.00,96.20 212.09,95.99 212.30,95.90 212.51,95.99 212.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0210" type="tree" color="46,125,50" fill="1" layer="3" shape="201.60,96.20 201.51,96.41 201.30,96.50 201.09,96.41 201.00,96.20 201.09,95.99 201.30,95.90 201.51,95.99 201.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0211" type="tree" color="46,125,50" fill="1" layer="3" shape="190.60,96.20 190.51,96.41 190.30,96.50 190.09,96.41 190.00,96.20 190.09,95.99 190.30,95.90 190.51,95.99 190.60,96.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0074" type="pole" color="90,90,100" fill="1" layer="4" shape="229.25,95.70 229.22,95.78 229.13,95.82 229.05,95.78 229.01,95.70 229.05,95.62 229.13,95.58 229.22,95.62 229.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0075" type="pole" color="90,90,100" fill="1" layer="4" shape="197.25,95.70 197.22,95.78 197.13,95.82 197.05,95.78 197.01,95.70 197.05,95.62 197.13,95.58 197.22,95.62 197.25,95.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0212" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,74.30 244.01,74.51 243.80,74.60 243.59,74.51 243.50,74.30 243.59,74.09 243.80,74.00 244.01,74.09 244.10,74.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0213" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,63.30 244.01,63.51 243.80,63.60 243.59,63.51 243.50,63.30 243.59,63.09 243.80,63.00 244.01,63.09 244.10,63.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0214" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,52.30 244.01,52.51 243.80,52.60 243.59,52.51 243.50,52.30 243.59,52.09 243.80,52.00 244.01,52.09 244.10,52.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0215" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,41.30 244.01,41.51 243.80,41.60 243.59,41.51 243.50,41.30 243.59,41.09 243.80,41.00 244.01,41.09 244.10,41.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0216" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,30.30 244.01,30.51 243.80,30.60 243.59,30.51 243.50,30.30 243.59,30.09 243.80,30.00 244.01,30.09 244.10,30.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0217" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,19.30 244.01,19.51 243.80,19.60 243.59,19.51 243.50,19.30 243.59,19.09 243.80,19.00 244.01,19.09 244.10,19.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0218" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,8.30 244.01,8.51 243.80,8.60 243.59,8.51 243.50,8.30 243.59,8.09 243.80,8.00 244.01,8.09 244.10,8.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0076" type="pole" color="90,90,100" fill="1" layer="4" shape="244.42,69.13 244.38,69.22 244.30,69.25 244.22,69.22 244.18,69.13 244.22,69.05 244.30,69.01 244.38,69.05 244.42,69.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0077" type="pole" color="90,90,100" fill="1" layer="4" shape="244.42,37.13 244.38,37.22 244.30,37.25 244.22,37.22 244.18,37.13 244.22,37.05 244.30,37.01 244.38,37.05 244.42,37.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0219" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,105.70 256.41,105.91 256.20,106.00 255.99,105.91 255.90,105.70 255.99,105.49 256.20,105.40 256.41,105.49 256.50,105.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0220" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,116.70 256.41,116.91 256.20,117.00 255.99,116.91 255.90,116.70 255.99,116.49 256.20,116.40 256.41,116.49 256.50,116.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0221" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,127.70 256.41,127.91 256.20,128.00 255.99,127.91 255.90,127.70 255.99,127.49 256.20,127.40 256.41,127.49 256.50,127.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0222" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,138.70 256.41,138.91 256.20,139.00 255.99,138.91 255.90,138.70 255.99,138.49 256.20,138.40 256.41,138.49 256.50,138.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0078" type="pole" color="90,90,100" fill="1" layer="4" shape="255.82,110.87 255.78,110.95 255.70,110.99 255.62,110.95 255.58,110.87 255.62,110.78 255.70,110.75 255.78,110.78 255.82,110.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0079" type="pole" color="90,90,100" fill="1" layer="4" shape="255.82,142.87 255.78,142.95 255.70,142.99 255.62,142.95 255.58,142.87 255.62,142.78 255.70,142.75 255.78,142.78 255.82,142.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0223" type="tree" color="46,125,50" fill="1" layer="3" shape="234.60,166.20 234.51,166.41 234.30,166.50 234.09,166.41 234.00,166.20 234.09,165.99 234.30,165.90 234.51,165.99 234.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0224" type="tree" color="46,125,50" fill="1" layer="3" shape="223.60,166.20 223.51,166.41 223.30,166.50 223.09,166.41 223.00,166.20 223.09,165.99 223.30,165.90 223.51,165.99 223.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0225" type="tree" color="46,125,50" fill="1" layer="3" shape="212.60,166.20 212.51,166.41 212.30,166.50 212.09,166.41 212.00,166.20 212.09,165.99 212.30,165.90 212.51,165.99 212.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0226" type="tree" color="46,125,50" fill="1" layer="3" shape="201.60,166.20 201.51,166.41 201.30,166.50 201.09,166.41 201.00,166.20 201.09,165.99 201.30,165.90 201.51,165.99 201.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0227" type="tree" color="46,125,50" fill="1" layer="3" shape="190.60,166.20 190.51,166.41 190.30,166.50 190.09,166.41 190.00,166.20 190.09,165.99 190.30,165.90 190.51,165.99 190.60,166.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0080" type="pole" color="90,90,100" fill="1" layer="4" shape="229.25,165.70 229.22,165.78 229.13,165.82 229.05,165.78 229.01,165.70 229.05,165.62 229.13,165.58 229.22,165.62 229.25,165.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0081" type="pole" color="90,90,100" fill="1" layer="4" shape="197.25,165.70 197.22,165.78 197.13,165.82 197.05,165.78 197.01,165.70 197.05,165.62 197.13,165.58 197.22,165.62 197.25,165.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0228" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,144.30 244.01,144.51 243.80,144.60 243.59,144.51 243.50,144.30 243.59,144.09 243.80,144.00 244.01,144.09 244.10,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0229" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,133.30 244.01,133.51 243.80,133.60 243.59,133.51 243.50,133.30 243.59,133.09 243.80,133.00 244.01,133.09 244.10,133.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0230" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,122.30 244.01,122.51 243.80,122.60 243.59,122.51 243.50,122.30 243.59,122.09 243.80,122.00 244.01,122.09 244.10,122.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0231" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,111.30 244.01,111.51 243.80,111.60 243.59,111.51 243.50,111.30 243.59,111.09 243.80,111.00 244.01,111.09 244.10,111.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0082" type="pole" color="90,90,100" fill="1" layer="4" shape="244.42,139.13 244.38,139.22 244.30,139.25 244.22,139.22 244.18,139.13 244.22,139.05 244.30,139.01 244.38,139.05 244.42,139.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0083" type="pole" color="90,90,100" fill="1" layer="4" shape="244.42,107.13 244.38,107.22 244.30,107.25 244.22,107.22 244.18,107.13 244.22,107.05 244.30,107.01 244.38,107.05 244.42,107.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0232" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,175.70 256.41,175.91 256.20,176.00 255.99,175.91 255.90,175.70 255.99,175.49 256.20,175.40 256.41,175.49 256.50,175.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0233" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,186.70 256.41,186.91 256.20,187.00 255.99,186.91 255.90,186.70 255.99,186.49 256.20,186.40 256.41,186.49 256.50,186.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0234" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,197.70 256.41,197.91 256.20,198.00 255.99,197.91 255.90,197.70 255.99,197.49 256.20,197.40 256.41,197.49 256.50,197.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0235" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,208.70 256.41,208.91 256.20,209.00 255.99,208.91 255.90,208.70 255.99,208.49 256.20,208.40 256.41,208.49 256.50,208.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0236" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,219.70 256.41,219.91 256.20,220.00 255.99,219.91 255.90,219.70 255.99,219.49 256.20,219.40 256.41,219.49 256.50,219.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0237" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,230.70 256.41,230.91 256.20,231.00 255.99,230.91 255.90,230.70 255.99,230.49 256.20,230.40 256.41,230.49 256.50,230.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0238" type="tree" color="46,125,50" fill="1" layer="3" shape="256.50,241.70 256.41,241.91 256.20,242.00 255.99,241.91 255.90,241.70 255.99,241.49 256.20,241.40 256.41,241.49 256.50,241.70">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0084" type="pole" color="90,90,100" fill="1" layer="4" shape="255.82,180.87 255.78,180.95 255.70,180.99 255.62,180.95 255.58,180.87 255.62,180.78 255.70,180.75 255.78,180.78 255.82,180.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0085" type="pole" color="90,90,100" fill="1" layer="4" shape="255.82,212.87 255.78,212.95 255.70,212.99 255.62,212.95 255.58,212.87 255.62,212.78 255.70,212.75 255.78,212.78 255.82,212.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0239" type="tree" color="46,125,50" fill="1" layer="3" shape="239.60,256.20 239.51,256.41 239.30,256.50 239.09,256.41 239.00,256.20 239.09,255.99 239.30,255.90 239.51,255.99 239.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0240" type="tree" color="46,125,50" fill="1" layer="3" shape="228.60,256.20 228.51,256.41 228.30,256.50 228.09,256.41 228.00,256.20 228.09,255.99 228.30,255.90 228.51,255.99 228.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0241" type="tree" color="46,125,50" fill="1" layer="3" shape="217.60,256.20 217.51,256.41 217.30,256.50 217.09,256.41 217.00,256.20 217.09,255.99 217.30,255.90 217.51,255.99 217.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0242" type="tree" color="46,125,50" fill="1" layer="3" shape="206.60,256.20 206.51,256.41 206.30,256.50 206.09,256.41 206.00,256.20 206.09,255.99 206.30,255.90 206.51,255.99 206.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0243" type="tree" color="46,125,50" fill="1" layer="3" shape="195.60,256.20 195.51,256.41 195.30,256.50 195.09,256.41 195.00,256.20 195.09,255.99 195.30,255.90 195.51,255.99 195.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0244" type="tree" color="46,125,50" fill="1" layer="3" shape="184.60,256.20 184.51,256.41 184.30,256.50 184.09,256.41 184.00,256.20 184.09,255.99 184.30,255.90 184.51,255.99 184.60,256.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0086" type="pole" color="90,90,100" fill="1" layer="4" shape="234.25,255.70 234.22,255.78 234.13,255.82 234.05,255.78 234.01,255.70 234.05,255.62 234.13,255.58 234.22,255.62 234.25,255.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0087" type="pole" color="90,90,100" fill="1" layer="4" shape="202.25,255.70 202.22,255.78 202.13,255.82 202.05,255.78 202.01,255.70 202.05,255.62 202.13,255.58 202.22,255.62 202.25,255.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0245" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,239.30 244.01,239.51 243.80,239.60 243.59,239.51 243.50,239.30 243.59,239.09 243.80,239.00 244.01,239.09 244.10,239.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0246" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,228.30 244.01,228.51 243.80,228.60 243.59,228.51 243.50,228.30 243.59,228.09 243.80,228.00 244.01,228.09 244.10,228.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0247" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,217.30 244.01,217.51 243.80,217.60 243.59,217.51 243.50,217.30 243.59,217.09 243.80,217.00 244.01,217.09 244.10,217.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0248" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,206.30 244.01,206.51 243.80,206.60 243.59,206.51 243.50,206.30 243.59,206.09 243.80,206.00 244.01,206.09 244.10,206.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0249" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,195.30 244.01,195.51 243.80,195.60 243.59,195.51 243.50,195.30 243.59,195.09 243.80,195.00 244.01,195.09 244.10,195.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0250" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,184.30 244.01,184.51 243.80,184.60 243.59,184.51 243.50,184.30 243.59,184.09 243.80,184.00 244.01,184.09 244.10,184.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0251" type="tree" color="46,125,50" fill="1" layer="3" shape="244.10,173.30 244.01,173.51 243.80,173.60 243.59,173.51 243.50,173.30 243.59,173.09 243.80,173.00 244.01,173.09 244.10,173.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0088" type="pole" color="90,90,100" fill="1" layer="4" shape="244.42,234.13 244.38,234.22 244.30,234.25 244.22,234.22 244.18,234.13 244.22,234.05 244.30,234.01 244.38,234.05 244.42,234.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0089" type="pole" color="90,90,100" fill="1" layer="4" shape="244.42,202.13 244.38,202.22 244.30,202.25 244.22,202.22 244.18,202.13 244.22,202.05 244.30,202.01 244.38,202.05 244.42,202.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
</additional>
