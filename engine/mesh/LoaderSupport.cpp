#include "mesh/LoaderSupport.hpp"

#include <cmath>

namespace ptvk {

IdMap::IdMap(std::uint64_t expected) : window_(static_cast<std::size_t>(expected * 2 + 1024)) {}

bool IdMap::insert(std::uint64_t id, std::uint32_t index) {
    if (dense_.empty()) {
        // The table starts at the first id (1 for 1-based files).
        base_ = id;
        dense_.assign(window_, kNoIndex);
    }
    if (id >= base_ && id - base_ < dense_.size()) {
        auto& slot = dense_[static_cast<std::size_t>(id - base_)];
        if (slot != kNoIndex) return false;
        slot = index;
        return true;
    }
    return sparse_.emplace(id, index).second;
}

std::uint32_t IdMap::find(std::uint64_t id) const {
    if (id >= base_ && id - base_ < dense_.size()) return dense_[static_cast<std::size_t>(id - base_)];
    const auto it = sparse_.find(id);
    return it == sparse_.end() ? kNoIndex : it->second;
}

std::string describe(const Where& w) {
    std::string s = std::string(w.item) + " " + std::to_string(w.index);
    if (w.part) s += std::string(" ") + w.part;
    if (w.part_index >= 0) s += " " + std::to_string(w.part_index);
    return s;
}

Result<double> read_real(TextReader& r, const Where& w, bool finite) {
    const auto tok = r.next_token();
    if (!tok) return r.error("unexpected end of file, expected " + describe(w));
    const auto v = parse_double(*tok);
    if (!v) return r.error("expected a number for " + describe(w) + ", got " + quote_token(*tok));
    if (finite && !std::isfinite(*v)) return r.error(describe(w) + " is not finite (" + quote_token(*tok) + ")");
    return *v;
}

Result<std::int64_t> read_int(TextReader& r, const Where& w) {
    const auto tok = r.next_token();
    if (!tok) return r.error("unexpected end of file, expected " + describe(w));
    const auto v = parse_int(*tok);
    if (!v) return r.error("expected an integer for " + describe(w) + ", got " + quote_token(*tok));
    return *v;
}

Result<std::uint64_t> read_uint(TextReader& r, const Where& w) {
    PTVK_TRY(const std::int64_t v, read_int(r, w));
    if (v < 0) return r.error(describe(w) + " must not be negative, got " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
}

void skip_comment_lines(TextReader& r) {
    while (!r.at_end() && r.text()[r.position()] == '#') (void)r.next_line();
}

Result<void> expect_end_of_line(TextReader& r, const Where& w) {
    if (r.more_on_line())
        return r.error("unexpected extra value " + quote_token(r.peek_token()) + " after " + describe(w));
    return success();
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

std::string unique_name(const TetMesh& mesh, std::string base) {
    auto used = [&](const std::string& n) {
        for (const auto& f : mesh.scalars)
            if (f.name == n) return true;
        return false;
    };
    if (!used(base)) return base;
    for (int k = 2;; ++k) {
        std::string n = base + "_" + std::to_string(k);
        if (!used(n)) return n;
    }
}

Result<void> finish_loaded_mesh(TetMesh& mesh, const std::string& name, const MeshLoadOptions& opts) {
    if (!opts.scalar.empty()) {
        auto sel = mesh.select_scalar(opts.scalar);
        if (!sel) return Error::in_file(name, sel.error().message);
    }
    if (opts.non_finite == MeshLoadOptions::NonFinite::Drop) PTVK_CHECK_OK(drop_non_finite_tets(mesh, name));
    return mesh.validate(name);
}


}  // namespace ptvk
