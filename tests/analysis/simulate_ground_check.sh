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
# Column number of NAME in a CSV's FILE.columns ("N name [unit]" lines).
col() { awk -v n="$1" '$2 == n { print $1 }' "$2.columns"; }
"$analyze" simulate --config "$config/bo105.xml" --start ground --duration 2s --output-every 10 --csv "$work/g.csv"
test "$(wc -l <"$work/g.csv")" -eq 21 || fail "expected 21 rows in g.csv"
ground=$(col on_ground "$work/g.csv") agl=$(col height_agl_m "$work/g.csv") z=$(col z_d_m "$work/g.csv")
omega=$(col rotor_speed_radps "$work/g.csv")
awk -F', ' -v c="$ground" '$c != 1 { bad = 1 } END { exit bad }' "$work/g.csv" || fail "a row off the ground"
awk -F', ' -v c="$agl" 'NR == 1 { h = $c } { d = $c - h; if (d < 0) d = -d; if (d > 1e-3) bad = 1 } END { exit bad }' "$work/g.csv" ||
  fail "the height above the ground moved"
# On a terrain 1000 m up, the CG is 1000 m higher (z down) at the same height above it.
"$analyze" simulate --config "$config/bo105.xml" --start ground --ground-elevation 1000m --duration 0s --csv "$work/h.csv"
awk -F', ' -v z0="$(head -n 1 "$work/g.csv" | cut -d, -f"$z")" -v h0="$(head -n 1 "$work/g.csv" | cut -d, -f"$agl")" \
  -v cz="$z" -v ch="$agl" '{ dz = $cz - (z0 - 1000); dh = $ch - h0; if (dz * dz > 1e-4 || dh * dh > 1e-4) bad = 1 } END { exit bad }' "$work/h.csv" ||
  fail "ground elevation 1000 m: $(cut -d, -f"$z","$agl" "$work/h.csv")"
# Both engines failing in a hover at 500 m: the rotor speed falls with the collective held.
"$analyze" simulate --config "$config/bo105.xml" --airspeed 0kt --altitude 500m --duration 3s --output-every 100 \
  --input engine_failure:start=1s --csv "$work/f.csv"
awk -F', ' -v c="$omega" 'NR == 1 { o = $c } END { exit !($c < 0.85 * o) }' "$work/f.csv" || fail "the rotor speed did not decay"
# In the air the default is no ground: a sea-level trim whose wheels would be in the terrain flies; with the
# terrain at sea level it is refused, naming the gear.
"$analyze" simulate --config "$config/puma.xml" --airspeed 60kt --duration 0.1s --csv "$work/a.csv" >/dev/null ||
  fail "sea-level simulation in the air without ground refused"
awk -F', ' -v c="$(col height_agl_m "$work/a.csv")" '$c != "inf" { bad = 1 } END { exit bad }' "$work/a.csv" ||
  fail "height above no ground is not inf"
if "$analyze" simulate --config "$config/puma.xml" --airspeed 60kt --ground-elevation 0m --duration 0.1s >/dev/null 2>"$work/e0"; then
  fail "a start with the gear in the terrain accepted"; fi
grep -q "puts the landing gear ('nose_left')" "$work/e0" || fail "message: $(cat "$work/e0")"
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
