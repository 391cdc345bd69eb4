#!/usr/bin/env bash
# Makes one SUMO simulation directory at 10 Hz for `planmae pack --format sumo`.
#
#   scripts/sumo-generate.sh --out DIR [--osm FILE | --grid | --spider] [--seconds S]
#                            [--warmup W] [--period P] [--seed K] [--grid-number N] [--fcd-gz]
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
#
# SUMO comes from PyPI (eclipse-sumo) into the project-local .sumo/ virtualenv; nothing else
# is downloaded. The directory then holds net.net.xml, routes.rou.xml (vehicles with edge-list
# routes and the vType), fcd.xml[.gz] and meta.json.
set -euo pipefail

SUMO_VERSION="$(sed -n 's/^SUMO_VERSION="\(.*\)"$/\1/p' "$(dirname "${BASH_SOURCE[0]}")/sumo-install.sh")"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.sumo"

out="" osm="" net_kind="grid" seconds=150 period=0.5 seed=1 fcd_gz=0 grid_number=4 warmup=0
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
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "sumo-generate: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$out" ]] || { echo "sumo-generate: --out DIR is required" >&2; exit 2; }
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
  "$(basename "$fcd")" "scripts/sumo-generate.sh ${argv[*]}" <<'EOF'
import json, sys
path, version, seed, kind, osm, seconds, warmup, period, fcd, cmd = sys.argv[1:]
meta = {
    "generator": "scripts/sumo-generate.sh",
    "command": cmd,
    "sumo_version": version,
    "seed": int(seed),
    "network": kind if kind != "osm" else "osm:" + osm.split("/")[-1],
    "recorded_seconds": float(seconds),
    "warmup_seconds": float(warmup),
    "period_seconds": float(period),
    "step_length_seconds": 0.1,
    "files": {"net": "net.net.xml", "routes": "routes.rou.xml", "fcd": fcd, "tls": "tls.xml"},
}
with open(path, "w") as f:
    json.dump(meta, f, indent=2)
    f.write("\n")
EOF
step "done: $(du -sh "$out" | cut -f1) in $out"
