# expect: 6: segments[0].mass: expected a number of magnitude at least 2.225073859e-308 or 0, found 1e-310 (a subnormal number)
# Item 14 of issue 18: a subnormal mass passed as positive; fails before issue 18 (commit 63ae30c).
duration: 0.1
segments:
  - name: box
    mass: 1e-310
    parent: vehicle
    joint: {type: free}
    inertia: [0.01, 0.01, 0.01]
