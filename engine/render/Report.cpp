#include "render/Report.hpp"

namespace ptvk {

nlohmann::json device_json(const vk::Device& d) {
    const auto& i = d.info();
    return {{"name", i.name}, {"type", i.type}, {"driver", i.driver_name}, {"driver_info", i.driver_info},
            {"api_version", i.api_version}, {"index", i.index}, {"subgroup_size", i.subgroup_size}};
}

nlohmann::json frame_json(const FrameStats& st, std::uint64_t tets) {
    nlohmann::json classes = {{"discarded", st.per_class[0]}, {"class1", st.per_class[1]}, {"class2", st.per_class[2]},
                              {"class3", st.per_class[3]},    {"class4", st.per_class[4]}, {"near_plane", st.per_class[5]},
                              {"transparent", st.per_class[6]}};
    return {{"tets", tets},
            {"visible", st.visible},
            {"classified", st.classified},
            {"classes", classes},
            {"sliver_fans", st.sliver_fans},
            {"region_draws", st.region_draws},
            {"sorter", st.sorter},
            {"draw_path", st.draw_path},
            {"key_readback", st.key_readback},
            {"draw_variant", st.draw_variant},
            {"ms",
             {{"classify_gpu", st.classify_ms},
              {"classify_submit", st.classify_submit_ms},
              {"readback", st.readback_ms},
              {"sort", st.sort_ms},
              {"upload", st.upload_ms},
              {"draw_submit", st.draw_submit_ms},
              {"draw_gpu", st.draw_ms},
              {"gather_gpu", st.gather_ms},
              {"total", st.total_ms}}},
            {"tets_per_second", st.total_ms > 0 ? double(tets) / (st.total_ms * 1e-3) : 0.0}};
}

nlohmann::json memory_json(const vk::Device& d, std::uint64_t tets) {
    auto& mem = const_cast<vk::Device&>(d).memory();
    nlohmann::json by = nlohmann::json::object();
    std::uint64_t per_tet_total = 0;
    for (const auto& [purpose, bytes] : mem.bytes_by_purpose()) {
        by[purpose] = bytes;
        per_tet_total += bytes;
    }
    return {{"device_bytes", per_tet_total},
            {"by_purpose", by},
            {"bytes_per_tet", tets ? double(per_tet_total) / double(tets) : 0.0},
            {"peak_bytes", mem.peak_bytes()},
            {"allocations", mem.allocation_count()}};
}

}  // namespace ptvk
