#!/usr/bin/env bash
# On a machine with NVIDIA GPUs: installs libtorch with its CUDA libraries (setup.sh --cuda),
# builds, runs `planmae bench --device cuda` (cpu-small and paper), and checks that 2 ranks of
# batch 16 on CUDA follow 1 process of batch 32 step for step (the CPU test's recipe,
# tests/dist.rs, on the demo data): losses and grad norms within TOL (default 1e-4 relative;
# CUDA kernels are not bit-deterministic). The check runs once with the gradients over NCCL
# (train.dist_backend=nccl, one GPU a rank: needs 2 GPUs) and once staged through host memory
# over Gloo (ranks share GPU 0 when there is only one).
# Not part of CI (CI has no GPU). Usage: scripts/gpu-check.sh [--no-setup]
set -euo pipefail
cd "$(dirname "$0")/.."
TOL=${TOL:-1e-4}
if ! command -v nvidia-smi >/dev/null || ! nvidia-smi -L; then
  echo "[gpu-check] no NVIDIA GPU visible (nvidia-smi)" >&2
  exit 1
fi
if [ "${1:-}" != "--no-setup" ]; then
  bash scripts/setup.sh --cuda
fi
B=target/release/planmae
OUT=${OUT_DIR:-$(mktemp -d)}
echo "[gpu-check] outputs in $OUT"

echo "[gpu-check] bench, cpu-small and paper, on CUDA"
"$B" bench --device cuda --config configs/cpu-small.json --steps 20 --json "$OUT/bench-cpu-small.json"
"$B" bench --device cuda --config configs/paper.json --steps 10 --json "$OUT/bench-paper.json"

NGPU=$(nvidia-smi -L | grep -c '^GPU' || true)
echo "[gpu-check] 2 ranks x 16 vs 1 x 32 on CUDA ($NGPU GPU(s))"
"$B" --quiet pack --format sumo --input data-sample/sumo --config configs/test-tiny.json --out "$OUT/packed"
# run OUT BATCH BACKEND [LAUNCHER...]: 20 pretraining steps of test-tiny on CUDA.
run() {
  local out=$1 batch=$2 backend=$3
  shift 3
  "$@" "$B" --quiet pretrain --device cuda --config configs/test-tiny.json --data "$OUT/packed" \
    --out "$out" --set train.batch_size="$batch" --set train.max_steps=20 \
    --set train.log_every=1 --set train.checkpoint_every=0 --set train.val_every=0 \
    --set train.warmup_steps=3 --set train.lr=0.003 --set train.dist_backend="$backend"
}
run "$OUT/single" 32 auto
BACKENDS="gloo"
if [ "$NGPU" -ge 2 ]; then BACKENDS="nccl gloo"; else echo "[gpu-check] one GPU: NCCL needs a GPU a rank, checking the Gloo path only"; fi
for be in $BACKENDS; do
  echo "[gpu-check] 2 ranks, train.dist_backend=$be"
  run "$OUT/dual-$be" 16 "$be" scripts/launch-local.sh 2
  python3 - "$OUT/single" "$OUT/dual-$be" "$TOL" <<'PY'
import json, sys
def rows(d):
    return {r["step"]: r for r in map(json.loads, open(d + "/metrics.jsonl")) if r["kind"] == "train"}
a, b, tol = rows(sys.argv[1]), rows(sys.argv[2]), float(sys.argv[3])
assert a.keys() == b.keys() and len(a) == 20, (len(a), len(b))
worst = 0.0
for s in a:
    for k in ("loss", "grad_norm"):
        x, y = a[s][k], b[s][k]
        worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-12))
print(f"[gpu-check] worst relative difference over 20 steps: {worst:.2e} (tolerance {tol:g})")
print(f"[gpu-check] all-reduce ms/step: {b[20].get('ms_allreduce')}")
sys.exit(0 if worst <= tol else 1)
PY
done
echo "[gpu-check] ok"
