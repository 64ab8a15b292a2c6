#!/usr/bin/env python3
"""Reference values of E1(z), e^z E1(z) and P(z) = e^z [E1(z) + i pi sgn Im z] from mpmath.

Writes tests/unit/core/data/expint_reference.csv (columns re,im,e1_re,e1_im,e1s_re,e1s_im,p_re,p_im)
for tests/unit/core/expint_test.cpp. Usage:

    python3 tools/gen_expint_reference.py [output.csv] [--random N] [--seed S]

--random N appends N extra random points (log-uniform |z| in [1e-6, 1e4], uniform argument) for
denser development scans; the committed file is generated without it.

Conventions (same as core/include/seakeep/core/expint.hpp): principal branch, cut on the negative
real axis, the side of the cut chosen by the sign bit of Im z: E1(-x + 0.0 i) = -Ei(x) - i pi and
E1(-x - 0.0 i) = -Ei(x) + i pi. mpmath's e1 returns the +i0 value on the cut and does not keep a
signed zero, so points on the cut are computed from Ei directly. The inputs are written with
Python's shortest round-trip repr (so "-0.0" appears literally) and evaluated exactly as doubles.
"""
import math
import random
import sys

import mpmath as mp

DPS = 40
DIGITS = 32  # significant digits written for each value

mp.mp.dps = DPS


def signbit(v):
    return math.copysign(1.0, v) < 0


def e1(x, y):
    if y == 0.0 and x < 0.0:
        side = 1 if signbit(y) else -1  # -0.0: lower side, +i pi
        return -mp.ei(-mp.mpf(x)) + side * 1j * mp.pi
    return mp.e1(mp.mpc(x, y))


def e1_series(x, y):
    """Independent check for |z| <= 60: A&S 5.1.11 summed with enough guard digits for the
    cancellation (terms up to e^|z| against E1 ~ e^-x / |z|), on the side of the cut given by the
    sign of Im z."""
    r = math.hypot(x, y)
    with mp.workdps(DPS + int((r + x) / 2.3 + math.log10(r + 1)) + 15):
        z = mp.mpc(x, y)
        size = min(mp.mpf(1), abs(mp.exp(-z) / z))  # rough |E1|, for the stopping test
        term, total, n = mp.mpf(1), mp.mpf(0), 0
        while True:
            n += 1
            term *= -z / n
            total += term / n
            if abs(term) < mp.mpf(10) ** (-DPS - 10) * size and n > abs(z):
                break
        log_z = mp.log(z) if not (y == 0.0 and x < 0.0) else \
            mp.log(-z) + (-1 if signbit(y) else 1) * 1j * mp.pi
        return -mp.euler - log_z - total


def values(x, y):
    z = mp.mpc(x, y)
    f = e1(x, y)
    if abs(z) <= 60:  # cross-check mpmath's E1 independently
        g = e1_series(x, y)
        assert abs(g - f) <= mp.mpf(10) ** (-DPS + 6) * abs(f), (x, y, f, g)
    s = mp.exp(z) * f
    sgn = -1 if signbit(y) else 1
    if y == 0.0 and x < 0.0:
        p = -mp.exp(z) * mp.ei(-mp.mpf(x))  # real: -e^u Ei(-u)
    else:
        p = mp.exp(z) * (f + sgn * 1j * mp.pi)
    return f, s, p


def complex_zeros(count):
    """Zeros of P in the upper half plane, E1(u) + i pi = 0: Re u ~ -ln(pi |u|), Im u ~ 2 pi k."""
    zeros = []
    for k in range(1, count + 1):
        b = 2 * math.pi * k
        a = math.log(math.pi * b)
        for _ in range(5):
            b = 2 * math.pi * k - math.atan(a / b)
            a = math.log(math.pi * math.hypot(a, b))
        u = mp.mpc(-a, b)
        for _ in range(60):  # Newton with d/du E1 = -e^{-u}/u
            du = (mp.e1(u) + 1j * mp.pi) / (-mp.exp(-u) / u)
            u -= du
            if abs(du) < mp.mpf(10) ** (-DPS + 5):
                break
        zeros.append(u)
    return zeros


def polar(r, theta):
    return r * math.cos(theta), r * math.sin(theta)


def points(extra_random, seed):
    pts = []
    add = lambda x, y: pts.append((float(x), float(y)))

    # 1. Log-polar grid over the whole plane: |z| = 1e-6 ... 1e4 (3 per decade), 20 arguments
    #    (uniform in all four quadrants plus directions close to the cut).
    angles = [k * math.pi / 8 for k in range(-7, 9)]  # -7pi/8 ... pi (pi: negative axis, +0.0)
    angles += [math.pi - 1e-3, -(math.pi - 1e-3), math.pi - 1e-6, -(math.pi - 1e-6)]
    for i in range(31):
        r = 10.0 ** (-6 + i / 3.0)
        for t in angles:
            x, y = polar(r, t)
            if t == math.pi:
                x, y = -r, 0.0
            add(x, y)

    # 2. Negative real axis from both sides (+0.0 and -0.0) and close to it.
    for i in range(41):
        r = 10.0 ** (-6 + i * 0.25)
        add(-r, 0.0)
        add(-r, -0.0)
        if i % 2 == 0:
            for dy in (1e-8, -1e-8, 1e-3, -1e-3):
                add(-r, dy)

    # 3. Imaginary axis (x = +0.0 and -0.0).
    for i in range(21):
        r = 10.0 ** (-6 + i * 0.5)
        add(0.0, r)
        add(0.0, -r)
        add(-0.0, r)

    # 4. Region boundaries of core/src/expint.cpp, on both sides of each.
    def ring(r, args):
        for t in args:
            for f in (1 - 1e-9, 1 + 1e-9):
                add(*polar(r * f, t))
    left = [math.pi - a for a in (0.0, 0.05, 0.2, 0.5, 1.0, 1.5, 2.0, 2.6, 3.1)]
    for r in (2.0, 41.0, 2048.0):
        ring(r, left + [-a for a in left[1:]])
    for k in range(1, 18):  # bins of the continued-fraction table, r = 2^{1+k/4}
        ring(2.0 ** (1 + k / 4), [math.pi - 0.3, math.pi - 1.0, 1.0])
    bins = [(2.83, 5.31), (3.36, 5.62), (4.0, 5.96), (4.76, 6.68), (5.66, 5.96), (6.73, 5.62),
            (8.0, 4.47), (9.51, 3.98), (11.3, 3.98), (13.5, 2.66), (16.0, 2.37), (19.0, 1.41)]
    for r0, d0 in bins:  # d = |z| + Re z = d_min, at the start and the middle of each bin
        for r in (r0 * 1.001, r0 * 1.09):
            for d in (d0 * (1 - 1e-6), d0 * (1 + 1e-6)):
                x = d - r
                y = math.sqrt(d * (2 * r - d))
                add(x, y)
                add(x, -y)
    for j in (-24, -20, -13, -5, 0, 8, 17, 24, 30, 36, 40, 42, 43):  # Taylor disks about
        a = -(2.0 ** (j / 8))                                          # a = -2^{j/8}, radius 0.4|a|
        for t in (1.45, 1.7, -1.6):
            for f in (0.4 * (1 - 1e-6), 0.4 * (1 + 1e-6)):
                add(a + f * abs(a) * math.cos(t), f * abs(a) * math.sin(t))
    for y in (0.0, 0.01, -0.03):  # lower end of the Taylor nodes, x = -0.11
        add(-0.11 + 1e-9, y)
        add(-0.11 - 1e-9, y)

    # 5. The real zero u0 of P (Ei(x0) = 0), its Taylor patch |u - u0| = 0.01, and near points.
    u0 = float(-mp.findroot(mp.ei, 0.37))
    for du in (0.0, 1e-12, -1e-12, 1e-8, -1e-6, 1e-4, -1e-3, 0.0099, 0.0101, -0.0101):
        add(u0 + du, 0.0)
    for dy in (1e-10, -1e-6, 1e-3, 0.0099, 0.0101):
        add(u0, dy)
        add(u0 + 0.005, dy)

    # 6. The complex zeros of P (E1(u) = -i pi and conjugates) and the patches |u - u_j| = 1.
    for j, u in enumerate(complex_zeros(8)):
        for rad in ((1e-9, 1e-4, 0.01, 0.3, 0.999, 1.001) if j < 3 else (1e-6, 0.999, 1.001)):
            for t in (0.0, 2.0, 4.0):
                x, y = float(u.real) + rad * math.cos(t), float(u.imag) + rad * math.sin(t)
                add(x, y)
                if j % 2 == 0:
                    add(x, -y)

    # 7. Random points where the Green function lives: Re u <= 0, |u| in [0.1, 30].
    rng = random.Random(20240611)
    for _ in range(120):
        r = 10.0 ** rng.uniform(-1.0, math.log10(30.0))
        t = rng.uniform(math.pi / 2, 3 * math.pi / 2)
        add(*polar(r, t))

    rng = random.Random(seed)
    for _ in range(extra_random):
        r = 10.0 ** rng.uniform(-6.0, 4.0)
        add(*polar(r, rng.uniform(-math.pi, math.pi)))

    seen, unique = set(), []
    for x, y in pts:
        key = (repr(x), repr(y))
        if key not in seen and (x, y) != (0.0, 0.0):
            seen.add(key)
            unique.append((x, y))
    return unique


def main(argv):
    out = "tests/unit/core/data/expint_reference.csv"
    extra, seed = 0, 1
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--random":
            extra = int(args.pop(0))
        elif a == "--seed":
            seed = int(args.pop(0))
        else:
            out = a
    pts = points(extra, seed)
    fmt = lambda v: mp.nstr(v, DIGITS, strip_zeros=False, min_fixed=1, max_fixed=0)
    with open(out, "w") as f:
        f.write("# Reference values for tests/unit/core/expint_test.cpp, generated by\n")
        f.write("# tools/gen_expint_reference.py with mpmath %s at mp.dps = %d"
                " (%d significant digits written).\n" % (mp.__version__, DPS, DIGITS))
        f.write("# e1 = E1(z) (principal branch; Im z = -0.0 selects the lower side of the cut),\n")
        f.write("# e1s = e^z E1(z), p = e^z [E1(z) + i pi sgn(Im z)] with sgn(-0.0) = -1.\n")
        f.write("re,im,e1_re,e1_im,e1s_re,e1s_im,p_re,p_im\n")
        for x, y in pts:
            e, s, p = values(x, y)
            parts = (e.real, e.imag, s.real, s.imag, p.real, p.imag)
            row = [repr(x), repr(y)] + [fmt(v) for v in parts]
            f.write(",".join(row) + "\n")
    print("wrote %d points to %s" % (len(pts), out))


if __name__ == "__main__":
    main(sys.argv[1:])
