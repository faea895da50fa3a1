"""The coefficients of gonio's arctangent polynomial (src/geometry/atan.rs).

For |t| <= tan(pi/8), atan t = t + t*s*P(s) with s = t*t. P is the Chebyshev
fit of degree 10 of (atan t - t)/t^3 over s in [0, tan^2(pi/8)], computed in
60-digit arithmetic; its error there is 3e-17. The script prints the
coefficients, lowest first, as the Rust constant, then checks the reduced
arctangent as the Rust code evaluates it (in IEEE doubles, the same operations
in the same order) against the 60-digit atan at 200 000 random ratios in
[0, 1], and prints the worst error in ulps.

    python3 -m pip install mpmath
    python3 docs/atan_coefficients.py
    python3 docs/atan_coefficients.py --check   # what CI runs (.ci/run)

With --check it prints nothing on success and exits 1 when the constants in
the Rust source differ from the fit or the worst error exceeds 3 ulp.
"""

import math
import pathlib
import random
import sys

import mpmath as mp

mp.mp.dps = 60
A = mp.sqrt(2) - 1  # tan(pi/8)


def remainder(s):
    """(atan t - t)/t^3 at s = t^2."""
    if s == 0:
        return mp.mpf(-1) / 3
    t = mp.sqrt(s)
    return (mp.atan(t) - t) / (s * t)


poly, error = mp.chebyfit(remainder, [0, A * A], 11, error=True)
c = [float(v) for v in reversed(poly)]


def atan_ratio(n, d):
    """The Rust `atan_ratio`, operation for operation."""
    big = n > float(A) * d
    nn, dd = (n - d, n + d) if big else (n, d)
    t = nn / dd
    s = t * t
    s2 = s * s
    s4 = s2 * s2
    s8 = s4 * s4
    q0 = (c[0] + s * c[1]) + s2 * (c[2] + s * c[3])
    q1 = (c[4] + s * c[5]) + s2 * (c[6] + s * c[7])
    q2 = (c[8] + s * c[9]) + s2 * c[10]
    p = (q0 + s4 * q1) + s8 * q2
    at = t + (t * s) * p
    return (math.pi / 4 if big else 0.0) + at


rust = [f"const TAN_PI_8: f64 = {float(A)!r};", "const ATAN_P: [f64; 11] = ["]
rust += [f"    {v!r}," for v in c] + ["];"]

rng = random.Random(7)
worst = 0.0
for _ in range(200_000):
    d = rng.uniform(1e-3, 10.0)
    n = d * rng.random()
    exact = mp.atan(mp.mpf(n) / mp.mpf(d))
    err = abs(float(mp.mpf(atan_ratio(n, d)) - exact)) / math.ulp(float(exact))
    worst = max(worst, err)

if "--check" in sys.argv[1:]:
    source = pathlib.Path(__file__).resolve().parent.parent / "src/geometry/atan.rs"
    text = source.read_text(encoding="utf-8")
    missing = [line for line in rust if line not in text.splitlines()]
    for line in missing:
        print(f"error: {source}: a constant differs from the fit; expected: {line.strip()}")
    if worst > 3.0:
        print(f"error: the reduced arctangent is off by {worst:.2f} ulp (more than 3)")
    if missing or worst > 3.0:
        sys.exit(1)
    sys.exit(0)

print(f"// fit error {float(error):.1e}")
print("\n".join(rust))
print(f"// worst error of atan(n/d), 0 <= n <= d: {worst:.2f} ulp")
