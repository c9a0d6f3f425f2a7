#!/usr/bin/env bash
# A compiler wrapper for the plugin tests: appends "PARENT_PID ARGS" to $COUNTING_COMPILER_LOG
# (the parent is the muscle-emg process, so the log tells which rank compiled), then runs
# $COUNTING_COMPILER_REAL with the same arguments.
printf '%s %s\n' "$PPID" "$*" >> "$COUNTING_COMPILER_LOG"
exec "$COUNTING_COMPILER_REAL" "$@"
