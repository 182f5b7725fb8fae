#!/bin/sh
# signatures.sh SOURCE_DIR REFERENCE_BUILD_DIR HARNESS OUT EXPECTED [asst4-grade options...]: makes the
# seeded mistakes' signatures in OUT (grading/grader/diagnose.h): for each grading/instructor/mistakes/NAME.patch,
# the reference's task files with the patch applied are compiled and linked as the harness links a
# submission (the instructor's own code: not confined), every check runs on them, and the outputs of
# each check that fails are kept in OUT/NAME/CHECK/ (its expect-N files or probe.txt, and reason.txt,
# the run's reason for failing); OUT/NAME/what.txt is the patch's `# what:` line.
# OUT/key says what they were made from (the harness's stamp, the patches, the checks, the rubric,
# the grader that keeps and compares them, and what a signature holds): a second run with the same
# key, every check folder holding its reason, does nothing. Signatures kept before reasons were (no
# reason.txt) are made again: the grader that reads them compares reasons. With SIGNATURES_SAY=1 it
# only prints whether OUT is current or stale, making nothing. Called by grade.sh under the cache's
# lock. Relies on POSIX sh, git (git apply), sha256sum.
set -eu
src=$1 ref=$2 harness=$3 out=$4 expected=$5; shift 5
format="a signature: the failed check's expect-N files or probe.txt, and reason.txt"
key=$( (echo "$format"; cat "$harness/stamp"; cat "$src"/grading/instructor/mistakes/*.patch "$src/grading/checks/rubric.txt"
        for d in "$src/grading/checks/public" "$src/grading/instructor/checks/private"; do cat "$d"/*.check; done
        sha256sum < "$ref/grading/asst4-grade") | sha256sum | cut -c1-32)
current() {  # made from this key, and every check folder holds its run's reason
  [ "$(cat "$out/key" 2>/dev/null || true)" = "$key" ] || return 1
  for d in "$out"/*/*/; do
    [ ! -d "$d" ] || [ -f "$d/reason.txt" ] || return 1
  done
}
if [ "${SIGNATURES_SAY:-}" = 1 ]; then
  if current; then echo current; else echo stale; fi
  exit 0
fi
if current; then exit 0; fi
rm -rf "$out.new"; mkdir -p "$out.new"; chmod 700 "$out.new"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
compile=$(cat "$harness/compile.txt")
for patch in "$src"/grading/instructor/mistakes/*.patch; do
  name=$(basename "$patch" .patch) m=$work/$name
  mkdir -p "$m/src"
  for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$m/src/"; done
  (cd "$m/src" && git apply "$patch") || { echo "signatures: $patch does not apply to the reference's task files" >&2; exit 3; }
  objects=""
  for f in $(cat "$src/grading/task-files.txt"); do
    if cmp -s "$src/$f" "$m/src/$f"; then objects="$objects $harness/reference/$f.o"
    else (cd "$m/src" && $compile -o "$m/$f.o" -c "$f") || { echo "signatures: $name's $f does not compile" >&2; exit 3; }
         objects="$objects $m/$f.o"
    fi
  done
  for program in asst4-headless asst4-probe; do
    sh -c "$(sed -e "s|@OUT@|$m/$program|" -e "s|@CORE@|$objects $harness/given/libcore.a|" "$harness/link-$program.txt")" ||
      { echo "signatures: $name's $program does not link" >&2; exit 3; }
  done
  cp -r "$harness/build/shaders" "$m/"
  mkdir -p "$out.new/$name"
  sed -n 's/^# what: //p' "$patch" | head -1 > "$out.new/$name/what.txt"
  # Its failed checks' outputs: exit 1 (some failed) is what a mistake is for.
  status=0
  "$ref/grading/asst4-grade" --headless "$m/asst4-headless" --probe "$m/asst4-probe" --expected "$expected" \
    --out "$m/report" --keep-outputs "$out.new/$name" --unconfined "$@" >"$m/grade.log" 2>&1 || status=$?
  [ $status -le 1 ] || { echo "signatures: grading $name failed: $(tail -2 "$m/grade.log")" >&2; exit 3; }
done
echo "$key" > "$out.new/key"
rm -rf "$out"; mv "$out.new" "$out"
