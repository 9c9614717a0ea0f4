#!/usr/bin/env python3
"""Checks the table "Every option" of docs/cli.md against `kuka-kdl SUBCOMMAND --help` of a built binary,
both ways: every option --help lists has its row (same aliases, a flag or an argument, the same default
where --help shows one), and every row is an option --help lists. Aliases marked "(deprecated)" in the
table must not be listed by --help (they are accepted, but hidden).

Usage: check_cli_options.py KUKA_KDL_BINARY DOCS_CLI_MD   (exit 0 when they agree, 1 with the differences)
       check_cli_options.py --self-test
"""
import re
import subprocess
import sys

SUBCOMMANDS = ("fk", "ik", "validate", "inertia", "dynamics", "trajectory", "weld", "reach", "view", "collisions")
HEADING = "## Every option"


def parse_help(text):
    """{primary long name: (aliases set, takes_argument, default or None)} of a CLI11 --help text."""
    options = {}
    in_options = False
    for line in text.splitlines():
        if line.startswith("Options:"):
            in_options = True
            continue
        if in_options and line and not line.startswith(" "):
            in_options = False
        m = re.match(r"^  (-[^ ]+)(.*)$", line) if in_options else None
        if not m:
            continue
        names = m.group(1).split(",")
        rest = m.group(2)
        longs = [n for n in names if n.startswith("--")]
        primary = longs[-1] if longs else names[-1]
        if primary == "--help":
            continue
        spec = rest[1:].split("  ")[0] if rest.startswith(" ") else ""  # "INT:INT in [0 - 9]=10 Needs: --x"
        arg = re.match(r"^[A-Z]+", spec)
        default = None
        if arg:
            d = re.search(r"=(\S+)", spec)
            default = d.group(1) if d else None
        options[primary] = (set(names) - {primary}, bool(arg), default)
    return options


def parse_table(text):
    """{subcommand: {option: (aliases, deprecated aliases, takes_argument, default or None)}} of the table."""
    start = text.find("\n" + HEADING)
    if start < 0:
        raise ValueError(f"docs/cli.md: no section '{HEADING}'")
    end = text.find("\n## ", start + 1)
    section = text[start:end if end > 0 else len(text)]
    table = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
        if len(cells) != 6 or cells[0] in ("subcommand", "") or set(cells[0]) <= set("-: "):
            continue
        sub, option, aliases, argument, default, _meaning = cells
        opt = re.fullmatch(r"`(-[^`]+)`", option)
        if not opt:
            raise ValueError(f"docs/cli.md table: {line!r}: the option column is not one `--name`")
        plain, deprecated = set(), set()
        for a in re.finditer(r"`(-[^`]+)`( \(deprecated\))?", aliases):
            (deprecated if a.group(2) else plain).add(a.group(1))
        takes = argument not in ("—", "-", "")
        dflt = re.fullmatch(r"`([^`]*)`", default)
        table.setdefault(sub, {})[opt.group(1)] = (plain, deprecated, takes, dflt.group(1) if dflt else None)
    return table


def compare(sub, helped, rows):
    problems = []
    for name, (aliases, takes, default) in helped.items():
        if name not in rows:
            problems.append(f"{sub} {name}: in --help, not in the table")
            continue
        plain, deprecated, t_takes, t_default = rows[name]
        if plain != aliases:
            problems.append(f"{sub} {name}: aliases {sorted(aliases)} in --help, {sorted(plain)} in the table")
        for d in deprecated & aliases:
            problems.append(f"{sub} {name}: the deprecated alias {d} is listed by --help")
        if t_takes != takes:
            problems.append(f"{sub} {name}: " + ("takes an argument" if takes else "is a flag") + " in --help")
        if default is not None and t_default != default:
            problems.append(f"{sub} {name}: default {default!r} in --help, {t_default!r} in the table")
    for name in rows:
        if name not in helped:
            problems.append(f"{sub} {name}: in the table, not in --help")
    return problems


def self_test():
    helped = parse_help("Usage: x\n\nOptions:\n  -h,--help  Print\n  -q,--joints TEXT REQUIRED  j\n"
                        "  --deg  d\n  --states INT:INT in [0 - 9]=10\n      states\n\nPositionals:\n  -x junk\n")
    assert helped == {"--joints": ({"-q"}, True, None), "--deg": (set(), False, None),
                      "--states": (set(), True, "10")}, helped
    table = parse_table("x\n## Every option\n\n| subcommand | option | aliases | argument | default | meaning |\n"
                        "|---|---|---|---|---|---|\n| s | `--joints` | `-q`, `--q` (deprecated) | q1,… | — | j |\n"
                        "| s | `--deg` | | — | off | d |\n| s | `--states` | | N | `10` | n |\n\n## Next\n| t | `--x` | | | | |\n")
    rows = table["s"]
    assert compare("s", helped, rows) == [], compare("s", helped, rows)
    assert "t" not in table
    rows["--extra"] = (set(), set(), False, None)
    helped["--hidden"] = (set(), False, None)
    problems = compare("s", helped, rows)
    assert problems == ["s --hidden: in --help, not in the table", "s --extra: in the table, not in --help"], problems
    rows["--states"] = (set(), set(), True, "11")
    assert any("default '10'" in p for p in compare("s", helped, rows))
    helped["--joints"] = ({"-q", "--q"}, True, None)
    assert any("deprecated alias --q is listed" in p for p in compare("s", helped, rows))
    print("check_cli_options self-test: ok")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    binary, doc = argv[1], argv[2]
    with open(doc, encoding="utf-8") as f:
        table = parse_table(f.read())
    problems = [f"table: subcommand {s!r} is not one of kuka-kdl's" for s in table if s not in SUBCOMMANDS]
    for sub in SUBCOMMANDS:
        out = subprocess.run([binary, sub, "--help"], capture_output=True, text=True, timeout=60)
        if out.returncode != 0:
            problems.append(f"{sub} --help: exit {out.returncode}")
            continue
        problems += compare(sub, parse_help(out.stdout), table.get(sub, {}))
    for p in problems:
        print(f"docs/cli.md, {HEADING[3:]}: {p}", file=sys.stderr)
    if not problems:
        print(f"docs/cli.md: the table agrees with --help of {len(SUBCOMMANDS)} subcommands")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
