#!/usr/bin/env bash
# Installs the Debian packages that Facet's build, tests and benchmarks need.
# This list is the one place they are named. Does nothing when all are present; installs them
# with apt-get when run as root; otherwise prints the command to run and fails.
set -euo pipefail

packages=(
  # toolchain; ccache serves unchanged files from earlier builds, in this checkout or another
  g++ cmake make pkg-config ccache
  # libraries the modules link
  libglm-dev libpng-dev zlib1g-dev nlohmann-json3-dev libcli11-dev libfreetype-dev
  # the outline font that text uses by default
  fonts-dejavu-core
  # GLSL's front end: glslang (its CMake package names glslang-tools' validator, so both); its
  # JIT's code generator: LLVM 15
  glslang-dev glslang-tools llvm-15-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the GL and GLUT headers Facet's GL and GLUT are compiled against (their ABI is theirs), and
  # Debian's freeglut, which the texts' GLUT programs are linked with (examples/glut/), and
  # GLEW, which the texts' shader programs load GL's entry points with (examples/glsl/)
  libgl-dev libglu1-mesa-dev libglut-dev libglew-dev
  # SDL2, through which Facet's GLUT opens windows on a display (and X's client library, which
  # reads back what a window shows)
  libsdl2-dev libx11-dev
  # reference implementations the tests compare against: Clipper (polygon clipping), Cairo
  # (2D fills and strokes), Mesa's OSMesa (the 3D pipeline, and the GL test programs' GL) with
  # Mesa's GLU
  libpolyclipping-dev libcairo2-dev libosmesa6-dev
  # the X server GLUT programs run in on Debian's freeglut, for the GLUT tests' reference runs
  xvfb xauth
  # make format
  clang-format
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  echo "deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "deps: missing packages: ${missing[*]}" >&2
  echo "deps: run: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
