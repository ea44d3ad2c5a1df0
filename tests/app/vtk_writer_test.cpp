// Tests of app/vtk_writer.cpp: base64 against RFC 4648's vectors, a .vtp whose arrays decode
// back to the particle state, a .pvd listing its files with their times, and a parallel .pvtp
// whose declared arrays are its pieces' arrays.
#include "app/vtk_writer.hpp"

#include <gtest/gtest.h>

#include <string>

#include "app_test_util.hpp"
#include "render/output_error.hpp"
#include "xml_lite.hpp"

namespace isph::vtk_writer_test {
namespace {

std::string b64(const std::string& s) {
    return base64(
        std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
}

TEST(Base64, Rfc4648TestVectors) {
    EXPECT_EQ(b64(""), "");
    EXPECT_EQ(b64("f"), "Zg==");
    EXPECT_EQ(b64("fo"), "Zm8=");
    EXPECT_EQ(b64("foo"), "Zm9v");
    EXPECT_EQ(b64("foob"), "Zm9vYg==");
    EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
    const std::string bytes("\xff\x00\x80", 3);
    EXPECT_EQ(testing::decode_base64(b64(bytes)),
              std::vector<unsigned char>(bytes.begin(), bytes.end()));
}

Particles<2> two_particles() {
    Particles<2> pa;
    pa.add(Vec<2>(0.1, 0.2), Vec<2>(1.5, -2.0), 1.0, 1000.0, Kind::Fluid, -1);
    pa.add(Vec<2>(-0.3, 0.0), Vec<2>(0.0, 0.0), 1.0, 1000.0, Kind::Wall, 0);
    pa.p = {123.25, 4000.0};
    return pa;
}

TEST(VtkWriter, VtpArraysDecodeToTheState) {
    const Particles<2> pa = two_particles();
    const std::vector<Real> rho = {998.5, 1001.0};
    const testing::XmlElement doc = testing::parse_xml(vtp_text<2>(pa, rho, 0.125));
    EXPECT_EQ(doc.attr.at("type"), "PolyData");
    EXPECT_EQ(doc.attr.at("byte_order"), "LittleEndian");
    EXPECT_EQ(doc.attr.at("header_type"), "UInt64");
    const testing::XmlElement& poly = *doc.child("PolyData");
    EXPECT_EQ(poly.named("TimeValue")->text, "0.125");
    const testing::XmlElement& piece = *poly.child("Piece");
    EXPECT_EQ(piece.attr.at("NumberOfPoints"), "2");
    EXPECT_EQ(piece.attr.at("NumberOfVerts"), "2");
    using testing::decode_vtk_array;
    EXPECT_EQ(decode_vtk_array<double>(*piece.named("Points")),
              (std::vector<double>{0.1, 0.2, 0.0, -0.3, 0.0, 0.0}));  // z padded with 0
    EXPECT_EQ(decode_vtk_array<double>(*piece.named("velocity")),
              (std::vector<double>{1.5, -2.0, 0.0, 0.0, 0.0, 0.0}));
    EXPECT_EQ(decode_vtk_array<double>(*piece.named("pressure")),
              (std::vector<double>{123.25, 4000.0}));
    EXPECT_EQ(decode_vtk_array<double>(*piece.named("density")), rho);
    EXPECT_EQ(decode_vtk_array<std::int32_t>(*piece.named("kind")),
              (std::vector<std::int32_t>{0, 1}));
    EXPECT_EQ(decode_vtk_array<std::int64_t>(*piece.named("connectivity")),
              (std::vector<std::int64_t>{0, 1}));
    EXPECT_EQ(decode_vtk_array<std::int64_t>(*piece.named("offsets")),
              (std::vector<std::int64_t>{1, 2}));
    EXPECT_EQ(piece.named("velocity")->attr.at("NumberOfComponents"), "3");
}

TEST(VtkWriter, ThreeDimensionalPositionsAreKept) {
    Particles<3> pa;
    pa.add(Vec<3>(1, 2, 3), Vec<3>(4, 5, 6), 1.0, 1000.0, Kind::Solid, 0);
    const std::vector<Real> rho = {1000.0};
    const testing::XmlElement doc = testing::parse_xml(vtp_text<3>(pa, rho, 0));
    const testing::XmlElement& piece = *doc.child("PolyData")->child("Piece");
    EXPECT_EQ(testing::decode_vtk_array<double>(*piece.named("Points")),
              (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(testing::decode_vtk_array<std::int32_t>(*piece.named("kind")),
              (std::vector<std::int32_t>{2}));
}

TEST(VtkWriter, DensityMustMatchTheParticles) {
    const Particles<2> pa = two_particles();
    const std::vector<Real> rho = {1000.0};
    EXPECT_THROW(vtp_text<2>(pa, rho, 0), std::invalid_argument);
}

TEST(VtkWriter, EmptyStateIsValid) {
    const Particles<2> pa;
    const testing::XmlElement doc = testing::parse_xml(vtp_text<2>(pa, {}, 0));
    const testing::XmlElement& piece = *doc.child("PolyData")->child("Piece");
    EXPECT_EQ(piece.attr.at("NumberOfPoints"), "0");
    EXPECT_TRUE(testing::decode_vtk_array<double>(*piece.named("Points")).empty());
}

TEST(VtkWriter, PvdListsFilesAndTimes) {
    const testing::XmlElement doc = testing::parse_xml(
        pvd_text({{0.0, "particles/particles_00000.vtp"}, {0.1, "particles/a&b.vtp"}}));
    EXPECT_EQ(doc.attr.at("type"), "Collection");
    const auto sets = doc.child("Collection")->all("DataSet");
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets[0]->attr.at("timestep"), "0");
    EXPECT_EQ(sets[0]->attr.at("file"), "particles/particles_00000.vtp");
    EXPECT_EQ(sets[1]->attr.at("timestep"), "0.1");
    EXPECT_EQ(sets[1]->attr.at("file"), "particles/a&b.vtp");  // escaped and read back
}

TEST(VtkWriter, PieceIdsDecodeAndMustMatchTheParticles) {
    const Particles<2> pa = two_particles();
    const std::vector<Real> rho = {998.5, 1001.0};
    const std::vector<std::int64_t> id = {7, 42};
    const testing::XmlElement doc = testing::parse_xml(vtp_text<2>(pa, rho, 0.125, id));
    EXPECT_EQ(testing::decode_vtk_array<std::int64_t>(*doc.named("id")), id);
    EXPECT_EQ(testing::parse_xml(vtp_text<2>(pa, rho, 0.125)).named("id"), nullptr);
    const std::vector<std::int64_t> one = {7};
    EXPECT_THROW(vtp_text<2>(pa, rho, 0, one), std::invalid_argument);
}

// ParaView's reader takes the arrays' names, types and component counts from the .pvtp and
// reads them from every piece: a mismatch is an unreadable data set
TEST(VtkWriter, PvtpDeclaresThePiecesArraysAndListsThePieces) {
    const Particles<2> pa = two_particles();
    const std::vector<Real> rho = {998.5, 1001.0};
    const std::vector<std::int64_t> id = {0, 1};
    const testing::XmlElement piece = testing::parse_xml(vtp_text<2>(pa, rho, 0.5, id));
    const testing::XmlElement doc =
        testing::parse_xml(pvtp_text({"pieces/p_0.vtp", "pieces/p&1.vtp"}));
    EXPECT_EQ(doc.attr.at("type"), "PPolyData");
    EXPECT_EQ(doc.attr.at("header_type"), "UInt64");
    const testing::XmlElement& poly = *doc.child("PPolyData");
    const auto sources = poly.all("Piece");
    ASSERT_EQ(sources.size(), 2u);
    EXPECT_EQ(sources[0]->attr.at("Source"), "pieces/p_0.vtp");
    EXPECT_EQ(sources[1]->attr.at("Source"), "pieces/p&1.vtp");
    const testing::XmlElement& data = *piece.child("PolyData")->child("Piece");
    for (const char* block : {"PointData", "Points"}) {
        const testing::XmlElement& declared = *poly.child(std::string("P") + block);
        const testing::XmlElement& held = *data.child(block);
        ASSERT_EQ(declared.children.size(), held.children.size()) << block;
        for (std::size_t a = 0; a < held.children.size(); ++a)
            for (const char* key : {"type", "Name", "NumberOfComponents"})
                EXPECT_EQ(declared.children[a].attr.at(key), held.children[a].attr.at(key))
                    << block << " array " << a << " " << key;
    }
}

TEST(VtkWriter, WritesAtomicallyAndReportsUnwritablePaths) {
    const std::filesystem::path dir = testing::fresh_dir("vtk_writer");
    const Particles<2> pa = two_particles();
    const std::vector<Real> rho = {1000.0, 1000.0};
    write_vtp<2>((dir / "a.vtp").string(), pa, rho, 0.5);
    EXPECT_EQ(testing::read_text(dir / "a.vtp"), vtp_text<2>(pa, rho, 0.5));
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1u);  // no temporary left behind
    EXPECT_THROW(write_vtp<2>((dir / "missing" / "a.vtp").string(), pa, rho, 0.5),
                 render::OutputError);
}

}  // namespace
}  // namespace isph::vtk_writer_test
