#!/usr/bin/env bash
# End-to-end headless session with the real nodes: helix-launch launch/headless.launch.xml with the
# scripted pilot for a few seconds, then checks pilot_ctrls.csv and states.csv (columns per row, row count
# against duration x rate, increasing time). Fails when one of the nodes is not built.
#   headless_session.sh BIN_DIR REPO WORK_DIR
set -euo pipefail
bin_dir="$1"; repo="$2"; work="$3"

duration_s=4
rate_hz=100
# Rows expected: every frame of the run. Low bound 80 %: the logger may miss the first frames before DDS
# discovery matches it to the FDM, and a loaded CI machine makes the FDM skip frames (it resynchronizes and
# reports it); high bound: one frame more than duration x rate (the frame at t = duration).
expected=$((duration_s * rate_hz))
min_rows=$((expected * 80 / 100))
max_rows=$((expected + 1))
# The pilot starts last (after the FDM's start delay and its own trim wait), so fewer control rows.
min_ctrl_rows=$((expected * 50 / 100))

for exe in helix-launch fdm_node pilot_input_node logger_node; do
  if [[ ! -x "$bin_dir/$exe" ]]; then
    echo "FAIL: $bin_dir/$exe is missing; this test needs helix-launch, fdm_node, pilot_input_node and logger_node"
    exit 1
  fi
done

rm -rf "$work"
mkdir -p "$work"
# The README's attach example joins the session from outside (same domain and CYCLONEDDS_URI).
attach_pid=""
if [[ -x "$bin_dir/helix-attach-example" ]]; then
  "$bin_dir/helix-attach-example" --vehicle-id 9 --domain 37 --count 2 > "$work/attach.log" 2>&1 &
  attach_pid=$!
fi
# A DDS domain and vehicle id of its own: no traffic from other tests running at the same time.
set +e
"$bin_dir/helix-launch" "$repo/launch/headless.launch.xml" "duration:=${duration_s}s" "rate:=${rate_hz}Hz" \
  "output_dir:=$work/runs" vehicle_id:=9 domain:=37 --stop-timeout 5s 2>&1 | tee "$work/session.log"
code=${PIPESTATUS[0]}
set -e
fail() { echo "FAIL: $*"; exit 1; }
[[ $code -eq 0 ]] || fail "helix-launch exited with $code"

run="$work/runs/latest"
[[ -d "$run" ]] || fail "no $run directory"
for f in pilot_ctrls.csv states.csv; do [[ -s "$run/$f" ]] || fail "$run/$f missing or empty"; done

# Columns: time + 4 controls; time + 23 states (logger_node's default set: the paper's 20, airspeed, altitude,
# height above ground).
check_columns() {  # file, fields per row
  awk -F', *' -v n="$2" 'NF != n { print FILENAME ":" NR ": " NF " fields, expected " n; bad = 1; exit }
                        END { exit bad }' "$1" || fail "$1 has rows without $2 fields"
}
check_columns "$run/pilot_ctrls.csv" 5
check_columns "$run/states.csv" 24

# Row counts against duration x rate; sim time strictly increasing.
state_rows=$(wc -l < "$run/states.csv")
ctrl_rows=$(wc -l < "$run/pilot_ctrls.csv")
echo "states.csv: $state_rows rows (expected $expected, accepted $min_rows..$max_rows); pilot_ctrls.csv: $ctrl_rows rows"
(( state_rows >= min_rows && state_rows <= max_rows )) || fail "states.csv has $state_rows rows"
(( ctrl_rows >= min_ctrl_rows && ctrl_rows <= max_rows + rate_hz )) || fail "pilot_ctrls.csv has $ctrl_rows rows"
awk -F', *' 'NR > 1 && $1 + 0 <= last { print "states.csv:" NR ": time " $1 " after " last; bad = 1; exit }
             { last = $1 + 0 } END { exit bad }' "$run/states.csv" || fail "states.csv time not increasing"
grep -q "stopping" "$work/session.log" || fail "no shutdown in the session log"
if [[ -n "$attach_pid" ]]; then
  kill -INT "$attach_pid" 2>/dev/null || true
  wait "$attach_pid" || true
  cat "$work/attach.log"
  [[ $(grep -c '^t=' "$work/attach.log") -ge 2 ]] || fail "helix-attach-example saw no VehicleState"
fi
echo "PASS: headless session of ${duration_s} s at ${rate_hz} Hz"
