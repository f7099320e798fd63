// The contact-set JSON reader: good input is read exactly, every bad field
// is named in the error.
#include "planner/quality/contacts_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace {

using namespace planner::quality;
using ::testing::HasSubstr;

constexpr const char* kGood = R"({
  "center": [0.0, 0.01, 0.0], "torque_scale_m": 0.05, "friction_edges": 6,
  "contacts": [
    {"position": [0.05, 0, 0], "normal": [-1, 0, 0], "friction": 0.5, "type": "point",
     "tangent": [0, 1, 0]},
    {"position": [-0.05, 0, 0], "normal": [1, 0, 0], "type": "frictionless"},
    {"position": [0, 0.05, 0], "normal": [0, -1, 0], "materials": ["rubber", "wood"]},
    {"position": [0, 0, 0.05], "normal": [0, 0, -1], "friction": 0.3, "type": "soft",
     "torsion_radius_m": 0.002},
    {"position": [0, 0, -0.05], "normal": [0, 0, 1], "friction": 0.3, "type": "soft",
     "soft_model": "torsional", "torsional_friction_m": 0.001}
  ]})";

std::string error_of(const std::string& text) {
  const ContactsParse parse = parse_contacts_json(text, "grasp.json");
  EXPECT_FALSE(parse.grasp.has_value());
  return parse.error;
}

// kGood with one substring replaced.
std::string good_with(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ContactsJson, ReadsEveryField) {
  const ContactsParse parse = parse_contacts_json(kGood, "grasp.json");
  ASSERT_TRUE(parse.grasp.has_value()) << parse.error;
  const GraspDescription& grasp = *parse.grasp;
  EXPECT_EQ(grasp.frame.center_m, planner::Vector3(0.0, 0.01, 0.0));
  EXPECT_EQ(grasp.frame.torque_scale_m, 0.05);
  EXPECT_EQ(grasp.friction_edges, 6);
  ASSERT_EQ(grasp.contacts.size(), 5u);
  EXPECT_EQ(grasp.contacts[0].type, ContactType::point);
  EXPECT_EQ(grasp.contacts[0].friction, 0.5);
  EXPECT_EQ(*grasp.contacts[0].tangent, planner::Vector3(0, 1, 0));
  EXPECT_EQ(grasp.contacts[1].type, ContactType::frictionless);
  EXPECT_EQ(grasp.contacts[2].friction, 1.0);  // rubber on wood
  EXPECT_EQ(grasp.contacts[3].type, ContactType::soft_ellipsoid);
  EXPECT_EQ(grasp.contacts[3].torsion_radius_m, 0.002);
  EXPECT_EQ(grasp.contacts[4].type, ContactType::soft_torsional);
  EXPECT_EQ(grasp.contacts[4].torsional_friction_m, 0.001);
}

TEST(ContactsJson, NotJsonIsReported) {
  EXPECT_THAT(error_of("{\"center\": [0, 0"), HasSubstr("grasp.json: not valid JSON"));
}

TEST(ContactsJson, ANumberPastDoubleRangeIsReportedNotThrown) {
  // Found by contacts_json_fuzz: nlohmann's out_of_range escaped the reader.
  const ContactsParse parse =
      parse_contacts_json(R"({"center": [0, 0, 1e6666666], "contacts": []})", "grasp.json");
  EXPECT_FALSE(parse.grasp.has_value());
  EXPECT_EQ(parse.error.rfind("grasp.json: not valid JSON: ", 0), 0u) << parse.error;
}

TEST(ContactsJson, BadFieldsAreNamed) {
  EXPECT_THAT(error_of(good_with("\"center\": [0.0, 0.01, 0.0]", "\"center\": [0.0, 0.01]")),
              HasSubstr("grasp.json: center: must be an array of 3 numbers"));
  EXPECT_THAT(error_of(good_with("\"torque_scale_m\": 0.05", "\"torque_scale_m\": 0")),
              HasSubstr("torque_scale_m: must be > 0"));
  EXPECT_THAT(error_of(good_with("\"friction_edges\": 6", "\"friction_edges\": 2.5")),
              HasSubstr("friction_edges: must be an integer"));
  EXPECT_THAT(error_of(good_with("\"normal\": [1, 0, 0]", "\"normal\": [0, 0, 0]")),
              HasSubstr("contacts[1].normal: must be a unit vector"));
  EXPECT_THAT(error_of(good_with("\"friction\": 0.5", "\"friction\": -0.5")),
              HasSubstr("contacts[0].friction: must be >= 0"));
  EXPECT_THAT(error_of(good_with("\"tangent\": [0, 1, 0]", "\"tangent\": [1, 0, 0]")),
              HasSubstr("contacts[0].tangent: must be a unit vector orthogonal to normal"));
  EXPECT_THAT(error_of(good_with("\"type\": \"point\"", "\"type\": \"sticky\"")),
              HasSubstr("contacts[0].type: must be"));
  EXPECT_THAT(error_of(good_with("\"materials\": [\"rubber\", \"wood\"]",
                                 "\"materials\": [\"rubber\", \"cheese\"]")),
              HasSubstr("contacts[2].materials: unknown material"));
  EXPECT_THAT(error_of(good_with("\"torsion_radius_m\": 0.002", "\"torsion_radius\": 0.002")),
              HasSubstr("contacts[3].torsion_radius: unknown field"));
  EXPECT_THAT(error_of(good_with("\"position\": [0, 0.05, 0]", "\"position\": [0, \"a\", 0]")),
              HasSubstr("contacts[2].position: must be an array of 3 finite numbers"));
  EXPECT_THAT(error_of(R"({"center": [0,0,0], "torque_scale_m": 1})"),
              HasSubstr("contacts: missing"));
  EXPECT_THAT(error_of(R"([1, 2])"), HasSubstr("(top level): must be an object"));
}

TEST(ContactsJson, FrictionIsRequiredForFrictionalContacts) {
  EXPECT_THAT(error_of(good_with("\"friction\": 0.5, ", "")),
              HasSubstr("contacts[0].friction: missing"));
}

}  // namespace
