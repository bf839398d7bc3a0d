# expect: 6: vehicle.pulse.z.unit: unknowle.pulse.z.unit: unknown unit "deg" for channel z; expected one of: g, m/s^2, m/s, km/h, m, mm
  pulse:
, [20, 2]]}
segments:
  - name: box
    parent: vehicle
    joint: {type: free}
    mass: 1
    inertia: [0.01, 0.01, 0.01]
