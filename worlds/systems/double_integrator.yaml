# The double integrator x'' = f (position x, velocity v, force per unit mass f)
# with unit weights: J = int (x^2 + v^2 + f^2) dt.
#
# Closed form (the CARE A'S + SA - SBB'S + Q = 0 solved by hand, S = [[a, b],
# [b, c]]: b^2 = 1, a = b c, c^2 = 2 b + 1):
#   S = [[sqrt(3), 1], [1, sqrt(3)]],  K = B'S = [1, sqrt(3)],
#   closed-loop poles -sqrt(3)/2 +- i/2 (wn = 1 rad/s, zeta = sqrt(3)/2).
#
#   aerobullet lqr worlds/systems/double_integrator.yaml [--json]
#   aerobullet lqr worlds/systems/double_integrator.yaml --discrete --dt 0.1
name: double_integrator
A: [[0, 1],
    [0, 0]]
B: [[0],
    [1]]
Q: [[1, 0],
    [0, 1]]
R: [[1]]
states: [x, v]
inputs: [f]
