#!/bin/sh
# Packs the grader for a grading service: the tracked files that grading/audiences.txt gives the
# autograder (no tests, benchmarks, CI, documents or instructor docs; the seeded mistakes go, for the
# report to name them; asst4/, with
# the list of its files in asst4/.tracked-files, which grade.sh reads where there is no git), and the service's scripts
# from grading/services/. gradescope: a zip with setup.sh and run_autograder at its top (upload
# it under Configure Autograder). prairielearn: a zip with a Dockerfile (FROM ubuntu:22.04; runs
# setup.sh) to build the external grader's image from. grading/instructor/grading.md says how to use them.
# Usage: grading/services/make-autograder.sh SOURCE_DIR OUT.zip [gradescope|prairielearn]
# Relies on POSIX sh, git, tar and zip.
set -eu
if [ $# -lt 2 ] || [ $# -gt 3 ]; then echo "usage: $0 SOURCE_DIR OUT.zip [gradescope|prairielearn]" >&2; exit 2; fi
src=$(cd "$1" && pwd) out=$2 format=${3:-gradescope}
case $format in gradescope|prairielearn) ;; *) echo "make-autograder: unknown format '$format': gradescope or prairielearn" >&2; exit 2 ;; esac
case $out in *.zip) ;; *) echo "make-autograder: $out: the output is a zip file (name it NAME.zip)" >&2; exit 2 ;; esac
command -v zip >/dev/null 2>&1 || { echo "make-autograder: zip is not installed (scripts/install-deps.sh all installs it)" >&2; exit 2; }
outdir=$(cd "$(dirname "$out")" 2>/dev/null && pwd) || { echo "make-autograder: $(dirname "$out") is not a folder" >&2; exit 2; }
out=$outdir/$(basename "$out")

stage=$(mktemp -d "${TMPDIR:-/tmp}/asst4-autograder.XXXXXX")
trap 'rm -rf "$stage"' EXIT
mkdir "$stage/asst4"
sh "$src/grading/pipeline/files-for.sh" "$src" autograder > "$stage/files"  # grading/audiences.txt
(cd "$src" && tar -cf - -T "$stage/files") | (cd "$stage/asst4" && tar -xf -)
mv "$stage/files" "$stage/asst4/.tracked-files"
cp "$src/grading/services/setup.sh" "$stage/"
if [ "$format" = gradescope ]; then
  cp "$src/grading/services/run_autograder" "$stage/"
else
  cp "$src/grading/services/Dockerfile" "$stage/"
fi
chmod 755 "$stage/setup.sh" "$stage/run_autograder" 2>/dev/null || true
rm -f "$out"
(cd "$stage" && zip -qr "$out" .)
echo "make-autograder: wrote $out ($format, $(grep -c '' "$stage/asst4/.tracked-files") files of the tree)"
