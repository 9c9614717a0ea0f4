#!/usr/bin/env python3
"""Writes tests/data/third_party/view/: a third-party arm with its real visual meshes, for kuka-kdl view.

For the page's mesh tests (tests/view/test_view_browser.py, tests/view/test_cli_view.cpp) this script writes

  fanuc_m10ia.urdf    our own plain URDF of the FANUC M-10iA: its links and joints (the kinematic numbers
                      held by tools/scripts/write_third_party_corpus.py, with their source), each of the
                      seven links with a <visual> (the package's mesh by package:// name, the package's
                      colour) and a <collision> naming the same mesh; no inertials.

It lies beside, not inside, the package folder fanuc_m10ia_support/, so its package://fanuc_m10ia_support/
names resolve only through --package-path or $ROS_PACKAGE_PATH (docs/view.md, "Meshes"). The meshes
(fanuc_m10ia_support/meshes/m10ia/visual/*.stl) are data copied byte for byte from the vendor package: this
script does not write them but checks their sha256 (and that README.md lists each one). With
--copy-meshes-from GIT_DIR it extracts them from a clone of the source repository at the recorded commit
(git must be installed), then checks them.

Standard library only; re-running it gives byte-identical files.
Usage: python3 tools/scripts/write_view_corpus.py [--out DIR] [--check] [--copy-meshes-from GIT_DIR]
"""
import collections
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the scripts
import corpus_files  # noqa: E402  (tools/scripts/corpus_files.py)

HERE = os.path.dirname(os.path.abspath(__file__))

Mesh = collections.namedtuple('Mesh', 'link colour sha256')

FANUC_REPO = 'ros-industrial/fanuc'
FANUC_COMMIT = '8fee5e30e535378758ace26dfdffb8ab0403e23c'
PACKAGE = 'fanuc_m10ia_support'
MESH_DIR = 'meshes/m10ia/visual/'  # in the package

# The colours of fanuc_resources/urdf/common_colours.xacro (at FANUC_COMMIT) that m10ia_macro.xacro gives
# its links: fanuc_gray40 (#666666), fanuc_yellow (RAL 1021), fanuc_black.
GRAY40 = ('fanuc_gray40', (0.4, 0.4, 0.4, 1.0))
YELLOW = ('fanuc_yellow', (0.96, 0.76, 0.13, 1.0))
BLACK = ('fanuc_black', (0.15, 0.15, 0.15, 1.0))

# Which visual mesh and colour each link of fanuc_m10ia_support/urdf/m10ia_macro.xacro has (every visual
# origin there the identity), and the sha256 of each mesh file at FANUC_COMMIT.
MESHES = [
    Mesh('base_link', GRAY40, '6ae3c49f2660c759c4686ffe9d6e91e0a81105d4f4fe87b92cc398b6360a847f'),
    Mesh('link_1', YELLOW, 'bcd525ce4f2c86e6bf03b82477eefcc599f347c4ab9014170f6e303c74ea60f4'),
    Mesh('link_2', YELLOW, '97aaab47f7ecc2e634c349b5adebc78f67a68f5884a2a82c51428a4552d454db'),
    Mesh('link_3', YELLOW, '1da17c51855c4c812ae24183207d8635d5c209858e64795e5da2147d9a26b891'),
    Mesh('link_4', YELLOW, '5990f5c090c0fdfc721f295f323bcb1a1ce446ba29e163ea8e35176741b27a9d'),
    Mesh('link_5', YELLOW, 'f1a312572be5060b524e5f5183e7fb7ca71c02a78fb9088bc58168aead1283e8'),
    Mesh('link_6', BLACK, 'a912fe390cee8dc606aa71c25d48b6711f7adfc0a998c3d353e55e752cfd87e1'),
]


def mesh_file(link):
    """The mesh's path in the corpus folder (and, after the package name, in the repository)."""
    return os.path.join(PACKAGE, MESH_DIR, link + '.stl')


def urdf_text():
    module, arm = corpus_files.third_party_arm('fanuc_m10ia')
    krepo, kpath, kcommit = arm['source']
    meshes = {m.link: m for m in MESHES}
    materials = sorted({m.colour for m in MESHES})
    out = ['<?xml version="1.0"?>',
           '<!-- Written by tools/scripts/write_view_corpus.py (kuka_kdl); do not edit, re-run the script.',
           f'     {arm["vendor"]} {arm["model"]}: links and joints (names, origins, axes, limits) as published in',
           f'     https://github.com/{krepo} path {kpath} commit {kcommit};',
           f'     each link with the visual mesh and colour that file gives it, by its package:// name (the',
           f'     meshes are in {PACKAGE}/ beside this file, see README.md), and a collision naming the same',
           '     mesh. No inertials. -->',
           f'<robot name="{arm["file"]}">']
    for name, rgba in materials:
        out.append(f'  <material name="{name}"><color rgba="{" ".join(module.num(v) for v in rgba)}"/></material>')
    for link in arm['links']:
        if link not in meshes:
            out.append(f'  <link name="{link}"/>')
            continue
        uri = f'package://{PACKAGE}/{MESH_DIR}{link}.stl'
        out += [f'  <link name="{link}">',
                '    <visual>',
                '      <origin xyz="0 0 0" rpy="0 0 0"/>',
                f'      <geometry><mesh filename="{uri}"/></geometry>',
                f'      <material name="{meshes[link].colour[0]}"/>',
                '    </visual>',
                '    <collision>',
                '      <origin xyz="0 0 0" rpy="0 0 0"/>',
                f'      <geometry><mesh filename="{uri}"/></geometry>',
                '    </collision>',
                '  </link>']
    out += module.joint_lines(arm['joints'])
    out.append('</robot>')
    return '\n'.join(out) + '\n'


def texts():
    """The files the script writes: path relative to --out -> text."""
    return {'fanuc_m10ia.urdf': urdf_text()}


def copy_meshes(out, git_dir):
    """Extracts the meshes from the git repository at git_dir at the recorded commit."""
    for m in MESHES:
        corpus_files.extract(git_dir, FANUC_COMMIT, mesh_file(m.link), os.path.join(out, mesh_file(m.link)))


def copied():
    """The copied meshes: (name in the corpus folder, sha256)."""
    return [(mesh_file(m.link), m.sha256) for m in MESHES]


def main():
    return corpus_files.run(__doc__.splitlines()[0], os.path.join(HERE, '..', '..', 'tests', 'data', 'third_party',
                                                                  'view'), texts, copied, copy_meshes)


if __name__ == '__main__':
    sys.exit(main())
