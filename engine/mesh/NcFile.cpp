#include "mesh/NcFile.hpp"

#include "mesh/NcClassicHeader.hpp"

#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace ptvk {

namespace {

// The first bytes of a file, printable characters as themselves and the
// rest as \xNN, for "this is not a netCDF file" messages.
std::string first_bytes(std::string_view data) {
    std::string s;
    for (std::size_t i = 0; i < std::min<std::size_t>(data.size(), 8); ++i) {
        const auto c = static_cast<unsigned char>(data[i]);
        if (c >= 0x20 && c < 0x7f) {
            s += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            s += buf;
        }
    }
    return s;
}

// netCDF's magic numbers: "CDF" and the version byte 1 (classic), 2 (64-bit
// offset) or 5 (CDF-5), or the HDF5 signature that netCDF-4 files carry.
bool looks_like_netcdf(std::string_view d) {
    if (d.size() >= 4 && d.substr(0, 3) == "CDF" && (d[3] == 1 || d[3] == 2 || d[3] == 5)) return true;
    return d.size() >= 8 && d.substr(0, 8) == std::string_view("\x89HDF\r\n\x1a\n", 8);
}

}  // namespace

Result<NcFile> NcFile::open_memory(const std::string& name, std::string_view data) {
    if (!looks_like_netcdf(data))
        return Error::in_file(name, "not a netCDF file (Exodus II files are netCDF: they start with 'CDF' and a "
                                    "version byte, or the HDF5 signature), but this one " +
                                        (data.empty() ? std::string("is empty")
                                                      : "starts with '" + first_bytes(data) + "' (" +
                                                            std::to_string(data.size()) + " bytes)"));
    if (data.substr(0, 3) == "CDF") PTVK_CHECK_OK(check_classic_header(name, data));
    int ncid = -1;
    // NC_NOWRITE: netCDF reads the bytes in place and never writes to them,
    // so casting away const is safe.
    const int st = nc_open_mem(name.c_str(), NC_NOWRITE, data.size(), const_cast<char*>(data.data()), &ncid);
    if (st != NC_NOERR)
        return Error::in_file(name, std::string("netCDF cannot open it (") + nc_strerror(st) +
                                        "); a truncated or damaged file looks like this");
    int format = 0;
    nc_inq_format(ncid, &format);
    return NcFile(name, ncid, format, data.size());
}

NcFile::NcFile(NcFile&& o) noexcept
    : name_(std::move(o.name_)), ncid_(o.ncid_), format_(o.format_), file_bytes_(o.file_bytes_) {
    o.ncid_ = -1;
}

NcFile& NcFile::operator=(NcFile&& o) noexcept {
    if (this != &o) {
        if (ncid_ >= 0) nc_close(ncid_);
        name_ = std::move(o.name_);
        ncid_ = o.ncid_;
        format_ = o.format_;
        file_bytes_ = o.file_bytes_;
        o.ncid_ = -1;
    }
    return *this;
}

NcFile::~NcFile() {
    if (ncid_ >= 0) nc_close(ncid_);
}

const char* NcFile::format_name() const {
    switch (format_) {
        case NC_FORMAT_CLASSIC: return "classic";
        case NC_FORMAT_64BIT_OFFSET: return "64-bit offset";
        case NC_FORMAT_CDF5: return "CDF-5";
        case NC_FORMAT_NETCDF4:
        case NC_FORMAT_NETCDF4_CLASSIC: return "netCDF-4";
        default: return "unknown";
    }
}

std::optional<std::uint64_t> NcFile::dimension(const std::string& dim) const {
    int id = -1;
    if (nc_inq_dimid(ncid_, dim.c_str(), &id) != NC_NOERR) return std::nullopt;
    std::size_t len = 0;
    if (nc_inq_dimlen(ncid_, id, &len) != NC_NOERR) return std::nullopt;
    return len;
}

std::optional<int> NcFile::variable(const std::string& var) const {
    int id = -1;
    if (nc_inq_varid(ncid_, var.c_str(), &id) != NC_NOERR) return std::nullopt;
    return id;
}

Result<std::vector<std::uint64_t>> NcFile::shape(int varid, const std::string& var) const {
    int ndims = 0;
    if (const int st = nc_inq_varndims(ncid_, varid, &ndims); st != NC_NOERR)
        return nc_error(st, "variable '" + var + "'");
    std::vector<int> dims(static_cast<std::size_t>(ndims));
    if (ndims > 0)
        if (const int st = nc_inq_vardimid(ncid_, varid, dims.data()); st != NC_NOERR)
            return nc_error(st, "variable '" + var + "'");
    std::vector<std::uint64_t> out;
    for (int d : dims) {
        std::size_t len = 0;
        if (const int st = nc_inq_dimlen(ncid_, d, &len); st != NC_NOERR)
            return nc_error(st, "variable '" + var + "' dimension");
        out.push_back(len);
    }
    return out;
}

std::optional<std::string> NcFile::text_attribute(int varid, const char* att) const {
    nc_type type = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(ncid_, varid, att, &type, &len) != NC_NOERR || type != NC_CHAR) return std::nullopt;
    // An attribute's text sits in the header, which the file holds whole.
    if (len > file_bytes_) return std::nullopt;
    std::string s(len, '\0');
    if (len > 0 && nc_get_att_text(ncid_, varid, att, s.data()) != NC_NOERR) return std::nullopt;
    s.resize(std::strlen(s.c_str()));
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

Result<void> NcFile::check_slab(int varid, const std::string& var, const std::vector<std::size_t>& start,
                                const std::vector<std::size_t>& count, std::size_t value_bytes) const {
    PTVK_TRY(const auto dims, shape(varid, var));
    if (dims.size() != start.size() || dims.size() != count.size())
        return error("variable '" + var + "' has " + std::to_string(dims.size()) + " dimensions, expected " +
                     std::to_string(start.size()));
    std::uint64_t values = 1;
    for (std::size_t i = 0; i < dims.size(); ++i) {
        if (start[i] > dims[i] || count[i] > dims[i] - start[i])
            return error("variable '" + var + "' dimension " + std::to_string(i) + " has length " +
                         std::to_string(dims[i]) + ", too short to read " + std::to_string(count[i]) +
                         " values from index " + std::to_string(start[i]));
        values *= count[i];
    }
    nc_type type = NC_NAT;
    nc_inq_vartype(ncid_, varid, &type);
    std::size_t stored = 0;
    nc_inq_type(ncid_, type, nullptr, &stored);
    const bool netcdf4 = format_ == NC_FORMAT_NETCDF4 || format_ == NC_FORMAT_NETCDF4_CLASSIC;
    const std::uint64_t limit = netcdf4 ? std::uint64_t(file_bytes_) * 1100 : file_bytes_ / std::max<std::size_t>(stored, 1);
    if (values > limit || values > (std::uint64_t(1) << 40) / value_bytes)
        return error("variable '" + var + "' would hold " + std::to_string(values) + " values, more than a " +
                     std::to_string(file_bytes_) + "-byte " + format_name() + " file can store");
    return success();
}

Result<std::vector<double>> NcFile::read_doubles(int varid, const std::string& var,
                                                 const std::vector<std::size_t>& start,
                                                 const std::vector<std::size_t>& count) const {
    PTVK_CHECK_OK(check_slab(varid, var, start, count, sizeof(double)));
    std::size_t n = 1;
    for (std::size_t c : count) n *= c;
    std::vector<double> out(n);
    if (n == 0) return out;
    if (const int st = nc_get_vara_double(ncid_, varid, start.data(), count.data(), out.data()); st != NC_NOERR)
        return nc_error(st, "cannot read variable '" + var + "' (is the file truncated?)");
    return out;
}

Result<std::vector<long long>> NcFile::read_ints(int varid, const std::string& var,
                                                 const std::vector<std::size_t>& start,
                                                 const std::vector<std::size_t>& count) const {
    PTVK_CHECK_OK(check_slab(varid, var, start, count, sizeof(long long)));
    std::size_t n = 1;
    for (std::size_t c : count) n *= c;
    std::vector<long long> out(n);
    if (n == 0) return out;
    if (const int st = nc_get_vara_longlong(ncid_, varid, start.data(), count.data(), out.data()); st != NC_NOERR)
        return nc_error(st, "cannot read variable '" + var + "' (is the file truncated?)");
    return out;
}

Result<std::vector<std::string>> NcFile::read_names(int varid, const std::string& var) const {
    PTVK_TRY(const auto dims, shape(varid, var));
    nc_type type = NC_NAT;
    nc_inq_vartype(ncid_, varid, &type);
    if (dims.size() != 2 || type != NC_CHAR)
        return error("variable '" + var + "' should be a 2-D char array of names");
    const std::vector<std::size_t> start{0, 0}, count{dims[0], dims[1]};
    PTVK_CHECK_OK(check_slab(varid, var, start, count, 1));
    std::string text(dims[0] * dims[1], '\0');
    if (!text.empty())
        if (const int st = nc_get_vara_text(ncid_, varid, start.data(), count.data(), text.data()); st != NC_NOERR)
            return nc_error(st, "cannot read variable '" + var + "' (is the file truncated?)");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < dims[0]; ++i) {
        std::string s = text.substr(i * dims[1], dims[1]);
        s.resize(std::strlen(s.c_str()));
        while (!s.empty() && s.back() == ' ') s.pop_back();
        names.push_back(std::move(s));
    }
    return names;
}

Error NcFile::error(const std::string& msg) const { return Error::in_file(name_, msg); }

Error NcFile::nc_error(int status, const std::string& msg) const {
    return Error::in_file(name_, msg + ": " + nc_strerror(status));
}

}  // namespace ptvk
