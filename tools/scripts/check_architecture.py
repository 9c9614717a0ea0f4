#!/usr/bin/env python3
"""The architecture rules of docs/architecture.md, checked on the source tree.

  1. dependencies: a file of area A (include/kuka_kdl/A/, src/A/) includes only headers of A and of the
     areas A may use; the command-line tool (tools/kuka-kdl/) and the Python bindings (python/src/) only
     public headers;
  2. private headers: a header under src/A/ is included only from src/A/ (and from tests), one under
     src/core/ from any src/ area (the library's private utilities); inside an area that has product
     folders (SUBFOLDERS), a header of src/A/S/ only from src/A/S/, src/A/ itself and the folders S may use;
  3. namespaces: a public header of area A declares its names in kuka_kdl::A; a block of plain
     `namespace kuka_kdl {` may hold nothing but using-declarations (the documented top-level names);
  4. function length: no function body longer than MAX_BODY_LINES lines anywhere: the C++ of src/, tools/,
     python/src/, tests/ and examples/, every Python file, and the functions of the shell scripts.

Usage: check_architecture.py [SOURCE_DIR] | --self-test. Prints one line per violation; exit 0 if none, 1 otherwise.
"""
import ast
import pathlib
import re
import sys

MAX_BODY_LINES = 80

# area -> the areas it may include (besides itself). Keep in step with docs/architecture.md.
ALLOWED = {
    "core": set(),
    "model": {"core"},
    "kinematics": {"core"},
    "conventions": {"core"},
    "mass": {"core", "model"},
    "ik": {"core", "model", "kinematics", "conventions"},
    "dynamics": {"core", "model", "kinematics"},
    "collision": {"core", "model"},
    "task": {"core", "model", "kinematics", "conventions", "mass", "ik", "dynamics", "collision"},
    "validation": {"core", "model", "kinematics", "conventions", "mass", "ik", "dynamics", "collision"},
    "report": {"core", "model", "kinematics", "conventions", "mass", "ik", "dynamics", "collision", "task", "validation"},
    "view": {"core", "model", "kinematics", "conventions", "mass", "ik", "dynamics", "collision", "task", "validation"},
}

# area -> its product folders -> the sibling folders whose private headers each may include.
SUBFOLDERS = {
    "ik": {"kernels": {"simd"}, "simd": {"kernels"}},  # the OPW kernel dispatches to its SIMD lanes and back
    "task": {"weld": set(), "reach": set(), "trajectory": set()},
}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def strip_comments_and_strings(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == '_')):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def area_of(rel):
    parts = rel.parts
    if len(parts) >= 3 and parts[0] == "include" and parts[1] == "kuka_kdl":
        return parts[2]
    if len(parts) >= 2 and parts[0] == "src":
        return parts[1]
    return None


def check_includes(root, rel, text, problems):
    area = area_of(rel)
    in_tool = rel.parts[0] in ("tools", "python")
    for kind, target in INCLUDE.findall(text):
        if kind == "<" and target.startswith("kuka_kdl/"):
            dep = target.split("/")[1]
            if area is not None and dep != area and dep not in ALLOWED.get(area, set()):
                problems.append(f"{rel}: includes <{target}>: area '{area}' may not depend on '{dep}'")
        elif kind == '"':
            resolved = (root / rel.parent / target).resolve()
            try:
                resolved_rel = resolved.relative_to(root)
            except ValueError:
                continue
            if resolved_rel.parts and resolved_rel.parts[0] == "src":
                target_area = area_of(resolved_rel)
                if in_tool:
                    problems.append(f"{rel}: includes the private header {resolved_rel}")
                elif target_area != area and not (target_area == "core" and area is not None):
                    problems.append(f"{rel}: includes {resolved_rel}, private to src/{target_area}")
                elif target_area == area:
                    check_subfolder(rel, resolved_rel, problems)


def subfolder_of(rel):
    """The product folder S of src/A/S/file, if A has product folders; None for src/A/file."""
    parts = rel.parts
    if len(parts) >= 4 and parts[0] == "src" and parts[2] in SUBFOLDERS.get(parts[1], {}):
        return parts[2]
    return None


def check_subfolder(rel, target, problems):
    mine, theirs = subfolder_of(rel), subfolder_of(target)
    if theirs is None or mine is None or theirs == mine:
        return
    if theirs not in SUBFOLDERS[rel.parts[1]][mine]:
        problems.append(f"{rel}: includes {target}, private to src/{target.parts[1]}/{theirs}")


def blocks(code, opener):
    """(start, end) spans of the bodies of blocks whose head matches opener, e.g. 'namespace kuka_kdl {'."""
    spans = []
    for m in re.finditer(opener, code):
        depth, j = 1, m.end()
        while j < len(code) and depth:
            depth += {"{": 1, "}": -1}.get(code[j], 0)
            j += 1
        spans.append((m.end(), j - 1))
    return spans


def check_namespaces(rel, code, problems):
    area = rel.parts[2]
    if not re.search(r"\bnamespace\s+kuka_kdl::" + area + r"\b", code):
        problems.append(f"{rel}: declares nothing in namespace kuka_kdl::{area}")
    for start, end in blocks(code, r"\bnamespace\s+kuka_kdl\s*\{"):
        body = code[start:end]
        for statement in (s.strip() for s in body.split(";")):
            if statement and not statement.startswith("using "):
                first = " ".join(statement.split())[:70]
                problems.append(f"{rel}: top-level namespace kuka_kdl holds more than using-declarations: '{first}'")
                break


def function_spans(code):
    """(head, first line, body lines) of every function body at namespace or class scope."""
    code = re.sub(r"^[ \t]*#[^\n]*", "", code, flags=re.M)  # preprocessor lines are no part of a head
    found = []
    scopes = []  # per open brace: 'ns', 'class', 'fn', 'other'
    head_start = 0
    line = 1
    fn_open_line = None
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c in ";":
            if not scopes or scopes[-1] in ("ns", "class"):
                head_start = i + 1
        elif c == "{":
            if scopes and scopes[-1] not in ("ns", "class"):
                scopes.append("other")
                continue
            head = " ".join(code[head_start:i].split())
            if re.match(r"^(.*\s)?(namespace|extern\s+\"\")\b", head) or head.startswith("namespace"):
                kind = "ns"
            elif re.match(r"^(template\s*<.*>\s*)?(class|struct|union|enum)\b", head):
                kind = "class"
            elif "(" in head and not head.endswith("=") and not head.startswith(("#",)):
                kind = "fn"
            else:
                kind = "other"
            scopes.append(kind)
            if kind == "fn":
                fn_open_line = (line, head)
            head_start = i + 1
        elif c == "}":
            kind = scopes.pop() if scopes else "ns"
            if kind == "fn" and fn_open_line:
                first, head = fn_open_line
                found.append((head, first, line - first - 1))
                fn_open_line = None
            if not scopes or scopes[-1] in ("ns", "class"):
                head_start = i + 1
    return found


def check_lengths(rel, code, problems):
    for head, first, body in function_spans(code):
        if body > MAX_BODY_LINES:
            name = re.sub(r"\s*\(.*", "", head).split(" ")[-1]
            problems.append(f"{rel}:{first}: function {name} has {body} lines (at most {MAX_BODY_LINES})")


def self_test():
    """The checks catch what they are for (so that a passing run means something)."""
    long_fn = "namespace kuka_kdl::model {\nint f(int a) {\n" + "  a += 1;\n" * (MAX_BODY_LINES + 1) + "  return a;\n}\n}\n"
    short_fn = "namespace kuka_kdl::model {\nint f(int a) {\n" + "  a += 1;\n" * (MAX_BODY_LINES - 2) + "  return a;\n}\n}\n"
    lambda_fn = "void g() {\n  auto h = [](int x) {\n    return x;\n  };\n  if (h(1)) {\n  }\n}\n"
    cases = []
    p = []
    check_lengths(pathlib.Path("src/model/x.cpp"), strip_comments_and_strings(long_fn), p)
    cases.append(("a long function is found", len(p) == 1 and f"{MAX_BODY_LINES + 2} lines" in p[0]))
    p = []
    check_lengths(pathlib.Path("src/model/x.cpp"), strip_comments_and_strings(short_fn), p)
    cases.append(("a function of the limit passes", not p))
    spans = function_spans(strip_comments_and_strings(lambda_fn))
    cases.append(("lambdas and blocks belong to their function", [(s[0], s[2]) for s in spans] == [("void g()", 5)]))
    p = []
    check_namespaces(pathlib.Path("include/kuka_kdl/model/x.hpp"),
                     strip_comments_and_strings("namespace kuka_kdl {\nclass RobotModel {};\n}\n"), p)
    cases.append(("a class in the top-level namespace is found", len(p) == 2))
    p = []
    check_namespaces(pathlib.Path("include/kuka_kdl/model/x.hpp"), strip_comments_and_strings(
        "namespace kuka_kdl::model {\nclass RobotModel {};\n}\nnamespace kuka_kdl {\nusing model::RobotModel;\n}\n"), p)
    cases.append(("using-declarations at top level pass", not p))
    code = strip_comments_and_strings('int f() { // {\n  const char* s = "}{";\n  return 1;\n}\n')
    cases.append(("braces in comments and strings are not counted", [s[2] for s in function_spans(code)] == [2]))
    after_include = "#include <a.hpp>\n#include <b.hpp>\nint main() {\n  return 0;\n}\n"
    cases.append(("a function right after #include lines is measured",
                  [(s[0], s[2]) for s in function_spans(strip_comments_and_strings(after_include))] == [("int main()", 1)]))
    struct_param = "void Foo::f(const struct stat& s) {\n  g(s);\n}\nstruct Bar {\n  int h() {\n    return 1;\n  }\n};\n"
    cases.append(("a parameter of type struct X does not make a class; a class's member functions are measured",
                  [(s[0], s[2]) for s in function_spans(strip_comments_and_strings(struct_param))] ==
                  [("void Foo::f(const struct stat& s)", 1), ("int h()", 1)]))
    root = pathlib.Path("/nonexistent/kuka_kdl")
    for rel, include, expected in (
            ("src/task/reach/a.cpp", "../weld/weld_detail.hpp", 1),    # one product's private header in another
            ("src/task/reach/a.cpp", "../json_text.hpp", 0),           # the area's shared header
            ("src/ik/simd/a.cpp", "../kernels/opw_kernel.hpp", 0),     # a folder it may use
            ("src/ik/batch.cpp", "kernels/kernel.hpp", 0),             # the area's top uses its folders
            ("src/task/weld/a.cpp", "../../core/json_text.hpp", 0),    # the library's private utilities
            ("tools/kuka-kdl/a.cpp", "../../src/core/json_text.hpp", 1),
            ("src/view/a.cpp", "../task/json_text.hpp", 1)):
        p = []
        check_includes(root, pathlib.Path(rel), f'#include "{include}"\n', p)
        cases.append((f"{rel} including {include}: {expected} problem(s)", len(p) == expected))
    long_py = "def f():\n" + "    x = 1\n" * (MAX_BODY_LINES + 1)
    p = []
    check_python_lengths(pathlib.Path("tests/python/x.py"), long_py, p)
    cases.append(("a long Python function is found", len(p) == 1 and f"{MAX_BODY_LINES + 1} lines" in p[0]))
    p = []
    check_python_lengths(pathlib.Path("tests/python/x.py"), "def f():\n" + "    x = 1\n" * MAX_BODY_LINES, p)
    cases.append(("a Python function of the limit passes", not p))
    long_sh = "f() {\n" + "  echo\n" * (MAX_BODY_LINES + 1) + "}\ng() {  # short\n  echo\n}\n"
    p = []
    check_shell_lengths(pathlib.Path("tools/x.sh"), long_sh, p)
    cases.append(("a long shell function is found, a short one passes", len(p) == 1 and "function f " in p[0]))
    for name, ok in cases:
        print(("ok     " if ok else "FAILED ") + name)
    return 0 if all(ok for _, ok in cases) else 1


def check_python_lengths(rel, text, problems):
    for node in ast.walk(ast.parse(text, filename=str(rel))):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.end_lineno - node.body[0].lineno + 1
            if body > MAX_BODY_LINES:
                problems.append(f"{rel}:{node.lineno}: function {node.name} has {body} lines (at most {MAX_BODY_LINES})")


SHELL_FUNCTION = re.compile(r"^([ \t]*)([A-Za-z_][\w-]*)\s*\(\)\s*\{\s*(#.*)?$")


def check_shell_lengths(rel, text, problems):
    """A shell function runs from `name() {` to the first `}` line indented as its head."""
    lines = text.split("\n")
    for i, line in enumerate(lines):
        m = SHELL_FUNCTION.match(line)
        if not m:
            continue
        end = next((j for j in range(i + 1, len(lines)) if lines[j].rstrip() == m.group(1) + "}"), len(lines))
        if end - i - 1 > MAX_BODY_LINES:
            problems.append(f"{rel}:{i + 1}: function {m.group(2)} has {end - i - 1} lines (at most {MAX_BODY_LINES})")


def source_files(root):
    """(C++, Python, shell) files of the tree, without build folders."""
    dirs = [root / d for d in ("include", "src", "tools", "python", "tests", "examples")]
    every = sorted(p for d in dirs for p in d.rglob("*") if p.is_file())
    cpp = [p for p in every if p.suffix in (".hpp", ".cpp")]
    python = [p for p in every if p.suffix == ".py"]
    shell = [p for p in every if p.suffix == ".sh"] + [root / ".ci" / "run"]
    return cpp, python, [p for p in shell if p.exists()]


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]).resolve()
    problems = []
    cpp, python, shell = source_files(root)
    for path in cpp:
        rel = path.relative_to(root)
        text = path.read_text(encoding="utf-8")
        code = strip_comments_and_strings(text)
        check_includes(root, rel, text, problems)
        if rel.parts[0] == "include":
            check_namespaces(rel, code, problems)
        else:
            check_lengths(rel, code, problems)
    for path in python:
        check_python_lengths(path.relative_to(root), path.read_text(encoding="utf-8"), problems)
    for path in shell:
        check_shell_lengths(path.relative_to(root), path.read_text(encoding="utf-8"), problems)
    files = cpp + python + shell
    for p in problems:
        print(p)
    print(f"check_architecture: {len(files)} files, {len(problems)} violation(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
