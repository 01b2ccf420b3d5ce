"""Figures and the report page of an estbench run folder (see docs/figures.md).

The run folder's layout is the runner's contract: runs.csv, leaderboard.csv,
provenance.json, estimates/index.csv with the kept estimate files, truth/<scenario>.csv and an
optional benchmarks.json. Modules: tables (CSV reading with clear errors), run_folder (loading
and aggregating), configurations (labels, sweeps, Pareto front), style (colours and figure
settings), time_plot, tradeoff_plot, rate_plot, report, cli.
"""
