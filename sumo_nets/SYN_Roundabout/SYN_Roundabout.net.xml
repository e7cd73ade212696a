<?xml version='1.0' encoding='UTF-8'?>
<net xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" version="1.20" junctionCornerDetail="5" junctionLinkDetail="20" checkLaneFoesAll="1" avoidOverlap="0" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="886.00,885.96,1113.93,1114.00" origBoundary="885.70,885.66,1114.23,1114.30" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="11.18" length="5.17" width="4.00" shape="1025.37,1005.80 1024.28,1006.43 1023.62,1006.97 1023.03,1007.66 1022.79,1008.01 1022.57,1008.38 1022.01,1009.55"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" speed="11.18" length="5.43" width="4.00" shape="1023.75,1004.43 1023.70,1004.84 1023.48,1005.78 1023.21,1006.64 1022.01,1009.55"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="11.18" length="5.76" width="4.00" shape="1020.48,987.49 1021.18,988.58 1021.73,989.24 1022.04,989.53 1022.78,990.08 1023.51,990.43 1024.86,990.95"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" speed="11.18" length="5.41" width="4.00" shape="1020.48,987.49 1022.05,990.21 1022.44,991.00 1022.78,991.91 1022.90,992.31"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" speed="11.18" length="0.66" width="4.00" shape="1026.80,991.74 1027.40,992.03"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="1023.49,995.09 1023.60,995.69"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="1023.97,1000.97 1023.95,1001.57"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" speed="11.18" length="0.71" width="4.00" shape="995.44,1028.19 995.06,1027.59"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" speed="11.18" length="0.67" width="4.00" shape="1007.79,1026.94 1007.49,1027.54"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="1004.48,1023.58 1003.88,1023.67"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="998.60,1023.95 998.00,1023.92"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="11.18" length="5.80" width="4.00" shape="994.06,1025.82 993.36,1024.50 992.91,1023.82 992.29,1023.16 991.96,1022.88 991.23,1022.41 990.07,1021.85"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" speed="11.18" length="5.79" width="4.00" shape="995.52,1023.72 994.23,1023.49 993.38,1023.23 992.57,1022.92 990.07,1021.85"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" speed="11.18" length="0.67" width="4.00" shape="972.46,992.51 973.06,992.21"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" speed="11.18" length="0.71" width="4.00" shape="972.41,1004.94 971.81,1004.56"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="976.08,1002.00 976.05,1001.40"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="976.33,996.12 976.42,995.52"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" speed="11.18" length="0.70" width="4.00" shape="1005.05,971.89 1005.42,972.49"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" speed="11.18" length="0.68" width="4.00" shape="992.68,972.93 992.99,972.33"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="11.18" length="5.17" width="4.00" shape="1012.15,1020.69 1011.05,1021.38 1010.38,1021.92 1010.07,1022.23 1009.53,1022.94 1009.16,1023.67 1008.84,1024.47"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" speed="11.18" length="5.44" width="4.00" shape="1012.15,1020.69 1010.18,1021.79 1009.00,1022.40 1008.10,1022.77 1007.26,1023.04"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" speed="11.18" length="0.61" width="4.00" shape="995.94,976.35 996.54,976.26"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" speed="11.18" length="0.60" width="4.00" shape="1001.82,976.07 1002.42,976.11"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="11.18" length="5.17" width="4.00" shape="975.53,991.16 976.69,990.68 977.41,990.23 978.08,989.61 978.36,989.29 978.86,988.59 979.31,987.85"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" speed="11.18" length="5.79" width="4.00" shape="976.88,993.08 977.21,991.90 977.59,991.01 977.98,990.22 979.31,987.85"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="11.18" length="5.17" width="4.00" shape="978.15,1009.93 977.59,1008.77 977.12,1008.04 976.84,1007.71 976.18,1007.09 975.50,1006.64 974.74,1006.24"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" speed="11.18" length="5.41" width="4.00" shape="978.15,1009.93 976.92,1007.02 976.63,1006.21 976.39,1005.25 976.33,1004.85"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="11.18" length="5.18" width="4.00" shape="1006.68,974.84 1007.07,975.61 1007.50,976.31 1008.10,976.98 1008.43,977.26 1008.78,977.51 1009.52,977.95 1010.30,978.33"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" speed="11.18" length="5.79" width="4.00" shape="1004.88,976.37 1005.66,976.49 1006.60,976.75 1007.44,977.06 1010.30,978.33"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="11.18" length="5.77" width="4.00" shape="988.20,979.11 989.30,978.44 989.99,977.91 990.31,977.60 990.86,976.89 991.24,976.17 991.81,974.83"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" speed="11.18" length="5.43" width="4.00" shape="988.20,979.11 990.97,977.62 991.79,977.26 992.71,976.95 993.12,976.85"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" speed="11.18" length="0.72" width="4.00" shape="1028.27,1004.07 1027.67,1004.46"/>
    </edge>

    <edge id="30000" from="n8" to="n9" priority="2" spreadType="center" shape="1113.93,995.04 1038.37,1000.32 1036.90,1000.47 1036.41,1000.52 1034.96,1000.78 1033.54,1001.18 1032.60,1001.52 1031.72,1001.92 1030.43,1002.63 1029.60,1003.16 1027.97,1004.27">
        <lane id="30000_0" index="0" speed="11.18" length="86.39" width="4.00" shape="1113.63,995.06 1038.37,1000.32 1036.90,1000.47 1036.41,1000.52 1034.96,1000.78 1033.54,1001.18 1032.60,1001.52 1031.72,1001.92 1030.43,1002.63 1029.60,1003.16 1028.27,1004.07">
            <param key="lanelet" value="30000"/>
        </lane>
        <param key="lanelets" value="30000"/>
    </edge>
    <edge id="30001" from="n9" to="n0" priority="1" spreadType="center" shape="1027.97,1004.27 1026.88,1004.97 1025.37,1005.80">
        <lane id="30001_0" index="0" speed="11.18" length="2.06" width="4.00" shape="1027.67,1004.46 1026.88,1004.97 1025.89,1005.51">
            <param key="lanelet" value="30001"/>
        </lane>
        <param key="lanelets" value="30001"/>
    </edge>
    <edge id="30002" from="n1" to="n10" priority="2" spreadType="center" shape="1024.31,990.74 1025.92,991.34 1027.10,991.88">
        <lane id="30002_0" index="0" speed="11.18" length="2.09" width="4.00" shape="1024.86,990.95 1025.92,991.34 1026.80,991.74">
            <param key="lanelet" value="30002"/>
        </lane>
        <param key="lanelets" value="30002"/>
    </edge>
    <edge id="30003" from="n10" to="n11" priority="2" spreadType="center" shape="1027.10,991.88 1028.86,992.75 1029.76,993.16 1031.14,993.68 1032.06,993.95 1033.53,994.25 1034.50,994.36 1035.98,994.42 1036.47,994.40 1037.95,994.34 1113.51,989.06">
        <lane id="30003_0" index="0" speed="11.18" length="86.42" width="4.00" shape="1027.40,992.03 1028.86,992.75 1029.76,993.16 1031.14,993.68 1032.06,993.95 1033.53,994.25 1034.50,994.36 1035.98,994.42 1036.47,994.40 1037.95,994.34 1113.21,989.08">
            <param key="lanelet" value="30003"/>
        </lane>
        <param key="lanelets" value="30003"/>
    </edge>
    <edge id="30004" from="n1" to="n12" priority="2" spreadType="center" shape="1022.90,992.31 1023.22,993.62 1023.55,995.39">
        <lane id="30004_0" index="0" speed="11.18" length="2.46" width="4.00" shape="1022.99,992.68 1023.22,993.62 1023.49,995.09">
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
        <lane id="30006_0" index="0" speed="11.18" length="2.50" width="4.00" shape="1023.95,1001.57 1023.86,1003.53 1023.80,1004.06">
            <param key="lanelet" value="30006"/>
        </lane>
        <param key="lanelets" value="30006"/>
    </edge>
    <edge id="30007" from="n0" to="n3" priority="2" spreadType="center" shape="1022.01,1009.55 1021.44,1010.79 1020.78,1012.01 1020.30,1012.79 1019.54,1013.94 1018.71,1015.03 1018.12,1015.73 1016.86,1017.07 1016.20,1017.70 1015.16,1018.60 1014.44,1019.17 1013.31,1019.96 1012.15,1020.69">
        <lane id="30007_0" index="0" speed="11.18" length="15.13" width="4.00" shape="1022.01,1009.55 1021.44,1010.79 1020.78,1012.01 1020.30,1012.79 1019.54,1013.94 1018.71,1015.03 1018.12,1015.73 1016.86,1017.07 1016.20,1017.70 1015.16,1018.60 1014.44,1019.17 1013.31,1019.96 1012.15,1020.69">
            <param key="lanelet" value="30007"/>
        </lane>
        <param key="lanelets" value="30007"/>
    </edge>
    <edge id="30008" from="n14" to="n15" priority="2" spreadType="center" shape="1002.97,1114.00 999.00,1038.35 998.88,1036.88 998.84,1036.39 998.61,1034.94 998.37,1033.98 997.91,1032.56 997.52,1031.68 996.84,1030.37 996.33,1029.53 995.24,1027.89">
        <lane id="30008_0" index="0" speed="11.18" length="86.40" width="4.00" shape="1002.95,1113.70 999.00,1038.35 998.88,1036.88 998.84,1036.39 998.61,1034.94 998.37,1033.98 997.91,1032.56 997.52,1031.68 996.84,1030.37 996.33,1029.53 995.44,1028.19">
            <param key="lanelet" value="30008"/>
        </lane>
        <param key="lanelets" value="30008"/>
    </edge>
    <edge id="30009" from="n15" to="n2" priority="1" spreadType="center" shape="995.24,1027.89 994.57,1026.78 993.76,1025.26">
        <lane id="30009_0" index="0" speed="11.18" length="2.04" width="4.00" shape="995.06,1027.59 994.57,1026.78 994.06,1025.82">
            <param key="lanelet" value="30009"/>
        </lane>
        <param key="lanelets" value="30009"/>
    </edge>
    <edge id="30010" from="n3" to="n16" priority="2" spreadType="center" shape="1008.84,1024.47 1008.20,1026.07 1007.65,1027.24">
        <lane id="30010_0" index="0" speed="11.18" length="2.08" width="4.00" shape="1008.62,1025.03 1008.20,1026.07 1007.79,1026.94">
            <param key="lanelet" value="30010"/>
        </lane>
        <param key="lanelets" value="30010"/>
    </edge>
    <edge id="30011" from="n16" to="n17" priority="2" spreadType="center" shape="1007.65,1027.24 1006.74,1028.98 1006.32,1029.87 1005.77,1031.24 1005.48,1032.16 1005.17,1033.62 1005.04,1034.60 1004.95,1036.07 1004.96,1036.56 1004.99,1038.04 1008.96,1113.69">
        <lane id="30011_0" index="0" speed="11.18" length="86.43" width="4.00" shape="1007.49,1027.54 1006.74,1028.98 1006.32,1029.87 1005.77,1031.24 1005.48,1032.16 1005.17,1033.62 1005.04,1034.60 1004.95,1036.07 1004.96,1036.56 1004.99,1038.04 1008.94,1113.39">
            <param key="lanelet" value="30011"/>
        </lane>
        <param key="lanelets" value="30011"/>
    </edge>
    <edge id="30012" from="n3" to="n18" priority="2" spreadType="center" shape="1007.26,1023.04 1005.96,1023.33 1004.18,1023.63">
        <lane id="30012_0" index="0" speed="11.18" length="2.48" width="4.00" shape="1006.92,1023.12 1005.96,1023.33 1004.48,1023.58">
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
    <edge id="30014" from="n19" to="n2" priority="3" spreadType="center" shape="998.30,1023.94 996.50,1023.82 995.19,1023.68">
        <lane id="30014_0" index="0" speed="11.18" length="2.49" width="4.00" shape="998.00,1023.92 996.50,1023.82 995.52,1023.72">
            <param key="lanelet" value="30014"/>
        </lane>
        <param key="lanelets" value="30014"/>
    </edge>
    <edge id="30015" from="n2" to="n5" priority="2" spreadType="center" shape="990.07,1021.85 988.83,1021.24 988.06,1020.81 986.52,1019.85 985.76,1019.32 984.71,1018.49 983.05,1016.99 982.10,1015.98 981.51,1015.29 980.68,1014.24 980.15,1013.48 979.19,1011.94 978.76,1011.17 978.15,1009.93">
        <lane id="30015_0" index="0" speed="11.18" length="17.22" width="4.00" shape="990.07,1021.85 988.83,1021.24 988.06,1020.81 986.52,1019.85 985.76,1019.32 984.71,1018.49 983.05,1016.99 982.10,1015.98 981.51,1015.29 980.68,1014.24 980.15,1013.48 979.19,1011.94 978.76,1011.17 978.15,1009.93">
            <param key="lanelet" value="30015"/>
        </lane>
        <param key="lanelets" value="30015"/>
    </edge>
    <edge id="30016" from="n20" to="n21" priority="2" spreadType="center" shape="886.31,991.04 961.96,995.01 963.44,995.04 963.93,995.05 965.40,994.96 966.38,994.83 967.84,994.52 968.76,994.23 970.12,993.67 971.02,993.26 972.76,992.35">
        <lane id="30016_0" index="0" speed="11.18" length="86.43" width="4.00" shape="886.61,991.06 961.96,995.01 963.44,995.04 963.93,995.05 965.40,994.96 966.38,994.83 967.84,994.52 968.76,994.23 970.12,993.67 971.02,993.26 972.46,992.51">
            <param key="lanelet" value="30016"/>
        </lane>
        <param key="lanelets" value="30016"/>
    </edge>
    <edge id="30017" from="n21" to="n4" priority="1" spreadType="center" shape="972.76,992.35 973.93,991.80 975.53,991.16">
        <lane id="30017_0" index="0" speed="11.18" length="2.07" width="4.00" shape="973.06,992.21 973.93,991.80 974.96,991.39">
            <param key="lanelet" value="30017"/>
        </lane>
        <param key="lanelets" value="30017"/>
    </edge>
    <edge id="30018" from="n5" to="n22" priority="2" spreadType="center" shape="974.74,1006.24 973.21,1005.43 972.11,1004.76">
        <lane id="30018_0" index="0" speed="11.18" length="2.06" width="4.00" shape="974.20,1005.96 973.21,1005.43 972.41,1004.94">
            <param key="lanelet" value="30018"/>
        </lane>
        <param key="lanelets" value="30018"/>
    </edge>
    <edge id="30019" from="n22" to="n23" priority="2" spreadType="center" shape="972.11,1004.76 970.47,1003.67 969.63,1003.16 968.32,1002.47 967.44,1002.09 966.02,1001.63 965.06,1001.39 963.61,1001.15 963.12,1001.11 961.65,1001.00 886.00,997.03">
        <lane id="30019_0" index="0" speed="11.18" length="86.40" width="4.00" shape="971.81,1004.56 970.47,1003.67 969.63,1003.16 968.32,1002.47 967.44,1002.09 966.02,1001.63 965.06,1001.39 963.61,1001.15 963.12,1001.11 961.65,1001.00 886.30,997.05">
            <param key="lanelet" value="30019"/>
        </lane>
        <param key="lanelets" value="30019"/>
    </edge>
    <edge id="30020" from="n5" to="n24" priority="2" spreadType="center" shape="976.33,1004.85 976.18,1003.50 976.06,1001.70">
        <lane id="30020_0" index="0" speed="11.18" length="2.49" width="4.00" shape="976.29,1004.48 976.18,1003.50 976.08,1002.00">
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
    <edge id="30022" from="n25" to="n4" priority="3" spreadType="center" shape="976.37,995.82 976.67,994.04 976.95,992.75">
        <lane id="30022_0" index="0" speed="11.18" length="2.48" width="4.00" shape="976.42,995.52 976.67,994.04 976.88,993.08">
            <param key="lanelet" value="30022"/>
        </lane>
        <param key="lanelets" value="30022"/>
    </edge>
    <edge id="30023" from="n4" to="n7" priority="2" spreadType="center" shape="979.31,987.85 980.02,986.70 980.80,985.60 981.65,984.54 982.24,983.86 983.16,982.90 984.16,981.97 984.85,981.39 985.92,980.56 987.05,979.79 988.20,979.11">
        <lane id="30023_0" index="0" speed="11.18" length="12.61" width="4.00" shape="979.31,987.85 980.02,986.70 980.80,985.60 981.65,984.54 982.24,983.86 983.16,982.90 984.16,981.97 984.85,981.39 985.92,980.56 987.05,979.79 988.20,979.11">
            <param key="lanelet" value="30023"/>
        </lane>
        <param key="lanelets" value="30023"/>
    </edge>
    <edge id="30024" from="n26" to="n27" priority="2" spreadType="center" shape="999.02,885.96 1001.66,961.66 1001.75,963.13 1001.79,963.63 1002.00,965.09 1002.35,966.52 1002.66,967.47 1003.02,968.36 1003.69,969.68 1004.18,970.53 1005.24,972.19">
        <lane id="30024_0" index="0" speed="11.18" length="86.40" width="4.00" shape="999.03,886.26 1001.66,961.66 1001.75,963.13 1001.79,963.63 1002.00,965.09 1002.35,966.52 1002.66,967.47 1003.02,968.36 1003.69,969.68 1004.18,970.53 1005.05,971.89">
            <param key="lanelet" value="30024"/>
        </lane>
        <param key="lanelets" value="30024"/>
    </edge>
    <edge id="30025" from="n27" to="n6" priority="1" spreadType="center" shape="1005.24,972.19 1005.90,973.30 1006.68,974.84">
        <lane id="30025_0" index="0" speed="11.18" length="2.08" width="4.00" shape="1005.42,972.49 1005.90,973.30 1006.42,974.32">
            <param key="lanelet" value="30025"/>
        </lane>
        <param key="lanelets" value="30025"/>
    </edge>
    <edge id="30026" from="n7" to="n28" priority="2" spreadType="center" shape="991.58,975.38 992.25,973.79 992.83,972.63">
        <lane id="30026_0" index="0" speed="11.18" length="2.09" width="4.00" shape="991.81,974.83 992.25,973.79 992.68,972.93">
            <param key="lanelet" value="30026"/>
        </lane>
        <param key="lanelets" value="30026"/>
    </edge>
    <edge id="30027" from="n28" to="n29" priority="2" spreadType="center" shape="992.83,972.63 993.77,970.90 994.20,970.02 994.78,968.66 995.08,967.75 995.32,966.77 995.56,965.32 995.68,963.84 995.68,963.35 995.67,961.88 993.02,886.17">
        <lane id="30027_0" index="0" speed="11.18" length="86.42" width="4.00" shape="992.99,972.33 993.77,970.90 994.20,970.02 994.78,968.66 995.08,967.75 995.32,966.77 995.56,965.32 995.68,963.84 995.68,963.35 995.67,961.88 993.03,886.47">
            <param key="lanelet" value="30027"/>
        </lane>
        <param key="lanelets" value="30027"/>
    </edge>
    <edge id="30028" from="n7" to="n30" priority="2" spreadType="center" shape="993.12,976.85 994.45,976.57 996.24,976.30">
        <lane id="30028_0" index="0" speed="11.18" length="2.51" width="4.00" shape="993.47,976.78 994.45,976.57 995.94,976.35">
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
        <lane id="30030_0" index="0" speed="11.18" length="2.47" width="4.00" shape="1002.42,976.11 1003.92,976.23 1004.88,976.37">
            <param key="lanelet" value="30030"/>
        </lane>
        <param key="lanelets" value="30030"/>
    </edge>
    <edge id="30031" from="n6" to="n1" priority="2" spreadType="center" shape="1010.30,978.33 1011.52,978.95 1012.73,979.66 1013.51,980.17 1014.62,980.96 1015.71,981.86 1016.40,982.48 1017.40,983.47 1018.31,984.49 1018.90,985.21 1019.73,986.34 1020.48,987.49">
        <lane id="30031_0" index="0" speed="11.18" length="13.89" width="4.00" shape="1010.30,978.33 1011.52,978.95 1012.73,979.66 1013.51,980.17 1014.62,980.96 1015.71,981.86 1016.40,982.48 1017.40,983.47 1018.31,984.49 1018.90,985.21 1019.73,986.34 1020.48,987.49">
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
    <connection from="30001" to="30007" fromLane="0" toLane="0" shape="1025.37,1005.80 1024.28,1006.43 1023.62,1006.97 1023.03,1007.66 1022.79,1008.01 1022.57,1008.38 1022.01,1009.55" via=":n0_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30001"/></connection>
    <connection from="30002" to="30003" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="30004" to="30005" fromLane="0" toLane="0" via=":n12_0_0" dir="s" state="M"/>
    <connection from="30005" to="30006" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="30006" to="30007" fromLane="0" toLane="0" shape="1023.75,1004.43 1023.70,1004.84 1023.48,1005.78 1023.21,1006.64 1022.01,1009.55" via=":n0_1_0" dir="s" state="M"><param key="via" value="30006"/></connection>
    <connection from="30007" to="30010" fromLane="0" toLane="0" shape="1012.15,1020.69 1011.05,1021.38 1010.38,1021.92 1010.07,1022.23 1009.53,1022.94 1009.16,1023.67 1008.84,1024.47" via=":n3_0_0" dir="R" state="M"><param key="via" value="30010"/></connection>
    <connection from="30007" to="30012" fromLane="0" toLane="0" shape="1012.15,1020.69 1010.18,1021.79 1009.00,1022.40 1008.10,1022.77 1007.26,1023.04" via=":n3_1_0" dir="s" state="M"><param key="via" value="30012"/></connection>
    <connection from="30008" to="30009" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="30009" to="30015" fromLane="0" toLane="0" shape="993.76,1025.26 993.36,1024.50 992.91,1023.82 992.29,1023.16 991.96,1022.88 991.23,1022.41 990.07,1021.85" via=":n2_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30009"/></connection>
    <connection from="30010" to="30011" fromLane="0" toLane="0" via=":n16_0_0" dir="s" state="M"/>
    <connection from="30012" to="30013" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="30013" to="30014" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="30014" to="30015" fromLane="0" toLane="0" shape="995.19,1023.68 994.23,1023.49 993.38,1023.23 992.57,1022.92 990.07,1021.85" via=":n2_1_0" dir="s" state="M"><param key="via" value="30014"/></connection>
    <connection from="30015" to="30018" fromLane="0" toLane="0" shape="978.15,1009.93 977.59,1008.77 977.12,1008.04 976.84,1007.71 976.18,1007.09 975.50,1006.64 974.74,1006.24" via=":n5_0_0" dir="R" state="M"><param key="via" value="30018"/></connection>
    <connection from="30015" to="30020" fromLane="0" toLane="0" shape="978.15,1009.93 976.92,1007.02 976.63,1006.21 976.39,1005.25 976.33,1004.85" via=":n5_1_0" dir="s" state="M"><param key="via" value="30020"/></connection>
    <connection from="30016" to="30017" fromLane="0" toLane="0" via=":n21_0_0" dir="s" state="M"/>
    <connection from="30017" to="30023" fromLane="0" toLane="0" shape="975.53,991.16 976.69,990.68 977.41,990.23 978.08,989.61 978.36,989.29 978.86,988.59 979.31,987.85" via=":n4_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30017"/></connection>
    <connection from="30018" to="30019" fromLane="0" toLane="0" via=":n22_0_0" dir="s" state="M"/>
    <connection from="30020" to="30021" fromLane="0" toLane="0" via=":n24_0_0" dir="s" state="M"/>
    <connection from="30021" to="30022" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="30022" to="30023" fromLane="0" toLane="0" shape="976.95,992.75 977.21,991.90 977.59,991.01 977.98,990.22 979.31,987.85" via=":n4_1_0" dir="s" state="M"><param key="via" value="30022"/></connection>
    <connection from="30023" to="30026" fromLane="0" toLane="0" shape="988.20,979.11 989.30,978.44 989.99,977.91 990.31,977.60 990.86,976.89 991.24,976.17 991.58,975.38" via=":n7_0_0" dir="R" state="M"><param key="via" value="30026"/></connection>
    <connection from="30023" to="30028" fromLane="0" toLane="0" shape="988.20,979.11 990.97,977.62 991.79,977.26 992.71,976.95 993.12,976.85" via=":n7_1_0" dir="s" state="M"><param key="via" value="30028"/></connection>
    <connection from="30024" to="30025" fromLane="0" toLane="0" via=":n27_0_0" dir="s" state="M"/>
    <connection from="30025" to="30031" fromLane="0" toLane="0" shape="1006.68,974.84 1007.07,975.61 1007.50,976.31 1008.10,976.98 1008.43,977.26 1008.78,977.51 1009.52,977.95 1010.30,978.33" via=":n6_0_0" dir="s" state="m" visibility="9.00"><param key="via" value="30025"/></connection>
    <connection from="30026" to="30027" fromLane="0" toLane="0" via=":n28_0_0" dir="s" state="M"/>
    <connection from="30028" to="30029" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="M"/>
    <connection from="30029" to="30030" fromLane="0" toLane="0" via=":n31_0_0" dir="s" state="M"/>
    <connection from="30030" to="30031" fromLane="0" toLane="0" shape="1005.26,976.42 1005.66,976.49 1006.60,976.75 1007.44,977.06 1010.30,978.33" via=":n6_1_0" dir="s" state="M"><param key="via" value="30030"/></connection>
    <connection from="30031" to="30002" fromLane="0" toLane="0" shape="1020.48,987.49 1021.18,988.58 1021.73,989.24 1022.04,989.53 1022.78,990.08 1023.51,990.43 1024.31,990.74" via=":n1_0_0" dir="R" state="M"><param key="via" value="30002"/></connection>
    <connection from="30031" to="30004" fromLane="0" toLane="0" shape="1020.48,987.49 1022.05,990.21 1022.44,991.00 1022.78,991.91 1022.90,992.31" via=":n1_1_0" dir="s" state="M"><param key="via" value="30004"/></connection>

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
