#!/usr/bin/env python3
"""Checks that every relative link and anchor in README.md and docs/*.md resolves (anchors as GitHub
makes them from headings). Usage: python3 tools/scripts/check_doc_links.py [REPO_ROOT]; exit 1 on a
broken link."""
import os, re, sys, glob
root = sys.argv[1] if len(sys.argv) > 1 else os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
def slugs(path):
    out, seen, fence = set(), {}, False
    for line in open(path, encoding='utf-8'):
        if line.startswith('```'): fence = not fence; continue
        if fence: continue
        m = re.match(r'^(#{1,6})\s+(.*?)\s*#*\s*$', line)
        if not m: continue
        text = re.sub(r'\[([^\]]*)\]\([^)]*\)', r'\1', m.group(2))
        s = text.strip().lower()
        s = ''.join(c for c in s if c.isalnum() or c in ' -_')
        s = s.replace(' ', '-')
        n = seen.get(s, 0); seen[s] = n + 1
        out.add(s if n == 0 else f'{s}-{n}')
    return out
bad = 0
files = [os.path.join(root, 'README.md')] + sorted(glob.glob(os.path.join(root, 'docs', '*.md')))
for f in files:
    fence = False
    for no, line in enumerate(open(f, encoding='utf-8'), 1):
        if line.startswith('```'): fence = not fence; continue
        if fence: continue
        line = re.sub(r'`[^`]*`', lambda m: m.group(0) if '](' not in m.group(0) else '', line)
        for target in re.findall(r'\]\(([^)\s]+)\)', line):
            if re.match(r'^[a-z]+://', target) or target.startswith('mailto:'): continue
            path, _, anchor = target.partition('#')
            dest = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
            if not os.path.exists(dest):
                print(f'{f}:{no}: missing file {target}'); bad += 1; continue
            if anchor:
                if not dest.endswith('.md'):
                    print(f'{f}:{no}: anchor on a non-markdown file {target}'); bad += 1
                elif anchor not in slugs(dest):
                    print(f'{f}:{no}: missing anchor {target}'); bad += 1
        for word in ('../shared/', '/work/'):  # files users never get
            if word in line: print(f'{f}:{no}: refers to {word}'); bad += 1
print(f'{len(files)} files, {bad} problems')
sys.exit(1 if bad else 0)
