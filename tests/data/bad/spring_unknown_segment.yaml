# expect: 6: springs[0].from.segment: unknown segment "haed"; did you mean "head"?
duration: 0.1
occupant: {builtin: ucin-50th-male}
springs:
  - name: tether
    from: {segment: haed, point: [0, 0, 0]}
    to: {vehicle: [0, 0, 0]}
    length: 0.1
    stiffness: 100
