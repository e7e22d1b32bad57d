#!/usr/bin/env bash
# Builds oneshot_calib in the catkin workspace build_ws/ inside the repository (Release).
# Usage: scripts/build.sh [extra catkin_make arguments, e.g. tests]
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# build_ws/src/oneshot_calib is a directory of links to the repository's top-level
# entries, not one link to the whole repository: that would put build_ws/ inside the
# package's own tree, a loop that tools walking the package (rosrun) trip over.
PKG="$ROOT/build_ws/src/oneshot_calib"
[ -L "$PKG" ] && rm "$PKG"
mkdir -p "$PKG"
find "$PKG" -maxdepth 1 -type l ! -exec test -e {} \; -delete
for entry in "$ROOT"/*; do
  case "$(basename "$entry")" in build_ws | out) continue ;; esac
  ln -sfn "$entry" "$PKG/$(basename "$entry")"
done
cd "$ROOT/build_ws"
set +u; source /opt/ros/*/setup.bash 2>/dev/null || true; set -u
# ccache, where installed, makes rebuilds and sibling checkouts cheap (paths relative
# to the checkout's parent folder, so checkouts side by side share the cache).
LAUNCHER=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$ROOT")}" CCACHE_NOHASHDIR=true
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 "${LAUNCHER[@]}" -j2 "$@"
