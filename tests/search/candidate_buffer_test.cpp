// The candidate buffer keeps the best N unique pre-grasps sorted by energy.
#include "planner/search/candidate_buffer.hpp"

#include <gtest/gtest.h>

#include <array>

namespace planner::search {
namespace {

constexpr std::array<double, 2> kAmplitudeRanges{8.0, 8.0};

Candidate at(double x_m, double energy, double amplitude = 0.0) {
  Candidate candidate;
  candidate.eigengrasp_count = 2;
  candidate.state.values[0] = amplitude;
  candidate.X_ObjectHand = Pose(Eigen::Translation3d(x_m, 0, 0));
  candidate.energy = energy;
  return candidate;
}

TEST(CandidateBuffer, KeepsCandidatesSortedBestFirst) {
  CandidateBuffer buffer({.capacity = 5, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  EXPECT_TRUE(buffer.offer(at(0.0, -1.0)));
  EXPECT_TRUE(buffer.offer(at(1.0, -3.0)));
  EXPECT_TRUE(buffer.offer(at(2.0, -2.0)));
  ASSERT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.candidates()[0].energy, -3.0);
  EXPECT_EQ(buffer.candidates()[1].energy, -2.0);
  EXPECT_EQ(buffer.candidates()[2].energy, -1.0);
}

TEST(CandidateBuffer, ACloseBetterCandidateReplacesItsNeighbour) {
  CandidateBuffer buffer({.capacity = 5, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  buffer.offer(at(0.0, -1.0));
  EXPECT_TRUE(buffer.offer(at(0.05, -2.0)));  // 0.25 of the length scale: close
  ASSERT_EQ(buffer.size(), 1u);
  EXPECT_EQ(buffer.candidates()[0].energy, -2.0);
}

TEST(CandidateBuffer, ACloseWorseCandidateIsDropped) {
  CandidateBuffer buffer({.capacity = 5, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  buffer.offer(at(0.0, -2.0));
  const std::uint64_t generation = buffer.generation();
  EXPECT_FALSE(buffer.offer(at(0.05, -1.0)));
  EXPECT_EQ(buffer.size(), 1u);
  EXPECT_EQ(buffer.generation(), generation);
}

TEST(CandidateBuffer, PostureDifferenceMakesACandidateUnique) {
  CandidateBuffer buffer({.capacity = 5, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  buffer.offer(at(0.0, -2.0, -2.0));
  EXPECT_TRUE(buffer.offer(at(0.0, -1.0, 2.0)));  // amplitudes half the range apart
  EXPECT_EQ(buffer.size(), 2u);
}

TEST(CandidateBuffer, AFullBufferAdmitsOnlyWhatBeatsItsWorst) {
  CandidateBuffer buffer({.capacity = 2, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  buffer.offer(at(0.0, -1.0));
  buffer.offer(at(1.0, -2.0));
  EXPECT_EQ(buffer.admission_energy(), -1.0);
  EXPECT_FALSE(buffer.offer(at(2.0, -0.5)));
  EXPECT_TRUE(buffer.offer(at(3.0, -1.5)));
  ASSERT_EQ(buffer.size(), 2u);
  EXPECT_EQ(buffer.candidates()[0].energy, -2.0);
  EXPECT_EQ(buffer.candidates()[1].energy, -1.5);
}

TEST(CandidateBuffer, ACandidateBetterThanSeveralCloseOnesReplacesThemAll) {
  CandidateBuffer buffer({.capacity = 5, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  buffer.offer(at(0.0, -1.0));
  buffer.offer(at(0.1, -1.1));  // 0.5 apart: both unique
  ASSERT_EQ(buffer.size(), 2u);
  EXPECT_TRUE(buffer.offer(at(0.05, -3.0)));  // within 0.25 of each
  ASSERT_EQ(buffer.size(), 1u);
  EXPECT_EQ(buffer.candidates()[0].energy, -3.0);
}

TEST(CandidateBuffer, RotationCountsInTheDistance) {
  CandidateBuffer buffer({.capacity = 5, .uniqueness_distance = 0.4, .length_scale_m = 0.2},
                         kAmplitudeRanges);
  Candidate turned = at(0.0, -1.0);
  turned.X_ObjectHand.linear() =
      Eigen::AngleAxisd(3.0, Vector3::UnitZ()).toRotationMatrix();  // 0.5*3/pi = 0.48
  EXPECT_NEAR(buffer.distance(at(0.0, -1.0), turned), 0.5 * 3.0 / 3.141592653589793, 1e-9);
}

}  // namespace
}  // namespace planner::search
