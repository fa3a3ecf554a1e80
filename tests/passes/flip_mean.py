#!/usr/bin/env python3
"""Mean NVIDIA FLIP (LDR, sRGB inputs, its default viewing conditions) between a
reference PNG and a test PNG over the reference's reflector mask eroded by 2 px
(a 5x5 square) and, when given, the test's mask; also the mean absolute error
per channel there. Measuring only, not a build or test dependency:
  pip install flip-evaluator numpy pillow
usage: flip_mean.py REFERENCE.png REFERENCE_MASK.png TEST.png [TEST_MASK.png]
prints: flip <mean> mae <mean> px <pixels measured>"""
import sys

import flip_evaluator
import numpy as np
from PIL import Image


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float32) / 255.0


def mask(path):
    return np.asarray(Image.open(path).convert("L")) > 127


def eroded(m, radius):
    # A pixel stays where its whole square of neighbours is in the mask; the
    # border wraps, which is harmless for a reflector away from the border.
    out = m.copy()
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            out &= np.roll(np.roll(m, dy, 0), dx, 1)
    return out


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    reference, test = rgb(argv[1]), rgb(argv[3])
    if reference.shape != test.shape:
        sys.exit(f"flip_mean.py: {argv[3]}: {test.shape[1]}x{test.shape[0]}, the reference is "
                 f"{reference.shape[1]}x{reference.shape[0]}")
    measured = eroded(mask(argv[2]), 2)
    if len(argv) == 5:
        measured &= mask(argv[4])
    if not measured.any():
        sys.exit(f"flip_mean.py: {argv[2]}: no reflector pixel left after the erosion")
    error = flip_evaluator.evaluate(reference, test, "LDR", applyMagma=False)[0]
    error = np.asarray(error).reshape(reference.shape[:2])
    absolute = np.abs(reference - test).mean(axis=2)
    print(f"flip {error[measured].mean():.4f} mae {absolute[measured].mean():.4f} px {int(measured.sum())}")


if __name__ == "__main__":
    main(sys.argv)
