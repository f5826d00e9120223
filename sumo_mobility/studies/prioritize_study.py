"""Running a prioritisation study: base case and each treatment alone over the seeds (one
batch), the best package within the budget, then the package together (a second batch),
and the report.  The money and the choice are in :mod:`sumo_mobility.studies.prioritize`."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from . import batch
from . import prioritize as pz


@dataclass
class StudyResult:
    """A prioritisation study's ranking and chosen package (also in ``out_dir/report``)."""

    study: pz.Study  #: the study file, as read
    out_dir: Path  #: the study folder: the batches' runs and report/
    #: one row per treatment: cost and benefit in the study's currency, vehicle-hours saved
    #: per year [h] with its 95 % interval over seeds, fuel saved [l], present value, BCR
    #: [-], rank (report.COLUMNS)
    ranking: pd.DataFrame
    chosen: list[str]  #: the treatments funded, by name
    #: one row (the package run together), empty if nothing is chosen
    package: pd.DataFrame
    failed_runs: int  #: runs that failed in the study's batches [-]
    files: dict[str, Path] = field(default_factory=dict)  #: the report's files, by name

    @property
    def sum_of_singles(self) -> dict:
        r = self.ranking[self.ranking["treatment"].isin(self.chosen)]
        return {k: float(r[k].sum()) for k in ("benefit", "benefit_per_year", "present_value",
                                               "vehicle_hours_saved_per_year", "cost")}


def run_study(study, out=None, *, jobs: int | None = None, scheduler: str | None = None,
              resume: bool = False, progress: bool = False, set_values=(),
              seeds=None, any_version: bool = False) -> StudyResult:
    """Run a study file (or a loaded :class:`~sumo_mobility.studies.prioritize.Study`); write the
    report into ``out/report`` (default ``out/<study name>``)."""
    batch.check_jobs(jobs)
    st = study if isinstance(study, pz.Study) else pz.load(study, set_values, seeds)
    out = (Path(out) if out is not None else Path("out") / st.name).resolve()
    # the study's folder is locked while it works there (its two batches lock their own)
    with batch.FolderLock(out, what="study"):
        return _run_study(st, out, dict(jobs=jobs, scheduler=scheduler, resume=resume,
                                        progress=progress, any_version=any_version))


def _run_study(st: pz.Study, out: Path, run: dict) -> StudyResult:
    variants = {pz.BASE: []} | {t.name: [t] for t in st.treatments}
    sw1 = pz.sweep_of(st, variants)
    b1 = batch.run_batch(sw1, out / "singles", **run)
    m1 = pz.run_metrics(out / "singles", sw1, st)
    if m1.empty or not (m1["variant"] == pz.BASE).any():
        raise batch.BatchError(f"{out / 'singles'}: no base-case run completed; see its "
                               "manifest.csv")
    ev = pz.evaluate(m1, st, pz.singles(st))
    ev["significant"] = pz.significant(ev)
    ranking = pz.rank(ev)
    by_row = {n: i for i, n in enumerate(ev["treatment"])}
    index = {t.name: k for k, t in enumerate(st.treatments)}
    pairs = [(by_row[st.treatments[i].name], by_row[st.treatments[j].name])
             for i, j in pz.conflicts(st)
             if st.treatments[i].name in by_row and st.treatments[j].name in by_row]
    picked = pz.choose(pz.package_values(ev, st.min_bcr, st.only_significant),
                       ev["cost"].to_numpy(), st.budget, pairs)
    chosen = sorted((ev["treatment"].iloc[i] for i in picked), key=index.get)
    ranking["chosen"] = ranking["treatment"].isin(chosen)
    package, m2, failed = pd.DataFrame(), pd.DataFrame(), b1.failed
    if chosen:
        sw2 = pz.sweep_of(st, {pz.PACKAGE: [t for t in st.treatments if t.name in chosen]})
        b2 = batch.run_batch(sw2, out / "package", **run)
        failed += b2.failed
        m2 = pz.run_metrics(out / "package", sw2, st)
        both = pd.concat([m1[m1["variant"] == pz.BASE], m2], ignore_index=True)
        package = pz.evaluate(both, st, {pz.PACKAGE: pz.package_item(st, chosen)})
    r = StudyResult(st, out, ranking, chosen, package, failed)
    from . import prioritize_report
    r.files = prioritize_report.write(r, m1, m2)
    return r
