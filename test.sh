#!/usr/bin/env bash
# ./test.sh             installs what is missing, builds, runs every test (ctest; UI under Xvfb)
# ./test.sh --sanitize  the same with AddressSanitizer and UBSan, in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")"
source scripts/dependencies.sh
kp_install_dependencies

dir=build
flags=()
if [[ "${1:-}" == "--sanitize" ]]; then
  dir=build-sanitize
  flags+=(-DKP_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKP_BUILD_BENCH=OFF)
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
[[ "${CI:-}" == "true" ]] && flags+=(-DKP_WERROR=ON)
kp_build "$dir" "${flags[@]}"
# In CI the sources must also be as clang-format leaves them (`ninja -C build format` fixes them).
if [[ "${CI:-}" == "true" ]]; then cmake --build "$dir" --target check-format; fi
ctest --test-dir "$dir" --output-on-failure --parallel "$(nproc)" --timeout 900
