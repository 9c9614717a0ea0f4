#!/bin/sh
# The ODR check of the files built with -mavx2 or -mavx512f (src/ik/simd/opw_batch_avx2.cpp,
# src/ik/simd/opw_batch_avx512.cpp, src/ik/simd/branches_avx2.cpp): each
# object must define no global or weak symbol except its entry points, so that the linker can never pick an
# AVX2 copy of a shared inline function (Eigen, KDL, std, fast_math.hpp) for the baseline code (SIGILL on a
# CPU without AVX2), and it must have no static initializer (code that runs at load time on every CPU).
# Usage: check_avx2_object.sh OBJECT...   (the objects of the library, also as one ;-list; the AVX2 ones
#        are picked by their names)
# Exit 0 ok, 1 a finding, 2 usage (an AVX2 object missing, or nm/readelf missing).
set -u
command -v nm >/dev/null 2>&1 || { echo "check_avx2_object: nm not found" >&2; exit 2; }
command -v readelf >/dev/null 2>&1 || { echo "check_avx2_object: readelf not found" >&2; exit 2; }

# The AVX2 objects and the mangled prefixes of their entry points (comma-separated).
pairs="opw_batch_avx2:_ZN8kuka_kdl2ik6detail9opwLanes4E,_ZN8kuka_kdl2ik6detail9opwFused4E
opw_batch_avx512:_ZN8kuka_kdl2ik6detail9opwFused8E
branches_avx2:_ZN8kuka_kdl2ik6detail20describeBranchesAvx2E,_ZN8kuka_kdl2ik6detail17nearestBranchAvx2E"

find_object() {  # find_object NAME ARGS...: the argument (or ;-list element) whose path contains NAME
  name=$1
  shift
  for arg in "$@"; do  # (an argument may be a CMake list: $<TARGET_OBJECTS:kuka_kdl> in add_test)
    old_ifs=$IFS
    IFS=';'
    for f in $arg; do
      case "$f" in *"$name"*) echo "$f" ;; esac
    done
    IFS=$old_ifs
  done
}

status=0
for pair in $pairs; do
  name=${pair%%:*}
  entries=${pair#*:}
  alternatives=$(echo "$entries" | tr ',' '|')
  obj=$(find_object "$name" "$@" | head -n 1)
  if [ -z "$obj" ] || [ ! -f "$obj" ]; then
    echo "check_avx2_object: no $name object among the arguments" >&2
    exit 2
  fi
  # Defined symbols that are not local: upper-case types, and the weak (v, w) and unique (u) ones.
  # Allowed: the entry point, and DW.ref.__gxx_personality_v0 (a data word: the address of the C++
  # personality routine, the same in every object; no code).
  bad=$(nm -P --defined-only "$obj" | awk '$2 ~ /^[A-Zuvw]$/ { print $1 " " $2 }' |
        grep -E -v "^($alternatives)" | grep -v '^DW\.ref\.__gxx_personality_v0 ')
  if [ -n "$bad" ]; then
    echo "check_avx2_object: $obj defines symbols other than its entry point:" >&2
    echo "$bad" >&2
    status=1
  fi
  for entry in $(echo "$entries" | tr ',' ' '); do
    if ! nm -P --defined-only "$obj" | grep -q "^$entry.* T "; then
      echo "check_avx2_object: $obj does not define its entry point ($entry...)" >&2
      status=1
    fi
  done
  if readelf -S -W "$obj" | grep -E -q '\.(init_array|ctors|preinit_array)'; then
    echo "check_avx2_object: $obj has a static initializer section" >&2
    status=1
  fi
  [ "$status" -eq 0 ] && echo "check_avx2_object: $obj defines only its entry points; no static initializer"
done
exit "$status"
