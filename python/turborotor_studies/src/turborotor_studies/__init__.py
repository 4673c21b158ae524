"""Design and tolerance studies of TurboRotor: Monte Carlo, Latin hypercube, Sobol' and grid designs
of the FMU's transient and the CLI's stability map, run on Dask, with an HTML report."""

__version__ = "0.1.0"
