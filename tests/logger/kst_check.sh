#!/bin/sh
# kst2 check of a real logger_node run (ctest logger.kst_renders_pilot_ctrls):
# logger_node with the default files, the test publisher sending smooth PilotControls, then the paper's
# plot rendered headless: xvfb-run -a kst2 pilot_ctrls.csv -x 1 -y 2 -y 3 -y 4 -y 5 --png out.png, and the
# PNG checked for the curve colours (png_curves.py); then the run's pilot_ctrls.kst session file: its labels,
# and its rendering (a panel per control, the curves drawn). Usage: kst_check.sh LOGGER PUBLISHER WORKDIR
set -eu
logger=$1 publisher=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
domain=86 vehicle=806
rm -rf "$work" && mkdir -p "$work"
"$logger" --output-dir "$work/runs" --domain $domain --vehicle-id $vehicle --rate 100Hz >"$work/logger.out" 2>"$work/logger.err" &
lpid=$!
"$publisher" --domain $domain --vehicle-id $vehicle --topic PilotControls --count 2000 --rate 0Hz --pattern sine \
  >"$work/publisher.out" 2>"$work/publisher.err" || { kill $lpid; cat "$work/publisher.err"; exit 1; }
kill -TERM $lpid
wait $lpid || { echo "logger_node failed:"; cat "$work/logger.err"; exit 1; }
csv="$work/runs/latest/pilot_ctrls.csv"
test "$(wc -l <"$csv")" -eq 2000 || { echo "expected 2000 rows in $csv"; exit 1; }
timeout 60 xvfb-run -a kst2 "$csv" -x 1 -y 2 -y 3 -y 4 -y 5 --png "$work/pilot_ctrls.png" >"$work/kst.log" 2>&1 || true
test -s "$work/pilot_ctrls.png" || { echo "kst2 wrote no PNG:"; cat "$work/kst.log"; exit 1; }
echo "$work/pilot_ctrls.png: $(stat -c %s "$work/pilot_ctrls.png") bytes"
python3 "$here/png_curves.py" "$work/pilot_ctrls.png"
# The run's kst2 session file: one labelled panel per control ("name (unit)"), rendered from the file alone.
session="$work/runs/latest/pilot_ctrls.kst"
test -s "$session" || { echo "no $session"; exit 1; }
for label in 'collective (pilot)' 'lateral\\_cyclic (pilot)' 'longitudinal\\_cyclic (pilot)' 'pedal (pilot)' 'sim\\_time\\_s (s)'; do
  grep -q "overridetext=\"$label\"" "$session" || { echo "$session: no label '$label'"; exit 1; }
done
timeout 60 xvfb-run -a kst2 "$session" --png "$work/pilot_ctrls_kst.png" >"$work/kst_session.log" 2>&1 || true
test -s "$work/pilot_ctrls_kst.png" || { echo "kst2 wrote no PNG of $session:"; cat "$work/kst_session.log"; exit 1; }
echo "$work/pilot_ctrls_kst.png: $(stat -c %s "$work/pilot_ctrls_kst.png") bytes"
python3 "$here/png_curves.py" "$work/pilot_ctrls_kst.png"
