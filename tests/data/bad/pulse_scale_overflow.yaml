# expect: 9: vehicle.pulse.x: value at t = 0.01 s is not finite after the unit and `scale` (overflow)
# expect: 10: vehicle.pulse.rx: peak angular acceleration 1e+300 rad/s^2 (at t = 0.01 s) exceeds
# expect: 11: vehicle.pulse.ry: value at t = 0.01 s is not finite after the unit and `scale`
# Item 14 of issue 18: a displacement scaled to infinity became a NaN pulse, an angular pulse had no
# bound; fails before issue 18 (commit 63ae30c).
duration: 0.1
vehicle:
  pulse:
    x: {unit: m, scale: 1e308, points: [[0, 0], [0.01, 2], [0.02, 5], [0.03, 6]]}
    rx: {unit: rad/s^2, points: [[0, 0], [0.01, 1e300], [0.02, 0]]}
    ry: {unit: deg/s^2, scale: 1e308, points: [[0, 0], [0.01, 1e10], [0.02, 0]]}
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
