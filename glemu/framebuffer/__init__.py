"""The color, depth and stencil buffers."""
