#!/usr/bin/env python3
"""Writes the bundled worlds of assets/worlds/ (roomslam-world/1, see docs/formats.md).

The worlds are data; this script only keeps their geometry readable and consistent (doorways as
gaps, rooms as rectangles, an optional rotation of the whole building). Run it from the repository
root: python3 scripts/make_worlds.py
"""
import json
import math
import os


class Builder:
    def __init__(self, name):
        self.name = name
        self.walls, self.objects, self.rooms, self.path = [], [], [], []

    def wall(self, a, b, glass=False, doors=()):
        """A straight wall from a to b with doorways given as (start, end) distances along it."""
        length = math.dist(a, b)
        ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
        cuts = [0.0]
        for start, end in sorted(doors):
            cuts += [start, end]
        cuts.append(length)
        for s, e in zip(cuts[0::2], cuts[1::2]):
            if e - s > 1e-6:
                self.walls.append({"from": [a[0] + ux * s, a[1] + uy * s],
                                   "to": [a[0] + ux * e, a[1] + uy * e],
                                   "height": 2.5, "glass": glass})

    def obj(self, cls, x, y, size, yaw=0.0, clutter=False):
        """An object; clutter (a cupboard, cartons) is of no detector class and never mapped."""
        o = {"class": cls, "position": [x, y], "size": size, "yaw": yaw}
        if clutter:
            o["clutter"] = True
        self.objects.append(o)

    def room(self, name, x0, y0, x1, y1):
        self.rooms.append({"name": name, "polygon": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]})

    def polygon_room(self, name, corners):
        """A room of any shape (an L, a cut corner): its corners in order."""
        self.rooms.append({"name": name, "polygon": [list(c) for c in corners]})

    def rotated(self, angle, origin=(0.0, 0.0)):
        c, s = math.cos(angle), math.sin(angle)

        def r(p):
            x, y = p[0] - origin[0], p[1] - origin[1]
            return [round(origin[0] + c * x - s * y, 4), round(origin[1] + s * x + c * y, 4)]

        for w in self.walls:
            w["from"], w["to"] = r(w["from"]), r(w["to"])
        for o in self.objects:
            o["position"] = r(o["position"])
            o["yaw"] = round(o["yaw"] + angle, 6)
        for room in self.rooms:
            room["polygon"] = [r(p) for p in room["polygon"]]
        self.path = [r(p) for p in self.path]
        return self

    def write(self, folder):
        world = {"format": "roomslam-world/1", "name": self.name, "walls": self.walls,
                 "objects": self.objects, "rooms": self.rooms, "path": self.path}
        # One wall, object, room or waypoint per line keeps the files readable and diffable.
        lines = []
        for key, value in world.items():
            if isinstance(value, list):
                items = ",\n    ".join(json.dumps(v) for v in value)
                lines.append(f'  "{key}": [\n    {items}\n  ]')
            else:
                lines.append(f'  "{key}": {json.dumps(value)}')
        with open(os.path.join(folder, self.name + ".json"), "w") as f:
            f.write("{\n" + ",\n".join(lines) + "\n}\n")


def demo():
    """An office floor: a corridor with three rooms north of it, a kitchen south of it."""
    b = Builder("demo")
    b.wall((0, 0), (16, 0), doors=[(6.5, 7.5)])                      # corridor, south side
    b.wall((0, 2), (16, 2), doors=[(2, 3), (7, 8), (12.5, 13.5)])    # corridor, north side
    b.walls[-1]["glass"] = True                                      # lounge front is glass
    b.wall((0, 0), (0, 7))
    b.wall((16, 0), (16, 7))
    b.wall((0, 7), (16, 7))
    b.wall((5, 2), (5, 7))
    b.wall((10, 2), (10, 7))
    b.wall((3, 0), (3, -5))
    b.wall((11, 0), (11, -5))
    b.wall((3, -5), (11, -5))
    b.room("corridor", 0, 0, 16, 2)
    b.room("office", 0, 2, 5, 7)
    b.room("meeting", 5, 2, 10, 7)
    b.room("lounge", 10, 2, 16, 7)
    b.room("kitchen", 3, -5, 11, 0)
    # office
    b.obj("dining table", 3.9, 6.3, [1.4, 0.7, 0.75])
    b.obj("chair", 3.9, 5.6, [0.5, 0.5, 0.9])
    b.obj("tvmonitor", 3.9, 6.7, [0.6, 0.2, 1.2])
    b.obj("pottedplant", 0.5, 6.5, [0.5, 0.5, 1.1])
    # meeting room
    b.obj("dining table", 7.5, 6.0, [2.0, 0.9, 0.75])
    b.obj("chair", 6.8, 5.3, [0.5, 0.5, 0.9])
    b.obj("chair", 8.2, 5.3, [0.5, 0.5, 0.9])
    b.obj("tvmonitor", 9.7, 4.5, [0.2, 1.0, 1.5])
    # lounge
    b.obj("sofa", 14.8, 6.4, [1.8, 0.8, 0.8])
    b.obj("refrigerator", 10.5, 6.5, [0.7, 0.7, 1.8])
    b.obj("pottedplant", 15.5, 2.6, [0.5, 0.5, 1.1])
    # kitchen
    b.obj("refrigerator", 3.5, -4.5, [0.7, 0.7, 1.8])
    b.obj("sink", 6.0, -4.6, [0.9, 0.6, 0.9])
    b.obj("microwave", 8.0, -4.7, [0.6, 0.5, 1.1])
    b.obj("dining table", 9.5, -2.0, [1.2, 0.8, 0.75])
    b.obj("chair", 9.5, -1.2, [0.5, 0.5, 0.9])
    # corridor
    b.obj("bench", 10.5, 0.3, [1.2, 0.4, 0.45])
    b.path = [[1.0, 1.0], [2.5, 1.0], [2.5, 4.0], [3.5, 4.5], [1.5, 5.0], [1.5, 3.2],
              [2.5, 3.0], [2.5, 1.0], [7.5, 1.0], [7.5, 4.0], [8.8, 4.2], [6.2, 4.5],
              [6.2, 3.2], [7.5, 3.0], [7.5, 1.0], [13.0, 1.0], [13.0, 4.0], [14.5, 5.0],
              [11.5, 5.0], [11.5, 3.5], [13.0, 3.0], [13.0, 1.0], [7.0, 1.0], [7.0, -2.0],
              [9.0, -3.5], [5.0, -3.5], [4.5, -1.5], [7.0, -1.0], [7.0, 1.0], [1.5, 1.0]]
    return b


def l_shape():
    """An L-shaped corridor with two rooms off each leg, the whole building turned by 25 deg."""
    b = Builder("l_shape")
    b.wall((0, 0), (12, 0), doors=[(2.5, 3.5)])                  # long leg, south side
    b.wall((0, 2), (10, 2), doors=[(4.0, 5.0)])                  # long leg, north side
    b.wall((0, 0), (0, 2))
    b.wall((12, 0), (12, 12))                                    # short leg, east side
    b.wall((10, 2), (10, 12), doors=[(3.0, 4.0), (7.0, 8.0)])    # short leg, west side
    b.wall((10, 12), (12, 12))
    b.wall((1, 0), (1, -5)), b.wall((6, 0), (6, -5)), b.wall((1, -5), (6, -5))   # room S
    b.wall((2, 2), (2, 7)), b.wall((2, 7), (10, 7))                              # room N
    b.wall((5, 7), (5, 12)), b.wall((5, 12), (10, 12))                           # room NE
    b.room("corridor long", 0, 0, 12, 2)
    b.room("corridor short", 10, 2, 12, 12)
    b.room("store", 1, -5, 6, 0)
    b.room("lab", 2, 2, 10, 7)
    b.room("library", 5, 7, 10, 12)
    b.obj("refrigerator", 1.5, -4.4, [0.7, 0.7, 1.8])
    b.obj("bench", 4.5, -4.6, [1.4, 0.5, 0.45])
    b.obj("chair", 5.4, -1.0, [0.5, 0.5, 0.9])
    b.obj("dining table", 6.0, 5.8, [1.8, 0.9, 0.75])
    b.obj("chair", 6.0, 5.0, [0.5, 0.5, 0.9])
    b.obj("tvmonitor", 2.4, 5.0, [0.2, 0.9, 1.4])
    b.obj("laptop", 8.8, 6.4, [0.4, 0.3, 0.9])
    b.obj("book", 5.6, 11.4, [0.8, 0.4, 1.8])
    b.obj("book", 7.6, 11.4, [0.8, 0.4, 1.8])
    b.obj("sofa", 6.0, 8.0, [0.8, 1.6, 0.8])
    b.obj("pottedplant", 11.5, 11.4, [0.5, 0.5, 1.1])
    b.path = [[0.8, 1.0], [3.0, 1.0], [3.0, -2.5], [4.5, -3.2], [2.2, -3.5], [2.2, -1.5],
              [3.0, -0.8], [3.0, 1.0], [4.5, 1.0], [4.5, 3.8], [7.5, 4.2], [8.5, 3.2],
              [4.5, 3.2], [4.5, 1.0], [11.0, 1.0], [11.0, 9.5], [8.5, 9.5], [8.0, 10.5],
              [6.5, 9.8], [8.0, 9.2], [11.0, 9.5], [11.0, 1.0], [1.5, 1.0]]
    return b.rotated(math.radians(25.0))


def ring():
    """A corridor around a central block, with rooms outside it: the corridor is revisited."""
    b = Builder("ring")
    # outer boundary of the corridor ring: x 0..14, y 0..10, corridor 1.8 wide, block in middle
    b.wall((0, 0), (14, 0), doors=[(3.0, 4.0), (10.0, 11.0)])     # ring, south outer
    b.wall((14, 0), (14, 10), doors=[(4.5, 5.5)])                 # ring, east outer
    b.wall((14, 10), (0, 10), doors=[(6.5, 7.5)])                 # ring, north outer
    b.wall((0, 10), (0, 0))
    b.wall((1.8, 1.8), (12.2, 1.8)), b.wall((12.2, 1.8), (12.2, 8.2))   # central block
    b.wall((12.2, 8.2), (1.8, 8.2)), b.wall((1.8, 8.2), (1.8, 1.8))
    b.wall((0, 0), (0, -5)), b.wall((7, 0), (7, -5)), b.wall((0, -5), (7, -5))    # room SW
    b.wall((14, 0), (14, -5)), b.wall((7, -5), (14, -5))                          # room SE
    b.wall((14, 2), (19, 2)), b.wall((19, 2), (19, 8)), b.wall((14, 8), (19, 8))  # room E
    b.wall((4, 10), (4, 15)), b.wall((10, 10), (10, 15)), b.wall((4, 15), (10, 15))  # room N
    b.room("ring south", 0, 0, 14, 1.8)
    b.room("ring east", 12.2, 1.8, 14, 8.2)
    b.room("ring north", 0, 8.2, 14, 10)
    b.room("ring west", 0, 1.8, 1.8, 8.2)
    b.room("room sw", 0, -5, 7, 0)
    b.room("room se", 7, -5, 14, 0)
    b.room("room e", 14, 2, 19, 8)
    b.room("room n", 4, 10, 10, 15)
    b.obj("chair", 1.2, -4.2, [0.5, 0.5, 0.9])
    b.obj("dining table", 2.2, -4.2, [1.2, 0.7, 0.75])
    b.obj("pottedplant", 6.4, -0.6, [0.5, 0.5, 1.1])
    b.obj("sofa", 12.5, -4.4, [1.8, 0.8, 0.8])
    b.obj("tvmonitor", 8.0, -4.8, [1.0, 0.2, 1.4])
    b.obj("bench", 18.5, 5.0, [0.4, 1.4, 0.45])
    b.obj("refrigerator", 18.4, 7.4, [0.7, 0.7, 1.8])
    b.obj("chair", 16.5, 2.6, [0.5, 0.5, 0.9])
    b.obj("bed", 7.0, 14.0, [2.0, 1.4, 0.6])
    b.obj("clock", 4.5, 14.6, [0.4, 0.4, 1.9])
    b.obj("pottedplant", 9.5, 10.6, [0.5, 0.5, 1.1])
    b.path = [[3.5, 0.9], [10.5, 0.9], [10.5, -2.5], [12.0, -3.0], [9.0, -3.2], [9.0, -1.0],
              [10.5, -0.5], [10.5, 0.9], [13.1, 0.9], [13.1, 5.0], [16.5, 5.0], [17.5, 6.5],
              [16.0, 7.0], [15.5, 3.5], [16.5, 5.0], [13.1, 5.0], [13.1, 9.1], [7.0, 9.1],
              [7.0, 12.5], [8.5, 13.0], [5.5, 12.8], [7.0, 12.0], [7.0, 9.1], [0.9, 9.1],
              [0.9, 0.9], [3.5, 0.9], [3.5, -2.5], [5.0, -3.5], [2.0, -3.0], [3.5, -1.0],
              [3.5, 0.9], [10.5, 0.9]]
    return b


def suite():
    """Four rooms in a square, doors between neighbours, no corridor: the robot starts in a room."""
    b = Builder("suite")
    b.wall((0,0),(8,0)); b.wall((8,0),(8,8)); b.wall((8,8),(0,8)); b.wall((0,8),(0,0))
    b.wall((4,0),(4,8), doors=[(1.5,2.5),(5.5,6.5)])
    b.wall((0,4),(8,4), doors=[(1.5,2.5),(5.5,6.5)])
    b.room("a",0,0,4,4); b.room("b",4,0,8,4); b.room("c",0,4,4,8); b.room("d",4,4,8,8)
    b.obj("chair",0.6,0.6,[0.5,0.5,0.9]); b.obj("dining table",1.0,3.3,[1.2,0.7,0.75])
    b.obj("sofa",7.3,1.5,[0.8,1.8,0.8]); b.obj("tvmonitor",5.5,0.3,[1.0,0.2,1.4])
    b.obj("bed",6.5,7.0,[2.0,1.4,0.6]); b.obj("clock",7.6,4.5,[0.4,0.4,1.9])
    b.obj("refrigerator",0.5,7.5,[0.7,0.7,1.8]); b.obj("pottedplant",3.5,4.5,[0.5,0.5,1.1])
    b.path = [[2,1.5],[3,2],[2,3],[1,2],[2,1.5],[2,2],[6,2],[6.5,3],[5,3],[6,2],[6,6],[7,5],[5,6.5],[6,6],
              [2,6],[1,7],[3,6.5],[2,6],[2,2],[2,1]]
    return b

def t_junction():
    """A T-shaped corridor with three rooms of different sizes, the building turned by -40 deg."""
    b = Builder("t_junction")
    b.wall((0,0),(14,0), doors=[(10.5,11.5)])
    b.wall((0,2),(6,2)); b.wall((8,2),(14,2))
    b.wall((0,0),(0,2)); b.wall((14,0),(14,2))
    b.wall((6,2),(6,10), doors=[(4,5)]); b.wall((8,2),(8,10), doors=[(2.5,3.5)]); b.wall((6,10),(8,10))
    b.wall((2,4),(6,4)); b.wall((2,4),(2,9)); b.wall((2,9),(6,9))
    b.wall((8,3),(13,3)); b.wall((13,3),(13,8)); b.wall((8,8),(13,8))
    b.wall((9,0),(9,-4)); b.wall((14,0),(14,-4)); b.wall((9,-4),(14,-4))
    b.room("main",0,0,14,2); b.room("stem",6,2,8,10); b.room("west",2,4,6,9); b.room("east",8,3,13,8); b.room("south",9,-4,14,0)
    b.obj("chair",2.5,8.4,[0.5,0.5,0.9]); b.obj("dining table",3.5,5.0,[1.4,0.8,0.75]); b.obj("laptop",5.4,8.5,[0.4,0.3,0.9])
    b.obj("sofa",12.4,5.5,[0.8,1.8,0.8]); b.obj("tvmonitor",10.5,7.8,[1.0,0.2,1.4]); b.obj("pottedplant",8.5,3.5,[0.5,0.5,1.1])
    b.obj("refrigerator",13.4,-3.4,[0.7,0.7,1.8]); b.obj("sink",10.0,-3.6,[0.9,0.6,0.9]); b.obj("bench",7.0,9.6,[1.2,0.4,0.45])
    b.path = [[1,1],[7,1],[7,6.5],[4,6.5],[3,5.5],[4.5,7.5],[4,6.5],[7,6.5],[7,5],[10.5,5],[11.5,6.5],[10,4],[10.5,5],[7,5],
              [7,8.8],[7,1],[11,1],[11,-2],[12.5,-2.8],[10.5,-2.5],[11,-1],[11,1],[1.5,1]]
    return b.rotated(math.radians(-40))

def hall():
    """A 10 m x 8 m hall, furniture in its middle, two offices off its north side."""
    b = Builder("hall")
    b.wall((0,0),(10,0)); b.wall((10,0),(10,8)); b.wall((0,0),(0,11))
    b.wall((0,8),(10,8), doors=[(1.5,2.5),(6,7)])
    b.wall((0,11),(10,11)); b.wall((10,8),(10,11)); b.wall((4,8),(4,11))
    b.room("hall",0,0,10,8); b.room("office1",0,8,4,11); b.room("office2",4,8,10,11)
    b.obj("dining table",5,4,[2.0,1.0,0.75]); b.obj("chair",4.5,3.2,[0.5,0.5,0.9]); b.obj("chair",5.5,4.8,[0.5,0.5,0.9])
    b.obj("sofa",9.4,1.5,[0.8,1.8,0.8]); b.obj("pottedplant",0.5,0.5,[0.5,0.5,1.1]); b.obj("tvmonitor",0.2,4,[0.2,1.0,1.4])
    b.obj("laptop",3.5,10.5,[0.4,0.3,0.9]); b.obj("refrigerator",9.5,10.5,[0.7,0.7,1.8]); b.obj("book",6.5,10.7,[0.8,0.4,1.8])
    b.path = [[2,2],[8,2],[8,6],[2,6],[2,2],[2,7],[2,9.5],[3,10],[1,10],[2,9.5],[2,7],[6.5,7],[6.5,9.5],[8.5,9.5],[5.5,9.5],[6.5,9.5],[6.5,7],[2,2]]
    return b

def small_rooms():
    """A narrow corridor with four small rooms off it: objects are mostly seen from close by."""
    b = Builder("small_rooms")
    b.wall((0,0),(13,0), doors=[(2,2.9),(8.5,9.4)]); b.wall((0,1.5),(13,1.5), doors=[(5,5.9),(11,11.9)])
    b.wall((0,0),(0,1.5)); b.wall((13,0),(13,1.5))
    b.wall((0.5,0),(0.5,-3.5)); b.wall((4,0),(4,-3.5)); b.wall((0.5,-3.5),(4,-3.5))
    b.wall((7,0),(7,-3.5)); b.wall((10.5,0),(10.5,-3.5)); b.wall((7,-3.5),(10.5,-3.5))
    b.wall((3.5,1.5),(3.5,5)); b.wall((7,1.5),(7,5)); b.wall((3.5,5),(7,5))
    b.wall((9.5,1.5),(9.5,5)); b.wall((13,1.5),(13,5)); b.wall((9.5,5),(13,5))
    b.room("corridor",0,0,13,1.5); b.room("s1",0.5,-3.5,4,0); b.room("s2",7,-3.5,10.5,0); b.room("n1",3.5,1.5,7,5); b.room("n2",9.5,1.5,13,5)
    b.obj("chair",1.0,-3.0,[0.5,0.5,0.9]); b.obj("tvmonitor",3.5,-3.3,[1.0,0.2,1.4]); b.obj("bed",9.5,-2.5,[1.4,2.0,0.6])
    b.obj("sofa",6.5,4.3,[0.8,1.8,0.8]); b.obj("pottedplant",4,4.5,[0.5,0.5,1.1]); b.obj("refrigerator",12.5,4.5,[0.7,0.7,1.8]); b.obj("sink",10.2,4.6,[0.9,0.6,0.9])
    b.path = [[0.8,0.75],[2.45,0.75],[2.45,-2],[1.5,-2.5],[3,-2.5],[2.45,-1],[2.45,0.75],[5.45,0.75],[5.45,3],[4.5,3.5],[6,3.8],[5.45,3],[5.45,0.75],
              [8.95,0.75],[8.95,-2],[8,-2.8],[9.8,-1.5],[8.95,-1],[8.95,0.75],[11.45,0.75],[11.45,3],[10.5,3.8],[12,3],[11.45,2.5],[11.45,0.75],[1,0.75]]
    return b


# The worlds below break the rectangular-room assumptions (the realism issue, Part B).


def home():
    """A flat: a hallway, an L-shaped living room, a bedroom with a diagonal wall across a
    corner, a 2 x 2 m WC, furniture along the walls and a cupboard in the hallway."""
    b = Builder("home")
    b.wall((0, 0), (8, 0), doors=[(3.0, 4.0), (6.6, 7.4)])       # hallway, south: bedroom, WC
    b.wall((0, 1.5), (8, 1.5), doors=[(1.0, 2.0)])                # hallway, north: living room
    b.wall((0, 0), (0, 1.5))
    b.wall((8, 0), (8, 1.5))
    # the L: (0, 1.5) (6, 1.5) (6, 4.5) (3.5, 4.5) (3.5, 7) (0, 7)
    b.wall((0, 1.5), (0, 7)), b.wall((0, 7), (3.5, 7)), b.wall((3.5, 7), (3.5, 4.5))
    b.wall((3.5, 4.5), (6, 4.5)), b.wall((6, 4.5), (6, 1.5))
    # the bedroom, its corner at (5, -4) cut by a wall at 45 degrees
    b.wall((0, 0), (0, -4)), b.wall((0, -4), (3.5, -4)), b.wall((3.5, -4), (5, -2.5)), b.wall((5, -2.5), (5, 0))
    b.wall((6, 0), (6, -2)), b.wall((6, -2), (8, -2)), b.wall((8, -2), (8, 0))   # WC
    b.room("hallway", 0, 0, 8, 1.5)
    b.polygon_room("living", [(0, 1.5), (6, 1.5), (6, 4.5), (3.5, 4.5), (3.5, 7), (0, 7)])
    b.polygon_room("bedroom", [(0, -4), (3.5, -4), (5, -2.5), (5, 0), (0, 0)])
    b.room("wc", 6, -2, 8, 0)
    b.obj("sofa", 0.45, 3.2, [0.8, 1.8, 0.8])           # against the west wall
    b.obj("tvmonitor", 5.85, 3.0, [0.15, 1.0, 1.2])     # on the east wall
    b.obj("pottedplant", 5.6, 4.15, [0.4, 0.4, 1.0])
    b.obj("book", 1.5, 6.8, [1.2, 0.35, 1.9])           # a bookcase on the north wall
    b.obj("chair", 3.0, 6.3, [0.5, 0.5, 0.9])
    b.obj("dining table", 1.8, 5.4, [1.4, 0.8, 0.75])
    b.obj("bed", 1.1, -2.6, [1.6, 2.0, 0.6])            # against the west wall
    b.obj("chair", 4.6, -0.5, [0.5, 0.5, 0.9])
    b.obj("laptop", 0.3, -0.5, [0.5, 0.4, 0.8])
    b.obj("toilet", 7.0, -1.7, [0.4, 0.6, 0.8])
    b.obj("sink", 7.7, -0.9, [0.4, 0.5, 0.9])
    b.obj("cupboard", 4.5, 0.3, [1.0, 0.45, 1.9], clutter=True)
    b.path = [[0.7, 0.75], [1.5, 0.75], [1.5, 2.6], [4.6, 2.6], [4.6, 3.6], [1.9, 3.6], [1.9, 6.0],
              [2.6, 6.0], [2.6, 3.0], [1.5, 3.0], [1.5, 0.75], [3.5, 0.75], [3.5, -1.2], [1.9, -1.0],
              [2.6, -3.2], [3.8, -2.2], [3.5, -1.0], [3.5, 0.75], [7.0, 0.75], [7.0, -0.8], [6.6, -0.9],
              [7.0, -0.8], [7.0, 0.75], [0.7, 0.75]]
    return b


def open_plan():
    """A 12 x 8 m kitchen and living room in one, with a short half wall, an entrance hall and
    a 2 x 2 m store."""
    b = Builder("open_plan")
    b.wall((0, 0), (12, 0), doors=[(1.0, 2.0)])        # south: the hall's doorway
    b.wall((12, 0), (12, 8), doors=[(6.0, 6.9)])       # east: the store's door
    b.wall((12, 8), (0, 8)), b.wall((0, 8), (0, 0))
    b.wall((0, 0), (0, -2.5)), b.wall((0, -2.5), (3, -2.5)), b.wall((3, -2.5), (3, 0))   # hall
    b.wall((12, 5.5), (14, 5.5)), b.wall((14, 5.5), (14, 7.5)), b.wall((14, 7.5), (12, 7.5))  # store
    b.wall((7.0, 0), (7.0, 1.2))                       # a half wall, too short to bound a room
    b.room("kitchen and living", 0, 0, 12, 8)
    b.room("hall", 0, -2.5, 3, 0)
    b.room("store", 12, 5.5, 14, 7.5)
    b.obj("refrigerator", 11.55, 7.5, [0.7, 0.7, 1.8])
    b.obj("sink", 9.5, 7.65, [0.9, 0.6, 0.9])
    b.obj("oven", 8.2, 7.65, [0.6, 0.6, 0.9])
    b.obj("dining table", 9.0, 4.5, [1.8, 0.9, 0.75])
    b.obj("chair", 8.4, 3.7, [0.5, 0.5, 0.9])
    b.obj("chair", 9.6, 5.3, [0.5, 0.5, 0.9])
    b.obj("sofa", 0.45, 4.5, [0.8, 2.0, 0.8])
    b.obj("tvmonitor", 3.6, 7.85, [1.1, 0.15, 1.2])
    b.obj("pottedplant", 0.4, 7.6, [0.5, 0.5, 1.1])
    b.obj("chair", 3.2, 3.5, [0.6, 0.6, 0.9])
    b.obj("book", 5.5, 0.2, [1.2, 0.35, 1.9])
    b.obj("bench", 1.5, -2.2, [1.0, 0.4, 0.45])
    b.obj("cupboard", 6.5, 7.7, [0.9, 0.5, 2.0], clutter=True)
    b.obj("carton", 13.6, 7.1, [0.6, 0.5, 0.6], clutter=True)
    b.obj("bottle", 13.6, 6.0, [0.3, 0.3, 0.9])
    b.path = [[1.5, -1.6], [1.5, -0.8], [1.5, 1.6], [6.0, 1.6], [6.0, 2.4], [10.8, 2.2], [10.8, 6.45],
              [13.0, 6.45], [12.6, 6.45], [10.8, 6.45], [6.0, 6.2], [2.0, 6.2], [2.0, 2.2], [4.5, 4.2],
              [1.5, 1.2], [1.5, -1.6]]
    return b


def corridor40():
    """A 40 m corridor with rooms on both sides, driven out and back; the two rooms at its ends
    are alike, furniture and all."""
    b = Builder("corridor40")
    b.wall((0, 0), (40, 0), doors=[(13.5, 14.5), (25.5, 26.5)])   # south: two rooms
    b.wall((0, 2), (40, 2), doors=[(1.5, 2.5), (36.0, 37.0)])     # north: the two end rooms
    b.wall((0, 0), (0, 2)), b.wall((40, 0), (40, 2))
    for x0 in (0, 36):                                            # the end rooms, 4 x 4 m
        b.wall((x0 + 4, 2), (x0 + 4, 6)), b.wall((x0 + 4, 6), (x0, 6)), b.wall((x0, 6), (x0, 2))
    for x0 in (12, 24):                                           # the south rooms, 5 x 4 m
        b.wall((x0, 0), (x0, -4)), b.wall((x0, -4), (x0 + 5, -4)), b.wall((x0 + 5, -4), (x0 + 5, 0))
    b.room("corridor", 0, 0, 40, 2)
    b.room("west room", 0, 2, 4, 6)
    b.room("east room", 36, 2, 40, 6)
    b.room("south 1", 12, -4, 17, 0)
    b.room("south 2", 24, -4, 29, 0)
    for x0 in (0, 36):
        b.obj("bed", x0 + 1.0, 5.0, [1.6, 2.0, 0.6])
        b.obj("chair", x0 + 3.4, 4.2, [0.5, 0.5, 0.9])
        b.obj("tvmonitor", x0 + 3.85, 3.0, [0.15, 1.0, 1.2])
    b.obj("dining table", 14.5, -2.5, [1.8, 0.9, 0.75])
    b.obj("chair", 13.4, -2.5, [0.5, 0.5, 0.9])
    b.obj("refrigerator", 16.5, -3.5, [0.7, 0.7, 1.8])
    b.obj("sofa", 28.5, -2.0, [0.8, 1.8, 0.8])
    b.obj("pottedplant", 24.4, -3.6, [0.5, 0.5, 1.1])
    b.obj("bench", 20.0, 0.25, [1.2, 0.4, 0.45])
    b.obj("pottedplant", 8.0, 1.75, [0.4, 0.4, 1.0])
    b.obj("cupboard", 31.0, 0.3, [1.0, 0.45, 1.9], clutter=True)
    b.path = [[0.8, 1.0], [2.0, 1.0], [2.0, 3.2], [2.6, 4.2], [1.6, 3.0], [2.0, 1.0], [14.0, 1.0],
              [14.0, -1.5], [15.5, -2.0], [14.0, -1.0], [14.0, 1.0], [26.0, 1.0], [26.0, -1.5],
              [27.0, -2.6], [26.0, -1.0], [26.0, 1.0], [36.5, 1.0], [36.5, 3.2], [37.1, 4.2],
              [38.0, 3.0], [36.5, 1.5], [36.5, 1.0], [0.8, 1.0]]
    return b


def studio():
    """A flat turned 20 degrees off the map's axes: a 9 x 6 m living room with a 2 m tall
    cupboard against the west wall beside the way in, a bedroom with a slanted wall, a hall and
    a bath. The robot leaves the living room for the bedroom and comes back into it."""
    b = Builder("studio")
    b.wall((0, 0), (9, 0), doors=[(1.0, 2.0), (6.5, 7.4)])      # south: to the hall, to the bath
    b.wall((9, 0), (9, 6)), b.wall((9, 6), (0, 6), doors=[(2.0, 3.0)]), b.wall((0, 6), (0, 0))
    b.wall((0, 6), (0, 10)), b.wall((0, 10), (3.0, 10)), b.wall((3.0, 10), (5.0, 6))   # bedroom
    b.wall((0, 0), (0, -1.4)), b.wall((0, -1.4), (5.5, -1.4)), b.wall((5.5, -1.4), (5.5, 0))   # hall
    b.wall((6.0, 0), (6.0, -2.2)), b.wall((6.0, -2.2), (8.2, -2.2)), b.wall((8.2, -2.2), (8.2, 0))   # bath
    b.room("living", 0, 0, 9, 6)
    b.polygon_room("bedroom", [(0, 6), (5.0, 6), (3.0, 10), (0, 10)])
    b.room("hall", 0, -1.4, 5.5, 0)
    b.room("bath", 6.0, -2.2, 8.2, 0)
    b.obj("sofa", 4.0, 3.2, [2.0, 0.9, 0.8])
    b.obj("chair", 2.4, 4.6, [0.6, 0.6, 0.9], yaw=0.6)
    b.obj("chair", 5.8, 4.7, [0.6, 0.6, 0.9], yaw=-0.5)
    b.obj("tvmonitor", 4.0, 5.85, [1.2, 0.15, 1.1])
    b.obj("dining table", 7.4, 1.6, [1.2, 0.8, 0.75], yaw=0.3)
    b.obj("chair", 7.4, 0.9, [0.5, 0.5, 0.9], yaw=0.3)
    b.obj("pottedplant", 8.6, 5.6, [0.5, 0.5, 1.2])
    b.obj("cupboard", 0.3, 2.5, [0.5, 1.6, 2.0], clutter=True)
    b.obj("bed", 1.1, 8.3, [1.6, 2.0, 0.6])
    b.obj("book", 2.2, 9.8, [1.0, 0.35, 1.9])
    b.obj("toilet", 7.7, -1.8, [0.4, 0.6, 0.8])
    b.obj("sink", 6.4, -1.0, [0.4, 0.5, 0.9])
    b.obj("bench", 3.5, -1.15, [1.0, 0.4, 0.45])
    b.path = [[0.6, -0.7], [4.8, -0.7], [1.5, -0.7], [1.5, 1.2], [6.0, 1.2], [6.0, 2.2], [8.2, 3.0], [8.2, 5.0],
              [6.8, 5.3], [2.5, 5.3], [2.5, 7.2], [1.5, 6.6], [2.8, 7.0], [2.5, 5.3], [1.2, 4.0], [1.2, 2.0],
              [6.3, 2.3], [6.3, 0.4], [6.9, 0.3], [6.9, -0.8], [7.5, -1.2], [6.9, -0.8], [6.9, 0.3], [1.5, 0.6],
              [1.5, -0.7], [0.6, -0.7]]
    return b.rotated(0.35)


def room_in_room():
    """A study standing inside a living room against its north wall, so that the living room is a
    U around it; a corridor south and a bedroom east. The robot walks into both pockets beside the
    study before it enters the study (issue 42: a larger room mapped as one rectangle over a
    smaller one inside it)."""
    b = Builder("room_in_room")
    b.wall((0, -1.6), (13, -1.6)), b.wall((0, -1.6), (0, 7)), b.wall((0, 7), (9, 7)), b.wall((9, 0), (9, 7))
    b.wall((13, -1.6), (13, 5)), b.wall((9, 5), (13, 5))
    b.wall((0, 0), (13, 0), doors=[(1.0, 1.9), (10.5, 11.4)])   # corridor, north side
    b.wall((3, 4.5), (3, 7)), b.wall((6, 4.5), (6, 7)), b.wall((3, 4.5), (6, 4.5), doors=[(1.1, 1.9)])   # study
    b.room("corridor", 0, -1.6, 13, 0)
    b.polygon_room("living", [(0, 0), (9, 0), (9, 7), (6, 7), (6, 4.5), (3, 4.5), (3, 7), (0, 7)])
    b.room("study", 3, 4.5, 6, 7)
    b.room("bedroom", 9, 0, 13, 5)
    b.obj("sofa", 0.5, 2.5, [0.8, 1.8, 0.8])
    b.obj("tvmonitor", 8.85, 3.0, [0.15, 1.0, 1.1])
    b.obj("dining table", 8.3, 6.2, [0.9, 1.4, 0.75])
    b.obj("chair", 8.4, 4.9, [0.5, 0.5, 0.9])
    b.obj("pottedplant", 0.4, 6.6, [0.4, 0.4, 1.0])
    b.obj("chair", 3.6, 6.3, [0.5, 0.5, 0.9])
    b.obj("pottedplant", 5.6, 6.6, [0.4, 0.4, 1.0])
    b.obj("bed", 12.2, 3.9, [1.4, 2.0, 0.55])
    b.obj("chair", 9.5, 0.5, [0.5, 0.5, 0.9])
    b.obj("bench", 6.0, -1.3, [1.2, 0.45, 0.45])
    b.path = [[0.8, -0.8], [1.45, -0.8], [1.45, 1.5], [1.45, 5.8], [1.45, 3.6], [4.5, 3.6], [4.5, 5.6],
              [5.2, 5.6], [4.5, 5.6], [4.5, 3.6], [7.2, 3.6], [7.2, 5.8], [7.2, 1.2], [1.45, 1.2], [1.45, -0.8],
              [10.95, -0.8], [10.95, 1.5], [10.0, 2.6], [10.95, 1.5], [10.95, -0.8], [3.0, -0.8]]
    return b


def diagonal_hall():
    """A house square to the axes but for one wall: its hall runs east, then north, and the outer
    corner where it turns is one diagonal wall 4.2 m long. Seven rooms off the hall. The robot
    starts in the turn facing the diagonal wall (issue 42: a hall that turns at a diagonal wall
    mapped as one 45-degree room over most of the house)."""
    b = Builder("diagonal_hall")
    b.wall((0, -4), (9, -4)), b.wall((0, -4), (0, 10)), b.wall((0, 10), (14, 10)), b.wall((14, 3), (14, 10))
    b.wall((9, 3), (14, 3)), b.wall((9, -4), (9, 3))
    b.wall((0, 0), (9, 0), doors=[(2.0, 2.9), (5.0, 5.9)])      # hall's south side, two bedrooms beyond
    b.wall((6, 0), (9, 3))                                      # the diagonal wall at the turn
    b.wall((4.5, -4), (4.5, 0))
    b.wall((0, 2), (7, 2), doors=[(1.5, 2.4), (5.0, 5.9)])      # hall's north side
    b.wall((3.5, 2), (3.5, 6)), b.wall((0, 6), (7, 6))
    b.wall((7, 2), (7, 10), doors=[(5.5, 6.4)])                 # north leg, west side
    b.wall((9, 3), (9, 10), doors=[(1.2, 2.1), (5.0, 5.9)])     # north leg, east side
    b.wall((9, 6.5), (14, 6.5))
    b.polygon_room("hall", [(0, 0), (6, 0), (9, 3), (9, 10), (7, 10), (7, 2), (0, 2)])
    b.room("bedroom", 0, -4, 4.5, 0)
    b.room("living", 4.5, -4, 9, 0)
    b.room("kitchen", 0, 2, 3.5, 6)
    b.room("dining", 3.5, 2, 7, 6)
    b.room("lounge", 0, 6, 7, 10)
    b.room("guest", 9, 3, 14, 6.5)
    b.room("office", 9, 6.5, 14, 10)
    b.obj("chair", 0.5, -0.5, [0.5, 0.5, 0.9])
    b.obj("bed", 3.5, -3.0, [1.4, 2.0, 0.55])
    b.obj("sofa", 8.4, -1.5, [0.8, 1.8, 0.8])
    b.obj("tvmonitor", 4.7, -2.0, [0.15, 1.0, 1.1])
    b.obj("refrigerator", 0.4, 5.5, [0.7, 0.7, 1.8])
    b.obj("sink", 3.2, 2.5, [0.5, 0.6, 0.9])
    b.obj("dining table", 5.6, 5.3, [1.6, 0.9, 0.75])
    b.obj("chair", 3.9, 5.5, [0.5, 0.5, 0.9])
    b.obj("sofa", 0.5, 8.0, [0.8, 1.8, 0.8])
    b.obj("tvmonitor", 3.5, 9.85, [1.0, 0.15, 1.1])
    b.obj("pottedplant", 6.6, 9.6, [0.4, 0.4, 1.0])
    b.obj("chair", 2.0, 6.5, [0.5, 0.5, 0.9])
    b.obj("bed", 13.2, 4.3, [1.4, 2.0, 0.55])
    b.obj("chair", 10.0, 3.4, [0.5, 0.5, 0.9])
    b.obj("bench", 11.5, 9.7, [1.2, 0.45, 0.45])
    b.obj("tvmonitor", 13.85, 8.5, [0.15, 1.0, 1.1])
    b.obj("pottedplant", 8.6, 9.6, [0.4, 0.4, 1.0])
    b.obj("bench", 3.5, 1.75, [1.2, 0.45, 0.45])
    b.path = [[7.5, 2.7], [7.8, 2.4], [6.3, 1.2], [5.45, 1.0], [5.45, -1.5], [7.3, -2.8], [5.45, -1.5],
              [5.45, 1.0], [5.45, 3.8], [4.3, 3.8], [5.45, 3.8], [5.45, 1.0], [2.45, 1.0], [2.45, -1.5],
              [1.2, -2.8], [2.45, -1.5], [2.45, 1.0], [1.95, 1.0], [1.95, 3.8], [2.8, 4.8], [1.95, 3.8],
              [1.95, 1.0], [6.3, 1.2], [8.0, 3.0], [8.0, 4.65], [10.5, 4.65], [11.5, 5.5], [10.5, 4.65],
              [8.0, 4.65], [8.0, 7.95], [5.5, 7.95], [3.0, 8.5], [5.5, 7.95], [8.0, 7.95], [8.0, 8.45],
              [10.5, 8.45], [12.5, 9.0], [10.5, 8.45], [8.0, 8.45], [8.0, 3.0], [6.3, 1.2], [1.0, 1.0]]
    return b


if __name__ == "__main__":
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets", "worlds")
    for builder in (demo(), l_shape(), ring(), suite(), t_junction(), hall(), small_rooms(), home(),
                    open_plan(), corridor40(), studio(), room_in_room(), diagonal_hall()):
        builder.write(folder)
