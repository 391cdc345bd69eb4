<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 23:08:50.786173 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/work/main/data-sample/sumo/grid-s2/net.net.xml"/>
    <output-trip-file value="/work/main/data-sample/sumo/grid-s2/trips.trips.xml"/>
    <route-file value="/work/main/data-sample/sumo/grid-s2/routes.rou.xml"/>
    <prefix value="veh"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="5"/>
    <seed value="2"/>
    <min-distance value="300.0"/>
    <end value="260.0"/>
    <period value="0.8"/>
</configuration>
-->

<!-- generated on 2026-12-21T23:08:50.730098+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/work/main/data-sample/sumo/grid-s2/net.net.xml"/>
        <route-files value="/work/main/data-sample/sumo/grid-s2/trips.trips.xml"/>
    </input>

    <output>
        <output-file value="/work/main/data-sample/sumo/grid-s2/routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="veh_passenger" vClass="passenger"/>
    <vehicle id="parked0" depart="0.00" departPos="113.6" departSpeed="0">
        <route edges="D1right1"/>
        <stop lane="D1right1_0" endPos="118.6" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked1" depart="0.00" departPos="97.8" departSpeed="0">
        <route edges="D1D2"/>
        <stop lane="D1D2_0" endPos="102.8" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked2" depart="0.00" departPos="118.0" departSpeed="0">
        <route edges="C0D0"/>
        <stop lane="C0D0_0" endPos="123.0" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked3" depart="0.00" departPos="96.9" departSpeed="0">
        <route edges="left2A2"/>
        <stop lane="left2A2_0" endPos="101.9" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked4" depart="0.00" departPos="126.4" departSpeed="0">
        <route edges="B3B2"/>
        <stop lane="B3B2_0" endPos="131.4" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked5" depart="0.00" departPos="31.6" departSpeed="0">
        <route edges="A2B2"/>
        <stop lane="A2B2_0" endPos="36.6" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked6" depart="0.00" departPos="72.0" departSpeed="0">
        <route edges="C2D2"/>
        <stop lane="C2D2_0" endPos="77.0" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked7" depart="0.00" departPos="63.4" departSpeed="0">
        <route edges="left2A2"/>
        <stop lane="left2A2_0" endPos="68.4" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked8" depart="0.00" departPos="75.4" departSpeed="0">
        <route edges="B0C0"/>
        <stop lane="B0C0_0" endPos="80.4" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle id="parked9" depart="0.00" departPos="62.0" departSpeed="0">
        <route edges="D0D1"/>
        <stop lane="D0D1_0" endPos="67.0" duration="1000000" parking="true"/>
    </vehicle>
    <vehicle speedFactor="0.601" id="veh0" type="veh_passenger" depart="0.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="1.291" id="veh1" type="veh_passenger" depart="0.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="1.090" id="veh2" type="veh_passenger" depart="1.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.654" id="veh3" type="veh_passenger" depart="2.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle speedFactor="1.182" id="veh4" type="veh_passenger" depart="3.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="0.973" id="veh5" type="veh_passenger" depart="4.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="1.067" id="veh6" type="veh_passenger" depart="4.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.776" id="veh7" type="veh_passenger" depart="5.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.577" id="veh8" type="veh_passenger" depart="6.40" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.881" id="veh9" type="veh_passenger" depart="7.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle speedFactor="0.544" id="veh10" type="veh_passenger" depart="8.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.857" id="veh11" type="veh_passenger" depart="8.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.420" id="veh12" type="veh_passenger" depart="9.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.738" id="veh13" type="veh_passenger" depart="10.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.726" id="veh14" type="veh_passenger" depart="11.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle speedFactor="0.945" id="veh15" type="veh_passenger" depart="12.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle speedFactor="0.713" id="veh16" type="veh_passenger" depart="12.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.631" id="veh17" type="veh_passenger" depart="13.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle speedFactor="0.941" id="veh18" type="veh_passenger" depart="14.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.332" id="veh19" type="veh_passenger" depart="15.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.869" id="veh20" type="veh_passenger" depart="16.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.528" id="veh21" type="veh_passenger" depart="16.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="1.066" id="veh22" type="veh_passenger" depart="17.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="1.226" id="veh23" type="veh_passenger" depart="18.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle speedFactor="0.458" id="veh24" type="veh_passenger" depart="19.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.734" id="veh25" type="veh_passenger" depart="20.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.937" id="veh26" type="veh_passenger" depart="20.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle speedFactor="0.556" id="veh27" type="veh_passenger" depart="21.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.423" id="veh28" type="veh_passenger" depart="22.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.894" id="veh29" type="veh_passenger" depart="23.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.588" id="veh30" type="veh_passenger" depart="24.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.818" id="veh31" type="veh_passenger" depart="24.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="1.130" id="veh32" type="veh_passenger" depart="25.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="1.019" id="veh33" type="veh_passenger" depart="26.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.664" id="veh34" type="veh_passenger" depart="27.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle speedFactor="0.438" id="veh35" type="veh_passenger" depart="28.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.790" id="veh36" type="veh_passenger" depart="28.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.722" id="veh37" type="veh_passenger" depart="29.60" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.990" id="veh38" type="veh_passenger" depart="30.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.715" id="veh39" type="veh_passenger" depart="31.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.717" id="veh40" type="veh_passenger" depart="32.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.964" id="veh41" type="veh_passenger" depart="32.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle speedFactor="0.693" id="veh42" type="veh_passenger" depart="33.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle speedFactor="0.663" id="veh43" type="veh_passenger" depart="34.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.604" id="veh44" type="veh_passenger" depart="35.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="1.086" id="veh45" type="veh_passenger" depart="36.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="1.026" id="veh46" type="veh_passenger" depart="36.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.807" id="veh47" type="veh_passenger" depart="37.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="1.006" id="veh48" type="veh_passenger" depart="38.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.784" id="veh49" type="veh_passenger" depart="39.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.725" id="veh50" type="veh_passenger" depart="40.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle speedFactor="0.742" id="veh51" type="veh_passenger" depart="40.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle speedFactor="0.690" id="veh52" type="veh_passenger" depart="41.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.792" id="veh53" type="veh_passenger" depart="42.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="0.738" id="veh54" type="veh_passenger" depart="43.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.905" id="veh55" type="veh_passenger" depart="44.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.960" id="veh56" type="veh_passenger" depart="44.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle speedFactor="1.044" id="veh57" type="veh_passenger" depart="45.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="1.068" id="veh58" type="veh_passenger" depart="46.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.862" id="veh59" type="veh_passenger" depart="47.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle speedFactor="1.006" id="veh60" type="veh_passenger" depart="48.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.978" id="veh61" type="veh_passenger" depart="48.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle speedFactor="0.849" id="veh62" type="veh_passenger" depart="49.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle speedFactor="0.310" id="veh63" type="veh_passenger" depart="50.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="1.104" id="veh64" type="veh_passenger" depart="51.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle speedFactor="0.443" id="veh65" type="veh_passenger" depart="52.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.661" id="veh66" type="veh_passenger" depart="52.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.578" id="veh67" type="veh_passenger" depart="53.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.911" id="veh68" type="veh_passenger" depart="54.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.689" id="veh69" type="veh_passenger" depart="55.20" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle speedFactor="0.634" id="veh70" type="veh_passenger" depart="56.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle speedFactor="0.784" id="veh71" type="veh_passenger" depart="56.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.554" id="veh72" type="veh_passenger" depart="57.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle speedFactor="0.606" id="veh73" type="veh_passenger" depart="58.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.865" id="veh74" type="veh_passenger" depart="59.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle speedFactor="0.879" id="veh75" type="veh_passenger" depart="60.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="1.151" id="veh76" type="veh_passenger" depart="60.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="1.041" id="veh77" type="veh_passenger" depart="61.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.411" id="veh78" type="veh_passenger" depart="62.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.586" id="veh79" type="veh_passenger" depart="63.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.878" id="veh80" type="veh_passenger" depart="64.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.946" id="veh81" type="veh_passenger" depart="64.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.352" id="veh82" type="veh_passenger" depart="65.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.771" id="veh83" type="veh_passenger" depart="66.40" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.795" id="veh84" type="veh_passenger" depart="67.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="1.169" id="veh85" type="veh_passenger" depart="68.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="1.109" id="veh86" type="veh_passenger" depart="68.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.891" id="veh87" type="veh_passenger" depart="69.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle speedFactor="0.998" id="veh88" type="veh_passenger" depart="70.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.548" id="veh89" type="veh_passenger" depart="71.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.857" id="veh90" type="veh_passenger" depart="72.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.373" id="veh91" type="veh_passenger" depart="72.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.472" id="veh92" type="veh_passenger" depart="73.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.945" id="veh93" type="veh_passenger" depart="74.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.481" id="veh94" type="veh_passenger" depart="75.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle speedFactor="0.980" id="veh95" type="veh_passenger" depart="76.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.893" id="veh96" type="veh_passenger" depart="76.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.529" id="veh97" type="veh_passenger" depart="77.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.609" id="veh98" type="veh_passenger" depart="78.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle speedFactor="0.641" id="veh99" type="veh_passenger" depart="79.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle speedFactor="1.253" id="veh100" type="veh_passenger" depart="80.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.854" id="veh101" type="veh_passenger" depart="80.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.602" id="veh102" type="veh_passenger" depart="81.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="1.127" id="veh103" type="veh_passenger" depart="82.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.832" id="veh104" type="veh_passenger" depart="83.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.904" id="veh105" type="veh_passenger" depart="84.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="1.186" id="veh106" type="veh_passenger" depart="84.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0"/>
    </vehicle>
    <vehicle speedFactor="0.738" id="veh107" type="veh_passenger" depart="85.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="1.083" id="veh108" type="veh_passenger" depart="86.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle speedFactor="0.806" id="veh109" type="veh_passenger" depart="87.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle speedFactor="0.604" id="veh110" type="veh_passenger" depart="88.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.311" id="veh111" type="veh_passenger" depart="88.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle speedFactor="0.915" id="veh112" type="veh_passenger" depart="89.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle speedFactor="0.889" id="veh113" type="veh_passenger" depart="90.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.885" id="veh114" type="veh_passenger" depart="91.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="1.246" id="veh115" type="veh_passenger" depart="92.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle speedFactor="0.684" id="veh116" type="veh_passenger" depart="92.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.882" id="veh117" type="veh_passenger" depart="93.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.326" id="veh118" type="veh_passenger" depart="94.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle speedFactor="0.282" id="veh119" type="veh_passenger" depart="95.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.943" id="veh120" type="veh_passenger" depart="96.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.905" id="veh121" type="veh_passenger" depart="96.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.564" id="veh122" type="veh_passenger" depart="97.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.840" id="veh123" type="veh_passenger" depart="98.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle speedFactor="1.145" id="veh124" type="veh_passenger" depart="99.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.511" id="veh125" type="veh_passenger" depart="100.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.856" id="veh126" type="veh_passenger" depart="100.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.677" id="veh127" type="veh_passenger" depart="101.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle speedFactor="0.989" id="veh128" type="veh_passenger" depart="102.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="1.048" id="veh129" type="veh_passenger" depart="103.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.252" id="veh130" type="veh_passenger" depart="104.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.974" id="veh131" type="veh_passenger" depart="104.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle speedFactor="0.982" id="veh132" type="veh_passenger" depart="105.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.665" id="veh133" type="veh_passenger" depart="106.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.507" id="veh134" type="veh_passenger" depart="107.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.613" id="veh135" type="veh_passenger" depart="108.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="1.098" id="veh136" type="veh_passenger" depart="108.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="1.005" id="veh137" type="veh_passenger" depart="109.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="1.063" id="veh138" type="veh_passenger" depart="110.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.595" id="veh139" type="veh_passenger" depart="111.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle speedFactor="0.784" id="veh140" type="veh_passenger" depart="112.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle speedFactor="0.999" id="veh141" type="veh_passenger" depart="112.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="1.055" id="veh142" type="veh_passenger" depart="113.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.939" id="veh143" type="veh_passenger" depart="114.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.672" id="veh144" type="veh_passenger" depart="115.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.409" id="veh145" type="veh_passenger" depart="116.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="1.066" id="veh146" type="veh_passenger" depart="116.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.932" id="veh147" type="veh_passenger" depart="117.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.788" id="veh148" type="veh_passenger" depart="118.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.360" id="veh149" type="veh_passenger" depart="119.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle speedFactor="0.865" id="veh150" type="veh_passenger" depart="120.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="1.213" id="veh151" type="veh_passenger" depart="120.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="1.221" id="veh152" type="veh_passenger" depart="121.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="0.739" id="veh153" type="veh_passenger" depart="122.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle speedFactor="0.651" id="veh154" type="veh_passenger" depart="123.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle speedFactor="0.822" id="veh155" type="veh_passenger" depart="124.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle speedFactor="0.749" id="veh156" type="veh_passenger" depart="124.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle speedFactor="0.289" id="veh157" type="veh_passenger" depart="125.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.396" id="veh158" type="veh_passenger" depart="126.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="1.005" id="veh159" type="veh_passenger" depart="127.20" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.331" id="veh160" type="veh_passenger" depart="128.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle speedFactor="0.632" id="veh161" type="veh_passenger" depart="128.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.699" id="veh162" type="veh_passenger" depart="129.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="0.556" id="veh163" type="veh_passenger" depart="130.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle speedFactor="0.592" id="veh164" type="veh_passenger" depart="131.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle speedFactor="0.601" id="veh165" type="veh_passenger" depart="132.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.842" id="veh166" type="veh_passenger" depart="132.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="1.146" id="veh167" type="veh_passenger" depart="133.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.807" id="veh168" type="veh_passenger" depart="134.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle speedFactor="0.810" id="veh169" type="veh_passenger" depart="135.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle speedFactor="0.455" id="veh170" type="veh_passenger" depart="136.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.762" id="veh171" type="veh_passenger" depart="136.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle speedFactor="1.153" id="veh172" type="veh_passenger" depart="137.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.805" id="veh173" type="veh_passenger" depart="138.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.615" id="veh174" type="veh_passenger" depart="139.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.429" id="veh175" type="veh_passenger" depart="140.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="1.054" id="veh176" type="veh_passenger" depart="140.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle speedFactor="0.918" id="veh177" type="veh_passenger" depart="141.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.934" id="veh178" type="veh_passenger" depart="142.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.788" id="veh179" type="veh_passenger" depart="143.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.842" id="veh180" type="veh_passenger" depart="144.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.551" id="veh181" type="veh_passenger" depart="144.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="1.077" id="veh182" type="veh_passenger" depart="145.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.977" id="veh183" type="veh_passenger" depart="146.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle speedFactor="0.613" id="veh184" type="veh_passenger" depart="147.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.640" id="veh185" type="veh_passenger" depart="148.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle speedFactor="0.915" id="veh186" type="veh_passenger" depart="148.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle speedFactor="0.572" id="veh187" type="veh_passenger" depart="149.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle speedFactor="0.629" id="veh188" type="veh_passenger" depart="150.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.554" id="veh189" type="veh_passenger" depart="151.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.600" id="veh190" type="veh_passenger" depart="152.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.578" id="veh191" type="veh_passenger" depart="152.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.925" id="veh192" type="veh_passenger" depart="153.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.397" id="veh193" type="veh_passenger" depart="154.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle speedFactor="0.590" id="veh194" type="veh_passenger" depart="155.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.857" id="veh195" type="veh_passenger" depart="156.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle speedFactor="1.223" id="veh196" type="veh_passenger" depart="156.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="1.159" id="veh197" type="veh_passenger" depart="157.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="0.750" id="veh198" type="veh_passenger" depart="158.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="0.909" id="veh199" type="veh_passenger" depart="159.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle speedFactor="0.567" id="veh200" type="veh_passenger" depart="160.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle speedFactor="0.889" id="veh201" type="veh_passenger" depart="160.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.400" id="veh202" type="veh_passenger" depart="161.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.953" id="veh203" type="veh_passenger" depart="162.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle speedFactor="0.979" id="veh204" type="veh_passenger" depart="163.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.929" id="veh205" type="veh_passenger" depart="164.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="0.602" id="veh206" type="veh_passenger" depart="164.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="1.001" id="veh207" type="veh_passenger" depart="165.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="0.953" id="veh208" type="veh_passenger" depart="166.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle speedFactor="0.404" id="veh209" type="veh_passenger" depart="167.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.463" id="veh210" type="veh_passenger" depart="168.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.341" id="veh211" type="veh_passenger" depart="168.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.792" id="veh212" type="veh_passenger" depart="169.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.804" id="veh213" type="veh_passenger" depart="170.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.819" id="veh214" type="veh_passenger" depart="171.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.479" id="veh215" type="veh_passenger" depart="172.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="0.489" id="veh216" type="veh_passenger" depart="172.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle speedFactor="1.144" id="veh217" type="veh_passenger" depart="173.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.893" id="veh218" type="veh_passenger" depart="174.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.952" id="veh219" type="veh_passenger" depart="175.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.762" id="veh220" type="veh_passenger" depart="176.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle speedFactor="0.375" id="veh221" type="veh_passenger" depart="176.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.823" id="veh222" type="veh_passenger" depart="177.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle speedFactor="0.480" id="veh223" type="veh_passenger" depart="178.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle speedFactor="0.949" id="veh224" type="veh_passenger" depart="179.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.542" id="veh225" type="veh_passenger" depart="180.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.953" id="veh226" type="veh_passenger" depart="180.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle speedFactor="1.012" id="veh227" type="veh_passenger" depart="181.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle speedFactor="0.927" id="veh228" type="veh_passenger" depart="182.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.958" id="veh229" type="veh_passenger" depart="183.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.800" id="veh230" type="veh_passenger" depart="184.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle speedFactor="1.075" id="veh231" type="veh_passenger" depart="184.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.591" id="veh232" type="veh_passenger" depart="185.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.626" id="veh233" type="veh_passenger" depart="186.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.955" id="veh234" type="veh_passenger" depart="187.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle speedFactor="0.863" id="veh235" type="veh_passenger" depart="188.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.829" id="veh236" type="veh_passenger" depart="188.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.642" id="veh237" type="veh_passenger" depart="189.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle speedFactor="0.530" id="veh238" type="veh_passenger" depart="190.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="1.236" id="veh239" type="veh_passenger" depart="191.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="1.099" id="veh240" type="veh_passenger" depart="192.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle speedFactor="0.795" id="veh241" type="veh_passenger" depart="192.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.567" id="veh242" type="veh_passenger" depart="193.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.482" id="veh243" type="veh_passenger" depart="194.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="0.604" id="veh244" type="veh_passenger" depart="195.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.978" id="veh245" type="veh_passenger" depart="196.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.522" id="veh246" type="veh_passenger" depart="196.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.938" id="veh247" type="veh_passenger" depart="197.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle speedFactor="0.841" id="veh248" type="veh_passenger" depart="198.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle speedFactor="1.218" id="veh249" type="veh_passenger" depart="199.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle speedFactor="0.626" id="veh250" type="veh_passenger" depart="200.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.616" id="veh251" type="veh_passenger" depart="200.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="1.019" id="veh252" type="veh_passenger" depart="201.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.972" id="veh253" type="veh_passenger" depart="202.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.736" id="veh254" type="veh_passenger" depart="203.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.685" id="veh255" type="veh_passenger" depart="204.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.997" id="veh256" type="veh_passenger" depart="204.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle speedFactor="0.419" id="veh257" type="veh_passenger" depart="205.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle speedFactor="0.845" id="veh258" type="veh_passenger" depart="206.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.986" id="veh259" type="veh_passenger" depart="207.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.874" id="veh260" type="veh_passenger" depart="208.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.351" id="veh261" type="veh_passenger" depart="208.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.735" id="veh262" type="veh_passenger" depart="209.60" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle speedFactor="0.641" id="veh263" type="veh_passenger" depart="210.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2"/>
    </vehicle>
    <vehicle speedFactor="0.808" id="veh264" type="veh_passenger" depart="211.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.961" id="veh265" type="veh_passenger" depart="212.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.930" id="veh266" type="veh_passenger" depart="212.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="0.496" id="veh267" type="veh_passenger" depart="213.60" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle speedFactor="1.088" id="veh268" type="veh_passenger" depart="214.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle speedFactor="0.728" id="veh269" type="veh_passenger" depart="215.20" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle speedFactor="0.451" id="veh270" type="veh_passenger" depart="216.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="1.236" id="veh271" type="veh_passenger" depart="216.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle speedFactor="1.141" id="veh272" type="veh_passenger" depart="217.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.619" id="veh273" type="veh_passenger" depart="218.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="0.976" id="veh274" type="veh_passenger" depart="219.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle speedFactor="0.370" id="veh275" type="veh_passenger" depart="220.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="1.120" id="veh276" type="veh_passenger" depart="220.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle speedFactor="0.558" id="veh277" type="veh_passenger" depart="221.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.842" id="veh278" type="veh_passenger" depart="222.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.861" id="veh279" type="veh_passenger" depart="223.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="1.263" id="veh280" type="veh_passenger" depart="224.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle speedFactor="1.173" id="veh281" type="veh_passenger" depart="224.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle speedFactor="0.873" id="veh282" type="veh_passenger" depart="225.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle speedFactor="0.421" id="veh283" type="veh_passenger" depart="226.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle speedFactor="0.592" id="veh284" type="veh_passenger" depart="227.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle speedFactor="0.700" id="veh285" type="veh_passenger" depart="228.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.474" id="veh286" type="veh_passenger" depart="228.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="1.053" id="veh287" type="veh_passenger" depart="229.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.289" id="veh288" type="veh_passenger" depart="230.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle speedFactor="0.848" id="veh289" type="veh_passenger" depart="231.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle speedFactor="0.935" id="veh290" type="veh_passenger" depart="232.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle speedFactor="1.091" id="veh291" type="veh_passenger" depart="232.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="1.070" id="veh292" type="veh_passenger" depart="233.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.602" id="veh293" type="veh_passenger" depart="234.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle speedFactor="1.009" id="veh294" type="veh_passenger" depart="235.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.384" id="veh295" type="veh_passenger" depart="236.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle speedFactor="0.519" id="veh296" type="veh_passenger" depart="236.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.670" id="veh297" type="veh_passenger" depart="237.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle speedFactor="0.377" id="veh298" type="veh_passenger" depart="238.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.922" id="veh299" type="veh_passenger" depart="239.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle speedFactor="0.708" id="veh300" type="veh_passenger" depart="240.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle speedFactor="0.614" id="veh301" type="veh_passenger" depart="240.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle speedFactor="1.123" id="veh302" type="veh_passenger" depart="241.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.978" id="veh303" type="veh_passenger" depart="242.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle speedFactor="0.707" id="veh304" type="veh_passenger" depart="243.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.874" id="veh305" type="veh_passenger" depart="244.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle speedFactor="0.482" id="veh306" type="veh_passenger" depart="244.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle speedFactor="0.573" id="veh307" type="veh_passenger" depart="245.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle speedFactor="0.838" id="veh308" type="veh_passenger" depart="246.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle speedFactor="0.920" id="veh309" type="veh_passenger" depart="247.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle speedFactor="1.116" id="veh310" type="veh_passenger" depart="248.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle speedFactor="0.996" id="veh311" type="veh_passenger" depart="248.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle speedFactor="1.159" id="veh312" type="veh_passenger" depart="249.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle speedFactor="0.471" id="veh313" type="veh_passenger" depart="250.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.508" id="veh314" type="veh_passenger" depart="251.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle speedFactor="0.727" id="veh315" type="veh_passenger" depart="252.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle speedFactor="0.991" id="veh316" type="veh_passenger" depart="252.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle speedFactor="0.848" id="veh317" type="veh_passenger" depart="253.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle speedFactor="0.698" id="veh318" type="veh_passenger" depart="254.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle speedFactor="1.043" id="veh319" type="veh_passenger" depart="255.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle speedFactor="0.622" id="veh320" type="veh_passenger" depart="256.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle speedFactor="1.070" id="veh321" type="veh_passenger" depart="256.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle speedFactor="1.192" id="veh322" type="veh_passenger" depart="257.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle speedFactor="0.845" id="veh323" type="veh_passenger" depart="258.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle speedFactor="0.572" id="veh324" type="veh_passenger" depart="259.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
</routes>
