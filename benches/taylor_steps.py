"""How long a step a Taylor method of high order could take on the paper's chain, from the
Taylor coefficients of the simulated state (README, the chain's cost). Not part of the test
suite; needs only Python and the release binary:

    cargo build --release && python3 benches/taylor_steps.py [TIME] [ORDER]

The state of balls 35..75 at TIME (default 60, when the crest is near ball 51) is read from
`solitary simulate --series` with a snapshot there, so that the integration lands on TIME and
the values are integrated ones, not interpolated: velocities, and compressions from the
contact forces (exact where the positions' difference would cancel). The coefficients follow from the chain's
equations, x_c' = v_{c-1} - v_c and v_j' = F(x_j) - F(x_{j+1}) with F(x) = x^(3/2), by the
power rule's recurrence for F. A step h keeps a component to a tolerance when its last
coefficient times h^ORDER is below it.
"""
import csv
import io
import subprocess
import sys

TIME = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
ORDER = int(sys.argv[2]) if len(sys.argv) > 2 else 20
BALLS = list(range(35, 76))
ALPHA = 1.5

out = subprocess.run(
    ["target/release/solitary", "simulate", "--series", ",".join(map(str, BALLS)),
     "--series-times", str(TIME), "--snapshot", str(TIME)],
    capture_output=True, text=True, check=True).stdout
table = list(csv.reader(io.StringIO(out[out.index("t,energy"):])))
state = dict(zip(table[0], map(float, table[1])))

compression = lambda f: f ** (1 / ALPHA) if f > 0 else 0.0
x0 = [compression(state[f"f_behind{j}"]) for j in BALLS]
x0.append(compression(state[f"f_ahead{BALLS[-1]}"]))
v0 = [state[f"v{j}"] for j in BALLS]

nb, nc, K = len(BALLS), len(BALLS) + 1, ORDER
X = [[x] + [0.0] * K for x in x0]
V = [[v] + [0.0] * K for v in v0]
F = [[0.0] * (K + 1) for _ in range(nc)]
for k in range(K + 1):
    for c in range(nc):
        x = X[c]
        if x[0] == 0.0:
            continue
        if k == 0:
            F[c][0] = x[0] ** ALPHA
        else:
            s = sum((ALPHA * (k - i) - i) * x[k - i] * F[c][i] for i in range(k))
            F[c][k] = s / (k * x[0])
    if k == K:
        break
    for c in range(nc):
        behind = V[c - 1][k] if c > 0 else 0.0
        ahead = V[c][k] if c < nb else 0.0
        X[c][k + 1] = (behind - ahead) / (k + 1)
    for j in range(nb):
        V[j][k + 1] = (F[j][k] - F[j + 1][k]) / (k + 1)

components = [(f"v{b}", V[j]) for j, b in enumerate(BALLS)]
components += [(f"x{BALLS[0] + c - 1}|{BALLS[0] + c}", X[c]) for c in range(nc)]


def step(c, tolerance):
    return (tolerance / abs(c[K])) ** (1 / K) if c[K] else float("inf")


print(f"state at t = {TIME}, Taylor order {K}")
absolute = min((step(c, 1e-14), name) for name, c in components)
print(f"absolute error 1e-14 (as the integrator's tolerance): step {absolute[0]:.3f}, set by {absolute[1]}")
for relative in (1e-3, 1e-8):
    limits = sorted((step(c, relative * abs(c[0])), name, c[0]) for name, c in components if c[0])
    h, name, value = limits[0]
    print(f"relative error {relative:.0e} in every component: step {h:.3f}, set by {name} = {value:.1e}")
for j, b in enumerate(BALLS):
    if V[j][0] and abs(V[j][0]) < 1e-3 and b > 51:
        print(f"  ahead of the crest: ball {b}, v = {V[j][0]:.1e}, v'/v = {V[j][1] / V[j][0]:.1f}")
