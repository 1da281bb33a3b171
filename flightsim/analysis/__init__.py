"""Analysis of run logs: metrics (:mod:`flightsim.analysis.metrics`), figures
(:mod:`flightsim.analysis.plots`) and the report table (:mod:`flightsim.analysis.report`).

Which "run and measure" is which: ``analysis`` measures one run (a log); ``studies`` are the scripts
behind the documentation's tables; ``campaigns`` fly many runs of a sweep file; ``bench`` times the
loop."""
