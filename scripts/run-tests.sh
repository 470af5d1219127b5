#!/usr/bin/env bash
# The test suite: C++ unit tests of src/physics (ctest) and pytest.
source "$(dirname "$0")/common.sh"

export LAMMPS_PLUGIN_PATH="$PLUGIN_BUILD_DIR"
status=0
if [[ -f $PLUGIN_BUILD_DIR/CTestTestfile.cmake ]]; then
  log "C++ unit tests"
  ctest --test-dir "$PLUGIN_BUILD_DIR" --output-on-failure --no-tests=error || status=1
fi
log "pytest"
# arguments, if any, replace the default (e.g. tests/test_solver_1d.py -x)
"$VENV_DIR/bin/python" -m pytest "${@:-$MAGI_ROOT/tests}" || status=1
exit $status
