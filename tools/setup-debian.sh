#!/bin/sh
# Installs the Debian bookworm packages aerobullet builds and tests with
# (skips apt-get when everything is already there). Run as root.
# clang, clang-tidy, libclang-rt-14-dev (libFuzzer, sanitizer runtimes) and llvm
# (llvm-symbolizer for sanitizer stack traces): the gates in .ci/run.
set -eu
packages="build-essential cmake libbullet-dev libeigen3-dev libopencv-dev libyaml-cpp-dev \
libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev gnuplot-nox \
clang clang-tidy libclang-rt-14-dev llvm"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
fi
