#!/usr/bin/env python3
"""Independent facts about .osim files, for tests/io/osim: per model, every body's
mass and mass center and the number of coordinates, read with Python's own XML
parser (not Sinew's reader), written as tests/data/models/expected.csv.

Rules (as OpenSim reads the files): bodies are <Body> elements outside <defaults>,
except a 1.x-3.x body named "ground" (that one is the ground); coordinates are
<Coordinate> elements outside <defaults>. A missing mass is OpenSim's default 1.0,
a missing mass center 0 0 0.

Usage: scripts/osim_expected.py tests/data/models > tests/data/models/expected.csv
"""
import os
import sys
import xml.etree.ElementTree as ET


def outside_defaults(root, tag):
    found = []

    def walk(node, in_defaults):
        for child in node:
            inside = in_defaults or child.tag == "defaults"
            if child.tag == tag and not inside:
                found.append(child)
            walk(child, inside)

    walk(root, False)
    return found


def numbers(text, count, default):
    if text is None:
        return default
    values = [float(v) for v in text.split()]
    return values if len(values) == count else default


def facts(path):
    # Tags such as <HuntCrossleyForce::ContactParameters> are not names expat
    # accepts; they never matter here.
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read().replace("::", "__")
    root = ET.fromstring(text)
    rows = []
    for body in outside_defaults(root, "Body"):
        name = body.get("name", "")
        if name == "ground":
            continue
        mass = body.findtext("mass")
        center = numbers(body.findtext("mass_center"), 3, [0.0, 0.0, 0.0])
        rows.append(("body", name, float(mass) if mass is not None else 1.0, *center))
    coordinates = len(outside_defaults(root, "Coordinate"))
    return rows, coordinates


def main(folder):
    print("file,kind,name,mass,cx,cy,cz")
    for dirpath, _, files in sorted(os.walk(folder)):
        for f in sorted(files):
            if not f.endswith(".osim"):
                continue
            full = os.path.join(dirpath, f)
            rel = os.path.relpath(full, folder)
            rows, coordinates = facts(full)
            print(f"{rel},coordinates,,{coordinates},0,0,0")
            for _, name, mass, cx, cy, cz in rows:
                print(f"{rel},body,{name},{mass!r},{cx!r},{cy!r},{cz!r}")


if __name__ == "__main__":
    main(sys.argv[1])
