// The fuzz bodies, callable both from libFuzzer's LLVMFuzzerTestOneInput
// (one binary per target, clang) and from a gcc unit test that runs them on
// seeded random inputs. A broken invariant aborts: a crash either way.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hand_fuzz {

int flock_parser_one_input(const std::uint8_t* data, std::size_t size);
int barrett_frame_one_input(const std::uint8_t* data, std::size_t size);
int cannelloni_datagram_one_input(const std::uint8_t* data, std::size_t size);
int can_error_frame_one_input(const std::uint8_t* data, std::size_t size);
int text_command_one_input(const std::uint8_t* data, std::size_t size);
int contacts_json_one_input(const std::uint8_t* data, std::size_t size);
int evdev_command_one_input(const std::uint8_t* data, std::size_t size);
int evdev_posture_one_input(const std::uint8_t* data, std::size_t size);
int controller_config_one_input(const std::uint8_t* data, std::size_t size);
int hand_description_one_input(const std::uint8_t* data, std::size_t size);
int mesh_file_one_input(const std::uint8_t* data, std::size_t size);
int scenario_one_input(const std::uint8_t* data, std::size_t size);
int urdf_one_input(const std::uint8_t* data, std::size_t size);
int controller_log_view_one_input(const std::uint8_t* data, std::size_t size);

}  // namespace hand_fuzz
