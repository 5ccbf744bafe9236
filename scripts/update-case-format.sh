#!/usr/bin/env bash
# Regenerates the key table of docs/case-format.md from the schema the code declares
# (hstsim schema). The test suite fails when the committed table is out of date.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${1:-$root/build/bin/hstsim}
doc=$root/docs/case-format.md
# The table goes through a pipe: it is longer than one command-line argument may be (128 KiB).
"$exe" schema | python3 -c '
import sys
doc = sys.argv[1]
table = sys.stdin.read()
text = open(doc).read()
b, e = "<!-- BEGIN GENERATED KEYS -->", "<!-- END GENERATED KEYS -->"
head, rest = text.split(b, 1)
_, tail = rest.split(e, 1)
open(doc, "w").write(head + b + "\n" + table.rstrip("\n") + "\n" + e + tail)
' "$doc"
