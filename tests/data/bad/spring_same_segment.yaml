# expect: 5: springs[0]: both ends are on segment "head"; a spring within one rigid segment exerts no load
duration: 0.1
occupant: {builtin: ucin-50th-male}
springs:
  - name: loop
    from: {segment: head, point: [0, 0, 0]}
    to: {segment: head, point: [0.1, 0, 0]}
    length: 0.1
    stiffness: 100
