"""read_xdmf.py DIR: ParaView's Xdmf3 reader sees every step and field of fibers.xdmf and
volume.xdmf with the node and cell counts of summary.json."""
import json
import sys

from paraview.simple import Xdmf3ReaderT

directory = sys.argv[1]
summary = json.load(open(f"{directory}/summary.json"))
sc = summary["scenario"]
fx, fy, nz = sc["fibers"]["count_x"], sc["fibers"]["count_y"], sc["fibers"]["elements"] + 1
expected = {"fibers": (fx * fy * nz, fx * fy * (nz - 1)), "volume": (summary["dofs"]["3D"], None)}
for name, (points, cells) in expected.items():
    reader = Xdmf3ReaderT(FileName=[f"{directory}/{name}.xdmf"])
    times = list(reader.TimestepValues)
    assert len(times) >= 2, f"{name}: {len(times)} time steps"
    reader.UpdatePipeline(time=times[-1])
    info = reader.GetDataInformation()
    assert info.GetNumberOfPoints() == points, f"{name}: {info.GetNumberOfPoints()} points, expected {points}"
    if cells is not None:
        assert info.GetNumberOfCells() == cells, f"{name}: {info.GetNumberOfCells()} cells, expected {cells}"
    assert "Vm" in reader.PointData.keys(), f"{name}: fields {reader.PointData.keys()}"
    lo, hi = reader.PointData["Vm"].GetRange()
    assert -200 < lo <= hi < 200, f"{name}: Vm range {lo}..{hi}"
    print(f"ParaView reads {name}.xdmf: {info.GetNumberOfPoints()} points, {info.GetNumberOfCells()} cells, "
          f"{len(times)} steps, fields {list(reader.PointData.keys())} + {list(reader.CellData.keys())}")
