#!/bin/sh
# Runs grasp-tool with the given arguments and checks its exit code and that
# its output (stdout + stderr) matches a pattern.
# usage: run_grasp_tool.sh EXPECTED_EXIT PATTERN GRASP_TOOL ARGS...
expected="$1"; pattern="$2"; shift 2
output=$("$@" 2>&1); status=$?
printf '%s\n' "$output"
if [ "$status" -ne "$expected" ]; then
  echo "exit status $status, expected $expected"; exit 1
fi
printf '%s\n' "$output" | grep -q -- "$pattern" || { echo "output does not match: $pattern"; exit 1; }
