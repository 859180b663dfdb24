#!/bin/sh
# Installs the Debian 12 packages skinforge's build and tests need, through
# apt-get, and only those that are missing. Safe to run again: with
# everything present it only checks. With packages named as arguments it
# installs those instead (make fidelity: Blender and the metrics' Python
# modules, kept out of the build's list so make test never pulls them in).
# clang and libclang-rt-14-dev build the fuzz targets (tests/fuzz/): Debian
# 12's clang is 14, and its libFuzzer comes in libclang-rt-14-dev.
# help2man writes the man page from the program's --help (cmake/man_page.cmake);
# man-db reads it back in test_install. libpng-dev is the examples' own
# PNG writer (examples/, built against the installed library).
# nodejs, npm and chromium check the glTF export (docs/export.md): the npm
# packages in scripts/export/package.json (the Khronos glTF Validator,
# three.js for the viewer page, puppeteer-core to drive Debian's chromium)
# go into scripts/export/node_modules, at the versions package-lock.json
# pins, never globally; nothing else downloads a browser.
set -eu

npm_packages() {
    folder="$(dirname "$0")/export"
    if [ -f "$folder/node_modules/.package-lock.json" ] &&
       [ ! "$folder/package-lock.json" -nt "$folder/node_modules/.package-lock.json" ]; then
        return 0
    fi
    echo "install-deps: installing the npm packages of $folder/package.json"
    if ! npm ci --prefix "$folder" --no-audit --no-fund --quiet; then
        echo "install-deps: error: npm could not install $folder/package.json's packages" >&2
        echo "install-deps: check the network (npm's registry), then run make again." >&2
        exit 1
    fi
}

packages="${*:-}"
[ -n "$packages" ] || packages="
  cmake make gcc g++ pkg-config clang libclang-rt-14-dev help2man
  python3 python3-glad
  libopenimageio-dev libopencolorio-dev libopenexr-dev
  libassimp-dev libjansson-dev libglfw3-dev libimgui-dev
  libegl-dev libegl-mesa0 libosmesa6-dev libgl1-mesa-dri
  libpng-dev man-db
  fonts-dejavu-core python3-jsonschema
  xvfb xauth x11-utils chromium
"
npm=""
if [ -z "${*:-}" ]; then
    npm=yes
    # Debian's nodejs and npm, unless a node and npm are there already (a
    # NodeSource nodejs bundles its npm and conflicts with Debian's).
    command -v node >/dev/null 2>&1 || packages="$packages nodejs"
    command -v npm >/dev/null 2>&1 || packages="$packages npm"
fi

missing=""
for package in $packages; do
    status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
    case "$status" in
        *" installed") ;;
        *) missing="$missing $package" ;;
    esac
done

if [ -z "$missing" ]; then
    echo "install-deps: all packages present"
    [ -z "$npm" ] || npm_packages
    exit 0
fi

echo "install-deps: installing:$missing"
if [ "$(id -u)" -eq 0 ]; then
    run=""
elif command -v sudo >/dev/null 2>&1; then
    run="sudo"
else
    echo "install-deps: error: these Debian packages are missing and I am not root" >&2
    echo "install-deps: (and sudo is not available). Install them with:" >&2
    echo "  apt-get install$missing" >&2
    exit 1
fi

export DEBIAN_FRONTEND=noninteractive
if ! $run apt-get update -q || ! $run apt-get install -y -q --no-install-recommends $missing; then
    echo "install-deps: error: apt-get could not install:$missing" >&2
    echo "install-deps: check the network and /etc/apt/sources.list, then run make again." >&2
    exit 1
fi
[ -z "$npm" ] || npm_packages
