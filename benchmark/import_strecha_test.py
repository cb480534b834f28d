#!/usr/bin/env python3
# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""Tests of import_strecha.py without colmap: Strecha camera parsing and
conversion to COLMAP's world-to-camera poses, the text model it writes,
the binary model and database readers, scene checks and the statistics.
Standard library only: python3 -m unittest benchmark/import_strecha_test.py"""

import os
import math
import random
import sqlite3
import struct
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import import_strecha as si  # noqa: E402

# entry-P10/gt_dense_cameras/0000.jpg.camera
ENTRY_0000 = """1379.740000 0.000000 760.095000
0.000000 1382.080000 503.155000
0.000000 0.000000 1.000000
0 0 0
0.899106 0.0785584 0.430625 
0.437661 -0.17907 -0.881128 
0.00789185 0.980695 -0.195384 
-4.11244 -2.19149 0.221573 
1536 1024
"""


def rotation(axis, angle):
    """Rodrigues: rotation by angle about axis."""
    norm = math.sqrt(sum(a * a for a in axis))
    x, y, z = (a / norm for a in axis)
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def camera_text(k, r, centre, size, distortion=(0, 0, 0)):
    rows = list(k) + [distortion] + list(r) + [centre, size]
    return "".join(" ".join("%.17g" % v for v in row) + "\n" for row in rows)


def fake_jpeg(width, height):
    """SOI, an APP0 segment, a baseline SOF0 header: enough for image_size."""
    app0 = b"\xff\xe0" + struct.pack(">H", 16) + b"JFIF\0" + b"\x01\x01" \
        + b"\0" * 7
    sof0 = b"\xff\xc0" + struct.pack(">HBHHB", 17, 8, height, width, 3) \
        + b"\x01\x22\x00\x02\x11\x01\x03\x11\x01"
    return b"\xff\xd8" + app0 + sof0 + b"\xff\xd9"


class QuaternionTest(unittest.TestCase):
    def test_quarter_turn_about_z(self):
        q = si.rotmat_to_qvec([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
        expected = [math.sqrt(0.5), 0, 0, math.sqrt(0.5)]
        for a, b in zip(q, expected):
            self.assertAlmostEqual(a, b, places=12)

    def test_identity(self):
        self.assertEqual(si.rotmat_to_qvec(
            [[1, 0, 0], [0, 1, 0], [0, 0, 1]]), [1.0, 0.0, 0.0, 0.0])

    def test_round_trip_all_branches(self):
        rng = random.Random(7)
        # Angles near pi exercise the non-trace branches of Shepperd's
        # method; one axis per branch.
        cases = [((1, 0, 0), math.pi), ((0, 1, 0), math.pi),
                 ((0, 0, 1), math.pi), ((1, 1, 0), 3.0), ((0, 1, 1), 3.1)]
        cases += [((rng.uniform(-1, 1), rng.uniform(-1, 1),
                    rng.uniform(-1, 1)), rng.uniform(0, math.pi))
                  for _ in range(200)]
        for axis, angle in cases:
            r = rotation(axis, angle)
            q = si.rotmat_to_qvec(r)
            self.assertAlmostEqual(sum(x * x for x in q), 1.0, places=12)
            self.assertGreaterEqual(q[0], 0.0)
            self.assertLess(si.max_abs_diff(si.qvec_to_rotmat(q), r), 1e-12,
                            (axis, angle))

    def test_hamilton_convention(self):
        # A rotation of +90 degrees about z maps x to y (Hamilton, COLMAP).
        q = [math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)]
        v = si.mat_vec(si.qvec_to_rotmat(q), [1, 0, 0])
        for a, b in zip(v, [0, 1, 0]):
            self.assertAlmostEqual(a, b, places=12)


class CameraConversionTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = self.dir / name
        path.write_text(text)
        return path

    def test_parse_real_file(self):
        camera = si.parse_camera_file(self.write("a.camera", ENTRY_0000))
        self.assertEqual((camera.width, camera.height), (1536, 1024))
        self.assertEqual(camera.pinhole_params(),
                         [1379.74, 1382.08, 760.095, 503.155])
        self.assertEqual(camera.pinhole_params(0.5),
                         [1379.74, 1382.08, 760.595, 503.655])
        self.assertEqual(si.DEFAULT_PRINCIPAL_POINT_OFFSET, 0.5)
        self.assertEqual(camera.centre, [-4.11244, -2.19149, 0.221573])
        self.assertEqual(camera.r[1], [0.437661, -0.17907, -0.881128])

    def test_world_to_camera_of_real_file(self):
        camera = si.parse_camera_file(self.write("a.camera", ENTRY_0000))
        qvec, tvec = camera.world_to_camera()
        r_colmap = si.qvec_to_rotmat(qvec)
        # R_colmap = R^T to the 6 digits of the file.
        self.assertLess(si.max_abs_diff(r_colmap, si.transpose(camera.r)),
                        2e-6)
        # The camera centre is exactly -R_colmap^T t.
        centre = [-x for x in si.mat_vec(si.transpose(r_colmap), tvec)]
        self.assertLess(si.max_abs_diff(centre, camera.centre), 1e-12)
        # The optical axis is R's third column (camera z in world).
        axis = si.mat_vec(si.transpose(r_colmap), [0, 0, 1])
        self.assertLess(si.max_abs_diff(
            axis, [row[2] for row in camera.r]), 2e-6)

    def test_projection_matches_strecha_convention(self):
        rng = random.Random(3)
        r = rotation((0.3, -0.5, 0.8), 2.2)    # camera-to-world
        centre = [1.5, -2.0, 0.7]
        k = [[1000, 0, 320.25], [0, 1010, 240.75], [0, 0, 1]]
        camera = si.parse_camera_file(self.write(
            "b.camera", camera_text(k, r, centre, (640, 480))))
        qvec, tvec = camera.world_to_camera()
        params = ("PINHOLE", 640, 480, camera.pinhole_params())
        for _ in range(20):
            # A point in front of the camera, built in camera coordinates.
            local = [rng.uniform(-1, 1), rng.uniform(-1, 1),
                     rng.uniform(2, 9)]
            world = [c + v for c, v in zip(centre, si.mat_vec(r, local))]
            # Strecha: x_cam = R^T (X - C), pixel = K x_cam / z.
            x_cam = si.mat_vec(si.transpose(r),
                               [a - b for a, b in zip(world, centre)])
            u = k[0][0] * x_cam[0] / x_cam[2] + k[0][2]
            v = k[1][1] * x_cam[1] / x_cam[2] + k[1][2]
            pu, pv, depth = si.project(params, qvec, tvec, world)
            self.assertAlmostEqual(pu, u, places=8)
            self.assertAlmostEqual(pv, v, places=8)
            self.assertAlmostEqual(depth, local[2], places=10)

    def test_errors_name_the_file(self):
        cases = {
            "short.camera": "\n".join(ENTRY_0000.splitlines()[:8]),
            "words.camera": ENTRY_0000.replace("1536 1024", "wide high"),
            "distorted.camera": ENTRY_0000.replace("0 0 0", "0.1 0 0"),
            "skew.camera": ENTRY_0000.replace("1379.740000 0.000000",
                                              "1379.740000 0.500000"),
            "notrot.camera": ENTRY_0000.replace("0.899106", "1.899106"),
            "size.camera": ENTRY_0000.replace("1536 1024", "1536.5 1024"),
        }
        for name, text in cases.items():
            path = self.write(name, text)
            with self.assertRaises(si.StrechaError) as context:
                si.parse_camera_file(path)
            self.assertIn(str(path), str(context.exception), name)
        with self.assertRaisesRegex(si.StrechaError, "missing.camera"):
            si.parse_camera_file(self.dir / "missing.camera")


class TextModelTest(unittest.TestCase):
    def test_write_and_read_back(self):
        with tempfile.TemporaryDirectory() as tmp:
            cameras = {3: ("PINHOLE", 1536, 1024,
                           [1379.74, 1382.08, 760.095, 503.155])}
            q = si.rotmat_to_qvec(rotation((1, 2, 3), 0.4))
            images = [(7, q, [0.1, -2.5, 1e-7], 3, "0001.jpg"),
                      (2, [1.0, 0.0, 0.0, 0.0], [0, 0, 0], 3, "0000.jpg")]
            si.write_text_model(tmp, cameras, images)
            text = (Path(tmp) / "images.txt").read_text()
            data = [line for line in text.split("\n")
                    if not line.startswith("#")]
            # Sorted by id, each image line followed by an empty line.
            self.assertEqual(data[0].split()[0], "2")
            self.assertEqual(data[0].split()[-2:], ["3", "0000.jpg"])
            self.assertEqual(data[1], "")
            self.assertEqual(data[2].split()[0], "7")
            self.assertEqual(data[3], "")
            self.assertEqual(
                (Path(tmp) / "cameras.txt").read_text().splitlines()[-1],
                "3 PINHOLE 1536 1024 1379.74 1382.08 760.095 503.155")
            points = (Path(tmp) / "points3D.txt").read_text()
            self.assertEqual([line for line in points.splitlines()
                              if not line.startswith("#")], [])
            model = si.read_text_model(tmp)
            self.assertEqual(model.cameras, cameras)
            self.assertEqual(sorted(model.images), [2, 7])
            self.assertEqual(model.images[7]["qvec"], q)   # exact: repr
            self.assertEqual(model.images[7]["tvec"], [0.1, -2.5, 1e-7])
            self.assertEqual(model.images[7]["name"], "0001.jpg")
            self.assertEqual(model.images[7]["points2D"], [])
            self.assertEqual(model.points3D, {})

    def test_name_with_space_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaisesRegex(si.StrechaError, "space"):
                si.write_text_model(tmp, {1: ("PINHOLE", 2, 2, [1, 1, 1, 1])},
                                    [(1, [1, 0, 0, 0], [0, 0, 0], 1, "a b")])


def write_binary_model(directory, cameras, images, points):
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    data = struct.pack("<Q", len(cameras))
    for camera_id, (model, width, height, params) in cameras.items():
        model_id = si.CAMERA_MODEL_IDS[model][0]
        data += struct.pack("<IiQQ", camera_id, model_id, width, height)
        data += struct.pack("<%dd" % len(params), *params)
    (directory / "cameras.bin").write_bytes(data)
    data = struct.pack("<Q", len(images))
    for image_id, image in images.items():
        data += struct.pack("<I7dI", image_id, *image["qvec"], *image["tvec"],
                            image["camera_id"])
        data += image["name"].encode() + b"\0"
        data += struct.pack("<Q", len(image["points2D"]))
        for x, y, point_id in image["points2D"]:
            data += struct.pack("<ddQ", x, y, point_id)
    (directory / "images.bin").write_bytes(data)
    data = struct.pack("<Q", len(points))
    for point_id, point in points.items():
        data += struct.pack("<Q3d3Bd", point_id, *point["xyz"], 1, 2, 3,
                            point["error"])
        data += struct.pack("<Q", len(point["track"]))
        for image_id, idx in point["track"]:
            data += struct.pack("<II", image_id, idx)
    (directory / "points3D.bin").write_bytes(data)


class SyntheticModel:
    """Two cameras looking at points; observations exact (plus noise)."""

    def __init__(self, noise=0.0):
        rng = random.Random(11)
        self.camera = ("PINHOLE", 640, 480, [500.0, 505.0, 319.5, 240.25])
        self.known = si.Model()
        self.actual = si.Model()
        self.known.cameras[1] = self.camera
        self.actual.cameras[1] = self.camera
        poses = {}
        for image_id, (name, angle, centre) in enumerate(
                [("a.jpg", 0.0, [0, 0, 0]), ("b.jpg", 0.2, [1, 0, 0])], 1):
            r = rotation((0, 1, 0), angle)   # camera-to-world
            camera = si.StrechaCamera([[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                                      [0], r, centre, 640, 480)
            qvec, tvec = camera.world_to_camera()
            poses[image_id] = (qvec, tvec)
            self.known.images[image_id] = {
                "qvec": qvec, "tvec": tvec, "camera_id": 1, "name": name,
                "points2D": []}
            self.actual.images[image_id] = {
                "qvec": qvec, "tvec": tvec, "camera_id": 1, "name": name,
                "points2D": []}
        for point_id in range(1, 51):
            xyz = [rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(4, 8)]
            track = []
            for image_id, (qvec, tvec) in poses.items():
                u, v, _ = si.project(self.camera, qvec, tvec, xyz)
                points2D = self.actual.images[image_id]["points2D"]
                track.append((image_id, len(points2D)))
                points2D.append((u + noise, v, point_id))
            self.actual.points3D[point_id] = {"xyz": xyz, "error": noise,
                                              "track": track}


class BinaryModelTest(unittest.TestCase):
    def test_round_trip(self):
        model = SyntheticModel().actual
        with tempfile.TemporaryDirectory() as tmp:
            write_binary_model(tmp, model.cameras, model.images,
                               model.points3D)
            back = si.read_model(tmp)
        self.assertEqual(back.cameras, model.cameras)
        self.assertEqual(back.images[2]["qvec"], model.images[2]["qvec"])
        self.assertEqual(back.images[2]["name"], "b.jpg")
        self.assertEqual(back.images[1]["points2D"][3],
                         model.images[1]["points2D"][3])
        self.assertEqual(back.points3D[5]["track"],
                         model.points3D[5]["track"])

    def test_statistics_and_pose_checks(self):
        synthetic = SyntheticModel(noise=0.5)
        known_poses = {image["name"]: (image["qvec"], image["tvec"])
                       for image in synthetic.known.images.values()}
        stats = si.model_statistics(synthetic.actual, known_poses)
        self.assertEqual(stats["num_points3D"], 50)
        self.assertEqual(stats["mean_track_length"], 2.0)
        self.assertAlmostEqual(
            stats["known_pose_reprojection_error"]["mean"], 0.5, places=9)
        self.assertEqual([e["num_points"] for e in stats["images"]], [50, 50])
        # Image a sits at the origin looking down +z: depths are z.
        depths = sorted(p["xyz"][2] for p in synthetic.actual.points3D.values())
        low, high = stats["images"][0]["patch_match_depth_range"]
        self.assertAlmostEqual(low, 0.75 * depths[0], places=12)
        self.assertAlmostEqual(high, 1.25 * depths[49], places=12)
        self.assertEqual(stats["images"][0]["depth_max"], depths[-1])
        worst = si.compare_models(synthetic.known, synthetic.actual, False)
        self.assertEqual(worst, {"rotation": 0.0, "translation": 0.0,
                                 "intrinsics_px": 0.0})
        synthetic.actual.images[2]["tvec"] = [
            t + 1e-3 for t in synthetic.actual.images[2]["tvec"]]
        worst = si.compare_models(synthetic.known, synthetic.actual, False)
        self.assertAlmostEqual(worst["translation"], 1e-3, places=12)

    def test_scaled_intrinsics(self):
        synthetic = SyntheticModel()
        synthetic.actual.cameras[1] = ("PINHOLE", 320, 240,
                                       [250.0, 252.5, 159.75, 120.125])
        worst = si.compare_models(synthetic.known, synthetic.actual, True)
        self.assertEqual(worst["intrinsics_px"], 0.0)
        with self.assertRaisesRegex(si.StrechaError, "320x240"):
            si.compare_models(synthetic.known, synthetic.actual, False)

    def test_unregistered_image(self):
        synthetic = SyntheticModel()
        del synthetic.actual.images[2]
        with self.assertRaisesRegex(si.StrechaError, "b.jpg"):
            si.compare_models(synthetic.known, synthetic.actual, False)


class DatabaseTest(unittest.TestCase):
    def test_known_model_takes_ids_from_database(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "database.db"
            connection = sqlite3.connect(str(path))
            connection.executescript(
                "CREATE TABLE cameras (camera_id INTEGER PRIMARY KEY, "
                "model INTEGER, width INTEGER, height INTEGER, params BLOB, "
                "prior_focal_length INTEGER);"
                "CREATE TABLE images (image_id INTEGER PRIMARY KEY, "
                "name TEXT, camera_id INTEGER);"
                "CREATE TABLE keypoints (image_id INTEGER PRIMARY KEY, "
                "rows INTEGER, cols INTEGER, data BLOB);")
            connection.execute(
                "INSERT INTO cameras VALUES (4, 1, 1536, 1024, ?, 1)",
                (struct.pack("<4d", 1, 2, 3, 4),))
            connection.executemany("INSERT INTO images VALUES (?, ?, 4)",
                                   [(9, "0000.jpg"), (5, "0001.jpg")])
            connection.execute("INSERT INTO keypoints VALUES (9, 100, 6, x'')")
            connection.commit()
            connection.close()
            db_images, db_cameras, keypoints = si.read_database(path)
            self.assertEqual(db_images, {"0000.jpg": (9, 4),
                                         "0001.jpg": (5, 4)})
            self.assertEqual(db_cameras, {4: (1, 1536, 1024, [1, 2, 3, 4])})
            self.assertEqual(keypoints, {9: 100})
            camera_path = Path(tmp) / "c.camera"
            camera_path.write_text(ENTRY_0000)
            camera = si.parse_camera_file(camera_path)
            scene = [si.SceneImage("0000.jpg", None, camera),
                     si.SceneImage("0001.jpg", None, camera)]
            cameras, entries = si.known_model(scene, db_images, db_cameras,
                                              True)
            self.assertEqual(list(cameras), [4])
            self.assertEqual(cameras[4][3], camera.pinhole_params())
            cameras, _ = si.known_model(scene, db_images, db_cameras, True,
                                        0.5)
            self.assertEqual(cameras[4][3], [1379.74, 1382.08, 760.595,
                                             503.655])
            self.assertEqual([(e[0], e[3], e[4]) for e in entries],
                             [(9, 4, "0000.jpg"), (5, 4, "0001.jpg")])
            si.set_database_camera(path, 4, 1536, 1024, [5.0, 6.0, 7.0, 8.0])
            self.assertEqual(si.read_database(path)[1][4][3],
                             [5.0, 6.0, 7.0, 8.0])
            with self.assertRaisesRegex(si.StrechaError, "no image 0002.jpg"):
                si.known_model(scene + [si.SceneImage("0002.jpg", None,
                                                      camera)],
                               db_images, db_cameras, True)


class SceneTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.scene = Path(self.tmp.name)
        (self.scene / "images").mkdir()
        (self.scene / "gt_dense_cameras").mkdir()
        for name in ("0000.jpg", "0001.jpg"):
            (self.scene / "images" / name).write_bytes(fake_jpeg(1536, 1024))
            (self.scene / "gt_dense_cameras" / (name + ".camera")).write_text(
                ENTRY_0000)

    def tearDown(self):
        self.tmp.cleanup()

    def test_loads(self):
        images = si.load_scene(self.scene)
        self.assertEqual([image.name for image in images],
                         ["0000.jpg", "0001.jpg"])
        self.assertTrue(si.shares_intrinsics(images))
        self.assertEqual(si.image_size(self.scene / "images" / "0000.jpg"),
                         (1536, 1024))

    def test_missing_camera_file(self):
        (self.scene / "gt_dense_cameras" / "0001.jpg.camera").unlink()
        with self.assertRaisesRegex(si.StrechaError,
                                    "0001.jpg.camera: missing camera file"):
            si.load_scene(self.scene)

    def test_size_mismatch(self):
        (self.scene / "images" / "0001.jpg").write_bytes(fake_jpeg(768, 512))
        with self.assertRaisesRegex(si.StrechaError,
                                    "0001.jpg: image is 768x512"):
            si.load_scene(self.scene)

    def test_different_intrinsics(self):
        path = self.scene / "gt_dense_cameras" / "0001.jpg.camera"
        path.write_text(ENTRY_0000.replace("1379.740000", "1380.000000"))
        self.assertFalse(si.shares_intrinsics(si.load_scene(self.scene)))


# The scenes beside the checkout (../shared, as on our machines), or where
# DVP_STRECHA_DIR says.
STRECHA = Path(os.environ.get(
    "DVP_STRECHA_DIR",
    Path(__file__).resolve().parent.parent.parent / "shared" / "data" / "strecha"))


@unittest.skipUnless((STRECHA / "entry-P10").is_dir(), "no Strecha data")
class RealSceneTest(unittest.TestCase):
    def test_scenes_load(self):
        for scene, count in (("entry-P10", 10), ("castle-P19", 19),
                             ("Herz-Jesus-P8", 8)):
            images = si.load_scene(STRECHA / scene)
            self.assertEqual(len(images), count)
            self.assertTrue(si.shares_intrinsics(images))


class ConfigAndParsingTest(unittest.TestCase):
    def test_patch_match_config(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "patch-match.cfg"
            si.write_patch_match_config(path, ["a.jpg", "b.jpg"], 1)
            self.assertEqual(path.read_text(),
                             "a.jpg\n__auto__, 1\nb.jpg\n__auto__, 1\n")
            self.assertEqual(si.read_patch_match_config(path),
                             [("a.jpg", "__auto__, 1"),
                              ("b.jpg", "__auto__, 1")])

    def test_model_analyzer_output(self):
        text = (
            "I20240101 12:00:00.000 1 model.cc:440] Registered images: 10\n"
            "I20240101 12:00:00.000 1 model.cc:442] Points: 12345\n"
            "I20240101 12:00:00.000 1 model.cc:445] Mean track length: "
            "3.500000\n"
            "I20240101 12:00:00.000 1 model.cc:450] Mean reprojection error:"
            " 0.412000px\n")
        self.assertEqual(si.parse_model_analyzer(text), {
            "registered_images": 10, "points": 12345,
            "mean_track_length": 3.5, "mean_reprojection_error_px": 0.412})


if __name__ == "__main__":
    unittest.main()
