#!/usr/bin/env python3
"""Generates gvdx's built-in ground-truth environments (stand-ins for the GVD-Exploration paper's
Env-1..Env-6 and Env-a, Env-b) as ROS map_server maps, plus maps/envs.yaml and PNG previews.

Deterministic, standard library only. Run from anywhere:  python3 maps/generate_envs.py
Options: --check (verify only; write nothing), --out DIR (default: the directory of this script).

Conventions: 0.1 m/cell, origin (0, 0) at the lower-left corner, P5 8-bit PGM with row 0 the top
of the map (world y max), 254 free, 0 occupied, 205 unknown (used only outside a building).
Each map is checked for the robot the project simulates (radius 0.18 m, planner inflation about
0.25 m): free space eroded by 0.3 m, flood-filled from the start, must come within reach of every
free cell; obstacles are at least 2 cells thick; the start has at least 0.5 m clearance.
"""

import argparse
import math
import os
import struct
import sys
import zlib
from collections import deque

RES = 0.1
FREE, OCC, UNKNOWN = 254, 0, 205

WALL = 0.2  # wall thickness, metres (2 cells)
MIN_DOOR = 0.9  # narrowest doorway or passage, metres
ERODE_M = 0.3  # free-space erosion for the reachability check (radius + inflation margin)
# A free cell must lie within this distance of a cell the robot's centre can reach. The corner cell
# of a rectangular room lies 0.3 * sqrt(2) = 0.42 m from the nearest admissible centre, so the
# bound has to exceed that; anything enclosed by walls deeper than 0.45 m is reported.
REACH_TOL_M = 0.45
START_CLEARANCE_M = 0.5


def cells(v):
    """Metres to a cell boundary index (everything is laid out on the 0.1 m lattice)."""
    c = v / RES
    r = int(math.floor(c + 0.5))
    if abs(c - r) > 1e-6:
        raise ValueError(f"coordinate {v} m is not on the {RES} m lattice")
    return r


class Env:
    def __init__(self, name, width_m, height_m, start, description, layout):
        self.name = name
        self.width_m = width_m
        self.height_m = height_m
        self.w = cells(width_m)
        self.h = cells(height_m)
        self.start = start
        self.description = description
        self.layout = layout
        self.doors = []  # (name, width) for the report
        self.grid = bytearray([FREE]) * (self.w * self.h)  # row-major, row 0 = y = 0 (bottom)

    # --- drawing primitives (metres; rectangles are [x0, x1) x [y0, y1)) ---
    def fill(self, x0, y0, x1, y1, value):
        cx0, cy0, cx1, cy1 = cells(x0), cells(y0), cells(x1), cells(y1)
        if not (0 <= cx0 < cx1 <= self.w and 0 <= cy0 < cy1 <= self.h):
            raise ValueError(f"{self.name}: rectangle {(x0, y0, x1, y1)} outside the map")
        row = bytes([value]) * (cx1 - cx0)
        for y in range(cy0, cy1):
            self.grid[y * self.w + cx0 : y * self.w + cx1] = row

    def block(self, x0, y0, x1, y1):
        """Furniture or a solid core (occupied rectangle)."""
        self.fill(x0, y0, x1, y1, OCC)

    def carve(self, x0, y0, x1, y1):
        self.fill(x0, y0, x1, y1, FREE)

    def pillar(self, cx, cy, size=0.4):
        self.block(cx - size / 2, cy - size / 2, cx + size / 2, cy + size / 2)

    def outer(self, x0=0.0, y0=0.0, x1=None, y1=None, t=WALL):
        """Closed outer wall of the rectangle [x0,x1]x[y0,y1]."""
        x1 = self.width_m if x1 is None else x1
        y1 = self.height_m if y1 is None else y1
        self.block(x0, y0, x1, y0 + t)
        self.block(x0, y1 - t, x1, y1)
        self.block(x0, y0, x0 + t, y1)
        self.block(x1 - t, y0, x1, y1)

    def _door_ok(self, a, b):
        w = round(b - a, 6)
        if w < MIN_DOOR - 1e-9:
            raise ValueError(f"{self.name}: doorway [{a}, {b}] is {w} m wide (< {MIN_DOOR} m)")
        self.doors.append(w)

    def hwall(self, y, x0, x1, *doors, t=WALL):
        """Horizontal wall occupying [x0,x1) x [y, y+t), with doorways (a, b) carved in x."""
        self.block(x0, y, x1, y + t)
        for a, b in doors:
            self._door_ok(a, b)
            self.carve(a, y, b, y + t)

    def vwall(self, x, y0, y1, *doors, t=WALL):
        """Vertical wall occupying [x, x+t) x [y0,y1), with doorways (a, b) carved in y."""
        self.block(x, y0, x + t, y1)
        for a, b in doors:
            self._door_ok(a, b)
            self.carve(x, a, x + t, b)

    def at(self, x, y):
        return self.grid[y * self.w + x]


# ----------------------------------------------------------------------------------------------
# The environments
# ----------------------------------------------------------------------------------------------


def env1():
    e = Env("env-1", 10.0, 10.0, (2.0, 2.0, 0.7854),
            "Two rooms joined by a wide opening, a little furniture (simple)",
            "A 10 x 10 m flat: a living room (west) and a bedroom (east) separated by a wall "
            "with a 3.2 m opening at its north end; a sofa, a table, a wardrobe and a bed.")
    e.outer()
    e.vwall(5.4, 0.2, 6.6)  # partition; opening y in [6.6, 9.8]
    e.block(0.2, 7.4, 0.9, 9.8)  # sofa in the north-west corner
    e.block(2.2, 6.0, 3.4, 6.8)  # table
    e.block(8.2, 0.2, 9.8, 2.4)  # bed against the south-east corner
    e.block(5.6, 4.0, 6.2, 5.4)  # wardrobe against the partition
    return e


def env2():
    e = Env("env-2", 10.0, 10.0, (2.4, 2.4, 0.7854),
            "Four rooms around a central cross of walls, one door between each pair (a loop)",
            "Four 4.7 x 4.7 m rooms; the cross-shaped walls have a 1.0 m door in each arm, so the "
            "rooms form a loop; a block of furniture in each room.")
    e.outer()
    e.vwall(4.9, 0.2, 9.8, (2.0, 3.0), (7.0, 8.0))
    e.hwall(4.9, 0.2, 9.8, (2.0, 3.0), (7.0, 8.0))
    e.block(0.2, 3.4, 1.6, 4.9)  # SW room: shelf in the NW corner
    e.block(7.0, 1.2, 8.6, 2.2)  # SE room: desk in the middle
    e.block(1.4, 8.4, 3.0, 9.8)  # NW room: bed on the north wall
    e.pillar(7.6, 7.6, 0.6)  # NE room: a column
    return e


def env3():
    e = Env("env-3", 10.0, 10.0, (1.0, 5.0, 0.0),
            "Office row: a corridor with three rooms on one side and two on the other",
            "A 1.4 m corridor runs west to east; three offices open to the north and two to the "
            "south, each a dead end with a desk; the corridor's east end is a small lounge.")
    e.outer()
    # corridor y in [4.3, 5.7]
    e.hwall(5.7, 0.2, 8.0, (1.8, 2.8), (4.4, 5.4), (6.8, 7.8))
    e.hwall(4.1, 0.2, 8.0, (2.6, 3.6), (5.8, 6.8))
    e.vwall(3.3, 5.9, 9.8)
    e.vwall(5.9, 5.9, 9.8)
    e.vwall(3.9, 0.2, 4.1)
    e.vwall(8.0, 0.2, 4.3)  # lounge x in [8.2, 9.8]: opens from the corridor's east end
    e.vwall(8.0, 5.7, 9.8)
    # desks
    e.block(0.2, 8.6, 1.8, 9.8)
    e.block(3.5, 8.8, 5.0, 9.8)
    e.block(6.1, 8.0, 6.9, 9.8)
    e.block(0.2, 0.2, 1.4, 1.6)
    e.block(6.6, 0.2, 8.0, 1.4)
    e.block(9.2, 0.2, 9.8, 3.0)  # lounge shelf
    return e


def env4():
    e = Env("env-4", 10.0, 10.0, (1.4, 1.6, 0.0),
            "Compact multi-branch floor: lobby, two corridors, a pillared hall, five rooms, "
            "loops and dead ends",
            "A lobby (SW) opens to a south corridor and a central north-south corridor; rooms "
            "branch off both (one also opens to the lobby); a pillared hall links the two corridors (a loop) and leads to a "
            "north-east room with a closet; the north-west room is a dead end.")
    e.outer()
    # west column x in [0.2, 3.0]: lobby (y < 3.8), room W2 (4.0..6.8), room W3 (7.0..9.8)
    e.hwall(3.8, 0.2, 3.0, (1.0, 2.0))
    e.hwall(6.8, 0.2, 3.0)
    e.vwall(3.0, 1.4, 9.8, (5.0, 6.0), (8.2, 9.2))
    # central corridor V: x in [3.2, 4.4], y in [1.4, 9.8]; south corridor S: y in [0.2, 1.4]
    e.vwall(4.4, 1.6, 9.8, (2.6, 3.6), (7.4, 8.4))
    e.hwall(1.4, 4.4, 9.8, (6.0, 7.0))
    # pillared hall x in [4.6, 9.8], y in [1.6, 5.0]
    e.pillar(6.4, 3.4)
    e.pillar(8.2, 3.4)
    e.hwall(5.0, 4.6, 9.8, (8.5, 9.5))
    # north-east: room E1 (x 4.6..7.2) from the corridor, room E2 (x 7.4..9.8) from the hall
    e.vwall(7.2, 5.2, 9.8)
    e.hwall(7.8, 7.4, 9.8, (7.6, 8.6))  # E2's closet to the north
    # clutter
    e.block(0.2, 4.0, 1.0, 5.6)  # W2 cabinet
    e.block(0.2, 8.6, 1.6, 9.8)  # W3 desk
    e.block(4.6, 8.8, 6.0, 9.8)  # E1 desk
    e.block(9.0, 5.2, 9.8, 6.6)  # E2 shelf
    e.block(9.3, 0.2, 9.8, 1.4)  # dead end of the south corridor: a cabinet
    return e


def env5():
    e = Env("env-5", 16.0, 16.0, (4.7, 8.0, 1.5708),
            "Ring corridor around a central lab, rooms on all four sides, a dead-end spur",
            "A 1.4 m corridor rings a two-room central lab; nine rooms lie between the ring and "
            "the outer wall, one reachable only through its neighbour and two joined into a "
            "loop; a dead-end spur corridor runs north; an open-plan office with desks fills "
            "the east side.")
    e.outer()
    # ring corridor: the annulus between [4.0, 12.0]^2 and [5.4, 10.6]^2
    e.hwall(3.8, 0.2, 15.8, (1.4, 2.4), (4.2, 5.2), (7.4, 8.4))
    e.hwall(12.0, 0.2, 15.8, (4.4, 5.4), (6.8, 7.8), (8.6, 10.0), (13.4, 14.4))
    e.vwall(3.8, 4.0, 12.0, (5.0, 6.0), (9.8, 10.8))
    e.vwall(12.0, 4.0, 12.0, (6.0, 8.0), (10.6, 11.6))
    # central lab [5.6, 10.4]^2: lab A (west) from the ring's south side, lab B (east) from its
    # east side, a door between them
    e.hwall(5.4, 5.4, 10.6, (6.2, 7.2))
    e.hwall(10.4, 5.4, 10.6)
    e.vwall(5.4, 5.6, 10.4)
    e.vwall(10.4, 5.6, 10.4, (7.6, 8.6))
    e.vwall(7.9, 5.6, 10.4, (9.0, 10.0))
    e.block(5.6, 9.6, 7.0, 10.4)  # lab A bench in its north-west corner
    e.block(9.0, 5.6, 10.4, 6.4)  # lab B bench in its south-east corner
    # south band y in [0.2, 3.8]: S1, S2 from the ring; S3 only through S2
    e.vwall(5.6, 0.2, 3.8)
    e.vwall(10.4, 0.2, 3.8, (1.2, 2.2))
    e.block(0.2, 0.2, 2.0, 1.2)
    e.block(7.4, 0.2, 8.6, 1.4)
    e.block(14.6, 0.2, 15.8, 2.8)
    # west band x in [0.2, 3.8]: W1 (joined to S1: a loop) and W2
    e.hwall(8.0, 0.2, 3.8)
    e.block(0.2, 10.6, 1.2, 12.0)
    # north band y in [12.2, 15.8]: N1, a small room N2, a dead-end spur, N3 from the east office
    e.vwall(6.2, 12.2, 15.8)
    e.vwall(8.4, 12.2, 15.8)
    e.vwall(10.0, 12.2, 15.8)
    e.block(0.2, 14.8, 2.4, 15.8)
    e.block(6.4, 15.0, 8.4, 15.8)
    e.block(14.6, 12.2, 15.8, 13.4)
    e.block(10.2, 14.6, 11.8, 15.8)
    # east band x in [12.2, 15.8], y in [4.0, 12.0]: open-plan office with desks
    for cy in (5.2, 7.4, 9.6):
        e.block(13.4, cy, 14.6, cy + 0.8)
    return e


def env6():
    e = Env("env-6", 30.0, 30.0, (3.0, 15.0, 0.0),
            "Large L-shaped office building: main corridor, cross corridors, a pillared atrium, "
            "about twenty rooms, loops and dead ends",
            "An L-shaped building (the north-west 10 x 8 m is outside, unknown). A 2 m main "
            "corridor runs west to east; two cross corridors run north-south; offices, meeting "
            "rooms and store rooms branch off them, several in suites; a pillared atrium in the "
            "north-east; a dead-end wing in the south-east; the corridors form loops.")
    # outside the building: the north-west notch
    e.fill(0.0, 22.0, 10.0, 30.0, UNKNOWN)
    e.block(0.0, 0.0, 30.0, 0.2)
    e.block(10.0, 29.8, 30.0, 30.0)
    e.block(0.0, 0.0, 0.2, 22.2)
    e.block(29.8, 0.0, 30.0, 30.0)
    e.block(0.0, 22.0, 10.2, 22.2)
    e.block(10.0, 22.0, 10.2, 30.0)
    # main corridor y in [14.0, 16.0] from x 0.2 to 29.8
    # west cross corridor x in [8.0, 9.6] (south part) ; east cross corridor x in [20.0, 21.6]
    # --- south half, y in [0.2, 13.8] ---
    e.hwall(13.8, 0.2, 8.0, (2.0, 3.0), (5.6, 6.6))
    e.hwall(13.8, 9.6, 20.0, (11.0, 12.0), (15.0, 16.0), (18.4, 19.4))
    e.hwall(13.8, 21.6, 29.8, (23.0, 24.0), (27.0, 28.0))
    e.vwall(7.8, 0.2, 13.8, (3.0, 4.0), (10.0, 11.0))
    e.vwall(9.6, 0.2, 13.8, (2.0, 3.0), (8.0, 9.0))
    e.vwall(19.8, 0.2, 13.8, (10.6, 11.6))
    e.vwall(21.6, 4.0, 13.8, (9.0, 10.0))
    # south-west block x in [0.2, 7.8]: two offices north, a store south
    e.hwall(7.0, 0.2, 7.8, (1.2, 2.2))
    e.vwall(4.0, 7.2, 13.8, (9.4, 10.4))
    e.block(0.2, 12.2, 1.8, 13.8)
    e.block(5.6, 11.6, 7.8, 12.4)
    e.block(0.2, 0.2, 3.0, 1.0)
    e.block(5.0, 3.0, 6.2, 4.6)
    # south-middle block x in [9.8, 19.8]: a row of three offices along the main corridor, a
    # meeting room and an internal corridor y in [6.6, 8.0]
    e.hwall(8.0, 9.8, 19.8)
    e.vwall(13.0, 8.2, 13.8)
    e.vwall(16.6, 8.2, 13.8)
    e.hwall(6.4, 9.8, 19.8, (11.0, 12.0), (17.0, 18.0))
    e.carve(9.6, 6.6, 9.8, 8.0)  # internal corridor mouth from the cross corridor (1.4 m)
    e.vwall(14.8, 0.2, 6.4, (3.0, 4.0))
    e.block(11.0, 2.0, 13.4, 3.4)  # meeting table
    e.block(18.0, 0.2, 19.8, 1.4)
    e.block(9.8, 12.6, 11.4, 13.8)
    e.block(17.8, 8.2, 19.8, 9.0)
    # south-east wing x in [21.8, 29.8], y in [0.2, 13.8]: dead-end wing corridor y in [2.0..3.2]
    e.hwall(4.0, 21.6, 29.8, (28.0, 29.0))
    e.carve(19.8, 1.2, 20.0, 2.2)  # door: south-middle store room <-> east cross corridor
    e.vwall(25.6, 4.2, 13.8, (6.0, 7.0))
    e.hwall(9.0, 25.8, 29.8)
    e.block(21.8, 12.0, 23.6, 13.8)
    e.block(28.0, 4.2, 29.8, 5.2)
    e.pillar(24.0, 6.6, 0.6)
    e.block(27.0, 11.6, 29.8, 12.4)
    # --- north half, y in [16.2, 29.8] ---
    e.hwall(16.0, 0.2, 8.0, (3.0, 4.0))
    e.hwall(16.0, 10.4, 20.0, (12.0, 13.0), (16.4, 17.4))
    e.hwall(16.0, 21.6, 29.8, (24.6, 26.6))  # wide opening into the atrium
    e.vwall(8.0, 16.2, 22.0)
    e.vwall(10.2, 16.2, 29.8, (18.0, 19.0))
    # north cross corridor x in [20.0, 21.6]
    e.vwall(19.8, 16.2, 29.8, (19.4, 20.4), (26.0, 27.0))
    e.vwall(21.6, 16.2, 29.8, (27.4, 28.4))
    # north-west small block x in [0.2, 8.0], y in [16.2, 22.0]: one office + a store
    e.vwall(4.4, 16.2, 22.0, (19.0, 20.0))
    e.block(0.2, 20.6, 1.6, 22.0)
    e.block(6.6, 16.2, 8.0, 17.2)
    # north-middle x in [10.4, 19.8]: offices around an internal corridor x in [14.0, 15.4]
    e.vwall(13.8, 16.2, 29.8, (18.0, 19.0), (24.0, 25.0))
    e.vwall(15.4, 16.2, 26.0, (20.0, 21.0))
    e.hwall(22.0, 10.4, 13.8, (11.4, 12.4))
    e.hwall(21.4, 15.6, 19.8)
    e.hwall(26.0, 14.0, 19.8, (16.8, 17.8))
    e.block(10.4, 28.0, 12.0, 29.8)
    e.block(17.6, 16.2, 19.8, 17.0)
    e.block(15.6, 23.2, 17.6, 24.2)
    e.block(15.6, 28.6, 17.0, 29.8)
    # north-east atrium x in [21.8, 29.8], y in [16.2, 29.8] with pillars and a kiosk
    for px in (24.0, 27.0):
        for py in (19.5, 23.0):
            e.pillar(px, py, 0.6)
    e.block(23.2, 26.2, 25.2, 27.4)
    e.hwall(27.6, 26.0, 29.8, (26.8, 27.8))  # storage alcove in the north-east corner
    e.block(28.8, 28.8, 29.8, 29.8)
    return e


def env_a():
    e = Env("env-a", 4.4, 21.0, (2.2, 1.2, 1.5708),
            "Real-world stand-in: 4.4 x 21 m one-way winding corridor with narrow passages and "
            "corners",
            "A single route from the entrance hall (south) to an end room (north): corridor "
            "legs 1.2-1.4 m wide joined by 90-degree corners and four 0.9-1.0 m narrow "
            "passages; solid building cores between the legs; no branch except two shallow "
            "alcoves.")
    e.fill(0.0, 0.0, 4.4, 21.0, OCC)
    e.carve(0.2, 0.2, 4.2, 2.6)  # entrance hall
    e.block(0.2, 0.2, 1.0, 1.0)  # a cabinet in the corner
    e.carve(3.2, 2.6, 4.2, 3.6)  # narrow passage 1.0 m
    e.carve(2.8, 3.6, 4.2, 7.8)  # leg 1 (east), 1.4 m
    e.carve(1.8, 5.2, 2.8, 6.4)  # alcove off leg 1
    e.carve(0.2, 7.8, 4.2, 9.2)  # corner leg westwards, 1.4 m
    e.carve(0.2, 9.2, 1.4, 12.6)  # leg 2 (west), 1.2 m
    e.carve(0.2, 12.6, 1.1, 13.6)  # narrow passage 0.9 m
    e.carve(0.2, 13.6, 2.4, 14.8)  # landing
    e.carve(1.5, 14.8, 2.4, 15.8)  # narrow passage 0.9 m, offset
    e.carve(1.5, 15.8, 4.2, 17.0)  # corner eastwards
    e.carve(3.0, 17.0, 4.2, 18.0)  # leg 3 (east) 1.2 m
    e.carve(3.2, 18.0, 4.2, 18.8)  # narrow passage 1.0 m
    e.carve(0.2, 18.8, 4.2, 20.8)  # end room
    e.block(0.2, 20.0, 1.6, 20.8)  # a desk
    e.carve(1.6, 10.4, 2.6, 11.4)  # dummy, refilled below (keeps the core solid)
    e.block(1.6, 10.4, 2.6, 11.4)
    e.carve(1.4, 10.6, 2.2, 11.6)  # a second shallow alcove off leg 2
    return e


def env_b():
    e = Env("env-b", 18.3, 13.0, (2.0, 6.5, 0.0),
            "Real-world stand-in: 18.3 x 13 m floor with several distributed rooms",
            "A 1.8 m corridor runs west to east through the middle and ends in a lounge in the "
            "north-east; four rooms lie north of it (two joined by an inner door, one opening to "
            "the lounge), three to the south (the store room reached only through its "
            "neighbour) and a lab in the south-east; furniture in each room.")
    e.outer(0.0, 0.0, 18.3, 13.0)
    # corridor y in [5.6, 7.4], x in [0.2, 14.8]; beyond it the lounge x in [15.0, 18.1]
    e.hwall(7.4, 0.2, 14.8, (1.6, 2.6), (5.8, 6.8), (9.4, 10.4), (13.0, 14.0))
    e.hwall(5.4, 0.2, 14.8, (3.0, 4.0), (8.8, 9.8))
    e.vwall(4.4, 7.6, 12.8)
    e.vwall(8.0, 7.6, 12.8, (10.6, 11.6))  # N2 <-> N3
    e.vwall(11.6, 7.6, 12.8)
    e.vwall(14.8, 7.6, 12.8, (10.4, 11.4))
    e.vwall(6.2, 0.2, 5.4, (1.4, 2.4))  # S1 <-> S2
    e.vwall(11.6, 0.2, 5.4, (3.8, 4.8))  # S2 <-> store room S3
    e.hwall(5.4, 14.8, 18.1, (15.6, 16.6))  # the lab, from the lounge
    e.vwall(14.8, 0.2, 5.6)
    # east strip x in [15.0, 18.1], y in [5.6, 12.8]: corridor end turning north into a lounge
    # furniture
    e.block(0.2, 11.4, 1.6, 12.8)
    e.block(5.6, 9.2, 6.8, 10.0)
    e.block(8.2, 7.6, 9.4, 8.6)
    e.block(12.8, 11.6, 14.8, 12.8)
    e.block(0.2, 0.2, 2.0, 1.0)
    e.block(7.6, 2.6, 9.6, 3.6)
    e.block(12.8, 1.2, 13.8, 4.0)  # store shelving, 1 m aisles
    e.block(17.2, 0.2, 18.1, 2.6)
    e.block(15.0, 11.8, 16.4, 12.8)
    e.block(17.3, 8.6, 18.1, 10.8)  # lounge sofa
    return e


ENVS = [env1, env2, env3, env4, env5, env6, env_a, env_b]

# ----------------------------------------------------------------------------------------------
# Checks
# ----------------------------------------------------------------------------------------------


def disc(radius_cells):
    r = int(math.floor(radius_cells))
    r2 = radius_cells * radius_cells + 1e-9
    return [(dx, dy) for dy in range(-r, r + 1) for dx in range(-r, r + 1) if dx * dx + dy * dy <= r2]


def check(e):
    w, h, g = e.w, e.h, e.grid
    problems = []
    # outer boundary: no free cell on the map border
    for x in range(w):
        for y in (0, h - 1):
            if g[y * w + x] == FREE:
                problems.append(f"free cell on the map border at ({x}, {y})")
    for y in range(h):
        for x in (0, w - 1):
            if g[y * w + x] == FREE:
                problems.append(f"free cell on the map border at ({x}, {y})")
    # free never touches unknown (unknown only outside a closed building)
    for y in range(h):
        for x in range(w):
            if g[y * w + x] != FREE:
                continue
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)):
                nx, ny = x + dx, y + dy
                if 0 <= nx < w and 0 <= ny < h and g[ny * w + nx] == UNKNOWN:
                    problems.append(f"free cell ({x}, {y}) touches unknown space")
    # every occupied cell belongs to a 2x2 occupied block (no 1-cell-thin obstacles)
    occ = [v == OCC for v in g]
    for y in range(h):
        for x in range(w):
            if not occ[y * w + x]:
                continue
            ok = False
            for ox in (-1, 0):
                for oy in (-1, 0):
                    x0, y0 = x + ox, y + oy
                    if 0 <= x0 and 0 <= y0 and x0 + 1 < w and y0 + 1 < h and all(
                        occ[(y0 + j) * w + x0 + i] for i in (0, 1) for j in (0, 1)
                    ):
                        ok = True
            if not ok:
                problems.append(f"obstacle thinner than 2 cells at cell ({x}, {y})")
    # no axis-aligned gap narrower than MIN_DOOR between obstacles (furniture to wall, door jambs)
    min_run = cells(MIN_DOOR)
    gaps = []
    for horizontal in (True, False):
        for i in range(h if horizontal else w):
            run = 0
            for j in range((w if horizontal else h) + 1):
                n = (w if horizontal else h)
                free = j < n and g[(i * w + j) if horizontal else (j * w + i)] == FREE
                if free:
                    run += 1
                    continue
                if 0 < run < min_run:
                    x, y = (j - run, i) if horizontal else (i, j - run)
                    gaps.append(f"{'horizontal' if horizontal else 'vertical'} {run * RES:.1f} m "
                                f"at ({x * RES:.1f}, {y * RES:.1f})")
                run = 0
    if gaps:
        problems.append(f"{len(gaps)} free runs narrower than {MIN_DOOR} m between obstacles, "
                        f"e.g. " + "; ".join(gaps[:: max(1, len(gaps) // 6)][:6]))
    # erosion: a free cell is admissible for the robot centre if no non-free cell lies within
    # ERODE_M (cell centre to cell centre)
    blocked = bytearray(w * h)
    er = disc(ERODE_M / RES)
    for y in range(h):
        for x in range(w):
            if g[y * w + x] == FREE:
                continue
            blocked[y * w + x] = 1
            # only obstacle cells next to free space can block anything new
            if not any(
                0 <= x + dx < w and 0 <= y + dy < h and g[(y + dy) * w + x + dx] == FREE
                for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1))
            ):
                continue
            for dx, dy in er:
                nx, ny = x + dx, y + dy
                if 0 <= nx < w and 0 <= ny < h:
                    blocked[ny * w + nx] = 1
    sx, sy = int(e.start[0] / RES), int(e.start[1] / RES)
    if not (0 <= sx < w and 0 <= sy < h):
        problems.append("start outside the map")
        return problems, {}, None
    # start clearance: exact distance from the start point to the nearest non-free cell square
    best = float("inf")
    rr = int(2.0 / RES)  # search radius; clearance reported up to 2 m
    for y in range(max(0, sy - rr), min(h, sy + rr + 1)):
        for x in range(max(0, sx - rr), min(w, sx + rr + 1)):
            if g[y * w + x] != FREE:
                dx = max(x * RES - e.start[0], 0.0, e.start[0] - (x + 1) * RES)
                dy = max(y * RES - e.start[1], 0.0, e.start[1] - (y + 1) * RES)
                best = min(best, math.hypot(dx, dy))
    if best < START_CLEARANCE_M - 1e-9:
        problems.append(f"start {e.start[:2]} has only {best:.2f} m clearance (< {START_CLEARANCE_M})")
    if blocked[sy * w + sx]:
        problems.append(f"start {e.start[:2]} is not admissible for the robot")
        return problems, {}, None
    # flood fill (8-connected) over admissible cells
    reach = bytearray(w * h)
    reach[sy * w + sx] = 1
    q = deque([(sx, sy)])
    n_reach = 1
    while q:
        x, y = q.popleft()
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)):
            nx, ny = x + dx, y + dy
            i = ny * w + nx
            if 0 <= nx < w and 0 <= ny < h and not blocked[i] and not reach[i]:
                reach[i] = 1
                n_reach += 1
                q.append((nx, ny))
    # dilate the reachable set by REACH_TOL_M and demand it covers every free cell
    covered = bytearray(reach)
    dl = disc(REACH_TOL_M / RES)
    for y in range(h):
        for x in range(w):
            if not reach[y * w + x]:
                continue
            edge = any(
                not reach[(y + dy) * w + x + dx]
                for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
            )
            if not edge:
                continue
            for dx, dy in dl:
                nx, ny = x + dx, y + dy
                if 0 <= nx < w and 0 <= ny < h:
                    covered[ny * w + nx] = 1
    missed = [(x, y) for y in range(h) for x in range(w) if g[y * w + x] == FREE and not covered[y * w + x]]
    if missed:
        xs = [m[0] for m in missed]
        ys = [m[1] for m in missed]
        problems.append(
            f"{len(missed)} free cells the robot cannot reach, e.g. cell {missed[0]} "
            f"(world {missed[0][0] * RES + 0.05:.2f}, {missed[0][1] * RES + 0.05:.2f}); "
            f"bounding box x {min(xs) * RES:.1f}..{(max(xs) + 1) * RES:.1f} m, "
            f"y {min(ys) * RES:.1f}..{(max(ys) + 1) * RES:.1f} m"
        )
    n_free = sum(1 for v in g if v == FREE)
    stats = {"free_cells": n_free, "admissible_reachable": n_reach,
             "start_clearance_m": round(min(best, rr * RES), 2), "doorways": len(e.doors)}
    e.missed = missed
    return problems, stats, reach


# ----------------------------------------------------------------------------------------------
# Writers
# ----------------------------------------------------------------------------------------------


def top_down_rows(e):
    for y in range(e.h - 1, -1, -1):
        yield bytes(e.grid[y * e.w : (y + 1) * e.w])


def write_pgm(path, e):
    with open(path, "wb") as f:
        f.write(f"P5\n{e.w} {e.h}\n255\n".encode())
        for row in top_down_rows(e):
            f.write(row)


def write_png(path, width, height, rgb_rows):
    raw = b"".join(b"\x00" + r for r in rgb_rows)

    def chunk(tag, data):
        c = struct.pack(">I", len(data)) + tag + data
        return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def preview(path, e, scale):
    """Free white, occupied dark, unknown grey, 1 m grid ticks, the start pose in red (and, when a
    check failed, the unreachable free cells in orange)."""
    missed = set(getattr(e, "missed", []))
    colours = {FREE: (255, 255, 255), OCC: (40, 40, 40), UNKNOWN: (170, 170, 190)}
    W, H = e.w * scale, e.h * scale
    px = [bytearray(W * 3) for _ in range(H)]
    for y in range(e.h):
        row = e.grid[y * e.w : (y + 1) * e.w]
        for x in range(e.w):
            c = colours[row[x]]
            if row[x] == FREE and (x % 10 == 0 or y % 10 == 0):
                c = (228, 234, 244)  # faint 1 m grid on free space
            if (x, y) in missed:
                c = (255, 140, 0)
            for sy in range(scale):
                r = px[(e.h - 1 - y) * scale + sy]
                for sx in range(scale):
                    o = (x * scale + sx) * 3
                    r[o : o + 3] = bytes(c)
    # start: red disc of the robot radius plus a heading line
    cx, cy, yaw = e.start[0] / RES * scale, (e.h - e.start[1] / RES) * scale, e.start[2]
    rad = 0.18 / RES * scale
    for yy in range(int(cy - rad) - 1, int(cy + rad) + 2):
        for xx in range(int(cx - rad) - 1, int(cx + rad) + 2):
            if 0 <= xx < W and 0 <= yy < H and (xx + 0.5 - cx) ** 2 + (yy + 0.5 - cy) ** 2 <= rad * rad:
                px[yy][xx * 3 : xx * 3 + 3] = bytes((220, 30, 30))
    for k in range(int(2.5 * rad)):
        xx = int(cx + k * math.cos(yaw))
        yy = int(cy - k * math.sin(yaw))
        if 0 <= xx < W and 0 <= yy < H:
            px[yy][xx * 3 : xx * 3 + 3] = bytes((220, 30, 30))
    write_png(path, W, H, [bytes(r) for r in px])


def fmt(v):
    s = f"{v:.4f}".rstrip("0").rstrip(".")
    return s if "." in s else s + ".0"


def yaml_str(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def write_yaml(path, e):
    with open(path, "w") as f:
        f.write(f"# gvdx built-in environment {e.name}: generated by generate_envs.py (do not edit;\n")
        f.write("# change the script and rerun it).\n")
        f.write(f"# {e.width_m:g} x {e.height_m:g} m. {e.description}.\n")
        words, line = e.layout.split(), "#"
        for wd in words:
            if len(line) + 1 + len(wd) > 98:
                f.write(line + "\n")
                line = "#"
            line += " " + wd
        f.write(line + "\n")
        f.write(f"# Default start: x {fmt(e.start[0])} m, y {fmt(e.start[1])} m, yaw {fmt(e.start[2])} rad.\n")
        f.write(f"image: {e.name}.pgm\n")
        f.write(f"resolution: {RES}\n")
        f.write("origin: [0.0, 0.0, 0.0]\n")
        f.write("negate: 0\n")
        f.write("occupied_thresh: 0.65\n")
        f.write("free_thresh: 0.196\n")
        f.write("mode: trinary\n")


def write_index(path, envs):
    with open(path, "w") as f:
        f.write("# gvdx built-in environments: generated by generate_envs.py (do not edit by hand).\n")
        f.write("# The first entry is the default environment of `gvdx explore`.\n")
        f.write("# start: default pose [x m, y m, yaw rad]; size: [width m, height m].\n")
        for e in envs:
            f.write(
                f"- {{name: {e.name}, map: {e.name}.yaml, "
                f"start: [{fmt(e.start[0])}, {fmt(e.start[1])}, {fmt(e.start[2])}], "
                f"size: [{fmt(e.width_m)}, {fmt(e.height_m)}], "
                f"description: {yaml_str(e.description)}}}\n"
            )


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--check", action="store_true", help="verify the environments, write nothing")
    ap.add_argument("--only", help="comma-separated names (for iterating on one map)")
    args = ap.parse_args()
    envs = [f() for f in ENVS]
    if args.only:
        keep = set(args.only.split(","))
        envs = [e for e in envs if e.name in keep]
    failed = False
    for e in envs:
        res = check(e)
        problems, stats = res[0], res[1]
        status = "ok" if not problems else "FAILED"
        print(f"{e.name}: {e.w}x{e.h} cells, {status} {stats}")
        for p in problems[:20]:
            print(f"  {e.name}: {p}", file=sys.stderr)
        failed |= bool(problems)
    if args.check:
        if failed:
            sys.exit("generate_envs.py: some environments failed their checks (see above)")
        return
    os.makedirs(os.path.join(args.out, "previews"), exist_ok=True)
    for e in envs:  # previews always, so that a failure can be looked at
        scale = 4 if max(e.w, e.h) <= 120 else (3 if max(e.w, e.h) <= 220 else 2)
        preview(os.path.join(args.out, "previews", e.name + ".png"), e, scale)
    if failed:
        sys.exit("generate_envs.py: some environments failed their checks (see above; the "
                 "previews show unreachable cells in orange); no map written")
    for e in envs:
        write_pgm(os.path.join(args.out, e.name + ".pgm"), e)
        write_yaml(os.path.join(args.out, e.name + ".yaml"), e)
    if not args.only:
        write_index(os.path.join(args.out, "envs.yaml"), envs)


if __name__ == "__main__":
    main()
