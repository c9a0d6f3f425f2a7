"""Checks output directories written by muscle-emg at different rank counts.

check_output.py REFERENCE OTHER...: every dataset of fibers.h5, volume.h5 (and emg.h5,
motor_units.h5 where present) is the same in every directory (meshes exactly, fields to solver
tolerance); meshio's XDMF reader (independent of our writer) sees the node and cell counts that
summary.json states and the same field values as h5py; summary.json has the phase breakdown.
"""
import json
import os
import sys

import h5py
import meshio
import numpy as np

FIELD_ATOL, FIELD_RTOL = 1e-6, 1e-7  # fields: solver tolerance; meshes are compared exactly


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def compare(ref_dir, other_dir):
    for name in ("fibers.h5", "volume.h5", "emg.h5", "motor_units.h5"):
        ref_path = os.path.join(ref_dir, name)
        if not os.path.exists(ref_path):
            continue
        a, b = datasets(ref_path), datasets(os.path.join(other_dir, name))
        assert a.keys() == b.keys(), f"{name}: datasets differ: {sorted(set(a) ^ set(b))}"
        for key in a:
            x, y = a[key], b[key]
            assert x.shape == y.shape, f"{name}:{key}: shape {x.shape} vs {y.shape}"
            if key.startswith("mesh") or x.dtype.kind in "iu":
                assert np.array_equal(x, y), f"{name}:{key} differs between rank counts"
            else:
                assert np.allclose(x, y, atol=FIELD_ATOL, rtol=FIELD_RTOL), (
                    f"{name}:{key}: max difference {np.max(np.abs(x - y))}")
    print(f"same content: {ref_dir} and {other_dir}")


def read_back(directory):
    summary = json.load(open(os.path.join(directory, "summary.json")))
    for phase in ("init", "0D", "1D", "3D", "output"):
        assert phase in summary["phase_seconds"], f"summary.json lacks phase {phase}"
    sc = summary["scenario"]
    fx, fy, nz = sc["fibers"]["count_x"], sc["fibers"]["count_y"], sc["fibers"]["elements"] + 1
    assert summary["dofs"]["fiber_nodes"] == fx * fy * nz
    for name, cell_type, cells in (("fibers", "line", fx * fy * (nz - 1)), ("volume", "hexahedron", None)):
        reader = meshio.xdmf.TimeSeriesReader(os.path.join(directory, name + ".xdmf"))
        points, blocks = reader.read_points_cells()
        h5 = datasets(os.path.join(directory, name + ".h5"))
        assert np.array_equal(points, h5["mesh/coordinates"]), f"{name}: meshio points differ from h5py"
        assert len(blocks) == 1 and blocks[0].type == cell_type, f"{name}: cells {[b.type for b in blocks]}"
        if name == "fibers":
            assert len(points) == fx * fy * nz
            assert len(blocks[0].data) == cells
            # Topology: every segment joins consecutive nodes of one fiber (z neighbours).
            seg = blocks[0].data
            assert np.all(seg[:, 1] - seg[:, 0] == fx * fy)
            assert np.allclose(points[seg[:, 0], :2], points[seg[:, 1], :2], atol=1.0) and np.all(
                points[seg[:, 1], 2] > points[seg[:, 0], 2])
        else:
            assert len(points) == summary["dofs"]["3D"]
            hexes = blocks[0].data
            # Every hexahedron has positive volume (VTK node order, no inverted element).
            p = points[hexes]
            d1, d3, d4 = p[:, 1] - p[:, 0], p[:, 3] - p[:, 0], p[:, 4] - p[:, 0]
            assert np.all(np.einsum("ij,ij->i", np.cross(d1, d3), d4) > 0), "inverted hexahedra"
        steps = reader.num_steps
        times = h5["time"]
        assert steps == len(times) and steps >= 2, f"{name}: {steps} steps, time {times}"
        for s in range(steps):
            t, point_data, _ = reader.read_data(s)
            assert abs(t - times[s]) < 1e-12
            for field, values in point_data.items():
                ref = h5[f"steps/{s:06d}/{field}"]
                assert np.array_equal(values, ref), f"{name} step {s} {field}: meshio != h5py"
                assert np.all(np.isfinite(values)), f"{name} step {s} {field}: not finite"
                assert len(values) == len(points)
        print(f"{directory}/{name}.xdmf: {len(points)} points, {len(blocks[0].data)} {cell_type} cells, "
              f"{steps} steps, fields {sorted(point_data)} read back by meshio")


def main():
    ref, others = sys.argv[1], sys.argv[2:]
    read_back(ref)
    for other in others:
        compare(ref, other)
        read_back(other)


if __name__ == "__main__":
    main()
