"""The experiments behind ``docs/accuracy.md``: the wedge's cost-vs-error ladder, its
run-to-run spread and peak position, the plate's run-to-run spread, the still-tank and
dam-break ladders, the wedge at other deadrise angles, the 3D ditching plate (its tank and
the paper's fig. 6), and the stability stress map.

Their grids are ``config/evidence.yaml``; :func:`plan` turns them into runs and
:func:`run_rows` runs one.  The workflow's ``evidence`` target makes one job per run and
writes the tables to ``docs/evidence/``.  Every function runs :func:`sphstudy.run` in
this process and returns table rows of plain numbers (SI units, errors relative, 1).
"""

from .ditching import DITCHING_RATIOS, ditching_check, ditching_row, symmetry_column_share
from .ladders import dam_break_row, describe_dam_break, describe_still_tank, hydrostatic_row
from .plan import TABLES, EvidenceRun, plan, run_rows
from .plate import PLATE_RATIOS, plate_row, plate_scene_check
from .stress import (StressCase, nan_outside_dry, stability_summary, stability_table,
                     stress_cases, stress_row, stress_settings)
from .tables import (RUSANOV_EPS, convergence_order, ladder_series, monotone_over_last,
                     peak_rss_mb, rung_spread, series_name, spread_summary)
from .wedge import (cost_vs_error_row, ideal_gauge_error, wedge_angle_row, wedge_root_row,
                    wedge_scene_check, wedge_spread_table)

__all__ = ["DITCHING_RATIOS", "PLATE_RATIOS", "RUSANOV_EPS", "TABLES", "EvidenceRun",
           "StressCase", "convergence_order", "cost_vs_error_row", "dam_break_row",
           "ditching_check", "ditching_row", "describe_dam_break", "describe_still_tank",
           "hydrostatic_row", "ideal_gauge_error", "ladder_series", "monotone_over_last",
           "nan_outside_dry", "peak_rss_mb", "plan", "plate_row", "plate_scene_check",
           "rung_spread", "run_rows", "series_name", "spread_summary", "stability_summary",
           "stability_table", "stress_cases", "stress_row", "stress_settings",
           "symmetry_column_share", "wedge_angle_row", "wedge_root_row", "wedge_scene_check",
           "wedge_spread_table"]
