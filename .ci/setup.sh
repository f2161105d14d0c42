#!/usr/bin/env bash
# Set up shadergrade on a fresh Debian/Ubuntu machine: Mesa's EGL + llvmpipe (if missing),
# a virtual environment in .venv, and shadergrade with its test dependencies in it.
# Safe to run again: it only installs what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

MESA_PACKAGES=$(grep -v "^#" harness/mesa-packages.txt)  # the one list of them
# --test: also what the test suite needs beyond the tool (a real browser for the HTML report test)
WITH_TESTS=0
[ "${1:-}" = "--test" ] && WITH_TESTS=1

need_mesa() {
    command -v dpkg-query >/dev/null 2>&1 || return 1  # not Debian/Ubuntu: leave it to the user
    for p in $MESA_PACKAGES; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || return 0
    done
    return 1
}

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null 2>&1; then sudo "$@"; else
        echo "setup: need root to run: $*" >&2; exit 3; fi
}

if need_mesa; then
    echo "setup: installing Mesa EGL and llvmpipe ($MESA_PACKAGES)"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $MESA_PACKAGES >/dev/null
fi

if [ "$WITH_TESTS" = 1 ] && ! command -v chromium >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then
    echo "setup: installing Chromium (for the test of the HTML report in a real browser)"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
fi

PYTHON=${PYTHON:-python3}
if ! "$PYTHON" -c 'import sys; assert sys.version_info >= (3, 11)' 2>/dev/null; then
    echo "setup: shadergrade needs Python 3.11 or newer (found: $("$PYTHON" --version 2>&1))" >&2
    exit 3
fi
if [ ! -x .venv/bin/python ]; then
    if ! "$PYTHON" -m venv .venv 2>/dev/null; then
        rm -rf .venv
        echo "setup: installing python3-venv"
        as_root apt-get update -qq
        as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
        "$PYTHON" -m venv .venv
    fi
fi
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
AXE_VERSION=4.11.1  # axe-core, the accessibility checker the pages' browser tests run in Chromium
if [ "$WITH_TESTS" = 1 ]; then
    .venv/bin/python -m pip install -q -e ".[test]"
    if [ ! -f .venv/node/node_modules/axe-core/axe.min.js ] \
            || ! grep -q "\"version\": \"$AXE_VERSION\"" .venv/node/node_modules/axe-core/package.json; then
        if ! command -v npm >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then
            echo "setup: installing npm (for axe-core)"
            as_root apt-get update -qq
            as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq npm >/dev/null
        fi
        echo "setup: installing axe-core $AXE_VERSION from the npm registry"
        npm install --silent --no-audit --no-fund --no-save --prefix .venv/node "axe-core@$AXE_VERSION" >/dev/null
    fi
else
    .venv/bin/python -m pip install -q -e .
fi
# The bytecode, and the methods of the data classes (harness/dataclass_code.py), compiled now as an
# install from a wheel has them: an editable install has none, and a process that may not write
# bytecode (PYTHONDONTWRITEBYTECODE) would compile all of it again at every start.
.venv/bin/python -m compileall -q harness >/dev/null
.venv/bin/python -c "from shadergrade import dataclass_code; dataclass_code.main()"
echo "setup: ready ($(.venv/bin/shadergrade --version))"
