#!/bin/sh
# The ODR check of the AVX2 batch kernel (src/ik/opw_batch_avx2.cpp, built with -mavx2): the object must
# define no global or weak symbol except its entry point opwLanes4, so that the linker can never pick an
# AVX2 copy of a shared inline function (Eigen, KDL, std, fast_math.hpp) for the baseline code (SIGILL on a
# CPU without AVX2), and it must have no static initializer (code that runs at load time on every CPU).
# Usage: check_avx2_object.sh OBJECT...   (the objects of the library, also as one ;-list; the AVX2 one is
#        picked by its name)
# Exit 0 ok, 1 a finding, 2 usage (no AVX2 object given, or nm/readelf missing).
set -u
obj=""
for arg in "$@"; do  # (an argument may be a CMake list: $<TARGET_OBJECTS:kuka_kdl> in add_test)
  old_ifs=$IFS
  IFS=';'
  for f in $arg; do
    case "$f" in *opw_batch_avx2*) obj="$f" ;; esac
  done
  IFS=$old_ifs
done
if [ -z "$obj" ] || [ ! -f "$obj" ]; then
  echo "check_avx2_object: no opw_batch_avx2 object among the arguments" >&2
  exit 2
fi
command -v nm >/dev/null 2>&1 || { echo "check_avx2_object: nm not found" >&2; exit 2; }
command -v readelf >/dev/null 2>&1 || { echo "check_avx2_object: readelf not found" >&2; exit 2; }
# Defined symbols that are not local: upper-case types, and the weak (v, w) and unique (u) ones.
# Allowed: the entry point, and DW.ref.__gxx_personality_v0 (a data word: the address of the C++
# personality routine, the same in every object; no code).
bad=$(nm -P --defined-only "$obj" | awk '$2 ~ /^[A-Zuvw]$/ { print $1 " " $2 }' |
      grep -v '^_ZN8kuka_kdl2ik6detail9opwLanes4E' | grep -v '^DW\.ref\.__gxx_personality_v0 ')
status=0
if [ -n "$bad" ]; then
  echo "check_avx2_object: $obj defines symbols other than its entry point:" >&2
  echo "$bad" >&2
  status=1
fi
if ! nm -P --defined-only "$obj" | grep -q '^_ZN8kuka_kdl2ik6detail9opwLanes4E.* T '; then
  echo "check_avx2_object: $obj does not define the entry point opwLanes4" >&2
  status=1
fi
if readelf -S -W "$obj" | grep -E -q '\.(init_array|ctors|preinit_array)'; then
  echo "check_avx2_object: $obj has a static initializer section" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "check_avx2_object: $obj defines only opwLanes4; no static initializer"
exit "$status"
