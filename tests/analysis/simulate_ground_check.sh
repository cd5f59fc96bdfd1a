#!/bin/sh
# helix-analyze simulate --start ground and engine events from the command line (ctest
# analysis.cli.simulate_ground): at rest on the gear for 2 s (on_ground 1 in every row, the height above the
# ground constant to the millimetre), a ground elevation moves the aircraft with the terrain, --airspeed with
# --start ground and engine events on a configuration without engines are refused with a message naming the
# option. Usage: simulate_ground_check.sh HELIX_ANALYZE CONFIG_DIR WORKDIR
set -eu
analyze=$1 config=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "simulate_ground_check: $*"; exit 1; }
"$analyze" simulate --config "$config/bo105.xml" --start ground --duration 2s --output-every 10 --csv "$work/g.csv"
test "$(wc -l <"$work/g.csv")" -eq 21 || fail "expected 21 rows in g.csv"
awk -F', ' '$25 != 1 { bad = 1 } END { exit bad }' "$work/g.csv" || fail "a row off the ground"
awk -F', ' 'NR == 1 { h = $24 } { d = $24 - h; if (d < 0) d = -d; if (d > 1e-3) bad = 1 } END { exit bad }' "$work/g.csv" ||
  fail "the height above the ground moved"
# On a terrain 1000 m up, the CG is 1000 m higher (z down) at the same height above it.
"$analyze" simulate --config "$config/bo105.xml" --start ground --ground-elevation 1000m --duration 0s --csv "$work/h.csv"
awk -F', ' -v z0="$(head -n 1 "$work/g.csv" | cut -d, -f13)" -v h0="$(head -n 1 "$work/g.csv" | cut -d, -f24)" \
  '{ dz = $13 - (z0 - 1000); dh = $24 - h0; if (dz * dz > 1e-4 || dh * dh > 1e-4) bad = 1 } END { exit bad }' "$work/h.csv" ||
  fail "ground elevation 1000 m: $(cat "$work/h.csv" | cut -d, -f13,24)"
# Both engines failing in a hover at 500 m: the rotor speed falls with the collective held.
"$analyze" simulate --config "$config/bo105.xml" --airspeed 0kt --altitude 500m --duration 3s --output-every 100 \
  --input engine_failure:start=1s --csv "$work/f.csv"
awk -F', ' 'NR == 1 { o = $22 } END { exit !($22 < 0.85 * o) }' "$work/f.csv" || fail "the rotor speed did not decay"
# Refusals.
if "$analyze" simulate --config "$config/bo105.xml" --start ground --airspeed 10kt --duration 1s >/dev/null 2>"$work/e1"; then
  fail "--airspeed with --start ground accepted"; fi
grep -q -- "--airspeed: only with --start air" "$work/e1" || fail "message: $(cat "$work/e1")"
if "$analyze" simulate --config "$config/bo105.xml" --airspeed 0kt --altitude 500m --duration 1s \
     --input engine_failure:start=0.5s:engine=3 >/dev/null 2>"$work/e2"; then fail "engine 3 of 2 accepted"; fi
grep -q -- "--input: engine 3: the configuration has 2 engines" "$work/e2" || fail "message: $(cat "$work/e2")"
if "$analyze" simulate --config "$config/validation/puma_helisim.xml" --airspeed 0kt --altitude 500m --duration 1s \
     --input engine_failure:start=0.5s >/dev/null 2>"$work/e3"; then fail "engine events without engines accepted"; fi
grep -q -- "--input: engine events: the configuration has 0 engines" "$work/e3" || fail "message: $(cat "$work/e3")"
echo "simulate_ground_check: ok"
