#!/usr/bin/env python3
"""Writes a DUPLO wall of N bricks on the 24x24 plate as LDraw, for scale tests of
instructions, simulate and export (tests/data/walls/).

Six rows along X, two studs deep and two studs apart (j = 1, 5, ..., 21), as the
walls of src/fabplan/studgrid/structure_generators.cpp, so side fingers grip every brick
across its row. Each row is a running bond of 2x2 bricks offset by one stud:
even courses hold ten bricks (i = 2, 4, ..., 20), odd courses nine (i = 3, ..., 19).
That packs 2,000 bricks into 36 courses (72 levels), where the 2x4 bond of the
generator would need 122 levels, beyond its 100-level cap.

  scripts/make_wall.py 2000 > tests/data/walls/wall-2000.ldr
"""
import sys

ROWS = 6
PLATE = 24


def course_cells(course):
    return range(2, 21, 2) if course % 2 == 0 else range(3, 20, 2)


def wall(bricks):
    """Bricks (i, j, level) bottom-up, course by course across the rows."""
    out = []
    course = 0
    while len(out) < bricks:
        for row in range(ROWS):
            for i in course_cells(course):
                out.append((i, 1 + 4 * row, 2 * course))
        course += 1
    return out[:bricks]


def main():
    if len(sys.argv) != 2 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        sys.exit("usage: make_wall.py BRICKS")
    bricks = int(sys.argv[1])
    colours = [4, 14, 1, 2]
    lines = [f"0 DUPLO wall: {bricks} 2x2 bricks in running bond, six rows",
             f"0 Name: wall-{bricks}.ldr", "0 Author: scripts/make_wall.py", "0 BFC CERTIFY CCW", "",
             "1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat"]
    for k, (i, j, level) in enumerate(wall(bricks)):
        x = -480 + 40 * i + 40
        y = -24 * (level + 2)
        z = -480 + 40 * j + 40
        lines.append(f"1 {colours[k % 4]} {x} {y} {z} 1 0 0 0 1 0 0 0 1 3437.dat")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
