// _core.Mesh: a TetMesh loaded from any file ptvk reads, built from numpy
// arrays, or from cells in VTK's layout (pyvista, meshio); with the loaders'
// validation and messages.
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "Errors.hpp"
#include "mesh/CellMesh.hpp"
#include "mesh/MeshLoader.hpp"
#include "scene/SceneNames.hpp"

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <tuple>

namespace ptvk::py {

namespace {

using Points = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Ids = nb::ndarray<const std::int64_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Tets = nb::ndarray<const std::int64_t, nb::shape<-1, 4>, nb::c_contig, nb::device::cpu>;
using Values = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using Column = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
// (name, (n, components) values, per_cell)
using ArrayIn = std::tuple<std::string, Values, bool>;

std::vector<glm::dvec3> positions_from(const Points& p) {
    std::vector<glm::dvec3> out(p.shape(0));
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {p(i, 0), p(i, 1), p(i, 2)};
    return out;
}

// An option spelled as in scene files (engine/scene/SceneNames.hpp).
template <class E>
E option_from(const char* option, const std::string& name) {
    if (const std::optional<E> v = from_name<E>(name)) return *v;
    throw nb::value_error((std::string(option) + " must be one of " + name_list<E>() + ", got '" + name + "'").c_str());
}

HigherOrder higher_order_from(const std::string& h) { return option_from<HigherOrder>("higher_order", h); }

MeshLoadOptions load_options(const std::string& scalar, const std::string& split, const std::string& higher_order) {
    MeshLoadOptions o;
    o.scalar = scalar;
    o.split = option_from<HexSplit>("split", split);
    o.higher_order = higher_order_from(higher_order);
    return o;
}

Mesh load(const std::filesystem::path& path, const std::string& scalar, const std::string& split, const std::string& higher_order) {
    const MeshLoadOptions o = load_options(scalar, split, higher_order);
    Result<TetMesh> r = Error{""};
    {
        nb::gil_scoped_release unlocked;
        r = load_mesh_file(path, o);
    }
    return Mesh{std::make_shared<TetMesh>(unwrap(std::move(r), Failure::Input))};
}

// Tets as int64 (the Python layer converts any integer dtype): a negative
// id or one past 2^32 - 1 is named here; ids past the vertex count by
// TetMesh::validate, as the loaders name them.
Mesh from_arrays(const Points& points, const Tets& tets, const std::vector<std::pair<std::string, Column>>& scalars,
                 const std::string& active, const std::string& name) {
    TetMesh m;
    m.positions = positions_from(points);
    m.tets.resize(tets.shape(0));
    for (std::size_t t = 0; t < m.tets.size(); ++t)
        for (std::size_t k = 0; k < 4; ++k) {
            const std::int64_t v = tets(t, k);
            if (v < 0 || v > 0xffffffffll)
                throw nb::value_error((name + ": tet " + std::to_string(t) + " references vertex " + std::to_string(v) +
                                       ", which is not a vertex index (0 to 2^32 - 1)")
                                          .c_str());
            m.tets[t][k] = static_cast<std::uint32_t>(v);
        }
    for (const auto& [field, values] : scalars)
        m.add_scalar(field, std::vector<double>(values.data(), values.data() + values.shape(0)));
    if (!active.empty())
        if (auto r = m.select_scalar(active); !r) raise(Error::in_file(name, r.error().message), Failure::Input);
    unwrap(m.validate(name), Failure::Input);
    return Mesh{std::make_shared<TetMesh>(std::move(m))};
}

Mesh from_vtk_cells(const Points& points, const Ids& offsets, const Ids& connectivity, const Ids& types,
                    const std::vector<ArrayIn>& arrays, const std::string& scalar, const std::string& higher_order,
                    const std::string& name) {
    VtkCellInput in;
    in.positions = positions_from(points);
    in.offsets.resize(offsets.shape(0));
    for (std::size_t i = 0; i < in.offsets.size(); ++i) {
        if (offsets(i) < 0) throw nb::value_error((name + ": offsets[" + std::to_string(i) + "] is negative").c_str());
        in.offsets[i] = static_cast<std::uint64_t>(offsets(i));
    }
    in.connectivity.assign(connectivity.data(), connectivity.data() + connectivity.shape(0));
    in.types.assign(types.data(), types.data() + types.shape(0));
    for (const auto& [field, values, per_cell] : arrays)
        in.arrays.push_back({field, std::vector<double>(values.data(), values.data() + values.size()), values.shape(1), per_cell});
    MeshLoadOptions o;
    o.scalar = scalar;
    o.higher_order = higher_order_from(higher_order);
    Result<TetMesh> r = Error{""};
    {
        nb::gil_scoped_release unlocked;
        r = mesh_from_vtk_cells(name, std::move(in), o);
    }
    return Mesh{std::make_shared<TetMesh>(unwrap(std::move(r), Failure::Input))};
}

nb::ndarray<nb::numpy, double> points(const Mesh& m) {
    std::vector<double> v(m.mesh->positions.size() * 3);
    for (std::size_t i = 0; i < m.mesh->positions.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + k] = m.mesh->positions[i][k];
    return to_numpy(std::move(v), {m.mesh->positions.size(), 3});
}

nb::ndarray<nb::numpy, std::uint32_t> tets(const Mesh& m) {
    std::vector<std::uint32_t> v(m.mesh->tets.size() * 4);
    for (std::size_t t = 0; t < m.mesh->tets.size(); ++t)
        for (int k = 0; k < 4; ++k) v[4 * t + k] = m.mesh->tets[t][k];
    return to_numpy(std::move(v), {m.mesh->tets.size(), 4});
}

nb::ndarray<nb::numpy, double> scalar(const Mesh& m, const std::string& field) {
    for (const auto& f : m.mesh->scalars)
        if (f.name == field) return to_numpy(std::vector<double>(f.values), {f.values.size()});
    TetMesh names;  // the names only, for select_scalar's message listing them
    for (const auto& f : m.mesh->scalars) names.scalars.push_back({f.name, {}});
    raise(names.select_scalar(field).error(), Failure::Input);
}

}  // namespace

void bind_mesh(nb::module_& m) {
    nb::class_<Mesh>(m, "Mesh")
        .def_static("load", &load, nb::arg("path"), nb::arg("scalar") = "", nb::arg("split") = "five",
                    nb::arg("higher_order") = "corners")
        .def_static("from_arrays", &from_arrays, nb::arg("points"), nb::arg("tets"), nb::arg("scalars"),
                    nb::arg("active"), nb::arg("name"))
        .def_static("from_vtk_cells", &from_vtk_cells, nb::arg("points"), nb::arg("offsets"), nb::arg("connectivity"),
                    nb::arg("types"), nb::arg("arrays"), nb::arg("scalar"), nb::arg("higher_order"), nb::arg("name"))
        // New arrays each time, owned by their capsule (not views into the mesh).
        .def_prop_ro("points", &points, nb::rv_policy::automatic)
        .def_prop_ro("tets", &tets, nb::rv_policy::automatic)
        .def("scalar", &scalar, nb::arg("name"))
        .def_prop_ro("scalar_names",
                     [](const Mesh& x) {
                         std::vector<std::string> names;
                         for (const auto& f : x.mesh->scalars) names.push_back(f.name);
                         return names;
                     })
        .def_prop_ro("active_scalar",
                     [](const Mesh& x) { return x.mesh->scalars.empty() ? std::string() : x.mesh->scalars[x.mesh->active_scalar].name; })
        .def("select_scalar",
             [](Mesh& x, const std::string& field) {
                 // Copy on write: a renderer made from this mesh keeps its own.
                 auto copy = std::make_shared<TetMesh>(*x.mesh);
                 unwrap(copy->select_scalar(field), Failure::Input);
                 x.mesh = std::move(copy);
             },
             nb::arg("name"))
        .def_prop_ro("vertex_count", [](const Mesh& x) { return x.mesh->vertex_count(); })
        .def_prop_ro("tet_count", [](const Mesh& x) { return x.mesh->tet_count(); })
        .def_prop_ro("scalar_range", [](const Mesh& x) { return std::make_pair(x.mesh->scalar_range()[0], x.mesh->scalar_range()[1]); })
        .def_prop_ro("bounds",
                     [](const Mesh& x) {
                         const Bounds b = x.mesh->bounds();
                         return std::make_pair(std::vector<double>{b.min.x, b.min.y, b.min.z},
                                               std::vector<double>{b.max.x, b.max.y, b.max.z});
                     })
        .def_prop_ro("degenerate_tets", [](const Mesh& x) { return find_degenerate_tets(*x.mesh).total(); });
}

}  // namespace ptvk::py
