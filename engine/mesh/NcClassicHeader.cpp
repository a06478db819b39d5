// The grammar walked here is the netCDF classic format specification
// (Unidata, "The NetCDF Classic and 64-bit Offset Format"; CDF-5 as its
// extension), all integers big-endian:
//
//   header    = magic numrecs dim_list gatt_list var_list
//   magic     = 'C' 'D' 'F' version            version 1, 2 or 5
//   numrecs   = 4 bytes (8 in CDF-5)
//   *_list    = ABSENT (two zero words) | tag nelems [item ...]
//               tags: 0x0A dimensions, 0x0B variables, 0x0C attributes
//   nelems    = 4 bytes (8 in CDF-5)
//   name      = nelems chars, padded to a multiple of 4
//   dim       = name dim_length                  dim_length: nelems-sized
//   attr      = name nc_type nelems values       values padded to 4
//   var       = name nelems [dimid ...] vatt_list nc_type vsize begin
//               dimid and vsize nelems-sized; begin 4 bytes in CDF-1, else 8
//   A dimension of length 0 is the unlimited (record) one; only a
//   variable's first dimension may be it.
#include "mesh/NcClassicHeader.hpp"

#include <cstdint>
#include <vector>

namespace ptvk {
namespace {

class HeaderWalk {
public:
    HeaderWalk(const std::string& name, std::string_view d) : name_(name), d_(d), cdf5_(d[3] == 5) {
        pos_ = 4;
    }

    Result<void> walk() {
        PTVK_CHECK_OK(skip(cdf5_ ? 8 : 4, "numrecs"));
        PTVK_CHECK_OK(list(0x0A, "dimension"));
        PTVK_CHECK_OK(list(0x0C, "global attribute"));
        return list(0x0B, "variable");
    }

private:
    Error fail(const std::string& what) const {
        return Error::at_byte(name_, pos_, "netCDF header: " + what + " (the file has " +
                                               std::to_string(d_.size()) + " bytes; truncated or damaged?)");
    }

    Result<std::uint64_t> word(std::size_t bytes, const char* what) {
        if (d_.size() - pos_ < bytes) return fail(std::string("ends inside ") + what);
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(d_[pos_ + i]);
        pos_ += bytes;
        return v;
    }
    Result<std::uint64_t> count(const char* what) { return word(cdf5_ ? 8 : 4, what); }

    Result<void> skip(std::uint64_t bytes, const std::string& what) {
        if (bytes > d_.size() - pos_)
            return fail(what + " declares " + std::to_string(bytes) + " bytes, more than the " +
                        std::to_string(d_.size() - pos_) + " that remain");
        pos_ += static_cast<std::size_t>(bytes);
        return success();
    }

    static std::uint64_t padded(std::uint64_t n) { return (n + 3) / 4 * 4; }

    Result<void> name(const char* what) {
        PTVK_TRY(const std::uint64_t len, count(what));
        // Checked before padding: a CDF-5 length near 2^64 would wrap.
        if (len > d_.size() - pos_)
            return fail(std::string(what) + " name declares " + std::to_string(len) + " bytes, more than the " +
                        std::to_string(d_.size() - pos_) + " that remain");
        return skip(padded(len), std::string(what) + " name");
    }

    // Items of a list need at least `min_bytes` each, so `n` of them must fit.
    Result<void> check_items(std::uint64_t n, std::uint64_t min_bytes, const std::string& what) {
        if (n > (d_.size() - pos_) / min_bytes)
            return fail(std::to_string(n) + " " + what + "s declared, more than the remaining " +
                        std::to_string(d_.size() - pos_) + " bytes can hold");
        return success();
    }

    // The byte size of an nc_type: 1..6 in every version, 7..11 in CDF-5.
    Result<std::uint64_t> type_size(const char* what) {
        PTVK_TRY(const std::uint64_t type, word(4, what));
        switch (type) {
            case 1: case 2: return 1;  // byte, char
            case 3: return 2;          // short
            case 4: case 5: return 4;  // int, float
            case 6: return 8;          // double
            case 7: if (cdf5_) return 1; break;           // ubyte
            case 8: if (cdf5_) return 2; break;           // ushort
            case 9: if (cdf5_) return 4; break;           // uint
            case 10: case 11: if (cdf5_) return 8; break;  // int64, uint64
            default: break;
        }
        return fail(std::string(what) + " " + std::to_string(type) + " is not a netCDF type of this version");
    }

    Result<void> attribute() {
        PTVK_CHECK_OK(name("attribute"));
        PTVK_TRY(const std::uint64_t size, type_size("attribute type"));
        PTVK_TRY(const std::uint64_t n, count("attribute length"));
        if (n > (d_.size() - pos_) / size) return fail("attribute of " + std::to_string(n) + " values does not fit");
        return skip(padded(n * size), "attribute values");
    }

    Result<void> variable() {
        PTVK_CHECK_OK(name("variable"));
        PTVK_TRY(const std::uint64_t ndims, count("variable rank"));
        const std::uint64_t id_bytes = cdf5_ ? 8 : 4;
        PTVK_CHECK_OK(check_items(ndims, id_bytes, "variable dimension id"));
        // Only a variable's first dimension may be the record (length 0,
        // unlimited) one. netCDF 4.9.0 divides by a later zero length in
        // NC_check_vlen (SIGFPE; fuzz_exodus found it), so refuse it here.
        for (std::uint64_t k = 0; k < ndims; ++k) {
            PTVK_TRY(const std::uint64_t id, word(id_bytes, "a dimension id"));
            if (id >= dim_lengths_.size())
                return fail("variable dimension id " + std::to_string(id) + " names no dimension (there are " +
                            std::to_string(dim_lengths_.size()) + ")");
            if (k > 0 && dim_lengths_[static_cast<std::size_t>(id)] == 0)
                return fail("variable dimension " + std::to_string(k) +
                            " is the unlimited dimension, which only a first dimension may be");
        }
        PTVK_CHECK_OK(list(0x0C, "variable attribute"));
        // netCDF 4.9.0 divides by the type's size (NC_check_vlen): a bad
        // type is a SIGFPE there.
        PTVK_TRY(const std::uint64_t size, type_size("variable type"));
        (void)size;
        PTVK_CHECK_OK(skip(id_bytes, "variable size"));
        return skip(d_[3] == 1 ? 4 : 8, "variable offset");
    }

    Result<void> list(std::uint64_t tag, const char* what) {
        PTVK_TRY(const std::uint64_t t, word(4, "a list tag"));
        PTVK_TRY(const std::uint64_t n, count("a list length"));
        if (t == 0 && n == 0) return success();  // ABSENT
        if (t != tag) return fail(std::string("expected the ") + what + " list tag");
        // The smallest item is a dimension: empty name word and a length.
        PTVK_CHECK_OK(check_items(n, 8, what));
        for (std::uint64_t i = 0; i < n; ++i) {
            if (tag == 0x0A) {
                PTVK_CHECK_OK(name("dimension"));
                PTVK_TRY(const std::uint64_t len, count("dimension length"));
                dim_lengths_.push_back(len);
            } else if (tag == 0x0C) {
                PTVK_CHECK_OK(attribute());
            } else {
                PTVK_CHECK_OK(variable());
            }
        }
        return success();
    }

    const std::string& name_;
    std::string_view d_;
    bool cdf5_;
    std::size_t pos_ = 0;
    std::vector<std::uint64_t> dim_lengths_;  // bounded: each dimension took >= 8 header bytes
};

}  // namespace

Result<void> check_classic_header(const std::string& name, std::string_view data) {
    return HeaderWalk(name, data).walk();
}

}  // namespace ptvk
