# expect: 9: vehicle.pulse.x.resample: a step of 1e-300 ms over 80 ms gives 8e+301 samples; at most 
# Item 8 of issue 18: the sample count 8e301 was cast to size_t (undefined behaviour) and the pulse
# silently became zero; fails before issue 18 (commit 63ae30c).
duration: 0.1
vehicle:
  pulse:
    time_unit: ms
    x: {unit: g, points: [[0, 0], [40, -20], [80, 0]],
        resample: 1e-300}
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
