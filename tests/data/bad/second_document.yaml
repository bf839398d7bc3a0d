# expect: 7: : a second YAML document (after `---`) is not read; a scenario file holds one document
# Item 14 of issue 18: the second document was silently ignored; fails before issue 18 (commit 63ae30c).
duration: 0.1
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
---
duration: 0.2
