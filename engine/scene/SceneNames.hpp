// SceneNames: the scene-file spelling of every enum a scene file names, one
// table per enum. SceneLoader reads the keys through these tables (its "must
// be one of ..." lists them in table order), and whatever writes a name back
// (the render report, the bench labels, the explorer) spells it from them.
//
//     to_name(Colouring::Preintegrated)         -> "preintegrated"
//     from_name<FramebufferFormat>("rgba16f")   -> FramebufferFormat::Rgba16f
//
// Sorter specs ("bucket:20", "adaptive", ...) are not an enum: their one
// parser is make_sorter / check_sorter_spec (engine/pt/Sorter.hpp), and
// their canonical spelling is Sorter::name().
#pragma once

#include "mesh/CellSplit.hpp"
#include "mesh/Generators.hpp"
#include "mesh/HigherOrder.hpp"
#include "mesh/MeshLoader.hpp"
#include "scene/Scene.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ptvk {

template <class E>
struct EnumName {
    E value;
    const char* name;
};

// The table of E, in the order the scene-file documentation lists it.
template <class E>
std::span<const EnumName<E>> name_table();

template <> std::span<const EnumName<Colouring>> name_table<Colouring>();                 // render.colouring
template <> std::span<const EnumName<FramebufferFormat>> name_table<FramebufferFormat>(); // render.framebuffer
template <> std::span<const EnumName<DrawPath>> name_table<DrawPath>();                   // render.draw
template <> std::span<const EnumName<Projection>> name_table<Projection>();               // camera.projection
template <> std::span<const EnumName<HigherOrder>> name_table<HigherOrder>();             // mesh.higher_order
template <> std::span<const EnumName<MeshLoadOptions::NonFinite>> name_table<MeshLoadOptions::NonFinite>();  // mesh.non_finite
template <> std::span<const EnumName<HexSplit>> name_table<HexSplit>();                   // mesh.split, generator.split
template <> std::span<const EnumName<GeneratorField>> name_table<GeneratorField>();       // mesh.generator.field

// Every table covers its whole enum (SceneNames.cpp checks each at compile
// time), so to_name never fails.
template <class E>
const char* to_name(E value) {
    for (const EnumName<E>& e : name_table<E>())
        if (e.value == value) return e.name;
    return "?";
}

template <class E>
std::optional<E> from_name(std::string_view name) {
    for (const EnumName<E>& e : name_table<E>())
        if (name == e.name) return e.value;
    return std::nullopt;
}

// "a, b, c": the names of E in table order, for error messages.
template <class E>
std::string name_list() {
    std::string list;
    for (const EnumName<E>& e : name_table<E>()) list += std::string(list.empty() ? "" : ", ") + e.name;
    return list;
}

}  // namespace ptvk
