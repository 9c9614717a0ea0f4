#!/usr/bin/env python3
"""Writes tests/data/third_party/: kinematics-only URDFs of published third-party arms, and their manifest.

The numbers below are the kinematic facts the vendors' ROS packages publish (joint origins xyz/rpy, axes,
limits lower/upper/velocity/effort; the OPW parameters where a package publishes them), transcribed with the
repository, path and commit of each source. No file of those packages is copied: this script writes its
own plain URDF per arm (links and joints as published, no meshes, no inertials), plus

  manifest.csv     one row per arm: the file, the vendor, whether it is OPW-class, the chain ends, the
                   sources, and the published OPW parameters in opw_kinematics' own convention
                   (θ_opw = sign·q − offset, zero pose upright), empty where nothing is published;
  dh_parameters.csv  published Denavit-Hartenberg parameters where a vendor publishes them (UR5), a
                   second description of the chain for the test;
  fk_expected.csv  tip poses (base → tip, position m and rotation matrix row-major) at a few joint vectors,
                   composed here from the same numbers by plain 4×4 products (URDF: T = Trans(xyz)·
                   Rz(yaw)·Ry(pitch)·Rx(roll)·Rot(axis, q) per joint), independently of urdfdom and KDL,
                   so that the C++ test catches a slip in the writer or in the loader.

Standard library only; re-running it gives byte-identical files.
Usage: python3 tools/scripts/write_third_party_corpus.py [--out DIR] [--check]
"""
import argparse
import collections
import math
import os
import random
import sys

D = math.radians
PI = math.pi

J = collections.namedtuple('J', 'name type parent child xyz rpy axis limit')  # limit: lower upper velocity effort
Opw = collections.namedtuple('Opw', 'params offsets signs')


def Arm(file, vendor, model, source, opw, links, joints, base='base_link', tip='tool0', expect_property='', note='',
        dh=None):
    return dict(file=file, vendor=vendor, model=model, source=source, opw=opw, links=links, joints=joints,
                base=base, tip=tip, expect_property=expect_property, note=note, dh=dh)


# Published standard Denavit-Hartenberg parameters of an arm, a second description of its chain
# (base -> tip): rows (a m, alpha rad, d m, theta offset rad), T_i = Rz(theta + q)·Tz(d)·Tx(a)·Rx(alpha).
Dh = collections.namedtuple('Dh', 'base tip rows source note')


# The OPW parameters that opw_kinematics itself publishes for ABB arms (the ROS-Industrial ABB packages
# publish none). Its header marks the IRB 2600 and IRB 4600 offsets as a guess; the geometry is the
# vendor's.
OPWK_COMMIT = '8a32bda8197c50bd0d60dfe1d12ecb4c13111b72'
OPW_EXAMPLES = {
    'makeIrb2400_10': Opw(dict(a1=0.100, a2=-0.135, b=0.000, c1=0.615, c2=0.705, c3=0.755, c4=0.085),
                          offsets=(0, 0, -PI / 2.0, 0, 0, 0), signs=(1, 1, 1, 1, 1, 1)),
    'makeIrb2600_12_165': Opw(dict(a1=0.150, a2=-0.115, b=0.000, c1=0.445, c2=0.700, c3=0.795, c4=0.085),
                              offsets=(0, 0, -PI / 2.0, 0, 0, 0), signs=(1, 1, 1, 1, 1, 1)),
    'makeIrb4600_60_205': Opw(dict(a1=0.175, a2=-0.175, b=0.000, c1=0.495, c2=0.9, c3=0.96, c4=0.135),
                              offsets=(0, 0, -PI / 2.0, 0, 0, 0), signs=(1, 1, 1, 1, 1, 1)),
}

ARMS = [
    Arm('kuka_kr10r1420', 'KUKA', 'KR 10 R1420',
        source=('ros-industrial/kuka_experimental', 'kuka_kr10_support/urdf/kr10r1420_macro.xacro', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531'),
        opw=('ros-industrial/kuka_experimental', 'kuka_kr10_support/config/opw_parameters_kr10r1420.yaml', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531',
             Opw(dict(a1=0.150, a2=-0.020, b=0.0, c1=0.450, c2=0.610, c3=0.660, c4=0.080),
                 offsets=(0.0, D(-90.0), 0.0, 0.0, 0.0, 0.0), signs=(-1, 1, 1, -1, 1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'flange', 'base', 'tool0'],
        joints=[
            J('joint_a1', 'revolute', 'base_link', 'link_1', (0, 0, 0.450), (0, 0, 0), (0, 0, -1), (D(-170), D(170), D(220), 0)),
            J('joint_a2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (D(-185), D(65), D(210), 0)),
            J('joint_a3', 'revolute', 'link_2', 'link_3', (0.610, 0, 0), (0, 0, 0), (0, 1, 0), (D(-137), D(163), D(270), 0)),
            J('joint_a4', 'revolute', 'link_3', 'link_4', (0, 0, 0.02), (0, 0, 0), (-1, 0, 0), (D(-185), D(185), D(381), 0)),
            J('joint_a5', 'revolute', 'link_4', 'link_5', (0.660, 0, 0), (0, 0, 0), (0, 1, 0), (D(-120), D(120), D(311), 0)),
            J('joint_a6', 'revolute', 'link_5', 'link_6', (0.080, 0, 0), (0, 0, 0), (-1, 0, 0), (D(-350), D(350), D(492), 0)),
            J('joint_a6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    Arm('kuka_kr150r3100_2', 'KUKA', 'KR 150 R3100-2',
        source=('ros-industrial/kuka_experimental', 'kuka_kr150_support/urdf/kr150r3100_2_macro.xacro', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531'),
        opw=('ros-industrial/kuka_experimental', 'kuka_kr150_support/config/opw_parameters_kr150r3100_2.yaml', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531',
             Opw(dict(a1=0.33, a2=-0.115, b=0.0, c1=0.645, c2=1.35, c3=1.42, c4=0.215),
                 offsets=(0.0, D(-90.0), 0.0, 0.0, 0.0, 0.0), signs=(-1, 1, 1, -1, 1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_a1', 'revolute', 'base_link', 'link_1', (0, 0, 0.645), (0, 0, 0), (0, 0, -1), (D(-185), D(185), D(105), 0)),
            J('joint_a2', 'revolute', 'link_1', 'link_2', (0.33, 0, 0), (0, 0, 0), (0, 1, 0), (D(-140), D(-5), D(107), 0)),
            J('joint_a3', 'revolute', 'link_2', 'link_3', (1.350, 0, 0), (0, 0, 0), (0, 1, 0), (D(-120), D(168), D(114), 0)),
            J('joint_a4', 'revolute', 'link_3', 'link_4', (1.420, 0, 0.115), (0, 0, 0), (-1, 0, 0), (D(-350), D(350), D(190), 0)),
            J('joint_a5', 'revolute', 'link_4', 'link_5', (0, 0, 0), (0, 0, 0), (0, 1, 0), (D(-125), D(125), D(180), 0)),
            J('joint_a6', 'revolute', 'link_5', 'link_6', (0.215, 0, 0), (0, 0, 0), (-1, 0, 0), (D(-350), D(350), D(260), 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    Arm('kuka_kr5_arc', 'KUKA', 'KR 5 arc',
        source=('ros-industrial/kuka_experimental', 'kuka_kr5_support/urdf/kr5_arc_macro.xacro', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531'),
        opw=('ros-industrial/kuka_experimental', 'kuka_kr5_support/config/opw_kinematics_kr5.yaml', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531',
             Opw(dict(a1=0.180, a2=-0.120, b=0.000, c1=0.400, c2=0.600, c3=0.620, c4=0.115),
                 offsets=(0.0, -1.57079632679, 0, 0, 0, 0), signs=(-1, 1, 1, -1, 1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'flange', 'base', 'tool0'],
        joints=[
            J('joint_a1', 'revolute', 'base_link', 'link_1', (0, 0, 0.4), (D(180), 0, 0), (0, 0, 1), (D(-155), D(155), D(154), 0)),
            J('joint_a2', 'revolute', 'link_1', 'link_2', (0.18, 0, 0), (D(90), 0, 0), (0, 0, 1), (D(-180), D(65), D(154), 0)),
            J('joint_a3', 'revolute', 'link_2', 'link_3', (0.6, 0, 0), (0, 0, 0), (0, 0, 1), (D(-15), D(158), D(228), 0)),
            J('joint_a4', 'revolute', 'link_3', 'link_4', (0, -0.12, 0), (0, -D(90), 0), (0, 0, 1), (D(-350), D(350), D(343), 0)),
            J('joint_a5', 'revolute', 'link_4', 'link_5', (0, 0, -0.62), (0, D(90), 0), (0, 0, 1), (D(-130), D(130), D(384), 0)),
            J('joint_a6', 'revolute', 'link_5', 'link_6', (0, 0, 0), (0, -D(90), 0), (0, 0, 1), (D(-350), D(350), D(721), 0)),
            J('joint_a6-flange', 'fixed', 'link_6', 'flange', (0, 0, -0.115), (0, D(90), -D(90)), None, None),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    Arm('kuka_kr6r700sixx', 'KUKA', 'KR 6 R700 sixx',
        source=('ros-industrial/kuka_experimental', 'kuka_kr6_support/urdf/kr6r700sixx_macro.xacro', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531'),
        opw=('ros-industrial/kuka_experimental', 'kuka_kr6_support/config/opw_kinematics_kr6r700sixx.yaml', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531',
             Opw(dict(a1=0.025, a2=-0.035, b=0.000, c1=0.400, c2=0.315, c3=0.365, c4=0.080),
                 offsets=(0.0, -1.57079632679, 0, 0, 0, 0), signs=(-1, 1, 1, -1, 1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'flange', 'base', 'tool0'],
        joints=[
            J('joint_a1', 'revolute', 'base_link', 'link_1', (0, 0, 0.4), (0, 0, 0), (0, 0, -1), (D(-170), D(170), D(360), 0)),
            J('joint_a2', 'revolute', 'link_1', 'link_2', (0.025, 0, 0), (0, 0, 0), (0, 1, 0), (D(-190), D(45), D(300), 0)),
            J('joint_a3', 'revolute', 'link_2', 'link_3', (0.315, 0, 0), (0, 0, 0), (0, 1, 0), (D(-120), D(156), D(360), 0)),
            J('joint_a4', 'revolute', 'link_3', 'link_4', (0, 0, 0.035), (0, 0, 0), (-1, 0, 0), (D(-185), D(185), D(381), 0)),
            J('joint_a5', 'revolute', 'link_4', 'link_5', (0.365, 0, 0), (0, 0, 0), (0, 1, 0), (D(-120), D(120), D(388), 0)),
            J('joint_a6', 'revolute', 'link_5', 'link_6', (0.080, 0, 0), (0, 0, 0), (-1, 0, 0), (D(-350), D(350), D(615), 0)),
            J('joint_a6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    Arm('kuka_kr6r900_2', 'KUKA', 'KR 6 R900-2',
        source=('ros-industrial/kuka_experimental', 'kuka_kr6_support/urdf/kr6r900_2_macro.xacro', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531'),
        opw=('ros-industrial/kuka_experimental', 'kuka_kr6_support/config/opw_parameters_kr6r900_2.yaml', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531',
             Opw(dict(a1=0.025, a2=-0.025, b=0.000, c1=0.400, c2=0.455, c3=0.420, c4=0.090),
                 offsets=(0.0, D(-90.0), 0.0, 0.0, 0.0, 0.0), signs=(-1, 1, 1, -1, 1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_a1', 'revolute', 'base_link', 'link_1', (0, 0, 0.400), (0, 0, 0), (0, 0, -1), (D(-170), D(170), D(360), 0)),
            J('joint_a2', 'revolute', 'link_1', 'link_2', (0.025, 0, 0), (0, 0, 0), (0, 1, 0), (D(-190), D(45), D(300), 0)),
            J('joint_a3', 'revolute', 'link_2', 'link_3', (0.455, 0, 0), (0, 0, 0), (0, 1, 0), (D(-120), D(156), D(360), 0)),
            J('joint_a4', 'revolute', 'link_3', 'link_4', (0, 0, 0.025), (0, 0, 0), (-1, 0, 0), (D(-185), D(185), D(450), 0)),
            J('joint_a5', 'revolute', 'link_4', 'link_5', (0.420, 0, 0), (0, 0, 0), (0, 1, 0), (D(-120), D(120), D(450), 0)),
            J('joint_a6', 'revolute', 'link_5', 'link_6', (0.090, 0, 0), (0, 0, 0), (-1, 0, 0), (D(-350), D(350), D(540), 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    Arm('fanuc_lrmate200ib', 'FANUC', 'LR Mate 200iB',
        source=('ros-industrial/fanuc', 'fanuc_lrmate200ib_support/urdf/lrmate200ib_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_lrmate200ib_support/config/opw_parameters_lrmate200ib.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.075, b=0.0, c1=0.35, c2=0.25, c3=0.290, c4=0.08),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.350), (0, 0, 0), (0, 0, 1), (-2.7925, 2.7925, 3.1415, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-0.5759, 2.6529, 3.1415, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.250), (0, 0, 0), (0, -1, 0), (-2.6145, 2.8797, 3.9269, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.075), (0, 0, 0), (-1, 0, 0), (-3.3161, 3.3161, 6.9813, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.290, 0, 0), (0, 0, 0), (0, -1, 0), (-2.0943, 2.0943, 5.7595, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.080, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.2831, 6.2831, 8.3775, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.350), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_lrmate200ib3l', 'FANUC', 'LR Mate 200iB/3L',
        source=('ros-industrial/fanuc', 'fanuc_lrmate200ib_support/urdf/lrmate200ib3l_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_lrmate200ib_support/config/opw_parameters_lrmate200ib3l.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.0750, b=0.0, c1=0.35, c2=0.25, c3=0.450, c4=0.080),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.350), (0, 0, 0), (0, 0, 1), (-2.7925, 2.7925, 2.4434, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-0.5759, 2.6529, 2.6179, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.250), (0, 0, 0), (0, -1, 0), (-2.1816, 2.8797, 2.7925, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.075), (0, 0, 0), (-1, 0, 0), (-3.3161, 3.3161, 6.9813, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.450, 0, 0), (0, 0, 0), (0, -1, 0), (-2.0943, 2.0943, 5.7595, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.080, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.2831, 6.2831, 8.3775, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.350), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_lrmate200ic', 'FANUC', 'LR Mate 200iC',
        source=('ros-industrial/fanuc', 'fanuc_lrmate200ic_support/urdf/lrmate200ic_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_lrmate200ic_support/config/opw_parameters_lrmate200ic.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.075, a2=-0.075, b=0.0, c1=0.33, c2=0.3, c3=0.32, c4=0.08),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.330), (0, 0, 0), (0, 0, 1), (-2.9671, 2.9671, 6.1087, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.075, 0, 0), (0, 0, 0), (0, 1, 0), (-1.0472, 2.4435, 6.1087, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.300), (0, 0, 0), (0, -1, 0), (-2.4784, 4.0143, 6.9813, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.075), (0, 0, 0), (-1, 0, 0), (-3.3161, 3.3161, 7.8540, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.320, 0, 0), (0, 0, 0), (0, -1, 0), (-2.0944, 2.0944, 7.8540, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.080, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.2832, 6.2832, 12.5664, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.330), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_lrmate200ic5l', 'FANUC', 'LR Mate 200iC/5L',
        source=('ros-industrial/fanuc', 'fanuc_lrmate200ic_support/urdf/lrmate200ic5l_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_lrmate200ic_support/config/opw_parameters_lrmate200ic5l.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.075, a2=-0.075, b=0.0, c1=0.33, c2=0.40, c3=0.41, c4=0.08),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.330), (0, 0, 0), (0, 0, 1), (-2.9671, 2.9671, 4.7124, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.075, 0, 0), (0, 0, 0), (0, 1, 0), (-1.5708, 2.4435, 4.7124, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.400), (0, 0, 0), (0, -1, 0), (-2.5831, 4.0143, 4.7124, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.075), (0, 0, 0), (-1, 0, 0), (-3.3161, 3.3161, 7.8540, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.410, 0, 0), (0, 0, 0), (0, -1, 0), (-2.0944, 2.0944, 7.8540, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.080, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.2832, 6.2832, 12.5664, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.330), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m10ia', 'FANUC', 'M-10iA',
        source=('ros-industrial/fanuc', 'fanuc_m10ia_support/urdf/m10ia_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m10ia_support/config/opw_parameters_m10ia.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.20, b=0.0, c1=0.45, c2=0.60, c3=0.64, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.450), (0, 0, 0), (0, 0, 1), (-3.14, 3.14, 3.67, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-1.57, 2.79, 3.32, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.600), (0, 0, 0), (0, -1, 0), (-3.14, 4.61, 3.67, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.200), (0, 0, 0), (-1, 0, 0), (-3.31, 3.31, 6.98, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.640, 0, 0), (0, 0, 0), (0, -1, 0), (-3.31, 3.31, 6.98, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.28, 6.28, 10.47, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.450), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m10ia7l', 'FANUC', 'M-10iA/7L',
        source=('ros-industrial/fanuc', 'fanuc_m10ia_support/urdf/m10ia7l_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m10ia_support/config/opw_parameters_m10ia7l.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.20, b=0.0, c1=0.45, c2=0.60, c3=0.86, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.450), (0, 0, 0), (0, 0, 1), (-2.967, 2.967, 4.01, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-1.57, 2.79, 3.93, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.600), (0, 0, 0), (0, -1, 0), (-3.14, 4.66, 4.01, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.200), (0, 0, 0), (-1, 0, 0), (-3.31, 3.31, 7.50, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.860, 0, 0), (0, 0, 0), (0, -1, 0), (-3.31, 3.31, 7.50, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.28, 6.28, 11.00, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.450), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m16ib20', 'FANUC', 'M-16iB/20',
        source=('ros-industrial/fanuc', 'fanuc_m16ib_support/urdf/m16ib20_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m16ib_support/config/opw_parameters_m16ib20.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.10, b=0.0, c1=0.525, c2=0.77, c3=0.74, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.525), (0, 0, 0), (0, 0, 1), (-2.9671, 2.9671, 2.8798, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-1.5708, 2.7925, 2.8798, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.770), (0, 0, 0), (0, -1, 0), (-2.9671, 5.0615, 3.0543, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.100), (0, 0, 0), (-1, 0, 0), (-3.4907, 3.4907, 6.1087, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.740, 0, 0), (0, 0, 0), (0, -1, 0), (-2.4435, 2.4435, 5.9341, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (-7.8540, 7.8540, 9.0757, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.525), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m20ia', 'FANUC', 'M-20iA',
        source=('ros-industrial/fanuc', 'fanuc_m20ia_support/urdf/m20ia_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m20ia_support/config/opw_parameters_m20ia.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.25, b=0.0, c1=0.525, c2=0.79, c3=0.835, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.525), (0, 0, 0), (0, 0, 1), (-2.967060, 2.967060, 3.403392, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-1.745329, 2.792527, 3.054326, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.790), (0, 0, 0), (0, -1, 0), (-3.228859, 4.766843, 3.141593, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.250), (0, 0, 0), (-1, 0, 0), (-3.490658, 3.490658, 6.283185, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.835, 0, 0), (0, 0, 0), (0, -1, 0), (-2.443461, 2.443461, 6.283185, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (-4.712389, 4.712389, 9.599311, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.525), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m20ia10l', 'FANUC', 'M-20iA/10L',
        source=('ros-industrial/fanuc', 'fanuc_m20ia_support/urdf/m20ia10l_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m20ia_support/config/opw_parameters_m20ia10l.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.25, b=0.0, c1=0.525, c2=0.79, c3=1.04, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.525), (0, 0, 0), (0, 0, 1), (-3.228859, 3.228859, 3.403392, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-1.745329, 2.792527, 3.054326, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.790), (0, 0, 0), (0, -1, 0), (-3.228859, 4.810826, 3.141593, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.250), (0, 0, 0), (-1, 0, 0), (-3.490658, 3.490658, 6.981317, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (1.040, 0, 0), (0, 0, 0), (0, -1, 0), (-2.443461, 2.443461, 6.981317, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (-4.712389, 4.712389, 10.471980, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.525), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m20ib25', 'FANUC', 'M-20iB/25',
        source=('ros-industrial/fanuc', 'fanuc_m20ib_support/urdf/m20ib25_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m20ib_support/config/opw_parameters_m20ib25.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.075, a2=-0.12, b=0.0, c1=0.65, c2=0.905, c3=0.865, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.650), (0, 0, 0), (0, 0, 1), (D(-180), D(180), D(205), 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.075, 0, 0), (0, 0, 0), (0, 1, 0), (D(-100), D(140), D(205), 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.905), (0, 0, 0), (0, -1, 0), (D(-149), D(320), D(260), 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.120), (0, 0, 0), (-1, 0, 0), (D(-200), D(200), D(415), 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.865, 0, 0), (0, 0, 0), (0, -1, 0), (D(-145), D(145), D(415), 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (D(-270), D(270), D(880), 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.650), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('fanuc_m6ib', 'FANUC', 'M-6iB',
        source=('ros-industrial/fanuc', 'fanuc_m6ib_support/urdf/m6ib_macro.xacro', '8fee5e30e535378758ace26dfdffb8ab0403e23c'),
        opw=('ros-industrial/fanuc', 'fanuc_m6ib_support/config/opw_parameters_m6ib.yaml', '8fee5e30e535378758ace26dfdffb8ab0403e23c',
             Opw(dict(a1=0.15, a2=-0.10, b=0.0, c1=0.45, c2=0.600, c3=0.615, c4=0.10),
                 offsets=(0.0, 0.0, D(-90.0), 0.0, 0.0, D(180.0)), signs=(1, 1, -1, -1, -1, -1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.450), (0, 0, 0), (0, 0, 1), (-2.9670, 2.9670, 2.6179, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.150, 0, 0), (0, 0, 0), (0, 1, 0), (-1.5707, 2.7925, 2.7925, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.600), (0, 0, 0), (0, -1, 0), (-2.9670, 2.9670, 2.9670, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.100), (0, 0, 0), (-1, 0, 0), (-3.3161, 3.3161, 6.9813, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.615, 0, 0), (0, 0, 0), (0, -1, 0), (-2.4434, 2.4434, 6.9813, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.100, 0, 0), (0, 0, 0), (-1, 0, 0), (-6.2831, 6.2831, 9.0757, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.450), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI, -PI/2.0, 0), None, None),
        ],
    ),
    Arm('staubli_tx2_60', 'Staubli', 'TX2-60',
        source=('ros-industrial/staubli_experimental', 'staubli_tx2_60_support/urdf/tx2_60_macro.xacro', '256a71acea2161b64e12af1a6b925a7f26695007'),
        opw=('ros-industrial/staubli_experimental', 'staubli_tx2_60_support/config/opw_parameters_tx2_60.yaml', '256a71acea2161b64e12af1a6b925a7f26695007',
             Opw(dict(a1=0.0, a2=0.0, b=0.02, c1=0.375, c2=0.29, c3=0.31, c4=0.07),
                 offsets=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), signs=(1, 1, 1, 1, 1, 1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.375), (0, 0, 0), (0, 0, 1), (D(-180), D(180), D(435), 126.0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0, 0, 0), (0, 0, 0), (0, 1, 0), (D(-127.5), D(127.5), D(385), 47.0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0.02, 0.29), (0, 0, 0), (0, 1, 0), (D(-152.5), D(152.5), D(500), 32.0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0), (0, 0, 0), (0, 0, 1), (D(-270.0), D(270.0), D(995), 7.0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0, 0, 0.31), (0, 0, 0), (0, 1, 0), (D(-121.0), D(132.5), D(1065), 8.0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0, 0, 0.07), (0, 0, 0), (0, 0, 1), (D(-270.0), D(270.0), D(1445), 2.0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.375), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, D(-90.0), 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90.0), 0), None, None),
        ],
    ),
    Arm('staubli_tx2_60l', 'Staubli', 'TX2-60L',
        source=('ros-industrial/staubli_experimental', 'staubli_tx2_60_support/urdf/tx2_60l_macro.xacro', '256a71acea2161b64e12af1a6b925a7f26695007'),
        opw=('ros-industrial/staubli_experimental', 'staubli_tx2_60_support/config/opw_parameters_tx2_60l.yaml', '256a71acea2161b64e12af1a6b925a7f26695007',
             Opw(dict(a1=0.0, a2=0.0, b=0.02, c1=0.375, c2=0.40, c3=0.45, c4=0.07),
                 offsets=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), signs=(1, 1, 1, 1, 1, 1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.375), (0, 0, 0), (0, 0, 1), (D(-180), D(180), D(435), 126.0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0, 0, 0), (0, 0, 0), (0, 1, 0), (D(-127.5), D(127.5), D(385), 47.0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0.02, 0.40), (0, 0, 0), (0, 1, 0), (D(-152.5), D(152.5), D(500), 32.0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0), (0, 0, 0), (0, 0, 1), (D(-270.0), D(270.0), D(995), 7.0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0, 0, 0.45), (0, 0, 0), (0, 1, 0), (D(-121.0), D(132.5), D(1065), 8.0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0, 0, 0.07), (0, 0, 0), (0, 0, 1), (D(-270.0), D(270.0), D(1445), 2.0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.375), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, D(-90.0), 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90.0), 0), None, None),
        ],
    ),
    Arm('staubli_tx2_90', 'Staubli', 'TX2-90',
        source=('ros-industrial/staubli_experimental', 'staubli_tx2_90_support/urdf/tx2_90_macro.xacro', '256a71acea2161b64e12af1a6b925a7f26695007'),
        opw=('ros-industrial/staubli_experimental', 'staubli_tx2_90_support/config/opw_parameters_tx2_90.yaml', '256a71acea2161b64e12af1a6b925a7f26695007',
             Opw(dict(a1=0.05, a2=0.0, b=0.050, c1=0.478, c2=0.425, c3=0.425, c4=0.100),
                 offsets=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), signs=(1, 1, 1, 1, 1, 1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.478), (0, 0, 0), (0, 0, 1), (D(-180), D(180), D(265), 318.0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.050, 0, 0), (0, 0, 0), (0, 1, 0), (D(-130), D(147.5), D(210), 166.0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0.05, 0.425), (0, 0, 0), (0, 1, 0), (D(-145), D(145), D(315), 76.0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0), (0, 0, 0), (0, 0, 1), (D(-270), D(270), D(450), 34.0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0, 0, 0.425), (0, 0, 0), (0, 1, 0), (D(-115), D(140), D(370), 29.0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0, 0, 0.100), (0, 0, 0), (0, 0, 1), (D(-270), D(270), D(630), 11.0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.478), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, D(-90.0), 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90.0), 0), None, None),
        ],
    ),
    Arm('staubli_tx2_90l', 'Staubli', 'TX2-90L',
        source=('ros-industrial/staubli_experimental', 'staubli_tx2_90_support/urdf/tx2_90l_macro.xacro', '256a71acea2161b64e12af1a6b925a7f26695007'),
        opw=('ros-industrial/staubli_experimental', 'staubli_tx2_90_support/config/opw_parameters_tx2_90l.yaml', '256a71acea2161b64e12af1a6b925a7f26695007',
             Opw(dict(a1=0.05, a2=0.0, b=0.050, c1=0.478, c2=0.500, c3=0.550, c4=0.100),
                 offsets=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), signs=(1, 1, 1, 1, 1, 1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.478), (0, 0, 0), (0, 0, 1), (D(-180), D(180), D(225), 318.0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.050, 0, 0), (0, 0, 0), (0, 1, 0), (D(-130), D(147.5), D(180), 130.0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0.05, 0.500), (0, 0, 0), (0, 1, 0), (D(-145), D(145), D(270), 65.0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0), (0, 0, 0), (0, 0, 1), (D(-270), D(270), D(450), 34.0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0, 0, 0.550), (0, 0, 0), (0, 1, 0), (D(-115), D(140), D(370), 29.0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0, 0, 0.100), (0, 0, 0), (0, 0, 1), (D(-270), D(270), D(630), 11.0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.478), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, D(-90.0), 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90.0), 0), None, None),
        ],
    ),
    Arm('staubli_tx2_90xl', 'Staubli', 'TX2-90XL',
        source=('ros-industrial/staubli_experimental', 'staubli_tx2_90_support/urdf/tx2_90xl_macro.xacro', '256a71acea2161b64e12af1a6b925a7f26695007'),
        opw=('ros-industrial/staubli_experimental', 'staubli_tx2_90_support/config/opw_parameters_tx2_90xl.yaml', '256a71acea2161b64e12af1a6b925a7f26695007',
             Opw(dict(a1=0.05, a2=0.0, b=0.050, c1=0.478, c2=0.650, c3=0.650, c4=0.100),
                 offsets=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), signs=(1, 1, 1, 1, 1, 1))),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.478), (0, 0, 0), (0, 0, 1), (D(-180), D(180), D(200), 318.0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.050, 0, 0), (0, 0, 0), (0, 1, 0), (D(-130), D(147.5), D(170), 90.0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0.05, 0.650), (0, 0, 0), (0, 1, 0), (D(-145), D(145), D(240), 53.0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0), (0, 0, 0), (0, 0, 1), (D(-270), D(270), D(420), 34.0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0, 0, 0.650), (0, 0, 0), (0, 1, 0), (D(-115), D(140), D(360), 29.0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0, 0, 0.100), (0, 0, 0), (0, 0, 1), (D(-270), D(270), D(630), 11.0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0.478), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, D(-90.0), 0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90.0), 0), None, None),
        ],
    ),
    Arm('abb_irb2400', 'ABB', 'IRB 2400',
        source=('ros-industrial/abb', 'abb_irb2400_support/urdf/irb2400_macro.xacro', '77db19bdb098f50d9569d1cab03ee657627e934e'),
        opw=('Jmeyer1292/opw_kinematics', 'include/opw_kinematics/opw_parameters_examples.h::makeIrb2400_10', OPWK_COMMIT, OPW_EXAMPLES['makeIrb2400_10']),
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'tool0', 'base'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0), (0, 0, 0), (0, 0, 1), (-3.1416, 3.1416, 2.618, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.1, 0, 0.615), (0, 0, 0), (0, 1, 0), (-1.7453, 1.9199, 2.618, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.705), (0, 0, 0), (0, 1, 0), (-1.0472, 1.1345, 2.618, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0.258, 0, 0.135), (0, 0, 0), (1, 0, 0), (-3.49, 3.49, 6.2832, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.497, 0, 0), (0, 0, 0), (0, 1, 0), (-2.0944, 2.0944, 6.2832, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.085, 0, 0), (0, 0, 0), (1, 0, 0), (-6.9813, 6.9813, 7.854, 0)),
            J('joint_6-tool0', 'fixed', 'link_6', 'tool0', (0, 0, 0), (0, 1.57079632679, 0), None, None),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
        ],
    ),
    Arm('abb_irb2600_12_165', 'ABB', 'IRB 2600-12/1.65',
        source=('ros-industrial/abb_experimental', 'abb_irb2600_support/urdf/irb2600_12_165_macro.xacro', '20b9cf86ad274e4f98540b9c9efe59f94245d2d1'),
        opw=('Jmeyer1292/opw_kinematics', 'include/opw_kinematics/opw_parameters_examples.h::makeIrb2600_12_165', OPWK_COMMIT, OPW_EXAMPLES['makeIrb2600_12_165']),
        note='opw_kinematics marks these offsets as a guess',
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.445), (0, 0, 0), (0, 0, 1), (-3.14159, 3.14159, 3.054, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.15, 0, 0.0), (0, 0, 0), (0, 1, 0), (-2.705, 1.658, 3.054, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.7), (0, 0, 0), (0, 1, 0), (-2.705, 1.309, 3.054, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.115), (0, 0, 0), (1, 0, 0), (-6.981, 6.981, 6.283, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.795, 0, 0), (0, 0, 0), (0, 1, 0), (-2.094, 2.094, 6.283, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.085, 0, 0), (0, 0, 0), (1, 0, 0), (-6.981, 6.981, 8.727, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    Arm('abb_irb4600_60_205', 'ABB', 'IRB 4600-60/2.05',
        source=('ros-industrial/abb_experimental', 'abb_irb4600_support/urdf/irb4600_60_205_macro.xacro', '20b9cf86ad274e4f98540b9c9efe59f94245d2d1'),
        opw=('Jmeyer1292/opw_kinematics', 'include/opw_kinematics/opw_parameters_examples.h::makeIrb4600_60_205', OPWK_COMMIT, OPW_EXAMPLES['makeIrb4600_60_205']),
        note='opw_kinematics marks these offsets as a guess',
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'base', 'flange', 'tool0'],
        joints=[
            J('joint_1', 'revolute', 'base_link', 'link_1', (0, 0, 0.495), (0, 0, 0), (0, 0, 1), (-3.141, 3.141, 3.054, 0)),
            J('joint_2', 'revolute', 'link_1', 'link_2', (0.175, 0, 0), (0, 0, 0), (0, 1, 0), (-1.570, 2.617, 3.054, 0)),
            J('joint_3', 'revolute', 'link_2', 'link_3', (0, 0, 0.9), (0, 0, 0), (0, 1, 0), (-3.141, 1.308, 3.054, 0)),
            J('joint_4', 'revolute', 'link_3', 'link_4', (0, 0, 0.175), (0, 0, 0), (1, 0, 0), (-6.981, 6.981, 4.363, 0)),
            J('joint_5', 'revolute', 'link_4', 'link_5', (0.960, 0, 0), (0, 0, 0), (0, 1, 0), (-2.181, 2.094, 4.363, 0)),
            J('joint_6', 'revolute', 'link_5', 'link_6', (0.135, 0, 0), (0, 0, 0), (1, 0, 0), (-6.981, 6.981, 6.283, 0)),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
            J('joint_6-flange', 'fixed', 'link_6', 'flange', (0, 0, 0), (0, 0, 0), None, None),
            J('link_6-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (0, D(90), 0), None, None),
        ],
    ),
    # A 7-axis arm: not OPW-class.
    Arm('kuka_lbr_iiwa_14_r820', 'KUKA', 'LBR iiwa 14 R820',
        source=('ros-industrial/kuka_experimental', 'kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820_macro.xacro', 'e78bbd15edb2b39c9053ff3b963ef2947e10a531'),
        opw=None, expect_property='six_revolute_joints',
        links=['base_link', 'link_1', 'link_2', 'link_3', 'link_4', 'link_5', 'link_6', 'link_7', 'tool0', 'base'],
        joints=[
            J('joint_a1', 'revolute', 'base_link', 'link_1', (0, 0, 0), (0, 0, 0), (0, 0, 1), (-2.9668, 2.9668, 1.4834, 0)),
            J('joint_a2', 'revolute', 'link_1', 'link_2', (-0.00043624, 0, 0.36), (0, 0, 0), (0, 1, 0), (-2.0942, 2.0942, 1.4834, 0)),
            J('joint_a3', 'revolute', 'link_2', 'link_3', (0, 0, 0), (0, 0, 0), (0, 0, 1), (-2.9668, 2.9668, 1.7452, 0)),
            J('joint_a4', 'revolute', 'link_3', 'link_4', (0.00043624, 0, 0.42), (0, 0, 0), (0, -1, 0), (-2.0942, 2.0942, 1.3089, 0)),
            J('joint_a5', 'revolute', 'link_4', 'link_5', (0, 0, 0), (0, 0, 0), (0, 0, 1), (-2.9668, 2.9668, 2.2688, 0)),
            J('joint_a6', 'revolute', 'link_5', 'link_6', (0, 0, 0.4), (0, 0, 0), (0, 1, 0), (-2.0942, 2.0942, 2.356, 0)),
            J('joint_a7', 'revolute', 'link_6', 'link_7', (0, 0, 0), (0, 0, 0), (0, 0, 1), (-3.0541, 3.0541, 2.356, 0)),
            J('joint_a7-tool0', 'fixed', 'link_7', 'tool0', (0, 0, 0.126), (0, 0, 0), None, None),
            J('base_link-base', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, 0), None, None),
        ],
    ),
    # UR5 (CB3): the macro takes its joint origins from config/ur5/default_kinematics.yaml and its limits
    # from config/ur5/joint_limits.yaml (same commit); link and joint names as the macro publishes them.
    Arm('ur_ur5', 'Universal Robots', 'UR5',
        source=('ros-industrial/universal_robot', 'ur_description/urdf/inc/ur_macro.xacro + '
                'ur_description/config/ur5/default_kinematics.yaml + ur_description/config/ur5/joint_limits.yaml',
                'a7a2c5459b9702ba8b07ebf35f0134159e50e680'),
        opw=None, expect_property='axes_3_4_perpendicular',
        # a and d from config/ur5/physical_parameters.yaml (dh_parameters); alpha and theta from UR's
        # CB3 manual, table 'Denavit-Hartenberg parameters for the UR5 serie 3' (same a and d).
        dh=Dh('base_link_inertia', 'wrist_3_link',
              rows=((0, PI / 2, 0.089159, 0), (-0.42500, 0, 0, 0), (-0.39225, 0, 0, 0), (0, PI / 2, 0.10915, 0),
                    (0, -PI / 2, 0.09465, 0), (0, 0, 0.0823, 0)),
              source=('ros-industrial/universal_robot', 'ur_description/config/ur5/physical_parameters.yaml',
                      'a7a2c5459b9702ba8b07ebf35f0134159e50e680'),
              note='alpha and theta: Universal Robots CB3 manual table DH parameters UR5 serie 3'),
        links=['base_link', 'base_link_inertia', 'shoulder_link', 'upper_arm_link', 'forearm_link', 'wrist_1_link',
               'wrist_2_link', 'wrist_3_link', 'base', 'flange', 'tool0'],
        joints=[
            J('base_link-base_link_inertia', 'fixed', 'base_link', 'base_link_inertia', (0, 0, 0), (0, 0, PI), None, None),
            J('shoulder_pan_joint', 'revolute', 'base_link_inertia', 'shoulder_link', (0, 0, 0.089159), (0, 0, 0),
              (0, 0, 1), (D(-360.0), D(360.0), D(180.0), 150.0)),
            J('shoulder_lift_joint', 'revolute', 'shoulder_link', 'upper_arm_link', (0, 0, 0), (1.570796327, 0, 0),
              (0, 0, 1), (D(-360.0), D(360.0), D(180.0), 150.0)),
            J('elbow_joint', 'revolute', 'upper_arm_link', 'forearm_link', (-0.425, 0, 0), (0, 0, 0),
              (0, 0, 1), (D(-180.0), D(180.0), D(180.0), 150.0)),
            J('wrist_1_joint', 'revolute', 'forearm_link', 'wrist_1_link', (-0.39225, 0, 0.10915), (0, 0, 0),
              (0, 0, 1), (D(-360.0), D(360.0), D(180.0), 28.0)),
            J('wrist_2_joint', 'revolute', 'wrist_1_link', 'wrist_2_link', (0, -0.09465, -1.941303950897609e-11),
              (1.570796327, 0, 0), (0, 0, 1), (D(-360.0), D(360.0), D(180.0), 28.0)),
            J('wrist_3_joint', 'revolute', 'wrist_2_link', 'wrist_3_link', (0, 0.0823, -1.688001216681175e-11),
              (1.570796326589793, 3.141592653589793, 3.141592653589793), (0, 0, 1),
              (D(-360.0), D(360.0), D(180.0), 28.0)),
            J('base_link-base_fixed_joint', 'fixed', 'base_link', 'base', (0, 0, 0), (0, 0, PI), None, None),
            J('wrist_3-flange', 'fixed', 'wrist_3_link', 'flange', (0, 0, 0), (0, -PI / 2.0, -PI / 2.0), None, None),
            J('flange-tool0', 'fixed', 'flange', 'tool0', (0, 0, 0), (PI / 2.0, 0, PI / 2.0), None, None),
        ],
    ),
]


# ---------------------------------------------------------------------------------------------------------
# Writers.

def num(v):
    """Shortest text that reads back as the same double (never '-0.0')."""
    v = float(v)
    return '0.0' if v == 0 else repr(v)


def triple(t):
    return ' '.join(num(x) for x in t)


def urdf_text(arm):
    repo, path, commit = arm['source']
    out = ['<?xml version="1.0"?>',
           '<!-- Written by tools/scripts/write_third_party_corpus.py (kuka_kdl); do not edit, re-run the script.',
           f'     {arm["vendor"]} {arm["model"]}: kinematics only (no meshes, no inertials), link and joint',
           '     names, joint origins, axes and limits as published in',
           f'     https://github.com/{repo}',
           f'     path {path}',
           f'     commit {commit} -->',
           f'<robot name="{arm["file"]}">']
    for link in arm['links']:
        out.append(f'  <link name="{link}"/>')
    out += joint_lines(arm['joints'])
    out.append('</robot>')
    return '\n'.join(out) + '\n'


def joint_lines(joints):
    """The URDF <joint> elements of `joints` (also write_collision_corpus.py's)."""
    out = []
    for j in joints:
        out.append(f'  <joint name="{j.name}" type="{j.type}">')
        out.append(f'    <parent link="{j.parent}"/>')
        out.append(f'    <child link="{j.child}"/>')
        out.append(f'    <origin xyz="{triple(j.xyz)}" rpy="{triple(j.rpy)}"/>')
        if j.axis is not None:
            out.append(f'    <axis xyz="{triple(j.axis)}"/>')
        if j.limit is not None:
            lo, hi, vel, eff = j.limit
            out.append(f'    <limit lower="{num(lo)}" upper="{num(hi)}" velocity="{num(vel)}" effort="{num(eff)}"/>')
        out.append('  </joint>')
    return out


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def origin(xyz, rpy):
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    # Rz(y)·Ry(p)·Rx(r), the URDF convention.
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, float(xyz[0])],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, float(xyz[1])],
            [-sp, cp * sr, cp * cr, float(xyz[2])],
            [0.0, 0.0, 0.0, 1.0]]


def rotation(axis, q):
    n = math.sqrt(sum(float(a) ** 2 for a in axis))
    x, y, z = (float(a) / n for a in axis)
    c, s = math.cos(q), math.sin(q)
    t = 1 - c
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0.0],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0.0],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0.0],
            [0.0, 0.0, 0.0, 1.0]]


def path_joints(arm):
    """The joints from base to tip, in order."""
    by_child = {j.child: j for j in arm['joints']}
    path, link = [], arm['tip']
    while link != arm['base']:
        j = by_child[link]
        path.append(j)
        link = j.parent
    return path[::-1]


def forward(arm, q):
    t = [[1.0 if i == k else 0.0 for k in range(4)] for i in range(4)]
    qi = iter(q)
    for j in path_joints(arm):
        t = matmul(t, origin(j.xyz, j.rpy))
        if j.type != 'fixed':
            t = matmul(t, rotation(j.axis, next(qi)))
    return t


def configurations(arm):
    """q = 0 and three seeded random joint vectors inside the limits."""
    moving = [j for j in path_joints(arm) if j.type != 'fixed']
    rng = random.Random('kuka_kdl third-party corpus ' + arm['file'])
    qs = [[0.0] * len(moving)]
    for _ in range(3):
        qs.append([rng.uniform(float(j.limit[0]), float(j.limit[1])) for j in moving])
    return qs


MANIFEST_COLUMNS = ['file', 'vendor', 'model', 'opw_class', 'base', 'tip', 'expected_property',
                    'urdf_repository', 'urdf_path', 'urdf_commit', 'opw_repository', 'opw_path', 'opw_commit',
                    'a1', 'a2', 'b', 'c1', 'c2', 'c3', 'c4'] + \
                   [f'offset{i}' for i in range(1, 7)] + [f'sign{i}' for i in range(1, 7)] + ['note']


def manifest_text():
    rows = [','.join(MANIFEST_COLUMNS)]
    for arm in ARMS:
        repo, path, commit = arm['source']
        row = dict(file=arm['file'] + '.urdf', vendor=arm['vendor'], model=arm['model'],
                   opw_class='yes' if arm['opw'] is not None else 'no', base=arm['base'], tip=arm['tip'],
                   expected_property=arm['expect_property'], urdf_repository=repo, urdf_path=path,
                   urdf_commit=commit, note=arm['note'])
        if arm['opw'] is not None:
            orepo, opath, ocommit, p = arm['opw']
            row.update(opw_repository=orepo, opw_path=opath, opw_commit=ocommit)
            for k in ('a1', 'a2', 'b', 'c1', 'c2', 'c3', 'c4'):
                row[k] = num(p.params[k])
            for i in range(6):
                row[f'offset{i + 1}'] = num(p.offsets[i])
                row[f'sign{i + 1}'] = str(int(p.signs[i]))
        cells = [str(row.get(c, '')) for c in MANIFEST_COLUMNS]
        assert not any(',' in c or '\n' in c for c in cells), cells
        rows.append(','.join(cells))
    return '\n'.join(rows) + '\n'


def fk_text():
    rows = ['file,configuration,q,px,py,pz,r00,r01,r02,r10,r11,r12,r20,r21,r22']
    for arm in ARMS:
        for k, q in enumerate(configurations(arm)):
            t = forward(arm, q)
            cells = [arm['file'] + '.urdf', str(k), ' '.join(num(v) for v in q)]
            cells += [num(t[i][3]) for i in range(3)] + [num(t[i][k2]) for i in range(3) for k2 in range(3)]
            rows.append(','.join(cells))
    return '\n'.join(rows) + '\n'


def dh_text():
    rows = ['file,base,tip,joint,a,alpha,d,theta,repository,path,commit,note']
    for arm in ARMS:
        dh = arm['dh']
        if dh is None:
            continue
        repo, path, commit = dh.source
        for i, (a, alpha, d, theta) in enumerate(dh.rows):
            rows.append(','.join([arm['file'] + '.urdf', dh.base, dh.tip, str(i + 1), num(a), num(alpha), num(d),
                                  num(theta), repo, path, commit, dh.note]))
    return '\n'.join(rows) + '\n'


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--out', default=os.path.join(here, '..', '..', 'tests', 'data', 'third_party'))
    ap.add_argument('--check', action='store_true', help='compare with the files on disk, write nothing')
    args = ap.parse_args()
    files = {arm['file'] + '.urdf': urdf_text(arm) for arm in ARMS}
    files['manifest.csv'] = manifest_text()
    files['fk_expected.csv'] = fk_text()
    files['dh_parameters.csv'] = dh_text()
    stale = []
    for name, text in sorted(files.items()):
        path = os.path.join(args.out, name)
        if args.check:
            try:
                with open(path, encoding='utf-8') as f:
                    if f.read() != text:
                        stale.append(name)
            except FileNotFoundError:
                stale.append(name)
        else:
            os.makedirs(args.out, exist_ok=True)
            with open(path, 'w', encoding='utf-8', newline='\n') as f:
                f.write(text)
    if args.check and stale:
        print('stale: ' + ' '.join(stale), file=sys.stderr)
        return 1
    if not args.check:
        print(f'wrote {len(files)} files to {os.path.normpath(args.out)}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
