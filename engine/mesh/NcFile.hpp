// NcFile: a move-only owner of one netCDF dataset opened read-only from
// memory (nc_open_mem), with bounded, typed reads whose errors name the
// file and the dimension, variable or attribute. Used by the Exodus II
// reader; private to engine/mesh.
//
// Every read first checks that the values it would allocate can come from
// the file: the classic formats (CDF-1/2/5) store each value uncompressed,
// so a variable cannot hold more bytes than the file has; netCDF-4 (HDF5)
// may deflate, whose ratio is at most about 1032:1 (RFC 1951's longest match
// of 258 bytes in 2 bits), so reads are capped at 1100 values per file byte.
// A header that declares more is an error, never an allocation.
#pragma once

#include "core/Result.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

class NcFile {
public:
    // `data` must outlive the NcFile (netCDF reads it in place).
    static Result<NcFile> open_memory(const std::string& name, std::string_view data);

    NcFile(NcFile&& o) noexcept;
    NcFile& operator=(NcFile&& o) noexcept;
    NcFile(const NcFile&) = delete;
    NcFile& operator=(const NcFile&) = delete;
    ~NcFile();

    const std::string& name() const { return name_; }
    std::size_t file_bytes() const { return file_bytes_; }
    // "classic", "64-bit offset", "CDF-5" or "netCDF-4", for messages.
    const char* format_name() const;

    // Length of a dimension, or nullopt if the file has none of that name.
    std::optional<std::uint64_t> dimension(const std::string& dim) const;
    // Variable id, or nullopt.
    std::optional<int> variable(const std::string& var) const;
    // Dimension lengths of a variable, slowest first.
    Result<std::vector<std::uint64_t>> shape(int varid, const std::string& var) const;
    // A text attribute of a variable, or nullopt if absent or not text.
    std::optional<std::string> text_attribute(int varid, const char* att) const;

    // The hyperslab [start, start + count) of a variable, converted by
    // netCDF. `var` names it in errors. The slab must lie in the variable
    // and be readable from a file this size (see above).
    Result<std::vector<double>> read_doubles(int varid, const std::string& var, const std::vector<std::size_t>& start,
                                             const std::vector<std::size_t>& count) const;
    Result<std::vector<long long>> read_ints(int varid, const std::string& var, const std::vector<std::size_t>& start,
                                             const std::vector<std::size_t>& count) const;
    // A 2-D char variable [n][len] as n strings, each cut at its first NUL
    // and stripped of trailing blanks (Exodus name arrays).
    Result<std::vector<std::string>> read_names(int varid, const std::string& var) const;

    // "file: message"; with a netCDF status, netCDF's own words are added.
    Error error(const std::string& msg) const;
    Error nc_error(int status, const std::string& msg) const;

private:
    NcFile(std::string name, int ncid, int format, std::size_t file_bytes)
        : name_(std::move(name)), ncid_(ncid), format_(format), file_bytes_(file_bytes) {}
    Result<void> check_slab(int varid, const std::string& var, const std::vector<std::size_t>& start,
                            const std::vector<std::size_t>& count, std::size_t value_bytes) const;

    std::string name_;
    int ncid_ = -1;
    int format_ = 0;
    std::size_t file_bytes_ = 0;
};

}  // namespace ptvk
