name: double_integrator
A: [[0, 1],
    [0, 0]]
B: [[0],
    [1]]
Q: [[1, 0],
    [0, 1]]
R: [[.nan]]
states: [x, v]
inputs: [f]
