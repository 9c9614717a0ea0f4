#!/usr/bin/env bash
# The installed tree works anywhere: install into a scratch prefix, copy that prefix to a second place,
# delete the first, and run every subcommand, the consumer example and `import kuka_kdl` from the copy
# with nothing in the environment that points at the source or build tree. As root (CI), the source
# tree, the build tree and Debian's libjs-three are also hidden behind empty folders (a private mount
# namespace), so that any read of them fails: the copy must live on its own files.
#
#   relocated_install.sh SOURCE_DIR BUILD_DIR CONSUMER_DIR WITH_PYTHON(0|1) CHECK_PATHS(0|1)
#
# CHECK_PATHS=1 also greps every installed file for the source and build paths (builds without debug
# information: debug sections name the sources by design).
set -euo pipefail
src=$(cd "$1" && pwd -P) build=$(cd "$2" && pwd -P) consumer=$3 with_python=$4 check_paths=$5
work=$(mktemp -d /tmp/kuka_kdl_relocated.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "relocated_install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/first" >/dev/null
cp -a "$work/first" "$work/moved"
rm -rf "$work/first"
prefix=$work/moved
pysite=""
if [ "$with_python" = 1 ]; then  # where the install put the Python package (python/CMakeLists.txt)
  pysite=$(cat "$prefix/share/kuka_kdl/python-site-dir") || fail "no share/kuka_kdl/python-site-dir"
  [ -f "$prefix/$pysite/kuka_kdl/__init__.py" ] || fail "no Python package in $pysite"
fi

if [ "$check_paths" = 1 ]; then
  for p in "$src" "$build" "$work/first"; do
    hits=$(grep -rlF -- "$p" "$prefix" || true)
    while IFS= read -r gz; do  # compressed files (the manual page) too
      ! zcat "$gz" | grep -qF -- "$p" || hits="$hits $gz"
    done < <(find "$prefix" -name '*.gz' -type f)
    [ -z "$hits" ] || fail "installed files name $p: $hits"
  done
fi
[ -x "$prefix/bin/kuka-kdl" ] || fail "no bin/kuka-kdl"
runpath=$(readelf -d "$prefix/bin/kuka-kdl" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
case "$runpath" in '$ORIGIN/'*) ;; *) fail "bin/kuka-kdl has RUNPATH '$runpath', not relative to \$ORIGIN" ;; esac

# The steps, run in a clean environment (below, inside the private mount namespace when root).
cat > "$work/steps.sh" <<'STEPS'
set -euo pipefail
prefix=$1 consumer=$2 pysite=$3 work=$4
k=$prefix/bin/kuka-kdl
fail() { echo "relocated_install: $*" >&2; exit 1; }
cd "$work/run"
step() { echo "-- $*"; "$@" > "$work/out.txt" 2> "$work/err.txt" || { cat "$work/out.txt" "$work/err.txt" >&2; fail "failed: $*"; }; }
step "$k" --version
step "$k" fk kr16ks --joints 0,-90,90,0,0,0 --deg
grep -q "1.088000 0.000000 1.320000" "$work/out.txt" || fail "fk: unexpected output"
step "$k" ik kr16ks --tip flange --pose 1088,0,1320,0,30,0 --all
printf '1088,0,1320,0,30,0\n900,200,1100,10,20,30\n' > targets.txt
step "$k" ik kr16ks --tip flange --batch targets.txt --pose-format kuka --out batch.csv
[ "$(wc -l < batch.csv)" -ge 3 ] || fail "ik --batch: short output"
step "$k" validate kr6 --states 200
step "$k" inertia kr16ks --check
step "$k" dynamics kr6 --joints 0,-90,90,0,0,0 --deg
step "$k" trajectory kr6 --dt 0.02 --out traj --plot
for f in trajectory.csv summary.json trajectory.html tau.png; do [ -s "traj/$f" ] || fail "trajectory: no $f"; done
step "$k" weld --out weld
for f in weld_path.csv summary.json weld_paper.src weld_paper.dat weld_cell.html; do [ -s "weld/$f" ] || fail "weld: no $f"; done
ls weld/*.png > /dev/null || fail "weld: no plots"
step "$k" reach kr16ks --resolution 0.2 --orientations 8 --turns 1 --out reach
ls reach/*.png > /dev/null || fail "reach: no plots"
step "$k" view kr16ks --out view.html
grep -q "OrbitControls" view.html || fail "view: three.js not inlined"

echo "-- consumer"
cmake -S "$consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/consumer" > /dev/null
out=$("$work/consumer/consumer")
echo "$out" | grep -q "kr16ks flange: 1.069 0.000 1.244" || fail "consumer: $out"

if [ -n "$pysite" ]; then
  echo "-- python"
  PYTHONPATH="$prefix/$pysite" /usr/bin/python3 -c '
import sys, kuka_kdl
assert kuka_kdl.__file__.startswith(sys.argv[1]), kuka_kdl.__file__
m = kuka_kdl.load_model("kr16ks")
print(kuka_kdl.__version__, m.name)' "$prefix"
fi
STEPS
mkdir -p "$work/run" "$work/home" "$work/empty"
cp -r "$consumer" "$work/consumer_src"  # the source tree is hidden below
consumer=$work/consumer_src
clean_env=(env -i "PATH=/usr/bin:/bin" "HOME=$work/home" "LANG=C.UTF-8" "MPLBACKEND=Agg")
if [ "$(id -u)" = 0 ] && unshare -m true 2>/dev/null; then
  hide="mount --bind '$work/empty' '$build' && mount --bind '$work/empty' '$src'"  # the build tree may be inside the source tree
  [ ! -d /usr/share/javascript/three ] || hide="$hide && mount --bind '$work/empty' /usr/share/javascript/three"
  echo "(source tree, build tree and /usr/share/javascript/three hidden)"
  "${clean_env[@]}" unshare -m sh -c "$hide && exec bash '$work/steps.sh' '$prefix' '$consumer' '$pysite' '$work'"
else
  echo "(not root: the source and build trees stay visible; only the environment is clean)"
  "${clean_env[@]}" bash "$work/steps.sh" "$prefix" "$consumer" "$pysite" "$work"
fi
echo "relocated_install: all subcommands, the consumer and Python ran from the moved prefix"
