# benchmarks: one program per module
