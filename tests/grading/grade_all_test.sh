#!/bin/sh
# make grade-all: a class of 20 submissions made here (the reference, the starter, the first 15
# seeded mistakes, and three mixtures) gives 20 reports and scores.csv; a second run grades none again
# (every report.json keeps a marker put into it after the first run); after one submission changes,
# a third run grades that one alone. The grades run on one check per rubric part (GRADE_ONLY), which is
# enough to tell the submissions apart.
# Usage: grade_all_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh, git, jq.
set -eu
src=$1 ref=$2 work=$3
export GRADE_CACHE=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
task_files=$(cat "$src/grading/task-files.txt")
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
# One check of each of the rubric's parts (a part with no check scores nothing).
export GRADE_ONLY=t1_draw_default_frame,t2_pick_sky_activates_nothing,t3_getPathAccumRbt_examples,t3_v_cycles_sky_robot1_robot2,t3_rotate_elbow_about_its_origin,t4_complete_robot_head_arms_legs
start=$(date +%s)
rm -rf "$work"; mkdir -p "$work/class"
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"
class=$work/class reports=$work/reports

reference() { mkdir -p "$1"; for f in $task_files; do cp "$src/$f" "$1/"; done; }
reference "$class/reference"
mkdir -p "$class/starter"
for f in $task_files; do awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/$f" > "$class/starter/$f"; done
for patch in $(ls "$src"/grading/instructor/mistakes/*.patch | head -n 15); do
  sub=$class/mistake-$(basename "$patch" .patch)
  reference "$sub"; (cd "$sub" && git apply "$patch") || fail "$patch does not apply"
done
reference "$class/starter-picker"; cp "$class/starter/picker.cpp" "$class/starter-picker/"
reference "$class/no-asst4/unzipped"; rm "$class/no-asst4/unzipped/asst4.cpp"  # one folder down, as a zip unpacks
mkdir -p "$class/no-asst4/__MACOSX"; echo junk > "$class/no-asst4/__MACOSX/._asst4.cpp"
reference "$class/two-mistakes"
(cd "$class/two-mistakes" && git apply "$src"/grading/instructor/mistakes/02-*.patch "$src"/grading/instructor/mistakes/13-*.patch) || fail "two mistakes"
count=$(ls "$class" | wc -l)
[ "$count" -eq 20 ] || fail "$count submissions made, not 20"

all() { sh "$src/grading/services/grade-all.sh" "$src" "$ref" "$class" "$reports" >"$work/run$1.log" 2>&1 || { tail -n 20 "$work/run$1.log" >&2; fail "grade-all run $1 failed"; }; }

# ---- first run: 20 reports and a CSV
all 1
[ "$(ls "$reports"/*/report.json | wc -l)" -eq 20 ] || fail "$(ls "$reports"/*/report.json | wc -l) reports, not 20"
csv=$reports/scores.csv
parts=$(awk '$1 == "part" { printf ",%s", $2 }' "$src/grading/checks/rubric.txt")
[ "$(head -n 1 "$csv")" = "name,score,task1,task2,task3,task4$parts,confinement,status" ] || fail "scores.csv header: $(head -n 1 "$csv")"
col() { head -n 1 "$csv" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
[ "$(grep -c ',"graded"$' "$csv")" -eq 20 ] || fail "not every row is graded: $(grep -v ',"graded"$' "$csv")"
row() { grep "^\"$1\"," "$csv"; }
field() { row "$1" | cut -d, -f"$2"; }
[ "$(field reference 2)" = 100 ] || fail "the reference: $(row reference)"
[ "$(field mistake-02-accum-includes-source "$(col accumulator)")" = 0 ] || fail "mistake 02 keeps the accumulator's points: $(row mistake-02-accum-includes-source)"
# the accumulator's mistake costs the accumulator part alone: every other part scores as the reference's
for part in $(awk '$1 == "part" && $2 != "accumulator" { print $2 }' "$src/grading/checks/rubric.txt"); do
  [ "$(field mistake-02-accum-includes-source "$(col "$part")")" = "$(field reference "$(col "$part")")" ] ||
    fail "mistake 02 costs part $part too: $(row mistake-02-accum-includes-source)"
done
[ "$(field mistake-13-robot-without-legs "$(col task4)")" = 0 ] || fail "mistake 13 keeps Task 4's points: $(row mistake-13-robot-without-legs)"
awk -F, -v s="$(field starter 2)" 'BEGIN { exit !(s < 100) }' || fail "the starter: $(row starter)"
[ -n "$(field reference "$(col confinement)" | tr -d '"')" ] || fail "no confinement in $(row reference)"
grep -q '^grade-all: the task files of no-asst4 are in its folder unzipped' "$reports/no-asst4/grade.log" ||
  fail "no-asst4 was not graded from the folder below it: $(head -3 "$reports/no-asst4/grade.log")"
awk -F, -v s="$(field no-asst4 2)" 'BEGIN { exit !(s > 0 && s < 100) }' || fail "no-asst4 (one folder down): $(row no-asst4)"
for name in $(ls "$class"); do
  [ "$(jq -r .score "$reports/$name/report.json" | awk '{ printf "%.1f", $1 }')" = "$(printf '%.1f' "$(field "$name" 2)")" ] ||
    fail "$name: the CSV's score is not the report's"
done
echo "first run: 20 reports, scores.csv ($(grep -c '^graded ' "$work/run1.log") graded) in $(( $(date +%s) - start )) s"

# ---- second run: nothing changed, nothing graded (each report.json keeps the marker put into it)
for r in "$reports"/*/report.json; do jq '. + {"grade_all_test_marker": true}' "$r" > "$r.tmp" && mv "$r.tmp" "$r"; done
cp "$csv" "$work/scores-1.csv"
all 2
grep -q '^grade-all: 0 graded, 20 unchanged, 0 not graded' "$work/run2.log" || fail "second run: $(tail -n 1 "$work/run2.log")"
for r in "$reports"/*/report.json; do jq -e '.grade_all_test_marker' "$r" >/dev/null || fail "$r was written again"; done
cmp -s "$csv" "$work/scores-1.csv" || fail "the second run's scores.csv differs"
echo "second run: nothing graded again, every report as it was"

# ---- one submission changes: it alone is graded again
(cd "$class/reference" && git apply "$src"/grading/instructor/mistakes/13-*.patch)
all 3
grep -q '^grade-all: 1 graded, 19 unchanged, 0 not graded' "$work/run3.log" || fail "third run: $(tail -n 1 "$work/run3.log")"
! jq -e '.grade_all_test_marker' "$reports/reference/report.json" >/dev/null || fail "the changed submission was not graded"
[ "$(field reference 6)" = 0 ] || fail "the changed reference keeps Task 4's points: $(row reference)"
echo "third run: the changed submission alone graded again; $(( $(date +%s) - start )) s in all"
