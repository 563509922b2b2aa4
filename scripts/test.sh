#!/usr/bin/env bash
# Build occusim and pass its tests.
#   scripts/test.sh             optimized build with debug info (RelWithDebInfo) in build/, every test
#   scripts/test.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."

case "${1:-}" in
-h | --help)
  sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
  ;;
"" | --sanitize) ;;
*)
  echo "scripts/test.sh: unknown option '$1' (--help lists them)" >&2
  exit 2
  ;;
esac

build=build
flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
flags+=(-DOCCUSIM_SHARED=ON) # liboccusim.so too, for install_example and library_symbols
if [ "${1:-}" = "--sanitize" ]; then
  build=build-asan
  flags=(-DCMAKE_BUILD_TYPE=Debug -DOCCUSIM_SANITIZE=ON -DCMAKE_C_COMPILER=clang)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
[ "${CI:-}" = "true" ] && flags+=(-DOCCUSIM_WERROR=ON)

cmake -S . -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" --parallel "$(nproc)"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
