#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Turns one Strecha scene into a COLMAP dense workspace with KNOWN poses.

    python3 benchmark/import_strecha.py --scene /work/shared/data/strecha/entry-P10 \
        --output .dev/strecha/entry-P10 [--colmap build/bin/colmap] \
        [--max_image_size N] [--max_num_features N] [--num_threads N] \
        [--principal_point_offset D]

Input: SCENE/images/NAME and SCENE/gt_dense_cameras/NAME.camera (Strecha's
text cameras: K, distortion, R camera-to-world, t camera centre, width
height). Steps, all through stock COLMAP commands:

  1. feature_extractor   PINHOLE cameras with the known intrinsics, the
                         principal point moved by +0.5 px to COLMAP's
                         pixel convention (--principal_point_offset; one
                         camera when all images share them, else one per
                         image, written into the database)
  2. exhaustive_matcher
  3. OUT/known/          text model with the known poses and intrinsics,
                         image and camera ids taken from the database
  4. point_triangulator  triangulates with poses and intrinsics fixed
  5. image_undistorter   OUT/dense/ (COLMAP format), patch-match.cfg with
                         `__auto__, min(images - 1, 10)`
  6. checks              poses and intrinsics in dense/sparse equal the
                         known ones, every image sees 3D points (so the
                         depth ranges of patch_match_stereo are sane), an
                         independent reprojection error with the known
                         cameras, and `colmap model_analyzer`'s numbers

Everything is built in OUT.tmp/ and renamed to OUT/ when the checks pass;
OUT/import_strecha.json holds the summary. Running again resumes OUT.tmp/
from the last finished step (same options only), or just prints the
summary when OUT/ is complete. Standard library only.
"""

import argparse
import json
import math
import os
import shutil
import signal
import sqlite3
import struct
import subprocess
import sys
import time
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_COLMAP = REPO_ROOT / "build" / "bin" / "colmap"
IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".png")
CAMERA_DIR = "gt_dense_cameras"
CAMERA_SUFFIX = ".camera"
SUMMARY_FILE = "import_strecha.json"
STATE_FILE = "import_strecha_state.json"
FORMAT_VERSION = 1
MAX_SOURCE_IMAGES = 10

# COLMAP's camera model ids (src/colmap/sensor/models.h) and their number
# of parameters, for reading binary models.
PINHOLE_MODEL_ID = 1
CAMERA_MODEL_NUM_PARAMS = {
    0: ("SIMPLE_PINHOLE", 3), 1: ("PINHOLE", 4), 2: ("SIMPLE_RADIAL", 4),
    3: ("RADIAL", 5), 4: ("OPENCV", 8), 5: ("OPENCV_FISHEYE", 8),
    6: ("FULL_OPENCV", 12), 7: ("FOV", 5), 8: ("SIMPLE_RADIAL_FISHEYE", 4),
    9: ("RADIAL_FISHEYE", 5), 10: ("THIN_PRISM_FISHEYE", 12),
}
CAMERA_MODEL_IDS = {name: (model_id, n)
                    for model_id, (name, n) in CAMERA_MODEL_NUM_PARAMS.items()}
INVALID_POINT3D_ID = 2 ** 64 - 1

# Tolerances of the checks.
ROTATION_TOLERANCE = 1e-4     # |R R^T - I| of a camera file's R
POSE_TOLERANCE = 1e-8         # known pose vs the one COLMAP wrote
INTRINSICS_TOLERANCE = 1e-6   # px, known intrinsics vs COLMAP's
MIN_POINTS_PER_IMAGE = 100    # fewer: a warning (none: an error)

# Added to Strecha's principal point to get COLMAP's. COLMAP puts the
# centre of pixel (i, j) at (i + 0.5, j + 0.5) (keypoints are stored with
# +0.5, UndistortCamera samples pixel centres at +0.5). The scenes' README
# scales c as c' = s (c + 0.5) - 0.5 "keeping pixel centres", which holds
# only when pixel i's centre is at i: Strecha's c is in that convention,
# half a pixel below COLMAP's. Measured: bundle_adjuster refining only the
# principal point (poses, focal lengths and 3D structure from the raw c)
# moves it by +0.40, +0.49 px on entry-P10 (see benchmark/README.md).
DEFAULT_PRINCIPAL_POINT_OFFSET = 0.5


class StrechaError(Exception):
    """Bad input or a failed step: the message names the file and the fix."""


# --------------------------------------------------------------------------
# Small linear algebra on nested lists.

def transpose(m):
    return [list(row) for row in zip(*m)]


def mat_mul(a, b):
    bt = transpose(b)
    return [[sum(x * y for x, y in zip(row, col)) for col in bt] for row in a]


def mat_vec(m, v):
    return [sum(x * y for x, y in zip(row, v)) for row in m]


def determinant3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def rotmat_to_qvec(r):
    """Hamilton quaternion (w, x, y, z) of a rotation matrix, normalized,
    w >= 0 (Shepperd's method; COLMAP/Eigen convention: the matrix is
    qvec_to_rotmat of the result)."""
    trace = r[0][0] + r[1][1] + r[2][2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s,
             (r[1][0] - r[0][1]) / s]
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = 2.0 * math.sqrt(1.0 + r[0][0] - r[1][1] - r[2][2])
        q = [(r[2][1] - r[1][2]) / s, 0.25 * s, (r[0][1] + r[1][0]) / s,
             (r[0][2] + r[2][0]) / s]
    elif r[1][1] > r[2][2]:
        s = 2.0 * math.sqrt(1.0 + r[1][1] - r[0][0] - r[2][2])
        q = [(r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, 0.25 * s,
             (r[1][2] + r[2][1]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + r[2][2] - r[0][0] - r[1][1])
        q = [(r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s,
             (r[1][2] + r[2][1]) / s, 0.25 * s]
    norm = math.sqrt(sum(x * x for x in q))
    q = [x / norm for x in q]
    if q[0] < 0:
        q = [-x for x in q]
    return q


def qvec_to_rotmat(q):
    norm = math.sqrt(sum(x * x for x in q))
    w, x, y, z = (v / norm for v in q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]


def max_abs_diff(a, b):
    flat_a = [x for row in a for x in row] if isinstance(a[0], list) else a
    flat_b = [x for row in b for x in row] if isinstance(b[0], list) else b
    return max(abs(x - y) for x, y in zip(flat_a, flat_b))


# --------------------------------------------------------------------------
# Strecha cameras.

class StrechaCamera:
    """One gt_dense_cameras/NAME.camera: K, distortion, R camera-to-world,
    C camera centre (world), image size."""

    def __init__(self, k, distortion, r, centre, width, height, path=""):
        self.k = k
        self.distortion = distortion
        self.r = r
        self.centre = centre
        self.width = width
        self.height = height
        self.path = path

    def pinhole_params(self, principal_point_offset=0.0):
        """PINHOLE fx, fy, cx, cy: K's, the principal point plus the offset
        from Strecha's pixel-centre convention to COLMAP's (see
        DEFAULT_PRINCIPAL_POINT_OFFSET)."""
        return [self.k[0][0], self.k[1][1],
                self.k[0][2] + principal_point_offset,
                self.k[1][2] + principal_point_offset]

    def intrinsics_key(self):
        return (self.width, self.height, tuple(self.pinhole_params()))

    def world_to_camera(self):
        """COLMAP's cam_from_world: qvec (w, x, y, z) and tvec, such that a
        world point X is at R(q) X + t in the camera, t = -R(q) C. R(q) is
        the rotation nearest R^T the quaternion can hold (the file's R has
        6 digits), and t is computed with it so that the camera centre
        stays exactly C."""
        qvec = rotmat_to_qvec(transpose(self.r))
        rotation = qvec_to_rotmat(qvec)
        tvec = [-x for x in mat_vec(rotation, self.centre)]
        return qvec, tvec


def parse_camera_file(path):
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise StrechaError("%s: cannot read the camera file (%s)"
                           % (path, error.strerror or error))
    rows = []
    for line_number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rows.append((line_number, [float(x) for x in line.split()]))
        except ValueError:
            raise StrechaError(
                "%s:%d: not a line of numbers: %r; a Strecha camera file has "
                "9 lines: K (3), distortion, R (3), t, width height"
                % (path, line_number, line.strip()))
    if len(rows) != 9:
        raise StrechaError(
            "%s: %d non-empty lines, expected 9 (K: 3 lines, distortion, "
            "R: 3 lines, t, width height)" % (path, len(rows)))
    expected = (3, 3, 3, None, 3, 3, 3, 3, 2)
    for (line_number, values), count in zip(rows, expected):
        if count is not None and len(values) != count:
            raise StrechaError("%s:%d: %d numbers, expected %d"
                               % (path, line_number, len(values), count))
    k = [rows[i][1] for i in range(3)]
    distortion = rows[3][1]
    r = [rows[i][1] for i in range(4, 7)]
    centre = rows[7][1]
    width, height = rows[8][1]
    if width != int(width) or height != int(height) or width <= 0 \
            or height <= 0:
        raise StrechaError("%s:%d: image size %r x %r is not two positive "
                           "integers" % (path, rows[8][0], width, height))
    if k[1][0] != 0 or k[2][0] != 0 or k[2][1] != 0 or k[2][2] != 1:
        raise StrechaError("%s: K's last row must be 0 0 1 and K[1][0] 0; "
                           "got %r" % (path, k))
    if k[0][1] != 0:
        raise StrechaError(
            "%s: K has skew %r; COLMAP's PINHOLE model has none: resample "
            "the images to a zero-skew camera first" % (path, k[0][1]))
    if k[0][0] <= 0 or k[1][1] <= 0:
        raise StrechaError("%s: focal lengths must be positive, got %r, %r"
                           % (path, k[0][0], k[1][1]))
    if any(value != 0 for value in distortion):
        raise StrechaError(
            "%s:%d: distortion %r is not zero; this importer writes PINHOLE "
            "cameras and needs undistorted images" % (path, rows[3][0],
                                                      distortion))
    rrt = mat_mul(r, transpose(r))
    identity = [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]
    if max_abs_diff(rrt, identity) > ROTATION_TOLERANCE \
            or determinant3(r) < 0:
        raise StrechaError(
            "%s: R (lines %d-%d) is not a rotation (|R R^T - I| = %.3g, "
            "det = %.6f)" % (path, rows[4][0], rows[6][0],
                             max_abs_diff(rrt, identity), determinant3(r)))
    return StrechaCamera(k, distortion, r, centre, int(width), int(height),
                         str(path))


# --------------------------------------------------------------------------
# Image sizes from file headers.

def image_size(path):
    """(width, height) of a JPEG or PNG from its header."""
    path = Path(path)
    with open(path, "rb") as f:
        head = f.read(2)
        if head == b"\xff\xd8":
            return _jpeg_size(f, path)
        if head == b"\x89P":
            rest = f.read(22)
            if rest[:6] == b"NG\r\n\x1a\n" and rest[10:14] == b"IHDR":
                return struct.unpack(">II", rest[14:22])
    raise StrechaError("%s: not a JPEG or PNG file" % path)


def _jpeg_size(f, path):
    sof_markers = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA,
                   0xCB, 0xCD, 0xCE, 0xCF}
    while True:
        byte = f.read(1)
        if not byte:
            break
        if byte != b"\xff":
            continue
        marker = f.read(1)
        while marker == b"\xff":
            marker = f.read(1)
        if not marker:
            break
        code = marker[0]
        if code == 0x01 or 0xD0 <= code <= 0xD9:
            continue
        length_bytes = f.read(2)
        if len(length_bytes) < 2:
            break
        length = struct.unpack(">H", length_bytes)[0]
        if code in sof_markers:
            data = f.read(5)
            if len(data) < 5:
                break
            height, width = struct.unpack(">HH", data[1:5])
            return width, height
        f.seek(length - 2, os.SEEK_CUR)
    raise StrechaError("%s: no JPEG frame header found (truncated file?)"
                       % path)


# --------------------------------------------------------------------------
# The scene.

class SceneImage:
    def __init__(self, name, path, camera):
        self.name = name
        self.path = path
        self.camera = camera


def load_scene(scene_dir):
    """Pairs SCENE/images/* with SCENE/gt_dense_cameras/*.camera, parses
    and checks them (sizes from the image headers)."""
    scene_dir = Path(scene_dir)
    image_dir = scene_dir / "images"
    camera_dir = scene_dir / CAMERA_DIR
    for directory in (image_dir, camera_dir):
        if not directory.is_dir():
            raise StrechaError(
                "%s: no such directory; --scene must hold images/ and %s/"
                % (directory, CAMERA_DIR))
    names = sorted(p.name for p in image_dir.iterdir()
                   if p.is_file() and p.suffix.lower() in IMAGE_EXTENSIONS)
    if len(names) < 2:
        raise StrechaError("%s: %d images (.jpg/.jpeg/.png), need at least 2"
                           % (image_dir, len(names)))
    camera_names = sorted(p.name[:-len(CAMERA_SUFFIX)]
                          for p in camera_dir.iterdir()
                          if p.name.endswith(CAMERA_SUFFIX))
    orphans = sorted(set(camera_names) - set(names))
    if orphans:
        raise StrechaError(
            "%s: camera files without an image in %s: %s; add the images or "
            "remove those camera files" % (camera_dir, image_dir,
                                           ", ".join(orphans)))
    images = []
    for name in names:
        camera_path = camera_dir / (name + CAMERA_SUFFIX)
        if not camera_path.is_file():
            raise StrechaError(
                "%s: missing camera file for image %s; every image needs "
                "one (or remove the image)" % (camera_path, image_dir / name))
        camera = parse_camera_file(camera_path)
        width, height = image_size(image_dir / name)
        if (width, height) != (camera.width, camera.height):
            raise StrechaError(
                "%s: image is %dx%d but %s says %dx%d; resize the image or "
                "scale the camera (c' = s (c + 0.5) - 0.5, f' = s f)"
                % (image_dir / name, width, height, camera_path,
                   camera.width, camera.height))
        images.append(SceneImage(name, image_dir / name, camera))
    return images


def shares_intrinsics(images):
    return len({image.camera.intrinsics_key() for image in images}) == 1


# --------------------------------------------------------------------------
# COLMAP models: text writing, text and binary reading.

def format_number(value):
    return repr(float(value))


def write_text_model(directory, cameras, images):
    """cameras: {camera_id: (model, width, height, params)};
    images: [(image_id, qvec, tvec, camera_id, name)]. Writes
    cameras.txt, images.txt (empty POINTS2D lines) and an empty
    points3D.txt."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    lines = ["# Camera list with one line of data per camera:",
             "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]",
             "# Number of cameras: %d" % len(cameras)]
    for camera_id in sorted(cameras):
        model, width, height, params = cameras[camera_id]
        lines.append(" ".join([str(camera_id), model, str(width), str(height)]
                              + [format_number(p) for p in params]))
    (directory / "cameras.txt").write_text("\n".join(lines) + "\n")
    lines = ["# Image list with two lines of data per image:",
             "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME",
             "#   POINTS2D[] as (X, Y, POINT3D_ID)",
             "# Number of images: %d, mean observations per image: 0"
             % len(images)]
    for image_id, qvec, tvec, camera_id, name in sorted(images):
        if " " in name:
            raise StrechaError("image name %r has a space; COLMAP's text "
                               "format cannot hold it: rename the image"
                               % name)
        lines.append(" ".join([str(image_id)]
                              + [format_number(x) for x in qvec]
                              + [format_number(x) for x in tvec]
                              + [str(camera_id), name]))
        lines.append("")
    (directory / "images.txt").write_text("\n".join(lines) + "\n")
    (directory / "points3D.txt").write_text(
        "# 3D point list with one line of data per point:\n"
        "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as "
        "(IMAGE_ID, POINT2D_IDX)\n"
        "# Number of points: 0, mean track length: 0\n")


class Model:
    """A COLMAP sparse model: cameras {id: (model, w, h, params)}, images
    {id: {qvec, tvec, camera_id, name, points2D [(x, y, point3D_id)]}},
    points3D {id: {xyz, error, track [(image_id, point2D_idx)]}}."""

    def __init__(self):
        self.cameras = {}
        self.images = {}
        self.points3D = {}


def _data_lines(path):
    with open(path) as f:
        for line in f:
            yield line.rstrip("\n")


def read_text_model(directory):
    directory = Path(directory)
    model = Model()
    for line in _data_lines(directory / "cameras.txt"):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        items = line.split()
        model.cameras[int(items[0])] = (items[1], int(items[2]),
                                        int(items[3]),
                                        [float(x) for x in items[4:]])
    lines = iter(_data_lines(directory / "images.txt"))
    for line in lines:
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        items = stripped.split()
        points_line = next(lines, "").split()
        points2D = [(float(points_line[i]), float(points_line[i + 1]),
                     int(points_line[i + 2]))
                    for i in range(0, len(points_line) - 2, 3)]
        model.images[int(items[0])] = {
            "qvec": [float(x) for x in items[1:5]],
            "tvec": [float(x) for x in items[5:8]],
            "camera_id": int(items[8]), "name": items[9],
            "points2D": points2D}
    for line in _data_lines(directory / "points3D.txt"):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        items = line.split()
        track = [(int(items[i]), int(items[i + 1]))
                 for i in range(8, len(items) - 1, 2)]
        model.points3D[int(items[0])] = {
            "xyz": [float(x) for x in items[1:4]], "error": float(items[7]),
            "track": track}
    return model


class _Reader:
    def __init__(self, path):
        self.path = path
        self.data = Path(path).read_bytes()
        self.offset = 0

    def read(self, fmt):
        size = struct.calcsize(fmt)
        if self.offset + size > len(self.data):
            raise StrechaError("%s: truncated binary model file" % self.path)
        values = struct.unpack_from(fmt, self.data, self.offset)
        self.offset += size
        return values

    def read_string(self):
        end = self.data.index(b"\0", self.offset)
        value = self.data[self.offset:end].decode()
        self.offset = end + 1
        return value


def read_binary_model(directory):
    directory = Path(directory)
    model = Model()
    reader = _Reader(directory / "cameras.bin")
    for _ in range(reader.read("<Q")[0]):
        camera_id, model_id, width, height = reader.read("<IiQQ")
        name, num_params = CAMERA_MODEL_NUM_PARAMS[model_id]
        params = list(reader.read("<%dd" % num_params))
        model.cameras[camera_id] = (name, width, height, params)
    reader = _Reader(directory / "images.bin")
    for _ in range(reader.read("<Q")[0]):
        values = reader.read("<I7dI")
        name = reader.read_string()
        num_points = reader.read("<Q")[0]
        flat = reader.read("<" + "ddQ" * num_points) if num_points else ()
        points2D = [tuple(flat[i:i + 3]) for i in range(0, len(flat), 3)]
        model.images[values[0]] = {
            "qvec": list(values[1:5]), "tvec": list(values[5:8]),
            "camera_id": values[8], "name": name, "points2D": points2D}
    reader = _Reader(directory / "points3D.bin")
    for _ in range(reader.read("<Q")[0]):
        point_id, x, y, z, _r, _g, _b, error, track_length = \
            reader.read("<Q3d3BdQ")
        flat = reader.read("<" + "II" * track_length) if track_length else ()
        model.points3D[point_id] = {
            "xyz": [x, y, z], "error": error,
            "track": [tuple(flat[i:i + 2]) for i in range(0, len(flat), 2)]}
    return model


def read_model(directory):
    directory = Path(directory)
    if (directory / "images.bin").is_file():
        return read_binary_model(directory)
    if (directory / "images.txt").is_file():
        return read_text_model(directory)
    raise StrechaError("%s: no COLMAP model (images.bin or images.txt)"
                       % directory)


# --------------------------------------------------------------------------
# The database.

def read_database(database_path):
    """{name: (image_id, camera_id)}, {camera_id: (model_id, width, height,
    params)} and {image_id: number of keypoints}."""
    try:
        return _read_database(database_path)
    except sqlite3.Error as error:
        raise StrechaError("%s: cannot read the COLMAP database (%s); remove "
                           "it and rerun to extract features again"
                           % (database_path, error))


def _read_database(database_path):
    connection = sqlite3.connect("file:%s?mode=ro" % database_path, uri=True)
    try:
        images = {name: (image_id, camera_id) for image_id, name, camera_id
                  in connection.execute(
                      "SELECT image_id, name, camera_id FROM images")}
        cameras = {}
        for camera_id, model_id, width, height, params in connection.execute(
                "SELECT camera_id, model, width, height, params FROM cameras"):
            count = len(params) // 8 if params else 0
            cameras[camera_id] = (model_id, width, height,
                                  list(struct.unpack("<%dd" % count, params))
                                  if count else [])
        keypoints = dict(connection.execute(
            "SELECT image_id, rows FROM keypoints"))
    finally:
        connection.close()
    return images, cameras, keypoints


def set_database_camera(database_path, camera_id, width, height, params):
    connection = sqlite3.connect(str(database_path))
    try:
        with connection:
            connection.execute(
                "UPDATE cameras SET model=?, width=?, height=?, params=?, "
                "prior_focal_length=1 WHERE camera_id=?",
                (PINHOLE_MODEL_ID, width, height,
                 struct.pack("<%dd" % len(params), *params), camera_id))
    finally:
        connection.close()


def count_verified_pairs(database_path):
    connection = sqlite3.connect("file:%s?mode=ro" % database_path, uri=True)
    try:
        return connection.execute(
            "SELECT COUNT(*) FROM two_view_geometries WHERE rows > 0"
        ).fetchone()[0]
    finally:
        connection.close()


# --------------------------------------------------------------------------
# Known model, checks and statistics.

def known_model(images, db_images, db_cameras, single_camera,
                principal_point_offset=0.0):
    """The text model with the known cameras, ids from the database."""
    cameras = {}
    entries = []
    for image in images:
        if image.name not in db_images:
            raise StrechaError(
                "database has no image %s: feature_extractor did not import "
                "it (see its log)" % image.name)
        image_id, camera_id = db_images[image.name]
        if camera_id not in db_cameras:
            raise StrechaError("database: image %s refers to camera %d, "
                               "which is not in the cameras table"
                               % (image.name, camera_id))
        _model_id, width, height, _params = db_cameras[camera_id]
        if (width, height) != (image.camera.width, image.camera.height):
            raise StrechaError(
                "database: camera %d of %s is %dx%d, the camera file %s says "
                "%dx%d" % (camera_id, image.name, width, height,
                           image.camera.path, image.camera.width,
                           image.camera.height))
        camera = ("PINHOLE", image.camera.width, image.camera.height,
                  image.camera.pinhole_params(principal_point_offset))
        if camera_id in cameras and cameras[camera_id] != camera:
            raise StrechaError(
                "database: images with different intrinsics share camera "
                "%d (%s)" % (camera_id, image.name))
        cameras[camera_id] = camera
        qvec, tvec = image.camera.world_to_camera()
        entries.append((image_id, qvec, tvec, camera_id, image.name))
    if single_camera and len(cameras) != 1:
        raise StrechaError("database holds %d cameras for one shared camera"
                           % len(cameras))
    return cameras, entries


def compare_models(known, actual, scale_intrinsics):
    """Poses of actual equal known ones (by image name); intrinsics too
    (scaled by actual/known size when scale_intrinsics). Returns the
    largest rotation, translation and intrinsics differences."""
    by_name = {image["name"]: image for image in known.images.values()}
    actual_names = {image["name"] for image in actual.images.values()}
    missing = sorted(set(by_name) - actual_names)
    if missing:
        raise StrechaError("images not registered in the result: %s"
                           % ", ".join(missing))
    worst = {"rotation": 0.0, "translation": 0.0, "intrinsics_px": 0.0}
    for image in actual.images.values():
        reference = by_name.get(image["name"])
        if reference is None:
            raise StrechaError("result has an image %s that is not in the "
                               "scene" % image["name"])
        worst["rotation"] = max(worst["rotation"], max_abs_diff(
            qvec_to_rotmat(image["qvec"]), qvec_to_rotmat(reference["qvec"])))
        worst["translation"] = max(worst["translation"], max_abs_diff(
            image["tvec"], reference["tvec"]))
        model, width, height, params = actual.cameras[image["camera_id"]]
        k_model, k_width, k_height, k_params = \
            known.cameras[reference["camera_id"]]
        if model != "PINHOLE":
            raise StrechaError("result camera of %s is %s, not PINHOLE"
                               % (image["name"], model))
        if scale_intrinsics:
            sx, sy = width / k_width, height / k_height
        else:
            if (width, height) != (k_width, k_height):
                raise StrechaError(
                    "result camera of %s is %dx%d, known %dx%d"
                    % (image["name"], width, height, k_width, k_height))
            sx = sy = 1.0
        expected = [k_params[0] * sx, k_params[1] * sy, k_params[2] * sx,
                    k_params[3] * sy]
        worst["intrinsics_px"] = max(worst["intrinsics_px"],
                                     max_abs_diff(params, expected))
    return worst


def project(camera, qvec, tvec, xyz):
    """Pixel (COLMAP convention) and depth of a world point."""
    _model, _w, _h, (fx, fy, cx, cy) = camera
    x, y, z = (a + b for a, b in zip(mat_vec(qvec_to_rotmat(qvec), xyz),
                                     tvec))
    return fx * x / z + cx, fy * y / z + cy, z


def percentile_index(count, fraction):
    return min(count - 1, int(count * fraction))


def model_statistics(model, known_poses):
    """Track lengths, an independent reprojection error with the known
    poses (known_poses: {name: (qvec, tvec)}), and per image the points
    it sees and the depth range patch_match_stereo will derive from them
    (mvs/model.cc: 1 and 99 percent of the positive depths, stretched by
    0.75 and 1.25)."""
    images = model.images
    poses = {image_id: known_poses[image["name"]]
             for image_id, image in images.items()}
    errors = []
    depths = {image_id: [] for image_id in images}
    track_lengths = []
    for point in model.points3D.values():
        track_lengths.append(len(point["track"]))
        for image_id, point2D_idx in point["track"]:
            image = images[image_id]
            qvec, tvec = poses[image_id]
            u, v, depth = project(model.cameras[image["camera_id"]], qvec,
                                  tvec, point["xyz"])
            x, y, _ = image["points2D"][point2D_idx]
            errors.append(math.hypot(u - x, v - y))
            if depth > 0:
                depths[image_id].append(depth)
    per_image = []
    for image_id in sorted(images, key=lambda i: images[i]["name"]):
        values = sorted(depths[image_id])
        entry = {"name": images[image_id]["name"], "image_id": image_id,
                 "num_points": len(values)}
        if values:
            entry["depth_min"] = values[0]
            entry["depth_max"] = values[-1]
            entry["patch_match_depth_range"] = [
                0.75 * values[percentile_index(len(values), 0.01)],
                1.25 * values[percentile_index(len(values), 0.99)]]
        per_image.append(entry)
    errors.sort()
    stats = {
        "num_images": len(images),
        "num_points3D": len(model.points3D),
        "num_observations": sum(track_lengths),
        "mean_track_length": (sum(track_lengths) / len(track_lengths)
                              if track_lengths else 0.0),
        "known_pose_reprojection_error": {
            "mean": sum(errors) / len(errors) if errors else None,
            "median": errors[len(errors) // 2] if errors else None,
            "p99": errors[percentile_index(len(errors), 0.99)]
            if errors else None,
            "max": errors[-1] if errors else None},
        "images": per_image,
    }
    return stats


def parse_model_analyzer(text):
    keys = {"Registered images": ("registered_images", int),
            "Points": ("points", int),
            "Observations": ("observations", int),
            "Mean track length": ("mean_track_length", float),
            "Mean observations per image": ("mean_observations_per_image",
                                            float),
            "Mean reprojection error": ("mean_reprojection_error_px",
                                        float)}
    result = {}
    for line in text.splitlines():
        for key, (name, kind) in keys.items():
            marker = "] " + key + ": "
            index = line.find(marker)
            if index < 0 and line.startswith(key + ": "):
                index, marker = 0, key + ": "
            if index >= 0:
                value = line[index + len(marker):].strip()
                if value.endswith("px"):
                    value = value[:-2]
                try:
                    result[name] = kind(value)
                except ValueError:
                    pass
    return result


def write_patch_match_config(path, names, num_sources):
    lines = []
    for name in names:
        lines += [name, "__auto__, %d" % num_sources]
    Path(path).write_text("\n".join(lines) + "\n")


def read_patch_match_config(path):
    lines = [line.strip() for line in Path(path).read_text().splitlines()
             if line.strip() and not line.strip().startswith("#")]
    return [(lines[i], lines[i + 1]) for i in range(0, len(lines) - 1, 2)]


# --------------------------------------------------------------------------
# The pipeline.

class Importer:
    STEPS = ("features", "matches", "known_model", "triangulation",
             "undistortion", "checks")

    def __init__(self, args):
        self.scene = Path(args.scene).resolve()
        self.output = Path(args.output).resolve()
        self.work = self.output.parent / (self.output.name + ".tmp")
        self.colmap = Path(args.colmap)
        self.max_image_size = args.max_image_size
        self.max_num_features = args.max_num_features
        self.num_threads = args.num_threads
        self.principal_point_offset = args.principal_point_offset
        self.config = {
            "format_version": FORMAT_VERSION,
            "scene": str(self.scene),
            "max_image_size": self.max_image_size,
            "max_num_features": self.max_num_features,
            "principal_point_offset": self.principal_point_offset,
        }
        self.state = None
        self.images = None

    # -- bookkeeping

    def state_path(self):
        return self.work / STATE_FILE

    def save_state(self):
        tmp = self.state_path().with_suffix(".json.part")
        tmp.write_text(json.dumps(self.state, indent=2) + "\n")
        os.replace(tmp, self.state_path())

    def describe_config(self, config):
        return ", ".join("%s=%s" % (k, config.get(k)) for k in sorted(
            set(config) | set(self.config)))

    def finished_summary(self):
        """The summary when OUT is complete, None when there is no OUT."""
        if self.output.exists():
            summary_path = self.output / SUMMARY_FILE
            if not summary_path.is_file():
                raise StrechaError(
                    "%s exists but has no %s, so it was not made by this "
                    "script (or is unfinished); remove it or choose another "
                    "--output" % (self.output, SUMMARY_FILE))
            summary = json.loads(summary_path.read_text())
            if summary.get("config") != self.config:
                raise StrechaError(
                    "%s was made with other options (%s); remove it to "
                    "redo it with these (%s)" % (
                        self.output,
                        self.describe_config(summary.get("config", {})),
                        self.describe_config(self.config)))
            return summary
        return None

    def prepare_work(self):
        """Sets up OUT.tmp, fresh or resumed."""
        if self.state_path().is_file():
            self.state = json.loads(self.state_path().read_text())
            if self.state.get("config") != self.config:
                raise StrechaError(
                    "%s holds an unfinished import with other options (%s); "
                    "remove it to start over with these (%s), or rerun with "
                    "the same options to resume" % (
                        self.work,
                        self.describe_config(self.state.get("config", {})),
                        self.describe_config(self.config)))
            done = [s for s in self.STEPS if s in self.state["done"]]
            print("resuming %s (done: %s)" % (self.work,
                                              ", ".join(done) or "nothing"))
        else:
            if self.work.exists():
                raise StrechaError(
                    "%s exists without %s; remove it (it is a leftover "
                    "work directory)" % (self.work, STATE_FILE))
            self.work.mkdir(parents=True)
            self.state = {"config": self.config, "done": {}}
            self.save_state()
        (self.work / "logs").mkdir(exist_ok=True)

    def check_colmap(self):
        if not (self.colmap.is_file() and os.access(self.colmap, os.X_OK)):
            raise StrechaError(
                "colmap not found at %s; build it (./dvp.sh build) or pass "
                "--colmap PATH" % self.colmap)

    def run_colmap(self, step, command, args):
        log_path = self.work / "logs" / ("%s.log" % step)
        argv = [str(self.colmap), command] + [str(a) for a in args]
        print("[%s] %s" % (step, " ".join(argv)), flush=True)
        with open(log_path, "w") as log:
            log.write("$ %s\n" % " ".join(argv))
            log.flush()
            start = time.monotonic()
            try:
                process = subprocess.Popen(
                    argv, stdout=log, stderr=subprocess.STDOUT,
                    stdin=subprocess.DEVNULL)
            except OSError as error:
                raise StrechaError("cannot run %s: %s; pass --colmap PATH"
                                   % (self.colmap, error))
            try:
                returncode = process.wait()
            except BaseException:
                # Interrupted (Ctrl-C, SIGTERM): take colmap down too, so
                # that a resumed run does not race with it.
                process.terminate()
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
                raise
            seconds = time.monotonic() - start
        if returncode != 0:
            tail = log_path.read_text(errors="replace").splitlines()[-15:]
            raise StrechaError(
                "colmap %s failed (exit status %d) after %.1f s; log: %s\n"
                "last lines:\n  %s\nfix the cause and rerun the same command "
                "to resume from this step" % (command, returncode, seconds,
                                              log_path, "\n  ".join(tail)))
        return seconds, log_path

    def finish_step(self, step, seconds, **extra):
        self.state["done"][step] = round(seconds, 3)
        self.state.update(extra)
        self.save_state()
        print("[%s] done in %.1f s" % (step, seconds), flush=True)

    # -- steps

    def database_path(self):
        return self.work / "database.db"

    def step_features(self):
        for suffix in ("", "-wal", "-shm", "-journal"):
            path = Path(str(self.database_path()) + suffix)
            if path.exists():
                path.unlink()
        single = shares_intrinsics(self.images)
        args = ["--database_path", self.database_path(),
                "--image_path", self.scene / "images",
                "--ImageReader.camera_model", "PINHOLE",
                "--ImageReader.single_camera", 1 if single else 0,
                "--SiftExtraction.use_gpu", 0,
                "--SiftExtraction.num_threads", self.num_threads,
                "--SiftExtraction.max_num_features", self.max_num_features]
        if single:
            args += ["--ImageReader.camera_params", ",".join(
                format_number(p)
                for p in self.images[0].camera.pinhole_params(
                    self.principal_point_offset))]
        else:
            print("[features] the images have different intrinsics: one "
                  "camera per image")
        seconds, log = self.run_colmap("features", "feature_extractor", args)
        db_images, db_cameras, keypoints = read_database(
            self.database_path())
        missing = sorted(image.name for image in self.images
                         if image.name not in db_images)
        if missing:
            raise StrechaError("feature_extractor did not import %s; log: %s"
                               % (", ".join(missing), log))
        empty = sorted(image.name for image in self.images
                       if keypoints.get(db_images[image.name][0], 0) == 0)
        if empty:
            raise StrechaError("no keypoints in %s; log: %s"
                               % (", ".join(empty), log))
        if not single:
            camera_ids = [db_images[image.name][1] for image in self.images]
            if len(set(camera_ids)) != len(camera_ids):
                raise StrechaError("feature_extractor shared cameras between "
                                   "images with different intrinsics; log: "
                                   "%s" % log)
            for image in self.images:
                set_database_camera(self.database_path(),
                                    db_images[image.name][1],
                                    image.camera.width, image.camera.height,
                                    image.camera.pinhole_params(
                                        self.principal_point_offset))
        self.finish_step("features", seconds, single_camera=single)

    def step_matches(self):
        seconds, log = self.run_colmap(
            "matches", "exhaustive_matcher",
            ["--database_path", self.database_path(),
             "--SiftMatching.use_gpu", 0,
             "--SiftMatching.num_threads", self.num_threads])
        pairs = count_verified_pairs(self.database_path())
        if pairs == 0:
            raise StrechaError("exhaustive_matcher verified no image pair; "
                               "log: %s" % log)
        self.finish_step("matches", seconds, verified_pairs=pairs)

    def step_known_model(self):
        start = time.monotonic()
        db_images, db_cameras, _ = read_database(self.database_path())
        cameras, entries = known_model(self.images, db_images, db_cameras,
                                       self.state.get("single_camera", True),
                                       self.principal_point_offset)
        known_dir = self.work / "known"
        if known_dir.exists():
            shutil.rmtree(known_dir)
        write_text_model(known_dir, cameras, entries)
        self.finish_step("known_model", time.monotonic() - start)

    def step_triangulation(self):
        sparse = self.work / "sparse"
        if sparse.exists():
            shutil.rmtree(sparse)
        sparse.mkdir()
        # point_triangulator (3.10) sets Mapper.fix_existing_images, so its
        # global bundle adjustments keep every pose constant, and it forces
        # ba_refine_principal_point off and the focal and extra parameters
        # to --refine_intrinsics; the Mapper flags are repeated for clarity.
        seconds, _ = self.run_colmap(
            "triangulation", "point_triangulator",
            ["--database_path", self.database_path(),
             "--image_path", self.scene / "images",
             "--input_path", self.work / "known",
             "--output_path", sparse,
             "--clear_points", 1,
             "--refine_intrinsics", 0,
             "--Mapper.fix_existing_images", 1,
             "--Mapper.ba_refine_focal_length", 0,
             "--Mapper.ba_refine_principal_point", 0,
             "--Mapper.ba_refine_extra_params", 0,
             "--Mapper.num_threads", self.num_threads])
        self.finish_step("triangulation", seconds)

    def num_sources(self):
        return min(len(self.images) - 1, MAX_SOURCE_IMAGES)

    def step_undistortion(self):
        dense = self.work / "dense"
        if dense.exists():
            shutil.rmtree(dense)
        args = ["--image_path", self.scene / "images",
                "--input_path", self.work / "sparse",
                "--output_path", dense,
                "--output_type", "COLMAP",
                "--num_patch_match_src_images", self.num_sources()]
        if self.max_image_size:
            args += ["--max_image_size", self.max_image_size]
        seconds, log = self.run_colmap("undistortion", "image_undistorter",
                                       args)
        config_path = dense / "stereo" / "patch-match.cfg"
        expected = [(image.name, "__auto__, %d" % self.num_sources())
                    for image in self.images]
        if not config_path.is_file() or \
                sorted(read_patch_match_config(config_path)) != expected:
            print("[undistortion] rewriting %s with __auto__, %d"
                  % (config_path, self.num_sources()))
            write_patch_match_config(config_path,
                                     [image.name for image in self.images],
                                     self.num_sources())
        self.finish_step("undistortion", seconds)

    def step_checks(self):
        start = time.monotonic()
        known = read_text_model(self.work / "known")
        checks = {}
        for label, directory in (("sparse", self.work / "sparse"),
                                 ("dense", self.work / "dense" / "sparse")):
            actual = read_model(directory)
            checks[label] = compare_models(
                known, actual,
                scale_intrinsics=bool(self.max_image_size) and
                label == "dense")
            if checks[label]["rotation"] > POSE_TOLERANCE or \
                    checks[label]["translation"] > POSE_TOLERANCE:
                raise StrechaError(
                    "%s: poses differ from the known ones (rotation %.3g, "
                    "translation %.3g): COLMAP refined them"
                    % (directory, checks[label]["rotation"],
                       checks[label]["translation"]))
            if checks[label]["intrinsics_px"] > INTRINSICS_TOLERANCE:
                raise StrechaError(
                    "%s: intrinsics differ from the known ones by %.3g px"
                    % (directory, checks[label]["intrinsics_px"]))
        dense_model = read_model(self.work / "dense" / "sparse")
        known_poses = {image["name"]: (image["qvec"], image["tvec"])
                       for image in known.images.values()}
        stats = model_statistics(dense_model, known_poses)
        blind = [entry["name"] for entry in stats["images"]
                 if entry["num_points"] == 0]
        if blind:
            raise StrechaError(
                "%s: images %s see no 3D point in front of them, so "
                "patch_match_stereo has no depth range for them; check the "
                "matches (logs/matches.log)" % (self.work / "dense" / "sparse",
                                                ", ".join(blind)))
        for entry in stats["images"]:
            if entry["num_points"] < MIN_POINTS_PER_IMAGE:
                print("warning: %s sees only %d 3D points"
                      % (entry["name"], entry["num_points"]))
        seconds, log = self.run_colmap(
            "model_analyzer", "model_analyzer",
            ["--path", self.work / "dense" / "sparse"])
        analyzer = parse_model_analyzer(log.read_text(errors="replace"))
        self.state["summary"] = {
            "pose_checks": checks,
            "model_analyzer": analyzer,
            "statistics": stats,
        }
        self.finish_step("checks", time.monotonic() - start)

    # -- the whole run

    def run(self):
        summary = self.finished_summary()
        if summary is not None:
            print("%s is complete (remove it to redo it)" % self.output)
            return summary
        # Input and colmap are checked before anything is written.
        self.images = load_scene(self.scene)
        self.check_colmap()
        self.prepare_work()
        for step in self.STEPS:
            if step in self.state["done"]:
                continue
            getattr(self, "step_" + step)()
        summary = {
            "config": self.config,
            "scene": str(self.scene),
            "workspace": str(self.output / "dense"),
            "database": str(self.output / "database.db"),
            "known_model": str(self.output / "known"),
            "single_camera": self.state.get("single_camera"),
            "verified_pairs": self.state.get("verified_pairs"),
            "patch_match_sources": self.num_sources(),
            "step_seconds": self.state["done"],
        }
        summary.update(self.state["summary"])
        (self.work / SUMMARY_FILE).write_text(
            json.dumps(summary, indent=2) + "\n")
        os.replace(self.work / STATE_FILE, self.work / "logs" / STATE_FILE)
        os.rename(self.work, self.output)
        return summary


def print_summary(summary):
    stats = summary["statistics"]
    analyzer = summary.get("model_analyzer", {})
    reprojection = stats["known_pose_reprojection_error"]
    print("scene      %s" % summary["scene"])
    print("principal point offset  %+g px"
          % summary["config"]["principal_point_offset"])
    print("workspace  %s" % summary["workspace"])
    print("images registered  %d (%s)" % (
        analyzer.get("registered_images", stats["num_images"]),
        "one shared camera" if summary.get("single_camera")
        else "one camera per image"))
    print("3D points          %d" % stats["num_points3D"])
    print("mean track length  %.3f" % stats["mean_track_length"])
    print("mean reprojection error  %s px (model_analyzer); known poses: "
          "mean %.3f, median %.3f, p99 %.3f px" % (
              ("%.3f" % analyzer["mean_reprojection_error_px"])
              if "mean_reprojection_error_px" in analyzer else "n/a",
              reprojection["mean"], reprojection["median"],
              reprojection["p99"]))
    checks = summary["pose_checks"]["dense"]
    print("dense/sparse vs known: rotation %.2g, translation %.2g, "
          "intrinsics %.2g px" % (checks["rotation"], checks["translation"],
                                  checks["intrinsics_px"]))
    points = [entry["num_points"] for entry in stats["images"]]
    print("points per image   min %d, max %d" % (min(points), max(points)))
    print("patch-match depth ranges: %s" % ", ".join(
        "%s %.2f-%.2f" % (entry["name"], *entry["patch_match_depth_range"])
        for entry in stats["images"]))
    print("step seconds       %s" % ", ".join(
        "%s %.1f" % item for item in summary["step_seconds"].items()))


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scene", required=True,
                        help="Strecha scene: images/ and gt_dense_cameras/")
    parser.add_argument("--output", required=True,
                        help="workspace to create (built in OUTPUT.tmp)")
    parser.add_argument("--colmap", default=str(DEFAULT_COLMAP),
                        help="colmap binary (default: %(default)s)")
    parser.add_argument("--max_image_size", type=int, default=0,
                        help="image_undistorter's --max_image_size "
                        "(0: full size)")
    parser.add_argument("--max_num_features", type=int, default=8192,
                        help="SiftExtraction.max_num_features "
                        "(default: %(default)s)")
    parser.add_argument("--principal_point_offset", type=float,
                        default=DEFAULT_PRINCIPAL_POINT_OFFSET,
                        help="added to Strecha's cx, cy for COLMAP's pixel "
                        "convention (default: %(default)s; 0 keeps K's)")
    parser.add_argument("--num_threads", type=int, default=2,
                        help="threads of extraction, matching and "
                        "triangulation (default: %(default)s)")
    args = parser.parse_args(argv)
    if args.max_image_size < 0 or args.max_num_features <= 0 \
            or args.num_threads <= 0:
        parser.error("--max_image_size must be >= 0, --max_num_features and "
                     "--num_threads > 0")
    return args


def _exit_on_sigterm(signum, _frame):
    raise SystemExit(128 + signum)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    signal.signal(signal.SIGTERM, _exit_on_sigterm)
    try:
        summary = Importer(args).run()
    except StrechaError as error:
        print("error: %s" % error, file=sys.stderr)
        return 1
    print_summary(summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
