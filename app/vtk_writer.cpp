#include "vtk_writer.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "app/atomic_write.hpp"

namespace isph {
namespace {

static_assert(std::endian::native == std::endian::little, "the .vtp writer assumes little endian");

// escapes the characters XML does not allow in an attribute value
std::string xml_attr(const std::string& s) {
    std::string r;
    for (char c : s) {
        switch (c) {
            case '&':
                r += "&amp;";
                break;
            case '<':
                r += "&lt;";
                break;
            case '>':
                r += "&gt;";
                break;
            case '"':
                r += "&quot;";
                break;
            default:
                r += c;
        }
    }
    return r;
}

// one array of a particle file: a piece's .vtp writes it, the .pvtp declares it
struct ArrayKind {
    const char* type;
    const char* name;
    int components;
};
constexpr ArrayKind kVelocity{"Float64", "velocity", 3};
constexpr ArrayKind kPressure{"Float64", "pressure", 1};
constexpr ArrayKind kDensity{"Float64", "density", 1};
constexpr ArrayKind kKind{"Int32", "kind", 1};
constexpr ArrayKind kId{"Int64", "id", 1};  // a piece's only (the particle's index in the state)
constexpr ArrayKind kPoints{"Float64", "Points", 3};
// the point data in file order
constexpr ArrayKind kPointData[] = {kVelocity, kPressure, kDensity, kKind, kId};

template <class T>
constexpr const char* vtk_type() {
    if constexpr (std::is_same_v<T, double>)
        return "Float64";
    else if constexpr (std::is_same_v<T, std::int32_t>)
        return "Int32";
    else {
        static_assert(std::is_same_v<T, std::int64_t>, "a particle file holds these three types");
        return "Int64";
    }
}

// an inline binary DataArray: base64 of (UInt64 byte count, then the values), as VTK's own
// uncompressed writer encodes it (one base64 stream for header and data)
template <class T>
void data_array(std::string& out, const ArrayKind& a, const std::vector<T>& values) {
    if (std::strcmp(vtk_type<T>(), a.type) != 0)
        throw std::logic_error(std::string("vtp_text: array ") + a.name + " is " + a.type);
    const std::uint64_t nbytes = values.size() * sizeof(T);
    std::vector<unsigned char> bytes(sizeof nbytes + nbytes);
    std::memcpy(bytes.data(), &nbytes, sizeof nbytes);
    if (nbytes > 0) std::memcpy(bytes.data() + sizeof nbytes, values.data(), nbytes);
    out += "        <DataArray type=\"";
    out += a.type;
    out += "\" Name=\"";
    out += a.name;
    out += "\" NumberOfComponents=\"" + std::to_string(a.components) + "\" format=\"binary\">\n";
    out += "          " + base64(bytes) + "\n";
    out += "        </DataArray>\n";
}

// the declaration of a piece's array in the .pvtp
void p_data_array(std::string& out, const ArrayKind& a) {
    out += "      <PDataArray type=\"";
    out += a.type;
    out += "\" Name=\"";
    out += a.name;
    out += "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"/>\n";
}

}  // namespace

std::string base64(std::span<const unsigned char> bytes) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += kAlphabet[v & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        const std::uint32_t v = (bytes[i] << 16) | (rest == 2 ? bytes[i + 1] << 8 : 0);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

template <int D>
std::string vtp_text(const Particles<D>& pa, std::span<const Real> density, double time,
                     std::span<const std::int64_t> id) {
    const std::size_t n = pa.size();
    if (density.size() != n)
        throw std::invalid_argument("vtp_text: density has " + std::to_string(density.size()) +
                                    " values for " + std::to_string(n) + " particles");
    if (!id.empty() && id.size() != n)
        throw std::invalid_argument("vtp_text: id has " + std::to_string(id.size()) +
                                    " values for " + std::to_string(n) + " particles");
    std::vector<double> x(3 * n, 0.0), u(3 * n, 0.0), p(n), rho(n);
    std::vector<std::int32_t> kind(n);
    std::vector<std::int64_t> connectivity(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) {
            x[3 * i + d] = pa.x[i][d];
            u[3 * i + d] = pa.u[i][d];
        }
        p[i] = pa.p[i];
        rho[i] = density[i];
        kind[i] = static_cast<std::int32_t>(pa.kind[i]);
        connectivity[i] = static_cast<std::int64_t>(i);
        offsets[i] = static_cast<std::int64_t>(i + 1);
    }
    std::string out;
    out.reserve(64 * n + 2048);
    out += "<?xml version=\"1.0\"?>\n";
    out +=
        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n";
    out += "  <PolyData>\n";
    out += "    <FieldData>\n";
    out +=
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">" +
        shortest(time) + "</DataArray>\n";
    out += "    </FieldData>\n";
    out += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" +
           std::to_string(n) + "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    out += "      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
    data_array(out, kVelocity, u);
    data_array(out, kPressure, p);
    data_array(out, kDensity, rho);
    data_array(out, kKind, kind);
    if (!id.empty()) data_array(out, kId, std::vector<std::int64_t>(id.begin(), id.end()));
    out += "      </PointData>\n";
    out += "      <Points>\n";
    data_array(out, kPoints, x);
    out += "      </Points>\n";
    out += "      <Verts>\n";
    data_array(out, {"Int64", "connectivity", 1}, connectivity);
    data_array(out, {"Int64", "offsets", 1}, offsets);
    out += "      </Verts>\n";
    out += "    </Piece>\n";
    out += "  </PolyData>\n";
    out += "</VTKFile>\n";
    return out;
}

template <int D>
void write_vtp(const std::string& path, const Particles<D>& pa, std::span<const Real> density,
               double time, std::span<const std::int64_t> id) {
    write_file_atomically(path, vtp_text(pa, density, time, id));
}

std::string pvtp_text(const std::vector<std::string>& pieces) {
    std::string out;
    out += "<?xml version=\"1.0\"?>\n";
    out +=
        "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n";
    out += "  <PPolyData GhostLevel=\"0\">\n";
    out += "    <PPointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
    for (const ArrayKind& a : kPointData) p_data_array(out, a);
    out += "    </PPointData>\n";
    out += "    <PPoints>\n";
    p_data_array(out, kPoints);
    out += "    </PPoints>\n";
    for (const std::string& p : pieces) out += "    <Piece Source=\"" + xml_attr(p) + "\"/>\n";
    out += "  </PPolyData>\n";
    out += "</VTKFile>\n";
    return out;
}

void write_pvtp(const std::string& path, const std::vector<std::string>& pieces) {
    write_file_atomically(path, pvtp_text(pieces));
}

std::string pvd_text(const std::vector<PvdEntry>& entries) {
    std::string out;
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    out += "  <Collection>\n";
    for (const PvdEntry& e : entries)
        out += "    <DataSet timestep=\"" + shortest(e.time) + "\" group=\"\" part=\"0\" file=\"" +
               xml_attr(e.file) + "\"/>\n";
    out += "  </Collection>\n";
    out += "</VTKFile>\n";
    return out;
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
    write_file_atomically(path, pvd_text(entries));
}

template std::string vtp_text<2>(const Particles<2>&, std::span<const Real>, double,
                                 std::span<const std::int64_t>);
template std::string vtp_text<3>(const Particles<3>&, std::span<const Real>, double,
                                 std::span<const std::int64_t>);
template void write_vtp<2>(const std::string&, const Particles<2>&, std::span<const Real>, double,
                           std::span<const std::int64_t>);
template void write_vtp<3>(const std::string&, const Particles<3>&, std::span<const Real>, double,
                           std::span<const std::int64_t>);

}  // namespace isph
