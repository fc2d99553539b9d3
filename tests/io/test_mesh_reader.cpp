// Mesh files through io/mesh_reader and io/mesh_sniff: the shared meshes with
// their counts, every format written here by hand and read back, and damaged
// files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <unistd.h>

#include "core/error.hpp"
#include "io/mesh_reader.hpp"
#include "io/mesh_sniff.hpp"
#include "io/read_warnings.hpp"
#include "mesh/mesh_topology.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

namespace fs = std::filesystem;

// A scratch folder for this test program.
fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::path(::testing::TempDir()) / ("silimp_mesh_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string write(const std::string& name, const std::string& bytes) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

// The test shape: a closed square pyramid, its base a quad (formats with
// polygons keep it), plus a triangle on the base edge (0, 1), which makes
// that edge non-manifold and adds two boundary edges.
struct Shape {
  std::vector<Vec3> v{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 1.5}, {1, -1.5, 0.25}};
  std::vector<std::vector<int>> faces{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {1, 0, 5}};
  std::vector<std::array<int, 3>> triangles() const {
    std::vector<std::array<int, 3>> t;
    for (const auto& f : faces)
      for (std::size_t k = 1; k + 1 < f.size(); ++k) t.push_back({f[0], f[k], f[k + 1]});
    return t;
  }
};

// A triangle as its corner positions, rotated so the smallest comes first
// (orientation kept): equal for the same triangle under any renumbering.
using TriKey = std::array<std::array<double, 3>, 3>;
TriKey key(const Vec3& a, const Vec3& b, const Vec3& c) {
  std::array<std::array<double, 3>, 3> p{{{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, {c.x(), c.y(), c.z()}}};
  const int first = static_cast<int>(std::min_element(p.begin(), p.end()) - p.begin());
  std::rotate(p.begin(), p.begin() + first, p.end());
  return p;
}

std::multiset<TriKey> keys(const TriMesh& m) {
  std::multiset<TriKey> s;
  for (const auto& t : m.triangles) s.insert(key(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]));
  return s;
}

// The shape's surface as triangle keys; fan-splitting the quad differently
// changes the triangles, so compare quads only through their area.
double totalArea(const TriMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a += 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
  return a;
}

Vec3 areaVector(const TriMesh& m) {  // sum of (b - a) x (c - a) / 2: orientation-sensitive
  Vec3 s = Vec3::Zero();
  for (const auto& t : m.triangles)
    s += 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
  return s;
}

TriMesh shapeMesh() {
  const Shape s;
  TriMesh m;
  m.positions = s.v;
  for (const auto& t : s.triangles()) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

std::string obj(const Shape& s) {
  std::ostringstream o;
  o << "# test shape\nmtllib missing.mtl\n";
  for (const Vec3& p : s.v) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  o << "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n";
  // Two materials: Assimp makes two meshes, joined again by the reader.
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    if (f == 0) o << "usemtl a\n";
    if (f == 3) o << "usemtl b\n";
    o << "f";
    for (int i : s.faces[f]) o << " " << i + 1 << "/" << (i % 3) + 1 << "/1";
    o << "\n";
  }
  return o.str();
}

std::string off(const Shape& s) {
  std::ostringstream o;
  o << "OFF\n" << s.v.size() << " " << s.faces.size() << " 0\n";
  for (const Vec3& p : s.v) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& f : s.faces) {
    o << f.size();
    for (int i : f) o << " " << i;
    o << "\n";
  }
  return o.str();
}

std::string plyHeader(const std::string& format, std::size_t vertices, const std::string& element, std::size_t count) {
  std::ostringstream o;
  o << "ply\nformat " << format << " 1.0\ncomment silimp test\nelement vertex " << vertices
    << "\nproperty float x\nproperty float y\nproperty float z\nelement " << element << " " << count
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  return o.str();
}

std::string plyAscii(const Shape& s) {
  std::ostringstream o;
  o << plyHeader("ascii", s.v.size(), "face", s.faces.size());
  for (const Vec3& p : s.v) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& f : s.faces) {
    o << f.size();
    for (int i : f) o << " " << i;
    o << "\n";
  }
  return o.str();
}

template <class T>
void put(std::string& out, T value, bool bigEndian) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (bigEndian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

std::string plyBinary(const Shape& s, bool bigEndian) {
  std::string o = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian", s.v.size(), "face",
                            s.faces.size());
  for (const Vec3& p : s.v)
    for (int c = 0; c < 3; ++c) put(o, static_cast<float>(p[c]), bigEndian);
  for (const auto& f : s.faces) {
    put(o, static_cast<std::uint8_t>(f.size()), bigEndian);
    for (int i : f) put(o, static_cast<std::int32_t>(i), bigEndian);
  }
  return o;
}

// The shape's triangles as strips of one triangle each, joined by -1, plus
// a longer strip over the quad (0 3 1 2: triangles 0 3 1 and, flipped, 1 3 2)
// with a repeated index (a degenerate joint that must vanish).
std::vector<int> strips() {
  std::vector<int> s{0, 3, 1, 2, 2, -1};
  const Shape shape;
  const auto tris = shape.triangles();
  for (std::size_t t = 2; t < tris.size(); ++t) {
    s.insert(s.end(), {tris[t][0], tris[t][1], tris[t][2]});
    if (t + 1 < tris.size()) s.push_back(-1);
  }
  return s;
}

std::string plyStrips(const Shape& s, bool binary) {
  const std::vector<int> st = strips();
  std::string o = plyHeader(binary ? "binary_little_endian" : "ascii", s.v.size(), "tristrips", 1);
  o.replace(o.find("list uchar int"), std::strlen("list uchar int"), "list int int");
  if (!binary) {
    std::ostringstream b;
    for (const Vec3& p : s.v) b << p.x() << " " << p.y() << " " << p.z() << "\n";
    b << st.size();
    for (int i : st) b << " " << i;
    b << "\n";
    return o + b.str();
  }
  for (const Vec3& p : s.v)
    for (int c = 0; c < 3; ++c) put(o, static_cast<float>(p[c]), false);
  put(o, static_cast<std::int32_t>(st.size()), false);
  for (int i : st) put(o, static_cast<std::int32_t>(i), false);
  return o;
}

std::string stlAscii(const Shape& s) {
  std::ostringstream o;
  o << "solid shape\n";
  for (const auto& t : s.triangles()) {
    o << " facet normal 0 0 0\n  outer loop\n";
    for (int i : t) o << "   vertex " << s.v[i].x() << " " << s.v[i].y() << " " << s.v[i].z() << "\n";
    o << "  endloop\n endfacet\n";
  }
  o << "endsolid shape\n";
  return o.str();
}

std::string stlBinary(const Shape& s) {
  std::string o(80, ' ');
  o.replace(0, 11, "binary test");
  const auto tris = s.triangles();
  put(o, static_cast<std::uint32_t>(tris.size()), false);
  for (const auto& t : tris) {
    for (int c = 0; c < 3; ++c) put(o, 0.0f, false);
    for (int i : t)
      for (int c = 0; c < 3; ++c) put(o, static_cast<float>(s.v[i][c]), false);
    put(o, static_cast<std::uint16_t>(0), false);
  }
  return o;
}

struct FormatCase {
  const char* name;
  const char* file;
  std::string (*bytes)();
  bool keepsQuad;  // the format holds polygons (the quad survives as one face)
  bool exactTriangles;  // the triangles are the shape's own (strips, STL)
};

class MeshFormats : public ::testing::TestWithParam<FormatCase> {};

TEST_P(MeshFormats, RoundTrip) {
  const FormatCase c = GetParam();
  const std::string path = write(c.file, c.bytes());
  const std::string head = c.bytes().substr(0, 4096);
  EXPECT_TRUE(looksLikeMesh(path, head));
  std::vector<std::string> warnings;
  const TriMesh m = readMesh(path, &warnings);
  const TriMesh truth = shapeMesh();
  EXPECT_EQ(m.vertexCount(), 6);  // STL's 21 corners welded back to 6
  EXPECT_EQ(m.triangleCount(), truth.triangleCount());
  EXPECT_NEAR(totalArea(m), totalArea(truth), 1e-6);
  EXPECT_TRUE(areaVector(m).isApprox(areaVector(truth), 1e-6)) << "orientation";
  if (c.exactTriangles) {
    EXPECT_EQ(keys(m), keys(truth));
  }
  std::set<std::array<double, 3>> got, want;
  for (const Vec3& p : m.positions) got.insert({p.x(), p.y(), p.z()});
  for (const Vec3& p : truth.positions) want.insert({p.x(), p.y(), p.z()});
  EXPECT_EQ(got, want);
  const MeshTopology topo = buildTopology(m);
  EXPECT_EQ(topo.boundaryEdgeCount, 2);
  EXPECT_EQ(topo.nonManifoldEdgeCount, 1);
  if (c.keepsQuad) {
    // One quad, whose two triangles are the base (z = 0); the order of the
    // polygons may differ from the file's (Assimp sorts by primitive type).
    ASSERT_EQ(m.polygonSizes.size(), 6u);
    EXPECT_EQ(std::count(m.polygonSizes.begin(), m.polygonSizes.end(), 4), 1);
    int t = 0;
    for (int size : m.polygonSizes) {
      for (int k = 0; k < size - 2; ++k, ++t) {
        const bool onBase = m.positions[m.triangles[t][0]].z() == 0 && m.positions[m.triangles[t][1]].z() == 0 &&
                            m.positions[m.triangles[t][2]].z() == 0;
        EXPECT_EQ(onBase, size == 4) << "triangle " << t;
      }
    }
    const PolygonMesh p = readPolygonMesh(path);
    EXPECT_EQ(p.faceCount(), 6);
    EXPECT_EQ(std::count(p.faceSizes.begin(), p.faceSizes.end(), 4), 1);
    EXPECT_EQ(p.vertexCount(), 6);
  } else {
    EXPECT_TRUE(m.polygonSizes.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formats, MeshFormats,
    ::testing::Values(FormatCase{"obj", "shape.obj", [] { return obj(Shape{}); }, true, false},
                      FormatCase{"off", "shape.off", [] { return off(Shape{}); }, true, false},
                      FormatCase{"ply_ascii", "shape_ascii.ply", [] { return plyAscii(Shape{}); }, true, false},
                      FormatCase{"ply_binary_le", "shape_le.ply", [] { return plyBinary(Shape{}, false); }, true,
                                 false},
                      FormatCase{"ply_binary_be", "shape_be.ply", [] { return plyBinary(Shape{}, true); }, true,
                                 false},
                      FormatCase{"ply_strips_ascii", "strips_ascii.ply", [] { return plyStrips(Shape{}, false); },
                                 false, false},
                      FormatCase{"ply_strips_binary", "strips_binary.ply", [] { return plyStrips(Shape{}, true); },
                                 false, false},
                      FormatCase{"stl_ascii", "shape_ascii.stl", [] { return stlAscii(Shape{}); }, false, true},
                      FormatCase{"stl_binary", "shape_binary.stl", [] { return stlBinary(Shape{}); }, false, true}),
    [](const auto& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------------------
// Damaged files: each must raise InputError naming the file.

struct BadCase {
  const char* name;
  const char* file;
  std::string (*bytes)();
  const char* mentions;  // part of the expected message ("" : any)
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

class BadMeshFiles : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadMeshFiles, RaiseInputErrorNamingTheFile) {
  const BadCase c = GetParam();
  const std::string path = write(c.file, c.bytes());
  for (int pass = 0; pass < 2; ++pass) {
    try {
      if (pass == 0)
        readMesh(path);
      else
        readPolygonMesh(path);
      ADD_FAILURE() << "no error for " << c.name;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
      EXPECT_NE(msg.find(c.mentions), std::string::npos) << msg;
    }
  }
}

std::string garbage() {
  std::string g;
  std::uint32_t x = 12345;
  for (int i = 0; i < 3000; ++i) {
    x = x * 1664525u + 1013904223u;
    g.push_back(static_cast<char>(x >> 24));
  }
  return g;
}

INSTANTIATE_TEST_SUITE_P(
    Damaged, BadMeshFiles,
    ::testing::Values(
        BadCase{"obj_nan", "nan.obj", [] { return replaced(obj(Shape{}), "v 2 0 0", "v 2 nan 0"); }, "non-finite"},
        BadCase{"obj_inf", "inf.obj", [] { return replaced(obj(Shape{}), "v 2 0 0", "v 2 inf 0"); }, "non-finite"},
        BadCase{"obj_index", "index.obj", [] { return obj(Shape{}) + "f 1 2 9\n"; }, "out of range"},
        BadCase{"obj_negative_index", "negative.obj", [] { return obj(Shape{}) + "f 1 2 -9\n"; }, "out of range"},
        BadCase{"obj_truncated", "truncated.obj", [] { return obj(Shape{}).substr(0, 60); }, ""},
        BadCase{"obj_no_faces", "nofaces.obj", [] { return std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n"); }, ""},
        BadCase{"obj_garbage", "garbage.obj", garbage, ""},
        BadCase{"obj_empty", "empty.obj", [] { return std::string(); }, "empty"},
        BadCase{"off_nan", "nan.off", [] { return replaced(off(Shape{}), "\n2 0 0", "\n2 nan 0"); }, "non-finite"},
        BadCase{"off_index", "index.off", [] { return replaced(off(Shape{}), "3 1 0 5", "3 1 0 17"); },
                "out of range"},
        BadCase{"off_truncated", "truncated.off", [] { return off(Shape{}).substr(0, 70); }, ""},
        BadCase{"off_garbage", "garbage.off", garbage, ""},
        BadCase{"ply_nan", "nan.ply", [] { return replaced(plyAscii(Shape{}), "\n2 0 0", "\n2 nan 0"); },
                "non-finite"},
        BadCase{"ply_index", "index.ply", [] { return replaced(plyAscii(Shape{}), "3 1 0 5", "3 1 0 17"); },
                "out of range"},
        BadCase{"ply_truncated_ascii", "truncated_ascii.ply",
                [] { return plyAscii(Shape{}).substr(0, plyAscii(Shape{}).size() - 10); }, "truncated"},
        BadCase{"ply_truncated_binary", "truncated_binary.ply",
                [] { return plyBinary(Shape{}, false).substr(0, plyBinary(Shape{}, false).size() - 60); },
                "truncated"},
        BadCase{"ply_strip_index", "strip_index.ply",
                [] { return replaced(plyStrips(Shape{}, false), " 0 3 1 2 2", " 0 3 1 2 40"); }, "out of range"},
        // Misaligned data leaves faces of no corners (Assimp's post-processing crashed on them).
        BadCase{"ply_face_without_corners", "corners.ply",
                [] {
                  return std::string("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                                     "end_header\n0 0 0\n1 0 0\n00\n1 0 0\n0 1 0\n0 0\n3 0 1 3\n3 1 2 3\n3 0 2 3\n");
                },
                "no corners"},
        // Assimp would allocate the claimed vertices (gigabytes) before reading any.
        BadCase{"off_huge_count", "huge.off",
                [] { return std::string("OFF\n# a comment\n1000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"); },
                "more than the file's"},
        // Assimp took it for PLY and never ended reading its header.
        BadCase{"ply_bad_magic", "magic.ply",
                [] { return std::string("ply\xe1\nformat ascii 1.0\nelement vertex 1\nproperty float x\nder\n0\n"); },
                "not a PLY file"},
        BadCase{"off_count_overflow", "overflow.off",
                [] { return std::string("OFF 44\n77777777777777777777777777 0\n0 0 0\n"); }, "too large"},
        BadCase{"off_count_digits_then_junk", "junk.off",
                [] { return std::string("OFF 44\n77777777777777777777]777 0\n0 0 0\n"); }, "too large"},
        // The vertex count glued to the keyword (found by fuzzing: Assimp asked for 34 GB).
        BadCase{"off_count_after_keyword", "glued.off",
                [] { return std::string("OFF747774 0777777777777777 z\nproperty list uchar\n"); }, "more than the file's"},
        BadCase{"off_counts_without_keyword", "nokeyword.off",
                [] { return std::string("000006304762940730436505 0436505 0 1 0 0\nv 001 0\n"); }, "more than the file's"},
        BadCase{"off_count_fits_then_junk", "junk2.off",
                [] { return std::string("OFF 4\n900000000x 0\n0 0 0\n"); }, "more than the file's"},
        BadCase{"ply_format_version", "version.ply",
                [] { return replaced(plyStrips(Shape{}, false), "format ascii 1.0", "format ascii 0\xca\xca" "3"); },
                "format line"},
        BadCase{"ply_end_header_trailing", "end.ply",
                [] { return replaced(plyStrips(Shape{}, false), "end_header\n", "end_header\v0  3\n"); },
                "end_header line"},
        // A list count of 7.7e22 on an ASCII face line: Assimp allocated the
        // list (20 GB) before reading it (found by fuzzing).
        BadCase{"ply_list_count_beyond_line", "listcount.ply",
                [] {
                  return std::string("ply\nformat ascii 1.0\nelement vertex 4\nelement face 2\n"
                                     "property list uchar int vertex_indices\nend_header\n1 0 0\n0 1 0\n0 0 1\n"
                                     "3 x 44\n77777777777700200049560 0 0 0\n3 0 1 2\n");
                },
                "its line holds 3"},
        BadCase{"ply_element_twice", "twice.ply",
                [] {
                  return std::string("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nelement vertex 3\n"
                                     "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                                     "property list uchar int vertex_indices\nend_header\n0\n0 0 0\n1 0 0\n0 1 0\n"
                                     "3 0 1 2\n");
                },
                "declared twice"},
        BadCase{"ply_ascii_nul", "nul.ply",
                [] { return replaced(plyAscii(Shape{}), "\n2 0 0", std::string("\n2 0\0 0", 7)); }, "NUL byte"},
        BadCase{"ply_no_vertex_element", "novertex.ply",
                [] { return std::string("ply\nformat ascii 1.0\nelement face 0\nend_header\n"); }, "no vertex element"},
        BadCase{"ply_bad_header", "header.ply", [] { return std::string("ply\nformat ascii 1.0\nelement vertex\n"); },
                "PLY"},
        BadCase{"ply_garbage", "garbage.ply", [] { return "ply\n" + garbage(); }, ""},
        BadCase{"stl_nan", "nan.stl", [] { return replaced(stlAscii(Shape{}), "vertex 2 0 0", "vertex 2 nan 0"); },
                "non-finite"},
        BadCase{"stl_truncated_ascii", "truncated_ascii.stl", [] { return stlAscii(Shape{}).substr(0, 200); }, ""},
        BadCase{"stl_truncated_binary", "truncated_binary.stl",
                [] { return stlBinary(Shape{}).substr(0, stlBinary(Shape{}).size() - 20); }, "truncated"},
        BadCase{"stl_garbage", "garbage.stl", garbage, ""},
        BadCase{"stl_empty", "empty.stl", [] { return std::string(); }, "empty"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(MeshReader, MissingFile) {
  const std::string path = (scratch() / "does_not_exist.obj").string();
  EXPECT_THROW(readMesh(path), InputError);
  EXPECT_FALSE(looksLikeMesh((scratch() / "x.txt").string(), "hello\nworld\n"));
}

TEST(MeshReader, CollapsedFacesAreDroppedWithAWarning) {
  // Vertex 5 coincides with vertex 3: after welding, the third triangle
  // repeats a vertex and carries no surface (the second and fourth become
  // the same triangle, which is kept: a valid, if odd, mesh).
  const std::string path =
      write("collapsed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 2 4 5\nf 2 3 5\nf 2 4 3\n");
  std::vector<std::string> warnings;
  const TriMesh m = readMesh(path, &warnings);
  EXPECT_EQ(m.vertexCount(), 4);
  EXPECT_EQ(m.triangleCount(), 3);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("dropped 1"), std::string::npos) << warnings[0];
  EXPECT_EQ(warnings[0], "read only in part: dropped 1 of 4 faces (1 repeats a vertex)");
  EXPECT_TRUE(isPartialReadWarning(warnings[0]));
}

// Points and lines hold no surface and are not drawn: counted as a partial
// read, in OBJ (p, l and two-corner f) and PLY (a face of two corners).
TEST(MeshReader, PointsAndLinesAreCountedAsLeftOut) {
  const std::string tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  std::vector<std::string> warnings;
  const TriMesh m = readMesh(write("lines.obj", tet + "f 1 4\nl 2 3\np 1\n"), &warnings);
  EXPECT_EQ(m.triangleCount(), 4);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "read only in part: dropped 3 of 7 faces (3 are points or lines)");
  warnings.clear();
  readMesh(write("line.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 5\nproperty list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n2 0 1\n"),
           &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "read only in part: dropped 1 of 5 faces (1 is a point or line)");
  warnings.clear();
  readMesh(write("tet.obj", tet), &warnings);
  EXPECT_TRUE(warnings.empty());
}

// ---------------------------------------------------------------------------
// The shared meshes.

struct SharedCase {
  const char* file;
  int vertices, triangles;
  int quads;  // polygons with 4 corners in the source
};

class SharedMeshes : public ::testing::TestWithParam<SharedCase> {};

TEST_P(SharedMeshes, LoadWithTheirCounts) {
  SILIMP_NEED_SHARED_DATA();
  const SharedCase c = GetParam();
  const std::string path = test::sharedData(std::string("mesh/") + c.file);
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  EXPECT_TRUE(looksLikeMesh(path, head));
  std::vector<std::string> warnings;
  const TriMesh m = readMesh(path, &warnings);
  EXPECT_EQ(m.vertexCount(), c.vertices);
  EXPECT_EQ(m.triangleCount(), c.triangles);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  if (c.quads > 0) {
    EXPECT_EQ(std::count(m.polygonSizes.begin(), m.polygonSizes.end(), 4), c.quads);
  } else {
    EXPECT_TRUE(m.polygonSizes.empty());
  }
  validateMesh(m);
}

// Counts from ../shared/data/SOURCES.md, except the bunny: its file lists
// 35947 vertices of which 1113 no face uses (the reader drops them). The
// spot control mesh's 180 faces are 4 triangles, 160 quads and 16 pentagons.
INSTANTIATE_TEST_SUITE_P(Shared, SharedMeshes,
                         ::testing::Values(SharedCase{"stanford-bunny.obj", 34834, 69451, 0},
                                           SharedCase{"armadillo.obj", 43243, 86482, 0},
                                           SharedCase{"face.obj", 25905, 51712, 0},
                                           SharedCase{"cow.obj", 2903, 5804, 0},
                                           SharedCase{"fandisk.off", 7229, 14454, 0},
                                           SharedCase{"spot/spot_triangulated.obj", 2930, 5856, 0},
                                           SharedCase{"spot/spot_quadrangulated.obj", 2930, 5856, 2928},
                                           SharedCase{"spot/spot_control_mesh.obj", 188, 372, 160},
                                           SharedCase{"bob/bob_tri.obj", 5344, 10688, 0}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(SharedMeshes, BunnyVertexCountMatchesItsFacesIndependently) {
  SILIMP_NEED_SHARED_DATA();
  // Count the distinct vertex indices the faces use, straight from the text.
  std::ifstream in(test::sharedData("mesh/stanford-bunny.obj"));
  std::set<int> used;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("f ", 0) == 0) {
      std::istringstream w(line.substr(2));
      std::string tok;
      while (w >> tok) used.insert(std::stoi(tok));
    }
  EXPECT_EQ(static_cast<int>(used.size()), 34834);
}

TEST(SharedMeshes, ControlMeshKeepsItsPolygons) {
  SILIMP_NEED_SHARED_DATA();
  const PolygonMesh p = readPolygonMesh(test::sharedData("mesh/spot/spot_control_mesh.obj"));
  EXPECT_EQ(p.vertexCount(), 188);
  EXPECT_EQ(p.faceCount(), 180);
  EXPECT_EQ(std::count(p.faceSizes.begin(), p.faceSizes.end(), 3), 4);
  EXPECT_EQ(std::count(p.faceSizes.begin(), p.faceSizes.end(), 4), 160);
  EXPECT_EQ(std::count(p.faceSizes.begin(), p.faceSizes.end(), 5), 16);
}

}  // namespace
}  // namespace silimp
