<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T20:28:38.883920+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_nets/.SYN_Roundabout.tmp-5_rcm7fp/SYN_Roundabout.nod.xml"/>
        <edge-files value="/work/main/sumo_nets/.SYN_Roundabout.tmp-5_rcm7fp/SYN_Roundabout.edg.xml"/>
        <connection-files value="/work/main/sumo_nets/.SYN_Roundabout.tmp-5_rcm7fp/SYN_Roundabout.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/.SYN_Roundabout.tmp-5_rcm7fp/SYN_Roundabout.net.xml"/>
    </output>

    <processing>
        <geometry.avoid-overlap value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.radius value="0.1"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.internal-link-detail value="20"/>
        <junctions.limit-turn-speed value="-1"/>
        <check-lane-foes.all value="true"/>
    </junctions>

    <report>
        <no-warnings value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="20" checkLaneFoesAll="1" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="886.00,885.96,1113.93,1114.00" origBoundary="885.70,885.66,1114.23,1114.30" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="11.18" length="5.17" width="4.00" shape="1025.37,1005.80 1024.62,1006.23 1024.27,1006.47 1023.60,1007.01 1023.30,1007.32 1022.79,1008.01 1022.57,1008.38 1022.01,1009.55"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" speed="11.18" length="5.54" width="4.00" shape="1023.76,1004.32 1023.69,1004.88 1023.48,1005.76 1023.21,1006.62 1022.01,1009.55"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="11.18" length="5.90" width="4.08" shape="1020.48,987.49 1021.18,988.58 1021.73,989.24 1022.05,989.53 1022.75,990.02 1023.12,990.23 1025.01,990.99"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" speed="11.18" length="5.41" width="4.00" shape="1020.48,987.49 1022.05,990.22 1022.45,991.03 1022.77,991.87 1022.90,992.31"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" speed="11.18" length="0.66" width="4.14" shape="1026.80,991.74 1027.40,992.03"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="1023.49,995.09 1023.60,995.69"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="1023.97,1000.97 1023.95,1001.57"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" speed="11.18" length="0.71" width="4.08" shape="995.44,1028.19 995.06,1027.59"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" speed="11.18" length="0.67" width="4.14" shape="1007.79,1026.94 1007.49,1027.54"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="1004.48,1023.58 1003.88,1023.67"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="998.60,1023.95 998.00,1023.92"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="11.18" length="5.16" width="4.00" shape="993.76,1025.26 993.11,1024.14 992.86,1023.80 992.28,1023.16 991.96,1022.88 991.23,1022.41 990.07,1021.85"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" speed="11.18" length="5.53" width="4.00" shape="995.26,1023.69 994.27,1023.50 993.40,1023.24 992.56,1022.92 990.07,1021.85"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" speed="11.18" length="0.67" width="4.08" shape="972.46,992.51 973.06,992.21"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" speed="11.18" length="0.71" width="4.14" shape="972.41,1004.94 971.81,1004.56"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="976.08,1002.00 976.05,1001.40"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="976.33,996.12 976.42,995.52"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" speed="11.18" length="0.70" width="4.08" shape="1005.05,971.89 1005.42,972.49"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" speed="11.18" length="0.68" width="4.14" shape="992.68,972.93 992.99,972.33"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="11.18" length="5.16" width="4.08" shape="1012.15,1020.69 1011.05,1021.38 1010.38,1021.92 1010.08,1022.22 1009.58,1022.92 1009.37,1023.29 1009.00,1024.07 1008.84,1024.47"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" speed="11.18" length="5.42" width="4.00" shape="1012.15,1020.69 1010.18,1021.79 1008.98,1022.41 1008.14,1022.76 1007.28,1023.03"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="995.94,976.35 996.54,976.26"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="1001.82,976.07 1002.42,976.11"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="11.18" length="5.16" width="4.00" shape="975.53,991.16 976.33,990.83 976.71,990.63 977.44,990.19 977.77,989.91 978.36,989.29 978.62,988.95 979.31,987.85"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" speed="11.18" length="5.53" width="4.00" shape="976.94,992.82 977.23,991.85 977.58,991.02 977.99,990.21 979.31,987.85"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="11.18" length="5.91" width="4.08" shape="978.15,1009.93 977.59,1008.77 977.12,1008.04 976.84,1007.72 976.20,1007.14 975.86,1006.89 974.08,1005.89"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" speed="11.18" length="5.41" width="4.00" shape="978.15,1009.93 976.92,1007.02 976.62,1006.17 976.40,1005.29 976.33,1004.85"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="11.18" length="5.17" width="4.00" shape="1006.68,974.84 1007.31,975.97 1007.55,976.33 1008.11,976.98 1008.43,977.26 1008.78,977.51 1009.52,977.95 1010.30,978.33"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" speed="11.18" length="5.52" width="4.00" shape="1005.15,976.40 1005.70,976.50 1006.57,976.74 1007.42,977.05 1010.30,978.33"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="11.18" length="5.91" width="4.08" shape="988.20,979.11 989.30,978.44 989.99,977.91 990.29,977.60 990.81,976.92 991.03,976.55 991.86,974.69"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" speed="11.18" length="5.43" width="4.00" shape="988.20,979.11 990.99,977.61 991.82,977.25 992.68,976.96 993.12,976.85"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" speed="11.18" length="0.72" width="4.08" shape="1028.27,1004.07 1027.67,1004.46"/>
    </edge>

    <edge id="30000" from="n8" to="n9" priority="2" spreadType="center" shape="1113.93,995.04 1039.35,1000.25 1037.39,1000.42 1035.93,1000.62 1034.48,1000.91 1033.54,1001.19 1032.62,1001.53 1031.72,1001.93 1030.43,1002.63 1029.60,1003.16 1027.97,1004.27">
        <lane id="30000_0" index="0" speed="11.18" length="86.39" width="4.14" shape="1113.63,995.06 1039.35,1000.25 1037.39,1000.42 1035.93,1000.62 1034.48,1000.91 1033.54,1001.19 1032.62,1001.53 1031.72,1001.93 1030.43,1002.63 1029.60,1003.16 1028.27,1004.07">
            <param key="lanelet" value="30000"/>
        </lane>
        <param key="lanelets" value="30000"/>
    </edge>
    <edge id="30001" from="n9" to="n0" priority="1" spreadType="center" shape="1027.97,1004.27 1026.88,1004.97 1025.37,1005.80">
        <lane id="30001_0" index="0" speed="11.18" length="1.92" width="4.08" shape="1027.67,1004.46 1026.88,1004.97 1026.02,1005.44">
            <param key="lanelet" value="30001"/>
        </lane>
        <param key="lanelets" value="30001"/>
    </edge>
    <edge id="30002" from="n1" to="n10" priority="2" spreadType="center" shape="1024.31,990.73 1025.92,991.34 1027.10,991.88">
        <lane id="30002_0" index="0" speed="11.18" length="1.95" width="4.08" shape="1025.01,990.99 1025.92,991.34 1026.80,991.74">
            <param key="lanelet" value="30002"/>
        </lane>
        <param key="lanelets" value="30002"/>
    </edge>
    <edge id="30003" from="n10" to="n11" priority="2" spreadType="center" shape="1027.10,991.88 1028.86,992.75 1029.76,993.16 1031.14,993.68 1032.08,993.95 1033.05,994.15 1034.02,994.30 1035.49,994.39 1036.96,994.38 1038.93,994.27 1113.51,989.06">
        <lane id="30003_0" index="0" speed="11.18" length="86.42" width="4.14" shape="1027.40,992.03 1028.86,992.75 1029.76,993.16 1031.14,993.68 1032.08,993.95 1033.05,994.15 1034.02,994.30 1035.49,994.39 1036.96,994.38 1038.93,994.27 1113.21,989.08">
            <param key="lanelet" value="30003"/>
        </lane>
        <param key="lanelets" value="30003"/>
    </edge>
    <edge id="30004" from="n1" to="n12" priority="2" spreadType="center" shape="1022.90,992.31 1023.22,993.62 1023.55,995.39">
        <lane id="30004_0" index="0" speed="11.18" length="2.72" width="4.00" shape="1022.93,992.43 1023.22,993.62 1023.49,995.09">
            <param key="lanelet" value="30004"/>
        </lane>
        <param key="lanelets" value="30004"/>
    </edge>
    <edge id="30005" from="n12" to="n13" priority="2" spreadType="center" shape="1023.55,995.39 1023.77,996.74 1023.88,997.64 1023.95,998.54 1024.00,999.91 1023.96,1001.27">
        <lane id="30005_0" index="0" speed="11.18" length="5.30" width="4.00" shape="1023.60,995.69 1023.77,996.74 1023.88,997.64 1023.95,998.54 1024.00,999.91 1023.97,1000.97">
            <param key="lanelet" value="30005"/>
        </lane>
        <param key="lanelets" value="30005"/>
    </edge>
    <edge id="30006" from="n13" to="n0" priority="3" spreadType="center" shape="1023.96,1001.27 1023.86,1003.53 1023.75,1004.43">
        <lane id="30006_0" index="0" speed="11.18" length="2.75" width="4.00" shape="1023.95,1001.57 1023.86,1003.53 1023.76,1004.32">
            <param key="lanelet" value="30006"/>
        </lane>
        <param key="lanelets" value="30006"/>
    </edge>
    <edge id="30007" from="n0" to="n3" priority="2" spreadType="center" shape="1022.01,1009.55 1021.43,1010.80 1020.78,1012.01 1020.30,1012.79 1019.54,1013.94 1018.71,1015.03 1018.12,1015.73 1016.86,1017.07 1016.20,1017.70 1015.16,1018.60 1014.44,1019.17 1013.32,1019.96 1012.15,1020.69">
        <lane id="30007_0" index="0" speed="11.18" length="15.13" width="4.00" shape="1022.01,1009.55 1021.43,1010.80 1020.78,1012.01 1020.30,1012.79 1019.54,1013.94 1018.71,1015.03 1018.12,1015.73 1016.86,1017.07 1016.20,1017.70 1015.16,1018.60 1014.44,1019.17 1013.32,1019.96 1012.15,1020.69">
            <param key="lanelet" value="30007"/>
        </lane>
        <param key="lanelets" value="30007"/>
    </edge>
    <edge id="30008" from="n14" to="n15" priority="2" spreadType="center" shape="1002.97,1114.00 999.06,1039.34 998.92,1037.37 998.76,1035.91 998.48,1034.46 998.22,1033.51 997.90,1032.58 997.52,1031.68 996.84,1030.37 996.33,1029.53 995.24,1027.89">
        <lane id="30008_0" index="0" speed="11.18" length="86.40" width="4.14" shape="1002.95,1113.70 999.06,1039.34 998.92,1037.37 998.76,1035.91 998.48,1034.46 998.22,1033.51 997.90,1032.58 997.52,1031.68 996.84,1030.37 996.33,1029.53 995.44,1028.19">
            <param key="lanelet" value="30008"/>
        </lane>
        <param key="lanelets" value="30008"/>
    </edge>
    <edge id="30009" from="n15" to="n2" priority="1" spreadType="center" shape="995.24,1027.89 994.57,1026.78 993.76,1025.26">
        <lane id="30009_0" index="0" speed="11.18" length="1.92" width="4.08" shape="995.06,1027.59 994.57,1026.78 994.11,1025.92">
            <param key="lanelet" value="30009"/>
        </lane>
        <param key="lanelets" value="30009"/>
    </edge>
    <edge id="30010" from="n3" to="n16" priority="2" spreadType="center" shape="1008.84,1024.47 1008.20,1026.07 1007.65,1027.24">
        <lane id="30010_0" index="0" speed="11.18" length="1.94" width="4.08" shape="1008.56,1025.16 1008.20,1026.07 1007.79,1026.94">
            <param key="lanelet" value="30010"/>
        </lane>
        <param key="lanelets" value="30010"/>
    </edge>
    <edge id="30011" from="n16" to="n17" priority="2" spreadType="center" shape="1007.65,1027.24 1006.74,1028.98 1006.32,1029.87 1005.77,1031.24 1005.49,1032.18 1005.36,1032.66 1005.11,1034.11 1004.99,1035.58 1004.97,1037.06 1005.04,1039.02 1008.96,1113.69">
        <lane id="30011_0" index="0" speed="11.18" length="86.42" width="4.14" shape="1007.49,1027.54 1006.74,1028.98 1006.32,1029.87 1005.77,1031.24 1005.49,1032.18 1005.36,1032.66 1005.11,1034.11 1004.99,1035.58 1004.97,1037.06 1005.04,1039.02 1008.94,1113.39">
            <param key="lanelet" value="30011"/>
        </lane>
        <param key="lanelets" value="30011"/>
    </edge>
    <edge id="30012" from="n3" to="n18" priority="2" spreadType="center" shape="1007.28,1023.03 1005.96,1023.33 1004.18,1023.63">
        <lane id="30012_0" index="0" speed="11.18" length="2.75" width="4.00" shape="1007.17,1023.05 1005.96,1023.33 1004.48,1023.58">
            <param key="lanelet" value="30012"/>
        </lane>
        <param key="lanelets" value="30012"/>
    </edge>
    <edge id="30013" from="n18" to="n19" priority="2" spreadType="center" shape="1004.18,1023.63 1002.83,1023.83 1001.48,1023.95 1000.57,1023.99 999.66,1023.99 998.30,1023.94">
        <lane id="30013_0" index="0" speed="11.18" length="5.30" width="4.00" shape="1003.88,1023.67 1002.83,1023.83 1001.48,1023.95 1000.57,1023.99 999.66,1023.99 998.60,1023.95">
            <param key="lanelet" value="30013"/>
        </lane>
        <param key="lanelets" value="30013"/>
    </edge>
    <edge id="30014" from="n19" to="n2" priority="3" spreadType="center" shape="998.30,1023.94 996.50,1023.82 995.15,1023.68">
        <lane id="30014_0" index="0" speed="11.18" length="2.75" width="4.00" shape="998.00,1023.92 996.50,1023.82 995.26,1023.69">
            <param key="lanelet" value="30014"/>
        </lane>
        <param key="lanelets" value="30014"/>
    </edge>
    <edge id="30015" from="n2" to="n5" priority="2" spreadType="center" shape="990.07,1021.85 988.85,1021.25 988.06,1020.81 986.52,1019.85 985.78,1019.33 984.71,1018.49 983.03,1016.97 981.51,1015.29 980.67,1014.22 980.15,1013.48 979.19,1011.94 978.75,1011.15 978.15,1009.93">
        <lane id="30015_0" index="0" speed="11.18" length="17.22" width="4.00" shape="990.07,1021.85 988.85,1021.25 988.06,1020.81 986.52,1019.85 985.78,1019.33 984.71,1018.49 983.03,1016.97 981.51,1015.29 980.67,1014.22 980.15,1013.48 979.19,1011.94 978.75,1011.15 978.15,1009.93">
            <param key="lanelet" value="30015"/>
        </lane>
        <param key="lanelets" value="30015"/>
    </edge>
    <edge id="30016" from="n20" to="n21" priority="2" spreadType="center" shape="886.31,991.04 960.98,994.96 962.94,995.03 964.42,995.01 965.89,994.89 967.34,994.64 967.82,994.51 968.76,994.23 970.12,993.67 971.02,993.26 972.76,992.35">
        <lane id="30016_0" index="0" speed="11.18" length="86.42" width="4.14" shape="886.61,991.06 960.98,994.96 962.94,995.03 964.42,995.01 965.89,994.89 967.34,994.64 967.82,994.51 968.76,994.23 970.12,993.67 971.02,993.26 972.46,992.51">
            <param key="lanelet" value="30016"/>
        </lane>
        <param key="lanelets" value="30016"/>
    </edge>
    <edge id="30017" from="n21" to="n4" priority="1" spreadType="center" shape="972.76,992.35 973.93,991.80 975.53,991.16">
        <lane id="30017_0" index="0" speed="11.18" length="1.93" width="4.08" shape="973.06,992.21 973.93,991.80 974.83,991.44">
            <param key="lanelet" value="30017"/>
        </lane>
        <param key="lanelets" value="30017"/>
    </edge>
    <edge id="30018" from="n5" to="n22" priority="2" spreadType="center" shape="974.74,1006.24 973.22,1005.43 972.11,1004.76">
        <lane id="30018_0" index="0" speed="11.18" length="1.92" width="4.08" shape="974.08,1005.89 973.22,1005.43 972.41,1004.94">
            <param key="lanelet" value="30018"/>
        </lane>
        <param key="lanelets" value="30018"/>
    </edge>
    <edge id="30019" from="n22" to="n23" priority="2" spreadType="center" shape="972.11,1004.76 970.47,1003.67 969.63,1003.16 968.32,1002.48 967.42,1002.10 966.49,1001.78 965.54,1001.51 964.09,1001.24 962.63,1001.07 960.66,1000.94 886.00,997.03">
        <lane id="30019_0" index="0" speed="11.18" length="86.40" width="4.14" shape="971.81,1004.56 970.47,1003.67 969.63,1003.16 968.32,1002.48 967.42,1002.10 966.49,1001.78 965.54,1001.51 964.09,1001.24 962.63,1001.07 960.66,1000.94 886.30,997.05">
            <param key="lanelet" value="30019"/>
        </lane>
        <param key="lanelets" value="30019"/>
    </edge>
    <edge id="30020" from="n5" to="n24" priority="2" spreadType="center" shape="976.33,1004.85 976.18,1003.50 976.06,1001.70">
        <lane id="30020_0" index="0" speed="11.18" length="2.75" width="4.00" shape="976.32,1004.74 976.18,1003.50 976.08,1002.00">
            <param key="lanelet" value="30020"/>
        </lane>
        <param key="lanelets" value="30020"/>
    </edge>
    <edge id="30021" from="n24" to="n25" priority="2" spreadType="center" shape="976.06,1001.70 976.01,1000.34 976.01,999.43 976.05,998.52 976.17,997.17 976.37,995.82">
        <lane id="30021_0" index="0" speed="11.18" length="5.30" width="4.00" shape="976.05,1001.40 976.01,1000.34 976.01,999.43 976.05,998.52 976.17,997.17 976.33,996.12">
            <param key="lanelet" value="30021"/>
        </lane>
        <param key="lanelets" value="30021"/>
    </edge>
    <edge id="30022" from="n25" to="n4" priority="3" spreadType="center" shape="976.37,995.82 976.67,994.04 976.96,992.72">
        <lane id="30022_0" index="0" speed="11.18" length="2.75" width="4.00" shape="976.42,995.52 976.67,994.04 976.94,992.82">
            <param key="lanelet" value="30022"/>
        </lane>
        <param key="lanelets" value="30022"/>
    </edge>
    <edge id="30023" from="n4" to="n7" priority="2" spreadType="center" shape="979.31,987.85 980.02,986.70 980.80,985.60 981.65,984.54 982.24,983.86 983.17,982.89 984.16,981.97 984.85,981.39 985.92,980.56 987.04,979.80 988.20,979.11">
        <lane id="30023_0" index="0" speed="11.18" length="12.61" width="4.00" shape="979.31,987.85 980.02,986.70 980.80,985.60 981.65,984.54 982.24,983.86 983.17,982.89 984.16,981.97 984.85,981.39 985.92,980.56 987.04,979.80 988.20,979.11">
            <param key="lanelet" value="30023"/>
        </lane>
        <param key="lanelets" value="30023"/>
    </edge>
    <edge id="30024" from="n26" to="n27" priority="2" spreadType="center" shape="999.02,885.96 1001.63,960.68 1001.72,962.64 1001.87,964.11 1002.11,965.56 1002.36,966.51 1002.66,967.45 1003.03,968.36 1003.69,969.68 1004.18,970.53 1005.24,972.19">
        <lane id="30024_0" index="0" speed="11.18" length="86.40" width="4.14" shape="999.03,886.26 1001.63,960.68 1001.72,962.64 1001.87,964.11 1002.11,965.56 1002.36,966.51 1002.66,967.45 1003.03,968.36 1003.69,969.68 1004.18,970.53 1005.05,971.89">
            <param key="lanelet" value="30024"/>
        </lane>
        <param key="lanelets" value="30024"/>
    </edge>
    <edge id="30025" from="n27" to="n6" priority="1" spreadType="center" shape="1005.24,972.19 1005.90,973.30 1006.68,974.84">
        <lane id="30025_0" index="0" speed="11.18" length="1.93" width="4.08" shape="1005.42,972.49 1005.90,973.30 1006.34,974.18">
            <param key="lanelet" value="30025"/>
        </lane>
        <param key="lanelets" value="30025"/>
    </edge>
    <edge id="30026" from="n7" to="n28" priority="2" spreadType="center" shape="991.57,975.38 992.25,973.79 992.83,972.63">
        <lane id="30026_0" index="0" speed="11.18" length="1.94" width="4.08" shape="991.86,974.69 992.25,973.79 992.68,972.93">
            <param key="lanelet" value="30026"/>
        </lane>
        <param key="lanelets" value="30026"/>
    </edge>
    <edge id="30027" from="n28" to="n29" priority="2" spreadType="center" shape="992.83,972.63 993.77,970.90 994.20,970.02 994.77,968.66 995.07,967.72 995.31,966.77 995.49,965.80 995.63,964.33 995.68,962.86 995.64,960.89 993.02,886.17">
        <lane id="30027_0" index="0" speed="11.18" length="86.42" width="4.14" shape="992.99,972.33 993.77,970.90 994.20,970.02 994.77,968.66 995.07,967.72 995.31,966.77 995.49,965.80 995.63,964.33 995.68,962.86 995.64,960.89 993.03,886.47">
            <param key="lanelet" value="30027"/>
        </lane>
        <param key="lanelets" value="30027"/>
    </edge>
    <edge id="30028" from="n7" to="n30" priority="2" spreadType="center" shape="993.12,976.85 994.45,976.57 996.24,976.30">
        <lane id="30028_0" index="0" speed="11.18" length="2.77" width="4.00" shape="993.22,976.83 994.45,976.57 995.94,976.35">
            <param key="lanelet" value="30028"/>
        </lane>
        <param key="lanelets" value="30028"/>
    </edge>
    <edge id="30029" from="n30" to="n31" priority="2" spreadType="center" shape="996.24,976.30 997.59,976.13 998.95,976.03 999.85,976.00 1000.76,976.02 1002.12,976.09">
        <lane id="30029_0" index="0" speed="11.18" length="5.29" width="4.00" shape="996.54,976.26 997.59,976.13 998.95,976.03 999.85,976.00 1000.76,976.02 1001.82,976.07">
            <param key="lanelet" value="30029"/>
        </lane>
        <param key="lanelets" value="30029"/>
    </edge>
    <edge id="30030" from="n31" to="n6" priority="3" spreadType="center" shape="1002.12,976.09 1003.92,976.23 1005.26,976.42">
        <lane id="30030_0" index="0" speed="11.18" length="2.75" width="4.00" shape="1002.42,976.11 1003.92,976.23 1005.15,976.40">
            <param key="lanelet" value="30030"/>
        </lane>
        <param key="lanelets" value="30030"/>
    </edge>
    <edge id="30031" from="n6" to="n1" priority="2" spreadType="center" shape="1010.30,978.33 1011.54,978.96 1012.73,979.66 1013.51,980.17 1014.64,980.98 1015.71,981.86 1016.40,982.48 1017.39,983.46 1018.31,984.49 1018.90,985.21 1019.72,986.32 1020.48,987.49">
        <lane id="30031_0" index="0" speed="11.18" length="13.89" width="4.00" shape="1010.30,978.33 1011.54,978.96 1012.73,979.66 1013.51,980.17 1014.64,980.98 1015.71,981.86 1016.40,982.48 1017.39,983.46 1018.31,984.49 1018.90,985.21 1019.72,986.32 1020.48,987.49">
            <param key="lanelet" value="30031"/>
        </lane>
        <param key="lanelets" value="30031"/>
    </edge>

    <junction id="n0" type="priority" x="1023.28" y="1007.18" incLanes="30001_0 30006_0" intLanes=":n0_0_0 :n0_1_0" shape="1020.19,1008.72 1021.78,1004.07 1023.87,1004.33 1025.72,1004.79 1026.87,1007.27 1023.83,1010.38" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="1022.05" y="989.66" incLanes="30031_0" intLanes=":n1_0_0 :n1_1_0" shape="1018.80,988.58 1022.16,986.40 1025.58,989.07 1024.80,991.68 1023.04,992.40 1021.00,992.94" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="1027.10" y="991.88" incLanes="30002_0" intLanes=":n10_0_0" shape="1026.80,991.58 1027.40,991.58 1027.40,992.18 1026.80,992.18" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n11" type="dead_end" x="1113.51" y="989.06" incLanes="30003_0" intLanes="" shape="1113.21,988.76 1113.81,988.76 1113.81,989.36 1113.21,989.36" customShape="1"/>
    <junction id="n12" type="priority" x="1023.55" y="995.39" incLanes="30004_0" intLanes=":n12_0_0" shape="1023.25,995.09 1023.85,995.09 1023.85,995.69 1023.25,995.69" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n13" type="priority" x="1023.96" y="1001.27" incLanes="30005_0" intLanes=":n13_0_0" shape="1023.66,1000.97 1024.26,1000.97 1024.26,1001.57 1023.66,1001.57" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n14" type="dead_end" x="1002.97" y="1114.00" incLanes="" intLanes="" shape="1002.67,1113.70 1003.27,1113.70 1003.27,1114.30 1002.67,1114.30" customShape="1"/>
    <junction id="n15" type="priority" x="995.24" y="1027.89" incLanes="30008_0" intLanes=":n15_0_0" shape="994.94,1027.59 995.54,1027.59 995.54,1028.19 994.94,1028.19" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n16" type="priority" x="1007.65" y="1027.24" incLanes="30010_0" intLanes=":n16_0_0" shape="1007.35,1026.94 1007.95,1026.94 1007.95,1027.54 1007.35,1027.54" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n17" type="dead_end" x="1008.96" y="1113.69" incLanes="30011_0" intLanes="" shape="1008.66,1113.39 1009.26,1113.39 1009.26,1113.99 1008.66,1113.99" customShape="1"/>
    <junction id="n18" type="priority" x="1004.18" y="1023.63" incLanes="30012_0" intLanes=":n18_0_0" shape="1003.88,1023.33 1004.48,1023.33 1004.48,1023.93 1003.88,1023.93" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n19" type="priority" x="998.30" y="1023.94" incLanes="30013_0" intLanes=":n19_0_0" shape="998.00,1023.64 998.60,1023.64 998.60,1024.24 998.00,1024.24" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="992.42" y="1023.14" incLanes="30009_0 30014_0" intLanes=":n2_0_0 :n2_1_0" shape="989.20,1023.65 990.94,1020.05 995.54,1021.71 995.25,1023.79 994.76,1025.64 992.27,1026.73" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n20" type="dead_end" x="886.31" y="991.04" incLanes="" intLanes="" shape="886.01,990.74 886.61,990.74 886.61,991.34 886.01,991.34" customShape="1"/>
    <junction id="n21" type="priority" x="972.76" y="992.35" incLanes="30016_0" intLanes=":n21_0_0" shape="972.46,992.05 973.06,992.05 973.06,992.65 972.46,992.65" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n22" type="priority" x="972.11" y="1004.76" incLanes="30018_0" intLanes=":n22_0_0" shape="971.81,1004.46 972.41,1004.46 972.41,1005.06 971.81,1005.06" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n23" type="dead_end" x="886.00" y="997.03" incLanes="30019_0" intLanes="" shape="885.70,996.73 886.30,996.73 886.30,997.33 885.70,997.33" customShape="1"/>
    <junction id="n24" type="priority" x="976.06" y="1001.70" incLanes="30020_0" intLanes=":n24_0_0" shape="975.76,1001.40 976.36,1001.40 976.36,1002.00 975.76,1002.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n25" type="priority" x="976.37" y="995.82" incLanes="30021_0" intLanes=":n25_0_0" shape="976.07,995.52 976.67,995.52 976.67,996.12 976.07,996.12" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n26" type="dead_end" x="999.02" y="885.96" incLanes="" intLanes="" shape="998.72,885.66 999.32,885.66 999.32,886.26 998.72,886.26" customShape="1"/>
    <junction id="n27" type="priority" x="1005.24" y="972.19" incLanes="30024_0" intLanes=":n27_0_0" shape="1004.94,971.89 1005.54,971.89 1005.54,972.49 1004.94,972.49" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n28" type="priority" x="992.83" y="972.63" incLanes="30026_0" intLanes=":n28_0_0" shape="992.53,972.33 993.13,972.33 993.13,972.93 992.53,972.93" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n29" type="dead_end" x="993.02" y="886.17" incLanes="30027_0" intLanes="" shape="992.72,885.87 993.32,885.87 993.32,886.47 992.72,886.47" customShape="1"/>
    <junction id="n3" type="priority" x="1009.95" y="1022.22" incLanes="30007_0" intLanes=":n3_0_0 :n3_1_0" shape="1006.69,1021.12 1011.10,1018.99 1013.20,1022.39 1010.48,1025.78 1007.88,1024.94 1007.20,1023.16" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="996.24" y="976.30" incLanes="30028_0" intLanes=":n30_0_0" shape="995.94,976.00 996.54,976.00 996.54,976.60 995.94,976.60" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n31" type="priority" x="1002.12" y="976.09" incLanes="30029_0" intLanes=":n31_0_0" shape="1001.82,975.79 1002.42,975.79 1002.42,976.39 1001.82,976.39" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="977.78" y="990.05" incLanes="30017_0 30022_0" intLanes=":n4_0_0 :n4_1_0" shape="974.22,989.52 977.60,986.80 981.02,988.90 978.88,993.31 976.84,992.80 975.05,992.12" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="976.86" y="1007.58" incLanes="30015_0" intLanes=":n5_0_0 :n5_1_0" shape="973.27,1007.73 974.37,1005.23 976.21,1004.75 978.30,1004.46 979.95,1009.06 976.35,1010.80" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="1007.98" y="976.99" incLanes="30025_0 30030_0" intLanes=":n6_0_0 :n6_1_0" shape="1004.84,978.38 1005.17,976.29 1005.68,974.46 1008.20,973.39 1011.20,976.54 1009.40,980.12" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n7" type="priority" x="990.43" y="977.61" incLanes="30023_0" intLanes=":n7_0_0 :n7_1_0" shape="987.19,977.39 989.96,974.04 992.56,974.93 993.19,976.71 993.68,978.77 989.21,980.83" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n8" type="dead_end" x="1113.93" y="995.04" incLanes="" intLanes="" shape="1113.63,994.74 1114.23,994.74 1114.23,995.34 1113.63,995.34" customShape="1"/>
    <junction id="n9" type="priority" x="1027.97" y="1004.27" incLanes="30000_0" intLanes=":n9_0_0" shape="1027.67,1003.97 1028.27,1003.97 1028.27,1004.57 1027.67,1004.57" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="30000" to="30001" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="30001" to="30007" fromLane="0" toLane="0" shape="1025.37,1005.80 1024.62,1006.23 1024.27,1006.47 1023.60,1007.01 1023.30,1007.32 1022.79,1008.01 1022.57,1008.38 1022.01,1009.55" via=":n0_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="30002" to="30003" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="30004" to="30005" fromLane="0" toLane="0" via=":n12_0_0" dir="s" state="M"/>
    <connection from="30005" to="30006" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="30006" to="30007" fromLane="0" toLane="0" shape="1023.75,1004.43 1023.69,1004.88 1023.48,1005.76 1023.21,1006.62 1022.01,1009.55" via=":n0_1_0" dir="s" state="M"/>
    <connection from="30007" to="30010" fromLane="0" toLane="0" shape="1012.15,1020.69 1011.05,1021.38 1010.38,1021.92 1010.08,1022.22 1009.58,1022.92 1009.37,1023.29 1009.00,1024.07 1008.84,1024.47" via=":n3_0_0" dir="R" state="M"/>
    <connection from="30007" to="30012" fromLane="0" toLane="0" shape="1012.15,1020.69 1010.18,1021.79 1008.98,1022.41 1008.14,1022.76 1007.28,1023.03" via=":n3_1_0" dir="s" state="M"/>
    <connection from="30008" to="30009" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="30009" to="30015" fromLane="0" toLane="0" shape="993.76,1025.26 993.11,1024.14 992.86,1023.80 992.28,1023.16 991.96,1022.88 991.23,1022.41 990.07,1021.85" via=":n2_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="30010" to="30011" fromLane="0" toLane="0" via=":n16_0_0" dir="s" state="M"/>
    <connection from="30012" to="30013" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="30013" to="30014" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="30014" to="30015" fromLane="0" toLane="0" shape="995.15,1023.68 994.27,1023.50 993.40,1023.24 992.56,1022.92 990.07,1021.85" via=":n2_1_0" dir="s" state="M"/>
    <connection from="30015" to="30018" fromLane="0" toLane="0" shape="978.15,1009.93 977.59,1008.77 977.12,1008.04 976.84,1007.72 976.20,1007.14 975.86,1006.89 974.74,1006.24" via=":n5_0_0" dir="R" state="M"/>
    <connection from="30015" to="30020" fromLane="0" toLane="0" shape="978.15,1009.93 976.92,1007.02 976.62,1006.17 976.40,1005.29 976.33,1004.85" via=":n5_1_0" dir="s" state="M"/>
    <connection from="30016" to="30017" fromLane="0" toLane="0" via=":n21_0_0" dir="s" state="M"/>
    <connection from="30017" to="30023" fromLane="0" toLane="0" shape="975.53,991.16 976.33,990.83 976.71,990.63 977.44,990.19 977.77,989.91 978.36,989.29 978.62,988.95 979.31,987.85" via=":n4_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="30018" to="30019" fromLane="0" toLane="0" via=":n22_0_0" dir="s" state="M"/>
    <connection from="30020" to="30021" fromLane="0" toLane="0" via=":n24_0_0" dir="s" state="M"/>
    <connection from="30021" to="30022" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="30022" to="30023" fromLane="0" toLane="0" shape="976.96,992.72 977.23,991.85 977.58,991.02 977.99,990.21 979.31,987.85" via=":n4_1_0" dir="s" state="M"/>
    <connection from="30023" to="30026" fromLane="0" toLane="0" shape="988.20,979.11 989.30,978.44 989.99,977.91 990.29,977.60 990.81,976.92 991.03,976.55 991.57,975.38" via=":n7_0_0" dir="R" state="M"/>
    <connection from="30023" to="30028" fromLane="0" toLane="0" shape="988.20,979.11 990.99,977.61 991.82,977.25 992.68,976.96 993.12,976.85" via=":n7_1_0" dir="s" state="M"/>
    <connection from="30024" to="30025" fromLane="0" toLane="0" via=":n27_0_0" dir="s" state="M"/>
    <connection from="30025" to="30031" fromLane="0" toLane="0" shape="1006.68,974.84 1007.31,975.97 1007.55,976.33 1008.11,976.98 1008.43,977.26 1008.78,977.51 1009.52,977.95 1010.30,978.33" via=":n6_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="30026" to="30027" fromLane="0" toLane="0" via=":n28_0_0" dir="s" state="M"/>
    <connection from="30028" to="30029" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="M"/>
    <connection from="30029" to="30030" fromLane="0" toLane="0" via=":n31_0_0" dir="s" state="M"/>
    <connection from="30030" to="30031" fromLane="0" toLane="0" shape="1005.26,976.42 1005.70,976.50 1006.57,976.74 1007.42,977.05 1010.30,978.33" via=":n6_1_0" dir="s" state="M"/>
    <connection from="30031" to="30002" fromLane="0" toLane="0" shape="1020.48,987.49 1021.18,988.58 1021.73,989.24 1022.05,989.53 1022.75,990.02 1023.12,990.23 1024.31,990.73" via=":n1_0_0" dir="R" state="M"/>
    <connection from="30031" to="30004" fromLane="0" toLane="0" shape="1020.48,987.49 1022.05,990.22 1022.45,991.03 1022.77,991.87 1022.90,992.31" via=":n1_1_0" dir="s" state="M"/>

    <connection from=":n0_0" to="30007" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1" to="30007" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="30002" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n1_1" to="30004" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_0" to="30003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_0" to="30005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_0" to="30006" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_0" to="30009" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_0" to="30011" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_0" to="30013" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_0" to="30014" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="30015" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1" to="30015" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_0" to="30017" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_0" to="30019" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_0" to="30021" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_0" to="30022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n27_0" to="30025" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n28_0" to="30027" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="30010" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n3_1" to="30012" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_0" to="30029" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_0" to="30030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="30023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1" to="30023" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="30018" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n5_1" to="30020" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="30031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="30031" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="30026" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n7_1" to="30028" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_0" to="30001" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="n0 n1 n12 n13 n18 n19 n2 n24 n25 n3 n30 n31 n4 n5 n6 n7" edges="30004 30005 30006 30007 30012 30013 30014 30015 30020 30021 30022 30023 30028 30029 30030 30031"/>

</net>
