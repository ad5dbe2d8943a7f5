#!/usr/bin/env bash
# Footprint report for the Cortex-M4F build of pixlit (arm-none-eabi, release), for the build
# configurations "everything" (PIXLIT_VARIANTS=all, PIXLIT_GL_VERTEX_STAGE=all; -Os) and
# "minimal" (one per-pixel variant key, $FOOTPRINT_KEY, and the float eye-space Gouraud vertex
# stage only; -Os and -O2), plus "minimal-float" at -Os (the same with a float-rung key):
#  1. every module compiled: .text / .rodata / .data+.bss summed over each static library;
#  2. linked configurations: the apps in tools/footprint/apps/, linked with --gc-sections,
#     minus the empty baseline app, split per module from the linker map;
#  3. RAM of a 320x240 RGB565 frame rendered whole versus as 16-row strips (16-bit depth).
# Each app is also run under qemu-system-arm (mps2-an386) and must exit 0.
#  4. for each minimal app, the largest objects it links (tools/footprint/map_objects.sh).
#   tools/footprint/footprint.sh [work dir]     (default <clone>/build-footprint)
# FOOTPRINT_KEY: the per-pixel variant of the minimal build (default below; the
# perpixel_strips app draws with whatever single key is compiled); FOOTPRINT_FLOAT_KEY: the
# one of the third, -Os only, minimal build.
# Needs: gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
#        qemu-system-arm (optional: without it the apps are not run), cmake, ninja-build.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:-$root/build-footprint}
mkdir -p "$work"
size=arm-none-eabi-size
fail=0

# archive_sizes <lib.a>: "text rodata unwind data bss" summed over every member's sections
archive_sizes() {
  "$size" -A "$1" | awk '
    $1 ~ /^\.text/ { t += $2 } $1 ~ /^\.rodata/ { r += $2 } $1 ~ /^\.ARM\.ex/ { u += $2 }
    $1 ~ /^\.data/ { d += $2 } $1 ~ /^\.bss/ { b += $2 }
    END { printf "%d %d %d %d %d\n", t, r, u, d, b }'
}
# elf_sizes <elf>: the same for a linked program
elf_sizes() { archive_sizes "$1"; }
# elf_flash <elf>: .text + .rodata + unwind of a linked program
elf_flash() { read -r t r u _ < <(elf_sizes "$1"); echo $((t + r + u)); }

# map_by_module <map>: "<group> text rodata unwind data bss" from a GNU ld map file
map_by_module() {
  awk '
    /^Linker script and memory map/ { on = 1; next }
    !on { next }
    function hex(s,   i, n, c) {   # mawk has no strtonum
      n = 0; s = tolower(substr(s, 3))
      for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; n = n * 16 + c }
      return n
    }
    function add(sec, sz, file,   g, k) {
      if (file ~ /libpixlit_[a-z_]+\.a\(/) { g = file; sub(/.*libpixlit_/, "", g); sub(/\.a\(.*/, "", g) }
      else if (file ~ /apps\/.*\.obj/) g = "app"
      else if (file ~ /startup/) g = "startup"
      else if (file ~ /libstdc\+\+|libsupc\+\+/) g = "libstdc++"
      else g = "newlib+libgcc"
      if (sec ~ /^\.text/) k = 1; else if (sec ~ /^\.rodata/) k = 2; else if (sec ~ /^\.ARM\.ex/) k = 3
      else if (sec ~ /^\.data/) k = 4; else if (sec ~ /^\.bss/ || sec ~ /^COMMON/) k = 5; else return
      v[g, k] += sz; groups[g] = 1
    }
    # " .text.name 0xaddr 0xsize file" or a long name alone, then "   0xaddr 0xsize file"
    /^ [.A-Z]/ && NF >= 4 && $2 ~ /^0x/ && $3 ~ /^0x/ { add($1, hex($3), $4); pending = ""; next }
    /^ [.A-Z]/ && NF == 1 { pending = $1; next }
    pending != "" && NF >= 3 && $1 ~ /^0x/ && $2 ~ /^0x/ { add(pending, hex($2), $3); pending = ""; next }
    { pending = "" }
    END { for (g in groups) printf "%s %d %d %d %d %d\n", g, v[g,1], v[g,2], v[g,3], v[g,4], v[g,5] }' "$1" | sort
}

have_qemu=0
command -v qemu-system-arm >/dev/null 2>&1 && have_qemu=1

key=${FOOTPRINT_KEY:-surface_local/register_combiners/L1[d]/nm+ss}
# A float-rung key as well, at -Os only: the cheapest per-pixel kernel on a core with an FPU.
float_key=${FOOTPRINT_FLOAT_KEY:-surface_local/float_exact/L1[d]/nm+ss}

# Configurations: optimisation level, a label, PIXLIT_VARIANTS (the per-pixel kernels
# compiled) and PIXLIT_GL_VERTEX_STAGE (what the Gouraud vertex stage compiles).
# The everything build runs at -Os only: at -O2 it compiled every kernel a second time for one
# table column (docs/embedded.md keeps the last -O2 figures). It splits the kernels over two
# translation units (PIXLIT_KERNEL_PARTS) so that both cores compile them; the one-key builds
# keep one, so that their libraries hold no duplicated helpers.
for config in "Os minimal $key minimal 1" "O2 minimal $key minimal 1" "Os minimal-float $float_key minimal 1" \
              "Os all all all 2"; do
  read -r opt label variants glstage parts <<<"$config"
  b=$work/m4f-$opt-$label
  variants_text="PIXLIT_VARIANTS=$variants PIXLIT_GL_VERTEX_STAGE=$glstage"
  echo "== Cortex-M4F (-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard), -$opt, $variants_text: building in $b"
  cmake -S "$root/tools/footprint" -B "$b" -G Ninja \
    -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/arm-none-eabi.cmake" -DPIXLIT_MCU=cortex-m4f \
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-$opt -DNDEBUG" \
    "-DCMAKE_C_FLAGS_RELEASE=-$opt -DNDEBUG" -DPIXLIT_WERROR=ON "-DPIXLIT_VARIANTS=$variants" \
    "-DPIXLIT_GL_VERTEX_STAGE=$glstage" "-DPIXLIT_KERNEL_PARTS=$parts" >"$b.log" 2>&1 ||
    { cat "$b.log"; exit 1; }
  # Each module on its own, so that one that does not build is reported and the rest measured.
  broken=""
  for m in platform core raster lighting; do
    cmake --build "$b" -j "${PIXLIT_JOBS:-2}" --target "pixlit_$m" >>"$b.log" 2>&1 || broken="$broken $m"
  done
  # Then the apps, one by one for the same reason.
  apps_failed=""
  targets=$(ninja -C "$b" -t targets all 2>/dev/null || true)
  for src in "$root"/tools/footprint/apps/*.cpp; do
    app=$(basename "$src" .cpp)
    if grep -q "^fp-$app.elf:" <<<"$targets"; then
      cmake --build "$b" -j "${PIXLIT_JOBS:-2}" --target "fp-$app" >>"$b.log" 2>&1 || apps_failed="$apps_failed $app"
    fi
  done
  if [ -n "$broken$apps_failed" ]; then
    echo "NOT BUILT at -$opt: modules:${broken:- none} apps:${apps_failed:- none} (see $b.log)"
    fail=1
  fi

  echo
  echo "### -$opt, $variants_text: every module compiled (sum over each static library, bytes)"
  echo
  echo "| module | .text | .rodata | unwind (.ARM.exidx/extab) | .data + .bss |"
  echo "|---|---:|---:|---:|---:|"
  tt=0; tr=0; tu=0; td=0
  for m in platform core raster lighting; do
    lib=$(find "$b" -name "libpixlit_$m.a" | head -n 1)
    case " $broken " in *" $m "*) lib="" ;; esac
    [ -n "$lib" ] || { echo "| $m | (does not build) | | | |"; continue; }
    read -r t r u d bs < <(archive_sizes "$lib")
    echo "| $m | $t | $r | $u | $((d + bs)) |"
    tt=$((tt + t)); tr=$((tr + r)); tu=$((tu + u)); td=$((td + d + bs))
  done
  echo "| **all** | **$tt** | **$tr** | **$tu** | **$td** |"

  read -r bt br bu bd bb < <(elf_sizes "$b/fp-baseline.elf")
  echo
  echo "### -$opt, $variants_text: linked configurations (app minus the empty baseline app, --gc-sections, bytes)"
  echo
  echo "| app | flash (.text+.rodata+unwind) | .text | .rodata | RAM (.data+.bss) | stack high-water | runs on mps2-an386 |"
  echo "|---|---:|---:|---:|---:|---:|---|"
  for elf in "$b"/fp-*.elf; do
    app=$(basename "$elf" .elf); app=${app#fp-}
    [ "$app" = baseline ] && continue
    read -r t r u d bs < <(elf_sizes "$elf")
    ran="not run (no qemu)"
    if [ "$have_qemu" = 1 ]; then
      if PIXLIT_MPS2_TIMEOUT=120 "$root/cmake/boards/mps2/run-mps2.sh" -M mps2-an386 "$elf" >"$b/$app.run.log" 2>&1; then
        ran=ok
      else
        ran="FAILED (exit $?)"; fail=1
      fi
    fi
    stack=$(sed -n 's/^stack_bytes=//p' "$b/$app.run.log" 2>/dev/null | head -n 1)
    extra=$(grep -E '^(arena_bytes_needed|workspace_bytes_needed|rasterizer_bytes|render_status)=' "$b/$app.run.log" 2>/dev/null | tr '\n' ' ' || true)
    echo "| $app | $(( (t - bt) + (r - br) + (u - bu) )) | $((t - bt)) | $((r - br)) | $(( (d - bd) + (bs - bb) )) | ${stack:-n/a} | $ran ${extra:+($extra)} |"
  done
  echo
  echo "Per module inside each linked app (from the linker map; bytes of .text / .rodata / .data+.bss):"
  echo
  for elf in "$b"/fp-*.elf; do
    app=$(basename "$elf" .elf); app=${app#fp-}
    [ "$app" = baseline ] && continue
    line="- $app:"
    while read -r g t r u d bs; do
      line="$line $g $t/$r/$((d + bs));"
    done < <(map_by_module "$b/fp-$app.map")
    echo "$line"
  done
  if [ "$label" != all ]; then
    for app in gouraud_strips perpixel_strips; do
      [ -f "$b/fp-$app.map" ] || continue
      echo
      echo "Largest objects linked into $app (.text+.rodata+unwind, bytes; the baseline app alone is $(elf_flash "$b/fp-baseline.elf")):"
      echo
      "$root/tools/footprint/map_objects.sh" "$b/fp-$app.map" 15 | sed 's/^/    /'
    done
  fi
  skipped=$(tr -d '\n' <"$b/skipped.txt")
  if [ -n "${skipped// /}" ]; then
    echo
    echo "Apps not built (their headers are not in this checkout): $skipped"
  fi
  echo
done

cat <<EOF2
### RAM for a 320x240 RGB565 frame with a 16-bit depth buffer (buffers only)

| | colour | depth | total |
|---|---:|---:|---:|
| whole frame | $((320 * 240 * 2)) | $((320 * 240 * 2)) | $((320 * 240 * 4)) |
| one 16-row strip | $((320 * 16 * 2)) | $((320 * 16 * 2)) | $((320 * 16 * 4)) |

The raster_frame and raster_strips rows above add the rasterizer's arena and state to these
(their RAM column minus these buffers is pixlit's own RAM, stack not included).
EOF2
exit "$fail"
