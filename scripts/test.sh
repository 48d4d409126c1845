#!/usr/bin/env bash
# Builds everything in build/ (Release) and runs all tests with CTest.
# Installs the Debian packages it needs when they are missing; safe to re-run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/packages.sh

sinew_ensure_packages "${SINEW_TEST_PACKAGES[@]}"

echo "==> Configuring build/ (Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
echo "==> Building"
cmake --build build -j"$(nproc)"
echo "==> Testing"
ctest --test-dir build --output-on-failure -j2
