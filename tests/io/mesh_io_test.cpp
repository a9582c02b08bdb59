#include "erythro/io/mesh_io.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"
#include "io_test_util.hpp"

namespace erythro {
namespace {

namespace fs = std::filesystem;
using test::contains;

// Unit tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), outward faces; enclosed volume 1/6.
const char* kTetVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* kTetFaces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

std::string tet_off(const std::string& faces, int num_faces = 4) {
  return "OFF\n4 " + std::to_string(num_faces) + " 6\n" + kTetVertices + faces;
}

void expect_positions_near(const Eigen::VectorXd& got, const Eigen::VectorXd& want) {
  ASSERT_EQ(got.size(), want.size());
  for (Eigen::Index i = 0; i < want.size(); ++i)
    EXPECT_LE(std::abs(got[i] - want[i]), 1e-15 * std::max(1.0, std::abs(want[i]))) << "index " << i;
}

template <typename E, typename F>
E expect_throw(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e;
  }
  ADD_FAILURE() << "expected exception not thrown";
  return E("(none)", "(none)", "(none)");
}

template <typename F>
MeshError expect_mesh_error(F&& f) {
  try {
    f();
  } catch (const MeshError& e) {
    return e;
  }
  ADD_FAILURE() << "expected MeshError not thrown";
  return MeshError("(none)");
}

// ---- OFF ----------------------------------------------------------------------------------

TEST(MeshIo, OffRoundTripOf482VertexSphere) {
  const fs::path file = test::scratch_dir() / "sphere.off";
  const Membrane m = make_sphere_with_count(482, 3.91);
  write_off(file, *m.surface, m.positions);
  const std::string text = test::read_raw(file);
  // 482 vertices, F = 2V - 4 = 960 triangles, E = 3F/2 = 1440 edges.
  EXPECT_EQ(text.substr(0, 17), "OFF\n482 960 1440\n");

  const MeshData d = read_off(file);
  EXPECT_EQ(d.dim, 3);
  ASSERT_TRUE(d.surface);
  EXPECT_EQ(d.surface->num_vertices(), 482);
  EXPECT_EQ(d.surface->triangles(), m.surface->triangles());
  expect_positions_near(d.positions, m.positions);
  EXPECT_EQ(d.positions, m.positions);  // %.17g round-trips exactly
}

TEST(MeshIo, OffReadToleratesCommentsAndBlankLines) {
  const fs::path file = test::scratch_dir() / "tet.off";
  test::write_raw(file,
                  "# a tetrahedron\r\n\nOFF  # header\n\n4 4 6\n# vertices\n0 0 0\n1 0 0 # v1\n\n0 1 0\n0 0 1\n"
                  "3 0 2 1\n3 0 1 3\n# faces\n3 1 2 3\n3 0 3 2\n\n");
  const MeshData d = read_off(file);
  EXPECT_EQ(d.surface->num_triangles(), 4);
  EXPECT_EQ(d.positions, (Eigen::VectorXd(12) << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1).finished());
}

TEST(MeshIo, OffRefusesOpenMesh) {
  const fs::path file = test::scratch_dir() / "open.off";
  test::write_raw(file, tet_off("3 0 2 1\n3 0 1 3\n3 1 2 3\n", 3));  // face 0 3 2 removed
  const MeshError e = expect_mesh_error([&] { read_off(file); });
  EXPECT_TRUE(contains(e.what(), file.string() + ": ")) << e.what();
  EXPECT_TRUE(contains(e.what(), "open")) << e.what();
}

TEST(MeshIo, OffRefusesInconsistentlyOrientedFace) {
  const fs::path file = test::scratch_dir() / "flipped_face.off";
  test::write_raw(file, tet_off("3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"));  // first face flipped
  const MeshError e = expect_mesh_error([&] { read_off(file); });
  EXPECT_TRUE(contains(e.what(), file.string() + ": ")) << e.what();
  EXPECT_TRUE(contains(e.what(), "inconsistently oriented")) << e.what();
}

TEST(MeshIo, OffRefusesInwardOrientedMesh) {
  const fs::path file = test::scratch_dir() / "inward.off";
  test::write_raw(file, tet_off("3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n"));  // every face reversed
  const MeshError e = expect_mesh_error([&] { read_off(file); });
  EXPECT_EQ(std::string(e.what()),
            file.string() + ": triangles are oriented inward (negative enclosed volume)");
}

TEST(MeshIo, OffRefusesQuadFace) {
  const fs::path file = test::scratch_dir() / "quad.off";
  // A square pyramid: the base is a quad on line 8.
  test::write_raw(file,
                  "OFF\n5 5 8\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 3 2 1\n3 0 1 4\n3 1 2 4\n"
                  "3 2 3 4\n3 3 0 4\n");
  const InputError e = expect_throw<InputError>([&] { read_off(file); });
  EXPECT_EQ(e.field(), file.string() + ":8");
  EXPECT_TRUE(contains(e.value(), "polygon with 4 vertices")) << e.what();
  EXPECT_TRUE(contains(e.allowed(), "triangles only")) << e.what();
}

TEST(MeshIo, OffRefusesTruncatedVertexList) {
  const fs::path dir = test::scratch_dir();
  // The file ends after 3 of the 4 announced vertices.
  test::write_raw(dir / "short.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n");
  const InputError e = expect_throw<InputError>([&] { read_off(dir / "short.off"); });
  EXPECT_TRUE(contains(e.field(), (dir / "short.off").string() + ":")) << e.what();
  EXPECT_EQ(e.value(), "end of file after 3 of 4 vertices");

  // A vertex line is missing, so the first face line is read as vertex 3 (line 6).
  test::write_raw(dir / "missing.off", std::string("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n") + kTetFaces);
  const InputError m = expect_throw<InputError>([&] { read_off(dir / "missing.off"); });
  EXPECT_EQ(m.field(), (dir / "missing.off").string() + ":6");
  EXPECT_EQ(m.value(), "4 values for vertex 3");
}

TEST(MeshIo, OffRefusesMalformedText) {
  const fs::path dir = test::scratch_dir();
  test::write_raw(dir / "noheader.off", std::string("4 4 6\n") + kTetVertices + kTetFaces);
  EXPECT_TRUE(contains(expect_throw<InputError>([&] { read_off(dir / "noheader.off"); }).allowed(), "\"OFF\""));

  test::write_raw(dir / "index.off", tet_off("3 0 2 1\n3 0 1 3\n3 1 2 4\n3 0 3 2\n"));
  const InputError idx = expect_throw<InputError>([&] { read_off(dir / "index.off"); });
  EXPECT_EQ(idx.field(), (dir / "index.off").string() + ":9");
  EXPECT_EQ(idx.value(), "\"4\"");

  test::write_raw(dir / "word.off", "OFF\n4 4 6\n0 0 0\n1 x 0\n0 1 0\n0 0 1\n" + std::string(kTetFaces));
  const InputError word = expect_throw<InputError>([&] { read_off(dir / "word.off"); });
  EXPECT_EQ(word.field(), (dir / "word.off").string() + ":4");

  test::write_raw(dir / "extra.off", tet_off(std::string(kTetFaces) + "3 0 1 2\n"));
  EXPECT_THROW(read_off(dir / "extra.off"), InputError);

  EXPECT_THROW(read_off(dir / "absent.off"), InputError);
}

// ---- VTP ----------------------------------------------------------------------------------

TEST(MeshIo, VtpRoundTripOf482VertexSphereWithFields) {
  const fs::path dir = test::scratch_dir();
  const fs::path file = dir / "sphere.vtp";
  const Membrane m = make_sphere_with_count(482, 3.91);
  VtkField displacement{"displacement_um", 3, std::vector<double>(3 * 482, 0.25)};
  VtkField energy{"bending_energy_J", 1, std::vector<double>(960, 1.5e-19)};
  write_vtp(file, 3, m.surface.get(), m.positions, {displacement}, {energy});

  const std::string text = test::read_raw(file);
  EXPECT_TRUE(contains(text, "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">"));
  EXPECT_TRUE(contains(text, "NumberOfPoints=\"482\""));
  EXPECT_TRUE(contains(text, "NumberOfPolys=\"960\""));
  EXPECT_TRUE(contains(text, "<PointData>"));
  EXPECT_TRUE(contains(text,
                       "<DataArray type=\"Float64\" Name=\"displacement_um\" NumberOfComponents=\"3\" "
                       "format=\"ascii\">\n          0.25 0.25 0.25\n"));
  EXPECT_TRUE(contains(text, "<CellData>"));
  EXPECT_TRUE(contains(text, "Name=\"bending_energy_J\" NumberOfComponents=\"1\""));
  EXPECT_TRUE(contains(text, "\n          1.5e-19\n          1.5e-19\n"));
  EXPECT_TRUE(contains(text, "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n          3 6 9 "));

  const MeshData d = read_vtp(file);
  EXPECT_EQ(d.dim, 3);
  ASSERT_TRUE(d.surface);
  EXPECT_EQ(d.surface->triangles(), m.surface->triangles());
  expect_positions_near(d.positions, m.positions);
  // Only the target file is left: every write went through a temp file and a rename.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(MeshIo, VtpRoundTripOfRing) {
  const fs::path file = test::scratch_dir() / "ring.vtp";
  const Membrane m = make_ring(16, 4.0);
  write_vtp(file, 2, nullptr, m.positions, {{"curvature_per_um", 1, std::vector<double>(16, 0.25)}});
  const std::string text = test::read_raw(file);
  EXPECT_TRUE(contains(text, "NumberOfPoints=\"16\" NumberOfVerts=\"0\" NumberOfLines=\"1\""));
  EXPECT_TRUE(contains(text, "NumberOfPolys=\"0\""));
  EXPECT_TRUE(contains(text, "<Lines>"));
  EXPECT_FALSE(contains(text, "<Polys>"));
  EXPECT_TRUE(contains(text, "Name=\"curvature_per_um\""));
  EXPECT_TRUE(contains(text, "\n          4 0 0\n"));  // particle 0 at (4, 0, 0): on +x, z = 0
  EXPECT_TRUE(contains(text, "12 13 14 15 0\n"));     // closed: ends with the first point again
  EXPECT_TRUE(contains(text, "Name=\"offsets\" format=\"ascii\">\n          17\n"));

  const MeshData d = read_vtp(file);
  EXPECT_EQ(d.dim, 2);
  EXPECT_FALSE(d.surface);
  expect_positions_near(d.positions, m.positions);
}

// ParaView-style ASCII file: attributes in another order, Float32, an InformationKey in the
// points array, offsets before connectivity, points stored out of ring order.
TEST(MeshIo, VtpReadsForeignAsciiRingInLineOrder) {
  const fs::path file = test::scratch_dir() / "paraview_ring.vtp";
  // Unit square counter-clockwise: A(0,0) B(1,0) C(1,1) D(0,1); stored as C A D B.
  test::write_raw(file, R"(<?xml version="1.0"?>
<!-- written by hand -->
<VTKFile byte_order='LittleEndian' version="1.0" type="PolyData" header_type="UInt64">
  <PolyData>
    <Piece NumberOfLines="1" NumberOfPoints="4"   NumberOfPolys="0">
      <Points>
        <DataArray format="ascii" NumberOfComponents="3" Name="Points" type="Float32" RangeMin="0" RangeMax="1.4">
          1 1 0   0 0 0
          0 1 0
          1 0 0
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">0</Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Lines>
        <DataArray Name="offsets" type="Int32" format="ascii">5</DataArray>
        <DataArray type="Int32" format="ascii" Name="connectivity">1 3 0 2 1</DataArray>
      </Lines>
    </Piece>
  </PolyData>
</VTKFile>
)");
  const MeshData d = read_mesh(file);
  EXPECT_EQ(d.dim, 2);
  EXPECT_EQ(d.positions, (Eigen::VectorXd(8) << 0, 0, 1, 0, 1, 1, 0, 1).finished());
}

std::string tet_vtp(const std::string& piece_attrs, const std::string& points, const std::string& connectivity,
                    const std::string& offsets, const std::string& format = "ascii") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n<Piece " +
         piece_attrs + ">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"" + format +
         "\">\n" + points + "</DataArray>\n</Points>\n<Polys>\n" +
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + connectivity +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
         "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

TEST(MeshIo, VtpReadsHandWrittenTetrahedron) {
  const fs::path file = test::scratch_dir() / "tet.vtp";
  test::write_raw(file, tet_vtp("NumberOfPoints=\"4\" NumberOfPolys=\"4\"", kTetVertices,
                                "0 2 1 0 1 3 1 2 3 0 3 2", "3 6 9 12"));
  const MeshData d = read_vtp(file);
  EXPECT_EQ(d.surface->num_triangles(), 4);
  EXPECT_EQ(d.surface->triangles()[2], (std::array<int, 3>{1, 2, 3}));
}

TEST(MeshIo, VtpRefusesInwardOrientation) {
  const fs::path file = test::scratch_dir() / "inward.vtp";
  test::write_raw(file, tet_vtp("NumberOfPoints=\"4\" NumberOfPolys=\"4\"", kTetVertices,
                                "0 1 2 0 3 1 1 3 2 0 2 3", "3 6 9 12"));
  const MeshError e = expect_mesh_error([&] { read_vtp(file); });
  EXPECT_EQ(std::string(e.what()),
            file.string() + ": triangles are oriented inward (negative enclosed volume)");
}

TEST(MeshIo, VtpRefusesQuadAndCountMismatch) {
  const fs::path dir = test::scratch_dir();
  test::write_raw(dir / "quad.vtp", tet_vtp("NumberOfPoints=\"4\" NumberOfPolys=\"3\"", kTetVertices,
                                            "0 2 1 0 1 3 1 2 3 0", "3 6 10"));
  const InputError q = expect_throw<InputError>([&] { read_vtp(dir / "quad.vtp"); });
  EXPECT_TRUE(contains(q.value(), "polygon with 4 vertices")) << q.what();

  // NumberOfPoints says 5, the array holds 4 points.
  test::write_raw(dir / "count.vtp", tet_vtp("NumberOfPoints=\"5\" NumberOfPolys=\"4\"", kTetVertices,
                                             "0 2 1 0 1 3 1 2 3 0 3 2", "3 6 9 12"));
  const InputError c = expect_throw<InputError>([&] { read_vtp(dir / "count.vtp"); });
  EXPECT_EQ(c.field(), (dir / "count.vtp").string() + ":6");
  EXPECT_EQ(c.value(), "12 values in DataArray (unnamed)");
  EXPECT_TRUE(contains(c.allowed(), "15 values")) << c.what();

  // Connectivity shorter than the last offset.
  test::write_raw(dir / "conn.vtp", tet_vtp("NumberOfPoints=\"4\" NumberOfPolys=\"4\"", kTetVertices,
                                            "0 2 1 0 1 3 1 2 3 0 3", "3 6 9 12"));
  EXPECT_THROW(read_vtp(dir / "conn.vtp"), InputError);

  // Unclosed tag.
  test::write_raw(dir / "broken.vtp", "<VTKFile type=\"PolyData\"><PolyData>");
  EXPECT_THROW(read_vtp(dir / "broken.vtp"), InputError);
}

TEST(MeshIo, VtpRefusesBinaryAndAppendedData) {
  const fs::path dir = test::scratch_dir();
  test::write_raw(dir / "binary.vtp", tet_vtp("NumberOfPoints=\"4\" NumberOfPolys=\"4\"", "AAAAAAAA\n",
                                              "0 2 1 0 1 3 1 2 3 0 3 2", "3 6 9 12", "binary"));
  const InputError b = expect_throw<InputError>([&] { read_vtp(dir / "binary.vtp"); });
  EXPECT_EQ(b.value(), "format=\"binary\"");
  EXPECT_TRUE(contains(b.allowed(), "ASCII")) << b.what();

  test::write_raw(dir / "appended.vtp",
                  "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"4\" NumberOfPolys=\"4\">"
                  "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>"
                  "</Points></Piece></PolyData>\n<AppendedData encoding=\"raw\">_\x01<\x02\xff</AppendedData></VTKFile>");
  const InputError a = expect_throw<InputError>([&] { read_vtp(dir / "appended.vtp"); });
  EXPECT_TRUE(contains(a.allowed(), "ASCII")) << a.what();
}

// ---- read_mesh and .pvd -------------------------------------------------------------------

TEST(MeshIo, ReadMeshDispatchesOnExtension) {
  const fs::path dir = test::scratch_dir();
  test::write_raw(dir / "tet.OFF", tet_off(kTetFaces));
  EXPECT_EQ(read_mesh(dir / "tet.OFF").surface->num_vertices(), 4);
  test::write_raw(dir / "tet.stl", "solid x\n");
  const InputError e = expect_throw<InputError>([&] { read_mesh(dir / "tet.stl"); });
  EXPECT_EQ(e.field(), "mesh file");
  EXPECT_EQ(e.value(), (dir / "tet.stl").string());
  EXPECT_EQ(e.allowed(), "a .off or .vtp file");
}

TEST(MeshIo, WritesPvdCollection) {
  const fs::path file = test::scratch_dir() / "run" / "shapes.pvd";
  write_pvd(file, {{0.0, "shape_0000.vtp"}, {0.5, "snap/shape_0001.vtp"}, {1.0 / 3.0, "a&b.vtp"}});
  EXPECT_EQ(test::read_raw(file),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "  <Collection>\n"
            "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"shape_0000.vtp\"/>\n"
            "    <DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"snap/shape_0001.vtp\"/>\n"
            "    <DataSet timestep=\"0.33333333333333331\" group=\"\" part=\"0\" file=\"a&amp;b.vtp\"/>\n"
            "  </Collection>\n"
            "</VTKFile>\n");
  EXPECT_THROW(write_pvd(file, {{std::nan(""), "x.vtp"}}), Error);
}

TEST(MeshIo, WriteRefusesMismatchedSizes) {
  const fs::path dir = test::scratch_dir();
  const Membrane m = make_sphere_with_count(482, 1.0);
  EXPECT_THROW(write_off(dir / "bad.off", *m.surface, m.positions.head(30)), Error);
  EXPECT_THROW(write_vtp(dir / "bad.vtp", 3, m.surface.get(), m.positions, {{"f", 1, {1.0, 2.0}}}), Error);
  EXPECT_THROW(write_vtp(dir / "bad.vtp", 3, nullptr, m.positions), Error);
  EXPECT_FALSE(fs::exists(dir / "bad.off"));
  EXPECT_FALSE(fs::exists(dir / "bad.vtp"));
}

// Hardening: counts beyond the file's lines end in the reading loop's message (with arrays sized
// by the file, not by the counts); a vertex beyond limits::kMaxCoordinateUm is refused; a VTP
// file with a UTF-8 byte-order mark is read like OFF, CSV and TOML files with one.
TEST(MeshIo, OffCountsBeyondTheFileAndFarVerticesAreRefused) {
  const fs::path dir = test::scratch_dir();
  for (const auto& [header, message] : {std::pair{"OFF\n715827882 4 6\n", "4 values for vertex 4"},
                                         std::pair{"OFF\n4 715827882 6\n", "end of file after 4 of 715827882 faces"}}) {
    test::write_raw(dir / "big.off", std::string(header) + kTetVertices + kTetFaces);
    const InputError e = expect_throw<InputError>([&] { read_off(dir / "big.off"); });
    EXPECT_TRUE(contains(e.value(), message)) << e.what();
  }
  test::write_raw(dir / "far.off", std::string("OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1e23\n") + kTetFaces);
  std::string what = "(no MeshError thrown)";
  try {
    read_off(dir / "far.off");
  } catch (const MeshError& m) {
    what = m.what();
  }
  EXPECT_TRUE(contains(what, "vertex 3 has coordinate z = 1e+23 um")) << what;
  EXPECT_TRUE(contains(what, "within +-100000 um")) << what;
}

TEST(MeshIo, VtpWithAByteOrderMarkIsRead) {
  const fs::path dir = test::scratch_dir();
  const Membrane s = make_sphere_with_count(122, 3.3);
  write_vtp(dir / "plain.vtp", 3, s.surface.get(), s.positions);
  test::write_raw(dir / "bom.vtp", "\xEF\xBB\xBF" + test::read_raw(dir / "plain.vtp"));
  const MeshData d = read_mesh(dir / "bom.vtp");
  EXPECT_EQ(d.positions.size(), s.positions.size());
  EXPECT_EQ(d.positions, read_mesh(dir / "plain.vtp").positions);
}

}  // namespace
}  // namespace erythro
