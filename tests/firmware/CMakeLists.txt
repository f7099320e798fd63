hand_add_gtest(latest_value_box_tests
  SOURCES latest_value_box_test.cpp
  LIBRARIES planner_core)

hand_add_gtest(latest_value_box_threads_tests
  SOURCES latest_value_box_threads_test.cpp
  LIBRARIES planner_core Threads::Threads
  LABELS threads)

hand_add_gtest(firmware_tests
  SOURCES
    config_parser_test.cpp
    control_loop_test.cpp
    hand_pose_to_planner_test.cpp
    handctl_run_test.cpp
    interaction_test.cpp
    lifecycle_test.cpp
    log_ring_test.cpp
    posture_channel_test.cpp
    posture_wish_selection_test.cpp
    safety_envelope_test.cpp
    solution_selection_test.cpp
    wrist_filter_test.cpp
  LIBRARIES firmware)

hand_add_gtest(firmware_lockstep_tests
  SOURCES lockstep_test.cpp
  LIBRARIES firmware)

hand_add_gtest(firmware_thread_tests
  SOURCES realtime_setup_test.cpp
  LIBRARIES firmware
  LABELS threads)

hand_add_gtest(firmware_adapter_tests
  SOURCES adapters_test.cpp
  LIBRARIES firmware sim_devices drivers
  LABELS integration)

# 10^6 hostile planner outputs through the loop, the Barrett driver and a bus
# analyser (about 20 s; longer under the sanitizers).
hand_add_gtest(envelope_property_tests
  SOURCES envelope_property_test.cpp
  LIBRARIES firmware sim_audit_limits sim_devices drivers
  LABELS integration
  TIMEOUT 900)

hand_add_gtest(firmware_realtime_run
  SOURCES realtime_run_test.cpp
  LIBRARIES firmware drivers
  LABELS bench)

hand_add_gtest(firmware_logger_threads_tests
  SOURCES logger_thread_threads_test.cpp
  LIBRARIES firmware drivers
  LABELS threads)

hand_add_gtest(firmware_session_threads_tests
  SOURCES controller_session_threads_test.cpp
  LIBRARIES firmware drivers
  LABELS threads)

# handctl run --html's sampler against the running loop, and its page.
hand_add_gtest(handctl_report_threads_tests
  SOURCES handctl_report_threads_test.cpp
  LIBRARIES firmware drivers
  LABELS threads)

hand_add_gtest(firmware_planner_tests
  SOURCES controller_planner_test.cpp
  LIBRARIES firmware drivers
  LABELS integration)

# handctl latency on the real clock (best effort: no SCHED_FIFO needed): the
# subcommand runs and prints its distribution; the figures are for
# toolchain/latency-compare.sh, not a gate.
add_test(NAME handctl_latency_smoke
         COMMAND handctl latency --config ${PROJECT_SOURCE_DIR}/firmware/config/handctl.yaml
                 --duration-s 0.5 --best-effort)
set_tests_properties(handctl_latency_smoke PROPERTIES LABELS bench TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "wake_latency n=[1-9][0-9]*")
