#!/usr/bin/env bash
# Installs libtorch 2.13.0 into .libtorch/ from the PyPI wheel and SUMO (libsumo, for
# `planmae simulate`) into .sumo/ (scripts/sumo-install.sh), then builds planmae.
# Idempotent: a second run only checks what is there.
# Usage: scripts/setup.sh [--cuda] [--no-build]
#   (default)  CPU only: the wheel's CUDA libraries are deleted (about 540 MB kept).
#   --cuda     keeps them and installs the wheel's CUDA dependencies (cuBLAS, cuDNN, NCCL, ...,
#              the exact pins of the wheel's metadata) next to it: several GB, once. Switching
#              between the two reinstalls; the build then links libtorch_cuda (build.rs).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
TORCH_VERSION=2.13.0
LT="$ROOT/.libtorch"
CUDA=0
BUILD=1
for arg in "$@"; do
  case "$arg" in
    --cuda) CUDA=1 ;;
    --no-build) BUILD=0 ;;
    *) echo "usage: scripts/setup.sh [--cuda] [--no-build]" >&2; exit 2 ;;
  esac
done
FLAVOUR=$([ "$CUDA" = 1 ] && echo cuda || echo cpu)

have_libtorch() {
  [ -f "$LT/torch/build-version" ] && [ "$(cat "$LT/torch/build-version")" = "$TORCH_VERSION" ] \
    && [ -f "$LT/torch/lib/libtorch_cpu.so" ] \
    && [ "$(cat "$LT/torch/build-flavour" 2>/dev/null || echo cpu)" = "$FLAVOUR" ]
}

# The wheel's Linux CUDA requirements (cuda-toolkit[...], nvidia-*), from its own metadata.
cuda_requirements() {
  sed -n 's/^Requires-Dist: \(cuda-toolkit\|nvidia-\)\([^;]*\);.*platform_system == "Linux".*/\1\2/p' \
    "$1"/torch-"$TORCH_VERSION".dist-info/METADATA | tr -d ' '
}

# The CUDA runtime's compiler headers (crt/, CCCL's nv/), which ProcessGroupNCCL's header needs.
cuda_headers_ok() { compgen -G "$LT/nvidia/*/include/crt/host_config.h" >/dev/null; }

if have_libtorch; then
  echo "[setup] libtorch $TORCH_VERSION ($FLAVOUR) already in .libtorch/"
  if [ "$CUDA" = 1 ] && ! cuda_headers_ok; then
    # An install from before the headers were part of it: add just them (pip --target would
    # replace the shared nvidia/ folder, so they go through a folder of their own).
    PY=$(command -v python3 || command -v python)
    pin=$(cuda_requirements "$LT" | sed -n 's/^cuda-toolkit\[[^]]*\]/cuda-toolkit[crt,cccl]/p')
    echo "[setup] adding the CUDA headers NCCL's needs: $pin"
    hdr="$LT.hdr.$$"
    rm -rf "$hdr"
    "$PY" -m pip install --quiet --disable-pip-version-check --target "$hdr" "$pin"
    cp -rn "$hdr"/nvidia/. "$LT"/nvidia/
    rm -rf "$hdr"
    touch build.rs # cargo looks for NCCL again
  fi
else
  PY=$(command -v python3 || command -v python)
  PIP=("$PY" -m pip install --quiet --disable-pip-version-check --target)
  tmp="$LT.tmp.$$"
  rm -rf "$tmp"
  if [ "$CUDA" = 1 ]; then
    echo "[setup] installing libtorch $TORCH_VERSION with its CUDA libraries into .libtorch/ (several GB, once)"
    "${PIP[@]}" "$tmp" --no-deps "torch==$TORCH_VERSION"
    # Plus the CUDA runtime's compiler headers (crt, cccl) at the toolkit's own pins:
    # build.rs compiles ProcessGroupNCCL's header against them (csrc/c10d.cpp).
    mapfile -t reqs < <(cuda_requirements "$tmp" | sed 's/^cuda-toolkit\[/cuda-toolkit[crt,cccl,/')
    [ "${#reqs[@]}" -gt 0 ] || { echo "[setup] no CUDA requirements in the wheel's metadata" >&2; exit 1; }
    echo "[setup] CUDA dependencies: ${reqs[*]}"
    "${PIP[@]}" "$tmp" --upgrade "${reqs[@]}"
  else
    echo "[setup] installing libtorch $TORCH_VERSION from PyPI into .libtorch/ (about 540 MB, once)"
    "${PIP[@]}" "$tmp" --no-deps \
      "torch==$TORCH_VERSION" nvidia-cuda-runtime==13.0.96 nvidia-cuda-cupti==13.0.85
    # The CUDA kernels are useless on a CPU machine and are most of the download's size.
    rm -f "$tmp"/torch/lib/libtorch_cuda*.so "$tmp"/torch/lib/libc10_cuda.so \
          "$tmp"/torch/lib/libnccl* "$tmp"/torch/lib/libcudnn* 2>/dev/null || true
  fi
  echo "$TORCH_VERSION" > "$tmp/torch/build-version"
  echo "$FLAVOUR" > "$tmp/torch/build-flavour"
  rm -rf "$LT"
  mv "$tmp" "$LT"
  echo "[setup] libtorch ready: $(du -sh "$LT" | cut -f1)"
fi

bash scripts/sumo-install.sh
echo "[setup] SUMO in .sumo/ (libsumo for planmae simulate)"

export LIBTORCH="$LT/torch"
export LIBTORCH_BYPASS_VERSION_CHECK=0
if [ "$BUILD" = 1 ]; then
  echo "[setup] building planmae (release)"
  cargo build --release --locked
  echo "[setup] binary: target/release/planmae"
fi
