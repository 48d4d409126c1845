#!/usr/bin/env bash
# Builds and runs the demo: a double pendulum whose energy is printed over time.
# Installs the Debian packages it needs when they are missing; safe to re-run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/packages.sh

sinew_ensure_packages "${SINEW_BUILD_PACKAGES[@]}"

echo "==> Configuring build/ (Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
echo "==> Building double_pendulum"
cmake --build build --target double_pendulum -j"$(nproc)"
echo "==> Running build/bin/double_pendulum"
build/bin/double_pendulum
