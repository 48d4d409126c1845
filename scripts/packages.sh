# Debian 12 packages Sinew's scripts need, and a function that installs the
# missing ones. Sourced by scripts/demo.sh and scripts/test.sh; add new
# dependencies here.
# shellcheck shell=bash

# Needed to configure and build everything (the demo included).
SINEW_BUILD_PACKAGES=(
  build-essential
  cmake
  libeigen3-dev
  doctest-dev
  libbenchmark-dev
  libtinyxml2-dev
  libtinyobjloader-dev
  libfcl-dev
  libccd-dev
)

# Needed in addition by the tests: Simbody is the oracle.
SINEW_TEST_PACKAGES=(
  "${SINEW_BUILD_PACKAGES[@]}"
  libsimbody-dev
)

# sinew_ensure_packages pkg...: installs those not yet installed, with one
# apt-get update, via sudo when not root. Does nothing when all are present.
sinew_ensure_packages() {
  local missing=() pkg status
  for pkg in "$@"; do
    status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
    if [[ "$status" != "install ok installed" ]]; then
      missing+=("$pkg")
    fi
  done
  if ((${#missing[@]} == 0)); then
    return 0
  fi

  local as_root=()
  if [[ "$(id -u)" -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1; then
      as_root=(sudo)
    else
      echo "error: missing Debian packages: ${missing[*]}; not root and no sudo;" \
           "install them as root with: apt-get install ${missing[*]}" >&2
      return 1
    fi
  fi
  echo "==> Installing missing Debian packages: ${missing[*]}"
  "${as_root[@]}" apt-get update
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
}
