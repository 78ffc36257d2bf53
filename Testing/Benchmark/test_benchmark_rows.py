"""Checks of the benchmark's issue-13 pieces that need no timing: the generated torus, the streamed
checks, the ParaView XML round trip, Draco's permutation, the copy fraction and the README table.
Run by ctest (BenchmarkRows); a test whose module is missing (DracoPy outside the bench venv) is
skipped, saying which."""
import importlib.util
import json
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import bandwidth  # noqa: E402
import field_benchmark  # noqa: E402
import large_meshes  # noqa: E402
import readme_table  # noqa: E402


def has(module):
    return importlib.util.find_spec(module) is not None


class TorusTest(unittest.TestCase):
    def test_faces_close_the_surface(self):
        faces = large_meshes.torus_faces(6, 4)
        self.assertEqual(faces.shape, (48, 3))
        edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
        _, counts = np.unique(edges, axis=0, return_counts=True)
        self.assertTrue((counts == 2).all(), "every edge of a closed surface belongs to two triangles")
        self.assertEqual(len(np.unique(faces)), 24)

    def test_frames_move_and_repeat(self):
        first = large_meshes.torus_frame(8, 5, 3)
        self.assertEqual(first.dtype, np.float32)
        np.testing.assert_array_equal(first, large_meshes.torus_frame(8, 5, 3))
        self.assertGreater(float(np.abs(first - large_meshes.torus_frame(8, 5, 4)).max()), 1e-3)

    def test_npz_written_in_frames_reads_back(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "torus.npz")
            large_meshes.write_torus_npz(path, 8, 5, 4)
            with np.load(path) as archive:
                positions, faces = archive["positions"], archive["faces"]
            self.assertEqual(positions.shape, (4, 40, 3))
            np.testing.assert_array_equal(positions[2], large_meshes.torus_frame(8, 5, 2))
            np.testing.assert_array_equal(faces, large_meshes.torus_faces(8, 5))
            np.testing.assert_array_equal(np.stack(list(large_meshes.npz_frames(path))), positions)

    def test_streamed_quality_measures_against_the_previous_decoded_cube(self):
        original = [np.array([[0, 0, 0], [2, 0, 0]], np.float32), np.array([[0, 0, 0], [4, 0, 0]], np.float32)]
        decoded = [frame.copy() for frame in original]
        decoded[1][1, 1] = 0.1  # 0.1 off, over frame 0's decoded cube of edge 2
        quality = large_meshes.streamed_quality(original, decoded, 0.05)
        self.assertEqual(quality["frames_checked"], 2)
        self.assertAlmostEqual(quality["max_error_over_cube"], 0.05, places=6)
        spread = 2 * 1.0 + 2 * 4.0  # squared distances to the centroids of both frames
        self.assertAlmostEqual(quality["kg"], 100 * np.sqrt(0.1 ** 2 / spread), places=4)


class CopyFractionTest(unittest.TestCase):
    def test_fraction_is_copy_over_median_decode(self):
        result = {"decode_seconds_1t": [4.0, 2.0, 3.0], "decode_seconds_all": [1.0, 1.5, 2.0]}
        bandwidth.decode_fraction_of_copy(result, 3 * 10 ** 9, 0.3)
        self.assertAlmostEqual(result["decode_fraction_of_copy_1t"], 0.1)
        self.assertAlmostEqual(result["decode_fraction_of_copy_all"], 0.2)
        self.assertAlmostEqual(result["copy_gb_per_s"], 10.0)
        self.assertGreater(bandwidth.copy_seconds(1 << 20, repeat=3), 0)


@unittest.skipUnless(has("vtkmodules"), "vtkmodules missing: run with /usr/bin/python3")
class ParaViewXmlTest(unittest.TestCase):
    def round_trip(self, frames, compressor):
        import paraview_xml
        with tempfile.TemporaryDirectory() as folder:
            series = paraview_xml.write_series(folder, frames, compressor)
            self.assertEqual(sorted(os.listdir(folder)), sorted(["series.pvd"] + [os.path.basename(f) for f in series.files]))
            self.assertEqual(series.total_bytes, sum(os.path.getsize(os.path.join(folder, f)) for f in os.listdir(folder)))
            return paraview_xml.read_series(series.collection)

    def test_polydata_frames_come_back_bit_for_bit_with_every_compressor(self):
        import paraview_xml
        from vtkmodules.util import numpy_support
        positions = np.random.default_rng(1).random((3, 40, 3), dtype=np.float32)
        faces = large_meshes.torus_faces(8, 5)
        temperature = np.arange(40, dtype=np.float64)
        for compressor in paraview_xml.COMPRESSORS:
            frames = [paraview_xml.polydata_frame(frame, faces, {"temperature": temperature}) for frame in positions]
            read = self.round_trip(frames, compressor)
            np.testing.assert_array_equal(paraview_xml.positions_of(read), positions)
            self.assertEqual(read[0].GetNumberOfCells(), len(faces))
            np.testing.assert_array_equal(
                numpy_support.vtk_to_numpy(read[2].GetPointData().GetArray("temperature")), temperature)

    def test_unstructured_grid_frames_keep_cells_and_cell_arrays(self):
        import paraview_xml
        from vtkmodules.util import numpy_support
        points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], np.float32)
        frame = paraview_xml.unstructured_grid_frame(points, [0, 4, 8], [0, 1, 2, 3, 1, 2, 3, 4], [10, 10],
                                                     cell_arrays={"stress": np.array([1.5, 2.5])})
        read = self.round_trip([frame], "lzma")
        self.assertTrue(read[0].IsA("vtkUnstructuredGrid"))
        self.assertEqual(read[0].GetNumberOfCells(), 2)
        self.assertEqual(read[0].GetCellType(1), 10)
        np.testing.assert_array_equal(numpy_support.vtk_to_numpy(read[0].GetCellData().GetArray("stress")), [1.5, 2.5])

    def test_simulation_frames_carry_every_point_and_cell_array(self):
        import field_benchmark
        from vtkmodules.util import numpy_support
        rng = np.random.default_rng(2)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "grid.npz")
            np.savez(path, positions=rng.random((2, 5, 3), dtype=np.float32), offsets=np.array([0, 4, 8]),
                     connectivity=np.array([0, 1, 2, 3, 1, 2, 3, 4]), types=np.array([10, 10], np.uint8),
                     point_velocity=rng.random((2, 5, 3), dtype=np.float32),
                     cell_material_id=np.array([[1, 2], [1, 2]], np.int32))
            with np.load(path) as archive:
                frames = list(field_benchmark.xml_frames(archive, 2))
            self.assertTrue(frames[1].IsA("vtkUnstructuredGrid"))
            np.testing.assert_array_equal(
                numpy_support.vtk_to_numpy(frames[1].GetPointData().GetArray("velocity")),
                np.load(path)["point_velocity"][1])
            np.testing.assert_array_equal(
                numpy_support.vtk_to_numpy(frames[0].GetCellData().GetArray("material_id")), [1, 2])
            sizes = field_benchmark.paraview_xml_bytes(path, None, os.path.join(folder, "xml"))
            self.assertEqual(sorted(sizes), ["lz4", "lzma", "zlib"])
            self.assertTrue(all(size > 0 for size in sizes.values()))
            self.assertFalse(os.path.exists(os.path.join(folder, "xml", "zlib")))

    def test_unknown_compressor_is_refused(self):
        import paraview_xml
        with self.assertRaisesRegex(ValueError, "unknown compressor zip"):
            paraview_xml.write_series(tempfile.gettempdir(), [], "zip")


class DracoPermutationTest(unittest.TestCase):
    def test_coincidence_pattern_names_the_first_vertex_at_each_point(self):
        import draco_fair
        frame = np.array([[0, 0, 0], [1, 0, 0], [0, 0, 0], [1, 0, 0], [2, 0, 0]], np.float32)
        np.testing.assert_array_equal(draco_fair.coincidence_pattern(frame), [0, 1, 0, 1, 4])
        frame[2, 2] = -0.0  # another bit pattern: Draco does not weld it
        np.testing.assert_array_equal(draco_fair.coincidence_pattern(frame), [0, 1, 2, 1, 4])

    @unittest.skipUnless(has("DracoPy") and has("zstandard") and has("scipy"),
                         "DracoPy, zstandard or scipy missing: run with the bench venv")
    def test_round_trip_keeps_correspondence_when_welding_changes(self):
        import draco_fair
        import benchmark
        nu, nv = 12, 6
        faces = large_meshes.torus_faces(nu, nv)
        positions = np.stack([large_meshes.torus_frame(nu, nv, frame) for frame in range(4)])
        positions[2, 5] = positions[2, 4]  # frame 2 welds two vertices: a second permutation
        parameters, compress, decompress = draco_fair.peer(positions, faces, 0.01, benchmark.fewest_draco_bits, 7)
        self.assertEqual(parameters["distinct_permutations"], 2)
        self.assertFalse(parameters["preserve_order"])
        decoded = decompress(compress())
        self.assertTrue(benchmark.holds(positions, decoded, 0.01))


class ReusedPeersTest(unittest.TestCase):
    def test_first_report_with_the_row_wins_and_is_named(self):
        import benchmark

        def report(started, sz3_ratio):
            return {"started": started, "rows": [
                {"folder": "dance", "frames": 190, "me_percent": 0.01, "results": [
                    {"codec": "aoctree", "ratio": 13.1, "held": True},
                    {"codec": "sz3", "ratio": sz3_ratio, "held": True},
                    {"codec": "zfp", "error": "timed out"},
                    {"codec": "fpzip", "ratio": 2.4, "held": True, "reused_from": "the run before (run zero)"}]}]}

        with tempfile.TemporaryDirectory() as folder:
            paths = [os.path.join(folder, name) for name in ("first.json", "second.json")]
            for path, (started, ratio) in zip(paths, [("run one", 3.7), ("run two", 9.9)]):
                with open(path, "w") as handle:
                    json.dump(report(started, ratio), handle)
            found = benchmark.earlier_peer_results(paths)
        # aoctree is never reused, nor a peer that failed
        self.assertEqual(list(found), [("dance", 190, 0.01, "sz3"), ("dance", 190, 0.01, "fpzip")])
        # a result the report had reused itself is named by the run that measured it
        self.assertEqual(found[("dance", 190, 0.01, "fpzip")]["reused_from"], "the run before (run zero)")
        self.assertEqual(found[("dance", 190, 0.01, "sz3")]["ratio"], 3.7)
        self.assertEqual(found[("dance", 190, 0.01, "sz3")]["reused_from"], f"{paths[0]} (run one)")


class HelpTest(unittest.TestCase):
    def test_every_script_prints_its_help(self):
        import subprocess
        here = os.path.dirname(os.path.abspath(__file__))
        for script in ("benchmark.py", "ranks.py", "readme_table.py", "machine_scaling.py"):
            result = subprocess.run([sys.executable, os.path.join(here, script), "--help"],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, f"{script} --help: {result.stderr}")
            self.assertIn("usage:", result.stdout, script)


class ReadmeTableTest(unittest.TestCase):
    REPORT = {"rows": [{
        "label": "Chicken", "frames": 400, "vertices": 3030, "me_percent": 1, "paper": {"ratio": 20.5},
        "results": [
            {"codec": "aoctree", "ratio": 146.27, "held": True, "kg": 1.7, "encode_seconds_1t": [0.2],
             "encode_seconds_all": [0.1], "decode_seconds_1t": [0.05], "decode_seconds_all": [0.04],
             "decode_fraction_of_copy_1t": 0.0583, "peak_bytes_per_vertex": 412.4},
            {"codec": "aoctree_paper", "ratio": 20.49, "held": True},
            {"codec": "sz3", "ratio": 16.98, "held": True, "encode_seconds": [0.4], "decode_seconds": [0.2]},
            {"codec": "zfp", "error": "missing: import zfpy failed"},
            {"codec": "draco_fair", "ratio": 7.85, "held": True},
            {"codec": "vtp_zlib", "ratio": 0.53, "held": True},
            {"codec": "vtp_lz4", "ratio": 0.31, "held": True},
            {"codec": "vtp_lzma", "ratio": 0.74, "held": True}]}]}

    def test_every_peer_has_its_ratio(self):
        line = readme_table.table(self.REPORT).splitlines()[2]
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        self.assertEqual(cells[:6], ["Chicken (400)", "1%", "146.3", "20.5", "82.0", "20.5 (1.00)"])
        self.assertEqual(cells[6:12], ["17.0", "failed", "-", "-", "7.85", "0.53 / 0.31 / 0.74"])
        self.assertEqual(cells[12], "8.61 (SZ3)")
        self.assertEqual(cells[14:22], ["6.1 / 12.1", "24.2 / 30.3", "3.0 / 6.1", "2.00", "4.00", "2.00 / 1.25",
                                        "0.058", "412"])

    def test_paper_mode_far_from_the_paper_is_named(self):
        report = json.loads(json.dumps(self.REPORT))
        report["rows"][0]["results"][1]["ratio"] = 30.0
        self.assertEqual(readme_table.paper_mode_notes(report), ["Chicken 1%: 1.46x the paper"])
        self.assertEqual(readme_table.paper_mode_notes(self.REPORT), [])

    def test_tight_bounds_are_judged_against_their_target(self):
        def row(me_percent, results):
            return {"label": "Cow", "frames": 193, "vertices": 2904, "me_percent": me_percent, "results": results}

        def aoctree(ratio):
            return {"codec": "aoctree", "ratio": ratio, "held": True, "encode_seconds_1t": [0.56],
                    "decode_seconds_1t": [0.28]}

        report = {"rows": [
            row(1, [aoctree(70.0)]),  # the main table's
            row(0.001, [aoctree(9.0), {"codec": "sz3", "ratio": 3.0, "held": True},
                        {"codec": "qdelta_zstd19", "ratio": 8.0, "held": False},
                        {"codec": "zfp", "ratio": 4.0, "held": True}]),
            row(0.0001, [aoctree(5.0), {"codec": "qdelta_zstd19", "ratio": 3.5, "held": True}]),
            row(0, [aoctree(2.0), {"codec": "fpzip", "ratio": 1.5, "held": True},
                    {"codec": "zstd19", "ratio": 1.0, "held": True}])]}
        lines = readme_table.tight_bound_table(report).splitlines()
        self.assertEqual(len(lines), 5)
        cells = [[cell.strip() for cell in line.strip("|").split("|")] for line in lines[2:]]
        # quant+delta+zstd broke the bound, so ZFP is the best peer that held it
        self.assertEqual(cells[0][:3], ["Cow (193)", "1e-05", "9.00"])
        self.assertEqual(cells[0][5], "8.00 (broke ME)")
        self.assertEqual(cells[0][8:11], ["2.25 ZFP (1.5)", "yes", "1.0 / 2.0"])
        self.assertEqual(cells[1][8:10], ["1.43 quant+delta+zstd (1.5)", "**no**"])
        self.assertEqual(cells[2][1], "lossless")
        self.assertEqual(cells[2][8:10], ["1.33 fpzip (1.3); 2.00 zstd-19 (2)", "yes"])

    def test_readme_section_is_replaced_between_its_marks(self):
        text = f"before\n{readme_table.BEGIN_MARK}\nold table\n{readme_table.END_MARK}\nafter\n"
        replaced = readme_table.replace_between_marks(text, "new table\n")
        self.assertEqual(replaced, f"before\n{readme_table.BEGIN_MARK}\nnew table\n{readme_table.END_MARK}\nafter\n")
        with self.assertRaisesRegex(ValueError, "has no"):
            readme_table.replace_between_marks("no marks here", "new table\n")


if __name__ == "__main__":
    unittest.main()
