#!/bin/sh
# check-headless.sh HOUGHFUSION TMP: the window without a display. --version and --help
# need none at all; a scripted run plays the tiny synthetic preset and writes a PNG of
# every dock; a bad source ends the run with the engine's message and exit code 1.
set -eu
bin=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
fail() { echo "FAIL: $*"; exit 1; }

"$bin" --version | grep -Eq '^houghfusion [0-9.]+ \(Qt 6' || fail "--version"
"$bin" --help | grep -q -- '--screenshot' || fail "--help lists --screenshot"

"$bin" -platform offscreen --open synth:tiny --device cpu --play 3 --screenshot "$tmp/shot.png" --dock all \
  >"$tmp/out.txt" 2>"$tmp/err.txt" || { cat "$tmp/out.txt" "$tmp/err.txt"; fail "scripted run"; }
cat "$tmp/out.txt"
grep -q '^opened synth:tiny' "$tmp/out.txt" || fail "no 'opened' line"
grep -q '^played 3 frames' "$tmp/out.txt" || fail "no 'played 3 frames' line"
for dock in rgb depth model mask timeline source; do
  file="$tmp/shot-$dock.png"
  [ -s "$file" ] || fail "$file missing"
  # A PNG starts with \211PNG.
  head -c 4 "$file" | od -c | grep -q 'P   N   G' || fail "$file is not a PNG"
done

if "$bin" -platform offscreen --open /nonexistent/hf-headless/source --play 1 >"$tmp/bad.txt" 2>&1; then
  fail "a bad source exited 0"
fi
grep -q '^houghfusion: .*error: .*/nonexistent/hf-headless/source' "$tmp/bad.txt" || { cat "$tmp/bad.txt"; fail "bad source message"; }
"$bin" -platform offscreen --play 1 >"$tmp/noopen.txt" 2>&1 && fail "--play without --open exited 0"
grep -q 'need --open' "$tmp/noopen.txt" || fail "--play without --open message"
echo "headless checks passed"
