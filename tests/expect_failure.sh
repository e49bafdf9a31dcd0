#!/bin/sh
# expect_failure.sh PATTERN COMMAND...: COMMAND must exit non-zero, without a
# crash (no signal), and print a line matching the extended regex PATTERN.
pattern=$1
shift
output=$("$@" 2>&1)
status=$?
if [ "$status" -eq 0 ]; then
  echo "expected a failure, got exit 0:"; echo "$output"; exit 1
fi
if [ "$status" -gt 128 ]; then
  echo "crashed with signal $((status - 128)):"; echo "$output"; exit 1
fi
if ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
  echo "exit $status, but no line matches: $pattern"; echo "$output"; exit 1
fi
printf '%s\n' "$output" | grep -E -- "$pattern"
