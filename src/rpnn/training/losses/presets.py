"""Named loss configurations: :data:`LOSS_PRESETS` and :func:`loss_preset`.

One preset per row of the paper's Table 2 (every row with deep supervision: each is
trained on RPNN, which has the module, and Eq. 9 includes ``L_sup``), ``hybrid`` (Eq. 9),
its loss-balance ablations ``hybrid-*`` (issue #15, BENCHMARKS.md) and MPT's patch loss.
"""

from __future__ import annotations

from rpnn.errors import ConfigError
from rpnn.training.losses.config import LossConfig

__all__ = ["LOSS_PRESETS", "loss_preset"]

_BCE_ROWS = {"wbce": 0.0, "bce": 1.0, "side_terms": ("bce", "dice")}
_WBCE_ROWS = {"wbce": 1.0, "bce": 0.0, "side_terms": ("wbce", "dice")}

LOSS_PRESETS: dict[str, LossConfig] = {
    # Table 2, row 1: L_BCE + L_Dice (88.24)
    "bce+dice": LossConfig(**_BCE_ROWS, dice=1.0, alpha=0.0),
    # Table 2, row 2: L_BCE + L_Dice + L_p (86.50)
    "bce+dice+purity": LossConfig(**_BCE_ROWS, dice=1.0, alpha=1.0),
    # Table 2, row 3: L_wBCE + L_Dice (88.58)
    "wbce+dice": LossConfig(**_WBCE_ROWS, dice=1.0, alpha=0.0),
    # Table 2, row 4: L_wBCE + L_Dice + L_p (88.90), the hybrid loss of Eq. 9
    "wbce+dice+purity": LossConfig(**_WBCE_ROWS, dice=1.0, alpha=1.0),
    "hybrid": LossConfig(),
    # Loss-balance ablations of the hybrid loss (issue #15, BENCHMARKS.md): β_l summing to 1,
    "hybrid-sup-norm": LossConfig(sup_normalise=True),
    # L_sup at half weight,
    "hybrid-sup-half": LossConfig(sup_weight=0.5),
    # a purity weight of 8,
    "hybrid-alpha8": LossConfig(alpha=8.0),
    # side outputs of at least 16 x 16 only (the 8 x 8 one of a 128-px input dropped)
    "hybrid-sup16": LossConfig(side_min_size=16),
    # MPT (Johnson et al. 2021): BCE on patch labels only
    "mpt": LossConfig(wbce=0.0, bce=0.0, dice=0.0, alpha=0.0, deep_supervision=False, patch=1.0),
}
"""Named loss configurations: one per row of the paper's Table 2 (all with deep
supervision), ``hybrid`` (= ``wbce+dice+purity``, Eq. 9), its loss-balance ablations
``hybrid-*`` and ``mpt`` (patch BCE)."""


def loss_preset(name: str | LossConfig) -> LossConfig:
    """The :class:`LossConfig` called ``name`` in :data:`LOSS_PRESETS` (a config passes through).

    Raises
    ------
    ConfigError
        For an unknown name; the message lists the valid ones.
    """
    if isinstance(name, LossConfig):
        return name
    try:
        return LOSS_PRESETS[name]
    except KeyError:
        raise ConfigError(
            f"unknown loss preset {name!r}; valid: {', '.join(LOSS_PRESETS)}"
        ) from None
