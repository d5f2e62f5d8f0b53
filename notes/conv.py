import sys, os
sys.path.insert(0, "/work/wt/textures/tests"); sys.path.insert(0, "/work/wt/textures")
name = os.environ["NAME"]
import conventions_calls as C
r = C.run_cases(GL, name)
for x in r[: int(os.environ.get("K", "3"))]: print(x)
print(name, "ok", len(r))
