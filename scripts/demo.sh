#!/usr/bin/env bash
# Builds and runs the demo: the OpenSim Developer's Guide's complete tug-of-war
# (examples/tug_of_war, `tug_of_war`): a block on a floor with contact, pulled by
# two muscles, pushed by a prescribed force and held by a constraint, 3 s. Its
# files go to demo-output/ (replaced on each run of this script). Installs the
# Debian packages it needs when they are missing; safe to re-run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/packages.sh

sinew_ensure_packages "${SINEW_BUILD_PACKAGES[@]}"

echo "==> Configuring build/ (Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
echo "==> Building tug_of_war"
cmake --build build --target tug_of_war -j"$(nproc)"
echo "==> Running build/bin/tug_of_war --out demo-output --overwrite"
build/bin/tug_of_war --out demo-output --overwrite
echo "==> Files in $(pwd)/demo-output: the model (open it in OpenSim), its contact mesh,"
echo "    the states (radians .sto, degrees .mot) and the forces"
ls -l demo-output
