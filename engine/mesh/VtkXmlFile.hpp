// VtkXmlFile: one parsed VTK XML file (Kitware's "VTK File Formats", XML
// section): the element tree, the <VTKFile> attributes that say how its
// arrays are encoded (byte_order, header_type, compressor, the
// <AppendedData> encoding) and the decoding of its <DataArray>s in every
// form: ascii, inline base64 "binary", appended raw or base64, each
// optionally zlib-compressed, of every scalar type. The dataset readers
// (.vtu .vts .vtr .vti and the parallel .p* headers) are built on it.
// Private to engine/mesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/VtkCells.hpp"
#include "mesh/VtkXmlPayload.hpp"
#include "mesh/XmlTokenizer.hpp"

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

enum class DataArrayFormat { Ascii, Binary, Appended };

struct DataArrayInfo {
    const XmlNode* node = nullptr;
    std::string name;
    ValueType type = ValueType::Float32;
    bool is_string = false;
    std::uint64_t ncomp = 1;
    DataArrayFormat format = DataArrayFormat::Ascii;
    std::uint64_t offset = 0;  // appended only
};

class VtkXmlFile {
public:
    // Tokenizes `data` and reads <VTKFile>: its type must be one of
    // `accepted` (the error lists them), the encoding attributes valid.
    static Result<VtkXmlFile> parse(const std::string& name, std::string_view data,
                                    std::initializer_list<std::string_view> accepted);

    const std::string& name() const { return name_; }
    const XmlDocument& doc() const { return doc_; }
    const XmlNode& root() const { return doc_.root_node(); }
    const std::string& type() const { return type_; }  // <VTKFile type=...>

    // An error at the element's line.
    Error err(const XmlNode& n, std::string_view msg) const { return Error::at_line(name_, n.line, msg); }
    const XmlNode* child(const XmlNode& n, std::string_view tag) const { return doc_.child(n, tag); }
    // A required non-negative integer attribute, at most `max`.
    Result<std::uint64_t> uint_attr(const XmlNode& n, std::string_view key, std::uint64_t max) const;

    Result<DataArrayInfo> array_info(const XmlNode& n) const;
    // Exactly `count` values of T (double or std::int64_t); `what` names
    // the array in errors. Doubles must be finite when `finite_only`
    // (coordinates); a data array may hold NaN or Inf, which only the
    // selected scalar refuses (TetMesh::validate, MeshLoadOptions::non_finite).
    // Integers must be exact (no fraction, within int64).
    template <class T>
    Result<std::vector<T>> read_values(const DataArrayInfo& a, std::uint64_t count, std::string_view what,
                                       bool finite_only = true);

private:
    VtkXmlFile(const std::string& name, std::string_view data);
    Result<void> read_root(std::initializer_list<std::string_view> accepted);
    Result<std::string_view> node_text(const XmlNode& n, std::string& storage, std::size_t& line,
                                       std::size_t& file_offset) const;
    Result<std::string_view> binary_bytes(const DataArrayInfo& a, std::uint64_t count, std::string& storage);
    Result<std::string_view> ascii_text(const DataArrayInfo& a, std::uint64_t count, std::string_view what,
                                        std::string& storage, std::size_t& line) const;
    template <class T>
    Result<std::vector<T>> ascii_values(const DataArrayInfo& a, std::uint64_t count, std::string_view what,
                                        bool finite_only) const;

    std::string name_;
    std::string_view data_;
    XmlDocument doc_;
    std::string type_;
    bool appended_base64_ = false;
    PayloadDecoder decoder_;
};

}  // namespace ptvk
