# The command line shared by every binary (cli/): exit codes, messages, the
# usage line and the validators.
hand_add_gtest(cli_tests
  SOURCES command_line_test.cpp validators_test.cpp
  LIBRARIES hand_cli)
