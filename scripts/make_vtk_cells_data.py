#!/usr/bin/env python3
"""Writes tests/data/vtk/written_by_vtk/*: small files written by VTK itself
(python3-vtk9, Debian's VTK 9.1; run with /usr/bin/python3) for the legacy
grid, higher-order and polyhedron tests. The files are committed; rerun this
only to regenerate them.

  structured_grid_{ascii,binary}.vtk   3x4x2 curvilinear grid, point array "Nodal Stress" (a space)
  rectilinear_grid_binary.vtk          3x2x2 grid with uneven axes, point array "rho"
  quadratic_hex.vtk                    one 20-node hexahedron (type 25), point array q = x^2 + y z
  polyhedron_{ascii,binary}.vtk, .vtu  a unit-cube polyhedron (type 42) and a tet
  lagrange_order2.vtk                  an order-2 Lagrange hexahedron (72) on the unit cube and an
                                       order-2 Lagrange wedge (73) beside it, points where VTK's own
                                       parametric coordinates put them, point array q = x^2 + y z
  quadratic_cells_vtk.vtk              one each of VTK 24, 25, 26, 27, 29, 32, 33 side by side, nodes at
                                       VTK's parametric coordinates (x offset 2 per cell; the pyramid's
                                       collapsed-cube coordinates mapped to its straight-sided shape),
                                       q = x^2 + y z
"""
import os
import sys

import vtkmodules.all as vtk

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "vtk", "written_by_vtk")


def legacy(data, name, binary):
    w = vtk.vtkDataSetWriter()
    w.SetInputData(data)
    w.SetFileName(os.path.join(OUT, name))
    if binary:
        w.SetFileTypeToBinary()
    else:
        w.SetFileTypeToASCII()
    w.Write()


def point_array(data, name, values):
    a = vtk.vtkDoubleArray()
    a.SetName(name)
    for v in values:
        a.InsertNextValue(v)
    data.GetPointData().AddArray(a)


def structured_grid():
    g = vtk.vtkStructuredGrid()
    g.SetDimensions(3, 4, 2)
    pts = vtk.vtkPoints()
    for k in range(2):
        for j in range(4):
            for i in range(3):
                pts.InsertNextPoint(i + 0.1 * j, j, k + 0.25 * i)
    g.SetPoints(pts)
    point_array(g, "Nodal Stress", [float(n) for n in range(24)])
    legacy(g, "structured_grid_ascii.vtk", False)
    legacy(g, "structured_grid_binary.vtk", True)


def rectilinear_grid():
    g = vtk.vtkRectilinearGrid()
    g.SetDimensions(3, 2, 2)
    for axis, vals in enumerate(([0.0, 1.0, 3.0], [0.0, 2.0], [-1.0, 1.0])):
        a = vtk.vtkDoubleArray()
        for v in vals:
            a.InsertNextValue(v)
        [g.SetXCoordinates, g.SetYCoordinates, g.SetZCoordinates][axis](a)
    point_array(g, "rho", [float(n) for n in range(12)])
    legacy(g, "rectilinear_grid_binary.vtk", True)


def quadratic_hex():
    c = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    edges = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
    nodes = c + [tuple((c[a][d] + c[b][d]) / 2 for d in range(3)) for a, b in edges]
    g = vtk.vtkUnstructuredGrid()
    pts = vtk.vtkPoints()
    for p in nodes:
        pts.InsertNextPoint(*p)
    g.SetPoints(pts)
    cell = vtk.vtkQuadraticHexahedron()
    for i in range(20):
        cell.GetPointIds().SetId(i, i)
    g.InsertNextCell(cell.GetCellType(), cell.GetPointIds())
    point_array(g, "q", [x * x + y * z for x, y, z in nodes])
    legacy(g, "quadratic_hex.vtk", False)


def polyhedron():
    c = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1), (2, 0, 0)]
    g = vtk.vtkUnstructuredGrid()
    pts = vtk.vtkPoints()
    for p in c:
        pts.InsertNextPoint(*p)
    g.SetPoints(pts)
    faces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    ids = vtk.vtkIdList()
    ids.InsertNextId(len(faces))
    for f in faces:
        ids.InsertNextId(len(f))
        for v in f:
            ids.InsertNextId(v)
    g.InsertNextCell(vtk.VTK_POLYHEDRON, ids)
    tet = vtk.vtkIdList()
    for v in (1, 8, 2, 5):
        tet.InsertNextId(v)
    g.InsertNextCell(vtk.VTK_TETRA, tet)
    point_array(g, "h", [p[2] for p in c])
    legacy(g, "polyhedron_ascii.vtk", False)
    legacy(g, "polyhedron_binary.vtk", True)
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(g)
    w.SetDataModeToAscii()
    w.SetFileName(os.path.join(OUT, "polyhedron.vtu"))
    w.Write()


def lagrange_order2():
    g = vtk.vtkUnstructuredGrid()
    pts = vtk.vtkPoints()
    values = []
    for cls, n, offset in ((vtk.vtkLagrangeHexahedron, 27, 0.0), (vtk.vtkLagrangeWedge, 18, 1.0)):
        c = cls()
        c.GetPointIds().SetNumberOfIds(n)
        c.GetPoints().SetNumberOfPoints(n)
        for i in range(n):
            c.GetPointIds().SetId(i, i)
        if cls is vtk.vtkLagrangeWedge:
            c.SetOrder(2, 2, 2, n)
        else:
            c.SetOrder(2, 2, 2)
        c.Initialize()
        pc = c.GetParametricCoords()
        ids = vtk.vtkIdList()
        for i in range(n):
            x, y, z = pc[3 * i] + offset, pc[3 * i + 1], pc[3 * i + 2]
            ids.InsertNextId(pts.InsertNextPoint(x, y, z))
            values.append(x * x + y * z)
        g.SetPoints(pts)
        g.InsertNextCell(c.GetCellType(), ids)
    point_array(g, "q", values)
    legacy(g, "lagrange_order2.vtk", False)


def quadratic_cells():
    g = vtk.vtkUnstructuredGrid()
    pts = vtk.vtkPoints()
    values = []
    classes = (vtk.vtkQuadraticTetra, vtk.vtkQuadraticHexahedron, vtk.vtkQuadraticWedge, vtk.vtkQuadraticPyramid,
               vtk.vtkTriQuadraticHexahedron, vtk.vtkBiQuadraticQuadraticWedge, vtk.vtkBiQuadraticQuadraticHexahedron)
    for k, cls in enumerate(classes):
        c = cls()
        pc = c.GetParametricCoords()
        ids = vtk.vtkIdList()
        for i in range(c.GetNumberOfPoints()):
            r, t, u = pc[3 * i], pc[3 * i + 1], pc[3 * i + 2]
            if cls is vtk.vtkQuadraticPyramid:
                # The pyramid's parametric space is a collapsed cube: the
                # point at (r, s, t) lies at (r (1 - t), s (1 - t), t).
                r, t = r * (1 - u), t * (1 - u)
            x, y, z = r + 2.0 * k, t, u
            ids.InsertNextId(pts.InsertNextPoint(x, y, z))
            values.append(x * x + y * z)
        g.SetPoints(pts)
        g.InsertNextCell(c.GetCellType(), ids)
    point_array(g, "q", values)
    legacy(g, "quadratic_cells_vtk.vtk", False)


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    structured_grid()
    rectilinear_grid()
    quadratic_hex()
    polyhedron()
    lagrange_order2()
    quadratic_cells()
    print("wrote", sorted(os.listdir(OUT)), file=sys.stderr)
