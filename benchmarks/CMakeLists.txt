# Benchmarks: programs that print CSV rows (case, backend, threads, resolution, seconds, error, git).
