"""What the build needs to know about Python packaging, in one place (standard library only).

Used by python/CMakeLists.txt when CMake configures and installs, by setup.py (the wheel) and by the
tests; not installed.

    install_helper.py version SOURCE_DIR          the version of project(kuka_kdl VERSION x.y.z) in CMakeLists.txt
    install_helper.py metadata SOURCE_DIR OUT     the core metadata (METADATA) from pyproject.toml and that version
    install_helper.py site-dir PREFIX             where this interpreter looks for packages installed under
                                                  PREFIX, relative to PREFIX
    install_helper.py dist-info SITE METADATA INSTALLER
                                                  writes SITE/kuka_kdl-<version>.dist-info (METADATA, INSTALLER,
                                                  top_level.txt, RECORD over SITE/kuka_kdl and itself)
"""
import base64
import hashlib
import os
import re
import shutil
import site
import sys
import sysconfig

PACKAGE = "kuka_kdl"

# <prefix>/lib/python3.11/site-packages, <prefix>/lib/python3/dist-packages, <prefix>/lib64/...
_SITE_RE = re.compile(r"^(?P<prefix>.*)/(?P<rel>lib(64)?/python3[^/]*/(site|dist)-packages)$")


def project_version(source_dir):
    """The version of `project(kuka_kdl VERSION x.y.z ...)` in the top-level CMakeLists.txt."""
    with open(os.path.join(source_dir, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"^\s*project\(\s*kuka_kdl\s+VERSION\s+([0-9]+(?:\.[0-9]+)*)\b", f.read(), re.MULTILINE)
    if not m:
        raise SystemExit(f"install_helper: no 'project(kuka_kdl VERSION x.y.z' in {source_dir}/CMakeLists.txt")
    return m.group(1)


def _read_project_table(source_dir):
    try:
        import tomllib  # Python 3.11
    except ModuleNotFoundError:  # pragma: no cover - older interpreters with Debian's python3-tomli
        import tomli as tomllib
    with open(os.path.join(source_dir, "pyproject.toml"), "rb") as f:
        return tomllib.load(f)["project"]


def core_metadata(source_dir):
    """METADATA (core metadata 2.1) of the package: the [project] table of pyproject.toml and the
    version of CMakeLists.txt, the fields setuptools writes into the wheel for the same table."""
    p = _read_project_table(source_dir)
    lines = ["Metadata-Version: 2.1", f"Name: {p['name']}", f"Version: {project_version(source_dir)}"]
    if "description" in p:
        lines.append(f"Summary: {p['description']}")
    for url_name, url in p.get("urls", {}).items():
        lines.append(f"Project-URL: {url_name}, {url}")
    if "license" in p and "text" in p["license"]:
        lines.append(f"License: {p['license']['text']}")
    lines += [f"Classifier: {c}" for c in p.get("classifiers", [])]
    if "requires-python" in p:
        lines.append(f"Requires-Python: {p['requires-python']}")
    lines += [f"Requires-Dist: {d}" for d in p.get("dependencies", [])]
    return "\n".join(lines) + "\n"


def site_dir(prefix):
    """Where this interpreter looks for packages installed under `prefix`, relative to it.

    The first of the interpreter's own site directories (site.getsitepackages(), in its search order) that
    is <prefix>/lib*/python3*/{site,dist}-packages: on Debian /usr -> lib/python3/dist-packages and
    /usr/local -> lib/python3.11/dist-packages; inside a venv its prefix -> lib/python3.11/site-packages.
    Any other prefix: what a venv made there would search (sysconfig's scheme "venv", else
    "posix_prefix"), lib/python3.11/site-packages."""
    prefix = os.path.normpath(os.path.abspath(prefix))
    for d in site.getsitepackages():
        m = _SITE_RE.match(os.path.normpath(d))
        if m and m.group("prefix") == prefix:
            return m.group("rel")
    scheme = "venv" if "venv" in sysconfig.get_scheme_names() else "posix_prefix"
    base = {"base": prefix, "platbase": prefix, "installed_base": prefix, "installed_platbase": prefix}
    return os.path.relpath(sysconfig.get_path("platlib", scheme, vars=base), prefix)


def _record_line(root, rel):
    with open(os.path.join(root, rel), "rb") as f:
        data = f.read()
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode("ascii")
    return f"{rel},sha256={digest},{len(data)}"


def write_dist_info(site, metadata_file, installer):
    """SITE/kuka_kdl-<version>.dist-info beside SITE/kuka_kdl, with a RECORD of every file of both
    (byte-compiled caches aside: pip removes those of the .py files it removes), in place of the
    dist-info of an earlier install there. Prints the files written."""
    with open(metadata_file, encoding="utf-8") as f:
        metadata = f.read()
    version = re.search(r"^Version: (.*)$", metadata, re.MULTILINE).group(1)
    info = f"{PACKAGE}-{version}.dist-info"
    # The metadata of an earlier install here (another version, pip's spelling kuka-kdl aside) describes
    # files this install has replaced: it goes, so that importlib.metadata finds one version.
    for old in os.listdir(site):
        if re.fullmatch(rf"{PACKAGE}-[^-]+\.(dist|egg)-info", old) and old != info:
            shutil.rmtree(os.path.join(site, old))
    os.makedirs(os.path.join(site, info), exist_ok=True)
    contents = {"METADATA": metadata, "INSTALLER": installer + "\n", "top_level.txt": PACKAGE + "\n"}
    for name, text in contents.items():
        with open(os.path.join(site, info, name), "w", encoding="utf-8") as f:
            f.write(text)
    files = []
    for top in (PACKAGE, info):
        for dirpath, dirnames, filenames in os.walk(os.path.join(site, top)):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
            files += [os.path.relpath(os.path.join(dirpath, n), site) for n in sorted(filenames)]
    record = f"{info}/RECORD"
    lines = [_record_line(site, rel) for rel in files if rel != record] + [f"{record},,"]
    with open(os.path.join(site, record), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    for name in list(contents) + ["RECORD"]:
        print(os.path.join(site, info, name))


def main(argv):
    if len(argv) == 2 and argv[0] == "version":
        print(project_version(argv[1]))
    elif len(argv) == 3 and argv[0] == "metadata":
        with open(argv[2], "w", encoding="utf-8") as f:
            f.write(core_metadata(argv[1]))
    elif len(argv) == 2 and argv[0] == "site-dir":
        print(site_dir(argv[1]))
    elif len(argv) == 4 and argv[0] == "dist-info":
        write_dist_info(*argv[1:])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
