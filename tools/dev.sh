#!/usr/bin/env bash
# Set-up and entry points for developers and CI, on a fresh Debian bookworm machine.
#
#   bash tools/dev.sh main       install what the build needs, build, run the main job (the welding task)
#   bash tools/dev.sh test       install, build (warnings are errors), run the whole test suite (CTest): the
#                                static checks first (label `static`), then the rest
#   bash tools/dev.sh sanitize   the same suite built with AddressSanitizer + UBSan (build-asan/), less the
#                                static checks and the packaging tests, the property tests at a tenth of
#                                their samples ($KUKA_KDL_TEST_SCALE)
#   bash tools/dev.sh tsan       the thread tests (CTest label "threads") built with ThreadSanitizer (build-tsan/)
#   bash tools/dev.sh fuzz       libFuzzer on the validator and the view's path files, $KUKA_KDL_FUZZ_SECONDS
#                                (default 60) s each (build-fuzz/)
#
# Packages come from Debian only; apt-get runs only when one is missing (as root, or through sudo).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config
  liborocos-kdl-dev liburdfdom-dev liburdfdom-tools libeigen3-dev libtinyxml2-dev
  libfcl-dev  # the collision area (FCL 0.7)
  nlohmann-json3-dev libcli11-dev
  googletest libgtest-dev libbenchmark-dev
  python3 python3-matplotlib
  python3-dev python3-numpy pybind11-dev python3-pybind11 python3-pytest  # the Python package (python/)
  python3-venv python3-pip python3-setuptools python3-wheel python3-mypy  # pip install . (offline), stubtest
  chromium chromium-driver libjs-three  # kuka-kdl view: three.js, and the pages' tests in headless Chromium
  lintian file help2man  # the Debian packages (file for dpkg-shlibdeps, lintian checks them) and the man page
  ccache  # every build below goes through it (one cache for the builds of one machine)
  clang-format  # the static check format.clang_format (.clang-format)
)
JOBS=2  # the reference machine has 2 cores

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# ccache keys on paths relative to the clone, so that its clones and worktrees share hits.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1

build() {  # build DIR TARGET [cmake options...]
  local dir="$1" target="$2"
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS" --target "$target"
}

main_job() {
  # The welding paper's 11-point program on the KR 16 KS: frames checked against the paper (errata),
  # solved, timed, and written to build/weld/ (CSV, plots, summary, KRL).
  echo "== build/kuka-kdl weld --out build/weld"
  build/kuka-kdl weld --out build/weld
}

case "${1:-}" in
  main)
    install_packages
    build build kuka-kdl -DKUKA_KDL_WERROR=ON >/dev/null
    main_job
    ;;
  test)
    install_packages
    build build all -DKUKA_KDL_WERROR=ON
    # The pyramid's base first: checks of the files (architecture, links, format, stubs) fail in seconds.
    ctest --test-dir build --output-on-failure -j "$JOBS" -L static
    ctest --test-dir build --output-on-failure -j "$JOBS" -LE static
    ;;
  sanitize)
    install_packages
    build build-asan all -DKUKA_KDL_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
    # The static checks (label `static`: files, not the build) ran in `test` already.
    # The property tests draw a tenth of their samples: the instrumented code is what matters, not the count
    # (the Release suite of `test` draws them all).
    KUKA_KDL_TEST_SCALE=0.1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir build-asan --output-on-failure -j "$JOBS" -LE static
    ;;
  tsan)
    # Only what the thread tests need is built. TSan cannot map its shadow memory with the kernel's
    # full ASLR (vm.mmap_rnd_bits > 28 on recent kernels): the tests run with ASLR off (setarch -R).
    install_packages
    tsan_flags="-fsanitize=thread -fno-omit-frame-pointer"
    build build-tsan test_solver_threads -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$tsan_flags" \
      -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread
    # the worker pool's own tests (ParallelFor.*), and the collision checks of many states on it
    cmake --build build-tsan -j "$JOBS" --target test_core test_collision
    TSAN_OPTIONS=halt_on_error=1:exitcode=66 setarch "$(uname -m)" -R \
      ctest --test-dir build-tsan -L threads --output-on-failure -j "$JOBS" --no-tests=error
    TSAN_OPTIONS=halt_on_error=1:exitcode=66 setarch "$(uname -m)" -R \
      ctest --test-dir build-tsan -R '^(ParallelFor[.]|CollisionAcm[.](ChecksOfManyStates|SampledReasons))' \
      --output-on-failure -j "$JOBS" --no-tests=error
    ;;
  fuzz)
    PACKAGES+=(clang libclang-rt-14-dev)  # clang++ and libFuzzer's runtime
    install_packages
    build build-fuzz fuzz_validate -DCMAKE_CXX_COMPILER=clang++ -DKUKA_KDL_FUZZ=ON -DKUKA_KDL_BUILD_TESTS=OFF \
      -DBUILD_SHARED_LIBS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
    cmake --build build-fuzz -j "$JOBS" --target fuzz_view_path
    # Each target for $KUKA_KDL_FUZZ_SECONDS: build-fuzz/corpus-NAME collects the inputs it finds, seeded
    # from the fixtures; a crash leaves its input in build-fuzz/ (crash-*) and fails the step.
    fuzz_run() {  # fuzz_run TARGET SEED_DIR...
      local target="$1"
      shift
      mkdir -p "build-fuzz/corpus-$target"
      (cd build-fuzz && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "./$target" -max_total_time="${KUKA_KDL_FUZZ_SECONDS:-60}" -max_len=65536 -timeout=20 -rss_limit_mb=2560 \
        -print_final_stats=1 "corpus-$target" "$@")
    }
    fuzz_run fuzz_validate ../tests/data/urdf_broken ../urdf  # the broken models and the shipped ones
    fuzz_run fuzz_view_path ../tests/data/view/fuzz          # weld and trajectory folders' files
    ;;
  *)
    echo "usage: bash tools/dev.sh main|test|sanitize|tsan|fuzz" >&2
    exit 2
    ;;
esac
