// The checked YAML reader: every getter that refuses a value names the file,
// the line and the dotted key; NaN, infinities and out-of-range numbers are
// refused; the pose syntax round-trips against Eigen.
#include "planner/yaml/checked_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <string>

namespace {

using planner::yaml::Error;
using planner::yaml::Value;

Value doc(const std::string& text) {
  return planner::yaml::parse(text, "test.yaml");
}

// Runs `read`, expects an Error at `line` for `key` whose problem contains `problem`.
void expect_error(const std::function<void()>& read, int line, const std::string& key,
                  const std::string& problem) {
  try {
    read();
    ADD_FAILURE() << "no error (expected key '" << key << "': " << problem << ")";
  } catch (const Error& error) {
    EXPECT_EQ(error.source(), "test.yaml");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(error.problem().find(problem), std::string::npos)
        << "problem: " << error.problem() << "\nmissing: " << problem;
    EXPECT_EQ(std::string(error.what()), error.info().message());
  }
}

TEST(CheckedYamlMessage, NamesFileLineKeyAndProblem) {
  const planner::yaml::ErrorInfo info{"handctl.yaml", "rt.rate_hz", 12, "must be in [10, 10000]"};
  EXPECT_EQ(info.message(), "handctl.yaml:12: key 'rt.rate_hz': must be in [10, 10000]");
}

TEST(CheckedYamlMessage, LeavesOutAnUnknownLineAndAnEmptyKey) {
  EXPECT_EQ((planner::yaml::ErrorInfo{"a.yaml", "x", 0, "p"}).message(), "a.yaml: key 'x': p");
  EXPECT_EQ((planner::yaml::ErrorInfo{"a.yaml", "", 3, "p"}).message(), "a.yaml:3: p");
}

TEST(CheckedYamlNumber, ReadsAnInRangeNumber) {
  EXPECT_DOUBLE_EQ(doc("a: {b: 2.5}\n")["a"]["b"].number(0, 10), 2.5);
}

TEST(CheckedYamlNumber, TextIsRefusedWithFileLineAndKey) {
  const Value root = doc("a:\n  b:\n    c: fast\n");
  expect_error([&] { root["a"]["b"]["c"].number(0, 1); }, 3, "a.b.c",
               "must be a number, got 'fast'");
  EXPECT_THROW(
      {
        try {
          root["a"]["b"]["c"].number(0, 1);
        } catch (const Error& error) {
          EXPECT_STREQ(error.what(), "test.yaml:3: key 'a.b.c': must be a number, got 'fast'");
          throw;
        }
      },
      Error);
}

TEST(CheckedYamlNumber, OutOfRangeNamesTheRange) {
  expect_error([&] { doc("x: 1\ny: 20\n")["y"].number(0, 10); }, 2, "y",
               "must be in [0, 10], got 20");
}

TEST(CheckedYamlNumber, NanAndInfinitiesAreRefused) {
  for (const char* text : {".nan", ".inf", "-.inf", ".NaN"}) {
    const Value root = doc(std::string("v: ") + text + "\n");
    expect_error([&] { root["v"].number(-1e300, 1e300); }, 1, "v", "must be a finite number");
  }
}

TEST(CheckedYamlNumber, AListIsNotANumber) {
  expect_error([&] { doc("v: [1]\n")["v"].number(0, 2); }, 1, "v", "must be a number, got a list");
}

TEST(CheckedYamlNumber, AnAbsentKeyIsRequiredAtItsMappingsLine) {
  const Value root = doc("top: 1\nrt:\n  other: 2\n");
  expect_error([&] { root["rt"]["rate_hz"].number(1, 2); }, 3, "rt.rate_hz",
               "is required but missing");
}

TEST(CheckedYamlNumber, TheFallbackIsGivenOnlyForAnAbsentKey) {
  const Value root = doc("a: 3\n");
  EXPECT_DOUBLE_EQ(root["b"].number_or(7, 0, 10), 7.0);
  EXPECT_DOUBLE_EQ(root["a"].number_or(7, 0, 10), 3.0);
  expect_error([&] { root["a"].number_or(7, 0, 1); }, 1, "a", "must be in [0, 1]");
}

TEST(CheckedYamlInteger, FractionsAndOutOfRangeAreRefused) {
  const Value root = doc("n: 3.5\nm: 100\nk: 42\n");
  expect_error([&] { root["n"].integer(0, 10); }, 1, "n", "must be an integer, got '3.5'");
  expect_error([&] { root["m"].integer(0, 10); }, 2, "m", "must be in [0, 10], got 100");
  EXPECT_EQ(root["k"].integer(0, 100), 42);
  EXPECT_EQ(root["none"].integer_or(5, 0, 10), 5);
}

TEST(CheckedYamlBoolean, OnlyTrueOrFalse) {
  const Value root = doc("a: true\nb: sometimes\n");
  EXPECT_TRUE(root["a"].boolean());
  EXPECT_FALSE(root["c"].boolean_or(false));
  expect_error([&] { root["b"].boolean(); }, 2, "b", "must be true or false, got 'sometimes'");
}

TEST(CheckedYamlText, EmptyStringsAndListsAreRefused) {
  const Value root = doc("a: ''\nb: [x]\nc: name\n");
  expect_error([&] { root["a"].text(); }, 1, "a", "must be a non-empty string");
  expect_error([&] { root["b"].text(); }, 2, "b", "must be a non-empty string, got a list");
  EXPECT_EQ(root["c"].text(), "name");
  EXPECT_EQ(root["d"].text_or("default"), "default");
}

TEST(CheckedYamlOneOf, ListsTheChoices) {
  const Value root = doc("format: quaternion\n");
  expect_error(
      [&] {
        root["format"].one_of({"position-angles", "position-matrix"});
      },
      1, "format", "must be one of position-angles, position-matrix, got 'quaternion'");
  EXPECT_EQ(root["other"].one_of_or("b", {"a", "b"}), "b");
}

TEST(CheckedYamlKeys, AnUnknownKeyIsNamedAtItsLineWithTheKnownOnes) {
  const Value root = doc("rt:\n  rate_hz: 500\n  rate_hzz: 1\n");
  expect_error(
      [&] {
        root["rt"].only_keys({"rate_hz", "period_s"});
      },
      3, "rt.rate_hzz", "unknown key (known: rate_hz, period_s)");
  EXPECT_NO_THROW(doc("a: 1\n").only_keys({"a", "b"}));
}

TEST(CheckedYamlKeys, AScalarIsNotAMapping) {
  const Value root = doc("a: 3\n");
  expect_error([&] { root["a"].only_keys({"x"}); }, 1, "a", "must be a mapping, got '3'");
  expect_error([&] { (void)root["a"]["x"]; }, 1, "a", "must be a mapping");
  expect_error([&] { doc("- 1\n").only_keys({"x"}); }, 1, "", "must be a mapping, got a list");
}

TEST(CheckedYamlList, ItemsAreKeyedByIndexAndCounted) {
  const Value root = doc("dofs:\n  - {name: a, max: 1}\n  - {name: b, max: x}\n");
  const auto dofs = root["dofs"].items(1, 4, "DOF descriptions");
  ASSERT_EQ(dofs.size(), 2U);
  EXPECT_EQ(dofs[0]["name"].text(), "a");
  expect_error([&] { dofs[1]["max"].number(0, 2); }, 3, "dofs[1].max", "must be a number");
  expect_error([&] { root["dofs"].items(3, 4, "DOF descriptions"); }, 2, "dofs",
               "must be a list of 3 to 4 DOF descriptions, got 2 items");
  expect_error([&] { doc("d: 5\n")["d"].items(); }, 1, "d", "must be a list of entries, got '5'");
}

TEST(CheckedYamlNumbers, ExactlyNFiniteNumbersInRange) {
  const Value root = doc("a: [1, 2]\nb: [1, .inf, 3]\nc: [1, 2, 30]\nd: [0.5, 1.5]\n");
  expect_error([&] { root["a"].numbers(3, 0, 10); }, 1, "a",
               "must be a list of 3 numbers, got 2 items");
  expect_error([&] { root["b"].numbers(3, 0, 10); }, 2, "b[1]", "must be a finite number");
  expect_error([&] { root["c"].vector3(0, 10); }, 3, "c[2]", "must be in [0, 10], got 30");
  EXPECT_EQ(root["d"].numbers(2, 0, 2), (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(root["d"].number_list(0, 2).size(), 2U);
  expect_error([&] { root["d"].number_list(0, 1); }, 4, "d[1]", "must be in [0, 1], got 1.5");
}

TEST(CheckedYamlDirection, TheZeroVectorIsRefusedAndOthersAreKeptAsWritten) {
  const Value root = doc("up: [0, 0, 2]\nnone: [0, 0, 0]\nnan: [0, .nan, 1]\n");
  EXPECT_EQ(root["up"].direction(), planner::Vector3(0, 0, 2));
  expect_error([&] { root["none"].direction(); }, 2, "none", "must be a direction");
  expect_error([&] { root["nan"].direction(); }, 3, "nan[1]", "must be a finite number");
}

TEST(CheckedYamlDirection, ADirectionWithoutAFiniteLengthIsRefused) {
  // Each component finite, the length (its square overflows) not:
  // normalised, such a direction is NaN or zero.
  const Value root = doc("huge: [1e308, 1e308, 0]\nlong: [1e200, 0, 0]\nbig: [1e150, 0, 0]\n");
  expect_error([&] { root["huge"].direction(); }, 1, "huge", "finite length");
  expect_error([&] { root["long"].direction(); }, 2, "long", "finite length");
  EXPECT_EQ(root["big"].direction(), planner::Vector3(1e150, 0, 0));
}

TEST(CheckedYamlPose, BothKeysAreOptionalAndDefaultToZero) {
  const Value root = doc("a: {}\nb: {xyz: [1, 2, 3]}\nc: {rpy: [0, 0, 1.5707963267948966]}\n");
  EXPECT_TRUE(root["a"].pose().isApprox(planner::Pose::Identity()));
  EXPECT_TRUE(root["missing"].pose_or_identity().isApprox(planner::Pose::Identity()));
  const planner::Pose b = root["b"].pose();
  EXPECT_EQ(b.translation(), planner::Vector3(1, 2, 3));
  EXPECT_TRUE(b.linear().isIdentity());
  const planner::Pose c = root["c"].pose();
  EXPECT_TRUE(c.translation().isZero());
  EXPECT_TRUE((c.linear() * planner::Vector3::UnitX()).isApprox(planner::Vector3::UnitY()));
}

// URDF: fixed axes, roll first. Roll 90 deg takes y to z, then pitch 90 deg
// about the fixed y takes z to x: y ends on x.
TEST(CheckedYamlPose, RpyIsUrdfFixedAxisRollThenPitchThenYaw) {
  const double half_pi = std::numbers::pi / 2;
  const planner::Matrix3 R =
      planner::yaml::rotation_from_rpy(planner::Vector3(half_pi, half_pi, 0));
  EXPECT_TRUE((R * planner::Vector3::UnitY()).isApprox(planner::Vector3::UnitX(), 1e-12));
  const planner::Vector3 rpy(0.1, -0.4, 2.0);
  const planner::Matrix3 expected = (Eigen::AngleAxisd(rpy.z(), planner::Vector3::UnitZ()) *
                                     Eigen::AngleAxisd(rpy.y(), planner::Vector3::UnitY()) *
                                     Eigen::AngleAxisd(rpy.x(), planner::Vector3::UnitX()))
                                        .toRotationMatrix();
  EXPECT_TRUE(planner::yaml::rotation_from_rpy(rpy).isApprox(expected, 1e-15));
}

TEST(CheckedYamlPose, RandomPosesRoundTripThroughTheTextSyntax) {
  std::mt19937 random(14);
  std::uniform_real_distribution<double> position(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    planner::Pose X = planner::Pose::Identity();
    X.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    X.translation() = planner::Vector3(position(random), position(random), position(random));
    if (trial < 2) {  // gimbal lock: pitch +-90 deg
      const double pitch = trial == 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2;
      X.linear() = planner::yaml::rotation_from_rpy(planner::Vector3(0.3, pitch, 1));
    }
    const planner::Vector3 rpy = planner::yaml::rpy_from_rotation(X.linear());
    char text[256];
    std::snprintf(
        text, sizeof text, "X: {xyz: [%.17g, %.17g, %.17g], rpy: [%.17g, %.17g, %.17g]}\n",
        X.translation().x(), X.translation().y(), X.translation().z(), rpy.x(), rpy.y(), rpy.z());
    const planner::Pose read = doc(text)["X"].pose();
    EXPECT_TRUE(read.matrix().isApprox(X.matrix(), 1e-12)) << text;
  }
}

TEST(CheckedYamlPose, TheOldMatrixFormSaysWhatTheSyntaxIsNow) {
  const Value root = doc("X_WorldTracker: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]\n");
  expect_error([&] { root["X_WorldTracker"].pose(); }, 1, "X_WorldTracker",
               "a pose is now {xyz: [x, y, z], rpy: [roll, pitch, yaw]}");
  expect_error([&] { root["X_WorldTracker"].pose(); }, 1, "X_WorldTracker",
               "list of 16 numbers (the old row-major 4x4 matrix form) is no longer read");
}

TEST(CheckedYamlPose, BadPartsAreNamed) {
  const Value root =
      doc("a: {xyz: [0, 0], rpy: [0, 0, 0]}\n"
          "b: {xyz: [0, 0, 0], rpy: [0, 0, 90]}\n"
          "c: {xyz: [0, .nan, 0]}\n"
          "d: {xyz: [0, 0, 0], quat: [1, 0, 0, 0]}\n"
          "e: identity\n");
  expect_error([&] { root["a"].pose(); }, 1, "a.xyz", "must be a list of 3 numbers");
  expect_error([&] { root["b"].pose(); }, 2, "b.rpy[2]", "must be in [-6.28319, 6.28319], got 90");
  expect_error([&] { root["c"].pose(); }, 3, "c.xyz[1]", "must be a finite number");
  expect_error([&] { root["d"].pose(); }, 4, "d.quat", "unknown key (known: xyz, rpy)");
  expect_error([&] { root["e"].pose(); }, 5, "e", "must be a pose {xyz:");
}

TEST(CheckedYamlDocument, AssigningAValueLeavesTheDocumentAlone) {
  const Value root = doc("a: 1\nb: 2\n");
  Value value = root["a"];
  value = root["b"];
  EXPECT_EQ(value.key(), "b");
  EXPECT_EQ(value.integer(0, 9), 2);
  EXPECT_EQ(root["a"].integer(0, 9), 1);
}

TEST(CheckedYamlDocument, InvalidYamlGivesTheLine) {
  try {
    doc("a: 1\nb: [unclosed\n");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.source(), "test.yaml");
    EXPECT_GT(error.line(), 1);
    EXPECT_TRUE(error.key().empty());
    EXPECT_EQ(error.problem().rfind("not valid YAML: ", 0), 0U) << error.problem();
  }
}

TEST(CheckedYamlDocument, AMissingFileIsNamed) {
  try {
    planner::yaml::load_file("/nonexistent/file.yaml");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/file.yaml: cannot open the file");
  }
}

}  // namespace
