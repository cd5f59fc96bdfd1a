#!/bin/sh
# helix-analyze simulate --csv FILE writes the logger's layout (ctest analysis.cli.simulate_csv_layout): data
# rows from the first line on (kst2 2.0.8 reads a header line as a row of zeros) and the names and units in
# FILE.columns; the same rows as the standard-output form, which starts with a "# name [unit]" line; and
# an unwritable FILE is an error before anything runs (exit 2, message naming it). Usage: simulate_csv_check.sh HELIX_ANALYZE CONFIG WORKDIR
set -eu
analyze=$1 config=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
run() { "$analyze" simulate --config "$config" --airspeed 60kt --altitude 500m --duration 0.5s \
          --input doublet:lateral_cyclic:amp=0.05:start=0.1s:width=0.2s "$@"; }
run --csv "$work/run.csv" --controls-csv "$work/ctl.csv"
fail() { echo "simulate_csv_check: $*"; exit 1; }
# 0.5 s at the default 10 ms step: samples at 0, 0.01, ..., 0.5.
test "$(wc -l <"$work/run.csv")" -eq 51 || fail "expected 51 rows in run.csv"
test "$(wc -l <"$work/ctl.csv")" -eq 51 || fail "expected 51 rows in ctl.csv"
head -n 1 "$work/run.csv" | grep -Eq '^0, -?[0-9]' || fail "run.csv does not start with a data row"
grep -q '#' "$work/run.csv" "$work/ctl.csv" && fail "a header line in a CSV file"
test "$(wc -l <"$work/run.csv.columns")" -eq 27 || fail "expected 27 lines in run.csv.columns"
test "$(sed -n 1p "$work/run.csv.columns")" = "1 sim_time_s [s]" || fail "run.csv.columns line 1"
test "$(sed -n 3p "$work/run.csv.columns")" = "3 v_mps [m/s]" || fail "run.csv.columns line 3"
test "$(sed -n 21p "$work/run.csv.columns")" = "21 power_w [W]" || fail "run.csv.columns line 21"
test "$(sed -n 24p "$work/run.csv.columns")" = "24 height_agl_m [m]" || fail "run.csv.columns line 24"
# The rotor speed, engine power and the on-ground flag (the logger's names).
test "$(sed -n 25,27p "$work/run.csv.columns" | tr '
' ' ')" = "25 rotor_speed_radps [rad/s] 26 engine_power_w [W] 27 on_ground [-] " ||
  fail "run.csv.columns lines 25-27: $(sed -n 25,27p "$work/run.csv.columns" | tr '
' ' ')"
test "$(sed -n 5p "$work/ctl.csv.columns")" = "5 pedal [pilot]" || fail "ctl.csv.columns line 5"
# Every row has as many fields as the columns file has lines.
awk -F', ' 'NF != 27 { bad = 1 } END { exit bad }' "$work/run.csv" || fail "a run.csv row without 27 fields"
# Standard output: the "# " line, then the same rows.
run >"$work/stdout.csv"
head -n 1 "$work/stdout.csv" | grep -q '^# sim_time_s \[s\], u_mps \[m/s\]' || fail "stdout lacks its # line"
tail -n +2 "$work/stdout.csv" | cmp -s - "$work/run.csv" || fail "stdout rows differ from run.csv"
# An unwritable file.
if run --csv "$work/no_such_dir/run.csv" >/dev/null 2>"$work/err.txt"; then fail "unwritable --csv accepted"; fi
grep -q -- "--csv: $work/no_such_dir/run.csv: directory $work/no_such_dir does not exist" "$work/err.txt" ||
  fail "message: $(cat "$work/err.txt")"
echo "simulate_csv_check: ok"
