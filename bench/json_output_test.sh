#!/usr/bin/env bash
# bench/json_output_test.sh PYTHON BENCH FILTER [RATIOS]
# Runs one benchmark executable briefly with --benchmark_format=json and --benchmark_out,
# and checks that standard output and the file are each one JSON document that lists the
# filtered benchmarks without errors. RATIOS (bench_step): the number of ratio lines
# expected on standard error after the JSON.
set -euo pipefail
python=$1 bench=$2 filter=$3 ratios=${4:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bench" --benchmark_filter="$filter" --benchmark_min_time=0.0001 \
  --benchmark_format=json --benchmark_out="$work/out.json" --benchmark_out_format=json \
  >"$work/stdout.json" 2>"$work/stderr.txt"
"$python" - "$work/stdout.json" "$work/out.json" "$work/stderr.txt" "$filter" "$ratios" <<'PY'
import json, re, sys
stdout_file, out_file, stderr_file, pattern, ratios = sys.argv[1:]
for path in (stdout_file, out_file):
    with open(path) as f:
        text = f.read()
    assert text.strip(), f"{path} is empty: does {pattern} match any benchmark?"
    document = json.loads(text)  # the whole file: nothing printed before or after it
    names = [b["name"] for b in document["benchmarks"]]
    assert names, f"{path}: no benchmarks"
    for b in document["benchmarks"]:
        assert re.search(pattern, b["name"]), f"{path}: {b['name']} does not match {pattern}"
        assert not b.get("error_occurred"), f"{path}: {b['name']}: {b.get('error_message')}"
        assert b["cpu_time"] > 0, f"{path}: {b['name']}: cpu_time {b['cpu_time']}"
with open(stderr_file) as f:
    found = [line for line in f if line.startswith("ratio ")]
assert len(found) == int(ratios), f"expected {ratios} ratio lines on stderr, found {found}"
print(f"{names}: JSON on stdout and in --benchmark_out; {len(found)} ratio lines on stderr")
PY
