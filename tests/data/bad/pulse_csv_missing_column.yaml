# expect: 5: vehicle.pulse.y.csv: CSV file "../scenarios/pulse.csv" has no column "ay" in its header row (line 1); did you mean "ax"? expected a header row of column names, then rows of numbers
duration: 0.1
vehicle:
  pulse:
    y: {unit: g, csv: ../scenarios/pulse.csv, column: ay}
segments:
  - name: box
    parent: vehicle
    joint: {type: free}
    mass: 1
    inertia: [0.01, 0.01, 0.01]
