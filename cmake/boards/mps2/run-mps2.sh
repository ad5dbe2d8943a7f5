#!/bin/sh
# Runs a bare-metal Cortex-M test ELF (newlib rdimon, semihosting) under qemu-system-arm and
# returns its exit status. The toolchain file makes this CMAKE_CROSSCOMPILING_EMULATOR, so
# ctest and add_test(COMMAND <target>) use it unchanged.
#   run-mps2.sh [-M mps2-an386] program.elf [program args...]
# Program arguments reach argv through semihosting: each is wrapped in double quotes (newlib's
# crt0 splits on blanks but honours quotes) and its commas are doubled (QEMU option syntax).
# Env: PIXLIT_MPS2_TIMEOUT seconds (default 900), QEMU_SYSTEM_ARM (default qemu-system-arm).
# Exit status: the program's; 1 after a fault (startup.c prints which); 124 on a hang.
set -eu
machine=mps2-an386
if [ "${1:-}" = "-M" ]; then machine=$2; shift 2; fi
[ $# -ge 1 ] || { echo "usage: $0 [-M machine] program.elf [args...]" >&2; exit 2; }
elf=$1; shift
q() { printf '"%s"' "$(printf '%s' "$1" | sed 's/,/,,/g')"; }
cfg="enable=on,target=native,arg=$(q "$(basename "$elf")")"
for a in "$@"; do cfg="$cfg,arg=$(q "$a")"; done
limit=${PIXLIT_MPS2_TIMEOUT:-900}
status=0
# --foreground: keep QEMU in the caller's process group, so that when an outer limit (ctest's
# TIMEOUT, the CI step's timeout) kills the group, QEMU goes too; without it timeout makes a
# group of its own and an orphaned QEMU ran on for the full $limit after the step had failed.
timeout --foreground "$limit" "${QEMU_SYSTEM_ARM:-qemu-system-arm}" \
    -M "$machine" -nographic -monitor none -serial none \
    -semihosting-config "$cfg" -kernel "$elf" || status=$?
case $status in
  0) ;;
  124) echo "*** $(basename "$elf") on $machine: no exit after ${limit} s (hang), killed" >&2 ;;
  134) echo "*** $(basename "$elf") on $machine: QEMU aborted (core lockup: fault inside a fault handler)" >&2 ;;
  *) echo "*** $(basename "$elf") on $machine: exit status $status" >&2 ;;
esac
exit "$status"
