# Sourced by the grading tests: a simulated container's instructor side, as an instructor has it after
# `git clone` with the usual umask 022 (folders 0755, files 0644, all root's):
#   make_container DIR SOURCE_DIR REFERENCE_BUILD_DIR
# makes DIR/tree (SOURCE_DIR's tracked files as they are in the work tree, with .tracked-files for
# grade.sh, no .git) and DIR/build (the programs grade.sh runs: asst4-headless, grading/asst4-grade,
# grading/asst4-sandbox, copied from REFERENCE_BUILD_DIR). The caller runs grade.sh under
# tests/sandbox/deny_namespaces (no namespace can be made, as under Docker's default profile).
# Relies on sh, git, tar.
make_container() {
  rm -rf "$1"; mkdir -p "$1/tree" "$1/build/grading"
  chmod 755 "$1" "$1/tree" "$1/build" "$1/build/grading"
  (cd "$2" && git ls-files) > "$1/tree/.tracked-files"
  (cd "$2" && tar -cf - -T "$1/tree/.tracked-files") | (cd "$1/tree" && tar -xf -)
  chmod 644 "$1/tree/.tracked-files"
  cp "$3/asst4-headless" "$1/build/"
  cp "$3/grading/asst4-grade" "$3/grading/asst4-sandbox" "$1/build/grading/"
  chmod -R u+rwX,go+rX,go-w "$1"
}

# apply_lock_down LOG: runs the commands that grade.sh's refusal in LOG says to run (its indented
# "chmod ..." and "export GRADE_CACHE=..." lines), as an instructor would; prints them.
apply_lock_down() {
  grep -E '^  (chmod 700|chmod -R o-rwx|export GRADE_CACHE=)' "$1" | sed 's/^  //' > "$1.commands"
  [ -s "$1.commands" ] || { echo "FAIL: the refusal in $1 names no command to run: $(cat "$1")" >&2; exit 1; }
  sed 's/^/  ran: /' "$1.commands"
  . "$1.commands"
}
