// XmlTokenizer on its own (the VTK XML loaders' tests cover it through the
// files): the tree, attribute references, text segments with their lines,
// the opaque element and the limits a caller sets.
#include "mesh/XmlTokenizer.hpp"

#include <gtest/gtest.h>

using namespace ptvk;

namespace {
std::string error_of(const Result<XmlDocument>& r) { return r.ok() ? "<no error>" : r.error().message; }
}  // namespace

TEST(XmlTokenizer, BuildsTheTreeWithLinesAndDecodedAttributes) {
    auto d = parse_xml("t.xml", "<?xml version=\"1.0\"?>\n<a k=\"x &amp; &#x41;&#66;\">\n  <b/>\n  <c>text\n</c><b n='2'/>\n</a>\n");
    ASSERT_TRUE(d.ok()) << error_of(d);
    const XmlNode& a = d->root_node();
    EXPECT_EQ(a.name, "a");
    EXPECT_EQ(a.line, 2u);
    EXPECT_EQ(xml_attr(a, "k"), "x & AB");
    EXPECT_FALSE(xml_attr(a, "missing"));
    const auto bs = d->children(a, "b");
    ASSERT_EQ(bs.size(), 2u);
    EXPECT_EQ(bs[0]->line, 3u);
    EXPECT_EQ(xml_attr(*bs[1], "n"), "2");
    const XmlNode* c = d->child(a, "c");
    ASSERT_TRUE(c);
    ASSERT_EQ(c->text.size(), 1u);
    EXPECT_EQ(c->text[0].line, 4u);
    EXPECT_EQ(c->text[0].end - c->text[0].begin, 5u);  // "text\n"
    EXPECT_FALSE(d->has_opaque);
}

TEST(XmlTokenizer, AnOpaqueElementIsNotTokenized) {
    XmlLimits l;
    l.opaque_element = "Raw";
    using namespace std::string_literals;
    const std::string text = "<r><Raw enc=\"raw\">\n _<<</>>\0bytes</Raw></r>"s;
    auto d = parse_xml("t.xml", std::string_view(text.data(), text.size()), l);
    ASSERT_TRUE(d.ok()) << error_of(d);
    ASSERT_TRUE(d->has_opaque);
    EXPECT_EQ(text.substr(d->opaque_begin, d->opaque_end - d->opaque_begin), "<<</>>\0bytes"s);
    // Without the declaration the same bytes are malformed XML.
    EXPECT_FALSE(parse_xml("t.xml", text).ok());
    EXPECT_NE(error_of(parse_xml("t.xml", "<r><Raw>no underscore</Raw></r>", l)).find("<Raw> must start with '_'"),
              std::string::npos);
}

TEST(XmlTokenizer, TheCallersLimitsHold) {
    XmlLimits l;
    l.max_elements = 3;
    l.max_depth = 2;
    l.max_attributes = 1;
    EXPECT_NE(error_of(parse_xml("t.xml", "<a><b/><c/><d/></a>", l)).find("t.xml:1: more than 3 XML elements"), std::string::npos);
    EXPECT_NE(error_of(parse_xml("t.xml", "<a>\n<b>\n<c/></b></a>", l)).find("t.xml:3: elements nested more than 2 deep"),
              std::string::npos);
    EXPECT_NE(error_of(parse_xml("t.xml", "<a x=\"1\" y=\"2\"/>", l)).find("has more than 1 attributes"), std::string::npos);
    EXPECT_TRUE(parse_xml("t.xml", "<a x=\"1\"><b/></a>", l).ok());
}
