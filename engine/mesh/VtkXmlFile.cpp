// The VTK XML file and DataArray decoding of VtkXmlFile.hpp.
#include "mesh/VtkXmlFile.hpp"

#include "core/TextReader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace ptvk {

namespace {

std::string type_list(std::initializer_list<std::string_view> accepted) {
    std::string s;
    for (auto t : accepted) s += (s.empty() ? "" : ", ") + std::string(t);
    return s;
}

}  // namespace

VtkXmlFile::VtkXmlFile(const std::string& name, std::string_view data)
    : name_(name), data_(data), decoder_(name, data.size(), {}) {}

Result<VtkXmlFile> VtkXmlFile::parse(const std::string& name, std::string_view data,
                                     std::initializer_list<std::string_view> accepted) {
    VtkXmlFile f(name, data);
    XmlLimits limits;
    limits.opaque_element = "AppendedData";
    PTVK_TRY(f.doc_, parse_xml(f.name_, data, limits));
    PTVK_CHECK_OK(f.read_root(accepted));
    return f;
}

Result<std::uint64_t> VtkXmlFile::uint_attr(const XmlNode& n, std::string_view key, std::uint64_t max) const {
    auto v = xml_attr(n, key);
    if (!v) return err(n, "<" + std::string(n.name) + "> has no " + std::string(key) + " attribute");
    auto i = parse_int(*v);
    if (!i || *i < 0) return err(n, std::string(key) + " must be a non-negative integer, got " + quote_token(*v));
    if (static_cast<std::uint64_t>(*i) > max)
        return err(n, std::string(key) + " " + std::to_string(*i) + " is too large (at most " + std::to_string(max) +
                          ")");
    return static_cast<std::uint64_t>(*i);
}

Result<void> VtkXmlFile::read_root(std::initializer_list<std::string_view> accepted) {
    const XmlNode& root = doc_.root_node();
    if (root.name != "VTKFile") return err(root, "the root element is <" + std::string(root.name) + ">, not <VTKFile>");
    auto type = xml_attr(root, "type");
    if (!type) return err(root, "<VTKFile> has no type attribute");
    if (std::find(accepted.begin(), accepted.end(), *type) == accepted.end())
        return err(root, "VTKFile type " + quote_token(*type) + " is not supported (only " + type_list(accepted) + ")");
    type_ = *type;
    PayloadEncoding enc;
    if (auto bo = xml_attr(root, "byte_order")) {
        if (*bo == "LittleEndian") enc.order = std::endian::little;
        else if (*bo == "BigEndian") enc.order = std::endian::big;
        else return err(root, "byte_order must be LittleEndian or BigEndian, got " + quote_token(*bo));
    }
    if (auto ht = xml_attr(root, "header_type")) {
        if (*ht == "UInt32") enc.header_size = 4;
        else if (*ht == "UInt64") enc.header_size = 8;
        else return err(root, "header_type must be UInt32 or UInt64, got " + quote_token(*ht));
    }
    if (auto c = xml_attr(root, "compressor"); c && !c->empty()) {
        if (*c != "vtkZLibDataCompressor")
            return err(root, "compressor " + quote_token(*c) + " is not supported (only vtkZLibDataCompressor)");
        enc.compressed = true;
    }
    if (doc_.has_opaque) {
        const XmlNode& ap = doc_.nodes[doc_.opaque_node];
        auto e = xml_attr(ap, "encoding");
        if (!e || *e == "raw") appended_base64_ = false;
        else if (*e == "base64") appended_base64_ = true;
        else return err(ap, "AppendedData encoding must be raw or base64, got " + quote_token(*e));
    }
    decoder_ = PayloadDecoder(name_, data_.size(), enc);
    return success();
}

Result<DataArrayInfo> VtkXmlFile::array_info(const XmlNode& n) const {
    DataArrayInfo a;
    a.node = &n;
    a.name = xml_attr(n, "Name").value_or("");
    auto type = xml_attr(n, "type");
    if (!type) return err(n, "<" + std::string(n.name) + "> has no type attribute");
    if (*type == "String") {
        a.is_string = true;
    } else if (auto t = parse_xml_value_type(*type)) {
        a.type = *t;
    } else {
        return err(n, "DataArray '" + a.name + "' has unknown type " + quote_token(*type) +
                          " (expected Int8..Int64, UInt8..UInt64, Float32 or Float64)");
    }
    if (xml_attr(n, "NumberOfComponents")) {
        PTVK_TRY(a.ncomp, uint_attr(n, "NumberOfComponents", 1u << 16));
        if (a.ncomp == 0) return err(n, "DataArray '" + a.name + "' has NumberOfComponents 0");
    }
    if (n.name == "PDataArray") return a;  // a parallel header's declaration carries no data
    auto fmt = xml_attr(n, "format");
    if (!fmt) return err(n, "DataArray '" + a.name + "' has no format attribute");
    if (*fmt == "ascii") a.format = DataArrayFormat::Ascii;
    else if (*fmt == "binary") a.format = DataArrayFormat::Binary;
    else if (*fmt == "appended") a.format = DataArrayFormat::Appended;
    else return err(n, "DataArray '" + a.name + "' has unknown format " + quote_token(*fmt) + " (ascii, binary, appended)");
    if (a.format == DataArrayFormat::Appended) {
        if (!doc_.has_opaque) return err(n, "DataArray '" + a.name + "' is appended, but there is no <AppendedData>");
        PTVK_TRY(a.offset, uint_attr(n, "offset", std::numeric_limits<std::int64_t>::max()));
    }
    return a;
}

// The element's own text (child elements such as <InformationKey> skipped).
Result<std::string_view> VtkXmlFile::node_text(const XmlNode& n, std::string& storage, std::size_t& line,
                                               std::size_t& file_offset) const {
    line = n.line;
    file_offset = 0;
    const XmlTextSegment* only = nullptr;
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

Result<std::string_view> VtkXmlFile::binary_bytes(const DataArrayInfo& a, std::uint64_t count, std::string& storage) {
    const std::size_t size = value_size(a.type);
    if (count > (std::uint64_t(1) << 60) / size)
        return err(*a.node, "DataArray '" + a.name + "' is too large (" + std::to_string(count) + " values)");
    const std::uint64_t nbytes = count * size;
    const std::string context = "DataArray '" + a.name + "' (line " + std::to_string(a.node->line) + ")";
    if (a.format == DataArrayFormat::Binary) {
        std::string text_storage;
        std::size_t line = 0, offset = 0;
        PTVK_TRY(std::string_view text, node_text(*a.node, text_storage, line, offset));
        PayloadStream ps = PayloadStream::base64(text, offset);
        return decoder_.decode(ps, nbytes, context, storage);
    }
    const std::uint64_t payload_size = doc_.opaque_end - doc_.opaque_begin;
    if (a.offset > payload_size)
        return Error::at_byte(name_, doc_.opaque_begin,
                              "DataArray '" + a.name + "' (line " + std::to_string(a.node->line) + "): offset " +
                                  std::to_string(a.offset) + " is past the end of the appended data (" +
                                  std::to_string(payload_size) + " bytes)");
    const std::string_view payload = data_.substr(doc_.opaque_begin + a.offset, payload_size - a.offset);
    PayloadStream ps = appended_base64_ ? PayloadStream::base64(payload, doc_.opaque_begin + a.offset)
                                        : PayloadStream::raw(payload, doc_.opaque_begin + a.offset);
    return decoder_.decode(ps, nbytes, context, storage);
}

// The text of an ascii array, checked to be long enough for `count` values
// (each takes at least two bytes but the last) before anything is allocated.
Result<std::string_view> VtkXmlFile::ascii_text(const DataArrayInfo& a, std::uint64_t count, std::string_view what,
                                                std::string& storage, std::size_t& line) const {
    std::size_t offset = 0;
    PTVK_TRY(std::string_view text, node_text(*a.node, storage, line, offset));
    if (count > (text.size() + 1) / 2)
        return err(*a.node, std::string(what) + ": " + std::to_string(count) + " values expected, but the text has " +
                                std::to_string(text.size()) + " bytes");
    return text;
}

template <class T>
Result<std::vector<T>> VtkXmlFile::ascii_values(const DataArrayInfo& a, std::uint64_t count, std::string_view what,
                                                bool finite_only) const {
    std::string storage;
    std::size_t line = 0;
    PTVK_TRY(std::string_view text, ascii_text(a, count, what, storage, line));
    std::vector<T> out(count);
    Tokenizer vals(text, line);
    for (std::size_t i = 0; i < count; ++i) {
        const std::string_view tok = vals.next_token();
        if (tok.empty())
            return Error::at_line(name_, vals.line(), std::string(what) + ": only " + std::to_string(i) + " of " +
                                                          std::to_string(count) + " values");
        const std::optional<T> v = parse_number<T>(tok);
        if (!v)
            return Error::at_line(name_, vals.line(), "expected " + std::string(number_kind<T>()) + " for " +
                                                          std::string(what) + " value " + std::to_string(i) +
                                                          ", got " + quote_token(tok));
        if constexpr (std::is_same_v<T, double>)
            if (finite_only && !std::isfinite(*v))
                return Error::at_line(name_, vals.line(), std::string(what) + " value " + std::to_string(i) +
                                                              " is not finite (" + quote_token(tok) + ")");
        out[i] = *v;
    }
    if (!vals.next_token().empty())
        return Error::at_line(name_, vals.line(), std::string(what) + ": more than the " + std::to_string(count) +
                                                      " values expected");
    return out;
}

template <class T>
Result<std::vector<T>> VtkXmlFile::read_values(const DataArrayInfo& a, std::uint64_t count, std::string_view what,
                                               bool finite_only) {
    if (a.format == DataArrayFormat::Ascii) return ascii_values<T>(a, count, what, finite_only);
    std::string storage;
    PTVK_TRY(std::string_view bytes, binary_bytes(a, count, storage));
    std::vector<T> out(count);
    const std::endian order = decoder_.encoding().order;
    if constexpr (std::is_same_v<T, double>) {
        decode_doubles(bytes.data(), count, a.type, order, out.data());
        for (std::size_t i = 0; finite_only && i < count; ++i)
            if (!std::isfinite(out[i]))
                return err(*a.node, std::string(what) + " value " + std::to_string(i) + " is not finite");
    } else {
        const std::size_t bad = decode_ints(bytes.data(), count, a.type, order, out.data());
        if (bad != count)
            return err(*a.node, std::string(what) + " value " + std::to_string(bad) + " is not an integer");
    }
    return out;
}

template Result<std::vector<double>> VtkXmlFile::read_values<double>(const DataArrayInfo&, std::uint64_t,
                                                                     std::string_view, bool);
template Result<std::vector<std::int64_t>> VtkXmlFile::read_values<std::int64_t>(const DataArrayInfo&, std::uint64_t,
                                                                                 std::string_view, bool);

}  // namespace ptvk
