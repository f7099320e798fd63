// Bad hand and mesh files: each gives an error naming the file and the
// problem, at load time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/models/hand_loader.hpp"
#include "planner/models/mesh_loader.hpp"
#include "planner/models/object_model.hpp"
#include "test_support/scratch_folder.hpp"

namespace planner::models {
namespace {

namespace fs = std::filesystem;

class BadInput : public ::testing::Test {
 protected:
  test_support::ScratchFolder folder{"models_bad_input_test"};
  void SetUp() override {
    fs::copy_file(std::string(HAND_DATA_DIR) + "/hands/barrett/barrett.urdf",
                  folder / "barrett.urdf", fs::copy_options::overwrite_existing);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(folder / name) << text;
    return (folder / name).string();
  }
  // Barrett description with one substitution applied.
  std::string barrett_yaml(const std::string& from, const std::string& to) {
    std::ifstream in(std::string(HAND_DATA_DIR) + "/hands/barrett/barrett.yaml");
    std::stringstream contents;
    contents << in.rdbuf();
    std::string text = contents.str();
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) {
      text.replace(at, from.size(), to);
    }
    return write("barrett_edited.yaml", text);
  }
  // Runs load, expects an error whose message contains each of `parts`.
  template <typename Load>
  void expect_error(Load&& load, const std::vector<std::string>& parts) {
    try {
      load();
      ADD_FAILURE() << "expected an error";
    } catch (const std::exception& error) {
      for (const auto& part : parts) {
        EXPECT_NE(std::string(error.what()).find(part), std::string::npos)
            << "message: " << error.what() << "\nmissing: " << part;
      }
    }
  }
};

TEST_F(BadInput, MissingHandFile) {
  expect_error([&] { load_hand((folder / "none.yaml").string()); }, {"none.yaml", "not found"});
}

TEST_F(BadInput, MalformedYamlGivesTheLine) {
  const std::string path = write("broken.yaml", "name: x\nurdf: barrett.urdf\ndofs: [\n  {a: 1\n");
  expect_error([&] { load_hand(path); }, {"broken.yaml:", "not valid YAML"});
}

TEST_F(BadInput, MalformedUrdfGivesTheLine) {
  write("broken.urdf",
        "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  expect_error([&] { load_hand((folder / "broken.urdf").string()); },
               {"broken.urdf:", "malformed XML"});
}

TEST_F(BadInput, UrdfThatUrdfdomRejects) {
  write("orphan.urdf",
        "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\">"
        "<parent link=\"a\"/><child link=\"missing\"/><limit lower=\"0\" upper=\"1\" "
        "effort=\"1\" velocity=\"1\"/></joint></robot>");
  expect_error([&] { load_hand((folder / "orphan.urdf").string()); },
               {"orphan.urdf", "not a valid URDF"});
}

TEST_F(BadInput, EigengraspLengthDifferentFromDofCount) {
  const std::string path = barrett_yaml("direction: [0, 1, 1, 1]", "direction: [0, 1, 1]");
  expect_error([&] { load_hand(path); }, {"barrett_edited.yaml:", "3 values", "4 DOFs"});
}

TEST_F(BadInput, NanInAVirtualContact) {
  const std::string path =
      barrett_yaml("position: [0.02, 0.0104, 0.0835]", "position: [.nan, 0.0104, 0.0835]");
  expect_error(
      [&] { load_hand(path); },
      {"barrett_edited.yaml:", "key 'virtual_contacts[0].position[0]'", "must be a finite number"});
}

TEST_F(BadInput, UnknownJointInACoupling) {
  const std::string path =
      barrett_yaml("{joint: f2_spread, ratio: 1}", "{joint: f9_spread, ratio: 1}");
  expect_error([&] { load_hand(path); }, {"barrett_edited.yaml:", "unknown joint 'f9_spread'"});
}

TEST_F(BadInput, UnknownFingerDriveType) {
  const std::string path =
      barrett_yaml("finger_drive: {type: self_locking,", "finger_drive: {type: worm_gear,");
  expect_error([&] { load_hand(path); },
               {"barrett_edited.yaml:", "key 'finger_drive.type'",
                "must be one of self_locking, backdrivable, got 'worm_gear'"});
}

TEST_F(BadInput, NonPositiveFingerDriveTorque) {
  const std::string path = barrett_yaml("joint_torque_nm: 0.5}", "joint_torque_nm: -0.5}");
  expect_error(
      [&] { load_hand(path); },
      {"barrett_edited.yaml:", "key 'finger_drive.joint_torque_nm': must be > 0 N m, got -0.5"});
}

TEST_F(BadInput, FingerDriveTorqueThatIsNotANumber) {
  const std::string path = barrett_yaml("joint_torque_nm: 0.5}", "joint_torque_nm: strong}");
  expect_error([&] { load_hand(path); },
               {"barrett_edited.yaml:", "key 'finger_drive.joint_torque_nm': must be a number"});
}

TEST_F(BadInput, UnknownFingerDriveKey) {
  const std::string path = barrett_yaml("joint_torque_nm: 0.5}", "torque: 0.5}");
  expect_error([&] { load_hand(path); },
               {"barrett_edited.yaml:",
                "key 'finger_drive.torque': unknown key (known: type, joint_torque_nm)"});
}

TEST_F(BadInput, FingerDriveWithoutType) {
  const std::string path = barrett_yaml("finger_drive: {type: self_locking, joint_torque_nm: 0.5}",
                                        "finger_drive: {joint_torque_nm: 0.5}");
  expect_error([&] { load_hand(path); },
               {"barrett_edited.yaml:", "key 'finger_drive.type': is required but missing"});
}

TEST_F(BadInput, UnknownTopLevelKeyIsNamedWithTheKnownOnes) {
  const std::string path = barrett_yaml("fingertip_material: rubber", "fingertip_materail: rubber");
  expect_error(
      [&] { load_hand(path); },
      {"barrett_edited.yaml:", "key 'fingertip_materail': unknown key (known: name, urdf,"});
}

TEST_F(BadInput, ApproachInTheOldMatrixFormSaysWhatTheSyntaxIsNow) {
  const std::string path =
      barrett_yaml("approach: {xyz: [0, 0, 0.0835], rpy: [0, 0, 0]}",
                   "approach: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.0835, 0, 0, 0, 1]");
  expect_error([&] { load_hand(path); },
               {"barrett_edited.yaml:90: key 'palm.approach': a pose is now {xyz: [x, y, z], "
                "rpy: [roll, pitch, yaw]}",
                "no longer read"});
}

TEST_F(BadInput, ClosingJointWithoutATorqueNamesTheJoint) {
  // No hand-wide torque, and the URDF's effort limits are 0.
  const std::string path = barrett_yaml("finger_drive: {type: self_locking, joint_torque_nm: 0.5}",
                                        "finger_drive: {type: backdrivable}");
  std::ifstream in(folder / "barrett.urdf");
  std::stringstream urdf;
  urdf << in.rdbuf();
  std::string text = urdf.str();
  for (auto at = text.find("effort=\"2\""); at != std::string::npos;
       at = text.find("effort=\"2\"", at)) {
    text.replace(at, 10, "effort=\"0\"");
  }
  write("barrett.urdf", text);
  expect_error([&] { load_hand(path); },
               {"barrett_edited.yaml", "joint 'f1_proximal'", "DOF 'f1'", "no positive URDF effort",
                "finger_drive.joint_torque_nm"});
}

TEST_F(BadInput, MimicCycle) {
  write("cycle.urdf",
        "<robot name=\"cycle\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\"/>"
        "<joint name=\"ja\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>"
        "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"jb\"/></joint>"
        "<joint name=\"jb\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
        "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"ja\"/></joint>"
        "</robot>");
  expect_error([&] { load_hand((folder / "cycle.urdf").string()); }, {"cycle.urdf", "mimic cycle"});
}

TEST_F(BadInput, MeshWithNoTriangles) {
  const std::string path = write("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_error([&] { load_object(path); }, {"empty.obj"});
}

// Found by mesh_file_fuzz (tests/fuzz/seeds/mesh_file/assimp_*): Debian's
// Assimp 5.2 never returned on this PLY header, and aborted (ai_assert in
// its triangulation) on this OFF file, taking the process with it.
TEST_F(BadInput, PlyHeaderWithoutAnEndIsRefusedBeforeAssimpSeesIt) {
  const std::string path = write("unended.ply", "ply\nformat ascii 1.0\n0 0\n\nf 1 3 elem2\nf 1");
  expect_error([&] { load_object(path); }, {"unended.ply", "PLY header line 3"});
}

TEST_F(BadInput, MeshThatCrashesAssimpIsAnErrorNotACrash) {
  std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1";
  off += '\x01';
  off += std::string(73, '\0');
  off += " 3\n3 0 3 2\n3 1 2";
  const std::string path = write("assert.off", off);
  expect_error([&] { load_object(path); }, {"assert.off", "the reader (Assimp) crashed on it"});
}

TEST_F(BadInput, MeshWithNan) {
  TriangleMesh mesh;
  mesh.vertices_m = {Vector3(0, 0, 0), Vector3(std::nan(""), 0, 0), Vector3(0, 1, 0)};
  mesh.triangles = {{0, 1, 2}};
  expect_error([&] { make_object("nan-mesh", mesh); }, {"nan-mesh", "vertex 1", "non-finite"});
}

TEST_F(BadInput, MeshInMillimetresWarnsAboutUnits) {
  const std::string path = write("tetra_mm.obj",
                                 "v 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\n"
                                 "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const ObjectModel object = load_object(path);
  ASSERT_EQ(object.warnings.size(), 1u);
  EXPECT_NE(object.warnings[0].find("wrong units"), std::string::npos) << object.warnings[0];
  EXPECT_TRUE(load_object(path, 0.001).warnings.empty());
}

TEST_F(BadInput, MissingMeshFile) {
  expect_error([&] { load_object((folder / "nothing.stl").string()); },
               {"nothing.stl", "not found"});
}

TEST_F(BadInput, UnresolvablePackageMesh) {
  write("pkg.urdf",
        "<robot name=\"p\"><link name=\"a\"><collision><geometry><mesh "
        "filename=\"package://no_such_package/m.dae\"/></geometry></collision></link></robot>");
  expect_error(
      [&] { load_hand((folder / "pkg.urdf").string(), PackagePath({folder.path().string()})); },
      {"pkg.urdf", "package://no_such_package/m.dae", "not found"});
}

}  // namespace
}  // namespace planner::models
