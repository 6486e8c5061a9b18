#!/usr/bin/env bash
# Installs sloshkit's build and run dependencies from Debian 12 packages (run as root or via sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# --no-install-recommends: without it SuiteSparse drags in GraphBLAS (~190 MB).
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake git pkg-config clang-format \
  libeigen3-dev libcgal-dev coinor-libipopt-dev libsuitesparse-dev \
  libopenblas0-pthread libtomlplusplus-dev nlohmann-json3-dev libcli11-dev \
  libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev >/dev/null
# The report's browser test (tests/cli/report_browser_test.cpp) opens the report in headless
# Chromium; without it that test is skipped.
$SUDO apt-get install -y -qq --no-install-recommends chromium >/dev/null
