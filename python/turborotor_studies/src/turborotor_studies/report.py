"""DIR/report.html: histograms with limits, scatter against each parameter, sensitivity ranking,
probability of crossing each limit with its confidence interval, and the failed samples.

Figures are PNG files beside the report (matplotlib, Agg backend). Values are shown in the
engineer's units (mil, rpm, degC); results stay in SI in the Parquet file.
"""

from __future__ import annotations

import html
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats  # noqa: E402

from .store import read_results, read_study  # noqa: E402
from .units import Quantity, from_si  # noqa: E402

DISPLAY_UNITS: dict[Quantity, str] = {
    Quantity.LENGTH: "mil",
    Quantity.ANGULAR_SPEED: "rpm",
    Quantity.TEMPERATURE: "degC",
    Quantity.ANGLE: "deg",
    Quantity.POWER: "W",
    Quantity.FORCE: "N",
    Quantity.FREQUENCY: "Hz",
    Quantity.TIME: "s",
    Quantity.DIMENSIONLESS: "",
}
CONFIDENCE = 0.95
FIGURES = "figures"


def display(value: float, q: Quantity) -> float:
    unit = DISPLAY_UNITS.get(q, "")
    return value if not unit or value is None or (isinstance(value, float) and math.isnan(value)) else from_si(value, q, unit)


def label(name: str, q: Quantity) -> str:
    unit = DISPLAY_UNITS.get(q, "")
    return f"{name} [{unit}]" if unit else name


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower()


@dataclass(frozen=True)
class Series:
    """One output at one speed (speed None: the stability map) over the samples that ran."""

    output: str
    speed_rpm: float | None
    frame: pd.DataFrame  # rows with status ok

    @property
    def title(self) -> str:
        return self.output if self.speed_rpm is None else f"{self.output} at {self.speed_rpm:.0f} rpm"


def _frames(study: dict[str, Any], table: pd.DataFrame) -> list[Series]:
    ok = table[table["status"] == "ok"]
    series = []
    for name in study["outputs"]:
        if name.startswith("stability."):
            series.append(Series(name, None, ok[ok["analysis"] == "stability"]))
        else:
            rows = ok[ok["analysis"] == "transient"]
            for speed in study["speeds_rpm"]:
                series.append(Series(name, speed, rows[np.isclose(rows["speed_rpm"], speed, rtol=1e-12)]))
    return series


def write_report(out: Path) -> Path:
    """Write DIR/report.html and DIR/figures/*.png; returns the report's path."""
    study = read_study(out)
    arrow = read_results(out)
    if arrow is None:
        raise FileNotFoundError(f"{out} has no results yet: run the study first")
    table = arrow.to_pandas()
    figures = out / FIGURES
    figures.mkdir(exist_ok=True)
    quantities = {name: Quantity[q] for name, q in study["outputs"].items()}
    pquant = {p["name"]: Quantity[p["quantity"]] for p in study["parameters"]}
    series = _frames(study, table)
    sections = [_summary(study, table)]
    sections.append(_limits_section(study, series, quantities))
    sections.append(_sensitivity_section(study, series, pquant, figures))
    sections.append(_histograms(study, series, quantities, figures))
    sections.append(_scatters(study, series, quantities, pquant, figures))
    sections.append(_failed_section(study, table))
    page = _page(study["name"], sections)
    path = out / "report.html"
    path.write_text(page, encoding="utf-8")
    return path


def _page(name: str, sections: list[str]) -> str:
    style = (
        "body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
        "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}"
        "th{background:#eee}td.l,th.l{text-align:left}img{max-width:100%}"
    )
    title = html.escape(f"Study '{name}'")
    return f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{title}</title><style>{style}</style></head><body><h1>{title}</h1>{''.join(sections)}</body></html>\n"


def _table(header: list[str], rows: list[list[Any]], left: int = 1) -> str:
    def cell(tag: str, k: int, v: Any) -> str:
        cls = " class='l'" if k < left else ""
        return f"<{tag}{cls}>{html.escape(str(v))}</{tag}>"

    head = "".join(cell("th", k, h) for k, h in enumerate(header))
    body = "".join("<tr>" + "".join(cell("td", k, v) for k, v in enumerate(r)) + "</tr>" for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _summary(study: dict[str, Any], table: pd.DataFrame) -> str:
    failed = int((table["status"] != "ok").sum())
    rows = [
        ["method", study["method"]],
        ["seed", study["seed"]],
        ["samples", study["samples"]],
        ["runs done", f"{len(table)} of {study['tasks']}"],
        ["failed runs", failed],
        ["speeds", ", ".join(f"{s:.0f} rpm" for s in study["speeds_rpm"]) or "none (stability map only)"],
        ["parameters", ", ".join(f"{p['name']} ({p['distribution']})" for p in study["parameters"])],
    ]
    return "<h2>Study</h2>" + _table(["", ""], rows, left=2) + f"<pre>{html.escape(study['spec_text'])}</pre>"


def crossing_probability(k: int, n: int) -> tuple[float, float, float]:
    """Estimate k/n and its exact (Clopper-Pearson) two-sided confidence interval."""
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=CONFIDENCE, method="exact")
    return k / n, float(ci.low), float(ci.high)


def crossings(values: pd.Series, low: float | None, high: float | None, output: str) -> np.ndarray:
    """Which samples cross a limit. An onset speed that is empty means stable over the whole sweep,
    which never crosses a minimum onset (it can cross no maximum either)."""
    v = values.to_numpy(dtype=float)
    crossed = np.zeros(len(v), dtype=bool)
    known = ~np.isnan(v)
    if low is not None:
        crossed |= known & (v < low)
    if high is not None:
        crossed |= known & (v > high)
    if output != "stability.onset_speed" and not known.all():
        raise ValueError(f"{output} has empty values in rows marked ok")
    return crossed


def _limits_section(study: dict[str, Any], series: list[Series], quantities: dict[str, Quantity]) -> str:
    if not study["limits"]:
        return "<h2>Limits</h2><p>The study sets no limits.</p>"
    rows = []
    for lim in study["limits"]:
        q = quantities[lim["output"]]
        unit = DISPLAY_UNITS.get(q, "")
        text = " and ".join(
            t for t in (
                f">= {display(lim['min'], q):.4g} {unit}" if lim["min"] is not None else "",
                f"<= {display(lim['max'], q):.4g} {unit}" if lim["max"] is not None else "",
            ) if t
        )
        for s in (s for s in series if s.output == lim["output"]):
            n = len(s.frame)
            missing = study["samples"] - n  # failed or not yet run: not in the estimate
            if n == 0:
                rows.append([s.title, text, 0, missing, "", "", ""])
                continue
            k = int(crossings(s.frame[s.output], lim["min"], lim["max"], s.output).sum())
            p, lo, hi = crossing_probability(k, n)
            rows.append([s.title, text, n, missing, k, f"{p:.3f}", f"{lo:.3f} to {hi:.3f}"])
    header = ["output", "limit", "samples ok", "failed or not run", "crossing", "probability",
              f"{CONFIDENCE:.0%} interval (exact, over the samples ok)"]
    return "<h2>Probability of crossing each limit</h2>" + _table(header, rows, left=2)


def spearman_ranking(series: Series, parameters: list[str]) -> dict[str, float]:
    """Spearman rank correlation of the output with each varied parameter (NaN when constant)."""
    out = {}
    y = series.frame[series.output].to_numpy(dtype=float)
    for p in parameters:
        x = series.frame[p].to_numpy(dtype=float)
        keep = ~np.isnan(y)
        if keep.sum() < 3 or np.ptp(x[keep]) == 0 or np.ptp(y[keep]) == 0:
            out[p] = float("nan")
        else:
            out[p] = float(stats.spearmanr(x[keep], y[keep]).statistic)
    return out


def sobol_indices(study: dict[str, Any], series: Series) -> dict[str, tuple[float, float]] | None:
    """First-order and total Sobol' indices (SALib) when the design is a complete Saltelli one."""
    from SALib.analyze import sobol

    d = len(study["varied"])
    n = study["samples"]
    frame = series.frame.sort_values("sample")
    if study["method"] != "sobol" or len(frame) != n or frame[series.output].isna().any():
        return None
    problem = {"num_vars": d, "names": study["varied"], "bounds": [[0.0, 1.0]] * d}
    y = frame[series.output].to_numpy(dtype=float)
    if np.ptp(y) == 0:
        return None
    result = sobol.analyze(problem, y, calc_second_order=False, seed=study["seed"])
    return {p: (float(result["S1"][k]), float(result["ST"][k])) for k, p in enumerate(study["varied"])}


def _sensitivity_section(
    study: dict[str, Any], series: list[Series], pquant: dict[str, Quantity], figures: Path
) -> str:
    params = study["varied"]
    rho = np.array([[spearman_ranking(s, params)[p] for p in params] for s in series])
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(params), 1.0 + 0.38 * len(series)))
    im = ax.imshow(np.nan_to_num(rho), cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
    ax.set_xticks(range(len(params)), params, rotation=30, ha="right", fontsize=8)
    ax.set_yticks(range(len(series)), [s.title for s in series], fontsize=8)
    for (i, j), v in np.ndenumerate(rho):
        ax.text(j, i, "-" if np.isnan(v) else f"{v:+.2f}", ha="center", va="center", fontsize=7)
    fig.colorbar(im, ax=ax, label="Spearman rank correlation")
    ax.set_title("Sensitivity: rank correlation of each output with each parameter")
    fig.tight_layout()
    name = f"{FIGURES}/sensitivity.png"
    fig.savefig(figures.parent / name, dpi=110)
    plt.close(fig)
    rows = []
    for s, r in zip(series, rho):
        order = sorted(range(len(params)), key=lambda k: -abs(r[k]) if not np.isnan(r[k]) else 1.0)
        rows.append([s.title, ", ".join(f"{params[k]} ({r[k]:+.2f})" for k in order if not np.isnan(r[k]))])
    text = "<h2>Sensitivity ranking</h2>" + f"<img src='{name}' alt='rank correlations'>"
    text += _table(["output", "parameters by |rank correlation|"], rows, left=2)
    text += _sobol_section(study, series)
    return text


def _sobol_section(study: dict[str, Any], series: list[Series]) -> str:
    if study["method"] != "sobol":
        return "<p>Sobol' indices need a Saltelli design (method = \"sobol\"); this study ranks by rank correlation.</p>"
    rows = []
    for s in series:
        idx = sobol_indices(study, s)
        if idx is None:
            rows.append([s.title, "not available (failed or missing samples, or a constant output)"])
            continue
        rows.append([s.title, ", ".join(f"{p}: S1 {a:.2f}, ST {b:.2f}" for p, (a, b) in sorted(idx.items(), key=lambda kv: -kv[1][1]))])
    return "<h3>Sobol' indices (SALib)</h3>" + _table(["output", "first-order S1 and total ST, by ST"], rows, left=2)


def _histograms(study: dict[str, Any], series: list[Series], quantities: dict[str, Quantity], figures: Path) -> str:
    parts = ["<h2>Distributions</h2>"]
    limits = {l["output"]: l for l in study["limits"]}
    for output, q in quantities.items():
        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        groups = [(s, np.array([display(x, q) for x in s.frame[output].to_numpy(dtype=float)]))
                  for s in series if s.output == output]
        empty = sum(int(np.isnan(v).sum()) for _, v in groups)
        known = np.concatenate([v[~np.isnan(v)] for _, v in groups])
        # One set of bins for every speed, so the histograms compare.
        edges = np.histogram_bin_edges(known, bins=max(10, min(40, int(2 * np.sqrt(len(known) / max(1, len(groups)))) + 1))) if len(known) else 10
        for s, v in groups:
            v = v[~np.isnan(v)]
            if len(v):
                ax.hist(v, bins=edges, alpha=0.55,
                        label="stability map" if s.speed_rpm is None else f"{s.speed_rpm:.0f} rpm")
        lim = limits.get(output)
        for key in ("min", "max"):
            if lim and lim[key] is not None:
                ax.axvline(display(lim[key], q), color="red", ls="--", lw=1.5, label=f"limit ({key})")
        ax.set_xlabel(label(output, q))
        ax.set_ylabel("samples")
        if output == "stability.onset_speed" and empty:
            ax.set_title(f"{empty} samples stable over the whole sweep (not shown)", fontsize=9)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
        fig.tight_layout()
        name = f"{FIGURES}/hist-{slug(output)}.png"
        fig.savefig(figures.parent / name, dpi=110)
        plt.close(fig)
        parts.append(f"<h3>{html.escape(output)}</h3><img src='{name}' alt='histogram of {html.escape(output)}'>")
    return "".join(parts)


def _scatters(
    study: dict[str, Any], series: list[Series], quantities: dict[str, Quantity], pquant: dict[str, Quantity], figures: Path
) -> str:
    params = study["varied"]
    parts = ["<h2>Outputs against each parameter</h2>"]
    for output, q in quantities.items():
        fig, axes = plt.subplots(1, len(params), figsize=(3.0 * len(params) + 0.6, 3.0), squeeze=False, sharey=True)
        for ax, p in zip(axes[0], params):
            for s in (s for s in series if s.output == output):
                x = [display(v, pquant[p]) for v in s.frame[p].to_numpy(dtype=float)]
                y = [display(v, q) for v in s.frame[output].to_numpy(dtype=float)]
                ax.scatter(x, y, s=9, alpha=0.7, label="stability map" if s.speed_rpm is None else f"{s.speed_rpm:.0f} rpm")
            ax.set_xlabel(label(p, pquant[p]), fontsize=8)
            ax.tick_params(labelsize=7)
        axes[0][0].set_ylabel(label(output, q), fontsize=8)
        if axes[0][0].get_legend_handles_labels()[0]:
            axes[0][-1].legend(fontsize=7)
        fig.tight_layout()
        name = f"{FIGURES}/scatter-{slug(output)}.png"
        fig.savefig(figures.parent / name, dpi=100)
        plt.close(fig)
        parts.append(f"<h3>{html.escape(output)}</h3><img src='{name}' alt='scatter of {html.escape(output)}'>")
    return "".join(parts)


def _failed_section(study: dict[str, Any], table: pd.DataFrame) -> str:
    failed = table[table["status"] != "ok"]
    if failed.empty:
        return "<h2>Failed samples</h2><p>None.</p>"
    params = [p["name"] for p in study["parameters"]]
    rows = []
    for _, r in failed.iterrows():
        speed = "" if pd.isna(r["speed_rpm"]) else f"{r['speed_rpm']:.0f}"
        rows.append([r["sample"], r["analysis"], speed, ", ".join(f"{p}={r[p]:.6g}" for p in params), r["error"]])
    header = ["sample", "analysis", "speed rpm", "parameters (SI)", "error"]
    return f"<h2>Failed samples ({len(failed)} runs)</h2>" + _table(header, rows, left=5)
