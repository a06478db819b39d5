#!/usr/bin/python3
"""Writes the small VTK XML test files of tests/data/vtkxml with VTK itself.

Run with Debian's python3-vtk9 (`apt-get install -y python3-vtk9`, then
`/usr/bin/python3 tests/data/vtkxml/generate.py`); CI does not need it,
the generated files are committed. Every grid carries
  f  point Float64  = x + 10 y + 100 z at the point
  v  point Float64x3 = (x, y, z)             (loaded as v_magnitude)
  c  cell  Int32    = the cell id
so a test can check every loaded value against the point it belongs to.
expected.json lists each file's point and cell counts and bounds.
"""
import json
import os
import shutil

import vtk
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase

HERE = os.path.dirname(os.path.abspath(__file__))
expected = {}

# (suffix, data mode, compressed, appended encoding, header type)
VARIANTS = [
    ("ascii", "ascii", False, None, 32),
    ("binary", "binary", False, None, 32),
    ("binary_zlib", "binary", True, None, 32),
    ("appended_raw", "appended", False, "raw", 32),
    ("appended_raw_zlib", "appended", True, "raw", 32),
    ("appended_base64_zlib_h64", "appended", True, "base64", 64),
]


def add_fields(ds):
    pts = ds.GetNumberOfPoints()
    f = vtk.vtkDoubleArray()
    f.SetName("f")
    v = vtk.vtkDoubleArray()
    v.SetName("v")
    v.SetNumberOfComponents(3)
    for i in range(pts):
        x, y, z = ds.GetPoint(i)
        f.InsertNextValue(x + 10 * y + 100 * z)
        v.InsertNextTuple3(x, y, z)
    c = vtk.vtkIntArray()
    c.SetName("c")
    for i in range(ds.GetNumberOfCells()):
        c.InsertNextValue(i)
    ds.GetPointData().AddArray(f)
    ds.GetPointData().AddArray(v)
    ds.GetCellData().AddArray(c)


def configure(w, mode, zlib, enc, header):
    if mode == "ascii":
        w.SetDataModeToAscii()
    elif mode == "binary":
        w.SetDataModeToBinary()
    else:
        w.SetDataModeToAppended()
        w.SetEncodeAppendedData(1 if enc == "base64" else 0)
    if zlib:
        w.SetCompressorTypeToZLib()
        w.SetBlockSize(256)  # several zlib blocks per array
    else:
        w.SetCompressorTypeToNone()
    if header == 64:
        w.SetHeaderTypeToUInt64()
    else:
        w.SetHeaderTypeToUInt32()


def record(name, ds, **extra):
    b = ds.GetBounds()
    expected[name] = dict(points=ds.GetNumberOfPoints(), cells=ds.GetNumberOfCells(),
                          bounds=[b[0], b[1], b[2], b[3], b[4], b[5]], **extra)


def write(writer_cls, ds, name, variant):
    w = writer_cls()
    configure(w, *variant[1:])
    w.SetInputData(ds)
    w.SetFileName(os.path.join(HERE, name))
    assert w.Write() == 1, name


def structured_grid():
    # A curvilinear 4 x 3 x 3 grid: a sheared, bent box.
    sg = vtk.vtkStructuredGrid()
    sg.SetExtent(0, 3, 0, 2, 0, 2)
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    for k in range(3):
        for j in range(3):
            for i in range(4):
                x = 0.5 * i + 0.1 * j
                y = 0.4 * j + 0.05 * i * i
                z = 0.3 * k + 0.02 * i * j
                p.InsertNextPoint(x, y, z)
    sg.SetPoints(p)
    add_fields(sg)
    return sg


def rectilinear_grid():
    rg = vtk.vtkRectilinearGrid()
    rg.SetExtent(0, 2, 0, 3, 0, 1)
    for setter, vals in ((rg.SetXCoordinates, [0.0, 0.5, 2.0]), (rg.SetYCoordinates, [-1.0, 0.0, 0.25, 1.0]),
                         (rg.SetZCoordinates, [3.0, 3.5])):
        a = vtk.vtkDoubleArray()
        for v in vals:
            a.InsertNextValue(v)
        setter(a)
    add_fields(rg)
    return rg


def image_data():
    im = vtk.vtkImageData()
    im.SetExtent(1, 4, 0, 2, 2, 4)
    im.SetOrigin(1.0, -2.0, 0.5)
    im.SetSpacing(0.5, 0.25, 2.0)
    # A rotation by 90 degrees about z: index x runs along world y.
    im.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)
    add_fields(im)
    return im


def serial_files():
    for ext, cls, make in (("vts", vtk.vtkXMLStructuredGridWriter, structured_grid),
                           ("vtr", vtk.vtkXMLRectilinearGridWriter, rectilinear_grid),
                           ("vti", vtk.vtkXMLImageDataWriter, image_data)):
        ds = make()
        for variant in VARIANTS:
            name = "%s_%s.%s" % (ext, variant[0], ext)
            write(cls, ds, name, variant)
            record(name, ds)
    # A flat (2D) structured grid: not a volume.
    flat = vtk.vtkStructuredGrid()
    flat.SetExtent(0, 2, 0, 2, 0, 0)
    p = vtk.vtkPoints()
    for j in range(3):
        for i in range(3):
            p.InsertNextPoint(i, j, 0)
    flat.SetPoints(p)
    add_fields(flat)
    write(vtk.vtkXMLStructuredGridWriter, flat, "flat.vts", VARIANTS[0])
    record("flat.vts", flat)
    return flat


def tet_grid():
    # The RT analytic source split into tets: an unstructured grid.
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(0, 3, 0, 2, 0, 2)
    tri = vtk.vtkDataSetTriangleFilter()
    tri.SetInputConnection(src.GetOutputPort())
    return src, tri


class Streamed(VTKPythonAlgorithmBase):
    """A source that produces any sub-extent of a full structured dataset,
    so the parallel writers can ask it for pieces (a plain dataset would be
    written whole into every piece)."""

    def __init__(self, full, extractor):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1, outputType=full.GetClassName())
        self.full, self.extractor = full, extractor

    def RequestInformation(self, request, in_info, out_info):
        info = out_info.GetInformationObject(0)
        info.Set(vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT(), self.full.GetExtent(), 6)
        info.Set(vtk.vtkAlgorithm.CAN_PRODUCE_SUB_EXTENT(), 1)
        if self.full.IsA("vtkImageData"):
            info.Set(vtk.vtkDataObject.ORIGIN(), self.full.GetOrigin(), 3)
            info.Set(vtk.vtkDataObject.SPACING(), self.full.GetSpacing(), 3)
            d = self.full.GetDirectionMatrix()
            info.Set(vtk.vtkDataObject.DIRECTION(), [d.GetElement(i // 3, i % 3) for i in range(9)], 9)
        return 1

    def RequestData(self, request, in_info, out_info):
        ext = out_info.GetInformationObject(0).Get(vtk.vtkStreamingDemandDrivenPipeline.UPDATE_EXTENT())
        e = self.extractor()
        e.SetInputData(self.full)
        e.SetVOI(*ext)
        e.Update()
        self.GetOutputDataObject(0).ShallowCopy(e.GetOutput())
        return 1


def parallel_files():
    # .pvtu: two pieces, requested through the pipeline so VTK splits them.
    src, tri = tet_grid()
    calc = vtk.vtkArrayCalculator()
    calc.SetInputConnection(tri.GetOutputPort())
    calc.AddCoordinateScalarVariable("x", 0)
    calc.AddCoordinateScalarVariable("y", 1)
    calc.AddCoordinateScalarVariable("z", 2)
    calc.SetFunction("x + 10 * y + 100 * z")
    calc.SetResultArrayName("f")
    calc.SetResultArrayType(vtk.VTK_DOUBLE)
    os.makedirs(os.path.join(HERE, "pvtu"), exist_ok=True)
    w = vtk.vtkXMLPUnstructuredGridWriter()
    w.SetInputConnection(calc.GetOutputPort())
    w.SetFileName(os.path.join(HERE, "pvtu", "tets.pvtu"))
    w.SetNumberOfPieces(2)
    w.SetStartPiece(0)
    w.SetEndPiece(1)
    configure(w, "appended", True, "raw", 32)
    assert w.Write() == 1
    src2, whole = tet_grid()
    whole.Update()
    expected["pvtu/tets.pvtu"] = dict(pieces=2, cells=whole.GetOutput().GetNumberOfCells(),
                                      bounds=list(whole.GetOutput().GetBounds()))
    # .pvts .pvtr .pvti: the serial grids, cut into two pieces by the writer.
    for ext, cls, make, extractor in (
            ("pvts", vtk.vtkXMLPStructuredGridWriter, structured_grid, vtk.vtkExtractGrid),
            ("pvtr", vtk.vtkXMLPRectilinearGridWriter, rectilinear_grid, vtk.vtkExtractRectilinearGrid),
            ("pvti", vtk.vtkXMLPImageDataWriter, image_data, vtk.vtkExtractVOI)):
        ds = make()
        os.makedirs(os.path.join(HERE, ext), exist_ok=True)
        source = Streamed(ds, extractor)
        w = cls()
        w.SetInputConnection(source.GetOutputPort())
        w.SetFileName(os.path.join(HERE, ext, "grid." + ext))
        w.SetNumberOfPieces(2)
        w.SetStartPiece(0)
        w.SetEndPiece(1)
        configure(w, "binary", ext != "pvti", None, 32)
        assert w.Write() == 1
        record(ext + "/grid." + ext, ds, pieces=2)


def multiblock_files(flat):
    src, tri = tet_grid()
    tri.Update()
    tets = vtk.vtkUnstructuredGrid()
    tets.DeepCopy(tri.GetOutput())
    f = vtk.vtkDoubleArray()
    f.SetName("f")  # the one array the solid shares with the image
    for i in range(tets.GetNumberOfPoints()):
        x, y, z = tets.GetPoint(i)
        f.InsertNextValue(x + 10 * y + 100 * z)
    tets.GetPointData().AddArray(f)
    sphere = vtk.vtkSphereSource()
    sphere.Update()
    skin = vtk.vtkPolyData()
    skin.DeepCopy(sphere.GetOutput())
    img = image_data()
    inner = vtk.vtkMultiBlockDataSet()
    inner.SetNumberOfBlocks(2)
    inner.SetBlock(0, img)
    inner.GetMetaData(0).Set(vtk.vtkCompositeDataSet.NAME(), "image")
    inner.SetBlock(1, flat)
    inner.GetMetaData(1).Set(vtk.vtkCompositeDataSet.NAME(), "flat")
    mb = vtk.vtkMultiBlockDataSet()
    mb.SetNumberOfBlocks(3)
    mb.SetBlock(0, tets)
    mb.GetMetaData(0).Set(vtk.vtkCompositeDataSet.NAME(), "solid")
    mb.SetBlock(1, skin)
    mb.GetMetaData(1).Set(vtk.vtkCompositeDataSet.NAME(), "skin")
    mb.SetBlock(2, inner)
    mb.GetMetaData(2).Set(vtk.vtkCompositeDataSet.NAME(), "nested")
    if os.path.isdir(os.path.join(HERE, "blocks")):
        shutil.rmtree(os.path.join(HERE, "blocks"))
    w = vtk.vtkXMLMultiBlockDataWriter()
    w.SetInputData(mb)
    w.SetFileName(os.path.join(HERE, "blocks.vtm"))
    configure(w, "appended", True, "raw", 32)
    assert w.Write() == 1
    expected["blocks.vtm"] = dict(solid_points=tets.GetNumberOfPoints(), solid_cells=tets.GetNumberOfCells(),
                                  image_points=img.GetNumberOfPoints(), image_cells=img.GetNumberOfCells(),
                                  skipped=2)


def time_series():
    # Three time steps of one tet grid whose scalar is t * (x + 1); the .pvd
    # index is written by hand (VTK's Python has no .pvd writer).
    src, tri = tet_grid()
    tri.Update()
    os.makedirs(os.path.join(HERE, "series"), exist_ok=True)
    times = [0.0, 0.5, 2.0]
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             "  <Collection>"]
    for n, t in enumerate(times):
        g = vtk.vtkUnstructuredGrid()
        g.DeepCopy(tri.GetOutput())
        s = vtk.vtkDoubleArray()
        s.SetName("s")
        for i in range(g.GetNumberOfPoints()):
            s.InsertNextValue(t * (g.GetPoint(i)[0] + 1.0))
        g.GetPointData().AddArray(s)
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetInputData(g)
        w.SetFileName(os.path.join(HERE, "series", "step_%d.vtu" % n))
        configure(w, "binary", True, None, 32)
        assert w.Write() == 1
        lines.append('    <DataSet timestep="%g" group="" part="0" file="series/step_%d.vtu"/>' % (t, n))
    lines += ["  </Collection>", "</VTKFile>", ""]
    # Listed out of time order on purpose: the reader sorts the steps.
    body = lines[3:3 + len(times)]
    lines[3:3 + len(times)] = [body[2], body[0], body[1]]
    with open(os.path.join(HERE, "series.pvd"), "w") as f:
        f.write("\n".join(lines))
    expected["series.pvd"] = dict(times=times, points=tri.GetOutput().GetNumberOfPoints(),
                                  cells=tri.GetOutput().GetNumberOfCells())


def main():
    flat = serial_files()
    parallel_files()
    multiblock_files(flat)
    time_series()
    with open(os.path.join(HERE, "expected.json"), "w") as f:
        json.dump(expected, f, indent=1, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main()
