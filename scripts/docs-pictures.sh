#!/bin/sh
# The documents' pictures, made by the app itself: each docs/*.png from its demo script (or, for
# the default scene, from no script) with the headless runner. `make docs-pictures` writes them;
# tests/docs_pictures_test.sh checks that the committed ones are what the code draws now.
# Usage: docs-pictures.sh HEADLESS OUT_DIR (OUT_DIR=docs to rewrite them). Relies on sh.
set -eu
headless=$1
out=$2
mkdir -p "$out"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
draw() {  # PICTURE [--script SCRIPT]
  picture=$1
  shift
  "$headless" "$@" --screenshot "$out/$picture.png" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
}
draw default-scene
for pair in pose-demo:posed id-view-demo:id-view triads-demo:triads; do
  draw "${pair#*:}" --script "$(dirname "$0")/../docs/${pair%%:*}.txt"
done
