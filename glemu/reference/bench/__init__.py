"""``glemu bench``: glemu's frame times side by side with Mesa llvmpipe's, and its start-up.

- :mod:`.scenes`: the benchmark scenes, one code for glemu and Mesa;
- :mod:`.session`: the requests a worker serves (set a scene up, time frames, read its image);
- :mod:`.worker`: glemu's worker process (Mesa's are :mod:`glemu.reference.mesa`'s);
- :mod:`.runner`: the command: runs the sides, interleaving their repetitions, and prints;
- :mod:`.startup`: the time from process start to the first frame ``glemu run`` writes.
"""
