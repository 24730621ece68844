"""Adapter: peak pressure vs Π at one gauge (rule plot_peaks)."""
import contextlib

import pandas as pd
import xarray as xr

from sphstudy.output import study_scene_params
from sphstudy.accuracy import reference_band
from sphstudy.report import plot_peaks_vs_ratio
from sphstudy.scenes import get_scene
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    with xr.open_dataset(snakemake.input.study) as ds:
        band = reference_band(ds.attrs["scene"], study_scene_params(ds))
        scene = get_scene(ds.attrs["scene"])
    plot_peaks_vs_ratio(pd.read_csv(snakemake.input.peaks), gauge=snakemake.wildcards.gauge,
                        band=band, out=snakemake.output[0], resolution=scene.RESOLUTION,
                        unit=scene.resolution_units, finer=scene.FINER)
