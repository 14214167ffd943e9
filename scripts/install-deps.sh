#!/usr/bin/env bash
# Installs every Debian package that Graspwright's build, tests and run need, and nothing when all
# of them are present already. Safe to run again and again (idempotent).
set -euo pipefail

packages=(
  # toolchain
  cmake ninja-build ccache pkg-config g++ make
  # the nine libraries of the design card
  qt6-base-dev libqt6opengl6-dev qt6-declarative-dev qt6-qpa-plugins
  # the Refinement panel's plots of a validation (widgets/ only)
  qt6-charts-dev
  libeigen3-dev libopenscenegraph-dev libassimp-dev liburdfdom-dev libbullet-dev
  libxerces-c-dev libhidapi-dev libspnav-dev
  # OpenGL: headless EGL on Mesa's surfaceless platform (llvmpipe) and GLX under Xvfb
  libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
  # the in-memory KD-tree upper bound of the database benchmark (header-only)
  libnanoflann-dev
  # the in-memory HNSW graph, the approximate upper bound of the same benchmark (header-only)
  libhnswlib-dev
  # named by the CMake files of assimp and OpenSceneGraph, not pulled in by their -dev packages
  zlib1g-dev
  # the side-by-side IK baseline (Orocos KDL)
  liborocos-kdl-dev
  # grasp quality: reentrant qhull and the Clp linear programming solver
  libqhull-dev coinor-libclp-dev
  # the SpaceNavigator test runs the real daemon, fed by an emulated serial Magellan on a pseudo-terminal
  spacenavd
  # text in offscreen screenshots
  fonts-dejavu-core
  # the format check of .ci/run (scripts/check-format.sh): Debian 12's clang-format 14
  clang-format
  # the Python bindings (pybind11, NumPy arrays for poses) and their tests
  pybind11-dev python3-dev python3-numpy python3-pytest
  # the Debian package (cpack: dpkg-shlibdeps finds its dependencies) and its test's checks of the
  # desktop entry and the MIME types
  dpkg-dev desktop-file-utils shared-mime-info
  # the exchange formats (docs/file-formats.md): MoveIt's YAML read with yaml-cpp, ACRONYM's HDF5
  # written with libhdf5; h5py and PyYAML for the tests that read them as Python users would
  libyaml-cpp-dev libhdf5-dev python3-h5py python3-yaml
  # the fuzzers of scripts/fuzz.sh (tests/fuzz): clang and its libFuzzer
  clang libfuzzer-14-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}" >&2
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
