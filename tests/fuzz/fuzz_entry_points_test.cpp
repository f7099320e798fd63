// Runs the fuzz bodies under the normal compiler on a few thousand random
// inputs from a fixed seed (reproducible), plus inputs biased towards valid
// frames and records so the deep paths are reached without libFuzzer.
#include "fuzz_entry_points.hpp"

#include <gtest/gtest.h>
#include <linux/input.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr std::uint32_t kSeed = 20080610;  // fixed: a failure reproduces

std::vector<std::uint8_t> random_bytes(std::mt19937& rng, std::size_t max_size) {
  std::uniform_int_distribution<std::size_t> size_dist(0, max_size);
  std::uniform_int_distribution<int> byte_dist(0, 255);
  std::vector<std::uint8_t> bytes(size_dist(rng));
  for (auto& byte : bytes) {
    byte = static_cast<std::uint8_t>(byte_dist(rng));
  }
  return bytes;
}

// A whole file (empty if unreadable), without iostreams (gcc 12 -O2 warns
// of a null dereference inside istreambuf_iterator).
std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::vector<std::uint8_t> bytes;
  if (std::FILE* file = std::fopen(path.c_str(), "rb"); file != nullptr) {
    std::array<std::uint8_t, 4096> chunk{};
    for (std::size_t got; (got = std::fread(chunk.data(), 1, chunk.size(), file)) > 0;) {
      bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(got));
    }
    std::fclose(file);
  }
  return bytes;
}

}  // namespace

TEST(FuzzEntryPoints, FlockParserSurvivesRandomStreams) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(rng, 400);
    // Half the inputs: mostly bytes without the phasing bit, so records form.
    if (i % 2 == 0) {
      for (std::size_t b = 1; b < bytes.size(); ++b) {
        if (rng() % 13 != 0) {
          bytes[b] &= 0x7F;
        }
      }
    }
    ASSERT_EQ(hand_fuzz::flock_parser_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, BarrettFrameDecoderSurvivesRandomFrames) {
  std::mt19937 rng(kSeed + 1);
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(rng, 11 * 40);
    // Half the inputs: hand-puck reply IDs and valid DLCs, so decoding succeeds.
    if (i % 2 == 0) {
      for (std::size_t f = 0; f + 11 <= bytes.size(); f += 11) {
        const std::uint32_t node = 11 + rng() % 4;
        const std::uint32_t group = (rng() % 2) != 0 ? 3 : 6;
        const std::uint32_t id = 0x400 | (node << 5) | group;
        bytes[f] = static_cast<std::uint8_t>(id & 0xFF);
        bytes[f + 1] = static_cast<std::uint8_t>(id >> 8);
        const std::uint8_t dlcs[] = {3, 4, 6, 8};
        bytes[f + 2] = dlcs[rng() % 4];
        bytes[f + 4] = (rng() % 4) != 0 ? 0 : bytes[f + 4];
        bytes[f + 3] |= group == 6 ? 0x80 : 0;
      }
    }
    ASSERT_EQ(hand_fuzz::barrett_frame_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, CannelloniDecoderSurvivesRandomAndMutatedDatagrams) {
  std::mt19937 rng(kSeed + 2);
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(rng, 200);
    // Most inputs: a well-formed header and frames, then a few bytes flipped,
    // so both the decoding and the round trip are reached.
    if (i % 4 != 0 && bytes.size() >= 5) {
      bytes[0] = 2;
      bytes[1] = 0;
      std::size_t pos = 5;
      std::size_t count = 0;
      while (pos + 5 + 8 <= bytes.size() && count < 40) {
        bytes[pos] = static_cast<std::uint8_t>(
            bytes[pos] & ((rng() % 2) != 0 ? 0x80 : 0x00));  // standard or extended
        if ((bytes[pos] & 0x80) == 0) {
          bytes[pos + 1] = 0;
          bytes[pos + 2] = static_cast<std::uint8_t>(bytes[pos + 2] & 0x07);
        }
        const std::uint8_t len = static_cast<std::uint8_t>(rng() % 9);
        bytes[pos + 4] = len;
        pos += 5 + len;
        ++count;
      }
      bytes.resize(std::min(bytes.size(), pos));
      bytes[3] = static_cast<std::uint8_t>(count >> 8);
      bytes[4] = static_cast<std::uint8_t>(count & 0xFF);
      if (i % 4 == 3 && !bytes.empty()) {
        bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      }
    }
    ASSERT_EQ(hand_fuzz::cannelloni_datagram_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, CanErrorFrameDecoderKeepsBusOffLatched) {
  std::mt19937 rng(kSeed + 3);
  for (int i = 0; i < 3000; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(rng, 12 * 30);
    // Half the inputs: classes from the real bits, CRTL details from the
    // real ones, so every transition is reached.
    if (i % 2 == 0) {
      for (std::size_t f = 0; f + 12 <= bytes.size(); f += 12) {
        const std::uint32_t bits[] = {0x4, 0x8, 0x20, 0x40, 0x100, 0x44, 0x140};
        const std::uint32_t error_class = bits[rng() % 7];
        std::memcpy(&bytes[f], &error_class, sizeof(error_class));
        const std::uint8_t details[] = {0x01, 0x04, 0x08, 0x10, 0x20, 0x40};
        bytes[f + 5] = details[rng() % 6];
      }
    }
    ASSERT_EQ(hand_fuzz::can_error_frame_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, TextCommandInputAccountsForEveryLine) {
  std::mt19937 rng(kSeed + 4);
  const char* pieces[] = {"close", "open", "stop", "clear_fault", "shutdown", " ",   "\t",
                          "\r",    "\n",   "\n",   "x",           "clos",     "OPEN"};
  for (int i = 0; i < 400; ++i) {
    std::vector<std::uint8_t> bytes;
    if (i % 3 == 0) {
      bytes = random_bytes(rng, 600);
    } else {
      const std::size_t count = rng() % 120;
      for (std::size_t p = 0; p < count; ++p) {
        const std::string_view piece = pieces[rng() % 13];
        bytes.insert(bytes.end(), piece.begin(), piece.end());
      }
      if (i % 3 == 2) {  // an overlong line somewhere
        bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(rng() % (bytes.size() + 1)),
                     70 + rng() % 200, 'a');
      }
    }
    ASSERT_EQ(hand_fuzz::text_command_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, ContactsJsonReaderSurvivesRandomAndMutatedDocuments) {
  std::mt19937 rng(kSeed + 5);
  std::uniform_real_distribution<double> coordinate(-0.05, 0.05);
  const char* values[] = {"0",  "-1", "1e308", "1e-320", "\"x\"", "null",
                          "[]", "{}", "[1,2]", "true",   "NaN",   "0.5"};
  for (int i = 0; i < 600; ++i) {
    std::string text;
    if (i % 5 == 0) {
      const std::vector<std::uint8_t> bytes = random_bytes(rng, 300);
      text.assign(bytes.begin(), bytes.end());
    } else {
      // A grasp of 1-6 contacts with unit normals, then one field replaced,
      // or the text cut short.
      text = "{\"center\": [0, 0, 0], \"torque_scale_m\": 0.05, \"contacts\": [";
      const std::size_t contacts = 1 + rng() % 6;
      for (std::size_t c = 0; c < contacts; ++c) {
        Eigen::Vector3d normal(coordinate(rng), coordinate(rng), coordinate(rng));
        normal = normal.norm() > 1e-6 ? normal.normalized() : Eigen::Vector3d::UnitZ();
        text += (c > 0 ? ", " : "") + std::string("{\"position\": [") +
                std::to_string(coordinate(rng)) + ", " + std::to_string(coordinate(rng)) + ", " +
                std::to_string(coordinate(rng)) + "], \"normal\": [" + std::to_string(normal.x()) +
                ", " + std::to_string(normal.y()) + ", " + std::to_string(normal.z()) +
                "], \"friction\": 0.5}";
      }
      text += "]}";
      if (i % 5 == 1) {
        const std::size_t at = text.find("0.05");
        text.replace(at, 4, values[rng() % 12]);
      } else if (i % 5 == 2) {
        text.resize(rng() % text.size());
      } else if (i % 5 == 3) {
        text[rng() % text.size()] = static_cast<char>(rng() % 128);
      }
    }
    ASSERT_EQ(hand_fuzz::contacts_json_one_input(reinterpret_cast<const std::uint8_t*>(text.data()),
                                                 text.size()),
              0);
  }
}

TEST(FuzzEntryPoints, EvdevCommandInputAccountsForEveryKeyPress) {
  std::mt19937 rng(kSeed + 6);
  const std::uint16_t codes[] = {KEY_SPACE, KEY_ENTER, KEY_ESC, BTN_LEFT, BTN_RIGHT, KEY_A, 0};
  for (int i = 0; i < 400; ++i) {
    std::vector<std::uint8_t> bytes;
    if (i % 3 == 0) {
      bytes = random_bytes(rng, 24 * 50);
    } else {
      // Well-formed records: presses, releases, repeats and sync reports of
      // mapped and unmapped keys, sometimes a cut-off record at the end.
      const std::size_t count = rng() % 60;
      for (std::size_t r = 0; r < count; ++r) {
        input_event record{};
        record.type = (rng() % 4) != 0 ? EV_KEY : EV_SYN;
        record.code = codes[rng() % 7];
        record.value = static_cast<std::int32_t>(rng() % 3);
        const auto* raw = reinterpret_cast<const std::uint8_t*>(&record);
        bytes.insert(bytes.end(), raw, raw + sizeof(record));
      }
      if (i % 3 == 2 && !bytes.empty()) {
        bytes.resize(bytes.size() - 1 - rng() % 10);
      }
    }
    ASSERT_EQ(hand_fuzz::evdev_command_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, EvdevPostureChannelMatchesItsReference) {
  std::mt19937 rng(23);
  constexpr std::array<std::uint16_t, 5> codes{ABS_Z, ABS_RX, ABS_X, ABS_GAS, 0};
  for (int i = 0; i < 300; ++i) {
    std::vector<std::uint8_t> bytes;
    if (i % 3 == 0) {
      bytes = random_bytes(rng, 24 * 50);
    } else {
      // Axis events of configured and other axes, keys and sync reports,
      // values beyond the declared ranges, sometimes a cut-off record.
      const std::size_t count = rng() % 200;
      for (std::size_t r = 0; r < count; ++r) {
        input_event record{};
        record.type = (rng() % 4) != 0 ? EV_ABS : (rng() % 2 != 0 ? EV_SYN : EV_KEY);
        record.code = codes[rng() % codes.size()];
        record.value = static_cast<std::int32_t>(rng() % 2000) - 1000;
        const auto* raw = reinterpret_cast<const std::uint8_t*>(&record);
        bytes.insert(bytes.end(), raw, raw + sizeof(record));
      }
      if (i % 3 == 2 && !bytes.empty()) {
        bytes.resize(bytes.size() - 1 - rng() % 10);
      }
    }
    ASSERT_EQ(hand_fuzz::evdev_posture_one_input(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzEntryPoints, ControllerConfigReaderSurvivesMutatedConfigurations) {
  // The shipped configuration, with values replaced, lines dropped or the
  // text cut short: most mutants fail with a message, some still parse.
  std::ifstream file(std::string(HAND_SOURCE_DIR) + "/firmware/config/handctl.yaml");
  ASSERT_TRUE(file.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) {
    lines.push_back(line);
  }
  ASSERT_GT(lines.size(), 20u);
  std::mt19937 rng(kSeed + 7);
  const char* values[] = {"0",
                          "-1",
                          "1e308",
                          ".nan",
                          ".inf",
                          "x",
                          "[]",
                          "{}",
                          "[1, 2]",
                          "~",
                          "999999999999999999999",
                          "0.0001",
                          "&a",
                          "*a",
                          "'"};
  for (int i = 0; i < 300; ++i) {
    std::string text;
    for (const std::string& line : lines) {
      const std::size_t colon = line.find(':');
      if (rng() % 12 == 0) {
        continue;  // a dropped line
      }
      if (colon != std::string::npos && rng() % 10 == 0) {
        text += line.substr(0, colon + 1) + " " + values[rng() % 15] + "\n";
      } else {
        text += line + "\n";
      }
    }
    if (i % 7 == 0) {
      text.resize(rng() % (text.size() + 1));
    }
    ASSERT_EQ(hand_fuzz::controller_config_one_input(
                  reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
              0);
  }
  // The unchanged file parses (the property checks ran on a real config).
  std::string whole;
  for (const std::string& line : lines) {
    whole += line + "\n";
  }
  ASSERT_EQ(hand_fuzz::controller_config_one_input(
                reinterpret_cast<const std::uint8_t*>(whole.data()), whole.size()),
            0);
}

TEST(FuzzEntryPoints, HandDescriptionAndMeshReadersSurviveMutatedFiles) {
  // The shipped Barrett description and the mesh seeds, with bytes changed
  // or cut short; a few of each (every mesh read forks a checking child).
  const std::vector<std::uint8_t> description_bytes =
      read_bytes(std::string(HAND_SOURCE_DIR) + "/tests/fuzz/seeds/hand_description/barrett.yaml");
  ASSERT_FALSE(description_bytes.empty());
  const std::string description(description_bytes.begin(), description_bytes.end());
  std::mt19937 rng(kSeed + 8);
  for (int i = 0; i < 40; ++i) {
    std::string text = description;
    if (i % 3 == 0) {
      text.resize(rng() % (text.size() + 1));
    } else if (i > 0) {
      for (int flips = 0; flips < 3; ++flips) {
        text[rng() % text.size()] = "0-:[]{} x\n"[rng() % 10];
      }
    }
    ASSERT_EQ(hand_fuzz::hand_description_one_input(
                  reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
              0);
  }
  for (const char* seed :
       {"tetrahedron_obj", "tetrahedron_stl", "tetrahedron_off", "tetrahedron_ply"}) {
    const std::vector<std::uint8_t> bytes =
        read_bytes(std::string(HAND_SOURCE_DIR) + "/tests/fuzz/seeds/mesh_file/" + seed);
    ASSERT_FALSE(bytes.empty()) << seed;
    for (int i = 0; i < 6; ++i) {
      std::vector<std::uint8_t> mutated = bytes;
      if (i > 0) {
        mutated[1 + rng() % (mutated.size() - 1)] = static_cast<std::uint8_t>(rng() % 256);
      }
      if (i == 5) {
        mutated.resize(1 + rng() % mutated.size());
      }
      ASSERT_EQ(hand_fuzz::mesh_file_one_input(mutated.data(), mutated.size()), 0) << seed;
    }
  }
}

TEST(FuzzEntryPoints, ScenarioReaderSurvivesMutatedScenarios) {
  std::mt19937 rng(kSeed + 9);
  const char* values[] = {"0", "-1", "1e308", ".nan", ".inf", "x", "[]", "{}", "[1, 2]", "~", "4"};
  for (const char* seed : {"fault_bus_off.yaml", "fault_tracker_noise.yaml", "barrett_mug.yaml"}) {
    const std::vector<std::uint8_t> bytes =
        read_bytes(std::string(HAND_SOURCE_DIR) + "/tests/fuzz/seeds/scenario/" + seed);
    ASSERT_FALSE(bytes.empty()) << seed;
    const std::string original(bytes.begin(), bytes.end());
    for (int i = 0; i < 60; ++i) {
      std::string text = original;
      if (i > 0) {
        // Replace what follows one colon with another value.
        const std::size_t colon = text.find(':', rng() % text.size());
        if (colon != std::string::npos) {
          const std::size_t end = text.find('\n', colon);
          text.replace(colon + 1, (end == std::string::npos ? text.size() : end) - colon - 1,
                       std::string(" ") + values[rng() % 11]);
        }
      }
      ASSERT_EQ(hand_fuzz::scenario_one_input(reinterpret_cast<const std::uint8_t*>(text.data()),
                                              text.size()),
                0)
          << seed;
    }
  }
}

TEST(FuzzEntryPoints, UrdfReaderSurvivesMutatedUrdfs) {
  const std::vector<std::uint8_t> bytes =
      read_bytes(std::string(HAND_SOURCE_DIR) + "/tests/fuzz/seeds/urdf/barrett.urdf");
  ASSERT_FALSE(bytes.empty());
  std::mt19937 rng(kSeed + 10);
  for (int i = 0; i < 60; ++i) {
    std::vector<std::uint8_t> mutated = bytes;
    if (i % 3 == 0) {
      mutated.resize(rng() % (mutated.size() + 1));
    } else if (i > 0) {
      for (int flips = 0; flips < 4; ++flips) {
        mutated[rng() % mutated.size()] = static_cast<std::uint8_t>("0-.e<>/\" x"[rng() % 10]);
      }
    }
    ASSERT_EQ(hand_fuzz::urdf_one_input(mutated.data(), mutated.size()), 0);
  }
}

TEST(FuzzEntryPoints, ControllerLogViewSurvivesMutatedLogs) {
  const std::vector<std::uint8_t> bytes =
      read_bytes(std::string(HAND_SOURCE_DIR) +
                 "/tests/fuzz/seeds/controller_log_view/armed_and_selected.log");
  ASSERT_FALSE(bytes.empty());
  std::mt19937 rng(kSeed + 11);
  const char* values[] = {"nan", "inf", "-inf", "1e308", "1e309", "-1", "1.5", "x", "", "99"};
  const std::string original(bytes.begin(), bytes.end());
  for (int i = 0; i < 200; ++i) {
    std::string text = original;
    if (i > 0) {
      // Replace one number-like token after a space with another value.
      for (int edits = 0; edits < 2; ++edits) {
        const std::size_t space = text.find(' ', rng() % text.size());
        if (space != std::string::npos) {
          const std::size_t end = text.find_first_of(" \n", space + 1);
          text.replace(space + 1, (end == std::string::npos ? text.size() : end) - space - 1,
                       values[rng() % 10]);
        }
      }
    }
    ASSERT_EQ(hand_fuzz::controller_log_view_one_input(
                  reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
              0)
        << text;
  }
}
