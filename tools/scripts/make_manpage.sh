#!/usr/bin/env bash
# Writes the manual page kuka-kdl.1 from the tool's own --help texts (help2man, Debian package help2man):
# the synopsis and subcommand list of `kuka-kdl --help`, then every subcommand's --help in its own
# section, so that the page says exactly what the built tool accepts.
#   make_manpage.sh KUKA_KDL OUT.1
set -euo pipefail
tool=$(cd "$(dirname "$1")" && pwd -P)/$(basename "$1") out=$2
include=$(mktemp)
bin=$(mktemp -d)
trap 'rm -rf "$include" "$out.tmp" "$bin"' EXIT
# Run as plain `kuka-kdl` from PATH: the usage lines show argv[0], which must not be a build path.
ln -s "$tool" "$bin/kuka-kdl"
export PATH="$bin:$PATH"
tool=kuka-kdl
{
  echo "[SUBCOMMANDS]"
  for sub in $("$tool" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }'); do
    echo ".SS $sub"
    echo ".nf"
    "$tool" "$sub" --help | sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\&'/"
    echo ".fi"
  done
  echo "[FILES]"
  echo "The built-in models, plot scripts and three.js are found relative to the executable, in"
  echo ".I <bin>/../share/kuka_kdl"
  echo "(\$KUKA_KDL_DATA_DIR, \$KUKA_KDL_URDF_DIR and \$KUKA_KDL_THREE_DIR override it)."
  echo "[SEE ALSO]"
  echo "The documentation in /usr/share/doc/kuka_kdl (or <prefix>/share/doc/kuka_kdl): docs/cli.md for every"
  echo "option, exit code and output file."
} > "$include"
help2man --no-info --no-discard-stderr --section 1 --name "KUKA KR 16 KS and KR 6 on orocos KDL: kinematics, dynamics, validation, welding" \
  --include "$include" --output "$out.tmp" "$tool"
mv "$out.tmp" "$out"
