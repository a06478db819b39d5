#include "render/RenderResource.hpp"

#include <algorithm>
#include <array>

namespace ptvk {

std::string_view resource_name(RenderResource r) {
    static constexpr std::array<std::string_view, static_cast<std::size_t>(RenderResource::Count_)> kNames{
        "mesh",         "cases",        "frame", "tf",           "tf_opaque",    "psi",          "geom",
        "key",          "counters",     "thick", "case_words",   "key_readback", "radix_buffers", "order",
        "draw_command", "index_stream", "draw_records", "context_mesh", "opaque_depth", "color", "capture"};
    return kNames[static_cast<std::size_t>(r)];
}

void PassGraph::add(PassDecl pass) {
    for (RenderResource r : pass.reads) used_.set(static_cast<std::size_t>(r));
    for (RenderResource r : pass.writes) used_.set(static_cast<std::size_t>(r));
    passes_.push_back(std::move(pass));
}

std::vector<std::string> PassGraph::used_names() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < used_.size(); ++i)
        if (used_.test(i)) out.emplace_back(resource_name(static_cast<RenderResource>(i)));
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace ptvk
