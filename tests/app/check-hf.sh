#!/bin/sh
# check-hf.sh [checks] -- HF [ARGS...]: runs the hf binary and checks what it did.
#   --needs PATH       skip (exit 77) with a message unless PATH exists (real data)
#   --fresh DIR        remove DIR before running (an output folder)
#   --exit N           expected exit code (default 0)
#   --expect REGEX     stdout+stderr must match the extended regular expression
#   --reject REGEX     stdout+stderr must not match it
#   --one-line-stderr  stderr must be exactly one line (the one-line reason of a failure)
set -u
expected_exit=0
one_line=0
expects=$(mktemp)
rejects=$(mktemp)
out=$(mktemp)
err=$(mktemp)
trap 'rm -f "$expects" "$rejects" "$out" "$err"' EXIT
while [ $# -gt 0 ]; do
  case $1 in
    --needs)
      if [ ! -e "$2" ]; then
        echo "SKIP: $2 is absent; this test needs the shared real data"
        exit 77
      fi
      shift 2 ;;
    --fresh) rm -rf "$2"; shift 2 ;;
    --exit) expected_exit=$2; shift 2 ;;
    --expect) printf '%s\n' "$2" >> "$expects"; shift 2 ;;
    --reject) printf '%s\n' "$2" >> "$rejects"; shift 2 ;;
    --one-line-stderr) one_line=1; shift ;;
    --) shift; break ;;
    *) echo "check-hf.sh: unknown check '$1'"; exit 2 ;;
  esac
done

echo "running: $*"
"$@" > "$out" 2> "$err"
code=$?
echo "--- stdout"; cat "$out"
echo "--- stderr"; cat "$err"
echo "--- exit code $code"

status=0
if [ "$code" -ne "$expected_exit" ]; then
  echo "FAIL: exit code $code, expected $expected_exit"
  status=1
fi
while IFS= read -r pattern; do
  if ! cat "$out" "$err" | grep -Eq -- "$pattern"; then
    echo "FAIL: output does not match '$pattern'"
    status=1
  fi
done < "$expects"
while IFS= read -r pattern; do
  if cat "$out" "$err" | grep -Eq -- "$pattern"; then
    echo "FAIL: output matches '$pattern'"
    status=1
  fi
done < "$rejects"
if [ "$one_line" -eq 1 ] && [ "$(wc -l < "$err")" -ne 1 ]; then
  echo "FAIL: stderr has $(wc -l < "$err") lines, expected one"
  status=1
fi
exit $status
