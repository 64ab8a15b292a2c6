#!/usr/bin/env python3
"""Reference values of Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)) from mpmath.

H_n = H_n^(2) = J_n - i Y_n (time factor e^{+i omega t}); k = omega b / U on the semi-chord.
Writes tests/validation/data/theodorsen_mpmath.csv (columns k,re,im, 25 significant digits) for
tests/unit/foils/theodorsen_test.cpp. The k values are written with Python's shortest round-trip
repr and evaluated exactly as doubles. Usage:

    python3 tools/gen_theodorsen_reference.py [output.csv]
"""
import sys

import mpmath as mp

mp.mp.dps = 40

KS = [1e-6, 1e-4, 1e-3, 0.005, 0.01, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0,
      7.5, 10.0, 20.0, 50.0, 100.0, 1000.0]


def theodorsen(k):
    x = mp.mpf(k)  # the exact binary value of the double
    h0 = mp.hankel2(0, x)
    h1 = mp.hankel2(1, x)
    return h1 / (h1 + 1j * h0)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "tests/validation/data/theodorsen_mpmath.csv"
    with open(out, "w") as f:
        f.write("# Theodorsen C(k) = H1^(2)(k) / (H1^(2)(k) + i H0^(2)(k)), mpmath %s, %d digits "
                "(tools/gen_theodorsen_reference.py)\n" % (mp.__version__, mp.mp.dps))
        f.write("k,re,im\n")
        for k in KS:
            c = theodorsen(k)
            f.write("%r,%s,%s\n" % (k, mp.nstr(c.real, 25), mp.nstr(c.imag, 25)))


if __name__ == "__main__":
    main()
