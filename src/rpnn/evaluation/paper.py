"""The paper's own numbers (``paper/rpnn-rrt-star.tex``, §4), for the reports to show beside ours.

Dice coefficients are percentages in the paper's "mean ± std" format; the paper does
not say what the ± is taken over (presumably repeated trainings: it is far smaller than
the spread over test maps). Table 4 times are seconds (the paper's "Time (sec)", read as
the total of inference and planning), success rates fractions; its scenarios 1-5 are
five unnamed test maps.
"""

from __future__ import annotations

__all__ = [
    "FIG1_TIME_S",
    "ABLATION_STEPS",
    "TABLE1",
    "TABLE2",
    "TABLE3",
    "TABLE4",
    "TABLE4_PLANNERS",
    "TARGETS",
]

#: Table 1 (structure ablation, BCE + Dice): RPNN variant -> (Dice mean %, std %).
TABLE1: dict[str, tuple[float, float]] = {
    "unet": (76.14, 0.08),  # UNet baseline: max pooling, Conv
    "conv-down": (77.87, 0.11),  # Conv-down, Conv
    "conv-down-se5": (87.76, 0.14),  # Conv-down, SE5, Conv
    "res-conv": (88.14, 0.14),  # Conv-down, SE5, Res Conv
    "se-res-conv": (88.24, 0.05),  # Conv-down, SE5, SE-Res Conv
}

#: Table 2 (loss ablation on RPNN): loss preset -> (Dice mean %, std %).
TABLE2: dict[str, tuple[float, float]] = {
    "bce+dice": (88.24, 0.11),
    "bce+dice+purity": (86.50, 0.13),
    "wbce+dice": (88.58, 0.11),
    "wbce+dice+purity": (88.90, 0.06),
}

#: The paper's ablation steps: (table, row before, row after); its Δ is after − before.
#: Table 1 adds one block at a time; Table 2 changes one loss term at a time.
ABLATION_STEPS: tuple[tuple[str, str, str], ...] = (
    ("table1", "unet", "conv-down"),
    ("table1", "conv-down", "conv-down-se5"),
    ("table1", "conv-down-se5", "res-conv"),
    ("table1", "res-conv", "se-res-conv"),
    ("table2", "bce+dice", "bce+dice+purity"),
    ("table2", "bce+dice", "wbce+dice"),
    ("table2", "wbce+dice", "wbce+dice+purity"),
)


#: Table 3 (region prediction on the test split): model -> (Dice mean %, std %).
TABLE3: dict[str, tuple[float, float]] = {
    "unet": (76.14, 0.08),
    "need": (83.29, 0.13),
    "mpt": (85.68, 0.05),
    "rpnn": (88.90, 0.15),
}

#: Table 4's columns, by our planner names (the paper's RPNN-RRT* is
#: ``rpnn-rrt-star-paper``: a hard mask and a fixed ``b_h``).
TABLE4_PLANNERS: tuple[str, ...] = (
    "rrt-star",
    "need-rrt-star",
    "mpt-rrt-star",
    "rpnn-rrt-star-paper",
)

#: Table 4: scenario -> planner -> (vertices, time in s, success rate).
TABLE4: dict[int, dict[str, tuple[float, float, float]]] = {
    1: {
        "rrt-star": (1017, 0.93, 0.98),
        "need-rrt-star": (727, 1.07, 0.28),
        "mpt-rrt-star": (447, 0.33, 0.74),
        "rpnn-rrt-star-paper": (261, 0.09, 1.00),
    },
    2: {
        "rrt-star": (1712, 2.29, 0.82),
        "need-rrt-star": (1026, 1.26, 0.98),
        "mpt-rrt-star": (548, 0.50, 0.98),
        "rpnn-rrt-star-paper": (366, 0.23, 1.00),
    },
    3: {
        "rrt-star": (1308, 1.53, 1.00),
        "need-rrt-star": (1314, 2.00, 0.84),
        "mpt-rrt-star": (404, 0.16, 1.00),
        "rpnn-rrt-star-paper": (522, 0.11, 1.00),
    },
    4: {
        "rrt-star": (1620, 2.13, 0.90),
        "need-rrt-star": (904, 1.02, 0.82),
        "mpt-rrt-star": (595, 0.46, 1.00),
        "rpnn-rrt-star-paper": (448, 0.20, 1.00),
    },
    5: {
        "rrt-star": (1934, 2.63, 0.70),
        "need-rrt-star": (565, 0.44, 0.84),
        "mpt-rrt-star": (575, 0.38, 0.98),
        "rpnn-rrt-star-paper": (510, 0.27, 1.00),
    },
}

#: Fig. 1's captions: planner -> time in s on the figure's scenario.
FIG1_TIME_S: dict[str, float] = {
    "rrt-star": 0.94,
    "need-rrt-star": 0.17,
    "rpnn-rrt-star-paper": 0.13,
}

#: The paper's claims about Table 4 (abstract, §1, §4.3): time cut of RPNN-RRT* vs RRT*
#: of 90-91 %, vs NEED-RRT*/MPT-RRT* of 29-73 %, and 100 % success in every scenario.
TARGETS: dict[str, float] = {
    "cut_vs_rrt_star_min": 0.90,
    "cut_vs_neural_min": 0.29,
    "cut_vs_neural_max": 0.73,
    "success_rate": 1.0,
}
