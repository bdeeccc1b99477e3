#!/usr/bin/env bash
# Builds nami if needed and runs the main job on its built-in default case.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
./scripts/build.sh >/dev/null
exec build/bin/nami run "$@"
