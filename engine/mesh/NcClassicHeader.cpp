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
#include "mesh/NcClassicHeader.hpp"

#include <cstdint>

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
        return skip(padded(len), std::string(what) + " name");
    }

    // Items of a list need at least `min_bytes` each, so `n` of them must fit.
    Result<void> check_items(std::uint64_t n, std::uint64_t min_bytes, const std::string& what) {
        if (n > (d_.size() - pos_) / min_bytes)
            return fail(std::to_string(n) + " " + what + "s declared, more than the remaining " +
                        std::to_string(d_.size() - pos_) + " bytes can hold");
        return success();
    }

    Result<void> attribute() {
        PTVK_CHECK_OK(name("attribute"));
        PTVK_TRY(const std::uint64_t type, word(4, "attribute type"));
        std::uint64_t size = 0;
        switch (type) {
            case 1: case 2: case 7: size = 1; break;  // byte, char, ubyte
            case 3: case 8: size = 2; break;          // short, ushort
            case 4: case 5: case 9: size = 4; break;  // int, float, uint
            case 6: case 10: case 11: size = 8; break;  // double, int64, uint64
            default: return fail("attribute type " + std::to_string(type) + " is not a netCDF type");
        }
        PTVK_TRY(const std::uint64_t n, count("attribute length"));
        if (n > (d_.size() - pos_) / size) return fail("attribute of " + std::to_string(n) + " values does not fit");
        return skip(padded(n * size), "attribute values");
    }

    Result<void> variable() {
        PTVK_CHECK_OK(name("variable"));
        PTVK_TRY(const std::uint64_t ndims, count("variable rank"));
        const std::uint64_t id_bytes = cdf5_ ? 8 : 4;
        PTVK_CHECK_OK(check_items(ndims, id_bytes, "variable dimension id"));
        PTVK_CHECK_OK(skip(ndims * id_bytes, "variable dimension ids"));
        PTVK_CHECK_OK(list(0x0C, "variable attribute"));
        PTVK_CHECK_OK(skip(4, "variable type"));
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
                PTVK_CHECK_OK(skip(cdf5_ ? 8 : 4, "dimension length"));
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
};

}  // namespace

Result<void> check_classic_header(const std::string& name, std::string_view data) {
    return HeaderWalk(name, data).walk();
}

}  // namespace ptvk
