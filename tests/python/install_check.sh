#!/bin/sh
# cmake --install of the python component gives an importable package (ctest python.install): installs into
# a fresh prefix, imports helix from there (not from build/python) and trims the Puma with it, validated
# against the schemas installed with the package alone (HELIX_SCHEMA_DIR: the source tree's are not used).
# Usage: install_check.sh PYTHON BUILD_DIR PREFIX PACKAGE_SUBDIR CONFIG
set -eu
python=$1 build=$2 prefix=$3 subdir=$4 config=$5
rm -rf "$prefix"
cmake --install "$build" --component python --prefix "$prefix" >/dev/null
schemas="$prefix/$subdir/helix/schema"
for xsd in hfdm_config.xsd inflow_models.xsd ground_and_engines.xsd; do
  test -f "$schemas/$xsd" || { echo "install_check: $xsd not installed"; exit 1; }
done
HELIX_SCHEMA_DIR="$schemas" PYTHONPATH="$prefix/$subdir" PYTHONDONTWRITEBYTECODE=1 "$python" -c "
import helix, sys
assert helix.__file__.startswith('$prefix'), helix.__file__
t = helix.Aircraft.load('$config').trim(airspeed='60kt')
assert t.converged
print('install_check: ok', helix.__file__)
"
