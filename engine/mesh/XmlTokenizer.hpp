// XmlTokenizer: a small, strict, bounded XML reader for the VTK XML family
// (.vtu .vts .vtr .vti, their parallel .p* forms, .vtm and .pvd).
//
// It builds a flat element tree (elements, raw attribute values, text
// segments as byte ranges of the input, each with its line for errors) and
// nothing more: no DTDs (so no entity expansion), only the five predefined
// and the numeric character references, a bounded element count, depth and
// attribute count, and no recursion. One element may be declared opaque
// (VTK's <AppendedData>): its content runs from just after a leading '_'
// to the LAST closing tag of that name and is not tokenized, because it is
// raw binary that may contain '<'.
#pragma once

#include "core/Result.hpp"
#include "core/Tokenizer.hpp"

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

inline constexpr std::size_t kXmlNone = std::numeric_limits<std::size_t>::max();

struct XmlAttr {
    std::string_view name;
    std::string_view raw;  // as written, references not yet replaced
};

struct XmlTextSegment {
    std::size_t begin, end, line;  // byte range of the input
};

struct XmlNode {
    std::string_view name;
    std::size_t line = 0;
    std::vector<XmlAttr> attrs;
    std::vector<std::size_t> children;  // indices into XmlDocument::nodes
    std::vector<XmlTextSegment> text;
};

struct XmlDocument {
    std::vector<XmlNode> nodes;
    std::size_t root = kXmlNone;
    // The opaque element, if the document has one.
    bool has_opaque = false;
    std::size_t opaque_node = kXmlNone;
    std::size_t opaque_begin = 0, opaque_end = 0;  // its payload after '_'

    const XmlNode& root_node() const { return nodes[root]; }
    // The first child element of `n` named `tag`, or nullptr.
    const XmlNode* child(const XmlNode& n, std::string_view tag) const;
    // Every child element of `n` named `tag`, in document order.
    std::vector<const XmlNode*> children(const XmlNode& n, std::string_view tag) const;
};

struct XmlLimits {
    std::size_t max_elements = 1u << 16;  // real VTK files have a few dozen
    std::size_t max_depth = 64;
    std::size_t max_attributes = 64;      // per element; VTK writes fewer than 15
    std::string_view opaque_element;      // "" = none
};

// Tokenizes `data`; errors name `name` and the line.
Result<XmlDocument> parse_xml(const std::string& name, std::string_view data, const XmlLimits& limits = {});

// The value of attribute `key` of `n`, references replaced, or nullopt.
std::optional<std::string> xml_attr(const XmlNode& n, std::string_view key);

// Replaces the references in an attribute value that the tokenizer accepted.
std::string decode_xml_references(std::string_view raw);

// White space in the XML grammar (XML 1.0, section 2.3, production S):
// space, tab, newline and carriage return. The numbers inside a DataArray
// are split by the text formats' is_space (core/Tokenizer.hpp) instead.
bool is_xml_space(char c);

}  // namespace ptvk
