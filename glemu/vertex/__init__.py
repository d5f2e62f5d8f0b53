"""Stages 3-4: the vertex batch, and the vertex stage that transforms and lights it."""
