#!/usr/bin/env bash
# Builds pixlit (release preset, <clone>/build) and runs the demo, pixlit-demo, which renders
# the demo scene into a memory buffer, writes it as a PNG and prints where. Installs missing
# Debian packages when run as root (otherwise names them). Works from any directory; extra
# arguments go to the demo.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/deps.sh
. "$root/tools/deps.sh"

pixlit_ensure_packages $pixlit_host_packages
pixlit_configure_release "$root"
targets=$(ninja -C "$root/build" -t targets all 2>/dev/null || true)   # no pipe: grep -q + pipefail
if ! grep -q '^pixlit-demo:' <<<"$targets"; then
  echo "pixlit demo.sh: this checkout has no pixlit-demo target yet (examples/demo.cmake)" >&2
  exit 1
fi
echo "pixlit: building pixlit-demo in $root/build"
(cd "$root" && cmake --build --preset release --target pixlit-demo)
demo=$(find "$root/build" -type f -name pixlit-demo -perm -u+x | head -n 1)
if [ -z "$demo" ]; then
  echo "pixlit demo.sh: built pixlit-demo but cannot find the executable under $root/build" >&2
  exit 1
fi
exec "$demo" "$@"
