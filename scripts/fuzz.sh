#!/usr/bin/env bash
# Fuzzes ISM's file readers (OBJ, OFF, PLY, STL, .ismap/.ismapb) with libFuzzer for a
# bounded time: scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)]. With ISM_FUZZ_RUNS=N
# each target instead runs exactly N inputs from seed 1 on a fresh copy of the seeds,
# which is deterministic: the short pass scripts/test.sh makes when clang is present.
#
# Needs clang with libFuzzer (Debian's clang); without it, says so and exits 0. Builds
# the readers and experiments/fuzz/fuzz_reader.cpp into build-fuzz/ with
# -fsanitize=fuzzer,address,undefined, seeds each target from the test fixtures and
# small shared meshes, and fails when libFuzzer finds a crash (the input is kept in
# build-fuzz/crashes/; make it a fixture in tests/data/malformed/).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
out=${ISM_FUZZ_DIR:-$root/build-fuzz}
cxx=${ISM_FUZZ_CXX:-clang++}
if ! command -v "$cxx" >/dev/null 2>&1 ||
   ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
     "$cxx" -x c++ -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
  echo "fuzz: no clang with libFuzzer ($cxx); skipped" >&2
  exit 0
fi
mkdir -p "$out/obj" "$out/crashes"
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
       -frounding-math -DCGAL_USE_GMPXX=1 -I"$root" -I/usr/include/eigen3)
sources=(kernel/io/read_mesh.cpp kernel/io/read_obj.cpp kernel/io/read_off.cpp kernel/io/read_ply.cpp
         kernel/io/read_stl.cpp kernel/io/read_obj_texture.cpp kernel/io/soup_builder.cpp kernel/io/text_scanner.cpp kernel/io/read_file.cpp
         kernel/io/map_file.cpp kernel/io/map_file_binary.cpp kernel/io/write_mesh.cpp kernel/map_place.cpp
         kernel/mesh_hash.cpp)
objects=()
for src in "${sources[@]}"; do
  object="$out/obj/$(echo "$src" | tr / _).o"
  if [ ! -f "$object" ] || [ "$root/$src" -nt "$object" ]; then
    echo "fuzz: compiling $src" >&2
    "$cxx" "${flags[@]}" -c "$root/$src" -o "$object" &
  fi
  objects+=("$object")
  # Two at a time (the machine has two cores).
  while [ "$(jobs -r | wc -l)" -ge 2 ]; do sleep 0.2; done
done
wait
formats=(obj off ply stl ismap)
for format in "${formats[@]}"; do
  "$cxx" "${flags[@]}" -fsanitize=fuzzer -DISM_FUZZ_FORMAT="$format" "$root/experiments/fuzz/fuzz_reader.cpp" \
    "${objects[@]}" -lgmpxx -lgmp -lmpfr -o "$out/fuzz_$format" &
  while [ "$(jobs -r | wc -l)" -ge 2 ]; do sleep 0.2; done
done
wait
# Seeds: the malformed corpus and the bundled small meshes, by extension.
status=0
runs=${ISM_FUZZ_RUNS:-}
for format in "${formats[@]}"; do
  corpus="$out/corpus_$format"
  if [ -n "$runs" ]; then
    corpus="$out/seeds_$format"
    rm -rf "$corpus"
  fi
  mkdir -p "$corpus"
  for f in "$root"/tests/data/malformed/*."$format" "$root"/data/meshes/*."$format" "$root"/tests/data/fuzz/*."$format"*; do
    [ -f "$f" ] && cp "$f" "$corpus/" 2>/dev/null || true
  done
  if [ -n "$runs" ]; then
    budget=(-runs="$runs" -seed=1)
    echo "fuzz: $format, $runs inputs" >&2
  else
    budget=(-max_total_time="$seconds")
    echo "fuzz: $format for ${seconds}s" >&2
  fi
  if ! "$out/fuzz_$format" "$corpus" "${budget[@]}" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="$out/crashes/${format}_" -print_final_stats=1 >"$out/fuzz_$format.log" 2>&1; then
    echo "fuzz: $format found a problem: $(ls "$out/crashes/" | grep "^${format}_" | head -1); see $out/fuzz_$format.log" >&2
    status=1
  else
    echo "fuzz: $format: $(grep -m1 'stat::number_of_executed_units' "$out/fuzz_$format.log" | awk '{ print $2 }') inputs, no crash" >&2
  fi
done
exit $status
