# expect: 11: belts[0].points[1]: coincides with points[0] on the pose the belt is fitted to
# expect: 3: titel: unknown key
titel: a typo elsewhere
duration: 0.1
segments:
  - {name: torso, parent: vehicle, joint: {type: free}, mass: 30, inertia: [1, 1, 1]}
belts:
  - name: b
    points:
      - {vehicle: [0.1, 0, 0]}
      - {segment: torso, point: [0.1, 0, 0]}
      - {vehicle: [-0.3, 0.3, 0.2]}
    stiffness: 1.0e5
