"""geoik's evaluation tooling: `geoik evaluate` and what it is made of.

Layering: this subpackage imports the library (geoik's other modules) and never the other way
round; within it, imports go one way only:

  rules       tolerances and summaries every part judges by
  posesets    random, singular and unreachable poses
  peers       adapters of the other UR solvers (optional packages)
  microbench  runs the C++ benchmark
  timing      each solver's own call, timed interleaved
  calibrated  the calibrated-arm part (rules, posesets)
  evaluate    the whole evaluation (all of the above)
  report      Markdown and plots of evaluate's results
  cli         the command line (evaluate, report)
"""
