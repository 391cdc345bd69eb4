#!/usr/bin/env bash
# Reproduces the paper's experiments on data we can have: SUMO traffic simulated on real
# OpenStreetMap networks (plus any real Waymo scenes given), with the same seeds, data and
# training budget for every variant:
#   Table 1  Vanilla IL, GameFormer, PlanTF, Traj-MAE, Forecast-MAE, SEPT, Plan-MAE
#   Table 2  Plan-MAE without MRR, MTR, MNR, ETR, and ETR -> MNR
#   Figure 4 planning minADE against the map and trajectory mask ratios and the route points
#   Closed loop  the Table 1 methods (first seed) and the sumo, idm and constant-velocity
#            planners driven in SUMO on the test simulations (`planmae simulate`)
# and writes OUT/REPORT.md with the tables (mean ± std over seeds), the curves and links to
# every run's report with pictures. Finished runs are skipped, so an interrupted
# reproduction continues where it stopped.
#
# Usage: scripts/reproduce.sh [--profile smoke|quick|cpu|paper] [--osm FILE]... [--womd PATH]...
#                             [--gpudrive PATH]... [--seeds "1 2"] [--out DIR] [--device cpu|cuda]
#                             [--jobs N] [--only "VARIANT..."] [--speed-factors SPEC] [--parked N]
#                             [--finetune-steps N]
#   --profile smoke  a few minutes: checks that every stage runs (numbers mean nothing)
#   --profile quick  ~35 min on 2 cores: Tables 1 and 2 only, 150 + 150 steps a run, 2 seeds
#   --profile cpu    ~3 h on 2 cores: cpu-small model, 400 pretraining + 1600 fine-tuning steps
#                    a run (where the methods separate from the baselines), 2 seeds, Figure 4
#                    at 2 points a curve, and the diagnostics (frozen encoders, 10% labels)
#   --profile paper  the paper's recipe (paper.json, 32 + 24 epochs, 3 seeds) for a GPU machine;
#                    with --device cuda every training run uses all local GPUs, one rank a GPU
#                    (scripts/launch-local.sh; NCCL when built with setup.sh --cuda), batch 32 a
#                    rank as in the paper (32 x GPUs a step)
#   --jobs N         runs N variants at once, each with cores/N libtorch threads (default 2 on
#                    the CPU profiles: two 1-thread runs do ~1.6x the work of one 2-thread run)
#   --only "V..."    runs just these units: variants (plan-mae, plantf, ...), plan-mae-long, sweeps;
#                    e.g. more seeds for the headline pair: --seeds "1 2 3 4" --only "plan-mae plantf"
#   --speed-factors MEAN,DEV,MIN,MAX  the training simulations' drivers keep their own factor on
#                    the speed limits (sumo-generate.sh --speed-factors; data-sample's grid-s1/s2
#                    use 0.8,0.3,0.25,1.3); validation and test keep SUMO's default drivers.
#                    Default: none (the README's tables ran without); use a new --out with it
#   --parked N       N cars parked at the kerb in each training simulation (sumo-generate.sh
#                    --parked; data-sample's grid-s1/s2 have 10): cars that stand with no light
#                    or leader to explain it. Default 0 (the README's tables ran without);
#                    use a new --out with it
#   --finetune-steps N  fine-tune every run N steps instead of the profile's budget (pretraining
#                    keeps it; cpu: 1600, where the methods separate from the kinematic
#                    baselines, README "The budget, measured"); e.g. a third seed for the
#                    headline pair: --seeds "1 2 3" --only "plan-mae plantf".
#                    An --out keeps the budget it was made with
# Without --osm, the OSM files in ../shared/data/osm are used when present, else generated grids.
set -euo pipefail
cd "$(dirname "$0")/.."

PROFILE=cpu; OUT=""; SEEDS=""; DEVICE=""; JOBS=""; ONLY=""; OSM=(); REAL=(); SPEED_FACTORS=""; PARKED=0; FT_STEPS=""
while [ $# -gt 0 ]; do
  case "$1" in
    --profile) PROFILE=$2; shift 2 ;;
    --osm) OSM+=("$2"); shift 2 ;;
    --womd) REAL+=("womd:$2"); shift 2 ;;
    --gpudrive) REAL+=("gpudrive:$2"); shift 2 ;;
    --seeds) SEEDS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --device) DEVICE=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --speed-factors) SPEED_FACTORS=$2; shift 2 ;;
    --parked) PARKED=$2; shift 2 ;;
    --finetune-steps) FT_STEPS=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) echo "unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

case "$PROFILE" in
  smoke) CONFIG=configs/cpu-small.json; STEPS=15; BUDGET="--set train.log_every=5"; DEF_SIM_EPISODES=3
         SIMS=3; SECONDS_SIM=40; DEF_SEEDS="1"; SWEEP_RATIO="0.1 0.9"; SWEEP_POINTS="10 50"; DEF_DEVICE=cpu
         DIAG=1; FRACTION=0.5; DEF_JOBS=2 ;;
  quick) CONFIG=configs/cpu-small.json; STEPS=150; BUDGET=""; DEF_SIM_EPISODES=20
         SIMS=4; SECONDS_SIM=90; DEF_SEEDS="1 2"; SWEEP_RATIO=""; SWEEP_POINTS=""; DEF_DEVICE=cpu
         DIAG=""; FRACTION=1; DEF_JOBS=2 ;;
  cpu)   CONFIG=configs/cpu-small.json; STEPS=400; DEF_FT=1600; BUDGET=""; DEF_SIM_EPISODES=50
         SIMS=6; SECONDS_SIM=120; DEF_SEEDS="1 2"; SWEEP_RATIO="0.2 0.8"; SWEEP_POINTS="10 40"; DEF_DEVICE=cpu
         DIAG=1; FRACTION=0.1; DEF_JOBS=2 ;;
  paper) CONFIG=configs/paper.json; STEPS=0; BUDGET=""; DEF_SIM_EPISODES=100
         SIMS=20; SECONDS_SIM=300; DEF_SEEDS="1 2 3"; SWEEP_RATIO="0.1 0.3 0.7 0.9"; SWEEP_POINTS="10 30 40 50"; DEF_DEVICE=cuda
         DIAG=1; FRACTION=0.1; DEF_JOBS=1 ;;
  *) echo "--profile must be smoke, quick, cpu or paper" >&2; exit 2 ;;
esac
BUDGET="--set train.max_steps=$STEPS $BUDGET"
FT_STEPS=${FT_STEPS:-${DEF_FT:-}}  # only the cpu profile has its own fine-tune budget
[ -z "$FT_STEPS" ] || [[ "$FT_STEPS" =~ ^[1-9][0-9]*$ ]] || { echo "--finetune-steps must be a positive number of steps" >&2; exit 2; }
FT_BUDGET=(); [ -z "$FT_STEPS" ] || FT_BUDGET=(--set "train.max_steps=$FT_STEPS")
[[ "$PARKED" =~ ^[0-9]+$ ]] || { echo "--parked must be a number of cars" >&2; exit 2; }
PARKED=$((10#$PARKED))
SIM_EPISODES=${SIM_EPISODES:-$DEF_SIM_EPISODES}; SEEDS=${SEEDS:-$DEF_SEEDS}; DEVICE=${DEVICE:-$DEF_DEVICE}; JOBS=${JOBS:-$DEF_JOBS}; OUT=${OUT:-out/reproduce-$PROFILE}
if [ ${#OSM[@]} -eq 0 ] && ls ../shared/data/osm/*.osm >/dev/null 2>&1; then OSM=(../shared/data/osm/*.osm); fi
step() { printf '\n== [%s] %s\n' "$(date +%H:%M:%S)" "$*"; }
T0=$(date +%s)

step "install and build"
if [ "$DEVICE" = cuda ]; then bash scripts/setup.sh --cuda >/dev/null; else bash scripts/setup.sh >/dev/null; fi
THREADS=$(( $(nproc) / JOBS )); [ "$THREADS" -ge 1 ] || THREADS=1
BIN="target/release/planmae --quiet --threads $THREADS"
# Training on CUDA: one rank a local GPU (data-parallel, README "Data-parallel training").
NGPU=0
if [ "$DEVICE" = cuda ] && command -v nvidia-smi >/dev/null; then NGPU=$(nvidia-smi -L 2>/dev/null | grep -c '^GPU' || true); fi
LAUNCH=(); TRAIN_BIN=$BIN
if [ "$NGPU" -gt 1 ]; then
  LAUNCH=(scripts/launch-local.sh "$NGPU")
  RANK_THREADS=$(( $(nproc) / (JOBS * NGPU) )); [ "$RANK_THREADS" -ge 1 ] || RANK_THREADS=1
  TRAIN_BIN="target/release/planmae --quiet --threads $RANK_THREADS"
  echo "training on $NGPU GPUs a run ($RANK_THREADS CPU thread(s) a rank)"
fi

# The budget an --out was made with: its finished runs are reused, so another budget needs
# another --out (an --out from before this file was written used the profile's budget).
want_budget="pretrain $STEPS, fine-tune ${FT_STEPS:-$STEPS}"
if [ -f "$OUT/budget.txt" ]; then have_budget=$(cat "$OUT/budget.txt")
elif [ -d "$OUT/runs" ]; then have_budget="pretrain $STEPS, fine-tune $STEPS"
else have_budget=$want_budget; fi
[ "$have_budget" = "$want_budget" ] || { echo "$OUT was trained with $have_budget steps, this run asks for $want_budget: use another --out" >&2; exit 2; }
mkdir -p "$OUT"; echo "$want_budget" > "$OUT/budget.txt"

step "SUMO data: $SIMS simulations of ${SECONDS_SIM} s per network"
mkdir -p "$OUT/sumo"
nets=()
if [ ${#OSM[@]} -gt 0 ]; then for f in "${OSM[@]}"; do nets+=("osm:$f"); done; else nets=("grid:" "spider:"); fi
[ "$SIMS" -ge 3 ] || { echo "need at least 3 simulations per network (train, val, test)" >&2; exit 2; }
split="{"; sep=""
for n in "${nets[@]}"; do
  kind=${n%%:*}; file=${n#*:}
  name=$( [ "$kind" = osm ] && basename "$file" .osm || echo "$kind" )
  for k in $(seq 1 "$SIMS"); do
    dir="$OUT/sumo/$name-s$k"
    want=""; want_parked=0
    if [ "$k" -le $(( SIMS - 2 )) ]; then want=$SPEED_FACTORS; want_parked=$PARKED; fi
    if [ -f "$dir/meta.json" ]; then
      # What the simulation was made with: "speed factors|parked cars" (empty and 0 if unset).
      have=$(python3 -c 'import json, sys; m = json.load(open(sys.argv[1])); print(m.get("speed_factors") or "", m.get("parked_cars") or 0, sep="|")' "$dir/meta.json")
      [ "$have" = "$want|$want_parked" ] || { echo "$dir was simulated with speed factors '${have%|*}' and ${have#*|} parked cars, this run asks for '$want' and $want_parked: use another --out" >&2; exit 2; }
    else
      if [ "$kind" = osm ]; then netargs=(--osm "$file" --period 1.0); else netargs=("--$kind" --period 0.8); fi
      [ -z "$want" ] || netargs+=(--speed-factors "$want")
      [ "$want_parked" = 0 ] || netargs+=(--parked "$want_parked")
      bash scripts/sumo-generate.sh --out "$dir" "${netargs[@]}" --seed "$k" --warmup 60 \
        --seconds "$SECONDS_SIM" --fcd-gz > "$dir.log" 2>&1 || { echo "sumo-generate failed, see $dir.log" >&2; exit 1; }
    fi
  done
  # The last simulation of each network is the test set, the one before it validation.
  split+="$sep\"$name-s$SIMS\": \"test\", \"$name-s$((SIMS - 1))\": \"val\""; sep=", "
done
# Every other scene group (the other simulations, real scenes) trains.
echo "{ \"pack\": { \"split\": { \"train\": 1.0, \"val\": 0.0, \"test\": 0.0 }, \"split_groups\": $split} } }" > "$OUT/split.json"

step "pack (SUMO${REAL:+ + real scenes})"
if [ ! -f "$OUT/packed/manifest.json" ]; then
  $BIN pack --config "$CONFIG" --preset "$OUT/split.json" --input "sumo:$OUT/sumo" "${REAL[@]}" --out "$OUT/packed"
fi
$BIN inspect "$OUT/packed" --max-shards 1 > "$OUT/inspect.txt"
sed -n 2,5p "$OUT/inspect.txt"

# A finished run has RUN/.done; an unfinished one with a checkpoint is resumed exactly.
# pretrain RUN PRESET [SETS...]; finetune RUN PRESET INIT [SETS...]; evaluate RUN REPORT
train_run() {
  local cmd=$1 run=$2; shift 2
  [ -f "$run/.done" ] && return 0
  local resume=()
  if [ -f "$run/checkpoints/latest" ]; then resume=(--resume); else rm -rf "$run"; fi
  LOG_DIR="$run.ranks" "${LAUNCH[@]}" $TRAIN_BIN "$cmd" --config "$CONFIG" $BUDGET "$@" --data "$OUT/packed" --out "$run" --device "$DEVICE" "${resume[@]}" > "$run.log" 2>&1 \
    || { echo "$cmd $run failed, see $run.log" >&2; exit 1; }
  touch "$run/.done"
}
pretrain() { local run=$1 preset=$2; shift 2; mkdir -p "$(dirname "$run")"; train_run pretrain "$run" --preset "$preset" "$@"; }
finetune() {
  local run=$1 preset=$2 init=$3; shift 3
  local initarg=(); [ -n "$init" ] && initarg=(--init "$init")
  mkdir -p "$(dirname "$run")"; train_run finetune "$run" --preset "$preset" "${initarg[@]}" "${FT_BUDGET[@]}" "$@"
}
evaluate() { # RUN REPORT [EVAL FLAGS...]
  local run=$1 rep=$2; shift 2
  [ -f "$rep/report.json" ] || $BIN eval --checkpoint "$run" --data "$OUT/packed" --split test --report "$rep" --device "$DEVICE" "$@" >/dev/null
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); p=r["planning"]; print("  %-24s minADE %.3f  minFDE %.3f  topADE %.3f  topFDE %.3f" % (r["name"], p["minADE"], p["minFDE"], p["topADE"], p["topFDE"]))' "$rep/report.json"
}

PRETRAINED="plan-mae wo-mrr wo-mtr wo-mnr wo-etr etr-to-mnr traj-mae forecast-mae sept"
SUPERVISED="vanilla-il gameformer plantf"
first=${SEEDS%% *}
# ft_eval NAME PRESET INIT SEED [SETS...]: fine-tune (from the pretraining run INIT when given)
# into runs/seedS/ft-NAME and evaluate it into reports/seedS/NAME; the headline pair also
# driving its most probable mode (`eval --select score`, the paper's) into reports/seedS/NAME+score.
ft_eval() {
  local n=$1 v=$2 init=$3 s=$4; shift 4
  finetune "$OUT/runs/seed$s/ft-$n" "$v" "$init" --set train.seed="$s" "$@"
  evaluate "$OUT/runs/seed$s/ft-$n" "$OUT/reports/seed$s/$n"
  case "$n" in plan-mae|plantf) evaluate "$OUT/runs/seed$s/ft-$n" "$OUT/reports/seed$s/$n+score" --select score ;; esac
}
# pt_ft_eval NAME PRESET SEED [PRETRAIN SETS...]: pretrain runs/seedS/pt-NAME, then ft_eval from
# it; a NAME other than the preset's is written into both configs (the tables go by name).
pt_ft_eval() {
  local n=$1 v=$2 s=$3; shift 3
  local named=(); [ "$n" = "$v" ] || named=(--set "name=$n")
  pretrain "$OUT/runs/seed$s/pt-$n" "$v" --set train.seed="$s" "$@" "${named[@]}"
  ft_eval "$n" "$v" "$OUT/runs/seed$s/pt-$n" "$s" "${named[@]}"
}
# Diagnostics of what pretraining buys, for every seed (Plan-MAE's fine-tune is PlanTF's recipe
# plus the pretrained encoders, so each pair differs only in the initialisation):
#   *-frozen  encoders fixed, only the decoder trains: pretrained vs random representations
#   *-frac    fine-tune on FRACTION of the train split (pretraining still saw all of it)
diagnose() { # PRESET INIT SEED
  local v=$1 init=$2 s=$3
  [ -n "$DIAG" ] || return 0
  ft_eval "$v-frozen" "$v" "$init" "$s" --set finetune.freeze_encoders=true --set "name=$v-frozen"
  ft_eval "$v-frac" "$v" "$init" "$s" --set finetune.train_fraction="$FRACTION" --set "name=$v-frac"
}
# One unit of work: everything one variant needs, in order; units run on JOBS workers.
unit() {
  local kind=$1 s=$2 v=$3 x=${4:-}
  case "$kind" in
    pre)
      pt_ft_eval "$v" "$v" "$s"
      [ "$v" = plan-mae ] && diagnose plan-mae "$OUT/runs/seed$s/pt-$v" "$s" ;;
    sup)
      ft_eval "$v" "$v" "" "$s"
      [ "$v" = plantf ] && diagnose plantf "" "$s" ;;
    long) # diagnostic: the same, pretrained 4x longer (the fine-tune budget unchanged)
      pt_ft_eval "$v-long" "$v" "$s" --set train.max_steps=$((4 * STEPS)) ;;
    ratio) # Figure 4: v = mrr|mtr, x = ratio
      pt_ft_eval "$v-ratio-$x" plan-mae "$s" --set "pretrain.$v.ratio=$x" ;;
    points) # Figure 4: x = route points masked and predicted
      pt_ft_eval "mnr-points-$x" plan-mae "$s" --set "pretrain.mnr.input_points=$x" --set "pretrain.mnr.target_points=$x" ;;
  esac
  return 0
}
UNITS=()
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
add() { local label=$1; shift; if wanted "$label"; then UNITS+=("$*"); fi; }
for s in $SEEDS; do
  for v in $PRETRAINED; do add "$v" pre "$s" "$v"; done
  for v in $SUPERVISED; do add "$v" sup "$s" "$v"; done
  if [ -n "$DIAG" ] && [ "$STEPS" -gt 0 ]; then add plan-mae-long long "$s" plan-mae; fi
done
for t in mrr mtr; do for r in $SWEEP_RATIO; do add sweeps ratio "$first" "$t" "$r"; done; done
for n in $SWEEP_POINTS; do add sweeps points "$first" mnr "$n"; done

step "${#UNITS[@]} units of work (seeds $SEEDS, Figure 4 sweeps on seed $first) on $JOBS worker(s), $THREADS thread(s) each"
QUEUE="$OUT/.queue"; echo 0 > "$QUEUE"
worker() { # takes the next unit until none is left
  while true; do
    local i; i=$(flock "$QUEUE.lock" bash -c 'n=$(cat "$1"); echo $((n + 1)) > "$1"; echo "$n"' _ "$QUEUE")
    [ "$i" -lt "${#UNITS[@]}" ] || return 0
    unit ${UNITS[$i]}
  done
}
pids=()
for j in $(seq 1 "$JOBS"); do worker & pids+=($!); done
failed=0
for p in "${pids[@]}"; do wait "$p" || failed=1; done
[ "$failed" = 0 ] || { echo "a unit failed (its log is named above); rerun the same command to continue" >&2; exit 1; }

step "kinematic baselines on the test split"
BASELINES="constant-velocity constant-acceleration route-following"
for b in $BASELINES; do
  rep="$OUT/reports/baselines/$b"
  [ -f "$rep/report.json" ] || $BIN eval --baseline "$b" --data "$OUT/packed" --split test --report "$rep" >/dev/null
done
baselines() { for b in $BASELINES; do echo "$OUT/reports/baselines/$b/report.json"; done; }

step "closed loop in SUMO on the test simulations: $SIM_EPISODES episodes per planner"
TEST_SIMS=()
for n in "${nets[@]}"; do
  kind=${n%%:*}; file=${n#*:}
  name=$( [ "$kind" = osm ] && basename "$file" .osm || echo "$kind" )
  TEST_SIMS+=(--sim "$OUT/sumo/$name-s$SIMS")
done
CLOSED=()
for p in sumo idm constant-velocity; do
  rep="$OUT/closed-loop/$p"
  [ -f "$rep/report.json" ] || $BIN simulate --planner "$p" "${TEST_SIMS[@]}" --episodes "$SIM_EPISODES" --report "$rep" > /dev/null
  CLOSED+=("$rep/report.json")
done
for v in vanilla-il gameformer plantf traj-mae forecast-mae sept plan-mae; do
  run="$OUT/runs/seed$first/ft-$v"; rep="$OUT/closed-loop/$v"
  [ -f "$run/.done" ] || continue
  [ -f "$rep/report.json" ] || $BIN simulate --checkpoint "$run" "${TEST_SIMS[@]}" --episodes "$SIM_EPISODES" --device "$DEVICE" --report "$rep" > /dev/null
  CLOSED+=("$rep/report.json")
done
$BIN simulate --compare "${CLOSED[@]}" --report "$OUT/closed-loop" > /dev/null

step "tables and curves"
P="$OUT/reports/seed$first"
# Every report there is (with --only, some variants have fewer seeds than others).
reports() { for s in $SEEDS; do for v in "$@"; do f="$OUT/reports/seed$s/$v/report.json"; if [ -f "$f" ]; then echo "$f"; fi; done; done; }
$BIN eval --compare $(reports vanilla-il gameformer plantf traj-mae forecast-mae sept plan-mae plantf+score plan-mae+score) $(baselines) --report "$OUT/table1" > /dev/null
$BIN eval --compare $(reports plan-mae wo-mrr wo-mtr wo-mnr wo-etr etr-to-mnr) $(baselines) --report "$OUT/table2" > /dev/null
if [ -n "$DIAG" ]; then
  $BIN eval --compare $(reports plantf plan-mae plantf-frozen plan-mae-frozen plantf-frac plan-mae-frac plan-mae-long) --report "$OUT/diagnostics" > /dev/null
fi
# Paired by seed (same data order, same decoder initialisation): Plan-MAE minus from scratch.
paired() {
  python3 - "$OUT/reports" "$SEEDS" "$@" <<'PY'
import json, statistics, sys
root, seeds, pairs = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
print("| pretrained - scratch | seeds | planning minADE | planning topADE | prediction minADE | collision (pp) |")
print("|---|---|---|---|---|---|")
for pair in pairs:
    a, b = pair.split(":")
    d = {k: [] for k in ("minADE", "topADE", "pred", "coll")}
    for s in seeds:
        try:
            ra, rb = (json.load(open(f"{root}/seed{s}/{v}/report.json")) for v in (a, b))
        except FileNotFoundError:
            continue
        d["minADE"].append(ra["planning"]["minADE"] - rb["planning"]["minADE"])
        d["topADE"].append(ra["planning"]["topADE"] - rb["planning"]["topADE"])
        d["pred"].append((ra["prediction"] or {}).get("minADE", 0) - (rb["prediction"] or {}).get("minADE", 0))
        d["coll"].append(ra["collision_rate"] - rb["collision_rate"])
    if not d["minADE"]:
        continue
    f = lambda v: "%+.3f" % v[0] if len(v) == 1 else "%+.3f ± %.3f" % (statistics.mean(v), statistics.stdev(v))
    print(f"| {a} - {b} | {len(d['minADE'])} | {f(d['minADE'])} | {f(d['topADE'])} | {f(d['pred'])} | {f(d['coll'])} |")
PY
}
# curve NAME LABEL KIND DEFAULT VALUES...: the sweep of KIND plus the default Plan-MAE run, when
# all of its runs are there (`--only` without `sweeps` leaves them out).
curve() {
  local name=$1 label=$2 kind=$3 def=$4; shift 4
  local entries=("$def:$P/plan-mae/report.json") x
  for x in "$@"; do entries+=("$x:$P/$kind-$x/report.json"); done
  for x in "${entries[@]}"; do [ -f "${x#*:}" ] || { rm -rf "$OUT/$name"; return 0; }; done
  [ $# -gt 0 ] || { rm -rf "$OUT/$name"; return 0; }
  $BIN eval --curve "$label" --compare "${entries[@]:1}" "${entries[0]}" --report "$OUT/$name" > /dev/null
}
curve figure4-mrr "map mask ratio (MRR)" mrr-ratio 0.5 $SWEEP_RATIO
curve figure4-mtr "trajectory mask ratio (MTR)" mtr-ratio 0.5 $SWEEP_RATIO
curve figure4-mnr "route points (MNR)" mnr-points 20 $SWEEP_POINTS

{
  echo "# planmae reproduction ($PROFILE profile)"
  echo
  echo "Command: \`scripts/reproduce.sh --profile $PROFILE --seeds \"$SEEDS\"${ONLY:+ --only \"$ONLY\"}${FT_STEPS:+ --finetune-steps $FT_STEPS}\`; config \`$CONFIG\`, budget \`$BUDGET\`${FT_STEPS:+ (fine-tuning $FT_STEPS steps)};"
  echo "data: $(python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); print(", ".join("%s %d samples / %d groups" % (k, v["num_samples"], v["num_groups"]) for k, v in m["splits"].items()))' "$OUT/packed/manifest.json");"
  echo "networks: ${nets[*]}; test split = the last simulation of each network. $(( ($(date +%s) - T0) / 60 )) min."
  echo
  echo "## Table 1 (mean over seeds; prediction and planning at 5 s)"; echo
  sed -n '/^| Method/,/^$/p' "$OUT/table1/comparison.md" | head -20; echo
  echo "Spread over seeds:"; echo; cat "$OUT/table1/spread.md"; echo
  echo "Against the best kinematic baseline (a learned row that does not beat it has learned nothing useful):"; echo
  cat "$OUT/table1/verdict.md"; echo
  echo "## Table 2"; echo
  cat "$OUT/table2/spread.md"; echo
  echo "## What pretraining buys (paired by seed; negative = pretraining helps)"; echo
  paired plan-mae:plantf plan-mae-long:plantf plan-mae-frozen:plantf-frozen plan-mae-frac:plantf-frac traj-mae:plantf forecast-mae:plantf sept:plantf; echo
  if [ -n "$DIAG" ]; then
    echo "\`-frozen\`: encoders fixed, only the decoder trains (pretrained vs random encoders);"
    echo "\`-frac\`: fine-tuned on $FRACTION of the train split (pretraining saw all of it);"
    if [ -n "$(reports plan-mae-long)" ]; then echo "\`-long\`: pretrained $((4 * STEPS)) steps instead of $STEPS, fine-tuned the same."; fi; echo
    cat "$OUT/diagnostics/spread.md"; echo
  fi
  echo "## Figure 4"; echo
  for f in mrr mtr mnr; do
    if [ -f "$OUT/figure4-$f/curve.md" ]; then cat "$OUT/figure4-$f/curve.md"; echo; echo "![](figure4-$f/curve.svg)"; echo
    else echo "(figure4-$f: no sweep runs in $OUT)"; echo; fi
  done
  echo "## Closed loop in SUMO (seed $first, $SIM_EPISODES episodes of 15 s on the test simulations; mean ± std over episodes)"; echo
  cat "$OUT/closed-loop/closed-loop.md"; echo
  echo "Per-planner reports with pictures: \`closed-loop/<planner>/index.html\`."; echo
  echo "Per-run reports with pictures: \`reports/seed*/<variant>/index.html\`."
} > "$OUT/REPORT.md"
step "done: $OUT/REPORT.md"
