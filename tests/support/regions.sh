# Sourced by the grading tests: into_region FILE TASK puts stdin's lines at the top of FILE's region
# for Task TASK's own includes and helpers (// TASK N BEGIN: your own includes ...). A submission's
# code must lie in a region: a line outside the regions is given code, which the grade does not
# compile. Fails (exit 1) when FILE has no such region. Relies on POSIX sh and awk.
into_region() {
  INTO_REGION_CODE=$(cat) awk -v task="$2" '
    { print }
    !done && index($0, "// TASK " task " BEGIN: your own includes") { print ENVIRON["INTO_REGION_CODE"]; done = 1 }
    END { if (!done) { print "into_region: " FILENAME " has no region for Task " task "'"'"'s helpers" > "/dev/stderr"; exit 1 } }' \
    "$1" > "$1.in-region" && mv "$1.in-region" "$1"
}
