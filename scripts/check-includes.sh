#!/usr/bin/env bash
# Checks the allowed include directions of docs/architecture.md:
#   core -> (nothing of ours); subsystems -> core; coupling -> core, subsystems; io -> core;
#   app -> everything. Exits 1 and lists every violation.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
check() {  # folder, forbidden include prefixes...
  local dir=$1; shift
  for bad in "$@"; do
    if hits=$(grep -rnE "#include \"${bad}" "$root/$dir" --include='*.hpp' --include='*.cpp' --include='*.h'); then
      echo "include direction violated ($dir must not include ${bad}...):"; echo "$hits"; status=1
    fi
  done
}
check core "hstsim/io/" "subsystems/" "coupling/" "app/"
check subsystems "hstsim/io/" "coupling/" "app/"
check coupling "hstsim/io/" "app/"
check io "subsystems/" "coupling/" "app/"
exit $status
