# ucin-50th-male: the default 12-segment 50th-percentile adult male occupant (78.72 kg), in the
# layout of the seed paper (Huston, Passerello & Kamman, "Dynamics of a crash victim - a finite
# segment model", UCIN code): ellipsoid head, elliptic cylinders for the torso parts, elliptic
# cone frustums for the limbs.
#
# Sources (every number is derived and explained in docs/occupant.md):
#   [G] GEBOD, Cheng, Obergefell & Rizer (1994), "Generator of Body (GEBOD) Manual",
#       AL/CF-TR-1994-0051, Armstrong Laboratory, WPAFB: 50th-percentile adult male ATB deck
#       (weights, principal moments, contact semi-axes, hip and knee locations), as transcribed in
#       ../shared/data/anthropometry-notes.md.
#   [H] Hanavan (1964), "A mathematical model of the human body", AMRL-TDR-64-102 (segment forms).
#   [W] Dempster (1955) proportions as tabulated by Winter (2009), "Biomechanics and Motor Control
#       of Human Movement", Table 4.1 (mass-centre fractions, forearm+hand radius of gyration).
#   [E] Estimate from body proportions (stature 1.755 m); see docs/occupant.md, "Estimates".
# Units: lb -> kg: divide by 2.20462; lb s^2 in -> kg m^2: multiply by 0.112985; in -> m: 0.0254.
#
# Axes (SAE J211 / ATB): x anterior, y to the occupant's right, z head-to-toe; left side is -y.
# Zero joint angles = standing upright, arms hanging, legs straight, all axes parallel.
# parent_point: the joint from the parent's mass centre (parent axes); child_point: the joint from
# this segment's own mass centre (its axes). Inertia: about the mass centre, segment axes.
# Initial posture: Bryant angles [a, b, g] (deg) of each segment relative to its parent,
# R = Rx(a) Ry(b) Rz(g); the left side mirrors the right (a -> -a, g -> -g).
name: ucin-50th-male
description: "50th-percentile adult male (78.72 kg, stature ~1.755 m), 12 segments in the UCIN layout; GEBOD 50th-male ATB inertia (centre torso merged into the upper torso, hand into forearm, foot into leg), seated driver/passenger posture"
segments:
  # ---------------------------------------------------------------- pelvis (= GEBOD lower torso)
  - name: pelvis
    parent: vehicle
    joint:
      type: free
      name: pelvis_free
      parent_point: [0.0, 0.0, 0.0]    # the pelvis mass centre is placed at the vehicle origin
      child_point: [0.0, 0.0, 0.0]
    mass: 11.2809                      # [G] lower torso 24.87 lb
    inertia: [0.10395, 0.09547, 0.12055]   # [G] 0.920, 0.845, 1.067 lb s^2 in
    shape: {type: elliptic_cylinder, length: 0.2195, semi_axes: [0.1199, 0.1763]}  # [G] contact semi-axes 4.72, 6.94, 4.32 in (length = 2 x 4.32 in)
    initial:
      angles_deg: [0.0, 18.0, 0.0]     # pelvis tilted rearward 18 deg (reclined seat)
  # ------------------------------------------- upper torso (= GEBOD upper torso + centre torso)
  - name: upper_torso
    parent: pelvis
    joint:
      type: ball
      name: lumbar                     # = ATB pelvis joint (lower torso / centre torso), ~L4
      parent_point: [-0.03, 0.0, -0.11]     # [E] x; z = top of the lower-torso contact ellipsoid (4.32 in)
      child_point: [-0.03, 0.0, 0.1855]     # [E] 0.2014 m below the UT mass centre + 0.0159 m merge shift
    mass: 26.2948                      # [G] upper torso 52.87 lb + centre torso 5.10 lb
    inertia: [0.57754, 0.44060, 0.33240]   # [G] UT + CT combined with the parallel-axis theorem (docs/occupant.md)
    shape: {type: elliptic_cylinder, length: 0.3617, semi_axes: [0.1227, 0.1638]}  # [G] UT contact semi-axes 4.83, 6.45, 7.12 in
    initial:
      angles_deg: [0.0, 4.0, 0.0]      # torso line 22 deg rearward of vertical in total
  # ------------------------------------------------------------------------------------- neck
  - name: neck
    parent: upper_torso
    joint:
      type: ball
      name: lower_neck                 # C7/T1 (ATB neck pivot)
      parent_point: [-0.04, 0.0, -0.2509]   # [E] C7/T1 0.235 m above the UT mass centre, 4 cm posterior
      child_point: [-0.0075, 0.0, 0.0525]   # [E] neck 0.106 m long (C7/T1 to occipital condyles)
    mass: 1.0251                       # [G] neck 2.26 lb
    inertia: [0.00196, 0.00174, 0.00178]   # [E] solid elliptic cylinder, semi-axes 0.055 x 0.0625 m, length 0.106 m
    shape: {type: elliptic_cylinder, length: 0.10, semi_axes: [0.055, 0.0625]}   # [E] neck circumference ~0.37 m
    initial:
      angles_deg: [0.0, -12.0, 0.0]    # neck 10 deg from vertical
  # ------------------------------------------------------------------------------------- head
  - name: head
    parent: neck
    joint:
      type: ball
      name: head_neck                  # occipital condyles (ATB head pivot)
      parent_point: [0.0075, 0.0, -0.0525]  # [E]
      child_point: [-0.015, 0.0, 0.03]      # [E] condyles 3 cm below and 1.5 cm behind the head mass centre
    mass: 4.2139                       # [G] head 9.29 lb
    inertia: [0.02045, 0.02327, 0.01514]   # [G] 0.181, 0.206, 0.134 lb s^2 in
    shape: {type: ellipsoid, semi_axes: [0.0993, 0.0780, 0.1443]}   # [G] contact semi-axes 3.91, 3.07, 5.68 in
    initial:
      angles_deg: [0.0, -10.0, 0.0]    # head upright (0 deg in the vehicle)
  # --------------------------------------------------------------------------------- left arm
  - name: upper_arm_left
    parent: upper_torso
    joint:
      type: ball
      name: shoulder_left              # glenohumeral centre
      parent_point: [0.0, -0.19, -0.1459]   # [E] shoulder 1.40 m standing, 0.19 m from the midline
      child_point: [0.0, 0.0, -0.1264]      # [W] mass centre 0.436 of the 0.29 m [E] shoulder-elbow length
    mass: 1.9096                       # [G] upper arm 4.21 lb
    inertia: [0.01288, 0.01367, 0.00271]   # [G] 0.114, 0.121, 0.024 lb s^2 in
    shape: {type: elliptic_frustum, length: 0.29, top: [0.052, 0.052], bottom: [0.042, 0.042]}   # [H] circular frustum, [E] radii
    initial:
      angles_deg: [0.0, 10.0, 10.6]    # upper arm 32 deg forward of vertical, 10.6 deg medially rotated
  - name: forearm_left
    parent: upper_arm_left
    joint:
      type: universal                  # humero-ulnar hinge (flexion about y), then radio-ulnar pronation about z
      name: elbow_left
      axis: [0, 1, 0]
      axis2: [0, 0, 1]
      parent_point: [0.0, 0.0, 0.1636]      # [E] elbow 0.29 m below the shoulder
      child_point: [0.0, 0.0, -0.1841]      # [W] forearm+hand mass centre 0.682 of the 0.27 m [E] elbow-wrist length
    mass: 1.8371                       # [G] forearm with hand 4.05 lb
    inertia: [0.03017, 0.02994, 0.00169]   # [G] 0.267, 0.265, 0.015 lb s^2 in (hand included)
    shape: {type: elliptic_frustum, length: 0.46, top: [0.045, 0.045], bottom: [0.04, 0.02]}     # [E] elbow to fingertip; flat hand
    initial:
      angles_deg: [49.12, -15.96]      # flexion, pronation: the forearm forward, 9 deg below horizontal, hand on the thigh
  # -------------------------------------------------------------------------------- right arm
  - name: upper_arm_right
    parent: upper_torso
    joint:
      type: ball
      name: shoulder_right
      parent_point: [0.0, 0.19, -0.1459]
      child_point: [0.0, 0.0, -0.1264]
    mass: 1.9096
    inertia: [0.01288, 0.01367, 0.00271]
    shape: {type: elliptic_frustum, length: 0.29, top: [0.052, 0.052], bottom: [0.042, 0.042]}
    initial:
      angles_deg: [0.0, 10.0, -10.6]
  - name: forearm_right
    parent: upper_arm_right
    joint:
      type: universal
      name: elbow_right
      axis: [0, 1, 0]
      axis2: [0, 0, 1]
      parent_point: [0.0, 0.0, 0.1636]
      child_point: [0.0, 0.0, -0.1841]
    mass: 1.8371
    inertia: [0.03017, 0.02994, 0.00169]
    shape: {type: elliptic_frustum, length: 0.46, top: [0.045, 0.045], bottom: [0.04, 0.02]}
    initial:
      angles_deg: [49.12, 15.96]
  # --------------------------------------------------------------------------------- left leg
  - name: thigh_left
    parent: pelvis
    joint:
      type: ball
      name: hip_left
      parent_point: [-0.013, -0.085, 0.0386]  # [G] x, z = -0.51, 1.52 in; y [E] (see docs: GEBOD's 2.14 in not used)
      child_point: [0.0, 0.0, -0.183]         # [E] hip 0.183 m above the thigh mass centre (hip-knee 0.432 m)
    mass: 9.5391                       # [G] thigh 21.03 lb
    inertia: [0.15637, 0.16485, 0.04327]   # [G] 1.384, 1.459, 0.383 lb s^2 in
    shape: {type: elliptic_frustum, length: 0.432, top: [0.085, 0.085], bottom: [0.06, 0.06]}    # [G] 3.37 in top semi-axis, [E] knee
    initial:
      angles_deg: [0.0, 82.0, 0.0]     # hip flexed: thigh forward, 10 deg above horizontal
  - name: leg_left
    parent: thigh_left
    joint:
      type: ball
      name: knee_left
      parent_point: [-0.0058, -0.0097, 0.2489]  # [G] knee (-0.23, 0.38, 9.80) in from the thigh mass centre
      child_point: [-0.012, 0.0, -0.2337]       # shank+foot mass centre 0.234 m below the knee [W]/[E]
    mass: 4.6675                       # [G] shank 8.23 lb + foot 2.06 lb
    inertia: [[0.11504, 0.0, -0.01229], [0.0, 0.12327, 0.0], [-0.01229, 0.0, 0.01536]]  # [G] shank + [E] foot box, parallel axes (xz product from the forward foot)
    shape: {type: elliptic_frustum, length: 0.47, top: [0.06, 0.06], bottom: [0.04, 0.04]}       # [E] knee to near the sole (foot not shaped)
    initial:
      angles_deg: [0.0, -70.0, 0.0]    # knee flexed: leg 30 deg forward of vertical (knee angle 110 deg)
  # -------------------------------------------------------------------------------- right leg
  - name: thigh_right
    parent: pelvis
    joint:
      type: ball
      name: hip_right
      parent_point: [-0.013, 0.085, 0.0386]
      child_point: [0.0, 0.0, -0.183]
    mass: 9.5391
    inertia: [0.15637, 0.16485, 0.04327]
    shape: {type: elliptic_frustum, length: 0.432, top: [0.085, 0.085], bottom: [0.06, 0.06]}
    initial:
      angles_deg: [0.0, 82.0, 0.0]
  - name: leg_right
    parent: thigh_right
    joint:
      type: ball
      name: knee_right
      parent_point: [-0.0058, 0.0097, 0.2489]
      child_point: [-0.012, 0.0, -0.2337]
    mass: 4.6675
    inertia: [[0.11504, 0.0, -0.01229], [0.0, 0.12327, 0.0], [-0.01229, 0.0, 0.01536]]
    shape: {type: elliptic_frustum, length: 0.47, top: [0.06, 0.06], bottom: [0.04, 0.04]}
    initial:
      angles_deg: [0.0, -70.0, 0.0]

# -------------------------------------------------------------------------- joint restraints
# Defaults for every joint but pelvis_free (docs/joint-restraints.md derives each number; a scenario
# can change them joint by joint in its own `joint_restraints:`, or drop them all with
# `occupant: {joint_restraints: none}`). Angles: the swing-twist decomposition of the joint's
# relative rotation, but at the hips and knees the Cardan angles of the ISB joint coordinate system
# (flexion, then ab/adduction about the floating axis, then rotation), which stay anatomical when
# the joint is flexed; signs are those of the segment axes (x anterior, y right, z head-to-toe):
#   flexion (about y, + tips the child's z axis forward): + is anatomical flexion at the shoulders,
#     elbows and hips, but EXTENSION at lumbar, lower_neck and head_neck (the child sits above the
#     joint) and knee flexion is negative;
#   lateral (about x): + tips the child's z towards -y (to the left): right-side abduction is -,
#     left-side abduction is +; twist (about z): + turns the child's x (anterior) towards +y.
# Sources of the ranges of motion (limits_deg, measured from standing, all axes parallel):
#   [A] AAOS (1965) "Joint Motion: Method of Measuring and Recording", as tabulated in Norkin & White,
#       "Measurement of Joint Motion", Table A.1: shoulder flexion 180 and abduction 180 (both capped
#       at 150 [E]: the 12-segment model has no shoulder girdle, and the swing decomposition is
#       singular at 180, which stop overtravel must not reach), extension 60, medial rotation 70,
#       lateral 90; elbow flexion 150, extension 0; pronation and supination 80.
#   [V] US VA Schedule for Rating Disabilities, 38 CFR 4.71a, normal ranges (Plates II, V):
#       hip flexion 125, extension 30, abduction 45, adduction 25, external rotation 60, internal 40;
#       knee flexion 140, extension 0; cervical spine flexion 45, extension 45, lateral 45,
#       rotation 80; thoracolumbar flexion 90, extension 30, lateral 30, rotation 30.
#   [K] Kefala et al. (2017), Med Sci Sports Exerc 49(11): knee varus-valgus rarely beyond 6 deg.
#   [E] estimates: the split of the cervical ranges between lower_neck and head_neck (flexion: [NB]), shoulder
#       adduction 40, knee twist +-15. The elbows are universal joints (flexion, then pronation
#       about the forearm): they have no lateral angle, so no lateral restraint.
# Elastic characteristics (N m/rad, or table_deg [[deg from the seated posture, resisting N m]]):
#   [RE] hip and knee flexion: the passive moments of Riener & Edrich (1999), J Biomech 32:539-544,
#        about the seated posture (hip 82, knee 70 deg), from scripts/passive_joint_tables.py;
#   [Do] lumbar flexion/extension: the passive extensor moment of Dolan, Mannion & Adams (1994),
#        J Biomech 27:1077-1085 (25 N m erect to 120 N m in full flexion, men), is 60 N m/rad over
#        the joint's 90-deg range, below the upper body's 79.6 N m/rad gravity gradient; so flexion is
#   [vD] 219: the stiffness, tone included, that gives the seated, pelvis-held upper body the ~1 Hz
#        natural frequency van Drunen et al. (2015), Exp Brain Res, doi:10.1007/s00221-014-4151-2,
#        identified (docs/joint-restraints.md);
#   [Ch] lumbar lateral bending 207: the flexion value times the ratio of lateral to flexion stiffness
#        with tone of Cholewicki, Simons & Radebold (2000), J Biomech 33:1377-1385 (left 1180, right
#        1191, flexion 1253 N m/rad; secondary copies); the passive 13 N m/rad cannot hold the trunk;
#   [He] knee varus/valgus 337: 15 N m opened the extended knee 2.3 deg (valgus) and 2.8 deg (varus)
#        in 30 healthy adults, Heesterbeek, Verdonschot & Wymenga (2008), The Knee 15:45-49;
#   [Ko] lumbar twist 19: Kosmopoulos et al. (2012), Open Spine J 4:1-4 (17.4 and 20.3 N m/rad);
#   [LM] knee twist 9.2: Louie & Mote (1987), J Biomech 20:281-300 (0.16 N m/deg, fewest active muscles);
#   [vdK] hip and knee flexion damping 3.3 and 0.08: the middle of the ranges van der Kooij et al.
#        (2022), IEEE TNSRE 30:1203-1212, identified in the swing phase of walking; the hip's 3.3 is
#        taken for its ab/adduction and rotation too (no measurement of those found);
#   [Am] hip ab/adduction: the passive moment of Amankwah, Triolo & Kirsch (2004), J Rehabil Res Dev
#        41:15-32 (able-bodied fit, secondary copy), at the seated hip flexion of 82 deg, about the
#        seated posture, over the measured 3 deg adduction to 35 deg abduction
#        (scripts/passive_joint_tables.py);
#   [Le] hip rotation 7.85: the mean of two studies of relaxed (EMG-silent) medial rotation over the
#        first 20 deg, Leite et al. (2012), Rev Bras Fisioter 16:414-421 (10.1) and Carvalhais et al.
#        (2011), Man Ther 16:240-245 (5.6) (values read in a secondary copy);
#   [DC] shoulder ab/adduction 5.47 and rotation 7.49, forearm pronation 0.756 N m/rad: the
#        upper-limb impedance of Davidson & Charles (2017), Ann Biomed Eng 45:1133-1147 (secondary
#        copy; the shoulder values are at zero held torque, about what the seated arm holds on those
#        axes: 0.41 and 0.24 N m); the pronation damping 0.021 is their rule, 0.028 s x stiffness;
#   swing_stop: the shoulders' elevation, capped at 150 deg in any plane as flexion and abduction
#        are (the per-axis limits alone let a flung arm pass between them, towards 180 deg);
#   neck lateral 25 per joint: Bishop et al. (1994), Clin Biomech 9:193-198 (< 10 N m over the
#        range: ~13 N m/rad for the whole neck, two joints in series);
#   [DB] neck twist 7.29 (lower_neck) and 8.91 (head_neck): the whole neck's passive axial rotation
#        stiffness, 0.07 N m/deg (4.0 N m/rad) in 74 adults, De Boe et al. (2016), Mains Libres,
#        split between the two joints in series in proportion to their ranges (44 and 36 deg);
#   [NB] neck flexion/extension (lower_neck, head_neck): the stiffening law, damping, flexion limits
#        (40 and 32 deg from the zero posture) and stops calibrated on the NBDL 15 g frontal volunteer
#        runs (Ewing & Thomas 1972; data: validation/data/nbdl-15g; docs/validation.md,
#        scenarios/nbdl-15g-frontal.yaml, written by scripts/tune_nbdl.py), with `neutral_deg: hold`: the spring holds the head against gravity
#        in the initial posture, as the calibration's neutral angle does (muscle tone);
#   [GO] elbow and shoulder flexion: the postural stiffness and viscosity of Gomi & Osu (1998), J
#        Neurosci 18:8965-8978, Tables 2 and 3 (read in secondary copies, docs/joint-restraints.md),
#        which rise with the torque a joint holds (elbow 8.67 + 6.18 |tau|, shoulder 10.80 + 3.18
#        |tau|), evaluated at the gravity moment each holds in the initial posture (`neutral_deg:
#        hold`; seated: 3.26 and 7.26 N m, so 28.8 and 33.9 N m/rad); the relaxed passive 0.40-1.8
#        of Wiegner & Watts (1986) cannot hold the forearm against gravity;
#   [ZW] knee varus/valgus damping 3.6: relaxed, knee straight, Zhang & Wang (2001), J Biomech
#        34:1107-1115 (9 men; secondary copy of the value);
#   [Li] shoulder damping 0.46 (flexion, plus [GO]'s rise with the held torque), 0.61 (ab/adduction),
#        0.33 (rotation): the at-rest values of Lipps et al. (2020), Ann Biomed Eng 48:2354 (arm
#        abducted 90 deg; secondary copy);
#   every elastic characteristic has a source above; the damping not cited (lumbar, the neck's
#   lateral and twist, knee twist; N m s/rad) and all stops but neck flexion (N m/rad, N m/rad^3)
#   are [E] estimates by the rules of docs/joint-restraints.md. neutral_deg: initial = the elastic parts are relaxed in the
#   scenario's initial posture; hold = they hold what the joint carries against gravity there.
joint_restraints:
  - joint: lumbar
    neutral_deg: initial
    flexion: {stiffness: 219, damping: 14, limits_deg: [-90, 30], stop_stiffness: 4560, stop_cubic: 150000}   # [vD]: the seated trunk's ~1 Hz; passive alone 60 [Do]
    lateral: {stiffness: 207, damping: 14, limits_deg: [-30, 30], stop_stiffness: 4560, stop_cubic: 150000}   # [vD] x [Ch]: flexion x the lateral/flexion ratio with tone, 1186/1253
    twist:   {stiffness: 19, damping: 2.1, limits_deg: [-30, 30], stop_stiffness: 4560, stop_cubic: 150000}   # [Ko]
  - joint: lower_neck
    neutral_deg: hold                 # [NB]: the elastic law holds the head against gravity in the initial posture
    flexion: {table_deg: [[0, 0.0], [10, 1.912], [20, 5.07], [30, 10.721], [40, 20.109], [60, 55.085]], damping: 4.5524, limits_deg: [-40, 20], stop_stiffness: 1303.8, stop_cubic: 39114.2}   # [NB]
    lateral: {stiffness: 25, damping: 0.96, limits_deg: [-35, 35], stop_stiffness: 358, stop_cubic: 11700}
    twist:   {stiffness: 7.29, damping: 0.23, limits_deg: [-44, 44], stop_stiffness: 358, stop_cubic: 11700}   # [DB]
  - joint: head_neck
    neutral_deg: hold                 # [NB]: the elastic law holds the head against gravity in the initial posture
    flexion: {table_deg: [[0, 0.0], [10, 1.803], [20, 4.781], [30, 10.109], [40, 18.962], [60, 51.942]], damping: 1.6, limits_deg: [-32, 25], stop_stiffness: 79.4, stop_cubic: 2382.0}   # [NB]
    lateral: {stiffness: 25, damping: 0.47, limits_deg: [-10, 10], stop_stiffness: 79.4, stop_cubic: 2610}
    twist:   {stiffness: 8.91, damping: 0.23, limits_deg: [-36, 36], stop_stiffness: 79.4, stop_cubic: 2610}   # [DB]
  - joint: shoulder_left
    neutral_deg: hold                 # [GO]: tone holds the arm against gravity in the initial posture
    swing_stop: {limit_deg: 150, stiffness: 625, cubic: 20500}   # elevation in any plane, as flexion and abduction [A], [E]
    flexion: {stiffness: {at_zero_torque: 10.80, per_torque_held: 3.18}, damping: {at_zero_torque: 0.46, per_torque_held: 0.095},
              limits_deg: [-60, 150], stop_stiffness: 625, stop_cubic: 20500}   # [GO] (33.9 at the 7.26 N m held seated); damping [Li] + [GO] rise
    lateral: {stiffness: 5.47, damping: 0.61, limits_deg: [-40, 150], stop_stiffness: 625, stop_cubic: 20500}   # [DC]; damping [Li]
    twist:   {stiffness: 7.49, damping: 0.33, limits_deg: [-90, 70], stop_stiffness: 625, stop_cubic: 20500}   # [DC]; damping [Li]
  - joint: elbow_left
    angles: coordinates               # angle1 = flexion, angle2 = pronation (regular at any flexion)
    neutral_deg: hold                 # [GO]: tone holds the forearm against gravity in the initial posture
    angle1: {stiffness: {at_zero_torque: 8.67, per_torque_held: 6.18}, damping: {at_zero_torque: 0.76, per_torque_held: 0.185},
             limits_deg: [0, 150], stop_stiffness: 190, stop_cubic: 6240}   # [GO] (28.8 at the 3.26 N m held seated)
    angle2:  {stiffness: 0.756, damping: 0.021, limits_deg: [-80, 80], stop_stiffness: 190, stop_cubic: 6240}   # pronation [DC]
  - joint: shoulder_right
    neutral_deg: hold                 # [GO]: tone holds the arm against gravity in the initial posture
    swing_stop: {limit_deg: 150, stiffness: 625, cubic: 20500}   # elevation in any plane, as flexion and abduction [A], [E]
    flexion: {stiffness: {at_zero_torque: 10.80, per_torque_held: 3.18}, damping: {at_zero_torque: 0.46, per_torque_held: 0.095},
              limits_deg: [-60, 150], stop_stiffness: 625, stop_cubic: 20500}   # [GO] (33.9 at the 7.26 N m held seated); damping [Li] + [GO] rise
    lateral: {stiffness: 5.47, damping: 0.61, limits_deg: [-150, 40], stop_stiffness: 625, stop_cubic: 20500}   # [DC]; damping [Li]
    twist:   {stiffness: 7.49, damping: 0.33, limits_deg: [-70, 90], stop_stiffness: 625, stop_cubic: 20500}   # [DC]; damping [Li]
  - joint: elbow_right
    angles: coordinates               # angle1 = flexion, angle2 = pronation (regular at any flexion)
    neutral_deg: hold                 # [GO]: tone holds the forearm against gravity in the initial posture
    angle1: {stiffness: {at_zero_torque: 8.67, per_torque_held: 6.18}, damping: {at_zero_torque: 0.76, per_torque_held: 0.185},
             limits_deg: [0, 150], stop_stiffness: 190, stop_cubic: 6240}   # [GO] (28.8 at the 3.26 N m held seated)
    angle2:  {stiffness: 0.756, damping: 0.021, limits_deg: [-80, 80], stop_stiffness: 190, stop_cubic: 6240}   # pronation [DC]
  - joint: hip_left
    angles: cardan                    # ISB joint coordinate system: anatomical at any flexion
    neutral_deg: initial
    flexion: {table_deg: [[-112, -41.63], [-107, -31.46], [-102, -24.44], [-97, -19.58], [-92, -16.21], [-87, -13.86], [-82, -12.20], [-77, -11.00], [-72, -10.12], [-67, -9.44], [-62, -8.89], [-57, -8.41], [-52, -7.97], [-47, -7.53], [-42, -7.08], [-37, -6.59], [-32, -6.04], [-27, -5.42], [-22, -4.71], [-17, -3.89], [-12, -2.95], [-7, -1.85], [-2, -0.57], [0, 0.00], [3, 0.92], [8, 2.65], [13, 4.66], [18, 7.01], [23, 9.74], [28, 12.93], [33, 16.63], [38, 20.95], [43, 25.98]],   # [RE]
              damping: 3.3, limits_deg: [-30, 125], stop_stiffness: 2730, stop_cubic: 89500}   # damping [vdK]
    lateral: {table_deg: [[-3, -3.42], [-2.5, -2.80], [0, 0.00], [2.5, 2.43], [5, 4.57], [7.5, 6.48], [10, 8.22], [12.5, 9.83], [15, 11.37], [17.5, 12.87], [20, 14.35], [22.5, 15.85], [25, 17.39], [27.5, 19.01], [30, 20.71], [32.5, 22.54], [35, 24.50]],   # [Am]
              damping: 3.3, limits_deg: [-25, 45], stop_stiffness: 2730, stop_cubic: 89500}   # damping [vdK]
    twist:   {stiffness: 7.85, damping: 3.3, limits_deg: [-60, 40], stop_stiffness: 2730, stop_cubic: 89500}   # [Le]; damping [vdK]
  - joint: knee_left
    angles: cardan                    # ISB joint coordinate system: anatomical at any flexion
    neutral_deg: initial
    flexion: {table_deg: [[-70, -9.33], [-65, -7.80], [-60, -6.58], [-55, -5.61], [-50, -4.82], [-45, -4.17], [-40, -3.62], [-35, -3.14], [-30, -2.71], [-25, -2.30], [-20, -1.90], [-15, -1.48], [-10, -1.04], [-5, -0.55], [0, 0.00], [5, 0.63], [10, 1.37], [15, 2.23], [20, 3.25], [25, 4.46], [30, 5.91], [35, 7.63], [40, 9.70], [45, 12.22], [50, 15.33], [55, 19.26], [60, 24.42], [65, 31.57], [70, 42.21], [75, 59.40]],   # [RE]
              damping: 0.08, limits_deg: [-140, 0], stop_stiffness: 614, stop_cubic: 20100}   # damping [vdK]
    lateral: {stiffness: 337, damping: 3.6, limits_deg: [-6, 6], stop_stiffness: 614, stop_cubic: 20100}   # [He]: 15 N m at 2.55 deg; damping [ZW]
    twist:   {stiffness: 9.2, damping: 0.23, limits_deg: [-15, 15], stop_stiffness: 614, stop_cubic: 20100}   # [LM]
  - joint: hip_right
    angles: cardan                    # ISB joint coordinate system: anatomical at any flexion
    neutral_deg: initial
    flexion: {table_deg: [[-112, -41.63], [-107, -31.46], [-102, -24.44], [-97, -19.58], [-92, -16.21], [-87, -13.86], [-82, -12.20], [-77, -11.00], [-72, -10.12], [-67, -9.44], [-62, -8.89], [-57, -8.41], [-52, -7.97], [-47, -7.53], [-42, -7.08], [-37, -6.59], [-32, -6.04], [-27, -5.42], [-22, -4.71], [-17, -3.89], [-12, -2.95], [-7, -1.85], [-2, -0.57], [0, 0.00], [3, 0.92], [8, 2.65], [13, 4.66], [18, 7.01], [23, 9.74], [28, 12.93], [33, 16.63], [38, 20.95], [43, 25.98]],   # [RE]
              damping: 3.3, limits_deg: [-30, 125], stop_stiffness: 2730, stop_cubic: 89500}   # damping [vdK]
    lateral: {table_deg: [[-35, -24.50], [-32.5, -22.54], [-30, -20.71], [-27.5, -19.01], [-25, -17.39], [-22.5, -15.85], [-20, -14.35], [-17.5, -12.87], [-15, -11.37], [-12.5, -9.83], [-10, -8.22], [-7.5, -6.48], [-5, -4.57], [-2.5, -2.43], [0, 0.00], [2.5, 2.80], [3, 3.42]],   # [Am]
              damping: 3.3, limits_deg: [-45, 25], stop_stiffness: 2730, stop_cubic: 89500}   # damping [vdK]
    twist:   {stiffness: 7.85, damping: 3.3, limits_deg: [-40, 60], stop_stiffness: 2730, stop_cubic: 89500}   # [Le]; damping [vdK]
  - joint: knee_right
    angles: cardan                    # ISB joint coordinate system: anatomical at any flexion
    neutral_deg: initial
    flexion: {table_deg: [[-70, -9.33], [-65, -7.80], [-60, -6.58], [-55, -5.61], [-50, -4.82], [-45, -4.17], [-40, -3.62], [-35, -3.14], [-30, -2.71], [-25, -2.30], [-20, -1.90], [-15, -1.48], [-10, -1.04], [-5, -0.55], [0, 0.00], [5, 0.63], [10, 1.37], [15, 2.23], [20, 3.25], [25, 4.46], [30, 5.91], [35, 7.63], [40, 9.70], [45, 12.22], [50, 15.33], [55, 19.26], [60, 24.42], [65, 31.57], [70, 42.21], [75, 59.40]],   # [RE]
              damping: 0.08, limits_deg: [-140, 0], stop_stiffness: 614, stop_cubic: 20100}   # damping [vdK]
    lateral: {stiffness: 337, damping: 3.6, limits_deg: [-6, 6], stop_stiffness: 614, stop_cubic: 20100}   # [He]: 15 N m at 2.55 deg; damping [ZW]
    twist:   {stiffness: 9.2, damping: 0.23, limits_deg: [-15, 15], stop_stiffness: 614, stop_cubic: 20100}   # [LM]
