<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T23:57:18.426557+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="4"/>
        <grid.length value="200"/>
        <grid.attach-length value="150"/>
    </grid_network>

    <output>
        <output-file value="/work/main/data-sample/sumo/grid-s8/net.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

    <random_number>
        <seed value="8"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,900.00,900.00" origBoundary="0.00,0.00,900.00,900.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="145.20,160.40 144.85,157.95 143.80,156.20 142.05,155.15 139.60,154.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="20.80" shape="145.20,160.40 145.20,139.60"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="20.80" shape="148.40,160.40 148.40,139.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.26" length="5.01" shape="148.40,160.40 149.11,155.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="9.26" length="14.34" shape="149.11,155.44 149.15,155.15 151.40,151.40 155.15,149.15 160.40,148.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="6.51" length="9.03" shape="160.40,154.80 157.95,155.15 156.20,156.20 155.15,157.95 154.80,160.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="20.80" shape="160.40,154.80 139.60,154.80"/>
        <lane id=":A0_5_1" index="1" speed="13.89" length="20.80" shape="160.40,151.60 139.60,151.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="9.26" length="5.01" shape="160.40,151.60 155.44,150.89"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="9.26" length="14.34" shape="155.44,150.89 155.15,150.85 151.40,148.60 149.15,144.85 148.40,139.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="6.51" length="9.03" shape="154.80,139.60 155.15,142.05 156.20,143.80 157.95,144.85 160.40,145.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="20.80" shape="154.80,139.60 154.80,160.40"/>
        <lane id=":A0_9_1" index="1" speed="13.89" length="20.80" shape="151.60,139.60 151.60,160.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="9.26" length="5.01" shape="151.60,139.60 150.89,144.56"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="9.26" length="14.34" shape="150.89,144.56 150.85,144.85 148.60,148.60 144.85,150.85 139.60,151.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="6.51" length="9.03" shape="139.60,145.20 142.05,144.85 143.80,143.80 144.85,142.05 145.20,139.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="20.80" shape="139.60,145.20 160.40,145.20"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="20.80" shape="139.60,148.40 160.40,148.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="9.26" length="5.01" shape="139.60,148.40 144.56,149.11"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="9.26" length="14.34" shape="144.56,149.11 144.85,149.15 148.60,151.40 150.85,155.15 151.60,160.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="145.20,360.40 144.85,357.95 143.80,356.20 142.05,355.15 139.60,354.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" shape="145.20,360.40 145.20,339.60"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" shape="148.40,360.40 148.40,339.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" shape="148.40,360.40 149.11,355.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" shape="149.11,355.44 149.15,355.15 151.40,351.40 155.15,349.15 160.40,348.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="160.40,354.80 157.95,355.15 156.20,356.20 155.15,357.95 154.80,360.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="20.80" shape="160.40,354.80 139.60,354.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="20.80" shape="160.40,351.60 139.60,351.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="5.01" shape="160.40,351.60 155.44,350.89"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" shape="155.44,350.89 155.15,350.85 151.40,348.60 149.15,344.85 148.40,339.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="154.80,339.60 155.15,342.05 156.20,343.80 157.95,344.85 160.40,345.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" shape="154.80,339.60 154.80,360.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" shape="151.60,339.60 151.60,360.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" shape="151.60,339.60 150.89,344.56"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="14.34" shape="150.89,344.56 150.85,344.85 148.60,348.60 144.85,350.85 139.60,351.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="139.60,345.20 142.05,344.85 143.80,343.80 144.85,342.05 145.20,339.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="20.80" shape="139.60,345.20 160.40,345.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="20.80" shape="139.60,348.40 160.40,348.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="5.01" shape="139.60,348.40 144.56,349.11"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.26" length="14.34" shape="144.56,349.11 144.85,349.15 148.60,351.40 150.85,355.15 151.60,360.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="145.20,560.40 144.85,557.95 143.80,556.20 142.05,555.15 139.60,554.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" shape="145.20,560.40 145.20,539.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" shape="148.40,560.40 148.40,539.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" shape="148.40,560.40 149.11,555.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.26" length="14.34" shape="149.11,555.44 149.15,555.15 151.40,551.40 155.15,549.15 160.40,548.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="160.40,554.80 157.95,555.15 156.20,556.20 155.15,557.95 154.80,560.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="20.80" shape="160.40,554.80 139.60,554.80"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="20.80" shape="160.40,551.60 139.60,551.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.26" length="5.01" shape="160.40,551.60 155.44,550.89"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.26" length="14.34" shape="155.44,550.89 155.15,550.85 151.40,548.60 149.15,544.85 148.40,539.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" shape="154.80,539.60 155.15,542.05 156.20,543.80 157.95,544.85 160.40,545.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" shape="154.80,539.60 154.80,560.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" shape="151.60,539.60 151.60,560.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="5.01" shape="151.60,539.60 150.89,544.56"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.26" length="14.34" shape="150.89,544.56 150.85,544.85 148.60,548.60 144.85,550.85 139.60,551.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" shape="139.60,545.20 142.05,544.85 143.80,543.80 144.85,542.05 145.20,539.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="20.80" shape="139.60,545.20 160.40,545.20"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="20.80" shape="139.60,548.40 160.40,548.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.26" length="5.01" shape="139.60,548.40 144.56,549.11"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="9.26" length="14.34" shape="144.56,549.11 144.85,549.15 148.60,551.40 150.85,555.15 151.60,560.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="145.20,760.40 144.85,757.95 143.80,756.20 142.05,755.15 139.60,754.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="20.80" shape="145.20,760.40 145.20,739.60"/>
        <lane id=":A3_1_1" index="1" speed="13.89" length="20.80" shape="148.40,760.40 148.40,739.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="9.26" length="5.01" shape="148.40,760.40 149.11,755.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="9.26" length="14.34" shape="149.11,755.44 149.15,755.15 151.40,751.40 155.15,749.15 160.40,748.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" shape="160.40,754.80 157.95,755.15 156.20,756.20 155.15,757.95 154.80,760.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="20.80" shape="160.40,754.80 139.60,754.80"/>
        <lane id=":A3_5_1" index="1" speed="13.89" length="20.80" shape="160.40,751.60 139.60,751.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="9.26" length="5.01" shape="160.40,751.60 155.44,750.89"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" speed="9.26" length="14.34" shape="155.44,750.89 155.15,750.85 151.40,748.60 149.15,744.85 148.40,739.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="6.51" length="9.03" shape="154.80,739.60 155.15,742.05 156.20,743.80 157.95,744.85 160.40,745.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="13.89" length="20.80" shape="154.80,739.60 154.80,760.40"/>
        <lane id=":A3_9_1" index="1" speed="13.89" length="20.80" shape="151.60,739.60 151.60,760.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="9.26" length="5.01" shape="151.60,739.60 150.89,744.56"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="9.26" length="14.34" shape="150.89,744.56 150.85,744.85 148.60,748.60 144.85,750.85 139.60,751.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="6.51" length="9.03" shape="139.60,745.20 142.05,744.85 143.80,743.80 144.85,742.05 145.20,739.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="13.89" length="20.80" shape="139.60,745.20 160.40,745.20"/>
        <lane id=":A3_13_1" index="1" speed="13.89" length="20.80" shape="139.60,748.40 160.40,748.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="9.26" length="5.01" shape="139.60,748.40 144.56,749.11"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" speed="9.26" length="14.34" shape="144.56,749.11 144.85,749.15 148.60,751.40 150.85,755.15 151.60,760.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="345.20,160.40 344.85,157.95 343.80,156.20 342.05,155.15 339.60,154.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="20.80" shape="345.20,160.40 345.20,139.60"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="20.80" shape="348.40,160.40 348.40,139.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.26" length="5.01" shape="348.40,160.40 349.11,155.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="9.26" length="14.34" shape="349.11,155.44 349.15,155.15 351.40,151.40 355.15,149.15 360.40,148.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" shape="360.40,154.80 357.95,155.15 356.20,156.20 355.15,157.95 354.80,160.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" shape="360.40,154.80 339.60,154.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" shape="360.40,151.60 339.60,151.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.26" length="5.01" shape="360.40,151.60 355.44,150.89"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="9.26" length="14.34" shape="355.44,150.89 355.15,150.85 351.40,148.60 349.15,144.85 348.40,139.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="6.51" length="9.03" shape="354.80,139.60 355.15,142.05 356.20,143.80 357.95,144.85 360.40,145.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="20.80" shape="354.80,139.60 354.80,160.40"/>
        <lane id=":B0_9_1" index="1" speed="13.89" length="20.80" shape="351.60,139.60 351.60,160.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="9.26" length="5.01" shape="351.60,139.60 350.89,144.56"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="9.26" length="14.34" shape="350.89,144.56 350.85,144.85 348.60,148.60 344.85,150.85 339.60,151.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="6.51" length="9.03" shape="339.60,145.20 342.05,144.85 343.80,143.80 344.85,142.05 345.20,139.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="20.80" shape="339.60,145.20 360.40,145.20"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="20.80" shape="339.60,148.40 360.40,148.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="9.26" length="5.01" shape="339.60,148.40 344.56,149.11"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="9.26" length="14.34" shape="344.56,149.11 344.85,149.15 348.60,151.40 350.85,155.15 351.60,160.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="345.20,360.40 344.85,357.95 343.80,356.20 342.05,355.15 339.60,354.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="345.20,360.40 345.20,339.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="348.40,360.40 348.40,339.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="348.40,360.40 349.11,355.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="349.11,355.44 349.15,355.15 351.40,351.40 355.15,349.15 360.40,348.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="360.40,354.80 357.95,355.15 356.20,356.20 355.15,357.95 354.80,360.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="360.40,354.80 339.60,354.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="360.40,351.60 339.60,351.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="5.01" shape="360.40,351.60 355.44,350.89"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="355.44,350.89 355.15,350.85 351.40,348.60 349.15,344.85 348.40,339.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="354.80,339.60 355.15,342.05 356.20,343.80 357.95,344.85 360.40,345.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="354.80,339.60 354.80,360.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="351.60,339.60 351.60,360.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="351.60,339.60 350.89,344.56"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="14.34" shape="350.89,344.56 350.85,344.85 348.60,348.60 344.85,350.85 339.60,351.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="339.60,345.20 342.05,344.85 343.80,343.80 344.85,342.05 345.20,339.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="339.60,345.20 360.40,345.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="339.60,348.40 360.40,348.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="5.01" shape="339.60,348.40 344.56,349.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.26" length="14.34" shape="344.56,349.11 344.85,349.15 348.60,351.40 350.85,355.15 351.60,360.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="345.20,560.40 344.85,557.95 343.80,556.20 342.05,555.15 339.60,554.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="345.20,560.40 345.20,539.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="348.40,560.40 348.40,539.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="348.40,560.40 349.11,555.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" shape="349.11,555.44 349.15,555.15 351.40,551.40 355.15,549.15 360.40,548.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="360.40,554.80 357.95,555.15 356.20,556.20 355.15,557.95 354.80,560.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" shape="360.40,554.80 339.60,554.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" shape="360.40,551.60 339.60,551.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="5.01" shape="360.40,551.60 355.44,550.89"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" shape="355.44,550.89 355.15,550.85 351.40,548.60 349.15,544.85 348.40,539.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="354.80,539.60 355.15,542.05 356.20,543.80 357.95,544.85 360.40,545.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" shape="354.80,539.60 354.80,560.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" shape="351.60,539.60 351.60,560.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" shape="351.60,539.60 350.89,544.56"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="14.34" shape="350.89,544.56 350.85,544.85 348.60,548.60 344.85,550.85 339.60,551.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="339.60,545.20 342.05,544.85 343.80,543.80 344.85,542.05 345.20,539.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" shape="339.60,545.20 360.40,545.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" shape="339.60,548.40 360.40,548.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="5.01" shape="339.60,548.40 344.56,549.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.26" length="14.34" shape="344.56,549.11 344.85,549.15 348.60,551.40 350.85,555.15 351.60,560.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="345.20,760.40 344.85,757.95 343.80,756.20 342.05,755.15 339.60,754.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" shape="345.20,760.40 345.20,739.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" shape="348.40,760.40 348.40,739.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" shape="348.40,760.40 349.11,755.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" shape="349.11,755.44 349.15,755.15 351.40,751.40 355.15,749.15 360.40,748.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="360.40,754.80 357.95,755.15 356.20,756.20 355.15,757.95 354.80,760.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" shape="360.40,754.80 339.60,754.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" shape="360.40,751.60 339.60,751.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="5.01" shape="360.40,751.60 355.44,750.89"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" shape="355.44,750.89 355.15,750.85 351.40,748.60 349.15,744.85 348.40,739.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" shape="354.80,739.60 355.15,742.05 356.20,743.80 357.95,744.85 360.40,745.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" shape="354.80,739.60 354.80,760.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" shape="351.60,739.60 351.60,760.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" shape="351.60,739.60 350.89,744.56"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="14.34" shape="350.89,744.56 350.85,744.85 348.60,748.60 344.85,750.85 339.60,751.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" shape="339.60,745.20 342.05,744.85 343.80,743.80 344.85,742.05 345.20,739.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" shape="339.60,745.20 360.40,745.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" shape="339.60,748.40 360.40,748.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="5.01" shape="339.60,748.40 344.56,749.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="9.26" length="14.34" shape="344.56,749.11 344.85,749.15 348.60,751.40 350.85,755.15 351.60,760.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="545.20,160.40 544.85,157.95 543.80,156.20 542.05,155.15 539.60,154.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="20.80" shape="545.20,160.40 545.20,139.60"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="20.80" shape="548.40,160.40 548.40,139.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.26" length="5.01" shape="548.40,160.40 549.11,155.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="9.26" length="14.34" shape="549.11,155.44 549.15,155.15 551.40,151.40 555.15,149.15 560.40,148.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" shape="560.40,154.80 557.95,155.15 556.20,156.20 555.15,157.95 554.80,160.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="20.80" shape="560.40,154.80 539.60,154.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="20.80" shape="560.40,151.60 539.60,151.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="9.26" length="5.01" shape="560.40,151.60 555.44,150.89"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="9.26" length="14.34" shape="555.44,150.89 555.15,150.85 551.40,148.60 549.15,144.85 548.40,139.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="6.51" length="9.03" shape="554.80,139.60 555.15,142.05 556.20,143.80 557.95,144.85 560.40,145.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="20.80" shape="554.80,139.60 554.80,160.40"/>
        <lane id=":C0_9_1" index="1" speed="13.89" length="20.80" shape="551.60,139.60 551.60,160.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="9.26" length="5.01" shape="551.60,139.60 550.89,144.56"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="9.26" length="14.34" shape="550.89,144.56 550.85,144.85 548.60,148.60 544.85,150.85 539.60,151.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="6.51" length="9.03" shape="539.60,145.20 542.05,144.85 543.80,143.80 544.85,142.05 545.20,139.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="20.80" shape="539.60,145.20 560.40,145.20"/>
        <lane id=":C0_13_1" index="1" speed="13.89" length="20.80" shape="539.60,148.40 560.40,148.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="9.26" length="5.01" shape="539.60,148.40 544.56,149.11"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="9.26" length="14.34" shape="544.56,149.11 544.85,149.15 548.60,151.40 550.85,155.15 551.60,160.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="545.20,360.40 544.85,357.95 543.80,356.20 542.05,355.15 539.60,354.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="545.20,360.40 545.20,339.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="548.40,360.40 548.40,339.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="548.40,360.40 549.11,355.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" shape="549.11,355.44 549.15,355.15 551.40,351.40 555.15,349.15 560.40,348.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="560.40,354.80 557.95,355.15 556.20,356.20 555.15,357.95 554.80,360.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" shape="560.40,354.80 539.60,354.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" shape="560.40,351.60 539.60,351.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="5.01" shape="560.40,351.60 555.44,350.89"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" shape="555.44,350.89 555.15,350.85 551.40,348.60 549.15,344.85 548.40,339.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="554.80,339.60 555.15,342.05 556.20,343.80 557.95,344.85 560.40,345.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" shape="554.80,339.60 554.80,360.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" shape="551.60,339.60 551.60,360.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" shape="551.60,339.60 550.89,344.56"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="14.34" shape="550.89,344.56 550.85,344.85 548.60,348.60 544.85,350.85 539.60,351.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="539.60,345.20 542.05,344.85 543.80,343.80 544.85,342.05 545.20,339.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" shape="539.60,345.20 560.40,345.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" shape="539.60,348.40 560.40,348.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="5.01" shape="539.60,348.40 544.56,349.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.26" length="14.34" shape="544.56,349.11 544.85,349.15 548.60,351.40 550.85,355.15 551.60,360.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="545.20,560.40 544.85,557.95 543.80,556.20 542.05,555.15 539.60,554.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="545.20,560.40 545.20,539.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="548.40,560.40 548.40,539.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="548.40,560.40 549.11,555.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" shape="549.11,555.44 549.15,555.15 551.40,551.40 555.15,549.15 560.40,548.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="560.40,554.80 557.95,555.15 556.20,556.20 555.15,557.95 554.80,560.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" shape="560.40,554.80 539.60,554.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" shape="560.40,551.60 539.60,551.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="5.01" shape="560.40,551.60 555.44,550.89"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" shape="555.44,550.89 555.15,550.85 551.40,548.60 549.15,544.85 548.40,539.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="554.80,539.60 555.15,542.05 556.20,543.80 557.95,544.85 560.40,545.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" shape="554.80,539.60 554.80,560.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" shape="551.60,539.60 551.60,560.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" shape="551.60,539.60 550.89,544.56"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="14.34" shape="550.89,544.56 550.85,544.85 548.60,548.60 544.85,550.85 539.60,551.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="539.60,545.20 542.05,544.85 543.80,543.80 544.85,542.05 545.20,539.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" shape="539.60,545.20 560.40,545.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" shape="539.60,548.40 560.40,548.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="5.01" shape="539.60,548.40 544.56,549.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.26" length="14.34" shape="544.56,549.11 544.85,549.15 548.60,551.40 550.85,555.15 551.60,560.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="545.20,760.40 544.85,757.95 543.80,756.20 542.05,755.15 539.60,754.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" shape="545.20,760.40 545.20,739.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" shape="548.40,760.40 548.40,739.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" shape="548.40,760.40 549.11,755.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" shape="549.11,755.44 549.15,755.15 551.40,751.40 555.15,749.15 560.40,748.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" shape="560.40,754.80 557.95,755.15 556.20,756.20 555.15,757.95 554.80,760.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" shape="560.40,754.80 539.60,754.80"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" shape="560.40,751.60 539.60,751.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="5.01" shape="560.40,751.60 555.44,750.89"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" shape="555.44,750.89 555.15,750.85 551.40,748.60 549.15,744.85 548.40,739.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" shape="554.80,739.60 555.15,742.05 556.20,743.80 557.95,744.85 560.40,745.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" shape="554.80,739.60 554.80,760.40"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" shape="551.60,739.60 551.60,760.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" shape="551.60,739.60 550.89,744.56"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="14.34" shape="550.89,744.56 550.85,744.85 548.60,748.60 544.85,750.85 539.60,751.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" shape="539.60,745.20 542.05,744.85 543.80,743.80 544.85,742.05 545.20,739.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" shape="539.60,745.20 560.40,745.20"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" shape="539.60,748.40 560.40,748.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="5.01" shape="539.60,748.40 544.56,749.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="9.26" length="14.34" shape="544.56,749.11 544.85,749.15 548.60,751.40 550.85,755.15 551.60,760.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="745.20,160.40 744.85,157.95 743.80,156.20 742.05,155.15 739.60,154.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="20.80" shape="745.20,160.40 745.20,139.60"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="20.80" shape="748.40,160.40 748.40,139.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.26" length="5.01" shape="748.40,160.40 749.11,155.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="9.26" length="14.34" shape="749.11,155.44 749.15,155.15 751.40,151.40 755.15,149.15 760.40,148.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="6.51" length="9.03" shape="760.40,154.80 757.95,155.15 756.20,156.20 755.15,157.95 754.80,160.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="20.80" shape="760.40,154.80 739.60,154.80"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="20.80" shape="760.40,151.60 739.60,151.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.26" length="5.01" shape="760.40,151.60 755.44,150.89"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="9.26" length="14.34" shape="755.44,150.89 755.15,150.85 751.40,148.60 749.15,144.85 748.40,139.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="6.51" length="9.03" shape="754.80,139.60 755.15,142.05 756.20,143.80 757.95,144.85 760.40,145.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="13.89" length="20.80" shape="754.80,139.60 754.80,160.40"/>
        <lane id=":D0_9_1" index="1" speed="13.89" length="20.80" shape="751.60,139.60 751.60,160.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="9.26" length="5.01" shape="751.60,139.60 750.89,144.56"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="9.26" length="14.34" shape="750.89,144.56 750.85,144.85 748.60,148.60 744.85,150.85 739.60,151.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="6.51" length="9.03" shape="739.60,145.20 742.05,144.85 743.80,143.80 744.85,142.05 745.20,139.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="13.89" length="20.80" shape="739.60,145.20 760.40,145.20"/>
        <lane id=":D0_13_1" index="1" speed="13.89" length="20.80" shape="739.60,148.40 760.40,148.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="9.26" length="5.01" shape="739.60,148.40 744.56,149.11"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="9.26" length="14.34" shape="744.56,149.11 744.85,149.15 748.60,151.40 750.85,155.15 751.60,160.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="745.20,360.40 744.85,357.95 743.80,356.20 742.05,355.15 739.60,354.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="745.20,360.40 745.20,339.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="748.40,360.40 748.40,339.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" shape="748.40,360.40 749.11,355.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" shape="749.11,355.44 749.15,355.15 751.40,351.40 755.15,349.15 760.40,348.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" shape="760.40,354.80 757.95,355.15 756.20,356.20 755.15,357.95 754.80,360.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" shape="760.40,354.80 739.60,354.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" shape="760.40,351.60 739.60,351.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="5.01" shape="760.40,351.60 755.44,350.89"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" shape="755.44,350.89 755.15,350.85 751.40,348.60 749.15,344.85 748.40,339.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="754.80,339.60 755.15,342.05 756.20,343.80 757.95,344.85 760.40,345.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" shape="754.80,339.60 754.80,360.40"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" shape="751.60,339.60 751.60,360.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" shape="751.60,339.60 750.89,344.56"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="14.34" shape="750.89,344.56 750.85,344.85 748.60,348.60 744.85,350.85 739.60,351.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" shape="739.60,345.20 742.05,344.85 743.80,343.80 744.85,342.05 745.20,339.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" shape="739.60,345.20 760.40,345.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" shape="739.60,348.40 760.40,348.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="5.01" shape="739.60,348.40 744.56,349.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.26" length="14.34" shape="744.56,349.11 744.85,349.15 748.60,351.40 750.85,355.15 751.60,360.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="745.20,560.40 744.85,557.95 743.80,556.20 742.05,555.15 739.60,554.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="745.20,560.40 745.20,539.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="748.40,560.40 748.40,539.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" shape="748.40,560.40 749.11,555.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" shape="749.11,555.44 749.15,555.15 751.40,551.40 755.15,549.15 760.40,548.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" shape="760.40,554.80 757.95,555.15 756.20,556.20 755.15,557.95 754.80,560.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" shape="760.40,554.80 739.60,554.80"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" shape="760.40,551.60 739.60,551.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="5.01" shape="760.40,551.60 755.44,550.89"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" shape="755.44,550.89 755.15,550.85 751.40,548.60 749.15,544.85 748.40,539.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="754.80,539.60 755.15,542.05 756.20,543.80 757.95,544.85 760.40,545.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" shape="754.80,539.60 754.80,560.40"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" shape="751.60,539.60 751.60,560.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" shape="751.60,539.60 750.89,544.56"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="14.34" shape="750.89,544.56 750.85,544.85 748.60,548.60 744.85,550.85 739.60,551.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" shape="739.60,545.20 742.05,544.85 743.80,543.80 744.85,542.05 745.20,539.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" shape="739.60,545.20 760.40,545.20"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" shape="739.60,548.40 760.40,548.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="5.01" shape="739.60,548.40 744.56,549.11"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="9.26" length="14.34" shape="744.56,549.11 744.85,549.15 748.60,551.40 750.85,555.15 751.60,560.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="745.20,760.40 744.85,757.95 743.80,756.20 742.05,755.15 739.60,754.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" shape="745.20,760.40 745.20,739.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" shape="748.40,760.40 748.40,739.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" shape="748.40,760.40 749.11,755.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.26" length="14.34" shape="749.11,755.44 749.15,755.15 751.40,751.40 755.15,749.15 760.40,748.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="9.03" shape="760.40,754.80 757.95,755.15 756.20,756.20 755.15,757.95 754.80,760.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="20.80" shape="760.40,754.80 739.60,754.80"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="20.80" shape="760.40,751.60 739.60,751.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.26" length="5.01" shape="760.40,751.60 755.44,750.89"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.26" length="14.34" shape="755.44,750.89 755.15,750.85 751.40,748.60 749.15,744.85 748.40,739.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.51" length="9.03" shape="754.80,739.60 755.15,742.05 756.20,743.80 757.95,744.85 760.40,745.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="20.80" shape="754.80,739.60 754.80,760.40"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="20.80" shape="751.60,739.60 751.60,760.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.26" length="5.01" shape="751.60,739.60 750.89,744.56"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="14.34" shape="750.89,744.56 750.85,744.85 748.60,748.60 744.85,750.85 739.60,751.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.51" length="9.03" shape="739.60,745.20 742.05,744.85 743.80,743.80 744.85,742.05 745.20,739.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="20.80" shape="739.60,745.20 760.40,745.20"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="20.80" shape="739.60,748.40 760.40,748.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.26" length="5.01" shape="739.60,748.40 744.56,749.11"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="9.26" length="14.34" shape="744.56,749.11 744.85,749.15 748.60,751.40 750.85,755.15 751.60,760.40"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="179.20" shape="154.80,160.40 154.80,339.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="179.20" shape="151.60,160.40 151.60,339.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="179.20" shape="160.40,145.20 339.60,145.20"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="179.20" shape="160.40,148.40 339.60,148.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="139.60" shape="145.20,139.60 145.20,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="139.60" shape="148.40,139.60 148.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="139.60" shape="139.60,154.80 0.00,154.80"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="139.60" shape="139.60,151.60 0.00,151.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="179.20" shape="145.20,339.60 145.20,160.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="179.20" shape="148.40,339.60 148.40,160.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="179.20" shape="154.80,360.40 154.80,539.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="179.20" shape="151.60,360.40 151.60,539.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="179.20" shape="160.40,345.20 339.60,345.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="179.20" shape="160.40,348.40 339.60,348.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="139.60" shape="139.60,354.80 0.00,354.80"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="139.60" shape="139.60,351.60 0.00,351.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="179.20" shape="145.20,539.60 145.20,360.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="179.20" shape="148.40,539.60 148.40,360.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="179.20" shape="154.80,560.40 154.80,739.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="179.20" shape="151.60,560.40 151.60,739.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="179.20" shape="160.40,545.20 339.60,545.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="179.20" shape="160.40,548.40 339.60,548.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="139.60" shape="139.60,554.80 0.00,554.80"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="139.60" shape="139.60,551.60 0.00,551.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="179.20" shape="145.20,739.60 145.20,560.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="179.20" shape="148.40,739.60 148.40,560.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="179.20" shape="160.40,745.20 339.60,745.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="179.20" shape="160.40,748.40 339.60,748.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="13.89" length="139.60" shape="139.60,754.80 0.00,754.80"/>
        <lane id="A3left3_1" index="1" speed="13.89" length="139.60" shape="139.60,751.60 0.00,751.60"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1">
        <lane id="A3top0_0" index="0" speed="13.89" length="139.60" shape="154.80,760.40 154.80,900.00"/>
        <lane id="A3top0_1" index="1" speed="13.89" length="139.60" shape="151.60,760.40 151.60,900.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="179.20" shape="339.60,154.80 160.40,154.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="179.20" shape="339.60,151.60 160.40,151.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="179.20" shape="354.80,160.40 354.80,339.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="179.20" shape="351.60,160.40 351.60,339.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="179.20" shape="360.40,145.20 539.60,145.20"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="179.20" shape="360.40,148.40 539.60,148.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="139.60" shape="345.20,139.60 345.20,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="139.60" shape="348.40,139.60 348.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="179.20" shape="339.60,354.80 160.40,354.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="179.20" shape="339.60,351.60 160.40,351.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="179.20" shape="345.20,339.60 345.20,160.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="179.20" shape="348.40,339.60 348.40,160.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="179.20" shape="354.80,360.40 354.80,539.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="179.20" shape="351.60,360.40 351.60,539.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="179.20" shape="360.40,345.20 539.60,345.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="179.20" shape="360.40,348.40 539.60,348.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="179.20" shape="339.60,554.80 160.40,554.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="179.20" shape="339.60,551.60 160.40,551.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="179.20" shape="345.20,539.60 345.20,360.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="179.20" shape="348.40,539.60 348.40,360.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="179.20" shape="354.80,560.40 354.80,739.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="179.20" shape="351.60,560.40 351.60,739.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="179.20" shape="360.40,545.20 539.60,545.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="179.20" shape="360.40,548.40 539.60,548.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="179.20" shape="339.60,754.80 160.40,754.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="179.20" shape="339.60,751.60 160.40,751.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="179.20" shape="345.20,739.60 345.20,560.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="179.20" shape="348.40,739.60 348.40,560.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="179.20" shape="360.40,745.20 539.60,745.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="179.20" shape="360.40,748.40 539.60,748.40"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1">
        <lane id="B3top1_0" index="0" speed="13.89" length="139.60" shape="354.80,760.40 354.80,900.00"/>
        <lane id="B3top1_1" index="1" speed="13.89" length="139.60" shape="351.60,760.40 351.60,900.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="179.20" shape="539.60,154.80 360.40,154.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="179.20" shape="539.60,151.60 360.40,151.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="179.20" shape="554.80,160.40 554.80,339.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="179.20" shape="551.60,160.40 551.60,339.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="179.20" shape="560.40,145.20 739.60,145.20"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="179.20" shape="560.40,148.40 739.60,148.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="139.60" shape="545.20,139.60 545.20,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="139.60" shape="548.40,139.60 548.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="179.20" shape="539.60,354.80 360.40,354.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="179.20" shape="539.60,351.60 360.40,351.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="179.20" shape="545.20,339.60 545.20,160.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="179.20" shape="548.40,339.60 548.40,160.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="179.20" shape="554.80,360.40 554.80,539.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="179.20" shape="551.60,360.40 551.60,539.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="179.20" shape="560.40,345.20 739.60,345.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="179.20" shape="560.40,348.40 739.60,348.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="179.20" shape="539.60,554.80 360.40,554.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="179.20" shape="539.60,551.60 360.40,551.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="179.20" shape="545.20,539.60 545.20,360.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="179.20" shape="548.40,539.60 548.40,360.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="179.20" shape="554.80,560.40 554.80,739.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="179.20" shape="551.60,560.40 551.60,739.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="179.20" shape="560.40,545.20 739.60,545.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="179.20" shape="560.40,548.40 739.60,548.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="179.20" shape="539.60,754.80 360.40,754.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="179.20" shape="539.60,751.60 360.40,751.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="179.20" shape="545.20,739.60 545.20,560.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="179.20" shape="548.40,739.60 548.40,560.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="179.20" shape="560.40,745.20 739.60,745.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="179.20" shape="560.40,748.40 739.60,748.40"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1">
        <lane id="C3top2_0" index="0" speed="13.89" length="139.60" shape="554.80,760.40 554.80,900.00"/>
        <lane id="C3top2_1" index="1" speed="13.89" length="139.60" shape="551.60,760.40 551.60,900.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="179.20" shape="739.60,154.80 560.40,154.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="179.20" shape="739.60,151.60 560.40,151.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="179.20" shape="754.80,160.40 754.80,339.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="179.20" shape="751.60,160.40 751.60,339.60"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="139.60" shape="745.20,139.60 745.20,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="139.60" shape="748.40,139.60 748.40,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1">
        <lane id="D0right0_0" index="0" speed="13.89" length="139.60" shape="760.40,145.20 900.00,145.20"/>
        <lane id="D0right0_1" index="1" speed="13.89" length="139.60" shape="760.40,148.40 900.00,148.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="179.20" shape="739.60,354.80 560.40,354.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="179.20" shape="739.60,351.60 560.40,351.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="179.20" shape="745.20,339.60 745.20,160.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="179.20" shape="748.40,339.60 748.40,160.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="179.20" shape="754.80,360.40 754.80,539.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="179.20" shape="751.60,360.40 751.60,539.60"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1">
        <lane id="D1right1_0" index="0" speed="13.89" length="139.60" shape="760.40,345.20 900.00,345.20"/>
        <lane id="D1right1_1" index="1" speed="13.89" length="139.60" shape="760.40,348.40 900.00,348.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="179.20" shape="739.60,554.80 560.40,554.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="179.20" shape="739.60,551.60 560.40,551.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="179.20" shape="745.20,539.60 745.20,360.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="179.20" shape="748.40,539.60 748.40,360.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="179.20" shape="754.80,560.40 754.80,739.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="179.20" shape="751.60,560.40 751.60,739.60"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1">
        <lane id="D2right2_0" index="0" speed="13.89" length="139.60" shape="760.40,545.20 900.00,545.20"/>
        <lane id="D2right2_1" index="1" speed="13.89" length="139.60" shape="760.40,548.40 900.00,548.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="179.20" shape="739.60,754.80 560.40,754.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="179.20" shape="739.60,751.60 560.40,751.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="179.20" shape="745.20,739.60 745.20,560.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="179.20" shape="748.40,739.60 748.40,560.40"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1">
        <lane id="D3right3_0" index="0" speed="13.89" length="139.60" shape="760.40,745.20 900.00,745.20"/>
        <lane id="D3right3_1" index="1" speed="13.89" length="139.60" shape="760.40,748.40 900.00,748.40"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1">
        <lane id="D3top3_0" index="0" speed="13.89" length="139.60" shape="754.80,760.40 754.80,900.00"/>
        <lane id="D3top3_1" index="1" speed="13.89" length="139.60" shape="751.60,760.40 751.60,900.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="139.60" shape="154.80,0.00 154.80,139.60"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="139.60" shape="151.60,0.00 151.60,139.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="139.60" shape="354.80,0.00 354.80,139.60"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="139.60" shape="351.60,0.00 351.60,139.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="139.60" shape="554.80,0.00 554.80,139.60"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="139.60" shape="551.60,0.00 551.60,139.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="139.60" shape="754.80,0.00 754.80,139.60"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="139.60" shape="751.60,0.00 751.60,139.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="139.60" shape="0.00,145.20 139.60,145.20"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="139.60" shape="0.00,148.40 139.60,148.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="139.60" shape="0.00,345.20 139.60,345.20"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="139.60" shape="0.00,348.40 139.60,348.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="139.60" shape="0.00,545.20 139.60,545.20"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="139.60" shape="0.00,548.40 139.60,548.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="13.89" length="139.60" shape="0.00,745.20 139.60,745.20"/>
        <lane id="left3A3_1" index="1" speed="13.89" length="139.60" shape="0.00,748.40 139.60,748.40"/>
    </edge>
    <edge id="right0D0" from="right0" to="D0" priority="-1">
        <lane id="right0D0_0" index="0" speed="13.89" length="139.60" shape="900.00,154.80 760.40,154.80"/>
        <lane id="right0D0_1" index="1" speed="13.89" length="139.60" shape="900.00,151.60 760.40,151.60"/>
    </edge>
    <edge id="right1D1" from="right1" to="D1" priority="-1">
        <lane id="right1D1_0" index="0" speed="13.89" length="139.60" shape="900.00,354.80 760.40,354.80"/>
        <lane id="right1D1_1" index="1" speed="13.89" length="139.60" shape="900.00,351.60 760.40,351.60"/>
    </edge>
    <edge id="right2D2" from="right2" to="D2" priority="-1">
        <lane id="right2D2_0" index="0" speed="13.89" length="139.60" shape="900.00,554.80 760.40,554.80"/>
        <lane id="right2D2_1" index="1" speed="13.89" length="139.60" shape="900.00,551.60 760.40,551.60"/>
    </edge>
    <edge id="right3D3" from="right3" to="D3" priority="-1">
        <lane id="right3D3_0" index="0" speed="13.89" length="139.60" shape="900.00,754.80 760.40,754.80"/>
        <lane id="right3D3_1" index="1" speed="13.89" length="139.60" shape="900.00,751.60 760.40,751.60"/>
    </edge>
    <edge id="top0A3" from="top0" to="A3" priority="-1">
        <lane id="top0A3_0" index="0" speed="13.89" length="139.60" shape="145.20,900.00 145.20,760.40"/>
        <lane id="top0A3_1" index="1" speed="13.89" length="139.60" shape="148.40,900.00 148.40,760.40"/>
    </edge>
    <edge id="top1B3" from="top1" to="B3" priority="-1">
        <lane id="top1B3_0" index="0" speed="13.89" length="139.60" shape="345.20,900.00 345.20,760.40"/>
        <lane id="top1B3_1" index="1" speed="13.89" length="139.60" shape="348.40,900.00 348.40,760.40"/>
    </edge>
    <edge id="top2C3" from="top2" to="C3" priority="-1">
        <lane id="top2C3_0" index="0" speed="13.89" length="139.60" shape="545.20,900.00 545.20,760.40"/>
        <lane id="top2C3_1" index="1" speed="13.89" length="139.60" shape="548.40,900.00 548.40,760.40"/>
    </edge>
    <edge id="top3D3" from="top3" to="D3" priority="-1">
        <lane id="top3D3_0" index="0" speed="13.89" length="139.60" shape="745.20,900.00 745.20,760.40"/>
        <lane id="top3D3_1" index="1" speed="13.89" length="139.60" shape="748.40,900.00 748.40,760.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="150.00" y="150.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_17_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_18_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_19_0" shape="143.60,160.40 156.40,160.40 156.84,158.18 157.40,157.40 158.18,156.84 159.18,156.51 160.40,156.40 160.40,143.60 158.18,143.16 157.40,142.60 156.84,141.82 156.51,140.82 156.40,139.60 143.60,139.60 143.16,141.82 142.60,142.60 141.82,143.16 140.82,143.49 139.60,143.60 139.60,156.40 141.82,156.84 142.60,157.40 143.16,158.18 143.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A1" type="traffic_light" x="150.00" y="350.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="143.60,360.40 156.40,360.40 156.84,358.18 157.40,357.40 158.18,356.84 159.18,356.51 160.40,356.40 160.40,343.60 158.18,343.16 157.40,342.60 156.84,341.82 156.51,340.82 156.40,339.60 143.60,339.60 143.16,341.82 142.60,342.60 141.82,343.16 140.82,343.49 139.60,343.60 139.60,356.40 141.82,356.84 142.60,357.40 143.16,358.18 143.49,359.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="150.00" y="550.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_17_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_18_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_19_0" shape="143.60,560.40 156.40,560.40 156.84,558.18 157.40,557.40 158.18,556.84 159.18,556.51 160.40,556.40 160.40,543.60 158.18,543.16 157.40,542.60 156.84,541.82 156.51,540.82 156.40,539.60 143.60,539.60 143.16,541.82 142.60,542.60 141.82,543.16 140.82,543.49 139.60,543.60 139.60,556.40 141.82,556.84 142.60,557.40 143.16,558.18 143.49,559.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light" x="150.00" y="750.00" incLanes="top0A3_0 top0A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 left3A3_0 left3A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_16_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_17_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_18_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_19_0" shape="143.60,760.40 156.40,760.40 156.84,758.18 157.40,757.40 158.18,756.84 159.18,756.51 160.40,756.40 160.40,743.60 158.18,743.16 157.40,742.60 156.84,741.82 156.51,740.82 156.40,739.60 143.60,739.60 143.16,741.82 142.60,742.60 141.82,743.16 140.82,743.49 139.60,743.60 139.60,756.40 141.82,756.84 142.60,757.40 143.16,758.18 143.49,759.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B0" type="traffic_light" x="350.00" y="150.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_17_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_18_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_19_0" shape="343.60,160.40 356.40,160.40 356.84,158.18 357.40,157.40 358.18,156.84 359.18,156.51 360.40,156.40 360.40,143.60 358.18,143.16 357.40,142.60 356.84,141.82 356.51,140.82 356.40,139.60 343.60,139.60 343.16,141.82 342.60,142.60 341.82,143.16 340.82,143.49 339.60,143.60 339.60,156.40 341.82,156.84 342.60,157.40 343.16,158.18 343.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="350.00" y="350.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="343.60,360.40 356.40,360.40 356.84,358.18 357.40,357.40 358.18,356.84 359.18,356.51 360.40,356.40 360.40,343.60 358.18,343.16 357.40,342.60 356.84,341.82 356.51,340.82 356.40,339.60 343.60,339.60 343.16,341.82 342.60,342.60 341.82,343.16 340.82,343.49 339.60,343.60 339.60,356.40 341.82,356.84 342.60,357.40 343.16,358.18 343.49,359.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="350.00" y="550.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="343.60,560.40 356.40,560.40 356.84,558.18 357.40,557.40 358.18,556.84 359.18,556.51 360.40,556.40 360.40,543.60 358.18,543.16 357.40,542.60 356.84,541.82 356.51,540.82 356.40,539.60 343.60,539.60 343.16,541.82 342.60,542.60 341.82,543.16 340.82,543.49 339.60,543.60 339.60,556.40 341.82,556.84 342.60,557.40 343.16,558.18 343.49,559.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="350.00" y="750.00" incLanes="top1B3_0 top1B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_18_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="343.60,760.40 356.40,760.40 356.84,758.18 357.40,757.40 358.18,756.84 359.18,756.51 360.40,756.40 360.40,743.60 358.18,743.16 357.40,742.60 356.84,741.82 356.51,740.82 356.40,739.60 343.60,739.60 343.16,741.82 342.60,742.60 341.82,743.16 340.82,743.49 339.60,743.60 339.60,756.40 341.82,756.84 342.60,757.40 343.16,758.18 343.49,759.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light" x="550.00" y="150.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_17_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_18_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_19_0" shape="543.60,160.40 556.40,160.40 556.84,158.18 557.40,157.40 558.18,156.84 559.18,156.51 560.40,156.40 560.40,143.60 558.18,143.16 557.40,142.60 556.84,141.82 556.51,140.82 556.40,139.60 543.60,139.60 543.16,141.82 542.60,142.60 541.82,143.16 540.82,143.49 539.60,143.60 539.60,156.40 541.82,156.84 542.60,157.40 543.16,158.18 543.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="550.00" y="350.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="543.60,360.40 556.40,360.40 556.84,358.18 557.40,357.40 558.18,356.84 559.18,356.51 560.40,356.40 560.40,343.60 558.18,343.16 557.40,342.60 556.84,341.82 556.51,340.82 556.40,339.60 543.60,339.60 543.16,341.82 542.60,342.60 541.82,343.16 540.82,343.49 539.60,343.60 539.60,356.40 541.82,356.84 542.60,357.40 543.16,358.18 543.49,359.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="550.00" y="550.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="543.60,560.40 556.40,560.40 556.84,558.18 557.40,557.40 558.18,556.84 559.18,556.51 560.40,556.40 560.40,543.60 558.18,543.16 557.40,542.60 556.84,541.82 556.51,540.82 556.40,539.60 543.60,539.60 543.16,541.82 542.60,542.60 541.82,543.16 540.82,543.49 539.60,543.60 539.60,556.40 541.82,556.84 542.60,557.40 543.16,558.18 543.49,559.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="550.00" y="750.00" incLanes="top2C3_0 top2C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_18_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="543.60,760.40 556.40,760.40 556.84,758.18 557.40,757.40 558.18,756.84 559.18,756.51 560.40,756.40 560.40,743.60 558.18,743.16 557.40,742.60 556.84,741.82 556.51,740.82 556.40,739.60 543.60,739.60 543.16,741.82 542.60,742.60 541.82,743.16 540.82,743.49 539.60,743.60 539.60,756.40 541.82,756.84 542.60,757.40 543.16,758.18 543.49,759.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D0" type="traffic_light" x="750.00" y="150.00" incLanes="D1D0_0 D1D0_1 right0D0_0 right0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_17_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_18_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_19_0" shape="743.60,160.40 756.40,160.40 756.84,158.18 757.40,157.40 758.18,156.84 759.18,156.51 760.40,156.40 760.40,143.60 758.18,143.16 757.40,142.60 756.84,141.82 756.51,140.82 756.40,139.60 743.60,139.60 743.16,141.82 742.60,142.60 741.82,143.16 740.82,143.49 739.60,143.60 739.60,156.40 741.82,156.84 742.60,157.40 743.16,158.18 743.49,159.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="750.00" y="350.00" incLanes="D2D1_0 D2D1_1 right1D1_0 right1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="743.60,360.40 756.40,360.40 756.84,358.18 757.40,357.40 758.18,356.84 759.18,356.51 760.40,356.40 760.40,343.60 758.18,343.16 757.40,342.60 756.84,341.82 756.51,340.82 756.40,339.60 743.60,339.60 743.16,341.82 742.60,342.60 741.82,343.16 740.82,343.49 739.60,343.60 739.60,356.40 741.82,356.84 742.60,357.40 743.16,358.18 743.49,359.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="750.00" y="550.00" incLanes="D3D2_0 D3D2_1 right2D2_0 right2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_17_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_18_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_19_0" shape="743.60,560.40 756.40,560.40 756.84,558.18 757.40,557.40 758.18,556.84 759.18,556.51 760.40,556.40 760.40,543.60 758.18,543.16 757.40,542.60 756.84,541.82 756.51,540.82 756.40,539.60 743.60,539.60 743.16,541.82 742.60,542.60 741.82,543.16 740.82,543.49 739.60,543.60 739.60,556.40 741.82,556.84 742.60,557.40 743.16,558.18 743.49,559.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="750.00" y="750.00" incLanes="top3D3_0 top3D3_1 right3D3_0 right3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_17_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_18_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_19_0" shape="743.60,760.40 756.40,760.40 756.84,758.18 757.40,757.40 758.18,756.84 759.18,756.51 760.40,756.40 760.40,743.60 758.18,743.16 757.40,742.60 756.84,741.82 756.51,740.82 756.40,739.60 743.60,739.60 743.16,741.82 742.60,742.60 741.82,743.16 740.82,743.49 739.60,743.60 739.60,756.40 741.82,756.84 742.60,757.40 743.16,758.18 743.49,759.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="150.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="150.00,0.00 143.60,0.00 150.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="350.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="350.00,0.00 343.60,0.00 350.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="550.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="550.00,0.00 543.60,0.00 550.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="750.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="750.00,0.00 743.60,0.00 750.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="150.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,150.00 0.00,156.40 0.00,150.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="350.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,350.00 0.00,356.40 0.00,350.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="550.00" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,550.00 0.00,556.40 0.00,550.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="750.00" incLanes="A3left3_0 A3left3_1" intLanes="" shape="0.00,750.00 0.00,756.40 0.00,750.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="900.00" y="150.00" incLanes="D0right0_0 D0right0_1" intLanes="" shape="900.00,150.00 900.00,143.60 900.00,150.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="900.00" y="350.00" incLanes="D1right1_0 D1right1_1" intLanes="" shape="900.00,350.00 900.00,343.60 900.00,350.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="900.00" y="550.00" incLanes="D2right2_0 D2right2_1" intLanes="" shape="900.00,550.00 900.00,543.60 900.00,550.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="900.00" y="750.00" incLanes="D3right3_0 D3right3_1" intLanes="" shape="900.00,750.00 900.00,743.60 900.00,750.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="150.00" y="900.00" incLanes="A3top0_0 A3top0_1" intLanes="" shape="150.00,900.00 156.40,900.00 150.00,900.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="350.00" y="900.00" incLanes="B3top1_0 B3top1_1" intLanes="" shape="350.00,900.00 356.40,900.00 350.00,900.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="550.00" y="900.00" incLanes="C3top2_0 C3top2_1" intLanes="" shape="550.00,900.00 556.40,900.00 550.00,900.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="750.00" y="900.00" incLanes="D3top3_0 D3top3_1" intLanes="" shape="750.00,900.00 756.40,900.00 750.00,900.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="149.11" y="155.44" incLanes=":A0_3_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="155.44" y="150.89" incLanes=":A0_7_0 left0A0_0 left0A0_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1"/>
    <junction id=":A0_18_0" type="internal" x="150.89" y="144.56" incLanes=":A0_11_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_19_0" type="internal" x="144.56" y="149.11" incLanes=":A0_15_0 B0A0_0 B0A0_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0"/>
    <junction id=":A1_16_0" type="internal" x="149.11" y="355.44" incLanes=":A1_3_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="155.44" y="350.89" incLanes=":A1_7_0 left1A1_0 left1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="150.89" y="344.56" incLanes=":A1_11_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="144.56" y="349.11" incLanes=":A1_15_0 B1A1_0 B1A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":A2_16_0" type="internal" x="149.11" y="555.44" incLanes=":A2_3_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="155.44" y="550.89" incLanes=":A2_7_0 left2A2_0 left2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1"/>
    <junction id=":A2_18_0" type="internal" x="150.89" y="544.56" incLanes=":A2_11_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_19_0" type="internal" x="144.56" y="549.11" incLanes=":A2_15_0 B2A2_0 B2A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0"/>
    <junction id=":A3_16_0" type="internal" x="149.11" y="755.44" incLanes=":A3_3_0 A2A3_0 A2A3_1" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_17_0" type="internal" x="155.44" y="750.89" incLanes=":A3_7_0 left3A3_0 left3A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_9_0 :A3_9_1 :A3_11_0 :A3_12_0 :A3_13_0 :A3_13_1"/>
    <junction id=":A3_18_0" type="internal" x="150.89" y="744.56" incLanes=":A3_11_0 top0A3_0 top0A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_19_0" type="internal" x="144.56" y="749.11" incLanes=":A3_15_0 B3A3_0 B3A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_9_0 :A3_9_1 :A3_11_0"/>
    <junction id=":B0_16_0" type="internal" x="349.11" y="155.44" incLanes=":B0_3_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="355.44" y="150.89" incLanes=":B0_7_0 A0B0_0 A0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1"/>
    <junction id=":B0_18_0" type="internal" x="350.89" y="144.56" incLanes=":B0_11_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_19_0" type="internal" x="344.56" y="149.11" incLanes=":B0_15_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0"/>
    <junction id=":B1_16_0" type="internal" x="349.11" y="355.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="355.44" y="350.89" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="350.89" y="344.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="344.56" y="349.11" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="349.11" y="555.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="355.44" y="550.89" incLanes=":B2_7_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="350.89" y="544.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="344.56" y="549.11" incLanes=":B2_15_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="349.11" y="755.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="355.44" y="750.89" incLanes=":B3_7_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="350.89" y="744.56" incLanes=":B3_11_0 top1B3_0 top1B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="344.56" y="749.11" incLanes=":B3_15_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0"/>
    <junction id=":C0_16_0" type="internal" x="549.11" y="155.44" incLanes=":C0_3_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="555.44" y="150.89" incLanes=":C0_7_0 B0C0_0 B0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1"/>
    <junction id=":C0_18_0" type="internal" x="550.89" y="144.56" incLanes=":C0_11_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_19_0" type="internal" x="544.56" y="149.11" incLanes=":C0_15_0 D0C0_0 D0C0_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0"/>
    <junction id=":C1_16_0" type="internal" x="549.11" y="355.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="555.44" y="350.89" incLanes=":C1_7_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="550.89" y="344.56" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="544.56" y="349.11" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="549.11" y="555.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="555.44" y="550.89" incLanes=":C2_7_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="550.89" y="544.56" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="544.56" y="549.11" incLanes=":C2_15_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="549.11" y="755.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="555.44" y="750.89" incLanes=":C3_7_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="550.89" y="744.56" incLanes=":C3_11_0 top2C3_0 top2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="544.56" y="749.11" incLanes=":C3_15_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0"/>
    <junction id=":D0_16_0" type="internal" x="749.11" y="155.44" incLanes=":D0_3_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="755.44" y="150.89" incLanes=":D0_7_0 C0D0_0 C0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_9_0 :D0_9_1 :D0_11_0 :D0_12_0 :D0_13_0 :D0_13_1"/>
    <junction id=":D0_18_0" type="internal" x="750.89" y="144.56" incLanes=":D0_11_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_19_0" type="internal" x="744.56" y="149.11" incLanes=":D0_15_0 right0D0_0 right0D0_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_9_0 :D0_9_1 :D0_11_0"/>
    <junction id=":D1_16_0" type="internal" x="749.11" y="355.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="755.44" y="350.89" incLanes=":D1_7_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="750.89" y="344.56" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="744.56" y="349.11" incLanes=":D1_15_0 right1D1_0 right1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="749.11" y="555.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="755.44" y="550.89" incLanes=":D2_7_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1"/>
    <junction id=":D2_18_0" type="internal" x="750.89" y="544.56" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_19_0" type="internal" x="744.56" y="549.11" incLanes=":D2_15_0 right2D2_0 right2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0"/>
    <junction id=":D3_16_0" type="internal" x="749.11" y="755.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="755.44" y="750.89" incLanes=":D3_7_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1"/>
    <junction id=":D3_18_0" type="internal" x="750.89" y="744.56" incLanes=":D3_11_0 top3D3_0 top3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_19_0" type="internal" x="744.56" y="749.11" incLanes=":D3_15_0 right3D3_0 right3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="r" state="O"/>
    <connection from="A2A3" to="A3top0" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="s" state="O"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="1" via=":A3_9_1" tl="A3" linkIndex="10" dir="s" state="O"/>
    <connection from="A2A3" to="A3left3" fromLane="1" toLane="1" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="O"/>
    <connection from="B2B3" to="B3top1" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="O"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_5_1" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_7_0" tl="A3" linkIndex="7" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_12_0" tl="D0" linkIndex="12" dir="r" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="0" toLane="0" via=":D0_13_0" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="1" via=":D0_13_1" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="O"/>
    <connection from="C2C3" to="C3top2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="O"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="0" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="1" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3top1" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="0" toLane="0" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="D0D1" to="D1right1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="D1D0" to="D0right0" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2right2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1right1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3right3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="O"/>
    <connection from="D2D3" to="D3top3" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="O"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="1" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D3C3" to="C3top2" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2right2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0right0" fromLane="0" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_1" tl="D0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_12_0" tl="A3" linkIndex="12" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_13_0" tl="A3" linkIndex="13" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_13_1" tl="A3" linkIndex="14" dir="s" state="o"/>
    <connection from="left3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_15_0" tl="A3" linkIndex="15" dir="l" state="o"/>
    <connection from="right0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="right2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="right3D3" to="D3top3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="right3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A3" to="A3B3" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="top2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="top3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="1" via=":A0_18_0" dir="l" state="m"/>
    <connection from=":A0_18" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="1" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="1" via=":A2_18_0" dir="l" state="m"/>
    <connection from=":A2_18" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="1" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="1" via=":A3_16_0" dir="l" state="m"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_4" to="A3top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A2" fromLane="0" toLane="1" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3left3" fromLane="0" toLane="1" via=":A3_18_0" dir="l" state="m"/>
    <connection from=":A3_18" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_15" to="A3top0" fromLane="0" toLane="1" via=":A3_19_0" dir="l" state="m"/>
    <connection from=":A3_19" to="A3top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_18_0" dir="l" state="m"/>
    <connection from=":B0_18" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3top1" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_18_0" dir="l" state="m"/>
    <connection from=":C0_18" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="1" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3top2" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0right0" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_8" to="D0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_18_0" dir="l" state="m"/>
    <connection from=":D0_18" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_13" to="D0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1right1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2right2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3right3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_18_0" dir="l" state="m"/>
    <connection from=":D3_18" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3right3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3top3" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3top3" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
