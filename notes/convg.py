import sys, os
sys.path.insert(0, "/work/wt/textures/tests"); sys.path.insert(0, "/work/wt/textures")
import glemu
from glemu import GL
import conventions_calls as C
glemu.Context(16, 16).make_current()
for r in C.run_cases(GL, os.environ["NAME"])[: int(os.environ.get("K", "3"))]:
    print(r)
