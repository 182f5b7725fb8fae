# shellcheck shell=sh
# Sourced (by sh) by the tests of the sandbox's rootless level (levels_test.sh,
# tests/grading/hostile_test.sh, chroot_test.sh). That level is bubblewrap in a user namespace made
# by an ordinary user, which the kernel may refuse: in a chroot, under a container's seccomp
# profile (or tests/sandbox/deny_namespaces), with user.max_user_namespaces=0 or Debian's
# kernel.unprivileged_userns_clone=0; Ubuntu's AppArmor restriction lets the namespace be made but
# not its uid map written.
#
# userns_refused [WRAPPER...] asks the kernel, as WRAPPER... runs it (e.g. setpriv ... to ask as
# nobody): it makes a user namespace and maps a uid in it, as bubblewrap does, with
# `unshare --user --map-root-user true`. True (0) when that is refused, and then userns_refusal
# says what was refused and unshare's own message; false (1) when it works. Needs unshare(1).
userns_refused() {
  if userns_message=$("$@" unshare --user --map-root-user true 2>&1); then
    userns_refusal=""
    return 1
  fi
  userns_refusal="the kernel refuses unprivileged user namespaces here (unshare --user --map-root-user as $("$@" id -un 2>/dev/null || echo "this user"): $(echo "$userns_message" | tr '\n' ' ' | sed 's/ *$//'))"
  return 0
}
