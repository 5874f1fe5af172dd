#!/usr/bin/env bash
# Create .venv with every dependency (idempotent). torch goes first, in its own step: a bare
# `torch` requirement would pull a multi-GB CUDA build (measured-dependencies §7).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
. .venv/bin/activate
python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
python -m pip install -q "torch==2.13.0"
python -m pip install -q -e ".[all]"
# MetaDrive downloads its assets at first start, which cannot work offline: write the small stub
# its state-only mode needs (tests/envs/driving/test_assets.py guards it).
python -m surmount.envs.driving.assets
# CPU offscreen rendering for `surmount render` (optional; needs root and apt).
if ! ldconfig -p 2>/dev/null | grep -q libOSMesa; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    (apt-get install -y -q libosmesa6 >/dev/null 2>&1 || (apt-get update -q >/dev/null 2>&1 && apt-get install -y -q libosmesa6 >/dev/null 2>&1)) || echo "note: libosmesa6 not installed; rendering disabled"
  fi
fi
