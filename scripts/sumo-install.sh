#!/usr/bin/env bash
# Installs SUMO (the eclipse-sumo wheel from PyPI, ~530 MB unpacked, about 10-60 s) into the
# project-local .sumo/ virtualenv. Idempotent and quiet: a second run only checks the version.
# Used by scripts/sumo-generate.sh (the sumo and netconvert programs), scripts/test.sh and
# scripts/setup.sh (libsumo, which build.rs links into planmae for `planmae simulate`).
# After a fresh install it touches build.rs, so the next cargo build finds libsumo.
#   scripts/sumo-install.sh [--print-home]   (--print-home: print SUMO_HOME on stdout)
set -euo pipefail
SUMO_VERSION="1.28.0"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.sumo"

installed() {
  [[ -x "$VENV/bin/python" ]] && "$VENV/bin/python" -c "import sumo" 2>/dev/null \
    && [[ "$("$VENV/bin/python" -c 'import importlib.metadata as m; print(m.version("eclipse-sumo"))')" == "$SUMO_VERSION" ]]
}

if ! installed; then
  echo "[sumo-install] installing eclipse-sumo==$SUMO_VERSION from PyPI into .sumo/ (~530 MB, once)" >&2
  python3 -m venv "$VENV"
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check "eclipse-sumo==$SUMO_VERSION" >&2
  touch "$ROOT/build.rs"
fi
if [[ "${1:-}" == "--print-home" ]]; then
  "$VENV/bin/python" -c 'import sumo; print(sumo.SUMO_HOME)'
fi
