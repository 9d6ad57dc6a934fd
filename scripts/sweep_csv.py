"""What the sweep scripts share: reading OUT/sweep.csv of a `wcmps sweep` (docs/sweep.md).

Standard library only (any python3); imported by sweep_table.py, sweep_order.py and
sweep_spread.py from their own folder.
"""
import csv
import math
import os
import sys


def number(text):
    """A sweep.csv cell as a float; nan for an empty or non-numeric one."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_rows(out, prog):
    """OUT/sweep.csv as a list of dicts, or None after a one-line message naming PROG and the error."""
    path = os.path.join(out, "sweep.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, csv.Error) as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return None
    return rows
