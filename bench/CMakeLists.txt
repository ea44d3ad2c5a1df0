# Benchmarks: not unit tests; run them with scripts/bench.sh.
