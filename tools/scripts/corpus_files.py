"""What the corpus writers share (write_collision_corpus.py, write_view_corpus.py): the third-party arms'
kinematic numbers, the files they write and check, the data files they copy from a vendor repository and
check by sha256, and their command line (--out, --check, --copy-meshes-from). Standard library only."""
import argparse
import hashlib
import importlib.util
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def third_party_arm(name):
    """(module, arm): the arm `name` of write_third_party_corpus.py, one transcription of the kinematic
    numbers."""
    spec = importlib.util.spec_from_file_location('write_third_party_corpus',
                                                  os.path.join(HERE, 'write_third_party_corpus.py'))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, next(arm for arm in module.ARMS if arm['file'] == name)


def extract(git_dir, commit, repo_path, dest):
    """Writes the file repo_path of the git repository git_dir at commit to dest (git must be installed)."""
    os.makedirs(os.path.dirname(dest), exist_ok=True)
    blob = subprocess.run(['git', '--git-dir', git_dir, 'show', f'{commit}:{repo_path}'], check=True,
                          stdout=subprocess.PIPE).stdout
    with open(dest, 'wb') as f:
        f.write(blob)


def copied_problems(out, copied):
    """The copied files (name relative to out, sha256) missing or not as recorded, and those out/README.md
    does not list."""
    problems = []
    try:
        with open(os.path.join(out, 'README.md'), encoding='utf-8') as f:
            readme = f.read()
    except FileNotFoundError:
        readme = ''
        problems.append('README.md is missing')
    for name, sha256 in copied:
        try:
            with open(os.path.join(out, name), 'rb') as f:
                digest = hashlib.sha256(f.read()).hexdigest()
        except FileNotFoundError:
            problems.append(f'{name} is missing')
            continue
        if digest != sha256:
            problems.append(f'{name} has sha256 {digest}, expected {sha256}')
        if sha256 not in readme:
            problems.append(f'README.md does not list the sha256 of {name}')
    return problems


def stale_files(out, files):
    """The names of files (name -> text) whose file in out is missing or holds another text."""
    stale = []
    for name, text in sorted(files.items()):
        try:
            with open(os.path.join(out, name), encoding='utf-8', newline='') as f:
                if f.read() != text:
                    stale.append(name)
        except FileNotFoundError:
            stale.append(name)
    return stale


def write_files(out, files):
    for name, text in sorted(files.items()):
        path = os.path.join(out, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w', encoding='utf-8', newline='\n') as f:
            f.write(text)


def run(description, default_out, texts, copied, copy):
    """The command line of a corpus writer: texts() -> {name: text} written to --out (or, with --check,
    compared with it), copied() -> [(name, sha256)] checked there, copy(out, git_dir) extracting those with
    --copy-meshes-from GIT_DIR first. Returns the exit code (1: a stale file or a copied file not as recorded)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument('--out', default=default_out)
    ap.add_argument('--check', action='store_true', help='compare with the files on disk, write nothing')
    ap.add_argument('--copy-meshes-from', metavar='GIT_DIR',
                    help='extract the meshes from this git repository (a clone of the source) first')
    args = ap.parse_args()
    files = texts()
    if args.check:
        problems = [f'stale: {name}' for name in stale_files(args.out, files)] + copied_problems(args.out, copied())
        for p in problems:
            print(p, file=sys.stderr)
        return 1 if problems else 0
    write_files(args.out, files)
    if args.copy_meshes_from:
        copy(args.out, args.copy_meshes_from)
    problems = copied_problems(args.out, copied())
    for p in problems:
        print(p, file=sys.stderr)
    print(f'wrote {len(files)} file(s) to {os.path.normpath(args.out)}')
    return 1 if problems else 0
