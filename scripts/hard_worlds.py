#!/usr/bin/env python3
"""Worlds made to break the method, not bundled and not in the tests (see issue 11's notes):
`flat2` (a corridor with five rooms, a wardrobe, a bookshelf and cartons against walls, turned
-0.6 rad), `house3` (a hall, a study, a bath, a living room with a diagonal corner open to a
kitchen, a bedroom, turned 0.9 rad), `askew` (a hall, a living room with a wall leaning 5.7
degrees, a bedroom with one 10 degrees off, a study, turned 0.3 rad), made against the back-end's
square walls, and `manor` (a 16 m corridor, a 2 x 2 m closet, a bath and a room with two cut
corners on one side, a 12 x 8 m great room with two doors, a kitchen island, two pillars and a
cut corner on the other, and a bedroom through a door in the corridor's end wall as wide as the
corridor; turned 0.5 rad). All four meet every bound on seeds 1 to 3 at both profiles.
Usage: scripts/hard_worlds.py FOLDER   (writes FOLDER/flat2.json, house3.json, askew.json and manor.json)"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_worlds import Builder  # noqa: E402


def flat2():
    b = Builder("flat2")
    # corridor 1.3 m wide along y=0..1.3 from x=0 to 10; rooms north and south
    b.wall((0, 0), (10, 0), doors=[(2.0, 2.9), (6.2, 7.1)])
    b.wall((0, 1.3), (10, 1.3), doors=[(1.0, 1.9), (4.5, 5.4), (8.0, 8.9)])
    b.wall((0, 0), (0, 1.3)), b.wall((10, 0), (10, 1.3))
    # north rooms: A (x 0..3.5) with a wardrobe against its east wall, B (3.5..7) with a cut
    # corner, C (7..10)
    b.wall((0, 1.3), (0, 5.3)), b.wall((0, 5.3), (3.5, 5.3)), b.wall((3.5, 5.3), (3.5, 1.3))
    b.wall((3.5, 5.3), (6.0, 5.3)), b.wall((6.0, 5.3), (7.0, 4.3)), b.wall((7.0, 4.3), (7.0, 1.3))
    b.wall((7.0, 4.3), (10, 4.3)), b.wall((10, 4.3), (10, 1.3))
    # south rooms: D (x 0..4.5) with a tall bookshelf against its south wall, E (5..10)
    b.wall((0, 0), (0, -3.5)), b.wall((0, -3.5), (4.5, -3.5)), b.wall((4.5, -3.5), (4.5, 0))
    b.wall((5.0, 0), (5.0, -3.5)), b.wall((5.0, -3.5), (10, -3.5)), b.wall((10, -3.5), (10, 0))
    b.room("corridor", 0, 0, 10, 1.3)
    b.room("A", 0, 1.3, 3.5, 5.3)
    b.polygon_room("B", [(3.5, 1.3), (7.0, 1.3), (7.0, 4.3), (6.0, 5.3), (3.5, 5.3)])
    b.room("C", 7.0, 1.3, 10, 4.3)
    b.room("D", 0, -3.5, 4.5, 0)
    b.room("E", 5.0, -3.5, 10, 0)
    b.obj("bed", 1.0, 4.2, [1.6, 2.0, 0.55])
    b.obj("wardrobe", 3.2, 3.6, [0.55, 1.8, 2.2], clutter=True)
    b.obj("chair", 1.0, 2.2, [0.5, 0.5, 0.9], yaw=0.4)
    b.obj("sofa", 5.2, 4.7, [2.0, 0.9, 0.8])
    b.obj("tvmonitor", 6.85, 2.8, [0.15, 1.1, 1.1])
    b.obj("pottedplant", 4.0, 1.8, [0.4, 0.4, 1.0])
    b.obj("toilet", 9.6, 3.8, [0.4, 0.6, 0.8])
    b.obj("sink", 7.5, 4.0, [0.5, 0.4, 0.9])
    b.obj("bookshelf", 2.2, -3.25, [2.4, 0.45, 2.1], clutter=True)
    b.obj("dining table", 2.2, -1.8, [1.4, 0.8, 0.75], yaw=0.2)
    b.obj("chair", 1.3, -1.8, [0.5, 0.5, 0.9])
    b.obj("refrigerator", 9.6, -3.1, [0.7, 0.7, 1.8])
    b.obj("oven", 8.5, -3.2, [0.6, 0.6, 0.9])
    b.obj("cartons", 5.4, -1.0, [0.6, 0.8, 1.9], clutter=True)
    b.obj("chair", 7.0, -1.6, [0.5, 0.5, 0.9], yaw=-0.3)
    b.obj("bench", 5.0, 0.25, [1.2, 0.4, 0.45])
    b.path = [[0.6, 0.65], [1.45, 0.65], [1.45, 2.3], [2.4, 3.0], [1.0, 3.2], [1.45, 2.0], [1.45, 0.65],
              [4.95, 0.65], [4.95, 2.4], [5.8, 3.6], [4.3, 3.8], [4.95, 2.2], [4.95, 0.65], [8.45, 0.65],
              [8.45, 2.3], [9.2, 3.2], [8.45, 2.0], [8.45, 0.65], [6.65, 0.65], [6.65, -1.0], [8.0, -2.3],
              [6.2, -2.6], [6.65, -0.8], [6.65, 0.65], [2.45, 0.65], [2.45, -1.0], [3.5, -2.4], [1.0, -2.7],
              [0.8, -0.8], [2.45, -0.6], [2.45, 0.65], [1.45, 0.65], [1.45, 2.3], [2.2, 2.8], [1.45, 1.9],
              [1.45, 0.65], [0.6, 0.65]]
    return b.rotated(-0.6, origin=(0.0, 0.0))


def house3():
    b = Builder("house3")
    # hall: x 0..2, y 0..4 ; living: x 2..7, y 0..6 ; kitchen: x 7..10, y 2..6 open to living over y 3..5
    # bedroom: x 2..6, y 6..9.5 ; bath: x 0..2, y 4..6.5 ; study: x -2.8..0, y 0..2.5
    b.wall((0, 0), (2, 0))
    b.wall((0, 0), (0, 4), doors=[(0.8, 1.7)])           # hall west: door to study
    b.wall((2, 0), (2, 4), doors=[(1.5, 2.4)])           # hall east = living west: door
    b.wall((0, 4), (2, 4), doors=[(0.6, 1.4)])           # hall north: door to bath
    b.wall((2, 0), (7, 0))                               # living south
    b.wall((2, 4), (2, 6))                               # living west, north part (bath's east)
    b.wall((2, 6), (6, 6), doors=[(3.5, 4.4)])           # living north = bedroom south
    b.wall((6, 6), (7, 5.0))                             # a diagonal corner of the living room
    b.wall((7, 0), (7, 3))                               # living east, south part
    # kitchen
    b.wall((7, 2), (10, 2)), b.wall((10, 2), (10, 6)), b.wall((10, 6), (7, 6)), b.wall((7, 5.0), (7, 6))
    # bedroom
    b.wall((2, 6), (2, 9.5)), b.wall((2, 9.5), (6, 9.5)), b.wall((6, 9.5), (6, 6))
    # bath
    b.wall((0, 4), (0, 6.5)), b.wall((0, 6.5), (2, 6.5))
    # study
    b.wall((0, 0), (-2.8, 0)), b.wall((-2.8, 0), (-2.8, 2.5)), b.wall((-2.8, 2.5), (0, 2.5))
    b.room("hall", 0, 0, 2, 4)
    b.polygon_room("living", [(2, 0), (7, 0), (7, 5.0), (6, 6), (2, 6)])
    b.room("kitchen", 7, 2, 10, 6)
    b.room("bedroom", 2, 6, 6, 9.5)
    b.room("bath", 0, 4, 2, 6.5)
    b.room("study", -2.8, 0, 0, 2.5)
    b.obj("bench", 0.3, 3.0, [0.4, 1.0, 0.45], yaw=0.0)
    b.obj("sofa", 4.5, 0.5, [2.0, 0.9, 0.8])
    b.obj("tvmonitor", 4.5, 5.85, [1.2, 0.15, 1.1])
    b.obj("chair", 3.0, 3.0, [0.6, 0.6, 0.9], yaw=0.8)
    b.obj("pottedplant", 6.6, 0.4, [0.5, 0.5, 1.2])
    b.obj("shelves", 2.25, 5.0, [0.45, 1.6, 2.1], clutter=True)
    b.obj("refrigerator", 9.6, 5.6, [0.7, 0.7, 1.8])
    b.obj("oven", 8.5, 5.7, [0.6, 0.6, 0.9])
    b.obj("kitchen units", 9.7, 3.4, [0.6, 2.0, 0.9], clutter=True)
    b.obj("dining table", 8.3, 3.3, [1.2, 0.8, 0.75])
    b.obj("chair", 8.3, 2.6, [0.5, 0.5, 0.9])
    b.obj("bed", 3.0, 8.3, [1.6, 2.0, 0.55])
    b.obj("wardrobe", 5.7, 8.5, [0.6, 1.2, 2.1], clutter=True)
    b.obj("toilet", 1.6, 6.1, [0.4, 0.6, 0.8])
    b.obj("sink", 0.3, 5.2, [0.45, 0.5, 0.9])
    b.obj("chair", -1.4, 1.6, [0.5, 0.5, 0.9])
    b.obj("book", -2.55, 1.0, [0.35, 1.0, 1.9])
    b.path = [[1.0, 0.6], [1.0, 1.25], [-0.6, 1.25], [-2.0, 0.8], [-1.2, 0.6], [-0.6, 1.25], [1.0, 1.25], [1.0, 3.4],
              [1.0, 4.6], [0.9, 5.6], [1.0, 4.6], [1.0, 1.95], [3.0, 1.95], [5.5, 1.8], [6.2, 3.9], [8.5, 4.3],
              [9.0, 4.5], [7.5, 4.0], [5.5, 3.5], [4.0, 4.6], [3.95, 5.6], [3.95, 7.0], [4.6, 8.0], [3.6, 6.9],
              [3.95, 6.6], [3.95, 5.4], [3.4, 2.2], [2.6, 1.95], [1.0, 1.95], [1.0, 0.6]]
    return b.rotated(0.9, origin=(0.0, 0.0))


def askew():
    b = Builder("askew")
    # a hall (x 0..6, y 0..2); north, a living room whose east wall leans 5.7 degrees (inside the
    # back-end's square gate); south, a bedroom whose south wall runs 10 degrees off (outside it);
    # east, a study
    b.wall((0, 0), (6, 0), doors=[(1.5, 2.4)])
    b.wall((0, 2), (6, 2), doors=[(2.0, 2.9)])
    b.wall((0, 0), (0, 2)), b.wall((6, 0), (6, 2), doors=[(0.5, 1.4)])
    b.wall((0, 2), (0, 7)), b.wall((0, 7), (6.5, 7)), b.wall((6, 2), (6.5, 7))
    b.wall((0, 0), (0, -4.2)), b.wall((0, -4.2), (4, -3.5)), b.wall((4, -3.5), (4, 0))
    b.wall((6, -2), (6, 0)), b.wall((6, -2), (9, -2)), b.wall((9, -2), (9, 2)), b.wall((9, 2), (6, 2))
    b.room("hall", 0, 0, 6, 2)
    b.polygon_room("living", [(0, 2), (6, 2), (6.5, 7), (0, 7)])
    b.polygon_room("bedroom", [(0, 0), (4, 0), (4, -3.5), (0, -4.2)])
    b.room("study", 6, -2, 9, 2)
    b.obj("bench", 4.0, 1.75, [1.2, 0.4, 0.45])
    b.obj("sofa", 0.5, 5.5, [0.9, 2.0, 0.8])
    b.obj("chair", 3.5, 5.2, [0.5, 0.5, 0.9], yaw=0.3)
    b.obj("pottedplant", 0.4, 6.6, [0.4, 0.4, 1.0])
    b.obj("tvmonitor", 3.2, 6.85, [1.1, 0.15, 1.1])
    b.obj("bed", 1.0, -1.7, [1.4, 1.8, 0.55])
    b.obj("chair", 3.4, -1.0, [0.5, 0.5, 0.9])
    b.obj("chair", 8.2, 1.2, [0.5, 0.5, 0.9])
    b.obj("bookshelf", 8.7, 0.0, [0.4, 1.6, 2.0], clutter=True)
    b.obj("pottedplant", 6.5, -1.6, [0.4, 0.4, 1.0])
    b.path = [[0.8, 1.0], [2.45, 1.0], [2.45, 3.0], [4.5, 4.5], [5.5, 6.0], [1.7, 6.2], [1.3, 3.5], [2.45, 3.0],
              [2.45, 1.0], [5.0, 1.0], [6.5, 0.95], [8.0, 0.0], [7.0, -1.5], [6.5, 0.95], [5.0, 1.0], [1.95, 1.0],
              [1.95, -1.0], [3.0, -3.0], [0.8, -3.5], [3.2, -2.0], [1.95, -0.8], [1.95, 1.0], [0.8, 1.0]]
    return b.rotated(0.3, origin=(0.0, 0.0))


def manor():
    b = Builder("manor")
    # a 16 m corridor (y 0..1.2); north: a 2 x 2 m closet, a bath, a room with two cut corners;
    # south: a 12 x 8 m great room (two doors, a kitchen island, two pillars, a cut corner);
    # east, through a door in the corridor's end wall, a bedroom
    b.wall((0, 0), (16, 0), doors=[(4.0, 5.0), (11.0, 12.0)])
    b.wall((0, 1.2), (16, 1.2), doors=[(1.5, 2.3), (4.0, 4.8), (8.0, 8.9)])
    b.wall((0, 0), (0, 1.2))
    b.wall((16, -1.4), (16, 2.6), doors=[(1.6, 2.4)])
    b.wall((1, 1.2), (1, 3.2)), b.wall((1, 3.2), (3, 3.2)), b.wall((3, 1.2), (3, 4.2))
    b.wall((3, 4.2), (6, 4.2)), b.wall((6, 1.2), (6, 4.4))
    b.wall((6, 4.4), (6.8, 5.2)), b.wall((6.8, 5.2), (10.2, 5.2))
    b.wall((10.2, 5.2), (11, 4.4)), b.wall((11, 4.4), (11, 1.2))
    b.wall((2, 0), (2, -6.5)), b.wall((2, -6.5), (3.5, -8)), b.wall((3.5, -8), (14, -8)), b.wall((14, -8), (14, 0))
    b.wall((16, 2.6), (20, 2.6)), b.wall((20, 2.6), (20, -1.4)), b.wall((20, -1.4), (16, -1.4))
    b.room("corridor", 0, 0, 16, 1.2)
    b.room("closet", 1, 1.2, 3, 3.2)
    b.room("bath", 3, 1.2, 6, 4.2)
    b.polygon_room("study", [(6, 1.2), (11, 1.2), (11, 4.4), (10.2, 5.2), (6.8, 5.2), (6, 4.4)])
    b.polygon_room("great", [(2, 0), (14, 0), (14, -8), (3.5, -8), (2, -6.5)])
    b.room("bedroom", 16, -1.4, 20, 2.6)
    b.obj("book", 2.7, 2.2, [0.4, 1.0, 1.9])
    b.obj("toilet", 5.7, 3.9, [0.4, 0.6, 0.8])
    b.obj("sink", 3.3, 3.95, [0.45, 0.5, 0.9])
    b.obj("bed", 10.1, 2.4, [1.6, 2.0, 0.55])
    b.obj("wardrobe", 6.3, 2.5, [0.55, 1.6, 2.1], clutter=True)
    b.obj("pottedplant", 10.5, 4.0, [0.4, 0.4, 1.0])
    b.obj("island", 8.0, -4.0, [2.4, 1.0, 0.9], clutter=True)
    b.obj("pillar", 5.0, -5.5, [0.4, 0.4, 2.5], clutter=True)
    b.obj("pillar", 11.0, -2.5, [0.4, 0.4, 2.5], clutter=True)
    b.obj("sofa", 4.0, -7.4, [2.0, 0.9, 0.8])
    b.obj("tvmonitor", 9.5, -7.9, [1.2, 0.15, 1.1])
    b.obj("dining table", 12.8, -6.6, [1.4, 0.9, 0.75])
    b.obj("chair", 12.8, -5.8, [0.5, 0.5, 0.9])
    b.obj("refrigerator", 13.6, -1.0, [0.7, 0.7, 1.8])
    b.obj("oven", 13.65, -2.2, [0.6, 0.6, 0.9])
    b.obj("sink", 13.7, -3.2, [0.5, 0.4, 0.9])
    b.obj("pottedplant", 2.4, -0.4, [0.4, 0.4, 1.0])
    b.obj("bed", 19.2, -0.4, [1.6, 2.0, 0.55])
    b.obj("wardrobe", 16.3, -0.9, [0.5, 0.9, 2.1], clutter=True)
    b.obj("chair", 19.5, 2.1, [0.5, 0.5, 0.9])
    b.path = [[0.6, 0.6], [1.9, 0.6], [1.9, 2.4], [1.9, 0.6], [4.4, 0.6], [4.4, 2.5], [5.2, 3.3], [3.9, 3.3],
              [4.4, 2.4], [4.4, 0.6], [8.45, 0.6], [8.45, 2.6], [7.0, 4.0], [9.0, 4.4], [8.45, 2.6], [8.45, 0.6],
              [15.4, 0.6], [16.6, 0.6], [17.2, 2.0], [18.8, 2.1], [17.4, -0.8], [16.6, 0.6], [15.4, 0.6],
              [11.5, 0.6], [11.5, -1.2], [12.5, -4.0], [10.0, -6.8], [6.0, -6.8], [3.5, -6.5], [3.5, -4.0],
              [4.5, -2.0], [6.5, -2.0], [9.0, -2.2], [9.8, -4.0], [8.0, -5.6], [6.0, -4.5], [4.5, -1.5],
              [4.5, 0.6], [0.6, 0.6]]
    return b.rotated(0.5, origin=(0.0, 0.0))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    os.makedirs(sys.argv[1], exist_ok=True)
    for builder in (flat2(), house3(), askew(), manor()):
        builder.write(sys.argv[1])
