#!/usr/bin/env bash
# Installs ISM's build and test dependencies from Debian's packages (Debian 12).
# Idempotent: only packages that are missing are installed, and apt is not
# touched at all when everything is present. Must run as root (or via sudo).
# With --fuzzing (scripts/test.sh) also clang and its libFuzzer runtime, for the
# sanitizer-built fuzz targets the test command ends with (scripts/fuzz.sh).
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libcgal-dev libgmp-dev libmpfr-dev      # exact kernels (Epick / Epeck) and their number types
  libeigen3-dev                           # sparse solves of the parameterizations
  libboost-dev libboost-graph-dev         # CGAL's graph traits, Dijkstra
  catch2                                  # unit tests (v2, single header)
  libbenchmark-dev                        # benchmarks in experiments/
  libcli11-dev                            # command-line parsing with --help for every subcommand
  nlohmann-json3-dev                      # --json output and the experiment manifests
  libtinygltf-dev                         # morphs as one glTF 2.0 file with morph targets (ism morph --gltf)
  libpng-dev                              # ism picture: a PNG of a map and its morph
  snakemake                               # experiments/workflow: one job per pair, locally or on a cluster
  python3-matplotlib                      # experiments/plots: the runner's plots of a results table
)
if [ "${1:-}" = "--fuzzing" ]; then
  packages+=(clang libclang-rt-14-dev)   # libFuzzer with AddressSanitizer and UBSan (scripts/fuzz.sh)
elif [ "$#" -gt 0 ]; then
  echo "install-deps: unknown argument $1 (the only option is --fuzzing)" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
