# expect: 11: belts[0].pretensioner.length: retracts 3.0000 m of a webbing only
duration: 0.1
segments:
  - {name: torso, parent: vehicle, joint: {type: free}, mass: 30, inertia: [1, 1, 1]}
belts:
  - name: b
    points:
      - {vehicle: [-0.3, 0, -0.5]}
      - {segment: torso, point: [0.1, 0, 0]}
    stiffness: 1.0e5
    pretensioner: {start: 0.0, duration: 0.01, length: 3}
