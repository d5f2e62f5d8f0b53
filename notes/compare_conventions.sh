n=$1
NAME=$n K=60 SIZE=16 python3 /tmp/m/osm.py conv.py 2>&1 | grep -v "dict_keys\|Failure in" > m_$n.txt
NAME=$n K=60 python3 convg.py 2>&1 > g_$n.txt
python3 - "$n" <<'PY'
import sys, ast
n = sys.argv[1]
sys.path.insert(0, "/work/wt/textures/tests"); sys.path.insert(0, "/work/wt/textures")
import conventions_calls as C
labels = [l for l, _ in C.variants(n)]
m = [l for l in open(f"/tmp/tx/m_{n}.txt") if l.startswith("[[")]
g = [l for l in open(f"/tmp/tx/g_{n}.txt") if l.startswith("[[")]
for label, a, b in zip(labels, m, g):
    if a != b:
        A, B = ast.literal_eval(a), ast.literal_eval(b)
        diff = [i for i, (x, y) in enumerate(zip(A[2], B[2])) if x != y]
        print(label, "| mesa", A[0], A[1], "| glemu", B[0], B[1], "| state diffs at", diff[:5], [A[2][i] for i in diff[:2]], [B[2][i] for i in diff[:2]])
PY
