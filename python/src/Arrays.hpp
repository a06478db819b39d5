// numpy <-> engine buffers. Images cross as (H, W, 4) float32 arrays of
// linear premultiplied RGBA (the engine's RgbaImage, top row first); the
// returned arrays own their memory (a capsule frees it with the array).
#pragma once

#include "image/ImageIo.hpp"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <vector>

namespace ptvk::py {

namespace nb = nanobind;

using ImageIn = nb::ndarray<const float, nb::ndim<3>, nb::c_contig, nb::device::cpu>;
using FloatOut = nb::ndarray<nb::numpy, float>;

template <class T>
nb::ndarray<nb::numpy, T> to_numpy(std::vector<T>&& v, std::initializer_list<std::size_t> shape) {
    auto* owned = new std::vector<T>(std::move(v));
    nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
    return nb::ndarray<nb::numpy, T>(owned->data(), shape, owner);
}

// An (H, W, 4) float32 array as an RgbaImage (copied); `what` names it in
// the ValueError for a wrong shape.
RgbaImage image_from_array(const ImageIn& a, const char* what);
nb::ndarray<nb::numpy, float> image_to_array(RgbaImage&& img);

}  // namespace ptvk::py
