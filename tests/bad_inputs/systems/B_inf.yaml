name: double_integrator
A: [[0, 1],
    [0, 0]]
B: [[0],
    [.inf]]
Q: [[1, 0],
    [0, 1]]
R: [[1]]
states: [x, v]
inputs: [f]
