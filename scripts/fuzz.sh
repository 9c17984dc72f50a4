#!/usr/bin/env bash
# Fuzzes ISM's file readers (OBJ, OFF, PLY, STL, .ismap/.ismapb) and its exact planar
# overlay with libFuzzer for a bounded time: scripts/fuzz.sh [SECONDS_PER_TARGET
# (default 60)]. With ISM_FUZZ_RUNS=N each reader instead runs exactly N inputs from
# seed 1 on a fresh copy of the seeds, and the overlay N / 25 (each of its inputs is
# two overlays checked in exact rationals, about 7 ms here): deterministic, the short
# pass scripts/test.sh makes.
#
# Needs clang with libFuzzer (Debian's clang and libclang-rt-14-dev, which
# scripts/install-deps.sh --fuzzing installs); without it, says so and exits 0. Builds
# the sources and experiments/fuzz/fuzz_reader.cpp and fuzz_overlay.cpp into
# build-fuzz/ with -fsanitize=fuzzer,address,undefined, seeds each target from the
# test fixtures and small shared meshes (the overlay from tests/data/fuzz/*.overlay),
# and fails when libFuzzer finds a crash (the input is kept in build-fuzz/crashes/;
# make it a fixture in tests/data/malformed/, or a test case for the overlay).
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
# The overlay target also needs these (with the readers above, for kernel/mesh.cpp).
overlay_sources=(algorithms/overlay/overlay.cpp algorithms/overlay/segment_trace.cpp kernel/mutual_tessellation.cpp
                 kernel/bounded_real.cpp kernel/exact_det.cpp kernel/mesh.cpp kernel/predicates.cpp kernel/topology.cpp)
objects=()
overlay_objects=()
# Background jobs, waited for one by one: a bare `wait` returns 0 even when a
# compile or link failed, and a stale target would then be fuzzed.
pids=()
wait_all() {
  local pid failed=0
  for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
  pids=()
  if [ "$failed" -ne 0 ]; then
    echo "fuzz: a compile or link failed" >&2
    exit 1
  fi
}
for src in "${sources[@]}" "${overlay_sources[@]}"; do
  object="$out/obj/$(echo "$src" | tr / _).o"
  # Rebuilt when its source, or any header of the project, is newer than the object.
  if [ ! -f "$object" ] || [ "$root/$src" -nt "$object" ] ||
     [ -n "$(find "$root/kernel" "$root/algorithms" -name '*.h' -newer "$object" -print -quit)" ]; then
    echo "fuzz: compiling $src" >&2
    rm -f "$object"
    "$cxx" "${flags[@]}" -c "$root/$src" -o "$object" &
    pids+=($!)
  fi
  case " ${overlay_sources[*]} " in
    *" $src "*) overlay_objects+=("$object") ;;
    *) objects+=("$object") ;;
  esac
  # Two at a time (the machine has two cores).
  while [ "$(jobs -r | wc -l)" -ge 2 ]; do sleep 0.2; done
done
wait_all
formats=(obj off ply stl ismap)
for format in "${formats[@]}"; do
  rm -f "$out/fuzz_$format"
  "$cxx" "${flags[@]}" -fsanitize=fuzzer -DISM_FUZZ_FORMAT="$format" "$root/experiments/fuzz/fuzz_reader.cpp" \
    "${objects[@]}" -lgmpxx -lgmp -lmpfr -o "$out/fuzz_$format" &
  pids+=($!)
  while [ "$(jobs -r | wc -l)" -ge 2 ]; do sleep 0.2; done
done
rm -f "$out/fuzz_overlay"
"$cxx" "${flags[@]}" -fsanitize=fuzzer "$root/experiments/fuzz/fuzz_overlay.cpp" "${objects[@]}" "${overlay_objects[@]}" \
  -lgmpxx -lgmp -lmpfr -o "$out/fuzz_overlay" &
pids+=($!)
wait_all
# Seeds: the malformed corpus and the bundled small meshes, by extension.
status=0
runs=${ISM_FUZZ_RUNS:-}
for format in "${formats[@]}" overlay; do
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
    target_runs=$runs
    [ "$format" = overlay ] && target_runs=$((runs / 25 > 0 ? runs / 25 : 1))
    budget=(-runs="$target_runs" -seed=1)
    echo "fuzz: $format, $target_runs inputs" >&2
  else
    budget=(-max_total_time="$seconds")
    echo "fuzz: $format for ${seconds}s" >&2
  fi
  # The overlay's inputs are short: moves from the start, not once libFuzzer's length
  # limit has grown over thousands of inputs.
  [ "$format" = overlay ] && budget+=(-len_control=0)
  if ! "$out/fuzz_$format" "$corpus" "${budget[@]}" -max_len="$([ "$format" = overlay ] && echo 64 || echo 65536)" -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="$out/crashes/${format}_" -print_final_stats=1 >"$out/fuzz_$format.log" 2>&1; then
    echo "fuzz: $format found a problem: $(ls "$out/crashes/" | grep "^${format}_" | head -1); see $out/fuzz_$format.log" >&2
    status=1
  else
    echo "fuzz: $format: $(grep -m1 'stat::number_of_executed_units' "$out/fuzz_$format.log" | awk '{ print $2 }') inputs, no crash" >&2
  fi
done
exit $status
