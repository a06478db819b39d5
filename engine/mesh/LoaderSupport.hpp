// LoaderSupport: helpers shared by the line-oriented ASCII mesh loaders
// (gmsh, UCD, OFF). Internal to engine/mesh; not part of the loader API.
#pragma once

#include "core/Result.hpp"
#include "core/TextReader.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/TetMesh.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ptvk {

// "No index": what IdMap::find returns for an id it does not hold.
inline constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

// File id (node or element tag) -> 0-based index. The formats number their
// items with arbitrary ids that are usually dense (1..n), so a flat table
// from the first id serves them and the rare id beyond it goes to a hash map.
class IdMap {
public:
    // `expected` is a header count that was already checked against the
    // file size, so the table it sizes is bounded by the input.
    explicit IdMap(std::uint64_t expected);
    // False if the id is already present.
    bool insert(std::uint64_t id, std::uint32_t index);
    // The index of `id`, or kNoIndex.
    std::uint32_t find(std::uint64_t id) const;

private:
    std::size_t window_;
    std::uint64_t base_ = 0;
    std::vector<std::uint32_t> dense_;
    std::unordered_map<std::uint64_t, std::uint32_t> sparse_;
};

// Names the item being read, e.g. {"node", 7, "x"} -> "node 7 x". The text
// is built only when an error is reported, so reading a token allocates
// nothing.
struct Where {
    const char* item;
    std::uint64_t index;
    const char* part = nullptr;
    std::int64_t part_index = -1;
};

// The text of a Where, for error messages.
std::string describe(const Where& w);

// Typed reads whose errors name the item (TextReader::next_* take a ready
// string instead). read_real rejects NaN and Inf unless finite = false
// (values that are never rendered, such as bounding boxes or time tags).
Result<double> read_real(TextReader& r, const Where& w, bool finite = true);
Result<std::int64_t> read_int(TextReader& r, const Where& w);
Result<std::uint64_t> read_uint(TextReader& r, const Where& w);

// Skips blank lines and lines that start with '#' (OFF and UCD comments);
// leaves the reader at the first character of the next content line.
void skip_comment_lines(TextReader& r);

// Line-strict formats: nothing may follow the item `w` on its line.
Result<void> expect_end_of_line(TextReader& r, const Where& w);

// `s` without leading and trailing white space (section end lines and data
// labels may carry stray blanks or a '\r').
std::string_view trim(std::string_view s);

// `base`, or `base_2`, `base_3`, ... if the mesh already has a scalar of
// that name: two data sections with one label must not overwrite each other.
std::string unique_name(const TetMesh& mesh, std::string base);

// The loaders' last step: select the point scalar the options name (if
// any), apply the non-finite policy to it (MeshLoadOptions::non_finite),
// then validate; errors name the file.
Result<void> finish_loaded_mesh(TetMesh& mesh, const std::string& name, const MeshLoadOptions& opts);

}  // namespace ptvk
