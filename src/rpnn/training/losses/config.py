"""The weights of the loss terms: :class:`LossConfig` (default: the paper's Eq. 9).

Why each default is what it is (``α = 1``, ``σ_smoothing = 1``, ``β_l`` as in Eq. 8, ...)
is written with the terms, in :mod:`rpnn.training.losses.terms` ("Decisions the paper
leaves open"); the named configurations are :mod:`rpnn.training.losses.presets`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

from rpnn.errors import ConfigError

__all__ = ["SIDE_TERMS", "LossConfig"]

SIDE_TERMS = ("bce", "wbce", "dice", "purity")
"""Terms allowed in :attr:`LossConfig.side_terms` (each with weight 1 at every level)."""


@dataclass(frozen=True)
class LossConfig:
    """Weights of the loss terms; the default is the paper's hybrid loss (Eq. 9).

    ``total = wbce·L_wBCE + bce·L_BCE + dice·L_Dice + alpha·L_p + [deep_supervision]·L_sup
    + patch·L_patch``; a term with weight 0 is not computed.

    Parameters
    ----------
    wbce : float
        Weight of the purity-weighted BCE (Eq. 4).
    bce : float
        Weight of plain BCE (the unweighted ablation of Table 2).
    dice : float
        Weight of the Dice loss (Eq. 6).
    alpha : float
        Weight ``α`` of the purity loss (Eq. 7, 9); default 1 (the paper gives none).
    deep_supervision : bool
        Add ``L_sup`` (Eq. 8) when the model has side outputs.
    side_terms : tuple of str
        Per-level loss of deep supervision, a sum of terms from :data:`SIDE_TERMS`.
    sup_weight : float
        Weight of ``L_sup`` in the total (Eq. 9: 1).
    sup_normalise : bool
        Renormalise the ``β_l`` of the levels used to sum to 1 (Eq. 8: ``β_l = 2^{-(l-1)}``
        as they are, ``Σ β_l = 1.875`` for four levels).
    side_min_size : int
        Supervise only the side outputs whose shorter side has at least this many pixels
        (0 = all, Eq. 8; 16 drops the 8 x 8 output of a 128-px input).
    patch : float
        Weight of MPT's patch BCE (needs ``SegOutput.patch_logits``).
    sigma_smoothing : float
        ``σ_smoothing`` of Eq. 5; default 1 (the paper gives none).
    dice_eps : float
        Smoothing of the soft Dice loss.
    """

    wbce: float = 1.0
    bce: float = 0.0
    dice: float = 1.0
    alpha: float = 1.0
    deep_supervision: bool = True
    side_terms: tuple[str, ...] = ("wbce", "dice")
    sup_weight: float = 1.0
    sup_normalise: bool = False
    side_min_size: int = 0
    patch: float = 0.0
    sigma_smoothing: float = 1.0
    dice_eps: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "side_terms", tuple(self.side_terms))
        for name in ("wbce", "bce", "dice", "alpha", "sup_weight", "patch", "sigma_smoothing"):
            value = getattr(self, name)
            if not float(value) >= 0.0:
                raise ConfigError(f"loss weight {name} must be >= 0, got {value}")
        size = self.side_min_size
        if isinstance(size, bool) or not isinstance(size, int) or size < 0:
            raise ConfigError(f"loss side_min_size must be an integer >= 0, got {size!r}")
        if not self.dice_eps > 0.0:
            raise ConfigError(f"loss dice_eps must be > 0, got {self.dice_eps}")
        bad = [t for t in self.side_terms if t not in SIDE_TERMS]
        if bad:
            raise ConfigError(
                f"unknown deep-supervision term(s) {bad}; valid: {', '.join(SIDE_TERMS)}"
            )
        if self.deep_supervision and not self.side_terms:
            raise ConfigError("deep_supervision is on but side_terms is empty")
        if not self.enabled_terms():
            raise ConfigError("the loss has no term: give some term a positive weight")

    def weights(self) -> dict[str, float]:
        """Weight of every term that is computed, keyed like ``total_loss``'s log."""
        w = {
            "wbce": float(self.wbce),
            "bce": float(self.bce),
            "dice": float(self.dice),
            "purity": float(self.alpha),
            "sup": float(self.sup_weight) if self.deep_supervision else 0.0,
            "patch": float(self.patch),
        }
        return {k: v for k, v in w.items() if v > 0.0}

    def enabled_terms(self) -> tuple[str, ...]:
        """Names of the terms with a positive weight."""
        return tuple(self.weights())

    def to_dict(self) -> dict:
        """JSON-ready form (round-trips through :meth:`from_dict`)."""
        d = asdict(self)
        d["side_terms"] = list(self.side_terms)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> LossConfig:
        """Inverse of :meth:`to_dict`; unknown keys raise :class:`~rpnn.errors.ConfigError`."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ConfigError(
                f"unknown loss option(s) {unknown}; valid: {', '.join(sorted(known))}"
            )
        d = dict(d)
        if "side_terms" in d:
            d["side_terms"] = tuple(d["side_terms"])
        return cls(**d)
