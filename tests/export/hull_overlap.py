#!/usr/bin/env python3
"""nutate tests: the hull's pixels in two images of the same run at the same instant (nutate's
still and the HTML viewer's screenshot, both with everything but the hull hidden by --set keys):
a pixel is the hull's where it differs from its row's background (the median of the row's 16
outermost pixels, 8 a side: a vertical gradient) by more than THRESHOLD in a channel, after a 3x3
opening that drops the 1 px ground grid and a closing that keeps thin dark marks on the hull. Prints the two counts and intersection over union;
exits 1 when IoU < MIN (default 0.90). Writes the two masks and their overlap when OUT is given.

  hull_overlap.py STILL.png SHOT.png [--min 0.9] [--threshold 40] [--out OVERLAP.png]
"""
import argparse
import sys

import numpy as np
from PIL import Image


def mask(path, threshold):
    a = np.asarray(Image.open(path).convert("RGB")).astype(np.int32)
    edge = np.concatenate([a[:, :8], a[:, -8:]], axis=1)
    bg = np.median(edge, axis=1)[:, None, :]
    m = (np.abs(a - bg).max(axis=2) > threshold)
    # erode (and) or dilate (or) with a 3x3 square
    def shift_all(x, op):
        p = np.pad(x, 1, constant_values=False)
        out = p[1:-1, 1:-1].copy()
        for dy in (0, 1, 2):
            for dx in (0, 1, 2):
                out = op(out, p[dy:dy + x.shape[0], dx:dx + x.shape[1]])
        return out
    m = shift_all(shift_all(m, np.logical_and), np.logical_or)  # opening: the grid goes
    return shift_all(shift_all(m, np.logical_or), np.logical_and)  # closing: a dark belt stays in


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("still")
    ap.add_argument("shot")
    ap.add_argument("--min", type=float, default=0.90)
    ap.add_argument("--threshold", type=int, default=40)
    ap.add_argument("--out")
    o = ap.parse_args()
    a, b = mask(o.still, o.threshold), mask(o.shot, o.threshold)
    if a.shape != b.shape:
        print(f"sizes differ: {a.shape[::-1]} and {b.shape[::-1]}")
        return 1
    inter, union = np.logical_and(a, b).sum(), np.logical_or(a, b).sum()
    iou = inter / union if union else 0.0
    print(f"hull pixels: still {a.sum()}, page {b.sum()}, both {inter}, either {union}: IoU {iou:.4f} (min {o.min})")
    if o.out:
        img = np.zeros(a.shape + (3,), np.uint8)
        img[a & ~b] = (255, 80, 80)    # the still's only: red
        img[b & ~a] = (80, 160, 255)   # the page's only: blue
        img[a & b] = (235, 235, 235)   # both: white
        Image.fromarray(img).save(o.out)
    if a.sum() < 200:
        print("too few hull pixels in the still to compare")
        return 1
    return 0 if iou >= o.min else 1


if __name__ == "__main__":
    sys.exit(main())
