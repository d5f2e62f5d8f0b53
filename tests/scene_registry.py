"""How test scene modules list their scenes: ``SCENES, scene = scene_registry(64, 64)``, then
``@scene(width, height)`` on each scene function records its window size by name."""

from __future__ import annotations

from collections.abc import Callable


def scene_registry(
    width: int = 64, height: int = 64
) -> tuple[dict[str, tuple[int, int]], Callable[..., Callable]]:
    scenes: dict[str, tuple[int, int]] = {}

    def scene(w: int = width, h: int = height) -> Callable[[Callable], Callable]:
        def register(function: Callable) -> Callable:
            scenes[function.__name__] = (w, h)
            return function

        return register

    return scenes, scene
