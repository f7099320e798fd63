// The guard around third-party readers of outside files (Assimp, urdfdom):
// a reader that crashes or hangs in the child gives an error naming the
// file and the reader; one that refuses the file, or reads it, does not.
#include "planner/models/read_in_child.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <stdexcept>
#include <string>

namespace {

using planner::models::read_in_child_first;

std::string error_of(const std::function<bool()>& read, int limit_ms = 20'000) {
  try {
    read_in_child_first("bad.urdf", "URDF", "urdfdom", read, limit_ms);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(ReadInChild, AReaderThatCrashesGivesAnErrorNamingTheFileAndTheReader) {
  EXPECT_THAT(error_of([] {
                std::raise(SIGSEGV);
                return true;
              }),
              ::testing::HasSubstr("bad.urdf: cannot read URDF: the reader (urdfdom) crashed on "
                                   "it (signal 11)"));
  EXPECT_THAT(error_of([] {
                std::abort();
                return true;
              }),
              ::testing::HasSubstr("crashed on it (signal 6)"));
  // AddressSanitizer ends a process with exit status 1 after its report:
  // that is a crash too, not the reader refusing the file.
  EXPECT_THAT(error_of([]() -> bool { ::_exit(1); }),
              ::testing::HasSubstr("crashed on it (exit status 1)"));
}

TEST(ReadInChild, AReaderThatHangsIsStoppedAtTheLimit) {
  EXPECT_THAT(error_of(
                  [] {
                    ::sleep(30);
                    return true;
                  },
                  200),
              ::testing::HasSubstr("bad.urdf: cannot read URDF: the reader (urdfdom) did not "
                                   "finish in 200 ms"));
}

TEST(ReadInChild, AReaderThatReadsOrRefusesTheFileIsLeftToTheCaller) {
  EXPECT_EQ(error_of([] { return true; }), "");
  EXPECT_EQ(error_of([] { return false; }), "");
}

}  // namespace
