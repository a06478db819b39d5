// The pass graph's typed resources: every id has its own name, and a graph
// uses exactly what its passes declare (what PtRenderer creates and binds).
#include "render/RenderResource.hpp"

#include <gtest/gtest.h>

#include <set>

namespace ptvk {
namespace {

using R = RenderResource;

TEST(RenderResource, EveryIdHasItsOwnName) {
    std::set<std::string_view> names;
    for (std::size_t i = 0; i < static_cast<std::size_t>(R::Count_); ++i) {
        const std::string_view n = resource_name(static_cast<R>(i));
        EXPECT_FALSE(n.empty()) << "resource " << i;
        EXPECT_TRUE(names.insert(n).second) << "two resources named " << n;
    }
    // Names the reports and tests rely on.
    EXPECT_EQ(resource_name(R::Mesh), "mesh");
    EXPECT_EQ(resource_name(R::OpaqueDepth), "opaque_depth");
    EXPECT_EQ(resource_name(R::Capture), "capture");
}

TEST(RenderResource, GraphUsesExactlyTheDeclaredResources) {
    PassGraph g;
    for (std::size_t i = 0; i < static_cast<std::size_t>(R::Count_); ++i) EXPECT_FALSE(g.uses(static_cast<R>(i)));
    g.add({"a", {R::Mesh, R::Frame}, {R::Key}});
    g.add({"b", {R::Key, R::Mesh}, {R::Color}});
    const std::set<R> declared{R::Mesh, R::Frame, R::Key, R::Color};
    for (std::size_t i = 0; i < static_cast<std::size_t>(R::Count_); ++i) {
        const R r = static_cast<R>(i);
        EXPECT_EQ(g.uses(r), declared.count(r) == 1) << resource_name(r);
    }
    EXPECT_EQ(g.used_names(), (std::vector<std::string>{"color", "frame", "key", "mesh"}));
    ASSERT_EQ(g.passes().size(), 2u);
    EXPECT_EQ(g.passes()[1].name, "b");
}

}  // namespace
}  // namespace ptvk
