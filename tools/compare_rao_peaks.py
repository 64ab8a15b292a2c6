#!/usr/bin/env python3
"""Peak RAO amplitudes of two `seakeep rao` output folders side by side (e.g. foils up / down).

    python3 tools/compare_rao_peaks.py OUT_A OUT_B [--label-a up] [--label-b down]

Prints a Markdown table: speed, heading, mode, peak amplitude and its wave frequency in each
folder, and the ratio B / A (heave m/m, roll and pitch rad/m, per unit wave amplitude).
"""
import argparse
import csv
import os


def peaks(folder):
    out = {}
    with open(os.path.join(folder, "rao.csv")) as f:
        for row in csv.DictReader(f):
            key = (float(row["speed"]), float(row["heading"]), row["mode"])
            a, w = float(row["amplitude"]), float(row["omega"])
            if key not in out or a > out[key][0]:
                out[key] = (a, w)
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--label-a", default="A")
    p.add_argument("--label-b", default="B")
    p.add_argument("--modes", default="heave,roll,pitch")
    args = p.parse_args()
    pa, pb = peaks(args.a), peaks(args.b)
    print("| speed m/s | heading deg | mode | peak %s | at omega | peak %s | at omega | %s / %s |"
          % (args.label_a, args.label_b, args.label_b, args.label_a))
    print("|---|---|---|---|---|---|---|---|")
    for key in sorted(pa):
        if key[2] not in args.modes.split(","):
            continue
        (a, wa), (b, wb) = pa[key], pb[key]
        if a < 1e-6 and b < 1e-6:
            continue  # zero by symmetry (roll in head seas)
        ratio = "%.3f" % (b / a) if a >= 1e-6 else "(A zero by symmetry)"
        print("| %g | %g | %s | %.4g | %g | %.4g | %g | %s |" % (key[0], key[1], key[2], a, wa, b, wb, ratio))


if __name__ == "__main__":
    main()
