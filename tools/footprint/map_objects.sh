#!/usr/bin/env bash
# Where the flash of one linked footprint app goes: .text + .rodata (+ unwind tables) per
# input object, largest first, from its GNU ld map file (the -Wl,-Map output).
#   tools/footprint/map_objects.sh <app.map> [rows]     (default 30 rows)
set -euo pipefail
map=$1
rows=${2:-30}
awk '
  /^Linker script and memory map/ { on = 1; next }
  !on { next }
  function hex(s,   i, n, c) {   # mawk has no strtonum
    n = 0; s = tolower(substr(s, 3))
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; n = n * 16 + c }
    return n
  }
  function add(sec, sz, file) {
    if (sec !~ /^\.(text|rodata|ARM\.ex)/) return
    sub(/.*\//, "", file)
    v[file] += sz; total += sz
  }
  /^ [.A-Z]/ && NF >= 4 && $2 ~ /^0x/ && $3 ~ /^0x/ { add($1, hex($3), $4); pending = ""; next }
  /^ [.A-Z]/ && NF == 1 { pending = $1; next }
  pending != "" && NF >= 3 && $1 ~ /^0x/ && $2 ~ /^0x/ { add(pending, hex($2), $3); pending = ""; next }
  { pending = "" }
  END { for (f in v) printf "%7d %s\n", v[f], f; printf "%7d (total flash of the program)\n", total }' "$map" |
  sort -rn | head -n "$((rows + 1))"
