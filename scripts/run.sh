#!/usr/bin/env bash
# Runs hexaglide: installs what is missing, builds if needed, then starts the program with
# the given arguments (no arguments: the interactive menu).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build/release" -DHEXAGLIDE_BUILD_TESTS=OFF -- hexaglide
exec "$root/build/release/hexaglide" "$@"
