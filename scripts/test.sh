#!/usr/bin/env bash
# The whole test suite, from a fresh clone: installs libtorch and SUMO (.sumo/, for the
# closed-loop tests) if missing, then runs every test.
# Tests that need ../shared/data print "skipped: ..." when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --no-build
# numpy for tests/fixtures/scenarionet/make.py, which writes the ScenarioNet test pickles at run
# time (they are not committed): into the project-local .pydeps/, once (~70 MB).
if ! PYTHONPATH="$PWD/.pydeps" python3 -c "import numpy" 2>/dev/null; then
  echo "[test] installing numpy into .pydeps/ (once)"
  python3 -m pip install --quiet --disable-pip-version-check --target .pydeps numpy
fi
export PYTHONPATH="$PWD/.pydeps${PYTHONPATH:+:$PYTHONPATH}"
# One libtorch thread per test process: tests run in parallel and threads oversubscribe badly.
export OMP_NUM_THREADS=1
cargo test --locked "$@"
