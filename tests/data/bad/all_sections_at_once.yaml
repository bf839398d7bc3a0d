# expect: 14: titel: unknown key "titel"; did you mean `title`?
# expect: 15: output.ratee: unknown key "ratee"; did you mean `rate`?
# expect: 23: joint_restraints[0].flexion.stiffness: expected a non-negative number (>= 0), found -5
# expect: 28: seat.springs[0].law.stiffness: expected a positive number (> 0), found -2.0e4
# expect: 34: belts[0].stiffness: expected a positive number (> 0), found -1.0e5
# expect: 36: planes[0].law.stiffness: expected a positive number (> 0), found -2e5
# expect: 38: contacts[0].segments[1]: a contact pair needs two different segments; "head" is given twice
# expect: 40: injury.femur: unknown key
# expect: 41: output_typo: unknown key "output_typo"
# expect: 43: plots[0].y[0]: unknown channel "torso.cg.pos.veh.q"; did you mean "torso.cg.pos.veh.x"?
# Item 13 of issue 18: a misspelt top-level key or output key hid every error of the force
# elements, injury and plots; fails before issue 18 (commit 63ae30c).
duration: 0.1
titel: all at once
output: {ratee: 5}
segments:
  - {name: torso, parent: vehicle, joint: {type: free}, mass: 30, inertia: [1, 1, 1],
     shape: {type: ellipsoid, semi_axes: [0.1, 0.1, 0.2]}}
  - {name: head, parent: torso, joint: {type: ball, name: neck, parent_point: [0, 0, -0.3]}, mass: 4,
     inertia: [0.02, 0.02, 0.02], shape: {type: ellipsoid, semi_axes: [0.1, 0.08, 0.1]}}
joint_restraints:
  - joint: neck
    flexion: {stiffness: -5}
seat:
  surfaces:
    - {name: pan, point: [0, 0, 0.1], normal: [0, 0, -1]}
  springs:
    - {name: tail, segment: torso, point: [0, 0, 0.1], surface: pan, law: {stiffness: -2.0e4}}
belts:
  - name: b
    points:
      - {vehicle: [-0.3, 0, -0.5]}
      - {segment: torso, point: [0.1, 0, 0]}
    stiffness: -1.0e5
planes:
  - {name: dash, point: [0.7, 0, -0.3], normal: [-1, 0, 0], law: {stiffness: -2e5}}
contacts:
  - {name: chin, segments: [head, head], law: {stiffness: 5e4}}
injury:
  femur: hip_left
output_typo: 1
plots:
  - {name: p, y: [torso.cg.pos.veh.q]}
