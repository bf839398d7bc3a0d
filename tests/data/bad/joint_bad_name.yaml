# expect: 8: segments[1].joint.name: is not a valid name: use letters, digits, '_' and '-' (it becomes part of channel names)
# Item 6 of issue 18: joint names become channel names (joint_restraint.<joint>..., joint loads);
# fails before issue 18 (commit 63ae30c).
duration: 0.1
segments:
  - {name: torso, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
  - name: head
    joint: {type: ball, name: "neck\"pivot"}
    parent: torso
    mass: 1
    inertia: [0.01, 0.01, 0.01]
