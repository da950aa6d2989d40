#!/usr/bin/env bash
# Set up everything the tutor and its tests need on a fresh Debian machine:
# the system packages (Xvfb, gcc, freeglut, Mesa's EGL/GL/GLU, a CJK font) and a virtual
# environment in .venv with the tutor and its test extra installed.
# Safe to run again: it installs only what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
command -v Xvfb >/dev/null 2>&1 || need+=(xvfb)
command -v gcc >/dev/null 2>&1 || need+=(gcc)
[ -f /usr/include/GL/freeglut.h ] || need+=(freeglut3-dev)
[ -f /usr/include/GL/glu.h ] || need+=(libglu1-mesa-dev)
ldconfig -p | grep -q 'libEGL_mesa.so' || need+=(libegl-mesa0 libegl1)
ldconfig -p | grep -q 'libGLX_mesa.so' || need+=(libglx-mesa0 libgl1-mesa-dri)
# a CJK font for the Chinese UI: WenQuanYi Micro Hei, 1.6 MB to download, 5 MB installed, has every
# glyph of the zh_CN catalog (fonts-noto-cjk: 57 MB / 91 MB; fonts-wqy-zenhei: 7.5 MB / 16 MB)
{ command -v fc-list >/dev/null 2>&1 && [ -n "$(fc-list :lang=zh-cn file)" ]; } || need+=(fonts-wqy-microhei)
if ((${#need[@]})); then
    echo "setup: installing system packages: ${need[*]}"
    sudo=""
    [ "$(id -u)" = 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}" >/dev/null
fi

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
# pip only when what it installs changed: the package's files (names, sizes,
# times) and pyproject.toml, fingerprinted into .venv/.tutor-installed.
stamp=.venv/.tutor-installed
fingerprint="$(find pyproject.toml tutor presets -type f ! -name '*.pyc' -printf '%p %s %T@\n' | sort | sha1sum)"
if [ "$(cat "$stamp" 2>/dev/null)" != "$fingerprint" ]; then
    echo "setup: installing the tutor and its test extra into .venv (pip; 10 s to a few minutes)..."
    .venv/bin/python -m pip install -q --disable-pip-version-check '.[test]'
    printf '%s\n' "$fingerprint" > "$stamp"
    echo "setup: done (.venv has the tutor; run .venv/bin/tutor)"
fi
