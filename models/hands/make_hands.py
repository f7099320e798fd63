#!/usr/bin/env python3
"""Writes the human, DLR II and Robonaut hand files (URDF + YAML) in this
folder. The Barrett files are hand-written. Re-run after editing numbers here;
the generated files say they are generated.

Frame convention for these hands: hand frame at the wrist, fingers along +y,
palm facing +z (the approach direction), thumb on +x (a right hand). Flexion
turns a finger toward +z about its local +x axis.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def box(size, xyz):
    return ('    <collision><origin xyz="%g %g %g" rpy="0 0 0"/>'
            '<geometry><box size="%g %g %g"/></geometry></collision>\n' % (tuple(xyz) + tuple(size)))


class Urdf:
    def __init__(self, name, header, tip_force_n=None):
        self.parts = ['<?xml version="1.0"?>\n<!-- %s -->\n<robot name="%s">\n' % (header, name)]
        # Finger joint torque limits (URDF effort, N m): the torque that holds
        # tip_force_n at the tip of the straight finger, i.e. tip_force_n x
        # the joint's lever (its distance to the fingertip); joints without a
        # lever (wrist, palm) keep 5 N m. The lift test closes the fingers
        # with these torques (finger_drive in the YAML).
        self.tip_force_n = tip_force_n

    def link(self, name, shapes=()):
        self.parts.append('  <link name="%s">\n%s  </link>\n' % (name, ''.join(shapes)))

    def joint(self, name, parent, child, xyz, rpy=(0, 0, 0), axis=(1, 0, 0), limits=(0, 1.5),
              mimic=None, fixed=False, lever=None):
        body = ('  <joint name="%s" type="%s">\n    <parent link="%s"/><child link="%s"/>\n'
                '    <origin xyz="%g %g %g" rpy="%g %g %g"/>\n' %
                ((name, 'fixed' if fixed else 'revolute', parent, child) + tuple(xyz) + tuple(rpy)))
        if not fixed:
            body += '    <axis xyz="%g %g %g"/>\n' % tuple(axis)
            effort = round(self.tip_force_n * lever, 2) if (lever and self.tip_force_n) else 5
            body += '    <limit lower="%g" upper="%g" effort="%g" velocity="2"/>\n' % (tuple(limits) + (effort,))
        if mimic:
            body += '    <mimic joint="%s" multiplier="%g" offset="0"/>\n' % mimic
        self.parts.append(body + '  </joint>\n')

    def write(self, path):
        with open(path, 'w') as out:
            out.write(''.join(self.parts) + '</robot>\n')


def phalanx(length, width=0.017, thickness=0.016):
    # Box from the joint along +y; a 1 mm gap keeps neighbours apart.
    return [box((width, length - 0.002, thickness), (0, length / 2, 0))]


def write_yaml(path, header, name, dofs, origin, eigengrasps, contacts, fingertips, palm_z,
               tip_force_n, drive_note, ignore=()):
    lines = ['# %s' % line for line in header.split('\n')]
    lines += ['name: %s' % name, 'urdf: %s.urdf' % name, 'dofs:']
    for dof in dofs:
        lines.append('  - name: %s' % dof['name'])
        lines.append('    type: rigid')
        lines.append('    limits: [%g, %g]' % dof['limits'])
        lines.append('    closing_velocity: %g' % dof.get('velocity', 1.0))
        lines.append('    joints:')
        for joint, ratio in dof['joints']:
            lines.append('      - {joint: %s, ratio: %g}' % (joint, ratio))
    lines.append('eigengrasps:')
    lines.append('  origin: [%s]' % ', '.join('%g' % v for v in origin))
    lines.append('  basis:')
    for direction, eigenvalue in eigengrasps:
        lines.append('    - {direction: [%s], eigenvalue: %g}' % (', '.join('%g' % v for v in direction), eigenvalue))
    lines.append('virtual_contacts:')
    for link, position, normal, friction, soft in contacts:
        lines.append('  - {link: %s, position: [%g, %g, %g], normal: [%g, %g, %g], friction: %g, soft: %s}' %
                     ((link,) + tuple(position) + tuple(normal) + (friction, 'true' if soft else 'false')))
    lines.append('palm:\n  link: palm\n  approach: {xyz: [0, 0.05, %g], rpy: [0, 0, 0]}\n  material: rubber' % palm_z)
    lines.append('fingertip_material: rubber')
    lines.append('# Finger drive (lift test): backdrivable, a load above a joint\'s closing')
    lines.append('# torque pushes the finger back open. %s' % drive_note)
    lines.append('# Closing torques: each joint\'s URDF effort limit, %g N at the straight' % tip_force_n)
    lines.append('# finger\'s tip times the joint\'s distance to it (make_hands.py).')
    lines.append('finger_drive: {type: backdrivable}')
    lines.append('fingertips:')
    for link, point in fingertips:
        lines.append('  - {link: %s, point: [%g, %g, %g]}' % ((link,) + tuple(point)))
    if ignore:
        lines.append('# Proximal links hinge on the palm edge and the thumb base sits inside the')
        lines.append('# palm by design; the real links clear the palm there.')
        lines.append('self_collision_ignore:')
        for a, b in ignore:
            lines.append('  - [%s, %s]' % (a, b))
    with open(path, 'w') as out:
        out.write('\n'.join(lines) + '\n')


def finger_chain(urdf, prefix, base_xyz, base_yaw, lengths, abduction=True, parent='palm',
                 limits=None, mimic_last=None):
    """Abduction (z) then flexion joints (x) along +y. Returns the link names."""
    limits = limits or {}
    names = []
    current = parent
    if abduction:
        urdf.link(prefix + '_base')
        # About -z: positive abduction turns the index toward the thumb (+x),
        # the sign GraspIt!'s human origin implies (index +0.13, ring -0.18).
        urdf.joint(prefix + '_abd', current, prefix + '_base', base_xyz, (0, 0, base_yaw), (0, 0, -1),
                   limits.get('abd', (-0.35, 0.35)), lever=sum(lengths))
        current = prefix + '_base'
        xyz, yaw = (0, 0, 0), 0
    else:
        xyz, yaw = base_xyz, base_yaw
    labels = ['prox', 'mid', 'dist']
    for index, length in enumerate(lengths):
        link = '%s_%s' % (prefix, labels[index])
        urdf.link(link, phalanx(length))
        joint = '%s_j%d' % (prefix, index + 1)
        mimic = mimic_last if (mimic_last and index == len(lengths) - 1) else None
        urdf.joint(joint, current, link, xyz, (0, 0, yaw), (1, 0, 0),
                   limits.get(index, (0.0, 1.6)), mimic=mimic, lever=sum(lengths[index:]))
        current, xyz, yaw = link, (0, length, 0), 0
        names.append(link)
    return names


def human():
    header = ('Human hand, 20 DOF, generated by make_hands.py. Authored by this project: '
              'segment lengths are rounded adult averages (our choice, no GraspIt! file used); '
              'DOF order and the eigengrasps follow graspit-planner.md section 5')
    # 20 N at each fingertip: our assumption, a firm grip well under an
    # adult's maximum (about 40-50 N for the index).
    urdf = Urdf('human', header, tip_force_n=20.0)
    urdf.link('palm', [box((0.084, 0.088, 0.026), (0, 0.045, 0))])
    # index, middle, ring, little: MCP x position, proximal/middle/distal lengths.
    fingers = [('index', 0.031, (0.040, 0.023, 0.018)), ('middle', 0.010, (0.045, 0.028, 0.019)),
               ('ring', -0.011, (0.042, 0.027, 0.019)), ('little', -0.031, (0.033, 0.019, 0.017))]
    limits = {'abd': (-0.35, 0.35), 0: (-0.35, 1.57), 1: (0.0, 1.92), 2: (0.0, 1.4)}
    dofs = []
    tips = []
    for name, x, lengths in fingers:
        links = finger_chain(urdf, name, (x, 0.09, 0), 0, lengths, limits=limits)
        dofs.append({'name': name + '_abd', 'limits': limits['abd'], 'joints': [(name + '_abd', 1)], 'velocity': 0})
        for index in range(3):
            dofs.append({'name': '%s_j%d' % (name, index + 1), 'limits': limits[index],
                         'joints': [('%s_j%d' % (name, index + 1), 1)]})
        tips.append((links[-1], (0, lengths[2], 0)))
    # Thumb: base on the palm's radial side, turned 45 deg toward the fingers.
    urdf.link('thumb_base')
    urdf.joint('thumb_rot', 'palm', 'thumb_base', (0.028, 0.018, -0.004), (0, 0, -0.785398), (0, 1, 0),
               (-0.6, 1.0), lever=0.105)
    urdf.link('thumb_meta', phalanx(0.045, 0.02, 0.02))
    urdf.joint('thumb_cmc', 'thumb_base', 'thumb_meta', (0, 0, 0), (0, 0, 0), (0, 0, 1), (-1.4, 0.3),
               lever=0.105)
    urdf.link('thumb_prox', phalanx(0.033))
    urdf.joint('thumb_mcp', 'thumb_meta', 'thumb_prox', (0, 0.045, 0), (0, 0, 0), (1, 0, 0), (-0.2, 1.3),
               lever=0.06)
    urdf.link('thumb_dist', phalanx(0.027))
    urdf.joint('thumb_ip', 'thumb_prox', 'thumb_dist', (0, 0.033, 0), (0, 0, 0), (1, 0, 0), (-0.2, 1.5),
               lever=0.027)
    for joint, lim in [('thumb_rot', (-0.6, 1.0)), ('thumb_cmc', (-1.4, 0.3)), ('thumb_mcp', (-0.2, 1.3)),
                       ('thumb_ip', (-0.2, 1.5))]:
        dofs.append({'name': joint, 'limits': lim, 'joints': [(joint, 1)]})
    tips.append(('thumb_dist', (0, 0.027, 0)))
    urdf.write(os.path.join(HERE, 'human', 'human.urdf'))
    eg0 = [-1, 1, .3, .15, 0, 1, 0, 0, 1, 1, .5, .15, 1, 1, 1, .3, -1, 1, .1, .1]
    eg1 = [0, -1, 1, .3, 0, -1, 1, .3, 0, -1, 1, .3, 0, -1, 1, .3, -1, 1, 0, 0]
    origin = [.131492, .7429, .802884, .461073, 0, .811, .726842, .414373, -.177118, .705853, .61102,
              .465138, -.135235, .576555, .191771, .287653, .015201, -.789654, .753871, .315313]
    contacts = [('palm', (x, y, 0.013), (0, 0, 1), 0.2, True) for x, y in [(0.02, 0.06), (-0.02, 0.06), (0.0, 0.03)]]
    for name, _, lengths in fingers:
        contacts.append((name + '_prox', (0, lengths[0] / 2, 0.008), (0, 0, 1), 0.2, True))
        contacts.append((name + '_mid', (0, lengths[1] / 2, 0.008), (0, 0, 1), 0.2, True))
    contacts.append(('thumb_meta', (0, 0.03, 0.01), (0, 0, 1), 0.2, True))
    contacts.append(('thumb_prox', (0, 0.016, 0.008), (0, 0, 1), 0.2, True))
    for link, point in tips:
        contacts.append((link, (0, point[1] - 0.006, 0.008), (0, 0.5, 0.866025), 1.0, True))
    write_yaml(os.path.join(HERE, 'human', 'human.yaml'),
               'Human hand, 20 DOF (generated by make_hands.py; this project\'s own numbers).\n'
               'DOF order as in GraspIt!\'s 20-DOF human hand (graspit-planner.md section 5):\n'
               'index, middle, ring, little (abduction, MCP, PIP, DIP) then thumb (rotation,\n'
               'CMC, MCP, IP). Eigengrasps: the two Santello-derived vectors and the origin\n'
               'from the reference (human_eigen.xml), normalised on load. Joint limits,\n'
               'segment lengths and the 18 virtual contacts (13 with friction 0.2, 5\n'
               'fingertips with 1.0, as in all_18_contacts) are our plausible choices.',
               'human', dofs, origin, [(eg0, 0.51), (eg1, 0.25)], contacts, tips, 0.013,
               20.0, 'Tendons and muscles: backdrivable.\n# 20 N is our assumption (a firm grip, under an adult\'s 40-50 N maximum).', ignore=[('palm', 'thumb_meta')] + [('palm', f + '_prox') for f in ('index', 'middle', 'ring', 'little')])


def dlr():
    urdf = Urdf('dlr', 'DLR Hand II, 12 DOF, generated by make_hands.py. Four identical fingers '
                '(abduction, MCP, PIP actuated; DIP coupled 1:1 to PIP as built); lengths are our '
                'plausible choice (proximal 55, middle 30, distal 25 mm); the 13th (palm) DOF is '
                'left out, as in GraspIt!\'s 12-DOF model', tip_force_n=30.0)
    urdf.link('palm', [box((0.09, 0.10, 0.03), (0, 0.05, 0))])
    fingers = [('f1', 0.027, 0.105, 0.0), ('f2', 0.0, 0.11, 0.0), ('f3', -0.027, 0.105, 0.0)]
    limits = {'abd': (-0.3, 0.3), 0: (-0.1, 1.57), 1: (0.0, 1.57), 2: (0.0, 1.57)}
    dofs, tips, contacts = [], [], []
    lengths = (0.055, 0.030, 0.025)
    for name, x, y, yaw in fingers + [('thumb', 0.045, 0.035, -1.1)]:
        links = finger_chain(urdf, name, (x, y, 0), yaw, lengths, limits=limits,
                             mimic_last=('%s_j2' % name, 1.0))
        dofs.append({'name': name + '_abd', 'limits': limits['abd'], 'joints': [(name + '_abd', 1)], 'velocity': 0})
        dofs.append({'name': name + '_mcp', 'limits': limits[0], 'joints': [(name + '_j1', 1)]})
        dofs.append({'name': name + '_pip', 'limits': limits[1], 'joints': [(name + '_j2', 1), (name + '_j3', 1)]})
        tips.append((links[-1], (0, 0.025, 0)))
        contacts.append((name + '_prox', (0, 0.03, 0.008), (0, 0, 1), 0.5, False))
        contacts.append((name + '_dist', (0, 0.018, 0.008), (0, 0.5, 0.866025), 1.0, False))
    urdf.write(os.path.join(HERE, 'dlr', 'dlr.urdf'))
    # EG0: close every finger (MCP and PIP); EG1: spread and thumb opposition.
    eg0 = [0, 1, 1] * 4
    eg1 = [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0.5, 0.3]
    origin = [0, 0.5, 0.4] * 3 + [0, 0.6, 0.4]
    write_yaml(os.path.join(HERE, 'dlr', 'dlr.yaml'),
               'DLR Hand II, 12 DOF (generated by make_hands.py; this project\'s own numbers).\n'
               'Per finger: abduction, MCP and PIP; the DIP joint is coupled 1:1 to the PIP\n'
               '(a URDF mimic, as built). The paper names the hand and GraspIt! gives it two\n'
               'eigengrasps (graspit-planner.md section 5); their vectors are not in our\n'
               'reference, so EG0 (close all fingers) and EG1 (spread + thumb opposition),\n'
               'the origin, lengths and contacts are our plausible choices.',
               'dlr', dofs, origin, [(eg0, 0.5), (eg1, 0.25)], contacts, tips, 0.015,
               30.0, 'DLR Hand II: motors, harmonic drives\n# and belts, backdrivable; 30 N is the fingertip force DLR gives for it\n# (Butterfass et al. 2001; not in reference/).', ignore=[('palm', f + '_prox') for f in ('f1', 'f2', 'f3', 'thumb')])


def robonaut():
    urdf = Urdf('robonaut', 'Robonaut hand, 14 DOF, generated by make_hands.py. Lovchik & Diftler\'s '
                'layout: 2 wrist DOFs; dexterous set thumb (3), index (3), middle (3); grasping set '
                'ring (1), little (1), palm cupping (1). Distal joints coupled to the middle ones; '
                'lengths are our plausible choice', tip_force_n=20.0)
    urdf.link('forearm', [box((0.07, 0.05, 0.05), (0, -0.025, 0))])
    urdf.link('wrist_link')
    urdf.joint('wrist_pitch', 'forearm', 'wrist_link', (0, 0.0, 0), axis=(1, 0, 0), limits=(-0.8, 0.8))
    urdf.link('palm', [box((0.085, 0.09, 0.03), (0, 0.045, 0))])
    urdf.joint('wrist_yaw', 'wrist_link', 'palm', (0, 0.005, 0), axis=(0, 0, 1), limits=(-0.5, 0.5))
    urdf.link('cup_link', [box((0.03, 0.05, 0.028), (0, 0.025, 0))])
    urdf.joint('palm_cup', 'palm', 'cup_link', (-0.03, 0.04, 0), axis=(0, 1, 0), limits=(0, 0.6))
    dofs = [{'name': 'wrist_pitch', 'limits': (-0.8, 0.8), 'joints': [('wrist_pitch', 1)], 'velocity': 0},
            {'name': 'wrist_yaw', 'limits': (-0.5, 0.5), 'joints': [('wrist_yaw', 1)], 'velocity': 0}]
    tips, contacts = [], []
    lengths = (0.045, 0.028, 0.022)
    lim = {'abd': (-0.3, 0.3), 0: (-0.1, 1.57), 1: (0, 1.57), 2: (0, 1.57)}
    for name, x in [('index', 0.028), ('middle', 0.005)]:
        links = finger_chain(urdf, name, (x, 0.095, 0), 0, lengths, parent='palm', limits=lim,
                             mimic_last=('%s_j2' % name, 1.0))
        dofs += [{'name': name + '_abd', 'limits': lim['abd'], 'joints': [(name + '_abd', 1)], 'velocity': 0},
                 {'name': name + '_mcp', 'limits': lim[0], 'joints': [(name + '_j1', 1)]},
                 {'name': name + '_pip', 'limits': lim[1], 'joints': [(name + '_j2', 1), (name + '_j3', 1)]}]
        tips.append((links[-1], (0, 0.022, 0)))
    for name, parent, xyz in [('ring', 'cup_link', (0.012, 0.05, 0)), ('little', 'cup_link', (-0.01, 0.045, 0))]:
        links = finger_chain(urdf, name, xyz, 0, (0.04, 0.025, 0.02), abduction=False, parent=parent,
                             limits=lim)
        dofs.append({'name': name, 'limits': (0, 1.57),
                     'joints': [(name + '_j1', 1), (name + '_j2', 1), (name + '_j3', 1)]})
        tips.append((links[-1], (0, 0.02, 0)))
    urdf.link('thumb_base')
    urdf.joint('thumb_roll', 'palm', 'thumb_base', (0.035, 0.02, -0.005), (0, 0, -0.785398), (0, 1, 0), (-0.3, 1.2),
               lever=0.1)
    urdf.link('thumb_prox', phalanx(0.045, 0.02, 0.02))
    urdf.joint('thumb_pitch', 'thumb_base', 'thumb_prox', (0, 0, 0), axis=(0, 0, 1), limits=(-1.2, 0.3),
               lever=0.1)
    urdf.link('thumb_mid', phalanx(0.03))
    urdf.joint('thumb_mcp', 'thumb_prox', 'thumb_mid', (0, 0.045, 0), axis=(1, 0, 0), limits=(0, 1.4),
               lever=0.055)
    urdf.link('thumb_dist', phalanx(0.025))
    urdf.joint('thumb_ip', 'thumb_mid', 'thumb_dist', (0, 0.03, 0), axis=(1, 0, 0), limits=(0, 1.4),
               mimic=('thumb_mcp', 1.0), lever=0.025)
    dofs += [{'name': 'thumb_roll', 'limits': (-0.3, 1.2), 'joints': [('thumb_roll', 1)]},
             {'name': 'thumb_pitch', 'limits': (-1.2, 0.3), 'joints': [('thumb_pitch', 1)]},
             {'name': 'thumb_mcp', 'limits': (0, 1.4), 'joints': [('thumb_mcp', 1), ('thumb_ip', 1)]},
             {'name': 'palm_cup', 'limits': (0, 0.6), 'joints': [('palm_cup', 1)], 'velocity': 0}]
    tips.append(('thumb_dist', (0, 0.025, 0)))
    for link, point in tips:
        contacts.append((link, (0, point[1] - 0.006, 0.008), (0, 0.5, 0.866025), 1.0, False))
    contacts.append(('palm', (0.0, 0.05, 0.015), (0, 0, 1), 0.5, False))
    urdf.write(os.path.join(HERE, 'robonaut', 'robonaut.urdf'))
    # DOF order: wrist 2, index 3, middle 3, ring, little, thumb 3, palm cup.
    eg0 = [0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0.5, -0.5, 1, 0.5]
    eg1 = [0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0]
    origin = [0, 0, 0, 0.4, 0.3, 0, 0.4, 0.3, 0.4, 0.4, 0.3, -0.4, 0.4, 0.1]
    write_yaml(os.path.join(HERE, 'robonaut', 'robonaut.yaml'),
               'Robonaut hand, 14 DOF (generated by make_hands.py; this project\'s own numbers).\n'
               'DOF order: wrist pitch, wrist yaw, index (abd, MCP, PIP+DIP), middle (same),\n'
               'ring (one DOF for its three joints), little (same), thumb (roll, pitch,\n'
               'MCP+IP), palm cupping. GraspIt! gives it two eigengrasps; their vectors are\n'
               'not in our reference, so EG0 (power close), EG1 (index/middle spread with\n'
               'thumb roll), the origin, lengths and contacts are our plausible choices.',
               'robonaut', dofs, origin, [(eg0, 0.5), (eg1, 0.25)], contacts, tips, 0.015,
               20.0, 'Robonaut: treated as backdrivable\n# (its lead-screw drives may in fact self-lock; reference/ does not say);\n# 20 N is our assumption.', ignore=[('palm', f + '_prox') for f in ('thumb', 'ring', 'little', 'index', 'middle')] +
               [('cup_link', 'middle_prox')])


if __name__ == '__main__':
    human()
    dlr()
    robonaut()
