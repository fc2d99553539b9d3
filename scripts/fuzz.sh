#!/usr/bin/env bash
# Fuzzes silimp's readers with libFuzzer (clang) under AddressSanitizer and
# UndefinedBehaviorSanitizer: builds tests/fuzz into build-fuzz/, makes seed
# corpora (tests/fuzz/corpus plus the shared files cut small), runs each
# harness for SECONDS (default 1200) and reports execs/s, coverage and what
# was found (build-fuzz/findings/NAME). Usage: scripts/fuzz.sh [SECONDS] [NAME...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-1200}"
shift || true
all=(scene_json surface_json irit teapot face_lines mesh cad render)
names=("${@:-${all[@]}}")
[ "$#" -gt 0 ] || names=("${all[@]}")

missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" = 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)" --target "${names[@]/#/fuzz_}"

shared=../shared/data
seeds() {  # NAME DIR: the kept corpus and the shared files of that kind, cut to their first 8 KiB
  local name=$1 dir=$2
  mkdir -p "$dir"
  cp tests/fuzz/corpus/"$name"/* "$dir"/ 2>/dev/null || true
  [ -d "$shared" ] || return 0
  local files=() prefix=""
  case $name in
    irit) files=("$shared"/cad/irit/*.itd) ;;
    teapot) files=("$shared"/bezier/newell_teaset/*) ;;
    cad) files=("$shared"/cad/step/screw.step "$shared"/cad/step/trj2_io1-ca-214.stp "$shared"/cad/iges/*.igs) ;;
    mesh) files=("$shared"/mesh/*) ;;
  esac
  local i=0
  for f in "${files[@]}"; do
    [ -f "$f" ] || continue
    i=$((i + 1))
    case $name in
      mesh)  # the first byte picks the extension the harness gives the file
        case ${f##*.} in obj) prefix='\x00' ;; ply) prefix='\x01' ;; stl) prefix='\x02' ;; off) prefix='\x03' ;; *) continue ;; esac
        { printf "$prefix"; head -c 8192 "$f"; } >"$dir/shared$i" ;;
      cad) head -c 65536 "$f" >"$dir/shared$i" ;;
      *) head -c 8192 "$f" >"$dir/shared$i" ;;
    esac
  done
}

export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for name in "${names[@]}"; do
  work=build-fuzz/work/$name found=build-fuzz/findings/$name log=build-fuzz/logs/$name.log
  rm -rf "$found"
  mkdir -p "$work" "$found" build-fuzz/logs
  seeds "$name" build-fuzz/seeds/"$name"
  maxlen=16384
  [ "$name" = cad ] && maxlen=65536
  # Leaks are looked for everywhere but inside Assimp and OpenCASCADE
  # (tests/fuzz/lsan.supp says what they leak).
  set +e
  ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1" LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp" \
    build-fuzz/fuzz/fuzz_"$name" -max_total_time="$seconds" -max_len="$maxlen" -timeout=20 -rss_limit_mb=3072 \
    -print_final_stats=1 -artifact_prefix="$found/" "$work" build-fuzz/seeds/"$name" >"$log" 2>&1
  status=$?
  set -e
  # (A run that stops in its seeds prints no coverage.)
  stats=$(grep -E "^stat::(number_of_executed_units|average_exec_per_sec|new_units_added)" "$log" | tr '\n' ' ' || true)
  cov=$(grep -oE "cov: [0-9]+" "$log" | tail -1 || true)
  echo "fuzz $name: ${seconds}s, exit $status, $cov edges, $stats, findings: $(ls "$found" | wc -l)"
done
