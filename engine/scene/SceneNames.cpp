#include "scene/SceneNames.hpp"

#include <array>

namespace ptvk {

namespace {

// A table lists each value once, in enum order from 0, so that `last` (the
// enum's last value) bounds it: a value added to the enum without a name
// fails to compile here.
template <class E, std::size_t N>
constexpr bool covers(const std::array<EnumName<E>, N>& table, E last) {
    for (std::size_t i = 0; i < N; ++i)
        if (static_cast<std::size_t>(table[i].value) != i) return false;
    return static_cast<std::size_t>(last) + 1 == N;
}

constexpr std::array<EnumName<Colouring>, 2> k_colouring{{
    {Colouring::Average, "average"},
    {Colouring::Preintegrated, "preintegrated"},
}};
constexpr std::array<EnumName<FramebufferFormat>, 2> k_framebuffer{{
    {FramebufferFormat::Rgba32f, "rgba32f"},
    {FramebufferFormat::Rgba16f, "rgba16f"},
}};
constexpr std::array<EnumName<DrawPath>, 3> k_draw{{
    {DrawPath::Silhouette, "silhouette"},
    {DrawPath::Indexed, "indexed"},
    {DrawPath::Pull, "pull"},
}};
constexpr std::array<EnumName<Projection>, 2> k_projection{{
    {Projection::Perspective, "perspective"},
    {Projection::Orthographic, "orthographic"},
}};
constexpr std::array<EnumName<HigherOrder>, 2> k_higher_order{{
    {HigherOrder::Corners, "corners"},
    {HigherOrder::Subdivide, "subdivide"},
}};
constexpr std::array<EnumName<MeshLoadOptions::NonFinite>, 2> k_non_finite{{
    {MeshLoadOptions::NonFinite::Error, "error"},
    {MeshLoadOptions::NonFinite::Drop, "drop"},
}};
constexpr std::array<EnumName<HexSplit>, 2> k_split{{
    {HexSplit::Five, "five"},
    {HexSplit::Six, "six"},
}};
constexpr std::array<EnumName<GeneratorField>, 5> k_field{{
    {GeneratorField::Blobs, "blobs"},
    {GeneratorField::RampX, "ramp_x"},
    {GeneratorField::RampZ, "ramp_z"},
    {GeneratorField::Constant, "constant"},
    {GeneratorField::Radial, "radial"},
}};

static_assert(covers(k_colouring, Colouring::Preintegrated));
static_assert(covers(k_framebuffer, FramebufferFormat::Rgba16f));
static_assert(covers(k_draw, DrawPath::Pull));
static_assert(covers(k_projection, Projection::Orthographic));
static_assert(covers(k_higher_order, HigherOrder::Subdivide));
static_assert(covers(k_non_finite, MeshLoadOptions::NonFinite::Drop));
static_assert(covers(k_split, HexSplit::Six));
static_assert(covers(k_field, GeneratorField::Radial));

}  // namespace

template <> std::span<const EnumName<Colouring>> name_table<Colouring>() { return k_colouring; }
template <> std::span<const EnumName<FramebufferFormat>> name_table<FramebufferFormat>() { return k_framebuffer; }
template <> std::span<const EnumName<DrawPath>> name_table<DrawPath>() { return k_draw; }
template <> std::span<const EnumName<Projection>> name_table<Projection>() { return k_projection; }
template <> std::span<const EnumName<HigherOrder>> name_table<HigherOrder>() { return k_higher_order; }
template <> std::span<const EnumName<MeshLoadOptions::NonFinite>> name_table<MeshLoadOptions::NonFinite>() {
    return k_non_finite;
}
template <> std::span<const EnumName<HexSplit>> name_table<HexSplit>() { return k_split; }
template <> std::span<const EnumName<GeneratorField>> name_table<GeneratorField>() { return k_field; }

const char* colouring_name(Colouring c) { return to_name(c); }
const char* draw_path_name(DrawPath d) { return to_name(d); }

}  // namespace ptvk
