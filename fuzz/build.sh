#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz_map, fuzz_config, fuzz_set, fuzz_start) into build-fuzz/bin
# with clang and -fsanitize=fuzzer,address,undefined, and writes the seed corpus to
# build-fuzz/corpus/. Installs clang-14 and libFuzzer from Debian's packages if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang++-14 >/dev/null ||
   ! ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends clang-14 libclang-rt-14-dev
fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
      -DCMAKE_CXX_COMPILER=clang++-14 -DGVDX_FUZZ=ON -DGVDX_BUILD_TESTS=OFF \
      -DGVDX_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_map fuzz_config fuzz_set fuzz_start
python3 fuzz/make_corpus.py build-fuzz/corpus
