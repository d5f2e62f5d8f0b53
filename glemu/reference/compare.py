"""The one rule by which glemu's images are judged against Mesa's.

A pixel is bad when any channel differs by more than ``BAD_PIXEL_THRESHOLD`` counts (of
255); an image passes when at most ``MAX_BAD_FRACTION`` of its pixels are bad. Every test
and the conformance tool use this rule, and nothing loosens it for a single scene.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BAD_PIXEL_THRESHOLD = 2
MAX_BAD_FRACTION = 0.001
RULE = (
    f"a pixel is bad when any channel differs by more than {BAD_PIXEL_THRESHOLD}/255; "
    f"an image passes with at most {MAX_BAD_FRACTION:.1%} bad pixels"
)


@dataclass(frozen=True)
class Comparison:
    bad_pixels: int
    pixels: int
    mean_difference: float  # mean absolute difference per channel, in counts
    max_difference: int

    @property
    def bad_fraction(self) -> float:
        return self.bad_pixels / self.pixels if self.pixels else 0.0

    @property
    def passed(self) -> bool:
        return self.bad_fraction <= MAX_BAD_FRACTION

    def __str__(self) -> str:
        return (
            f"{self.bad_pixels}/{self.pixels} bad pixels ({self.bad_fraction:.4%}), "
            f"mean difference {self.mean_difference:.3f}, max {self.max_difference}: "
            f"{'pass' if self.passed else 'FAIL'}"
        )


def compare_images(ours: np.ndarray, reference: np.ndarray) -> Comparison:
    """Compare two uint8 images of the same shape (height, width, channels)."""
    if ours.shape != reference.shape:
        raise ValueError(f"image shapes differ: {ours.shape} and {reference.shape}")
    difference = np.abs(ours.astype(np.int16) - reference.astype(np.int16))
    per_pixel = difference.max(axis=-1)
    return Comparison(
        bad_pixels=int((per_pixel > BAD_PIXEL_THRESHOLD).sum()),
        pixels=int(per_pixel.size),
        mean_difference=float(difference.mean()) if difference.size else 0.0,
        max_difference=int(difference.max()) if difference.size else 0,
    )
