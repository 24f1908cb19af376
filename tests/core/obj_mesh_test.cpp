// OBJ meshes as load_obj_mesh reads them: every number and index of the v,
// vt, vn and f lines checked as written, refused at its line and column.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/obj_mesh.h"
#include "support/temp_files.h"
#include "util/error.h"

namespace nefbm {

namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

ObjMesh load(const std::string& text) {
  // A folder of this process's own: ctest runs these tests side by side.
  static const test::TempDir dir("obj_mesh");
  MeshObject m;
  m.file = dir.path + "/obj_mesh_test.obj";
  std::ofstream(m.file, std::ios::binary) << text;
  return load_obj_mesh(m);
}

// "line:column: field: ..." of the refusal, "accepted" if none.
std::string refusal(const std::string& text) {
  try {
    load(text);
    return "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("obj_mesh_test.obj:") + 18);
  }
}

}  // namespace

TEST(ObjMesh, WellFormedFilesAreRead) {
  EXPECT_EQ(load(kTriangle + "f 1 2 3\n").indices.size(), 3u);
  // w and vertex colours; texture coordinates; every corner form; a comment;
  // CRLF line ends; relative (negative) indices; a quad, triangulated.
  const ObjMesh m = load("# a quad\r\nv 0 0 0 1\r\nv 1 0 0 0.5 0.5 0.5\r\nv 1 1 0\r\nv 0 1 0\r\nvt 0 0\r\nvt 1\r\n"
                         "vn 0 0 1\r\n  # the last corner by its offset\r\nf 1/1/1 2/2/1 3//1 -1/1\r\n");
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.indices.back(), 3u) << "-1 is the fourth vertex, the last above the face";
  EXPECT_EQ(m.normals[0].z, 1.0);
  EXPECT_TRUE(std::isnan(m.normals.back().z)) << "the last corner gives no vn";
  // A face may refer to a vertex written below it, as tinyobjloader reads it.
  EXPECT_EQ(load("f 1 2 3\n" + kTriangle).indices.size(), 3u);
}

// tinyobjloader alone reads each of these as 0, or wraps the index, and
// renders a wrong mesh without a word.
TEST(ObjMesh, MalformedNumbersAreRefusedAtTheirLineAndColumn) {
  EXPECT_EQ(refusal("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "2:3: v: must be a finite number within double range, got 'nan'");
  EXPECT_EQ(refusal("v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"), "2:5: v: must be a finite number within double range, got 'inf'");
  EXPECT_EQ(refusal("v 0 0 1e400\n"), "1:7: v: must be a finite number within double range, got '1e400'");
  EXPECT_EQ(refusal("v 0 abc 0\n"), "1:5: v: expected a number, got 'abc'");
  EXPECT_EQ(refusal("v 0 1\n"), "1:1: v: expected 3 to 7 numbers, got 2");
  EXPECT_EQ(refusal(kTriangle + "vn nan 0 1\n"), "4:4: vn: must be a finite number within double range, got 'nan'");
  EXPECT_EQ(refusal(kTriangle + "vn 0 1\n"), "4:1: vn: expected 3 numbers, got 2");
  EXPECT_EQ(refusal(kTriangle + "vt 0 0 0 0\n"), "4:1: vt: expected 1 to 3 numbers, got 4");
}

TEST(ObjMesh, FaceIndicesMustNameWhatTheFileHas) {
  EXPECT_EQ(refusal(kTriangle + "f 1 2 7\n"), "4:7: f: vertex 7 does not exist: the file has 3 vertices");
  EXPECT_EQ(refusal(kTriangle + "f 1 2 4294967299\n"), "4:7: f: vertex 4294967299 does not exist: the file has 3 vertices");
  EXPECT_EQ(refusal(kTriangle + "f 1 2 99999999999999999999\n"),
            "4:7: f: vertex 99999999999999999999 does not exist: the file has 3 vertices");
  EXPECT_EQ(refusal(kTriangle + "f 0 1 2\n"), "4:3: f: vertex 0 does not exist: the file has 3 vertices");
  EXPECT_EQ(refusal("v 0 0 0\nf -1 -2 -3\n" + kTriangle),
            "2:6: f: vertex -2 does not exist: the file has 4 vertices (1 above this line)");
  EXPECT_EQ(refusal(kTriangle + "vn 0 0 1\nf 1//1 2//2 3//1\n"), "5:11: f: normal 2 does not exist: the file has 1 normals");
  EXPECT_EQ(refusal(kTriangle + "f 1/1 2/1 3/1\n"), "4:5: f: texture coordinate 1 does not exist: the file has 0 texture coordinates");
  EXPECT_EQ(refusal(kTriangle + "vt 0 0\nf 1/1 2/ 3/1\n"), "5:9: f: expected a texture coordinate index, got ''");
  EXPECT_EQ(refusal(kTriangle + "f 1 x 3\n"), "4:5: f: expected a vertex index, got 'x'");
  EXPECT_EQ(refusal(kTriangle + "f 1 2\n"), "4:1: f: a face needs at least 3 corners, got 2");
  EXPECT_EQ(refusal(kTriangle + "f 1 2 3 # no comment after a face\n"), "4:9: f: expected a vertex index, got '#'");
}

TEST(ObjMesh, AFileWithoutFacesIsRefused) {
  EXPECT_NE(refusal(kTriangle).find("OBJ mesh has no faces"), std::string::npos);
  EXPECT_NE(refusal("this is not an OBJ file\n").find("OBJ mesh has no faces"), std::string::npos);
}

}  // namespace nefbm
