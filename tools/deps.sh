# Sourced by tools/test.sh and tools/demo.sh: makes sure the Debian packages that a host build
# needs are installed. As root it installs the missing ones with apt-get; otherwise it names
# them and stops. PIXLIT_SKIP_DEPS=1 skips the check (for machines without dpkg).
pixlit_host_packages="cmake ninja-build g++ doctest-dev libglm-dev libstb-dev"
# The test suite also compares against Mesa's fixed-function lighting (tests/conformance).
pixlit_test_packages="$pixlit_host_packages libosmesa6-dev"

pixlit_ensure_packages() {   # pixlit_ensure_packages <package...>
  if [ "${PIXLIT_SKIP_DEPS:-0}" = 1 ]; then return 0; fi
  if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "pixlit: no dpkg-query here; make sure these (Debian names) are installed: $*" >&2
    echo "pixlit: then run again with PIXLIT_SKIP_DEPS=1" >&2
    return 1
  fi
  local missing=() p
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -eq 0 ]; then
    echo "pixlit: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    if [ "${PIXLIT_APT_UPDATED:-0}" != 1 ]; then
      apt-get update -qq
      export PIXLIT_APT_UPDATED=1
    fi
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "pixlit: missing Debian packages: ${missing[*]}" >&2
    echo "pixlit: install them with:" >&2
    echo "    sudo apt-get install --no-install-recommends ${missing[*]}" >&2
    return 1
  fi
}

# Configure build/ with the release preset (the source tree's CMakePresets.json).
pixlit_configure_release() {   # pixlit_configure_release <source root>
  local root=$1
  if [ -f "$root/build/CMakeCache.txt" ] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" "$root/build/CMakeCache.txt"; then
    echo "pixlit: $root/build was configured with another generator; remove it first" >&2
    return 1
  fi
  mkdir -p "$root/build"
  (cd "$root" && cmake --preset release >"$root/build/configure.log" 2>&1) || {
    cat "$root/build/configure.log" >&2
    echo "pixlit: configure failed (log above, also in $root/build/configure.log)" >&2
    return 1
  }
}
