#!/usr/bin/env bash
# The whole test suite, from a fresh clone: installs libtorch and SUMO (.sumo/, for the
# closed-loop tests) if missing, then runs every test.
# Tests that need ../shared/data print "skipped: ..." when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --no-build
# One libtorch thread per test process: tests run in parallel and threads oversubscribe badly.
export OMP_NUM_THREADS=1
cargo test --locked "$@"
