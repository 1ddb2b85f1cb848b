#!/usr/bin/env python3
"""Checks gaitcam's chord DXF files (`*_chords.dxf`) with ezdxf, a reader independent of gaitcam.

Usage: check_chord_dxf.py TOLERANCE DIR...

For every `hip_cam_<leg>_<units>_chords.dxf` in the folders: the strict reader loads it and its audit
finds no error; layer CAM-GROOVE holds exactly two closed LWPOLYLINEs with every bulge 0 (straight
chords only); and every exact flank point of the cam's `_points.csv` beside it (inner flank on the inner
polyline, outer on the outer) lies within TOLERANCE (drawing units) of its polyline. That distance is
the chord error at those points: the vertices lie on the exact flank, the CSV points lie between them.

Exit status 0 when every file passes, 1 when one fails, 2 when ezdxf is missing.
"""
import csv
import math
import pathlib
import sys

try:
    import ezdxf
except ImportError:
    print("ezdxf is not installed (python3 -m pip install ezdxf)")
    sys.exit(2)


def distance_to_segment(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    u = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2))
    return math.hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy)


def distance_to_polyline(p, vertices):
    n = len(vertices)
    return min(distance_to_segment(p, vertices[i], vertices[(i + 1) % n]) for i in range(n))


def area(vertices):
    n = len(vertices)
    return 0.5 * sum(vertices[i][0] * vertices[(i + 1) % n][1] - vertices[(i + 1) % n][0] * vertices[i][1]
                     for i in range(n))


def check(path, tolerance):
    problems = []
    doc = ezdxf.readfile(str(path))
    audit = doc.audit()
    if audit.has_errors:
        problems.append(f"audit errors: {[str(e) for e in audit.errors]}")
    groove = list(doc.modelspace().query('LWPOLYLINE[layer=="CAM-GROOVE"]'))
    if len(groove) != 2:
        return problems + [f"{len(groove)} LWPOLYLINEs on CAM-GROOVE, expected 2"]
    flanks = []
    for poly in groove:
        if not poly.closed:
            problems.append("a groove polyline is not closed")
        points = poly.get_points("xyb")
        if any(b != 0 for _, _, b in points):
            problems.append("a groove polyline has a bulge (an arc), expected chords only")
        flanks.append([(x, y) for x, y, _ in points])
    inner, outer = sorted(flanks, key=lambda v: abs(area(v)))
    csv_path = path.with_name(path.name.replace("_chords.dxf", "_points.csv"))
    units = path.stem.split("_")[3]
    worst = 0.0
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            for name, vertices in (("inner", inner), ("outer", outer)):
                p = (float(row[f"{name}_flank_x_{units}"]), float(row[f"{name}_flank_y_{units}"]))
                worst = max(worst, distance_to_polyline(p, vertices))
    if worst > tolerance:
        problems.append(f"flank point {worst:.3e} from the chords, tolerance {tolerance}")
    print(f"{path.name}: {len(inner)} + {len(outer)} chords, largest chord error at the CSV points {worst:.3e} {units}")
    return problems


def main():
    tolerance = float(sys.argv[1])
    files = sorted(p for d in sys.argv[2:] for p in pathlib.Path(d).glob("*_chords.dxf"))
    failed = 0
    for path in files:
        problems = check(path, tolerance)
        for p in problems:
            print(f"{path.name}: FAIL: {p}")
        failed += bool(problems)
    print(f"{len(files) - failed} of {len(files)} chord DXF files pass")
    sys.exit(1 if failed or not files else 0)


if __name__ == "__main__":
    main()
