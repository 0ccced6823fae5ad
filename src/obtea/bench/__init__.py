"""Benchmarks that reproduce the paper: café goals, random test sets, compaction, scaling.

:mod:`.random_problems` is the paper's random problem generator; :mod:`.runner` runs
independent jobs in a process pool with a resumable results file; the ``*_bench`` modules
define each benchmark's jobs, averages and tables; :mod:`.plots` draws the figures.
"""
