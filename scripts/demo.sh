#!/usr/bin/env bash
# The main job on data-sample/, from a fresh clone: install, build, pack, inspect.
# (Pretraining, fine-tuning and evaluation join this script as those commands land.)
# Usage: scripts/demo.sh [--config configs/cpu-small.json] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
CONFIG=configs/cpu-small.json
if [ "${1:-}" = "--config" ]; then CONFIG=$2; shift 2; fi
OUT=${1:-out/demo}
step() { printf '\n== %s\n' "$*"; }

step "1/3 install libtorch and build planmae (once; later runs reuse both)"
bash scripts/setup.sh
BIN=target/release/planmae

step "2/3 pack data-sample/sumo (SUMO simulations made by scripts/sumo-generate.sh) -> $OUT/packed"
# grid-s3 and grid-s4 are held out (data-sample/split.json pins them to val and test).
$BIN pack --format sumo --input data-sample/sumo --config "$CONFIG" --preset data-sample/split.json --out "$OUT/packed"

step "3/3 inspect the packed data"
$BIN inspect "$OUT/packed" --max-shards 2

echo
echo "done: packed data in $OUT/packed (manifest.json, config.json, *.safetensors)"
