#!/usr/bin/env bash
# The README's demo: build seakeep and run its main job on a shipped example: the RAO table of
# Journee's Wigley hull III in head seas at Fn 0, 0.2 and 0.3 (examples/wigley/wigley3.toml),
# by Salvesen-Tuck-Faltinsen strip theory on Frank close-fit sections.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target seakeep
./build/cli/seakeep rao examples/wigley/wigley3.toml -o out/wigley3
echo "out/wigley3/rao.csv, heave and pitch (speed m/s, heading deg, omega rad/s, omega_e rad/s, mode, amplitude, phase deg):"
grep -E ',(heave|pitch),' out/wigley3/rao.csv | cut -d, -f1-7
