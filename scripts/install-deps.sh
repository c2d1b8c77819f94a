#!/usr/bin/env bash
# Installs the Debian packages repose needs (idempotent). Nothing else is downloaded.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config
  libeigen3-dev libhdf5-dev libfmt-dev libspdlog-dev nlohmann-json3-dev libgsl-dev catch2
  libssl-dev
  libcli11-dev  # the command line's parser (engine/app/command_line.cpp)
  snakemake python3-matplotlib python3-h5py python3-numpy python3-jsonschema python3-yaml
  python3-pytest  # unit tests of the workflow's Python (tests/python)
  python3-scipy  # the synthetic proof's tails (workflow/scripts/repose_workflow/proof_statistics.py)
  python3-jinja2  # the experiments' history page (workflow/scripts/repose_workflow/experiment_history.py)
  chromium
  python3-paraview xvfb  # test_paraview.sh: pvpython opens a heap (needs an X server)
  liggghts
  procps  # pgrep: scripts/prove-loop.sh tells a stale Snakemake lock from a live run
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
