# The benchmark's CI gate (tests/test_benchmark_ci.py, docs/benchmark.md): the shipped law on the ci
# seeds of every family must succeed at least min_successes times. Measured, not wished: written by
#   python -m flightsim.studies.benchmark --set-ci-thresholds
# at commit 3c56d90 (the law as it was there); a change that raises a count may raise its threshold.
law: ftc-extended
families:
  benign: {plant: analytic, runs: 10, min_successes: 10}
  faults-within-proof: {plant: analytic, runs: 10, min_successes: 10}
  faults-outside-proof: {plant: analytic, runs: 10, min_successes: 3}
  uncertainty: {plant: analytic, runs: 10, min_successes: 10}
  scale: {plant: analytic, runs: 10, min_successes: 10}
  initial-state-stress: {plant: analytic, runs: 10, min_successes: 10}
  turbulence: {plant: jsbsim, runs: 10, min_successes: 10}
