"""Stage 5: primitive assembly, clipping, the window transform and the draw stages of
triangles, lines and points; the triangle batches that wait to be drawn together."""
