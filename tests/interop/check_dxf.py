#!/usr/bin/env python3
"""Check gaitcam's DXF cam drawings with a second, independent reader: ezdxf.

Usage: check_dxf.py [--expect EXPECT.json] PATH [PATH ...]

PATH is a .dxf file or a folder (every *.dxf in it). For every file:

- it loads with ezdxf's strict reader, and with its recovering reader with nothing to fix, and ezdxf's
  audit then finds no errors;
- it is release R2000 (AC1015); $INSUNITS is 4 (mm) or 1 (in), as the file name (_mm / _in) says, and
  $MEASUREMENT agrees;
- every gaitcam layer exists; CAM-OUTLINE holds exactly one CIRCLE, centred on the origin;
- CAM-GROOVE holds only ARC/LINE or LWPOLYLINE entities that form exactly two closed contours (every
  end point meets exactly one other within 1e-6 drawing units), one inside the other;
- the extents of the machined layers (CAM-OUTLINE, CAM-GROOVE, CAM-BORE) are the outer circle's square:
  -R..R in x and y, within 1e-6 R;
- the title block says SCALE 1:1 and the units.

With --expect (JSON written by the Rust test, keyed by file name): the entity counts per layer and type,
the outer radius R (drawing units, within 1e-9 R) and the design hash in the title block are checked
against it too, and, where it gives "notes", the texts of the NOT FOR MANUFACTURE note on the red layer
NOTES (none for a cam that passes its checks). When the CSV points file of the same cam lies beside the DXF, every exact flank point in it
must lie within the chordal tolerance (--expect, else 0.01 mm) of the groove's pieces. Exit status 0 when every file passes, 1 otherwise, 2 on bad usage or missing ezdxf.
"""

import argparse
import json
import math
import pathlib
import sys
from collections import Counter, defaultdict

try:
    import ezdxf
    from ezdxf import bbox, recover
except ImportError:  # pragma: no cover - reported to the caller
    print("check_dxf.py: ezdxf is not installed (python3 -m pip install ezdxf)", file=sys.stderr)
    sys.exit(2)

LAYERS = ["CAM-GROOVE", "CAM-OUTLINE", "CAM-BORE", "PITCH", "CENTER", "ANNOTATION", "DIMENSION"]
MACHINED = ["CAM-OUTLINE", "CAM-GROOVE", "CAM-BORE"]
INSUNITS = {"mm": 4, "in": 1}
MEASUREMENT = {"mm": 1, "in": 0}


def end_points(e):
    """Start and end point of a LINE or ARC, as (x, y) tuples."""
    if e.dxftype() == "LINE":
        return [(e.dxf.start.x, e.dxf.start.y), (e.dxf.end.x, e.dxf.end.y)]
    s, t = e.start_point, e.end_point
    return [(s.x, s.y), (t.x, t.y)]


def distance_to(e, p):
    """Shortest distance from point p to a LINE or ARC entity."""
    if e.dxftype() == "LINE":
        a, b = (e.dxf.start.x, e.dxf.start.y), (e.dxf.end.x, e.dxf.end.y)
        d = (b[0] - a[0], b[1] - a[1])
        n2 = d[0] ** 2 + d[1] ** 2
        u = 0.0 if n2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / n2))
        return math.dist((a[0] + u * d[0], a[1] + u * d[1]), p)
    c, r = e.dxf.center, e.dxf.radius
    ang = math.degrees(math.atan2(p[1] - c.y, p[0] - c.x))
    start, end = e.dxf.start_angle % 360.0, e.dxf.end_angle % 360.0
    sweep = (end - start) % 360.0
    if (ang - start) % 360.0 <= sweep:
        return abs(math.hypot(p[0] - c.x, p[1] - c.y) - r)
    return min(math.dist(q, p) for q in end_points(e))


def points_off_groove(groove, csv_path, tol):
    """Largest distance of the CSV's exact flank points from the DXF's groove pieces."""
    import csv

    pieces = []
    for e in groove:
        pieces.extend(e.virtual_entities() if e.dxftype() == "LWPOLYLINE" else [e])
    worst = 0.0
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    cols = [header.index(h) for h in header if h.startswith(("inner_flank_", "outer_flank_"))]
    for row in rows:
        for j in (0, 2):
            p = (float(row[cols[j]]), float(row[cols[j + 1]]))
            worst = max(worst, min(distance_to(e, p) for e in pieces))
    return worst, len(rows)


def closed_chains(entities, tol):
    """The closed chains (lists of entity indices) formed by LINE/ARC entities, or an error text."""
    points = []
    for i, e in enumerate(entities):
        for p in end_points(e):
            points.append((i, p))
    # Join every end point to the other end points it meets.
    cells = defaultdict(list)
    for k, (_, p) in enumerate(points):
        cells[(round(p[0] / tol), round(p[1] / tol))].append(k)
    partner = {}
    for k, (i, p) in enumerate(points):
        cx, cy = round(p[0] / tol), round(p[1] / tol)
        near = [
            m
            for dx in (-1, 0, 1)
            for dy in (-1, 0, 1)
            for m in cells.get((cx + dx, cy + dy), [])
            if m != k and math.dist(points[m][1], p) <= tol
        ]
        if len(near) != 1:
            return None, f"end point {p} of entity {i} meets {len(near)} other end points (1 expected)"
        partner[k] = near[0]
    # Walk the chains: entity -> its other end -> partner's entity.
    seen, chains = set(), []
    for start in range(len(entities)):
        if start in seen:
            continue
        chain = []
        i, k = start, 2 * start
        while i not in seen:
            seen.add(i)
            chain.append(i)
            m = partner[k + 1 if k % 2 == 0 else k - 1]
            i, k = points[m][0], m
        chains.append(chain)
    return chains, None


def check_file(path, expect):
    problems, notes = [], []
    name = path.name
    units = "mm" if "_mm" in name else "in" if "_in" in name else None
    doc, recovered = recover.readfile(str(path))
    if recovered.has_errors:
        problems.append(f"recover: {len(recovered.errors)} errors: {[str(e.message) for e in recovered.errors[:3]]}")
    if recovered.fixes:
        problems.append(f"recover had to fix {len(recovered.fixes)} things: {[str(f.message) for f in recovered.fixes[:3]]}")
    notes.append(f"recover fixes {len(recovered.fixes)}")
    try:
        ezdxf.readfile(str(path))  # the strict reader too
    except ezdxf.DXFStructureError as e:
        problems.append(f"strict reader: {e}")
    audit = doc.audit()
    if audit.has_errors:
        problems.append(f"audit: {len(audit.errors)} errors: {[str(e.message) for e in audit.errors[:3]]}")
    notes.append(f"audit errors {len(audit.errors)}, fixes {len(audit.fixes)}")
    if doc.dxfversion != "AC1015":
        problems.append(f"DXF version {doc.dxfversion}, expected AC1015 (R2000)")
    insunits = doc.header.get("$INSUNITS", 0)
    measurement = doc.header.get("$MEASUREMENT", None)
    if units is None:
        problems.append("file name says neither _mm nor _in")
    else:
        if insunits != INSUNITS[units]:
            problems.append(f"$INSUNITS = {insunits}, expected {INSUNITS[units]} ({units})")
        if measurement != MEASUREMENT[units]:
            problems.append(f"$MEASUREMENT = {measurement}, expected {MEASUREMENT[units]}")
    msp = doc.modelspace()
    for layer in LAYERS:
        if layer not in doc.layers:
            problems.append(f"layer {layer} missing")
    counts = defaultdict(Counter)
    for e in msp:
        counts[e.dxf.layer][e.dxftype()] += 1

    outline = [e for e in msp.query('CIRCLE[layer=="CAM-OUTLINE"]')]
    r = None
    if len(outline) != 1 or sum(counts["CAM-OUTLINE"].values()) != 1:
        problems.append(f"CAM-OUTLINE holds {dict(counts['CAM-OUTLINE'])}, expected one CIRCLE")
    else:
        c = outline[0]
        r = c.dxf.radius
        if math.hypot(c.dxf.center.x, c.dxf.center.y) > 1e-9 * r:
            problems.append(f"outer circle centred at {c.dxf.center}, not the origin")

    groove = list(msp.query('*[layer=="CAM-GROOVE"]'))
    kinds = Counter(e.dxftype() for e in groove)
    contours = []
    if set(kinds) <= {"ARC", "LINE"}:
        chains, err = closed_chains(groove, 1e-6)
        if err:
            problems.append(f"CAM-GROOVE: {err}")
        elif len(chains) != 2:
            problems.append(f"CAM-GROOVE forms {len(chains)} closed contours, expected 2")
        else:
            contours = [[groove[i] for i in c] for c in chains]
    elif set(kinds) == {"LWPOLYLINE"}:
        if len(groove) != 2 or not all(e.closed for e in groove):
            problems.append(f"CAM-GROOVE: {len(groove)} polylines, closed {[e.closed for e in groove]}; expected 2 closed")
        else:
            contours = [[e] for e in groove]
    else:
        problems.append(f"CAM-GROOVE holds {dict(kinds)}: expected ARC/LINE or LWPOLYLINE only")
    if len(contours) == 2:
        inner, outer = sorted((bbox.extents(c) for c in contours), key=lambda b: b.size.x)
        inside = all(outer.extmin[j] < inner.extmin[j] and inner.extmax[j] < outer.extmax[j] for j in (0, 1))
        if not inside:
            problems.append("the groove's two contours are not one inside the other")
        notes.append(f"groove contours {len(contours[0])} + {len(contours[1])} pieces")

    if r is not None:
        ext = bbox.extents(msp.query('*[layer=="CAM-OUTLINE"]'))
        machined = bbox.extents(e for e in msp if e.dxf.layer in MACHINED)
        for what, b in [("CAM-OUTLINE", ext), ("machined layers", machined)]:
            lo, hi = b.extmin, b.extmax
            worst = max(abs(lo.x + r), abs(lo.y + r), abs(hi.x - r), abs(hi.y - r))
            if worst > 1e-6 * r:
                problems.append(f"{what} extents {lo}..{hi} differ from -R..R (R = {r}) by {worst}")
        notes.append(f"R {r:.6f} {units}, extents of machined layers {machined.extmin.x:.4f}..{machined.extmax.x:.4f}")

    csv_path = path.with_name(path.stem + "_points.csv")
    if csv_path.exists() and contours:
        tol = (expect or {}).get(name, {}).get("chordal_tolerance", {"mm": 0.01, "in": 0.01 / 25.4}.get(units, 0.01))
        worst, n = points_off_groove(groove, csv_path, tol)
        if worst > tol:
            problems.append(f"the exact flank points of {csv_path.name} lie up to {worst:.3g} from the groove (tolerance {tol:.3g})")
        notes.append(f"{2 * n} exact flank points of the CSV within {worst:.2g} {units} of the groove")

    texts = " | ".join(e.dxf.text for e in msp.query("TEXT"))
    if "SCALE 1:1" not in texts:
        problems.append("title block has no SCALE 1:1")
    if units and f"UNITS: {units.upper()}" not in texts:
        problems.append(f"title block does not say UNITS: {units.upper()}")

    if expect is not None:
        e = expect.get(name)
        if e is None:
            problems.append("not in the expectations file")
        else:
            want = {l: Counter(t) for l, t in e["layers"].items()}
            for layer in sorted(set(want) | set(counts)):
                if counts.get(layer, Counter()) != want.get(layer, Counter()):
                    problems.append(f"layer {layer}: {dict(counts.get(layer, {}))}, expected {dict(want.get(layer, {}))}")
            if r is not None and abs(r - e["outer_radius"]) > 1e-9 * e["outer_radius"]:
                problems.append(f"outer radius {r}, expected {e['outer_radius']}")
            if e["design_hash"] not in texts:
                problems.append(f"title block lacks the design hash {e['design_hash']}")
            if "notes" in e:
                notes_text = [t.dxf.text for t in msp.query('TEXT[layer=="NOTES"]')]
                if notes_text != e["notes"]:
                    problems.append(f"NOTES layer reads {notes_text}, expected {e['notes']}")
                if notes_text and doc.layers.get("NOTES").dxf.color != 1:
                    problems.append("the NOTES layer is not red (ACI 1)")
                if notes_text:
                    notes.append(f"NOTES: {notes_text[0]}")
    total = sum(sum(c.values()) for c in counts.values())
    per_layer = ", ".join(f"{l} {dict(counts[l])}" for l in LAYERS if counts[l])
    notes.append(f"{total} entities: {per_layer}")
    return problems, notes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--expect", type=pathlib.Path)
    ap.add_argument("paths", nargs="+", type=pathlib.Path)
    args = ap.parse_args()
    expect = json.loads(args.expect.read_text()) if args.expect else None
    files = []
    for p in args.paths:
        files.extend(sorted(p.glob("*.dxf")) if p.is_dir() else [p])
    if not files:
        print("check_dxf.py: no DXF files found", file=sys.stderr)
        return 1
    failed = 0
    print(f"ezdxf {ezdxf.__version__}")
    for f in files:
        problems, notes = check_file(f, expect)
        status = "FAIL" if problems else "ok"
        print(f"{status} {f}: " + "; ".join(notes))
        for p in problems:
            print(f"    {p}")
        failed += bool(problems)
    print(f"{len(files) - failed} of {len(files)} DXF files pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
