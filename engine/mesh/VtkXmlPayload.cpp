// The decoder of VtkXmlPayload.hpp.
#include "mesh/VtkXmlPayload.hpp"

#include "core/BinaryReader.hpp"
#include "mesh/Base64.hpp"

#include <zlib.h>

#include <cstring>
#include <limits>
#include <vector>

namespace ptvk {

PayloadStream PayloadStream::raw(std::string_view bytes, std::uint64_t file_offset) {
    PayloadStream p;
    p.raw_ = bytes;
    p.file_offset_ = file_offset;
    return p;
}

PayloadStream PayloadStream::base64(std::string_view text, std::uint64_t file_offset) {
    PayloadStream p;
    p.is_base64_ = true;
    p.text_ = text;
    p.file_offset_ = file_offset;
    return p;
}

Result<bool> PayloadStream::ensure(std::uint64_t n, const std::string& name) {
    if (!is_base64_) return n <= raw_.size();
    PTVK_CHECK_OK(decode_base64_append(text_, text_pos_, n, decoded_, name, file_offset_));
    return n <= decoded_.size();
}

PayloadDecoder::PayloadDecoder(const std::string& name, std::uint64_t file_size, PayloadEncoding enc)
    : name_(name), enc_(enc), budget_(file_size * kZlibMaxRatio + (1u << 20)) {}

std::uint64_t PayloadDecoder::read_word(std::string_view bytes, std::size_t index) const {
    const char* p = bytes.data() + index * enc_.header_size;
    if (enc_.header_size == 4) {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        if (enc_.order != std::endian::native) v = BinaryReader::byteswap_value(v);
        return v;
    }
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    if (enc_.order != std::endian::native) v = BinaryReader::byteswap_value(v);
    return v;
}

Result<std::string_view> PayloadDecoder::decode(PayloadStream& ps, std::uint64_t nbytes, const std::string& context,
                                                std::string& storage) {
    return enc_.compressed ? decode_zlib(ps, nbytes, context, storage) : decode_plain(ps, nbytes, context, storage);
}

// Uncompressed: one header word, the byte count, then the bytes.
Result<std::string_view> PayloadDecoder::decode_plain(PayloadStream& ps, std::uint64_t nbytes,
                                                     const std::string& context, std::string& storage) {
    auto fail = [&](std::uint64_t local, const std::string& msg) {
        return Error::at_byte(name_, ps.file_offset(local), context + ": " + msg);
    };
    const std::uint64_t hs = enc_.header_size;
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

Result<std::string_view> PayloadDecoder::decode_zlib(PayloadStream& ps, std::uint64_t nbytes,
                                                    const std::string& context, std::string& storage) {
    auto fail = [&](std::uint64_t local, const std::string& msg) {
        return Error::at_byte(name_, ps.file_offset(local), context + ": " + msg);
    };
    const std::uint64_t hs = enc_.header_size;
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
    if (nbytes > budget_)
        return fail(header_bytes, "the arrays decompress to more than " + std::to_string(kZlibMaxRatio) +
                                      " times the file size");
    budget_ -= nbytes;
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


}  // namespace ptvk
