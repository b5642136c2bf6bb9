"""The paper's published figures (Yang, Zheng and Lin, Table 2), for side-by-side tables. Data, not results."""

from __future__ import annotations

#: (method, preset) -> (length, elbows, installation distance, time in s), from the paper's Table 2.
TABLE2 = {
    ("dijkstra", "length"): (81.15, 3.25, 3.70, 1.642),
    ("dijkstra", "length+elbow"): (81.15, 2.32, 4.87, 1.928),
    ("dijkstra", "length+elbow+install"): (83.83, 4.02, 1.44, 11.544),
    ("astar", "length"): (81.15, 3.31, 3.70, 0.083),
    ("astar", "length+elbow"): (81.15, 2.32, 4.87, 0.114),
    ("astar", "length+elbow+install"): (83.99, 3.99, 1.42, 1.603),
    ("drl", "length"): (83.63, 9.82, 3.58, 0.189),
    ("drl", "length+elbow"): (81.47, 2.77, 4.38, 0.189),
    ("drl", "length+elbow+install"): (89.73, 4.30, 1.51, 0.242),
}
CONSTRAINT_LABELS = {"length": "1", "length+elbow": "1, 2", "length+elbow+install": "1, 2, 3"}
MACHINE = ("1 Intel Xeon Silver 4215R (28 cores used for sampling) and 1 NVIDIA RTX 2080 Ti; "
           "DRL trained about 2 hours")
