#include "vk/Queries.hpp"

#include "vk/Check.hpp"

namespace ptvk::vk {

Result<TimestampQueries> TimestampQueries::create(Device& device, std::uint32_t count) {
    TimestampQueries q;
    q.device_ = &device;
    VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    ci.queryCount = count;
    VkQueryPool pool = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateQueryPool(device, &ci, nullptr, &pool), "vkCreateQueryPool");
    q.pool_ = QueryPoolHandle(device, pool);
    return q;
}

void TimestampQueries::reset(VkCommandBuffer cmd, std::uint32_t first, std::uint32_t count) {
    vkCmdResetQueryPool(cmd, pool_, first, count);
}

void TimestampQueries::write(VkCommandBuffer cmd, std::uint32_t index, VkPipelineStageFlags2 stage) {
    vkCmdWriteTimestamp2(cmd, stage, pool_, index);
}

Result<double> TimestampQueries::elapsed_ms(std::uint32_t from, std::uint32_t to) {
    std::uint64_t t[2] = {0, 0};
    std::uint64_t a = 0, b = 0;
    PTVK_VK_TRY(vkGetQueryPoolResults(*device_, pool_, from, 1, sizeof(a), &a, sizeof(a),
                                      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
                "vkGetQueryPoolResults");
    PTVK_VK_TRY(vkGetQueryPoolResults(*device_, pool_, to, 1, sizeof(b), &b, sizeof(b),
                                      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
                "vkGetQueryPoolResults");
    t[0] = a;
    t[1] = b;
    return double(t[1] - t[0]) * double(device_->info().timestamp_period_ns) * 1e-6;
}

}  // namespace ptvk::vk
