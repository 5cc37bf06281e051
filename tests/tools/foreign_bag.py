#!/usr/bin/env python3
"""Writes a roomslam sequence folder as a ROS1 bag in the TUM fr2 pioneer layout, the way another
tool would: written here from the ROS bag format 2.0 specification with Python's standard library
only (no rosbag, nothing of roomslam), so that roomslam's reader is tested on a bag it did not write.

The bag: bz2 chunks, Unix timestamps (the folder's times plus 1311868164 s), /camera/rgb/image_color
(bgr8), /camera/depth/image (32FC1 metres, NaN = no reading), /camera/rgb/camera_info, /pose
(nav_msgs/Odometry) at 10 Hz, /tf (tf/tfMessage, leading slashes). Detections go beside it in the
bag's times.

Usage: foreign_bag.py SEQUENCE_FOLDER OUT.bag OUT.detections.txt [--placeholder-tf] [--fault NAME]

--fault writes one damaged thing into the bag, for the tests of what a reader must refuse:
  nan-odometry      the third /pose message's x is NaN
  nan-tf            the mounting's z (base_link to the camera) is NaN
  nan-camera-info   the first camera_info's fx is NaN
  one-stamp         every message, and every stamp in it, at one time
  long-frame-id     the first colour image's frame_id states 0x7fffffff bytes
  long-data         the first depth image's data state 0x7fffffff bytes
  many-transforms   the first tf message states 0x7fffffff transforms
  record-past-chunk the last message of the first chunk states more data than the chunk holds
  late-nanoseconds  the first odometry message's stamp has 1e9 nanoseconds
"""

import bz2
import json
import math
import struct
import sys
import zlib

EPOCH = 1311868164.0
MD5 = {
    "sensor_msgs/Image": "060021388200f6f0f447d0fcd9c64743",
    "sensor_msgs/CameraInfo": "c9a58c1b0b154e0e6da7578cb991d214",
    "nav_msgs/Odometry": "cd5e73d190d741a2f92e81eda573aca7",
    "tf/tfMessage": "94810edda583a504dfda3829e70d7eec",
}


# --- PNG (8-bit RGB and 16-bit grey, as the sequence folder holds them) ---------------------------

def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    channels = {0: 1, 2: 3}[colour]
    bpp = channels * depth // 8
    stride = width * bpp
    raw = zlib.decompress(idat)
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, depth, channels, b"".join(rows)


# --- ROS serialisation --------------------------------------------------------------------------

def u32(v):
    return struct.pack("<I", v)


def string(s):
    b = s.encode()
    return u32(len(b)) + b


def stamp_parts(t):
    sec = int(math.floor(t))
    nsec = int(round((t - sec) * 1e9))
    if nsec >= 1000000000:
        sec, nsec = sec + 1, nsec - 1000000000
    return sec, nsec


def time_bytes(t):
    sec, nsec = stamp_parts(t)
    return struct.pack("<II", sec, nsec)


FAULT = None
ONE_STAMP = None  # with --fault one-stamp: the time every stamp is written at


def header(seq, t, frame):
    return u32(seq) + time_bytes(ONE_STAMP if ONE_STAMP is not None else t) + string(frame)


def doubles(values):
    return struct.pack("<%dd" % len(values), *values)


def image_message(seq, t, frame, width, height, encoding, step, pixels):
    return (header(seq, t, frame) + u32(height) + u32(width) + string(encoding) + b"\x00" + u32(step) +
            u32(len(pixels)) + pixels)


def camera_info_message(seq, t, frame, camera):
    k = [camera["fx"], 0, camera["cx"], 0, camera["fy"], camera["cy"], 0, 0, 1]
    p = [camera["fx"], 0, camera["cx"], 0, 0, camera["fy"], camera["cy"], 0, 0, 0, 1, 0]
    return (header(seq, t, frame) + u32(camera["height"]) + u32(camera["width"]) + string("plumb_bob") +
            u32(5) + doubles([0] * 5) + doubles(k) + doubles([1, 0, 0, 0, 1, 0, 0, 0, 1]) + doubles(p) +
            u32(0) + u32(0) + u32(0) * 4 + b"\x00")


def odometry_message(seq, t, x, y, yaw):
    pose = doubles([x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)]) + doubles([0.0] * 36)
    twist = doubles([0.0] * 6) + doubles([0.0] * 36)
    return header(seq, t, "/odom") + string("/base_link") + pose + twist


def tf_message(transforms):
    out = u32(len(transforms))
    for t, parent, child, translation, rotation in transforms:
        out += header(0, t, parent) + string(child) + doubles(translation) + doubles(rotation)
    return out


# --- The bag --------------------------------------------------------------------------------------

def record(fields, data):
    head = b"".join(u32(len(k) + 1 + len(v)) + k.encode() + b"=" + v for k, v in fields)
    return u32(len(head)) + head + u32(len(data)) + data


class BagWriter:
    CHUNK = 512 * 1024

    def __init__(self, path):
        self.file = open(path, "wb")
        self.file.write(b"#ROSBAG V2.0\n")
        self.header_pos = self.file.tell()
        self.file.write(b"\x00" * 4096)  # the bag header, written again at the end
        self.connections = {}  # topic -> (id, type)
        self.chunk_infos = []
        self.start_chunk()

    def start_chunk(self):
        self.chunk = bytearray()
        self.chunk_index = {}  # conn -> [(time, offset)]
        self.chunk_times = None

    def connection_record(self, conn, topic, kind):
        fields = [("topic", topic.encode()), ("type", kind.encode()), ("md5sum", MD5[kind].encode()),
                  ("message_definition", b""), ("callerid", b"/foreign_bag"), ("latching", b"0")]
        data = b"".join(u32(len(k) + 1 + len(v)) + k.encode() + b"=" + v for k, v in fields)
        return record([("op", b"\x07"), ("conn", u32(conn)), ("topic", topic.encode())], data)

    def write(self, topic, kind, t, message):
        if ONE_STAMP is not None:
            t = ONE_STAMP
        if topic not in self.connections:
            self.connections[topic] = (len(self.connections), kind)
        conn = self.connections[topic][0]
        if conn not in self.chunk_index:
            self.chunk += self.connection_record(conn, topic, kind)
            self.chunk_index[conn] = []
        self.chunk_index[conn].append((t, len(self.chunk)))
        self.chunk += record([("op", b"\x02"), ("conn", u32(conn)), ("time", time_bytes(t))], message)
        low, high = self.chunk_times or (t, t)
        self.chunk_times = (min(low, t), max(high, t))
        self.last_data_length = (len(self.chunk) - len(message) - 4, len(message))
        if len(self.chunk) >= self.CHUNK:
            self.flush()

    def flush(self):
        if not self.chunk_index:
            return
        if FAULT == "record-past-chunk" and not self.chunk_infos:
            # The first chunk's last record states 1000 bytes more data than the chunk holds.
            at, size = self.last_data_length
            self.chunk[at:at + 4] = u32(size + 1000)
        position = self.file.tell()
        compressed = bz2.compress(bytes(self.chunk))
        self.file.write(record([("op", b"\x05"), ("compression", b"bz2"), ("size", u32(len(self.chunk)))],
                               compressed))
        for conn, entries in self.chunk_index.items():
            data = b"".join(time_bytes(t) + u32(offset) for t, offset in entries)
            self.file.write(record([("op", b"\x04"), ("ver", u32(1)), ("conn", u32(conn)),
                                    ("count", u32(len(entries)))], data))
        self.chunk_infos.append((position, self.chunk_times, {c: len(e) for c, e in self.chunk_index.items()}))
        self.start_chunk()

    def close(self):
        self.flush()
        index_pos = self.file.tell()
        for topic, (conn, kind) in self.connections.items():
            self.file.write(self.connection_record(conn, topic, kind))
        for position, (start, end), counts in self.chunk_infos:
            data = b"".join(u32(c) + u32(n) for c, n in counts.items())
            self.file.write(record([("op", b"\x06"), ("ver", u32(1)), ("chunk_pos", struct.pack("<Q", position)),
                                    ("start_time", time_bytes(start)), ("end_time", time_bytes(end)),
                                    ("count", u32(len(counts)))], data))
        fields = [("op", b"\x03"), ("index_pos", struct.pack("<Q", index_pos)),
                  ("conn_count", u32(len(self.connections))), ("chunk_count", u32(len(self.chunk_infos)))]
        head = b"".join(u32(len(k) + 1 + len(v)) + k.encode() + b"=" + v for k, v in fields)
        padding = 4096 - (4 + len(head) + 4)
        self.file.seek(self.header_pos)
        self.file.write(u32(len(head)) + head + u32(padding) + b" " * padding)
        self.file.close()


def read_index(path):
    entries = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        t, name = line.split()
        entries.append((float(t), name))
    return entries


def read_tum(path):
    poses = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        t, x, y, z, qx, qy, qz, qw = map(float, line.split())
        poses.append((t, x, y, 2 * math.atan2(qz, qw)))
    return poses


def with_u32(message, at, value):
    """The message with the 4 bytes at `at` replaced by `value`."""
    return message[:at] + u32(value) + message[at + 4:]


def main():
    global FAULT, ONE_STAMP
    folder, bag_path, detections_path = sys.argv[1:4]
    # --placeholder-tf: as the TUM pioneer bags, no transform reaches the camera from base_link;
    # /world -> /kinect is an identity that says nothing of the mounting.
    placeholder = "--placeholder-tf" in sys.argv[4:]
    if "--fault" in sys.argv[4:]:
        FAULT = sys.argv[sys.argv.index("--fault") + 1]
    if FAULT == "one-stamp":
        ONE_STAMP = EPOCH
    nan = float("nan")
    sequence = json.load(open(folder + "/sequence.json"))
    camera, pose = sequence["camera"], sequence["camera_pose"]
    rgb, depth = read_index(folder + "/rgb.txt"), read_index(folder + "/depth.txt")
    odometry = read_tum(folder + "/odometry.txt")
    frame = "/openni_rgb_optical_frame"
    # The mounting as a quaternion (R = Rz(yaw) Ry(pitch) Rx(roll)).
    cr, sr = math.cos(pose["roll"] / 2), math.sin(pose["roll"] / 2)
    cp, sp = math.cos(pose["pitch"] / 2), math.sin(pose["pitch"] / 2)
    cy, sy = math.cos(pose["yaw"] / 2), math.sin(pose["yaw"] / 2)
    mounting = [sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
                cr * cp * cy + sr * sp * sy]
    mount_z = nan if FAULT == "nan-tf" else pose["z"]
    writer = BagWriter(bag_path)
    next_odometry = -1.0
    odometry_written = 0
    for seq, ((t_rgb, rgb_name), (t_depth, depth_name)) in enumerate(zip(rgb, depth)):
        first = seq == 0
        t = EPOCH + t_rgb
        width, height, _, _, pixels = read_png(folder + "/" + rgb_name)
        bgr = bytearray(pixels)
        bgr[0::3], bgr[2::3] = pixels[2::3], pixels[0::3]
        info_camera = dict(camera, fx=nan) if FAULT == "nan-camera-info" and first else camera
        writer.write("/camera/rgb/camera_info", "sensor_msgs/CameraInfo", t,
                     camera_info_message(seq, t, frame, info_camera))
        colour = image_message(seq, t, frame, width, height, "bgr8", 3 * width, bytes(bgr))
        if FAULT == "long-frame-id" and first:
            colour = with_u32(colour, 12, 0x7fffffff)  # after seq and the stamp
        writer.write("/camera/rgb/image_color", "sensor_msgs/Image", t, colour)
        width, height, _, _, raw = read_png(folder + "/" + depth_name)
        values = struct.unpack(">%dH" % (width * height), raw)
        metres = struct.pack("<%df" % (width * height), *[v / camera["depth_factor"] if v else nan for v in values])
        depth_message = image_message(seq, EPOCH + t_depth, frame, width, height, "32FC1", 4 * width, metres)
        if FAULT == "long-data" and first:
            depth_message = with_u32(depth_message, len(depth_message) - len(metres) - 4, 0x7fffffff)
        writer.write("/camera/depth/image", "sensor_msgs/Image", EPOCH + t_depth, depth_message)
        if t_depth >= next_odometry - 1e-6:
            _, x, y, yaw = min(odometry, key=lambda p: abs(p[0] - t_depth))
            stamp = EPOCH + t_depth
            if FAULT == "nan-odometry" and odometry_written == 2:
                x = nan
            odometry_bytes = odometry_message(seq, stamp, x, y, yaw)
            if FAULT == "late-nanoseconds" and odometry_written == 0:
                odometry_bytes = with_u32(odometry_bytes, 8, 1000000000)  # the stamp's nanoseconds
            writer.write("/pose", "nav_msgs/Odometry", stamp, odometry_bytes)
            tf_bytes = tf_message([
                (stamp, "/odom", "/base_link", [x, y, 0.0], [0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)]),
                (stamp, "/world", "/kinect", [0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]) if placeholder else
                (stamp, "/base_link", frame, [pose["x"], pose["y"], mount_z], mounting)])
            if FAULT == "many-transforms" and odometry_written == 0:
                tf_bytes = with_u32(tf_bytes, 0, 0x7fffffff)
            writer.write("/tf", "tf/tfMessage", stamp, tf_bytes)
            odometry_written += 1
            next_odometry = t_depth + 0.1
    writer.close()
    with open(detections_path, "w") as out:
        for line in open(folder + "/detections.txt"):
            if line.startswith("#") or not line.strip():
                continue
            t, rest = line.split(" ", 1)
            out.write("%.6f %s" % (EPOCH + float(t), rest))


if __name__ == "__main__":
    main()
