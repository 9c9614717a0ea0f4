#!/usr/bin/env bash
# The Debian packages: `cpack -G DEB` in the build tree, then each package's control fields, lintian
# (no error), and the packages extracted (dpkg-deb -x) into a scratch root, from which the CLI, the
# consumer example and `import kuka_kdl` run.
#
#   deb_package.sh BUILD_DIR CONSUMER_DIR VERSION WITH_PYTHON(0|1)
set -euo pipefail
build=$(cd "$1" && pwd -P) consumer=$2 version=$3 with_python=$4
work=$(mktemp -d /tmp/kuka_kdl_deb.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "deb_package: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/out" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; fail "cpack failed"; }
soversion=${version%.*}
expected="libkuka-kdl$soversion libkuka-kdl-dev kuka-kdl-data kuka-kdl"
[ "$with_python" = 1 ] && expected="$expected python3-kuka-kdl"
debs=()
for p in $expected; do
  f=$(ls "$work/out/${p}_${version}_"*.deb 2>/dev/null | head -n 1)
  [ -n "$f" ] || fail "no package $p (${version}) among: $(ls "$work/out"/*.deb)"
  debs+=("$f")
  [ "$(dpkg-deb -f "$f" Package)" = "$p" ] || fail "$f: Package is not $p"
  [ "$(dpkg-deb -f "$f" Version)" = "$version" ] || fail "$f: Version $(dpkg-deb -f "$f" Version), not $version"
  echo "$p: Depends: $(dpkg-deb -f "$f" Depends)"
done
# Depends computed by dpkg-shlibdeps (KDL's and the C++ runtime's packages), and between our packages.
depends() { dpkg-deb -f "$work/out/$1_${version}_"*.deb Depends; }
depends "libkuka-kdl$soversion" | grep -q "liborocos-kdl" || fail "libkuka-kdl$soversion does not depend on liborocos-kdl"
depends "libkuka-kdl$soversion" | grep -q "libstdc++6" || fail "libkuka-kdl$soversion does not depend on libstdc++6"
depends kuka-kdl | grep -q "libkuka-kdl$soversion (= $version)" || fail "kuka-kdl does not depend on libkuka-kdl$soversion (= $version)"
depends kuka-kdl | grep -q "libjs-three" || fail "kuka-kdl does not depend on libjs-three"
depends libkuka-kdl-dev | grep -q "liborocos-kdl-dev" || fail "libkuka-kdl-dev does not depend on liborocos-kdl-dev"
if [ "$with_python" = 1 ]; then
  depends python3-kuka-kdl | grep -q "python3-numpy" || fail "python3-kuka-kdl does not depend on python3-numpy"
  depends python3-kuka-kdl | grep -q "libkuka-kdl$soversion" || fail "python3-kuka-kdl does not depend on the library"
fi

if command -v lintian > /dev/null; then
  echo "-- lintian"
  lintian --fail-on error --tag-display-limit 0 "${debs[@]}" | tee "$work/lintian.txt" || fail "lintian reports errors"
else
  fail "lintian is not installed (Debian package lintian)"
fi

root=$work/root
for f in "${debs[@]}"; do dpkg-deb -x "$f" "$root"; done
[ -x "$root/usr/bin/kuka-kdl" ] || fail "no usr/bin/kuka-kdl"
# Extracted anywhere, the binaries find the library through their RUNPATH ($ORIGIN-relative), as under /usr.
unset LD_LIBRARY_PATH
cd "$work"
"$root/usr/bin/kuka-kdl" fk kr16ks --joints 0,-90,90,0,0,0 --deg | grep -q "1.088000 0.000000 1.320000" || fail "kuka-kdl fk from the package"
"$root/usr/bin/kuka-kdl" validate kr6 --states 100 > /dev/null || fail "kuka-kdl validate from the package"
"$root/usr/bin/kuka-kdl" weld --out weld > /dev/null || fail "kuka-kdl weld from the package"
[ -s weld/weld_cell.html ] || fail "weld: no weld_cell.html (three.js from libjs-three)"
cmake -S "$consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$root/usr" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/consumer" > /dev/null
"$work/consumer/consumer" | grep -q "kr16ks flange: 1.069 0.000 1.244" || fail "consumer against the package"
if [ "$with_python" = 1 ]; then
  PYTHONPATH=$root/usr/lib/python3/dist-packages /usr/bin/python3 -c '
import sys, kuka_kdl
assert kuka_kdl.__file__.startswith(sys.argv[1]), kuka_kdl.__file__
print("python:", kuka_kdl.__version__, kuka_kdl.load_model("kr6").name)' "$root" || fail "import kuka_kdl from the package"
fi
echo "deb_package: ${#debs[@]} packages built, lintian clean, CLI, consumer and Python run from them"
