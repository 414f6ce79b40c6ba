#!/usr/bin/env bash
# Builds the protocol fuzz targets with clang's libFuzzer, AddressSanitizer and UBSan, and
# runs each for a bounded time (FUZZ_SECONDS, default 20). Any crash, leak or sanitizer
# report fails the script. Corpora stay in build-fuzz/ between runs.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-20}"
out=build-fuzz
mkdir -p "$out"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I.)
for target in controller_parser glove_decoder; do
  clang++ "${flags[@]}" core/protocol/controller_protocol.cpp core/protocol/glove_protocol.cpp \
    "tests/fuzz/${target}_fuzz.cc" -o "$out/${target}_fuzz"
  mkdir -p "$out/corpus_${target}"
  echo "fuzz: ${target} for ${seconds} s" >&2
  "$out/${target}_fuzz" -max_total_time="$seconds" -print_final_stats=1 "$out/corpus_${target}" 2>"$out/${target}.log" ||
    { tail -40 "$out/${target}.log" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|Done" "$out/${target}.log" >&2 || true
done
