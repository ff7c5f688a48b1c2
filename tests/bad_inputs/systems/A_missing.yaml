name: double_integrator
B: [[0],
    [1]]
Q: [[1, 0],
    [0, 1]]
R: [[1]]
states: [x, v]
inputs: [f]
