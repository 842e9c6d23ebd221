#!/bin/sh
# Runs a command and prints its exit code as "exit=N" after its output, for PASS_REGULAR_EXPRESSION; exits 0.
# With --fsize BLOCKS first, files the command writes are limited to BLOCKS x 512 bytes (a full disk, even for
# root; SIGXFSZ is ignored so the write fails with EFBIG instead of killing the command).
if [ "$1" = "--fsize" ]; then
  ulimit -f "$2"
  trap '' XFSZ
  shift 2
fi
"$@"
echo "exit=$?"
