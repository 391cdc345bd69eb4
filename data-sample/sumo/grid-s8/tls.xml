<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T23:57:19.537302+00:00 by Eclipse SUMO sumo 1.28.0
<sumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="/work/main/data-sample/sumo/grid-s8/net.net.xml"/>
        <route-files value="/work/main/data-sample/sumo/grid-s8/routes.rou.xml"/>
        <additional-files value="/tmp/tmp.dJGf1wTwNq.add.xml"/>
    </input>

    <output>
        <fcd-output value="/work/main/data-sample/sumo/grid-s8/fcd.xml.gz"/>
        <fcd-output.acceleration value="true"/>
        <fcd-output.attributes value="x,y,angle,type,speed,lane,acceleration"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="260.0"/>
        <step-length value="0.1"/>
    </time>

    <processing>
        <time-to-teleport value="60"/>
    </processing>

    <report>
        <no-warnings value="true"/>
        <duration-log.statistics value="false"/>
        <no-step-log value="true"/>
    </report>

    <fcd_device>
        <device.fcd.begin value="60"/>
    </fcd_device>

    <random_number>
        <seed value="8"/>
    </random_number>

</sumoConfiguration>
-->

<tlsStates xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsstates_file.xsd">
    <tlsState time="0.00" id="A0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="A2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="B2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="D2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="D3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="D1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="B1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="D0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="C3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="A1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="B0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="C2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="C1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="A3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="C0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="0.00" id="B3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="42.00" id="A0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="A2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="B2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="D2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="D3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="D1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="B1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="D0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="C3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="A1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="B0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="C2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="C1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="A3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="C0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="42.00" id="B3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="45.00" id="A0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="A2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="B2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="D2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="D3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="D1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="B1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="D0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="C3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="A1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="B0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="C2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="C1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="A3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="C0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="45.00" id="B3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="87.00" id="A0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="A2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="B2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="D2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="D3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="D1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="B1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="D0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="C3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="A1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="B0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="C2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="C1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="A3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="C0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="87.00" id="B3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="90.00" id="A0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="A2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="B2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="D2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="D3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="D1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="B1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="D0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="C3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="A1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="B0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="C2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="C1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="A3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="C0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="90.00" id="B3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="132.00" id="A0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="A2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="B2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="D2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="D3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="D1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="B1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="D0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="C3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="A1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="B0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="C2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="C1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="A3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="C0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="132.00" id="B3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="135.00" id="A0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="A2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="B2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="D2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="D3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="D1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="B1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="D0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="C3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="A1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="B0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="C2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="C1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="A3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="C0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="135.00" id="B3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="177.00" id="A0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="A2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="B2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="D2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="D3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="D1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="B1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="D0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="C3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="A1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="B0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="C2" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="C1" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="A3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="C0" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="177.00" id="B3" programID="0" phase="3" state="rrrryyyyrrrryyyy"/>
    <tlsState time="180.00" id="A0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="A2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="B2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="D2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="D3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="D1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="B1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="D0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="C3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="A1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="B0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="C2" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="C1" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="A3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="C0" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="180.00" id="B3" programID="0" phase="0" state="GGGgrrrrGGGgrrrr"/>
    <tlsState time="222.00" id="A0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="A2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="B2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="D2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="D3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="D1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="B1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="D0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="C3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="A1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="B0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="C2" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="C1" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="A3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="C0" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="222.00" id="B3" programID="0" phase="1" state="yyyyrrrryyyyrrrr"/>
    <tlsState time="225.00" id="A0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="A2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="B2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="D2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="D3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="D1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="B1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="D0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="C3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="A1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="B0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="C2" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="C1" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="A3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="C0" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
    <tlsState time="225.00" id="B3" programID="0" phase="2" state="rrrrGGGgrrrrGGGg"/>
</tlsStates>
