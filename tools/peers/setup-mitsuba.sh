#!/usr/bin/env bash
# Prepares the Python environment the Mitsuba 3 peer benchmark runs in (tools/peers/).
# Idempotent: when the environment is complete it changes nothing and touches no network.
#
#   MAPRAY_PEERS_VENV  where the virtual environment lives (default: out/peers-venv under the
#                      repository root; a relative path is taken from the repository root)
#
# Also makes sure Debian's libLLVM 15 is present (Dr.Jit's LLVM backend, the llvm_ad_rgb
# variant, loads it at run time) and records its path in the environment as `libllvm-path`,
# which mitsuba_bench.py reads when DRJIT_LIBLLVM_PATH is not set.
set -euo pipefail

MITSUBA_VERSION=3.9.1
NUMPY_VERSION=2.4.6
LLVM_PACKAGE=libllvm15

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
venv="${MAPRAY_PEERS_VENV:-out/peers-venv}"
case "$venv" in
  /*) ;;
  *) venv="$root/$venv" ;;
esac

# libLLVM for Dr.Jit.
if ! dpkg-query -W -f='${Status}' "$LLVM_PACKAGE" 2>/dev/null | grep -q "install ok installed"; then
  echo "setup-mitsuba: installing $LLVM_PACKAGE"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "$LLVM_PACKAGE"
fi
libllvm="$(dpkg -L "$LLVM_PACKAGE" | grep -E '/libLLVM[-.0-9]*\.so(\.[0-9]+)*$' | sort | head -n 1)"
if [ -z "$libllvm" ] || [ ! -e "$libllvm" ]; then
  echo "setup-mitsuba: no libLLVM shared library found in $LLVM_PACKAGE" >&2
  exit 1
fi

# The virtual environment.
if [ ! -x "$venv/bin/python" ]; then
  echo "setup-mitsuba: creating $venv"
  mkdir -p "$(dirname "$venv")"
  python3 -m venv "$venv"
fi
python="$venv/bin/python"

installed() {  # prints the installed version of a distribution, or nothing
  "$python" -c "import importlib.metadata as m, sys
try: print(m.version(sys.argv[1]))
except m.PackageNotFoundError: pass" "$1"
}

if [ "$(installed mitsuba)" != "$MITSUBA_VERSION" ] || [ "$(installed numpy)" != "$NUMPY_VERSION" ]; then
  echo "setup-mitsuba: installing mitsuba==$MITSUBA_VERSION numpy==$NUMPY_VERSION"
  "$python" -m pip install --quiet --disable-pip-version-check \
    "mitsuba==$MITSUBA_VERSION" "numpy==$NUMPY_VERSION"
fi

echo "$libllvm" > "$venv/libllvm-path"
echo "setup-mitsuba: mitsuba $MITSUBA_VERSION in $venv (DRJIT_LIBLLVM_PATH=$libllvm)"
