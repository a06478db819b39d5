// Legacy VTK attribute data: FIELD arrays and SCALARS/VECTORS (kept as
// point scalars), the other attributes skipped in step, and their
// attachment to the mesh (cell data moved to the points).
#include "mesh/LoaderSupport.hpp"
#include "mesh/VtkLegacyParser.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace ptvk::legacy_vtk {

void LegacyParser::add_field(std::string name, std::vector<double> values, std::size_t ncomp) {
    PendingField f;
    f.per_cell = section_ == Section::Cell;
    f.name = ncomp > 1 ? name + "_magnitude" : std::move(name);
    f.values = vtk::tuple_magnitudes(values, ncomp);
    fields_.push_back(std::move(f));
}

// FIELD name nArrays, then per array "name nComponents nTuples type" and
// its data. At dataset level (before POINT_DATA/CELL_DATA) the arrays are
// not per point and are skipped.
Result<void> LegacyParser::read_field(Section section) {
    (void)s_.token();  // field name
    PTVK_TRY(std::uint64_t narrays, read_count("the FIELD array count"));
    for (std::uint64_t a = 0; a < narrays; ++a) {
        auto aname = s_.token();
        if (aname.empty()) return s_.error("unexpected end of file, expected FIELD array " + std::to_string(a));
        if (iequals(aname, "NULL_ARRAY")) continue;  // vtkDataWriter's placeholder for a null array
        if (iequals(aname, "METADATA")) {
            skip_metadata();
            --a;
            continue;
        }
        std::string name = decode_array_name(aname);
        PTVK_TRY(std::uint64_t ncomp, read_count("the FIELD array component count", 1u << 20));
        if (ncomp == 0) return s_.error("FIELD array '" + name + "' has 0 components");
        PTVK_TRY(std::uint64_t ntuples, read_count("the FIELD array tuple count",
                                                   std::numeric_limits<std::int64_t>::max() / (1u << 20)));
        PTVK_TRY(LegacyType t, read_type());
        const std::string what = "FIELD array '" + name + "'";
        const bool keep = section != Section::None && ntuples == section_count() && !t.string;
        if (keep) {
            PTVK_TRY(std::vector<double> v, read_doubles(ntuples * ncomp, t, what));
            add_field(std::move(name), std::move(v), ncomp);
            grid_backed_ = true;
        } else {
            PTVK_CHECK_OK(skip_values(ntuples * ncomp, t, what));
        }
    }
    return success();
}

Result<void> LegacyParser::read_attribute(std::string_view kw) {
    if (section_ == Section::None)
        return s_.error(quote_token(kw) + " must follow POINT_DATA or CELL_DATA");
    const std::uint64_t n = section_count();
    auto name_tok = s_.token();
    if (name_tok.empty())
        return s_.error("unexpected end of file, expected the name of the " + std::string(kw) + " array");
    std::string name = decode_array_name(name_tok);
    const std::string what = std::string(kw) + " '" + name + "'";
    if (iequals(kw, "SCALARS")) {
        PTVK_TRY(LegacyType t, read_type());
        std::uint64_t ncomp = 1;
        if (s_.more_on_line()) {
            PTVK_TRY(std::uint64_t c, read_count("the SCALARS component count", 4));
            ncomp = c;
        }
        if (ncomp == 0) return s_.error(what + " has 0 components");
        auto lt = s_.token();
        if (!iequals(lt, "LOOKUP_TABLE"))
            return s_.error("expected 'LOOKUP_TABLE' after " + what + ", got " + quote_token(lt));
        if (s_.token().empty()) return s_.error("unexpected end of file, expected the lookup table name");
        if (t.string) return s_.error(what + " has a string type");
        PTVK_TRY(std::vector<double> v, read_doubles(n * ncomp, t, what));
        add_field(std::move(name), std::move(v), ncomp);
        grid_backed_ = true;
        return success();
    }
    if (iequals(kw, "VECTORS")) {
        PTVK_TRY(LegacyType t, read_type());
        PTVK_TRY(std::vector<double> v, read_doubles(n * 3, t, what));
        add_field(std::move(name), std::move(v), 3);
        grid_backed_ = true;
        return success();
    }
    // The rest is not a scalar: skip it, keeping the reader aligned.
    std::uint64_t per = 1;
    LegacyType t{ValueType::Float32};
    if (iequals(kw, "COLOR_SCALARS")) {
        PTVK_TRY(std::uint64_t c, read_count("the COLOR_SCALARS component count", 4));
        per = c;
        if (binary_) t = LegacyType{ValueType::UInt8};  // binary colours are unsigned char
    } else if (iequals(kw, "LOOKUP_TABLE")) {
        // A lookup table's own size, 4 RGBA values per entry.
        PTVK_TRY(std::uint64_t size, read_count("the LOOKUP_TABLE size"));
        if (binary_) t = LegacyType{ValueType::UInt8};
        PTVK_CHECK_OK(skip_values(size * 4, t, what));
        return success();
    } else if (iequals(kw, "NORMALS")) {
        per = 3;
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    } else if (iequals(kw, "TEXTURE_COORDINATES")) {
        PTVK_TRY(std::uint64_t d, read_count("the TEXTURE_COORDINATES dimension", 3));
        per = d;
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    } else if (iequals(kw, "TENSORS") || iequals(kw, "TENSORS6")) {
        per = iequals(kw, "TENSORS") ? 9 : 6;
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    } else {  // GLOBAL_IDS, PEDIGREE_IDS, EDGE_FLAGS
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    }
    PTVK_CHECK_OK(skip_values(n * per, t, what));
    grid_backed_ = true;
    return success();
}

Result<void> LegacyParser::attach_fields(TetMesh& mesh, const std::vector<std::uint64_t>& cell_first_tet,
                                         const DerivedPoints* derived) {
    vtk::ScalarNamer namer;
    for (auto& f : fields_) {
        if (f.per_cell) {
            auto per_tet = vtk::cell_values_to_tets(f.values, cell_first_tet, mesh.tets.size());
            std::vector<double> at_points = cell_to_point(mesh, per_tet);
            mesh.scalars.push_back({namer.unique(f.name), std::move(at_points)});
        } else {
            if (derived) derived->extend(f.values);
            mesh.scalars.push_back({namer.unique(f.name), std::move(f.values)});
        }
    }
    return finish_loaded_mesh(mesh, s_.name(), opts_);
}

}  // namespace ptvk::legacy_vtk
