#!/usr/bin/env bash
# Makes one SUMO simulation directory at 10 Hz for `planmae pack --format sumo`.
#
#   scripts/sumo-generate.sh --out DIR [--osm FILE | --grid | --spider] [--seconds S]
#                            [--warmup W] [--period P] [--seed K] [--grid-number N] [--fcd-gz]
#                            [--stops F] [--stop-seconds LO,HI] [--parked N]
#                            [--speed-factors MEAN,DEV,MIN,MAX]
#
# --osm FILE   build the network from an OpenStreetMap extract (netconvert)
# --grid       a netgenerate N x N grid, 2 lanes per direction, traffic lights (default)
# --spider     a netgenerate spider network, 2 lanes per direction, traffic lights
# --seconds S  seconds of FCD recorded (default 150)
# --warmup W   seconds simulated before recording starts, so the network is filled (default 0);
#              vehicles depart all through warm-up and recording
# --period P   mean seconds between two departures (randomTrips.py --period, default 0.5)
# --seed K     seed of randomTrips.py and sumo (default 1)
# --fcd-gz     write fcd.xml.gz instead of fcd.xml
# --stops F    give a fraction F of the vehicles (default 0) one stop of --stop-seconds on the
#              right lane of an inner edge of their route: cars that stand with no red light
#              or leader to explain it, as parked and delivering cars do in real logs
# --stop-seconds LO,HI  range of those stops' durations (default 20,90)
# --parked N   add N cars (default 0) parked at the kerb from the start to the end: they
#              stand with nothing to explain it and stay, as most standing cars of real logs
#              do (parked in the warm-up, which must be 5 s or more, so SUMO's jump to the
#              kerb is not recorded)
# --speed-factors MEAN,DEV,MIN,MAX  each vehicle's factor on the speed limits, a normal
#              distribution cut to [MIN, MAX] (default: SUMO's, 1.0 +- 0.1)
#
# SUMO comes from PyPI (eclipse-sumo) into the project-local .sumo/ virtualenv; nothing else
# is downloaded. The directory then holds net.net.xml, routes.rou.xml (vehicles with edge-list
# routes and the vType), fcd.xml[.gz] and meta.json.
set -euo pipefail

SUMO_VERSION="$(sed -n 's/^SUMO_VERSION="\(.*\)"$/\1/p' "$(dirname "${BASH_SOURCE[0]}")/sumo-install.sh")"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.sumo"

out="" osm="" net_kind="grid" seconds=150 period=0.5 seed=1 fcd_gz=0 grid_number=4 warmup=0
stops=0 stop_seconds="20,90" speed_factors="" parked=0
argv=("$@")
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --osm) osm="$2"; net_kind="osm"; shift 2 ;;
    --grid) net_kind="grid"; shift ;;
    --spider) net_kind="spider"; shift ;;
    --grid-number) grid_number="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --period) period="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --fcd-gz) fcd_gz=1; shift ;;
    --stops) stops="$2"; shift 2 ;;
    --stop-seconds) stop_seconds="$2"; shift 2 ;;
    --speed-factors) speed_factors="$2"; shift 2 ;;
    --parked) parked="$2"; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) echo "sumo-generate: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$out" ]] || { echo "sumo-generate: --out DIR is required" >&2; exit 2; }
[[ "$parked" =~ ^[0-9]+$ ]] || { echo "sumo-generate: --parked must be a number of cars" >&2; exit 2; }
parked=$((10#$parked))
if [[ $parked -gt 0 ]] && awk -v w="$warmup" 'BEGIN { exit !(w < 5) }'; then
  echo "sumo-generate: --parked needs --warmup 5 or more (a parking car's move to the kerb must not be recorded)" >&2; exit 2
fi
if [[ "$net_kind" == osm && ! -f "$osm" ]]; then
  echo "sumo-generate: --osm $osm: no such file" >&2; exit 2
fi

step() { echo "[sumo-generate] $*"; }
trap 'echo "[sumo-generate] failed at line $LINENO: $BASH_COMMAND" >&2' ERR

step "eclipse-sumo $SUMO_VERSION in .sumo/ (scripts/sumo-install.sh)"
SUMO_HOME="$(bash "$ROOT/scripts/sumo-install.sh" --print-home)"
export SUMO_HOME
export PROJ_LIB="$SUMO_HOME/data/proj" PROJ_DATA="$SUMO_HOME/data/proj"
BIN="$SUMO_HOME/bin"
PY="$VENV/bin/python"
version="$("$BIN/sumo" --version | sed -n 1p)"
step "using $version"

mkdir -p "$out"
out="$(cd "$out" && pwd)"
net="$out/net.net.xml"
routes="$out/routes.rou.xml"
fcd="$out/fcd.xml"
[[ $fcd_gz == 1 ]] && fcd="$out/fcd.xml.gz"
rm -f "$out"/fcd.xml "$out"/fcd.xml.gz "$out"/tls.xml "$out"/trips.trips.xml "$out"/*.alt.xml

case "$net_kind" in
  grid)
    step "netgenerate: ${grid_number}x${grid_number} grid, 200 m blocks, 2 lanes, traffic lights -> $net"
    "$BIN/netgenerate" --grid --grid.number "$grid_number" --grid.length 200 \
      --grid.attach-length 150 --default.lanenumber 2 --default.speed 13.89 \
      --tls.guess true --no-turnarounds true --seed "$seed" -o "$net" --no-warnings true ;;
  spider)
    step "netgenerate: spider net, 6 arms x 4 circles, 2 lanes, traffic lights -> $net"
    "$BIN/netgenerate" --spider --spider.arm-number 6 --spider.circle-number 4 \
      --spider.space-radius 150 --default.lanenumber 2 --default.speed 13.89 \
      --tls.guess true --no-turnarounds true --seed "$seed" -o "$net" --no-warnings true ;;
  osm)
    step "netconvert: $osm -> $net"
    "$BIN/netconvert" --osm-files "$osm" -o "$net" --geometry.remove --ramps.guess \
      --junctions.join --tls.guess-signals --tls.discard-simple --tls.join \
      --remove-edges.isolated --keep-edges.components 1 \
      --keep-edges.by-vclass passenger --no-turnarounds true --no-warnings true ;;
esac

end=$(python3 -c "print(float('$warmup') + float('$seconds'))")
step "randomTrips.py: passenger trips every ${period}s until ${end}s, validated routes -> $routes"
"$PY" "$SUMO_HOME/tools/randomTrips.py" -n "$net" -o "$out/trips.trips.xml" -r "$routes" \
  -b 0 -e "$end" -p "$period" --seed "$seed" --fringe-factor 5 --min-distance 300 \
  --vehicle-class passenger --prefix veh --validate \
  --trip-attributes 'departLane="best" departSpeed="max"' >/dev/null
rm -f "$out/trips.trips.xml" "$out"/*.alt.xml

if [[ "$stops" != 0 || -n "$speed_factors" || "$parked" != 0 ]]; then
  step "demand: stops on a fraction ${stops} of the vehicles (${stop_seconds/,/-} s), speed factors ${speed_factors:-from the vType}, $parked cars parked at the kerb"
  # Stops stay on the lane (parking="false"): SUMO moves a parking car to the kerb in one
  # frame, a 3 m jump no logged track has; a car standing in the right lane is passed on the
  # left. A vehicle's speedFactor scales every speed limit for it (SUMO's default spread is
  # 0.1): real drivers, unlike SUMO's, often keep well below the limit. A parked car departs
  # at t = 0 onto the right lane of an edge of 60 m or more and parks there at once
  # (parking="true": its jump to the kerb falls in the warm-up, and traffic passes it), for
  # longer than the run lasts; departures stay sorted, as these leave before randomTrips' first.
  python3 - "$routes" "$net" "$stops" "$stop_seconds" "$seed" "$speed_factors" "$parked" <<'PY'
import random, re, sys
routes, net, frac, span, seed, factors, parked = sys.argv[1:]
lo, hi = (float(x) for x in span.split(","))
# Every edge's right lane (index 0, junction-internal lanes left out): its length, and whether
# passenger cars may use it (on an OSM net it can be a bus or bike lane).
def attr(tag, name):
    m = re.search(f' {name}="([^"]*)"', tag)
    return m and m.group(1)
right = {}
for m in re.finditer(r'<lane [^>]*>', open(net).read()):
    tag = m.group(0)
    lid, allow, disallow = attr(tag, "id"), attr(tag, "allow"), attr(tag, "disallow")
    if lid.startswith(":") or not lid.endswith("_0") or attr(tag, "index") != "0":
        continue
    cars_ok = (allow is None or "passenger" in allow.split()) and (
        disallow is None or "passenger" not in disallow.split())
    right[lid[:-2]] = (float(attr(tag, "length")), cars_ok)
text = open(routes).read()

if frac != "0" or factors:
    rng = random.Random(int(seed))
    mean, dev, fmin, fmax = (float(x) for x in factors.split(",")) if factors else (1, 0, 1, 1)
    def factor():
        while True:
            f = rng.gauss(mean, dev)
            if fmin <= f <= fmax:
                return f
    def edit(m):
        head = m.group(1)
        if factors:
            head = head.replace("<vehicle ", f'<vehicle speedFactor="{factor():.3f}" ', 1)
        route = m.group(2)
        edges = m.group(3).split()
        inner = [e for e in edges[1:-1] if right.get(e, (0, False))[0] >= 60]
        if not inner or rng.random() >= float(frac):
            return head + route
        e = rng.choice(inner)
        pos = rng.uniform(0.3, 0.7) * right[e][0]
        dur = rng.uniform(lo, hi)
        return (head + route + f'\n        <stop lane="{e}_0" endPos="{pos:.1f}" '
                f'duration="{dur:.1f}" parking="false"/>')
    text = re.sub(r'(<vehicle [^>]*>\s*)(<route edges="([^"]*)"/>)', edit, text)
    print(f"[sumo-generate] {text.count('<stop ')} stops, {text.count('speedFactor=')} speed factors")

if parked != "0":
    rng = random.Random(int(seed) * 7919 + 1)
    edges = sorted((e, length) for e, (length, cars_ok) in right.items() if length >= 60 and cars_ok)
    if not edges:
        sys.exit("sumo-generate: no lane of 60 m or more for parked cars")
    taken = {}
    cars = []
    for k in range(int(parked)):
        for _ in range(100):
            e, length = rng.choice(edges)
            pos = rng.uniform(0.15, 0.85) * length
            # 8 m between two parked cars of one edge (SUMO refuses overlapping insertions).
            if all(abs(pos - q) >= 8.0 for q in taken.get(e, [])):
                taken.setdefault(e, []).append(pos)
                break
        else:
            sys.exit("sumo-generate: no room left to park car %d" % k)
        cars.append(f'    <vehicle id="parked{k}" depart="0.00" departPos="{pos - 5.0:.1f}" departSpeed="0">\n'
                    f'        <route edges="{e}"/>\n'
                    f'        <stop lane="{e}_0" endPos="{pos:.1f}" duration="1000000" parking="true"/>\n'
                    f'    </vehicle>\n')
    i = text.rindex("\n", 0, text.index("<vehicle ")) + 1
    text = text[:i] + "".join(cars) + text[i:]
    print(f"[sumo-generate] {len(cars)} parked cars on {len(taken)} edges")
open(routes, "w").write(text)
PY
fi

# Traffic-light states at each switch (the map feature's signal column): SUMO writes them
# only through an additional file's timedEvent, kept outside the directory so `pack` does not
# read it as demand.
tls="$out/tls.xml"
tls_add="$(mktemp --suffix=.add.xml)"
trap 'rm -f "$tls_add"' EXIT
printf '<additional>\n  <timedEvent type="SaveTLSSwitchStates" dest="%s"/>\n</additional>\n' "$tls" > "$tls_add"
step "sumo: step 0.1 s until ${end}s, FCD with acceleration from ${warmup}s -> $fcd, signals -> $tls"
"$BIN/sumo" -n "$net" -r "$routes" --step-length 0.1 --begin 0 --end "$end" \
  --additional-files "$tls_add" \
  --seed "$seed" --fcd-output "$fcd" --fcd-output.acceleration --device.fcd.begin "$warmup" \
  --fcd-output.attributes x,y,angle,type,speed,lane,acceleration --no-step-log true \
  --no-warnings true --duration-log.statistics false --time-to-teleport 60

step "writing $out/meta.json"
python3 - "$out/meta.json" "$version" "$seed" "$net_kind" "$osm" "$seconds" "$warmup" "$period" \
  "$(basename "$fcd")" "scripts/sumo-generate.sh ${argv[*]}" "$stops" "$speed_factors" "$parked" <<'EOF'
import json, sys
path, version, seed, kind, osm, seconds, warmup, period, fcd, cmd, stops, factors, parked = sys.argv[1:]
meta = {
    "generator": "scripts/sumo-generate.sh",
    "command": cmd,
    "sumo_version": version,
    "seed": int(seed),
    "network": kind if kind != "osm" else "osm:" + osm.split("/")[-1],
    "recorded_seconds": float(seconds),
    "warmup_seconds": float(warmup),
    "period_seconds": float(period),
    "stop_fraction": float(stops),
    "speed_factors": factors or None,
    "parked_cars": int(parked),
    "step_length_seconds": 0.1,
    "files": {"net": "net.net.xml", "routes": "routes.rou.xml", "fcd": fcd, "tls": "tls.xml"},
}
with open(path, "w") as f:
    json.dump(meta, f, indent=2)
    f.write("\n")
EOF
step "done: $(du -sh "$out" | cut -f1) in $out"
