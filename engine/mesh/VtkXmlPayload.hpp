// VtkXmlPayload: the binary form of one VTK XML DataArray, after Kitware's
// "VTK File Formats" (XML section, "binary" and "appended" data) and what
// vtkXMLWriter writes.
//
// A binary DataArray (inline base64 or appended) starts with a header of
// header_type words (UInt32 or UInt64, in the file's byte order):
// uncompressed, the byte count of the data; compressed
// (vtkZLibDataCompressor), [nblocks, block size, last block size,
// compressed size of each block], then the zlib blocks back to back. In
// appended base64 the offset counts encoded characters; in appended raw it
// counts bytes.
#pragma once

#include "core/Result.hpp"

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>

namespace ptvk {

// The bytes of one binary DataArray, from its header on: a window of the
// file (raw appended data) or base64 text decoded on demand.
class PayloadStream {
public:
    static PayloadStream raw(std::string_view bytes, std::uint64_t file_offset);
    static PayloadStream base64(std::string_view text, std::uint64_t file_offset);

    // Makes the first n bytes available; false if the payload is shorter.
    Result<bool> ensure(std::uint64_t n, const std::string& name);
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

struct PayloadEncoding {
    std::endian order = std::endian::little;
    std::size_t header_size = 4;  // UInt32 or UInt64 header words
    bool compressed = false;      // vtkZLibDataCompressor
};

// Decodes the payloads of one file. It holds the file's decompression
// budget: deflate cannot expand data by more than about 1032:1 (258-byte
// matches coded in 2 bits), so all the arrays of a file together may not
// decompress to more than kZlibMaxRatio times its size.
class PayloadDecoder {
public:
    static constexpr std::uint64_t kZlibMaxRatio = 1100;

    PayloadDecoder(const std::string& name, std::uint64_t file_size, PayloadEncoding enc);

    // Header, then data (decompressed if the file is compressed): exactly
    // `nbytes` bytes, in `storage` or a window of the file. `context` names
    // the array in errors ("DataArray 'T' (line 6)").
    Result<std::string_view> decode(PayloadStream& ps, std::uint64_t nbytes, const std::string& context,
                                    std::string& storage);
    const PayloadEncoding& encoding() const { return enc_; }

private:
    std::uint64_t read_word(std::string_view bytes, std::size_t index) const;
    Result<std::string_view> decode_plain(PayloadStream& ps, std::uint64_t nbytes, const std::string& context,
                                          std::string& storage);
    Result<std::string_view> decode_zlib(PayloadStream& ps, std::uint64_t nbytes, const std::string& context,
                                         std::string& storage);

    std::string name_;
    PayloadEncoding enc_;
    std::uint64_t budget_ = 0;
};

}  // namespace ptvk
