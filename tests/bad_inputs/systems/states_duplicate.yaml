name: double_integrator
A: [[0, 1],
    [0, 0]]
B: [[0],
    [1]]
Q: [[1, 0],
    [0, 1]]
R: [[1]]
states: [x, x]
inputs: [f]
