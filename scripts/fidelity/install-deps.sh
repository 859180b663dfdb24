#!/bin/sh
# Installs what `make fidelity` needs beyond the build (scripts/install-deps.sh):
# Blender 3.4 for Cycles, and numpy and OpenImageIO's Python binding for
# Debian's /usr/bin/python3 (the metrics). Only what is missing, through
# apt-get; kept apart so that `make test` never pulls in Blender.
set -eu

packages="blender python3-numpy python3-openimageio"

missing=""
for package in $packages; do
    status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
    case "$status" in
        *" installed") ;;
        *) missing="$missing $package" ;;
    esac
done

if [ -z "$missing" ]; then
    exit 0
fi

echo "fidelity: installing:$missing"
if [ "$(id -u)" -eq 0 ]; then
    run=""
elif command -v sudo >/dev/null 2>&1; then
    run="sudo"
else
    echo "fidelity: error: these Debian packages are missing and I am not root" >&2
    echo "fidelity: (and sudo is not available). Install them with:" >&2
    echo "  apt-get install --no-install-recommends$missing" >&2
    exit 1
fi

export DEBIAN_FRONTEND=noninteractive
if ! $run apt-get update -q || ! $run apt-get install -y -q --no-install-recommends $missing; then
    echo "fidelity: error: apt-get could not install:$missing" >&2
    echo "fidelity: check the network and /etc/apt/sources.list, then run make fidelity again." >&2
    exit 1
fi
