<additional>
    <poly id="building_0000" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,-15.00 -104.00,-15.00 -104.00,-35.00 -84.00,-35.00 -84.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0001" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,7.00 -104.00,7.00 -104.00,-13.00 -84.00,-13.00 -84.00,7.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0002" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,29.00 -104.00,29.00 -104.00,9.00 -84.00,9.00 -84.00,29.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0003" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,51.00 -104.00,51.00 -104.00,31.00 -84.00,31.00 -84.00,51.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0004" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,73.00 -104.00,73.00 -104.00,53.00 -84.00,53.00 -84.00,73.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0005" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,95.00 -104.00,95.00 -104.00,75.00 -84.00,75.00 -84.00,95.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0006" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,117.00 -104.00,117.00 -104.00,97.00 -84.00,97.00 -84.00,117.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0007" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,139.00 -104.00,139.00 -104.00,119.00 -84.00,119.00 -84.00,139.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0008" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,161.00 -104.00,161.00 -104.00,141.00 -84.00,141.00 -84.00,161.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0009" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,183.00 -104.00,183.00 -104.00,163.00 -84.00,163.00 -84.00,183.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0010" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,205.00 -104.00,205.00 -104.00,185.00 -84.00,185.00 -84.00,205.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0011" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,227.00 -104.00,227.00 -104.00,207.00 -84.00,207.00 -84.00,227.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0012" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,249.00 -104.00,249.00 -104.00,229.00 -84.00,229.00 -84.00,249.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0013" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,271.00 -104.00,271.00 -104.00,251.00 -84.00,251.00 -84.00,271.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0014" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,293.00 -104.00,293.00 -104.00,273.00 -84.00,273.00 -84.00,293.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0015" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,315.00 -104.00,315.00 -104.00,295.00 -84.00,295.00 -84.00,315.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0016" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,337.00 -104.00,337.00 -104.00,317.00 -84.00,317.00 -84.00,337.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0017" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,359.00 -104.00,359.00 -104.00,339.00 -84.00,339.00 -84.00,359.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0018" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,381.00 -104.00,381.00 -104.00,361.00 -84.00,361.00 -84.00,381.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0019" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,403.00 -104.00,403.00 -104.00,383.00 -84.00,383.00 -84.00,403.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0020" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,425.00 -104.00,425.00 -104.00,405.00 -84.00,405.00 -84.00,425.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0021" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,447.00 -104.00,447.00 -104.00,427.00 -84.00,427.00 -84.00,447.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0022" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,469.00 -104.00,469.00 -104.00,449.00 -84.00,449.00 -84.00,469.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0023" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,491.00 -104.00,491.00 -104.00,471.00 -84.00,471.00 -84.00,491.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0024" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,513.00 -104.00,513.00 -104.00,493.00 -84.00,493.00 -84.00,513.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0025" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,535.00 -104.00,535.00 -104.00,515.00 -84.00,515.00 -84.00,535.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0026" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,557.00 -104.00,557.00 -104.00,537.00 -84.00,537.00 -84.00,557.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0027" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,579.00 -104.00,579.00 -104.00,559.00 -84.00,559.00 -84.00,579.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0028" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,601.00 -104.00,601.00 -104.00,581.00 -84.00,581.00 -84.00,601.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0029" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,623.00 -104.00,623.00 -104.00,603.00 -84.00,603.00 -84.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0030" type="building" color="176,164,148" fill="1" layer="1" shape="-84.00,625.00 -84.00,635.00 -104.00,635.00 -104.00,625.00 -84.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0031" type="building" color="176,164,148" fill="1" layer="1" shape="-82.00,-15.00 -82.00,-35.00 -62.00,-35.00 -62.00,-15.00 -82.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0032" type="building" color="176,164,148" fill="1" layer="1" shape="-62.00,229.00 -62.00,246.46 -63.51,249.00 -82.00,249.00 -82.00,229.00 -62.00,229.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0033" type="building" color="176,164,148" fill="1" layer="1" shape="-82.00,251.00 -64.70,251.00 -68.69,257.72 -71.75,271.00 -82.00,271.00 -82.00,251.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0034" type="building" color="176,164,148" fill="1" layer="1" shape="-82.00,317.00 -74.51,317.00 -69.91,337.00 -82.00,337.00 -82.00,317.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0035" type="building" color="176,164,148" fill="1" layer="1" shape="-82.00,339.00 -69.46,339.00 -68.69,342.28 -62.00,353.54 -62.00,359.00 -82.00,359.00 -82.00,339.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0036" type="building" color="176,164,148" fill="1" layer="1" shape="-82.00,603.00 -62.00,603.00 -62.00,623.00 -82.00,623.00 -82.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0037" type="building" color="176,164,148" fill="1" layer="1" shape="-62.00,625.00 -62.00,635.00 -82.00,635.00 -82.00,625.00 -62.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0038" type="building" color="176,164,148" fill="1" layer="1" shape="-60.00,-15.00 -60.00,-35.00 -40.00,-35.00 -40.00,-15.00 -60.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0039" type="building" color="176,164,148" fill="1" layer="1" shape="-40.00,207.00 -40.00,209.49 -50.42,227.00 -60.00,227.00 -60.00,207.00 -40.00,207.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0040" type="building" color="176,164,148" fill="1" layer="1" shape="-60.00,361.00 -57.56,361.00 -45.66,381.00 -60.00,381.00 -60.00,361.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0041" type="building" color="176,164,148" fill="1" layer="1" shape="-60.00,383.00 -44.47,383.00 -40.00,390.51 -40.00,403.00 -60.00,403.00 -60.00,383.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0042" type="building" color="176,164,148" fill="1" layer="1" shape="-60.00,603.00 -40.00,603.00 -40.00,623.00 -60.00,623.00 -60.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0043" type="building" color="176,164,148" fill="1" layer="1" shape="-40.00,625.00 -40.00,635.00 -60.00,635.00 -60.00,625.00 -40.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0044" type="building" color="176,164,148" fill="1" layer="1" shape="-38.00,-15.00 -38.00,-35.00 -18.00,-35.00 -18.00,-15.00 -38.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0045" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,163.00 -18.00,172.53 -24.23,183.00 -38.00,183.00 -38.00,163.00 -18.00,163.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0046" type="building" color="176,164,148" fill="1" layer="1" shape="-38.00,405.00 -31.37,405.00 -19.47,425.00 -38.00,425.00 -38.00,405.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0047" type="building" color="176,164,148" fill="1" layer="1" shape="-38.00,427.00 -18.28,427.00 -18.00,447.00 -38.00,447.00 -38.00,427.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0048" type="building" color="176,164,148" fill="1" layer="1" shape="-38.00,603.00 -18.00,603.00 -18.00,623.00 -38.00,623.00 -38.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0049" type="building" color="176,164,148" fill="1" layer="1" shape="-18.00,625.00 -18.00,635.00 -38.00,635.00 -38.00,625.00 -18.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0050" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,-15.00 -16.00,-35.00 4.00,-35.00 4.00,-15.00 -16.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0051" type="building" color="176,164,148" fill="1" layer="1" shape="4.00,31.00 4.00,42.13 -1.03,51.00 -16.00,51.00 -16.00,31.00 4.00,31.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0052" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,53.00 -1.86,53.00 -6.93,65.25 -8.80,73.00 -16.00,73.00 -16.00,53.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0053" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,537.00 -6.00,537.00 -0.18,551.04 3.47,557.00 -16.00,557.00 -16.00,537.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0054" type="building" color="176,164,148" fill="1" layer="1" shape="-16.00,603.00 4.00,603.00 4.00,623.00 -16.00,623.00 -16.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0055" type="building" color="176,164,148" fill="1" layer="1" shape="4.00,625.00 4.00,635.00 -16.00,635.00 -16.00,625.00 4.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0056" type="building" color="176,164,148" fill="1" layer="1" shape="6.00,-15.00 6.00,-35.00 26.00,-35.00 26.00,-15.00 6.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0057" type="building" color="176,164,148" fill="1" layer="1" shape="26.00,9.00 26.00,15.80 20.50,20.50 13.23,29.00 6.00,29.00 6.00,9.00 26.00,9.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0058" type="building" color="176,164,148" fill="1" layer="1" shape="6.00,581.00 22.25,581.00 26.00,584.20 26.00,601.00 6.00,601.00 6.00,581.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0059" type="building" color="176,164,148" fill="1" layer="1" shape="6.00,603.00 26.00,603.00 26.00,623.00 6.00,623.00 6.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0060" type="building" color="176,164,148" fill="1" layer="1" shape="26.00,625.00 26.00,635.00 6.00,635.00 6.00,625.00 26.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0061" type="building" color="176,164,148" fill="1" layer="1" shape="28.00,-15.00 28.00,-35.00 48.00,-35.00 48.00,-15.00 28.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0062" type="building" color="176,164,148" fill="1" layer="1" shape="48.00,-13.00 48.00,0.41 37.23,7.00 28.00,7.00 28.00,-13.00 48.00,-13.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0063" type="building" color="176,164,148" fill="1" layer="1" shape="28.00,601.00 28.00,585.91 33.91,590.96 48.00,599.59 48.00,601.00 28.00,601.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0064" type="building" color="176,164,148" fill="1" layer="1" shape="28.00,603.00 48.00,603.00 48.00,623.00 28.00,623.00 28.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0065" type="building" color="176,164,148" fill="1" layer="1" shape="48.00,625.00 48.00,635.00 28.00,635.00 28.00,625.00 48.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0066" type="building" color="176,164,148" fill="1" layer="1" shape="50.00,-15.00 50.00,-35.00 70.00,-35.00 70.00,-15.00 50.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0067" type="building" color="176,164,148" fill="1" layer="1" shape="50.00,-0.61 50.00,-13.00 70.00,-13.00 70.00,-8.08 65.16,-6.90 50.00,-0.61">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0068" type="building" color="176,164,148" fill="1" layer="1" shape="50.00,603.00 55.76,603.00 65.25,606.93 70.00,608.08 70.00,623.00 50.00,623.00 50.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0069" type="building" color="176,164,148" fill="1" layer="1" shape="70.00,625.00 70.00,635.00 50.00,635.00 50.00,625.00 70.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0070" type="building" color="176,164,148" fill="1" layer="1" shape="72.00,-15.00 72.00,-35.00 92.00,-35.00 92.00,-15.00 72.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0071" type="building" color="176,164,148" fill="1" layer="1" shape="72.00,623.00 72.00,608.56 82.41,611.06 92.00,611.81 92.00,623.00 72.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0072" type="building" color="176,164,148" fill="1" layer="1" shape="92.00,625.00 92.00,635.00 72.00,635.00 72.00,625.00 92.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0073" type="building" color="176,164,148" fill="1" layer="1" shape="94.00,-15.00 94.00,-35.00 114.00,-35.00 114.00,-15.00 94.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0074" type="building" color="176,164,148" fill="1" layer="1" shape="94.00,623.00 94.00,611.97 103.44,612.69 114.00,612.40 114.00,623.00 94.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0075" type="building" color="176,164,148" fill="1" layer="1" shape="114.00,625.00 114.00,635.00 94.00,635.00 94.00,625.00 114.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0076" type="building" color="176,164,148" fill="1" layer="1" shape="116.00,-15.00 116.00,-35.00 136.00,-35.00 136.00,-15.00 116.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0077" type="building" color="176,164,148" fill="1" layer="1" shape="116.00,623.00 116.00,612.40 136.00,612.40 136.00,623.00 116.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0078" type="building" color="176,164,148" fill="1" layer="1" shape="136.00,625.00 136.00,635.00 116.00,635.00 116.00,625.00 136.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0079" type="building" color="176,164,148" fill="1" layer="1" shape="138.00,-15.00 138.00,-35.00 158.00,-35.00 158.00,-15.00 138.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0080" type="building" color="176,164,148" fill="1" layer="1" shape="138.00,623.00 138.00,612.40 158.00,612.40 158.00,623.00 138.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0081" type="building" color="176,164,148" fill="1" layer="1" shape="158.00,625.00 158.00,635.00 138.00,635.00 138.00,625.00 158.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0082" type="building" color="176,164,148" fill="1" layer="1" shape="160.00,-15.00 160.00,-35.00 180.00,-35.00 180.00,-15.00 160.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0083" type="building" color="176,164,148" fill="1" layer="1" shape="160.00,623.00 160.00,612.40 180.00,612.40 180.00,623.00 160.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0084" type="building" color="176,164,148" fill="1" layer="1" shape="180.00,625.00 180.00,635.00 160.00,635.00 160.00,625.00 180.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0085" type="building" color="176,164,148" fill="1" layer="1" shape="182.00,-15.00 182.00,-35.00 202.00,-35.00 202.00,-15.00 182.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0086" type="building" color="176,164,148" fill="1" layer="1" shape="182.00,623.00 182.00,612.40 202.00,612.40 202.00,623.00 182.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0087" type="building" color="176,164,148" fill="1" layer="1" shape="202.00,625.00 202.00,635.00 182.00,635.00 182.00,625.00 202.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0088" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,-15.00 204.00,-35.00 224.00,-35.00 224.00,-15.00 204.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0089" type="building" color="176,164,148" fill="1" layer="1" shape="204.00,623.00 204.00,612.40 224.00,612.40 224.00,623.00 204.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0090" type="building" color="176,164,148" fill="1" layer="1" shape="224.00,625.00 224.00,635.00 204.00,635.00 204.00,625.00 224.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0091" type="building" color="176,164,148" fill="1" layer="1" shape="226.00,-15.00 226.00,-35.00 246.00,-35.00 246.00,-15.00 226.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0092" type="building" color="176,164,148" fill="1" layer="1" shape="226.00,623.00 226.00,612.40 246.00,612.40 246.00,623.00 226.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0093" type="building" color="176,164,148" fill="1" layer="1" shape="246.00,625.00 246.00,635.00 226.00,635.00 226.00,625.00 246.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0094" type="building" color="176,164,148" fill="1" layer="1" shape="248.00,-15.00 248.00,-35.00 268.00,-35.00 268.00,-15.00 248.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0095" type="building" color="176,164,148" fill="1" layer="1" shape="248.00,623.00 248.00,612.40 268.00,612.40 268.00,623.00 248.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0096" type="building" color="176,164,148" fill="1" layer="1" shape="268.00,625.00 268.00,635.00 248.00,635.00 248.00,625.00 268.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0097" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,-15.00 270.00,-35.00 290.00,-35.00 290.00,-15.00 270.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0098" type="building" color="176,164,148" fill="1" layer="1" shape="270.00,623.00 270.00,612.40 290.00,612.40 290.00,623.00 270.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0099" type="building" color="176,164,148" fill="1" layer="1" shape="290.00,625.00 290.00,635.00 270.00,635.00 270.00,625.00 290.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0100" type="building" color="176,164,148" fill="1" layer="1" shape="292.00,-15.00 292.00,-35.00 312.00,-35.00 312.00,-15.00 292.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0101" type="building" color="176,164,148" fill="1" layer="1" shape="292.00,623.00 292.00,612.40 312.00,612.40 312.00,623.00 292.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0102" type="building" color="176,164,148" fill="1" layer="1" shape="312.00,625.00 312.00,635.00 292.00,635.00 292.00,625.00 312.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0103" type="building" color="176,164,148" fill="1" layer="1" shape="314.00,-15.00 314.00,-35.00 334.00,-35.00 334.00,-15.00 314.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0104" type="building" color="176,164,148" fill="1" layer="1" shape="314.00,623.00 314.00,612.40 334.00,612.40 334.00,623.00 314.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0105" type="building" color="176,164,148" fill="1" layer="1" shape="334.00,625.00 334.00,635.00 314.00,635.00 314.00,625.00 334.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0106" type="building" color="176,164,148" fill="1" layer="1" shape="336.00,-15.00 336.00,-35.00 356.00,-35.00 356.00,-15.00 336.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0107" type="building" color="176,164,148" fill="1" layer="1" shape="336.00,623.00 336.00,612.40 356.00,612.40 356.00,623.00 336.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0108" type="building" color="176,164,148" fill="1" layer="1" shape="356.00,625.00 356.00,635.00 336.00,635.00 336.00,625.00 356.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0109" type="building" color="176,164,148" fill="1" layer="1" shape="358.00,-15.00 358.00,-35.00 378.00,-35.00 378.00,-15.00 358.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0110" type="building" color="176,164,148" fill="1" layer="1" shape="358.00,623.00 358.00,612.40 378.00,612.40 378.00,623.00 358.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0111" type="building" color="176,164,148" fill="1" layer="1" shape="378.00,625.00 378.00,635.00 358.00,635.00 358.00,625.00 378.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0112" type="building" color="176,164,148" fill="1" layer="1" shape="380.00,-15.00 380.00,-35.00 400.00,-35.00 400.00,-15.00 380.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0113" type="building" color="176,164,148" fill="1" layer="1" shape="380.00,623.00 380.00,612.40 400.00,612.40 400.00,623.00 380.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0114" type="building" color="176,164,148" fill="1" layer="1" shape="400.00,625.00 400.00,635.00 380.00,635.00 380.00,625.00 400.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0115" type="building" color="176,164,148" fill="1" layer="1" shape="402.00,-15.00 402.00,-35.00 422.00,-35.00 422.00,-15.00 402.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0116" type="building" color="176,164,148" fill="1" layer="1" shape="402.00,623.00 402.00,612.40 422.00,612.40 422.00,623.00 402.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0117" type="building" color="176,164,148" fill="1" layer="1" shape="422.00,625.00 422.00,635.00 402.00,635.00 402.00,625.00 422.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0118" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,-15.00 424.00,-35.00 444.00,-35.00 444.00,-15.00 424.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0119" type="building" color="176,164,148" fill="1" layer="1" shape="424.00,623.00 424.00,612.40 444.00,612.40 444.00,623.00 424.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0120" type="building" color="176,164,148" fill="1" layer="1" shape="444.00,625.00 444.00,635.00 424.00,635.00 424.00,625.00 444.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0121" type="building" color="176,164,148" fill="1" layer="1" shape="446.00,-15.00 446.00,-35.00 466.00,-35.00 466.00,-15.00 446.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0122" type="building" color="176,164,148" fill="1" layer="1" shape="446.00,623.00 446.00,612.40 466.00,612.40 466.00,623.00 446.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0123" type="building" color="176,164,148" fill="1" layer="1" shape="466.00,625.00 466.00,635.00 446.00,635.00 446.00,625.00 466.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0124" type="building" color="176,164,148" fill="1" layer="1" shape="468.00,-15.00 468.00,-35.00 488.00,-35.00 488.00,-15.00 468.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0125" type="building" color="176,164,148" fill="1" layer="1" shape="468.00,623.00 468.00,612.40 488.00,612.40 488.00,623.00 468.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0126" type="building" color="176,164,148" fill="1" layer="1" shape="488.00,625.00 488.00,635.00 468.00,635.00 468.00,625.00 488.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0127" type="building" color="176,164,148" fill="1" layer="1" shape="490.00,-15.00 490.00,-35.00 510.00,-35.00 510.00,-15.00 490.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0128" type="building" color="176,164,148" fill="1" layer="1" shape="490.00,623.00 490.00,612.40 510.00,612.40 510.00,623.00 490.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0129" type="building" color="176,164,148" fill="1" layer="1" shape="510.00,625.00 510.00,635.00 490.00,635.00 490.00,625.00 510.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0130" type="building" color="176,164,148" fill="1" layer="1" shape="512.00,-15.00 512.00,-35.00 532.00,-35.00 532.00,-15.00 512.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0131" type="building" color="176,164,148" fill="1" layer="1" shape="512.00,623.00 512.00,612.40 532.00,612.40 532.00,623.00 512.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0132" type="building" color="176,164,148" fill="1" layer="1" shape="532.00,625.00 532.00,635.00 512.00,635.00 512.00,625.00 532.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0133" type="building" color="176,164,148" fill="1" layer="1" shape="534.00,-15.00 534.00,-35.00 554.00,-35.00 554.00,-15.00 534.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0134" type="building" color="176,164,148" fill="1" layer="1" shape="534.00,623.00 534.00,612.40 554.00,612.40 554.00,623.00 534.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0135" type="building" color="176,164,148" fill="1" layer="1" shape="554.00,625.00 554.00,635.00 534.00,635.00 534.00,625.00 554.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0136" type="building" color="176,164,148" fill="1" layer="1" shape="556.00,-15.00 556.00,-35.00 576.00,-35.00 576.00,-15.00 556.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0137" type="building" color="176,164,148" fill="1" layer="1" shape="556.00,623.00 556.00,612.40 576.00,612.40 576.00,623.00 556.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0138" type="building" color="176,164,148" fill="1" layer="1" shape="576.00,625.00 576.00,635.00 556.00,635.00 556.00,625.00 576.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0139" type="building" color="176,164,148" fill="1" layer="1" shape="578.00,-15.00 578.00,-35.00 598.00,-35.00 598.00,-15.00 578.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0140" type="building" color="176,164,148" fill="1" layer="1" shape="578.00,623.00 578.00,612.40 598.00,612.40 598.00,623.00 578.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0141" type="building" color="176,164,148" fill="1" layer="1" shape="598.00,625.00 598.00,635.00 578.00,635.00 578.00,625.00 598.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0142" type="building" color="176,164,148" fill="1" layer="1" shape="600.00,-15.00 600.00,-35.00 620.00,-35.00 620.00,-15.00 600.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0143" type="building" color="176,164,148" fill="1" layer="1" shape="600.00,623.00 600.00,612.40 620.00,612.40 620.00,623.00 600.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0144" type="building" color="176,164,148" fill="1" layer="1" shape="620.00,625.00 620.00,635.00 600.00,635.00 600.00,625.00 620.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0145" type="building" color="176,164,148" fill="1" layer="1" shape="622.00,-15.00 622.00,-35.00 642.00,-35.00 642.00,-15.00 622.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0146" type="building" color="176,164,148" fill="1" layer="1" shape="622.00,623.00 622.00,612.40 642.00,612.40 642.00,623.00 622.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0147" type="building" color="176,164,148" fill="1" layer="1" shape="642.00,625.00 642.00,635.00 622.00,635.00 622.00,625.00 642.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0148" type="building" color="176,164,148" fill="1" layer="1" shape="644.00,-15.00 644.00,-35.00 664.00,-35.00 664.00,-15.00 644.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0149" type="building" color="176,164,148" fill="1" layer="1" shape="644.00,623.00 644.00,612.40 664.00,612.40 664.00,623.00 644.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0150" type="building" color="176,164,148" fill="1" layer="1" shape="664.00,625.00 664.00,635.00 644.00,635.00 644.00,625.00 664.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0151" type="building" color="176,164,148" fill="1" layer="1" shape="666.00,-15.00 666.00,-35.00 686.00,-35.00 686.00,-15.00 666.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0152" type="building" color="176,164,148" fill="1" layer="1" shape="666.00,623.00 666.00,612.40 686.00,612.40 686.00,623.00 666.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0153" type="building" color="176,164,148" fill="1" layer="1" shape="686.00,625.00 686.00,635.00 666.00,635.00 666.00,625.00 686.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0154" type="building" color="176,164,148" fill="1" layer="1" shape="688.00,-15.00 688.00,-35.00 708.00,-35.00 708.00,-15.00 688.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0155" type="building" color="176,164,148" fill="1" layer="1" shape="688.00,623.00 688.00,612.40 708.00,612.40 708.00,623.00 688.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0156" type="building" color="176,164,148" fill="1" layer="1" shape="708.00,625.00 708.00,635.00 688.00,635.00 688.00,625.00 708.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0157" type="building" color="176,164,148" fill="1" layer="1" shape="710.00,-15.00 710.00,-35.00 730.00,-35.00 730.00,-15.00 710.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0158" type="building" color="176,164,148" fill="1" layer="1" shape="710.00,623.00 710.00,612.40 730.00,612.40 730.00,623.00 710.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0159" type="building" color="176,164,148" fill="1" layer="1" shape="730.00,625.00 730.00,635.00 710.00,635.00 710.00,625.00 730.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0160" type="building" color="176,164,148" fill="1" layer="1" shape="732.00,-15.00 732.00,-35.00 752.00,-35.00 752.00,-15.00 732.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0161" type="building" color="176,164,148" fill="1" layer="1" shape="732.00,623.00 732.00,612.40 752.00,612.40 752.00,623.00 732.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0162" type="building" color="176,164,148" fill="1" layer="1" shape="752.00,625.00 752.00,635.00 732.00,635.00 732.00,625.00 752.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0163" type="building" color="176,164,148" fill="1" layer="1" shape="754.00,-15.00 754.00,-35.00 774.00,-35.00 774.00,-15.00 754.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0164" type="building" color="176,164,148" fill="1" layer="1" shape="754.00,623.00 754.00,612.40 774.00,612.40 774.00,623.00 754.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0165" type="building" color="176,164,148" fill="1" layer="1" shape="774.00,625.00 774.00,635.00 754.00,635.00 754.00,625.00 774.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0166" type="building" color="176,164,148" fill="1" layer="1" shape="776.00,-15.00 776.00,-35.00 796.00,-35.00 796.00,-15.00 776.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0167" type="building" color="176,164,148" fill="1" layer="1" shape="776.00,623.00 776.00,612.40 796.00,612.49 796.00,623.00 776.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0168" type="building" color="176,164,148" fill="1" layer="1" shape="796.00,625.00 796.00,635.00 776.00,635.00 776.00,625.00 796.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0169" type="building" color="176,164,148" fill="1" layer="1" shape="798.00,-15.00 798.00,-35.00 818.00,-35.00 818.00,-15.00 798.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0170" type="building" color="176,164,148" fill="1" layer="1" shape="798.00,623.00 798.00,612.60 818.00,610.96 818.00,623.00 798.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0171" type="building" color="176,164,148" fill="1" layer="1" shape="818.00,625.00 818.00,635.00 798.00,635.00 798.00,625.00 818.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0172" type="building" color="176,164,148" fill="1" layer="1" shape="820.00,-15.00 820.00,-35.00 840.00,-35.00 840.00,-15.00 820.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0173" type="building" color="176,164,148" fill="1" layer="1" shape="820.00,623.00 820.00,610.48 834.75,606.93 840.00,604.76 840.00,623.00 820.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0174" type="building" color="176,164,148" fill="1" layer="1" shape="840.00,625.00 840.00,635.00 820.00,635.00 820.00,625.00 840.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0175" type="building" color="176,164,148" fill="1" layer="1" shape="842.00,-15.00 842.00,-35.00 862.00,-35.00 862.00,-15.00 842.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0176" type="building" color="176,164,148" fill="1" layer="1" shape="862.00,6.53 851.04,-0.18 842.00,-3.93 842.00,-13.00 862.00,-13.00 862.00,6.53">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0177" type="building" color="176,164,148" fill="1" layer="1" shape="842.00,623.00 842.00,603.93 844.24,603.00 862.00,603.00 862.00,623.00 842.00,623.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0178" type="building" color="176,164,148" fill="1" layer="1" shape="862.00,625.00 862.00,635.00 842.00,635.00 842.00,625.00 862.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0179" type="building" color="176,164,148" fill="1" layer="1" shape="864.00,-15.00 864.00,-35.00 884.00,-35.00 884.00,-15.00 864.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0180" type="building" color="176,164,148" fill="1" layer="1" shape="864.00,601.00 864.00,592.25 866.17,590.90 877.75,581.00 884.00,581.00 884.00,601.00 864.00,601.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0181" type="building" color="176,164,148" fill="1" layer="1" shape="864.00,603.00 884.00,603.00 884.00,623.00 864.00,623.00 864.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0182" type="building" color="176,164,148" fill="1" layer="1" shape="884.00,625.00 884.00,635.00 864.00,635.00 864.00,625.00 884.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0183" type="building" color="176,164,148" fill="1" layer="1" shape="886.00,-15.00 886.00,-35.00 906.00,-35.00 906.00,-15.00 886.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0184" type="building" color="176,164,148" fill="1" layer="1" shape="906.00,29.00 886.77,29.00 886.00,28.10 886.00,9.00 906.00,9.00 906.00,29.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0185" type="building" color="176,164,148" fill="1" layer="1" shape="906.00,51.00 901.03,51.00 900.13,48.87 891.02,33.99 888.48,31.00 906.00,31.00 906.00,51.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0186" type="building" color="176,164,148" fill="1" layer="1" shape="886.00,579.00 886.00,571.90 890.96,566.09 895.31,559.00 906.00,559.00 906.00,579.00 886.00,579.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0187" type="building" color="176,164,148" fill="1" layer="1" shape="886.00,603.00 906.00,603.00 906.00,623.00 886.00,623.00 886.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0188" type="building" color="176,164,148" fill="1" layer="1" shape="906.00,625.00 906.00,635.00 886.00,635.00 886.00,625.00 906.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0189" type="building" color="176,164,148" fill="1" layer="1" shape="908.00,-15.00 908.00,-35.00 928.00,-35.00 928.00,-15.00 908.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0190" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,73.00 908.80,73.00 908.00,69.68 908.00,53.00 928.00,53.00 928.00,73.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0191" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,95.00 912.05,95.00 911.06,82.41 909.28,75.00 928.00,75.00 928.00,95.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0192" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,117.00 912.40,117.00 912.69,103.39 912.20,97.00 928.00,97.00 928.00,117.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0193" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,139.00 912.40,139.00 912.40,119.00 928.00,119.00 928.00,139.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0194" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,161.00 912.40,161.00 912.40,141.00 928.00,141.00 928.00,161.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0195" type="building" color="176,164,148" fill="1" layer="1" shape="912.47,163.00 928.00,163.00 928.00,183.00 924.23,183.00 917.87,171.72 913.22,164.53 912.57,164.18 912.47,163.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0196" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,447.00 912.40,447.00 912.68,435.81 918.28,427.00 928.00,427.00 928.00,447.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0197" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,469.00 912.40,469.00 912.40,449.00 928.00,449.00 928.00,469.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0198" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,491.00 912.40,491.00 912.40,471.00 928.00,471.00 928.00,491.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0199" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,513.00 911.42,513.00 912.68,496.93 912.40,493.00 928.00,493.00 928.00,513.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0200" type="building" color="176,164,148" fill="1" layer="1" shape="908.00,535.00 908.00,530.32 911.04,517.68 911.26,515.00 928.00,515.00 928.00,535.00 908.00,535.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0201" type="building" color="176,164,148" fill="1" layer="1" shape="908.00,603.00 928.00,603.00 928.00,623.00 908.00,623.00 908.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0202" type="building" color="176,164,148" fill="1" layer="1" shape="928.00,625.00 928.00,635.00 908.00,635.00 908.00,625.00 928.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0203" type="building" color="176,164,148" fill="1" layer="1" shape="930.00,-15.00 930.00,-35.00 950.00,-35.00 950.00,-15.00 930.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0204" type="building" color="176,164,148" fill="1" layer="1" shape="950.00,205.00 937.32,205.00 930.00,192.69 930.00,185.00 950.00,185.00 950.00,205.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0205" type="building" color="176,164,148" fill="1" layer="1" shape="950.00,403.00 932.56,403.00 944.47,383.00 950.00,383.00 950.00,403.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0206" type="building" color="176,164,148" fill="1" layer="1" shape="930.00,425.00 930.00,407.31 931.37,405.00 950.00,405.00 950.00,425.00 930.00,425.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0207" type="building" color="176,164,148" fill="1" layer="1" shape="930.00,603.00 950.00,603.00 950.00,623.00 930.00,623.00 930.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0208" type="building" color="176,164,148" fill="1" layer="1" shape="950.00,625.00 950.00,635.00 930.00,635.00 930.00,625.00 950.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0209" type="building" color="176,164,148" fill="1" layer="1" shape="952.00,-15.00 952.00,-35.00 972.00,-35.00 972.00,-15.00 952.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0210" type="building" color="176,164,148" fill="1" layer="1" shape="972.00,249.00 963.51,249.00 952.00,229.66 952.00,229.00 972.00,229.00 972.00,249.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0211" type="building" color="176,164,148" fill="1" layer="1" shape="952.00,381.00 952.00,370.34 957.56,361.00 972.00,361.00 972.00,381.00 952.00,381.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0212" type="building" color="176,164,148" fill="1" layer="1" shape="952.00,603.00 972.00,603.00 972.00,623.00 952.00,623.00 952.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0213" type="building" color="176,164,148" fill="1" layer="1" shape="972.00,625.00 972.00,635.00 952.00,635.00 952.00,625.00 972.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0214" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,-15.00 974.00,-35.00 994.00,-35.00 994.00,-15.00 974.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0215" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,-13.00 994.00,-13.00 994.00,7.00 974.00,7.00 974.00,-13.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0216" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,9.00 994.00,9.00 994.00,29.00 974.00,29.00 974.00,9.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0217" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,31.00 994.00,31.00 994.00,51.00 974.00,51.00 974.00,31.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0218" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,53.00 994.00,53.00 994.00,73.00 974.00,73.00 974.00,53.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0219" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,75.00 994.00,75.00 994.00,95.00 974.00,95.00 974.00,75.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0220" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,97.00 994.00,97.00 994.00,117.00 974.00,117.00 974.00,97.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0221" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,119.00 994.00,119.00 994.00,139.00 974.00,139.00 974.00,119.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0222" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,141.00 994.00,141.00 994.00,161.00 974.00,161.00 974.00,141.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0223" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,163.00 994.00,163.00 994.00,183.00 974.00,183.00 974.00,163.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0224" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,185.00 994.00,185.00 994.00,205.00 974.00,205.00 974.00,185.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0225" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,207.00 994.00,207.00 994.00,227.00 974.00,227.00 974.00,207.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0226" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,229.00 994.00,229.00 994.00,249.00 974.00,249.00 974.00,229.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0227" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,251.00 994.00,251.00 994.00,271.00 974.00,271.00 974.00,251.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0228" type="building" color="176,164,148" fill="1" layer="1" shape="994.00,293.00 976.78,293.00 974.00,280.79 974.00,273.00 994.00,273.00 994.00,293.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0229" type="building" color="176,164,148" fill="1" layer="1" shape="977.18,295.00 994.00,295.00 994.00,315.00 974.97,315.00 977.56,302.80 977.75,299.89 977.18,295.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0230" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,337.00 974.00,319.20 974.51,317.00 994.00,317.00 994.00,337.00 974.00,337.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0231" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,339.00 994.00,339.00 994.00,359.00 974.00,359.00 974.00,339.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0232" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,361.00 994.00,361.00 994.00,381.00 974.00,381.00 974.00,361.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0233" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,383.00 994.00,383.00 994.00,403.00 974.00,403.00 974.00,383.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0234" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,405.00 994.00,405.00 994.00,425.00 974.00,425.00 974.00,405.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0235" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,427.00 994.00,427.00 994.00,447.00 974.00,447.00 974.00,427.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0236" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,449.00 994.00,449.00 994.00,469.00 974.00,469.00 974.00,449.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0237" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,471.00 994.00,471.00 994.00,491.00 974.00,491.00 974.00,471.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0238" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,493.00 994.00,493.00 994.00,513.00 974.00,513.00 974.00,493.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0239" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,515.00 994.00,515.00 994.00,535.00 974.00,535.00 974.00,515.00">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0240" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,537.00 994.00,537.00 994.00,557.00 974.00,557.00 974.00,537.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0241" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,559.00 994.00,559.00 994.00,579.00 974.00,579.00 974.00,559.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0242" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,581.00 994.00,581.00 994.00,601.00 974.00,601.00 974.00,581.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0243" type="building" color="176,164,148" fill="1" layer="1" shape="974.00,603.00 994.00,603.00 994.00,623.00 974.00,623.00 974.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0244" type="building" color="176,164,148" fill="1" layer="1" shape="994.00,625.00 994.00,635.00 974.00,635.00 974.00,625.00 994.00,625.00">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0245" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,-15.00 996.00,-35.00 1004.00,-35.00 1004.00,-15.00 996.00,-15.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0246" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,-13.00 1004.00,-13.00 1004.00,7.00 996.00,7.00 996.00,-13.00">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0247" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,9.00 1004.00,9.00 1004.00,29.00 996.00,29.00 996.00,9.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0248" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,31.00 1004.00,31.00 1004.00,51.00 996.00,51.00 996.00,31.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0249" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,53.00 1004.00,53.00 1004.00,73.00 996.00,73.00 996.00,53.00">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0250" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,75.00 1004.00,75.00 1004.00,95.00 996.00,95.00 996.00,75.00">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0251" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,97.00 1004.00,97.00 1004.00,117.00 996.00,117.00 996.00,97.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0252" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,119.00 1004.00,119.00 1004.00,139.00 996.00,139.00 996.00,119.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0253" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,141.00 1004.00,141.00 1004.00,161.00 996.00,161.00 996.00,141.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0254" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,163.00 1004.00,163.00 1004.00,183.00 996.00,183.00 996.00,163.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0255" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,185.00 1004.00,185.00 1004.00,205.00 996.00,205.00 996.00,185.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0256" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,207.00 1004.00,207.00 1004.00,227.00 996.00,227.00 996.00,207.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0257" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,229.00 1004.00,229.00 1004.00,249.00 996.00,249.00 996.00,229.00">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0258" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,251.00 1004.00,251.00 1004.00,271.00 996.00,271.00 996.00,251.00">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0259" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,273.00 1004.00,273.00 1004.00,293.00 996.00,293.00 996.00,273.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0260" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,295.00 1004.00,295.00 1004.00,315.00 996.00,315.00 996.00,295.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0261" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,317.00 1004.00,317.00 1004.00,337.00 996.00,337.00 996.00,317.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0262" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,339.00 1004.00,339.00 1004.00,359.00 996.00,359.00 996.00,339.00">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0263" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,361.00 1004.00,361.00 1004.00,381.00 996.00,381.00 996.00,361.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0264" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,383.00 1004.00,383.00 1004.00,403.00 996.00,403.00 996.00,383.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0265" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,405.00 1004.00,405.00 1004.00,425.00 996.00,425.00 996.00,405.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0266" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,427.00 1004.00,427.00 1004.00,447.00 996.00,447.00 996.00,427.00">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0267" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,449.00 1004.00,449.00 1004.00,469.00 996.00,469.00 996.00,449.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0268" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,471.00 1004.00,471.00 1004.00,491.00 996.00,491.00 996.00,471.00">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0269" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,493.00 1004.00,493.00 1004.00,513.00 996.00,513.00 996.00,493.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0270" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,515.00 1004.00,515.00 1004.00,535.00 996.00,535.00 996.00,515.00">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0271" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,537.00 1004.00,537.00 1004.00,557.00 996.00,557.00 996.00,537.00">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0272" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,559.00 1004.00,559.00 1004.00,579.00 996.00,579.00 996.00,559.00">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0273" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,581.00 1004.00,581.00 1004.00,601.00 996.00,601.00 996.00,581.00">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0274" type="building" color="176,164,148" fill="1" layer="1" shape="996.00,603.00 1004.00,603.00 1004.00,623.00 996.00,623.00 996.00,603.00">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0275" type="building" color="176,164,148" fill="1" layer="1" shape="-42.50,272.30 -58.51,272.30 -56.30,262.69 -50.11,252.30 -42.50,252.30 -42.50,272.30">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0276" type="building" color="176,164,148" fill="1" layer="1" shape="-42.50,274.30 -42.50,288.60 -62.25,288.60 -58.96,274.30 -42.50,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0277" type="building" color="176,164,148" fill="1" layer="1" shape="-20.50,228.30 -35.83,228.30 -23.92,208.30 -20.50,208.30 -20.50,228.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0278" type="building" color="176,164,148" fill="1" layer="1" shape="-40.50,250.30 -40.50,236.15 -37.02,230.30 -20.50,230.30 -20.50,250.30 -40.50,250.30">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0279" type="building" color="176,164,148" fill="1" layer="1" shape="-40.50,252.30 -20.50,252.30 -20.50,272.30 -40.50,272.30 -40.50,252.30">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0280" type="building" color="176,164,148" fill="1" layer="1" shape="-20.50,274.30 -20.50,288.60 -40.50,288.60 -40.50,274.30 -20.50,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0281" type="building" color="176,164,148" fill="1" layer="1" shape="-42.50,331.40 -57.66,331.40 -62.25,311.40 -42.50,311.40 -42.50,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0282" type="building" color="176,164,148" fill="1" layer="1" shape="-42.50,353.40 -46.72,353.40 -56.30,337.31 -57.20,333.40 -42.50,333.40 -42.50,353.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0283" type="building" color="176,164,148" fill="1" layer="1" shape="-40.50,331.40 -40.50,311.40 -20.50,311.40 -20.50,331.40 -40.50,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0284" type="building" color="176,164,148" fill="1" layer="1" shape="-40.50,333.40 -20.50,333.40 -20.50,353.40 -40.50,353.40 -40.50,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0285" type="building" color="176,164,148" fill="1" layer="1" shape="-20.50,375.40 -33.63,375.40 -40.50,363.85 -40.50,355.40 -20.50,355.40 -20.50,375.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0286" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,76.40 15.90,76.40 16.73,72.94 21.98,60.24 24.33,56.40 32.40,56.40 32.40,76.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0287" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,98.40 12.56,98.40 13.52,86.30 15.42,78.40 32.40,78.40 32.40,98.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0288" type="building" color="176,164,148" fill="1" layer="1" shape="12.40,100.40 32.40,100.40 32.40,120.40 12.40,120.40 12.40,100.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0289" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,142.40 12.40,142.40 12.40,122.40 32.40,122.40 32.40,142.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0290" type="building" color="176,164,148" fill="1" layer="1" shape="12.57,164.18 12.40,162.27 12.40,144.40 32.40,144.40 32.40,164.40 12.57,164.18">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0291" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,186.40 26.25,186.40 17.87,171.72 14.35,166.40 32.40,166.40 32.40,186.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0292" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,54.40 34.40,42.39 38.08,38.08 42.39,34.40 54.40,34.40 54.40,54.40 34.40,54.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0293" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,56.40 54.40,56.40 54.40,76.40 34.40,76.40 34.40,56.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0294" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,166.40 54.40,166.40 54.40,186.40 34.40,186.40 34.40,166.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0295" type="building" color="176,164,148" fill="1" layer="1" shape="54.40,208.40 39.35,208.40 34.40,200.09 34.40,188.40 54.40,188.40 54.40,208.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0296" type="building" color="176,164,148" fill="1" layer="1" shape="54.40,230.40 52.44,230.40 40.54,210.40 54.40,210.40 54.40,230.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0297" type="building" color="176,164,148" fill="1" layer="1" shape="56.40,32.40 56.40,24.33 60.24,21.98 72.94,16.73 76.40,15.90 76.40,32.40 56.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0298" type="building" color="176,164,148" fill="1" layer="1" shape="56.40,34.40 76.40,34.40 76.40,54.40 56.40,54.40 56.40,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0299" type="building" color="176,164,148" fill="1" layer="1" shape="56.40,210.40 76.40,210.40 76.40,230.40 56.40,230.40 56.40,210.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0300" type="building" color="176,164,148" fill="1" layer="1" shape="76.40,252.40 65.54,252.40 56.40,237.05 56.40,232.40 76.40,232.40 76.40,252.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0301" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,32.40 78.40,15.42 86.30,13.52 98.40,12.56 98.40,32.40 78.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0302" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,232.40 98.40,232.40 98.40,252.40 78.40,252.40 78.40,232.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0303" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,254.40 98.40,254.40 98.40,274.40 78.40,274.40 78.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0304" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,288.60 78.40,276.40 98.40,276.40 98.40,288.60 78.40,288.60">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0305" type="building" color="176,164,148" fill="1" layer="1" shape="100.40,12.40 120.40,12.40 120.40,32.40 100.40,32.40 100.40,12.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0306" type="building" color="176,164,148" fill="1" layer="1" shape="100.40,254.40 120.40,254.40 120.40,274.40 100.40,274.40 100.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0307" type="building" color="176,164,148" fill="1" layer="1" shape="120.40,276.40 120.40,288.60 100.40,288.60 100.40,276.40 120.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0308" type="building" color="176,164,148" fill="1" layer="1" shape="122.40,32.40 122.40,12.40 142.40,12.40 142.40,32.40 122.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0309" type="building" color="176,164,148" fill="1" layer="1" shape="122.40,254.40 142.40,254.40 142.40,274.40 122.40,274.40 122.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0310" type="building" color="176,164,148" fill="1" layer="1" shape="142.40,276.40 142.40,288.60 122.40,288.60 122.40,276.40 142.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0311" type="building" color="176,164,148" fill="1" layer="1" shape="144.40,32.40 144.40,12.40 164.40,12.40 164.40,32.40 144.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0312" type="building" color="176,164,148" fill="1" layer="1" shape="144.40,254.40 164.40,254.40 164.40,274.40 144.40,274.40 144.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0313" type="building" color="176,164,148" fill="1" layer="1" shape="164.40,276.40 164.40,288.60 144.40,288.60 144.40,276.40 164.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0314" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,32.40 166.40,12.40 186.40,12.40 186.40,32.40 166.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0315" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,122.40 186.40,122.40 186.40,142.40 166.40,142.40 166.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0316" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,144.40 186.40,144.40 186.40,164.40 166.40,164.40 166.40,144.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0317" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,166.40 186.40,166.40 186.40,186.40 166.40,186.40 166.40,166.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0318" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,188.40 186.40,188.40 186.40,208.40 166.40,208.40 166.40,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0319" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,210.40 186.40,210.40 186.40,230.40 166.40,230.40 166.40,210.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0320" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,232.40 186.40,232.40 186.40,252.40 166.40,252.40 166.40,232.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0321" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,254.40 186.40,254.40 186.40,274.40 166.40,274.40 166.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0322" type="building" color="176,164,148" fill="1" layer="1" shape="186.40,276.40 186.40,288.60 166.40,288.60 166.40,276.40 186.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0323" type="building" color="176,164,148" fill="1" layer="1" shape="188.40,32.40 188.40,12.40 208.40,12.40 208.40,32.40 188.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0324" type="building" color="176,164,148" fill="1" layer="1" shape="208.40,122.40 208.40,139.80 200.99,140.17 197.13,141.46 195.80,142.40 188.40,142.40 188.40,122.40 208.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0325" type="building" color="176,164,148" fill="1" layer="1" shape="210.40,32.40 210.40,12.40 230.40,12.40 230.40,32.40 210.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0326" type="building" color="176,164,148" fill="1" layer="1" shape="230.40,122.40 230.40,139.80 210.40,139.80 210.40,122.40 230.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0327" type="building" color="176,164,148" fill="1" layer="1" shape="232.40,32.40 232.40,12.40 252.40,12.40 252.40,32.40 232.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0328" type="building" color="176,164,148" fill="1" layer="1" shape="252.40,122.40 252.40,139.80 232.40,139.80 232.40,122.40 252.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0329" type="building" color="176,164,148" fill="1" layer="1" shape="254.40,32.40 254.40,12.40 274.40,12.40 274.40,32.40 254.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0330" type="building" color="176,164,148" fill="1" layer="1" shape="274.40,122.40 274.40,139.80 254.40,139.80 254.40,122.40 274.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0331" type="building" color="176,164,148" fill="1" layer="1" shape="276.40,32.40 276.40,12.40 296.40,12.40 296.40,32.40 276.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0332" type="building" color="176,164,148" fill="1" layer="1" shape="296.40,122.40 296.40,139.80 276.40,139.80 276.40,122.40 296.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0333" type="building" color="176,164,148" fill="1" layer="1" shape="298.40,32.40 298.40,12.40 318.40,12.40 318.40,32.40 298.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0334" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,122.40 318.40,139.80 298.40,139.80 298.40,122.40 318.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0335" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,32.40 320.40,12.40 340.40,12.40 340.40,32.40 320.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0336" type="building" color="176,164,148" fill="1" layer="1" shape="340.40,122.40 340.40,139.80 320.40,139.80 320.40,122.40 340.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0337" type="building" color="176,164,148" fill="1" layer="1" shape="342.40,32.40 342.40,12.40 362.40,12.40 362.40,32.40 342.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0338" type="building" color="176,164,148" fill="1" layer="1" shape="362.40,122.40 362.40,139.80 342.40,139.80 342.40,122.40 362.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0339" type="building" color="176,164,148" fill="1" layer="1" shape="364.40,32.40 364.40,12.40 384.40,12.40 384.40,32.40 364.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0340" type="building" color="176,164,148" fill="1" layer="1" shape="384.40,122.40 384.40,139.80 364.40,139.80 364.40,122.40 384.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0341" type="building" color="176,164,148" fill="1" layer="1" shape="386.40,32.40 386.40,12.40 406.40,12.40 406.40,32.40 386.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0342" type="building" color="176,164,148" fill="1" layer="1" shape="406.40,122.40 406.40,139.80 386.40,139.80 386.40,122.40 406.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0343" type="building" color="176,164,148" fill="1" layer="1" shape="408.40,32.40 408.40,12.40 428.40,12.40 428.40,32.40 408.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0344" type="building" color="176,164,148" fill="1" layer="1" shape="428.40,122.40 428.40,139.80 408.40,139.80 408.40,122.40 428.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0345" type="building" color="176,164,148" fill="1" layer="1" shape="430.40,32.40 430.40,12.40 450.40,12.40 450.40,32.40 430.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0346" type="building" color="176,164,148" fill="1" layer="1" shape="450.40,122.40 450.40,139.80 430.40,139.80 430.40,122.40 450.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0347" type="building" color="176,164,148" fill="1" layer="1" shape="452.40,32.40 452.40,12.40 472.40,12.40 472.40,32.40 452.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0348" type="building" color="176,164,148" fill="1" layer="1" shape="472.40,122.40 472.40,139.80 452.40,139.80 452.40,122.40 472.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0349" type="building" color="176,164,148" fill="1" layer="1" shape="474.40,32.40 474.40,12.40 494.40,12.40 494.40,32.40 474.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0350" type="building" color="176,164,148" fill="1" layer="1" shape="494.40,122.40 494.40,139.80 474.40,139.80 474.40,122.40 494.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0351" type="building" color="176,164,148" fill="1" layer="1" shape="496.40,32.40 496.40,12.40 516.40,12.40 516.40,32.40 496.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0352" type="building" color="176,164,148" fill="1" layer="1" shape="516.40,122.40 516.40,139.80 496.40,139.80 496.40,122.40 516.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0353" type="building" color="176,164,148" fill="1" layer="1" shape="518.40,32.40 518.40,12.40 538.40,12.40 538.40,32.40 518.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0354" type="building" color="176,164,148" fill="1" layer="1" shape="538.40,122.40 538.40,139.80 518.40,139.80 518.40,122.40 538.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0355" type="building" color="176,164,148" fill="1" layer="1" shape="540.40,32.40 540.40,12.40 560.40,12.40 560.40,32.40 540.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0356" type="building" color="176,164,148" fill="1" layer="1" shape="560.40,122.40 560.40,139.80 540.40,139.80 540.40,122.40 560.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0357" type="building" color="176,164,148" fill="1" layer="1" shape="562.40,32.40 562.40,12.40 582.40,12.40 582.40,32.40 562.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0358" type="building" color="176,164,148" fill="1" layer="1" shape="582.40,122.40 582.40,139.80 562.40,139.80 562.40,122.40 582.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0359" type="building" color="176,164,148" fill="1" layer="1" shape="584.40,32.40 584.40,12.40 604.40,12.40 604.40,32.40 584.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0360" type="building" color="176,164,148" fill="1" layer="1" shape="604.40,122.40 604.40,139.80 584.40,139.80 584.40,122.40 604.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0361" type="building" color="176,164,148" fill="1" layer="1" shape="606.40,32.40 606.40,12.40 626.40,12.40 626.40,32.40 606.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0362" type="building" color="176,164,148" fill="1" layer="1" shape="626.40,122.40 626.40,139.80 606.40,139.80 606.40,122.40 626.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0363" type="building" color="176,164,148" fill="1" layer="1" shape="628.40,32.40 628.40,12.40 648.40,12.40 648.40,32.40 628.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0364" type="building" color="176,164,148" fill="1" layer="1" shape="648.40,122.40 648.40,139.80 628.40,139.80 628.40,122.40 648.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0365" type="building" color="176,164,148" fill="1" layer="1" shape="650.40,32.40 650.40,12.40 670.40,12.40 670.40,32.40 650.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0366" type="building" color="176,164,148" fill="1" layer="1" shape="670.40,122.40 670.40,139.80 650.40,139.80 650.40,122.40 670.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0367" type="building" color="176,164,148" fill="1" layer="1" shape="672.40,32.40 672.40,12.40 692.40,12.40 692.40,32.40 672.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0368" type="building" color="176,164,148" fill="1" layer="1" shape="692.40,122.40 692.40,139.80 672.40,139.80 672.40,122.40 692.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0369" type="building" color="176,164,148" fill="1" layer="1" shape="694.40,32.40 694.40,12.40 714.40,12.40 714.40,32.40 694.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0370" type="building" color="176,164,148" fill="1" layer="1" shape="714.40,142.40 704.20,142.40 702.87,141.46 699.01,140.17 694.40,139.80 694.40,122.40 714.40,122.40 714.40,142.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0371" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,32.40 716.40,12.40 736.40,12.40 736.40,32.40 716.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0372" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,122.40 736.40,122.40 736.40,142.40 716.40,142.40 716.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0373" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,144.40 736.40,144.40 736.40,164.40 716.40,164.40 716.40,144.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0374" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,166.40 736.40,166.40 736.40,186.40 716.40,186.40 716.40,166.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0375" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,188.40 736.40,188.40 736.40,208.40 716.40,208.40 716.40,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0376" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,210.40 736.40,210.40 736.40,230.40 716.40,230.40 716.40,210.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0377" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,232.40 736.40,232.40 736.40,252.40 716.40,252.40 716.40,232.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0378" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,254.40 736.40,254.40 736.40,274.40 716.40,274.40 716.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0379" type="building" color="176,164,148" fill="1" layer="1" shape="736.40,276.40 736.40,288.60 716.40,288.60 716.40,276.40 736.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0380" type="building" color="176,164,148" fill="1" layer="1" shape="738.40,32.40 738.40,12.40 758.40,12.40 758.40,32.40 738.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0381" type="building" color="176,164,148" fill="1" layer="1" shape="738.40,254.40 758.40,254.40 758.40,274.40 738.40,274.40 738.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0382" type="building" color="176,164,148" fill="1" layer="1" shape="758.40,276.40 758.40,288.60 738.40,288.60 738.40,276.40 758.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0383" type="building" color="176,164,148" fill="1" layer="1" shape="760.40,32.40 760.40,12.40 780.40,12.40 780.40,32.40 760.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0384" type="building" color="176,164,148" fill="1" layer="1" shape="760.40,254.40 780.40,254.40 780.40,274.40 760.40,274.40 760.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0385" type="building" color="176,164,148" fill="1" layer="1" shape="780.40,276.40 780.40,288.60 760.40,288.60 760.40,276.40 780.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0386" type="building" color="176,164,148" fill="1" layer="1" shape="782.40,32.40 782.40,12.40 802.40,12.62 802.40,32.40 782.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0387" type="building" color="176,164,148" fill="1" layer="1" shape="782.40,254.40 802.40,254.40 802.40,274.40 782.40,274.40 782.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0388" type="building" color="176,164,148" fill="1" layer="1" shape="802.40,276.40 802.40,288.60 782.40,288.60 782.40,276.40 802.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0389" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,32.40 804.40,12.78 813.70,13.52 824.40,16.09 824.40,32.40 804.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0390" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,232.40 824.40,232.40 824.40,252.40 804.40,252.40 804.40,232.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0391" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,254.40 824.40,254.40 824.40,274.40 804.40,274.40 804.40,254.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0392" type="building" color="176,164,148" fill="1" layer="1" shape="824.40,276.40 824.40,286.94 823.82,288.35 804.40,288.60 804.40,276.40 824.40,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0393" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,32.40 826.40,16.57 839.76,21.98 846.40,26.05 846.40,32.40 826.40,32.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0394" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,34.40 846.40,34.40 846.40,54.40 826.40,54.40 826.40,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0395" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,188.40 846.40,188.40 846.40,208.40 826.40,208.40 826.40,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0396" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,210.40 846.40,210.40 846.40,230.40 826.40,230.40 826.40,210.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0397" type="building" color="176,164,148" fill="1" layer="1" shape="846.37,232.40 834.46,252.40 826.40,252.40 826.40,232.40 846.37,232.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0398" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,34.40 857.61,34.40 861.92,38.08 868.40,45.67 868.40,54.40 848.40,54.40 848.40,34.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0399" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,56.40 868.40,56.40 868.40,76.40 848.40,76.40 848.40,56.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0400" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,166.40 868.40,166.40 868.40,186.40 848.40,186.40 848.40,166.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0401" type="building" color="176,164,148" fill="1" layer="1" shape="868.40,188.40 868.40,195.38 860.65,208.40 848.40,208.40 848.40,188.40 868.40,188.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0402" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,56.40 875.67,56.40 878.02,60.24 883.27,72.94 884.10,76.40 870.40,76.40 870.40,56.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0403" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,78.40 884.58,78.40 886.48,86.30 887.44,98.40 870.40,98.40 870.40,78.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0404" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,100.40 887.60,100.40 887.60,120.40 870.40,120.40 870.40,100.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0405" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,122.40 887.60,122.40 887.60,142.40 870.40,142.40 870.40,122.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0406" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,144.40 887.60,144.40 887.32,164.19 870.40,164.40 870.40,144.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0407" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,166.40 885.65,166.40 873.75,186.40 870.40,186.40 870.40,166.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0408" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,228.30 12.40,228.30 12.40,208.30 23.92,208.30 32.40,222.53 32.40,228.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0409" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,250.30 12.40,250.30 12.40,230.30 32.40,230.30 32.40,250.30">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0410" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,272.30 12.40,272.30 12.40,252.30 32.40,252.30 32.40,272.30">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0411" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,274.30 32.40,288.60 12.40,288.60 12.40,274.30 32.40,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0412" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,230.30 37.02,230.30 48.92,250.30 34.40,250.30 34.40,230.30">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0413" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,252.30 50.11,252.30 54.40,259.50 54.40,272.30 34.40,272.30 34.40,252.30">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0414" type="building" color="176,164,148" fill="1" layer="1" shape="54.40,274.30 54.40,288.60 34.40,288.60 34.40,274.30 54.40,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0415" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,441.40 12.40,441.40 12.68,435.81 21.61,421.40 32.40,421.40 32.40,441.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0416" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,463.40 12.40,463.40 12.40,443.40 32.40,443.40 32.40,463.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0417" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,485.40 12.40,485.40 12.40,465.40 32.40,465.40 32.40,485.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0418" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,507.40 13.02,507.40 12.40,499.61 12.40,487.40 32.40,487.40 32.40,507.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0419" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,529.40 17.70,529.40 16.73,527.06 13.52,513.70 13.18,509.40 32.40,509.40 32.40,529.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0420" type="building" color="176,164,148" fill="1" layer="1" shape="29.11,551.40 21.98,539.76 18.52,531.40 32.40,531.40 32.40,551.40 29.11,551.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0421" type="building" color="176,164,148" fill="1" layer="1" shape="54.40,397.40 35.90,397.40 47.80,377.40 54.40,377.40 54.40,397.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0422" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,419.40 34.71,399.40 54.40,399.40 54.40,419.40 34.40,419.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0423" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,421.40 54.40,421.40 54.40,441.40 34.40,441.40 34.40,421.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0424" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,531.40 54.40,531.40 54.40,551.40 34.40,551.40 34.40,531.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0425" type="building" color="176,164,148" fill="1" layer="1" shape="54.40,573.40 52.70,573.40 48.53,570.84 38.08,561.92 34.40,557.61 34.40,553.40 54.40,553.40 54.40,573.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0426" type="building" color="176,164,148" fill="1" layer="1" shape="76.40,353.40 62.09,353.40 68.69,342.28 70.74,333.40 76.40,333.40 76.40,353.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0427" type="building" color="176,164,148" fill="1" layer="1" shape="56.40,375.40 56.40,362.95 60.90,355.40 76.40,355.40 76.40,375.40 56.40,375.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0428" type="building" color="176,164,148" fill="1" layer="1" shape="56.40,377.40 76.40,377.40 76.40,397.40 56.40,397.40 56.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0429" type="building" color="176,164,148" fill="1" layer="1" shape="56.40,553.40 76.40,553.40 76.40,573.40 56.40,573.40 56.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0430" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,311.40 98.40,311.40 98.40,331.40 78.40,331.40 78.40,311.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0431" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,333.40 98.40,333.40 98.40,353.40 78.40,353.40 78.40,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0432" type="building" color="176,164,148" fill="1" layer="1" shape="78.40,553.40 98.40,553.40 98.40,573.40 78.40,573.40 78.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0433" type="building" color="176,164,148" fill="1" layer="1" shape="98.40,575.40 98.40,587.44 86.30,586.48 78.40,584.58 78.40,575.40 98.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0434" type="building" color="176,164,148" fill="1" layer="1" shape="100.40,331.40 100.40,311.40 120.40,311.40 120.40,331.40 100.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0435" type="building" color="176,164,148" fill="1" layer="1" shape="100.40,553.40 120.40,553.40 120.40,573.40 100.40,573.40 100.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0436" type="building" color="176,164,148" fill="1" layer="1" shape="100.40,587.60 100.40,575.40 120.40,575.40 120.40,587.60 100.40,587.60">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0437" type="building" color="176,164,148" fill="1" layer="1" shape="122.40,331.40 122.40,311.40 142.40,311.40 142.40,331.40 122.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0438" type="building" color="176,164,148" fill="1" layer="1" shape="122.40,553.40 142.40,553.40 142.40,573.40 122.40,573.40 122.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0439" type="building" color="176,164,148" fill="1" layer="1" shape="142.40,575.40 142.40,587.60 122.40,587.60 122.40,575.40 142.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0440" type="building" color="176,164,148" fill="1" layer="1" shape="144.40,331.40 144.40,311.40 164.40,311.40 164.40,331.40 144.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0441" type="building" color="176,164,148" fill="1" layer="1" shape="144.40,553.40 164.40,553.40 164.40,573.40 144.40,573.40 144.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0442" type="building" color="176,164,148" fill="1" layer="1" shape="164.40,575.40 164.40,587.60 144.40,587.60 144.40,575.40 164.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0443" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,331.40 166.40,311.40 186.40,311.40 186.40,331.40 166.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0444" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,333.40 186.40,333.40 186.40,353.40 166.40,353.40 166.40,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0445" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,355.40 186.40,355.40 186.40,375.40 166.40,375.40 166.40,355.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0446" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,377.40 186.40,377.40 186.40,397.40 166.40,397.40 166.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0447" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,399.40 186.40,399.40 186.40,419.40 166.40,419.40 166.40,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0448" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,421.40 186.40,421.40 186.40,441.40 166.40,441.40 166.40,421.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0449" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,443.40 186.40,443.40 186.40,463.40 166.40,463.40 166.40,443.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0450" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,465.40 186.40,465.40 186.40,485.40 166.40,485.40 166.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0451" type="building" color="176,164,148" fill="1" layer="1" shape="166.40,553.40 186.40,553.40 186.40,573.40 166.40,573.40 166.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0452" type="building" color="176,164,148" fill="1" layer="1" shape="186.40,575.40 186.40,587.60 166.40,587.60 166.40,575.40 186.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0453" type="building" color="176,164,148" fill="1" layer="1" shape="188.40,465.40 208.40,465.40 208.40,485.40 188.40,485.40 188.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0454" type="building" color="176,164,148" fill="1" layer="1" shape="188.40,553.40 208.40,553.40 208.40,573.40 188.40,573.40 188.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0455" type="building" color="176,164,148" fill="1" layer="1" shape="208.40,575.40 208.40,587.60 188.40,587.60 188.40,575.40 208.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0456" type="building" color="176,164,148" fill="1" layer="1" shape="210.40,465.40 230.40,465.40 230.40,485.40 210.40,485.40 210.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0457" type="building" color="176,164,148" fill="1" layer="1" shape="210.40,553.40 230.40,553.40 230.40,573.40 210.40,573.40 210.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0458" type="building" color="176,164,148" fill="1" layer="1" shape="230.40,575.40 230.40,587.60 210.40,587.60 210.40,575.40 230.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0459" type="building" color="176,164,148" fill="1" layer="1" shape="232.40,465.40 252.40,465.40 252.40,485.40 232.40,485.40 232.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0460" type="building" color="176,164,148" fill="1" layer="1" shape="232.40,553.40 252.40,553.40 252.40,573.40 232.40,573.40 232.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0461" type="building" color="176,164,148" fill="1" layer="1" shape="252.40,575.40 252.40,587.60 232.40,587.60 232.40,575.40 252.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0462" type="building" color="176,164,148" fill="1" layer="1" shape="254.40,465.40 274.40,465.40 274.40,485.40 254.40,485.40 254.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0463" type="building" color="176,164,148" fill="1" layer="1" shape="254.40,553.40 274.40,553.40 274.40,573.40 254.40,573.40 254.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0464" type="building" color="176,164,148" fill="1" layer="1" shape="274.40,575.40 274.40,587.60 254.40,587.60 254.40,575.40 274.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0465" type="building" color="176,164,148" fill="1" layer="1" shape="276.40,465.40 296.40,465.40 296.40,485.40 276.40,485.40 276.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0466" type="building" color="176,164,148" fill="1" layer="1" shape="276.40,553.40 296.40,553.40 296.40,573.40 276.40,573.40 276.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0467" type="building" color="176,164,148" fill="1" layer="1" shape="296.40,575.40 296.40,587.60 276.40,587.60 276.40,575.40 296.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0468" type="building" color="176,164,148" fill="1" layer="1" shape="298.40,465.40 318.40,465.40 318.40,485.40 298.40,485.40 298.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0469" type="building" color="176,164,148" fill="1" layer="1" shape="298.40,553.40 318.40,553.40 318.40,573.40 298.40,573.40 298.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0470" type="building" color="176,164,148" fill="1" layer="1" shape="318.40,575.40 318.40,587.60 298.40,587.60 298.40,575.40 318.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0471" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,465.40 340.40,465.40 340.40,485.40 320.40,485.40 320.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0472" type="building" color="176,164,148" fill="1" layer="1" shape="320.40,553.40 340.40,553.40 340.40,573.40 320.40,573.40 320.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0473" type="building" color="176,164,148" fill="1" layer="1" shape="340.40,575.40 340.40,587.60 320.40,587.60 320.40,575.40 340.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0474" type="building" color="176,164,148" fill="1" layer="1" shape="342.40,465.40 362.40,465.40 362.40,485.40 342.40,485.40 342.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0475" type="building" color="176,164,148" fill="1" layer="1" shape="342.40,553.40 362.40,553.40 362.40,573.40 342.40,573.40 342.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0476" type="building" color="176,164,148" fill="1" layer="1" shape="362.40,575.40 362.40,587.60 342.40,587.60 342.40,575.40 362.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0477" type="building" color="176,164,148" fill="1" layer="1" shape="364.40,465.40 384.40,465.40 384.40,485.40 364.40,485.40 364.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0478" type="building" color="176,164,148" fill="1" layer="1" shape="364.40,553.40 384.40,553.40 384.40,573.40 364.40,573.40 364.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0479" type="building" color="176,164,148" fill="1" layer="1" shape="384.40,575.40 384.40,587.60 364.40,587.60 364.40,575.40 384.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0480" type="building" color="176,164,148" fill="1" layer="1" shape="386.40,465.40 406.40,465.40 406.40,485.40 386.40,485.40 386.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0481" type="building" color="176,164,148" fill="1" layer="1" shape="386.40,553.40 406.40,553.40 406.40,573.40 386.40,573.40 386.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0482" type="building" color="176,164,148" fill="1" layer="1" shape="406.40,575.40 406.40,587.60 386.40,587.60 386.40,575.40 406.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0483" type="building" color="176,164,148" fill="1" layer="1" shape="408.40,465.40 428.40,465.40 428.40,485.40 408.40,485.40 408.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0484" type="building" color="176,164,148" fill="1" layer="1" shape="408.40,553.40 428.40,553.40 428.40,573.40 408.40,573.40 408.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0485" type="building" color="176,164,148" fill="1" layer="1" shape="428.40,575.40 428.40,587.60 408.40,587.60 408.40,575.40 428.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0486" type="building" color="176,164,148" fill="1" layer="1" shape="430.40,465.40 450.40,465.40 450.40,485.40 430.40,485.40 430.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0487" type="building" color="176,164,148" fill="1" layer="1" shape="430.40,553.40 450.40,553.40 450.40,573.40 430.40,573.40 430.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0488" type="building" color="176,164,148" fill="1" layer="1" shape="450.40,575.40 450.40,587.60 430.40,587.60 430.40,575.40 450.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0489" type="building" color="176,164,148" fill="1" layer="1" shape="452.40,465.40 472.40,465.40 472.40,485.40 452.40,485.40 452.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0490" type="building" color="176,164,148" fill="1" layer="1" shape="452.40,553.40 472.40,553.40 472.40,573.40 452.40,573.40 452.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0491" type="building" color="176,164,148" fill="1" layer="1" shape="472.40,575.40 472.40,587.60 452.40,587.60 452.40,575.40 472.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0492" type="building" color="176,164,148" fill="1" layer="1" shape="474.40,465.40 494.40,465.40 494.40,485.40 474.40,485.40 474.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0493" type="building" color="176,164,148" fill="1" layer="1" shape="474.40,553.40 494.40,553.40 494.40,573.40 474.40,573.40 474.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0494" type="building" color="176,164,148" fill="1" layer="1" shape="494.40,575.40 494.40,587.60 474.40,587.60 474.40,575.40 494.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0495" type="building" color="176,164,148" fill="1" layer="1" shape="496.40,465.40 516.40,465.40 516.40,485.40 496.40,485.40 496.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0496" type="building" color="176,164,148" fill="1" layer="1" shape="496.40,553.40 516.40,553.40 516.40,573.40 496.40,573.40 496.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0497" type="building" color="176,164,148" fill="1" layer="1" shape="516.40,575.40 516.40,587.60 496.40,587.60 496.40,575.40 516.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0498" type="building" color="176,164,148" fill="1" layer="1" shape="518.40,465.40 538.40,465.40 538.40,485.40 518.40,485.40 518.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0499" type="building" color="176,164,148" fill="1" layer="1" shape="518.40,553.40 538.40,553.40 538.40,573.40 518.40,573.40 518.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0500" type="building" color="176,164,148" fill="1" layer="1" shape="538.40,575.40 538.40,587.60 518.40,587.60 518.40,575.40 538.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0501" type="building" color="176,164,148" fill="1" layer="1" shape="540.40,465.40 560.40,465.40 560.40,485.40 540.40,485.40 540.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0502" type="building" color="176,164,148" fill="1" layer="1" shape="540.40,553.40 560.40,553.40 560.40,573.40 540.40,573.40 540.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0503" type="building" color="176,164,148" fill="1" layer="1" shape="560.40,575.40 560.40,587.60 540.40,587.60 540.40,575.40 560.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0504" type="building" color="176,164,148" fill="1" layer="1" shape="562.40,465.40 582.40,465.40 582.40,485.40 562.40,485.40 562.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0505" type="building" color="176,164,148" fill="1" layer="1" shape="562.40,553.40 582.40,553.40 582.40,573.40 562.40,573.40 562.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0506" type="building" color="176,164,148" fill="1" layer="1" shape="582.40,575.40 582.40,587.60 562.40,587.60 562.40,575.40 582.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0507" type="building" color="176,164,148" fill="1" layer="1" shape="584.40,465.40 604.40,465.40 604.40,485.40 584.40,485.40 584.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0508" type="building" color="176,164,148" fill="1" layer="1" shape="584.40,553.40 604.40,553.40 604.40,573.40 584.40,573.40 584.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0509" type="building" color="176,164,148" fill="1" layer="1" shape="604.40,575.40 604.40,587.60 584.40,587.60 584.40,575.40 604.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0510" type="building" color="176,164,148" fill="1" layer="1" shape="606.40,465.40 626.40,465.40 626.40,485.40 606.40,485.40 606.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0511" type="building" color="176,164,148" fill="1" layer="1" shape="606.40,553.40 626.40,553.40 626.40,573.40 606.40,573.40 606.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0512" type="building" color="176,164,148" fill="1" layer="1" shape="626.40,575.40 626.40,587.60 606.40,587.60 606.40,575.40 626.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0513" type="building" color="176,164,148" fill="1" layer="1" shape="628.40,465.40 648.40,465.40 648.40,485.40 628.40,485.40 628.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0514" type="building" color="176,164,148" fill="1" layer="1" shape="628.40,553.40 648.40,553.40 648.40,573.40 628.40,573.40 628.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0515" type="building" color="176,164,148" fill="1" layer="1" shape="648.40,575.40 648.40,587.60 628.40,587.60 628.40,575.40 648.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0516" type="building" color="176,164,148" fill="1" layer="1" shape="650.40,465.40 670.40,465.40 670.40,485.40 650.40,485.40 650.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0517" type="building" color="176,164,148" fill="1" layer="1" shape="650.40,553.40 670.40,553.40 670.40,573.40 650.40,573.40 650.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0518" type="building" color="176,164,148" fill="1" layer="1" shape="670.40,575.40 670.40,587.60 650.40,587.60 650.40,575.40 670.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0519" type="building" color="176,164,148" fill="1" layer="1" shape="672.40,465.40 692.40,465.40 692.40,485.40 672.40,485.40 672.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0520" type="building" color="176,164,148" fill="1" layer="1" shape="672.40,553.40 692.40,553.40 692.40,573.40 672.40,573.40 672.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0521" type="building" color="176,164,148" fill="1" layer="1" shape="692.40,575.40 692.40,587.60 672.40,587.60 672.40,575.40 692.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0522" type="building" color="176,164,148" fill="1" layer="1" shape="694.40,463.40 694.40,460.20 699.01,459.83 702.71,458.60 706.18,456.18 708.54,452.87 709.79,449.15 710.20,443.40 714.40,443.40 714.40,463.40 694.40,463.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0523" type="building" color="176,164,148" fill="1" layer="1" shape="694.40,465.40 714.40,465.40 714.40,485.40 694.40,485.40 694.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0524" type="building" color="176,164,148" fill="1" layer="1" shape="694.40,553.40 714.40,553.40 714.40,573.40 694.40,573.40 694.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0525" type="building" color="176,164,148" fill="1" layer="1" shape="714.40,575.40 714.40,587.60 694.40,587.60 694.40,575.40 714.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0526" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,331.40 716.40,311.40 736.40,311.40 736.40,331.40 716.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0527" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,333.40 736.40,333.40 736.40,353.40 716.40,353.40 716.40,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0528" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,355.40 736.40,355.40 736.40,375.40 716.40,375.40 716.40,355.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0529" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,377.40 736.40,377.40 736.40,397.40 716.40,397.40 716.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0530" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,399.40 736.40,399.40 736.40,419.40 716.40,419.40 716.40,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0531" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,421.40 736.40,421.40 736.40,441.40 716.40,441.40 716.40,421.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0532" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,443.40 736.40,443.40 736.40,463.40 716.40,463.40 716.40,443.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0533" type="building" color="176,164,148" fill="1" layer="1" shape="716.40,553.40 736.40,553.40 736.40,573.40 716.40,573.40 716.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0534" type="building" color="176,164,148" fill="1" layer="1" shape="736.40,575.40 736.40,587.60 716.40,587.60 716.40,575.40 736.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0535" type="building" color="176,164,148" fill="1" layer="1" shape="738.40,331.40 738.40,311.40 758.40,311.40 758.40,331.40 738.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0536" type="building" color="176,164,148" fill="1" layer="1" shape="738.40,553.40 758.40,553.40 758.40,573.40 738.40,573.40 738.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0537" type="building" color="176,164,148" fill="1" layer="1" shape="758.40,575.40 758.40,587.60 738.40,587.60 738.40,575.40 758.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0538" type="building" color="176,164,148" fill="1" layer="1" shape="760.40,331.40 760.40,311.40 780.40,311.40 780.40,331.40 760.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0539" type="building" color="176,164,148" fill="1" layer="1" shape="760.40,553.40 780.40,553.40 780.40,573.40 760.40,573.40 760.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0540" type="building" color="176,164,148" fill="1" layer="1" shape="780.40,575.40 780.40,587.60 760.40,587.60 760.40,575.40 780.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0541" type="building" color="176,164,148" fill="1" layer="1" shape="782.40,331.40 782.40,311.40 802.40,311.40 802.40,331.40 782.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0542" type="building" color="176,164,148" fill="1" layer="1" shape="782.40,553.40 802.40,553.40 802.40,573.40 782.40,573.40 782.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0543" type="building" color="176,164,148" fill="1" layer="1" shape="802.40,575.40 802.40,587.38 782.40,587.60 782.40,575.40 802.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0544" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,331.40 804.40,311.40 822.10,311.40 823.79,311.75 824.40,312.91 824.40,331.40 804.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0545" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,333.40 824.40,333.40 824.40,353.40 804.40,353.40 804.40,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0546" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,355.40 824.40,355.40 824.40,375.40 804.40,375.40 804.40,355.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0547" type="building" color="176,164,148" fill="1" layer="1" shape="804.40,553.40 824.40,553.40 824.40,573.40 804.40,573.40 804.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0548" type="building" color="176,164,148" fill="1" layer="1" shape="824.40,575.40 824.40,583.91 813.70,586.48 804.40,587.22 804.40,575.40 824.40,575.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0549" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,355.40 839.10,355.40 846.40,367.66 846.40,375.40 826.40,375.40 826.40,355.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0550" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,377.40 846.40,377.40 846.40,397.40 826.40,397.40 826.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0551" type="building" color="176,164,148" fill="1" layer="1" shape="826.40,553.40 846.40,553.40 846.40,573.40 826.40,573.40 826.40,553.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0552" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,377.40 852.20,377.40 864.10,397.40 848.40,397.40 848.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0553" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,399.40 865.29,399.40 868.40,404.62 868.40,419.40 848.40,419.40 848.40,399.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0554" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,421.40 868.40,421.40 868.40,441.40 848.40,441.40 848.40,421.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0555" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,509.40 868.40,509.40 868.40,529.40 848.40,529.40 848.40,509.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0556" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,531.40 868.40,531.40 868.40,551.40 848.40,551.40 848.40,531.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0557" type="building" color="176,164,148" fill="1" layer="1" shape="848.40,572.72 848.40,553.40 868.40,553.40 868.40,554.33 861.92,561.92 851.47,570.84 848.40,572.72">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0558" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,421.40 878.39,421.40 882.13,428.28 886.78,435.47 887.43,435.82 887.60,441.40 870.40,441.40 870.40,421.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0559" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,443.40 887.60,443.40 887.60,463.40 870.40,463.40 870.40,443.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0560" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,465.40 887.60,465.40 887.60,485.40 870.40,485.40 870.40,465.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0561" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,487.40 887.60,487.40 887.60,499.61 886.98,507.40 870.40,507.40 870.40,487.40">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0562" type="building" color="176,164,148" fill="1" layer="1" shape="870.40,509.40 886.82,509.40 886.48,513.70 883.27,527.06 882.30,529.40 870.40,529.40 870.40,509.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0563" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,331.40 12.40,331.40 12.40,311.40 32.40,311.40 32.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0564" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,353.40 12.40,353.40 12.40,333.40 32.40,333.40 32.40,353.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0565" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,375.40 12.40,375.40 12.40,355.40 32.40,355.40 32.40,375.40">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0566" type="building" color="176,164,148" fill="1" layer="1" shape="32.40,377.40 20.54,397.40 12.40,397.40 12.40,377.40 32.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0567" type="building" color="176,164,148" fill="1" layer="1" shape="34.40,331.40 34.40,311.40 54.40,311.40 54.40,331.40 34.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0568" type="building" color="176,164,148" fill="1" layer="1" shape="54.40,333.40 54.40,340.50 46.72,353.40 34.40,353.40 34.40,333.40 54.40,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0569" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,180.20 210.20,180.20 210.20,160.20 230.20,160.20 230.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0570" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,202.20 210.20,202.20 210.20,182.20 230.20,182.20 230.20,202.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0571" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,224.20 210.20,224.20 210.20,204.20 230.20,204.20 230.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0572" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,246.20 210.20,246.20 210.20,226.20 230.20,226.20 230.20,246.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0573" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,268.20 210.20,268.20 210.20,248.20 230.20,248.20 230.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0574" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,270.20 230.20,286.10 212.27,286.10 210.20,284.03 210.20,270.20 230.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0575" type="building" color="176,164,148" fill="1" layer="1" shape="232.20,180.20 232.20,160.20 252.20,160.20 252.20,180.20 232.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0576" type="building" color="176,164,148" fill="1" layer="1" shape="252.20,270.20 252.20,286.10 232.20,286.10 232.20,270.20 252.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0577" type="building" color="176,164,148" fill="1" layer="1" shape="254.20,180.20 254.20,160.20 274.20,160.20 274.20,180.20 254.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0578" type="building" color="176,164,148" fill="1" layer="1" shape="274.20,270.20 274.20,286.10 254.20,286.10 254.20,270.20 274.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.50"/>
    </poly>
    <poly id="building_0579" type="building" color="176,164,148" fill="1" layer="1" shape="276.20,180.20 276.20,160.20 296.20,160.20 296.20,180.20 276.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0580" type="building" color="176,164,148" fill="1" layer="1" shape="276.20,248.20 296.20,248.20 296.20,268.20 276.20,268.20 276.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0581" type="building" color="176,164,148" fill="1" layer="1" shape="296.20,270.20 296.20,282.90 288.12,283.20 280.18,285.91 276.20,286.10 276.20,270.20 296.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0582" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,180.20 298.20,160.20 312.73,160.20 314.80,162.27 314.80,180.20 298.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0583" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,182.20 314.80,182.20 314.80,202.20 298.20,202.20 298.20,182.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0584" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,204.20 314.80,204.20 314.80,224.20 298.20,224.20 298.20,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0585" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,226.20 314.80,226.20 314.80,246.20 298.20,246.20 298.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0586" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,248.20 314.80,248.20 314.80,268.20 298.20,268.20 298.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0587" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,270.20 314.80,270.20 314.80,281.33 313.23,282.90 298.20,282.90 298.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0588" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,333.90 210.20,333.90 210.20,319.17 212.27,317.10 230.20,317.10 230.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0589" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,355.90 210.20,355.90 210.20,335.90 230.20,335.90 230.20,355.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0590" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,377.90 210.20,377.90 210.20,357.90 230.20,357.90 230.20,377.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0591" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,399.90 210.20,399.90 210.20,379.90 230.20,379.90 230.20,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0592" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,421.90 210.20,421.90 210.20,401.90 230.20,401.90 230.20,421.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0593" type="building" color="176,164,148" fill="1" layer="1" shape="230.20,423.90 230.20,439.80 210.20,439.80 210.20,423.90 230.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0594" type="building" color="176,164,148" fill="1" layer="1" shape="232.20,333.90 232.20,317.10 236.99,316.78 244.82,314.09 252.20,313.90 252.20,333.90 232.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0595" type="building" color="176,164,148" fill="1" layer="1" shape="252.20,423.90 252.20,439.80 232.20,439.80 232.20,423.90 252.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0596" type="building" color="176,164,148" fill="1" layer="1" shape="254.20,333.90 254.20,313.90 274.20,313.90 274.20,333.90 254.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0597" type="building" color="176,164,148" fill="1" layer="1" shape="274.20,423.90 274.20,439.80 254.20,439.80 254.20,423.90 274.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0598" type="building" color="176,164,148" fill="1" layer="1" shape="276.20,333.90 276.20,313.90 296.20,313.90 296.20,333.90 276.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0599" type="building" color="176,164,148" fill="1" layer="1" shape="296.20,423.90 296.20,439.80 276.20,439.80 276.20,423.90 296.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0600" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,333.90 298.20,313.90 312.43,313.90 314.80,317.95 314.80,333.90 298.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0601" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,335.90 314.80,335.90 314.80,355.90 298.20,355.90 298.20,335.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0602" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,357.90 314.80,357.90 314.80,377.90 298.20,377.90 298.20,357.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0603" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,379.90 314.80,379.90 314.80,399.90 298.20,399.90 298.20,379.90">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0604" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,401.90 314.80,401.90 314.80,421.90 298.20,421.90 298.20,401.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0605" type="building" color="176,164,148" fill="1" layer="1" shape="298.20,423.90 314.80,423.90 314.80,437.73 312.73,439.80 298.20,439.80 298.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0606" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,180.20 335.20,180.20 335.20,162.27 337.27,160.20 355.20,160.20 355.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0607" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,202.20 335.20,202.20 335.20,182.20 355.20,182.20 355.20,202.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0608" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,224.20 335.20,224.20 335.20,204.20 355.20,204.20 355.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0609" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,246.20 335.20,246.20 335.20,226.20 355.20,226.20 355.20,246.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0610" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,268.20 335.20,268.20 335.20,248.20 355.20,248.20 355.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0611" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,270.20 355.20,286.10 337.57,286.10 335.20,282.05 335.20,270.20 355.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0612" type="building" color="176,164,148" fill="1" layer="1" shape="357.20,180.20 357.20,160.20 377.20,160.20 377.20,180.20 357.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0613" type="building" color="176,164,148" fill="1" layer="1" shape="377.20,270.20 377.20,286.10 357.20,286.10 357.20,270.20 377.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0614" type="building" color="176,164,148" fill="1" layer="1" shape="379.20,180.20 379.20,160.20 399.20,160.20 399.20,180.20 379.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0615" type="building" color="176,164,148" fill="1" layer="1" shape="399.20,270.20 399.20,286.10 379.20,286.10 379.20,270.20 399.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0616" type="building" color="176,164,148" fill="1" layer="1" shape="401.20,180.20 401.20,160.20 421.20,160.20 421.20,180.20 401.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0617" type="building" color="176,164,148" fill="1" layer="1" shape="401.20,248.20 421.20,248.20 421.20,268.20 401.20,268.20 401.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0618" type="building" color="176,164,148" fill="1" layer="1" shape="421.20,270.20 421.20,282.90 413.12,283.20 405.18,285.91 401.20,286.10 401.20,270.20 421.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0619" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,180.20 423.20,160.20 437.73,160.20 439.80,162.27 439.80,180.20 423.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0620" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,182.20 439.80,182.20 439.80,202.20 423.20,202.20 423.20,182.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0621" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,204.20 439.80,204.20 439.80,224.20 423.20,224.20 423.20,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0622" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,226.20 439.80,226.20 439.80,246.20 423.20,246.20 423.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0623" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,248.20 439.80,248.20 439.80,268.20 423.20,268.20 423.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0624" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,270.20 439.80,270.20 439.80,281.33 438.23,282.90 423.20,282.90 423.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0625" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,333.90 335.20,333.90 335.20,318.67 336.77,317.10 355.20,317.10 355.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0626" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,355.90 335.20,355.90 335.20,335.90 355.20,335.90 355.20,355.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0627" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,377.90 335.20,377.90 335.20,357.90 355.20,357.90 355.20,377.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0628" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,399.90 335.20,399.90 335.20,379.90 355.20,379.90 355.20,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0629" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,421.90 335.20,421.90 335.20,401.90 355.20,401.90 355.20,421.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0630" type="building" color="176,164,148" fill="1" layer="1" shape="355.20,423.90 355.20,439.80 337.27,439.80 335.20,437.73 335.20,423.90 355.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0631" type="building" color="176,164,148" fill="1" layer="1" shape="357.20,333.90 357.20,317.10 361.99,316.78 369.82,314.09 377.20,313.90 377.20,333.90 357.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0632" type="building" color="176,164,148" fill="1" layer="1" shape="377.20,423.90 377.20,439.80 357.20,439.80 357.20,423.90 377.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0633" type="building" color="176,164,148" fill="1" layer="1" shape="379.20,333.90 379.20,313.90 399.20,313.90 399.20,333.90 379.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0634" type="building" color="176,164,148" fill="1" layer="1" shape="399.20,423.90 399.20,439.80 379.20,439.80 379.20,423.90 399.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0635" type="building" color="176,164,148" fill="1" layer="1" shape="401.20,333.90 401.20,313.90 421.20,313.90 421.20,333.90 401.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0636" type="building" color="176,164,148" fill="1" layer="1" shape="421.20,423.90 421.20,439.80 401.20,439.80 401.20,423.90 421.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0637" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,333.90 423.20,313.90 437.43,313.90 439.80,317.95 439.80,333.90 423.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0638" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,335.90 439.80,335.90 439.80,355.90 423.20,355.90 423.20,335.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0639" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,357.90 439.80,357.90 439.80,377.90 423.20,377.90 423.20,357.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0640" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,379.90 439.80,379.90 439.80,399.90 423.20,399.90 423.20,379.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0641" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,401.90 439.80,401.90 439.80,421.90 423.20,421.90 423.20,401.90">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0642" type="building" color="176,164,148" fill="1" layer="1" shape="423.20,423.90 439.80,423.90 439.80,437.73 437.73,439.80 423.20,439.80 423.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0643" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,180.20 460.20,180.20 460.20,162.27 462.27,160.20 480.20,160.20 480.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0644" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,202.20 460.20,202.20 460.20,182.20 480.20,182.20 480.20,202.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0645" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,224.20 460.20,224.20 460.20,204.20 480.20,204.20 480.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0646" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,246.20 460.20,246.20 460.20,226.20 480.20,226.20 480.20,246.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0647" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,268.20 460.20,268.20 460.20,248.20 480.20,248.20 480.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.50"/>
    </poly>
    <poly id="building_0648" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,270.20 480.20,286.10 462.57,286.10 460.20,282.05 460.20,270.20 480.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0649" type="building" color="176,164,148" fill="1" layer="1" shape="482.20,180.20 482.20,160.20 502.20,160.20 502.20,180.20 482.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0650" type="building" color="176,164,148" fill="1" layer="1" shape="502.20,270.20 502.20,286.10 482.20,286.10 482.20,270.20 502.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0651" type="building" color="176,164,148" fill="1" layer="1" shape="504.20,180.20 504.20,160.20 524.20,160.20 524.20,180.20 504.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0652" type="building" color="176,164,148" fill="1" layer="1" shape="524.20,270.20 524.20,286.10 504.20,286.10 504.20,270.20 524.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0653" type="building" color="176,164,148" fill="1" layer="1" shape="526.20,180.20 526.20,160.20 546.20,160.20 546.20,180.20 526.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0654" type="building" color="176,164,148" fill="1" layer="1" shape="526.20,248.20 546.20,248.20 546.20,268.20 526.20,268.20 526.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0655" type="building" color="176,164,148" fill="1" layer="1" shape="546.20,270.20 546.20,282.90 538.12,283.20 530.18,285.91 526.20,286.10 526.20,270.20 546.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0656" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,180.20 548.20,160.20 562.73,160.20 564.80,162.27 564.80,180.20 548.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0657" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,182.20 564.80,182.20 564.80,202.20 548.20,202.20 548.20,182.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0658" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,204.20 564.80,204.20 564.80,224.20 548.20,224.20 548.20,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0659" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,226.20 564.80,226.20 564.80,246.20 548.20,246.20 548.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0660" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,248.20 564.80,248.20 564.80,268.20 548.20,268.20 548.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0661" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,270.20 564.80,270.20 564.80,281.33 563.23,282.90 548.20,282.90 548.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0662" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,333.90 460.20,333.90 460.20,318.67 461.77,317.10 480.20,317.10 480.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0663" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,355.90 460.20,355.90 460.20,335.90 480.20,335.90 480.20,355.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0664" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,377.90 460.20,377.90 460.20,357.90 480.20,357.90 480.20,377.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0665" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,399.90 460.20,399.90 460.20,379.90 480.20,379.90 480.20,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.00"/>
    </poly>
    <poly id="building_0666" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,421.90 460.20,421.90 460.20,401.90 480.20,401.90 480.20,421.90">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0667" type="building" color="176,164,148" fill="1" layer="1" shape="480.20,423.90 480.20,439.80 462.27,439.80 460.20,437.73 460.20,423.90 480.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0668" type="building" color="176,164,148" fill="1" layer="1" shape="482.20,333.90 482.20,317.10 486.99,316.78 494.82,314.09 502.20,313.90 502.20,333.90 482.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0669" type="building" color="176,164,148" fill="1" layer="1" shape="502.20,423.90 502.20,439.80 482.20,439.80 482.20,423.90 502.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0670" type="building" color="176,164,148" fill="1" layer="1" shape="504.20,333.90 504.20,313.90 524.20,313.90 524.20,333.90 504.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0671" type="building" color="176,164,148" fill="1" layer="1" shape="524.20,423.90 524.20,439.80 504.20,439.80 504.20,423.90 524.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0672" type="building" color="176,164,148" fill="1" layer="1" shape="526.20,333.90 526.20,313.90 546.20,313.90 546.20,333.90 526.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0673" type="building" color="176,164,148" fill="1" layer="1" shape="546.20,423.90 546.20,439.80 526.20,439.80 526.20,423.90 546.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0674" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,333.90 548.20,313.90 562.43,313.90 564.80,317.95 564.80,333.90 548.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0675" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,335.90 564.80,335.90 564.80,355.90 548.20,355.90 548.20,335.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0676" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,357.90 564.80,357.90 564.80,377.90 548.20,377.90 548.20,357.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0677" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,379.90 564.80,379.90 564.80,399.90 548.20,399.90 548.20,379.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0678" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,401.90 564.80,401.90 564.80,421.90 548.20,421.90 548.20,401.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0679" type="building" color="176,164,148" fill="1" layer="1" shape="548.20,423.90 564.80,423.90 564.80,437.73 562.73,439.80 548.20,439.80 548.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0680" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,180.20 585.20,180.20 585.20,162.27 587.27,160.20 605.20,160.20 605.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0681" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,202.20 585.20,202.20 585.20,182.20 605.20,182.20 605.20,202.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0682" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,224.20 585.20,224.20 585.20,204.20 605.20,204.20 605.20,224.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0683" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,246.20 585.20,246.20 585.20,226.20 605.20,226.20 605.20,246.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0684" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,268.20 585.20,268.20 585.20,248.20 605.20,248.20 605.20,268.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0685" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,270.20 605.20,286.10 587.57,286.10 585.20,282.05 585.20,270.20 605.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0686" type="building" color="176,164,148" fill="1" layer="1" shape="607.20,180.20 607.20,160.20 627.20,160.20 627.20,180.20 607.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0687" type="building" color="176,164,148" fill="1" layer="1" shape="627.20,270.20 627.20,286.10 607.20,286.10 607.20,270.20 627.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0688" type="building" color="176,164,148" fill="1" layer="1" shape="629.20,180.20 629.20,160.20 649.20,160.20 649.20,180.20 629.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0689" type="building" color="176,164,148" fill="1" layer="1" shape="649.20,270.20 649.20,286.10 629.20,286.10 629.20,270.20 649.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0690" type="building" color="176,164,148" fill="1" layer="1" shape="651.20,180.20 651.20,160.20 671.20,160.20 671.20,180.20 651.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="building_0691" type="building" color="176,164,148" fill="1" layer="1" shape="651.20,248.20 671.20,248.20 671.20,268.20 651.20,268.20 651.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0692" type="building" color="176,164,148" fill="1" layer="1" shape="671.20,270.20 671.20,282.90 663.12,283.20 655.18,285.91 651.20,286.10 651.20,270.20 671.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="building_0693" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,180.20 673.20,160.20 689.80,160.20 689.80,180.20 673.20,180.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0694" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,182.20 689.80,182.20 689.80,202.20 673.20,202.20 673.20,182.20">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0695" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,204.20 689.80,204.20 689.80,224.20 673.20,224.20 673.20,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="12.00"/>
    </poly>
    <poly id="building_0696" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,226.20 689.80,226.20 689.80,246.20 673.20,246.20 673.20,226.20">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0697" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,248.20 689.80,248.20 689.80,268.20 673.20,268.20 673.20,248.20">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0698" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,270.20 689.80,270.20 689.80,281.33 688.23,282.90 673.20,282.90 673.20,270.20">
        <param key="z" value="0.00"/>
        <param key="height" value="16.50"/>
    </poly>
    <poly id="building_0699" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,333.90 585.20,333.90 585.20,318.67 586.77,317.10 605.20,317.10 605.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0700" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,355.90 585.20,355.90 585.20,335.90 605.20,335.90 605.20,355.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0701" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,377.90 585.20,377.90 585.20,357.90 605.20,357.90 605.20,377.90">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="building_0702" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,399.90 585.20,399.90 585.20,379.90 605.20,379.90 605.20,399.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.50"/>
    </poly>
    <poly id="building_0703" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,421.90 585.20,421.90 585.20,401.90 605.20,401.90 605.20,421.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0704" type="building" color="176,164,148" fill="1" layer="1" shape="605.20,423.90 605.20,439.80 587.27,439.80 585.20,437.73 585.20,423.90 605.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0705" type="building" color="176,164,148" fill="1" layer="1" shape="607.20,333.90 607.20,317.10 611.99,316.78 619.82,314.09 627.20,313.90 627.20,333.90 607.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0706" type="building" color="176,164,148" fill="1" layer="1" shape="627.20,423.90 627.20,439.80 607.20,439.80 607.20,423.90 627.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="13.50"/>
    </poly>
    <poly id="building_0707" type="building" color="176,164,148" fill="1" layer="1" shape="629.20,333.90 629.20,313.90 649.20,313.90 649.20,333.90 629.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0708" type="building" color="176,164,148" fill="1" layer="1" shape="649.20,423.90 649.20,439.80 629.20,439.80 629.20,423.90 649.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0709" type="building" color="176,164,148" fill="1" layer="1" shape="651.20,333.90 651.20,313.90 671.20,313.90 671.20,333.90 651.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0710" type="building" color="176,164,148" fill="1" layer="1" shape="671.20,423.90 671.20,439.80 651.20,439.80 651.20,423.90 671.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0711" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,333.90 673.20,313.90 688.23,313.90 689.80,315.47 689.80,333.90 673.20,333.90">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0712" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,335.90 689.80,335.90 689.80,355.90 673.20,355.90 673.20,335.90">
        <param key="z" value="0.00"/>
        <param key="height" value="16.00"/>
    </poly>
    <poly id="building_0713" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,357.90 689.80,357.90 689.80,377.90 673.20,377.90 673.20,357.90">
        <param key="z" value="0.00"/>
        <param key="height" value="19.50"/>
    </poly>
    <poly id="building_0714" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,379.90 689.80,379.90 689.80,399.90 673.20,399.90 673.20,379.90">
        <param key="z" value="0.00"/>
        <param key="height" value="12.50"/>
    </poly>
    <poly id="building_0715" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,401.90 689.80,401.90 689.80,421.90 673.20,421.90 673.20,401.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0716" type="building" color="176,164,148" fill="1" layer="1" shape="673.20,423.90 689.80,423.90 689.80,439.80 673.20,439.80 673.20,423.90">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0717" type="building" color="176,164,148" fill="1" layer="1" shape="857.49,272.30 841.49,272.30 843.70,262.69 849.89,252.30 857.49,252.30 857.49,272.30">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0718" type="building" color="176,164,148" fill="1" layer="1" shape="857.49,274.30 857.49,288.60 837.75,288.60 841.04,274.30 857.49,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0719" type="building" color="176,164,148" fill="1" layer="1" shape="879.49,228.30 864.17,228.30 876.08,208.30 879.49,208.30 879.49,228.30">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0720" type="building" color="176,164,148" fill="1" layer="1" shape="859.49,250.30 859.49,236.15 862.98,230.30 879.49,230.30 879.49,250.30 859.49,250.30">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0721" type="building" color="176,164,148" fill="1" layer="1" shape="859.49,252.30 879.49,252.30 879.49,272.30 859.49,272.30 859.49,252.30">
        <param key="z" value="0.00"/>
        <param key="height" value="13.00"/>
    </poly>
    <poly id="building_0722" type="building" color="176,164,148" fill="1" layer="1" shape="879.49,274.30 879.49,288.60 859.49,288.60 859.49,274.30 879.49,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="10.00"/>
    </poly>
    <poly id="building_0723" type="building" color="176,164,148" fill="1" layer="1" shape="857.49,331.40 842.34,331.40 837.75,311.40 857.49,311.40 857.49,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="11.00"/>
    </poly>
    <poly id="building_0724" type="building" color="176,164,148" fill="1" layer="1" shape="857.49,353.40 853.28,353.40 843.70,337.31 842.80,333.40 857.49,333.40 857.49,353.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.50"/>
    </poly>
    <poly id="building_0725" type="building" color="176,164,148" fill="1" layer="1" shape="859.49,331.40 859.49,311.40 879.49,311.40 879.49,331.40 859.49,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0726" type="building" color="176,164,148" fill="1" layer="1" shape="859.49,333.40 879.49,333.40 879.49,353.40 859.49,353.40 859.49,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0727" type="building" color="176,164,148" fill="1" layer="1" shape="879.49,375.40 866.37,375.40 859.49,363.85 859.49,355.40 879.49,355.40 879.49,375.40">
        <param key="z" value="0.00"/>
        <param key="height" value="17.00"/>
    </poly>
    <poly id="building_0728" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,228.30 912.40,228.30 912.40,208.30 923.92,208.30 932.40,222.53 932.40,228.30">
        <param key="z" value="0.00"/>
        <param key="height" value="10.50"/>
    </poly>
    <poly id="building_0729" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,250.30 912.40,250.30 912.40,230.30 932.40,230.30 932.40,250.30">
        <param key="z" value="0.00"/>
        <param key="height" value="17.50"/>
    </poly>
    <poly id="building_0730" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,272.30 912.40,272.30 912.40,252.30 932.40,252.30 932.40,272.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.50"/>
    </poly>
    <poly id="building_0731" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,274.30 932.40,288.60 912.40,288.60 912.40,274.30 932.40,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="7.50"/>
    </poly>
    <poly id="building_0732" type="building" color="176,164,148" fill="1" layer="1" shape="934.40,230.30 937.02,230.30 948.92,250.30 934.40,250.30 934.40,230.30">
        <param key="z" value="0.00"/>
        <param key="height" value="20.00"/>
    </poly>
    <poly id="building_0733" type="building" color="176,164,148" fill="1" layer="1" shape="934.40,252.30 950.11,252.30 954.40,259.50 954.40,272.30 934.40,272.30 934.40,252.30">
        <param key="z" value="0.00"/>
        <param key="height" value="6.50"/>
    </poly>
    <poly id="building_0734" type="building" color="176,164,148" fill="1" layer="1" shape="954.40,274.30 954.40,288.60 934.40,288.60 934.40,274.30 954.40,274.30">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0735" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,331.40 912.40,331.40 912.40,311.40 932.40,311.40 932.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="18.00"/>
    </poly>
    <poly id="building_0736" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,353.40 912.40,353.40 912.40,333.40 932.40,333.40 932.40,353.40">
        <param key="z" value="0.00"/>
        <param key="height" value="6.00"/>
    </poly>
    <poly id="building_0737" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,375.40 912.40,375.40 912.40,355.40 932.40,355.40 932.40,375.40">
        <param key="z" value="0.00"/>
        <param key="height" value="15.00"/>
    </poly>
    <poly id="building_0738" type="building" color="176,164,148" fill="1" layer="1" shape="932.40,377.40 920.54,397.40 912.40,397.40 912.40,377.40 932.40,377.40">
        <param key="z" value="0.00"/>
        <param key="height" value="14.00"/>
    </poly>
    <poly id="building_0739" type="building" color="176,164,148" fill="1" layer="1" shape="934.40,331.40 934.40,311.40 954.40,311.40 954.40,331.40 934.40,331.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.00"/>
    </poly>
    <poly id="building_0740" type="building" color="176,164,148" fill="1" layer="1" shape="954.40,333.40 954.40,340.50 946.72,353.40 934.40,353.40 934.40,333.40 954.40,333.40">
        <param key="z" value="0.00"/>
        <param key="height" value="9.50"/>
    </poly>
    <poly id="guardrail_0000" type="guardrail" color="210,210,215" fill="1" layer="5" shape="159.82,307.00 159.82,306.70 167.32,306.70 167.32,307.00 159.82,307.00">
        <param key="z" value="1.40"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0001" type="guardrail" color="210,210,215" fill="1" layer="5" shape="152.33,307.00 152.33,306.70 159.82,306.70 159.82,307.00 152.33,307.00">
        <param key="z" value="1.87"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0002" type="guardrail" color="210,210,215" fill="1" layer="5" shape="144.84,307.00 144.84,306.70 152.33,306.70 152.33,307.00 144.84,307.00">
        <param key="z" value="2.33"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0003" type="guardrail" color="210,210,215" fill="1" layer="5" shape="137.34,307.00 137.34,306.70 144.84,306.70 144.84,307.00 137.34,307.00">
        <param key="z" value="2.80"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0004" type="guardrail" color="210,210,215" fill="1" layer="5" shape="129.85,307.00 129.85,306.70 137.34,306.70 137.34,307.00 129.85,307.00">
        <param key="z" value="3.27"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0005" type="guardrail" color="210,210,215" fill="1" layer="5" shape="122.35,307.00 122.35,306.70 129.85,306.70 129.85,307.00 122.35,307.00">
        <param key="z" value="3.73"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0006" type="guardrail" color="210,210,215" fill="1" layer="5" shape="114.86,307.00 114.86,306.70 122.35,306.70 122.35,307.00 114.86,307.00">
        <param key="z" value="4.20"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0007" type="guardrail" color="210,210,215" fill="1" layer="5" shape="107.37,307.00 107.37,306.70 114.86,306.70 114.86,307.00 107.37,307.00">
        <param key="z" value="4.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0008" type="guardrail" color="210,210,215" fill="1" layer="5" shape="99.87,307.00 99.87,306.70 107.37,306.70 107.37,307.00 99.87,307.00">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0009" type="guardrail" color="210,210,215" fill="1" layer="5" shape="92.38,307.00 92.38,306.70 99.87,306.70 99.87,307.00 92.38,307.00">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0010" type="guardrail" color="210,210,215" fill="1" layer="5" shape="84.88,307.00 84.88,306.70 92.38,306.70 92.38,307.00 84.88,307.00">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0011" type="guardrail" color="210,210,215" fill="1" layer="5" shape="77.39,307.00 77.39,306.70 84.88,306.70 84.88,307.00 77.39,307.00">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0012" type="guardrail" color="210,210,215" fill="1" layer="5" shape="739.81,293.00 739.81,293.30 732.28,293.30 732.28,293.00 739.81,293.00">
        <param key="z" value="1.40"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0013" type="guardrail" color="210,210,215" fill="1" layer="5" shape="747.34,293.00 747.34,293.30 739.81,293.30 739.81,293.00 747.34,293.00">
        <param key="z" value="1.87"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0014" type="guardrail" color="210,210,215" fill="1" layer="5" shape="754.86,293.00 754.86,293.30 747.34,293.30 747.34,293.00 754.86,293.00">
        <param key="z" value="2.33"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0015" type="guardrail" color="210,210,215" fill="1" layer="5" shape="762.39,293.00 762.39,293.30 754.86,293.30 754.86,293.00 762.39,293.00">
        <param key="z" value="2.80"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0016" type="guardrail" color="210,210,215" fill="1" layer="5" shape="769.92,293.00 769.92,293.30 762.39,293.30 762.39,293.00 769.92,293.00">
        <param key="z" value="3.27"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0017" type="guardrail" color="210,210,215" fill="1" layer="5" shape="777.45,293.00 777.45,293.30 769.92,293.30 769.92,293.00 777.45,293.00">
        <param key="z" value="3.73"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0018" type="guardrail" color="210,210,215" fill="1" layer="5" shape="784.97,293.00 784.97,293.30 777.45,293.30 777.45,293.00 784.97,293.00">
        <param key="z" value="4.20"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0019" type="guardrail" color="210,210,215" fill="1" layer="5" shape="792.50,293.00 792.50,293.30 784.97,293.30 784.97,293.00 792.50,293.00">
        <param key="z" value="4.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0020" type="guardrail" color="210,210,215" fill="1" layer="5" shape="800.03,293.00 800.03,293.30 792.50,293.30 792.50,293.00 800.03,293.00">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0021" type="guardrail" color="210,210,215" fill="1" layer="5" shape="807.56,293.00 807.56,293.30 800.03,293.30 800.03,293.00 807.56,293.00">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0022" type="guardrail" color="210,210,215" fill="1" layer="5" shape="815.08,293.00 815.08,293.30 807.56,293.30 807.56,293.00 815.08,293.00">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0023" type="guardrail" color="210,210,215" fill="1" layer="5" shape="822.61,293.00 822.61,293.30 815.08,293.30 815.08,293.00 822.61,293.00">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0024" type="guardrail" color="210,210,215" fill="1" layer="5" shape="815.08,307.00 815.08,306.70 822.61,306.70 822.61,307.00 815.08,307.00">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0025" type="guardrail" color="210,210,215" fill="1" layer="5" shape="807.56,307.00 807.56,306.70 815.08,306.70 815.08,307.00 807.56,307.00">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0026" type="guardrail" color="210,210,215" fill="1" layer="5" shape="800.03,307.00 800.03,306.70 807.56,306.70 807.56,307.00 800.03,307.00">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0027" type="guardrail" color="210,210,215" fill="1" layer="5" shape="792.50,307.00 792.50,306.70 800.03,306.70 800.03,307.00 792.50,307.00">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0028" type="guardrail" color="210,210,215" fill="1" layer="5" shape="784.97,307.00 784.97,306.70 792.50,306.70 792.50,307.00 784.97,307.00">
        <param key="z" value="4.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0029" type="guardrail" color="210,210,215" fill="1" layer="5" shape="777.45,307.00 777.45,306.70 784.97,306.70 784.97,307.00 777.45,307.00">
        <param key="z" value="4.20"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0030" type="guardrail" color="210,210,215" fill="1" layer="5" shape="769.92,307.00 769.92,306.70 777.45,306.70 777.45,307.00 769.92,307.00">
        <param key="z" value="3.73"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0031" type="guardrail" color="210,210,215" fill="1" layer="5" shape="762.39,307.00 762.39,306.70 769.92,306.70 769.92,307.00 762.39,307.00">
        <param key="z" value="3.27"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0032" type="guardrail" color="210,210,215" fill="1" layer="5" shape="754.86,307.00 754.86,306.70 762.39,306.70 762.39,307.00 754.86,307.00">
        <param key="z" value="2.80"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0033" type="guardrail" color="210,210,215" fill="1" layer="5" shape="747.34,307.00 747.34,306.70 754.86,306.70 754.86,307.00 747.34,307.00">
        <param key="z" value="2.33"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0034" type="guardrail" color="210,210,215" fill="1" layer="5" shape="739.81,307.00 739.81,306.70 747.34,306.70 747.34,307.00 739.81,307.00">
        <param key="z" value="1.87"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0035" type="guardrail" color="210,210,215" fill="1" layer="5" shape="732.28,307.00 732.28,306.70 739.81,306.70 739.81,307.00 732.28,307.00">
        <param key="z" value="1.40"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0036" type="guardrail" color="210,210,215" fill="1" layer="5" shape="844.69,293.00 844.69,293.30 837.04,293.30 837.04,293.00 844.69,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0037" type="guardrail" color="210,210,215" fill="1" layer="5" shape="852.33,293.00 852.33,293.30 844.69,293.30 844.69,293.00 852.33,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0038" type="guardrail" color="210,210,215" fill="1" layer="5" shape="859.98,293.00 859.98,293.30 852.33,293.30 852.33,293.00 859.98,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0039" type="guardrail" color="210,210,215" fill="1" layer="5" shape="867.63,293.00 867.63,293.30 859.98,293.30 859.98,293.00 867.63,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0040" type="guardrail" color="210,210,215" fill="1" layer="5" shape="875.27,293.00 875.27,293.30 867.63,293.30 867.63,293.00 875.27,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0041" type="guardrail" color="210,210,215" fill="1" layer="5" shape="882.92,293.00 882.92,293.30 875.27,293.30 875.27,293.00 882.92,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0042" type="guardrail" color="210,210,215" fill="1" layer="5" shape="890.57,293.00 890.57,293.30 882.92,293.30 882.92,293.00 890.57,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0043" type="guardrail" color="210,210,215" fill="1" layer="5" shape="890.57,293.00 892.35,293.00 892.35,293.30 890.57,293.30 890.57,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0044" type="guardrail" color="210,210,215" fill="1" layer="5" shape="899.25,293.00 900.75,293.00 900.75,293.30 899.25,293.30 899.25,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0045" type="guardrail" color="210,210,215" fill="1" layer="5" shape="913.50,293.00 913.50,293.30 907.65,293.30 907.65,293.00 913.50,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0046" type="guardrail" color="210,210,215" fill="1" layer="5" shape="921.15,293.00 921.15,293.30 913.50,293.30 913.50,293.00 921.15,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0047" type="guardrail" color="210,210,215" fill="1" layer="5" shape="928.80,293.00 928.80,293.30 921.15,293.30 921.15,293.00 928.80,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0048" type="guardrail" color="210,210,215" fill="1" layer="5" shape="936.44,293.00 936.44,293.30 928.80,293.30 928.80,293.00 936.44,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0049" type="guardrail" color="210,210,215" fill="1" layer="5" shape="944.09,293.00 944.09,293.30 936.44,293.30 936.44,293.00 944.09,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0050" type="guardrail" color="210,210,215" fill="1" layer="5" shape="951.74,293.00 951.74,293.30 944.09,293.30 944.09,293.00 951.74,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0051" type="guardrail" color="210,210,215" fill="1" layer="5" shape="959.38,293.00 959.38,293.30 951.74,293.30 951.74,293.00 959.38,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0052" type="guardrail" color="210,210,215" fill="1" layer="5" shape="967.03,293.00 967.03,293.30 959.38,293.30 959.38,293.00 967.03,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0053" type="guardrail" color="210,210,215" fill="1" layer="5" shape="959.38,307.00 959.38,306.70 967.03,306.70 967.03,307.00 959.38,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0054" type="guardrail" color="210,210,215" fill="1" layer="5" shape="951.74,307.00 951.74,306.70 959.38,306.70 959.38,307.00 951.74,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0055" type="guardrail" color="210,210,215" fill="1" layer="5" shape="944.09,307.00 944.09,306.70 951.74,306.70 951.74,307.00 944.09,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0056" type="guardrail" color="210,210,215" fill="1" layer="5" shape="936.44,307.00 936.44,306.70 944.09,306.70 944.09,307.00 936.44,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0057" type="guardrail" color="210,210,215" fill="1" layer="5" shape="928.80,307.00 928.80,306.70 936.44,306.70 936.44,307.00 928.80,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0058" type="guardrail" color="210,210,215" fill="1" layer="5" shape="921.15,307.00 921.15,306.70 928.80,306.70 928.80,307.00 921.15,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0059" type="guardrail" color="210,210,215" fill="1" layer="5" shape="913.50,307.00 913.50,306.70 921.15,306.70 921.15,307.00 913.50,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0060" type="guardrail" color="210,210,215" fill="1" layer="5" shape="913.50,307.00 907.65,307.00 907.65,306.70 913.50,306.70 913.50,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0061" type="guardrail" color="210,210,215" fill="1" layer="5" shape="900.75,307.00 899.25,307.00 899.25,306.70 900.75,306.70 900.75,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0062" type="guardrail" color="210,210,215" fill="1" layer="5" shape="890.57,307.00 890.57,306.70 892.35,306.70 892.35,307.00 890.57,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0063" type="guardrail" color="210,210,215" fill="1" layer="5" shape="882.92,307.00 882.92,306.70 890.57,306.70 890.57,307.00 882.92,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0064" type="guardrail" color="210,210,215" fill="1" layer="5" shape="875.27,307.00 875.27,306.70 882.92,306.70 882.92,307.00 875.27,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0065" type="guardrail" color="210,210,215" fill="1" layer="5" shape="867.63,307.00 867.63,306.70 875.27,306.70 875.27,307.00 867.63,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0066" type="guardrail" color="210,210,215" fill="1" layer="5" shape="859.98,307.00 859.98,306.70 867.63,306.70 867.63,307.00 859.98,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0067" type="guardrail" color="210,210,215" fill="1" layer="5" shape="852.33,307.00 852.33,306.70 859.98,306.70 859.98,307.00 852.33,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0068" type="guardrail" color="210,210,215" fill="1" layer="5" shape="844.69,307.00 844.69,306.70 852.33,306.70 852.33,307.00 844.69,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0069" type="guardrail" color="210,210,215" fill="1" layer="5" shape="837.04,307.00 837.04,306.70 844.69,306.70 844.69,307.00 837.04,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0070" type="guardrail" color="210,210,215" fill="1" layer="5" shape="84.88,293.00 84.88,293.30 77.39,293.30 77.39,293.00 84.88,293.00">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0071" type="guardrail" color="210,210,215" fill="1" layer="5" shape="92.38,293.00 92.38,293.30 84.88,293.30 84.88,293.00 92.38,293.00">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0072" type="guardrail" color="210,210,215" fill="1" layer="5" shape="99.87,293.00 99.87,293.30 92.38,293.30 92.38,293.00 99.87,293.00">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0073" type="guardrail" color="210,210,215" fill="1" layer="5" shape="107.37,293.00 107.37,293.30 99.87,293.30 99.87,293.00 107.37,293.00">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0074" type="guardrail" color="210,210,215" fill="1" layer="5" shape="114.86,293.00 114.86,293.30 107.37,293.30 107.37,293.00 114.86,293.00">
        <param key="z" value="4.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0075" type="guardrail" color="210,210,215" fill="1" layer="5" shape="122.35,293.00 122.35,293.30 114.86,293.30 114.86,293.00 122.35,293.00">
        <param key="z" value="4.20"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0076" type="guardrail" color="210,210,215" fill="1" layer="5" shape="129.85,293.00 129.85,293.30 122.35,293.30 122.35,293.00 129.85,293.00">
        <param key="z" value="3.73"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0077" type="guardrail" color="210,210,215" fill="1" layer="5" shape="137.34,293.00 137.34,293.30 129.85,293.30 129.85,293.00 137.34,293.00">
        <param key="z" value="3.27"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0078" type="guardrail" color="210,210,215" fill="1" layer="5" shape="144.84,293.00 144.84,293.30 137.34,293.30 137.34,293.00 144.84,293.00">
        <param key="z" value="2.80"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0079" type="guardrail" color="210,210,215" fill="1" layer="5" shape="152.33,293.00 152.33,293.30 144.84,293.30 144.84,293.00 152.33,293.00">
        <param key="z" value="2.33"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0080" type="guardrail" color="210,210,215" fill="1" layer="5" shape="159.82,293.00 159.82,293.30 152.33,293.30 152.33,293.00 159.82,293.00">
        <param key="z" value="1.87"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0081" type="guardrail" color="210,210,215" fill="1" layer="5" shape="167.32,293.00 167.32,293.30 159.82,293.30 159.82,293.00 167.32,293.00">
        <param key="z" value="1.40"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0082" type="guardrail" color="210,210,215" fill="1" layer="5" shape="55.31,307.00 55.31,306.70 62.96,306.70 62.96,307.00 55.31,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0083" type="guardrail" color="210,210,215" fill="1" layer="5" shape="47.67,307.00 47.67,306.70 55.31,306.70 55.31,307.00 47.67,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0084" type="guardrail" color="210,210,215" fill="1" layer="5" shape="40.02,307.00 40.02,306.70 47.67,306.70 47.67,307.00 40.02,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0085" type="guardrail" color="210,210,215" fill="1" layer="5" shape="32.37,307.00 32.37,306.70 40.02,306.70 40.02,307.00 32.37,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0086" type="guardrail" color="210,210,215" fill="1" layer="5" shape="24.73,307.00 24.73,306.70 32.37,306.70 32.37,307.00 24.73,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0087" type="guardrail" color="210,210,215" fill="1" layer="5" shape="17.08,307.00 17.08,306.70 24.73,306.70 24.73,307.00 17.08,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0088" type="guardrail" color="210,210,215" fill="1" layer="5" shape="9.43,307.00 9.43,306.70 17.08,306.70 17.08,307.00 9.43,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0089" type="guardrail" color="210,210,215" fill="1" layer="5" shape="9.43,307.00 7.65,307.00 7.65,306.70 9.43,306.70 9.43,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0090" type="guardrail" color="210,210,215" fill="1" layer="5" shape="0.75,307.00 -0.75,307.00 -0.75,306.70 0.75,306.70 0.75,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0091" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-13.50,307.00 -13.50,306.70 -7.65,306.70 -7.65,307.00 -13.50,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0092" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-21.15,307.00 -21.15,306.70 -13.50,306.70 -13.50,307.00 -21.15,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0093" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-28.80,307.00 -28.80,306.70 -21.15,306.70 -21.15,307.00 -28.80,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0094" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-36.44,307.00 -36.44,306.70 -28.80,306.70 -28.80,307.00 -36.44,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0095" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-44.09,307.00 -44.09,306.70 -36.44,306.70 -36.44,307.00 -44.09,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0096" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-51.74,307.00 -51.74,306.70 -44.09,306.70 -44.09,307.00 -51.74,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0097" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-59.38,307.00 -59.38,306.70 -51.74,306.70 -51.74,307.00 -59.38,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0098" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-67.03,307.00 -67.03,306.70 -59.38,306.70 -59.38,307.00 -67.03,307.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0099" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-59.38,293.00 -59.38,293.30 -67.03,293.30 -67.03,293.00 -59.38,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0100" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-51.74,293.00 -51.74,293.30 -59.38,293.30 -59.38,293.00 -51.74,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0101" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-44.09,293.00 -44.09,293.30 -51.74,293.30 -51.74,293.00 -44.09,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0102" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-36.44,293.00 -36.44,293.30 -44.09,293.30 -44.09,293.00 -36.44,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0103" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-28.80,293.00 -28.80,293.30 -36.44,293.30 -36.44,293.00 -28.80,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0104" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-21.15,293.00 -21.15,293.30 -28.80,293.30 -28.80,293.00 -21.15,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0105" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-13.50,293.00 -13.50,293.30 -21.15,293.30 -21.15,293.00 -13.50,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0106" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-13.50,293.00 -7.65,293.00 -7.65,293.30 -13.50,293.30 -13.50,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0107" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-0.75,293.00 0.75,293.00 0.75,293.30 -0.75,293.30 -0.75,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0108" type="guardrail" color="210,210,215" fill="1" layer="5" shape="9.43,293.00 9.43,293.30 7.65,293.30 7.65,293.00 9.43,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0109" type="guardrail" color="210,210,215" fill="1" layer="5" shape="17.08,293.00 17.08,293.30 9.43,293.30 9.43,293.00 17.08,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0110" type="guardrail" color="210,210,215" fill="1" layer="5" shape="24.73,293.00 24.73,293.30 17.08,293.30 17.08,293.00 24.73,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0111" type="guardrail" color="210,210,215" fill="1" layer="5" shape="32.37,293.00 32.37,293.30 24.73,293.30 24.73,293.00 32.37,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0112" type="guardrail" color="210,210,215" fill="1" layer="5" shape="40.02,293.00 40.02,293.30 32.37,293.30 32.37,293.00 40.02,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0113" type="guardrail" color="210,210,215" fill="1" layer="5" shape="47.67,293.00 47.67,293.30 40.02,293.30 40.02,293.00 47.67,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0114" type="guardrail" color="210,210,215" fill="1" layer="5" shape="55.31,293.00 55.31,293.30 47.67,293.30 47.67,293.00 55.31,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0115" type="guardrail" color="210,210,215" fill="1" layer="5" shape="62.96,293.00 62.96,293.30 55.31,293.30 55.31,293.00 62.96,293.00">
        <param key="z" value="7.00"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0116" type="guardrail" color="210,210,215" fill="1" layer="5" shape="872.45,402.83 872.71,402.68 876.69,409.35 876.43,409.51 872.45,402.83">
        <param key="z" value="1.05"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0117" type="guardrail" color="210,210,215" fill="1" layer="5" shape="868.48,396.15 868.74,396.00 872.71,402.68 872.45,402.83 868.48,396.15">
        <param key="z" value="1.41"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0118" type="guardrail" color="210,210,215" fill="1" layer="5" shape="864.77,389.32 868.74,396.00 868.48,396.15 864.51,389.48 864.77,389.32">
        <param key="z" value="1.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0119" type="guardrail" color="210,210,215" fill="1" layer="5" shape="860.53,382.80 860.79,382.65 864.77,389.32 864.51,389.48 860.53,382.80">
        <param key="z" value="2.12"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0120" type="guardrail" color="210,210,215" fill="1" layer="5" shape="856.56,376.12 856.82,375.97 860.79,382.65 860.53,382.80 856.56,376.12">
        <param key="z" value="2.52"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0121" type="guardrail" color="210,210,215" fill="1" layer="5" shape="852.59,369.45 852.84,369.29 856.82,375.97 856.56,376.12 852.59,369.45">
        <param key="z" value="2.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0122" type="guardrail" color="210,210,215" fill="1" layer="5" shape="848.61,362.77 848.87,362.62 852.84,369.29 852.59,369.45 848.61,362.77">
        <param key="z" value="3.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0123" type="guardrail" color="210,210,215" fill="1" layer="5" shape="844.64,356.09 844.90,355.94 848.87,362.62 848.61,362.77 844.64,356.09">
        <param key="z" value="3.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0124" type="guardrail" color="210,210,215" fill="1" layer="5" shape="840.66,349.42 840.92,349.26 844.90,355.94 844.64,356.09 840.66,349.42">
        <param key="z" value="4.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0125" type="guardrail" color="210,210,215" fill="1" layer="5" shape="836.69,342.74 836.95,342.59 840.92,349.26 840.66,349.42 836.69,342.74">
        <param key="z" value="4.50"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0126" type="guardrail" color="210,210,215" fill="1" layer="5" shape="835.78,340.60 836.95,342.59 836.69,342.74 835.42,340.50 834.23,335.40 834.52,335.33 835.78,340.60">
        <param key="z" value="4.89"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0127" type="guardrail" color="210,210,215" fill="1" layer="5" shape="832.49,327.83 832.79,327.76 834.52,335.33 834.23,335.40 832.49,327.83">
        <param key="z" value="5.35"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0128" type="guardrail" color="210,210,215" fill="1" layer="5" shape="830.75,320.25 831.05,320.19 832.79,327.76 832.49,327.83 830.75,320.25">
        <param key="z" value="5.90"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0129" type="guardrail" color="210,210,215" fill="1" layer="5" shape="829.02,312.68 829.31,312.62 831.05,320.19 830.75,320.25 829.02,312.68">
        <param key="z" value="6.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0130" type="guardrail" color="210,210,215" fill="1" layer="5" shape="876.13,400.99 876.39,400.84 880.33,407.45 880.07,407.60 876.13,400.99">
        <param key="z" value="1.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0131" type="guardrail" color="210,210,215" fill="1" layer="5" shape="872.20,394.38 872.45,394.23 876.39,400.84 876.13,400.99 872.20,394.38">
        <param key="z" value="1.39"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0132" type="guardrail" color="210,210,215" fill="1" layer="5" shape="868.52,387.61 872.45,394.23 872.20,394.38 868.26,387.77 868.52,387.61">
        <param key="z" value="1.74"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0133" type="guardrail" color="210,210,215" fill="1" layer="5" shape="864.33,381.16 864.58,381.00 868.52,387.61 868.26,387.77 864.33,381.16">
        <param key="z" value="2.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0134" type="guardrail" color="210,210,215" fill="1" layer="5" shape="860.39,374.54 860.65,374.39 864.58,381.00 864.33,381.16 860.39,374.54">
        <param key="z" value="2.49"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0135" type="guardrail" color="210,210,215" fill="1" layer="5" shape="856.46,367.93 856.71,367.78 860.65,374.39 860.39,374.54 856.46,367.93">
        <param key="z" value="2.88"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0136" type="guardrail" color="210,210,215" fill="1" layer="5" shape="852.52,361.32 852.78,361.17 856.71,367.78 856.46,367.93 852.52,361.32">
        <param key="z" value="3.28"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0137" type="guardrail" color="210,210,215" fill="1" layer="5" shape="848.58,354.71 848.84,354.55 852.78,361.17 852.52,361.32 848.58,354.71">
        <param key="z" value="3.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0138" type="guardrail" color="210,210,215" fill="1" layer="5" shape="844.65,348.10 844.91,347.94 848.84,354.55 848.58,354.71 844.65,348.10">
        <param key="z" value="4.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0139" type="guardrail" color="210,210,215" fill="1" layer="5" shape="840.71,341.48 840.97,341.33 844.91,347.94 844.65,348.10 840.71,341.48">
        <param key="z" value="4.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0140" type="guardrail" color="210,210,215" fill="1" layer="5" shape="838.47,334.20 839.57,338.97 840.97,341.33 840.71,341.48 839.28,339.08 838.18,334.26 838.47,334.20">
        <param key="z" value="4.84"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0141" type="guardrail" color="210,210,215" fill="1" layer="5" shape="836.46,326.76 836.75,326.70 838.47,334.20 838.18,334.26 836.46,326.76">
        <param key="z" value="5.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0142" type="guardrail" color="210,210,215" fill="1" layer="5" shape="834.73,319.26 835.03,319.20 836.75,326.70 836.46,326.76 834.73,319.26">
        <param key="z" value="5.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0143" type="guardrail" color="210,210,215" fill="1" layer="5" shape="833.01,311.76 833.30,311.70 835.03,319.20 834.73,319.26 833.01,311.76">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0144" type="guardrail" color="210,210,215" fill="1" layer="5" shape="27.55,197.17 27.29,197.32 23.31,190.65 23.57,190.49 27.55,197.17">
        <param key="z" value="1.05"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0145" type="guardrail" color="210,210,215" fill="1" layer="5" shape="31.52,203.85 31.26,204.00 27.29,197.32 27.55,197.17 31.52,203.85">
        <param key="z" value="1.41"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0146" type="guardrail" color="210,210,215" fill="1" layer="5" shape="35.23,210.68 31.26,204.00 31.52,203.85 35.49,210.52 35.23,210.68">
        <param key="z" value="1.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0147" type="guardrail" color="210,210,215" fill="1" layer="5" shape="39.47,217.20 39.21,217.35 35.23,210.68 35.49,210.52 39.47,217.20">
        <param key="z" value="2.12"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0148" type="guardrail" color="210,210,215" fill="1" layer="5" shape="43.44,223.88 43.18,224.03 39.21,217.35 39.47,217.20 43.44,223.88">
        <param key="z" value="2.52"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0149" type="guardrail" color="210,210,215" fill="1" layer="5" shape="47.41,230.55 47.16,230.71 43.18,224.03 43.44,223.88 47.41,230.55">
        <param key="z" value="2.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0150" type="guardrail" color="210,210,215" fill="1" layer="5" shape="51.39,237.23 51.13,237.38 47.16,230.71 47.41,230.55 51.39,237.23">
        <param key="z" value="3.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0151" type="guardrail" color="210,210,215" fill="1" layer="5" shape="55.36,243.91 55.10,244.06 51.13,237.38 51.39,237.23 55.36,243.91">
        <param key="z" value="3.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0152" type="guardrail" color="210,210,215" fill="1" layer="5" shape="59.34,250.58 59.08,250.74 55.10,244.06 55.36,243.91 59.34,250.58">
        <param key="z" value="4.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0153" type="guardrail" color="210,210,215" fill="1" layer="5" shape="63.31,257.26 63.05,257.41 59.08,250.74 59.34,250.58 63.31,257.26">
        <param key="z" value="4.50"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0154" type="guardrail" color="210,210,215" fill="1" layer="5" shape="64.22,259.40 63.05,257.41 63.31,257.26 64.58,259.50 65.77,264.60 65.48,264.67 64.22,259.40">
        <param key="z" value="4.89"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0155" type="guardrail" color="210,210,215" fill="1" layer="5" shape="67.51,272.17 67.21,272.24 65.48,264.67 65.77,264.60 67.51,272.17">
        <param key="z" value="5.35"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0156" type="guardrail" color="210,210,215" fill="1" layer="5" shape="69.25,279.75 68.95,279.81 67.21,272.24 67.51,272.17 69.25,279.75">
        <param key="z" value="5.90"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0157" type="guardrail" color="210,210,215" fill="1" layer="5" shape="70.98,287.32 70.69,287.38 68.95,279.81 69.25,279.75 70.98,287.32">
        <param key="z" value="6.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0158" type="guardrail" color="210,210,215" fill="1" layer="5" shape="23.87,199.01 23.61,199.16 19.67,192.55 19.93,192.40 23.87,199.01">
        <param key="z" value="1.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0159" type="guardrail" color="210,210,215" fill="1" layer="5" shape="27.80,205.62 27.55,205.77 23.61,199.16 23.87,199.01 27.80,205.62">
        <param key="z" value="1.39"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0160" type="guardrail" color="210,210,215" fill="1" layer="5" shape="31.48,212.39 27.55,205.77 27.80,205.62 31.74,212.23 31.48,212.39">
        <param key="z" value="1.74"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0161" type="guardrail" color="210,210,215" fill="1" layer="5" shape="35.67,218.84 35.42,219.00 31.48,212.39 31.74,212.23 35.67,218.84">
        <param key="z" value="2.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0162" type="guardrail" color="210,210,215" fill="1" layer="5" shape="39.61,225.46 39.35,225.61 35.42,219.00 35.67,218.84 39.61,225.46">
        <param key="z" value="2.49"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0163" type="guardrail" color="210,210,215" fill="1" layer="5" shape="43.54,232.07 43.29,232.22 39.35,225.61 39.61,225.46 43.54,232.07">
        <param key="z" value="2.88"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0164" type="guardrail" color="210,210,215" fill="1" layer="5" shape="47.48,238.68 47.22,238.83 43.29,232.22 43.54,232.07 47.48,238.68">
        <param key="z" value="3.28"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0165" type="guardrail" color="210,210,215" fill="1" layer="5" shape="51.42,245.29 51.16,245.45 47.22,238.83 47.48,238.68 51.42,245.29">
        <param key="z" value="3.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0166" type="guardrail" color="210,210,215" fill="1" layer="5" shape="55.35,251.90 55.09,252.06 51.16,245.45 51.42,245.29 55.35,251.90">
        <param key="z" value="4.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0167" type="guardrail" color="210,210,215" fill="1" layer="5" shape="59.29,258.52 59.03,258.67 55.09,252.06 55.35,251.90 59.29,258.52">
        <param key="z" value="4.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0168" type="guardrail" color="210,210,215" fill="1" layer="5" shape="61.53,265.80 60.43,261.03 59.03,258.67 59.29,258.52 60.72,260.92 61.82,265.74 61.53,265.80">
        <param key="z" value="4.84"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0169" type="guardrail" color="210,210,215" fill="1" layer="5" shape="63.54,273.24 63.25,273.30 61.53,265.80 61.82,265.74 63.54,273.24">
        <param key="z" value="5.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0170" type="guardrail" color="210,210,215" fill="1" layer="5" shape="65.27,280.74 64.97,280.80 63.25,273.30 63.54,273.24 65.27,280.74">
        <param key="z" value="5.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0171" type="guardrail" color="210,210,215" fill="1" layer="5" shape="66.99,288.24 66.70,288.30 64.97,280.80 65.27,280.74 66.99,288.24">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0172" type="guardrail" color="210,210,215" fill="1" layer="5" shape="927.12,196.47 926.87,196.62 923.00,190.12 923.26,189.97 927.12,196.47">
        <param key="z" value="1.03"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0173" type="guardrail" color="210,210,215" fill="1" layer="5" shape="930.99,202.97 930.74,203.12 926.87,196.62 927.12,196.47 930.99,202.97">
        <param key="z" value="1.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0174" type="guardrail" color="210,210,215" fill="1" layer="5" shape="934.60,209.62 930.74,203.12 930.99,202.97 934.86,209.47 934.60,209.62">
        <param key="z" value="1.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0175" type="guardrail" color="210,210,215" fill="1" layer="5" shape="938.73,215.97 938.47,216.12 934.60,209.62 934.86,209.47 938.73,215.97">
        <param key="z" value="2.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0176" type="guardrail" color="210,210,215" fill="1" layer="5" shape="942.60,222.47 942.34,222.62 938.47,216.12 938.73,215.97 942.60,222.47">
        <param key="z" value="2.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0177" type="guardrail" color="210,210,215" fill="1" layer="5" shape="946.47,228.97 946.21,229.12 942.34,222.62 942.60,222.47 946.47,228.97">
        <param key="z" value="2.83"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0178" type="guardrail" color="210,210,215" fill="1" layer="5" shape="950.34,235.47 950.08,235.62 946.21,229.12 946.47,228.97 950.34,235.47">
        <param key="z" value="3.22"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0179" type="guardrail" color="210,210,215" fill="1" layer="5" shape="954.21,241.97 953.95,242.12 950.08,235.62 950.34,235.47 954.21,241.97">
        <param key="z" value="3.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0180" type="guardrail" color="210,210,215" fill="1" layer="5" shape="958.08,248.47 957.82,248.62 953.95,242.12 954.21,241.97 958.08,248.47">
        <param key="z" value="3.99"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0181" type="guardrail" color="210,210,215" fill="1" layer="5" shape="961.94,254.97 961.69,255.12 957.82,248.62 958.08,248.47 961.94,254.97">
        <param key="z" value="4.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0182" type="guardrail" color="210,210,215" fill="1" layer="5" shape="964.22,259.40 961.69,255.12 961.94,254.97 964.49,259.27 965.12,261.80 964.83,261.86 964.22,259.40">
        <param key="z" value="4.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0183" type="guardrail" color="210,210,215" fill="1" layer="5" shape="966.82,269.17 966.52,269.24 964.83,261.86 965.12,261.80 966.82,269.17">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0184" type="guardrail" color="210,210,215" fill="1" layer="5" shape="968.51,276.54 968.22,276.61 966.52,269.24 966.82,269.17 968.51,276.54">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0185" type="guardrail" color="210,210,215" fill="1" layer="5" shape="970.20,283.92 969.91,283.98 968.22,276.61 968.51,276.54 970.20,283.92">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0186" type="guardrail" color="210,210,215" fill="1" layer="5" shape="971.89,291.29 971.60,291.35 969.91,283.98 970.20,283.92 971.89,291.29">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0187" type="guardrail" color="210,210,215" fill="1" layer="5" shape="924.36,199.83 924.10,199.99 920.04,193.17 920.30,193.02 924.36,199.83">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0188" type="guardrail" color="210,210,215" fill="1" layer="5" shape="928.42,206.65 928.16,206.80 924.10,199.99 924.36,199.83 928.42,206.65">
        <param key="z" value="1.44"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0189" type="guardrail" color="210,210,215" fill="1" layer="5" shape="932.22,213.62 928.16,206.80 928.42,206.65 932.47,213.47 932.22,213.62">
        <param key="z" value="1.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0190" type="guardrail" color="210,210,215" fill="1" layer="5" shape="936.53,220.29 936.27,220.44 932.22,213.62 932.47,213.47 936.53,220.29">
        <param key="z" value="2.17"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0191" type="guardrail" color="210,210,215" fill="1" layer="5" shape="940.59,227.10 940.33,227.26 936.27,220.44 936.53,220.29 940.59,227.10">
        <param key="z" value="2.58"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0192" type="guardrail" color="210,210,215" fill="1" layer="5" shape="944.65,233.92 944.39,234.07 940.33,227.26 940.59,227.10 944.65,233.92">
        <param key="z" value="2.98"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0193" type="guardrail" color="210,210,215" fill="1" layer="5" shape="948.71,240.74 948.45,240.89 944.39,234.07 944.65,233.92 948.71,240.74">
        <param key="z" value="3.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0194" type="guardrail" color="210,210,215" fill="1" layer="5" shape="952.76,247.56 952.51,247.71 948.45,240.89 948.71,240.74 952.76,247.56">
        <param key="z" value="3.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0195" type="guardrail" color="210,210,215" fill="1" layer="5" shape="956.82,254.37 956.56,254.53 952.51,247.71 952.76,247.56 956.82,254.37">
        <param key="z" value="4.19"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0196" type="guardrail" color="210,210,215" fill="1" layer="5" shape="960.50,261.34 960.43,261.03 956.56,254.53 956.82,254.37 960.70,260.90 960.80,261.27 960.50,261.34">
        <param key="z" value="4.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0197" type="guardrail" color="210,210,215" fill="1" layer="5" shape="962.57,269.01 962.28,269.07 960.50,261.34 960.80,261.27 962.57,269.01">
        <param key="z" value="5.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0198" type="guardrail" color="210,210,215" fill="1" layer="5" shape="964.35,276.74 964.06,276.81 962.28,269.07 962.57,269.01 964.35,276.74">
        <param key="z" value="5.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0199" type="guardrail" color="210,210,215" fill="1" layer="5" shape="966.12,284.47 965.83,284.54 964.06,276.81 964.35,276.74 966.12,284.47">
        <param key="z" value="6.02"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0200" type="guardrail" color="210,210,215" fill="1" layer="5" shape="967.90,292.21 967.61,292.27 965.83,284.54 966.12,284.47 967.90,292.21">
        <param key="z" value="6.51"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0201" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-27.12,403.53 -26.87,403.38 -23.00,409.88 -23.26,410.03 -27.12,403.53">
        <param key="z" value="1.03"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0202" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-30.99,397.03 -30.74,396.88 -26.87,403.38 -27.12,403.53 -30.99,397.03">
        <param key="z" value="1.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0203" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-34.60,390.38 -30.74,396.88 -30.99,397.03 -34.86,390.53 -34.60,390.38">
        <param key="z" value="1.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0204" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-38.73,384.03 -38.47,383.88 -34.60,390.38 -34.86,390.53 -38.73,384.03">
        <param key="z" value="2.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0205" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-42.60,377.53 -42.34,377.38 -38.47,383.88 -38.73,384.03 -42.60,377.53">
        <param key="z" value="2.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0206" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-46.47,371.03 -46.21,370.88 -42.34,377.38 -42.60,377.53 -46.47,371.03">
        <param key="z" value="2.83"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0207" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-50.34,364.53 -50.08,364.38 -46.21,370.88 -46.47,371.03 -50.34,364.53">
        <param key="z" value="3.22"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0208" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-54.21,358.03 -53.95,357.88 -50.08,364.38 -50.34,364.53 -54.21,358.03">
        <param key="z" value="3.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0209" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-58.08,351.53 -57.82,351.38 -53.95,357.88 -54.21,358.03 -58.08,351.53">
        <param key="z" value="3.99"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0210" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-61.94,345.03 -61.69,344.88 -57.82,351.38 -58.08,351.53 -61.94,345.03">
        <param key="z" value="4.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0211" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-64.22,340.60 -61.69,344.88 -61.94,345.03 -64.49,340.73 -65.12,338.20 -64.83,338.14 -64.22,340.60">
        <param key="z" value="4.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0212" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-66.82,330.83 -66.52,330.76 -64.83,338.14 -65.12,338.20 -66.82,330.83">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0213" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-68.51,323.46 -68.22,323.39 -66.52,330.76 -66.82,330.83 -68.51,323.46">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0214" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-70.20,316.08 -69.91,316.02 -68.22,323.39 -68.51,323.46 -70.20,316.08">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0215" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-71.89,308.71 -71.60,308.65 -69.91,316.02 -70.20,316.08 -71.89,308.71">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0216" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-24.36,400.17 -24.10,400.01 -20.04,406.83 -20.30,406.98 -24.36,400.17">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0217" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-28.42,393.35 -28.16,393.20 -24.10,400.01 -24.36,400.17 -28.42,393.35">
        <param key="z" value="1.44"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0218" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-32.22,386.38 -28.16,393.20 -28.42,393.35 -32.47,386.53 -32.22,386.38">
        <param key="z" value="1.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0219" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-36.53,379.71 -36.27,379.56 -32.22,386.38 -32.47,386.53 -36.53,379.71">
        <param key="z" value="2.17"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0220" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-40.59,372.90 -40.33,372.74 -36.27,379.56 -36.53,379.71 -40.59,372.90">
        <param key="z" value="2.58"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0221" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-44.65,366.08 -44.39,365.93 -40.33,372.74 -40.59,372.90 -44.65,366.08">
        <param key="z" value="2.98"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0222" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-48.71,359.26 -48.45,359.11 -44.39,365.93 -44.65,366.08 -48.71,359.26">
        <param key="z" value="3.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0223" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-52.76,352.44 -52.51,352.29 -48.45,359.11 -48.71,359.26 -52.76,352.44">
        <param key="z" value="3.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0224" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-56.82,345.63 -56.56,345.47 -52.51,352.29 -52.76,352.44 -56.82,345.63">
        <param key="z" value="4.19"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0225" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-60.50,338.66 -60.43,338.97 -56.56,345.47 -56.82,345.63 -60.70,339.10 -60.80,338.73 -60.50,338.66">
        <param key="z" value="4.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0226" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-62.57,330.99 -62.28,330.93 -60.50,338.66 -60.80,338.73 -62.57,330.99">
        <param key="z" value="5.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0227" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-64.35,323.26 -64.06,323.19 -62.28,330.93 -62.57,330.99 -64.35,323.26">
        <param key="z" value="5.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0228" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-66.12,315.53 -65.83,315.46 -64.06,323.19 -64.35,323.26 -66.12,315.53">
        <param key="z" value="6.02"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0229" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-67.90,307.79 -67.61,307.73 -65.83,315.46 -66.12,315.53 -67.90,307.79">
        <param key="z" value="6.51"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0230" type="guardrail" color="210,210,215" fill="1" layer="5" shape="830.75,279.75 831.05,279.81 829.31,287.38 829.02,287.32 830.75,279.75">
        <param key="z" value="6.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0231" type="guardrail" color="210,210,215" fill="1" layer="5" shape="832.49,272.17 832.79,272.24 831.05,279.81 830.75,279.75 832.49,272.17">
        <param key="z" value="5.90"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0232" type="guardrail" color="210,210,215" fill="1" layer="5" shape="834.23,264.60 834.52,264.67 832.79,272.24 832.49,272.17 834.23,264.60">
        <param key="z" value="5.35"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0233" type="guardrail" color="210,210,215" fill="1" layer="5" shape="835.70,259.59 834.52,264.67 834.23,264.60 835.42,259.50 836.69,257.26 836.95,257.41 835.70,259.59">
        <param key="z" value="4.89"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0234" type="guardrail" color="210,210,215" fill="1" layer="5" shape="840.66,250.58 840.92,250.74 836.95,257.41 836.69,257.26 840.66,250.58">
        <param key="z" value="4.50"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0235" type="guardrail" color="210,210,215" fill="1" layer="5" shape="844.64,243.91 844.90,244.06 840.92,250.74 840.66,250.58 844.64,243.91">
        <param key="z" value="4.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0236" type="guardrail" color="210,210,215" fill="1" layer="5" shape="848.61,237.23 848.87,237.38 844.90,244.06 844.64,243.91 848.61,237.23">
        <param key="z" value="3.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0237" type="guardrail" color="210,210,215" fill="1" layer="5" shape="852.59,230.55 852.84,230.71 848.87,237.38 848.61,237.23 852.59,230.55">
        <param key="z" value="3.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0238" type="guardrail" color="210,210,215" fill="1" layer="5" shape="856.56,223.88 856.82,224.03 852.84,230.71 852.59,230.55 856.56,223.88">
        <param key="z" value="2.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0239" type="guardrail" color="210,210,215" fill="1" layer="5" shape="860.53,217.20 860.79,217.35 856.82,224.03 856.56,223.88 860.53,217.20">
        <param key="z" value="2.52"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0240" type="guardrail" color="210,210,215" fill="1" layer="5" shape="864.51,210.52 864.77,210.68 860.79,217.35 860.53,217.20 864.51,210.52">
        <param key="z" value="2.12"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0241" type="guardrail" color="210,210,215" fill="1" layer="5" shape="868.74,204.00 864.77,210.68 864.51,210.52 868.48,203.85 868.74,204.00">
        <param key="z" value="1.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0242" type="guardrail" color="210,210,215" fill="1" layer="5" shape="872.45,197.17 872.71,197.32 868.74,204.00 868.48,203.85 872.45,197.17">
        <param key="z" value="1.41"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0243" type="guardrail" color="210,210,215" fill="1" layer="5" shape="876.43,190.49 876.69,190.65 872.71,197.32 872.45,197.17 876.43,190.49">
        <param key="z" value="1.05"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0244" type="guardrail" color="210,210,215" fill="1" layer="5" shape="834.73,280.74 835.03,280.80 833.30,288.30 833.01,288.24 834.73,280.74">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0245" type="guardrail" color="210,210,215" fill="1" layer="5" shape="836.46,273.24 836.75,273.30 835.03,280.80 834.73,280.74 836.46,273.24">
        <param key="z" value="5.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0246" type="guardrail" color="210,210,215" fill="1" layer="5" shape="838.18,265.74 838.47,265.80 836.75,273.30 836.46,273.24 838.18,265.74">
        <param key="z" value="5.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0247" type="guardrail" color="210,210,215" fill="1" layer="5" shape="840.97,258.67 839.57,261.03 838.47,265.80 838.18,265.74 839.28,260.92 840.71,258.52 840.97,258.67">
        <param key="z" value="4.84"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0248" type="guardrail" color="210,210,215" fill="1" layer="5" shape="844.65,251.90 844.91,252.06 840.97,258.67 840.71,258.52 844.65,251.90">
        <param key="z" value="4.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0249" type="guardrail" color="210,210,215" fill="1" layer="5" shape="848.58,245.29 848.84,245.45 844.91,252.06 844.65,251.90 848.58,245.29">
        <param key="z" value="4.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0250" type="guardrail" color="210,210,215" fill="1" layer="5" shape="852.52,238.68 852.78,238.83 848.84,245.45 848.58,245.29 852.52,238.68">
        <param key="z" value="3.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0251" type="guardrail" color="210,210,215" fill="1" layer="5" shape="856.46,232.07 856.71,232.22 852.78,238.83 852.52,238.68 856.46,232.07">
        <param key="z" value="3.28"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0252" type="guardrail" color="210,210,215" fill="1" layer="5" shape="860.39,225.46 860.65,225.61 856.71,232.22 856.46,232.07 860.39,225.46">
        <param key="z" value="2.88"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0253" type="guardrail" color="210,210,215" fill="1" layer="5" shape="864.33,218.84 864.58,219.00 860.65,225.61 860.39,225.46 864.33,218.84">
        <param key="z" value="2.49"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0254" type="guardrail" color="210,210,215" fill="1" layer="5" shape="868.26,212.23 868.52,212.39 864.58,219.00 864.33,218.84 868.26,212.23">
        <param key="z" value="2.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0255" type="guardrail" color="210,210,215" fill="1" layer="5" shape="872.45,205.77 868.52,212.39 868.26,212.23 872.20,205.62 872.45,205.77">
        <param key="z" value="1.74"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0256" type="guardrail" color="210,210,215" fill="1" layer="5" shape="876.13,199.01 876.39,199.16 872.45,205.77 872.20,205.62 876.13,199.01">
        <param key="z" value="1.39"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0257" type="guardrail" color="210,210,215" fill="1" layer="5" shape="880.07,192.40 880.33,192.55 876.39,199.16 876.13,199.01 880.07,192.40">
        <param key="z" value="1.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0258" type="guardrail" color="210,210,215" fill="1" layer="5" shape="970.20,316.08 969.91,316.02 971.60,308.65 971.89,308.71 970.20,316.08">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0259" type="guardrail" color="210,210,215" fill="1" layer="5" shape="968.51,323.46 968.22,323.39 969.91,316.02 970.20,316.08 968.51,323.46">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0260" type="guardrail" color="210,210,215" fill="1" layer="5" shape="966.82,330.83 966.52,330.76 968.22,323.39 968.51,323.46 966.82,330.83">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0261" type="guardrail" color="210,210,215" fill="1" layer="5" shape="965.12,338.20 964.83,338.14 966.52,330.76 966.82,330.83 965.12,338.20">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0262" type="guardrail" color="210,210,215" fill="1" layer="5" shape="964.30,340.41 964.83,338.14 965.12,338.20 964.49,340.73 961.94,345.03 961.69,344.88 964.30,340.41">
        <param key="z" value="4.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0263" type="guardrail" color="210,210,215" fill="1" layer="5" shape="958.08,351.53 957.82,351.38 961.69,344.88 961.94,345.03 958.08,351.53">
        <param key="z" value="4.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0264" type="guardrail" color="210,210,215" fill="1" layer="5" shape="954.21,358.03 953.95,357.88 957.82,351.38 958.08,351.53 954.21,358.03">
        <param key="z" value="3.99"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0265" type="guardrail" color="210,210,215" fill="1" layer="5" shape="950.34,364.53 950.08,364.38 953.95,357.88 954.21,358.03 950.34,364.53">
        <param key="z" value="3.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0266" type="guardrail" color="210,210,215" fill="1" layer="5" shape="946.47,371.03 946.21,370.88 950.08,364.38 950.34,364.53 946.47,371.03">
        <param key="z" value="3.22"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0267" type="guardrail" color="210,210,215" fill="1" layer="5" shape="942.60,377.53 942.34,377.38 946.21,370.88 946.47,371.03 942.60,377.53">
        <param key="z" value="2.83"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0268" type="guardrail" color="210,210,215" fill="1" layer="5" shape="938.73,384.03 938.47,383.88 942.34,377.38 942.60,377.53 938.73,384.03">
        <param key="z" value="2.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0269" type="guardrail" color="210,210,215" fill="1" layer="5" shape="934.86,390.53 934.60,390.38 938.47,383.88 938.73,384.03 934.86,390.53">
        <param key="z" value="2.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0270" type="guardrail" color="210,210,215" fill="1" layer="5" shape="930.74,396.88 934.60,390.38 934.86,390.53 930.99,397.03 930.74,396.88">
        <param key="z" value="1.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0271" type="guardrail" color="210,210,215" fill="1" layer="5" shape="927.12,403.53 926.87,403.38 930.74,396.88 930.99,397.03 927.12,403.53">
        <param key="z" value="1.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0272" type="guardrail" color="210,210,215" fill="1" layer="5" shape="923.26,410.03 923.00,409.88 926.87,403.38 927.12,403.53 923.26,410.03">
        <param key="z" value="1.03"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0273" type="guardrail" color="210,210,215" fill="1" layer="5" shape="966.12,315.53 965.83,315.46 967.61,307.73 967.90,307.79 966.12,315.53">
        <param key="z" value="6.51"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0274" type="guardrail" color="210,210,215" fill="1" layer="5" shape="964.35,323.26 964.06,323.19 965.83,315.46 966.12,315.53 964.35,323.26">
        <param key="z" value="6.02"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0275" type="guardrail" color="210,210,215" fill="1" layer="5" shape="962.57,330.99 962.28,330.93 964.06,323.19 964.35,323.26 962.57,330.99">
        <param key="z" value="5.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0276" type="guardrail" color="210,210,215" fill="1" layer="5" shape="960.80,338.73 960.50,338.66 962.28,330.93 962.57,330.99 960.80,338.73">
        <param key="z" value="5.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0277" type="guardrail" color="210,210,215" fill="1" layer="5" shape="956.56,345.47 960.43,338.97 960.50,338.66 960.80,338.73 960.70,339.10 956.82,345.63 956.56,345.47">
        <param key="z" value="4.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0278" type="guardrail" color="210,210,215" fill="1" layer="5" shape="952.76,352.44 952.51,352.29 956.56,345.47 956.82,345.63 952.76,352.44">
        <param key="z" value="4.19"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0279" type="guardrail" color="210,210,215" fill="1" layer="5" shape="948.71,359.26 948.45,359.11 952.51,352.29 952.76,352.44 948.71,359.26">
        <param key="z" value="3.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0280" type="guardrail" color="210,210,215" fill="1" layer="5" shape="944.65,366.08 944.39,365.93 948.45,359.11 948.71,359.26 944.65,366.08">
        <param key="z" value="3.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0281" type="guardrail" color="210,210,215" fill="1" layer="5" shape="940.59,372.90 940.33,372.74 944.39,365.93 944.65,366.08 940.59,372.90">
        <param key="z" value="2.98"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0282" type="guardrail" color="210,210,215" fill="1" layer="5" shape="936.53,379.71 936.27,379.56 940.33,372.74 940.59,372.90 936.53,379.71">
        <param key="z" value="2.58"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0283" type="guardrail" color="210,210,215" fill="1" layer="5" shape="932.47,386.53 932.22,386.38 936.27,379.56 936.53,379.71 932.47,386.53">
        <param key="z" value="2.17"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0284" type="guardrail" color="210,210,215" fill="1" layer="5" shape="928.16,393.20 932.22,386.38 932.47,386.53 928.42,393.35 928.16,393.20">
        <param key="z" value="1.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0285" type="guardrail" color="210,210,215" fill="1" layer="5" shape="924.36,400.17 924.10,400.01 928.16,393.20 928.42,393.35 924.36,400.17">
        <param key="z" value="1.44"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0286" type="guardrail" color="210,210,215" fill="1" layer="5" shape="920.30,406.98 920.04,406.83 924.10,400.01 924.36,400.17 920.30,406.98">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0287" type="guardrail" color="210,210,215" fill="1" layer="5" shape="69.25,320.25 68.95,320.19 70.69,312.62 70.98,312.68 69.25,320.25">
        <param key="z" value="6.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0288" type="guardrail" color="210,210,215" fill="1" layer="5" shape="67.51,327.83 67.21,327.76 68.95,320.19 69.25,320.25 67.51,327.83">
        <param key="z" value="5.90"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0289" type="guardrail" color="210,210,215" fill="1" layer="5" shape="65.77,335.40 65.48,335.33 67.21,327.76 67.51,327.83 65.77,335.40">
        <param key="z" value="5.35"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0290" type="guardrail" color="210,210,215" fill="1" layer="5" shape="64.30,340.41 65.48,335.33 65.77,335.40 64.58,340.50 63.31,342.74 63.05,342.59 64.30,340.41">
        <param key="z" value="4.89"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0291" type="guardrail" color="210,210,215" fill="1" layer="5" shape="59.34,349.42 59.08,349.26 63.05,342.59 63.31,342.74 59.34,349.42">
        <param key="z" value="4.50"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0292" type="guardrail" color="210,210,215" fill="1" layer="5" shape="55.36,356.09 55.10,355.94 59.08,349.26 59.34,349.42 55.36,356.09">
        <param key="z" value="4.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0293" type="guardrail" color="210,210,215" fill="1" layer="5" shape="51.39,362.77 51.13,362.62 55.10,355.94 55.36,356.09 51.39,362.77">
        <param key="z" value="3.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0294" type="guardrail" color="210,210,215" fill="1" layer="5" shape="47.41,369.45 47.16,369.29 51.13,362.62 51.39,362.77 47.41,369.45">
        <param key="z" value="3.31"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0295" type="guardrail" color="210,210,215" fill="1" layer="5" shape="43.44,376.12 43.18,375.97 47.16,369.29 47.41,369.45 43.44,376.12">
        <param key="z" value="2.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0296" type="guardrail" color="210,210,215" fill="1" layer="5" shape="39.47,382.80 39.21,382.65 43.18,375.97 43.44,376.12 39.47,382.80">
        <param key="z" value="2.52"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0297" type="guardrail" color="210,210,215" fill="1" layer="5" shape="35.49,389.48 35.23,389.32 39.21,382.65 39.47,382.80 35.49,389.48">
        <param key="z" value="2.12"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0298" type="guardrail" color="210,210,215" fill="1" layer="5" shape="31.26,396.00 35.23,389.32 35.49,389.48 31.52,396.15 31.26,396.00">
        <param key="z" value="1.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0299" type="guardrail" color="210,210,215" fill="1" layer="5" shape="27.55,402.83 27.29,402.68 31.26,396.00 31.52,396.15 27.55,402.83">
        <param key="z" value="1.41"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0300" type="guardrail" color="210,210,215" fill="1" layer="5" shape="23.57,409.51 23.31,409.35 27.29,402.68 27.55,402.83 23.57,409.51">
        <param key="z" value="1.05"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0301" type="guardrail" color="210,210,215" fill="1" layer="5" shape="65.27,319.26 64.97,319.20 66.70,311.70 66.99,311.76 65.27,319.26">
        <param key="z" value="6.46"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0302" type="guardrail" color="210,210,215" fill="1" layer="5" shape="63.54,326.76 63.25,326.70 64.97,319.20 65.27,319.26 63.54,326.76">
        <param key="z" value="5.91"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0303" type="guardrail" color="210,210,215" fill="1" layer="5" shape="61.82,334.26 61.53,334.20 63.25,326.70 63.54,326.76 61.82,334.26">
        <param key="z" value="5.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0304" type="guardrail" color="210,210,215" fill="1" layer="5" shape="59.03,341.33 60.43,338.97 61.53,334.20 61.82,334.26 60.72,339.08 59.29,341.48 59.03,341.33">
        <param key="z" value="4.84"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0305" type="guardrail" color="210,210,215" fill="1" layer="5" shape="55.35,348.10 55.09,347.94 59.03,341.33 59.29,341.48 55.35,348.10">
        <param key="z" value="4.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0306" type="guardrail" color="210,210,215" fill="1" layer="5" shape="51.42,354.71 51.16,354.55 55.09,347.94 55.35,348.10 51.42,354.71">
        <param key="z" value="4.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0307" type="guardrail" color="210,210,215" fill="1" layer="5" shape="47.48,361.32 47.22,361.17 51.16,354.55 51.42,354.71 47.48,361.32">
        <param key="z" value="3.67"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0308" type="guardrail" color="210,210,215" fill="1" layer="5" shape="43.54,367.93 43.29,367.78 47.22,361.17 47.48,361.32 43.54,367.93">
        <param key="z" value="3.28"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0309" type="guardrail" color="210,210,215" fill="1" layer="5" shape="39.61,374.54 39.35,374.39 43.29,367.78 43.54,367.93 39.61,374.54">
        <param key="z" value="2.88"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0310" type="guardrail" color="210,210,215" fill="1" layer="5" shape="35.67,381.16 35.42,381.00 39.35,374.39 39.61,374.54 35.67,381.16">
        <param key="z" value="2.49"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0311" type="guardrail" color="210,210,215" fill="1" layer="5" shape="31.74,387.77 31.48,387.61 35.42,381.00 35.67,381.16 31.74,387.77">
        <param key="z" value="2.10"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0312" type="guardrail" color="210,210,215" fill="1" layer="5" shape="27.55,394.23 31.48,387.61 31.74,387.77 27.80,394.38 27.55,394.23">
        <param key="z" value="1.74"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0313" type="guardrail" color="210,210,215" fill="1" layer="5" shape="23.87,400.99 23.61,400.84 27.55,394.23 27.80,394.38 23.87,400.99">
        <param key="z" value="1.39"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0314" type="guardrail" color="210,210,215" fill="1" layer="5" shape="19.93,407.60 19.67,407.45 23.61,400.84 23.87,400.99 19.93,407.60">
        <param key="z" value="1.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0315" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-70.20,283.92 -69.91,283.98 -71.60,291.35 -71.89,291.29 -70.20,283.92">
        <param key="z" value="6.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0316" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-68.51,276.54 -68.22,276.61 -69.91,283.98 -70.20,283.92 -68.51,276.54">
        <param key="z" value="6.07"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0317" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-66.82,269.17 -66.52,269.24 -68.22,276.61 -68.51,276.54 -66.82,269.17">
        <param key="z" value="5.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0318" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-65.12,261.80 -64.83,261.86 -66.52,269.24 -66.82,269.17 -65.12,261.80">
        <param key="z" value="5.13"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0319" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-64.30,259.59 -64.83,261.86 -65.12,261.80 -64.49,259.27 -61.94,254.97 -61.69,255.12 -64.30,259.59">
        <param key="z" value="4.76"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0320" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-58.08,248.47 -57.82,248.62 -61.69,255.12 -61.94,254.97 -58.08,248.47">
        <param key="z" value="4.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0321" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-54.21,241.97 -53.95,242.12 -57.82,248.62 -58.08,248.47 -54.21,241.97">
        <param key="z" value="3.99"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0322" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-50.34,235.47 -50.08,235.62 -53.95,242.12 -54.21,241.97 -50.34,235.47">
        <param key="z" value="3.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0323" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-46.47,228.97 -46.21,229.12 -50.08,235.62 -50.34,235.47 -46.47,228.97">
        <param key="z" value="3.22"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0324" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-42.60,222.47 -42.34,222.62 -46.21,229.12 -46.47,228.97 -42.60,222.47">
        <param key="z" value="2.83"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0325" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-38.73,215.97 -38.47,216.12 -42.34,222.62 -42.60,222.47 -38.73,215.97">
        <param key="z" value="2.45"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0326" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-34.86,209.47 -34.60,209.62 -38.47,216.12 -38.73,215.97 -34.86,209.47">
        <param key="z" value="2.06"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0327" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-30.74,203.12 -34.60,209.62 -34.86,209.47 -30.99,202.97 -30.74,203.12">
        <param key="z" value="1.71"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0328" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-27.12,196.47 -26.87,196.62 -30.74,203.12 -30.99,202.97 -27.12,196.47">
        <param key="z" value="1.37"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0329" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-23.26,189.97 -23.00,190.12 -26.87,196.62 -27.12,196.47 -23.26,189.97">
        <param key="z" value="1.03"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0330" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-66.12,284.47 -65.83,284.54 -67.61,292.27 -67.90,292.21 -66.12,284.47">
        <param key="z" value="6.51"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0331" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-64.35,276.74 -64.06,276.81 -65.83,284.54 -66.12,284.47 -64.35,276.74">
        <param key="z" value="6.02"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0332" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-62.57,269.01 -62.28,269.07 -64.06,276.81 -64.35,276.74 -62.57,269.01">
        <param key="z" value="5.53"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0333" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-60.80,261.27 -60.50,261.34 -62.28,269.07 -62.57,269.01 -60.80,261.27">
        <param key="z" value="5.04"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0334" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-56.56,254.53 -60.43,261.03 -60.50,261.34 -60.80,261.27 -60.70,260.90 -56.82,254.37 -56.56,254.53">
        <param key="z" value="4.60"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0335" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-52.76,247.56 -52.51,247.71 -56.56,254.53 -56.82,254.37 -52.76,247.56">
        <param key="z" value="4.19"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0336" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-48.71,240.74 -48.45,240.89 -52.51,247.71 -52.76,247.56 -48.71,240.74">
        <param key="z" value="3.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0337" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-44.65,233.92 -44.39,234.07 -48.45,240.89 -48.71,240.74 -44.65,233.92">
        <param key="z" value="3.38"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0338" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-40.59,227.10 -40.33,227.26 -44.39,234.07 -44.65,233.92 -40.59,227.10">
        <param key="z" value="2.98"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0339" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-36.53,220.29 -36.27,220.44 -40.33,227.26 -40.59,227.10 -36.53,220.29">
        <param key="z" value="2.58"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0340" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-32.47,213.47 -32.22,213.62 -36.27,220.44 -36.53,220.29 -32.47,213.47">
        <param key="z" value="2.17"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0341" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-28.16,206.80 -32.22,213.62 -32.47,213.47 -28.42,206.65 -28.16,206.80">
        <param key="z" value="1.79"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0342" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-24.36,199.83 -24.10,199.99 -28.16,206.80 -28.42,206.65 -24.36,199.83">
        <param key="z" value="1.44"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="guardrail_0343" type="guardrail" color="210,210,215" fill="1" layer="5" shape="-20.30,193.02 -20.04,193.17 -24.10,199.99 -24.36,199.83 -20.30,193.02">
        <param key="z" value="1.08"/>
        <param key="height" value="0.90"/>
    </poly>
    <poly id="wall_0000" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,107.82 899.75,107.82 899.75,100.00 900.25,100.00 900.25,107.82">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0001" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,115.64 899.75,115.64 899.75,107.82 900.25,107.82 900.25,115.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0002" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,123.46 899.75,123.46 899.75,115.64 900.25,115.64 900.25,123.46">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0003" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,131.28 899.75,131.28 899.75,123.46 900.25,123.46 900.25,131.28">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0004" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,139.11 899.75,139.11 899.75,131.28 900.25,131.28 900.25,139.11">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0005" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,146.93 899.75,146.93 899.75,139.11 900.25,139.11 900.25,146.93">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0006" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,154.75 899.75,154.75 899.75,146.93 900.25,146.93 900.25,154.75">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0007" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,162.57 899.75,162.57 899.75,154.75 900.25,154.75 900.25,162.57">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0008" type="wall" color="150,150,150" fill="1" layer="2" shape="899.64,507.78 899.14,507.74 899.76,499.91 900.26,499.95 899.64,507.78">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0009" type="wall" color="150,150,150" fill="1" layer="2" shape="899.03,515.60 898.53,515.57 899.14,507.74 899.64,507.78 899.03,515.60">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0010" type="wall" color="150,150,150" fill="1" layer="2" shape="896.71,523.16 898.53,515.57 899.03,515.60 897.20,523.28 896.71,523.16">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0011" type="wall" color="150,150,150" fill="1" layer="2" shape="895.36,530.92 894.88,530.80 896.71,523.16 897.20,523.28 895.36,530.92">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0012" type="wall" color="150,150,150" fill="1" layer="2" shape="891.89,538.02 894.88,530.80 895.36,530.92 892.35,538.21 891.89,538.02">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0013" type="wall" color="150,150,150" fill="1" layer="2" shape="889.34,545.46 888.88,545.27 891.89,538.02 892.35,538.21 889.34,545.46">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0014" type="wall" color="150,150,150" fill="1" layer="2" shape="884.80,551.94 888.88,545.27 889.34,545.46 885.22,552.20 884.80,551.94">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0015" type="wall" color="150,150,150" fill="1" layer="2" shape="881.12,558.89 880.69,558.63 884.80,551.94 885.22,552.20 881.12,558.89">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0016" type="wall" color="150,150,150" fill="1" layer="2" shape="880.71,558.62 881.10,558.92 876.00,564.90 875.62,564.57 880.71,558.62">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0017" type="wall" color="150,150,150" fill="1" layer="2" shape="870.90,570.87 870.52,570.54 875.62,564.57 876.00,564.90 870.90,570.87">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0018" type="wall" color="150,150,150" fill="1" layer="2" shape="864.90,576.00 864.57,575.62 870.54,570.52 870.87,570.90 864.90,576.00">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0019" type="wall" color="150,150,150" fill="1" layer="2" shape="858.62,580.71 864.57,575.62 864.90,576.00 858.92,581.10 858.62,580.71">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0020" type="wall" color="150,150,150" fill="1" layer="2" shape="852.20,585.22 851.94,584.80 858.63,580.69 858.89,581.12 852.20,585.22">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0021" type="wall" color="150,150,150" fill="1" layer="2" shape="845.27,588.88 851.94,584.80 852.20,585.22 845.51,589.32 845.27,588.88">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0022" type="wall" color="150,150,150" fill="1" layer="2" shape="838.21,592.35 838.02,591.89 845.27,588.88 845.46,589.34 838.21,592.35">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0023" type="wall" color="150,150,150" fill="1" layer="2" shape="830.80,594.88 838.02,591.89 838.21,592.35 830.98,595.35 830.92,595.36 830.80,594.88">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0024" type="wall" color="150,150,150" fill="1" layer="2" shape="823.28,597.20 823.16,596.71 830.80,594.88 830.92,595.36 823.28,597.20">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0025" type="wall" color="150,150,150" fill="1" layer="2" shape="815.57,598.53 823.16,596.71 823.28,597.20 815.68,599.02 815.60,599.03 815.57,598.53">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0026" type="wall" color="150,150,150" fill="1" layer="2" shape="807.78,599.64 807.74,599.14 815.57,598.53 815.60,599.03 807.78,599.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0027" type="wall" color="150,150,150" fill="1" layer="2" shape="799.95,600.26 799.91,599.76 807.74,599.14 807.78,599.64 799.95,600.26">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0028" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,180.64 899.75,180.64 899.75,172.68 900.25,172.68 900.25,180.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0029" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,188.59 899.75,188.59 899.75,180.64 900.25,180.64 900.25,188.59">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0030" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,196.55 899.75,196.55 899.75,188.59 900.25,188.59 900.25,196.55">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0031" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,204.51 899.75,204.51 899.75,196.55 900.25,196.55 900.25,204.51">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0032" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,212.47 899.75,212.47 899.75,204.51 900.25,204.51 900.25,212.47">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0033" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,220.43 899.75,220.43 899.75,212.47 900.25,212.47 900.25,220.43">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0034" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,228.38 899.75,228.38 899.75,220.43 900.25,220.43 900.25,228.38">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0035" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,236.34 899.75,236.34 899.75,228.38 900.25,228.38 900.25,236.34">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0036" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,244.30 899.75,244.30 899.75,236.34 900.25,236.34 900.25,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0037" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,252.25 899.75,252.25 899.75,244.30 900.25,244.30 900.25,252.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0038" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,260.21 899.75,260.21 899.75,252.25 900.25,252.25 900.25,260.21">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0039" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,268.17 899.75,268.17 899.75,260.21 900.25,260.21 900.25,268.17">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0040" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,276.13 899.75,276.13 899.75,268.17 900.25,268.17 900.25,276.13">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0041" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,284.09 899.75,284.09 899.75,276.13 900.25,276.13 900.25,284.09">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0042" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,292.04 899.75,292.04 899.75,284.09 900.25,284.09 900.25,292.04">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0043" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,292.04 900.25,293.35 899.75,293.35 899.75,292.04 900.25,292.04">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0044" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,307.96 899.75,307.96 899.75,306.65 900.25,306.65 900.25,307.96">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0045" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,315.91 899.75,315.91 899.75,307.96 900.25,307.96 900.25,315.91">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0046" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,323.87 899.75,323.87 899.75,315.91 900.25,315.91 900.25,323.87">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0047" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,331.83 899.75,331.83 899.75,323.87 900.25,323.87 900.25,331.83">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0048" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,339.79 899.75,339.79 899.75,331.83 900.25,331.83 900.25,339.79">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0049" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,347.75 899.75,347.75 899.75,339.79 900.25,339.79 900.25,347.75">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0050" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,355.70 899.75,355.70 899.75,347.75 900.25,347.75 900.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0051" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,363.66 899.75,363.66 899.75,355.70 900.25,355.70 900.25,363.66">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0052" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,371.62 899.75,371.62 899.75,363.66 900.25,363.66 900.25,371.62">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0053" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,379.57 899.75,379.57 899.75,371.62 900.25,371.62 900.25,379.57">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0054" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,387.53 899.75,387.53 899.75,379.57 900.25,379.57 900.25,387.53">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0055" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,395.49 899.75,395.49 899.75,387.53 900.25,387.53 900.25,395.49">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0056" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,403.45 899.75,403.45 899.75,395.49 900.25,395.49 900.25,403.45">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0057" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,411.40 899.75,411.40 899.75,403.45 900.25,403.45 900.25,411.40">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0058" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,419.36 899.75,419.36 899.75,411.40 900.25,411.40 900.25,419.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0059" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,427.32 899.75,427.32 899.75,419.36 900.25,419.36 900.25,427.32">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0060" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,445.25 899.75,445.25 899.75,437.43 900.25,437.43 900.25,445.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0061" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,453.07 899.75,453.07 899.75,445.25 900.25,445.25 900.25,453.07">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0062" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,460.89 899.75,460.89 899.75,453.07 900.25,453.07 900.25,460.89">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0063" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,468.72 899.75,468.72 899.75,460.89 900.25,460.89 900.25,468.72">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0064" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,476.54 899.75,476.54 899.75,468.72 900.25,468.72 900.25,476.54">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0065" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,484.36 899.75,484.36 899.75,476.54 900.25,476.54 900.25,484.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0066" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,492.18 899.75,492.18 899.75,484.36 900.25,484.36 900.25,492.18">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0067" type="wall" color="150,150,150" fill="1" layer="2" shape="900.25,500.00 899.75,500.00 899.75,492.18 900.25,492.18 900.25,500.00">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0068" type="wall" color="150,150,150" fill="1" layer="2" shape="92.22,599.64 92.26,599.14 100.09,599.76 100.05,600.26 92.22,599.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0069" type="wall" color="150,150,150" fill="1" layer="2" shape="84.40,599.03 84.43,598.53 92.26,599.14 92.22,599.64 84.40,599.03">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0070" type="wall" color="150,150,150" fill="1" layer="2" shape="76.84,596.71 84.43,598.53 84.40,599.03 76.72,597.20 76.84,596.71">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0071" type="wall" color="150,150,150" fill="1" layer="2" shape="69.08,595.36 69.20,594.88 76.84,596.71 76.72,597.20 69.08,595.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0072" type="wall" color="150,150,150" fill="1" layer="2" shape="61.98,591.89 69.20,594.88 69.08,595.36 61.79,592.35 61.98,591.89">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0073" type="wall" color="150,150,150" fill="1" layer="2" shape="54.54,589.34 54.73,588.88 61.98,591.89 61.79,592.35 54.54,589.34">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0074" type="wall" color="150,150,150" fill="1" layer="2" shape="48.06,584.80 54.73,588.88 54.54,589.34 47.80,585.22 48.06,584.80">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0075" type="wall" color="150,150,150" fill="1" layer="2" shape="41.11,581.12 41.37,580.69 48.06,584.80 47.80,585.22 41.11,581.12">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0076" type="wall" color="150,150,150" fill="1" layer="2" shape="41.38,580.71 41.08,581.10 35.10,576.00 35.43,575.62 41.38,580.71">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0077" type="wall" color="150,150,150" fill="1" layer="2" shape="29.13,570.90 29.46,570.52 35.43,575.62 35.10,576.00 29.13,570.90">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0078" type="wall" color="150,150,150" fill="1" layer="2" shape="29.48,570.55 29.12,570.89 24.00,564.90 24.38,564.57 29.48,570.55">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0079" type="wall" color="150,150,150" fill="1" layer="2" shape="19.29,558.62 24.38,564.57 24.00,564.90 18.90,558.92 19.29,558.62">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0080" type="wall" color="150,150,150" fill="1" layer="2" shape="14.78,552.20 15.20,551.94 19.31,558.63 18.88,558.89 14.78,552.20">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0081" type="wall" color="150,150,150" fill="1" layer="2" shape="11.12,545.27 15.20,551.94 14.78,552.20 10.68,545.51 11.12,545.27">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0082" type="wall" color="150,150,150" fill="1" layer="2" shape="7.65,538.21 8.11,538.02 11.12,545.27 10.66,545.46 7.65,538.21">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0083" type="wall" color="150,150,150" fill="1" layer="2" shape="5.12,530.80 8.11,538.02 7.65,538.21 4.65,530.98 4.64,530.92 5.12,530.80">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0084" type="wall" color="150,150,150" fill="1" layer="2" shape="2.80,523.28 3.29,523.16 5.12,530.80 4.64,530.92 2.80,523.28">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0085" type="wall" color="150,150,150" fill="1" layer="2" shape="1.47,515.57 3.29,523.16 2.80,523.28 0.98,515.68 0.97,515.60 1.47,515.57">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0086" type="wall" color="150,150,150" fill="1" layer="2" shape="0.36,507.78 0.86,507.74 1.47,515.57 0.97,515.60 0.36,507.78">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0087" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.26,499.95 0.24,499.91 0.86,507.74 0.36,507.78 -0.26,499.95">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0088" type="wall" color="150,150,150" fill="1" layer="2" shape="792.05,600.25 792.05,599.75 800.00,599.75 800.00,600.25 792.05,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0089" type="wall" color="150,150,150" fill="1" layer="2" shape="784.09,600.25 784.09,599.75 792.05,599.75 792.05,600.25 784.09,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0090" type="wall" color="150,150,150" fill="1" layer="2" shape="776.14,600.25 776.14,599.75 784.09,599.75 784.09,600.25 776.14,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0091" type="wall" color="150,150,150" fill="1" layer="2" shape="768.18,600.25 768.18,599.75 776.14,599.75 776.14,600.25 768.18,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0092" type="wall" color="150,150,150" fill="1" layer="2" shape="760.23,600.25 760.23,599.75 768.18,599.75 768.18,600.25 760.23,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0093" type="wall" color="150,150,150" fill="1" layer="2" shape="752.27,600.25 752.27,599.75 760.23,599.75 760.23,600.25 752.27,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0094" type="wall" color="150,150,150" fill="1" layer="2" shape="744.32,600.25 744.32,599.75 752.27,599.75 752.27,600.25 744.32,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0095" type="wall" color="150,150,150" fill="1" layer="2" shape="736.36,600.25 736.36,599.75 744.32,599.75 744.32,600.25 736.36,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0096" type="wall" color="150,150,150" fill="1" layer="2" shape="728.41,600.25 728.41,599.75 736.36,599.75 736.36,600.25 728.41,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0097" type="wall" color="150,150,150" fill="1" layer="2" shape="720.45,600.25 720.45,599.75 728.41,599.75 728.41,600.25 720.45,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0098" type="wall" color="150,150,150" fill="1" layer="2" shape="712.50,600.25 712.50,599.75 720.45,599.75 720.45,600.25 712.50,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0099" type="wall" color="150,150,150" fill="1" layer="2" shape="704.55,600.25 704.55,599.75 712.50,599.75 712.50,600.25 704.55,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0100" type="wall" color="150,150,150" fill="1" layer="2" shape="696.59,600.25 696.59,599.75 704.55,599.75 704.55,600.25 696.59,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0101" type="wall" color="150,150,150" fill="1" layer="2" shape="688.64,600.25 688.64,599.75 696.59,599.75 696.59,600.25 688.64,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0102" type="wall" color="150,150,150" fill="1" layer="2" shape="680.68,600.25 680.68,599.75 688.64,599.75 688.64,600.25 680.68,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0103" type="wall" color="150,150,150" fill="1" layer="2" shape="672.73,600.25 672.73,599.75 680.68,599.75 680.68,600.25 672.73,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0104" type="wall" color="150,150,150" fill="1" layer="2" shape="664.77,600.25 664.77,599.75 672.73,599.75 672.73,600.25 664.77,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0105" type="wall" color="150,150,150" fill="1" layer="2" shape="656.82,600.25 656.82,599.75 664.77,599.75 664.77,600.25 656.82,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0106" type="wall" color="150,150,150" fill="1" layer="2" shape="648.86,600.25 648.86,599.75 656.82,599.75 656.82,600.25 648.86,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0107" type="wall" color="150,150,150" fill="1" layer="2" shape="640.91,600.25 640.91,599.75 648.86,599.75 648.86,600.25 640.91,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0108" type="wall" color="150,150,150" fill="1" layer="2" shape="632.95,600.25 632.95,599.75 640.91,599.75 640.91,600.25 632.95,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0109" type="wall" color="150,150,150" fill="1" layer="2" shape="625.00,600.25 625.00,599.75 632.95,599.75 632.95,600.25 625.00,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0110" type="wall" color="150,150,150" fill="1" layer="2" shape="617.05,600.25 617.05,599.75 625.00,599.75 625.00,600.25 617.05,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0111" type="wall" color="150,150,150" fill="1" layer="2" shape="609.09,600.25 609.09,599.75 617.05,599.75 617.05,600.25 609.09,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0112" type="wall" color="150,150,150" fill="1" layer="2" shape="601.14,600.25 601.14,599.75 609.09,599.75 609.09,600.25 601.14,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0113" type="wall" color="150,150,150" fill="1" layer="2" shape="593.18,600.25 593.18,599.75 601.14,599.75 601.14,600.25 593.18,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0114" type="wall" color="150,150,150" fill="1" layer="2" shape="585.23,600.25 585.23,599.75 593.18,599.75 593.18,600.25 585.23,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0115" type="wall" color="150,150,150" fill="1" layer="2" shape="577.27,600.25 577.27,599.75 585.23,599.75 585.23,600.25 577.27,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0116" type="wall" color="150,150,150" fill="1" layer="2" shape="569.32,600.25 569.32,599.75 577.27,599.75 577.27,600.25 569.32,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0117" type="wall" color="150,150,150" fill="1" layer="2" shape="561.36,600.25 561.36,599.75 569.32,599.75 569.32,600.25 561.36,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0118" type="wall" color="150,150,150" fill="1" layer="2" shape="553.41,600.25 553.41,599.75 561.36,599.75 561.36,600.25 553.41,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0119" type="wall" color="150,150,150" fill="1" layer="2" shape="545.45,600.25 545.45,599.75 553.41,599.75 553.41,600.25 545.45,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0120" type="wall" color="150,150,150" fill="1" layer="2" shape="537.50,600.25 537.50,599.75 545.45,599.75 545.45,600.25 537.50,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0121" type="wall" color="150,150,150" fill="1" layer="2" shape="529.55,600.25 529.55,599.75 537.50,599.75 537.50,600.25 529.55,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0122" type="wall" color="150,150,150" fill="1" layer="2" shape="521.59,600.25 521.59,599.75 529.55,599.75 529.55,600.25 521.59,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0123" type="wall" color="150,150,150" fill="1" layer="2" shape="513.64,600.25 513.64,599.75 521.59,599.75 521.59,600.25 513.64,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0124" type="wall" color="150,150,150" fill="1" layer="2" shape="505.68,600.25 505.68,599.75 513.64,599.75 513.64,600.25 505.68,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0125" type="wall" color="150,150,150" fill="1" layer="2" shape="497.73,600.25 497.73,599.75 505.68,599.75 505.68,600.25 497.73,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0126" type="wall" color="150,150,150" fill="1" layer="2" shape="489.77,600.25 489.77,599.75 497.73,599.75 497.73,600.25 489.77,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0127" type="wall" color="150,150,150" fill="1" layer="2" shape="481.82,600.25 481.82,599.75 489.77,599.75 489.77,600.25 481.82,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0128" type="wall" color="150,150,150" fill="1" layer="2" shape="473.86,600.25 473.86,599.75 481.82,599.75 481.82,600.25 473.86,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0129" type="wall" color="150,150,150" fill="1" layer="2" shape="465.91,600.25 465.91,599.75 473.86,599.75 473.86,600.25 465.91,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0130" type="wall" color="150,150,150" fill="1" layer="2" shape="457.95,600.25 457.95,599.75 465.91,599.75 465.91,600.25 457.95,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0131" type="wall" color="150,150,150" fill="1" layer="2" shape="450.00,600.25 450.00,599.75 457.95,599.75 457.95,600.25 450.00,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0132" type="wall" color="150,150,150" fill="1" layer="2" shape="442.05,600.25 442.05,599.75 450.00,599.75 450.00,600.25 442.05,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0133" type="wall" color="150,150,150" fill="1" layer="2" shape="434.09,600.25 434.09,599.75 442.05,599.75 442.05,600.25 434.09,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0134" type="wall" color="150,150,150" fill="1" layer="2" shape="426.14,600.25 426.14,599.75 434.09,599.75 434.09,600.25 426.14,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0135" type="wall" color="150,150,150" fill="1" layer="2" shape="418.18,600.25 418.18,599.75 426.14,599.75 426.14,600.25 418.18,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0136" type="wall" color="150,150,150" fill="1" layer="2" shape="410.23,600.25 410.23,599.75 418.18,599.75 418.18,600.25 410.23,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0137" type="wall" color="150,150,150" fill="1" layer="2" shape="402.27,600.25 402.27,599.75 410.23,599.75 410.23,600.25 402.27,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0138" type="wall" color="150,150,150" fill="1" layer="2" shape="394.32,600.25 394.32,599.75 402.27,599.75 402.27,600.25 394.32,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0139" type="wall" color="150,150,150" fill="1" layer="2" shape="386.36,600.25 386.36,599.75 394.32,599.75 394.32,600.25 386.36,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0140" type="wall" color="150,150,150" fill="1" layer="2" shape="378.41,600.25 378.41,599.75 386.36,599.75 386.36,600.25 378.41,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0141" type="wall" color="150,150,150" fill="1" layer="2" shape="370.45,600.25 370.45,599.75 378.41,599.75 378.41,600.25 370.45,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0142" type="wall" color="150,150,150" fill="1" layer="2" shape="362.50,600.25 362.50,599.75 370.45,599.75 370.45,600.25 362.50,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0143" type="wall" color="150,150,150" fill="1" layer="2" shape="354.55,600.25 354.55,599.75 362.50,599.75 362.50,600.25 354.55,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0144" type="wall" color="150,150,150" fill="1" layer="2" shape="346.59,600.25 346.59,599.75 354.55,599.75 354.55,600.25 346.59,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0145" type="wall" color="150,150,150" fill="1" layer="2" shape="338.64,600.25 338.64,599.75 346.59,599.75 346.59,600.25 338.64,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0146" type="wall" color="150,150,150" fill="1" layer="2" shape="330.68,600.25 330.68,599.75 338.64,599.75 338.64,600.25 330.68,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0147" type="wall" color="150,150,150" fill="1" layer="2" shape="322.73,600.25 322.73,599.75 330.68,599.75 330.68,600.25 322.73,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0148" type="wall" color="150,150,150" fill="1" layer="2" shape="314.77,600.25 314.77,599.75 322.73,599.75 322.73,600.25 314.77,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0149" type="wall" color="150,150,150" fill="1" layer="2" shape="306.82,600.25 306.82,599.75 314.77,599.75 314.77,600.25 306.82,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0150" type="wall" color="150,150,150" fill="1" layer="2" shape="298.86,600.25 298.86,599.75 306.82,599.75 306.82,600.25 298.86,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0151" type="wall" color="150,150,150" fill="1" layer="2" shape="290.91,600.25 290.91,599.75 298.86,599.75 298.86,600.25 290.91,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0152" type="wall" color="150,150,150" fill="1" layer="2" shape="282.95,600.25 282.95,599.75 290.91,599.75 290.91,600.25 282.95,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0153" type="wall" color="150,150,150" fill="1" layer="2" shape="275.00,600.25 275.00,599.75 282.95,599.75 282.95,600.25 275.00,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0154" type="wall" color="150,150,150" fill="1" layer="2" shape="267.05,600.25 267.05,599.75 275.00,599.75 275.00,600.25 267.05,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0155" type="wall" color="150,150,150" fill="1" layer="2" shape="259.09,600.25 259.09,599.75 267.05,599.75 267.05,600.25 259.09,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0156" type="wall" color="150,150,150" fill="1" layer="2" shape="251.14,600.25 251.14,599.75 259.09,599.75 259.09,600.25 251.14,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0157" type="wall" color="150,150,150" fill="1" layer="2" shape="243.18,600.25 243.18,599.75 251.14,599.75 251.14,600.25 243.18,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0158" type="wall" color="150,150,150" fill="1" layer="2" shape="235.23,600.25 235.23,599.75 243.18,599.75 243.18,600.25 235.23,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0159" type="wall" color="150,150,150" fill="1" layer="2" shape="227.27,600.25 227.27,599.75 235.23,599.75 235.23,600.25 227.27,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0160" type="wall" color="150,150,150" fill="1" layer="2" shape="219.32,600.25 219.32,599.75 227.27,599.75 227.27,600.25 219.32,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0161" type="wall" color="150,150,150" fill="1" layer="2" shape="211.36,600.25 211.36,599.75 219.32,599.75 219.32,600.25 211.36,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0162" type="wall" color="150,150,150" fill="1" layer="2" shape="203.41,600.25 203.41,599.75 211.36,599.75 211.36,600.25 203.41,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0163" type="wall" color="150,150,150" fill="1" layer="2" shape="195.45,600.25 195.45,599.75 203.41,599.75 203.41,600.25 195.45,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0164" type="wall" color="150,150,150" fill="1" layer="2" shape="187.50,600.25 187.50,599.75 195.45,599.75 195.45,600.25 187.50,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0165" type="wall" color="150,150,150" fill="1" layer="2" shape="179.55,600.25 179.55,599.75 187.50,599.75 187.50,600.25 179.55,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0166" type="wall" color="150,150,150" fill="1" layer="2" shape="171.59,600.25 171.59,599.75 179.55,599.75 179.55,600.25 171.59,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0167" type="wall" color="150,150,150" fill="1" layer="2" shape="163.64,600.25 163.64,599.75 171.59,599.75 171.59,600.25 163.64,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0168" type="wall" color="150,150,150" fill="1" layer="2" shape="155.68,600.25 155.68,599.75 163.64,599.75 163.64,600.25 155.68,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0169" type="wall" color="150,150,150" fill="1" layer="2" shape="147.73,600.25 147.73,599.75 155.68,599.75 155.68,600.25 147.73,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0170" type="wall" color="150,150,150" fill="1" layer="2" shape="139.77,600.25 139.77,599.75 147.73,599.75 147.73,600.25 139.77,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0171" type="wall" color="150,150,150" fill="1" layer="2" shape="131.82,600.25 131.82,599.75 139.77,599.75 139.77,600.25 131.82,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0172" type="wall" color="150,150,150" fill="1" layer="2" shape="123.86,600.25 123.86,599.75 131.82,599.75 131.82,600.25 123.86,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0173" type="wall" color="150,150,150" fill="1" layer="2" shape="115.91,600.25 115.91,599.75 123.86,599.75 123.86,600.25 115.91,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0174" type="wall" color="150,150,150" fill="1" layer="2" shape="107.95,600.25 107.95,599.75 115.91,599.75 115.91,600.25 107.95,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0175" type="wall" color="150,150,150" fill="1" layer="2" shape="100.00,600.25 100.00,599.75 107.95,599.75 107.95,600.25 100.00,600.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0176" type="wall" color="150,150,150" fill="1" layer="2" shape="107.95,-0.25 107.95,0.25 100.00,0.25 100.00,-0.25 107.95,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0177" type="wall" color="150,150,150" fill="1" layer="2" shape="115.91,-0.25 115.91,0.25 107.95,0.25 107.95,-0.25 115.91,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0178" type="wall" color="150,150,150" fill="1" layer="2" shape="123.86,-0.25 123.86,0.25 115.91,0.25 115.91,-0.25 123.86,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0179" type="wall" color="150,150,150" fill="1" layer="2" shape="131.82,-0.25 131.82,0.25 123.86,0.25 123.86,-0.25 131.82,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0180" type="wall" color="150,150,150" fill="1" layer="2" shape="139.77,-0.25 139.77,0.25 131.82,0.25 131.82,-0.25 139.77,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0181" type="wall" color="150,150,150" fill="1" layer="2" shape="147.73,-0.25 147.73,0.25 139.77,0.25 139.77,-0.25 147.73,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0182" type="wall" color="150,150,150" fill="1" layer="2" shape="155.68,-0.25 155.68,0.25 147.73,0.25 147.73,-0.25 155.68,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0183" type="wall" color="150,150,150" fill="1" layer="2" shape="163.64,-0.25 163.64,0.25 155.68,0.25 155.68,-0.25 163.64,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0184" type="wall" color="150,150,150" fill="1" layer="2" shape="171.59,-0.25 171.59,0.25 163.64,0.25 163.64,-0.25 171.59,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0185" type="wall" color="150,150,150" fill="1" layer="2" shape="179.55,-0.25 179.55,0.25 171.59,0.25 171.59,-0.25 179.55,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0186" type="wall" color="150,150,150" fill="1" layer="2" shape="187.50,-0.25 187.50,0.25 179.55,0.25 179.55,-0.25 187.50,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0187" type="wall" color="150,150,150" fill="1" layer="2" shape="195.45,-0.25 195.45,0.25 187.50,0.25 187.50,-0.25 195.45,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0188" type="wall" color="150,150,150" fill="1" layer="2" shape="203.41,-0.25 203.41,0.25 195.45,0.25 195.45,-0.25 203.41,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0189" type="wall" color="150,150,150" fill="1" layer="2" shape="211.36,-0.25 211.36,0.25 203.41,0.25 203.41,-0.25 211.36,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0190" type="wall" color="150,150,150" fill="1" layer="2" shape="219.32,-0.25 219.32,0.25 211.36,0.25 211.36,-0.25 219.32,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0191" type="wall" color="150,150,150" fill="1" layer="2" shape="227.27,-0.25 227.27,0.25 219.32,0.25 219.32,-0.25 227.27,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0192" type="wall" color="150,150,150" fill="1" layer="2" shape="235.23,-0.25 235.23,0.25 227.27,0.25 227.27,-0.25 235.23,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0193" type="wall" color="150,150,150" fill="1" layer="2" shape="243.18,-0.25 243.18,0.25 235.23,0.25 235.23,-0.25 243.18,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0194" type="wall" color="150,150,150" fill="1" layer="2" shape="251.14,-0.25 251.14,0.25 243.18,0.25 243.18,-0.25 251.14,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0195" type="wall" color="150,150,150" fill="1" layer="2" shape="259.09,-0.25 259.09,0.25 251.14,0.25 251.14,-0.25 259.09,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0196" type="wall" color="150,150,150" fill="1" layer="2" shape="267.05,-0.25 267.05,0.25 259.09,0.25 259.09,-0.25 267.05,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0197" type="wall" color="150,150,150" fill="1" layer="2" shape="275.00,-0.25 275.00,0.25 267.05,0.25 267.05,-0.25 275.00,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0198" type="wall" color="150,150,150" fill="1" layer="2" shape="282.95,-0.25 282.95,0.25 275.00,0.25 275.00,-0.25 282.95,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0199" type="wall" color="150,150,150" fill="1" layer="2" shape="290.91,-0.25 290.91,0.25 282.95,0.25 282.95,-0.25 290.91,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0200" type="wall" color="150,150,150" fill="1" layer="2" shape="298.86,-0.25 298.86,0.25 290.91,0.25 290.91,-0.25 298.86,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0201" type="wall" color="150,150,150" fill="1" layer="2" shape="306.82,-0.25 306.82,0.25 298.86,0.25 298.86,-0.25 306.82,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0202" type="wall" color="150,150,150" fill="1" layer="2" shape="314.77,-0.25 314.77,0.25 306.82,0.25 306.82,-0.25 314.77,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0203" type="wall" color="150,150,150" fill="1" layer="2" shape="322.73,-0.25 322.73,0.25 314.77,0.25 314.77,-0.25 322.73,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0204" type="wall" color="150,150,150" fill="1" layer="2" shape="330.68,-0.25 330.68,0.25 322.73,0.25 322.73,-0.25 330.68,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0205" type="wall" color="150,150,150" fill="1" layer="2" shape="338.64,-0.25 338.64,0.25 330.68,0.25 330.68,-0.25 338.64,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0206" type="wall" color="150,150,150" fill="1" layer="2" shape="346.59,-0.25 346.59,0.25 338.64,0.25 338.64,-0.25 346.59,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0207" type="wall" color="150,150,150" fill="1" layer="2" shape="354.55,-0.25 354.55,0.25 346.59,0.25 346.59,-0.25 354.55,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0208" type="wall" color="150,150,150" fill="1" layer="2" shape="362.50,-0.25 362.50,0.25 354.55,0.25 354.55,-0.25 362.50,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0209" type="wall" color="150,150,150" fill="1" layer="2" shape="370.45,-0.25 370.45,0.25 362.50,0.25 362.50,-0.25 370.45,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0210" type="wall" color="150,150,150" fill="1" layer="2" shape="378.41,-0.25 378.41,0.25 370.45,0.25 370.45,-0.25 378.41,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0211" type="wall" color="150,150,150" fill="1" layer="2" shape="386.36,-0.25 386.36,0.25 378.41,0.25 378.41,-0.25 386.36,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0212" type="wall" color="150,150,150" fill="1" layer="2" shape="394.32,-0.25 394.32,0.25 386.36,0.25 386.36,-0.25 394.32,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0213" type="wall" color="150,150,150" fill="1" layer="2" shape="402.27,-0.25 402.27,0.25 394.32,0.25 394.32,-0.25 402.27,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0214" type="wall" color="150,150,150" fill="1" layer="2" shape="410.23,-0.25 410.23,0.25 402.27,0.25 402.27,-0.25 410.23,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0215" type="wall" color="150,150,150" fill="1" layer="2" shape="418.18,-0.25 418.18,0.25 410.23,0.25 410.23,-0.25 418.18,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0216" type="wall" color="150,150,150" fill="1" layer="2" shape="426.14,-0.25 426.14,0.25 418.18,0.25 418.18,-0.25 426.14,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0217" type="wall" color="150,150,150" fill="1" layer="2" shape="434.09,-0.25 434.09,0.25 426.14,0.25 426.14,-0.25 434.09,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0218" type="wall" color="150,150,150" fill="1" layer="2" shape="442.05,-0.25 442.05,0.25 434.09,0.25 434.09,-0.25 442.05,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0219" type="wall" color="150,150,150" fill="1" layer="2" shape="450.00,-0.25 450.00,0.25 442.05,0.25 442.05,-0.25 450.00,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0220" type="wall" color="150,150,150" fill="1" layer="2" shape="457.95,-0.25 457.95,0.25 450.00,0.25 450.00,-0.25 457.95,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0221" type="wall" color="150,150,150" fill="1" layer="2" shape="465.91,-0.25 465.91,0.25 457.95,0.25 457.95,-0.25 465.91,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0222" type="wall" color="150,150,150" fill="1" layer="2" shape="473.86,-0.25 473.86,0.25 465.91,0.25 465.91,-0.25 473.86,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0223" type="wall" color="150,150,150" fill="1" layer="2" shape="481.82,-0.25 481.82,0.25 473.86,0.25 473.86,-0.25 481.82,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0224" type="wall" color="150,150,150" fill="1" layer="2" shape="489.77,-0.25 489.77,0.25 481.82,0.25 481.82,-0.25 489.77,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0225" type="wall" color="150,150,150" fill="1" layer="2" shape="497.73,-0.25 497.73,0.25 489.77,0.25 489.77,-0.25 497.73,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0226" type="wall" color="150,150,150" fill="1" layer="2" shape="505.68,-0.25 505.68,0.25 497.73,0.25 497.73,-0.25 505.68,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0227" type="wall" color="150,150,150" fill="1" layer="2" shape="513.64,-0.25 513.64,0.25 505.68,0.25 505.68,-0.25 513.64,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0228" type="wall" color="150,150,150" fill="1" layer="2" shape="521.59,-0.25 521.59,0.25 513.64,0.25 513.64,-0.25 521.59,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0229" type="wall" color="150,150,150" fill="1" layer="2" shape="529.55,-0.25 529.55,0.25 521.59,0.25 521.59,-0.25 529.55,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0230" type="wall" color="150,150,150" fill="1" layer="2" shape="537.50,-0.25 537.50,0.25 529.55,0.25 529.55,-0.25 537.50,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0231" type="wall" color="150,150,150" fill="1" layer="2" shape="545.45,-0.25 545.45,0.25 537.50,0.25 537.50,-0.25 545.45,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0232" type="wall" color="150,150,150" fill="1" layer="2" shape="553.41,-0.25 553.41,0.25 545.45,0.25 545.45,-0.25 553.41,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0233" type="wall" color="150,150,150" fill="1" layer="2" shape="561.36,-0.25 561.36,0.25 553.41,0.25 553.41,-0.25 561.36,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0234" type="wall" color="150,150,150" fill="1" layer="2" shape="569.32,-0.25 569.32,0.25 561.36,0.25 561.36,-0.25 569.32,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0235" type="wall" color="150,150,150" fill="1" layer="2" shape="577.27,-0.25 577.27,0.25 569.32,0.25 569.32,-0.25 577.27,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0236" type="wall" color="150,150,150" fill="1" layer="2" shape="585.23,-0.25 585.23,0.25 577.27,0.25 577.27,-0.25 585.23,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0237" type="wall" color="150,150,150" fill="1" layer="2" shape="593.18,-0.25 593.18,0.25 585.23,0.25 585.23,-0.25 593.18,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0238" type="wall" color="150,150,150" fill="1" layer="2" shape="601.14,-0.25 601.14,0.25 593.18,0.25 593.18,-0.25 601.14,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0239" type="wall" color="150,150,150" fill="1" layer="2" shape="609.09,-0.25 609.09,0.25 601.14,0.25 601.14,-0.25 609.09,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0240" type="wall" color="150,150,150" fill="1" layer="2" shape="617.05,-0.25 617.05,0.25 609.09,0.25 609.09,-0.25 617.05,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0241" type="wall" color="150,150,150" fill="1" layer="2" shape="625.00,-0.25 625.00,0.25 617.05,0.25 617.05,-0.25 625.00,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0242" type="wall" color="150,150,150" fill="1" layer="2" shape="632.95,-0.25 632.95,0.25 625.00,0.25 625.00,-0.25 632.95,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0243" type="wall" color="150,150,150" fill="1" layer="2" shape="640.91,-0.25 640.91,0.25 632.95,0.25 632.95,-0.25 640.91,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0244" type="wall" color="150,150,150" fill="1" layer="2" shape="648.86,-0.25 648.86,0.25 640.91,0.25 640.91,-0.25 648.86,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0245" type="wall" color="150,150,150" fill="1" layer="2" shape="656.82,-0.25 656.82,0.25 648.86,0.25 648.86,-0.25 656.82,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0246" type="wall" color="150,150,150" fill="1" layer="2" shape="664.77,-0.25 664.77,0.25 656.82,0.25 656.82,-0.25 664.77,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0247" type="wall" color="150,150,150" fill="1" layer="2" shape="672.73,-0.25 672.73,0.25 664.77,0.25 664.77,-0.25 672.73,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0248" type="wall" color="150,150,150" fill="1" layer="2" shape="680.68,-0.25 680.68,0.25 672.73,0.25 672.73,-0.25 680.68,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0249" type="wall" color="150,150,150" fill="1" layer="2" shape="688.64,-0.25 688.64,0.25 680.68,0.25 680.68,-0.25 688.64,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0250" type="wall" color="150,150,150" fill="1" layer="2" shape="696.59,-0.25 696.59,0.25 688.64,0.25 688.64,-0.25 696.59,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0251" type="wall" color="150,150,150" fill="1" layer="2" shape="704.55,-0.25 704.55,0.25 696.59,0.25 696.59,-0.25 704.55,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0252" type="wall" color="150,150,150" fill="1" layer="2" shape="712.50,-0.25 712.50,0.25 704.55,0.25 704.55,-0.25 712.50,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0253" type="wall" color="150,150,150" fill="1" layer="2" shape="720.45,-0.25 720.45,0.25 712.50,0.25 712.50,-0.25 720.45,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0254" type="wall" color="150,150,150" fill="1" layer="2" shape="728.41,-0.25 728.41,0.25 720.45,0.25 720.45,-0.25 728.41,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0255" type="wall" color="150,150,150" fill="1" layer="2" shape="736.36,-0.25 736.36,0.25 728.41,0.25 728.41,-0.25 736.36,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0256" type="wall" color="150,150,150" fill="1" layer="2" shape="744.32,-0.25 744.32,0.25 736.36,0.25 736.36,-0.25 744.32,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0257" type="wall" color="150,150,150" fill="1" layer="2" shape="752.27,-0.25 752.27,0.25 744.32,0.25 744.32,-0.25 752.27,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0258" type="wall" color="150,150,150" fill="1" layer="2" shape="760.23,-0.25 760.23,0.25 752.27,0.25 752.27,-0.25 760.23,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0259" type="wall" color="150,150,150" fill="1" layer="2" shape="768.18,-0.25 768.18,0.25 760.23,0.25 760.23,-0.25 768.18,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0260" type="wall" color="150,150,150" fill="1" layer="2" shape="776.14,-0.25 776.14,0.25 768.18,0.25 768.18,-0.25 776.14,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0261" type="wall" color="150,150,150" fill="1" layer="2" shape="784.09,-0.25 784.09,0.25 776.14,0.25 776.14,-0.25 784.09,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0262" type="wall" color="150,150,150" fill="1" layer="2" shape="792.05,-0.25 792.05,0.25 784.09,0.25 784.09,-0.25 792.05,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0263" type="wall" color="150,150,150" fill="1" layer="2" shape="800.00,-0.25 800.00,0.25 792.05,0.25 792.05,-0.25 800.00,-0.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0264" type="wall" color="150,150,150" fill="1" layer="2" shape="807.78,0.36 807.74,0.86 799.91,0.24 799.95,-0.26 807.78,0.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0265" type="wall" color="150,150,150" fill="1" layer="2" shape="815.60,0.97 815.57,1.47 807.74,0.86 807.78,0.36 815.60,0.97">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0266" type="wall" color="150,150,150" fill="1" layer="2" shape="823.16,3.29 815.57,1.47 815.60,0.97 823.28,2.80 823.16,3.29">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0267" type="wall" color="150,150,150" fill="1" layer="2" shape="830.92,4.64 830.80,5.12 823.16,3.29 823.28,2.80 830.92,4.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0268" type="wall" color="150,150,150" fill="1" layer="2" shape="838.02,8.11 830.80,5.12 830.92,4.64 838.21,7.65 838.02,8.11">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0269" type="wall" color="150,150,150" fill="1" layer="2" shape="845.46,10.66 845.27,11.12 838.02,8.11 838.21,7.65 845.46,10.66">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0270" type="wall" color="150,150,150" fill="1" layer="2" shape="851.94,15.20 845.27,11.12 845.46,10.66 852.20,14.78 851.94,15.20">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0271" type="wall" color="150,150,150" fill="1" layer="2" shape="858.89,18.88 858.63,19.31 851.94,15.20 852.20,14.78 858.89,18.88">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0272" type="wall" color="150,150,150" fill="1" layer="2" shape="858.62,19.29 858.92,18.90 864.90,24.00 864.57,24.38 858.62,19.29">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0273" type="wall" color="150,150,150" fill="1" layer="2" shape="870.54,29.49 864.57,24.38 864.90,24.00 870.87,29.10 870.54,29.49">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0274" type="wall" color="150,150,150" fill="1" layer="2" shape="876.00,35.10 875.62,35.43 870.52,29.46 870.90,29.13 876.00,35.10">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0275" type="wall" color="150,150,150" fill="1" layer="2" shape="881.12,41.11 880.71,41.39 875.62,35.43 876.00,35.10 881.12,41.11">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0276" type="wall" color="150,150,150" fill="1" layer="2" shape="885.22,47.80 884.80,48.06 880.69,41.37 881.12,41.11 885.22,47.80">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0277" type="wall" color="150,150,150" fill="1" layer="2" shape="888.88,54.73 884.80,48.06 885.22,47.80 889.32,54.49 888.88,54.73">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0278" type="wall" color="150,150,150" fill="1" layer="2" shape="892.35,61.79 891.89,61.98 888.88,54.73 889.34,54.54 892.35,61.79">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0279" type="wall" color="150,150,150" fill="1" layer="2" shape="894.88,69.20 891.89,61.98 892.35,61.79 895.35,69.02 895.36,69.08 894.88,69.20">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0280" type="wall" color="150,150,150" fill="1" layer="2" shape="897.20,76.72 896.71,76.84 894.88,69.20 895.36,69.08 897.20,76.72">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0281" type="wall" color="150,150,150" fill="1" layer="2" shape="898.53,84.43 896.71,76.84 897.20,76.72 899.02,84.32 899.03,84.40 898.53,84.43">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0282" type="wall" color="150,150,150" fill="1" layer="2" shape="899.64,92.22 899.14,92.26 898.53,84.43 899.03,84.40 899.64,92.22">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0283" type="wall" color="150,150,150" fill="1" layer="2" shape="900.26,100.05 899.76,100.09 899.14,92.26 899.64,92.22 900.26,100.05">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0284" type="wall" color="150,150,150" fill="1" layer="2" shape="0.36,92.22 0.86,92.26 0.24,100.09 -0.26,100.05 0.36,92.22">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0285" type="wall" color="150,150,150" fill="1" layer="2" shape="0.97,84.40 1.47,84.43 0.86,92.26 0.36,92.22 0.97,84.40">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0286" type="wall" color="150,150,150" fill="1" layer="2" shape="3.29,76.84 1.47,84.43 0.97,84.40 2.80,76.72 3.29,76.84">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0287" type="wall" color="150,150,150" fill="1" layer="2" shape="4.64,69.08 5.12,69.20 3.29,76.84 2.80,76.72 4.64,69.08">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0288" type="wall" color="150,150,150" fill="1" layer="2" shape="8.11,61.98 5.12,69.20 4.64,69.08 7.65,61.79 8.11,61.98">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0289" type="wall" color="150,150,150" fill="1" layer="2" shape="10.66,54.54 11.12,54.73 8.11,61.98 7.65,61.79 10.66,54.54">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0290" type="wall" color="150,150,150" fill="1" layer="2" shape="15.20,48.06 11.12,54.73 10.66,54.54 14.78,47.80 15.20,48.06">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0291" type="wall" color="150,150,150" fill="1" layer="2" shape="18.88,41.11 19.31,41.37 15.20,48.06 14.78,47.80 18.88,41.11">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0292" type="wall" color="150,150,150" fill="1" layer="2" shape="19.29,41.38 18.90,41.08 24.00,35.10 24.38,35.43 19.29,41.38">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0293" type="wall" color="150,150,150" fill="1" layer="2" shape="29.10,29.13 29.48,29.46 24.38,35.43 24.00,35.10 29.10,29.13">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0294" type="wall" color="150,150,150" fill="1" layer="2" shape="35.10,24.00 35.43,24.38 29.46,29.48 29.13,29.10 35.10,24.00">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0295" type="wall" color="150,150,150" fill="1" layer="2" shape="41.11,18.88 41.39,19.29 35.43,24.38 35.10,24.00 41.11,18.88">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0296" type="wall" color="150,150,150" fill="1" layer="2" shape="47.80,14.78 48.06,15.20 41.37,19.31 41.11,18.88 47.80,14.78">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0297" type="wall" color="150,150,150" fill="1" layer="2" shape="54.73,11.12 48.06,15.20 47.80,14.78 54.49,10.68 54.73,11.12">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0298" type="wall" color="150,150,150" fill="1" layer="2" shape="61.79,7.65 61.98,8.11 54.73,11.12 54.54,10.66 61.79,7.65">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0299" type="wall" color="150,150,150" fill="1" layer="2" shape="69.20,5.12 61.98,8.11 61.79,7.65 69.02,4.65 69.08,4.64 69.20,5.12">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0300" type="wall" color="150,150,150" fill="1" layer="2" shape="76.72,2.80 76.84,3.29 69.20,5.12 69.08,4.64 76.72,2.80">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0301" type="wall" color="150,150,150" fill="1" layer="2" shape="84.43,1.47 76.84,3.29 76.72,2.80 84.32,0.98 84.40,0.97 84.43,1.47">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0302" type="wall" color="150,150,150" fill="1" layer="2" shape="92.22,0.36 92.26,0.86 84.43,1.47 84.40,0.97 92.22,0.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0303" type="wall" color="150,150,150" fill="1" layer="2" shape="100.05,-0.26 100.09,0.24 92.26,0.86 92.22,0.36 100.05,-0.26">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0304" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,492.18 0.25,492.18 0.25,500.00 -0.25,500.00 -0.25,492.18">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0305" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,484.36 0.25,484.36 0.25,492.18 -0.25,492.18 -0.25,484.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0306" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,476.54 0.25,476.54 0.25,484.36 -0.25,484.36 -0.25,476.54">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0307" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,468.72 0.25,468.72 0.25,476.54 -0.25,476.54 -0.25,468.72">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0308" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,460.89 0.25,460.89 0.25,468.72 -0.25,468.72 -0.25,460.89">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0309" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,453.07 0.25,453.07 0.25,460.89 -0.25,460.89 -0.25,453.07">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0310" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,445.25 0.25,445.25 0.25,453.07 -0.25,453.07 -0.25,445.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0311" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,437.43 0.25,437.43 0.25,445.25 -0.25,445.25 -0.25,437.43">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0312" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,154.75 0.25,154.75 0.25,162.57 -0.25,162.57 -0.25,154.75">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0313" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,146.93 0.25,146.93 0.25,154.75 -0.25,154.75 -0.25,146.93">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0314" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,139.11 0.25,139.11 0.25,146.93 -0.25,146.93 -0.25,139.11">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0315" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,131.28 0.25,131.28 0.25,139.11 -0.25,139.11 -0.25,131.28">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0316" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,123.46 0.25,123.46 0.25,131.28 -0.25,131.28 -0.25,123.46">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0317" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,115.64 0.25,115.64 0.25,123.46 -0.25,123.46 -0.25,115.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0318" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,107.82 0.25,107.82 0.25,115.64 -0.25,115.64 -0.25,107.82">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0319" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,100.00 0.25,100.00 0.25,107.82 -0.25,107.82 -0.25,100.00">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0320" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,419.36 0.25,419.36 0.25,427.32 -0.25,427.32 -0.25,419.36">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0321" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,411.40 0.25,411.40 0.25,419.36 -0.25,419.36 -0.25,411.40">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0322" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,403.45 0.25,403.45 0.25,411.40 -0.25,411.40 -0.25,403.45">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0323" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,395.49 0.25,395.49 0.25,403.45 -0.25,403.45 -0.25,395.49">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0324" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,387.53 0.25,387.53 0.25,395.49 -0.25,395.49 -0.25,387.53">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0325" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,379.57 0.25,379.57 0.25,387.53 -0.25,387.53 -0.25,379.57">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0326" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,371.62 0.25,371.62 0.25,379.57 -0.25,379.57 -0.25,371.62">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0327" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,363.66 0.25,363.66 0.25,371.62 -0.25,371.62 -0.25,363.66">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0328" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,355.70 0.25,355.70 0.25,363.66 -0.25,363.66 -0.25,355.70">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0329" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,347.75 0.25,347.75 0.25,355.70 -0.25,355.70 -0.25,347.75">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0330" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,339.79 0.25,339.79 0.25,347.75 -0.25,347.75 -0.25,339.79">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0331" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,331.83 0.25,331.83 0.25,339.79 -0.25,339.79 -0.25,331.83">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0332" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,323.87 0.25,323.87 0.25,331.83 -0.25,331.83 -0.25,323.87">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0333" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,315.91 0.25,315.91 0.25,323.87 -0.25,323.87 -0.25,315.91">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0334" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,307.96 0.25,307.96 0.25,315.91 -0.25,315.91 -0.25,307.96">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0335" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,307.96 -0.25,306.65 0.25,306.65 0.25,307.96 -0.25,307.96">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0336" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,292.04 0.25,292.04 0.25,293.35 -0.25,293.35 -0.25,292.04">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0337" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,284.09 0.25,284.09 0.25,292.04 -0.25,292.04 -0.25,284.09">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0338" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,276.13 0.25,276.13 0.25,284.09 -0.25,284.09 -0.25,276.13">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0339" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,268.17 0.25,268.17 0.25,276.13 -0.25,276.13 -0.25,268.17">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0340" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,260.21 0.25,260.21 0.25,268.17 -0.25,268.17 -0.25,260.21">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0341" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,252.25 0.25,252.25 0.25,260.21 -0.25,260.21 -0.25,252.25">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0342" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,244.30 0.25,244.30 0.25,252.25 -0.25,252.25 -0.25,244.30">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0343" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,236.34 0.25,236.34 0.25,244.30 -0.25,244.30 -0.25,236.34">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0344" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,228.38 0.25,228.38 0.25,236.34 -0.25,236.34 -0.25,228.38">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0345" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,220.43 0.25,220.43 0.25,228.38 -0.25,228.38 -0.25,220.43">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0346" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,212.47 0.25,212.47 0.25,220.43 -0.25,220.43 -0.25,212.47">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0347" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,204.51 0.25,204.51 0.25,212.47 -0.25,212.47 -0.25,204.51">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0348" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,196.55 0.25,196.55 0.25,204.51 -0.25,204.51 -0.25,196.55">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0349" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,188.59 0.25,188.59 0.25,196.55 -0.25,196.55 -0.25,188.59">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0350" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,180.64 0.25,180.64 0.25,188.59 -0.25,188.59 -0.25,180.64">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="wall_0351" type="wall" color="150,150,150" fill="1" layer="2" shape="-0.25,172.68 0.25,172.68 0.25,180.64 -0.25,180.64 -0.25,172.68">
        <param key="z" value="0.00"/>
        <param key="height" value="1.00"/>
    </poly>
    <poly id="traffic_light_pole_0000" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="206.05,285.43 206.05,285.78 205.70,285.78 205.70,285.43 206.05,285.43">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0001" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="194.30,317.43 194.30,317.78 193.95,317.78 193.95,317.43 194.30,317.43">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0002" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="210.88,312.60 210.88,312.95 210.52,312.95 210.52,312.60 210.88,312.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0003" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="189.48,292.75 189.48,293.10 189.12,293.10 189.12,292.75 189.48,292.75">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0004" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="314.98,287.05 314.98,287.40 314.62,287.40 314.62,287.05 314.98,287.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0005" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="331.05,282.72 331.05,283.07 330.70,283.07 330.70,282.72 331.05,282.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0006" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="319.30,316.93 319.30,317.28 318.95,317.28 318.95,316.93 319.30,316.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0007" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="335.38,312.60 335.38,312.95 335.02,312.95 335.02,312.60 335.38,312.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0008" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="439.98,287.05 439.98,287.40 439.62,287.40 439.62,287.05 439.98,287.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0009" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="456.05,282.72 456.05,283.07 455.70,283.07 455.70,282.72 456.05,282.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0010" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="444.30,316.93 444.30,317.28 443.95,317.28 443.95,316.93 444.30,316.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0011" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="460.38,312.60 460.38,312.95 460.02,312.95 460.02,312.60 460.38,312.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0012" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="564.97,287.05 564.97,287.40 564.62,287.40 564.62,287.05 564.97,287.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0013" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="581.05,282.72 581.05,283.07 580.70,283.07 580.70,282.72 581.05,282.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0014" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="569.30,316.93 569.30,317.28 568.95,317.28 568.95,316.93 569.30,316.93">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0015" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="585.38,312.60 585.38,312.95 585.03,312.95 585.03,312.60 585.38,312.60">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0016" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="689.97,287.05 689.97,287.40 689.62,287.40 689.62,287.05 689.97,287.05">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0017" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="706.05,282.72 706.05,283.07 705.70,283.07 705.70,282.72 706.05,282.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0018" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="694.30,313.72 694.30,314.07 693.95,314.07 693.95,313.72 694.30,313.72">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0019" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="710.38,306.90 710.38,307.25 710.03,307.25 710.03,306.90 710.38,306.90">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0020" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="822.28,292.75 822.28,293.10 821.94,293.10 821.94,292.75 822.28,292.75">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0021" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="837.71,306.90 837.71,307.25 837.37,307.25 837.37,306.90 837.71,306.90">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0022" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="829.23,313.01 829.23,313.36 828.88,313.36 828.88,313.01 829.23,313.01">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0023" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="78.06,306.90 78.06,307.25 77.72,307.25 77.72,306.90 78.06,306.90">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0024" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="62.64,292.75 62.64,293.10 62.29,293.10 62.29,292.75 62.64,292.75">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="traffic_light_pole_0025" type="traffic_light_pole" color="50,50,50" fill="1" layer="6" shape="71.12,286.64 71.12,286.99 70.77,286.99 70.77,286.64 71.12,286.64">
        <param key="z" value="0.00"/>
        <param key="height" value="5.50"/>
    </poly>
    <poly id="tree_0000" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,162.20 206.41,162.41 206.20,162.50 205.99,162.41 205.90,162.20 205.99,161.99 206.20,161.90 206.41,161.99 206.50,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0001" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,176.20 206.41,176.41 206.20,176.50 205.99,176.41 205.90,176.20 205.99,175.99 206.20,175.90 206.41,175.99 206.50,176.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0002" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,190.20 206.41,190.41 206.20,190.50 205.99,190.41 205.90,190.20 205.99,189.99 206.20,189.90 206.41,189.99 206.50,190.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0003" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,204.20 206.41,204.41 206.20,204.50 205.99,204.41 205.90,204.20 205.99,203.99 206.20,203.90 206.41,203.99 206.50,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0004" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,218.20 206.41,218.41 206.20,218.50 205.99,218.41 205.90,218.20 205.99,217.99 206.20,217.90 206.41,217.99 206.50,218.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0005" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,232.20 206.41,232.41 206.20,232.50 205.99,232.41 205.90,232.20 205.99,231.99 206.20,231.90 206.41,231.99 206.50,232.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0006" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,246.20 206.41,246.41 206.20,246.50 205.99,246.41 205.90,246.20 205.99,245.99 206.20,245.90 206.41,245.99 206.50,246.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0007" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,260.20 206.41,260.41 206.20,260.50 205.99,260.41 205.90,260.20 205.99,259.99 206.20,259.90 206.41,259.99 206.50,260.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0008" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,274.20 206.41,274.41 206.20,274.50 205.99,274.41 205.90,274.20 205.99,273.99 206.20,273.90 206.41,273.99 206.50,274.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0000" type="pole" color="90,90,100" fill="1" layer="4" shape="205.82,165.87 205.78,165.95 205.70,165.99 205.62,165.95 205.58,165.87 205.62,165.78 205.70,165.75 205.78,165.78 205.82,165.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0001" type="pole" color="90,90,100" fill="1" layer="4" shape="205.82,197.87 205.78,197.95 205.70,197.99 205.62,197.95 205.58,197.87 205.62,197.78 205.70,197.75 205.78,197.78 205.82,197.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0002" type="pole" color="90,90,100" fill="1" layer="4" shape="205.82,229.87 205.78,229.95 205.70,229.99 205.62,229.95 205.58,229.87 205.62,229.78 205.70,229.75 205.78,229.78 205.82,229.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0009" type="tree" color="46,125,50" fill="1" layer="3" shape="212.50,143.80 212.41,144.01 212.20,144.10 211.99,144.01 211.90,143.80 211.99,143.59 212.20,143.50 212.41,143.59 212.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0010" type="tree" color="46,125,50" fill="1" layer="3" shape="226.50,143.80 226.41,144.01 226.20,144.10 225.99,144.01 225.90,143.80 225.99,143.59 226.20,143.50 226.41,143.59 226.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0011" type="tree" color="46,125,50" fill="1" layer="3" shape="240.50,143.80 240.41,144.01 240.20,144.10 239.99,144.01 239.90,143.80 239.99,143.59 240.20,143.50 240.41,143.59 240.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0012" type="tree" color="46,125,50" fill="1" layer="3" shape="254.50,143.80 254.41,144.01 254.20,144.10 253.99,144.01 253.90,143.80 253.99,143.59 254.20,143.50 254.41,143.59 254.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0013" type="tree" color="46,125,50" fill="1" layer="3" shape="268.50,143.80 268.41,144.01 268.20,144.10 267.99,144.01 267.90,143.80 267.99,143.59 268.20,143.50 268.41,143.59 268.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0014" type="tree" color="46,125,50" fill="1" layer="3" shape="282.50,143.80 282.41,144.01 282.20,144.10 281.99,144.01 281.90,143.80 281.99,143.59 282.20,143.50 282.41,143.59 282.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0015" type="tree" color="46,125,50" fill="1" layer="3" shape="296.50,143.80 296.41,144.01 296.20,144.10 295.99,144.01 295.90,143.80 295.99,143.59 296.20,143.50 296.41,143.59 296.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0016" type="tree" color="46,125,50" fill="1" layer="3" shape="310.50,143.80 310.41,144.01 310.20,144.10 309.99,144.01 309.90,143.80 309.99,143.59 310.20,143.50 310.41,143.59 310.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0003" type="pole" color="90,90,100" fill="1" layer="4" shape="215.99,144.30 215.95,144.38 215.87,144.42 215.78,144.38 215.75,144.30 215.78,144.22 215.87,144.18 215.95,144.22 215.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0004" type="pole" color="90,90,100" fill="1" layer="4" shape="247.99,144.30 247.95,144.38 247.87,144.42 247.78,144.38 247.75,144.30 247.78,144.22 247.87,144.18 247.95,144.22 247.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0005" type="pole" color="90,90,100" fill="1" layer="4" shape="279.99,144.30 279.95,144.38 279.87,144.42 279.78,144.38 279.75,144.30 279.78,144.22 279.87,144.18 279.95,144.22 279.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0017" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,279.10 194.01,279.31 193.80,279.40 193.59,279.31 193.50,279.10 193.59,278.89 193.80,278.80 194.01,278.89 194.10,279.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0018" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,265.10 194.01,265.31 193.80,265.40 193.59,265.31 193.50,265.10 193.59,264.89 193.80,264.80 194.01,264.89 194.10,265.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0019" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,251.10 194.01,251.31 193.80,251.40 193.59,251.31 193.50,251.10 193.59,250.89 193.80,250.80 194.01,250.89 194.10,251.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0020" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,237.10 194.01,237.31 193.80,237.40 193.59,237.31 193.50,237.10 193.59,236.89 193.80,236.80 194.01,236.89 194.10,237.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0021" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,223.10 194.01,223.31 193.80,223.40 193.59,223.31 193.50,223.10 193.59,222.89 193.80,222.80 194.01,222.89 194.10,223.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0022" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,209.10 194.01,209.31 193.80,209.40 193.59,209.31 193.50,209.10 193.59,208.89 193.80,208.80 194.01,208.89 194.10,209.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0023" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,195.10 194.01,195.31 193.80,195.40 193.59,195.31 193.50,195.10 193.59,194.89 193.80,194.80 194.01,194.89 194.10,195.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0024" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,181.10 194.01,181.31 193.80,181.40 193.59,181.31 193.50,181.10 193.59,180.89 193.80,180.80 194.01,180.89 194.10,181.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0025" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,167.10 194.01,167.31 193.80,167.40 193.59,167.31 193.50,167.10 193.59,166.89 193.80,166.80 194.01,166.89 194.10,167.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0006" type="pole" color="90,90,100" fill="1" layer="4" shape="194.42,275.43 194.38,275.52 194.30,275.55 194.22,275.52 194.18,275.43 194.22,275.35 194.30,275.31 194.38,275.35 194.42,275.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0007" type="pole" color="90,90,100" fill="1" layer="4" shape="194.42,243.43 194.38,243.52 194.30,243.55 194.22,243.52 194.18,243.43 194.22,243.35 194.30,243.31 194.38,243.35 194.42,243.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0008" type="pole" color="90,90,100" fill="1" layer="4" shape="194.42,211.43 194.38,211.52 194.30,211.55 194.22,211.52 194.18,211.43 194.22,211.35 194.30,211.31 194.38,211.35 194.42,211.43">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0026" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,324.10 206.41,324.31 206.20,324.40 205.99,324.31 205.90,324.10 205.99,323.89 206.20,323.80 206.41,323.89 206.50,324.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0027" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,338.10 206.41,338.31 206.20,338.40 205.99,338.31 205.90,338.10 205.99,337.89 206.20,337.80 206.41,337.89 206.50,338.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0028" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,352.10 206.41,352.31 206.20,352.40 205.99,352.31 205.90,352.10 205.99,351.89 206.20,351.80 206.41,351.89 206.50,352.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0029" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,366.10 206.41,366.31 206.20,366.40 205.99,366.31 205.90,366.10 205.99,365.89 206.20,365.80 206.41,365.89 206.50,366.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0030" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,380.10 206.41,380.31 206.20,380.40 205.99,380.31 205.90,380.10 205.99,379.89 206.20,379.80 206.41,379.89 206.50,380.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0031" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,394.10 206.41,394.31 206.20,394.40 205.99,394.31 205.90,394.10 205.99,393.89 206.20,393.80 206.41,393.89 206.50,394.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0032" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,408.10 206.41,408.31 206.20,408.40 205.99,408.31 205.90,408.10 205.99,407.89 206.20,407.80 206.41,407.89 206.50,408.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0033" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,422.10 206.41,422.31 206.20,422.40 205.99,422.31 205.90,422.10 205.99,421.89 206.20,421.80 206.41,421.89 206.50,422.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0034" type="tree" color="46,125,50" fill="1" layer="3" shape="206.50,436.10 206.41,436.31 206.20,436.40 205.99,436.31 205.90,436.10 205.99,435.89 206.20,435.80 206.41,435.89 206.50,436.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0009" type="pole" color="90,90,100" fill="1" layer="4" shape="205.82,327.77 205.78,327.85 205.70,327.89 205.62,327.85 205.58,327.77 205.62,327.68 205.70,327.65 205.78,327.68 205.82,327.77">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0010" type="pole" color="90,90,100" fill="1" layer="4" shape="205.82,359.77 205.78,359.85 205.70,359.89 205.62,359.85 205.58,359.77 205.62,359.68 205.70,359.65 205.78,359.68 205.82,359.77">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0011" type="pole" color="90,90,100" fill="1" layer="4" shape="205.82,391.77 205.78,391.85 205.70,391.89 205.62,391.85 205.58,391.77 205.62,391.68 205.70,391.65 205.78,391.68 205.82,391.77">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0035" type="tree" color="46,125,50" fill="1" layer="3" shape="299.30,286.90 299.21,287.11 299.00,287.20 298.79,287.11 298.70,286.90 298.79,286.69 299.00,286.60 299.21,286.69 299.30,286.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0036" type="tree" color="46,125,50" fill="1" layer="3" shape="217.50,290.10 217.41,290.31 217.20,290.40 216.99,290.31 216.90,290.10 216.99,289.89 217.20,289.80 217.41,289.89 217.50,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0037" type="tree" color="46,125,50" fill="1" layer="3" shape="231.50,290.10 231.41,290.31 231.20,290.40 230.99,290.31 230.90,290.10 230.99,289.89 231.20,289.80 231.41,289.89 231.50,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0038" type="tree" color="46,125,50" fill="1" layer="3" shape="245.50,290.10 245.41,290.31 245.20,290.40 244.99,290.31 244.90,290.10 244.99,289.89 245.20,289.80 245.41,289.89 245.50,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0039" type="tree" color="46,125,50" fill="1" layer="3" shape="259.50,290.10 259.41,290.31 259.20,290.40 258.99,290.31 258.90,290.10 258.99,289.89 259.20,289.80 259.41,289.89 259.50,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0040" type="tree" color="46,125,50" fill="1" layer="3" shape="273.50,290.10 273.41,290.31 273.20,290.40 272.99,290.31 272.90,290.10 272.99,289.89 273.20,289.80 273.41,289.89 273.50,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0012" type="pole" color="90,90,100" fill="1" layer="4" shape="220.99,290.60 220.95,290.68 220.87,290.72 220.78,290.68 220.75,290.60 220.78,290.52 220.87,290.48 220.95,290.52 220.99,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0013" type="pole" color="90,90,100" fill="1" layer="4" shape="252.99,290.60 252.95,290.68 252.87,290.72 252.78,290.68 252.75,290.60 252.78,290.52 252.87,290.48 252.95,290.52 252.99,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0041" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,437.80 194.01,438.01 193.80,438.10 193.59,438.01 193.50,437.80 193.59,437.59 193.80,437.50 194.01,437.59 194.10,437.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0042" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,423.80 194.01,424.01 193.80,424.10 193.59,424.01 193.50,423.80 193.59,423.59 193.80,423.50 194.01,423.59 194.10,423.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0043" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,409.80 194.01,410.01 193.80,410.10 193.59,410.01 193.50,409.80 193.59,409.59 193.80,409.50 194.01,409.59 194.10,409.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0044" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,395.80 194.01,396.01 193.80,396.10 193.59,396.01 193.50,395.80 193.59,395.59 193.80,395.50 194.01,395.59 194.10,395.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0045" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,381.80 194.01,382.01 193.80,382.10 193.59,382.01 193.50,381.80 193.59,381.59 193.80,381.50 194.01,381.59 194.10,381.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0046" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,367.80 194.01,368.01 193.80,368.10 193.59,368.01 193.50,367.80 193.59,367.59 193.80,367.50 194.01,367.59 194.10,367.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0047" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,353.80 194.01,354.01 193.80,354.10 193.59,354.01 193.50,353.80 193.59,353.59 193.80,353.50 194.01,353.59 194.10,353.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0048" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,339.80 194.01,340.01 193.80,340.10 193.59,340.01 193.50,339.80 193.59,339.59 193.80,339.50 194.01,339.59 194.10,339.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0049" type="tree" color="46,125,50" fill="1" layer="3" shape="194.10,325.80 194.01,326.01 193.80,326.10 193.59,326.01 193.50,325.80 193.59,325.59 193.80,325.50 194.01,325.59 194.10,325.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0014" type="pole" color="90,90,100" fill="1" layer="4" shape="194.42,434.13 194.38,434.22 194.30,434.25 194.22,434.22 194.18,434.13 194.22,434.05 194.30,434.01 194.38,434.05 194.42,434.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0015" type="pole" color="90,90,100" fill="1" layer="4" shape="194.42,402.13 194.38,402.22 194.30,402.25 194.22,402.22 194.18,402.13 194.22,402.05 194.30,402.01 194.38,402.05 194.42,402.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0016" type="pole" color="90,90,100" fill="1" layer="4" shape="194.42,370.13 194.38,370.22 194.30,370.25 194.22,370.22 194.18,370.13 194.22,370.05 194.30,370.01 194.38,370.05 194.42,370.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0050" type="tree" color="46,125,50" fill="1" layer="3" shape="212.50,443.80 212.41,444.01 212.20,444.10 211.99,444.01 211.90,443.80 211.99,443.59 212.20,443.50 212.41,443.59 212.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0051" type="tree" color="46,125,50" fill="1" layer="3" shape="226.50,443.80 226.41,444.01 226.20,444.10 225.99,444.01 225.90,443.80 225.99,443.59 226.20,443.50 226.41,443.59 226.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0052" type="tree" color="46,125,50" fill="1" layer="3" shape="240.50,443.80 240.41,444.01 240.20,444.10 239.99,444.01 239.90,443.80 239.99,443.59 240.20,443.50 240.41,443.59 240.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0053" type="tree" color="46,125,50" fill="1" layer="3" shape="254.50,443.80 254.41,444.01 254.20,444.10 253.99,444.01 253.90,443.80 253.99,443.59 254.20,443.50 254.41,443.59 254.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0054" type="tree" color="46,125,50" fill="1" layer="3" shape="268.50,443.80 268.41,444.01 268.20,444.10 267.99,444.01 267.90,443.80 267.99,443.59 268.20,443.50 268.41,443.59 268.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0055" type="tree" color="46,125,50" fill="1" layer="3" shape="282.50,443.80 282.41,444.01 282.20,444.10 281.99,444.01 281.90,443.80 281.99,443.59 282.20,443.50 282.41,443.59 282.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0056" type="tree" color="46,125,50" fill="1" layer="3" shape="296.50,443.80 296.41,444.01 296.20,444.10 295.99,444.01 295.90,443.80 295.99,443.59 296.20,443.50 296.41,443.59 296.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0057" type="tree" color="46,125,50" fill="1" layer="3" shape="310.50,443.80 310.41,444.01 310.20,444.10 309.99,444.01 309.90,443.80 309.99,443.59 310.20,443.50 310.41,443.59 310.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0017" type="pole" color="90,90,100" fill="1" layer="4" shape="215.99,444.30 215.95,444.38 215.87,444.42 215.78,444.38 215.75,444.30 215.78,444.22 215.87,444.18 215.95,444.22 215.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0018" type="pole" color="90,90,100" fill="1" layer="4" shape="247.99,444.30 247.95,444.38 247.87,444.42 247.78,444.38 247.75,444.30 247.78,444.22 247.87,444.18 247.95,444.22 247.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0019" type="pole" color="90,90,100" fill="1" layer="4" shape="279.99,444.30 279.95,444.38 279.87,444.42 279.78,444.38 279.75,444.30 279.78,444.22 279.87,444.18 279.95,444.22 279.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0058" type="tree" color="46,125,50" fill="1" layer="3" shape="308.10,156.20 308.01,156.41 307.80,156.50 307.59,156.41 307.50,156.20 307.59,155.99 307.80,155.90 308.01,155.99 308.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0059" type="tree" color="46,125,50" fill="1" layer="3" shape="294.10,156.20 294.01,156.41 293.80,156.50 293.59,156.41 293.50,156.20 293.59,155.99 293.80,155.90 294.01,155.99 294.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0060" type="tree" color="46,125,50" fill="1" layer="3" shape="280.10,156.20 280.01,156.41 279.80,156.50 279.59,156.41 279.50,156.20 279.59,155.99 279.80,155.90 280.01,155.99 280.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0061" type="tree" color="46,125,50" fill="1" layer="3" shape="266.10,156.20 266.01,156.41 265.80,156.50 265.59,156.41 265.50,156.20 265.59,155.99 265.80,155.90 266.01,155.99 266.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0062" type="tree" color="46,125,50" fill="1" layer="3" shape="252.10,156.20 252.01,156.41 251.80,156.50 251.59,156.41 251.50,156.20 251.59,155.99 251.80,155.90 252.01,155.99 252.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0063" type="tree" color="46,125,50" fill="1" layer="3" shape="238.10,156.20 238.01,156.41 237.80,156.50 237.59,156.41 237.50,156.20 237.59,155.99 237.80,155.90 238.01,155.99 238.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0064" type="tree" color="46,125,50" fill="1" layer="3" shape="224.10,156.20 224.01,156.41 223.80,156.50 223.59,156.41 223.50,156.20 223.59,155.99 223.80,155.90 224.01,155.99 224.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0065" type="tree" color="46,125,50" fill="1" layer="3" shape="210.10,156.20 210.01,156.41 209.80,156.50 209.59,156.41 209.50,156.20 209.59,155.99 209.80,155.90 210.01,155.99 210.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0020" type="pole" color="90,90,100" fill="1" layer="4" shape="304.25,155.70 304.22,155.78 304.13,155.82 304.05,155.78 304.01,155.70 304.05,155.62 304.13,155.58 304.22,155.62 304.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0021" type="pole" color="90,90,100" fill="1" layer="4" shape="272.25,155.70 272.22,155.78 272.13,155.82 272.05,155.78 272.01,155.70 272.05,155.62 272.13,155.58 272.22,155.62 272.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0022" type="pole" color="90,90,100" fill="1" layer="4" shape="240.25,155.70 240.22,155.78 240.13,155.82 240.05,155.78 240.01,155.70 240.05,155.62 240.13,155.58 240.22,155.62 240.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0066" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,167.20 331.41,167.41 331.20,167.50 330.99,167.41 330.90,167.20 330.99,166.99 331.20,166.90 331.41,166.99 331.50,167.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0067" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,181.20 331.41,181.41 331.20,181.50 330.99,181.41 330.90,181.20 330.99,180.99 331.20,180.90 331.41,180.99 331.50,181.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0068" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,195.20 331.41,195.41 331.20,195.50 330.99,195.41 330.90,195.20 330.99,194.99 331.20,194.90 331.41,194.99 331.50,195.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0069" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,209.20 331.41,209.41 331.20,209.50 330.99,209.41 330.90,209.20 330.99,208.99 331.20,208.90 331.41,208.99 331.50,209.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0070" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,223.20 331.41,223.41 331.20,223.50 330.99,223.41 330.90,223.20 330.99,222.99 331.20,222.90 331.41,222.99 331.50,223.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0071" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,237.20 331.41,237.41 331.20,237.50 330.99,237.41 330.90,237.20 330.99,236.99 331.20,236.90 331.41,236.99 331.50,237.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0072" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,251.20 331.41,251.41 331.20,251.50 330.99,251.41 330.90,251.20 330.99,250.99 331.20,250.90 331.41,250.99 331.50,251.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0073" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,265.20 331.41,265.41 331.20,265.50 330.99,265.41 330.90,265.20 330.99,264.99 331.20,264.90 331.41,264.99 331.50,265.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0074" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,279.20 331.41,279.41 331.20,279.50 330.99,279.41 330.90,279.20 330.99,278.99 331.20,278.90 331.41,278.99 331.50,279.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0023" type="pole" color="90,90,100" fill="1" layer="4" shape="330.82,170.87 330.78,170.95 330.70,170.99 330.62,170.95 330.58,170.87 330.62,170.78 330.70,170.75 330.78,170.78 330.82,170.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0024" type="pole" color="90,90,100" fill="1" layer="4" shape="330.82,202.87 330.78,202.95 330.70,202.99 330.62,202.95 330.58,202.87 330.62,202.78 330.70,202.75 330.78,202.78 330.82,202.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0025" type="pole" color="90,90,100" fill="1" layer="4" shape="330.82,234.87 330.78,234.95 330.70,234.99 330.62,234.95 330.58,234.87 330.62,234.78 330.70,234.75 330.78,234.78 330.82,234.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0075" type="tree" color="46,125,50" fill="1" layer="3" shape="342.50,143.80 342.41,144.01 342.20,144.10 341.99,144.01 341.90,143.80 341.99,143.59 342.20,143.50 342.41,143.59 342.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0076" type="tree" color="46,125,50" fill="1" layer="3" shape="356.50,143.80 356.41,144.01 356.20,144.10 355.99,144.01 355.90,143.80 355.99,143.59 356.20,143.50 356.41,143.59 356.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0077" type="tree" color="46,125,50" fill="1" layer="3" shape="370.50,143.80 370.41,144.01 370.20,144.10 369.99,144.01 369.90,143.80 369.99,143.59 370.20,143.50 370.41,143.59 370.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0078" type="tree" color="46,125,50" fill="1" layer="3" shape="384.50,143.80 384.41,144.01 384.20,144.10 383.99,144.01 383.90,143.80 383.99,143.59 384.20,143.50 384.41,143.59 384.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0079" type="tree" color="46,125,50" fill="1" layer="3" shape="398.50,143.80 398.41,144.01 398.20,144.10 397.99,144.01 397.90,143.80 397.99,143.59 398.20,143.50 398.41,143.59 398.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0080" type="tree" color="46,125,50" fill="1" layer="3" shape="412.50,143.80 412.41,144.01 412.20,144.10 411.99,144.01 411.90,143.80 411.99,143.59 412.20,143.50 412.41,143.59 412.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0081" type="tree" color="46,125,50" fill="1" layer="3" shape="426.50,143.80 426.41,144.01 426.20,144.10 425.99,144.01 425.90,143.80 425.99,143.59 426.20,143.50 426.41,143.59 426.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0026" type="pole" color="90,90,100" fill="1" layer="4" shape="345.99,144.30 345.95,144.38 345.87,144.42 345.78,144.38 345.75,144.30 345.78,144.22 345.87,144.18 345.95,144.22 345.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0027" type="pole" color="90,90,100" fill="1" layer="4" shape="377.99,144.30 377.95,144.38 377.87,144.42 377.78,144.38 377.75,144.30 377.78,144.22 377.87,144.18 377.95,144.22 377.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0028" type="pole" color="90,90,100" fill="1" layer="4" shape="409.99,144.30 409.95,144.38 409.87,144.42 409.78,144.38 409.75,144.30 409.78,144.22 409.87,144.18 409.95,144.22 409.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0082" type="tree" color="46,125,50" fill="1" layer="3" shape="226.30,313.10 226.21,313.31 226.00,313.40 225.79,313.31 225.70,313.10 225.79,312.89 226.00,312.80 226.21,312.89 226.30,313.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0083" type="tree" color="46,125,50" fill="1" layer="3" shape="308.60,309.90 308.51,310.11 308.30,310.20 308.09,310.11 308.00,309.90 308.09,309.69 308.30,309.60 308.51,309.69 308.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0084" type="tree" color="46,125,50" fill="1" layer="3" shape="294.60,309.90 294.51,310.11 294.30,310.20 294.09,310.11 294.00,309.90 294.09,309.69 294.30,309.60 294.51,309.69 294.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0085" type="tree" color="46,125,50" fill="1" layer="3" shape="280.60,309.90 280.51,310.11 280.30,310.20 280.09,310.11 280.00,309.90 280.09,309.69 280.30,309.60 280.51,309.69 280.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0086" type="tree" color="46,125,50" fill="1" layer="3" shape="266.60,309.90 266.51,310.11 266.30,310.20 266.09,310.11 266.00,309.90 266.09,309.69 266.30,309.60 266.51,309.69 266.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0087" type="tree" color="46,125,50" fill="1" layer="3" shape="252.60,309.90 252.51,310.11 252.30,310.20 252.09,310.11 252.00,309.90 252.09,309.69 252.30,309.60 252.51,309.69 252.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0029" type="pole" color="90,90,100" fill="1" layer="4" shape="304.75,309.40 304.72,309.48 304.63,309.52 304.55,309.48 304.51,309.40 304.55,309.32 304.63,309.28 304.72,309.32 304.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0030" type="pole" color="90,90,100" fill="1" layer="4" shape="272.75,309.40 272.72,309.48 272.63,309.52 272.55,309.48 272.51,309.40 272.55,309.32 272.63,309.28 272.72,309.32 272.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0088" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,276.40 319.01,276.61 318.80,276.70 318.59,276.61 318.50,276.40 318.59,276.19 318.80,276.10 319.01,276.19 319.10,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0089" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,262.40 319.01,262.61 318.80,262.70 318.59,262.61 318.50,262.40 318.59,262.19 318.80,262.10 319.01,262.19 319.10,262.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0090" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,248.40 319.01,248.61 318.80,248.70 318.59,248.61 318.50,248.40 318.59,248.19 318.80,248.10 319.01,248.19 319.10,248.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0091" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,234.40 319.01,234.61 318.80,234.70 318.59,234.61 318.50,234.40 318.59,234.19 318.80,234.10 319.01,234.19 319.10,234.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0092" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,220.40 319.01,220.61 318.80,220.70 318.59,220.61 318.50,220.40 318.59,220.19 318.80,220.10 319.01,220.19 319.10,220.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0093" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,206.40 319.01,206.61 318.80,206.70 318.59,206.61 318.50,206.40 318.59,206.19 318.80,206.10 319.01,206.19 319.10,206.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0094" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,192.40 319.01,192.61 318.80,192.70 318.59,192.61 318.50,192.40 318.59,192.19 318.80,192.10 319.01,192.19 319.10,192.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0095" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,178.40 319.01,178.61 318.80,178.70 318.59,178.61 318.50,178.40 318.59,178.19 318.80,178.10 319.01,178.19 319.10,178.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0096" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,164.40 319.01,164.61 318.80,164.70 318.59,164.61 318.50,164.40 318.59,164.19 318.80,164.10 319.01,164.19 319.10,164.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0031" type="pole" color="90,90,100" fill="1" layer="4" shape="319.42,272.73 319.38,272.82 319.30,272.85 319.22,272.82 319.18,272.73 319.22,272.65 319.30,272.61 319.38,272.65 319.42,272.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0032" type="pole" color="90,90,100" fill="1" layer="4" shape="319.42,240.73 319.38,240.82 319.30,240.85 319.22,240.82 319.18,240.73 319.22,240.65 319.30,240.61 319.38,240.65 319.42,240.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0033" type="pole" color="90,90,100" fill="1" layer="4" shape="319.42,208.73 319.38,208.82 319.30,208.85 319.22,208.82 319.18,208.73 319.22,208.65 319.30,208.61 319.38,208.65 319.42,208.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0097" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,323.60 331.41,323.81 331.20,323.90 330.99,323.81 330.90,323.60 330.99,323.39 331.20,323.30 331.41,323.39 331.50,323.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0098" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,337.60 331.41,337.81 331.20,337.90 330.99,337.81 330.90,337.60 330.99,337.39 331.20,337.30 331.41,337.39 331.50,337.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0099" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,351.60 331.41,351.81 331.20,351.90 330.99,351.81 330.90,351.60 330.99,351.39 331.20,351.30 331.41,351.39 331.50,351.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0100" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,365.60 331.41,365.81 331.20,365.90 330.99,365.81 330.90,365.60 330.99,365.39 331.20,365.30 331.41,365.39 331.50,365.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0101" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,379.60 331.41,379.81 331.20,379.90 330.99,379.81 330.90,379.60 330.99,379.39 331.20,379.30 331.41,379.39 331.50,379.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0102" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,393.60 331.41,393.81 331.20,393.90 330.99,393.81 330.90,393.60 330.99,393.39 331.20,393.30 331.41,393.39 331.50,393.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0103" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,407.60 331.41,407.81 331.20,407.90 330.99,407.81 330.90,407.60 330.99,407.39 331.20,407.30 331.41,407.39 331.50,407.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0104" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,421.60 331.41,421.81 331.20,421.90 330.99,421.81 330.90,421.60 330.99,421.39 331.20,421.30 331.41,421.39 331.50,421.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0105" type="tree" color="46,125,50" fill="1" layer="3" shape="331.50,435.60 331.41,435.81 331.20,435.90 330.99,435.81 330.90,435.60 330.99,435.39 331.20,435.30 331.41,435.39 331.50,435.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0034" type="pole" color="90,90,100" fill="1" layer="4" shape="330.82,327.27 330.78,327.35 330.70,327.39 330.62,327.35 330.58,327.27 330.62,327.18 330.70,327.15 330.78,327.18 330.82,327.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0035" type="pole" color="90,90,100" fill="1" layer="4" shape="330.82,359.27 330.78,359.35 330.70,359.39 330.62,359.35 330.58,359.27 330.62,359.18 330.70,359.15 330.78,359.18 330.82,359.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0036" type="pole" color="90,90,100" fill="1" layer="4" shape="330.82,391.27 330.78,391.35 330.70,391.39 330.62,391.35 330.58,391.27 330.62,391.18 330.70,391.15 330.78,391.18 330.82,391.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0106" type="tree" color="46,125,50" fill="1" layer="3" shape="424.30,286.90 424.21,287.11 424.00,287.20 423.79,287.11 423.70,286.90 423.79,286.69 424.00,286.60 424.21,286.69 424.30,286.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0107" type="tree" color="46,125,50" fill="1" layer="3" shape="342.00,290.10 341.91,290.31 341.70,290.40 341.49,290.31 341.40,290.10 341.49,289.89 341.70,289.80 341.91,289.89 342.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0108" type="tree" color="46,125,50" fill="1" layer="3" shape="356.00,290.10 355.91,290.31 355.70,290.40 355.49,290.31 355.40,290.10 355.49,289.89 355.70,289.80 355.91,289.89 356.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0109" type="tree" color="46,125,50" fill="1" layer="3" shape="370.00,290.10 369.91,290.31 369.70,290.40 369.49,290.31 369.40,290.10 369.49,289.89 369.70,289.80 369.91,289.89 370.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0110" type="tree" color="46,125,50" fill="1" layer="3" shape="384.00,290.10 383.91,290.31 383.70,290.40 383.49,290.31 383.40,290.10 383.49,289.89 383.70,289.80 383.91,289.89 384.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0111" type="tree" color="46,125,50" fill="1" layer="3" shape="398.00,290.10 397.91,290.31 397.70,290.40 397.49,290.31 397.40,290.10 397.49,289.89 397.70,289.80 397.91,289.89 398.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0037" type="pole" color="90,90,100" fill="1" layer="4" shape="345.49,290.60 345.45,290.68 345.37,290.72 345.28,290.68 345.25,290.60 345.28,290.52 345.37,290.48 345.45,290.52 345.49,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0038" type="pole" color="90,90,100" fill="1" layer="4" shape="377.49,290.60 377.45,290.68 377.37,290.72 377.28,290.68 377.25,290.60 377.28,290.52 377.37,290.48 377.45,290.52 377.49,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0112" type="tree" color="46,125,50" fill="1" layer="3" shape="308.10,456.20 308.01,456.41 307.80,456.50 307.59,456.41 307.50,456.20 307.59,455.99 307.80,455.90 308.01,455.99 308.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0113" type="tree" color="46,125,50" fill="1" layer="3" shape="294.10,456.20 294.01,456.41 293.80,456.50 293.59,456.41 293.50,456.20 293.59,455.99 293.80,455.90 294.01,455.99 294.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0114" type="tree" color="46,125,50" fill="1" layer="3" shape="280.10,456.20 280.01,456.41 279.80,456.50 279.59,456.41 279.50,456.20 279.59,455.99 279.80,455.90 280.01,455.99 280.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0115" type="tree" color="46,125,50" fill="1" layer="3" shape="266.10,456.20 266.01,456.41 265.80,456.50 265.59,456.41 265.50,456.20 265.59,455.99 265.80,455.90 266.01,455.99 266.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0116" type="tree" color="46,125,50" fill="1" layer="3" shape="252.10,456.20 252.01,456.41 251.80,456.50 251.59,456.41 251.50,456.20 251.59,455.99 251.80,455.90 252.01,455.99 252.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0117" type="tree" color="46,125,50" fill="1" layer="3" shape="238.10,456.20 238.01,456.41 237.80,456.50 237.59,456.41 237.50,456.20 237.59,455.99 237.80,455.90 238.01,455.99 238.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0118" type="tree" color="46,125,50" fill="1" layer="3" shape="224.10,456.20 224.01,456.41 223.80,456.50 223.59,456.41 223.50,456.20 223.59,455.99 223.80,455.90 224.01,455.99 224.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0119" type="tree" color="46,125,50" fill="1" layer="3" shape="210.10,456.20 210.01,456.41 209.80,456.50 209.59,456.41 209.50,456.20 209.59,455.99 209.80,455.90 210.01,455.99 210.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0039" type="pole" color="90,90,100" fill="1" layer="4" shape="304.25,455.70 304.22,455.78 304.13,455.82 304.05,455.78 304.01,455.70 304.05,455.62 304.13,455.58 304.22,455.62 304.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0040" type="pole" color="90,90,100" fill="1" layer="4" shape="272.25,455.70 272.22,455.78 272.13,455.82 272.05,455.78 272.01,455.70 272.05,455.62 272.13,455.58 272.22,455.62 272.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0041" type="pole" color="90,90,100" fill="1" layer="4" shape="240.25,455.70 240.22,455.78 240.13,455.82 240.05,455.78 240.01,455.70 240.05,455.62 240.13,455.58 240.22,455.62 240.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0120" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,432.80 319.01,433.01 318.80,433.10 318.59,433.01 318.50,432.80 318.59,432.59 318.80,432.50 319.01,432.59 319.10,432.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0121" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,418.80 319.01,419.01 318.80,419.10 318.59,419.01 318.50,418.80 318.59,418.59 318.80,418.50 319.01,418.59 319.10,418.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0122" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,404.80 319.01,405.01 318.80,405.10 318.59,405.01 318.50,404.80 318.59,404.59 318.80,404.50 319.01,404.59 319.10,404.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0123" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,390.80 319.01,391.01 318.80,391.10 318.59,391.01 318.50,390.80 318.59,390.59 318.80,390.50 319.01,390.59 319.10,390.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0124" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,376.80 319.01,377.01 318.80,377.10 318.59,377.01 318.50,376.80 318.59,376.59 318.80,376.50 319.01,376.59 319.10,376.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0125" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,362.80 319.01,363.01 318.80,363.10 318.59,363.01 318.50,362.80 318.59,362.59 318.80,362.50 319.01,362.59 319.10,362.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0126" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,348.80 319.01,349.01 318.80,349.10 318.59,349.01 318.50,348.80 318.59,348.59 318.80,348.50 319.01,348.59 319.10,348.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0127" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,334.80 319.01,335.01 318.80,335.10 318.59,335.01 318.50,334.80 318.59,334.59 318.80,334.50 319.01,334.59 319.10,334.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0128" type="tree" color="46,125,50" fill="1" layer="3" shape="319.10,320.80 319.01,321.01 318.80,321.10 318.59,321.01 318.50,320.80 318.59,320.59 318.80,320.50 319.01,320.59 319.10,320.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0042" type="pole" color="90,90,100" fill="1" layer="4" shape="319.42,429.13 319.38,429.22 319.30,429.25 319.22,429.22 319.18,429.13 319.22,429.05 319.30,429.01 319.38,429.05 319.42,429.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0043" type="pole" color="90,90,100" fill="1" layer="4" shape="319.42,397.13 319.38,397.22 319.30,397.25 319.22,397.22 319.18,397.13 319.22,397.05 319.30,397.01 319.38,397.05 319.42,397.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0044" type="pole" color="90,90,100" fill="1" layer="4" shape="319.42,365.13 319.38,365.22 319.30,365.25 319.22,365.22 319.18,365.13 319.22,365.05 319.30,365.01 319.38,365.05 319.42,365.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0129" type="tree" color="46,125,50" fill="1" layer="3" shape="342.50,443.80 342.41,444.01 342.20,444.10 341.99,444.01 341.90,443.80 341.99,443.59 342.20,443.50 342.41,443.59 342.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0130" type="tree" color="46,125,50" fill="1" layer="3" shape="356.50,443.80 356.41,444.01 356.20,444.10 355.99,444.01 355.90,443.80 355.99,443.59 356.20,443.50 356.41,443.59 356.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0131" type="tree" color="46,125,50" fill="1" layer="3" shape="370.50,443.80 370.41,444.01 370.20,444.10 369.99,444.01 369.90,443.80 369.99,443.59 370.20,443.50 370.41,443.59 370.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0132" type="tree" color="46,125,50" fill="1" layer="3" shape="384.50,443.80 384.41,444.01 384.20,444.10 383.99,444.01 383.90,443.80 383.99,443.59 384.20,443.50 384.41,443.59 384.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0133" type="tree" color="46,125,50" fill="1" layer="3" shape="398.50,443.80 398.41,444.01 398.20,444.10 397.99,444.01 397.90,443.80 397.99,443.59 398.20,443.50 398.41,443.59 398.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0134" type="tree" color="46,125,50" fill="1" layer="3" shape="412.50,443.80 412.41,444.01 412.20,444.10 411.99,444.01 411.90,443.80 411.99,443.59 412.20,443.50 412.41,443.59 412.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0135" type="tree" color="46,125,50" fill="1" layer="3" shape="426.50,443.80 426.41,444.01 426.20,444.10 425.99,444.01 425.90,443.80 425.99,443.59 426.20,443.50 426.41,443.59 426.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0045" type="pole" color="90,90,100" fill="1" layer="4" shape="345.99,444.30 345.95,444.38 345.87,444.42 345.78,444.38 345.75,444.30 345.78,444.22 345.87,444.18 345.95,444.22 345.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0046" type="pole" color="90,90,100" fill="1" layer="4" shape="377.99,444.30 377.95,444.38 377.87,444.42 377.78,444.38 377.75,444.30 377.78,444.22 377.87,444.18 377.95,444.22 377.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0047" type="pole" color="90,90,100" fill="1" layer="4" shape="409.99,444.30 409.95,444.38 409.87,444.42 409.78,444.38 409.75,444.30 409.78,444.22 409.87,444.18 409.95,444.22 409.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0136" type="tree" color="46,125,50" fill="1" layer="3" shape="433.10,156.20 433.01,156.41 432.80,156.50 432.59,156.41 432.50,156.20 432.59,155.99 432.80,155.90 433.01,155.99 433.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0137" type="tree" color="46,125,50" fill="1" layer="3" shape="419.10,156.20 419.01,156.41 418.80,156.50 418.59,156.41 418.50,156.20 418.59,155.99 418.80,155.90 419.01,155.99 419.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0138" type="tree" color="46,125,50" fill="1" layer="3" shape="405.10,156.20 405.01,156.41 404.80,156.50 404.59,156.41 404.50,156.20 404.59,155.99 404.80,155.90 405.01,155.99 405.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0139" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,156.20 391.01,156.41 390.80,156.50 390.59,156.41 390.50,156.20 390.59,155.99 390.80,155.90 391.01,155.99 391.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0140" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,156.20 377.01,156.41 376.80,156.50 376.59,156.41 376.50,156.20 376.59,155.99 376.80,155.90 377.01,155.99 377.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0141" type="tree" color="46,125,50" fill="1" layer="3" shape="363.10,156.20 363.01,156.41 362.80,156.50 362.59,156.41 362.50,156.20 362.59,155.99 362.80,155.90 363.01,155.99 363.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0142" type="tree" color="46,125,50" fill="1" layer="3" shape="349.10,156.20 349.01,156.41 348.80,156.50 348.59,156.41 348.50,156.20 348.59,155.99 348.80,155.90 349.01,155.99 349.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0048" type="pole" color="90,90,100" fill="1" layer="4" shape="429.25,155.70 429.22,155.78 429.13,155.82 429.05,155.78 429.01,155.70 429.05,155.62 429.13,155.58 429.22,155.62 429.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0049" type="pole" color="90,90,100" fill="1" layer="4" shape="397.25,155.70 397.22,155.78 397.13,155.82 397.05,155.78 397.01,155.70 397.05,155.62 397.13,155.58 397.22,155.62 397.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0050" type="pole" color="90,90,100" fill="1" layer="4" shape="365.25,155.70 365.22,155.78 365.13,155.82 365.05,155.78 365.01,155.70 365.05,155.62 365.13,155.58 365.22,155.62 365.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0143" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,167.20 456.41,167.41 456.20,167.50 455.99,167.41 455.90,167.20 455.99,166.99 456.20,166.90 456.41,166.99 456.50,167.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0144" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,181.20 456.41,181.41 456.20,181.50 455.99,181.41 455.90,181.20 455.99,180.99 456.20,180.90 456.41,180.99 456.50,181.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0145" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,195.20 456.41,195.41 456.20,195.50 455.99,195.41 455.90,195.20 455.99,194.99 456.20,194.90 456.41,194.99 456.50,195.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0146" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,209.20 456.41,209.41 456.20,209.50 455.99,209.41 455.90,209.20 455.99,208.99 456.20,208.90 456.41,208.99 456.50,209.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0147" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,223.20 456.41,223.41 456.20,223.50 455.99,223.41 455.90,223.20 455.99,222.99 456.20,222.90 456.41,222.99 456.50,223.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0148" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,237.20 456.41,237.41 456.20,237.50 455.99,237.41 455.90,237.20 455.99,236.99 456.20,236.90 456.41,236.99 456.50,237.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0149" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,251.20 456.41,251.41 456.20,251.50 455.99,251.41 455.90,251.20 455.99,250.99 456.20,250.90 456.41,250.99 456.50,251.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0150" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,265.20 456.41,265.41 456.20,265.50 455.99,265.41 455.90,265.20 455.99,264.99 456.20,264.90 456.41,264.99 456.50,265.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0151" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,279.20 456.41,279.41 456.20,279.50 455.99,279.41 455.90,279.20 455.99,278.99 456.20,278.90 456.41,278.99 456.50,279.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0051" type="pole" color="90,90,100" fill="1" layer="4" shape="455.82,170.87 455.78,170.95 455.70,170.99 455.62,170.95 455.58,170.87 455.62,170.78 455.70,170.75 455.78,170.78 455.82,170.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0052" type="pole" color="90,90,100" fill="1" layer="4" shape="455.82,202.87 455.78,202.95 455.70,202.99 455.62,202.95 455.58,202.87 455.62,202.78 455.70,202.75 455.78,202.78 455.82,202.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0053" type="pole" color="90,90,100" fill="1" layer="4" shape="455.82,234.87 455.78,234.95 455.70,234.99 455.62,234.95 455.58,234.87 455.62,234.78 455.70,234.75 455.78,234.78 455.82,234.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0152" type="tree" color="46,125,50" fill="1" layer="3" shape="467.50,143.80 467.41,144.01 467.20,144.10 466.99,144.01 466.90,143.80 466.99,143.59 467.20,143.50 467.41,143.59 467.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0153" type="tree" color="46,125,50" fill="1" layer="3" shape="481.50,143.80 481.41,144.01 481.20,144.10 480.99,144.01 480.90,143.80 480.99,143.59 481.20,143.50 481.41,143.59 481.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0154" type="tree" color="46,125,50" fill="1" layer="3" shape="495.50,143.80 495.41,144.01 495.20,144.10 494.99,144.01 494.90,143.80 494.99,143.59 495.20,143.50 495.41,143.59 495.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0155" type="tree" color="46,125,50" fill="1" layer="3" shape="509.50,143.80 509.41,144.01 509.20,144.10 508.99,144.01 508.90,143.80 508.99,143.59 509.20,143.50 509.41,143.59 509.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0156" type="tree" color="46,125,50" fill="1" layer="3" shape="523.50,143.80 523.41,144.01 523.20,144.10 522.99,144.01 522.90,143.80 522.99,143.59 523.20,143.50 523.41,143.59 523.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0157" type="tree" color="46,125,50" fill="1" layer="3" shape="537.50,143.80 537.41,144.01 537.20,144.10 536.99,144.01 536.90,143.80 536.99,143.59 537.20,143.50 537.41,143.59 537.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0158" type="tree" color="46,125,50" fill="1" layer="3" shape="551.50,143.80 551.41,144.01 551.20,144.10 550.99,144.01 550.90,143.80 550.99,143.59 551.20,143.50 551.41,143.59 551.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0054" type="pole" color="90,90,100" fill="1" layer="4" shape="470.99,144.30 470.95,144.38 470.87,144.42 470.78,144.38 470.75,144.30 470.78,144.22 470.87,144.18 470.95,144.22 470.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0055" type="pole" color="90,90,100" fill="1" layer="4" shape="502.99,144.30 502.95,144.38 502.87,144.42 502.78,144.38 502.75,144.30 502.78,144.22 502.87,144.18 502.95,144.22 502.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0056" type="pole" color="90,90,100" fill="1" layer="4" shape="534.99,144.30 534.95,144.38 534.87,144.42 534.78,144.38 534.75,144.30 534.78,144.22 534.87,144.18 534.95,144.22 534.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0159" type="tree" color="46,125,50" fill="1" layer="3" shape="351.30,313.10 351.21,313.31 351.00,313.40 350.79,313.31 350.70,313.10 350.79,312.89 351.00,312.80 351.21,312.89 351.30,313.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0160" type="tree" color="46,125,50" fill="1" layer="3" shape="433.60,309.90 433.51,310.11 433.30,310.20 433.09,310.11 433.00,309.90 433.09,309.69 433.30,309.60 433.51,309.69 433.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0161" type="tree" color="46,125,50" fill="1" layer="3" shape="419.60,309.90 419.51,310.11 419.30,310.20 419.09,310.11 419.00,309.90 419.09,309.69 419.30,309.60 419.51,309.69 419.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0162" type="tree" color="46,125,50" fill="1" layer="3" shape="405.60,309.90 405.51,310.11 405.30,310.20 405.09,310.11 405.00,309.90 405.09,309.69 405.30,309.60 405.51,309.69 405.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0163" type="tree" color="46,125,50" fill="1" layer="3" shape="391.60,309.90 391.51,310.11 391.30,310.20 391.09,310.11 391.00,309.90 391.09,309.69 391.30,309.60 391.51,309.69 391.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0164" type="tree" color="46,125,50" fill="1" layer="3" shape="377.60,309.90 377.51,310.11 377.30,310.20 377.09,310.11 377.00,309.90 377.09,309.69 377.30,309.60 377.51,309.69 377.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0057" type="pole" color="90,90,100" fill="1" layer="4" shape="429.75,309.40 429.72,309.48 429.63,309.52 429.55,309.48 429.51,309.40 429.55,309.32 429.63,309.28 429.72,309.32 429.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0058" type="pole" color="90,90,100" fill="1" layer="4" shape="397.75,309.40 397.72,309.48 397.63,309.52 397.55,309.48 397.51,309.40 397.55,309.32 397.63,309.28 397.72,309.32 397.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0165" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,276.40 444.01,276.61 443.80,276.70 443.59,276.61 443.50,276.40 443.59,276.19 443.80,276.10 444.01,276.19 444.10,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0166" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,262.40 444.01,262.61 443.80,262.70 443.59,262.61 443.50,262.40 443.59,262.19 443.80,262.10 444.01,262.19 444.10,262.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0167" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,248.40 444.01,248.61 443.80,248.70 443.59,248.61 443.50,248.40 443.59,248.19 443.80,248.10 444.01,248.19 444.10,248.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0168" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,234.40 444.01,234.61 443.80,234.70 443.59,234.61 443.50,234.40 443.59,234.19 443.80,234.10 444.01,234.19 444.10,234.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0169" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,220.40 444.01,220.61 443.80,220.70 443.59,220.61 443.50,220.40 443.59,220.19 443.80,220.10 444.01,220.19 444.10,220.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0170" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,206.40 444.01,206.61 443.80,206.70 443.59,206.61 443.50,206.40 443.59,206.19 443.80,206.10 444.01,206.19 444.10,206.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0171" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,192.40 444.01,192.61 443.80,192.70 443.59,192.61 443.50,192.40 443.59,192.19 443.80,192.10 444.01,192.19 444.10,192.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0172" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,178.40 444.01,178.61 443.80,178.70 443.59,178.61 443.50,178.40 443.59,178.19 443.80,178.10 444.01,178.19 444.10,178.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0173" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,164.40 444.01,164.61 443.80,164.70 443.59,164.61 443.50,164.40 443.59,164.19 443.80,164.10 444.01,164.19 444.10,164.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0059" type="pole" color="90,90,100" fill="1" layer="4" shape="444.42,272.73 444.38,272.82 444.30,272.85 444.22,272.82 444.18,272.73 444.22,272.65 444.30,272.61 444.38,272.65 444.42,272.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0060" type="pole" color="90,90,100" fill="1" layer="4" shape="444.42,240.73 444.38,240.82 444.30,240.85 444.22,240.82 444.18,240.73 444.22,240.65 444.30,240.61 444.38,240.65 444.42,240.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0061" type="pole" color="90,90,100" fill="1" layer="4" shape="444.42,208.73 444.38,208.82 444.30,208.85 444.22,208.82 444.18,208.73 444.22,208.65 444.30,208.61 444.38,208.65 444.42,208.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0174" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,323.60 456.41,323.81 456.20,323.90 455.99,323.81 455.90,323.60 455.99,323.39 456.20,323.30 456.41,323.39 456.50,323.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0175" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,337.60 456.41,337.81 456.20,337.90 455.99,337.81 455.90,337.60 455.99,337.39 456.20,337.30 456.41,337.39 456.50,337.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0176" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,351.60 456.41,351.81 456.20,351.90 455.99,351.81 455.90,351.60 455.99,351.39 456.20,351.30 456.41,351.39 456.50,351.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0177" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,365.60 456.41,365.81 456.20,365.90 455.99,365.81 455.90,365.60 455.99,365.39 456.20,365.30 456.41,365.39 456.50,365.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0178" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,379.60 456.41,379.81 456.20,379.90 455.99,379.81 455.90,379.60 455.99,379.39 456.20,379.30 456.41,379.39 456.50,379.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0179" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,393.60 456.41,393.81 456.20,393.90 455.99,393.81 455.90,393.60 455.99,393.39 456.20,393.30 456.41,393.39 456.50,393.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0180" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,407.60 456.41,407.81 456.20,407.90 455.99,407.81 455.90,407.60 455.99,407.39 456.20,407.30 456.41,407.39 456.50,407.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0181" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,421.60 456.41,421.81 456.20,421.90 455.99,421.81 455.90,421.60 455.99,421.39 456.20,421.30 456.41,421.39 456.50,421.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0182" type="tree" color="46,125,50" fill="1" layer="3" shape="456.50,435.60 456.41,435.81 456.20,435.90 455.99,435.81 455.90,435.60 455.99,435.39 456.20,435.30 456.41,435.39 456.50,435.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0062" type="pole" color="90,90,100" fill="1" layer="4" shape="455.82,327.27 455.78,327.35 455.70,327.39 455.62,327.35 455.58,327.27 455.62,327.18 455.70,327.15 455.78,327.18 455.82,327.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0063" type="pole" color="90,90,100" fill="1" layer="4" shape="455.82,359.27 455.78,359.35 455.70,359.39 455.62,359.35 455.58,359.27 455.62,359.18 455.70,359.15 455.78,359.18 455.82,359.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0064" type="pole" color="90,90,100" fill="1" layer="4" shape="455.82,391.27 455.78,391.35 455.70,391.39 455.62,391.35 455.58,391.27 455.62,391.18 455.70,391.15 455.78,391.18 455.82,391.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0183" type="tree" color="46,125,50" fill="1" layer="3" shape="549.30,286.90 549.21,287.11 549.00,287.20 548.79,287.11 548.70,286.90 548.79,286.69 549.00,286.60 549.21,286.69 549.30,286.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0184" type="tree" color="46,125,50" fill="1" layer="3" shape="467.00,290.10 466.91,290.31 466.70,290.40 466.49,290.31 466.40,290.10 466.49,289.89 466.70,289.80 466.91,289.89 467.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0185" type="tree" color="46,125,50" fill="1" layer="3" shape="481.00,290.10 480.91,290.31 480.70,290.40 480.49,290.31 480.40,290.10 480.49,289.89 480.70,289.80 480.91,289.89 481.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0186" type="tree" color="46,125,50" fill="1" layer="3" shape="495.00,290.10 494.91,290.31 494.70,290.40 494.49,290.31 494.40,290.10 494.49,289.89 494.70,289.80 494.91,289.89 495.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0187" type="tree" color="46,125,50" fill="1" layer="3" shape="509.00,290.10 508.91,290.31 508.70,290.40 508.49,290.31 508.40,290.10 508.49,289.89 508.70,289.80 508.91,289.89 509.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0188" type="tree" color="46,125,50" fill="1" layer="3" shape="523.00,290.10 522.91,290.31 522.70,290.40 522.49,290.31 522.40,290.10 522.49,289.89 522.70,289.80 522.91,289.89 523.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0065" type="pole" color="90,90,100" fill="1" layer="4" shape="470.49,290.60 470.45,290.68 470.37,290.72 470.28,290.68 470.25,290.60 470.28,290.52 470.37,290.48 470.45,290.52 470.49,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0066" type="pole" color="90,90,100" fill="1" layer="4" shape="502.49,290.60 502.45,290.68 502.37,290.72 502.28,290.68 502.25,290.60 502.28,290.52 502.37,290.48 502.45,290.52 502.49,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0189" type="tree" color="46,125,50" fill="1" layer="3" shape="433.10,456.20 433.01,456.41 432.80,456.50 432.59,456.41 432.50,456.20 432.59,455.99 432.80,455.90 433.01,455.99 433.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0190" type="tree" color="46,125,50" fill="1" layer="3" shape="419.10,456.20 419.01,456.41 418.80,456.50 418.59,456.41 418.50,456.20 418.59,455.99 418.80,455.90 419.01,455.99 419.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0191" type="tree" color="46,125,50" fill="1" layer="3" shape="405.10,456.20 405.01,456.41 404.80,456.50 404.59,456.41 404.50,456.20 404.59,455.99 404.80,455.90 405.01,455.99 405.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0192" type="tree" color="46,125,50" fill="1" layer="3" shape="391.10,456.20 391.01,456.41 390.80,456.50 390.59,456.41 390.50,456.20 390.59,455.99 390.80,455.90 391.01,455.99 391.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0193" type="tree" color="46,125,50" fill="1" layer="3" shape="377.10,456.20 377.01,456.41 376.80,456.50 376.59,456.41 376.50,456.20 376.59,455.99 376.80,455.90 377.01,455.99 377.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0194" type="tree" color="46,125,50" fill="1" layer="3" shape="363.10,456.20 363.01,456.41 362.80,456.50 362.59,456.41 362.50,456.20 362.59,455.99 362.80,455.90 363.01,455.99 363.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0195" type="tree" color="46,125,50" fill="1" layer="3" shape="349.10,456.20 349.01,456.41 348.80,456.50 348.59,456.41 348.50,456.20 348.59,455.99 348.80,455.90 349.01,455.99 349.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0067" type="pole" color="90,90,100" fill="1" layer="4" shape="429.25,455.70 429.22,455.78 429.13,455.82 429.05,455.78 429.01,455.70 429.05,455.62 429.13,455.58 429.22,455.62 429.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0068" type="pole" color="90,90,100" fill="1" layer="4" shape="397.25,455.70 397.22,455.78 397.13,455.82 397.05,455.78 397.01,455.70 397.05,455.62 397.13,455.58 397.22,455.62 397.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0069" type="pole" color="90,90,100" fill="1" layer="4" shape="365.25,455.70 365.22,455.78 365.13,455.82 365.05,455.78 365.01,455.70 365.05,455.62 365.13,455.58 365.22,455.62 365.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0196" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,432.80 444.01,433.01 443.80,433.10 443.59,433.01 443.50,432.80 443.59,432.59 443.80,432.50 444.01,432.59 444.10,432.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0197" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,418.80 444.01,419.01 443.80,419.10 443.59,419.01 443.50,418.80 443.59,418.59 443.80,418.50 444.01,418.59 444.10,418.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0198" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,404.80 444.01,405.01 443.80,405.10 443.59,405.01 443.50,404.80 443.59,404.59 443.80,404.50 444.01,404.59 444.10,404.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0199" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,390.80 444.01,391.01 443.80,391.10 443.59,391.01 443.50,390.80 443.59,390.59 443.80,390.50 444.01,390.59 444.10,390.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0200" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,376.80 444.01,377.01 443.80,377.10 443.59,377.01 443.50,376.80 443.59,376.59 443.80,376.50 444.01,376.59 444.10,376.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0201" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,362.80 444.01,363.01 443.80,363.10 443.59,363.01 443.50,362.80 443.59,362.59 443.80,362.50 444.01,362.59 444.10,362.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0202" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,348.80 444.01,349.01 443.80,349.10 443.59,349.01 443.50,348.80 443.59,348.59 443.80,348.50 444.01,348.59 444.10,348.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0203" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,334.80 444.01,335.01 443.80,335.10 443.59,335.01 443.50,334.80 443.59,334.59 443.80,334.50 444.01,334.59 444.10,334.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0204" type="tree" color="46,125,50" fill="1" layer="3" shape="444.10,320.80 444.01,321.01 443.80,321.10 443.59,321.01 443.50,320.80 443.59,320.59 443.80,320.50 444.01,320.59 444.10,320.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0070" type="pole" color="90,90,100" fill="1" layer="4" shape="444.42,429.13 444.38,429.22 444.30,429.25 444.22,429.22 444.18,429.13 444.22,429.05 444.30,429.01 444.38,429.05 444.42,429.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0071" type="pole" color="90,90,100" fill="1" layer="4" shape="444.42,397.13 444.38,397.22 444.30,397.25 444.22,397.22 444.18,397.13 444.22,397.05 444.30,397.01 444.38,397.05 444.42,397.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0072" type="pole" color="90,90,100" fill="1" layer="4" shape="444.42,365.13 444.38,365.22 444.30,365.25 444.22,365.22 444.18,365.13 444.22,365.05 444.30,365.01 444.38,365.05 444.42,365.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0205" type="tree" color="46,125,50" fill="1" layer="3" shape="467.50,443.80 467.41,444.01 467.20,444.10 466.99,444.01 466.90,443.80 466.99,443.59 467.20,443.50 467.41,443.59 467.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0206" type="tree" color="46,125,50" fill="1" layer="3" shape="481.50,443.80 481.41,444.01 481.20,444.10 480.99,444.01 480.90,443.80 480.99,443.59 481.20,443.50 481.41,443.59 481.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0207" type="tree" color="46,125,50" fill="1" layer="3" shape="495.50,443.80 495.41,444.01 495.20,444.10 494.99,444.01 494.90,443.80 494.99,443.59 495.20,443.50 495.41,443.59 495.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0208" type="tree" color="46,125,50" fill="1" layer="3" shape="509.50,443.80 509.41,444.01 509.20,444.10 508.99,444.01 508.90,443.80 508.99,443.59 509.20,443.50 509.41,443.59 509.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0209" type="tree" color="46,125,50" fill="1" layer="3" shape="523.50,443.80 523.41,444.01 523.20,444.10 522.99,444.01 522.90,443.80 522.99,443.59 523.20,443.50 523.41,443.59 523.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0210" type="tree" color="46,125,50" fill="1" layer="3" shape="537.50,443.80 537.41,444.01 537.20,444.10 536.99,444.01 536.90,443.80 536.99,443.59 537.20,443.50 537.41,443.59 537.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0211" type="tree" color="46,125,50" fill="1" layer="3" shape="551.50,443.80 551.41,444.01 551.20,444.10 550.99,444.01 550.90,443.80 550.99,443.59 551.20,443.50 551.41,443.59 551.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0073" type="pole" color="90,90,100" fill="1" layer="4" shape="470.99,444.30 470.95,444.38 470.87,444.42 470.78,444.38 470.75,444.30 470.78,444.22 470.87,444.18 470.95,444.22 470.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0074" type="pole" color="90,90,100" fill="1" layer="4" shape="502.99,444.30 502.95,444.38 502.87,444.42 502.78,444.38 502.75,444.30 502.78,444.22 502.87,444.18 502.95,444.22 502.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0075" type="pole" color="90,90,100" fill="1" layer="4" shape="534.99,444.30 534.95,444.38 534.87,444.42 534.78,444.38 534.75,444.30 534.78,444.22 534.87,444.18 534.95,444.22 534.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0212" type="tree" color="46,125,50" fill="1" layer="3" shape="558.10,156.20 558.01,156.41 557.80,156.50 557.59,156.41 557.50,156.20 557.59,155.99 557.80,155.90 558.01,155.99 558.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0213" type="tree" color="46,125,50" fill="1" layer="3" shape="544.10,156.20 544.01,156.41 543.80,156.50 543.59,156.41 543.50,156.20 543.59,155.99 543.80,155.90 544.01,155.99 544.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0214" type="tree" color="46,125,50" fill="1" layer="3" shape="530.10,156.20 530.01,156.41 529.80,156.50 529.59,156.41 529.50,156.20 529.59,155.99 529.80,155.90 530.01,155.99 530.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0215" type="tree" color="46,125,50" fill="1" layer="3" shape="516.10,156.20 516.01,156.41 515.80,156.50 515.59,156.41 515.50,156.20 515.59,155.99 515.80,155.90 516.01,155.99 516.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0216" type="tree" color="46,125,50" fill="1" layer="3" shape="502.10,156.20 502.01,156.41 501.80,156.50 501.59,156.41 501.50,156.20 501.59,155.99 501.80,155.90 502.01,155.99 502.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0217" type="tree" color="46,125,50" fill="1" layer="3" shape="488.10,156.20 488.01,156.41 487.80,156.50 487.59,156.41 487.50,156.20 487.59,155.99 487.80,155.90 488.01,155.99 488.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0218" type="tree" color="46,125,50" fill="1" layer="3" shape="474.10,156.20 474.01,156.41 473.80,156.50 473.59,156.41 473.50,156.20 473.59,155.99 473.80,155.90 474.01,155.99 474.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0076" type="pole" color="90,90,100" fill="1" layer="4" shape="554.25,155.70 554.22,155.78 554.13,155.82 554.05,155.78 554.01,155.70 554.05,155.62 554.13,155.58 554.22,155.62 554.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0077" type="pole" color="90,90,100" fill="1" layer="4" shape="522.25,155.70 522.22,155.78 522.13,155.82 522.05,155.78 522.01,155.70 522.05,155.62 522.13,155.58 522.22,155.62 522.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0078" type="pole" color="90,90,100" fill="1" layer="4" shape="490.25,155.70 490.22,155.78 490.13,155.82 490.05,155.78 490.01,155.70 490.05,155.62 490.13,155.58 490.22,155.62 490.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0219" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,167.20 581.41,167.41 581.20,167.50 580.99,167.41 580.90,167.20 580.99,166.99 581.20,166.90 581.41,166.99 581.50,167.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0220" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,181.20 581.41,181.41 581.20,181.50 580.99,181.41 580.90,181.20 580.99,180.99 581.20,180.90 581.41,180.99 581.50,181.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0221" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,195.20 581.41,195.41 581.20,195.50 580.99,195.41 580.90,195.20 580.99,194.99 581.20,194.90 581.41,194.99 581.50,195.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0222" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,209.20 581.41,209.41 581.20,209.50 580.99,209.41 580.90,209.20 580.99,208.99 581.20,208.90 581.41,208.99 581.50,209.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0223" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,223.20 581.41,223.41 581.20,223.50 580.99,223.41 580.90,223.20 580.99,222.99 581.20,222.90 581.41,222.99 581.50,223.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0224" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,237.20 581.41,237.41 581.20,237.50 580.99,237.41 580.90,237.20 580.99,236.99 581.20,236.90 581.41,236.99 581.50,237.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0225" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,251.20 581.41,251.41 581.20,251.50 580.99,251.41 580.90,251.20 580.99,250.99 581.20,250.90 581.41,250.99 581.50,251.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0226" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,265.20 581.41,265.41 581.20,265.50 580.99,265.41 580.90,265.20 580.99,264.99 581.20,264.90 581.41,264.99 581.50,265.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0227" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,279.20 581.41,279.41 581.20,279.50 580.99,279.41 580.90,279.20 580.99,278.99 581.20,278.90 581.41,278.99 581.50,279.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0079" type="pole" color="90,90,100" fill="1" layer="4" shape="580.82,170.87 580.78,170.95 580.70,170.99 580.62,170.95 580.58,170.87 580.62,170.78 580.70,170.75 580.78,170.78 580.82,170.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0080" type="pole" color="90,90,100" fill="1" layer="4" shape="580.82,202.87 580.78,202.95 580.70,202.99 580.62,202.95 580.58,202.87 580.62,202.78 580.70,202.75 580.78,202.78 580.82,202.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0081" type="pole" color="90,90,100" fill="1" layer="4" shape="580.82,234.87 580.78,234.95 580.70,234.99 580.62,234.95 580.58,234.87 580.62,234.78 580.70,234.75 580.78,234.78 580.82,234.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0228" type="tree" color="46,125,50" fill="1" layer="3" shape="592.50,143.80 592.41,144.01 592.20,144.10 591.99,144.01 591.90,143.80 591.99,143.59 592.20,143.50 592.41,143.59 592.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0229" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,143.80 606.41,144.01 606.20,144.10 605.99,144.01 605.90,143.80 605.99,143.59 606.20,143.50 606.41,143.59 606.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0230" type="tree" color="46,125,50" fill="1" layer="3" shape="620.50,143.80 620.41,144.01 620.20,144.10 619.99,144.01 619.90,143.80 619.99,143.59 620.20,143.50 620.41,143.59 620.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0231" type="tree" color="46,125,50" fill="1" layer="3" shape="634.50,143.80 634.41,144.01 634.20,144.10 633.99,144.01 633.90,143.80 633.99,143.59 634.20,143.50 634.41,143.59 634.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0232" type="tree" color="46,125,50" fill="1" layer="3" shape="648.50,143.80 648.41,144.01 648.20,144.10 647.99,144.01 647.90,143.80 647.99,143.59 648.20,143.50 648.41,143.59 648.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0233" type="tree" color="46,125,50" fill="1" layer="3" shape="662.50,143.80 662.41,144.01 662.20,144.10 661.99,144.01 661.90,143.80 661.99,143.59 662.20,143.50 662.41,143.59 662.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0234" type="tree" color="46,125,50" fill="1" layer="3" shape="676.50,143.80 676.41,144.01 676.20,144.10 675.99,144.01 675.90,143.80 675.99,143.59 676.20,143.50 676.41,143.59 676.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0235" type="tree" color="46,125,50" fill="1" layer="3" shape="690.50,143.80 690.41,144.01 690.20,144.10 689.99,144.01 689.90,143.80 689.99,143.59 690.20,143.50 690.41,143.59 690.50,143.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0082" type="pole" color="90,90,100" fill="1" layer="4" shape="595.99,144.30 595.95,144.38 595.87,144.42 595.78,144.38 595.75,144.30 595.78,144.22 595.87,144.18 595.95,144.22 595.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0083" type="pole" color="90,90,100" fill="1" layer="4" shape="627.99,144.30 627.95,144.38 627.87,144.42 627.78,144.38 627.75,144.30 627.78,144.22 627.87,144.18 627.95,144.22 627.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0084" type="pole" color="90,90,100" fill="1" layer="4" shape="659.99,144.30 659.95,144.38 659.87,144.42 659.78,144.38 659.75,144.30 659.78,144.22 659.87,144.18 659.95,144.22 659.99,144.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0236" type="tree" color="46,125,50" fill="1" layer="3" shape="476.30,313.10 476.21,313.31 476.00,313.40 475.79,313.31 475.70,313.10 475.79,312.89 476.00,312.80 476.21,312.89 476.30,313.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0237" type="tree" color="46,125,50" fill="1" layer="3" shape="558.60,309.90 558.51,310.11 558.30,310.20 558.09,310.11 558.00,309.90 558.09,309.69 558.30,309.60 558.51,309.69 558.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0238" type="tree" color="46,125,50" fill="1" layer="3" shape="544.60,309.90 544.51,310.11 544.30,310.20 544.09,310.11 544.00,309.90 544.09,309.69 544.30,309.60 544.51,309.69 544.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0239" type="tree" color="46,125,50" fill="1" layer="3" shape="530.60,309.90 530.51,310.11 530.30,310.20 530.09,310.11 530.00,309.90 530.09,309.69 530.30,309.60 530.51,309.69 530.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0240" type="tree" color="46,125,50" fill="1" layer="3" shape="516.60,309.90 516.51,310.11 516.30,310.20 516.09,310.11 516.00,309.90 516.09,309.69 516.30,309.60 516.51,309.69 516.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0241" type="tree" color="46,125,50" fill="1" layer="3" shape="502.60,309.90 502.51,310.11 502.30,310.20 502.09,310.11 502.00,309.90 502.09,309.69 502.30,309.60 502.51,309.69 502.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0085" type="pole" color="90,90,100" fill="1" layer="4" shape="554.75,309.40 554.72,309.48 554.63,309.52 554.55,309.48 554.51,309.40 554.55,309.32 554.63,309.28 554.72,309.32 554.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0086" type="pole" color="90,90,100" fill="1" layer="4" shape="522.75,309.40 522.72,309.48 522.63,309.52 522.55,309.48 522.51,309.40 522.55,309.32 522.63,309.28 522.72,309.32 522.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0242" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,276.40 569.01,276.61 568.80,276.70 568.59,276.61 568.50,276.40 568.59,276.19 568.80,276.10 569.01,276.19 569.10,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0243" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,262.40 569.01,262.61 568.80,262.70 568.59,262.61 568.50,262.40 568.59,262.19 568.80,262.10 569.01,262.19 569.10,262.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0244" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,248.40 569.01,248.61 568.80,248.70 568.59,248.61 568.50,248.40 568.59,248.19 568.80,248.10 569.01,248.19 569.10,248.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0245" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,234.40 569.01,234.61 568.80,234.70 568.59,234.61 568.50,234.40 568.59,234.19 568.80,234.10 569.01,234.19 569.10,234.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0246" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,220.40 569.01,220.61 568.80,220.70 568.59,220.61 568.50,220.40 568.59,220.19 568.80,220.10 569.01,220.19 569.10,220.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0247" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,206.40 569.01,206.61 568.80,206.70 568.59,206.61 568.50,206.40 568.59,206.19 568.80,206.10 569.01,206.19 569.10,206.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0248" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,192.40 569.01,192.61 568.80,192.70 568.59,192.61 568.50,192.40 568.59,192.19 568.80,192.10 569.01,192.19 569.10,192.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0249" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,178.40 569.01,178.61 568.80,178.70 568.59,178.61 568.50,178.40 568.59,178.19 568.80,178.10 569.01,178.19 569.10,178.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0250" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,164.40 569.01,164.61 568.80,164.70 568.59,164.61 568.50,164.40 568.59,164.19 568.80,164.10 569.01,164.19 569.10,164.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0087" type="pole" color="90,90,100" fill="1" layer="4" shape="569.42,272.73 569.38,272.82 569.30,272.85 569.22,272.82 569.18,272.73 569.22,272.65 569.30,272.61 569.38,272.65 569.42,272.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0088" type="pole" color="90,90,100" fill="1" layer="4" shape="569.42,240.73 569.38,240.82 569.30,240.85 569.22,240.82 569.18,240.73 569.22,240.65 569.30,240.61 569.38,240.65 569.42,240.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0089" type="pole" color="90,90,100" fill="1" layer="4" shape="569.42,208.73 569.38,208.82 569.30,208.85 569.22,208.82 569.18,208.73 569.22,208.65 569.30,208.61 569.38,208.65 569.42,208.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0251" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,323.60 581.41,323.81 581.20,323.90 580.99,323.81 580.90,323.60 580.99,323.39 581.20,323.30 581.41,323.39 581.50,323.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0252" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,337.60 581.41,337.81 581.20,337.90 580.99,337.81 580.90,337.60 580.99,337.39 581.20,337.30 581.41,337.39 581.50,337.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0253" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,351.60 581.41,351.81 581.20,351.90 580.99,351.81 580.90,351.60 580.99,351.39 581.20,351.30 581.41,351.39 581.50,351.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0254" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,365.60 581.41,365.81 581.20,365.90 580.99,365.81 580.90,365.60 580.99,365.39 581.20,365.30 581.41,365.39 581.50,365.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0255" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,379.60 581.41,379.81 581.20,379.90 580.99,379.81 580.90,379.60 580.99,379.39 581.20,379.30 581.41,379.39 581.50,379.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0256" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,393.60 581.41,393.81 581.20,393.90 580.99,393.81 580.90,393.60 580.99,393.39 581.20,393.30 581.41,393.39 581.50,393.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0257" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,407.60 581.41,407.81 581.20,407.90 580.99,407.81 580.90,407.60 580.99,407.39 581.20,407.30 581.41,407.39 581.50,407.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0258" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,421.60 581.41,421.81 581.20,421.90 580.99,421.81 580.90,421.60 580.99,421.39 581.20,421.30 581.41,421.39 581.50,421.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0259" type="tree" color="46,125,50" fill="1" layer="3" shape="581.50,435.60 581.41,435.81 581.20,435.90 580.99,435.81 580.90,435.60 580.99,435.39 581.20,435.30 581.41,435.39 581.50,435.60">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0090" type="pole" color="90,90,100" fill="1" layer="4" shape="580.82,327.27 580.78,327.35 580.70,327.39 580.62,327.35 580.58,327.27 580.62,327.18 580.70,327.15 580.78,327.18 580.82,327.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0091" type="pole" color="90,90,100" fill="1" layer="4" shape="580.82,359.27 580.78,359.35 580.70,359.39 580.62,359.35 580.58,359.27 580.62,359.18 580.70,359.15 580.78,359.18 580.82,359.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0092" type="pole" color="90,90,100" fill="1" layer="4" shape="580.82,391.27 580.78,391.35 580.70,391.39 580.62,391.35 580.58,391.27 580.62,391.18 580.70,391.15 580.78,391.18 580.82,391.27">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0260" type="tree" color="46,125,50" fill="1" layer="3" shape="674.30,286.90 674.21,287.11 674.00,287.20 673.79,287.11 673.70,286.90 673.79,286.69 674.00,286.60 674.21,286.69 674.30,286.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0261" type="tree" color="46,125,50" fill="1" layer="3" shape="592.00,290.10 591.91,290.31 591.70,290.40 591.49,290.31 591.40,290.10 591.49,289.89 591.70,289.80 591.91,289.89 592.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0262" type="tree" color="46,125,50" fill="1" layer="3" shape="606.00,290.10 605.91,290.31 605.70,290.40 605.49,290.31 605.40,290.10 605.49,289.89 605.70,289.80 605.91,289.89 606.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0263" type="tree" color="46,125,50" fill="1" layer="3" shape="620.00,290.10 619.91,290.31 619.70,290.40 619.49,290.31 619.40,290.10 619.49,289.89 619.70,289.80 619.91,289.89 620.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0264" type="tree" color="46,125,50" fill="1" layer="3" shape="634.00,290.10 633.91,290.31 633.70,290.40 633.49,290.31 633.40,290.10 633.49,289.89 633.70,289.80 633.91,289.89 634.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0265" type="tree" color="46,125,50" fill="1" layer="3" shape="648.00,290.10 647.91,290.31 647.70,290.40 647.49,290.31 647.40,290.10 647.49,289.89 647.70,289.80 647.91,289.89 648.00,290.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0093" type="pole" color="90,90,100" fill="1" layer="4" shape="595.49,290.60 595.45,290.68 595.37,290.72 595.28,290.68 595.25,290.60 595.28,290.52 595.37,290.48 595.45,290.52 595.49,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0094" type="pole" color="90,90,100" fill="1" layer="4" shape="627.49,290.60 627.45,290.68 627.37,290.72 627.28,290.68 627.25,290.60 627.28,290.52 627.37,290.48 627.45,290.52 627.49,290.60">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0266" type="tree" color="46,125,50" fill="1" layer="3" shape="558.10,456.20 558.01,456.41 557.80,456.50 557.59,456.41 557.50,456.20 557.59,455.99 557.80,455.90 558.01,455.99 558.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0267" type="tree" color="46,125,50" fill="1" layer="3" shape="544.10,456.20 544.01,456.41 543.80,456.50 543.59,456.41 543.50,456.20 543.59,455.99 543.80,455.90 544.01,455.99 544.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0268" type="tree" color="46,125,50" fill="1" layer="3" shape="530.10,456.20 530.01,456.41 529.80,456.50 529.59,456.41 529.50,456.20 529.59,455.99 529.80,455.90 530.01,455.99 530.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0269" type="tree" color="46,125,50" fill="1" layer="3" shape="516.10,456.20 516.01,456.41 515.80,456.50 515.59,456.41 515.50,456.20 515.59,455.99 515.80,455.90 516.01,455.99 516.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0270" type="tree" color="46,125,50" fill="1" layer="3" shape="502.10,456.20 502.01,456.41 501.80,456.50 501.59,456.41 501.50,456.20 501.59,455.99 501.80,455.90 502.01,455.99 502.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0271" type="tree" color="46,125,50" fill="1" layer="3" shape="488.10,456.20 488.01,456.41 487.80,456.50 487.59,456.41 487.50,456.20 487.59,455.99 487.80,455.90 488.01,455.99 488.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0272" type="tree" color="46,125,50" fill="1" layer="3" shape="474.10,456.20 474.01,456.41 473.80,456.50 473.59,456.41 473.50,456.20 473.59,455.99 473.80,455.90 474.01,455.99 474.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0095" type="pole" color="90,90,100" fill="1" layer="4" shape="554.25,455.70 554.22,455.78 554.13,455.82 554.05,455.78 554.01,455.70 554.05,455.62 554.13,455.58 554.22,455.62 554.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0096" type="pole" color="90,90,100" fill="1" layer="4" shape="522.25,455.70 522.22,455.78 522.13,455.82 522.05,455.78 522.01,455.70 522.05,455.62 522.13,455.58 522.22,455.62 522.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0097" type="pole" color="90,90,100" fill="1" layer="4" shape="490.25,455.70 490.22,455.78 490.13,455.82 490.05,455.78 490.01,455.70 490.05,455.62 490.13,455.58 490.22,455.62 490.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0273" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,432.80 569.01,433.01 568.80,433.10 568.59,433.01 568.50,432.80 568.59,432.59 568.80,432.50 569.01,432.59 569.10,432.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0274" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,418.80 569.01,419.01 568.80,419.10 568.59,419.01 568.50,418.80 568.59,418.59 568.80,418.50 569.01,418.59 569.10,418.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0275" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,404.80 569.01,405.01 568.80,405.10 568.59,405.01 568.50,404.80 568.59,404.59 568.80,404.50 569.01,404.59 569.10,404.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0276" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,390.80 569.01,391.01 568.80,391.10 568.59,391.01 568.50,390.80 568.59,390.59 568.80,390.50 569.01,390.59 569.10,390.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0277" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,376.80 569.01,377.01 568.80,377.10 568.59,377.01 568.50,376.80 568.59,376.59 568.80,376.50 569.01,376.59 569.10,376.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0278" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,362.80 569.01,363.01 568.80,363.10 568.59,363.01 568.50,362.80 568.59,362.59 568.80,362.50 569.01,362.59 569.10,362.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0279" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,348.80 569.01,349.01 568.80,349.10 568.59,349.01 568.50,348.80 568.59,348.59 568.80,348.50 569.01,348.59 569.10,348.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0280" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,334.80 569.01,335.01 568.80,335.10 568.59,335.01 568.50,334.80 568.59,334.59 568.80,334.50 569.01,334.59 569.10,334.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0281" type="tree" color="46,125,50" fill="1" layer="3" shape="569.10,320.80 569.01,321.01 568.80,321.10 568.59,321.01 568.50,320.80 568.59,320.59 568.80,320.50 569.01,320.59 569.10,320.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0098" type="pole" color="90,90,100" fill="1" layer="4" shape="569.42,429.13 569.38,429.22 569.30,429.25 569.22,429.22 569.18,429.13 569.22,429.05 569.30,429.01 569.38,429.05 569.42,429.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0099" type="pole" color="90,90,100" fill="1" layer="4" shape="569.42,397.13 569.38,397.22 569.30,397.25 569.22,397.22 569.18,397.13 569.22,397.05 569.30,397.01 569.38,397.05 569.42,397.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0100" type="pole" color="90,90,100" fill="1" layer="4" shape="569.42,365.13 569.38,365.22 569.30,365.25 569.22,365.22 569.18,365.13 569.22,365.05 569.30,365.01 569.38,365.05 569.42,365.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0282" type="tree" color="46,125,50" fill="1" layer="3" shape="592.50,443.80 592.41,444.01 592.20,444.10 591.99,444.01 591.90,443.80 591.99,443.59 592.20,443.50 592.41,443.59 592.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0283" type="tree" color="46,125,50" fill="1" layer="3" shape="606.50,443.80 606.41,444.01 606.20,444.10 605.99,444.01 605.90,443.80 605.99,443.59 606.20,443.50 606.41,443.59 606.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0284" type="tree" color="46,125,50" fill="1" layer="3" shape="620.50,443.80 620.41,444.01 620.20,444.10 619.99,444.01 619.90,443.80 619.99,443.59 620.20,443.50 620.41,443.59 620.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0285" type="tree" color="46,125,50" fill="1" layer="3" shape="634.50,443.80 634.41,444.01 634.20,444.10 633.99,444.01 633.90,443.80 633.99,443.59 634.20,443.50 634.41,443.59 634.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0286" type="tree" color="46,125,50" fill="1" layer="3" shape="648.50,443.80 648.41,444.01 648.20,444.10 647.99,444.01 647.90,443.80 647.99,443.59 648.20,443.50 648.41,443.59 648.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0287" type="tree" color="46,125,50" fill="1" layer="3" shape="662.50,443.80 662.41,444.01 662.20,444.10 661.99,444.01 661.90,443.80 661.99,443.59 662.20,443.50 662.41,443.59 662.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0288" type="tree" color="46,125,50" fill="1" layer="3" shape="676.50,443.80 676.41,444.01 676.20,444.10 675.99,444.01 675.90,443.80 675.99,443.59 676.20,443.50 676.41,443.59 676.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0289" type="tree" color="46,125,50" fill="1" layer="3" shape="690.50,443.80 690.41,444.01 690.20,444.10 689.99,444.01 689.90,443.80 689.99,443.59 690.20,443.50 690.41,443.59 690.50,443.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0101" type="pole" color="90,90,100" fill="1" layer="4" shape="595.99,444.30 595.95,444.38 595.87,444.42 595.78,444.38 595.75,444.30 595.78,444.22 595.87,444.18 595.95,444.22 595.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0102" type="pole" color="90,90,100" fill="1" layer="4" shape="627.99,444.30 627.95,444.38 627.87,444.42 627.78,444.38 627.75,444.30 627.78,444.22 627.87,444.18 627.95,444.22 627.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0103" type="pole" color="90,90,100" fill="1" layer="4" shape="659.99,444.30 659.95,444.38 659.87,444.42 659.78,444.38 659.75,444.30 659.78,444.22 659.87,444.18 659.95,444.22 659.99,444.30">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0290" type="tree" color="46,125,50" fill="1" layer="3" shape="688.10,156.20 688.01,156.41 687.80,156.50 687.59,156.41 687.50,156.20 687.59,155.99 687.80,155.90 688.01,155.99 688.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0291" type="tree" color="46,125,50" fill="1" layer="3" shape="674.10,156.20 674.01,156.41 673.80,156.50 673.59,156.41 673.50,156.20 673.59,155.99 673.80,155.90 674.01,155.99 674.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0292" type="tree" color="46,125,50" fill="1" layer="3" shape="660.10,156.20 660.01,156.41 659.80,156.50 659.59,156.41 659.50,156.20 659.59,155.99 659.80,155.90 660.01,155.99 660.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0293" type="tree" color="46,125,50" fill="1" layer="3" shape="646.10,156.20 646.01,156.41 645.80,156.50 645.59,156.41 645.50,156.20 645.59,155.99 645.80,155.90 646.01,155.99 646.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0294" type="tree" color="46,125,50" fill="1" layer="3" shape="632.10,156.20 632.01,156.41 631.80,156.50 631.59,156.41 631.50,156.20 631.59,155.99 631.80,155.90 632.01,155.99 632.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0295" type="tree" color="46,125,50" fill="1" layer="3" shape="618.10,156.20 618.01,156.41 617.80,156.50 617.59,156.41 617.50,156.20 617.59,155.99 617.80,155.90 618.01,155.99 618.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0296" type="tree" color="46,125,50" fill="1" layer="3" shape="604.10,156.20 604.01,156.41 603.80,156.50 603.59,156.41 603.50,156.20 603.59,155.99 603.80,155.90 604.01,155.99 604.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0297" type="tree" color="46,125,50" fill="1" layer="3" shape="590.10,156.20 590.01,156.41 589.80,156.50 589.59,156.41 589.50,156.20 589.59,155.99 589.80,155.90 590.01,155.99 590.10,156.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0104" type="pole" color="90,90,100" fill="1" layer="4" shape="684.25,155.70 684.22,155.78 684.13,155.82 684.05,155.78 684.01,155.70 684.05,155.62 684.13,155.58 684.22,155.62 684.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0105" type="pole" color="90,90,100" fill="1" layer="4" shape="652.25,155.70 652.22,155.78 652.13,155.82 652.05,155.78 652.01,155.70 652.05,155.62 652.13,155.58 652.22,155.62 652.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0106" type="pole" color="90,90,100" fill="1" layer="4" shape="620.25,155.70 620.22,155.78 620.13,155.82 620.05,155.78 620.01,155.70 620.05,155.62 620.13,155.58 620.22,155.62 620.25,155.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0298" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,162.20 706.41,162.41 706.20,162.50 705.99,162.41 705.90,162.20 705.99,161.99 706.20,161.90 706.41,161.99 706.50,162.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0299" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,176.20 706.41,176.41 706.20,176.50 705.99,176.41 705.90,176.20 705.99,175.99 706.20,175.90 706.41,175.99 706.50,176.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0300" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,190.20 706.41,190.41 706.20,190.50 705.99,190.41 705.90,190.20 705.99,189.99 706.20,189.90 706.41,189.99 706.50,190.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0301" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,204.20 706.41,204.41 706.20,204.50 705.99,204.41 705.90,204.20 705.99,203.99 706.20,203.90 706.41,203.99 706.50,204.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0302" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,218.20 706.41,218.41 706.20,218.50 705.99,218.41 705.90,218.20 705.99,217.99 706.20,217.90 706.41,217.99 706.50,218.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0303" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,232.20 706.41,232.41 706.20,232.50 705.99,232.41 705.90,232.20 705.99,231.99 706.20,231.90 706.41,231.99 706.50,232.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0304" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,246.20 706.41,246.41 706.20,246.50 705.99,246.41 705.90,246.20 705.99,245.99 706.20,245.90 706.41,245.99 706.50,246.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0305" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,260.20 706.41,260.41 706.20,260.50 705.99,260.41 705.90,260.20 705.99,259.99 706.20,259.90 706.41,259.99 706.50,260.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0306" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,274.20 706.41,274.41 706.20,274.50 705.99,274.41 705.90,274.20 705.99,273.99 706.20,273.90 706.41,273.99 706.50,274.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0107" type="pole" color="90,90,100" fill="1" layer="4" shape="705.82,165.87 705.78,165.95 705.70,165.99 705.62,165.95 705.58,165.87 705.62,165.78 705.70,165.75 705.78,165.78 705.82,165.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0108" type="pole" color="90,90,100" fill="1" layer="4" shape="705.82,197.87 705.78,197.95 705.70,197.99 705.62,197.95 705.58,197.87 705.62,197.78 705.70,197.75 705.78,197.78 705.82,197.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0109" type="pole" color="90,90,100" fill="1" layer="4" shape="705.82,229.87 705.78,229.95 705.70,229.99 705.62,229.95 705.58,229.87 705.62,229.78 705.70,229.75 705.78,229.78 705.82,229.87">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0307" type="tree" color="46,125,50" fill="1" layer="3" shape="601.30,313.10 601.21,313.31 601.00,313.40 600.79,313.31 600.70,313.10 600.79,312.89 601.00,312.80 601.21,312.89 601.30,313.10">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0308" type="tree" color="46,125,50" fill="1" layer="3" shape="683.60,309.90 683.51,310.11 683.30,310.20 683.09,310.11 683.00,309.90 683.09,309.69 683.30,309.60 683.51,309.69 683.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0309" type="tree" color="46,125,50" fill="1" layer="3" shape="669.60,309.90 669.51,310.11 669.30,310.20 669.09,310.11 669.00,309.90 669.09,309.69 669.30,309.60 669.51,309.69 669.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0310" type="tree" color="46,125,50" fill="1" layer="3" shape="655.60,309.90 655.51,310.11 655.30,310.20 655.09,310.11 655.00,309.90 655.09,309.69 655.30,309.60 655.51,309.69 655.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0311" type="tree" color="46,125,50" fill="1" layer="3" shape="641.60,309.90 641.51,310.11 641.30,310.20 641.09,310.11 641.00,309.90 641.09,309.69 641.30,309.60 641.51,309.69 641.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0312" type="tree" color="46,125,50" fill="1" layer="3" shape="627.60,309.90 627.51,310.11 627.30,310.20 627.09,310.11 627.00,309.90 627.09,309.69 627.30,309.60 627.51,309.69 627.60,309.90">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0110" type="pole" color="90,90,100" fill="1" layer="4" shape="679.75,309.40 679.72,309.48 679.63,309.52 679.55,309.48 679.51,309.40 679.55,309.32 679.63,309.28 679.72,309.32 679.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0111" type="pole" color="90,90,100" fill="1" layer="4" shape="647.75,309.40 647.72,309.48 647.63,309.52 647.55,309.48 647.51,309.40 647.55,309.32 647.63,309.28 647.72,309.32 647.75,309.40">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0313" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,276.40 694.01,276.61 693.80,276.70 693.59,276.61 693.50,276.40 693.59,276.19 693.80,276.10 694.01,276.19 694.10,276.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0314" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,262.40 694.01,262.61 693.80,262.70 693.59,262.61 693.50,262.40 693.59,262.19 693.80,262.10 694.01,262.19 694.10,262.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0315" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,248.40 694.01,248.61 693.80,248.70 693.59,248.61 693.50,248.40 693.59,248.19 693.80,248.10 694.01,248.19 694.10,248.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0316" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,234.40 694.01,234.61 693.80,234.70 693.59,234.61 693.50,234.40 693.59,234.19 693.80,234.10 694.01,234.19 694.10,234.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0317" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,220.40 694.01,220.61 693.80,220.70 693.59,220.61 693.50,220.40 693.59,220.19 693.80,220.10 694.01,220.19 694.10,220.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0318" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,206.40 694.01,206.61 693.80,206.70 693.59,206.61 693.50,206.40 693.59,206.19 693.80,206.10 694.01,206.19 694.10,206.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0319" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,192.40 694.01,192.61 693.80,192.70 693.59,192.61 693.50,192.40 693.59,192.19 693.80,192.10 694.01,192.19 694.10,192.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0320" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,178.40 694.01,178.61 693.80,178.70 693.59,178.61 693.50,178.40 693.59,178.19 693.80,178.10 694.01,178.19 694.10,178.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0321" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,164.40 694.01,164.61 693.80,164.70 693.59,164.61 693.50,164.40 693.59,164.19 693.80,164.10 694.01,164.19 694.10,164.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0112" type="pole" color="90,90,100" fill="1" layer="4" shape="694.42,272.73 694.38,272.82 694.30,272.85 694.22,272.82 694.18,272.73 694.22,272.65 694.30,272.61 694.38,272.65 694.42,272.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0113" type="pole" color="90,90,100" fill="1" layer="4" shape="694.42,240.73 694.38,240.82 694.30,240.85 694.22,240.82 694.18,240.73 694.22,240.65 694.30,240.61 694.38,240.65 694.42,240.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0114" type="pole" color="90,90,100" fill="1" layer="4" shape="694.42,208.73 694.38,208.82 694.30,208.85 694.22,208.82 694.18,208.73 694.22,208.65 694.30,208.61 694.38,208.65 694.42,208.73">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0322" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,320.40 706.41,320.61 706.20,320.70 705.99,320.61 705.90,320.40 705.99,320.19 706.20,320.10 706.41,320.19 706.50,320.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0323" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,334.40 706.41,334.61 706.20,334.70 705.99,334.61 705.90,334.40 705.99,334.19 706.20,334.10 706.41,334.19 706.50,334.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0324" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,348.40 706.41,348.61 706.20,348.70 705.99,348.61 705.90,348.40 705.99,348.19 706.20,348.10 706.41,348.19 706.50,348.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0325" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,362.40 706.41,362.61 706.20,362.70 705.99,362.61 705.90,362.40 705.99,362.19 706.20,362.10 706.41,362.19 706.50,362.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0326" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,376.40 706.41,376.61 706.20,376.70 705.99,376.61 705.90,376.40 705.99,376.19 706.20,376.10 706.41,376.19 706.50,376.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0327" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,390.40 706.41,390.61 706.20,390.70 705.99,390.61 705.90,390.40 705.99,390.19 706.20,390.10 706.41,390.19 706.50,390.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0328" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,404.40 706.41,404.61 706.20,404.70 705.99,404.61 705.90,404.40 705.99,404.19 706.20,404.10 706.41,404.19 706.50,404.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0329" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,418.40 706.41,418.61 706.20,418.70 705.99,418.61 705.90,418.40 705.99,418.19 706.20,418.10 706.41,418.19 706.50,418.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0330" type="tree" color="46,125,50" fill="1" layer="3" shape="706.50,432.40 706.41,432.61 706.20,432.70 705.99,432.61 705.90,432.40 705.99,432.19 706.20,432.10 706.41,432.19 706.50,432.40">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0115" type="pole" color="90,90,100" fill="1" layer="4" shape="705.82,324.07 705.78,324.15 705.70,324.19 705.62,324.15 705.58,324.07 705.62,323.98 705.70,323.95 705.78,323.98 705.82,324.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0116" type="pole" color="90,90,100" fill="1" layer="4" shape="705.82,356.07 705.78,356.15 705.70,356.19 705.62,356.15 705.58,356.07 705.62,355.98 705.70,355.95 705.78,355.98 705.82,356.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0117" type="pole" color="90,90,100" fill="1" layer="4" shape="705.82,388.07 705.78,388.15 705.70,388.19 705.62,388.15 705.58,388.07 705.62,387.98 705.70,387.95 705.78,387.98 705.82,388.07">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0331" type="tree" color="46,125,50" fill="1" layer="3" shape="688.10,456.20 688.01,456.41 687.80,456.50 687.59,456.41 687.50,456.20 687.59,455.99 687.80,455.90 688.01,455.99 688.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0332" type="tree" color="46,125,50" fill="1" layer="3" shape="674.10,456.20 674.01,456.41 673.80,456.50 673.59,456.41 673.50,456.20 673.59,455.99 673.80,455.90 674.01,455.99 674.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0333" type="tree" color="46,125,50" fill="1" layer="3" shape="660.10,456.20 660.01,456.41 659.80,456.50 659.59,456.41 659.50,456.20 659.59,455.99 659.80,455.90 660.01,455.99 660.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0334" type="tree" color="46,125,50" fill="1" layer="3" shape="646.10,456.20 646.01,456.41 645.80,456.50 645.59,456.41 645.50,456.20 645.59,455.99 645.80,455.90 646.01,455.99 646.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0335" type="tree" color="46,125,50" fill="1" layer="3" shape="632.10,456.20 632.01,456.41 631.80,456.50 631.59,456.41 631.50,456.20 631.59,455.99 631.80,455.90 632.01,455.99 632.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0336" type="tree" color="46,125,50" fill="1" layer="3" shape="618.10,456.20 618.01,456.41 617.80,456.50 617.59,456.41 617.50,456.20 617.59,455.99 617.80,455.90 618.01,455.99 618.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0337" type="tree" color="46,125,50" fill="1" layer="3" shape="604.10,456.20 604.01,456.41 603.80,456.50 603.59,456.41 603.50,456.20 603.59,455.99 603.80,455.90 604.01,455.99 604.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0338" type="tree" color="46,125,50" fill="1" layer="3" shape="590.10,456.20 590.01,456.41 589.80,456.50 589.59,456.41 589.50,456.20 589.59,455.99 589.80,455.90 590.01,455.99 590.10,456.20">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0118" type="pole" color="90,90,100" fill="1" layer="4" shape="684.25,455.70 684.22,455.78 684.13,455.82 684.05,455.78 684.01,455.70 684.05,455.62 684.13,455.58 684.22,455.62 684.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0119" type="pole" color="90,90,100" fill="1" layer="4" shape="652.25,455.70 652.22,455.78 652.13,455.82 652.05,455.78 652.01,455.70 652.05,455.62 652.13,455.58 652.22,455.62 652.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0120" type="pole" color="90,90,100" fill="1" layer="4" shape="620.25,455.70 620.22,455.78 620.13,455.82 620.05,455.78 620.01,455.70 620.05,455.62 620.13,455.58 620.22,455.62 620.25,455.70">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="tree_0339" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,437.80 694.01,438.01 693.80,438.10 693.59,438.01 693.50,437.80 693.59,437.59 693.80,437.50 694.01,437.59 694.10,437.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0340" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,423.80 694.01,424.01 693.80,424.10 693.59,424.01 693.50,423.80 693.59,423.59 693.80,423.50 694.01,423.59 694.10,423.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0341" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,409.80 694.01,410.01 693.80,410.10 693.59,410.01 693.50,409.80 693.59,409.59 693.80,409.50 694.01,409.59 694.10,409.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0342" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,395.80 694.01,396.01 693.80,396.10 693.59,396.01 693.50,395.80 693.59,395.59 693.80,395.50 694.01,395.59 694.10,395.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0343" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,381.80 694.01,382.01 693.80,382.10 693.59,382.01 693.50,381.80 693.59,381.59 693.80,381.50 694.01,381.59 694.10,381.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0344" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,367.80 694.01,368.01 693.80,368.10 693.59,368.01 693.50,367.80 693.59,367.59 693.80,367.50 694.01,367.59 694.10,367.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0345" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,353.80 694.01,354.01 693.80,354.10 693.59,354.01 693.50,353.80 693.59,353.59 693.80,353.50 694.01,353.59 694.10,353.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0346" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,339.80 694.01,340.01 693.80,340.10 693.59,340.01 693.50,339.80 693.59,339.59 693.80,339.50 694.01,339.59 694.10,339.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="tree_0347" type="tree" color="46,125,50" fill="1" layer="3" shape="694.10,325.80 694.01,326.01 693.80,326.10 693.59,326.01 693.50,325.80 693.59,325.59 693.80,325.50 694.01,325.59 694.10,325.80">
        <param key="z" value="0.00"/>
        <param key="height" value="7.00"/>
    </poly>
    <poly id="pole_0121" type="pole" color="90,90,100" fill="1" layer="4" shape="694.42,434.13 694.38,434.22 694.30,434.25 694.22,434.22 694.18,434.13 694.22,434.05 694.30,434.01 694.38,434.05 694.42,434.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0122" type="pole" color="90,90,100" fill="1" layer="4" shape="694.42,402.13 694.38,402.22 694.30,402.25 694.22,402.22 694.18,402.13 694.22,402.05 694.30,402.01 694.38,402.05 694.42,402.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
    <poly id="pole_0123" type="pole" color="90,90,100" fill="1" layer="4" shape="694.42,370.13 694.38,370.22 694.30,370.25 694.22,370.22 694.18,370.13 694.22,370.05 694.30,370.01 694.38,370.05 694.42,370.13">
        <param key="z" value="0.00"/>
        <param key="height" value="8.00"/>
    </poly>
</additional>
