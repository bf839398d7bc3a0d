# expect: 6: integrator.max_step: 1e-13 s is below the smallest step the integrator takes, 1e-12 s
# Item 14 of issue 18: today the run fails with a bare "Dopri5: need 0 < h_min <= h_max"; fails
# before issue 18 (commit 63ae30c).
duration: 0.1
integrator:
  max_step: 1e-13
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
