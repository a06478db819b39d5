// Writes small Exodus II files in memory through the netCDF C API, at test
// time, so that no binary file is committed. The layout is the one
// engine/mesh/ExodusLoader.cpp documents (SAND92-2137, Appendix A); the
// fields marked "breakage" write files that are wrong in one way.
#pragma once

#include <gtest/gtest.h>
#include <netcdf.h>
#include <netcdf_mem.h>

#include <glm/vec3.hpp>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace ptvk::test {

struct ExoBlock {
    std::string type;                // elem_type attribute, e.g. "HEX8"
    std::size_t nodes_per_element = 0;
    std::vector<long long> connect;  // 1-based node numbers, element after element
    long long id = 0;
    bool omit_connect = false;       // breakage: the dimensions but no connectN
    bool omit_type = false;          // breakage: connectN without elem_type
};

struct ExoNodalVar {
    std::string name;
    std::vector<std::vector<double>> steps;  // [time step][node]
};

struct ExoElemVar {
    std::string name;
    // [block][time step][element]; an empty entry: not stored for that block.
    std::vector<std::vector<std::vector<double>>> blocks;
};

struct ExoSpec {
    int num_dim = 3;
    std::vector<glm::dvec3> nodes;
    std::vector<ExoBlock> blocks;
    std::vector<double> times;
    std::vector<ExoNodalVar> nodal;
    std::vector<ExoElemVar> element;
    bool combined_coord = false;  // the old single "coord" [num_dim][num_nodes]
    bool combined_nodal = false;  // the old single "vals_nod_var" [time][var][node]
    int format = NC_64BIT_OFFSET;  // or NC_NETCDF4, NC_CLASSIC_MODEL
    std::optional<std::size_t> num_elem;         // breakage: a num_elem that disagrees with the blocks
    std::optional<std::size_t> nodal_var_length;  // breakage: vals_nod_varN over another length
};

namespace exo_detail {

inline void ok(int status, const char* what) {
    if (status != NC_NOERR) ADD_FAILURE() << "netCDF " << what << ": " << nc_strerror(status);
}

inline int dim(int nc, const std::string& name, std::size_t len) {
    int id = -1;
    ok(nc_def_dim(nc, name.c_str(), len, &id), name.c_str());
    return id;
}

inline int var(int nc, const std::string& name, nc_type type, std::vector<int> dims) {
    int id = -1;
    ok(nc_def_var(nc, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &id), name.c_str());
    return id;
}

// Names padded to len_name (33, as the Exodus library writes them).
inline std::string padded(const std::vector<std::string>& names, std::size_t len) {
    std::string s(names.size() * len, '\0');
    for (std::size_t i = 0; i < names.size(); ++i) s.replace(i * len, names[i].size(), names[i]);
    return s;
}

}  // namespace exo_detail

// The bytes of the Exodus file `spec` describes.
inline std::string write_exodus(const ExoSpec& spec) {
    using namespace exo_detail;
    int nc = -1;
    // Initial size 0: the memory grows to exactly the file, so its size is the file's.
    ok(nc_create_mem("test.exo", spec.format, 0, &nc), "create");
    const std::size_t nn = spec.nodes.size(), nt = spec.times.size(), len_name = 33;
    std::size_t total = 0;
    for (const auto& b : spec.blocks) total += b.nodes_per_element ? b.connect.size() / b.nodes_per_element : 0;
    const int d_len = dim(nc, "len_name", len_name), d_dim = dim(nc, "num_dim", spec.num_dim);
    const int d_nodes = dim(nc, "num_nodes", nn);
    dim(nc, "num_elem", spec.num_elem.value_or(total));
    const int d_blk = dim(nc, "num_el_blk", spec.blocks.size());
    const int d_time = dim(nc, "time_step", NC_UNLIMITED);

    const int v_time = var(nc, "time_whole", NC_DOUBLE, {d_time});
    const int v_ids = var(nc, "eb_prop1", NC_INT, {d_blk});
    ok(nc_put_att_text(nc, v_ids, "name", 2, "ID"), "eb_prop1 name");
    std::vector<int> v_coord;
    if (spec.combined_coord) {
        v_coord.push_back(var(nc, "coord", NC_DOUBLE, {d_dim, d_nodes}));
    } else {
        for (int a = 0; a < spec.num_dim; ++a)
            v_coord.push_back(var(nc, std::string("coord") + "xyz"[a], NC_DOUBLE, {d_nodes}));
    }
    std::vector<int> v_conn(spec.blocks.size(), -1), d_in_blk(spec.blocks.size(), -1);
    for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
        const auto& blk = spec.blocks[b];
        const std::string n = std::to_string(b + 1);
        if (blk.connect.empty()) continue;
        d_in_blk[b] = dim(nc, "num_el_in_blk" + n, blk.connect.size() / blk.nodes_per_element);
        const int d_npe = dim(nc, "num_nod_per_el" + n, blk.nodes_per_element);
        if (blk.omit_connect) continue;
        v_conn[b] = var(nc, "connect" + n, NC_INT, {d_in_blk[b], d_npe});
        if (!blk.omit_type)
            ok(nc_put_att_text(nc, v_conn[b], "elem_type", blk.type.size(), blk.type.c_str()), "elem_type");
    }
    std::vector<int> v_nod;
    if (!spec.nodal.empty()) {
        const int d_nv = dim(nc, "num_nod_var", spec.nodal.size());
        var(nc, "name_nod_var", NC_CHAR, {d_nv, d_len});
        const int d_vals = spec.nodal_var_length ? dim(nc, "wrong_length", *spec.nodal_var_length) : d_nodes;
        if (spec.combined_nodal) {
            v_nod.push_back(var(nc, "vals_nod_var", NC_DOUBLE, {d_time, d_nv, d_vals}));
        } else {
            for (std::size_t v = 0; v < spec.nodal.size(); ++v)
                v_nod.push_back(var(nc, "vals_nod_var" + std::to_string(v + 1), NC_DOUBLE, {d_time, d_vals}));
        }
    }
    std::vector<std::vector<int>> v_elem(spec.element.size(), std::vector<int>(spec.blocks.size(), -1));
    std::vector<int> table;
    if (!spec.element.empty()) {
        const int d_ev = dim(nc, "num_elem_var", spec.element.size());
        var(nc, "name_elem_var", NC_CHAR, {d_ev, d_len});
        var(nc, "elem_var_tab", NC_INT, {d_blk, d_ev});
        for (std::size_t b = 0; b < spec.blocks.size(); ++b)
            for (std::size_t v = 0; v < spec.element.size(); ++v) {
                const bool stored = b < spec.element[v].blocks.size() && !spec.element[v].blocks[b].empty();
                table.push_back(stored ? 1 : 0);
                if (stored)
                    v_elem[v][b] = var(nc, "vals_elem_var" + std::to_string(v + 1) + "eb" + std::to_string(b + 1),
                                       NC_DOUBLE, {d_time, d_in_blk[b]});
            }
    }
    ok(nc_enddef(nc), "enddef");

    for (std::size_t a = 0; a < static_cast<std::size_t>(spec.num_dim); ++a) {
        std::vector<double> c(nn);
        for (std::size_t i = 0; i < nn; ++i) c[i] = spec.nodes[i][static_cast<int>(a)];
        if (spec.combined_coord) {
            const std::size_t start[2] = {a, 0}, count[2] = {1, nn};
            ok(nc_put_vara_double(nc, v_coord[0], start, count, c.data()), "coord");
        } else {
            ok(nc_put_var_double(nc, v_coord[a], c.data()), "coordN");
        }
    }
    std::vector<int> ids;
    for (std::size_t b = 0; b < spec.blocks.size(); ++b) ids.push_back(spec.blocks[b].id ? int(spec.blocks[b].id) : int(b + 1) * 10);
    if (!ids.empty()) ok(nc_put_var_int(nc, v_ids, ids.data()), "eb_prop1");
    for (std::size_t b = 0; b < spec.blocks.size(); ++b)
        if (v_conn[b] >= 0) ok(nc_put_var_longlong(nc, v_conn[b], spec.blocks[b].connect.data()), "connect");
    for (std::size_t s = 0; s < nt; ++s) {
        const std::size_t st = s, one = 1;
        ok(nc_put_vara_double(nc, v_time, &st, &one, &spec.times[s]), "time_whole");
        for (std::size_t v = 0; v < spec.nodal.size(); ++v) {
            auto vals = spec.nodal[v].steps[s];
            vals.resize(spec.nodal_var_length.value_or(vals.size()));
            if (spec.combined_nodal) {
                const std::size_t start[3] = {s, v, 0}, count[3] = {1, 1, vals.size()};
                ok(nc_put_vara_double(nc, v_nod[0], start, count, vals.data()), "vals_nod_var");
            } else {
                const std::size_t start[2] = {s, 0}, count[2] = {1, vals.size()};
                ok(nc_put_vara_double(nc, v_nod[v], start, count, vals.data()), "vals_nod_varN");
            }
        }
        for (std::size_t v = 0; v < spec.element.size(); ++v)
            for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
                if (v_elem[v][b] < 0) continue;
                const auto& vals = spec.element[v].blocks[b][s];
                const std::size_t start[2] = {s, 0}, count[2] = {1, vals.size()};
                ok(nc_put_vara_double(nc, v_elem[v][b], start, count, vals.data()), "vals_elem_var");
            }
    }
    auto put_names = [&](const char* name, const std::vector<std::string>& names) {
        int id = -1;
        if (nc_inq_varid(nc, name, &id) == NC_NOERR) ok(nc_put_var_text(nc, id, padded(names, len_name).data()), name);
    };
    std::vector<std::string> names;
    for (const auto& v : spec.nodal) names.push_back(v.name);
    put_names("name_nod_var", names);
    names.clear();
    for (const auto& v : spec.element) names.push_back(v.name);
    put_names("name_elem_var", names);
    int tab = -1;
    if (!table.empty() && nc_inq_varid(nc, "elem_var_tab", &tab) == NC_NOERR)
        ok(nc_put_var_int(nc, tab, table.data()), "elem_var_tab");

    NC_memio mem{};
    ok(nc_close_memio(nc, &mem), "close");
    std::string bytes(static_cast<const char*>(mem.memory), mem.size);
    std::free(mem.memory);
    return bytes;
}

}  // namespace ptvk::test
