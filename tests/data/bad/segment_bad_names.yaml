# expect: 8: segments[0].name: "upper torso" is not a valid name: use letters, digits, '_' and '-' (it becomes part of channel names)
# expect: 9: segments[1].name: "a,b" is not a valid name
# expect: 10: segments[2].name: ".hidden" is not a valid name
# expect: 11: segments[3].name: "x/y" is not a valid name
# Item 6 of issue 18: segment names become channel names and file names; fails before issue 18 (commit 63ae30c).
duration: 0.1
segments:
  - {name: upper torso, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
  - {name: "a,b", parent: upper torso, joint: {type: ball}, mass: 1, inertia: [0.01, 0.01, 0.01]}
  - {name: .hidden, parent: "a,b", joint: {type: ball}, mass: 1, inertia: [0.01, 0.01, 0.01]}
  - {name: x/y, parent: .hidden, joint: {type: ball}, mass: 1, inertia: [0.01, 0.01, 0.01]}
