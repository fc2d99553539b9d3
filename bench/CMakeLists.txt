# Google Benchmark programs (built by default, never run as tests).
