// handctl tracker-echo end to end: the test owns a pseudo-terminal, runs the
// real binary on its slave side and plays the Flock on the master side,
// with noise, then checks every printed pose within one quantum.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "flock_test_records.hpp"

namespace {

constexpr double kRangeIn = 36.0;
constexpr double kPositionQuantumM = kRangeIn * 0.0254 / 8192.0;
constexpr double kAngleQuantumRad = std::numbers::pi / 8192.0;

struct Pose {
  double x_in, y_in, z_in, z_deg, y_deg, x_deg;
};

struct Child {
  pid_t pid = -1;
  std::string stdout_path;
  std::string stderr_path;
};

Child start_handctl(const std::vector<std::string>& arguments, const std::string& tag) {
  Child child;
  child.stdout_path = ::testing::TempDir() + "tracker_echo_" + tag + ".out";
  child.stderr_path = ::testing::TempDir() + "tracker_echo_" + tag + ".err";
  child.pid = ::fork();
  if (child.pid == 0) {
    const int out = ::open(child.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(child.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv;
    std::string program = HANDCTL_PATH;
    argv.push_back(program.data());
    std::vector<std::string> copies = arguments;
    for (auto& argument : copies) {
      argv.push_back(argument.data());
    }
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return child;
}

int wait_exit_code(const Child& child) {
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_file(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

struct PtyPair {
  int master = -1;
  int slave = -1;  // kept open and raw so bytes written early are not cooked
  std::string slave_path;
  PtyPair() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
      return;
    }
    slave_path = ::ptsname(master);
    slave = ::open(slave_path.c_str(), O_RDWR | O_NOCTTY);
    termios settings{};
    ::tcgetattr(slave, &settings);
    ::cfmakeraw(&settings);
    ::tcsetattr(slave, TCSANOW, &settings);
  }
  ~PtyPair() {
    if (slave >= 0) {
      ::close(slave);
    }
    if (master >= 0) {
      ::close(master);
    }
  }
  void write(const std::vector<std::uint8_t>& bytes) const {
    ASSERT_EQ(::write(master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
};

std::vector<Pose> test_poses() {
  std::vector<Pose> poses;
  for (int i = 0; i < 10; ++i) {
    const double s = i - 4.5;
    poses.push_back({3.0 * s, -2.0 * s + 1.0, 10.0 - s, 17.0 * s, -8.0 * s, 179.0 - 3.0 * i});
  }
  return poses;
}

std::vector<std::uint8_t> bytes_of(const Pose& pose) {
  return test_flock::record_bytes(test_flock::position_angles_words(
      pose.x_in, pose.y_in, pose.z_in, pose.z_deg, pose.y_deg, pose.x_deg, kRangeIn));
}

// Records 3 (a byte dropped) and 6 (a stray phasing bit) are lost; the rest
// must come through. Garbage before the first record.
std::vector<std::uint8_t> noisy_stream(const std::vector<Pose>& poses) {
  std::vector<std::uint8_t> stream{0x13, 0x55, 0x00, 0x7F};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::vector<std::uint8_t> record = bytes_of(poses[i]);
    if (i == 3) {
      record.erase(record.begin() + 7);
    }
    if (i == 6) {
      record[5] |= 0x80;
    }
    stream.insert(stream.end(), record.begin(), record.end());
  }
  return stream;
}

void expect_lines_match(const std::string& output, const std::vector<Pose>& expected) {
  std::istringstream lines(output);
  std::string line;
  std::size_t index = 0;
  double last_t_s = -1.0;
  while (std::getline(lines, line)) {
    if (line.starts_with("#")) {
      continue;
    }
    ASSERT_LT(index, expected.size()) << "extra line: " << line;
    std::istringstream fields(line);
    double t_s, x, y, z, roll, pitch, yaw;
    ASSERT_TRUE(fields >> t_s >> x >> y >> z >> roll >> pitch >> yaw) << line;
    const Pose& pose = expected[index];
    const double deg = std::numbers::pi / 180.0;
    EXPECT_GE(t_s, last_t_s);
    last_t_s = t_s;
    EXPECT_NEAR(x, pose.x_in * 0.0254, kPositionQuantumM + 1e-6) << line;
    EXPECT_NEAR(y, pose.y_in * 0.0254, kPositionQuantumM + 1e-6) << line;
    EXPECT_NEAR(z, pose.z_in * 0.0254, kPositionQuantumM + 1e-6) << line;
    EXPECT_NEAR(yaw, pose.z_deg * deg, kAngleQuantumRad + 1e-6) << line;
    EXPECT_NEAR(pitch, pose.y_deg * deg, kAngleQuantumRad + 1e-6) << line;
    EXPECT_NEAR(roll, pose.x_deg * deg, kAngleQuantumRad + 1e-6) << line;
    ++index;
  }
  EXPECT_EQ(index, expected.size());
}

std::vector<Pose> surviving(const std::vector<Pose>& poses) {
  std::vector<Pose> kept;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i != 3 && i != 6) {
      kept.push_back(poses[i]);
    }
  }
  return kept;
}

}  // namespace

TEST(HandctlTrackerEcho, NoInitParsesANoisyStreamAndPrintsPosesWithinQuantisation) {
  PtyPair pty;
  ASSERT_FALSE(pty.slave_path.empty());
  const std::vector<Pose> poses = test_poses();
  pty.write(noisy_stream(poses));
  const Child child = start_handctl(
      {"tracker-echo", "--port", pty.slave_path, "--no-init", "--count", "8", "--timeout-s", "5"},
      "noinit");
  ASSERT_EQ(wait_exit_code(child), 0) << read_file(child.stderr_path);
  const std::string output = read_file(child.stdout_path);
  expect_lines_match(output, surviving(poses));
  // 4 garbage + 11 of the cut record 3 + 5 before the stray bit in 6 + 7 from it.
  EXPECT_NE(output.find("# records 8 resyncs 4 bytes_dropped 27"), std::string::npos) << output;
  std::array<std::uint8_t, 16> sent{};
  ::fcntl(pty.master, F_SETFL, ::fcntl(pty.master, F_GETFL) | O_NONBLOCK);
  EXPECT_LT(::read(pty.master, sent.data(), sent.size()), 1) << "--no-init sends nothing";
}

TEST(HandctlTrackerEcho, InitSendsScalingFormatAndStreamAndReportsTheMissingRts) {
  PtyPair pty;
  ASSERT_FALSE(pty.slave_path.empty());
  const Child child = start_handctl(
      {"tracker-echo", "--port", pty.slave_path, "--count", "8", "--json", "--timeout-s", "5"},
      "init");
  // Wait for the start-up commands: CHANGE VALUE scaling (36 in), 'Y', '@'.
  std::vector<std::uint8_t> commands;
  for (int attempt = 0; attempt < 5000 && (commands.empty() || commands.back() != '@'); ++attempt) {
    std::array<std::uint8_t, 16> chunk{};
    const int flags = ::fcntl(pty.master, F_GETFL);
    ::fcntl(pty.master, F_SETFL, flags | O_NONBLOCK);
    const ssize_t got = ::read(pty.master, chunk.data(), chunk.size());
    if (got > 0) {
      commands.insert(commands.end(), chunk.begin(), chunk.begin() + got);
    } else {
      ::usleep(1000);
    }
  }
  const std::vector<std::uint8_t> expected_commands{'P', 3, 0, 0, 'Y', '@'};
  EXPECT_EQ(commands, expected_commands);
  const std::vector<Pose> poses = test_poses();
  pty.write(noisy_stream(poses));
  ASSERT_EQ(wait_exit_code(child), 0) << read_file(child.stderr_path);
  const std::string errors = read_file(child.stderr_path);
  EXPECT_NE(errors.find("reset: RTS high: not supported"), std::string::npos) << errors;
  const std::string output = read_file(child.stdout_path);
  std::istringstream lines(output);
  std::string line;
  std::size_t records = 0;
  while (std::getline(lines, line)) {
    if (line.starts_with("{\"t_s\"")) {
      EXPECT_NE(line.find("\"position_m\":["), std::string::npos) << line;
      EXPECT_NE(line.find("\"angles_rad\":["), std::string::npos) << line;
      ++records;
    }
  }
  EXPECT_EQ(records, 8u) << output;
  EXPECT_NE(output.find("{\"counters\":{\"records\":8,"), std::string::npos) << output;
}

TEST(HandctlTrackerEcho, BadCommandLineExitsTwoNamingTheOption) {
  const Child child =
      start_handctl({"tracker-echo", "--port", "/dev/null", "--format", "quat"}, "badformat");
  EXPECT_EQ(wait_exit_code(child), 2);
  EXPECT_NE(read_file(child.stderr_path)
                .find("--format: must be position-angles or position-matrix, not 'quat'"),
            std::string::npos);
  const Child missing = start_handctl({"tracker-echo"}, "noport");
  EXPECT_EQ(wait_exit_code(missing), 2);
  EXPECT_NE(read_file(missing.stderr_path).find("--port is required"), std::string::npos);
}
