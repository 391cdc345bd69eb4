#!/usr/bin/env bash
# The main job on data-sample/, from a fresh clone: install libtorch, build, pack the SUMO
# sample, pretrain with Plan-MAE, fine-tune with and without the pretraining, evaluate both on
# the held-out simulation and print the comparison, then drive both models closed-loop in SUMO
# beside the sumo, idm and constant-velocity planners. About 8 minutes on 2 CPU cores after a
# 4-to-6-minute first install and build.
#
# Usage: scripts/demo.sh [OUT_DIR]            (default out/demo)
# Knobs (environment): CONFIG (configs/cpu-small.json), PRETRAIN_STEPS (600),
#                      FINETUNE_STEPS (1200), THREADS (all cores), SIM_EPISODES (8),
#                      STATE_DROPOUT (0), PERTURB_PROB (0)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-out/demo}
CONFIG=${CONFIG:-configs/cpu-small.json}
PRETRAIN_STEPS=${PRETRAIN_STEPS:-600}
FINETUNE_STEPS=${FINETUNE_STEPS:-1200}
THREADS=${THREADS:-$(nproc)}
SIM_EPISODES=${SIM_EPISODES:-8}
# Both fine-tunes leave out the paper's ego state dropout (0.75) and PlanTF's state perturbation
# (0.5): at this budget they cost the top plan 0.1-0.2 m open loop, on SUMO and on WOMD, and
# bought nothing closed loop (README "State dropout at a small budget"). STATE_DROPOUT=0.75
# PERTURB_PROB=0.5 runs the config's (the paper's) recipe.
FT_RECIPE=(--set model.state_dropout="${STATE_DROPOUT:-0}" --set finetune.perturb_prob="${PERTURB_PROB:-0}")
step() { printf '\n== [%s] %s\n' "$(date +%H:%M:%S)" "$*"; }
T0=$(date +%s)

step "1/8 install libtorch and SUMO, build planmae (once; later runs reuse them)"
bash scripts/setup.sh
BIN="target/release/planmae --threads $THREADS"

step "2/8 pack data-sample/sumo (5 SUMO simulations: grid-s1 and s2 train, grid-s3 and s4 validate, grid-s8 tests)"
$BIN pack --format sumo --input data-sample/sumo --config "$CONFIG" --preset data-sample/split.json --out "$OUT/packed"

# The from-scratch fine-tune needs nothing from pretraining, so on 2+ cores it runs in the
# background beside the pretrain -> fine-tune chain, each with half the threads (two 1-thread
# runs do ~1.6x the work of one 2-thread run here); its log goes to a file so the two progress
# bars do not collide. On one core it simply runs first.
CHAIN_BIN=$BIN; SCRATCH_PID=""
step "3/8 fine-tune the model from scratch, $FINETUNE_STEPS steps"
rm -rf "$OUT/finetune-scratch"
SCRATCH=(finetune --config "$CONFIG" --preset plan-mae --set name=from-scratch --set train.max_steps="$FINETUNE_STEPS"
         "${FT_RECIPE[@]}" --data "$OUT/packed" --out "$OUT/finetune-scratch")
if [ "$THREADS" -ge 2 ]; then
  HALF=$(( THREADS / 2 ))
  CHAIN_BIN="target/release/planmae --threads $HALF"
  echo "in the background with $(( THREADS - HALF )) thread(s), log $OUT/finetune-scratch.log"
  target/release/planmae --quiet --threads $(( THREADS - HALF )) "${SCRATCH[@]}" > "$OUT/finetune-scratch.log" 2>&1 &
  SCRATCH_PID=$!
  trap 'kill "$SCRATCH_PID" 2>/dev/null || true' EXIT
else
  $BIN "${SCRATCH[@]}"
fi

step "4/8 pretrain with Plan-MAE (MTR + MRR + MNR + ETR), $PRETRAIN_STEPS steps"
rm -rf "$OUT/pretrain"
$CHAIN_BIN pretrain --config "$CONFIG" --preset plan-mae --set train.max_steps="$PRETRAIN_STEPS" \
  --data "$OUT/packed" --out "$OUT/pretrain"
$CHAIN_BIN viz --pretrain "$OUT/pretrain" --data "$OUT/packed" --out "$OUT/pretrain/viz"

step "5/8 fine-tune from the pretrained encoders, $FINETUNE_STEPS steps (same seed, data and budget as from scratch)"
rm -rf "$OUT/finetune-planmae"
$CHAIN_BIN finetune --config "$CONFIG" --preset plan-mae --set train.max_steps="$FINETUNE_STEPS" \
  "${FT_RECIPE[@]}" --data "$OUT/packed" --out "$OUT/finetune-planmae" --init "$OUT/pretrain"

if [ -n "$SCRATCH_PID" ]; then
  echo "waiting for the from-scratch fine-tune (stage 3)"
  wait "$SCRATCH_PID" || { tail -n 20 "$OUT/finetune-scratch.log" >&2; echo "the from-scratch fine-tune failed, see $OUT/finetune-scratch.log" >&2; exit 1; }
  tail -n 4 "$OUT/finetune-scratch.log"
fi

step "6/8 evaluate both on the test split (grid-s8, 1528 windows), and the kinematic baselines beside them"
$BIN eval --checkpoint "$OUT/finetune-planmae" --data "$OUT/packed" --split test --report "$OUT/report-planmae"
$BIN eval --checkpoint "$OUT/finetune-scratch" --data "$OUT/packed" --split test --report "$OUT/report-scratch"
# The same Plan-MAE model driving its most probable mode (the paper's pick, `--select score`)
# instead of the minimum-risk one (the default; README "planmae eval").
$BIN eval --checkpoint "$OUT/finetune-planmae" --data "$OUT/packed" --split test --select score --report "$OUT/report-planmae-score" > /dev/null
BASELINES="constant-velocity constant-acceleration route-following"
for b in $BASELINES; do
  $BIN eval --baseline "$b" --data "$OUT/packed" --split test --report "$OUT/report-$b" > /dev/null
done

step "7/8 compare (a learned row that does not beat the baselines has learned nothing useful)"
$BIN eval --compare "$OUT/report-planmae/report.json" "$OUT/report-planmae-score/report.json" "$OUT/report-scratch/report.json" \
  $(for b in $BASELINES; do echo "$OUT/report-$b/report.json"; done) --report "$OUT/comparison"

step "8/8 closed loop in SUMO on grid-s8, the test simulation: $SIM_EPISODES episodes of 15 s per planner (the traffic reacts)"
SIMS=()
for p in sumo idm constant-velocity; do
  $BIN simulate --planner "$p" --sim data-sample/sumo/grid-s8 --episodes "$SIM_EPISODES" --report "$OUT/sim-$p" > /dev/null
  SIMS+=("$OUT/sim-$p/report.json")
done
for r in planmae scratch; do
  $BIN simulate --checkpoint "$OUT/finetune-$r" --sim data-sample/sumo/grid-s8 --episodes "$SIM_EPISODES" --report "$OUT/sim-$r" > /dev/null
  SIMS+=("$OUT/sim-$r/report.json")
done
$BIN simulate --compare "${SIMS[@]}" --report "$OUT/closed-loop"

echo
echo "done in $(( $(date +%s) - T0 )) s"
echo "  comparison:       $OUT/comparison/comparison.html"
echo "  reports:          $OUT/report-planmae/index.html, $OUT/report-scratch/index.html"
echo "  reconstructions:  $OUT/pretrain/viz/index.html"
echo "  closed loop:      $OUT/closed-loop/closed-loop.md, $OUT/sim-planmae/index.html"
