# expect: 9: springs[0].stiffness:
# expect: 6: springs[0].length: missing required key `length`
duration: 0.1
occupant: {builtin: ucin-50th-male}
springs:
  - name: tether
    from: {segment: head, point: [0, 0, 0]}
    to: {vehicle: [0, 0, 0]}
    stiffness: -100
