"""Python side of the `rattle` command: running scenarios, summaries, figures and benchmarks."""
