#!/usr/bin/env bash
# Builds every reader of outside bytes (the protocol parsers, config, scenes, recordings, YOLO
# and video labels, bookmarks) with clang's libFuzzer, AddressSanitizer and UBSan (CMake LINTEL_FUZZ, no
# Qt), and runs each target for a bounded time (FUZZ_SECONDS, default 20). Any crash, uncaught
# exception, leak or sanitizer report fails the script. Corpora stay in build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-20}"
out=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINTEL_FUZZ=ON >/dev/null
cmake --build "$out" -j "$(nproc)" >/dev/null
for target in controller_parser glove_decoder config scene recording yolo_labels bookmarks video_labels; do
  mkdir -p "$out/corpus_${target}"
  # Deep nesting among the seeds of every JSON reader (beyond its depth limit, kMaxJsonDepth).
  case "$target" in
    config|scene|bookmarks|video_labels)
      open=$(printf '%*s' 3000 '' | tr ' ' '[')
      close=$(printf '%*s' 3000 '' | tr ' ' ']')
      printf '{"a": %s%s}\n' "$open" "$close" >"$out/corpus_${target}/deep-seed" ;;
  esac
  echo "fuzz: ${target} for ${seconds} s" >&2
  "$out/tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -rss_limit_mb=4096 -max_len=8192 \
    -print_final_stats=1 \
    "$out/corpus_${target}" 2>"$out/${target}.log" ||
    { tail -40 "$out/${target}.log" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|Done" "$out/${target}.log" >&2 || true
done
