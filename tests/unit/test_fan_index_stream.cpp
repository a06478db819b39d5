// The indexed fan draw's index stream (engine/pt/FanIndexStream.hpp): the
// paper's fans per class with no degenerate triangle, in draw order, over
// the vertex ids of shaders/fan_indexed_vertex.glsl; and the silhouette
// draw's, each tet's outline from its provoking vertex
// (shaders/fan_silhouette_vertex.glsl).
#include "pt/FanIndexStream.hpp"

#include "ptvk_shared.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace ptvk {
namespace {

// A case word: class and the permutation (a, b, c, d) = (p0, p1, p2, p3).
std::uint32_t word(std::uint32_t cls, std::uint32_t p0, std::uint32_t p1, std::uint32_t p2, std::uint32_t p3) {
    return cls | ((p0 | p1 << 2 | p2 << 4 | p3 << 6) << shared::PT_ORDER_SHIFT);
}

// Five tets, one per class, in a draw order that is not their id order.
struct FiveClasses {
    std::vector<Tet> tets = {{10, 11, 12, 13}, {20, 21, 22, 23}, {30, 31, 32, 33}, {40, 41, 42, 43}, {50, 51, 52, 53}};
    std::uint32_t V = 100, T = 5;
    std::vector<std::uint32_t> words = {word(1, 0, 1, 2, 3), word(2, 3, 2, 1, 0), word(3, 1, 0, 3, 2),
                                        word(4, 2, 3, 0, 1), 5u};
    std::vector<std::uint32_t> order = {4, 1, 0, 3, 2};
};

TEST(FanIndexStream, EveryClassGetsItsFanInDrawOrder) {
    const FiveClasses c;
    const std::uint32_t V = c.V, T = c.T;
    std::vector<std::uint32_t> out(c.order.size() * kFanIndicesPerTet, 0xdeadbeef);
    const std::uint32_t n = write_fan_indices(c.order, c.words.data(), c.tets, V, out.data());
    // 2 + 4 + 3 + 1 + 2 triangles.
    ASSERT_EQ(n, 3u * 12u);
    const std::vector<std::uint32_t> want = {
        // tet 4, near plane: corners V + T + 16 ..
        V + T + 16, V + T + 17, V + T + 18, V + T + 16, V + T + 18, V + T + 19,
        // tet 1, class 2, (a, b, c, d) = (23, 22, 21, 20): T a c, T c b, T b d, T d a
        V + 1, 23, 21, V + 1, 21, 22, V + 1, 22, 20, V + 1, 20, 23,
        // tet 0, class 1, (a, b, c) = (10, 11, 12): T a b, T b c, T c a
        V + 0, 10, 11, V + 0, 11, 12, V + 0, 12, 10,
        // tet 3, class 4, (c, d) = (40, 41): T c d
        V + 3, 40, 41,
        // tet 2, class 3, (a, b, c) = (31, 30, 33): T a c, T c b
        V + 2, 31, 33, V + 2, 33, 30};
    EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + n), want);
    EXPECT_EQ(out[n], 0xdeadbeefu) << "nothing written past the count";
}

TEST(FanIndexStream, EveryClassGetsItsOutlineInDrawOrder) {
    const FiveClasses c;
    const std::uint32_t V = c.V, T = c.T;
    std::vector<std::uint32_t> out(c.order.size() * kSilhouetteIndicesPerTet, 0xdeadbeef);
    const std::uint32_t n = write_silhouette_indices(c.order, c.words.data(), c.tets, V, out.data());
    // 2 + 2 + 1 + 1 + 1 triangles; the first vertex of each is the tet's
    // provoking vertex V + i, i its draw position (the vertex stage reads
    // the tet's record i; it stands at corner a). A near-plane tet's
    // corners stay by tet id.
    ASSERT_EQ(n, 3u * 7u);
    const std::vector<std::uint32_t> want = {
        // position 0, tet 4, near plane: corners V + T + 16 ..
        V + T + 16, V + T + 17, V + T + 18, V + T + 16, V + T + 18, V + T + 19,
        // position 1, tet 1, class 2, (a, b, c, d) = (23, 22, 21, 20): outline a c b d as a c b, a b d
        V + 1, 21, 22, V + 1, 22, 20,
        // position 2, tet 0, class 1, (a, b, c) = (10, 11, 12): a b c
        V + 2, 11, 12,
        // position 3, tet 3, class 4, (a, c, d) = (42, 40, 41): a c d
        V + 3, 40, 41,
        // position 4, tet 2, class 3, (a, b, c) = (31, 30, 33): a c b
        V + 4, 33, 30};
    EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + n), want);
    EXPECT_EQ(out[n], 0xdeadbeefu) << "nothing written past the count";
    std::uint32_t one = 7;
    EXPECT_EQ(write_silhouette_indices({}, c.words.data(), c.tets, V, &one), 0u);
    EXPECT_EQ(one, 7u);
}

// A tet whose case word has PT_SLIVER_FAN writes its fan triangles in the
// silhouette draw, each from its own piece vertex V + 5T + 4i + k (at T; i
// the tet's draw position):
// the rasteriser then covers each piece as the fan draw does.
TEST(FanIndexStream, SliverFansGetTheirFanTrianglesInTheSilhouetteDraw) {
    FiveClasses c;
    const std::uint32_t V = c.V, T = c.T, P = V + 5 * T;
    for (std::uint32_t t : {0u, 1u, 2u, 3u}) c.words[t] |= shared::PT_SLIVER_FAN;
    std::vector<std::uint32_t> out(silhouette_index_capacity(c.order.size(), 4), 0xdeadbeef);
    ASSERT_EQ(out.size(), 6u + 4u * 12u);  // an upper bound: the class-4 tet writes one triangle
    const std::uint32_t n = write_silhouette_indices(c.order, c.words.data(), c.tets, V, out.data());
    const std::vector<std::uint32_t> want = {
        // tet 4, near plane: no sliver bit, as before
        V + T + 16, V + T + 17, V + T + 18, V + T + 16, V + T + 18, V + T + 19,
        // position 1, tet 1, class 2, (a, b, c, d) = (23, 22, 21, 20): pieces a c, c b, b d, d a
        P + 4, 23, 21, P + 5, 21, 22, P + 6, 22, 20, P + 7, 20, 23,
        // position 2, tet 0, class 1, (a, b, c) = (10, 11, 12): pieces a b, b c, c a
        P + 8, 10, 11, P + 9, 11, 12, P + 10, 12, 10,
        // position 3, tet 3, class 4: its one triangle is its fan already (T c d)
        V + 3, 40, 41,
        // position 4, tet 2, class 3, (a, b, c) = (31, 30, 33): pieces a c, c b
        P + 16, 31, 33, P + 17, 33, 30};
    EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + n), want);
    EXPECT_EQ(out[n], 0xdeadbeefu) << "nothing written past the count";
    EXPECT_LT(*std::max_element(want.begin(), want.end()), silhouette_vertex_ids(V, T))
        << "every id is below the draw's id count (the capture buffer and the device limit use it)";
    // The fan draw ignores the bit.
    std::vector<std::uint32_t> fan(c.order.size() * kFanIndicesPerTet);
    const FiveClasses plain;
    std::vector<std::uint32_t> plain_fan(fan.size());
    EXPECT_EQ(write_fan_indices(c.order, c.words.data(), c.tets, V, fan.data()),
              write_fan_indices(plain.order, plain.words.data(), plain.tets, V, plain_fan.data()));
    EXPECT_EQ(fan, plain_fan);
}

// A screen region's part of the silhouette stream (pt/ScreenRegions): the
// tets at the given positions, with the words read by position, write
// exactly their triangles of the whole stream, with the same draw-position
// ids (a writer that numbered them within the region, or read the word of
// tet i instead of position i, fails).
TEST(FanIndexStream, ARegionWritesItsPositionsTrianglesOfTheWholeStream) {
    FiveClasses c;
    c.words[0] |= shared::PT_SLIVER_FAN;
    std::vector<std::uint32_t> whole(silhouette_index_capacity(c.order.size(), 1));
    const std::uint32_t n = write_silhouette_indices(c.order, c.words.data(), c.tets, c.V, whole.data());
    whole.resize(n);
    std::vector<std::uint32_t> words(c.order.size());
    for (std::size_t i = 0; i < c.order.size(); ++i) words[i] = c.words[c.order[i]];
    // Per position, its slice of the whole stream.
    std::vector<std::vector<std::uint32_t>> slices(c.order.size());
    std::uint32_t at = 0;
    for (std::size_t i = 0; i < c.order.size(); ++i) {
        std::vector<std::uint32_t> one(kFanIndicesPerTet);
        const std::uint32_t positions[] = {static_cast<std::uint32_t>(i)};
        const std::uint32_t k = write_silhouette_indices_at(c.order, positions, words.data(), c.tets, c.V, one.data());
        slices[i].assign(whole.begin() + at, whole.begin() + at + k);
        EXPECT_EQ(std::vector<std::uint32_t>(one.begin(), one.begin() + k), slices[i]) << "position " << i;
        EXPECT_EQ(silhouette_index_count(words[i]), k) << "the count the regions are laid out by, position " << i;
        at += k;
    }
    EXPECT_EQ(at, n);
    const std::uint32_t region[] = {1, 2, 4};
    std::vector<std::uint32_t> out(3 * kFanIndicesPerTet);
    const std::uint32_t k = write_silhouette_indices_at(c.order, region, words.data(), c.tets, c.V, out.data());
    std::vector<std::uint32_t> want;
    for (std::uint32_t i : region) want.insert(want.end(), slices[i].begin(), slices[i].end());
    EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + k), want);
}

TEST(FanIndexStream, EmptyOrderWritesNothing) {
    const std::vector<Tet> tets = {{0, 1, 2, 3}};
    const std::uint32_t w = 1;
    std::uint32_t out = 7;
    EXPECT_EQ(write_fan_indices({}, &w, tets, 4, &out), 0u);
    EXPECT_EQ(out, 7u);
}

// The pulled draw's chunk commands (ptvk_shared.h), which the CPU sorts and
// the device sort both write: every visible tet in exactly one chunk, none
// past the end, each chunk starting at its own vertex slots.
TEST(FanChunkCommands, CoverTheVisibleTetsExactlyOnce) {
    using namespace shared;
    for (const uint visible : {0u, 1u, PT_FAN_CHUNK - 1, PT_FAN_CHUNK, PT_FAN_CHUNK + 1, 3 * PT_FAN_CHUNK + 17}) {
        const uint chunks = (visible + PT_FAN_CHUNK - 1) / PT_FAN_CHUNK;
        std::uint64_t indices = 0;
        for (uint c = 0; c < chunks + 2; ++c) {
            const uint n = fan_chunk_index_count(c, visible);
            EXPECT_EQ(n % PT_FAN_INDICES, 0u);
            if (c >= chunks) {
                EXPECT_EQ(n, 0u) << "chunk " << c << " past " << visible << " visible tets";
            } else if (c + 1 < chunks) {
                EXPECT_EQ(n, PT_FAN_CHUNK * PT_FAN_INDICES) << "chunk " << c << " is full";
            }
            EXPECT_EQ(fan_chunk_vertex_offset(c), c * PT_FAN_CHUNK * PT_FAN_SLOTS);
            indices += n;
        }
        EXPECT_EQ(indices, std::uint64_t(visible) * PT_FAN_INDICES) << visible << " visible tets";
    }
}

}  // namespace
}  // namespace ptvk
