# NBDL 15 g frontal sled runs with human volunteers: the head-neck response (issue 8,
# docs/validation.md). US Naval Biodynamics Laboratory, Ewing & Thomas (1972), seven subjects; the
# point-wise mean of their records as packaged with ARCGen (Hartlen & Cronin 2022), in
# validation/data/nbdl-15g/ (README.md there; GPL-3.0, LICENSE-NOTICE.md there; the csv: path below
# is relative to this file).
#
# The "vehicle" is the first thoracic vertebra (T1): its measured motion in the laboratory drives
# a head-neck model, and the head's computed motion is compared with the measured one.
#
# Axes. The NBDL laboratory frame is x forward, y left, z UP, with rotation about y positive in
# flexion (chin to chest): the data's T1 and head rotations are positive in the frontal pulse,
# where the head flexes, and with z up a positive rotation about y (left) tips the top of the head
# forward, so the frame is right-handed only with z up. That the vertical data are in that same
# frame follows from the data: T1_ZDisp is the double integral of T1_ZAccel to 0.05 mm. occusim is
# SAE J211 (x forward, y right, z down), hence `scale: -1` on z and on the rotation about y.
#
# Which T1 channels drive the base:
#  * x: T1_XAccel (g), in laboratory (inertial) axes. T1_XDisp cannot be used: it is relative to
#    the sled, which itself accelerates (about -17 m/s over the run, from integrating T1_XAccel),
#    so it is not an inertial displacement; and the head's x acceleration to compare with is the
#    inertial one.
#  * z: T1_ZAccel (g), inertial (the sled does not move vertically, so this is T1_ZDisp twice
#    differentiated; the acceleration is the measured quantity).
#  * ry: T1_YrotDisp (deg), the only rotation channel, differentiated twice by the base-motion
#    loader (docs/prescribed-motion.md) after a 5 ms moving-average smoothing (two passes): the data
#    have 4 significant digits, whose 0.01 deg steps at 0.5 ms would otherwise read as +-700 rad/s^2
#    of angular acceleration; with the smoothing the T1 angular acceleration peaks at about
#    300 rad/s^2 and the smoothed angle differs from the data by less than 0.05 deg.
title: "NBDL 15 g frontal: head-neck on measured T1 motion (Ewing & Thomas 1972 volunteers)"
duration: 0.3
gravity: [0, 0, 9.80665]
integrator:
  method: dopri5
  rtol: 1.0e-6
  atol: 1.0e-8
  max_step: 1.0e-3
output:
  rate: 2000                    # the data's 0.5 ms
  lab_channels: [head]          # head.cg.lab.{pos,acc}.{x,z}, head.lab.flexion: the NBDL convention
vehicle:
  pulse:
    time_unit: ms
    axes: inertial              # x, z in laboratory axes although T1 rotates
    csv: ../validation/data/nbdl-15g/nbdl15g_t1_and_head.csv
    time_column: t_ms
    x: {unit: g, column: T1_XAccel_avg}
    z: {unit: g, column: T1_ZAccel_avg, scale: -1}
    ry: {unit: deg, column: T1_YrotDisp_avg, scale: -1, smooth: 5}
# A sagittal-plane head-neck model of the classical two-pivot kind (a neck link between a pivot at
# T1 and one at the occipital condyles; e.g. Wismans & Spenny 1983, de Jager 1996 "global" model):
# revolute joints about y. Segment values are the built-in 50th-percentile male's (data/occupants/
# ucin-50th-male.yaml, docs/occupant.md): [G] GEBOD 50th male (Cheng et al. 1994), [E] estimates
# documented there. A revolute joint's angle is positive when the child's z axis tips forward,
# i.e. its top goes back: EXTENSION; flexion is negative.
segments:
  - name: neck
    parent: vehicle               # T1: the joint sits at the vehicle (T1) origin
    joint:
      type: revolute
      name: lower_neck            # the T1 pivot
      axis: [0, 1, 0]
      parent_point: [0, 0, 0]
      child_point: [0, 0, 0.053]  # [E] neck link 0.106 m, T1 to condyles, vertical at the start
    mass: 1.0251                  # [G] neck 2.26 lb
    inertia: [0.00196, 0.00174, 0.00178]   # [E] solid elliptic cylinder (docs/occupant.md)
    shape: {type: elliptic_cylinder, length: 0.10, semi_axes: [0.055, 0.0625]}
  - name: head
    parent: neck
    joint:
      type: revolute
      name: head_neck             # occipital condyles
      axis: [0, 1, 0]
      parent_point: [0, 0, -0.053]
      child_point: [-0.015, 0, 0.03]   # [E] condyles 3 cm below and 1.5 cm behind the head mass centre
    mass: 4.2139                  # [G] head 9.29 lb
    inertia: [0.02045, 0.02327, 0.01514]   # [G] 0.181, 0.206, 0.134 lb s^2 in
    shape: {type: ellipsoid, semi_axes: [0.0993, 0.0780, 0.1443]}   # [G]
# Joint restraints (docs/joint-restraints.md, `angles: coordinates`: the revolute angle).
# Elastic torque: a one-sided table, extended oddly, of E(x) = k x (1 + (x / 0.5 rad)^2) (a
# stiffening neck); a flexion stop at the range of motion (linear + cubic, ATB form); viscous
# damping. neutral_deg sets the spring's zero so that it holds the head against gravity in the
# upright start posture (the volunteers' muscle tone; without it the head would sag before the
# pulse). The values between the markers are written by scripts/tune_nbdl.py, which tunes k, c,
# the flexion limits and the stop stiffness against the two head channels only (Head_XAccel,
# Head_YrotDisp; docs/validation.md says how). Starting point: the built-in occupant's neck
# defaults (25 N m/rad per joint after Bishop et al. 1994, flexion limits 25 and 20 deg after the
# VA cervical range split over two joints [E]).
joint_restraints:
# >>> tuned restraints (scripts/tune_nbdl.py)
  - joint: lower_neck
    angles: coordinates
    angle: {table_deg: [[0, 0.0], [10, 1.912], [20, 5.07], [30, 10.721], [40, 20.109], [60, 55.085]], neutral_deg: 3.637, limits_deg: [-40.0, 30], stop_stiffness: 1303.8, stop_cubic: 39114.2, damping: 4.5524}
  - joint: head_neck
    angles: coordinates
    angle: {table_deg: [[0, 0.0], [10, 1.803], [20, 4.781], [30, 10.109], [40, 18.962], [60, 51.942]], neutral_deg: 3.857, limits_deg: [-32.0, 30], stop_stiffness: 79.4, stop_cubic: 2382.0, damping: 1.6}
# <<< tuned restraints
