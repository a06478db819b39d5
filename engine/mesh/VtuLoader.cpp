// VTK XML UnstructuredGrid (.vtu) reader, after Kitware's "VTK File
// Formats" (XML section) and what vtkXMLWriter actually writes:
//
//   <VTKFile type="UnstructuredGrid" byte_order=... header_type=...
//            compressor="vtkZLibDataCompressor">
//     <UnstructuredGrid><Piece NumberOfPoints= NumberOfCells=>
//       <PointData>/<CellData> DataArrays, <Points> one 3-component array,
//       <Cells> "connectivity", "offsets" (end of each cell), "types"
//     </Piece></UnstructuredGrid>
//     <AppendedData encoding="raw|base64">_<payload></AppendedData>
//   </VTKFile>
//
// A binary DataArray (inline base64 or appended) starts with a header of
// header_type words: uncompressed, the byte count of the data; compressed,
// [nblocks, block size, last block size, compressed size of each block],
// then the zlib blocks back to back. In appended base64 the offset counts
// encoded characters; in appended raw it counts bytes.
//
// The XML tokenizer is deliberately small and strict: no DTDs (so no entity
// expansion), only the predefined and numeric character references, a
// bounded element count and depth, and no recursion.
#include "core/BinaryReader.hpp"
#include "core/TextReader.hpp"
#include "mesh/Base64.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/VtkCells.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <unordered_map>

namespace ptvk {

namespace {

using vtk::ValueType;

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
// Real .vtu files have a few dozen elements; the data is in their text.
constexpr std::size_t kMaxElements = 1u << 16;
constexpr std::size_t kMaxDepth = 64;
constexpr std::size_t kMaxAttributes = 64;  // per element; VTK writes fewer than 15
// deflate cannot expand data by more than about 1032:1 (258-byte matches
// coded in 2 bits); anything beyond this bound is a lying header.
constexpr std::uint64_t kZlibMaxRatio = 1100;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_start(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u == '_' || u == ':' || u >= 0x80;
}
bool is_name_char(char c) {
    const auto u = static_cast<unsigned char>(c);
    return is_name_start(c) || (u >= '0' && u <= '9') || u == '-' || u == '.';
}

std::string quote(std::string_view tok) {
    std::string s(tok.substr(0, 40));
    if (tok.size() > 40) s += "...";
    return "'" + s + "'";
}

std::size_t count_newlines(std::string_view s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// ------------------------------------------------------------------ XML

struct XmlAttr {
    std::string_view name;
    std::string_view raw;  // as written, references not yet replaced
};

struct TextSegment {
    std::size_t begin, end, line;
};

struct XmlNode {
    std::string_view name;
    std::size_t line = 0;
    std::vector<XmlAttr> attrs;
    std::vector<std::size_t> children;
    std::vector<TextSegment> text;
};

struct XmlDocument {
    std::vector<XmlNode> nodes;
    std::size_t root = kNone;
    bool has_appended = false;
    std::size_t appended_node = kNone;
    std::size_t appended_begin = 0, appended_end = 0;  // the payload after '_'
};

// Length of a valid reference at s[0] == '&' (including ';'), or 0. The
// longest is "&#x10FFFF;", so only a short window is searched (a value full
// of '&' must not cost quadratic time).
std::size_t reference_length(std::string_view s) {
    const std::size_t semi = s.substr(0, 12).find(';');
    if (semi == std::string_view::npos || semi > 12) return 0;
    const std::string_view body = s.substr(1, semi - 1);
    if (body == "lt" || body == "gt" || body == "amp" || body == "quot" || body == "apos") return semi + 1;
    if (body.size() >= 2 && body[0] == '#') {
        const bool hex = body[1] == 'x';
        const std::string_view digits = body.substr(hex ? 2 : 1);
        if (digits.empty()) return 0;
        std::uint32_t v = 0;
        for (char c : digits) {
            int d;
            if (c >= '0' && c <= '9')
                d = c - '0';
            else if (hex && c >= 'a' && c <= 'f')
                d = c - 'a' + 10;
            else if (hex && c >= 'A' && c <= 'F')
                d = c - 'A' + 10;
            else
                return 0;
            v = v * (hex ? 16u : 10u) + static_cast<std::uint32_t>(d);
        }
        if (v == 0 || v > 0x10FFFF) return 0;
        return semi + 1;
    }
    return 0;
}

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
        out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
        out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
        out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
}

// Replaces the references in an attribute value (validated by the tokenizer).
std::string decode_references(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size();) {
        if (raw[i] != '&') {
            out.push_back(raw[i++]);
            continue;
        }
        const std::size_t len = reference_length(raw.substr(i));
        const std::string_view body = raw.substr(i + 1, len - 2);
        if (body == "lt") out.push_back('<');
        else if (body == "gt") out.push_back('>');
        else if (body == "amp") out.push_back('&');
        else if (body == "quot") out.push_back('"');
        else if (body == "apos") out.push_back('\'');
        else {
            const bool hex = body[1] == 'x';
            std::uint32_t v = 0;
            for (char c : body.substr(hex ? 2 : 1))
                v = v * (hex ? 16u : 10u) +
                    static_cast<std::uint32_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
            append_utf8(out, v);
        }
        i += len;
    }
    return out;
}

class XmlTokenizer {
public:
    XmlTokenizer(const std::string& name, std::string_view data) : name_(name), d_(data) {}

    Result<XmlDocument> run() {
        if (d_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
        std::vector<std::size_t> stack;
        for (;;) {
            const std::size_t lt = d_.find('<', pos_);
            const std::size_t text_end = lt == std::string_view::npos ? d_.size() : lt;
            if (text_end > pos_) {
                const std::string_view text = d_.substr(pos_, text_end - pos_);
                if (!stack.empty()) {
                    doc_.nodes[stack.back()].text.push_back({pos_, text_end, line_});
                } else {
                    for (std::size_t i = 0; i < text.size(); ++i)
                        if (!is_space(text[i])) {
                            line_ += count_newlines(text.substr(0, i));
                            return error(doc_.root != kNone ? "content after the root element"
                                                            : "text before the root element");
                        }
                }
                line_ += count_newlines(text);
            }
            if (lt == std::string_view::npos) break;
            pos_ = lt;
            const std::string_view rest = d_.substr(pos_);
            if (rest.starts_with("<?")) {
                PTVK_CHECK_OK(skip_until("?>", "processing instruction"));
            } else if (rest.starts_with("<!--")) {
                PTVK_CHECK_OK(skip_until("-->", "comment"));
            } else if (rest.starts_with("<![CDATA[")) {
                if (stack.empty()) return error("CDATA outside the root element");
                const std::size_t e = d_.find("]]>", pos_ + 9);
                if (e == std::string_view::npos) return error("unterminated CDATA section");
                doc_.nodes[stack.back()].text.push_back({pos_ + 9, e, line_});
                line_ += count_newlines(d_.substr(pos_, e - pos_));
                pos_ = e + 3;
            } else if (rest.starts_with("<!")) {
                return error("DOCTYPE and other markup declarations are not supported");
            } else if (rest.starts_with("</")) {
                pos_ += 2;
                const std::string_view nm = read_name();
                if (nm.empty()) return error("expected an element name after '</'");
                skip_space();
                if (pos_ >= d_.size() || d_[pos_] != '>')
                    return error("expected '>' to end </" + std::string(nm) + ">");
                ++pos_;
                if (stack.empty()) return error("end tag </" + std::string(nm) + "> without a start tag");
                const XmlNode& open = doc_.nodes[stack.back()];
                if (open.name != nm)
                    return error("end tag </" + std::string(nm) + "> does not match <" + std::string(open.name) +
                                 "> opened at line " + std::to_string(open.line));
                stack.pop_back();
            } else {
                PTVK_CHECK_OK(start_tag(stack));
            }
        }
        if (!stack.empty()) {
            const XmlNode& open = doc_.nodes[stack.back()];
            return error("unexpected end of file: <" + std::string(open.name) + "> opened at line " +
                         std::to_string(open.line) + " is not closed");
        }
        if (doc_.root == kNone) return error("no root element");
        return std::move(doc_);
    }

private:
    Error error(std::string_view msg) const { return Error::at_line(name_, line_, msg); }

    void skip_space() {
        while (pos_ < d_.size() && is_space(d_[pos_])) {
            if (d_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    std::string_view read_name() {
        const std::size_t start = pos_;
        if (pos_ >= d_.size() || !is_name_start(d_[pos_])) return {};
        while (pos_ < d_.size() && is_name_char(d_[pos_])) ++pos_;
        return d_.substr(start, pos_ - start);
    }
    Result<void> skip_until(std::string_view end, std::string_view what) {
        const std::size_t e = d_.find(end, pos_ + 2);
        if (e == std::string_view::npos) return error("unterminated " + std::string(what));
        line_ += count_newlines(d_.substr(pos_, e - pos_));
        pos_ = e + end.size();
        return success();
    }

    Result<void> start_tag(std::vector<std::size_t>& stack) {
        ++pos_;  // '<'
        const std::string_view nm = read_name();
        if (nm.empty()) return error("expected an element name after '<'");
        if (stack.empty() && doc_.root != kNone) return error("more than one root element");
        if (doc_.nodes.size() >= kMaxElements)
            return error("more than " + std::to_string(kMaxElements) + " XML elements");
        if (stack.size() >= kMaxDepth) return error("elements nested more than " + std::to_string(kMaxDepth) + " deep");
        XmlNode node;
        node.name = nm;
        node.line = line_;
        bool self_closing = false;
        for (;;) {
            const std::size_t before = pos_;
            skip_space();
            if (pos_ >= d_.size()) return error("unexpected end of file inside <" + std::string(nm) + ">");
            if (d_[pos_] == '>') {
                ++pos_;
                break;
            }
            if (d_.substr(pos_).starts_with("/>")) {
                pos_ += 2;
                self_closing = true;
                break;
            }
            if (pos_ == before) return error("expected whitespace before an attribute of <" + std::string(nm) + ">");
            const std::string_view an = read_name();
            if (an.empty())
                return error("unexpected character " + quote(d_.substr(pos_, 1)) + " in <" + std::string(nm) + ">");
            skip_space();
            if (pos_ >= d_.size() || d_[pos_] != '=')
                return error("expected '=' after attribute '" + std::string(an) + "'");
            ++pos_;
            skip_space();
            if (pos_ >= d_.size() || (d_[pos_] != '"' && d_[pos_] != '\''))
                return error("the value of attribute '" + std::string(an) + "' must be quoted");
            const char q = d_[pos_++];
            const std::size_t e = d_.find(q, pos_);
            if (e == std::string_view::npos) return error("unterminated value of attribute '" + std::string(an) + "'");
            const std::string_view raw = d_.substr(pos_, e - pos_);
            for (std::size_t i = 0; i < raw.size(); ++i) {
                if (raw[i] == '<') return error("'<' in the value of attribute '" + std::string(an) + "'");
                if (raw[i] == '&' && reference_length(raw.substr(i)) == 0)
                    return error("invalid character reference in attribute '" + std::string(an) + "'");
            }
            for (const auto& a : node.attrs)
                if (a.name == an) return error("duplicate attribute '" + std::string(an) + "'");
            if (node.attrs.size() >= kMaxAttributes)
                return error("<" + std::string(nm) + "> has more than " + std::to_string(kMaxAttributes) +
                             " attributes");
            node.attrs.push_back({an, raw});
            line_ += count_newlines(raw);
            pos_ = e + 1;
        }
        const std::size_t index = doc_.nodes.size();
        if (!stack.empty()) doc_.nodes[stack.back()].children.push_back(index);
        else doc_.root = index;
        doc_.nodes.push_back(std::move(node));
        if (self_closing) return success();
        stack.push_back(index);
        if (nm == "AppendedData") {
            // The payload is binary (or base64) from just after '_' to the
            // closing tag; it may contain '<', so it is not tokenized. The
            // last "</AppendedData>" in the file ends it.
            if (doc_.has_appended) return error("a second <AppendedData>");
            skip_space();
            if (pos_ >= d_.size() || d_[pos_] != '_') return error("<AppendedData> must start with '_'");
            const std::size_t begin = pos_ + 1;
            const std::size_t end = d_.rfind("</AppendedData>");
            if (end == std::string_view::npos || end < begin) return error("<AppendedData> is not closed");
            doc_.has_appended = true;
            doc_.appended_node = index;
            doc_.appended_begin = begin;
            doc_.appended_end = end;
            pos_ = end;
        }
        return success();
    }

    const std::string& name_;
    std::string_view d_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    XmlDocument doc_;
};

// ----------------------------------------------------------- payloads

// The bytes of one binary DataArray, from its header on: a window of the
// file (raw appended data) or base64 text decoded on demand.
class PayloadStream {
public:
    static PayloadStream raw(std::string_view bytes, std::uint64_t file_offset) {
        PayloadStream p;
        p.raw_ = bytes;
        p.file_offset_ = file_offset;
        return p;
    }
    static PayloadStream base64(std::string_view text, std::uint64_t file_offset) {
        PayloadStream p;
        p.is_base64_ = true;
        p.text_ = text;
        p.file_offset_ = file_offset;
        return p;
    }

    // Makes the first n bytes available; false if the payload is shorter.
    Result<bool> ensure(std::uint64_t n, const std::string& name) {
        if (!is_base64_) return n <= raw_.size();
        PTVK_CHECK_OK(decode_base64_append(text_, text_pos_, n, decoded_, name, file_offset_));
        return n <= decoded_.size();
    }
    std::string_view bytes() const { return is_base64_ ? std::string_view(decoded_) : raw_; }
    // No payload can hold more than this many bytes.
    std::uint64_t upper_bound() const { return is_base64_ ? text_.size() / 4 * 3 + 3 : raw_.size(); }
    // The file position of decoded byte `local` (exact for raw data; for
    // base64, where 3 bytes take 4 characters, the encoding group).
    std::uint64_t file_offset(std::uint64_t local) const {
        return file_offset_ + (is_base64_ ? local / 3 * 4 : local);
    }
    bool is_base64() const { return is_base64_; }
    std::string take_decoded() { return std::move(decoded_); }

private:
    bool is_base64_ = false;
    std::string_view raw_;
    std::string_view text_;
    std::size_t text_pos_ = 0;
    std::string decoded_;
    std::uint64_t file_offset_ = 0;
};

// ------------------------------------------------------------- parser

enum class Format { Ascii, Binary, Appended };

struct ArrayInfo {
    const XmlNode* node = nullptr;
    std::string name;
    ValueType type = ValueType::Float32;
    bool is_string = false;
    std::uint64_t ncomp = 1;
    Format format = Format::Ascii;
    std::uint64_t offset = 0;
};

struct PendingField {
    std::string name;
    bool per_cell = false;
    std::vector<double> values;
    std::size_t pieces = 0;  // pieces that had this array
};

class VtuParser {
public:
    VtuParser(const std::string& name, std::string_view data, const MeshLoadOptions& opts)
        : name_(name), data_(data), opts_(opts) {
        decompress_budget_ = static_cast<std::uint64_t>(data.size()) * kZlibMaxRatio + (1u << 20);
    }
    Result<TetMesh> parse();

private:
    Error err(const XmlNode& n, std::string_view msg) const { return Error::at_line(name_, n.line, msg); }
    std::optional<std::string> attr(const XmlNode& n, std::string_view key) const {
        for (const auto& a : n.attrs)
            if (a.name == key) return decode_references(a.raw);
        return std::nullopt;
    }
    const XmlNode* child(const XmlNode& n, std::string_view tag) const {
        for (auto c : n.children)
            if (doc_.nodes[c].name == tag) return &doc_.nodes[c];
        return nullptr;
    }
    Result<std::uint64_t> uint_attr(const XmlNode& n, std::string_view key, std::uint64_t max) const;

    Result<void> read_root();
    Result<ArrayInfo> array_info(const XmlNode& n) const;
    Result<std::string_view> node_text(const XmlNode& n, std::string& storage, std::size_t& line,
                                       std::size_t& file_offset) const;
    Result<std::string_view> binary_bytes(const ArrayInfo& a, std::uint64_t count, std::string& storage);
    Result<std::string_view> decode_payload(PayloadStream& ps, const ArrayInfo& a, std::uint64_t nbytes,
                                            std::string& storage);
    Result<std::vector<double>> read_doubles(const ArrayInfo& a, std::uint64_t count, std::string_view what);
    Result<std::vector<std::int64_t>> read_ints(const ArrayInfo& a, std::uint64_t count, std::string_view what);
    std::uint64_t read_word(std::string_view bytes, std::size_t index) const;

    Result<void> read_piece(const XmlNode& piece, std::size_t piece_index);
    Result<void> read_polyhedron_faces(const XmlNode& cells, vtk::CellArrays& cell_arrays);
    Result<void> read_fields(const XmlNode& section, bool per_cell, std::uint64_t count, std::size_t piece_index);

    const std::string& name_;
    std::string_view data_;
    const MeshLoadOptions& opts_;
    XmlDocument doc_;
    std::endian order_ = std::endian::little;
    std::size_t header_size_ = 4;
    bool compressed_ = false;
    bool appended_base64_ = false;
    std::uint64_t decompress_budget_ = 0;

    TetMesh mesh_;
    vtk::TetConversion conv_;
    std::vector<PendingField> fields_;
    std::unordered_map<std::string, std::size_t> field_index_;
};

Result<std::uint64_t> VtuParser::uint_attr(const XmlNode& n, std::string_view key, std::uint64_t max) const {
    auto v = attr(n, key);
    if (!v) return err(n, "<" + std::string(n.name) + "> has no " + std::string(key) + " attribute");
    auto i = parse_int(*v);
    if (!i || *i < 0)
        return err(n, std::string(key) + " must be a non-negative integer, got " + quote(*v));
    if (static_cast<std::uint64_t>(*i) > max)
        return err(n, std::string(key) + " " + std::to_string(*i) + " is too large (at most " + std::to_string(max) +
                          ")");
    return static_cast<std::uint64_t>(*i);
}

Result<void> VtuParser::read_root() {
    const XmlNode& root = doc_.nodes[doc_.root];
    if (root.name != "VTKFile") return err(root, "the root element is <" + std::string(root.name) + ">, not <VTKFile>");
    auto type = attr(root, "type");
    if (!type) return err(root, "<VTKFile> has no type attribute");
    if (*type != "UnstructuredGrid")
        return err(root, "VTKFile type " + quote(*type) + " is not supported (only UnstructuredGrid)");
    if (auto bo = attr(root, "byte_order")) {
        if (*bo == "LittleEndian") order_ = std::endian::little;
        else if (*bo == "BigEndian") order_ = std::endian::big;
        else return err(root, "byte_order must be LittleEndian or BigEndian, got " + quote(*bo));
    }
    if (auto ht = attr(root, "header_type")) {
        if (*ht == "UInt32") header_size_ = 4;
        else if (*ht == "UInt64") header_size_ = 8;
        else return err(root, "header_type must be UInt32 or UInt64, got " + quote(*ht));
    }
    if (auto c = attr(root, "compressor"); c && !c->empty()) {
        if (*c != "vtkZLibDataCompressor")
            return err(root, "compressor " + quote(*c) + " is not supported (only vtkZLibDataCompressor)");
        compressed_ = true;
    }
    if (doc_.has_appended) {
        const XmlNode& ap = doc_.nodes[doc_.appended_node];
        auto enc = attr(ap, "encoding");
        if (!enc || *enc == "raw") appended_base64_ = false;
        else if (*enc == "base64") appended_base64_ = true;
        else return err(ap, "AppendedData encoding must be raw or base64, got " + quote(*enc));
    }
    return success();
}

Result<ArrayInfo> VtuParser::array_info(const XmlNode& n) const {
    ArrayInfo a;
    a.node = &n;
    a.name = attr(n, "Name").value_or("");
    auto type = attr(n, "type");
    if (!type) return err(n, "<DataArray> has no type attribute");
    if (*type == "String") {
        a.is_string = true;
    } else if (auto t = vtk::parse_xml_value_type(*type)) {
        a.type = *t;
    } else {
        return err(n, "DataArray '" + a.name + "' has unknown type " + quote(*type) +
                          " (expected Int8..Int64, UInt8..UInt64, Float32 or Float64)");
    }
    if (attr(n, "NumberOfComponents")) {
        PTVK_TRY(a.ncomp, uint_attr(n, "NumberOfComponents", 1u << 16));
        if (a.ncomp == 0) return err(n, "DataArray '" + a.name + "' has NumberOfComponents 0");
    }
    auto fmt = attr(n, "format");
    if (!fmt) return err(n, "DataArray '" + a.name + "' has no format attribute");
    if (*fmt == "ascii") a.format = Format::Ascii;
    else if (*fmt == "binary") a.format = Format::Binary;
    else if (*fmt == "appended") a.format = Format::Appended;
    else return err(n, "DataArray '" + a.name + "' has unknown format " + quote(*fmt) + " (ascii, binary, appended)");
    if (a.format == Format::Appended) {
        if (!doc_.has_appended) return err(n, "DataArray '" + a.name + "' is appended, but there is no <AppendedData>");
        PTVK_TRY(a.offset, uint_attr(n, "offset", std::numeric_limits<std::int64_t>::max()));
    }
    return a;
}

// The element's own text (child elements such as <InformationKey> skipped).
Result<std::string_view> VtuParser::node_text(const XmlNode& n, std::string& storage, std::size_t& line,
                                              std::size_t& file_offset) const {
    line = n.line;
    file_offset = 0;
    const TextSegment* only = nullptr;
    std::size_t nonblank = 0;
    for (const auto& seg : n.text) {
        const std::string_view t = data_.substr(seg.begin, seg.end - seg.begin);
        if (std::any_of(t.begin(), t.end(), [](char c) { return !is_space(c); })) {
            ++nonblank;
            if (!only) only = &seg;
        }
    }
    if (nonblank == 0) return std::string_view{};
    line = only->line;
    file_offset = only->begin;
    if (nonblank == 1) return data_.substr(only->begin, only->end - only->begin);
    storage.clear();
    for (const auto& seg : n.text) {
        storage.append(data_.substr(seg.begin, seg.end - seg.begin));
        storage.push_back(' ');
    }
    return std::string_view(storage);
}

std::uint64_t VtuParser::read_word(std::string_view bytes, std::size_t index) const {
    const char* p = bytes.data() + index * header_size_;
    if (header_size_ == 4) {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        if (order_ != std::endian::native) v = BinaryReader::byteswap_value(v);
        return v;
    }
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    if (order_ != std::endian::native) v = BinaryReader::byteswap_value(v);
    return v;
}

// Header, then data (decompressed if the file is compressed): exactly
// `nbytes` bytes.
Result<std::string_view> VtuParser::decode_payload(PayloadStream& ps, const ArrayInfo& a, std::uint64_t nbytes,
                                                   std::string& storage) {
    const std::string ctx = "DataArray '" + a.name + "' (line " + std::to_string(a.node->line) + ")";
    auto fail = [&](std::uint64_t local, const std::string& msg) {
        return Error::at_byte(name_, ps.file_offset(local), ctx + ": " + msg);
    };
    const std::uint64_t hs = header_size_;
    if (!compressed_) {
        PTVK_TRY(bool have_header, ps.ensure(hs, name_));
        if (!have_header) return fail(0, "the data ends inside its " + std::to_string(hs) + "-byte header");
        const std::uint64_t declared = read_word(ps.bytes(), 0);
        if (declared != nbytes)
            return fail(0, "the header declares " + std::to_string(declared) + " bytes, expected " +
                               std::to_string(nbytes));
        PTVK_TRY(bool have_data, ps.ensure(hs + nbytes, name_));
        if (!have_data)
            return fail(hs, "truncated: " + std::to_string(nbytes) + " bytes of data expected, only " +
                                std::to_string(ps.bytes().size() - hs) + " present");
        if (!ps.is_base64()) return ps.bytes().substr(hs, nbytes);
        storage = ps.take_decoded();
        return std::string_view(storage).substr(hs, nbytes);
    }
    // vtkZLibDataCompressor blocks (vtkXMLWriter::WriteCompressionHeader).
    PTVK_TRY(bool have3, ps.ensure(3 * hs, name_));
    if (!have3) return fail(0, "the data ends inside its compression header");
    const std::uint64_t nblocks = read_word(ps.bytes(), 0);
    const std::uint64_t block_size = read_word(ps.bytes(), 1);
    const std::uint64_t last_size = read_word(ps.bytes(), 2);
    if (nblocks > (ps.upper_bound() - 3 * hs) / hs)
        return fail(0, "the compression header declares " + std::to_string(nblocks) + " blocks, but only " +
                           std::to_string(ps.upper_bound()) + " bytes remain");
    const std::uint64_t header_bytes = (3 + nblocks) * hs;
    PTVK_TRY(bool have_header, ps.ensure(header_bytes, name_));
    if (!have_header) return fail(0, "the data ends inside its compression header");
    if (nblocks > 0 && block_size == 0) return fail(0, "the compression header declares a block size of 0");
    if (block_size > (std::uint64_t(1) << 40)) return fail(0, "the compression header declares an absurd block size");
    if (last_size > block_size) return fail(0, "the last block size exceeds the block size");
    std::uint64_t total = 0;
    if (nblocks > 0) {
        if (nblocks - 1 > std::numeric_limits<std::uint64_t>::max() / 2 / block_size)
            return fail(0, "the compression header's sizes overflow");
        total = (nblocks - 1) * block_size + (last_size ? last_size : block_size);
    }
    if (total != nbytes)
        return fail(0, "the compression header declares " + std::to_string(total) +
                           " uncompressed bytes, expected " + std::to_string(nbytes));
    std::vector<std::uint64_t> csize(nblocks);
    std::uint64_t csum = 0;
    for (std::size_t k = 0; k < nblocks; ++k) {
        csize[k] = read_word(ps.bytes(), 3 + k);
        csum += csize[k];
        if (csize[k] > ps.upper_bound() || csum > ps.upper_bound())
            return fail(0, "compressed block " + std::to_string(k) + " ends past the end of the file");
    }
    PTVK_TRY(bool have_data, ps.ensure(header_bytes + csum, name_));
    if (!have_data)
        return fail(header_bytes, "truncated: " + std::to_string(csum) + " bytes of compressed data expected, only " +
                                      std::to_string(ps.bytes().size() - header_bytes) + " present");
    // Decompression-bomb guards, checked before allocating: no block may
    // claim more than zlib can produce from its size, and the whole file
    // may not decompress to more than kZlibMaxRatio times its size.
    for (std::size_t k = 0; k < nblocks; ++k) {
        const std::uint64_t usize = (k + 1 == nblocks && last_size) ? last_size : block_size;
        if (usize > csize[k] * kZlibMaxRatio + 1024)
            return fail(header_bytes, "block " + std::to_string(k) + " claims " + std::to_string(usize) +
                                          " bytes from " + std::to_string(csize[k]) +
                                          " compressed bytes, more than zlib can produce");
    }
    if (nbytes > decompress_budget_)
        return fail(header_bytes, "the arrays decompress to more than " + std::to_string(kZlibMaxRatio) +
                                      " times the file size");
    decompress_budget_ -= nbytes;
    storage.assign(nbytes, '\0');
    const std::string_view all = ps.bytes();
    std::uint64_t src = header_bytes, dst = 0;
    for (std::size_t k = 0; k < nblocks; ++k) {
        const std::uint64_t usize = (k + 1 == nblocks && last_size) ? last_size : block_size;
        uLongf out_len = static_cast<uLongf>(usize);
        uLong in_len = static_cast<uLong>(csize[k]);
        // The output buffer is exactly the declared block size, so a block
        // that inflates to more stops with Z_BUF_ERROR instead of growing.
        const int rc = uncompress2(reinterpret_cast<Bytef*>(storage.data() + dst), &out_len,
                                   reinterpret_cast<const Bytef*>(all.data() + src), &in_len);
        if (rc != Z_OK) {
            const char* why = rc == Z_DATA_ERROR ? "corrupt zlib data"
                              : rc == Z_BUF_ERROR ? "does not fit the declared size, or is truncated"
                              : rc == Z_MEM_ERROR ? "out of memory"
                                                  : "zlib error";
            return fail(src, "block " + std::to_string(k) + ": " + why + " (declared " + std::to_string(usize) +
                                 " bytes)");
        }
        if (out_len != usize)
            return fail(src, "block " + std::to_string(k) + " decompressed to " + std::to_string(out_len) +
                                 " bytes, but the header declares " + std::to_string(usize));
        src += csize[k];
        dst += usize;
    }
    return std::string_view(storage);
}

Result<std::string_view> VtuParser::binary_bytes(const ArrayInfo& a, std::uint64_t count, std::string& storage) {
    const std::size_t size = vtk::value_size(a.type);
    if (count > (std::uint64_t(1) << 60) / size)
        return err(*a.node, "DataArray '" + a.name + "' is too large (" + std::to_string(count) + " values)");
    const std::uint64_t nbytes = count * size;
    if (a.format == Format::Binary) {
        std::string text_storage;
        std::size_t line = 0, offset = 0;
        PTVK_TRY(std::string_view text, node_text(*a.node, text_storage, line, offset));
        PayloadStream ps = PayloadStream::base64(text, offset);
        return decode_payload(ps, a, nbytes, storage);
    }
    const std::uint64_t payload_size = doc_.appended_end - doc_.appended_begin;
    if (a.offset > payload_size)
        return Error::at_byte(name_, doc_.appended_begin,
                              "DataArray '" + a.name + "' (line " + std::to_string(a.node->line) + "): offset " +
                                  std::to_string(a.offset) + " is past the end of the appended data (" +
                                  std::to_string(payload_size) + " bytes)");
    const std::string_view payload = data_.substr(doc_.appended_begin + a.offset, payload_size - a.offset);
    PayloadStream ps = appended_base64_ ? PayloadStream::base64(payload, doc_.appended_begin + a.offset)
                                        : PayloadStream::raw(payload, doc_.appended_begin + a.offset);
    return decode_payload(ps, a, nbytes, storage);
}

// ASCII array text: whitespace-separated numbers, line-counted for errors.
class AsciiValues {
public:
    AsciiValues(std::string_view text, std::size_t line) : t_(text), line_(line) {}
    std::string_view next() {
        while (pos_ < t_.size() && is_space(t_[pos_])) {
            if (t_[pos_] == '\n') ++line_;
            ++pos_;
        }
        const std::size_t start = pos_;
        while (pos_ < t_.size() && !is_space(t_[pos_])) ++pos_;
        return t_.substr(start, pos_ - start);
    }
    std::size_t line() const { return line_; }

private:
    std::string_view t_;
    std::size_t pos_ = 0;
    std::size_t line_;
};

Result<std::vector<double>> VtuParser::read_doubles(const ArrayInfo& a, std::uint64_t count, std::string_view what) {
    std::vector<double> out;
    if (a.format == Format::Ascii) {
        std::string storage;
        std::size_t line = 0, offset = 0;
        PTVK_TRY(std::string_view text, node_text(*a.node, storage, line, offset));
        if (count > (text.size() + 1) / 2)
            return err(*a.node, std::string(what) + ": " + std::to_string(count) +
                                    " values expected, but the text has " + std::to_string(text.size()) + " bytes");
        out.resize(count);
        AsciiValues vals(text, line);
        for (std::size_t i = 0; i < count; ++i) {
            const std::string_view tok = vals.next();
            if (tok.empty())
                return Error::at_line(name_, vals.line(), std::string(what) + ": only " + std::to_string(i) + " of " +
                                                              std::to_string(count) + " values");
            auto v = parse_double(tok);
            if (!v)
                return Error::at_line(name_, vals.line(), "expected a number for " + std::string(what) + " value " +
                                                              std::to_string(i) + ", got " + quote(tok));
            if (!std::isfinite(*v))
                return Error::at_line(name_, vals.line(), std::string(what) + " value " + std::to_string(i) +
                                                              " is not finite (" + quote(tok) + ")");
            out[i] = *v;
        }
        if (!vals.next().empty())
            return Error::at_line(name_, vals.line(), std::string(what) + ": more than the " + std::to_string(count) +
                                                          " values expected");
        return out;
    }
    std::string storage;
    PTVK_TRY(std::string_view bytes, binary_bytes(a, count, storage));
    out.resize(count);
    vtk::decode_doubles(bytes.data(), count, a.type, order_, out.data());
    for (std::size_t i = 0; i < count; ++i)
        if (!std::isfinite(out[i]))
            return err(*a.node, std::string(what) + " value " + std::to_string(i) + " is not finite");
    return out;
}

Result<std::vector<std::int64_t>> VtuParser::read_ints(const ArrayInfo& a, std::uint64_t count,
                                                       std::string_view what) {
    std::vector<std::int64_t> out;
    if (a.format == Format::Ascii) {
        std::string storage;
        std::size_t line = 0, offset = 0;
        PTVK_TRY(std::string_view text, node_text(*a.node, storage, line, offset));
        if (count > (text.size() + 1) / 2)
            return err(*a.node, std::string(what) + ": " + std::to_string(count) +
                                    " values expected, but the text has " + std::to_string(text.size()) + " bytes");
        out.resize(count);
        AsciiValues vals(text, line);
        for (std::size_t i = 0; i < count; ++i) {
            const std::string_view tok = vals.next();
            if (tok.empty())
                return Error::at_line(name_, vals.line(), std::string(what) + ": only " + std::to_string(i) + " of " +
                                                              std::to_string(count) + " values");
            auto v = parse_int(tok);
            if (!v)
                return Error::at_line(name_, vals.line(), "expected an integer for " + std::string(what) + " value " +
                                                              std::to_string(i) + ", got " + quote(tok));
            out[i] = *v;
        }
        if (!vals.next().empty())
            return Error::at_line(name_, vals.line(), std::string(what) + ": more than the " + std::to_string(count) +
                                                          " values expected");
        return out;
    }
    std::string storage;
    PTVK_TRY(std::string_view bytes, binary_bytes(a, count, storage));
    out.resize(count);
    const std::size_t bad = vtk::decode_ints(bytes.data(), count, a.type, order_, out.data());
    if (bad != count)
        return err(*a.node, std::string(what) + " value " + std::to_string(bad) + " is not an integer");
    return out;
}

Result<void> VtuParser::read_fields(const XmlNode& section, bool per_cell, std::uint64_t count,
                                    std::size_t piece_index) {
    std::size_t unnamed = 0;
    for (auto ci : section.children) {
        const XmlNode& n = doc_.nodes[ci];
        if (n.name != "DataArray") continue;
        PTVK_TRY(ArrayInfo a, array_info(n));
        if (a.is_string) continue;  // names, not numbers
        if (a.name.empty()) a.name = std::string(per_cell ? "cell_array_" : "point_array_") + std::to_string(unnamed++);
        if (count > (std::uint64_t(1) << 40))
            return err(n, "DataArray '" + a.name + "' has too many tuples");
        const std::string what = "DataArray '" + a.name + "'";
        PTVK_TRY(std::vector<double> v, read_doubles(a, count * a.ncomp, what));
        std::string fname = a.ncomp > 1 ? a.name + "_magnitude" : a.name;
        std::vector<double> mag = vtk::tuple_magnitudes(v, a.ncomp);
        // Arrays are matched across pieces by name; an array that is not in
        // every piece is dropped at the end, a repeated name in one section
        // keeps the first array.
        const std::string key = (per_cell ? "c:" : "p:") + fname;
        auto it = field_index_.find(key);
        if (it == field_index_.end()) {
            if (piece_index > 0) continue;
            it = field_index_.emplace(key, fields_.size()).first;
            fields_.push_back({fname, per_cell, {}, 0});
        }
        PendingField& f = fields_[it->second];
        if (f.pieces != piece_index) continue;
        f.values.insert(f.values.end(), mag.begin(), mag.end());
        ++f.pieces;
    }
    return success();
}

// Polyhedra (type 42): <Cells> also holds "faces" and "faceoffsets" (the
// end of each cell's face stream, -1 for other cells); the face streams are
// checked and attached by vtk::attach_vtu_faces.
Result<void> VtuParser::read_polyhedron_faces(const XmlNode& cells, vtk::CellArrays& cell_arrays) {
    if (std::find(cell_arrays.types.begin(), cell_arrays.types.end(), vtk::kPolyhedron) == cell_arrays.types.end())
        return success();
    const XmlNode* faces_n = nullptr;
    const XmlNode* offsets_n = nullptr;
    for (auto ci : cells.children) {
        const XmlNode& n = doc_.nodes[ci];
        if (n.name != "DataArray") continue;
        if (attr(n, "Name") == "faces") faces_n = &n;
        if (attr(n, "Name") == "faceoffsets") offsets_n = &n;
    }
    if (!faces_n || !offsets_n)
        return err(cells, "<Cells> holds polyhedra (VTK type 42) but no DataArray named '" +
                              std::string(!faces_n ? "faces" : "faceoffsets") + "'");
    PTVK_TRY(ArrayInfo fa, array_info(*faces_n));
    PTVK_TRY(ArrayInfo oa, array_info(*offsets_n));
    if (fa.is_string || oa.is_string) return err(cells, "the faces or faceoffsets DataArray has type String");
    PTVK_TRY(std::vector<std::int64_t> offsets, read_ints(oa, cell_arrays.cell_count(), "faceoffsets"));
    std::int64_t nfaces = 0;
    for (auto o : offsets) nfaces = std::max(nfaces, o);
    PTVK_TRY(std::vector<std::int64_t> faces, read_ints(fa, static_cast<std::uint64_t>(nfaces), "faces"));
    if (auto r = vtk::attach_vtu_faces(cell_arrays, std::move(faces), offsets); !r)
        return err(*offsets_n, r.error().message);
    return success();
}

Result<void> VtuParser::read_piece(const XmlNode& piece, std::size_t piece_index) {
    const std::uint64_t max_points = std::numeric_limits<std::uint32_t>::max() - 1 - mesh_.positions.size();
    PTVK_TRY(std::uint64_t np, uint_attr(piece, "NumberOfPoints", max_points));
    PTVK_TRY(std::uint64_t nc, uint_attr(piece, "NumberOfCells", std::uint64_t(1) << 40));
    const XmlNode* points = child(piece, "Points");
    if (!points && np > 0) return err(piece, "<Piece> has NumberOfPoints " + std::to_string(np) + " but no <Points>");
    const std::uint32_t base = static_cast<std::uint32_t>(mesh_.positions.size());
    if (np > 0) {
        const XmlNode* arr = child(*points, "DataArray");
        if (!arr) return err(*points, "<Points> has no <DataArray>");
        PTVK_TRY(ArrayInfo a, array_info(*arr));
        if (a.is_string) return err(*arr, "the Points DataArray has type String");
        if (a.ncomp != 3)
            return err(*arr, "the Points DataArray has " + std::to_string(a.ncomp) + " components, not 3");
        PTVK_TRY(std::vector<double> xyz, read_doubles(a, np * 3, "Points"));
        mesh_.positions.reserve(mesh_.positions.size() + np);
        for (std::size_t i = 0; i < np; ++i) mesh_.positions.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    }
    const XmlNode* cells = child(piece, "Cells");
    if (!cells && nc > 0) return err(piece, "<Piece> has NumberOfCells " + std::to_string(nc) + " but no <Cells>");
    if (nc > 0) {
        const XmlNode* conn_n = nullptr;
        const XmlNode* off_n = nullptr;
        const XmlNode* types_n = nullptr;
        for (auto ci : cells->children) {
            const XmlNode& n = doc_.nodes[ci];
            if (n.name != "DataArray") continue;
            auto nm = attr(n, "Name");
            if (nm == "connectivity") conn_n = &n;
            else if (nm == "offsets") off_n = &n;
            else if (nm == "types") types_n = &n;
        }
        if (!conn_n || !off_n || !types_n)
            return err(*cells, std::string("<Cells> has no DataArray named '") +
                                   (!conn_n ? "connectivity" : !off_n ? "offsets" : "types") + "'");
        PTVK_TRY(ArrayInfo oa, array_info(*off_n));
        PTVK_TRY(ArrayInfo ca, array_info(*conn_n));
        PTVK_TRY(ArrayInfo ta, array_info(*types_n));
        if (oa.is_string || ca.is_string || ta.is_string) return err(*cells, "a <Cells> DataArray has type String");
        vtk::CellArrays cell_arrays;
        {
            PTVK_TRY(std::vector<std::int64_t> ends, read_ints(oa, nc, "offsets"));
            cell_arrays.offsets.resize(nc + 1);
            cell_arrays.offsets[0] = 0;
            for (std::size_t i = 0; i < nc; ++i) {
                // Each offset is where cell i ends in the connectivity.
                if (ends[i] < 0 || static_cast<std::uint64_t>(ends[i]) < cell_arrays.offsets[i])
                    return err(*off_n, "offsets value " + std::to_string(i) + " (" + std::to_string(ends[i]) +
                                           ") is negative or below the previous one");
                cell_arrays.offsets[i + 1] = static_cast<std::uint64_t>(ends[i]);
            }
        }
        PTVK_TRY(cell_arrays.connectivity, read_ints(ca, cell_arrays.offsets.back(), "connectivity"));
        PTVK_TRY(cell_arrays.types, read_ints(ta, nc, "types"));
        for (std::size_t c = 0; c < nc; ++c)
            if (auto r = vtk::check_cell_type(cell_arrays.types[c], c); !r) return err(*types_n, r.error().message);
        PTVK_CHECK_OK(read_polyhedron_faces(*cells, cell_arrays));
        if (auto r = vtk::cells_to_tets(cell_arrays, mesh_.positions, np, base, opts_.higher_order, mesh_.tets, conv_);
            !r)
            return err(*conn_n, r.error().message);
    }
    if (const XmlNode* pd = child(piece, "PointData")) PTVK_CHECK_OK(read_fields(*pd, false, np, piece_index));
    if (const XmlNode* cd = child(piece, "CellData")) PTVK_CHECK_OK(read_fields(*cd, true, nc, piece_index));
    return success();
}

Result<TetMesh> VtuParser::parse() {
    {
        XmlTokenizer tok(name_, data_);
        PTVK_TRY(doc_, tok.run());
    }
    PTVK_CHECK_OK(read_root());
    const XmlNode& root = doc_.nodes[doc_.root];
    const XmlNode* grid = child(root, "UnstructuredGrid");
    if (!grid) return err(root, "<VTKFile> has no <UnstructuredGrid>");
    std::size_t npieces = 0;
    for (auto ci : grid->children)
        if (doc_.nodes[ci].name == "Piece") PTVK_CHECK_OK(read_piece(doc_.nodes[ci], npieces++));
    if (npieces == 0) return err(*grid, "<UnstructuredGrid> has no <Piece>");
    if (mesh_.tets.empty())
        return Error::in_file(name_, "no 3D cells (" + std::to_string(conv_.skipped_cells) +
                                         " cells of lower dimension were skipped), so there are zero tetrahedra");
    conv_.derived.finish(mesh_);  // vertices added by the cell splits
    vtk::ScalarNamer namer;
    for (auto& f : fields_) {
        if (f.pieces != npieces) continue;  // an array missing from some piece
        if (!f.per_cell) conv_.derived.extend(f.values);
        if (f.per_cell) {
            auto per_tet = vtk::cell_values_to_tets(f.values, conv_.cell_first_tet, mesh_.tets.size());
            std::vector<double> at_points = cell_to_point(mesh_, per_tet);
            mesh_.scalars.push_back({namer.unique(f.name), std::move(at_points)});
        } else {
            mesh_.scalars.push_back({namer.unique(f.name), std::move(f.values)});
        }
    }
    PTVK_CHECK_OK(finish_loaded_mesh(mesh_, name_, opts_));
    return std::move(mesh_);
}

}  // namespace

Result<TetMesh> parse_vtu(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    VtuParser p(name, data, opts);
    return p.parse();
}

}  // namespace ptvk
