#!/usr/bin/env python3
"""numpy's side of the load benchmark: np.load of the files io_load_benchmark wrote, with every
array materialised and obs split into trajectories at episode_starts (what load_demonstrations
returns). Prints the best and median of 15 runs in ms, process CPU time."""
import sys
import time

import numpy as np


def load(path):
    with np.load(path) as z:
        obs = z["obs"]
        starts = np.flatnonzero(z["episode_starts"])
        trajectories = [t.copy() for t in np.split(obs, starts[1:])]
        _ = z["actions"] if "actions" in z.files else None
    return trajectories


for path in sys.argv[1:]:
    times = []
    for _ in range(15):
        t0 = time.process_time()
        trajectories = load(path)
        times.append((time.process_time() - t0) * 1e3)
    assert sum(len(t) for t in trajectories) == 100000
    times.sort()
    print(f"numpy {np.__version__} np.load {path}: best {times[0]:.1f} ms, median {times[7]:.1f} ms")
