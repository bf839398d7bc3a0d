# expect: 5: duration: 1e+300 s at output.rate 10000 Hz gives 1e+304 output samples, more than a count can hold (2^53)
# Item 8 of issue 18: the sample count was cast to long (undefined behaviour) by the run; fails
# before issue 18 (commit 63ae30c).
title: too long
duration: 1e300
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
