// Forward kinematics of the Robonaut, DLR II and human hands against
// fingertip positions worked out by hand from the joint origins and axes in
// models/hands/<hand>/<hand>.urdf and the DOF couplings in <hand>.yaml.
// Notation in the derivations: mm, T(x, y, z) a translation, Rx/Ry/Rz(a)
// a rotation about the frame's own axis; URDF chains compose left to right
// (origin, then the joint rotation about its axis). A finger that flexes
// about its local +x with cumulative angles t1, t1+t2, ... reaches
// u = sum l_i cos(t_1+..+t_i) along its local y and w = sum l_i sin(..)
// along its local z.
#include <gtest/gtest.h>

#include <string_view>
#include <utility>
#include <vector>

#include "planner/models/hand_loader.hpp"

namespace planner::models {
namespace {

constexpr double kOtherHandsTolerance_m = 1e-6;

// Fingertip points, in the hand frame (links[0]), for DOF values set by name;
// every other DOF is 0.
std::vector<Vector3> fingertips_at(const HandModel& hand,
                                   std::vector<std::pair<std::string_view, double>> dof_values) {
  std::vector<double> dofs(hand.dof_count(), 0.0);
  for (const auto& [name, value] : dof_values) {
    const int index = hand.dof_index(name);
    EXPECT_GE(index, 0) << name;
    if (index >= 0) {
      dofs[static_cast<std::size_t>(index)] = value;
    }
  }
  std::vector<Pose> X_HandLink(hand.link_count());
  std::vector<Vector3> tips(hand.fingertips().size());
  EXPECT_TRUE(hand.forward_kinematics(dofs, Pose::Identity(), X_HandLink));
  EXPECT_TRUE(hand.fingertip_points(X_HandLink, tips));
  return tips;
}

// robonaut.yaml lists fingertips index, middle, ring, little, thumb.
constexpr std::size_t kRobonautIndexTip = 0;
constexpr std::size_t kRobonautThumbTip = 4;

TEST(RobonautKinematics, IndexAndThumbTipsAtTheZeroPosture) {
  const std::vector<Vector3> tips = fingertips_at(load_hand("robonaut"), {});
  // Index: forearm -> wrist_pitch T(0,0,0) -> wrist_yaw T(0,5,0) -> index_abd
  // T(28,95,0) -> index_j1 T(0,0,0) -> index_j2 T(0,45,0) -> index_j3
  // T(0,28,0) -> tip point (0,22,0): straight along +y,
  // (28, 5 + 95 + 45 + 28 + 22, 0) = (28, 195, 0) mm.
  EXPECT_NEAR((tips[kRobonautIndexTip] - Vector3(0.028, 0.195, 0.0)).norm(), 0.0,
              kOtherHandsTolerance_m)
      << tips[kRobonautIndexTip].transpose();
  // Thumb: T(0,5,0) to the palm, thumb_roll T(35,20,-5) Rz(-0.785398), then
  // 45 + 30 + 25 = 100 mm along the rotated y = (sin 0.785398, cos 0.785398, 0)
  // = (0.70710667, 0.70710690, 0): (35 + 70.710667, 25 + 70.710690, -5) mm.
  EXPECT_NEAR((tips[kRobonautThumbTip] - Vector3(0.105710667, 0.095710690, -0.005)).norm(), 0.0,
              kOtherHandsTolerance_m)
      << tips[kRobonautThumbTip].transpose();
}

// wrist_pitch 0.25, wrist_yaw -0.1; index abd 0.2, MCP 0.5, PIP 0.3; thumb
// roll 0.4, pitch -0.6, MCP 0.5. Couplings (robonaut.yaml): index_pip drives
// index_j2 and index_j3 at ratio 1, thumb_mcp drives thumb_mcp and thumb_ip
// at ratio 1, so the index flexes 0.5, 0.3, 0.3 and the thumb 0.5, 0.5.
TEST(RobonautKinematics, IndexAndThumbTipsAtAFlexedPostureWithTheWristTurned) {
  const std::vector<Vector3> tips = fingertips_at(load_hand("robonaut"), {{"wrist_pitch", 0.25},
                                                                          {"wrist_yaw", -0.1},
                                                                          {"index_abd", 0.2},
                                                                          {"index_mcp", 0.5},
                                                                          {"index_pip", 0.3},
                                                                          {"thumb_roll", 0.4},
                                                                          {"thumb_pitch", -0.6},
                                                                          {"thumb_mcp", 0.5}});
  // Both tips, palm frame p -> forearm: Rx(0.25) * (T(0,5,0) + Rz(-0.1) * p).
  //
  // Index in the palm frame: index_abd at (28,95,0) turns Rz(-0.2) (axis
  // -z), so the finger's y is (sin 0.2, cos 0.2, 0). Flexion about x with
  // lengths 45, 28, 22 and cumulative angles 0.5, 0.8, 1.1:
  //   u = 45 cos 0.5 + 28 cos 0.8 + 22 cos 1.1 = 68.978118
  //   w = 45 sin 0.5 + 28 sin 0.8 + 22 sin 1.1 = 61.266682
  //   p = (28 + u sin 0.2, 95 + u cos 0.2, w) = (41.703837, 162.603148, 61.266682)
  //   T(0,5,0) + Rz(-0.1) p = (57.728719, 162.627373, 61.266682)
  //   Rx(0.25): (57.728719, 162.627373 cos .25 - 61.266682 sin .25,
  //              162.627373 sin .25 + 61.266682 cos .25)
  //            = (57.728719, 142.414062, 99.596705) mm.
  EXPECT_NEAR((tips[kRobonautIndexTip] - Vector3(0.057728719, 0.142414062, 0.099596705)).norm(),
              0.0, kOtherHandsTolerance_m)
      << tips[kRobonautIndexTip].transpose();
  // Thumb: T(35,20,-5) Rz(-0.785398) Ry(0.4) Rz(-0.6), then in thumb_prox
  //   v = (0, 45 + 30 cos 0.5 + 25 cos 1.0, 30 sin 0.5 + 25 sin 1.0)
  //     = (0, 84.835035, 35.419541)
  //   Rz(-0.6) v    = (84.835035 sin .6, 84.835035 cos .6, 35.419541)
  //                 = (47.901464, 70.017375, 35.419541)
  //   Ry(0.4)       = (x cos .4 + z sin .4, y, -x sin .4 + z cos .4)
  //                 = (57.913189, 70.017375, 13.969849)
  //   Rz(-0.785398) = (x c + y s, -x s + y c, z), c = cos .785398, s = sin .785398
  //                 = (90.460568, 8.558967, 13.969849)
  //   p = (125.460568, 28.558967, 8.969849)
  //   T(0,5,0) + Rz(-0.1) p = (127.684927, 20.891134, 8.969849)
  //   Rx(0.25) -> (127.684927, 18.022503, 13.859547) mm.
  EXPECT_NEAR((tips[kRobonautThumbTip] - Vector3(0.127684927, 0.018022503, 0.013859547)).norm(),
              0.0, kOtherHandsTolerance_m)
      << tips[kRobonautThumbTip].transpose();
}

// dlr.yaml lists fingertips f1, f2, f3, thumb.
TEST(DlrKinematics, ThumbTipAtAFlexedPosture) {
  // thumb_abd 0.2, thumb_mcp 0.6, thumb_pip 0.4; the thumb_pip DOF drives
  // thumb_j2 and thumb_j3 at ratio 1 (dlr.yaml), so the flexion angles are
  // 0.6, 0.4, 0.4. Palm -> thumb_abd T(45,35,0) Rz(-1.1), axis -z at 0.2:
  // Rz(-1.3) in total, the thumb's y is (sin 1.3, cos 1.3, 0). Lengths
  // 55, 30, 25 (tip point), cumulative angles 0.6, 1.0, 1.4:
  //   u = 55 cos 0.6 + 30 cos 1.0 + 25 cos 1.4 = 65.851707
  //   w = 55 sin 0.6 + 30 sin 1.0 + 25 sin 1.4 = 80.935709
  //   tip = (45 + u sin 1.3, 35 + u cos 1.3, w)
  //       = (45 + 63.451951, 35 + 17.615254, 80.935709) mm.
  const std::vector<Vector3> tips =
      fingertips_at(load_hand("dlr"), {{"thumb_abd", 0.2}, {"thumb_mcp", 0.6}, {"thumb_pip", 0.4}});
  EXPECT_NEAR((tips[3] - Vector3(0.108451951, 0.052615254, 0.080935709)).norm(), 0.0,
              kOtherHandsTolerance_m)
      << tips[3].transpose();
}

// human.yaml lists fingertips index, middle, ring, little, thumb; each thumb
// DOF drives one joint at ratio 1.
TEST(HumanKinematics, ThumbTipAtAFlexedPosture) {
  // thumb_rot 0.3, thumb_cmc -0.5, thumb_mcp 0.4, thumb_ip 0.6. Palm ->
  // thumb_rot T(28,18,-4) Rz(-0.785398) Ry(0.3) -> thumb_cmc Rz(-0.5), then in
  // thumb_meta: 45 to the MCP, 33 to the IP, 27 to the tip point, flexing
  // about x by 0.4 and then 0.4 + 0.6:
  //   v = (0, 45 + 33 cos 0.4 + 27 cos 1.0, 33 sin 0.4 + 27 sin 1.0)
  //     = (0, 89.983175, 35.570522)
  //   Rz(-0.5) v    = (89.983175 sin .5, 89.983175 cos .5, 35.570522)
  //                 = (43.140232, 78.967665, 35.570522)
  //   Ry(0.3)       = (51.725246, 78.967665, 21.233007)
  //   Rz(-0.785398) = (92.413841, 19.263315, 21.233007)
  //   tip = (28 + 92.413841, 18 + 19.263315, -4 + 21.233007) mm.
  const std::vector<Vector3> tips = fingertips_at(
      load_hand("human"),
      {{"thumb_rot", 0.3}, {"thumb_cmc", -0.5}, {"thumb_mcp", 0.4}, {"thumb_ip", 0.6}});
  EXPECT_NEAR((tips[4] - Vector3(0.120413841, 0.037263315, 0.017233007)).norm(), 0.0,
              kOtherHandsTolerance_m)
      << tips[4].transpose();
}

}  // namespace
}  // namespace planner::models
