#!/usr/bin/env python3
"""The volume a neighbour walk of mps::CellGrid scans, in units of the sphere of radius r_e.

For a point placed uniformly at random in its cell, this counts the volume of the cells the walk
scans: with k cells per r_e (numerics.cells_per_re), the (2k + 1)^D cells around the point's own,
or (clipped) only the rows across the other axes that the sphere meets and, in each row, the cells
its chord meets, as core/include/wcmps/mps/cell_grid.hpp does for k >= 2. The candidates a walk
tests per neighbour found are this volume over the sphere's (the particles are uniform). Any
Python 3; no third-party module.

    python3 bench/cell_scan_volume.py [SAMPLES]
"""
import itertools
import math
import random
import sys


def scanned_volume(dim, k, clipped, samples, rng):
    width = 1.0 / k  # in units of r_e
    total = 0.0
    for _ in range(samples):
        x = [rng.random() * width for _ in range(dim)]
        volume = 0.0
        for offsets in itertools.product(range(-k, k + 1), repeat=dim - 1):
            gap2 = 0.0
            for axis, o in enumerate(offsets, 1):
                gap = x[axis] - (o + 1) * width if o < 0 else (o * width - x[axis] if o > 0 else 0.0)
                gap2 += gap * gap
            if clipped and gap2 >= 1.0:
                continue
            if clipped:
                h = math.sqrt(1.0 - gap2)
                first = max(math.floor((x[0] - h) / width), -k)
                last = min(math.floor((x[0] + h) / width), k)
                cells = last - first + 1
            else:
                cells = 2 * k + 1
            volume += cells * width**dim
        total += volume
    return total / samples


def main():
    samples = int(sys.argv[1]) if len(sys.argv) > 1 else 4000
    rng = random.Random(1)
    print("D  cells per r_e  walk      scanned / sphere")
    for dim in (2, 3):
        sphere = math.pi if dim == 2 else 4.0 / 3.0 * math.pi
        for k in (1, 2, 3):
            for clipped in (False, True):
                v = scanned_volume(dim, k, clipped, samples, rng)
                print(f"{dim}  {k:13d}  {'clipped' if clipped else 'whole  '}   {v / sphere:6.2f}")


if __name__ == "__main__":
    main()
