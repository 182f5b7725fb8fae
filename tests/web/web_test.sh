#!/usr/bin/env bash
# ctest web_in_chromium: the page of make web in Debian's headless Chromium against asst4-headless
# (tests/web/web_test.mjs says what it proves). Usage: web_test.sh SOURCE_DIR BUILD_DIR WEB_DIR.
# Installs playwright-core from the npm registry (tests/web/package.json and its lockfile) into
# BUILD_DIR/web-test once; it downloads no browser. Exit 77 (skipped) only where Chromium cannot
# start; a missing page or npm is a failure that says what to run.
set -euo pipefail
source_dir=$1 build=$2 web=$3
here=$source_dir/tests/web
work=$build/web-test
chromium=${CHROMIUM:-/usr/bin/chromium}

fail() { echo "web_test: $*" >&2; exit 1; }
[ -f "$web/asst4.html" ] && [ -f "$web/asst4.js" ] && [ -f "$web/asst4.wasm" ] && [ -f "$web/asst4.data" ] ||
  fail "no page in $web: run make web (make test does)"
if [ ! -x "$chromium" ]; then
  echo "web_test: SKIP: no Chromium at $chromium (scripts/install-deps.sh web installs Debian's chromium)" >&2
  exit 77
fi
command -v node >/dev/null || fail "needs node: run scripts/install-deps.sh web"
command -v npm >/dev/null || fail "needs npm: run scripts/install-deps.sh web"

mkdir -p "$work"
# npm ci again only when the lockfile changed.
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" || [ ! -d "$work/node_modules/playwright-core" ]; then
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error) >"$work/npm.log" 2>&1 ||
    { tail -20 "$work/npm.log" >&2; fail "npm ci failed (log: $work/npm.log)"; }
fi
# Next to its node_modules, where the module's import of playwright-core is resolved.
cp "$here/web_test.mjs" "$work/web_test.mjs"
rm -rf "$work/out"
exec node "$work/web_test.mjs" --web="$web" --headless="$build/asst4-headless" --compare="$build/asst4-compare" \
  --out="$work/out" --chromium="$chromium"
