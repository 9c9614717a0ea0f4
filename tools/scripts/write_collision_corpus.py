#!/usr/bin/env python3
"""Writes tests/data/third_party/collision/: a third-party arm with its collision meshes and its shipped ACM.

For the allowed-collision-matrix comparison (tests/collision/test_acm_third_party.cpp) this script writes,
per arm, into tests/data/third_party/collision/<arm>/:

  <arm>.urdf          our own plain URDF: the arm's links and joints (the kinematic numbers held by
                      tools/scripts/write_third_party_corpus.py, with their source), and on each link that
                      has one a <collision> with the vendor package's collision mesh, named relative to the
                      URDF (meshes/<link>.stl); no visuals, no inertials;
  srdf_disabled.csv   the pairs that the arm's ROS-Industrial MoveIt configuration disables in its SRDF
                      (link1,link2,reason), in the SRDF's order, transcribed below with their source.

The collision meshes themselves (meshes/*.stl) are data copied byte for byte from the vendor package; this
script does not write them but checks their sha256 (and that tests/data/third_party/collision/README.md
lists each one). With --copy-meshes-from GIT_DIR it extracts them from a clone of the source repository
at the recorded commit (git must be installed), then checks them.

Standard library only; re-running it gives byte-identical files.
Usage: python3 tools/scripts/write_collision_corpus.py [--out DIR] [--check] [--copy-meshes-from GIT_DIR]
"""
import collections
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the scripts
import corpus_files  # noqa: E402  (tools/scripts/corpus_files.py)

HERE = os.path.dirname(os.path.abspath(__file__))

Mesh = collections.namedtuple('Mesh', 'link path sha256')  # path: in the source repository
Pair = collections.namedtuple('Pair', 'link1 link2 reason')


FANUC_REPO = 'ros-industrial/fanuc'
FANUC_COMMIT = '8fee5e30e535378758ace26dfdffb8ab0403e23c'
M10IA_MESH_DIR = 'fanuc_m10ia_support/meshes/m10ia/collision/'

# Which collision mesh each link of fanuc_m10ia_support/urdf/m10ia_macro.xacro uses (every <collision> there
# has the identity origin), and the sha256 of each mesh file at FANUC_COMMIT.
COLLISION_ARMS = [
    dict(name='fanuc_m10ia', repository=FANUC_REPO, commit=FANUC_COMMIT,
         urdf_path='fanuc_m10ia_support/urdf/m10ia_macro.xacro',
         srdf_path='moveit_cfgs/fanuc_m10ia_moveit_config/config/fanuc_m10ia.srdf',
         meshes=[
             Mesh('base_link', M10IA_MESH_DIR + 'base_link.stl',
                  '6ae3c49f2660c759c4686ffe9d6e91e0a81105d4f4fe87b92cc398b6360a847f'),
             Mesh('link_1', M10IA_MESH_DIR + 'link_1.stl',
                  'bcd525ce4f2c86e6bf03b82477eefcc599f347c4ab9014170f6e303c74ea60f4'),
             Mesh('link_2', M10IA_MESH_DIR + 'link_2.stl',
                  '97aaab47f7ecc2e634c349b5adebc78f67a68f5884a2a82c51428a4552d454db'),
             Mesh('link_3', M10IA_MESH_DIR + 'link_3.stl',
                  '1da17c51855c4c812ae24183207d8635d5c209858e64795e5da2147d9a26b891'),
             Mesh('link_4', M10IA_MESH_DIR + 'link_4.stl',
                  '5990f5c090c0fdfc721f295f323bcb1a1ce446ba29e163ea8e35176741b27a9d'),
             Mesh('link_5', M10IA_MESH_DIR + 'link_5.stl',
                  'f1a312572be5060b524e5f5183e7fb7ca71c02a78fb9088bc58168aead1283e8'),
             Mesh('link_6', M10IA_MESH_DIR + 'link_6.stl',
                  'a912fe390cee8dc606aa71c25d48b6711f7adfc0a998c3d353e55e752cfd87e1'),
         ],
         # The <disable_collisions> of the SRDF, in its order.
         disabled=[
             Pair('base_link', 'link_1', 'Adjacent'),
             Pair('base_link', 'link_2', 'Never'),
             Pair('link_1', 'link_2', 'Adjacent'),
             Pair('link_1', 'link_3', 'Never'),
             Pair('link_2', 'link_3', 'Adjacent'),
             Pair('link_3', 'link_4', 'Adjacent'),
             Pair('link_3', 'link_5', 'Never'),
             Pair('link_3', 'link_6', 'Never'),
             Pair('link_4', 'link_5', 'Adjacent'),
             Pair('link_5', 'link_6', 'Adjacent'),
         ]),
]


def urdf_text(collision_arm):
    module, arm = corpus_files.third_party_arm(collision_arm['name'])
    krepo, kpath, kcommit = arm['source']
    meshes = {m.link: m for m in collision_arm['meshes']}
    out = ['<?xml version="1.0"?>',
           '<!-- Written by tools/scripts/write_collision_corpus.py (kuka_kdl); do not edit, re-run the script.',
           f'     {arm["vendor"]} {arm["model"]}: links and joints (names, origins, axes, limits) as published in',
           f'     https://github.com/{krepo} path {kpath} commit {kcommit};',
           '     each link with the collision mesh that file gives it (copied into meshes/, see ../README.md).',
           '     No visuals, no inertials. -->',
           f'<robot name="{arm["file"]}">']
    for link in arm['links']:
        if link not in meshes:
            out.append(f'  <link name="{link}"/>')
            continue
        out += [f'  <link name="{link}">',
                '    <collision>',
                '      <origin xyz="0 0 0" rpy="0 0 0"/>',
                f'      <geometry><mesh filename="meshes/{link}.stl"/></geometry>',
                '    </collision>',
                '  </link>']
    out += module.joint_lines(arm['joints'])
    out.append('</robot>')
    return '\n'.join(out) + '\n'


def disabled_text(collision_arm):
    rows = ['link1,link2,reason']
    for p in collision_arm['disabled']:
        assert p.reason in ('Adjacent', 'Default', 'Always', 'Never', 'User'), p
        rows.append(f'{p.link1},{p.link2},{p.reason}')
    return '\n'.join(rows) + '\n'


def texts():
    """The files the script writes: path relative to --out -> text."""
    files = {}
    for arm in COLLISION_ARMS:
        files[os.path.join(arm['name'], arm['name'] + '.urdf')] = urdf_text(arm)
        files[os.path.join(arm['name'], 'srdf_disabled.csv')] = disabled_text(arm)
    return files


def copy_meshes(out, git_dir):
    """Extracts each arm's collision meshes from the git repository at git_dir at the recorded commit."""
    for arm in COLLISION_ARMS:
        for m in arm['meshes']:
            corpus_files.extract(git_dir, arm['commit'], m.path, os.path.join(out, arm['name'], 'meshes', m.link + '.stl'))


def copied():
    """The copied meshes: (name in the corpus folder, sha256)."""
    return [(os.path.join(arm['name'], 'meshes', m.link + '.stl'), m.sha256)
            for arm in COLLISION_ARMS for m in arm['meshes']]


def main():
    return corpus_files.run(__doc__.splitlines()[0], os.path.join(HERE, '..', '..', 'tests', 'data', 'third_party',
                                                                  'collision'), texts, copied, copy_meshes)


if __name__ == '__main__':
    sys.exit(main())
