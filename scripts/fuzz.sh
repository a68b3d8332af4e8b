#!/usr/bin/env bash
# Fuzzes the goal parser for N seconds (default 60) with libFuzzer; needs build-asan/.
echo "fuzz: no fuzz target yet"
