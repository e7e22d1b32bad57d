#!/usr/bin/env bash
# A deliberately mis-set start for refine_calibration (issue 11's first target): the
# drive's true left fx, cx, cy and baseline (DRIVE/true_calib_cam_to_cam.txt, as
# synth_drive writes it) moved by the given offsets and held fixed, the rest of the rig
# re-solved from the drive's one-shot scene (DRIVE/calib_scene/, square 0.06 m).
# Writes OUT/calib_cam_to_cam.txt (pass it as --start). docs/benchmarks.md.
# Usage: scripts/misset_start.sh DRIVE OUT [DFX_PX DCX_PX DCY_PX DBASELINE_MM] (default 8 -6 4 3)
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -eq 2 ] || [ $# -eq 6 ] || { echo "usage: $0 DRIVE OUT [DFX_PX DCX_PX DCY_PX DBASELINE_MM]" >&2; exit 2; }
DRIVE=$1 OUT=$2
TRUTH="$DRIVE/true_calib_cam_to_cam.txt"
[ -f "$TRUTH" ] || { echo "$0: no $TRUTH (a synth_drive output folder?)" >&2; exit 1; }
[ -f "$DRIVE/calib_scene/left.png" ] || { echo "$0: no $DRIVE/calib_scene/left.png" >&2; exit 1; }
read -r FX CX CY BASELINE < <(awk -v dfx="${3:-8}" -v dcx="${4:--6}" -v dcy="${5:-4}" -v db="${6:-3}" '
  $1 == "K_00:" { fx = $2; cx = $4; cy = $7 } $1 == "T_01:" { b = sqrt($2 * $2 + $3 * $3 + $4 * $4) }
  END { if (fx == "" || b == "") exit 1; printf "%.6f %.6f %.6f %.9f\n", fx + dfx, cx + dcx, cy + dcy, b + db / 1000 }' "$TRUTH") ||
  { echo "$0: $TRUTH has no K_00 or T_01" >&2; exit 1; }
echo "mis-set start: fx0 $FX, cx0 $CX, cy0 $CY px, baseline $BASELINE m"
"$ROOT/build_ws/devel/lib/oneshot_calib/calibrate" --left "$DRIVE/calib_scene/left.png" \
  --right "$DRIVE/calib_scene/right.png" --square 0.06 --fix fx0,cx0,cy0,baseline \
  --fx0 "$FX" --cx0 "$CX" --cy0 "$CY" --baseline "$BASELINE" --out "$OUT"
