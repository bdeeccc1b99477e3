#!/usr/bin/env bash
# Installs what nami needs on a fresh Debian 12 machine (run as root, or with sudo available).
#   scripts/setup.sh main-job   the Debian packages that build the library and the CLI and run `nami run`
#   scripts/setup.sh [all]      those, the test and sanitizer tool chain, and the Python virtual
#                               environment in .venv with its PyPI packages (requirements.txt)
# Idempotent: installed packages are skipped, and a stamp in .venv records the Python packages installed,
# so a second run with the same inputs is instant. Each step prints its elapsed time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scope="${1:-all}"
if [[ "$scope" != main-job && "$scope" != all ]]; then
  echo "usage: scripts/setup.sh [main-job|all]" >&2
  exit 2
fi

main_job_packages=(
  build-essential cmake ninja-build git pkg-config ccache
  libeigen3-dev nlohmann-json3-dev libcli11-dev libtomlplusplus-dev libfmt-dev
  libnetcdf-dev netcdf-bin zlib1g-dev
  libopenblas-dev
  gnuplot-nox
)
# Tests (GoogleTest, the Python package, headless Chromium for the HTML report), benchmarks, and the
# clang tool chain of the sanitizer and fuzzing build that .ci/run adds.
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-dev python3-venv
  clang libclang-rt-14-dev
  chromium
)

step_start=$SECONDS
step_done() { echo "nami setup: $1 ($((SECONDS - step_start)) s)" >&2; step_start=$SECONDS; }

wanted=("${main_job_packages[@]}")
if [[ "$scope" == all ]]; then wanted+=("${test_packages[@]}"); fi
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if (( ${#missing[@]} )); then
  echo "nami setup: installing Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q >/dev/null
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
  step_done "Debian packages installed"
fi
[[ "$scope" == main-job ]] && exit 0

stamp_inputs="$(cat scripts/setup.sh requirements.txt 2>/dev/null | sha256sum | cut -c1-16)"
stamp=".venv/.nami-setup-${stamp_inputs}"
if [[ -f "$stamp" && "${NAMI_FORCE_SETUP:-0}" != 1 ]]; then
  exit 0
fi
# Debian's own python3 (not whatever python3 is first on PATH): the venv must exist on a fresh machine.
if [[ ! -x .venv/bin/python ]]; then
  /usr/bin/python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -r requirements.txt
rm -f .venv/.nami-setup-*
touch "$stamp"
step_done "Python packages installed in .venv"
