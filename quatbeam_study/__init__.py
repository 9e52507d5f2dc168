"""quatbeam_study: parameter studies of FMUs through FMI variables, in parallel on Dask.

See docs/parameter-studies.md; `python -m quatbeam_study --help` for the command line."""

from .analysis import REDUCERS, first_frequency_eb, first_frequency_timoshenko, tip_deflection
from .runner import Experiment, run_case
from .study import StudyResult, grid, plot_study, read_table, run_study

__all__ = ["Experiment", "REDUCERS", "StudyResult", "first_frequency_eb", "first_frequency_timoshenko", "grid",
           "plot_study", "read_table", "run_case", "run_study", "tip_deflection"]
