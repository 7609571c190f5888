"""The progress display of ``aocs.run(progress=True)``: a tqdm bar when tqdm is
installed, else one line on stderr redrawn in place."""

import sys


class Bar:
    """Called with ``(sim_time_s, duration_s, mode)`` as a run goes; ``close()`` at the end."""

    def __init__(self):
        try:
            from tqdm import tqdm
        except ImportError:
            self._tqdm = None
        else:
            self._tqdm = tqdm(total=None, unit="s", unit_scale=True, desc="aocs run")

    def __call__(self, sim_time_s, duration_s, mode):
        if self._tqdm is not None:
            self._tqdm.total = duration_s
            self._tqdm.n = sim_time_s
            self._tqdm.set_postfix_str(mode, refresh=False)
            self._tqdm.refresh()
        else:
            pct = 100.0 * sim_time_s / duration_s if duration_s > 0 else 100.0
            sys.stderr.write(f"\r{sim_time_s:10.1f} / {duration_s:.1f} s ({pct:5.1f}%)  mode {mode:<22}")
            sys.stderr.flush()

    def close(self):
        if self._tqdm is not None:
            self._tqdm.close()
        else:
            sys.stderr.write("\n")
            sys.stderr.flush()
