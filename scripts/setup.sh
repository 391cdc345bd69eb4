#!/usr/bin/env bash
# Installs libtorch 2.13.0 (CPU) into .libtorch/ from the PyPI wheel and SUMO (libsumo, for
# `planmae simulate`) into .sumo/ (scripts/sumo-install.sh), then builds planmae.
# Idempotent: a second run only checks what is there. Usage: scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
TORCH_VERSION=2.13.0
LT="$ROOT/.libtorch"

have_libtorch() {
  [ -f "$LT/torch/build-version" ] && [ "$(cat "$LT/torch/build-version")" = "$TORCH_VERSION" ] \
    && [ -f "$LT/torch/lib/libtorch_cpu.so" ]
}

if have_libtorch; then
  echo "[setup] libtorch $TORCH_VERSION already in .libtorch/"
else
  echo "[setup] installing libtorch $TORCH_VERSION from PyPI into .libtorch/ (about 540 MB, once)"
  PY=$(command -v python3 || command -v python)
  tmp="$LT.tmp.$$"
  rm -rf "$tmp"
  "$PY" -m pip install --quiet --disable-pip-version-check --no-deps --target "$tmp" \
    "torch==$TORCH_VERSION" nvidia-cuda-runtime==13.0.96 nvidia-cuda-cupti==13.0.85
  # The CUDA kernels are useless on a CPU machine and are most of the download's size.
  rm -f "$tmp"/torch/lib/libtorch_cuda*.so "$tmp"/torch/lib/libc10_cuda.so \
        "$tmp"/torch/lib/libnccl* "$tmp"/torch/lib/libcudnn* 2>/dev/null || true
  echo "$TORCH_VERSION" > "$tmp/torch/build-version"
  rm -rf "$LT"
  mv "$tmp" "$LT"
  echo "[setup] libtorch ready: $(du -sh "$LT" | cut -f1)"
fi

bash scripts/sumo-install.sh
echo "[setup] SUMO in .sumo/ (libsumo for planmae simulate)"

export LIBTORCH="$LT/torch"
export LIBTORCH_BYPASS_VERSION_CHECK=0
if [ "${1:-}" != "--no-build" ]; then
  echo "[setup] building planmae (release)"
  cargo build --release --locked
  echo "[setup] binary: target/release/planmae"
fi
