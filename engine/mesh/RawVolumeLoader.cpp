// Raw volumes: a headerless (or fixed-header) array of voxels, x fastest,
// then y, then z, as written by most volume tools (the volvis.org and Open
// SciVis collections distribute them this way). Nothing in the file says
// what it holds, so everything comes from the options:
//   opts.raw_dims          nx ny nz (each >= 1)
//   opts.raw_type          uint8 int8 uint16 int16 uint32 int32 float32 float64,
//                          always LITTLE-endian (the convention of those collections)
//   opts.raw_header_bytes  bytes skipped before the first voxel
//   opts.spacing           voxel spacing (finite, > 0)
// The size must match exactly: header + nx*ny*nz*sizeof(type), so a wrong
// dims/type guess fails loudly instead of producing a sheared volume.
// Voxels become points of a structured grid (split by opts.split); the point
// scalar is named "value".
#include "mesh/MeshLoader.hpp"
#include "mesh/ValueType.hpp"

#include <cmath>
#include <limits>

namespace ptvk {
namespace {

constexpr ValueTypeName kTypes[] = {{"uint8", ValueType::UInt8},     {"int8", ValueType::Int8},
                                {"uint16", ValueType::UInt16},   {"int16", ValueType::Int16},
                                {"uint32", ValueType::UInt32},   {"int32", ValueType::Int32},
                                {"float32", ValueType::Float32}, {"float64", ValueType::Float64}};

}  // namespace

Result<TetMesh> parse_raw_volume(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    const ValueTypeName* type = find_value_type(kTypes, opts.raw_type, false);
    if (!type)
        return Error::in_file(name, "unknown raw voxel type '" + opts.raw_type + "' (expected one of " +
                                        value_type_names(kTypes) + ")");
    const auto& d = opts.raw_dims;
    if (d[0] == 0 || d[1] == 0 || d[2] == 0)
        return Error::in_file(name, "raw volume dimensions " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                                        std::to_string(d[2]) + " must all be at least 1 (set raw_dims)");
    for (int c = 0; c < 3; ++c) {
        const double s = opts.spacing[static_cast<std::size_t>(c)];
        if (!std::isfinite(s) || s <= 0.0)
            return Error::in_file(name, "spacing " + std::to_string(s) + " along axis " + std::to_string(c) +
                                            " must be finite and positive");
    }
    // 32-bit dims: the product fits in 96 bits, so check it step by step.
    const std::uint64_t count_xy = std::uint64_t(d[0]) * d[1];
    if (d[2] > std::numeric_limits<std::uint32_t>::max() / count_xy)
        return Error::in_file(name, "raw volume of " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                                        std::to_string(d[2]) + " voxels has more points than 32-bit tet indices can address");
    const std::uint64_t count = count_xy * d[2];
    const std::uint64_t size_of_voxel = value_size(type->type);
    const std::uint64_t size = data.size();
    const std::uint64_t need = count * size_of_voxel;  // < 2^35
    const std::uint64_t header = opts.raw_header_bytes;
    if (header > size || need != size - header) {
        std::string expected =
            header > std::numeric_limits<std::uint64_t>::max() - need ? "more than 2^64" : std::to_string(header + need);
        return Error::at_byte(name, std::min(size, header),
                              "size mismatch: expected " + expected + " bytes (" + std::to_string(header) +
                                  " header + " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                                  std::to_string(d[2]) + " " + type->name + " voxels of " + std::to_string(size_of_voxel) +
                                  " bytes), the file has " + std::to_string(size) + " bytes");
    }
    std::vector<double> values(static_cast<std::size_t>(count));
    decode_doubles(data.data() + header, values.size(), type->type, std::endian::little, values.data());
    for (std::uint64_t i = 0; i < count; ++i) {
        const double v = values[static_cast<std::size_t>(i)];
        if (!std::isfinite(v)) {
            const std::uint64_t x = i % d[0], y = (i / d[0]) % d[1], z = i / count_xy;
            return Error::at_byte(name, header + i * size_of_voxel,
                                  "voxel " + std::to_string(i) + " (x " + std::to_string(x) + ", y " + std::to_string(y) +
                                      ", z " + std::to_string(z) + ") is " + (std::isnan(v) ? "NaN" : "infinite"));
        }
    }
    TetMesh mesh = volume_to_tets(d, opts.spacing, std::move(values), opts.split, "value");
    if (!opts.scalar.empty())
        if (auto r = mesh.select_scalar(opts.scalar); !r) return Error(r.error()).prepend(name);
    PTVK_CHECK_OK(mesh.validate(name));
    return mesh;
}

}  // namespace ptvk
