<?xml version='1.0' encoding='UTF-8'?>
<net xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" version="1.20" junctionCornerDetail="5" junctionLinkDetail="20" checkLaneFoesAll="1" avoidOverlap="0" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="886.00,885.96,1113.93,1114.00" origBoundary="885.70,885.66,1114.23,1114.30" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="11.18" length="5.09" width="3.80" shape="1025.35,1005.76 1024.36,1006.65 1023.28,1007.76 1022.57,1008.61 1021.93,1009.51"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" speed="11.18" length="5.73" width="3.80" shape="1023.67,1004.07 1023.24,1006.00 1022.84,1007.35 1022.42,1008.45 1021.93,1009.51"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="11.18" length="5.68" width="3.92" shape="1020.40,987.54 1021.32,988.50 1022.32,989.36 1023.37,990.17 1024.86,991.00"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" speed="11.18" length="5.36" width="3.82" shape="1020.40,987.54 1021.04,988.52 1021.60,989.54 1022.27,991.03 1022.78,992.33"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" speed="11.18" length="0.65" width="3.97" shape="1026.80,991.75 1027.40,992.01"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" speed="11.18" length="0.61" width="3.83" shape="1023.42,995.09 1023.52,995.69"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" speed="11.18" length="0.60" width="3.81" shape="1023.89,1000.97 1023.87,1001.57"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" speed="11.18" length="0.70" width="3.92" shape="995.41,1028.19 995.05,1027.59"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" speed="11.18" length="0.66" width="3.97" shape="1007.79,1026.94 1007.51,1027.54"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" speed="11.18" length="0.61" width="3.83" shape="1004.48,1023.50 1003.88,1023.60"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" speed="11.18" length="0.60" width="3.82" shape="998.60,1023.88 998.00,1023.85"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="11.18" length="5.08" width="3.80" shape="993.80,1025.24 992.93,1024.24 991.83,1023.15 991.00,1022.42 990.11,1021.77"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" speed="11.18" length="5.73" width="3.80" shape="995.52,1023.61 993.84,1023.22 992.49,1022.81 991.39,1022.38 990.11,1021.77"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" speed="11.18" length="0.66" width="3.91" shape="972.46,992.48 972.50,992.46 972.54,992.44 972.58,992.42 972.61,992.40 972.64,992.39 972.67,992.37 972.70,992.36 972.72,992.35 972.74,992.34 972.77,992.33 972.79,992.32 972.82,992.30 972.84,992.29 972.87,992.28 972.90,992.27 972.94,992.26 972.97,992.24 973.01,992.22 973.06,992.20"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" speed="11.18" length="0.70" width="3.97" shape="972.41,1004.95 972.36,1004.92 972.32,1004.90 972.28,1004.88 972.25,1004.86 972.22,1004.84 972.19,1004.83 972.17,1004.81 972.14,1004.80 972.12,1004.78 972.09,1004.77 972.07,1004.76 972.04,1004.74 972.02,1004.73 971.99,1004.71 971.96,1004.69 971.93,1004.67 971.89,1004.64 971.85,1004.62 971.81,1004.59"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" speed="11.18" length="0.60" width="3.84" shape="976.15,1002.00 976.12,1001.40"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" speed="11.18" length="0.61" width="3.83" shape="976.40,996.12 976.49,995.52"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" speed="11.18" length="0.69" width="3.91" shape="1005.07,971.89 1005.41,972.49"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" speed="11.18" length="0.67" width="3.97" shape="992.68,972.93 992.96,972.33"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="11.18" length="5.69" width="3.92" shape="1012.10,1020.61 1011.29,1021.36 1010.40,1022.34 1009.43,1023.55 1008.56,1025.03"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" speed="11.18" length="5.41" width="3.82" shape="1012.10,1020.61 1010.90,1021.35 1010.06,1021.79 1008.77,1022.35 1007.23,1022.93"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" speed="11.18" length="0.61" width="3.83" shape="995.94,976.42 996.54,976.34"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" speed="11.18" length="0.60" width="3.81" shape="1001.82,976.15 1002.42,976.19"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="11.18" length="5.08" width="3.80" shape="975.55,991.20 976.63,990.44 977.83,989.46 978.64,988.71 979.39,987.90"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" speed="11.18" length="5.74" width="3.80" shape="976.99,993.09 977.55,991.45 978.21,989.94 978.76,988.90 979.39,987.90"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="11.18" length="5.69" width="3.92" shape="978.23,1009.89 977.57,1009.00 976.69,1008.02 975.59,1006.92 974.21,1005.91"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" speed="11.18" length="5.38" width="3.83" shape="978.23,1009.89 977.72,1008.84 977.28,1007.75 976.85,1006.42 976.44,1004.83"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="11.18" length="5.09" width="3.80" shape="1006.63,974.87 1007.49,975.88 1008.57,976.99 1009.38,977.74 1010.26,978.41"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" speed="11.18" length="5.74" width="3.80" shape="1004.88,976.48 1006.81,976.97 1008.14,977.42 1009.21,977.88 1010.26,978.41"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="11.18" length="5.69" width="3.91" shape="988.25,979.19 989.08,978.46 990.13,977.32 990.84,976.47 991.86,974.84"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" speed="11.18" length="5.39" width="3.83" shape="988.25,979.19 989.26,978.58 990.52,977.95 991.60,977.51 993.14,976.96"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" speed="11.18" length="0.70" width="3.92" shape="1028.27,1004.09 1027.67,1004.45"/>
    </edge>

    <edge id="30000" from="n8" to="n9" priority="2" spreadType="center" shape="1113.93,995.03 1054.68,999.18 1039.53,1000.29 1036.78,1000.54 1035.42,1000.77 1034.08,1001.11 1032.77,1001.56 1031.52,1002.14 1030.30,1002.79 1029.13,1003.52 1027.98,1004.28">
        <lane id="30000_0" index="0" speed="11.18" length="86.36" width="3.97" shape="1113.63,995.05 1054.68,999.18 1039.53,1000.29 1036.78,1000.54 1035.42,1000.77 1034.08,1001.11 1032.77,1001.56 1031.52,1002.14 1030.30,1002.79 1029.13,1003.52 1028.27,1004.09">
            <param key="lanelet" value="30000"/>
        </lane>
        <param key="lanelets" value="30000"/>
    </edge>
    <edge id="30001" from="n9" to="n0" priority="1" spreadType="center" shape="1027.98,1004.28 1025.35,1005.76">
        <lane id="30001_0" index="0" speed="11.18" length="2.05" width="3.92" shape="1027.67,1004.45 1025.88,1005.46">
            <param key="lanelet" value="30001"/>
        </lane>
        <param key="lanelets" value="30001"/>
    </edge>
    <edge id="30002" from="n1" to="n10" priority="2" spreadType="center" shape="1024.29,990.78 1027.11,991.87">
        <lane id="30002_0" index="0" speed="11.18" length="2.08" width="3.92" shape="1024.86,991.00 1026.80,991.75">
            <param key="lanelet" value="30002"/>
        </lane>
        <param key="lanelets" value="30002"/>
    </edge>
    <edge id="30003" from="n10" to="n11" priority="2" spreadType="center" shape="1027.11,991.87 1028.35,992.46 1029.62,993.02 1030.91,993.50 1032.23,993.90 1033.59,994.17 1034.96,994.31 1036.34,994.34 1039.10,994.21 1054.26,993.20 1113.51,989.07">
        <lane id="30003_0" index="0" speed="11.18" length="86.39" width="3.97" shape="1027.40,992.01 1028.35,992.46 1029.62,993.02 1030.91,993.50 1032.23,993.90 1033.59,994.17 1034.96,994.31 1036.34,994.34 1039.10,994.21 1054.26,993.20 1113.21,989.09">
            <param key="lanelet" value="30003"/>
        </lane>
        <param key="lanelets" value="30003"/>
    </edge>
    <edge id="30004" from="n1" to="n12" priority="2" spreadType="center" shape="1022.78,992.33 1023.12,993.64 1023.48,995.40">
        <lane id="30004_0" index="0" speed="11.18" length="2.46" width="3.82" shape="1022.87,992.69 1023.12,993.64 1023.42,995.09">
            <param key="lanelet" value="30004"/>
        </lane>
        <param key="lanelets" value="30004"/>
    </edge>
    <edge id="30005" from="n12" to="n13" priority="2" spreadType="center" shape="1023.48,995.40 1023.70,996.88 1023.82,998.28 1023.91,999.87 1023.89,1001.27">
        <lane id="30005_0" index="0" speed="11.18" length="5.30" width="3.83" shape="1023.52,995.69 1023.70,996.88 1023.82,998.28 1023.91,999.87 1023.89,1000.97">
            <param key="lanelet" value="30005"/>
        </lane>
        <param key="lanelets" value="30005"/>
    </edge>
    <edge id="30006" from="n13" to="n0" priority="3" spreadType="center" shape="1023.89,1001.27 1023.82,1002.62 1023.63,1004.41">
        <lane id="30006_0" index="0" speed="11.18" length="2.51" width="3.81" shape="1023.87,1001.57 1023.82,1002.62 1023.67,1004.07">
            <param key="lanelet" value="30006"/>
        </lane>
        <param key="lanelets" value="30006"/>
    </edge>
    <edge id="30007" from="n0" to="n3" priority="2" spreadType="center" shape="1021.93,1009.51 1021.32,1010.81 1020.38,1012.47 1019.31,1014.06 1018.73,1014.82 1018.12,1015.56 1016.65,1017.13 1015.22,1018.41 1014.48,1019.01 1013.51,1019.71 1012.10,1020.61">
        <lane id="30007_0" index="0" speed="11.18" length="15.07" width="3.80" shape="1021.93,1009.51 1021.32,1010.81 1020.38,1012.47 1019.31,1014.06 1018.73,1014.82 1018.12,1015.56 1016.65,1017.13 1015.22,1018.41 1014.48,1019.01 1013.51,1019.71 1012.10,1020.61">
            <param key="lanelet" value="30007"/>
        </lane>
        <param key="lanelets" value="30007"/>
    </edge>
    <edge id="30008" from="n14" to="n15" priority="2" spreadType="center" shape="1002.98,1114.00 999.86,1054.69 999.02,1039.52 998.81,1036.76 998.61,1035.40 998.31,1034.05 997.87,1032.74 997.32,1031.47 996.68,1030.24 995.97,1029.06 995.22,1027.90">
        <lane id="30008_0" index="0" speed="11.18" length="86.38" width="3.97" shape="1002.96,1113.70 999.86,1054.69 999.02,1039.52 998.81,1036.76 998.61,1035.40 998.31,1034.05 997.87,1032.74 997.32,1031.47 996.68,1030.24 995.97,1029.06 995.41,1028.19">
            <param key="lanelet" value="30008"/>
        </lane>
        <param key="lanelets" value="30008"/>
    </edge>
    <edge id="30009" from="n15" to="n2" priority="1" spreadType="center" shape="995.22,1027.90 993.80,1025.24">
        <lane id="30009_0" index="0" speed="11.18" length="2.02" width="3.92" shape="995.05,1027.59 994.10,1025.81">
            <param key="lanelet" value="30009"/>
        </lane>
        <param key="lanelets" value="30009"/>
    </edge>
    <edge id="30010" from="n3" to="n16" priority="2" spreadType="center" shape="1008.80,1024.45 1007.66,1027.25">
        <lane id="30010_0" index="0" speed="11.18" length="2.07" width="3.92" shape="1008.56,1025.03 1007.79,1026.94">
            <param key="lanelet" value="30010"/>
        </lane>
        <param key="lanelets" value="30010"/>
    </edge>
    <edge id="30011" from="n16" to="n17" priority="2" spreadType="center" shape="1007.66,1027.25 1007.04,1028.48 1006.46,1029.73 1005.96,1031.02 1005.54,1032.33 1005.25,1033.68 1005.09,1035.06 1005.02,1036.44 1005.10,1039.20 1005.85,1054.37 1008.95,1113.69">
        <lane id="30011_0" index="0" speed="11.18" length="86.39" width="3.97" shape="1007.51,1027.54 1007.04,1028.48 1006.46,1029.73 1005.96,1031.02 1005.54,1032.33 1005.25,1033.68 1005.09,1035.06 1005.02,1036.44 1005.10,1039.20 1005.85,1054.37 1008.93,1113.39">
            <param key="lanelet" value="30011"/>
        </lane>
        <param key="lanelets" value="30011"/>
    </edge>
    <edge id="30012" from="n3" to="n18" priority="2" spreadType="center" shape="1007.23,1022.93 1005.93,1023.24 1004.17,1023.56">
        <lane id="30012_0" index="0" speed="11.18" length="2.48" width="3.82" shape="1006.91,1023.01 1005.93,1023.24 1004.48,1023.50">
            <param key="lanelet" value="30012"/>
        </lane>
        <param key="lanelets" value="30012"/>
    </edge>
    <edge id="30013" from="n18" to="n19" priority="2" spreadType="center" shape="1004.17,1023.56 1002.78,1023.74 1001.20,1023.86 999.80,1023.91 998.30,1023.87">
        <lane id="30013_0" index="0" speed="11.18" length="5.30" width="3.83" shape="1003.88,1023.60 1002.78,1023.74 1001.20,1023.86 999.80,1023.91 998.60,1023.88">
            <param key="lanelet" value="30013"/>
        </lane>
        <param key="lanelets" value="30013"/>
    </edge>
    <edge id="30014" from="n19" to="n2" priority="3" spreadType="center" shape="998.30,1023.87 996.97,1023.78 995.20,1023.57">
        <lane id="30014_0" index="0" speed="11.18" length="2.49" width="3.82" shape="998.00,1023.85 996.97,1023.78 995.52,1023.61">
            <param key="lanelet" value="30014"/>
        </lane>
        <param key="lanelets" value="30014"/>
    </edge>
    <edge id="30015" from="n2" to="n5" priority="2" spreadType="center" shape="990.11,1021.77 988.41,1020.90 986.34,1019.60 984.82,1018.45 983.01,1016.79 982.27,1016.00 981.55,1015.18 980.40,1013.66 979.10,1011.59 978.23,1009.89">
        <lane id="30015_0" index="0" speed="11.18" length="17.15" width="3.80" shape="990.11,1021.77 988.41,1020.90 986.34,1019.60 984.82,1018.45 983.01,1016.79 982.27,1016.00 981.55,1015.18 980.40,1013.66 979.10,1011.59 978.23,1009.89">
            <param key="lanelet" value="30015"/>
        </lane>
        <param key="lanelets" value="30015"/>
    </edge>
    <edge id="30016" from="n20" to="n21" priority="2" spreadType="center" shape="886.31,991.05 945.63,994.15 960.80,994.90 963.56,994.98 964.94,994.91 966.32,994.75 967.66,994.46 968.98,994.04 970.26,993.53 971.52,992.96 972.75,992.33">
        <lane id="30016_0" index="0" speed="11.18" length="86.39" width="3.97" shape="886.61,991.07 945.63,994.15 960.80,994.90 963.56,994.98 964.94,994.91 966.32,994.75 967.66,994.46 968.98,994.04 970.26,993.53 971.52,992.96 972.46,992.48">
            <param key="lanelet" value="30016"/>
        </lane>
        <param key="lanelets" value="30016"/>
    </edge>
    <edge id="30017" from="n21" to="n4" priority="1" spreadType="center" shape="972.75,992.33 975.55,991.20">
        <lane id="30017_0" index="0" speed="11.18" length="2.05" width="3.91" shape="973.06,992.20 974.96,991.44">
            <param key="lanelet" value="30017"/>
        </lane>
        <param key="lanelets" value="30017"/>
    </edge>
    <edge id="30018" from="n5" to="n22" priority="2" spreadType="center" shape="974.76,1006.20 972.10,1004.78">
        <lane id="30018_0" index="0" speed="11.18" length="2.04" width="3.92" shape="974.21,1005.91 972.41,1004.95">
            <param key="lanelet" value="30018"/>
        </lane>
        <param key="lanelets" value="30018"/>
    </edge>
    <edge id="30019" from="n22" to="n23" priority="2" spreadType="center" shape="972.10,1004.78 970.94,1004.02 969.76,1003.32 968.53,1002.68 967.26,1002.13 965.95,1001.69 964.60,1001.39 963.24,1001.18 960.48,1000.98 943.94,1000.07 886.00,997.02">
        <lane id="30019_0" index="0" speed="11.18" length="86.38" width="3.97" shape="971.81,1004.59 970.94,1004.02 969.76,1003.32 968.53,1002.68 967.26,1002.13 965.95,1001.69 964.60,1001.39 963.24,1001.18 960.48,1000.98 943.94,1000.07 886.30,997.04">
            <param key="lanelet" value="30019"/>
        </lane>
        <param key="lanelets" value="30019"/>
    </edge>
    <edge id="30020" from="n5" to="n24" priority="2" spreadType="center" shape="976.44,1004.83 976.26,1003.49 976.13,1001.70">
        <lane id="30020_0" index="0" speed="11.18" length="2.50" width="3.83" shape="976.39,1004.49 976.26,1003.49 976.15,1002.00">
            <param key="lanelet" value="30020"/>
        </lane>
        <param key="lanelets" value="30020"/>
    </edge>
    <edge id="30021" from="n24" to="n25" priority="2" spreadType="center" shape="976.13,1001.70 976.09,1000.20 976.14,998.80 976.25,997.22 976.44,995.83">
        <lane id="30021_0" index="0" speed="11.18" length="5.30" width="3.84" shape="976.12,1001.40 976.09,1000.20 976.14,998.80 976.25,997.22 976.40,996.12">
            <param key="lanelet" value="30021"/>
        </lane>
        <param key="lanelets" value="30021"/>
    </edge>
    <edge id="30022" from="n25" to="n4" priority="3" spreadType="center" shape="976.44,995.83 976.67,994.52 977.06,992.78">
        <lane id="30022_0" index="0" speed="11.18" length="2.48" width="3.83" shape="976.49,995.52 976.67,994.52 976.99,993.09">
            <param key="lanelet" value="30022"/>
        </lane>
        <param key="lanelets" value="30022"/>
    </edge>
    <edge id="30023" from="n4" to="n7" priority="2" spreadType="center" shape="979.39,987.90 980.13,986.72 981.07,985.43 982.22,984.05 983.18,983.04 984.35,981.95 985.75,980.83 987.05,979.91 988.25,979.19">
        <lane id="30023_0" index="0" speed="11.18" length="12.56" width="3.80" shape="979.39,987.90 980.13,986.72 981.07,985.43 982.22,984.05 983.18,983.04 984.35,981.95 985.75,980.83 987.05,979.91 988.25,979.19">
            <param key="lanelet" value="30023"/>
        </lane>
        <param key="lanelets" value="30023"/>
    </edge>
    <edge id="30024" from="n26" to="n27" priority="2" spreadType="center" shape="999.01,885.96 1001.09,945.32 1001.67,960.50 1001.83,963.26 1002.01,964.63 1002.30,965.97 1002.70,967.30 1003.23,968.57 1003.84,969.81 1004.53,971.01 1005.25,972.18">
        <lane id="30024_0" index="0" speed="11.18" length="86.37" width="3.97" shape="999.02,886.26 1001.09,945.32 1001.67,960.50 1001.83,963.26 1002.01,964.63 1002.30,965.97 1002.70,967.30 1003.23,968.57 1003.84,969.81 1004.53,971.01 1005.07,971.89">
            <param key="lanelet" value="30024"/>
        </lane>
        <param key="lanelets" value="30024"/>
    </edge>
    <edge id="30025" from="n27" to="n6" priority="1" spreadType="center" shape="1005.25,972.18 1006.63,974.87">
        <lane id="30025_0" index="0" speed="11.18" length="2.07" width="3.91" shape="1005.41,972.49 1006.35,974.33">
            <param key="lanelet" value="30025"/>
        </lane>
        <param key="lanelets" value="30025"/>
    </edge>
    <edge id="30026" from="n7" to="n28" priority="2" spreadType="center" shape="991.62,975.40 992.81,972.62">
        <lane id="30026_0" index="0" speed="11.18" length="2.07" width="3.91" shape="991.86,974.84 992.68,972.93">
            <param key="lanelet" value="30026"/>
        </lane>
        <param key="lanelets" value="30026"/>
    </edge>
    <edge id="30027" from="n28" to="n29" priority="2" spreadType="center" shape="992.81,972.62 993.46,971.40 994.06,970.16 994.58,968.88 995.03,967.57 995.33,966.22 995.53,964.86 995.61,963.48 995.58,960.72 995.10,945.53 993.03,886.17">
        <lane id="30027_0" index="0" speed="11.18" length="86.39" width="3.97" shape="992.96,972.33 993.46,971.40 994.06,970.16 994.58,968.88 995.03,967.57 995.33,966.22 995.53,964.86 995.61,963.48 995.58,960.72 995.10,945.53 993.04,886.47">
            <param key="lanelet" value="30027"/>
        </lane>
        <param key="lanelets" value="30027"/>
    </edge>
    <edge id="30028" from="n7" to="n30" priority="2" spreadType="center" shape="993.14,976.96 994.47,976.66 996.25,976.37">
        <lane id="30028_0" index="0" speed="11.18" length="2.51" width="3.83" shape="993.48,976.88 994.47,976.66 995.94,976.42">
            <param key="lanelet" value="30028"/>
        </lane>
        <param key="lanelets" value="30028"/>
    </edge>
    <edge id="30029" from="n30" to="n31" priority="2" spreadType="center" shape="996.25,976.37 997.64,976.21 999.22,976.12 1000.62,976.10 1002.12,976.16">
        <lane id="30029_0" index="0" speed="11.18" length="5.29" width="3.83" shape="996.54,976.34 997.64,976.21 999.22,976.12 1000.62,976.10 1001.82,976.15">
            <param key="lanelet" value="30029"/>
        </lane>
        <param key="lanelets" value="30029"/>
    </edge>
    <edge id="30030" from="n31" to="n6" priority="3" spreadType="center" shape="1002.11,976.16 1003.91,976.33 1005.24,976.54">
        <lane id="30030_0" index="0" speed="11.18" length="2.48" width="3.81" shape="1002.42,976.19 1003.91,976.33 1004.88,976.48">
            <param key="lanelet" value="30030"/>
        </lane>
        <param key="lanelets" value="30030"/>
    </edge>
    <edge id="30031" from="n6" to="n1" priority="2" spreadType="center" shape="1010.26,978.41 1011.62,979.12 1013.30,980.16 1014.55,981.06 1016.06,982.32 1017.32,983.55 1018.48,984.87 1019.55,986.26 1020.40,987.54">
        <lane id="30031_0" index="0" speed="11.18" length="13.83" width="3.80" shape="1010.26,978.41 1011.62,979.12 1013.30,980.16 1014.55,981.06 1016.06,982.32 1017.32,983.55 1018.48,984.87 1019.55,986.26 1020.40,987.54">
            <param key="lanelet" value="30031"/>
        </lane>
        <param key="lanelets" value="30031"/>
    </edge>

    <junction id="n0" type="priority" x="1023.28" y="1007.17" incLanes="30001_0 30006_0" intLanes=":n0_0_0 :n0_1_0" shape="1020.19,1008.72 1021.77,1004.16 1024.43,1004.03 1025.73,1004.70 1026.31,1007.57 1023.83,1010.38" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="1022.05" y="989.67" incLanes="30031_0" intLanes=":n1_0_0 :n1_1_0" shape="1018.80,988.58 1022.16,986.40 1024.98,988.85 1024.82,991.76 1023.64,992.63 1020.97,992.85" customShape="1" rightOfWay="edgePriority">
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
    <junction id="n2" type="priority" x="992.42" y="1023.14" incLanes="30009_0 30014_0" intLanes=":n2_0_0 :n2_1_0" shape="989.20,1023.65 990.94,1020.05 995.47,1021.70 995.54,1024.35 994.91,1025.67 991.98,1026.17" customShape="1" rightOfWay="edgePriority">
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
    <junction id="n3" type="priority" x="1009.94" y="1022.22" incLanes="30007_0" intLanes=":n3_0_0 :n3_1_0" shape="1006.75,1021.10 1011.10,1018.99 1013.20,1022.39 1010.71,1025.18 1007.76,1024.97 1006.97,1023.76" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="996.24" y="976.30" incLanes="30028_0" intLanes=":n30_0_0" shape="995.94,976.00 996.54,976.00 996.54,976.60 995.94,976.60" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n31" type="priority" x="1002.12" y="976.09" incLanes="30029_0" intLanes=":n31_0_0" shape="1001.82,975.79 1002.42,975.79 1002.42,976.39 1001.82,976.39" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="977.77" y="990.06" incLanes="30017_0 30022_0" intLanes=":n4_0_0 :n4_1_0" shape="974.83,989.28 977.60,986.80 981.02,988.90 978.89,993.23 976.23,993.03 975.01,992.28" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="976.86" y="1007.58" incLanes="30015_0" intLanes=":n5_0_0 :n5_1_0" shape="973.83,1008.02 974.35,1005.14 975.65,1004.46 978.31,1004.56 979.95,1009.06 976.35,1010.80" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="1007.97" y="976.99" incLanes="30025_0 30030_0" intLanes=":n6_0_0 :n6_1_0" shape="1004.87,975.71 1005.61,974.45 1008.48,973.98 1011.20,976.54 1009.40,980.12 1004.90,978.39" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n7" type="priority" x="990.43" y="977.61" incLanes="30023_0" intLanes=":n7_0_0 :n7_1_0" shape="987.19,977.39 989.72,974.63 992.64,974.91 993.43,976.13 993.60,978.79 989.21,980.83" customShape="1" rightOfWay="edgePriority">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n8" type="dead_end" x="1113.93" y="995.04" incLanes="" intLanes="" shape="1113.63,994.74 1114.23,994.74 1114.23,995.34 1113.63,995.34" customShape="1"/>
    <junction id="n9" type="priority" x="1027.97" y="1004.27" incLanes="30000_0" intLanes=":n9_0_0" shape="1027.67,1003.97 1028.27,1003.97 1028.27,1004.57 1027.67,1004.57" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="30000" to="30001" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="30001" to="30007" fromLane="0" toLane="0" shape="1025.35,1005.76 1024.36,1006.65 1023.28,1007.76 1022.57,1008.61 1021.93,1009.51" via=":n0_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30001"/></connection>
    <connection from="30002" to="30003" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="30004" to="30005" fromLane="0" toLane="0" via=":n12_0_0" dir="s" state="M"/>
    <connection from="30005" to="30006" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="30006" to="30007" fromLane="0" toLane="0" shape="1023.63,1004.41 1023.24,1006.00 1022.84,1007.35 1022.42,1008.45 1021.93,1009.51" via=":n0_1_0" dir="s" state="M"><param key="via" value="30006"/></connection>
    <connection from="30007" to="30010" fromLane="0" toLane="0" shape="1012.10,1020.61 1011.29,1021.36 1010.40,1022.34 1009.43,1023.55 1008.80,1024.45" via=":n3_0_0" dir="R" state="M"><param key="via" value="30010"/></connection>
    <connection from="30007" to="30012" fromLane="0" toLane="0" shape="1012.10,1020.61 1010.90,1021.35 1010.06,1021.79 1008.77,1022.35 1007.23,1022.93" via=":n3_1_0" dir="s" state="M"><param key="via" value="30012"/></connection>
    <connection from="30008" to="30009" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="30009" to="30015" fromLane="0" toLane="0" shape="993.80,1025.24 992.93,1024.24 991.83,1023.15 991.00,1022.42 990.11,1021.77" via=":n2_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30009"/></connection>
    <connection from="30010" to="30011" fromLane="0" toLane="0" via=":n16_0_0" dir="s" state="M"/>
    <connection from="30012" to="30013" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="30013" to="30014" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="30014" to="30015" fromLane="0" toLane="0" shape="995.20,1023.57 993.84,1023.22 992.49,1022.81 991.39,1022.38 990.11,1021.77" via=":n2_1_0" dir="s" state="M"><param key="via" value="30014"/></connection>
    <connection from="30015" to="30018" fromLane="0" toLane="0" shape="978.23,1009.89 977.57,1009.00 976.69,1008.02 975.59,1006.92 974.76,1006.20" via=":n5_0_0" dir="R" state="M"><param key="via" value="30018"/></connection>
    <connection from="30015" to="30020" fromLane="0" toLane="0" shape="978.23,1009.89 977.72,1008.84 977.28,1007.75 976.85,1006.42 976.44,1004.83" via=":n5_1_0" dir="s" state="M"><param key="via" value="30020"/></connection>
    <connection from="30016" to="30017" fromLane="0" toLane="0" via=":n21_0_0" dir="s" state="M"/>
    <connection from="30017" to="30023" fromLane="0" toLane="0" shape="975.55,991.20 976.63,990.44 977.83,989.46 978.64,988.71 979.39,987.90" via=":n4_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30017"/></connection>
    <connection from="30018" to="30019" fromLane="0" toLane="0" via=":n22_0_0" dir="s" state="M"/>
    <connection from="30020" to="30021" fromLane="0" toLane="0" via=":n24_0_0" dir="s" state="M"/>
    <connection from="30021" to="30022" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="30022" to="30023" fromLane="0" toLane="0" shape="977.06,992.78 977.55,991.45 978.21,989.94 978.76,988.90 979.39,987.90" via=":n4_1_0" dir="s" state="M"><param key="via" value="30022"/></connection>
    <connection from="30023" to="30026" fromLane="0" toLane="0" shape="988.25,979.19 989.08,978.46 990.13,977.32 990.84,976.47 991.62,975.40" via=":n7_0_0" dir="R" state="M"><param key="via" value="30026"/></connection>
    <connection from="30023" to="30028" fromLane="0" toLane="0" shape="988.25,979.19 989.26,978.58 990.52,977.95 991.60,977.51 993.14,976.96" via=":n7_1_0" dir="s" state="M"><param key="via" value="30028"/></connection>
    <connection from="30024" to="30025" fromLane="0" toLane="0" via=":n27_0_0" dir="s" state="M"/>
    <connection from="30025" to="30031" fromLane="0" toLane="0" shape="1006.63,974.87 1007.49,975.88 1008.57,976.99 1009.38,977.74 1010.26,978.41" via=":n6_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30025"/></connection>
    <connection from="30026" to="30027" fromLane="0" toLane="0" via=":n28_0_0" dir="s" state="M"/>
    <connection from="30028" to="30029" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="M"/>
    <connection from="30029" to="30030" fromLane="0" toLane="0" via=":n31_0_0" dir="s" state="M"/>
    <connection from="30030" to="30031" fromLane="0" toLane="0" shape="1005.24,976.54 1006.81,976.97 1008.14,977.42 1009.21,977.88 1010.26,978.41" via=":n6_1_0" dir="s" state="M"><param key="via" value="30030"/></connection>
    <connection from="30031" to="30002" fromLane="0" toLane="0" shape="1020.40,987.54 1021.32,988.50 1022.32,989.36 1023.37,990.17 1024.29,990.78" via=":n1_0_0" dir="R" state="M"><param key="via" value="30002"/></connection>
    <connection from="30031" to="30004" fromLane="0" toLane="0" shape="1020.40,987.54 1021.04,988.52 1021.60,989.54 1022.27,991.03 1022.78,992.33" via=":n1_1_0" dir="s" state="M"><param key="via" value="30004"/></connection>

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
